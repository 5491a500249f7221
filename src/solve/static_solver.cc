#include "seadyn/solve/static_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "seadyn/common/format.h"
#include "seadyn/solve/heading_load_tangent.h"
#include "seadyn/solve/sparse_solver.h"

namespace seadyn::solve {

namespace {

using model::SolutionMethod;

/// Numbers in messages: up to 6 significant digits ("0.05", "1.23457e+06").
std::string Real(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
std::string Num(int n) { return std::to_string(n); }

/// The damping ladder of SOLU note 1: on a singular tangent DMU becomes 0.001, then 0.1.
constexpr double kDampingLadder[] = {0.001, 0.1};
/// Divergence: RNORM above this multiple of its value at the start of the step.
constexpr double kDivergenceGrowth = 1e4;
/// Divergence: this many successive residual norm increases (above |RERR|).
constexpr int kRepeatedIncreases = 4;
/// Stagnation: a new K_T after this many successive iterations that reduce RNORM by less than
/// kSlowRatio (an iteration with an old tangent that hardly helps).
constexpr int kSlowIterations = 3;
constexpr double kSlowRatio = 0.7;
/// MNR step-length control: an iteration moves no node by more than this fraction of the
/// shortest element length (the larger of its unstretched and current lengths) (the correction is
/// scaled down, its direction kept). A linear correction far larger than an element is no Newton
/// step: the tangent's infinitesimal rotations become stretches, e.g. a hanging line put into a
/// full current (the towed body of 8.1, first correction 14 element lengths) or swinging back when
/// it is removed. Converging iterations move far less and are unaffected.
constexpr double kMaxMove = 0.5;
/// SLI/RFB: the most divisions of one step by limit crossings.
constexpr int kMaxDivisions = 10;

bool Finite(const Eigen::VectorXd& v) { return v.allFinite(); }

/// Zeroes the constrained entries of `r` into `rhs` (the right-hand side of K δ = r).
void FreeOnly(const DofMap& dofs, const Eigen::VectorXd& r, Eigen::VectorXd* rhs) {
  rhs->setZero();
  for (int c : dofs.free_components()) (*rhs)[c] = r[c];
}

double FreeDot(const DofMap& dofs, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double s = 0.0;
  for (int c : dofs.free_components()) s += a[c] * b[c];
  return s;
}

/// The step schedule: λ breakpoints of the NSTUP substeps of the first step, then the
/// current (possibly reduced) step size.
class StepSchedule {
 public:
  StepSchedule(int steps, int startup) {
    nominal_ = 1.0 / std::max(steps, 1);
    size_ = nominal_;
    if (startup > 1) {
      const double total = 0.5 * startup * (startup + 1);
      double acc = 0.0;
      for (int k = 1; k <= startup; ++k) {
        acc += k * nominal_ / total;
        breaks_.push_back(k == startup ? nominal_ : acc);
      }
    }
  }
  /// The target of the next step from λ.
  double Next(double lambda) const {
    double target = lambda + size_;
    for (double b : breaks_) {
      if (b > lambda + 1e-12 * nominal_) {
        target = std::min(target, b);
        break;
      }
    }
    if (target > 1.0 - 1e-9 * size_) target = 1.0;
    return target;
  }
  double nominal() const { return nominal_; }
  double size() const { return size_; }
  void set_size(double s) { size_ = s; }
  /// True while λ_target is within the first step (its substeps included).
  bool InFirstStep(double target) const { return target <= nominal_ * (1.0 + 1e-9); }

 private:
  double nominal_ = 1.0;
  double size_ = 1.0;
  std::vector<double> breaks_;
};

}  // namespace

// ---------------------------------------------------------------------------------------------

std::string_view ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged:
      return "converged";
    case SolveStatus::kCompleted:
      return "completed";
    case SolveStatus::kFailed:
      break;
  }
  return "failed";
}

