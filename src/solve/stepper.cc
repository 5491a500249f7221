#include "seadyn/solve/stepper.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "seadyn/physics/user_models.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/integrator.h"
#include "seadyn/solve/integrator_context.h"
#include "seadyn/solve/payout.h"

namespace seadyn::solve {

namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

/// Converged steps at a lowered step bound before it doubles back towards DT.
constexpr int kBoundRecoverySteps = 50;

/// Numbers in messages: up to 6 significant digits, as the static solvers.
std::string Real(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
std::string Num(int n) { return std::to_string(n); }

/// Section 10.3's message of a run that stops.
std::string NotConverging(double t, double h, const TrialNorms& norms) {
  return "DYNAMIC SOLUTION DOES NOT CONVERGE AT TIME " + Real(t) + " WITH A TIME INCREMENT OF " +
         Real(h) + " LAST TWO NORMS " + Real(norms.previous) + " " + Real(norms.last);
}

}  // namespace

std::string_view ToString(DynamicMethod method) {
  switch (method) {
    case DynamicMethod::kDim:
      return "DIM";
    case DynamicMethod::kNewmarkRfb:
      return "RFB";
    case DynamicMethod::kNewmarkIterated:
      return "NEWMARK";
  }
  return "DIM";
}

DynamicOptions DynamicOptions::FromSubanalysis(const model::Subanalysis& sub) {
  DynamicOptions o;
  o.method = DynamicMethod::kDim;
  if (sub.time) {
    const model::TimeControl& t = *sub.time;
    o.dt = t.dt.estimate ? 0.0 : t.dt.value;
    o.dt_scale = t.dt.estimate ? t.dt.value : 1.0;
    if (t.dtu) {
      o.dtu = t.dtu->estimate ? 0.0 : t.dtu->value;
      o.dtu_scale = t.dtu->estimate ? t.dtu->value : 0.0;
    }
    o.t0 = t.t0;
    o.tmax = t.tmax;
    o.alpha = t.alpha;
    o.beta = t.beta;
    o.gamma = t.gamma;
    o.beta_given = t.beta_given;
  } else {
    o.beta = 1.0 / 12.0;
  }
  const model::SolutionControl& s = sub.solution;
  if (s.given) {
    o.displacement_tolerance = s.displacement_tolerance;
    o.displacement_norm = s.displacement_norm;
    o.residual_tolerance = s.residual_tolerance;
    o.residual_norm = s.residual_norm;
    o.mass_damping = s.dalpha.value_or(0.0);
    o.stiffness_damping = s.dbeta.value_or(0.0);
    o.step_growth = s.step_growth;
    o.good_steps_before_growth = s.good_steps_before_growth;
    o.iteration_limit = s.iteration_limit;
    o.divergence_trials = s.divergence_trials;
    if (sub.method == model::SolutionMethod::kRfb) {
      o.method = DynamicMethod::kNewmarkRfb;
      if (s.iteration_limit_given && s.iteration_limit > 1) {
        o.method = DynamicMethod::kNewmarkIterated;
      }
    }
  }
  return o.WithMethod(o.method);
}

DynamicOptions DynamicOptions::WithMethod(DynamicMethod m) const {
  DynamicOptions o = *this;
  o.method = m;
  if (!beta_given) o.beta = m == DynamicMethod::kNewmarkIterated ? 0.25 : 1.0 / 12.0;
  return o;
}

bool DynamicOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why != nullptr) *why = m;
    return false;
  };
  if (!(beta > 0.0 && beta <= 0.5)) return fail("BETNEW must be in (0, 0.5], got " + Real(beta));
  if (!(gamma >= 0.5 && gamma <= 1.0))
    return fail("GAMNEW must be in [0.5, 1], got " + Real(gamma));
  if (!(alpha >= -1.0 / 3.0 - 1e-12 && alpha <= 0.0)) {
    return fail("ALPNEW must be in [-1/3, 0], got " + Real(alpha));
  }
  if (!std::isfinite(dt) || !std::isfinite(dt_scale) || dt_scale <= 0.0) {
    return fail("DT must be finite (and -A with A > 0), got " + Real(dt > 0 ? dt : -dt_scale));
  }
  if (iteration_limit < 1) return fail("LMITER must be at least 1, got " + Num(iteration_limit));
  if (divergence_trials < 0) {
    return fail("KONVRT must not be negative, got " + Num(divergence_trials));
  }
  if (!(displacement_tolerance > 0.0 && std::isfinite(displacement_tolerance))) {
    return fail("DERR must not be 0, got " + Real(displacement_tolerance));
  }
  if (!(residual_tolerance > 0.0 && std::isfinite(residual_tolerance))) {
    return fail("RERR must not be 0, got " + Real(residual_tolerance));
  }
  if (good_steps_before_growth < 0) {
    return fail("JMPDT's step count must not be negative, got " + Num(good_steps_before_growth));
  }
  return true;
}

