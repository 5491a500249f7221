#pragma once
/// \file
/// The static subanalyses DEAD and LIVE (User's Manual sections 3, 7.1.14, 7.1.15, 9, 10.3):
/// SolveStatic runs the SAO's solution method (SOLU SOPTN) on its ForceModel and returns
/// the final State, the output frames and the reactions, with a Summary.
///
/// Methods here: MNR (modified Newton-Raphson, default), RFB (residual feedback), SLI
/// (straight linear increments). VRR and VRS are dispatched to SolveViscousRelaxation
/// (solve/viscous_relaxation.cc).
///
/// Load stepping (STEP): λ goes from 0 to 1 in JSTEPR steps of 1/JSTEPR; NSTUP = n > 1 divides
/// the first step into n substeps in the arithmetic progression 1, 2, ..., n (sizes
/// k·Δ/(n(n+1)/2)).
///
/// Output (OUTP, 7.1.10): a frame at the start (λ = 0, the start state), after every converged
/// (or completed) step at which λ ≥ λ_last_output + NIPR·(1/JSTEPR) (NIPR = 1: every step,
/// whatever its size; NIPR ≤ 0 or no OUTP: no intermediate frames), and at the end (the final
/// state, also on failure: the last good state).
///
/// MNR, exactly (the readings taken, README):
///  - Dummy tensions (TangentOptions::dummy_tensions): every tangent of the first load step
///    (with its NSTUP substeps and retries); the first step's converged state carries real
///    tension, so later steps use the actual tensions.
///  - Iteration on a step: δ = K̃⁻¹ R(λ, x), x += δ, with K̃ = K_T + DMU·D (TangentOptions)
///    factorised at the last tangent update. Constraints: the prescribed components are set at
///    the step's λ before iterating; limits are imposed as soon as an iterate crosses them
///    (the tangent is then re-formed), and released at convergence (then the step iterates
///    again), at most 2·(limit count) + 4 active-set passes per step.
///  - Convergence: RNORM ≤ |RERR| and DNORM ≤ |DERR| after an iteration (note 2):
///      RERR > 0: RNORM = sqrt(Σ R_i²/N)/T_max, N free components, T_max the largest element
///                tension (when no element is in tension: the largest |load| component, else 1);
///      RERR < 0: RNORM = sqrt(Σ R_i²/M), M = 3·NN every nodal component (the fixed ones
///                included in the count; the sum is over the free components);
///      DERR > 0: DNORM = sqrt(Σ Δ(Δq_i)²/N), the RMS of the iteration's correction δ (L). The
///                OCR'd formula divides the sum by a garbled copy of itself; the evident
///                reading is the plain RMS, the relative form being DERR < 0's;
///      DERR < 0: DNORM = sqrt(Σ Δ(Δq_i)² / Σ Δq_i²), Δq the step's accumulated increment.
///  - Numerical damping (DMU, SOLU word 3) decays with the residual, Levenberg-Marquardt
///    style: a tangent formed at the start of a step gets the full DMU, one re-formed later
///    DMU·min(RNORM/RNORM_start, d), d divided by 10 at every re-formation for slow progress
///    and reset to 1 after a residual increase; a factorisation that fails with the decayed
///    damping is silently retried with the full DMU before the ladder below. A damping the
///    ladder raised decays the same way (its full value being the silent retry): kept whole
///    for the step, the ladder's 0.001 slowed the towed body's final contraction from 0.27 to
///    0.86 per iteration (its lateral stiffness T/l is small). DMU shapes the iteration only (the
///    equilibrium R = 0 is the same); without the decay DMU·EA, far above the real tensions of a
///    stiff chain (EA 1.674e9 N, DMU 0.1), made MNR crawl at 0.2 % per iteration (the OrcaFlex
///    chain: LMITER on every retry; now 42 iterations, VRR's answer).
///  - A continued SAO (StaticContext::start_load_factor = λ0 > 0, REST): the steps after λ0,
///    the start frame at λ0, no first-step dummy tensions or NSTUP substeps.
///  - Tangent updates (NRUP = 100·a + s, default 205): a new K_T at the first step, then at the
///    start of every s-th step after the last update; within a step after a alternating-sign
///    trials (an iteration whose correction reverses the previous one: δ_k·δ_(k−1) < 0), after
///    a residual norm increase, after a limit change, and at every retried step.
///  - Step-length control (ours, not the manual's): an iteration's correction is scaled down
///    so that no node moves more than 0.5·l_min, l_min the shortest active element's
///    max(l0, current length); such an iteration re-forms the tangent and does not count as a
///    residual increase for the divergence test. A linear correction of many element lengths
///    is no Newton step (the tangent's small rotations become stretches): the hanging towed
///    body put into the full current in one step (first correction 14 element lengths) or
///    swinging back when it is removed went through states with every element slack (singular
///    even with DMU 0.1) and diverged. Converging iterations move far less and are unaffected.
///  - Extrapolation (PARMT, note 5): the first estimate of step s > 1 is x_(s−1) + PARMT·(x_(s−1)
///    − x_(s−2)) scaled by the step size ratio, on the free components.
///  - 1-D search (SRCHFC, note 4): SRCHFC > 0: when an alternating-sign trial is detected, the
///    correction is scaled by the factor α minimising |R| along δ, found by a secant search on
///    R(x + αδ)·δ starting from α = SRCHFC (at most 4 residual evaluations, α in [0.05, 1]);
///    SRCHFC = 0: no search (alternation still counted for NRUP); SRCHFC < 0: no alternating
///    estimate checks at all.
///  - Divergence on a step: a non-finite value, RNORM above 1e4·max(RNORM at the step's start,
///    |RERR|), four successive residual norm increases with RNORM above |RERR| (the manual's
///    "repeated increases"; the fluid loads' nonsymmetric derivative is not in K_T, so the
///    iteration can grow for a few iterations before it contracts), or LMITER iterations without
///    convergence: "LAST TWO RESIDUAL AND DISPLACEMENT NORMS R(i−1) D(i−1) R(i) D(i) KOUNT = i",
///    then the step is retried from the last converged state with half the step size
///    ("STEP SIZE REDUCED TO Δλ ON INCREMENT s RESIDUAL AND DISPLACEMENT NORMS R D": the
///    manual's two lines joined by a space, as every multi-line message)
///    and a new K_T; after KONVRT successive reductions the next failure aborts: "DIVERGENCE ON
///    STEP s AT λ" (λ the load factor the failed step aimed at).
///  - Step growth (JMPDT): after JMPDT successive converged steps at a reduced size the size is
///    doubled, never above the nominal 1/JSTEPR ("NEW STEP SIZE = Δλ"); JMPDT ≤ 0: no growth.
///  - Singular tangent (note 1): "EQUATION DECOMPOSITION FAILED ON ROW r (node n, direction D)",
///    then the factorisation is retried with DMU = 0.001 and then 0.1 (each value above the
///    current DMU; "NEW DAMPING = v" each), kept for the rest of the step; when every value
///    fails: "SINGULAR EQUATIONS WITH NUMERICAL DAMPING FACTOR OF v" and a step size reduction
///    as above.
///
/// RFB and SLI: one tangent and one linear solve per step, formed at the start of the step with
/// the dummy tensions as a floor in every step (they never iterate to equilibrium, so the state
/// after a step generally carries less than its dummy tensions: table 8-2's 100 RFB steps from
/// an unstressed horizontal line need them throughout) and the user's DMU (no ladder), RFB: K δ =
/// R(λ_new, x) (the previous step's residual fed back), SLI: K δ = R(λ_new, x) − R(λ_old, x_old)
/// (the load change only). A singular or indefinite tangent terminates the case (the EQUATION
/// DECOMPOSITION message, then for a negative pivot "ROW r OF STIFFNESS MATRIX HAS NEGATIVE
/// DIAGONAL TERM = v"). A free limited node crossing its limit inside a step divides it: "DIVIDED
/// STEP SIZES a b" (a the part of the step's Δλ that reaches the limit, b the rest, taken with the
/// limit imposed); releases are checked after each step. Status completed.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "seadyn/deck/sao_records.h"
#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/summary.h"