StaticOptions StaticOptions::FromSubanalysis(const model::Subanalysis& sub) {
  StaticOptions o;
  o.method = sub.method;
  const model::SolutionControl& s = sub.solution;
  // DALPHA and DBETA not given: 1.0 for the viscous relaxation methods (their integration
  // parameter and initial pseudo-time step), 0 otherwise.
  const double vr_default =
      o.method == SolutionMethod::kVrs || o.method == SolutionMethod::kVrr ? 1.0 : 0.0;
  o.dalpha = s.dalpha.value_or(vr_default);
  o.dbeta = s.dbeta.value_or(vr_default);
  if (s.given) {
    if (s.numerical_damping) {
      o.numerical_damping = *s.numerical_damping;
      o.numerical_damping_given = true;
    }
    o.residual_tolerance = s.residual_tolerance;
    o.residual_norm = s.residual_norm;
    o.displacement_tolerance = s.displacement_tolerance;
    o.displacement_norm = s.displacement_norm;
    o.search_factor = s.search_factor;
    o.extrapolation = s.parmt;
    o.step_growth = s.step_growth;
    o.good_steps_before_growth = s.good_steps_before_growth;
    o.iteration_limit = s.iteration_limit;
    o.divergence_trials = s.divergence_trials;
    o.kt_update_steps = s.kt_update_steps;
    o.kt_alternating_trials = s.kt_alternating_trials;
    o.drag_corrections = std::max(s.nup, 0);
  }
  o.steps = std::max(sub.steps.steps, 1);
  o.startup_substeps = sub.steps.startup_substeps;
  o.print_steps = sub.output.print_steps;
  if (sub.type == model::SaoType::kLive) {
    o.heading_increment = sub.steps.heading_increment;
    o.heading_total = sub.steps.heading_total;
    o.heading_output_interval = sub.output.interval;
  }
  return o;
}

bool StaticOptions::IsValid(std::string* why) const {
  const auto fail = [why](std::string text) {
    if (why != nullptr) *why = std::move(text);
    return false;
  };
  if (!(std::isfinite(residual_tolerance) && residual_tolerance >= 0.0)) {
    return fail("RERR must be a finite number, got " + common::FormatG(residual_tolerance));
  }
  if (!(std::isfinite(displacement_tolerance) && displacement_tolerance >= 0.0)) {
    return fail("DERR must be a finite number, got " + common::FormatG(displacement_tolerance));
  }
  if (iteration_limit < 1) {
    return fail("LMITER must be at least 1, got " + std::to_string(iteration_limit));
  }
  if (divergence_trials < 0) {
    return fail("KONVRT must be 0 or more, got " + std::to_string(divergence_trials));
  }
  if (steps < 1) return fail("JSTEPR must be at least 1, got " + std::to_string(steps));
  return true;
}

double ResidualNorm(const DofMap& dofs, const Eigen::VectorXd& r, ResidualNormForm form,
                    double t_max, double load_scale) {
  double sum = 0.0;
  for (int c : dofs.free_components()) sum += r[c] * r[c];
  if (form == ResidualNormForm::kRelativeToMaxTension) {
    const int n = dofs.free_count();
    if (n == 0) return 0.0;
    const double t = t_max > 0.0 ? t_max : (load_scale > 0.0 ? load_scale : 1.0);
    return std::sqrt(sum / n) / t;
  }
  const int m = dofs.component_count();
  return m == 0 ? 0.0 : std::sqrt(sum / m);
}

double DisplacementNorm(const DofMap& dofs, const Eigen::VectorXd& correction,
                        const Eigen::VectorXd& increment, DisplacementNormForm form) {
  double sc = 0.0;
  for (int c : dofs.free_components()) sc += correction[c] * correction[c];
  if (form == DisplacementNormForm::kRms) {
    const int n = dofs.free_count();
    return n == 0 ? 0.0 : std::sqrt(sc / n);
  }
  if (sc == 0.0) return 0.0;
  double si = 0.0;
  for (int c : dofs.free_components()) si += increment[c] * increment[c];
  if (si == 0.0) return std::numeric_limits<double>::infinity();
  return std::sqrt(sc / si);
}

OutputSchedule::OutputSchedule(int print_steps, double first_step)
    : print_steps_(print_steps), interval_(print_steps * first_step) {}

bool OutputSchedule::Due(double load_factor) {
  if (print_steps_ <= 0) return false;
  if (print_steps_ == 1 || load_factor >= last_ + interval_ * (1.0 - 1e-9)) {
    last_ = load_factor;
    return true;
  }
  return false;
}

void AppendFrame(ForceModel& problem, double load_factor, const Eigen::VectorXd& x,
                 const Eigen::VectorXd& r, std::vector<Frame>* frames) {
  Frame f;
  f.load_factor = load_factor;
  f.state = problem.MakeState(load_factor, x);
  f.reactions = problem.Reactions(r);
  if (problem.heading_sweep()) f.heading = problem.surface_loads().headings();
  frames->push_back(std::move(f));
}

// ---------------------------------------------------------------------------------------------
// The methods

