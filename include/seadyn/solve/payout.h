#pragma once
/// \file
/// Payout and reel-in (User's Manual 7.1.11, PAYO): the payout ends of a DYN or TSSS
/// subanalysis, the change of the payout element's unstretched length at the payout rate, and
/// the topology events (mitosis, reel-in, live growth) as operations on a mutable model::Model
/// copy and model::State (the integrators own the copy). doc/readings.md gives the readings
/// taken (lengths, mitosis and reel-in rules, fixity, live growth, length stops).
///
/// Units are the deck's own: L length, T time (rates L/T). Node and element numbers in
/// messages and in PayoutEvent are the deck's (NodeId, ElementId: 1-based).
///
/// Failure: the PAYO records are checked when the subanalysis is built
/// (model/subanalysis_builder.h); Create returns nullopt with a failed Summary only for invalid
/// options, a start State that does not fit the model or a missing user model. Advance never
/// aborts: it
/// returns false with `*why` only for a non-finite rate (a user TFUN) or an internal
/// inconsistency (sizes of the State and the Model disagree).
///
/// Allocation: Create, AddLiveEnd and the events allocate (PayoutEvent messages, a grown
/// model); Advance allocates nothing when no event occurs (`report->events` is cleared, not
/// shrunk).

#include <Eigen/Core>
#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/summary.h"

namespace seadyn::physics {
class UserModelEvaluator;
}

namespace seadyn::solve {

/// Options of the payout ends.
struct PayoutOptions {
  /// When an end's growth reserve (NGROW) is used up, or for live ends (AddLiveEnd), a
  /// mitosis appends a node and an element to the model (live growth) instead of letting the
  /// payout element grow on. PAYO ends: false by default (SEADYN's behaviour); the node sets it.
  bool grow_without_reserve = false;
  /// Reel-in merges when l0 < reel_in_length_fraction × AMAXL (the manual: 1). Must be in
  /// (0, 1].
  double reel_in_length_fraction = 1.0;
  /// The floor of a payout element's l0, as a fraction of AMAXL (of the element's start l0
  /// when AMAXL = 0). Must be in (0, reel_in_length_fraction).
  double min_element_length = 1e-3;

  bool IsValid(std::string* why = nullptr) const;
};

/// A payout end without a PAYO record (the live node's winch).
struct LivePayoutEnd {
  model::NodeId node;        ///< the payout node (fixed or moved: the attachment)
  model::ElementId element;  ///< the payout element; one of its nodes is `node`; active
  double rate = 0.0;         ///< L/T, + payout, − reel-in (SetRate changes it)
  /// Mitosis length (L, > 0): new elements enter with it (AMAXL of the live end).
  double element_length = 0.0;
  double min_length = 0.0;  ///< line length stops (L), see SetStops
  double max_length = std::numeric_limits<double>::infinity();
};

/// What happened at one payout end.
enum class PayoutEventKind {
  kMitosis,           ///< a reserved element and node entered (7.1.11 note 1)
  kGrowth,            ///< live growth: a node and an element were appended to the model
  kReuse,             ///< live growth with a node and element retired by an earlier reel-in
  kReelIn,            ///< the payout element merged into the one before it (note 1, 3)
  kReserveExhausted,  ///< growth wanted, none available: the payout element grows on
  kStop,              ///< a length stop or the minimum element length reached: rate held at 0
};

/// "mitosis", "growth", "reuse", "reel-in", "reserve exhausted", "stop".
const char* ToString(PayoutEventKind kind);

struct PayoutEvent {
  PayoutEventKind kind = PayoutEventKind::kMitosis;
  int end = 0;        ///< index of the payout end (PAYO record order, then AddLiveEnd order)
  double time = 0.0;  ///< T of the event (the end of the Advance interval)
  /// The payout element before and after (equal for kReserveExhausted and kStop).
  model::ElementId old_payout_element;
  model::ElementId new_payout_element;
  /// The payout node before and after: a MOVE (or a live attachment) of old_payout_node
  /// applies to new_payout_node from now on. Equal for live growth and kStop.
  model::NodeId old_payout_node;
  model::NodeId new_payout_node;
  /// kMitosis, kGrowth, kReuse: the node placed at the division point. kReelIn: the node
  /// returned to the reserve.
  model::NodeId node;
  /// kMitosis, kGrowth, kReuse: the element that entered. kReelIn: the element returned to
  /// the reserve.
  model::ElementId element;
  /// The model's node and element counts changed (kGrowth): every object sized by the model
  /// (ForceModel, NodalMass, solver workspaces, output buffers) must be re-created. Any
  /// other event except kReserveExhausted and kStop changes the active set and fixity:
  /// re-create the ForceModel and the mass all the same (topology_changed()).
  bool counts_changed = false;
  /// Says what happened, naming the SAO, the record (or "live payout end n") and the numbers,
  /// e.g. "DYN subanalysis, PAYO record 1: MITOSIS at T = 2502.5: element 5 enters with
  /// unstretched length 5000, element 4 keeps 11004.9; node 5 at the division point, node 6
  /// is the payout node".
  std::string message;

