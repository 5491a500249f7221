#pragma once
/// \file
/// The time-domain integration of a DYN (User's Manual sections 3, 7.1.14, 7.1.17, 10.3):
/// `Stepper::Create` sets the problem up once, `Step` takes one time step (SolveDynamic,
/// solve/dynamics.h, drives it), `AdvanceTo` advances a State to a target time with inputs
/// that may change between calls (the live node). The integrators (DynamicMethod) are in
/// solve/integrator.h; doc/readings.md gives the equations of motion, the step control and
/// the readings taken.
///
/// Units are the deck's: L length, T time, F force. Failure is a StepReport (or, for Create, a
/// Summary) with status failed and the manual's section-10.3 messages; the State is then the
/// last good one (never a NaN). Step and AdvanceTo allocate nothing in the steady loop
/// (test/solve/dynamics_alloc_test.cc); the same start State, options and inputs give the same
/// numbers bit for bit.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/model/subanalysis.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/mass.h"
#include "seadyn/solve/payout.h"
#include "seadyn/solve/summary.h"

namespace seadyn::physics {
class UserModels;
}  // namespace seadyn::physics

namespace seadyn::solve {

/// The time-domain integrator.
enum class DynamicMethod {
  kDim,              ///< SOLU DIM (DYN default): predictor-corrector without stiffness matrix
  kNewmarkRfb,       ///< SOLU RFB: implicit Newmark, one linear solve per step
  kNewmarkIterated,  ///< ours: implicit Newmark iterated to DERR/RERR each step
};

/// "DIM", "RFB", "NEWMARK".
std::string_view ToString(DynamicMethod method);

/// The words of TIME and SOLU for a DYN, with their defaults (7.1.14, 7.1.17).
struct DynamicOptions {
  DynamicMethod method = DynamicMethod::kNewmarkIterated;
  /// DT (T): > 0 the step. ≤ 0: estimated internally and multiplied by `dt_scale` (DT = −A).
  double dt = 0.0;
  double dt_scale = 1.0;
  /// DTU (T): K* update interval of kNewmarkRfb; ≤ 0: DT (every step). `dtu_scale` > 0 with
  /// dtu ≤ 0: that many times the DT estimate (DTU = −B).
  double dtu = 0.0;
  double dtu_scale = 0.0;
  double t0 = 0.0;     ///< T (TIME word 4), the start time of a fresh run
  double tmax = 0.0;   ///< TMAX (T)
  double alpha = 0.0;  ///< ALPNEW (HHT α, −1/3 ≤ α ≤ 0)
  double beta = 0.25;  ///< BETNEW
  double gamma = 0.5;  ///< GAMNEW
  /// |DERR| (SOLU word 5): the bound of DNORM, in its form below (L for kRms).
  double displacement_tolerance = 0.001;
  /// DERR's sign in DYN: > 0 DNORM relative to the step's increment, < 0 the RMS (L).
  model::DisplacementNormForm displacement_norm = model::DisplacementNormForm::kRelativeToIncrement;
  /// |RERR| (SOLU word 4, kNewmarkIterated): the bound of RNORM in its form below.
  double residual_tolerance = 0.001;
  /// RERR's sign: > 0 RNORM / T_max, < 0 the RMS (F).
  model::ResidualNormForm residual_norm = model::ResidualNormForm::kRelativeToMaxTension;
  double mass_damping = 0.0;       ///< DALPHA (SOLU word 6, 1/T): Rayleigh damping α M
  double stiffness_damping = 0.0;  ///< DBETA (SOLU word 7, T): Rayleigh damping β K
  /// JMPDT (SOLU word 12): the step forced (< 0), never grown (0), or doubled after n good
  /// steps (n > 0, good_steps_before_growth).
  model::StepGrowth step_growth = model::StepGrowth::kAfterGoodSteps;
  int good_steps_before_growth = 2;
  int iteration_limit = 200;  ///< LMITER (SOLU word 13)
  int divergence_trials = 3;  ///< KONVRT (SOLU word 14): step reductions before a run stops
  MassOptions mass;           ///< lumped diagonal with added mass by default
  PayoutOptions payout;       ///< the PAYO ends' options (solve/payout.h)

  /// From a DYN subanalysis: SOLU DIM (default) → kDim, SOLU RFB → kNewmarkRfb, and SOLU RFB
  /// with LMITER (word 13) written and > 1 → kNewmarkIterated with that iteration limit (our
  /// extension: the manual's RFB never iterates, so the word is free there). TIME words as
  /// given; BETNEW not given: the method's default β (1/12 for DIM and RFB, the manual's;
  /// 1/4 for kNewmarkIterated). DALPHA/DBETA from SOLU words 6/7 (default 0).
  static DynamicOptions FromSubanalysis(const model::Subanalysis& sub);
  /// A copy with `m` and, when BETNEW was not given (`beta_given` false), the method's
  /// default β (1/12 DIM and RFB, 1/4 iterated).
  DynamicOptions WithMethod(DynamicMethod m) const;
  bool beta_given = false;  ///< TIME word 7 was written