namespace {

class StaticRun {
 public:
  StaticRun(ForceModel& problem, const StaticOptions& options)
      : p_(problem),
        o_(options),
        schedule_(options.steps, options.startup_substeps),
        output_(options.print_steps, schedule_.nominal()) {
    const int nc = p_.component_count();
    x_ = p_.start_positions();
    x_old_ = x_;
    x_prev_ = x_;
    r_.resize(nc);
    rhs_.resize(nc);
    delta_.resize(nc);
    prev_delta_.resize(nc);
    trial_.resize(nc);
    r_trial_.resize(nc);
    increment_.resize(nc);
    SparseMatrix k = p_.MakeTangentMatrix();  // (a copy of the pattern; swapped, not copied)
    k_.swap(k);
    solver_.Analyze(k_);
    heading_tangent_.Setup(p_);
  }

  StaticResult Run() {
    std::string why;
    const double lambda0 = p_.start_load_factor();
    output_.set_last(lambda0);
    if (!p_.Residual(lambda0, x_, &r_, &why)) return FailAtStart(why);
    AppendFrame(p_, lambda0, x_, r_, &result_.frames);
    switch (o_.method) {
      case SolutionMethod::kMnr:
        Mnr();
        if (converged_ && o_.heading_increment != 0.0) Sweep();
        break;
      case SolutionMethod::kRfb:
      case SolutionMethod::kSli:
        Linear(o_.method == SolutionMethod::kRfb);
        break;
      default:
        Message(p_.label() + ": method " + std::string(common::Keyword(o_.method)) +
                " is not a static method of this solver");
        failed_ = true;
        break;
    }
    return Finish();
  }

 private:
  void Message(std::string m) { result_.summary.messages.push_back(std::move(m)); }

  StaticResult FailAtStart(const std::string& why) {
    Message(why);
    result_.summary.status = SolveStatus::kFailed;
    result_.state = p_.MakeState(p_.start_load_factor(), p_.start_positions());
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(p_.component_count());
    result_.reactions = p_.Reactions(zero);
    result_.frames.clear();
    Frame f;
    f.load_factor = result_.state.time;
    f.state = result_.state;
    f.reactions = result_.reactions;
    result_.frames.push_back(std::move(f));
    return std::move(result_);
  }

  double Rnorm(const Eigen::VectorXd& r) {
    return ResidualNorm(p_.dofs(), r, o_.residual_norm, p_.LastMaxTension(), p_.load_scale());
  }

  /// Forms and factorises the tangent at (λ, x). MNR: with the damping ladder. Returns false
  /// (messages written) when no factorisation succeeded.
  bool FormTangent(double lambda, const Eigen::VectorXd& x, bool dummy, bool ladder,
                   double damping_scale = 1.0) {
    if (!FactorTangent(lambda, x, dummy, ladder, damping_scale)) return false;
    // The ships' heading-dependent loads (their non-symmetric derivative) by Woodbury.
    if (heading_tangent_.active() && !heading_tangent_.Prepare(p_, solver_, lambda, x)) {
      Message("the tangent of the ships' heading-dependent loads is not finite");
    }
    return true;
  }

  bool FactorTangent(double lambda, const Eigen::VectorXd& x, bool dummy, bool ladder,
                     double damping_scale) {
    std::string why;
    TangentOptions to;
    to.dummy_tensions = dummy;
    to.damping = damping_ * damping_scale;
    if (!p_.Tangent(lambda, x, to, &k_, &why)) {
      Message(why);
      return false;
    }
    ++factorizations_;
    FactorResult f = solver_.Factorize(k_);
    if (f.ok()) return true;
    if (damping_scale < 1.0 && damping_ > 0.0) {
      // The decayed damping (MnrStep) was too little: silently back to the full DMU first.
      to.damping = damping_;
      if (!p_.Tangent(lambda, x, to, &k_, &why)) {
        Message(why);
        return false;
      }
      ++factorizations_;
      f = solver_.Factorize(k_);
      if (f.ok()) return true;
    }
    Message(DecompositionFailedMessage(f.component));
    if (const std::string note = p_.rigid_bodies().FreeMotionNote(f.component); !note.empty()) {
      Message(note);
    }
    if (!ladder) {
      if (f.status == FactorStatus::kNegativePivot) {
        Message(NegativeDiagonalMessage(f.component, f.pivot));
      }
      return false;
    }
    for (double v : kDampingLadder) {
      if (v <= damping_) continue;
      damping_ = v;
      Message("NEW DAMPING = " + Real(v));
      to.damping = damping_;
      if (!p_.Tangent(lambda, x, to, &k_, &why)) {
        Message(why);
        return false;
      }
      ++factorizations_;
      f = solver_.Factorize(k_);
      if (f.ok()) return true;
    }
    Message("SINGULAR EQUATIONS WITH NUMERICAL DAMPING FACTOR OF " + Real(damping_));
    return false;
  }