// ---------------------------------------------------------------------------------------------

/// The driver: the stepping context (force model, mass, prescribed motion, vectors) with the
/// integrator, the step control and the payout ends.
struct Stepper::Impl : StepContext {
  std::unique_ptr<Integrator> integrator;

  // Step control.
  double dt = 0.0, dt_limit = 0.0;
  int good_steps = 0, steps = 0;

  std::size_t sao_motions = 0;  // MOVE components of the SAO itself (live ones are appended)
  std::optional<Payout> payout;
  PayoutReport payout_report;
  std::vector<double> live_rates;  // StepInputs::payout_rate of the current AdvanceTo
  // The payout elements' lengths at the step's start (per end) and the state there: a step is
  // solved with the lengths at its end (PreviewPayout), Advance then starts from these.
  std::vector<double> payout_start_l0;
  const model::State* step_state = nullptr;

  // Create's steps.
  void Init(const model::Model& m, const model::Subanalysis& s, const DynamicOptions& o);
  bool CheckStart(const model::Model& m, const model::State& start, std::string* msg) const;
  void ApplyImpacts();
  void ApplyInit(model::State* start) const;
  bool CreatePayout(const model::State& start, const DynamicContext& context, Summary* failure);
  void StartPositions(model::State* start) const;
  bool StartMass(const model::Model& before, bool fresh, model::State* start, std::string* msg);
  bool StartTimeStep(bool fresh, model::State* start, std::string* msg);

  bool Setup(const model::State& start, const DynamicContext& context, Summary* failure);
  bool Rebuild(const model::State& state, const DynamicContext& context, Summary* failure);

  // A step.
  void BeginStep(model::State* state);
  TrialOutcome TryStep(double h, double t0, StepReport* report, TrialNorms* norms);
  bool ReduceStep(TrialOutcome out, double h, double t0, const TrialNorms& norms,
                  model::State* state, int* reductions, StepReport* report);
  void Accept(double t1, model::State* state);
  void ApplyLimits();
  void FinishStep(double h, model::State* state, StepReport* report);
  StepReport StepImpl(model::State* state, double max_dt);

  // Payout.
  bool PreviewPayout(double t0, double t1);
  void UndoPreview();
  bool AdvancePayout(double t0, double t1, model::State* state, StepReport* report);
  bool AfterTopologyChange(model::State* state, StepReport* report);

  // AdvanceTo's inputs.
  bool SetMovedNodes(const StepInputs& inputs, model::State* state, StepReport* total);
  void SetLiveMotion(double t_end, const StepInputs& inputs, const model::State& state);
  void SetFlow(const StepInputs& inputs);
};

// --- Setting up -------------------------------------------------------------------------------

void Stepper::Impl::Init(const model::Model& m, const model::Subanalysis& s,
                         const DynamicOptions& o) {
  model = std::make_unique<model::Model>(m);
  sub = s;
  sub.type = model::SaoType::kDyn;
  sao_motions = sub.motions.size();
  options = o;
  label = sub.label.empty() ? std::string("DYN subanalysis") : sub.label;
  sub.label = label;
  integrator = MakeIntegrator(o.method);
}

bool Stepper::Impl::CheckStart(const model::Model& m, const model::State& start,
                               std::string* msg) const {
  const int nn = m.node_count();
  if (start.positions.size() != 3 * nn || start.velocities.size() != 3 * nn ||
      start.unstretched_lengths.size() != m.element_count() ||
      start.fixity.size() != static_cast<std::size_t>(3 * nn)) {
    *msg = label + ": the start state does not match the model";
    return false;
  }
  if (!m.flags.dynamics) {
    *msg = label + ": PROB JDYN = -1 (no mass and acceleration terms): DYN not allowed";
    return false;
  }
  return true;
}

void Stepper::Impl::ApplyImpacts() {
  // IOPT 1 adds the body to the model; IOPT 0 only its mass.
  for (const model::Impact& impact : sub.impacts) {
    model::BodyLocation loc;
    loc.body_index = impact.body;
    loc.node = model::NodeId{impact.node + 1};
    loc.record_index = -1;
    if (impact.adds_body) {
      model->body_locations.push_back(loc);
    } else {
      mass_only_bodies.push_back(loc);
    }
  }
}

