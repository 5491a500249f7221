#include "seadyn/solve/viscous_relaxation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "seadyn/solve/sparse_solver.h"

namespace seadyn::solve {
namespace {

using deck::SolutionMethod;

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
  if (options.dmu_given && (!(options.dmu >= 0.0) || !std::isfinite(options.dmu))) {
    return Fail(
        where + "word 3 (DMU): the VR damping must not be negative, found " + Num(options.dmu),
        summary);
  }
  if (options.lmiter < 1) {
    return Fail(where + "word 13 (LMITER): the iteration limit must be positive, found " +
                    std::to_string(options.lmiter),
                summary);
  }
  return true;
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
  VrTrace& trace = trace_out != nullptr ? *trace_out : local_trace;
  trace = VrTrace{};
  StaticResult result;
  Summary& summary = result.summary;
  summary.status = SolveStatus::kFailed;

  const bool vrs = options.method == SolutionMethod::kVrs;
  // SEADYN's reader could not tell a blank word from 0: DALPHA = 0, DBETA = 0 and DMU = 0 take
  // the VR defaults (1.0, 1.0, 0.001).
  const double alpha = options.dalpha == 0.0 ? 1.0 : options.dalpha;
  double h = options.dbeta == 0.0 ? 1.0 : options.dbeta;
  double mu = options.dmu_given && options.dmu != 0.0 ? options.dmu : kVrDefaultDamping;
  const double rerr = std::abs(options.rerr);
  const double derr = std::abs(options.derr);
  const int konvrt = std::max(options.konvrt, 0);

  const model::Model& model = problem.model();
  const model::State& start = problem.start_state();
  const int n = problem.component_count();

  Eigen::VectorXd x = problem.start_positions();
  Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
  std::string why;
  const auto finish = [&](double lambda, const Eigen::VectorXd& xf, const Eigen::VectorXd& rf) {
    AppendFrame(problem, lambda, xf, rf, &result.frames);
    result.state = problem.MakeState(lambda, xf);
    result.reactions = problem.Reactions(rf);
    trace.final_damping = mu;
    trace.final_step_size = h;
    return std::move(result);
  };

  const double lambda0 = problem.start_load_factor();  // a continued SAO's λ0 (else 0)
  if (!problem.Residual(lambda0, x, &r, &why)) {
    Fail(why, &summary);
    r.setZero();
    return finish(lambda0, x, r);
  }
  AppendFrame(problem, lambda0, x, r, &result.frames);
  if (!CheckOptions(problem, options, alpha, h, &summary)) return finish(lambda0, x, r);
  const double load_scale = problem.load_scale();

  SparseMatrix k = problem.MakeTangentMatrix();
  k.makeCompressed();
  SparseSolver solver;
  solver.Analyze(k);
  // Where each diagonal term is in k's value array (the pattern holds every diagonal).
  std::vector<int> diagonal_slot(static_cast<std::size_t>(n), -1);
  for (int c = 0; c < n; ++c) {
    for (int p = k.outerIndexPtr()[c]; p < k.outerIndexPtr()[c + 1]; ++p) {
      if (k.innerIndexPtr()[p] == c) diagonal_slot[static_cast<std::size_t>(c)] = p;
    }
    if (diagonal_slot[static_cast<std::size_t>(c)] < 0) {
      Fail("internal error: the tangent pattern has no diagonal term for row " +
               std::to_string(c + 1),
           &summary);
      return finish(lambda0, x, r);
    }
  }

  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);  // pseudo-velocity (free components)
  Eigen::VectorXd v_trial = v, x_base = x, x_trial = x, dx = v, b = v, f = v, d = v;
  Eigen::VectorXd r_base = v, r_trial = v;
  Eigen::VectorXd r_tilde = r;  // VRS: the linearised residual at (λ, x)
  MaskConstrained(problem.dofs(), &r_tilde);
  Eigen::VectorXd x_best = x, r_best = r;
  bool have_best = false;
  double best_residual = std::numeric_limits<double>::infinity();
  double best_velocity = std::numeric_limits<double>::infinity();

  const std::vector<double> schedule = LoadSchedule(options.steps, options.startup_substeps);
  std::size_t next_load = 0;
  double lambda = lambda0;
  // A continued SAO resumes with the steps after λ0, past its first step.
  while (next_load + 1 < schedule.size() && schedule[next_load] <= lambda0 + 1e-12) ++next_load;
  bool first_step = lambda0 == 0.0;
  int failures = 0;  // rejections and restarts since the last progress
  NormHistory velocities, residuals;
  OutputSchedule output(options.print_steps, 1.0 / std::max(options.steps, 1));
  output.set_last(lambda0);
  const int limit_cap = 2 * static_cast<int>(model.limit_locations.size()) + 4;
  int limit_changes = 0;
  bool converged = false;
  bool failed = false;
  double last_residual = 0.0, last_velocity = 0.0;