  // ------------------------------------------------------------------------------------------
  // MNR

  enum class StepOutcome { kConverged, kDiverged, kFatal };

  /// One MNR step attempt from the converged (λ_old, x_old_) to λ_new.
  StepOutcome MnrStep(double lambda_new, bool first, bool fresh_tangent, double extrapolation) {
    std::string why;
    const DofMap* dofs = &p_.dofs();
    x_ = x_old_;
    if (extrapolation != 0.0) {
      for (int c : dofs->free_components()) x_[c] += extrapolation * (x_old_[c] - x_prev_[c]);
    }
    p_.ApplyPrescribed(lambda_new, &x_);
    bool need_tangent = fresh_tangent || !solver_.factorized();
    if (p_.ImposeLimits(&x_).any()) need_tangent = true;
    if (!p_.Residual(lambda_new, x_, &r_, &why)) {
      Message(why);
      last_r_ = last_d_ = std::numeric_limits<double>::infinity();
      return StepOutcome::kDiverged;
    }
    double rnorm = Rnorm(r_);
    const double rnorm_start = rnorm;
    double dnorm = 0.0;
    double prev_rnorm = rnorm;
    double prev_dnorm = 0.0;
    int kount = 0;
    int alternations = 0;
    int increases = 0;
    int slow = 0;
    int active_passes = 0;
    const int max_passes = 2 * std::max(p_.imposed_limit_count(), 1) + 4 +
                           2 * static_cast<int>(p_.model().limit_locations.size());
    bool have_prev = false;
    double decay = 1.0;  // the damping's decay factor (see below)
    for (;;) {
      if (need_tangent) {
        // Numerical damping decays with the residual (Levenberg-Marquardt style): the full DMU
        // at the step's start, DMU·RNORM/RNORM_start for a tangent re-formed later, so that a
        // damped start still converges fast near equilibrium (DMU only shapes the iteration,
        // not the equilibrium). Without this a DMU·EA pseudo-tension far above the real
        // tensions (stiff chain, DMU 0.1) makes MNR crawl (0.2 % per iteration).
        // Also divided by 10 whenever the tangent is re-formed for slow progress, back to 1
        // after a residual increase.
        // Only the user's DMU decays: a damping the ladder raised (a singular tangent, a retried
        // step) is what the structure needs, and stays.
        const double scale =
            std::min(decay, rnorm_start > 0.0 ? std::clamp(rnorm / rnorm_start, 0.0, 1.0) : 1.0);
        if (!FormTangent(lambda_new, x_, first, /*ladder=*/true, scale)) {
          last_r_ = rnorm;
          last_d_ = dnorm;
          return StepOutcome::kDiverged;
        }
        need_tangent = false;
        steps_since_tangent_ = 0;
        have_prev = false;
        alternations = 0;
        slow = 0;
      }
      dofs = &p_.dofs();
      FreeOnly(*dofs, r_, &rhs_);
      if (!solver_.Solve(rhs_, &delta_)) {
        Message("the solution of the tangent equations is not finite");
        last_r_ = rnorm;
        last_d_ = std::numeric_limits<double>::infinity();
        return StepOutcome::kDiverged;
      }
      heading_tangent_.Apply(&delta_);
      // NUP > 0: defect correction for the drag's position derivative (StaticOptions::nup).
      for (int sweep = 0; sweep < o_.drag_corrections; ++sweep) {
        p_.DragStiffnessProduct(delta_, &trial_);
        for (int c : dofs->free_components()) trial_[c] = r_[c] - trial_[c];
        FreeOnly(*dofs, trial_, &rhs_);
        if (!solver_.Solve(rhs_, &delta_)) {
          Message("the solution of the tangent equations is not finite");
          last_r_ = rnorm;
          last_d_ = std::numeric_limits<double>::infinity();
          return StepOutcome::kDiverged;
        }
        heading_tangent_.Apply(&delta_);
      }
      double alpha = 1.0;
      if (o_.search_factor >= 0.0 && have_prev && FreeDot(*dofs, delta_, prev_delta_) < 0.0) {
        ++alternations;
        if (o_.search_factor > 0.0) alpha = LineSearch(lambda_new, *dofs);
      }
      // Step-length control: no node moves more than MoveCap in one iteration (see
      // kMaxMove); such an iteration re-forms the tangent and is no sign of divergence.
      const double largest = alpha * LargestNodeMove(delta_);
      const double cap = MoveCap(x_);
      const bool capped = largest > cap;
      if (capped) alpha *= cap / largest;
      for (int c : dofs->free_components()) {
        delta_[c] *= alpha;
        x_[c] += delta_[c];
      }
      prev_delta_ = delta_;
      have_prev = true;
      bool limit_change = p_.ImposeLimits(&x_).any();
      ++kount;
      ++iterations_;
      prev_rnorm = rnorm;
      prev_dnorm = dnorm;
      if (!p_.Residual(lambda_new, x_, &r_, &why)) {
        Message(why);
        last_r_ = last_d_ = std::numeric_limits<double>::infinity();
        return StepOutcome::kDiverged;
      }
      dofs = &p_.dofs();
      for (int c = 0; c < x_.size(); ++c) increment_[c] = x_[c] - x_old_[c];
      rnorm = Rnorm(r_);
      dnorm = DisplacementNorm(*dofs, delta_, increment_, o_.displacement_norm);
      residual_ = rnorm;
      if (!std::isfinite(rnorm) || !std::isfinite(dnorm) || !Finite(x_)) {
        NormMessage(prev_rnorm, prev_dnorm, rnorm, dnorm, kount);
        last_r_ = rnorm;
        last_d_ = dnorm;
        return StepOutcome::kDiverged;
      }
      if (limit_change) {
        need_tangent = true;
        if (++active_passes > max_passes) limit_change = false;  // accept: chattering limit
      }
      if (!limit_change && rnorm <= o_.residual_tolerance && dnorm <= o_.displacement_tolerance) {
        const LimitChange rel = p_.ReleaseLimits(r_);
        if (!rel.any() || ++active_passes > max_passes) {
          last_r_ = rnorm;
          last_d_ = dnorm;
          return StepOutcome::kConverged;
        }
        need_tangent = true;
        dofs = &p_.dofs();
        rnorm = Rnorm(r_);
        continue;
      }
      // Divergence tests. An increase of RNORM while it is within |RERR| is no sign of
      // divergence (the iteration is then only finishing DNORM; modified Newton with the
      // nonsymmetric fluid loads left out of K_T can grow transiently before it contracts).
      if (capped) need_tangent = true;
      if (rnorm > prev_rnorm) {
        need_tangent = true;  // a new K_T after an increase
        decay = 1.0;
        if (rnorm > o_.residual_tolerance && !capped) ++increases;
      } else {
        increases = 0;
      }
      if (rnorm > kDivergenceGrowth * std::max(rnorm_start, o_.residual_tolerance) ||
          increases >= kRepeatedIncreases || kount >= o_.iteration_limit) {
        NormMessage(prev_rnorm, prev_dnorm, rnorm, dnorm, kount);
        last_r_ = rnorm;
        last_d_ = dnorm;
        return StepOutcome::kDiverged;
      }
      if (o_.kt_alternating_trials > 0 && alternations >= o_.kt_alternating_trials) {
        need_tangent = true;
      }
      if (rnorm > kSlowRatio * prev_rnorm) {
        if (++slow >= kSlowIterations) {
          need_tangent = true;
          if (rnorm <= prev_rnorm) decay *= 0.1;
        }
      } else {
        slow = 0;
      }
    }
  }