void Stepper::Impl::ApplyInit(model::State* start) const {
  // INIT (7.1.5), in deck order.
  const int nn = model->node_count();
  for (const model::InitialVelocity& iv : sub.initial_velocities) {
    if (iv.all_nodes) {
      for (int nd = 0; nd < nn; ++nd) start->velocities.segment<3>(3 * nd) = iv.velocity;
      continue;
    }
    for (int nd = iv.first; nd <= iv.last; nd += iv.increment) {
      start->velocities.segment<3>(3 * nd) = iv.velocity;
    }
  }
}

bool Stepper::Impl::CreatePayout(const model::State& start, const DynamicContext& context,
                                 Summary* failure) {
  StaticContext pc;
  pc.setup_errors = context.setup_errors;
  pc.user_models = context.user_models;
  payout = Payout::Create(*model, sub, pc, start, options.payout, failure);
  if (!payout) return false;
  payout_start_l0.assign(static_cast<std::size_t>(payout->end_count()), 0.0);
  return true;
}

void Stepper::Impl::StartPositions(model::State* start) const {
  // Fixed components carry no velocity (INIT applies to the free ones).
  start->positions = problem->start_positions();
  for (int c = 0; c < n; ++c) {
    if (!problem->dofs().is_free(c) && !problem->is_prescribed(c)) start->velocities[c] = 0.0;
  }
}

bool Stepper::Impl::StartMass(const model::Model& before, bool fresh, model::State* start,
                              std::string* msg) {
  std::string why_mass;
  if (!ComputeMass(*start, &why_mass)) {
    *msg = label + ": " + why_mass;
    return false;
  }
  if (fresh && !sub.impacts.empty()) {
    // The impacts conserve momentum.
    const NodalMass m0 = ComputeNodalMass(before, *start, options.mass);
    for (const model::Impact& impact : sub.impacts) {
      const Vector3d& vib = impact.velocity;
      for (int j = 0; j < 3; ++j) {
        const int c = 3 * impact.node + j;
        if (!problem->dofs().is_free(c)) continue;
        const double mb = mass.diagonal[c], ma = m0.diagonal[c];
        if (mb > 0.0) start->velocities[c] = (ma * start->velocities[c] + (mb - ma) * vib[j]) / mb;
      }
    }
  }
  for (int c : problem->dofs().free_components()) {
    if (!(mass.diagonal[c] > 0.0)) {
      *msg = "IMPROPERLY DEFINED DYNAMIC PROBLEM COMPONENT " + Num(c + 1) + " HAS NO MASS";
      return false;
    }
  }
  return true;
}

bool Stepper::Impl::StartTimeStep(bool fresh, model::State* start, std::string* msg) {
  const model::State::StepControl& sc = start->step_control;
  if (!fresh && sc.time_step > 0.0) {
    dt = sc.time_step;
    dt_limit = sc.time_step_limit > 0.0 ? sc.time_step_limit : sc.time_step;
    good_steps = sc.good_steps;
    steps = sc.steps;
  } else {
    if (options.dt > 0.0) {
      dt = options.dt;
    } else {
      double est = 0.0;
      if (!EstimateStep(*start, integrator->estimate_factor(), &est)) {
        *msg = label + ": " + why;
        return false;
      }
      dt = est * options.dt_scale;
    }
    dt_limit = dt;
    good_steps = 0;
    steps = 0;
    start->step_control = model::State::StepControl{};
    start->step_control.last_output = start->time;
    start->step_control.last_save = start->time;
  }
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    *msg = label + ": the time step could not be determined (DT = " + Real(dt) + ")";
    return false;
  }
  start->step_control.time_step = dt;
  start->step_control.time_step_limit = dt_limit;
  start->step_control.good_steps = good_steps;
  start->step_control.steps = steps;
  return true;
}

bool Stepper::Impl::Setup(const model::State& start, const DynamicContext& context,
                          Summary* failure) {
  if (!Build(start, context, failure)) return false;
  integrator->Prepare(*this);
  return true;
}

