// The force model's setup from the resolved subanalysis: the checks, FIX/FREE, MOVE, the
// loads and their variation, the element data, gravity, the flow field and the drag models,
// the limits.

#include <algorithm>
#include <cmath>
#include <string>

#include "seadyn/model/environment.h"
#include "seadyn/physics/drag.h"
#include "seadyn/physics/user_models.h"
#include "seadyn/solve/force_model.h"

namespace seadyn::solve {

namespace {

using model::Ramp;
using physics::RampFactor;

std::string Num(int n) { return std::to_string(n); }

}  // namespace

bool ForceModel::Setup(const model::Subanalysis& sub, const StaticContext& context,
                       const model::State& start, Summary* summary) {
  SetupErrors errors(&context.setup_errors, summary != nullptr ? &summary->messages : nullptr);
  label_ = sub.label;
  const bool is_static = sub.type == model::SaoType::kDead || sub.type == model::SaoType::kLive;
  time_domain_ = sub.time_domain();
  heading_sweep_ = sub.type == model::SaoType::kLive && sub.steps.heading_increment != 0.0;
  if (!CheckSubanalysis(sub, is_static, start, &errors)) return false;
  CheckNotSupported(is_static || sub.type == model::SaoType::kMode, &errors);
  rigid_.Setup(*model_);
  for (const std::string& e : rigid_.errors()) errors.Add(label_ + ": " + e);
  std::vector<std::string> surface_errors;
  if (!surface_.Setup(*model_, sub, rigid_, &surface_errors)) {
    for (const std::string& e : surface_errors) errors.Add(label_ + ", " + e);
  }
  on_surface_.assign(static_cast<std::size_t>(model_->node_count()), false);
  if (errors.any()) return false;
  if (surface_.has_flow() && (surface_.current_ramp() != model::Ramp::kHold ||
                              surface_.wind_ramp() != model::Ramp::kHold)) {
    loads_.incremental = true;
  }
  constraints_.held_by_body.assign(static_cast<std::size_t>(3 * model_->node_count()), false);
  for (int c : rigid_.held_components())
    constraints_.held_by_body[static_cast<std::size_t>(c)] = true;

  start_ = start;
  start_positions_ = start.positions;
  start_load_factor_ = is_static && std::isfinite(context.start_load_factor)
                           ? std::clamp(context.start_load_factor, 0.0, 1.0)
                           : 0.0;
  constraints_.fixity = start.fixity;
  SetupFixity(sub);
  flow_.user_models =
      context.user_models != nullptr ? context.user_models : model_->user_models.get();
  SetupMoves(sub, start);
  SetupLoads(sub);
  SetupElements(start);
  SetupGravity(start);
  SetupFlow(sub);
  // A user time function (MOVE, LVAR, CURR TFUNs) needs the user models' evaluator.
  bool needs_user_tfun = false;
  const auto user_tfun = [&](int index) {
    if (index >= 0 && model_->time_functions[static_cast<std::size_t>(index)].code < 0) {
      needs_user_tfun = true;
    }
  };
  for (const PrescribedComponent& p : constraints_.prescribed) user_tfun(p.time_function);
  for (int index : loads_.set_tfun) user_tfun(index);
  user_tfun(loads_.flow_tfun);
  SetupDragModels(needs_user_tfun, &errors);
  if (errors.any()) return false;
  kinematics_.time = time_domain_ && sub.time ? sub.time->t0 : 0.0;
  if (!SetupFlowOnce(&errors)) return false;

  SetupLimits();
  if (!CheckSeabedAreas(&errors)) return false;
  // Initial imposition: a node at its limit (within TOLIM) or beyond is put on it.
  ApplyPrescribed(start_load_factor_, &start_positions_);
  kinematics_.time = time_domain_ && sub.time ? sub.time->t0 : 0.0;
  RebuildDofs();
  ImposeLimitsImpl(&start_positions_, /*at_start=*/true);
  SetupAssembly();
  return true;
}

bool ForceModel::CheckSubanalysis(const model::Subanalysis& sub, bool is_static,
                                  const model::State& start, SetupErrors* errors) {
  const model::Model& m = *model_;
  const int nn = m.node_count();
  const int ne = m.element_count();
  const int nc = 3 * nn;
  if (!is_static && !time_domain_ && sub.type != model::SaoType::kMode) {
    errors->Add(label_ +
                ": the structure's force model needs a DEAD, LIVE, TSSS, DYN or MODE "
                "subanalysis");
    return false;
  }
  if (is_static && sub.method == model::SolutionMethod::kDim) {
    errors->Add(label_ + ": DIM is a dynamic method (section 7.1.14)");
    return false;
  }
  // The start state must match the model.
  if (start.positions.size() != nc || start.unstretched_lengths.size() != ne ||
      start.tensions.size() != ne || static_cast<int>(start.active.size()) != ne ||
      static_cast<int>(start.fixity.size()) != nc) {
    errors->Add(label_ + ": the start state does not match the model (" + Num(nn) + " nodes, " +
                Num(ne) + " elements)");
    return false;
  }
  for (int c = 0; c < nc; ++c) {
    if (!std::isfinite(start.positions[c])) {
      errors->Add(label_ + ": the start position of " + ComponentName(c) +
                  " is not a finite number");
      return false;
    }
  }
  // The subanalysis must be resolved for this model (or one that grew from it by payout).
  for (const model::FixityChange& f : sub.fixity) {
    if (f.component < 0 || f.component >= nc) {
      errors->Add(label_ + ": a FIX or FREE component is outside the model");
      return false;
    }
  }
  for (const model::PrescribedMotion& p : sub.motions) {
    if (p.component < 0 || p.component >= nc) {
      errors->Add(label_ + ": a MOVE component is outside the model");
      return false;
    }
  }
  for (const model::PointLoad& l : sub.loads) {
    if (l.component < 0 || l.component >= nc || l.set < 0 || l.set > 2) {
      errors->Add(label_ + ": a LOAD component is outside the model");
      return false;
    }
  }
  return true;
}

void ForceModel::CheckNotSupported(bool bodies_supported, SetupErrors* errors) {
  const model::Model& m = *model_;
  if (!bodies_supported && (m.slave_count > 0 || !m.rigid_bodies.empty())) {
    int first = -1;
    for (const model::Node& node : m.nodes) {
      if (node.role != model::NodeRole::kPoint) {
        first = node.id.number;
        break;
      }
    }
    errors->Add(label_ +
                ": slave nodes and rigid bodies (ships and mooring buoys, NODE "
                "constraint codes N > 3, SHIP) are supported in DEAD, LIVE and MODE only yet" +
                (first > 0 ? " (node " + Num(first) + ")" : std::string()));
  }
}

void ForceModel::SetupFixity(const model::Subanalysis& sub) {
  // FIX and FREE in deck order.
  for (const model::FixityChange& f : sub.fixity) {
    constraints_.fixity[static_cast<std::size_t>(f.component)] = f.code;
  }
}

void ForceModel::SetupMoves(const model::Subanalysis& sub, const model::State& start) {
  // Prescribed displacements (motion code 1; DYN/TSSS also velocities, accelerations).
  std::vector<PrescribedComponent>& prescribed = constraints_.prescribed;
  std::vector<int>& index = constraints_.prescribed_index;
  index.assign(static_cast<std::size_t>(component_count()), -1);
  for (const model::PrescribedMotion& pm : sub.motions) {
    const int c = pm.component;
    PrescribedComponent pr;
    pr.component = c;
    pr.motion = pm.motion;
    pr.start = start.positions[c];
    pr.amplitude = pm.amplitude;
    pr.variation = pm.variation;
    pr.ramp = time_domain_ ? Ramp::kHold : pm.ramp;
    pr.time_function = time_domain_ ? pm.time_function : -1;
    if (time_domain_) {
      loads_.incremental = true;
    } else if (start_load_factor_ > 0.0) {
      // A continued SAO starts at λ0: its start-of-SAO value is the start position less the
      // part of the motion applied by λ0.
      pr.start -= RampFactor(pr.ramp, start_load_factor_) * pr.amplitude;
    }
    const std::size_t slot = static_cast<std::size_t>(c);
    if (index[slot] >= 0) {
      // A later MOVE of the same component replaces the earlier one.
      prescribed[static_cast<std::size_t>(index[slot])] = pr;
    } else {
      index[slot] = static_cast<int>(prescribed.size());
      prescribed.push_back(pr);
    }
    if (pr.ramp != Ramp::kHold) loads_.incremental = true;
  }
}

void ForceModel::SetupLoads(const model::Subanalysis& sub) {
  // The LOAD sets and their variation (LVAR).
  loads_.points.clear();
  for (const model::PointLoad& l : sub.loads) {
    loads_.points.push_back(PointLoad{l.component, l.set, l.value});
  }
  loads_.gravity_ramp = sub.variation.gravity;
  for (std::size_t s = 0; s < 3; ++s) {
    loads_.set_ramps[s] = time_domain_ ? Ramp::kHold : sub.variation.sets[s];
    loads_.set_tfun[s] = time_domain_ ? sub.variation.set_time_functions[s] : -1;
    if (loads_.set_tfun[s] >= 0) loads_.incremental = true;
  }
}

void ForceModel::SetupFlow(const model::Subanalysis& sub) {
  // The CURR flow field.
  if (!sub.flow) return;
  const model::FlowRequest& f = *sub.flow;
  flow_.index = f.flow_index;
  flow_.scale = f.scale;
  flow_.once = f.evaluate_once;
  if (time_domain_) {
    // DYN, TSSS: NFLVRY 0 constant, n > 0 TFUN n multiplying the flow velocity (note 1).
    loads_.fluid_ramp = Ramp::kHold;
    loads_.flow_tfun = f.time_function;
    if (f.time_function >= 0) loads_.incremental = true;
  } else {
    loads_.fluid_ramp = f.ramp;
    if (loads_.fluid_ramp != Ramp::kHold) loads_.incremental = true;
  }
}

void ForceModel::SetupDragModels(bool needs_user_tfun, SetupErrors* errors) {
  // The user models (when the flow field, a drag code or a TFUN calls one) and the drag
  // coefficient model.
  const model::Model& m = *model_;
  bool needs_user = needs_user_tfun;
  if (flow_.index >= 0) {
    if (m.flows[static_cast<std::size_t>(flow_.index)].code < 0) needs_user = true;
    if (m.flags.user_drag) {
      for (const model::Material& mat : m.materials) needs_user |= mat.drag_code != 0;
      for (const model::Body& b : m.bodies) needs_user |= b.drag_code != 0;
    }
  }
  if (!needs_user && flow_.user_models != nullptr && m.flags.user_drag && !m.fluids.empty()) {
    // A flow override (SetFlowOverride) may bring drag to a SAO without CURR: have the user
    // drag models ready when they exist (their absence is then reported by the drag model).
    std::string why;
    flow_.user = physics::UserModelEvaluator::Create(*flow_.user_models, &why);
  }
  if (needs_user) {
    if (flow_.user_models == nullptr) {
      errors->Add(label_ +
                  ": the CURR flow field or a drag code calls a user model, but no "
                  "user models (DRAG, CURU records) were given");
    } else {
      std::string why;
      flow_.user = physics::UserModelEvaluator::Create(*flow_.user_models, &why);
      if (!flow_.user) errors->Add(label_ + ": " + why);
    }
  }
  // INDRAG as written goes to the user drag models (their INDRAG variable); 0 = built-ins.
  flow_.drag_model = std::make_unique<physics::DragCoefficientModel>(
      m.flags.user_drag ? (m.flags.user_drag_flag != 0 ? m.flags.user_drag_flag : 1) : 0,
      flow_.user.get());
  for (const model::BodyLocation& bl : m.body_locations) {
    if (m.bodies[static_cast<std::size_t>(bl.body_index)].cylinder()) {
      flow_.body_axes.push_back(model::CylinderAxisElements(m, bl.node));
    } else {
      flow_.body_axes.push_back({-1, -1});
    }
  }
}

bool ForceModel::SetupFlowOnce(SetupErrors* errors) {
  // NFLUID < 0: the field at the start positions and the SAO's start time.
  if (flow_.index < 0 || !flow_.once) return true;
  flow_.cached_element = Eigen::VectorXd::Zero(3 * element_count());
  flow_.cached_node = Eigen::VectorXd::Zero(component_count());
  std::string why;
  if (!EvaluateFlows(start_positions_, &why)) {
    errors->Add(label_ + ", CURR record: " + why);
    return false;
  }
  return true;
}

bool ForceModel::CheckSeabedAreas(SetupErrors* errors) {
  if (seabed_.contacts.empty()) return true;
  SeabedAreas();
  for (const SeabedContact& sc : seabed_.contacts) {
    if (sc.area > 0.0) continue;
    const model::LimitSet& ls = model_->limits[static_cast<std::size_t>(sc.limit_index)];
    errors->Add(label_ + ": node " + Num(sc.node + 1) + " is on the elastic seabed of limit set " +
                Num(ls.number) +
                " (LIMI KBOT > 0) but has no contact area: none of its active elements has "
                "a diameter (MATE DIAM) and a length");
  }
  return !errors->any();
}

}  // namespace seadyn::solve