  /// SRCHFC 1-D search along delta_ from x_: the factor minimising |R| along δ, by the secant
  /// method on g(α) = −R(x + αδ)·δ from α0 = 0 and α1 = SRCHFC; at most 4 residual
  /// evaluations; α in [0.05, 1]. Falls back to 1 when the search fails.
  double LineSearch(double lambda, const DofMap& dofs) {
    double a0 = 0.0;
    double g0 = -FreeDot(dofs, r_, delta_);
    double a1 = std::clamp(o_.search_factor, 0.05, 1.0);
    double best = 1.0;
    for (int it = 0; it < 4; ++it) {
      trial_ = x_;
      for (int c : dofs.free_components()) trial_[c] += a1 * delta_[c];
      if (!p_.Residual(lambda, trial_, &r_trial_, nullptr)) break;
      const double g1 = -FreeDot(dofs, r_trial_, delta_);
      best = a1;
      if (g1 == g0) break;
      const double a2 = std::clamp(a1 - g1 * (a1 - a0) / (g1 - g0), 0.05, 1.0);
      if (std::abs(a2 - a1) < 1e-3) {
        best = a2;
        break;
      }
      a0 = a1;
      g0 = g1;
      a1 = a2;
      best = a1;
    }
    return best;
  }

  /// The step-length cap of kMaxMove at x: kMaxMove·min over the active elements of
  /// max(l0, current length) (L); infinite with no element of positive length.
  double MoveCap(const Eigen::VectorXd& x) const {
    double cap = std::numeric_limits<double>::infinity();
    const model::Model& m = p_.model();
    for (int e = 0; e < p_.element_count(); ++e) {
      if (!p_.active(e)) continue;
      const model::Element& el = m.elements[static_cast<std::size_t>(e)];
      const int a = el.nodes[0].index();
      const int b = el.nodes[1].index();
      const double l =
          std::max(p_.unstretched_length(e), (x.segment<3>(3 * b) - x.segment<3>(3 * a)).norm());
      if (l > 0.0 && std::isfinite(l)) cap = std::min(cap, kMaxMove * l);
    }
    return cap;
  }

