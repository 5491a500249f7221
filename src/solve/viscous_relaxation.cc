#include "seadyn/solve/viscous_relaxation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "seadyn/solve/sparse_solver.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::solve {
namespace {

using model::SolutionMethod;

// Numbers in messages: up to 6 significant digits, as SolveStatic prints them ("0.001",
// "1523.4", "1e+12").
std::string Num(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

// The last (up to) four values of a norm, newest last. Fixed storage: no allocation.
class NormHistory {
 public:
  void Clear() { size_ = 0; }
  void Push(double value) {
    if (size_ < kCapacity) {
      values_[static_cast<std::size_t>(size_++)] = value;
      return;
    }
    for (int i = 1; i < kCapacity; ++i) {
      values_[static_cast<std::size_t>(i - 1)] = values_[static_cast<std::size_t>(i)];
    }
    values_[kCapacity - 1] = value;
  }
  int size() const { return size_; }
  // The k-th newest value (k = 0 the newest); k < size().
  double Back(int k = 0) const { return values_[static_cast<std::size_t>(size_ - 1 - k)]; }
  // The newest `count` values, oldest first, separated by spaces.
  std::string Last(int count) const {
    std::string s;
    for (int k = std::min(count, size_) - 1; k >= 0; --k) {
      if (!s.empty()) s += ' ';
      s += Num(Back(k));
    }
    return s;
  }

 private:
  static constexpr int kCapacity = 4;
  std::array<double, kCapacity> values_{};
  int size_ = 0;
};

// λ after each load step: JSTEPR steps of 1/JSTEPR, the first divided into NSTUP = n > 1
// substeps of sizes k·Δ/(n(n+1)/2), k = 1..n (as SolveStatic does). The last entry is 1.
std::vector<double> LoadSchedule(int steps, int substeps) {
  steps = std::max(steps, 1);
  const double delta = 1.0 / steps;
  std::vector<double> schedule;
  if (substeps > 1) {
    const double total = 0.5 * substeps * (substeps + 1.0);
    double lambda = 0.0;
    for (int k = 1; k < substeps; ++k) {
      lambda += k * delta / total;
      schedule.push_back(lambda);
    }
  }
  for (int j = 1; j < steps; ++j) schedule.push_back(j * delta);
  schedule.push_back(1.0);
  return schedule;
}

// RMS over the free components.
double Rms(const DofMap& dofs, const Eigen::VectorXd& v) {
  const int n = dofs.free_count();
  if (n == 0) return 0.0;
  double sum = 0.0;
  for (int c : dofs.free_components()) sum += v[c] * v[c];
  return std::sqrt(sum / n);
}

// Zeroes the constrained components of `v`.
void MaskConstrained(const DofMap& dofs, Eigen::VectorXd* v) {
  for (int c = 0; c < dofs.component_count(); ++c) {
    if (!dofs.is_free(c)) (*v)[c] = 0.0;
  }
}

// D of the header: node-isotropic, the largest free diagonal term of K at the node; nodes
// without stiffness get the mean of the others (1 when none has any). Constrained: 0.
void NodeDamping(const SparseMatrix& k, const std::vector<int>& diagonal_slot, const DofMap& dofs,
                 Eigen::VectorXd* d) {
  const int nodes = dofs.component_count() / 3;
  const double* values = k.valuePtr();
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i < nodes; ++i) {
    double largest = 0.0;
    for (int j = 0; j < 3; ++j) {
      const int c = 3 * i + j;
      if (dofs.is_free(c)) largest = std::max(largest, values[diagonal_slot[c]]);
    }
    for (int j = 0; j < 3; ++j) (*d)[3 * i + j] = largest;
    if (largest > 0.0) {
      sum += largest;
      ++count;
    }
  }
  const double fallback = count > 0 ? sum / count : 1.0;
  for (int c = 0; c < dofs.component_count(); ++c) {
    if (!dofs.is_free(c)) {
      (*d)[c] = 0.0;
    } else if (!((*d)[c] > 0.0)) {
      (*d)[c] = fallback;
    }
  }
}

// The largest element strain at `x` over the active elements (0-based element in *element).
double MaxStrain(const model::Model& model, const model::State& start, const Eigen::VectorXd& x,
                 int* element) {
  double largest = -std::numeric_limits<double>::infinity();
  *element = -1;
  for (int e = 0; e < model.element_count(); ++e) {
    if (!start.active[static_cast<std::size_t>(e)]) continue;
    const double l0 = start.unstretched_lengths[e];
    if (!(l0 > 0.0)) continue;
    const model::Element& el = model.elements[static_cast<std::size_t>(e)];
    const Eigen::Vector3d d =
        x.segment<3>(3 * el.nodes[1].index()) - x.segment<3>(3 * el.nodes[0].index());
    const double strain = (d.norm() - l0) / l0;
    if (!(strain <= largest)) {  // also catches a NaN
      largest = strain;
      *element = e;
    }
  }
  return *element < 0 ? 0.0 : largest;
}

bool Fail(const std::string& why, Summary* summary) {
  summary->messages.push_back(why);
  summary->status = SolveStatus::kFailed;
  return false;
}

// Checks the VR words of SOLU; fills the failure message.
bool CheckOptions(const ForceModel& problem, const StaticOptions& options, double alpha,
                  double step, Summary* summary) {
  const std::string where = problem.label() + ", SOLU record, ";
  if (!(alpha > 0.0 && alpha <= 1.0)) {
    return Fail(where + "word 6 (DALPHA): the VR integration parameter must be in (0, 1], found " +
                    Num(alpha),
                summary);
  }
  if (!(step > 0.0) || !std::isfinite(step)) {
    return Fail(where + "word 7 (DBETA): the VR initial pseudo-time step must be positive, found " +
                    Num(step),
                summary);
  }
  if (options.numerical_damping_given &&
      (!(options.numerical_damping >= 0.0) || !std::isfinite(options.numerical_damping))) {
    return Fail(where + "word 3 (DMU): the VR damping must not be negative, found " +
                    Num(options.numerical_damping),
                summary);
  }
  if (options.iteration_limit < 1) {
    return Fail(where + "word 13 (LMITER): the iteration limit must be positive, found " +
                    std::to_string(options.iteration_limit),
                summary);
  }
  return true;
}

using Eigen::VectorXd;

/// One run of VRR or VRS: the pseudo-time steps from λ0 to the converged state at λ = 1.
class ViscousRelaxation {
 public:
  ViscousRelaxation(ForceModel& problem, const StaticOptions& options, VrTrace* trace);
  StaticResult Run();

