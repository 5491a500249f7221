// The force model's drag: the flow field at the elements and bodies, the drag forces on the
// line elements and the lumped bodies, and the drag's velocity and position derivatives.

#include <string>
#include <utility>

#include "seadyn/model/environment.h"
#include "seadyn/physics/drag.h"
#include "seadyn/physics/user_models.h"
#include "seadyn/solve/force_model.h"

namespace seadyn::solve {

// ---------------------------------------------------------------------------------------------
// Flow

void ForceModel::SetKinematics(const Eigen::VectorXd* node_velocities, double time) {
  kinematics_.time = time;
  kinematics_.moving = node_velocities != nullptr;
  if (kinematics_.moving) kinematics_.velocities = *node_velocities;
}

void ForceModel::SetFlowOverride(
    std::function<Eigen::Vector3d(const Eigen::Vector3d& x, double t)> flow) {
  flow_.override_field = std::move(flow);
}

bool ForceModel::EvaluateFlows(const Eigen::VectorXd& x, std::string* why) {
  // NFLUID < 0: the field (times CURMUL, without the TFUN factor, which is applied at each
  // evaluation) at the start positions and the SAO's start time.
  const model::Model& m = *model_;
  const model::FlowField& field = m.flows[static_cast<std::size_t>(flow_.index)];
  const double t = kinematics_.time;
  Eigen::Vector3d v;
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const ElementData& d = elements_[e];
    const Eigen::Vector3d mid = 0.5 * (x.segment<3>(3 * d.a) + x.segment<3>(3 * d.b));
    if (!model::FlowVelocity(field, mid, t, flow_.scale, flow_.user.get(), &v, why)) {
      return false;
    }
    flow_.cached_element.segment<3>(3 * static_cast<int>(e)) = v;
  }
  for (int n = 0; n < m.node_count(); ++n) {
    if (!model::FlowVelocity(field, x.segment<3>(3 * n), t, flow_.scale, flow_.user.get(), &v,
                             why)) {
      return false;
    }
    flow_.cached_node.segment<3>(3 * n) = v;
  }
  return true;
}

bool ForceModel::FlowAt(const Eigen::Vector3d& p, double flow_factor, Eigen::Vector3d* v,
                        std::string* why) {
  if (flow_.override_field) {
    *v = flow_.override_field(p, kinematics_.time);
    if (!v->allFinite()) {
      if (why != nullptr) *why = "the flow override gave a velocity that is not a finite number";
      return false;
    }
    return true;
  }
  if (flow_.index < 0) {  // no CURR: still water (the nodes may move, DYN)
    v->setZero();
    return true;
  }
  const model::FlowField& field = model_->flows[static_cast<std::size_t>(flow_.index)];
  return model::FlowVelocity(field, p, kinematics_.time, flow_.scale * flow_factor,
                             flow_.user.get(), v, why);
}

// ---------------------------------------------------------------------------------------------
// Drag forces

bool ForceModel::AddDrag(double factor, double flow_factor, const Eigen::VectorXd& x,
                         Eigen::VectorXd* r, std::string* why) {
  return AddLineDrag(factor, flow_factor, x, r, why) && AddBodyDrag(factor, flow_factor, x, r, why);
}

bool ForceModel::AddLineDrag(double factor, double flow_factor, const Eigen::VectorXd& x,
                             Eigen::VectorXd* r, std::string* why) {
  const bool cached = flow_.once && !flow_.override_field;
  const bool moving = kinematics_.moving;
  const Eigen::VectorXd& velocities = kinematics_.velocities;
  Eigen::Vector3d v;
  physics::DragCoefficients coefficients;
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const ElementData& d = elements_[e];
    // Catenary elements get no current load (section 3); inactive ones nothing.
    if (!d.active || d.kind == model::ElementKind::kCatenary) continue;
    const Eigen::Vector3d x1 = x.segment<3>(3 * d.a);
    const Eigen::Vector3d x2 = x.segment<3>(3 * d.b);
    if (cached) {
      v = flow_factor * flow_.cached_element.segment<3>(3 * static_cast<int>(e));
    } else if (!FlowAt(0.5 * (x1 + x2), flow_factor, &v, why)) {
      return false;
    }
    if (moving) v -= 0.5 * (velocities.segment<3>(3 * d.a) + velocities.segment<3>(3 * d.b));
    Eigen::Vector3d force, damping;
    if (!physics::LineDragForce(x2 - x1, v, d.diameter, d.fluid, d.drag_code,
                                flow_.drag_model.get(), &force, &damping, &coefficients, why)) {
      return false;
    }
    const Eigen::Vector3d half = 0.5 * factor * force;
    r->segment<3>(3 * d.a) += half;
    r->segment<3>(3 * d.b) += half;
    // d(half)/d v_a = ½·factor·(∂F/∂V)·(−½): the damping is its negative.
    ElementDrag& ed = damping_.elements[e];
    ed.valid = true;
    ed.factor = factor;
    ed.axis = x2 - x1;
    ed.velocity = v;
    ed.coefficients = coefficients;
    const Eigen::Vector3d dd = 0.25 * factor * damping;
    damping_.diagonal.segment<3>(3 * d.a) += dd;
    damping_.diagonal.segment<3>(3 * d.b) += dd;
  }
  return true;
}