  /// The largest |δ| of a node (the norm of its three components).
  double LargestNodeMove(const Eigen::VectorXd& d) const {
    double m = 0.0;
    for (int i = 0; 3 * i + 2 < d.size(); ++i) m = std::max(m, d.segment<3>(3 * i).squaredNorm());
    return std::sqrt(m);
  }

  void NormMessage(double r0, double d0, double r1, double d1, int kount) {
    Message("LAST TWO RESIDUAL AND DISPLACEMENT NORMS " + Real(r0) + " " + Real(d0) + " " +
            Real(r1) + " " + Real(d1) + " KOUNT = " + Num(kount));
  }

  void Mnr() {
    damping_ = o_.numerical_damping;
    const double lambda0 = p_.start_load_factor();
    double lambda = lambda0;
    lambda_final_ = lambda0;
    int step = 0;        // converged steps
    int reductions = 0;  // successive step size reductions
    int good = 0;        // converged steps since the last reduction (for JMPDT)
    double last_size = 0.0;
    bool retry = false;
    while (lambda < 1.0) {
      const double target = schedule_.Next(lambda);
      const double size = target - lambda;
      // A continued SAO (λ0 > 0) is past its first step: no dummy tensions, no NSTUP.
      const bool first = lambda0 == 0.0 && schedule_.InFirstStep(target);
      // Tangent updates (NRUP): at the first step, every kt_update_steps steps, on a retry.
      const bool fresh = step == 0 || retry || o_.kt_update_steps <= 1 ||
                         steps_since_tangent_ >= o_.kt_update_steps;
      double extrapolation = 0.0;
      if (step > 0 && o_.extrapolation != 0.0 && last_size > 0.0) {
        extrapolation = o_.extrapolation * size / last_size;
      }
      p_.SaveLimits();
      const StepOutcome out = MnrStep(target, first, fresh, extrapolation);
      if (out == StepOutcome::kConverged) {
        ++step;
        ++steps_since_tangent_;
        x_prev_ = x_old_;
        x_old_ = x_;
        last_size = size;
        lambda = target;
        reductions = 0;
        retry = false;
        // The ladder's damping holds for the step it was raised in (and the factorisation
        // made with it until the next tangent update).
        damping_ = o_.numerical_damping;
        if (lambda < 1.0 && output_.Due(lambda)) AppendFrame(p_, lambda, x_, r_, &result_.frames);
        if (lambda < 1.0 && schedule_.size() < schedule_.nominal() * (1.0 - 1e-12)) {
          ++good;
          if (o_.step_growth == StepGrowth::kAfterGoodSteps &&
              good >= o_.good_steps_before_growth) {
            schedule_.set_size(std::min(2.0 * schedule_.size(), schedule_.nominal()));
            good = 0;
            Message("NEW STEP SIZE = " + Real(schedule_.size()));
          }
        }
        continue;
      }
      // Failure: restore the last converged state and reduce the step size.
      p_.RestoreLimits();
      x_ = x_old_;
      if (reductions >= o_.divergence_trials) {
        Message("DIVERGENCE ON STEP " + Num(step + 1) + " AT " + Real(target));
        failed_ = true;
        lambda_final_ = lambda;
        return;
      }
      ++reductions;
      good = 0;
      const double reduced = 0.5 * size;
      schedule_.set_size(reduced);
      // The manual's two-line message as one (its lines joined by a space, as everywhere).
      Message("STEP SIZE REDUCED TO " + Real(reduced) + " ON INCREMENT " + Num(step + 1) +
              " RESIDUAL AND DISPLACEMENT NORMS " + Real(last_r_) + " " + Real(last_d_));
      retry = true;
    }
    lambda_final_ = 1.0;
    converged_ = true;
  }