 private:
  /// What an iteration leads to.
  enum class Next { kIterate, kConverged, kFailed };

  bool Start();
  bool FindDiagonalSlots();
  void InitIteration();
  Next Iterate();
  std::optional<VrEvent> SolveDamped(double target);
  std::optional<VrEvent> EvaluateTrial(double target, int step, VrIteration* it);
  std::optional<Next> CheckGrowth(bool full, int step, VrIteration* it);
  void Accept(double target, bool full, const VrIteration& it);
  Next AfterAccept(bool full, int step, VrIteration* it);
  void AdaptToSlowConvergence(int step);
  bool Reject(VrIteration* it, VrEvent event);
  bool ResetAfterLimitChange(int step);
  StaticResult Finish(double lambda);
  StaticResult Failure();

  ForceModel& problem_;
  const StaticOptions& options_;
  VrTrace& trace_;
  StaticResult result_;
  Summary& summary_;
  const bool vrs_;
  // SEADYN's reader could not tell a blank word from 0: DALPHA = 0, DBETA = 0 and DMU = 0 take
  // the VR defaults (1.0, 1.0, 0.001).
  const double alpha_;
  double h_;
  double mu_;
  const double rerr_, derr_;
  const int konvrt_;
  const model::Model& model_;
  const model::State& start_;
  const int n_;

  VectorXd x_, r_;
  std::string why_;
  double lambda0_ = 0.0;
  double load_scale_ = 1.0;
  SparseMatrix k_;
  SparseSolver solver_;
  std::vector<int> diagonal_slot_;  // where each diagonal term is in k_'s value array

  VectorXd v_;  // pseudo-velocity (free components)
  VectorXd v_trial_, x_base_, x_trial_, dx_, b_, f_, d_, r_base_, r_trial_;
  VectorXd r_tilde_;  // VRS: the linearised residual at (λ, x)
  VectorXd x_best_, r_best_;
  bool have_best_ = false;
  double best_residual_ = std::numeric_limits<double>::infinity();
  double best_velocity_ = std::numeric_limits<double>::infinity();
  double coefficient_ = 0.0;  // μ/(αh) of the last damped matrix