bool Stepper::Impl::Rebuild(const model::State& state, const DynamicContext& context,
                            Summary* failure) {
  if (!Setup(state, context, failure)) return false;
  if (!ComputeMass(state, &why)) {
    failure->status = SolveStatus::kFailed;
    failure->messages.push_back(label + ": " + why);
    return false;
  }
  // The forces at the state: HHT's F_n (and the tensions).
  x = state.positions;
  v = state.velocities;
  if (state.accelerations.size() == n) a = state.accelerations;
  if (options.stiffness_damping != 0.0 && !TangentAt(x)) return false;
  if (!Forces(state.time, 0.0, x, v, &f, true)) {
    failure->status = SolveStatus::kFailed;
    failure->messages.push_back(label + ": " + why);
    return false;
  }
  f_prev = f;
  return true;
}

// --- A step -----------------------------------------------------------------------------------

void Stepper::Impl::BeginStep(model::State* state) {
  x0 = state->positions;
  v0 = state->velocities;
  if (state->accelerations.size() == n) {
    a0 = state->accelerations;
  } else {
    a0.setZero();
  }
  if (state->viscous_tensions.size() == ne) {
    visc_start = state->viscous_tensions;
  } else {
    visc_start.setZero();
  }
  StoreStartLengths(x0);
  problem->SaveLimits();
  step_state = state;
  if (payout && payout->end_count() > 0) {
    for (std::size_t i = 0; i < live_rates.size() && static_cast<int>(i) < payout->end_count();
         ++i) {
      payout->SetRate(static_cast<int>(i), live_rates[i]);
    }
    for (int i = 0; i < payout->end_count(); ++i) {
      const int e = payout->status(i).payout_element.index();
      payout_start_l0[static_cast<std::size_t>(i)] = state->unstretched_lengths[e];
    }
  }
}

TrialOutcome Stepper::Impl::TryStep(double h, double t0, StepReport* report, TrialNorms* norms) {
  const double t1 = t0 + h;
  x = x0;
  v = v0;
  a = a0;
  visc = visc_start;
  if (!PreviewPayout(t0, t1)) return TrialOutcome::kFailed;
  SetPrescribed(t1, h);
  return integrator->Try(TrialStep{h, t1, dt_limit}, this, report, norms);
}

bool Stepper::Impl::ReduceStep(TrialOutcome out, double h, double t0, const TrialNorms& norms,
                               model::State* state, int* reductions, StepReport* report) {
  problem->RestoreLimits();
  UndoPreview();
  integrator->Invalidate();
  if (out == TrialOutcome::kFailed) {
    report->status = SolveStatus::kFailed;
    report->messages.push_back(why);
    report->messages.push_back(NotConverging(t0 + h, h, norms));
    return false;
  }
  report->messages.push_back("DIVERGING NONLINEAR ITERATION AT TIME " + Real(t0 + h) + " STEP " +
                             Num(steps + 1) + " WITH A TIME INCREMENT OF " + Real(h) +
                             " LAST TWO NORMS " + Real(norms.previous) + " " + Real(norms.last) +
                             " KOUNT = " + Num(norms.kount));
  if (options.step_growth == model::StepGrowth::kForced ||
      *reductions >= options.divergence_trials) {
    report->status = SolveStatus::kFailed;
    report->messages.push_back(NotConverging(t0 + h, h, norms));
    return false;
  }
  // A new upper bound from the state at the step's start, and a halved step.
  double est = 0.0;
  const bool have_est = EstimateStep(*state, integrator->estimate_factor(), &est);
  double reduced = 0.5 * h;
  if (have_est && est > 0.0) reduced = std::min(reduced, est * options.dt_scale);
  ++*reductions;
  ++report->reductions;
  dt = reduced;
  dt_limit = std::min(dt_limit, std::max(reduced, have_est ? est * options.dt_scale : reduced));
  good_steps = 0;
  report->messages.push_back("TIME STEP REDUCED TO " + Real(std::min(dt, h)) + " ON STEP " +
                             Num(steps + 1) + " NORM = " + Real(norms.last));
  return true;
}

StepReport Stepper::Impl::StepImpl(model::State* state, double max_dt) {
  StepReport report;
  report.time = state->time;
  double h = dt;
  if (max_dt > 0.0 && max_dt < dt * (1.0 - kWholeStep)) h = max_dt;
  const double t0 = state->time;
  BeginStep(state);
  int reductions = 0;
  for (;;) {
    TrialNorms norms;
    const TrialOutcome out = TryStep(h, t0, &report, &norms);
    if (out == TrialOutcome::kConverged) break;
    if (!ReduceStep(out, h, t0, norms, state, &reductions, &report)) return report;
    h = std::min(dt, h);
  }
  Accept(t0 + h, state);
  if (payout && payout->end_count() > 0 && !AdvancePayout(t0, t0 + h, state, &report)) {
    report.status = SolveStatus::kFailed;
    return report;
  }
  FinishStep(h, state, &report);
  return report;
}

