#pragma once
/// \file
/// The time integrators of a DYN behind one interface: one trial step from the start state
/// held in a StepContext (solve/integrator_context.h). Stepper (solve/stepper.h) drives them:
/// it sets the step's start and prescribed motion, calls Try, and retries a diverged step
/// with a smaller Δt. One virtual call per trial step; no allocation in Try.

#include <memory>

#include "seadyn/solve/stepper.h"

namespace seadyn::solve {

struct StepContext;

/// Section 10.3 divergence thresholds: (b) DNORM, (d) the largest displacement increment (L).
inline constexpr double kDivergeNorm = 1e12;
inline constexpr double kDivergeIncrement = 1e10;
/// (c): this many successive DNORM increases.
inline constexpr int kDivergeIncreases = 3;
/// A remaining interval within this fraction of Δt is taken as a whole step.
inline constexpr double kWholeStep = 1e-9;

/// How a trial step ended: converged (the context holds the step's end state), diverged
/// (retry with a smaller step), failed (a factorisation or the tangent failed: stop).
enum class TrialOutcome { kConverged, kDiverged, kFailed };

/// The trial step: Δt (T), the end time t0 + Δt (T) and the current upper bound of Δt (T).
struct TrialStep {
  double h = 0.0;
  double t1 = 0.0;
  double dt_limit = 0.0;
};

/// The last two DNORMs of a trial step and its iteration count, for the section 10.3
/// messages.
struct TrialNorms {
  double previous = 0.0;
  double last = 0.0;
  int kount = 0;
};

class Integrator {
 public:
  virtual ~Integrator() = default;

  /// After the context's problem was (re)built: sizes the integrator's own scratch and, when
  /// it needs the effective tangent, its pattern and ordering. Allocates.
  virtual void Prepare(const StepContext& context) = 0;
  /// One trial step of `step.h` from the context's start (x0, v0, a0, visc_start) with the
  /// prescribed components already set at step.t1. On kConverged x, v, a, f and the element
  /// damping hold the step's end; `report->iterations` counts the iterations and
  /// `report->residual` is the last DNORM. On failure `context->why` says why.
  virtual TrialOutcome Try(const TrialStep& step, StepContext* context, StepReport* report,
                           TrialNorms* norms) = 0;
  /// Forgets a kept factorisation (after a failed or reduced step).
  virtual void Invalidate() {}
  /// The factor on the explicit (Gershgorin) DT estimate (StepContext::EstimateStep).
  virtual double estimate_factor() const { return 1.0; }
};

/// The integrator of `method` (one of the three below).
std::unique_ptr<Integrator> MakeIntegrator(DynamicMethod method);
/// DIM: the generalised Newmark equations with a fixed-point corrector and no stiffness
/// matrix, iterated to DNORM ≤ |DERR|.
std::unique_ptr<Integrator> MakeDimIntegrator();
/// The manual's RFB: one linear solve per step with K* refactorised every DTU.
std::unique_ptr<Integrator> MakeNewmarkRfbIntegrator();
/// Newmark iterated by Newton to DNORM ≤ |DERR| and RNORM ≤ |RERR|, K* at every step.
std::unique_ptr<Integrator> MakeNewmarkIteratedIntegrator();

}  // namespace seadyn::solve
