#pragma once
/// \file
/// The node's ROS-free driver: a deck read and built, its static subanalyses up to the first
/// DYN or TSSS run at start-up, then that DYN stepped live through solve::Stepper with the
/// inputs the node received. Also the static analyses on demand (run_static) and the force the
/// structure exerts at a node (the attachment wrench). Deck units and axes throughout (the
/// node converts, frames.h). No physics here: it calls the core.
///
/// Readings taken:
///  - The problem run live is the deck's first PROB problem; its SAOs before its first DYN or
///    TSSS are run in order (DEAD and LIVE; MODE, FREQ, CHEK are skipped with a note). A
///    failed static SAO fails the start-up (the node then keeps its old model, if any).
///  - The live DYN is the deck's first DYN (its LOAD/LVAR/CURR/FIX/FREE/INIT/PAYO records and
///    SOLU/TIME words); without one, an empty DYN. MOVE records of attached nodes are dropped
///    (the attachment moves them); TMAX is ignored (live stepping has no end).
///  - A TSSS SAO or `~solver: TSSS`: TSSS live stepping is not available yet (solve/tsss.h is
///    not in this version): the start-up reports it and steps with Newmark instead.
///  - The paid-out length is the change of the total unstretched length of the active
///    elements since start-up (one payout end; several ends share it).
///  - MODE on demand (run_mode): about the live state (or a fresh LIVE equilibrium from it),
///    with the attached and moved nodes held (a FIX record of their three components added to
///    the MODE SAO: the vehicle holds them; the stepper moves them as given).
///  - CHEK on demand (run_check): requests as deck text (ANCH/BUOY/LINE/CONF records, parsed
///    by the deck's own SAO parser, so errors name the record and word), or the deck's first
///    CHEK SAO when none are given; checked on the live state.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seadyn/analysis/analysis.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/sao_records.h"
#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/static_solver.h"
#include "seadyn/solve/stepper.h"
#include "seadyn/solve/summary.h"

namespace seadyn::rosnode {

/// `~solver`.
enum class SolverChoice {
  kDeck,     ///< the DYN SAO's SOLU method (DIM by default)
  kDim,      ///< DIM
  kNewmark,  ///< implicit Newmark iterated (solve::DynamicMethod::kNewmarkIterated)
  kTsss,     ///< TSSS (not available yet: Newmark with a message)
};
/// "deck", "DIM", "Newmark", "TSSS" (case-insensitive; also "RFB" → kDeck with RFB... no:
/// only these four). False for anything else.
bool ParseSolverChoice(const std::string& word, SolverChoice* choice);

/// The deck's tow point: the node the first MOVE record of its first problem's first DYN (or
/// TSSS) moves; 0 when there is none or the deck does not read.
int DeckTowNode(const std::string& deck_text);

struct LiveOptions {
  std::string deck_text;
  std::string deck_name = "<deck>";  ///< file name in diagnostics
  SolverChoice solver = SolverChoice::kNewmark;
  std::vector<int> attached_nodes;  ///< deck node numbers whose MOVE records are dropped
  bool apply_init = true;           ///< apply the DYN's INIT records at start-up
  double dt = 0.0;                  ///< > 0: the time step (s); else the DYN's DT or estimated
};

/// A deck error with its position (for load_deck).
struct DeckError {
  std::string text;  ///< "file:line:col: error: ..."
  int line = 0;
  int column = 0;
};

/// What the start-up did.
struct StartupReport {
  bool ok = false;
  std::vector<DeckError> errors;      ///< deck errors (ok false)
  std::vector<std::string> messages;  ///< one line per SAO run, notes, failures
};

/// A static analysis on demand (deck units).
struct StaticRequest {
  deck::SaoType type = deck::SaoType::kLive;  ///< kDead or kLive
  std::optional<deck::SolutionMethod> method;
  double rerr = 0.0;  ///< 0: default
  double derr = 0.0;
  int steps = 0;                                       ///< 0: 1
  std::vector<std::pair<int, Eigen::Vector3d>> loads;  ///< (deck node, force F)
  bool from_live_state = false;
  /// Deck nodes whose three components are held (a FIX record added), e.g. the attached ones.
  std::vector<int> held_nodes;
};

/// Runs the static analysis `request` on `model` from `start` through the DEAD or LIVE Analysis
/// (analysis/analysis.h; no live model needed: the node calls it on copies, outside its lock).
/// Never throws; failure is in the summary.
analysis::AnalysisOutput SolveStaticRequest(const model::Model& model, model::State start,
                                            const StaticRequest& request);

/// MODE on demand through the MODE Analysis: the lowest `modes` natural modes (0: 10) of `model`
/// about `state`, with the three components of each node of `held_nodes` (deck numbers) fixed;
/// the modes in the ModeDetail. Never throws; failure in the summary.
analysis::AnalysisOutput SolveModesRequest(const model::Model& model, const model::State& state,
                                           int modes, const std::vector<int>& held_nodes);

/// Parses CHEK requests given as deck text, one record per string ("ANCH,1,1,1,,3000,1.5",
/// "LINE,1,0,,,0.75", "CONF,1"; a trailing DONE is optional) with the deck's SAO parser into a
/// CHEK SAO. False with one message per error in `errors`, each "requests[i]: <the parser's
/// message>" (the record and word named as in a deck), e.g. "requests[0]: ANCH record 1, word 2
/// (NELD): expected an integer, found 'X'". An SAO flag or a problem-level record among them is
/// an error. No request at all is an error too.
bool ParseCheckRequests(const std::vector<std::string>& requests, deck::Sao* sao,
                        std::vector<std::string>* errors);

/// CHEK on demand through the CHEK Analysis: the requests of `sao` (ParseCheckRequests, or the
/// deck's CHEK) on `model` in `state`; the checks in the CheckDetail. Never throws.
analysis::AnalysisOutput RunCheckRequest(const model::Model& model, const model::State& state,
                                         const deck::Sao& sao);

class LiveModel {
 public:
  /// Reads, builds and starts up. nullopt with `report` saying why (errors with positions).
  static std::optional<LiveModel> Create(const LiveOptions& options, StartupReport* report);