  /// Checks ranges (0 < β ≤ 1/2, γ ≥ 1/2, −1/3 ≤ α ≤ 0, DT finite, LMITER ≥ 1, KONVRT ≥ 0,
  /// the tolerances positive and finite). False with `*why` e.g. "BETNEW must be in (0, 0.5],
  /// got 0".
  bool IsValid(std::string* why) const;
};

/// What SolveDynamic and the node pass besides the model, the subanalysis and the state.
struct DynamicContext {
  /// Where the setup errors no record names go besides the failed Summary (may be empty).
  SetupErrorSink setup_errors;
  /// The problem's user models (null: the model's own). Must outlive the run.
  const physics::UserModels* user_models = nullptr;
  /// The start State is a restart point of the same DYN run (REST continuation): keep its
  /// time, accelerations and State::step_control (time step, counters, output and save
  /// schedule) instead of starting afresh; INIT and IMPA are not applied again, TIME word 4 (T)
  /// is ignored. This is what makes a stopped-and-continued run identical bit for bit.
  bool continuation = false;
  /// Called after every accepted step with (time, TMAX) for progress reports; return false
  /// to stop the run early (status completed up to that time). May be empty.
  std::function<bool(double, double)> progress;
};

/// The inputs of the live stepper; they may change between AdvanceTo calls. Deck units and
/// axes (the node converts).
struct StepInputs {
  /// A moved node: its position, velocity and acceleration at the target time of the
  /// AdvanceTo call. The sub-steps in between follow the quintic Hermite curve from the
  /// node's State (x, v, a at the call's start) to these values. The node becomes
  /// prescribed in all three components (a new node in this list rebuilds the problem: one
  /// allocation, StepReport::rebuilt); a node that leaves the list keeps the constraint its
  /// State fixity gives.
  struct Motion {
    int node = 0;                                            ///< deck node number
    Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< L
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< L/T
    Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< L/T²
  };
  std::vector<Motion> moved;
  /// Per payout end in PAYOUT's order (solve/payout.h), L/T (+ payout, − reel-in); empty:
  /// the PAYO records' rates. Entries beyond the payout ends are ignored.
  std::vector<double> payout_rate;
  /// Replaces the CURR flow field when set: a uniform flow (L/T), scaled by the depth profile.
  std::optional<Eigen::Vector3d> uniform_flow;
  /// (depth below the highest fluid's surface (L), factor) pairs in increasing depth, linear
  /// in between, held beyond the ends; empty: factor 1 everywhere.
  std::vector<std::pair<double, double>> flow_depth_factor;
};

/// What one AdvanceTo (or Step) did.
struct StepReport {
  SolveStatus status = SolveStatus::kCompleted;  ///< kFailed: the state is the last good one
  /// The section 10.3 messages of this call in order (empty in a quiet steady step; building
  /// one allocates).
  std::vector<std::string> messages;
  int substeps = 0;               ///< accepted steps
  int iterations = 0;             ///< corrector (DIM) or Newton iterations, all steps
  int reductions = 0;             ///< time-step reductions
  double dt = 0.0;                ///< the last step's Δt (T)
  double residual = 0.0;          ///< DNORM of the last accepted step's last iteration
  double time = 0.0;              ///< time reached (T)
  bool topology_changed = false;  ///< payout mitosis or reel-in changed the model
  bool rebuilt = false;           ///< the problem was rebuilt (moved-node set or topology)
  bool failed() const { return status == SolveStatus::kFailed; }
};

class Stepper {
 public:
  /// Sets up a DYN from the subanalysis `sub` (built by model::BuildSubanalysis, or
  /// model::EmptySubanalysis(kDyn) for nothing but the model, the state's fixity and
  /// `options`) and `options` (DynamicOptions::FromSubanalysis(sub) for a deck run). Copies
  /// `model` and `sub` (the stepper owns them: payout grows its model). Applies INIT and IMPA
  /// unless context.continuation, computes the start accelerations when `*start` has none (or
  /// not a continuation), sets start->time = T and the step (estimated when DT ≤ 0) into
  /// start->step_control. Returns nullopt with `*failure` (status failed, the messages;
  /// "IMPROPERLY DEFINED DYNAMIC PROBLEM COMPONENT c HAS NO MASS" for a free component without
  /// mass) when the DYN cannot run.
  static std::optional<Stepper> Create(const model::Model& model, const model::Subanalysis& sub,
                                       const DynamicOptions& options, const DynamicContext& context,
                                       model::State* start, Summary* failure);

  Stepper(Stepper&&) noexcept;
  Stepper& operator=(Stepper&&) noexcept;
  ~Stepper();

  /// Advances `*state` (the state Create gave or the previous call left) to `t_end` in steps
  /// of at most the current Δt (the last one shortened to land on t_end; a step within
  /// 1e-9·Δt of it is taken whole). The inputs hold for the whole interval (moved nodes
  /// interpolated, see StepInputs). No allocation in the steady loop.
  StepReport AdvanceTo(double t_end, const StepInputs& inputs, model::State* state);

  /// One time step of the current Δt (its retries included), or of `max_dt` when smaller
  /// (> 0). The SAO's MOVE/SBUO/TFUN loads; no live inputs. Used by SolveDynamic.
  StepReport Step(model::State* state, double max_dt = 0.0);

  /// The model the state belongs to (grows with payout).
  const model::Model& model() const;
  const DynamicOptions& options() const;
  /// The nodal mass in use (F T²/L).
  const NodalMass& mass() const;
  /// The current nominal step Δt (T) and its upper bound.
  double time_step() const;
  double time_step_limit() const;
  /// The DT estimate of the method at `state` (T), before any DT = −A scaling.
  double EstimateTimeStep(const model::State& state);
  /// The reactions at `state` (a state this stepper produced): −(F − M a) at the constrained
  /// components (fixed, prescribed, held by a limit), the inertia of moved nodes included, per
  /// node with a constrained component, in node order (F). Allocates (output only).
  std::vector<Reaction> Reactions(const model::State& state);
  /// Kinetic energy ½vᵀMv (F L) at `state`, and the strain energy of the straight elements
  /// Σ l0·∫₀^ε T(e) de (F L, Simpson's rule on 32 intervals; exact for a linear law), for the
  /// energy checks of the tests.
  double KineticEnergy(const model::State& state) const;
  double ElasticEnergy(const model::State& state) const;

 private:
  struct Impl;
  explicit Stepper(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace seadyn::solve