  std::vector<double> schedule_;
  std::size_t next_load_ = 0;
  double lambda_ = 0.0;
  bool first_step_ = false;
  int failures_ = 0;  // rejections and restarts since the last progress
  NormHistory velocities_, residuals_;
  OutputSchedule output_;
  int limit_cap_ = 0;
  int limit_changes_ = 0;
  double last_residual_ = 0.0, last_velocity_ = 0.0;
};

ViscousRelaxation::ViscousRelaxation(ForceModel& problem, const StaticOptions& options,
                                     VrTrace* trace)
    : problem_(problem),
      options_(options),
      trace_(*trace),
      summary_(result_.summary),
      vrs_(options.method == SolutionMethod::kVrs),
      alpha_(options.dalpha == 0.0 ? 1.0 : options.dalpha),
      h_(options.dbeta == 0.0 ? 1.0 : options.dbeta),
      mu_(options.numerical_damping_given && options.numerical_damping != 0.0
              ? options.numerical_damping
              : kVrDefaultDamping),
      rerr_(options.residual_tolerance),
      derr_(options.displacement_tolerance),
      konvrt_(std::max(options.divergence_trials, 0)),
      model_(problem.model()),
      start_(problem.start_state()),
      n_(problem.component_count()),
      output_(options.print_steps, 1.0 / std::max(options.steps, 1)) {}

StaticResult ViscousRelaxation::Run() {
  trace_ = VrTrace{};
  summary_.status = SolveStatus::kFailed;
  if (!Start()) return Finish(lambda0_);
  InitIteration();
  Next next = Next::kIterate;
  while (next == Next::kIterate) next = Iterate();
  if (next == Next::kFailed) return Failure();
  summary_.status = SolveStatus::kConverged;
  summary_.residual = last_residual_;
  return Finish(lambda_);
}

StaticResult ViscousRelaxation::Finish(double lambda) {
  AppendFrame(problem_, lambda, x_, r_, &result_.frames);
  result_.state = problem_.MakeState(lambda, x_);
  result_.reactions = problem_.Reactions(r_);
  trace_.final_damping = mu_;
  trace_.final_step_size = h_;
  return std::move(result_);
}

StaticResult ViscousRelaxation::Failure() {
  summary_.messages.push_back("FAILURE IN VISCOUS RELAXATION SOLUTION");
  summary_.status = SolveStatus::kFailed;
  if (have_best_ && !vrs_) {
    x_ = x_best_;
    r_ = r_best_;
  }
  summary_.residual = ResidualNorm(problem_.dofs(), r_, options_.residual_norm,
                                   problem_.MaxTension(x_), load_scale_);
  if (!std::isfinite(summary_.residual)) summary_.residual = 0.0;
  return Finish(lambda_);
}

bool ViscousRelaxation::Start() {
  x_ = problem_.start_positions();
  r_ = VectorXd::Zero(n_);
  lambda0_ = problem_.start_load_factor();  // a continued SAO's λ0 (else 0)
  if (!problem_.Residual(lambda0_, x_, &r_, &why_)) {
    Fail(why_, &summary_);
    r_.setZero();
    return false;
  }
  AppendFrame(problem_, lambda0_, x_, r_, &result_.frames);
  if (!CheckOptions(problem_, options_, alpha_, h_, &summary_)) return false;
  load_scale_ = problem_.load_scale();
  k_ = problem_.MakeTangentMatrix();
  k_.makeCompressed();
  solver_.Analyze(k_);
  return FindDiagonalSlots();
}

bool ViscousRelaxation::FindDiagonalSlots() {
  // The pattern holds every diagonal.
  diagonal_slot_.assign(static_cast<std::size_t>(n_), -1);
  for (int c = 0; c < n_; ++c) {
    for (int p = k_.outerIndexPtr()[c]; p < k_.outerIndexPtr()[c + 1]; ++p) {
      if (k_.innerIndexPtr()[p] == c) diagonal_slot_[static_cast<std::size_t>(c)] = p;
    }
    if (diagonal_slot_[static_cast<std::size_t>(c)] < 0) {
      Fail("internal error: the tangent pattern has no diagonal term for row " +
               std::to_string(c + 1),
           &summary_);
      return false;
    }
  }
  return true;
}

void ViscousRelaxation::InitIteration() {
  v_ = VectorXd::Zero(n_);
  v_trial_ = v_;
  x_base_ = x_;
  x_trial_ = x_;
  dx_ = v_;
  b_ = v_;
  f_ = v_;
  d_ = v_;
  r_base_ = v_;
  r_trial_ = v_;
  r_tilde_ = r_;
  MaskConstrained(problem_.dofs(), &r_tilde_);
  x_best_ = x_;
  r_best_ = r_;
  schedule_ = LoadSchedule(options_.steps, options_.startup_substeps);
  lambda_ = lambda0_;
  // A continued SAO resumes with the steps after λ0, past its first step.
  while (next_load_ + 1 < schedule_.size() && schedule_[next_load_] <= lambda0_ + 1e-12) {
    ++next_load_;
  }
  first_step_ = lambda0_ == 0.0;
  output_.set_last(lambda0_);
  limit_cap_ = 2 * static_cast<int>(model_.limit_locations.size()) + 4;
  trace_.iterations.reserve(static_cast<std::size_t>(options_.iteration_limit) + schedule_.size() +
                            16);
}

bool ViscousRelaxation::Reject(VrIteration* it, VrEvent event) {
  // Counts against KONVRT, then more damping. False when the solution is given up.
  it->event = event;
  trace_.iterations.push_back(*it);
  ++failures_;
  if (failures_ > konvrt_) return false;
  mu_ = mu_ < 1e-8 ? 0.001 : mu_ * kVrDampingFactor;
  if (!(mu_ <= kVrMaxDamping)) return false;
  summary_.messages.push_back("NEW DAMPING = " + Num(mu_));
  return true;
}

bool ViscousRelaxation::ResetAfterLimitChange(int step) {
  // After a change of the active set the residual, velocities and histories start afresh.
  // False (with its message) when the solution must stop.
  if (!problem_.Residual(lambda_, x_, &r_, &why_)) {
    summary_.messages.push_back(why_);
    return false;
  }
  MaskConstrained(problem_.dofs(), &v_);
  r_tilde_ = r_;
  MaskConstrained(problem_.dofs(), &r_tilde_);
  velocities_.Clear();
  residuals_.Clear();
  have_best_ = false;
  best_residual_ = std::numeric_limits<double>::infinity();
  best_velocity_ = std::numeric_limits<double>::infinity();
  if (++limit_changes_ <= limit_cap_) return true;
  summary_.messages.push_back("LIMIT CONDITIONS DID NOT SETTLE: " + std::to_string(limit_changes_) +
                              " CHANGES BY STEP " + std::to_string(step));
  return false;
}

ViscousRelaxation::Next ViscousRelaxation::Iterate() {
  const double target = next_load_ < schedule_.size() ? schedule_[next_load_] : 1.0;
  const bool full = target >= 1.0;
  const int step = trace_.accepted_steps + 1;
  if (full) {
    if (trace_.full_load_steps >= options_.iteration_limit) {
      summary_.messages.push_back("VR ITERATION LIMIT " + std::to_string(options_.iteration_limit) +
                                  " REACHED ON STEP " + std::to_string(step) + ", RESIDUAL NORM " +
                                  Num(last_residual_) + " VELOCITY NORM " + Num(last_velocity_));
      return Next::kFailed;
    }
    ++trace_.full_load_steps;
  }
  ++summary_.iterations;
  VrIteration it;
  it.iteration = summary_.iterations;
  it.step = step;
  it.load_factor = target;
  it.damping = mu_;
  it.step_size = h_;
  std::optional<VrEvent> rejected = SolveDamped(target);
  if (!rejected) rejected = EvaluateTrial(target, step, &it);
  if (rejected) return Reject(&it, *rejected) ? Next::kIterate : Next::kFailed;
  if (const std::optional<Next> repeat = CheckGrowth(full, step, &it)) return *repeat;
  Accept(target, full, it);
  return AfterAccept(full, step, &it);
}

std::optional<VrEvent> ViscousRelaxation::SolveDamped(double target) {
  const DofMap& dofs = problem_.dofs();
  // The start of the step: the prescribed components at the new λ, the residual there.
  x_base_ = x_;
  problem_.ApplyPrescribed(target, &x_base_);
  if (target == lambda_ && x_base_ == x_) {
    r_base_ = r_;
  } else if (!problem_.Residual(target, x_base_, &r_base_, &why_)) {
    summary_.messages.push_back(why_);
    return VrEvent::kNotFinite;
  }
  // The damped matrix K + C/(αh) and the right-hand side.
  TangentOptions tangent_options;
  tangent_options.dummy_tensions = first_step_;
  if (!problem_.Tangent(target, x_base_, tangent_options, &k_, &why_)) {
    summary_.messages.push_back(why_);
    return VrEvent::kNotFinite;
  }
  NodeDamping(k_, diagonal_slot_, dofs, &d_);
  coefficient_ = mu_ / (alpha_ * h_);
  double* values = k_.valuePtr();
  const double memory = (1.0 - alpha_) / alpha_ * mu_;
  for (int c = 0; c < n_; ++c) {
    if (!dofs.is_free(c)) {
      f_[c] = 0.0;
      b_[c] = 0.0;
      continue;
    }
    values[diagonal_slot_[static_cast<std::size_t>(c)]] += coefficient_ * d_[c];
    f_[c] = vrs_ ? r_tilde_[c] + (r_base_[c] - r_[c]) : r_base_[c];
    b_[c] = f_[c] + memory * d_[c] * v_[c];
  }
  const FactorResult factor = solver_.Factorize(k_);
  if (!factor.ok()) {
    summary_.messages.push_back(DecompositionFailedMessage(factor.component));
    const std::string note = problem_.rigid_bodies().FreeMotionNote(factor.component);
    if (!note.empty()) summary_.messages.push_back(note);
    return VrEvent::kSingular;
  }
  if (!solver_.Solve(b_, &dx_)) return VrEvent::kNotFinite;
  return std::nullopt;
}

std::optional<VrEvent> ViscousRelaxation::EvaluateTrial(double target, int step, VrIteration* it) {
  const DofMap& dofs = problem_.dofs();
  MaskConstrained(dofs, &dx_);
  x_trial_ = x_base_ + dx_;
  for (int c = 0; c < n_; ++c) {
    v_trial_[c] = dofs.is_free(c) ? (dx_[c] / h_ - (1.0 - alpha_) * v_[c]) / alpha_ : 0.0;
  }
  int element = -1;
  const double strain = MaxStrain(model_, start_, x_trial_, &element);
  if (!(strain <= kVrExcessiveStrain)) {
    summary_.messages.push_back("EXCESSIVE STRAIN ON ELEMENT " + std::to_string(element + 1) +
                                " ON STEP " + std::to_string(step) + ", " + Num(strain));
    return VrEvent::kExcessiveStrain;
  }
  if (!problem_.Residual(target, x_trial_, &r_trial_, &why_)) {
    summary_.messages.push_back(why_);
    return VrEvent::kNotFinite;
  }
  it->residual_norm =
      ResidualNorm(dofs, r_trial_, options_.residual_norm, problem_.LastMaxTension(), load_scale_);
  it->velocity_norm = Rms(dofs, v_trial_);
  it->displacement_norm = Rms(dofs, dx_);
  if (!std::isfinite(it->residual_norm) || !std::isfinite(it->velocity_norm) ||
      !std::isfinite(it->displacement_norm)) {
    it->residual_norm = it->velocity_norm = it->displacement_norm = 0.0;
    return VrEvent::kNotFinite;
  }
  return std::nullopt;
}

std::optional<ViscousRelaxation::Next> ViscousRelaxation::CheckGrowth(bool full, int step,
                                                                      VrIteration* it) {
  if (!full) return std::nullopt;
  const double rnorm = it->residual_norm, vnorm = it->velocity_norm;
  if (velocities_.size() > 0 && velocities_.Back() > 0.0 &&
      vnorm > kVrVelocityGrowth * velocities_.Back()) {
    summary_.messages.push_back("INCREASING VELOCITY NORM ON STEP " + std::to_string(step) +
                                " NORM VALUES " + velocities_.Last(3) + " " + Num(vnorm) +
                                " REPEAT STEP");
    return Reject(it, VrEvent::kVelocityIncrease) ? Next::kIterate : Next::kFailed;
  }
  if (!vrs_ && residuals_.size() >= 2 && residuals_.Back(1) < residuals_.Back(0) &&
      residuals_.Back(0) < rnorm) {
    summary_.messages.push_back("INCREASING RESIDUAL NORM ON STEP " + std::to_string(step) +
                                " LAST THREE RESIDUAL NORMS " + residuals_.Last(2) + " " +
                                Num(rnorm));
    if (!Reject(it, VrEvent::kResidualIncrease)) return Next::kFailed;
    if (have_best_) {  // restart from the lowest residual so far
      x_ = x_best_;
      r_ = r_best_;
      v_.setZero();
      velocities_.Clear();
      residuals_.Clear();
    }
    return Next::kIterate;
  }
  return std::nullopt;
}

void ViscousRelaxation::Accept(double target, bool full, const VrIteration& it) {
  const double rnorm = it.residual_norm, vnorm = it.velocity_norm;
  if (vrs_) {
    const DofMap& dofs = problem_.dofs();
    for (int c = 0; c < n_; ++c) {
      r_tilde_[c] = dofs.is_free(c) ? f_[c] - b_[c] + coefficient_ * d_[c] * dx_[c] : 0.0;
    }
  }
  x_ = x_trial_;
  v_ = v_trial_;
  r_ = r_trial_;
  lambda_ = target;
  first_step_ = false;
  ++trace_.accepted_steps;
  last_residual_ = rnorm;
  last_velocity_ = vnorm;
  velocities_.Push(vnorm);
  if (next_load_ < schedule_.size()) ++next_load_;
  if (!full) {
    failures_ = 0;
    if (output_.Due(lambda_)) AppendFrame(problem_, lambda_, x_, r_, &result_.frames);
    return;
  }
  residuals_.Push(rnorm);
  if (vrs_ ? vnorm < best_velocity_ : rnorm < best_residual_) failures_ = 0;
  best_velocity_ = std::min(best_velocity_, vnorm);
  if (rnorm < best_residual_) {
    best_residual_ = rnorm;
    x_best_ = x_;
    r_best_ = r_;
    have_best_ = true;
  }
}

ViscousRelaxation::Next ViscousRelaxation::AfterAccept(bool full, int step, VrIteration* it) {
  it->event = VrEvent::kAccepted;
  // Limits imposed by the step.
  if (problem_.ImposeLimits(&x_).any()) {
    trace_.iterations.push_back(*it);
    return ResetAfterLimitChange(step) ? Next::kIterate : Next::kFailed;
  }
  if (full) {
    const double rnorm = it->residual_norm, vnorm = it->velocity_norm;
    const bool small_motion = it->displacement_norm <= derr_ && vnorm <= derr_;
    const bool done = vrs_
                          ? small_motion
                          : (rnorm <= rerr_ && small_motion) || rnorm <= kVrVeryLowResidual * rerr_;
    if (done) {
      if (problem_.ReleaseLimits(r_).any()) {
        trace_.iterations.push_back(*it);
        return ResetAfterLimitChange(step) ? Next::kIterate : Next::kFailed;
      }
      it->event = VrEvent::kConverged;
      trace_.iterations.push_back(*it);
      return Next::kConverged;
    }
    AdaptToSlowConvergence(step);
  }
  trace_.iterations.push_back(*it);
  return Next::kIterate;
}

void ViscousRelaxation::AdaptToSlowConvergence(int step) {
  const NormHistory& measure = vrs_ ? velocities_ : residuals_;
  if (velocities_.size() < 4 || residuals_.size() < 3 ||
      !(measure.Back(0) > kVrSlowFactor * measure.Back(2))) {
    return;
  }
  summary_.messages.push_back("SLOW CONVERGENCE ON STEP " + std::to_string(step) +
                              " LAST FOUR VELOCITY NORMS " + velocities_.Last(4) +
                              " LAST RESIDUAL NORMS " + residuals_.Last(3));
  if (measure.Back(2) > measure.Back(1) && measure.Back(1) > measure.Back(0)) {
    mu_ /= kVrDampingFactor;
    summary_.messages.push_back("NEW DAMPING = " + Num(mu_));
  } else {
    h_ *= kVrStepFactor;
    summary_.messages.push_back("NEW STEP SIZE = " + Num(h_));
  }
  velocities_.Clear();
  residuals_.Clear();
}

}  // namespace

int VrTrace::Count(VrEvent event) const {
  return static_cast<int>(
      std::count_if(iterations.begin(), iterations.end(),
                    [event](const VrIteration& i) { return i.event == event; }));
}

StaticResult SolveViscousRelaxation(ForceModel& problem, const StaticOptions& options) {
  return SolveViscousRelaxation(problem, options, nullptr);
}

StaticResult SolveViscousRelaxation(ForceModel& problem, const StaticOptions& options,
                                    VrTrace* trace_out) {
  VrTrace local_trace;
  ViscousRelaxation run(problem, options, trace_out != nullptr ? trace_out : &local_trace);
  return run.Run();
}

}  // namespace seadyn::solve