  LiveModel(LiveModel&&) noexcept;
  LiveModel& operator=(LiveModel&&) noexcept;
  ~LiveModel();

  /// The model of the live state (grows with payout).
  const model::Model& model() const;
  const model::State& state() const { return state_; }
  /// The start-up state (after the statics, INIT applied), to which Reset returns.
  const model::State& startup_state() const { return startup_state_; }
  /// The state after the start-up statics (before INIT): tensions at rest.
  const model::State& static_state() const { return static_state_; }
  double time() const { return state_.time; }
  /// Number of payout ends (PAYO records of the live DYN).
  int payout_count() const { return payout_count_; }
  /// The paid-out length since start-up (L).
  double paid_out() const;
  const solve::DynamicOptions& dynamic_options() const;

  /// Advances the live state to `t_end` (T) with `inputs`. A failed step keeps the last good
  /// state (report status failed).
  solve::StepReport AdvanceTo(double t_end, const solve::StepInputs& inputs);
  /// Back to the start-up state and time.
  void Reset();
  /// Moves the clock to `t` without stepping (time going backwards: after Reset).
  void SetTime(double t) { state_.time = t; }

  /// Runs a DEAD or LIVE from the deck's initial state or the live state. `adopt`: on success
  /// the result becomes the live state (velocities zero; the stepper restarts from it).
  analysis::AnalysisOutput RunStatic(const StaticRequest& request, bool adopt);
  /// The start state RunStatic would use: the deck's initial state, or the live state when
  /// `from_live_state` (or when payout changed the model). A copy, for solving outside a lock.
  model::State StaticStart(const StaticRequest& request) const;
  /// Makes `s` (a static result for model()) the live state at the current time, velocities
  /// zero, and restarts the stepper from it. False (state unchanged) when it does not fit.
  bool Adopt(const model::State& s, std::string* why);
  /// The payout element (PAYO JPELT, deck number) of each payout end.
  std::vector<int> dyn_payout_elements() const;
  /// The deck nodes the live DYN's MOVE records move (after the attachments' were dropped).
  std::vector<int> moved_nodes() const;
  /// The attached and moved nodes (deck numbers): held in run_mode.
  std::vector<int> held_nodes() const;
  /// The deck's first CHEK SAO of the live problem (run_check with no requests), if any.
  const std::optional<deck::Sao>& deck_check() const { return deck_check_; }

  /// The force the structure exerts on whatever holds node `node` (deck number), F, deck axes:
  /// the element forces at the node plus its share of the loads (weight, buoyancy, drag at the
  /// state's velocities and `flow`), i.e. the residual at the node's components. Zero for an
  /// unknown node. `flow` empty: the deck's.
  Eigen::Vector3d ForceAtNode(int node, const std::optional<Eigen::Vector3d>& uniform_flow,
                              const std::vector<std::pair<double, double>>& depth_factor);

  /// The depth (L) of a deck point below the highest fluid's surface (0 surface without fluid).
  double DepthOf(const Eigen::Vector3d& deck_point) const;

  const std::vector<std::string>& startup_messages() const { return startup_messages_; }

 private:
  LiveModel() = default;
  bool StartStepper(std::vector<std::string>* messages);
  void RebuildNodeForces();

  LiveOptions options_;
  std::shared_ptr<const model::Model> deck_model_;  ///< as built from the deck
  deck::Sao dyn_sao_;
  bool has_dyn_ = false;
  solve::DynamicOptions dyn_options_;
  std::optional<solve::Stepper> stepper_;
  model::State state_;
  model::State startup_state_;
  model::State static_state_;
  model::State initial_state_;  ///< the deck's initial state (before any SAO)
  double startup_length_ = 0.0;
  int payout_count_ = 0;
  std::vector<std::string> startup_messages_;
  std::optional<deck::Sao> deck_check_;
  // ForceAtNode's force model, the model it was built for (rebuilt when the stepper's model
  // changes) and its residual.
  std::unique_ptr<solve::ForceModel> node_forces_;
  const model::Model* node_forces_model_ = nullptr;
  Eigen::VectorXd node_forces_residual_;
};

}  // namespace seadyn::rosnode