void Stepper::Impl::ApplyLimits() {
  const DofMap& dofs = problem->dofs();
  // Impose where a free node crossed (contact: its velocity and acceleration components
  // zeroed), release where the net pull off the limit exceeds RELFAC times the external loads
  // (6.10 note 3).
  for (int c = 0; c < n; ++c) free_before[c] = dofs.is_free(c);
  const LimitChange imposed = problem->ImposeLimits(&x);
  if (imposed.any()) {
    for (int c = 0; c < n; ++c) {
      if (free_before[c] && !problem->dofs().is_free(c)) {
        v[c] = 0.0;
        a[c] = 0.0;
      }
    }
  }
  if (problem->imposed_limit_count() == 0) return;
  // Element forces E at the nodes (tension and damping), the external X = R − E.
  elem_force.setZero();
  const std::vector<double>& tens = problem->last_tensions();
  for (int e = 0; e < ne; ++e) {
    const ElementInfo& info = elements[static_cast<std::size_t>(e)];
    if (!info.straight || !problem->active(e)) continue;
    const Vector3d d = x.segment<3>(3 * info.b) - x.segment<3>(3 * info.a);
    const double l = d.norm();
    if (!(l > 0.0)) continue;
    const double t = tens[static_cast<std::size_t>(e)] + (any_damping ? damp_tension[e] : 0.0);
    elem_force.segment<3>(3 * info.a) += t * d / l;
    elem_force.segment<3>(3 * info.b) -= t * d / l;
  }
  for (int c = 0; c < n; ++c) rmod[c] = f[c] + (relfac[c] - 1.0) * (f[c] - elem_force[c]);
  problem->ReleaseLimits(rmod);
}

void Stepper::Impl::Accept(double t1, model::State* state) {
  ApplyLimits();
  state->time = t1;
  state->positions = x;
  state->velocities = v;
  state->accelerations = a;
  const std::vector<double>& tens = problem->last_tensions();
  if (state->tensions.size() != ne) state->tensions.resize(ne);
  for (int e = 0; e < ne; ++e) {
    state->tensions[e] = tens[static_cast<std::size_t>(e)] + (any_damping ? damp_tension[e] : 0.0);
    state->unstretched_lengths[e] = problem->unstretched_length(e);
    state->active[static_cast<std::size_t>(e)] = problem->active(e);
  }
  const std::vector<model::Constraint>& fix = problem->fixity();
  for (int c = 0; c < n; ++c) state->fixity[static_cast<std::size_t>(c)] = fix[c];
  if (any_damping) state->viscous_tensions = visc;
  f_prev = f;
}

void Stepper::Impl::FinishStep(double h, model::State* state, StepReport* report) {
  ++steps;
  ++report->substeps;
  report->dt = h;
  report->time = state->time;
  // Growth after JMPDT converged steps at a reduced step (never above the limit). The iterated
  // Newmark's limit, lowered by a reduction, doubles back towards a given DT after
  // kBoundRecoverySteps converged steps at it (doc/extensions.md); DIM's and RFB's keep it for
  // the rest of the SAO, as the manual's do.
  if (h == dt) ++good_steps;
  if (options.step_growth == model::StepGrowth::kAfterGoodSteps) {
    if (dt < dt_limit && good_steps >= options.good_steps_before_growth) {
      dt = std::min(2.0 * dt, dt_limit);
      good_steps = 0;
      report->messages.push_back("NEW STEP SIZE = " + Real(dt));
    } else if (options.method == DynamicMethod::kNewmarkIterated && dt == dt_limit &&
               dt_limit < options.dt && good_steps >= kBoundRecoverySteps) {
      dt_limit = std::min(2.0 * dt_limit, options.dt);
      dt = dt_limit;
      good_steps = 0;
      report->messages.push_back("NEW STEP SIZE = " + Real(dt));
    }
  }
  state->step_control.time_step = dt;
  state->step_control.time_step_limit = dt_limit;
  state->step_control.reductions = 0;
  state->step_control.good_steps = good_steps;
  state->step_control.steps = steps;
}

// --- Payout -----------------------------------------------------------------------------------

