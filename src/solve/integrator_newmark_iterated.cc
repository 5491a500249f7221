#include <cmath>
#include <limits>

#include "seadyn/solve/integrator_context.h"
#include "seadyn/solve/integrator_newmark.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::solve {

namespace {

/// A correction that reduces DNORM by less than this factor is halved.
constexpr double kSlowNewton = 0.7;
/// The DT estimate of this unconditionally stable method: this multiple of DIM's.
constexpr double kImplicitEstimateFactor = 20.0;

/// Newmark iterated by Newton to DNORM ≤ |DERR| and RNORM ≤ |RERR|, K* refactorised at every
/// step's start (so that a step depends only on the State).
class NewmarkIteratedIntegrator final : public NewmarkIntegrator {
 public:
  TrialOutcome Try(const TrialStep& step, StepContext* context, StepReport* report,
                   TrialNorms* norms) override;
  double estimate_factor() const override { return kImplicitEstimateFactor; }

 private:
  /// Takes back half of the last correction.
  static void HalveCorrection(double h, StepContext* context);
};

TrialOutcome NewmarkIteratedIntegrator::Try(const TrialStep& step, StepContext* context,
                                            StepReport* report, TrialNorms* norms) {
  StepContext& c = *context;
  const DynamicOptions& o = c.options;
  const double h = step.h;
  TrialOutcome stop = TrialOutcome::kFailed;
  if (!Begin(h, step.t1, /*refactor=*/true, context, &stop)) return stop;
  const DofMap& dofs = c.problem->dofs();
  double prev = std::numeric_limits<double>::infinity();
  int increases = 0;
  norms->previous = 0.0;
  norms->last = 0.0;
  for (int it = 1;; ++it) {
    norms->kount = it;
    DynamicResidual(context);
    if (it > 1) {
      const double rn = ResidualNorm(dofs, c.rhs, o.residual_norm, c.problem->LastMaxTension(),
                                     c.problem->load_scale());
      if (norms->last <= o.displacement_tolerance && rn <= o.residual_tolerance) {
        report->residual = norms->last;
        return TrialOutcome::kConverged;
      }
      if (it > o.iteration_limit) return TrialOutcome::kDiverged;  // (e)
    }
    if (!solver_->Solve(c.rhs, &c.delta)) return TrialOutcome::kDiverged;
    ++report->iterations;
    const double dmax = Correct(h, context);
    double dn = c.DNorm(c.delta);
    if (it >= 2 && std::isfinite(dn) && dn > kSlowNewton * prev) {
      // A Newton iteration that hardly contracts (a tension-only element switching between
      // slack and taut, a dashpot switching off: a 2-cycle): take half the correction.
      HalveCorrection(h, context);
      dn *= 0.5;
    }
    norms->previous = norms->last;
    norms->last = dn;
    if (!std::isfinite(dn) || dn > kDivergeNorm || dmax > kDivergeIncrement) {
      return TrialOutcome::kDiverged;  // (b), (d)
    }
    increases = dn > prev ? increases + 1 : 0;
    if (increases >= kDivergeIncreases) return TrialOutcome::kDiverged;  // (c)
    prev = dn;
    if (!c.Forces(step.t1, h, c.x, c.v, &c.f, true)) return TrialOutcome::kDiverged;
  }
}

void NewmarkIteratedIntegrator::HalveCorrection(double h, StepContext* context) {
  StepContext& c = *context;
  const double bh2 = c.options.beta * h * h, gh = c.options.gamma * h;
  for (int q : c.problem->dofs().free_components()) {
    c.x[q] -= 0.5 * c.delta[q];
    c.a[q] -= 0.5 * c.delta[q] / bh2;
    c.v[q] -= 0.5 * gh * c.delta[q] / bh2;
  }
}

}  // namespace

std::unique_ptr<Integrator> MakeNewmarkIteratedIntegrator() {
  return std::make_unique<NewmarkIteratedIntegrator>();
}

}  // namespace seadyn::solve