namespace seadyn::solve {

/// One output record of a static analysis.
struct Frame {
  double load_factor = 0.0;  ///< λ (also state.time)
  model::State state;
  std::vector<Reaction> reactions;
};

struct StaticResult {
  Summary summary;
  /// The final state (the last converged or completed one when the analysis failed; the start
  /// state when it failed before the first step).
  model::State state;
  std::vector<Frame> frames;        ///< start, OUTP intervals, end (the end frame is `state`)
  std::vector<Reaction> reactions;  ///< at the final state
};

/// The solution words of SOLU, STEP and OUTP for a static method, with their defaults.
struct StaticOptions {
  deck::SolutionMethod method = deck::SolutionMethod::kMnr;
  double dmu = 0.0;  ///< DMU (none when not given; VR methods pick their own default)
  bool dmu_given = false;
  double rerr = 0.001;
  double derr = 0.001;
  double dalpha = 0.0;  ///< DALPHA with its default for the method (1.0 for VR)
  double dbeta = 0.0;   ///< DBETA with its default for the method (1.0 for VR)
  double search_factor = 0.0;
  double parmt = 0.5;
  int jmpdt = 2;
  int lmiter = 200;
  int konvrt = 3;
  int kt_update_steps = 5;
  int kt_alternating_trials = 2;
  int steps = 1;             ///< JSTEPR
  int startup_substeps = 0;  ///< NSTUP
  int print_steps = 0;       ///< NIPR (0: start and end only)
  /// NUP (SOLU word 11, "update option flag (let default)"), our reading: NUP = n > 0 makes
  /// MNR correct each iteration for the drag's position derivative (left out of the symmetric
  /// K_T): n defect-correction sweeps δ ← K̃⁻¹(R − K_d δ), K_d = −∂(drag)/∂x
  /// (ForceModel::DragStiffnessProduct), with the factorised K̃; they converge when the
  /// spectral radius of K̃⁻¹K_d is below 1 (towed body of 8.1: about 0.27). 0: none (default).
  int nup = 0;