bool Stepper::Impl::AdvancePayout(double t0, double t1, model::State* state, StepReport* report) {
  // The payout ends advance after the accepted step, which was solved with the lengths at its
  // end (PreviewPayout): Advance starts from the lengths at the step's start and gives the
  // same lengths (and performs the events due at t1 on the converged state).
  for (int i = 0; i < payout->end_count(); ++i) {
    const int e = payout->status(i).payout_element.index();
    state->unstretched_lengths[e] = payout_start_l0[static_cast<std::size_t>(i)];
  }
  if (!payout->Advance(t0, t1, model.get(), state, &payout_report, &why)) {
    report->messages.push_back(label + ": " + why);
    return false;
  }
  if (payout_report.topology_changed()) return AfterTopologyChange(state, report);
  for (int i = 0; i < payout->end_count(); ++i) {
    const int e = payout->status(i).payout_element.index();
    problem->SetUnstretchedLength(e, state->unstretched_lengths[e]);
  }
  if (Update(*model, *state, options.mass, &mass)) InvertMass();
  for (const PayoutEvent& ev : payout_report.events) report->messages.push_back(ev.message);
  return true;
}

bool Stepper::Impl::AfterTopologyChange(model::State* state, StepReport* report) {
  // The new sizes, the MOVE handed to the new payout node, a new problem.
  const int n_new = 3 * model->node_count();
  const int ne_new = model->element_count();
  auto grow = [](VectorXd* vec, int size, const VectorXd* fill) {
    const int old = static_cast<int>(vec->size());
    if (old == size) return;
    vec->conservativeResize(size);
    for (int i = old; i < size; ++i) (*vec)[i] = fill != nullptr ? (*fill)[i] : 0.0;
  };
  grow(&state->accelerations, n_new, nullptr);
  grow(&origins, n_new, &state->positions);
  if (state->viscous_tensions.size() > 0) grow(&state->viscous_tensions, ne_new, nullptr);
  for (const PayoutEvent& ev : payout_report.events) {
    report->messages.push_back(ev.message);
    if (ev.old_payout_node == ev.new_payout_node) continue;
    for (model::PrescribedMotion& pm : sub.motions) {
      if (pm.component / 3 == ev.old_payout_node.index()) {
        pm.component = 3 * ev.new_payout_node.index() + pm.component % 3;
      }
    }
    const int o = 3 * ev.old_payout_node.index(), nw = 3 * ev.new_payout_node.index();
    for (int j = 0; j < 3; ++j) origins[nw + j] = origins[o + j];
    for (Live& l : live) {
      if (l.node == ev.old_payout_node.index()) l.node = ev.new_payout_node.index();
    }
  }
  state->move_origins = origins;
  DynamicContext ctx;
  ctx.user_models = user_models;
  Summary failure;
  if (!Rebuild(*state, ctx, &failure)) {
    for (std::string& m : failure.messages) report->messages.push_back(std::move(m));
    return false;
  }
  // The accelerations from the equations of motion at the new configuration.
  ApplyMinv(f, &a);
  for (int c = 0; c < n; ++c) {
    if (!problem->dofs().is_free(c)) a[c] = state->accelerations[c];
  }
  state->accelerations = a;
  report->topology_changed = true;
  report->rebuilt = true;
  return true;
}

bool Stepper::Impl::PreviewPayout(double t0, double t1) {
  if (!payout || payout->end_count() == 0 || step_state == nullptr) return true;
  for (int i = 0; i < payout->end_count(); ++i) {
    const int e = payout->status(i).payout_element.index();
    double l0 = 0.0;
    if (!payout->PreviewLength(i, t0, t1, *step_state, &l0, &why)) return false;
    problem->SetUnstretchedLength(e, l0);
  }
  return true;
}

void Stepper::Impl::UndoPreview() {
  if (!payout || payout->end_count() == 0 || step_state == nullptr) return;
  for (int i = 0; i < payout->end_count(); ++i) {
    problem->SetUnstretchedLength(payout->status(i).payout_element.index(),
                                  payout_start_l0[static_cast<std::size_t>(i)]);
  }
}

// --- AdvanceTo's inputs -----------------------------------------------------------------------

