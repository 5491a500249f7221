#pragma once
/// \file
/// One Analysis per subanalysis (SAO) type: DEAD and LIVE (the static solver), TSSS, DYN, MODE
/// and CHEK, each run through the same interface by whoever holds a model, an SAO and a start
/// State (the session, a live model). FREQ has none yet (MakeAnalysis returns null).
///
/// An Analysis reads its SAO's records, says what it cannot do yet ("... not supported yet (a
/// later issue)": SHIP records of the problem, SURF, WIND, heading sweeps, strumming in a LIVE)
/// as a failed summary before it solves, and returns the common summary, the output records
/// and the State after it, plus what is particular to its type (AnalysisDetail). Numerical
/// failure is a failed summary, never an exception.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "seadyn/analysis/check.h"
#include "seadyn/analysis/mode.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/problem_records.h"
#include "seadyn/deck/sao_records.h"
#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/model/subanalysis.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/static_solver.h"
#include "seadyn/solve/summary.h"

namespace seadyn::analysis {

/// One output record: the State (state.time is the load factor of a static SAO, the time T of
/// a time-domain one) and the reactions at the constrained nodes.
struct Frame {
  model::State state;
  std::vector<solve::Reaction> reactions;
  /// A LIVE with a heading sweep: the SURF and WIND headings (degrees, global).
  std::optional<solve::SurfaceHeadings> heading;
};

/// What every analysis reports.
struct AnalysisSummary {
  deck::SaoType type = deck::SaoType::kDead;
  /// The solution method (SOLU SOPTN or the default); nullopt for MODE and CHEK.
  std::optional<deck::SolutionMethod> method;
  solve::SolveStatus status = solve::SolveStatus::kFailed;
  /// Section 10 messages, the "not supported yet" ones, input-consistency errors, in order.
  std::vector<std::string> messages;
  int iterations = 0;
  double residual = 0.0;  ///< last residual norm (0 when not computed)
  /// A LIVE with a heading sweep: the MNR iterations of each heading, in sweep order.
  std::vector<int> heading_iterations;

