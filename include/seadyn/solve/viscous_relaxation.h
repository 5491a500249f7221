#pragma once
/// \file
/// VRR and VRS, the viscous relaxation methods of the static subanalyses (User's Manual
/// sections 3, 7.1.14, 9 and 10.3; Webster 1980, the manual's reference 9).
///
/// The static problem R(λ, x) = 0 is solved as the steady state of the first-order viscous
/// system C ẋ = R(λ(t), x) integrated in a pseudo-time t. SolveStatic (static_solver.h)
/// dispatches SOLU,VRR and SOLU,VRS here; the entry point without a trace is declared there.
///
/// The algorithm, exactly (README):
///  - Words (SOLU, 7.1.14): DMU (word 3) the initial damping μ, default 0.001 (section 9);
///    DALPHA (word 6) the integration parameter α in (0, 1], default 1; DBETA (word 7) the
///    initial pseudo-time step h > 0, default 1; RERR, DERR (words 4, 5); LMITER (word 13);
///    KONVRT (word 14). SEADYN's reader could not tell a blank word from 0, so DMU, DALPHA and
///    DBETA = 0 mean their defaults. STEP JSTEPR and NSTUP (words 2, 3), OUTP NIPR as for the
///    other static methods.
///  - Damping matrix: C = μ·D, D diagonal and node-isotropic: on each free component of node i
///    the largest of node i's free diagonal terms of the tangent K (the scaling of the MNR
///    numerical damping, TangentOptions::damping). D is re-formed with K at every step. A node
///    whose free diagonal terms are all ≤ 0 (no stiffness at all: every element at the node
///    slack) gets the mean of the other nodes' values (1 when no node has stiffness). So the
///    damping is a pseudo-tension μ·EA in the lateral directions of an unstressed line: this is
///    how VRR "automatically compensates for the lack of initial tension" (8.1 approach 3). D
///    rather than C = μK, because K is singular exactly when the method is needed (no tension,
///    no lateral stiffness), and rather than diag(K), whose lateral terms are zero there too.
///  - Integration: the generalised trapezoidal rule with α and h, linearised about the start of
///    the step (one tangent and one linear solve per step, a Rosenbrock step):
///        (K + C/(α h)) Δx = F + ((1 − α)/α)·C v,      v' = (Δx/h − (1 − α)·v)/α,
///    v the pseudo-velocity (zero at the start and after a restart), K = −∂R/∂x at the start of
///    the step; the tangent of the first step (every attempt at it) uses the dummy tensions of
///    the start State (TangentOptions::dummy_tensions), none after it. The constrained rows stay
///    the identity (Δx = 0 there). As C/h → 0 the step is the Newton-Raphson step with a new
///    tangent at every iteration (section 3).
///  - Forcing F: VRR uses the residual, F = R(λ_new, x) (fed back as in RFB). VRS uses the SLI
///    format: the equilibrium error is never fed back. F is the linearised residual R̃ carried
///    from step to step, R̃ ← F − K Δx (= C v' after the step), plus the load change
///    R(λ_new, x) − R(λ_old, x) (the prescribed MOVE components moved to λ_new in the first);
///    R̃ starts as R(0, x_start), so the first step is VRR's, and is re-set to the true
///    residual when a limit is imposed or released. VRS stops on the velocities alone and its
///    answer keeps SLI's linearisation error (falling with the number of load steps); its
///    Summary::residual reports it.
///  - Load steps: λ goes to 1 in JSTEPR steps, the first divided into NSTUP = n > 1 substeps in
///    the progression 1, 2, ..., n as for the other methods: one pseudo-time step each, no
///    iteration (the "numerically damped load steps similar to RFB" of section 3). The step that
///    reaches λ = 1 and every later one are the iterations at the full load.
///  - Convergence (at λ = 1, after a step), SOLU note 2: VRR when RNORM ≤ |RERR| and both
///    DNORM ≤ |DERR| and VNORM ≤ |DERR|, or when RNORM ≤ kVrVeryLowResidual·|RERR| alone
///    ("a very low value of the force residual", section 3); VRS when DNORM ≤ |DERR| and
///    VNORM ≤ |DERR|. RNORM is ResidualNorm (RERR's sign chooses its form), DNORM the RMS of the
///    step's Δx and VNORM the RMS of v' over the free components (the VR methods have no
///    relative form: DERR's sign is ignored).
///  - Limits: after every accepted step the limits a node crossed are imposed (the node is put
///    on it); at a converged state the imposed limits that the residual pulls off are released
///    and the iteration goes on. Each change clears the histories below; more than
///    2·(limit locations) + 4 changes stop the solution ("LIMIT CONDITIONS DID NOT SETTLE: n
///    CHANGES BY STEP s").
///  - Adaptation (sections 9 and 10.3). The checks of a step, in this order:
///     1. Every step, also the load steps: an element strain (l − l0)/l0 above
///        kVrExcessiveStrain → "EXCESSIVE STRAIN ON ELEMENT e ON STEP s, ε"; a damped matrix
///        that does not factorise (singular, not positive definite or not finite: "EQUATION
///        DECOMPOSITION FAILED ON ROW r (node n, direction D)"); a non-finite step, residual
///        (its message, e.g. a catenary failure) or norm. The step is rejected and retried with
///        more damping.
///     2. At λ = 1: VNORM > kVrVelocityGrowth × the previous accepted step's → "INCREASING
///        VELOCITY NORM ON STEP s NORM VALUES v1 v2 v3 v4 REPEAT STEP" (up to three previous
///        velocity norms and this one): rejected, more damping, the step repeated.
///     3. At λ = 1, VRR: the residual norm rose on two successive steps (the last two accepted
///        and this one) → "INCREASING RESIDUAL NORM ON STEP s LAST THREE RESIDUAL NORMS r1 r2
///        r3": rejected, more damping, the iteration restarted from the state with the lowest
///        residual norm so far, with zero velocity.
///     4. The step is accepted; at λ = 1, if the convergence test passes, done.
///     5. At λ = 1: SLOW CONVERGENCE, a progress report, once four velocity norms and three
///        residual norms have been gathered since the histories were last cleared, when the
///        newest residual norm is above kVrSlowFactor × the one two steps before (VRS: the
///        velocity norms) → "SLOW CONVERGENCE ON STEP s LAST FOUR VELOCITY NORMS v1 v2 v3 v4
///        LAST RESIDUAL NORMS r1 r2 r3"; then, when those three norms fall steadily (sluggish:
///        damping too large) the damping is divided by kVrDampingFactor ("NEW DAMPING = μ"),
///        otherwise the step size is multiplied by kVrStepFactor ("NEW STEP SIZE = h").
///    "More damping" is μ × kVrDampingFactor (μ < 1e-8 becomes 0.001, as SOLU note 1 does),
///    reported as "NEW DAMPING = μ". The histories (last four velocity norms, last three
///    residual norms at λ = 1) are cleared at the start, by a restart, by a SLOW CONVERGENCE
///    action and by a limit change; a repeated step keeps them.
///  - Failure: more than KONVRT rejections and restarts since the last progress (a new lowest
///    residual norm at λ = 1 for VRR, a new lowest velocity norm for VRS, an accepted load
///    step), or a damping above kVrMaxDamping → "FAILURE IN VISCOUS RELAXATION SOLUTION".
///    LMITER bounds the steps at λ = 1 (accepted or not; the JSTEPR − 1 load steps before them
///    are not counted): at the limit "VR ITERATION LIMIT n REACHED ON STEP s, RESIDUAL NORM r
///    VELOCITY NORM v", then the FAILURE message. The state returned on failure is, for VRR,
///    the one with the lowest residual norm at λ = 1, else (and for VRS) the last accepted one,
///    else the start. Never a NaN.
///  - Messages: "STEP s" counts the accepted steps plus one (a repeated or retried step keeps
///    its number). Numbers are printed as %.6g; a manual message of several lines is one string
///    with its lines joined by single spaces (as SolveStatic does).
///  - Summary: converged or failed; iterations = linear solves (every attempt, rejected ones
///    too); residual = the final RNORM (VRS too, for information). Frames: the start, each load
///    step below λ = 1 due by OUTP NIPR, the end. Velocities in the State are zero (the
///    pseudo-velocities are not physical).

