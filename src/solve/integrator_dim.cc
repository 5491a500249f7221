#include <cmath>
#include <limits>

#include "seadyn/solve/integrator.h"
#include "seadyn/solve/integrator_context.h"

namespace seadyn::solve {

namespace {

/// The manual's Direct Integration Method: a⁽ᵏ⁺¹⁾ = M⁻¹[F(x⁽ᵏ⁾, v⁽ᵏ⁾, t) − C_R v⁽ᵏ⁾] with
/// x⁽ᵏ⁾ = x̃ + βΔt² a⁽ᵏ⁾, v⁽ᵏ⁾ = ṽ + γΔt a⁽ᵏ⁾, until DNORM ≤ |DERR|. The Rayleigh K_T is the
/// tangent at the step's start.
class DimIntegrator final : public Integrator {
 public:
  void Prepare(const StepContext& context) override { a_new_.setZero(context.n); }
  TrialOutcome Try(const TrialStep& step, StepContext* context, StepReport* report,
                   TrialNorms* norms) override;

 private:
  Eigen::VectorXd a_new_;  // 3NN: the corrector's new accelerations
};

TrialOutcome DimIntegrator::Try(const TrialStep& step, StepContext* context, StepReport* report,
                                TrialNorms* norms) {
  StepContext& c = *context;
  if (c.options.stiffness_damping != 0.0 && !c.TangentAt(c.x0)) return TrialOutcome::kFailed;
  const double h = step.h;
  const double bh2 = c.options.beta * h * h, gh = c.options.gamma * h;
  const DofMap& dofs = c.problem->dofs();
  c.Predict(h);
  double prev = std::numeric_limits<double>::infinity();
  int increases = 0;
  norms->previous = 0.0;
  norms->last = 0.0;
  for (int it = 1;; ++it) {
    norms->kount = it;
    c.FromAccelerations(h);
    if (!c.Forces(step.t1, h, c.x, c.v, &c.f, true)) return TrialOutcome::kDiverged;
    c.ApplyMinv(c.f, &a_new_);
    ++report->iterations;
    // The component with the largest acceleration (signal a).
    int cmax = -1;
    double amax = 0.0;
    double dmax = 0.0;
    for (int q : dofs.free_components()) {
      if (std::abs(c.a[q]) > amax) {
        amax = std::abs(c.a[q]);
        cmax = q;
      }
      c.delta[q] = bh2 * (a_new_[q] - c.a[q]);
      dmax = std::max(dmax, std::abs(c.delta[q]));
    }
    for (int q : dofs.free_components()) c.a[q] = a_new_[q];
    for (int q : dofs.free_components()) c.x[q] = c.xt[q] + bh2 * c.a[q];
    const double dn = c.DNorm(c.delta);
    norms->previous = norms->last;
    norms->last = dn;
    if (!std::isfinite(dn)) return TrialOutcome::kDiverged;
    if (dn <= c.options.displacement_tolerance) {
      for (int q : dofs.free_components()) c.v[q] = c.vt[q] + gh * c.a[q];
      report->residual = dn;
      return TrialOutcome::kConverged;
    }
    // (a), read as a divergence signal only while DNORM is not decreasing: in a contracting
    // iteration the largest acceleration may still double after a poor predictor.
    if (it >= 2 && cmax >= 0 && amax > c.accel_floor && std::abs(a_new_[cmax]) > 2.0 * amax &&
        dn >= prev) {
      return TrialOutcome::kDiverged;
    }
    if (dn > kDivergeNorm || dmax > kDivergeIncrement) return TrialOutcome::kDiverged;  // (b), (d)
    increases = dn > prev ? increases + 1 : 0;
    if (increases >= kDivergeIncreases) return TrialOutcome::kDiverged;  // (c)
    prev = dn;
    if (it >= c.options.iteration_limit) return TrialOutcome::kDiverged;  // (e)
  }
}

}  // namespace

std::unique_ptr<Integrator> MakeDimIntegrator() { return std::make_unique<DimIntegrator>(); }

}  // namespace seadyn::solve