  static StaticOptions FromSao(const deck::Sao& sao);
};

/// RNORM of SOLU note 2 for the residual `r` (full vector) with the sign of `rerr` choosing
/// the form; `t_max` the largest element tension (see the file comment for its fallback,
/// `load_scale` the largest |load| used when t_max ≤ 0).
double ResidualNorm(const DofMap& dofs, const Eigen::VectorXd& r, double rerr, double t_max,
                    double load_scale);
/// DNORM of SOLU note 2: `correction` Δ(Δq) and `increment` Δq (full vectors), the sign of
/// `derr` choosing the form.
double DisplacementNorm(const DofMap& dofs, const Eigen::VectorXd& correction,
                        const Eigen::VectorXd& increment, double derr);

/// The output record schedule of OUTP note 1 for a static analysis.
class OutputSchedule {
 public:
  /// `print_steps` NIPR, `first_step` the nominal first step size 1/JSTEPR.
  OutputSchedule(int print_steps, double first_step);
  /// True when a frame is due at load factor λ after a step (and records it as the last).
  bool Due(double load_factor);
  /// Sets the load factor of the last frame (the start λ0 of a continued SAO; 0 otherwise).
  void set_last(double load_factor) { last_ = load_factor; }

 private:
  int print_steps_ = 0;
  double interval_ = 0.0;
  double last_ = 0.0;
};

/// Appends the frame at (λ, x) to `frames`: the state (ForceModel::MakeState) and the
/// reactions of the residual `r` at x.
void AppendFrame(ForceModel& problem, double load_factor, const Eigen::VectorXd& x,
                 const Eigen::VectorXd& r, std::vector<Frame>* frames);

/// Runs the DEAD or LIVE subanalysis `sao` from `state` (the start state; its tensions are the
/// dummy tensions of the first step). Never throws or aborts: a failure is a Summary with
/// status failed and the manual's message, and the last good state. Never a NaN in the result.
StaticResult SolveStatic(const model::Model& model, const deck::Sao& sao,
                         const StaticContext& context, model::State state);

/// VRR and VRS, implemented in src/solve/viscous_relaxation.cc (declared here so that
/// SolveStatic can dispatch to it). `problem` is set up for the SAO from its start state.
StaticResult SolveViscousRelaxation(ForceModel& problem, const StaticOptions& options);

}  // namespace seadyn::solve