  // Rejection: counts against KONVRT, then more damping. False when the solution is given up.
  const auto reject = [&](VrIteration* it, VrEvent event) {
    it->event = event;
    trace.iterations.push_back(*it);
    ++failures;
    if (failures > konvrt) return false;
    mu = mu < 1e-8 ? 0.001 : mu * kVrDampingFactor;
    if (!(mu <= kVrMaxDamping)) return false;
    summary.messages.push_back("NEW DAMPING = " + Num(mu));
    return true;
  };
  // After a change of the active set: the residual, velocities, histories start afresh.
  // False (with its message) when the solution must stop.
  const auto reset_after_limit_change = [&](int step) {
    if (!problem.Residual(lambda, x, &r, &why)) {
      summary.messages.push_back(why);
      return false;
    }
    MaskConstrained(problem.dofs(), &v);
    r_tilde = r;
    MaskConstrained(problem.dofs(), &r_tilde);
    velocities.Clear();
    residuals.Clear();
    have_best = false;
    best_residual = std::numeric_limits<double>::infinity();
    best_velocity = std::numeric_limits<double>::infinity();
    if (++limit_changes <= limit_cap) return true;
    summary.messages.push_back("LIMIT CONDITIONS DID NOT SETTLE: " + std::to_string(limit_changes) +
                               " CHANGES BY STEP " + std::to_string(step));
    return false;
  };
  trace.iterations.reserve(static_cast<std::size_t>(options.lmiter) + schedule.size() + 16);