  bool failed() const { return status == solve::SolveStatus::kFailed; }
};

/// DYN and TSSS: the time stepping.
struct TimeDomainDetail {
  /// DYN: the integrator that ran ("DIM", "RFB", "NEWMARK"), its smallest and largest step
  /// (T); empty / 0 for TSSS.
  std::string integrator;
  int steps = 0;  ///< accepted time steps
  double min_dt = 0.0;
  double max_dt = 0.0;
  /// The restart points to save (solve::DynamicResult::restart_points; the end is always one).
  /// The session moves them into its restart file (empty in run::AnalysisResult).
  std::vector<model::State> restart_points;
  /// The model as payout grew it (null: not grown); the frames and the State after belong to
  /// it. The session moves it to run::AnalysisResult::model.
  std::shared_ptr<const model::Model> grown_model;
};

/// MODE: the modes (MSOL order), how many shapes the report prints, the report text
/// (FormatModeReport) and the mode-shape file written, if any (empty: none).
struct ModeDetail {
  int free_count = 0;  ///< n, the free components of the eigenproblem
  bool dense = true;   ///< the dense eigen solver ran (else the sparse one)
  std::vector<Mode> modes;
  int print_count = 0;
  std::string report;
  std::string file;
};

/// CHEK: one entry per request, the report's table (CheckTable) and the inventory listing (INVE
/// print flag; empty otherwise).
struct CheckDetail {
  std::vector<ComponentCheck> checks;
  std::string table;
  std::string inventory_listing;
};

/// What is particular to the analysis type: none for DEAD and LIVE (their frames are all) and
/// for an analysis that failed before it solved (or a failed MODE or CHEK).
using AnalysisDetail = std::variant<std::monostate, TimeDomainDetail, ModeDetail, CheckDetail>;

/// What Analysis::Run returns.
struct AnalysisOutput {
  AnalysisSummary summary;
  /// DEAD, LIVE, DYN, TSSS: start, each output interval, end (the last is the final state);
  /// empty for MODE and CHEK and on a failure before solving.
  std::vector<Frame> frames;
  /// The State after the SAO (MODE: the start with its FIX/FREE fixity; CHEK: the start).
  /// Meaningful only when the summary has not failed.
  model::State state;
  AnalysisDetail detail;
};

/// The static solver DEAD and LIVE call (solve::SolveStatic; tests pass a stub).
using StaticSolver = std::function<solve::StaticResult(
    const model::Model&, const model::Subanalysis&, const solve::StaticContext&, model::State)>;

/// Receives the progress of a time-domain analysis (DYN, TSSS) in simulated time T.
class ProgressObserver {
 public:
  virtual ~ProgressObserver() = default;
  /// A run from `start` to `end`, named `label` ("DYN (line 45)").
  virtual void Begin(const std::string& label, double start, double end) = 0;
  /// The run reached `time` of `end`; false stops the run (DYN).
  virtual bool Update(double time, double end) = 0;
  /// The run ended at `time`.
  virtual void End(double time) = 0;
};

/// The REST record's values for a continued SAO (REST TYPE DEAD, LIVE, DYN).
struct Continuation {
  /// DYN: DTT (REST word 8) > 0 replaces the saved step control's step; 0: keep it.
  double time_step = 0.0;
  /// DYN: BETNEW (REST word 11) ≠ 0 is the Newmark β, counted as given; 0: the SAO's.
  double beta = 0.0;
};

/// What an analysis needs besides the model, the SAO and the start State. Everything may be
/// left at its default.
struct AnalysisContext {
  /// Input-consistency errors of the SAO against the model, as deck errors; CHEK's (S)
  /// messages as warnings; may be null.
  deck::Diagnostics* diags = nullptr;
  /// Names the SAO in the messages ("run_check"); empty: each analysis's own ("DEAD
  /// subanalysis", "CHEK subanalysis", ...).
  std::string label;
  /// The problem definition the model was built from: its SHIP and STRU records are named in
  /// the "not supported yet" messages (null: the model's ships and strumming strings are).
  const deck::ProblemDefinition* definition = nullptr;
  /// Set when a REST continues this SAO from the start State (its restart record): DEAD and
  /// LIVE resume at the load factor start.time when 0 < start.time < 1, TSSS at start.time,
  /// DYN from the start's time, accelerations and step control.
  std::optional<Continuation> continuation;
  /// MODE: the number of modes wanted (ModeContext::mode_count); 0: the MSOL reading.
  int mode_count = 0;
  /// CHEK: the type of the SAO before it in the problem (nullopt: none).
  std::optional<deck::SaoType> previous;
  /// DYN, TSSS: where the progress of the time stepping goes; null: nowhere.
  ProgressObserver* progress = nullptr;
  /// MODE: called once when MSOL asks for the mode-shape file (MODEI2 < 0); returns the path
  /// to write it to, empty for none. Empty function: no file.
  std::function<std::string()> mode_file;
  /// DEAD, LIVE: the static solver; empty: solve::SolveStatic.
  StaticSolver solve_static;
};

/// The inputs of one run of an analysis. All must outlive the call.
struct AnalysisInput {
  const model::Model& model;
  /// The SAO's records (its type is the analysis's).
  const deck::Sao& sao;
  const model::State& start;
  const AnalysisContext& context;
};

/// One subanalysis type.
class Analysis {
 public:
  virtual ~Analysis() = default;
  virtual deck::SaoType type() const = 0;
  /// What this version cannot run of input.sao (and the problem's records) yet, one message
  /// each ("SURF record (line 31): surface currents are not supported yet"; the
  /// model::UnsupportedRecords of the builder); empty when Run can go.
  virtual std::vector<std::string> Unsupported(const AnalysisInput& input) const;
  /// Runs the SAO from input.start. Failures (Unsupported's messages, numerical failure, input
  /// errors) are a failed summary with its messages; does not throw for them.
  virtual AnalysisOutput Run(const AnalysisInput& input) const = 0;
};

/// The analysis of `type`; null when this version has none (FREQ).
std::unique_ptr<Analysis> MakeAnalysis(deck::SaoType type);

/// The message for an SAO that has no analysis: "FREQ subanalysis (line 20): not supported
/// yet: this version runs DEAD, LIVE, TSSS, DYN, MODE and CHEK".
std::string NoAnalysisMessage(const deck::Sao& sao);

}  // namespace seadyn::analysis