bool ForceModel::AddBodyDrag(double factor, double flow_factor, const Eigen::VectorXd& x,
                             Eigen::VectorXd* r, std::string* why) {
  // The lumped bodies at their nodes, in the fluid at the node's current position.
  const model::Model& m = *model_;
  const bool cached = flow_.once && !flow_.override_field;
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < m.body_locations.size(); ++i) {
    const model::BodyLocation& bl = m.body_locations[i];
    const model::Body& body = m.bodies[static_cast<std::size_t>(bl.body_index)];
    const int n = bl.node.index();
    // At a surface limit a buoy takes SURF and WIND through BSCD and BWND instead.
    if (surface_.is_surface_buoy(n) && on_surface_[static_cast<std::size_t>(n)]) continue;
    const Eigen::Vector3d p = x.segment<3>(3 * n);
    if (cached) {
      v = flow_factor * flow_.cached_node.segment<3>(3 * n);
    } else if (!FlowAt(p, flow_factor, &v, why)) {
      return false;
    }
    if (kinematics_.moving) v -= kinematics_.velocities.segment<3>(3 * n);
    const physics::FluidState fluid = model::FluidAt(m, p);
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    if (body.cylinder()) axis = model::CylinderAxis(m, x, flow_.body_axes[i]);
    Eigen::Vector3d force;
    Eigen::Matrix3d dfdv;
    if (!model::BodyDrag(body, axis, v, fluid, flow_.drag_model.get(), &force, &dfdv, why)) {
      return false;
    }
    r->segment<3>(3 * n) += factor * force;
    damping_.node.segment<3>(3 * n) += factor * dfdv.diagonal();
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Derivatives

void ForceModel::AddDampingMatrix(double scale, SparseMatrix* m) const {
  double* v = m->valuePtr();
  const int nc = component_count();
  for (int c = 0; c < nc; ++c) {
    if (damping_.node[c] != 0.0 && constraints_.dofs.is_free(c)) {
      v[assembly_.diagonal_slot[static_cast<std::size_t>(c)]] += scale * damping_.node[c];
    }
  }
  if (damping_.elements.size() != elements_.size()) return;  // no fluid: no drag
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const ElementData& d = elements_[e];
    const ElementDrag& ed = damping_.elements[e];
    if (!d.active || !ed.valid) continue;
    const Eigen::Matrix3d ce = (0.25 * ed.factor * scale) *
                               physics::LineDragVelocityJacobian(ed.axis, ed.velocity, d.diameter,
                                                                 d.fluid, ed.coefficients);
    // C's off-diagonal node block is +(factor/4)·J (the drag depends on the mean velocity).
    ScatterElementBlock(static_cast<int>(e), ce, 1.0, v);
  }
}

void ForceModel::DragStiffnessProduct(const Eigen::VectorXd& dx, Eigen::VectorXd* out) const {
  if (out->size() != dx.size()) out->resize(dx.size());
  out->setZero();
  if (damping_.elements.size() != elements_.size()) return;  // no fluid: no drag
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const ElementData& d = elements_[e];
    const ElementDrag& ed = damping_.elements[e];
    if (!d.active || !ed.valid) continue;
    const Eigen::Matrix3d da =
        ed.factor *
        physics::LineDragAxisDerivative(ed.axis, ed.velocity, d.diameter, d.fluid, ed.coefficients);
    if (da.isZero(0.0)) continue;
    // Each end gets F/2, F a function of axis = x_b − x_a: −∂(F/2)/∂x · dx = −½ D (dx_b − dx_a).
    const Eigen::Vector3d f = -0.5 * (da * (dx.segment<3>(3 * d.b) - dx.segment<3>(3 * d.a)));
    out->segment<3>(3 * d.a) += f;
    out->segment<3>(3 * d.b) += f;
  }
}

}  // namespace seadyn::solve