  while (!converged && !failed) {
    const double target = next_load < schedule.size() ? schedule[next_load] : 1.0;
    const bool full = target >= 1.0;
    const int step = trace.accepted_steps + 1;
    if (full) {
      if (trace.full_load_steps >= options.lmiter) {
        summary.messages.push_back("VR ITERATION LIMIT " + std::to_string(options.lmiter) +
                                   " REACHED ON STEP " + std::to_string(step) + ", RESIDUAL NORM " +
                                   Num(last_residual) + " VELOCITY NORM " + Num(last_velocity));
        failed = true;
        break;
      }
      ++trace.full_load_steps;
    }
    ++summary.iterations;
    VrIteration it;
    it.iteration = summary.iterations;
    it.step = step;
    it.load_factor = target;
    it.damping = mu;
    it.step_size = h;
    const DofMap& dofs = problem.dofs();

    // The start of the step: the prescribed components at the new λ, the residual there.
    x_base = x;
    problem.ApplyPrescribed(target, &x_base);
    if (target == lambda && x_base == x) {
      r_base = r;
    } else if (!problem.Residual(target, x_base, &r_base, &why)) {
      summary.messages.push_back(why);
      failed = !reject(&it, VrEvent::kNotFinite);
      continue;
    }

    // The damped matrix K + C/(αh) and the right-hand side.
    TangentOptions tangent_options;
    tangent_options.dummy_tensions = first_step;
    if (!problem.Tangent(target, x_base, tangent_options, &k, &why)) {
      summary.messages.push_back(why);
      failed = !reject(&it, VrEvent::kNotFinite);
      continue;
    }
    NodeDamping(k, diagonal_slot, dofs, &d);
    const double coefficient = mu / (alpha * h);
    double* values = k.valuePtr();
    const double memory = (1.0 - alpha) / alpha * mu;
    for (int c = 0; c < n; ++c) {
      if (!dofs.is_free(c)) {
        f[c] = 0.0;
        b[c] = 0.0;
        continue;
      }
      values[diagonal_slot[static_cast<std::size_t>(c)]] += coefficient * d[c];
      f[c] = vrs ? r_tilde[c] + (r_base[c] - r[c]) : r_base[c];
      b[c] = f[c] + memory * d[c] * v[c];
    }
    const FactorResult factor = solver.Factorize(k);
    if (!factor.ok()) {
      summary.messages.push_back(DecompositionFailedMessage(factor.component));
      failed = !reject(&it, VrEvent::kSingular);
      continue;
    }
    if (!solver.Solve(b, &dx)) {
      failed = !reject(&it, VrEvent::kNotFinite);
      continue;
    }
    MaskConstrained(dofs, &dx);
    x_trial = x_base + dx;
    for (int c = 0; c < n; ++c) {
      v_trial[c] = dofs.is_free(c) ? (dx[c] / h - (1.0 - alpha) * v[c]) / alpha : 0.0;
    }

    int element = -1;
    const double strain = MaxStrain(model, start, x_trial, &element);
    if (!(strain <= kVrExcessiveStrain)) {
      summary.messages.push_back("EXCESSIVE STRAIN ON ELEMENT " + std::to_string(element + 1) +
                                 " ON STEP " + std::to_string(step) + ", " + Num(strain));
      failed = !reject(&it, VrEvent::kExcessiveStrain);
      continue;
    }
    if (!problem.Residual(target, x_trial, &r_trial, &why)) {
      summary.messages.push_back(why);
      failed = !reject(&it, VrEvent::kNotFinite);
      continue;
    }
    const double rnorm =
        ResidualNorm(dofs, r_trial, options.rerr, problem.LastMaxTension(), load_scale);
    const double vnorm = Rms(dofs, v_trial);
    const double dnorm = Rms(dofs, dx);
    it.residual_norm = rnorm;
    it.velocity_norm = vnorm;
    it.displacement_norm = dnorm;
    if (!std::isfinite(rnorm) || !std::isfinite(vnorm) || !std::isfinite(dnorm)) {
      it.residual_norm = it.velocity_norm = it.displacement_norm = 0.0;
      failed = !reject(&it, VrEvent::kNotFinite);
      continue;
    }

    if (full && velocities.size() > 0 && velocities.Back() > 0.0 &&
        vnorm > kVrVelocityGrowth * velocities.Back()) {
      summary.messages.push_back("INCREASING VELOCITY NORM ON STEP " + std::to_string(step) +
                                 " NORM VALUES " + velocities.Last(3) + " " + Num(vnorm) +
                                 " REPEAT STEP");
      failed = !reject(&it, VrEvent::kVelocityIncrease);
      continue;
    }
    if (full && !vrs && residuals.size() >= 2 && residuals.Back(1) < residuals.Back(0) &&
        residuals.Back(0) < rnorm) {
      summary.messages.push_back("INCREASING RESIDUAL NORM ON STEP " + std::to_string(step) +
                                 " LAST THREE RESIDUAL NORMS " + residuals.Last(2) + " " +
                                 Num(rnorm));
      failed = !reject(&it, VrEvent::kResidualIncrease);
      if (!failed && have_best) {
        x = x_best;
        r = r_best;
        v.setZero();
        velocities.Clear();
        residuals.Clear();
      }
      continue;
    }

    // Accept the step.
    if (vrs) {
      for (int c = 0; c < n; ++c) {
        r_tilde[c] = dofs.is_free(c) ? f[c] - b[c] + coefficient * d[c] * dx[c] : 0.0;
      }
    }
    x = x_trial;
    v = v_trial;
    r = r_trial;
    lambda = target;
    first_step = false;
    ++trace.accepted_steps;
    last_residual = rnorm;
    last_velocity = vnorm;
    velocities.Push(vnorm);
    if (next_load < schedule.size()) ++next_load;
    if (!full) {
      failures = 0;
      if (output.Due(lambda)) AppendFrame(problem, lambda, x, r, &result.frames);
    } else {
      residuals.Push(rnorm);
      if (vrs ? vnorm < best_velocity : rnorm < best_residual) failures = 0;
      best_velocity = std::min(best_velocity, vnorm);
      if (rnorm < best_residual) {
        best_residual = rnorm;
        x_best = x;
        r_best = r;
        have_best = true;
      }
    }

    // Limits imposed by the step.
    if (problem.ImposeLimits(&x).any()) {
      it.event = VrEvent::kAccepted;
      trace.iterations.push_back(it);
      if (!reset_after_limit_change(step)) failed = true;
      continue;
    }

    if (full) {
      const bool small_motion = dnorm <= derr && vnorm <= derr;
      const bool done = vrs ? small_motion
                            : (rnorm <= rerr && small_motion) || rnorm <= kVrVeryLowResidual * rerr;
      if (done) {
        if (problem.ReleaseLimits(r).any()) {
          it.event = VrEvent::kAccepted;
          trace.iterations.push_back(it);
          if (!reset_after_limit_change(step)) failed = true;
          continue;
        }
        it.event = VrEvent::kConverged;
        trace.iterations.push_back(it);
        converged = true;
        break;
      }
      const NormHistory& measure = vrs ? velocities : residuals;
      if (velocities.size() >= 4 && residuals.size() >= 3 &&
          measure.Back(0) > kVrSlowFactor * measure.Back(2)) {
        summary.messages.push_back("SLOW CONVERGENCE ON STEP " + std::to_string(step) +
                                   " LAST FOUR VELOCITY NORMS " + velocities.Last(4) +
                                   " LAST RESIDUAL NORMS " + residuals.Last(3));
        if (measure.Back(2) > measure.Back(1) && measure.Back(1) > measure.Back(0)) {
          mu /= kVrDampingFactor;
          summary.messages.push_back("NEW DAMPING = " + Num(mu));
        } else {
          h *= kVrStepFactor;
          summary.messages.push_back("NEW STEP SIZE = " + Num(h));
        }
        velocities.Clear();
        residuals.Clear();
      }
    }
    it.event = VrEvent::kAccepted;
    trace.iterations.push_back(it);
  }

  if (converged) {
    summary.status = SolveStatus::kConverged;
    summary.residual = last_residual;
    return finish(lambda, x, r);
  }
  summary.messages.push_back("FAILURE IN VISCOUS RELAXATION SOLUTION");
  summary.status = SolveStatus::kFailed;
  if (have_best && !vrs) {
    x = x_best;
    r = r_best;
  }
  summary.residual =
      ResidualNorm(problem.dofs(), r, options.rerr, problem.MaxTension(x), load_scale);
  if (!std::isfinite(summary.residual)) summary.residual = 0.0;
  return finish(lambda, x, r);
}

}  // namespace seadyn::solve