bool Stepper::Impl::SetMovedNodes(const StepInputs& inputs, model::State* state,
                                  StepReport* total) {
  // The moved-node set: a change rebuilds the problem with MOVE records for the live nodes.
  bool same = inputs.moved.size() == live.size();
  for (std::size_t i = 0; same && i < inputs.moved.size(); ++i) {
    same = inputs.moved[i].node - 1 == live[i].node;
  }
  if (same) return true;
  sub.motions.resize(sao_motions);
  live.clear();
  for (const StepInputs::Motion& m : inputs.moved) {
    if (m.node < 1 || m.node > model->node_count()) {
      total->status = SolveStatus::kFailed;
      total->messages.push_back(label + ": moved node " + Num(m.node) + " is not defined");
      return false;
    }
    for (int j = 0; j < 3; ++j) {
      model::PrescribedMotion pm;
      pm.component = 3 * (m.node - 1) + j;
      pm.motion = model::MotionCode::kDisplacement;
      sub.motions.push_back(pm);
    }
    Live l;
    l.node = m.node - 1;
    live.push_back(l);
  }
  DynamicContext ctx;
  ctx.user_models = user_models;
  Summary failure;
  if (!Rebuild(*state, ctx, &failure)) {
    total->status = SolveStatus::kFailed;
    total->messages = failure.messages;
    return false;
  }
  total->rebuilt = true;
  return true;
}

void Stepper::Impl::SetLiveMotion(double t_end, const StepInputs& inputs,
                                  const model::State& state) {
  for (std::size_t i = 0; i < inputs.moved.size(); ++i) {
    Live& l = live[i];
    const int c = 3 * l.node;
    l.p0 = state.positions.segment<3>(c);
    l.v0 = state.velocities.segment<3>(c);
    l.a0 = state.accelerations.size() == n ? Vector3d(state.accelerations.segment<3>(c))
                                           : Vector3d::Zero();
    l.p1 = inputs.moved[i].position;
    l.v1 = inputs.moved[i].velocity;
    l.a1 = inputs.moved[i].acceleration;
  }
  if (live_rates != inputs.payout_rate) live_rates = inputs.payout_rate;
  live_t0 = state.time;
  live_t1 = t_end;
  live_active = !live.empty();
}

void Stepper::Impl::SetFlow(const StepInputs& inputs) {
  if (inputs.uniform_flow) {
    flow = inputs.uniform_flow;
    if (profile != inputs.flow_depth_factor) profile = inputs.flow_depth_factor;
    if (!override_set) {
      InstallFlowOverride();
      override_set = true;
    }
  } else if (override_set) {
    problem->SetFlowOverride({});
    override_set = false;
  }
}

// --- Stepper ----------------------------------------------------------------------------------