#include <vector>

#include "seadyn/solve/force_model.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::solve {

/// Strain above which a VR step is rejected (10.3: "a strain larger than 1,000.0").
inline constexpr double kVrExcessiveStrain = 1000.0;
/// Default initial damping DMU of the VR methods (section 9: "The default value is 0.001").
inline constexpr double kVrDefaultDamping = 0.001;
/// Factor by which the damping is increased (divergence) or reduced (slow convergence).
inline constexpr double kVrDampingFactor = 10.0;
/// Factor by which the pseudo-time step is increased on slow convergence.
inline constexpr double kVrStepFactor = 2.0;
/// INCREASING VELOCITY NORM: a velocity norm above this multiple of the previous one.
inline constexpr double kVrVelocityGrowth = 2.0;
/// SLOW CONVERGENCE: the newest residual norm is above this fraction of the one two steps before.
inline constexpr double kVrSlowFactor = 0.1;
/// VRR converges on the residual alone below this fraction of |RERR|.
inline constexpr double kVrVeryLowResidual = 0.01;
/// Damping above which the VR solution is abandoned.
inline constexpr double kVrMaxDamping = 1e12;

/// What became of one VR iteration (one linear solve, or one attempt at it).
enum class VrEvent {
  kAccepted,          ///< the step was taken
  kConverged,         ///< the step was taken and the convergence test passed
  kVelocityIncrease,  ///< INCREASING VELOCITY NORM: rejected, step repeated with more damping
  kResidualIncrease,  ///< INCREASING RESIDUAL NORM: rejected, restart with more damping
  kExcessiveStrain,   ///< EXCESSIVE STRAIN: rejected, retried with more damping
  kSingular,          ///< the damped matrix did not factorise: retried with more damping
  kNotFinite,         ///< a non-finite step or residual: retried with more damping
};

