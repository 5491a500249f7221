// The force model's creation, DOF map, load factors, payout changes and the State it reports.
// The setup is in force_model_setup.cc, the residual and tangent in force_model_assembly.cc,
// the drag in force_model_drag.cc, the limits and the elastic seabed in force_model_limits.cc.

#include "seadyn/solve/force_model.h"

#include <algorithm>
#include <string>
#include <utility>

#include "seadyn/model/environment.h"
#include "seadyn/physics/user_models.h"

namespace seadyn::solve {

using model::Constraint;
using physics::RampFactor;

// ---------------------------------------------------------------------------------------------
// DofMap

DofMap::DofMap(const std::vector<bool>& free) { Assign(free); }

void DofMap::Assign(const std::vector<bool>& free) {
  equation_.resize(free.size());
  free_components_.clear();
  free_components_.reserve(free.size());
  for (std::size_t c = 0; c < free.size(); ++c) {
    if (free[c]) {
      equation_[c] = static_cast<int>(free_components_.size());
      free_components_.push_back(static_cast<int>(c));
    } else {
      equation_[c] = -1;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Creation

ForceModel::ForceModel() = default;
ForceModel::ForceModel(ForceModel&&) noexcept = default;
ForceModel& ForceModel::operator=(ForceModel&&) noexcept = default;
ForceModel::~ForceModel() = default;

std::optional<ForceModel> ForceModel::Create(const model::Model& model,
                                             const model::Subanalysis& sub,
                                             const StaticContext& context,
                                             const model::State& start, Summary* failure) {
  ForceModel p;
  p.model_ = &model;
  Summary local;
  Summary* summary = failure != nullptr ? failure : &local;
  if (!p.Setup(sub, context, start, summary)) {
    summary->status = SolveStatus::kFailed;
    return std::nullopt;
  }
  return std::optional<ForceModel>(std::move(p));
}

std::string ForceModel::ComponentName(int c) {
  static const char* const kNames[] = {"X", "Y", "Z"};
  return "node " + std::to_string(c / 3 + 1) + ", direction " + kNames[c % 3];
}

void ForceModel::RebuildDofs() {
  const int nc = component_count();
  std::vector<bool>& free = constraints_.free;
  free.resize(static_cast<std::size_t>(nc));
  for (int c = 0; c < nc; ++c) {
    free[static_cast<std::size_t>(c)] =
        constraints_.fixity[static_cast<std::size_t>(c)] == Constraint::kFree &&
        !is_prescribed(c) &&
        !(c < static_cast<int>(constraints_.held_by_body.size()) &&
          constraints_.held_by_body[static_cast<std::size_t>(c)]);
  }
  constraints_.dofs.Assign(free);
}

// ---------------------------------------------------------------------------------------------
// Load factors and prescribed motion

LoadFactors ForceModel::FactorsAt(double load_factor) const {
  LoadFactors f;
  f.gravity = RampFactor(loads_.gravity_ramp, load_factor);
  for (int s = 0; s < 3; ++s) {
    f.sets[static_cast<std::size_t>(s)] =
        RampFactor(loads_.set_ramps[static_cast<std::size_t>(s)], load_factor);
  }
  f.fluid = RampFactor(loads_.fluid_ramp, load_factor);
  f.current = RampFactor(surface_.current_ramp(), load_factor);
  f.wind = RampFactor(surface_.wind_ramp(), load_factor);
  return f;
}

void ForceModel::ApplyPrescribed(double load_factor, Eigen::VectorXd* x) const {
  if (time_domain_) return;  // DYN/TSSS: the caller sets them from the TFUNs
  for (const PrescribedComponent& p : constraints_.prescribed) {
    if (p.motion != model::MotionCode::kDisplacement) continue;  // MODE: held at the start
    (*x)[p.component] = p.start + RampFactor(p.ramp, load_factor) * p.amplitude;
  }
  rigid_.Position(x);  // the slaves follow their bodies
}

bool ForceModel::EvaluateTfun(int index, double time, physics::TimeFunctionValue* out,
                              std::string* why) {
  if (index < 0) {
    *out = physics::TimeFunctionValue{1.0, 0.0, 0.0};
    return true;
  }
  return physics::EvaluateTimeFunction(model_->time_functions[static_cast<std::size_t>(index)],
                                       time, flow_.user.get(), out, why);
}

bool ForceModel::TimeFactors(double time, LoadFactors* factors, std::string* why) {
  if (!time_domain_) {
    *factors = FactorsAt(1.0);
    return true;
  }
  *factors = LoadFactors{};
  physics::TimeFunctionValue f;
  for (int s = 0; s < 3; ++s) {
    if (!EvaluateTfun(loads_.set_tfun[static_cast<std::size_t>(s)], time, &f, why)) return false;
    factors->sets[static_cast<std::size_t>(s)] = f.value;
  }
  if (!EvaluateTfun(loads_.flow_tfun, time, &f, why)) return false;
  factors->flow = f.value;
  return true;
}

bool ForceModel::PrescribedFunction(int i, double time, physics::TimeFunctionValue* out,
                                    std::string* why) {
  return EvaluateTfun(constraints_.prescribed[static_cast<std::size_t>(i)].time_function, time, out,
                      why);
}

// ---------------------------------------------------------------------------------------------
// Gravity and payout changes

void ForceModel::SetupGravity(const model::State& start) {
  // Straight elements and bodies, constant over the SAO.
  const model::Model& m = *model_;
  loads_.gravity = Eigen::VectorXd::Zero(component_count());
  if (m.flags.gravity.active()) {
    for (int e = 0; e < m.element_count(); ++e) {
      const ElementData& d = elements_[static_cast<std::size_t>(e)];
      if (!d.active || d.kind == model::ElementKind::kCatenary) continue;
      const Eigen::Vector3d w =
          model::ElementGravityLoad(m, m.elements[static_cast<std::size_t>(e)], d.l0);
      loads_.gravity.segment<3>(3 * d.a) += 0.5 * w;
      loads_.gravity.segment<3>(3 * d.b) += 0.5 * w;
    }
    // Reading: a body's medium is the fluid at its node's start-of-SAO position (environment.h).
    for (const model::BodyLocation& bl : m.body_locations) {
      const model::Body& body = m.bodies[static_cast<std::size_t>(bl.body_index)];
      const Eigen::Vector3d p = start.positions.segment<3>(3 * bl.node.index());
      loads_.gravity.segment<3>(3 * bl.node.index()) +=
          model::BodyGravityLoad(m, body, model::FluidIndexAt(m, p));
    }
  }
  if (loads_.gravity_ramp != model::Ramp::kHold && loads_.gravity.squaredNorm() > 0.0) {
    loads_.incremental = true;
  }
  for (const PointLoad& l : loads_.points) {
    if (loads_.set_ramps[static_cast<std::size_t>(l.set)] != model::Ramp::kHold) {
      loads_.incremental = true;
    }
  }
}

void ForceModel::AddElementGravity(int e, double sign) {
  const ElementData& d = elements_[static_cast<std::size_t>(e)];
  if (!d.active || d.kind == model::ElementKind::kCatenary || !model_->flags.gravity.active()) {
    return;
  }
  const Eigen::Vector3d w =
      model::ElementGravityLoad(*model_, model_->elements[static_cast<std::size_t>(e)], d.l0);
  loads_.gravity.segment<3>(3 * d.a) += 0.5 * sign * w;
  loads_.gravity.segment<3>(3 * d.b) += 0.5 * sign * w;
}

void ForceModel::SetUnstretchedLength(int element, double l0) {
  AddElementGravity(element, -1.0);
  elements_[static_cast<std::size_t>(element)].l0 = l0;
  AddElementGravity(element, 1.0);
}

void ForceModel::SetActive(int element, bool active) {
  if (elements_[static_cast<std::size_t>(element)].active == active) return;
  AddElementGravity(element, -1.0);
  elements_[static_cast<std::size_t>(element)].active = active;
  AddElementGravity(element, 1.0);
  if (!active) assembly_.element_tension[static_cast<std::size_t>(element)] = 0.0;
}

void ForceModel::MovePrescribed(int from_node, int to_node) {
  if (from_node == to_node) return;
  std::vector<PrescribedComponent>& prescribed = constraints_.prescribed;
  std::vector<int>& index = constraints_.prescribed_index;
  for (std::size_t i = 0; i < prescribed.size(); ++i) {
    PrescribedComponent& p = prescribed[i];
    if (p.component / 3 != from_node) continue;
    const int c = 3 * to_node + p.component % 3;
    index[static_cast<std::size_t>(p.component)] = -1;
    index[static_cast<std::size_t>(c)] = static_cast<int>(i);
    p.component = c;
  }
  RebuildDofs();
}

// ---------------------------------------------------------------------------------------------
// Results

double ForceModel::LastMaxTension() const {
  double t = 0.0;
  for (double v : assembly_.element_tension) t = std::max(t, v);
  return t;
}

std::vector<Reaction> ForceModel::Reactions(const Eigen::VectorXd& r) const {
  std::vector<Reaction> out;
  std::vector<int> body_of_angle(static_cast<std::size_t>(model_->node_count()), -1);
  for (std::size_t b = 0; b < rigid_.bodies().size(); ++b) {
    body_of_angle[static_cast<std::size_t>(rigid_.bodies()[b].angle)] = static_cast<int>(b);
  }
  for (int n = 0; n < model_->node_count(); ++n) {
    if (rigid_.slave_index(n) >= 0) continue;  // its force is its body's
    bool any = false;
    Reaction rc;
    rc.node = model::NodeId::FromIndex(n);
    for (int j = 0; j < 3; ++j) {
      const int c = 3 * n + j;
      if (!constraints_.dofs.is_free(c)) {
        any = true;
        rc.force[j] = -r[c];
      }
    }
    const int b = body_of_angle[static_cast<std::size_t>(n)];
    if (any && b >= 0) {
      // A held angle: the constraint's generalised force on θ as the moment about the body's
      // reference point (doc/readings.md), at its held components.
      const Eigen::Vector3d m = rigid_.Moment(b, rc.force);
      for (int j = 0; j < 3; ++j) rc.force[j] = constraints_.dofs.is_free(3 * n + j) ? 0.0 : m[j];
      rc.moment = true;
    }
    if (any) out.push_back(rc);
  }
  return out;
}

model::State ForceModel::MakeState(double load_factor, const Eigen::VectorXd& x) {
  model::State s = start_;
  s.time = load_factor;
  s.positions = x;
  s.velocities = Eigen::VectorXd::Zero(x.size());
  for (int e = 0; e < element_count(); ++e) {
    s.unstretched_lengths[e] = elements_[static_cast<std::size_t>(e)].l0;
    s.active[static_cast<std::size_t>(e)] = elements_[static_cast<std::size_t>(e)].active;
  }
  rigid_.Position(&s.positions);  // the slaves where their bodies put them
  Tensions(x, &s.tensions);
  // The fixity persists (FIX/FREE, limits); MOVE components keep their own code in the
  // fixity, which is the code before the MOVE superseded it (7.1.9 note 6).
  s.fixity = constraints_.fixity;
  return s;
}

}  // namespace seadyn::solve