  /// True for the events that change the active set, fixity or counts.
  bool topology_changed() const {
    return kind != PayoutEventKind::kReserveExhausted && kind != PayoutEventKind::kStop;
  }
};

/// What one Advance did.
struct PayoutReport {
  std::vector<PayoutEvent> events;  ///< in the order they happened (end by end)
  bool topology_changed() const;    ///< any event with topology_changed()
  bool counts_changed() const;      ///< any event with counts_changed
};

/// The current state of one payout end.
struct PayoutEndStatus {
  model::NodeId payout_node;
  model::ElementId payout_element;
  double line_length = 0.0;   ///< Σ l0 of the end's chain (L)
  double paid_out = 0.0;      ///< net length paid out since the start (L; − when reeled in)
  double rate = 0.0;          ///< the rate of the last Advance (L/T), stops applied
  int growth_available = 0;   ///< reserved elements left (NGROW, plus reel-ins returned)
  int reel_in_available = 0;  ///< merges left (NSHRINK, plus mitoses made)
  int mitoses = 0;            ///< kMitosis + kGrowth + kReuse events so far
  int reel_ins = 0;           ///< kReelIn events so far
  bool live = false;          ///< added by AddLiveEnd
  bool at_stop = false;       ///< held at a stop (the rate in the blocked direction is 0)
};

/// The payout ends of one DYN or TSSS subanalysis.
class Payout {
  struct End;  // one end's state (payout.cc)

 public:
  /// The payout ends of the subanalysis `sub` (model::Subanalysis::payout_ends, checked
  /// against the model and the start State when it was built; none: an empty Payout, which
  /// Advance leaves alone). Returns nullopt with the errors in `failure` (status failed) and
  /// context.setup_errors when the options are not valid, `start` does not fit `model` or a
  /// user time function cannot be evaluated. `model` need not outlive the Payout (the Payout
  /// keeps numbers, not pointers); context.user_models must.
  static std::optional<Payout> Create(const model::Model& model, const model::Subanalysis& sub,
                                      const StaticContext& context, const model::State& start,
                                      const PayoutOptions& options, Summary* failure);

  Payout(Payout&&) noexcept;
  Payout& operator=(Payout&&) noexcept;
  ~Payout();

  /// Adds a live end. False with `*why` (naming "live payout end n") when the node
  /// or element is not defined, the element is inactive or not at the node, the element
  /// length is not positive and finite, the stops are not ordered, or the node or element
  /// already belongs to an end. Returns the end's index in `*index`.
  bool AddLiveEnd(const model::Model& model, const model::State& state, const LivePayoutEnd& end,
                  int* index, std::string* why);

  int end_count() const;
  PayoutEndStatus status(int end) const;
  /// "DYN subanalysis, PAYO record 2" or "live payout end 3".
  const std::string& end_label(int end) const;

  /// Replaces the end's rate PAYV·F(T) by `rate` (L/T) from the next Advance on (the live
  /// input). A non-finite rate is ignored (returns false).
  bool SetRate(int end, double rate);
  /// Back to the deck's rate (PAYO ends) or the LivePayoutEnd rate.
  void ClearRate(int end);
  /// Line length stops (L): min ≤ line length ≤ max; false when min > max or either is NaN.
  bool SetStops(int end, double min_length, double max_length);

  /// The end's rate at time `t` before stops (L/T). False with `*why` when a user TFUN fails.
  bool RateAt(int end, double t, double* rate, std::string* why = nullptr);

  /// The unstretched length end `end`'s payout element will have after Advance(t0, t1, ...)
  /// on `state`, before any event (line length stops and the minimum element length applied),
  /// changing nothing. For an integrator that takes the step's equations at t1 with l0(t1)
  /// (l0 implicit: ForceModel::SetUnstretchedLength with it before solving the step, then
  /// Advance after accepting it). An explicit l0 (the step solved with l0(t0)) lags the payout
  /// by rate·Δt, a tension error of EA·rate·Δt/l0 that jumps when a mitosis makes the payout
  /// element short. False with `*why` when a user TFUN fails (`*l0` is then the current one).
  /// `line_change` (optional): the change of the end's line length that Advance will make
  /// before the minimum element length is applied (the rate integral with the line length
  /// stops: + payout, − reel-in; a reel-in that Advance merges can exceed the payout element's
  /// own length, which `*l0` cannot show), 0 on failure.
  bool PreviewLength(int end, double t0, double t1, const model::State& state, double* l0,
                     std::string* why = nullptr, double* line_change = nullptr);