/// One VR iteration, for tests and diagnostics.
struct VrIteration {
  int iteration = 0;               ///< 1-based count of linear solves (attempts)
  int step = 0;                    ///< the pseudo-time step number of the messages
  double load_factor = 0.0;        ///< λ of the step
  double damping = 0.0;            ///< μ used
  double step_size = 0.0;          ///< h used
  double residual_norm = 0.0;      ///< RNORM after the step (0 when not computed)
  double velocity_norm = 0.0;      ///< VNORM after the step (0 when not computed)
  double displacement_norm = 0.0;  ///< DNORM of the step (0 when not computed)
  VrEvent event = VrEvent::kAccepted;
};

/// The history of one VR run.
struct VrTrace {
  std::vector<VrIteration> iterations;
  int accepted_steps = 0;
  int full_load_steps = 0;       ///< attempts at λ = 1 (what LMITER bounds)
  double final_damping = 0.0;    ///< μ at the end
  double final_step_size = 0.0;  ///< h at the end

  int Count(VrEvent event) const;
};

/// SolveViscousRelaxation (static_solver.h) with its history in `trace` (may be null).
/// `problem` is set up for the SAO from its start state; `options.method` is kVrr or kVrs
/// (anything else is treated as VRR). Options out of range (DALPHA outside (0, 1], DBETA ≤ 0,
/// DMU < 0, LMITER < 1) give a failed Summary naming the SOLU word, e.g. "DEAD subanalysis,
/// SOLU record, word 6 (DALPHA): the VR integration parameter must be in (0, 1], found 1.5".
StaticResult SolveViscousRelaxation(ForceModel& problem, const StaticOptions& options,
                                    VrTrace* trace);

}  // namespace seadyn::solve
