#include <cmath>
#include <limits>

#include "seadyn/solve/integrator_context.h"
#include "seadyn/solve/integrator_newmark.h"

namespace seadyn::solve {

namespace {

/// The manual's RFB: one linear solve per step with the effective tangent, refactorised every
/// DTU (and when Δt changes); the dynamic residual left is fed back at the next step.
class NewmarkRfbIntegrator final : public NewmarkIntegrator {
 public:
  TrialOutcome Try(const TrialStep& step, StepContext* context, StepReport* report,
                   TrialNorms* norms) override;

 private:
  double next_update_ = -std::numeric_limits<double>::infinity();  ///< the next K* update (T)
};

TrialOutcome NewmarkRfbIntegrator::Try(const TrialStep& step, StepContext* context,
                                       StepReport* report, TrialNorms* norms) {
  StepContext& c = *context;
  const DynamicOptions& o = c.options;
  const double h = step.h;
  const bool refactor = !factorized_ || factor_h_ != h || step.t1 >= next_update_;
  TrialOutcome stop = TrialOutcome::kFailed;
  if (!Begin(h, step.t1, refactor, context, &stop)) return stop;
  if (refactor) {
    double dtu = o.dtu > 0.0 ? o.dtu : h;
    if (o.dtu <= 0.0 && o.dtu_scale > 0.0) dtu = o.dtu_scale * step.dt_limit;
    next_update_ = step.t1 + dtu - kWholeStep * h;
  }
  norms->previous = 0.0;
  norms->last = 0.0;
  norms->kount = 1;
  DynamicResidual(context);
  if (!solver_->Solve(c.rhs, &c.delta)) return TrialOutcome::kDiverged;
  ++report->iterations;
  const double dmax = Correct(h, context);
  const double dn = c.DNorm(c.delta);
  norms->previous = norms->last;
  norms->last = dn;
  if (!std::isfinite(dn) || dn > kDivergeNorm || dmax > kDivergeIncrement) {
    return TrialOutcome::kDiverged;  // (b), (d)
  }
  report->residual = dn;
  // The forces at the new state: the next step's f_prev (HHT) and the tensions.
  if (!c.Forces(step.t1, h, c.x, c.v, &c.f, true)) return TrialOutcome::kDiverged;
  return TrialOutcome::kConverged;
}

}  // namespace

std::unique_ptr<Integrator> MakeNewmarkRfbIntegrator() {
  return std::make_unique<NewmarkRfbIntegrator>();
}

}  // namespace seadyn::solve