  /// The heading sweep (7.1.15 note 1) after the load steps: the SURF and WIND headings turn
  /// by HEDINC to HEDEND, each heading an MNR step at λ = 1 from the last equilibrium; a step
  /// that fails is halved (KONVRT times). Frames at OUTP's angle interval DTOUT (every heading
  /// when not given), the last one by Finish.
  void Sweep() {
    const double total = std::abs(o_.heading_total);
    const double inc = std::abs(o_.heading_increment);
    const double sign = o_.heading_increment < 0.0 ? -1.0 : 1.0;
    const double interval = std::abs(o_.heading_output_interval);
    const double eps = 1e-9 * std::max(inc, 1.0);
    const SurfaceLoads& surface = p_.surface_loads();
    AppendFrame(p_, 1.0, x_, r_, &result_.frames);
    double turned = 0.0;  // |turn| reached
    double next_output = interval;
    double size = inc;
    int reductions = 0;
    int spent = 0;  // MNR iterations of the present heading, reduced steps included
    while (turned < total - eps) {
      // The headings HEDINC apart from the start; a reduced step ends on the next of them.
      const double grid = std::min((std::floor((turned + eps) / inc) + 1.0) * inc, total);
      const double target = std::min(turned + size, grid);
      p_.SetSurfaceHeadings(surface.TurnedBy(sign * target));
      p_.SaveLimits();
      x_old_ = x_;
      const int before = iterations_;
      if (MnrStep(1.0, /*first=*/false, /*fresh_tangent=*/reductions > 0, 0.0) ==
          StepOutcome::kConverged) {
        turned = target;
        spent += iterations_ - before;
        if (std::abs(turned - grid) > eps) continue;  // part of a reduced step
        reductions = 0;
        size = inc;
        heading_iterations_.push_back(spent);
        spent = 0;
        const bool last = turned >= total - eps;
        if (!last && (interval == 0.0 || turned >= next_output - eps)) {
          AppendFrame(p_, 1.0, x_, r_, &result_.frames);
          while (interval > 0.0 && next_output <= turned + eps) next_output += interval;
        }
        continue;
      }
      p_.RestoreLimits();
      x_ = x_old_;
      spent += iterations_ - before;
      if (reductions >= o_.divergence_trials) {
        Message("DIVERGENCE IN THE HEADING CHANGE AT " + Real(sign * target) + " DEGREES");
        p_.SetSurfaceHeadings(surface.TurnedBy(sign * turned));
        failed_ = true;
        return;
      }
      ++reductions;
      size = 0.5 * (target - turned);
      Message("HEADING INCREMENT REDUCED TO " + Real(size) + " AT " + Real(sign * turned) +
              " DEGREES");
    }
  }

  // ------------------------------------------------------------------------------------------
  // RFB and SLI

  /// One linear increment from (λ0, x_) to λ1 with the current tangent formed at (λ0, x_);
  /// RFB feeds the residual back, SLI uses the change of the residual only. Writes x1 into
  /// trial_. Returns false on a fatal failure.
  bool LinearIncrement(double lambda1, bool rfb) {
    std::string why;
    // r_ holds R(λ0, x_).
    trial_ = x_;
    p_.ApplyPrescribed(lambda1, &trial_);
    if (!p_.Residual(lambda1, trial_, &r_trial_, &why)) {
      Message(why);
      return false;
    }
    const DofMap& dofs = p_.dofs();
    rhs_.setZero();
    for (int c : dofs.free_components()) rhs_[c] = rfb ? r_trial_[c] : r_trial_[c] - r_[c];
    if (!solver_.Solve(rhs_, &delta_)) {
      Message("the solution of the tangent equations is not finite");
      return false;
    }
    heading_tangent_.Apply(&delta_);
    ++iterations_;
    for (int c : dofs.free_components()) trial_[c] += delta_[c];
    return Finite(trial_);
  }

