#include <cmath>
#include <cstddef>
#include <vector>

#include "seadyn/solve/integrator_context.h"
#include "seadyn/solve/integrator_newmark.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::solve {

namespace {

/// The DT estimate of this unconditionally stable method: this multiple of DIM's.
constexpr double kImplicitEstimateFactor = 20.0;
/// An iteration that leaves more than this fraction of the residual norm has K* re-formed at
/// its end (doc/extensions.md, "The iterated Newmark"): of 0.5, 0.2, 0.1 and 0.05, 0.05 took
/// the fewest iterations on the OrcaFlex chain (WD0600 A1: 3.89, 3.48, 3.26 a step at 0.5,
/// 0.1, 0.05), and re-forming at every iteration cost 40 % more time on WD0050.
constexpr double kPoorContraction = 0.05;
/// The line search halves a correction at most this many times.
constexpr int kLineSearchCuts = 6;
/// Armijo's sufficient decrease: ‖r(λ)‖ ≤ (1 − kArmijo·λ)‖r(0)‖.
constexpr double kArmijo = 1e-4;

/// Newmark iterated to DNORM ≤ |DERR| and RNORM ≤ |RERR| by a damped semi-smooth Newton
/// method (doc/extensions.md): K* factorised at the step's start and re-formed at the present
/// iterate whenever a tension-only element went slack or taut since it was formed, or the last
/// iteration left more than kPoorContraction of the residual; each correction is halved until the
/// residual norm decreases (a backtracking line search). A step depends only on the State.
class NewmarkIteratedIntegrator final : public NewmarkIntegrator {
 public:
  TrialOutcome Try(const TrialStep& step, StepContext* context, StepReport* report,
                   TrialNorms* norms) override;
  double estimate_factor() const override { return kImplicitEstimateFactor; }

 private:
  /// The Euclidean norm of the dynamic residual on the free components (the merit function).
  static double Merit(const StepContext& c);
  /// Scales the last correction δ by `factor`: x, a and v follow (the line search).
  static void ScaleCorrection(double factor, double h, StepContext* context);
  /// The slack set of the last force evaluation (elements with no tension) into `slack_`;
  /// true when it differs from what `slack_` held.
  bool SlackSetChanged(const StepContext& context);
  /// Forces and dynamic residual at the present iterate; false when they are not computable.
  bool Evaluate(const TrialStep& step, StepContext* context);

  std::vector<char> slack_;  ///< the slack set of the iterate K* was formed at
};

TrialOutcome NewmarkIteratedIntegrator::Try(const TrialStep& step, StepContext* context,
                                            StepReport* report, TrialNorms* norms) {
  StepContext& c = *context;
  const DynamicOptions& o = c.options;
  const double h = step.h;
  TrialOutcome stop = TrialOutcome::kFailed;
  if (!Begin(h, step.t1, /*refactor=*/true, context, &stop)) return stop;
  SlackSetChanged(c);
  const DofMap& dofs = c.problem->dofs();
  norms->previous = 0.0;
  norms->last = 0.0;
  DynamicResidual(context);
  double merit = Merit(c);
  bool reform = false;
  int increases = 0;
  for (int it = 1;; ++it) {
    norms->kount = it;
    if (it > 1) {
      const double rn = ResidualNorm(dofs, c.rhs, o.residual_norm, c.problem->LastMaxTension(),
                                     c.problem->load_scale());
      if (norms->last <= o.displacement_tolerance && rn <= o.residual_tolerance) {
        report->residual = norms->last;
        return TrialOutcome::kConverged;
      }
      if (it > o.iteration_limit) return TrialOutcome::kDiverged;  // (e)
      // The tangent of the present active set (semi-smooth Newton), or of the present iterate
      // when the held one no longer contracts.
      if (SlackSetChanged(c) || reform) {
        if (!c.TangentAt(c.x) || !AssembleEffective(h, context)) return TrialOutcome::kDiverged;
      }
    }
    if (!solver_->Solve(c.rhs, &c.delta)) return TrialOutcome::kDiverged;
    ++report->iterations;
    const double dmax = Correct(h, context);
    if (!Evaluate(step, context)) return TrialOutcome::kDiverged;
    double trial = Merit(c);
    double lambda = 1.0;
    for (int cut = 0; cut < kLineSearchCuts && !(trial <= (1.0 - kArmijo * lambda) * merit);
         ++cut) {
      ScaleCorrection(0.5, h, context);
      lambda *= 0.5;
      if (!Evaluate(step, context)) return TrialOutcome::kDiverged;
      trial = Merit(c);
    }
    // A residual the line search could not reduce counts as an increase (c).
    increases = trial < merit ? 0 : increases + 1;
    reform = trial > kPoorContraction * merit;
    merit = trial;
    const double dn = c.DNorm(c.delta);
    norms->previous = norms->last;
    norms->last = dn;
    if (!std::isfinite(dn) || !std::isfinite(merit) || dn > kDivergeNorm ||
        dmax > kDivergeIncrement) {
      return TrialOutcome::kDiverged;  // (b), (d)
    }
    if (increases >= kDivergeIncreases) return TrialOutcome::kDiverged;  // (c)
  }
}

bool NewmarkIteratedIntegrator::Evaluate(const TrialStep& step, StepContext* context) {
  StepContext& c = *context;
  if (!c.Forces(step.t1, step.h, c.x, c.v, &c.f, true)) return false;
  DynamicResidual(context);
  return true;
}

double NewmarkIteratedIntegrator::Merit(const StepContext& c) {
  double s = 0.0;
  for (int q : c.problem->dofs().free_components()) s += c.rhs[q] * c.rhs[q];
  return std::sqrt(s);
}

void NewmarkIteratedIntegrator::ScaleCorrection(double factor, double h, StepContext* context) {
  StepContext& c = *context;
  const double bh2 = c.options.beta * h * h, gh = c.options.gamma * h;
  const double d = factor - 1.0;
  for (int q : c.problem->dofs().free_components()) {
    c.x[q] += d * c.delta[q];
    c.a[q] += d * c.delta[q] / bh2;
    c.v[q] += d * gh * c.delta[q] / bh2;
    c.delta[q] *= factor;
  }
}

bool NewmarkIteratedIntegrator::SlackSetChanged(const StepContext& context) {
  const std::vector<double>& t = context.problem->last_tensions();
  bool changed = slack_.size() != t.size();
  slack_.resize(t.size());
  for (std::size_t e = 0; e < t.size(); ++e) {
    const char s = t[e] <= 0.0 ? 1 : 0;
    if (slack_[e] != s) {
      slack_[e] = s;
      changed = true;
    }
  }
  return changed;
}

}  // namespace

std::unique_ptr<Integrator> MakeNewmarkIteratedIntegrator() {
  return std::make_unique<NewmarkIteratedIntegrator>();
}

}  // namespace seadyn::solve
