#pragma once
/// \file
/// VRR and VRS, the viscous relaxation methods of the static subanalyses (User's Manual
/// sections 3, 7.1.14, 9 and 10.3; Webster 1980, the manual's reference 9): R(λ, x) = 0 solved
/// as the steady state of the viscous system C ẋ = R(λ(t), x) in a pseudo-time t. SolveStatic
/// (static_solver.h) dispatches SOLU,VRR and SOLU,VRS here; the entry point without a trace is
/// declared there. doc/readings.md gives the algorithm, its adaptation and its messages.
///
/// Units are the deck's (L, F). Failure: status failed with "FAILURE IN VISCOUS RELAXATION
/// SOLUTION" after the messages that led to it; the state returned is, for VRR, the one with
/// the lowest residual norm at λ = 1, else the last accepted one, else the start (never a
/// NaN).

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