  void Linear(bool rfb) {
    damping_ = o_.numerical_damping;
    std::string why;
    double lambda = p_.start_load_factor();
    lambda_final_ = lambda;
    while (lambda < 1.0) {
      const double target = schedule_.Next(lambda);
      double from = lambda;
      int divisions = 0;
      for (;;) {
        // Tangent at the start of the (part) step, with the dummy tensions as a floor (SLI and
        // RFB never iterate to equilibrium: the state after a step generally carries less than
        // its dummy tensions, so the dummy tensions stabilise every step's predictor).
        if (!FormTangent(from, x_, /*dummy=*/true, /*ladder=*/false)) {
          failed_ = true;
          lambda_final_ = from;
          return;
        }
        if (!LinearIncrement(target, rfb)) {
          failed_ = true;
          lambda_final_ = from;
          return;
        }
        const double alpha = divisions < kMaxDivisions ? p_.LimitCrossingFraction(x_, trial_) : 1.0;
        if (alpha >= 1.0) {
          x_ = trial_;
          break;
        }
        // Constraint overshoot: take the part of the step that reaches the limit.
        const double mid = from + alpha * (target - from);
        for (int c = 0; c < x_.size(); ++c) x_[c] += alpha * (trial_[c] - x_[c]);
        p_.ApplyPrescribed(mid, &x_);
        p_.ImposeLimitsAtOrBeyond(&x_);
        Message("DIVIDED STEP SIZES " + Real(mid - from) + " " + Real(target - mid));
        ++divisions;
        if (!p_.Residual(mid, x_, &r_, &why)) {
          Message(why);
          failed_ = true;
          lambda_final_ = from;
          return;
        }
        from = mid;
      }
      p_.ImposeLimits(&x_);
      if (!p_.Residual(target, x_, &r_, &why)) {
        Message(why);
        failed_ = true;
        lambda_final_ = lambda;
        return;
      }
      lambda = target;
      x_old_ = x_;
      residual_ = Rnorm(r_);
      if (p_.ReleaseLimits(r_).any()) {
        // released for the next step; r_ stays R(λ, x)
      }
      if (lambda < 1.0 && output_.Due(lambda)) AppendFrame(p_, lambda, x_, r_, &result_.frames);
    }
    lambda_final_ = 1.0;
  }

  StaticResult Finish() {
    std::string why;
    Summary& s = result_.summary;
    s.iterations = iterations_;
    result_.heading_iterations = heading_iterations_;
    // The final state: the last converged/completed one.
    const Eigen::VectorXd& xf = failed_ ? x_old_ : x_;
    if (!Finite(xf) || !p_.Residual(lambda_final_, xf, &r_, &why)) {
      Message(why.empty() ? std::string("the final state is not finite") : why);
      failed_ = true;
      r_.setZero();
    }
    s.residual = std::isfinite(residual_) ? residual_ : 0.0;
    if (failed_) {
      s.status = SolveStatus::kFailed;
    } else {
      s.status =
          o_.method == SolutionMethod::kMnr ? SolveStatus::kConverged : SolveStatus::kCompleted;
      if (o_.method == SolutionMethod::kMnr) s.residual = Rnorm(r_);
    }
    const Eigen::VectorXd final_x = Finite(xf) ? xf : p_.start_positions();
    AppendFrame(p_, lambda_final_, final_x, r_, &result_.frames);
    result_.state = result_.frames.back().state;
    result_.reactions = result_.frames.back().reactions;
    return std::move(result_);
  }

  ForceModel& p_;
  const StaticOptions& o_;
  StepSchedule schedule_;
  OutputSchedule output_;
  StaticResult result_;
  SparseMatrix k_;
  SparseSolver solver_;
  HeadingLoadTangent heading_tangent_;
  Eigen::VectorXd x_, x_old_, x_prev_, r_, rhs_, delta_, prev_delta_, trial_, r_trial_, increment_;
  double damping_ = 0.0;
  double residual_ = 0.0;
  double last_r_ = 0.0;
  double last_d_ = 0.0;
  double lambda_final_ = 0.0;
  int iterations_ = 0;
  int factorizations_ = 0;
  std::vector<int> heading_iterations_;  // MNR iterations of each heading of the sweep
  int steps_since_tangent_ = 0;
  bool failed_ = false;
  bool converged_ = false;
};

}  // namespace

StaticResult SolveStatic(const model::Model& model, const model::Subanalysis& sub,
                         const StaticContext& context, model::State state) {
  Summary failure;
  const StaticOptions options = StaticOptions::FromSubanalysis(sub);
  std::string why;
  if (!options.IsValid(&why)) failure.messages.push_back(sub.label + ", SOLU record: " + why);
  std::optional<ForceModel> problem = failure.messages.empty()
                                          ? ForceModel::Create(model, sub, context, state, &failure)
                                          : std::nullopt;
  if (!problem) {
    StaticResult r;
    r.summary = std::move(failure);
    r.summary.status = SolveStatus::kFailed;
    r.state = std::move(state);
    Frame f;
    f.load_factor = 0.0;
    f.state = r.state;
    r.frames.push_back(std::move(f));
    return r;
  }
  if (options.method == SolutionMethod::kVrr || options.method == SolutionMethod::kVrs) {
    return SolveViscousRelaxation(*problem, options);
  }
  StaticRun run(*problem, options);
  return run.Run();
}

}  // namespace seadyn::solve