  /// The ends' own state (payout and reel-in counters, chains, reserves, saved codes, paid-out
  /// lengths), for an integrator that performs the events of a step before it knows whether
  /// the step is accepted (TSSS): Restore(Save()) undoes the Advance calls made in between.
  /// The model and the State are the caller's to restore. Save allocates.
  class Snapshot {
   public:
    Snapshot();
    Snapshot(const Snapshot&);
    Snapshot(Snapshot&&) noexcept;
    Snapshot& operator=(const Snapshot&);
    Snapshot& operator=(Snapshot&&) noexcept;
    ~Snapshot();

   private:
    friend class Payout;
    std::vector<End> ends_;
  };
  Snapshot Save() const;
  /// Back to `snapshot` (taken from this Payout, with the same ends: AddLiveEnd in between
  /// is not undone and makes Restore do nothing, returning false).
  bool Restore(const Snapshot& snapshot);

  /// Advances every end from time t0 to t1 (t1 ≥ t0): changes the payout elements'
  /// unstretched lengths in `state` and performs the events due at t1 on `model` and `state`
  /// (`state->time` is not changed). Fills `report` (cleared first). Without events only
  /// State::unstretched_lengths of the payout elements (status(i).payout_element) changed:
  /// the integrator passes them on (ForceModel::SetUnstretchedLength, mass Update). False
  /// with `*why` on a non-finite rate or mismatched sizes (nothing changed then).
  bool Advance(double t0, double t1, model::Model* model, model::State* state, PayoutReport* report,
               std::string* why = nullptr);

 private:
  Payout();
  bool Mitosis(int end, double t, model::Model* model, model::State* state, PayoutReport* report,
               std::string* why);
  bool LiveGrowth(int end, double t, model::Model* model, model::State* state, PayoutReport* report,
                  std::string* why);
  bool ReelIn(int end, double t, model::Model* model, model::State* state, PayoutReport* report,
              std::string* why);
  /// Advance of one end: its length, its events, its stop.
  bool AdvanceEnd(int end, double t0, double t1, model::Model* model, model::State* state,
                  PayoutReport* report, std::string* why);
  /// The mitoses or live growths due at t1 (or the one kReserveExhausted event).
  bool GrowthEvents(int end, double t1, model::Model* model, model::State* state,
                    PayoutReport* report, std::string* why);
  void ReportExhausted(int end, double t1, double l0, double ref, PayoutReport* report);
  void ReportStop(int end, double t1, bool at_floor, double floor, double requested,
                  PayoutReport* report) const;

  PayoutOptions options_;
  std::vector<End> ends_;
  std::unique_ptr<physics::UserModelEvaluator> evaluator_;
  std::vector<model::TimeFunction> time_functions_;  // copies of the TFUNs the ends use
  std::string sao_label_;
  int live_count_ = 0;
};

// ---------------------------------------------------------------------------------------------
// The topology operations, also usable on their own (tests, TSSS). Each checks its arguments
// and returns false with `*why` (nothing changed) when they do not fit.

/// Splits active element `element` (from its inner node to `payout_node`): `entering`
/// (inactive; joins `payout_node` and `new_node`) enters with unstretched length `entering_l0`
/// (0 < entering_l0 < l0), `element` keeps l0 − entering_l0; `payout_node` moves to the
/// division point (the material point on the chord, see the file comment: `payout_rate` (L/T)
/// and `payout_rate_change` (L/T²) are the rate at which `element`'s l0 grows at the payout
/// end), `new_node` takes payout_node's place, velocity and acceleration; tensions as
/// described in the file comment. Fixity is not changed.
bool SplitElement(const model::Model& model, model::ElementId element, model::NodeId payout_node,
                  model::ElementId entering, model::NodeId new_node, double entering_l0,
                  model::State* state, std::string* why = nullptr, double payout_rate = 0.0,
                  double payout_rate_change = 0.0);

/// The reverse: `element` (active, joining `inner_node` to `payout_node`) is merged into
/// `previous` (active, joining some node to `inner_node`): previous gets the sum of the
/// lengths, `inner_node` takes payout_node's position and velocity, `element` becomes
/// inactive. Fixity is not changed.
bool MergeElement(const model::Model& model, model::ElementId element, model::NodeId payout_node,
                  model::ElementId previous, model::NodeId inner_node, model::State* state,
                  std::string* why = nullptr);

/// Appends one node (copy of `payout_node`'s definition, codes 3) and one element (copy of
/// `element`'s definition) to `model`, and their entries to `state` (node at payout_node's
/// position and velocity, element inactive with l0 0). Returns their ids in `*node` and
/// `*new_element`. False when the model has slave nodes.
bool AppendNodeAndElement(model::Model* model, model::State* state, model::ElementId element,
                          model::NodeId payout_node, model::NodeId* node,
                          model::ElementId* new_element, std::string* why = nullptr);

}  // namespace seadyn::solve