Stepper::Stepper(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Stepper::Stepper(Stepper&&) noexcept = default;
Stepper& Stepper::operator=(Stepper&&) noexcept = default;
Stepper::~Stepper() = default;

std::optional<Stepper> Stepper::Create(const model::Model& model, const model::Subanalysis& sub,
                                       const DynamicOptions& options, const DynamicContext& context,
                                       model::State* start, Summary* failure) {
  Summary local;
  if (failure == nullptr) failure = &local;
  *failure = Summary{};
  auto impl = std::make_unique<Impl>();
  Impl& s = *impl;
  s.Init(model, sub, options);
  auto fail = [&](const std::string& m) -> std::optional<Stepper> {
    failure->status = SolveStatus::kFailed;
    if (!m.empty()) failure->messages.push_back(m);
    return std::nullopt;
  };
  std::string why;
  if (!options.IsValid(&why)) return fail(s.label + ": " + why);
  if (!s.CheckStart(model, *start, &why)) return fail(why);
  const bool fresh = !context.continuation;
  if (fresh) {
    start->time = options.t0;
    s.ApplyImpacts();
    s.ApplyInit(start);
  }
  if (!s.Setup(*start, context, failure)) return fail("");
  if (!s.CreatePayout(*start, context, failure)) return fail("");
  if (fresh) s.StartPositions(start);
  // MOVE code 1 origins: the run's start positions (kept by a continuation).
  if (fresh || start->move_origins.size() != s.n) start->move_origins = start->positions;
  s.origins = start->move_origins;
  if (!s.StartMass(model, fresh, start, &why)) return fail(why);
  // Start accelerations (or the continuation's), and F_n.
  if (!fresh && start->accelerations.size() == s.n) {
    if (!s.Rebuild(*start, context, failure)) return fail("");
  } else if (!s.StartAccelerations(start)) {
    return fail(s.label + ": " + s.why);
  }
  if (!s.StartTimeStep(fresh, start, &why)) return fail(why);
  if (start->tensions.size() != s.ne) start->tensions.setZero(s.ne);
  const std::vector<double>& tens = s.problem->last_tensions();
  for (int e = 0; e < s.ne; ++e) start->tensions[e] = tens[static_cast<std::size_t>(e)];
  failure->status = SolveStatus::kCompleted;
  return Stepper(std::move(impl));
}

StepReport Stepper::Step(model::State* state, double max_dt) {
  impl_->live_active = false;
  impl_->live_rates.clear();
  return impl_->StepImpl(state, max_dt);
}

StepReport Stepper::AdvanceTo(double t_end, const StepInputs& inputs, model::State* state) {
  Impl& s = *impl_;
  StepReport total;
  total.time = state->time;
  if (!s.SetMovedNodes(inputs, state, &total)) return total;
  s.SetLiveMotion(t_end, inputs, *state);
  s.SetFlow(inputs);
  while (t_end - state->time > kWholeStep * s.dt) {
    // Equal sub-steps of at most Δt over what remains (no sliver of a last step).
    const double remaining = t_end - state->time;
    const double count = std::ceil(remaining / s.dt - kWholeStep);
    StepReport r = s.StepImpl(state, count > 1.0 ? remaining / count : remaining);
    total.substeps += r.substeps;
    total.iterations += r.iterations;
    total.reductions += r.reductions;
    if (!r.messages.empty()) {
      total.messages.insert(total.messages.end(), r.messages.begin(), r.messages.end());
    }
    total.time = state->time;
    if (r.failed()) {
      total.status = SolveStatus::kFailed;
      break;
    }
    total.dt = r.dt;
    total.residual = r.residual;
  }
  s.live_active = false;
  return total;
}

const model::Model& Stepper::model() const { return *impl_->model; }
const DynamicOptions& Stepper::options() const { return impl_->options; }
const NodalMass& Stepper::mass() const { return impl_->mass; }
double Stepper::time_step() const { return impl_->dt; }
double Stepper::time_step_limit() const { return impl_->dt_limit; }

double Stepper::EstimateTimeStep(const model::State& state) {
  double est = 0.0;
  if (!impl_->EstimateStep(state, impl_->integrator->estimate_factor(), &est)) return 0.0;
  return est;
}

std::vector<Reaction> Stepper::Reactions(const model::State& state) {
  Impl& s = *impl_;
  std::vector<Reaction> out;
  VectorXd r = VectorXd::Zero(s.n);
  VectorXd xs = state.positions, vs = state.velocities;
  // The Maxwell tensions of `state` (Forces at h = 0 takes them from visc_start; the next
  // step resets visc_start from its own start state).
  if (state.viscous_tensions.size() == s.ne) {
    s.visc_start = state.viscous_tensions;
  } else {
    s.visc_start.setZero(s.ne);
  }
  if (!s.Forces(state.time, 0.0, xs, vs, &r, true)) return out;
  if (state.accelerations.size() == s.n) {
    for (int i = 0; i < s.model->node_count(); ++i) {
      r.segment<3>(3 * i) -=
          s.mass.blocks[static_cast<std::size_t>(i)] * state.accelerations.segment<3>(3 * i);
    }
  }
  return s.problem->Reactions(r);
}

double Stepper::KineticEnergy(const model::State& state) const {
  const Impl& s = *impl_;
  double e = 0.0;
  const int nn = s.model->node_count();
  for (int i = 0; i < nn; ++i) {
    const Vector3d vi = state.velocities.segment<3>(3 * i);
    e += 0.5 * vi.dot(s.mass.blocks[static_cast<std::size_t>(i)] * vi);
  }
  return e;
}

double Stepper::ElasticEnergy(const model::State& state) const {
  const Impl& s = *impl_;
  double e = 0.0;
  constexpr int kIntervals = 32;
  for (int el = 0; el < s.ne; ++el) {
    const Impl::ElementInfo& info = s.elements[static_cast<std::size_t>(el)];
    if (!info.straight || !state.active[static_cast<std::size_t>(el)]) continue;
    const double l0 = state.unstretched_lengths[el];
    if (!(l0 > 0.0)) continue;
    const double l =
        (state.positions.segment<3>(3 * info.b) - state.positions.segment<3>(3 * info.a)).norm();
    const double eps = (l - l0) / l0;
    const double hstep = eps / kIntervals;
    double sum = 0.0;
    for (int q = 0; q <= kIntervals; ++q) {
      const double w = (q == 0 || q == kIntervals) ? 1.0 : (q % 2 == 1 ? 4.0 : 2.0);
      sum += w * info.law->Tension(q * hstep, info.compression);
    }
    e += l0 * sum * hstep / 3.0;
  }
  return e;
}

}  // namespace seadyn::solve
