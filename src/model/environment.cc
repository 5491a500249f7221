// Fluids, weights, buoyancy, masses and flow velocities (see environment.h for the readings).

#include "seadyn/model/environment.h"

#include <cmath>
#include <limits>

namespace seadyn::model {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using physics::CircleArea;
using physics::DragCoefficientModel;
using physics::DragShape;
using physics::FixedSegmentDrag;
using physics::SegmentDrag;
using physics::SphereBodyDrag;
using physics::SphereDrag;

namespace {

constexpr double kPi = 3.14159265358979323846;

double GravityAcceleration(const Model& model) { return model.flags.gravity.acceleration; }

bool HasFluid(const model::Model& model, int index) {
  return index >= 0 && index < static_cast<int>(model.fluids.size());
}

}  // namespace

FluidState FluidOf(const model::Model& model, int index) {
  FluidState s;
  if (!HasFluid(model, index)) return s;
  const model::Fluid& f = model.fluids[static_cast<std::size_t>(index)];
  s.index = index;
  s.specific_weight = f.specific_weight;
  s.viscosity = f.viscosity;
  const double g = GravityAcceleration(model);
  s.density = g != 0.0 ? f.specific_weight / g : 0.0;
  return s;
}

double SurfaceHeight(const model::Model& model, int index) {
  const int n = static_cast<int>(model.fluids.size());
  if (index < 0 || index >= n - 1 || !model.flags.gravity.active()) {
    return std::numeric_limits<double>::infinity();
  }
  // FDEPTH is a coordinate along the gravity axis; Height(p) = -sign * p[axis].
  return -model.flags.gravity.sign * model.fluids[static_cast<std::size_t>(index)].surface;
}

int FluidIndexAt(const model::Model& model, const Eigen::Vector3d& p) {
  const int n = static_cast<int>(model.fluids.size());
  if (n == 0) return -1;
  if (n == 1) return 0;
  // A point on the surface belongs to the lower fluid.
  return model.flags.gravity.Height(p) <= SurfaceHeight(model, 0) ? 0 : 1;
}

FluidState FluidAt(const model::Model& model, const Eigen::Vector3d& p) {
  return FluidOf(model, FluidIndexAt(model, p));
}

double SpecificWeight(const model::Model& model, int index) {
  return HasFluid(model, index) ? model.fluids[static_cast<std::size_t>(index)].specific_weight
                                : 0.0;
}

// ---------------------------------------------------------------------------------------------
// Lines

double LineWeightPerLength(const model::Model& model, const model::Material& material,
                           int fluid_index) {
  if (model.fluids.empty()) return material.weight;
  return material.weight +
         (SpecificWeight(model, material.fluid_index) - SpecificWeight(model, fluid_index)) *
             CircleArea(material.diameter);
}

Eigen::Vector3d ElementGravityLoad(const model::Model& model, const model::Element& element,
                                   double unstretched_length) {
  const double w = LineWeightPerLength(model, model.material_of(element), element.fluid_index);
  return w * unstretched_length * model.flags.gravity.direction();
}

double LineMassPerLength(const model::Model& model, const model::Material& material) {
  const double g = GravityAcceleration(model);
  if (g == 0.0) return 0.0;
  return (material.weight +
          SpecificWeight(model, material.fluid_index) * CircleArea(material.diameter)) /
         g;
}

double LineAddedMassPerLength(const model::Model& model, const model::Material& material,
                              int fluid_index) {
  return material.added_mass_coefficient * FluidOf(model, fluid_index).density *
         CircleArea(material.diameter);
}

// ---------------------------------------------------------------------------------------------
// Bodies

double BodyVolume(const model::Body& body) {
  const double d = body.diameter;
  return body.cylinder() ? CircleArea(d) * body.length : kPi * d * d * d / 6.0;
}

double BodyNetBuoyancy(const model::Model& model, const model::Body& body, int fluid_index) {
  if (model.fluids.empty()) return body.buoyancy;
  return body.buoyancy +
         (SpecificWeight(model, fluid_index) - SpecificWeight(model, body.fluid_index)) *
             BodyVolume(body);
}

Eigen::Vector3d BodyGravityLoad(const model::Model& model, const model::Body& body,
                                int fluid_index) {
  return BodyNetBuoyancy(model, body, fluid_index) * model.flags.gravity.up();
}

double BodyMass(const model::Model& model, const model::Body& body) {
  const double g = GravityAcceleration(model);
  if (g == 0.0) return 0.0;
  return (SpecificWeight(model, body.fluid_index) * BodyVolume(body) - body.buoyancy) / g;
}

double BodyAddedMass(const model::Model& model, const model::Body& body, int fluid_index) {
  return body.added_mass_coefficient * FluidOf(model, fluid_index).density * BodyVolume(body);
}

// ---------------------------------------------------------------------------------------------
// Flow

bool CheckFlowField(const model::FlowField& field, const UserModels* user, std::string* why) {
  if (field.code == 1) return true;
  if (field.code < 0) {
    if (user != nullptr && user->FindFlow(-field.code) >= 0) return true;
    if (why != nullptr) {
      *why = "FLOW field " + std::to_string(field.number) + " has code " +
             std::to_string(field.code) + ": user flow field " + std::to_string(-field.code) +
             " (CURU) is not defined";
    }
    return false;
  }
  if (why != nullptr) {
    *why = "FLOW field " + std::to_string(field.number) + " has code " +
           std::to_string(field.code) +
           ": no such built-in flow field (code 1, the uniform field, is the only one)";
  }
  return false;
}

bool FlowVelocity(const model::FlowField& field, const Eigen::Vector3d& p, double t, double scale,
                  UserModelEvaluator* user, Eigen::Vector3d* v, std::string* why) {
  v->setZero();
  if (field.code == 1) {
    *v = scale * Eigen::Vector3d(field.parameters[0], field.parameters[1], field.parameters[2]);
    return true;
  }
  if (field.code < 0) {
    if (user == nullptr) {
      if (why != nullptr) {
        *why = "FLOW field " + std::to_string(field.number) + " has code " +
               std::to_string(field.code) + ": user flow field " + std::to_string(-field.code) +
               " (CURU) is not defined";
      }
      return false;
    }
    Eigen::Vector3d u;
    if (!user->Flow(-field.code, p, t, field.parameters, &u, why)) return false;
    *v = scale * u;
    return true;
  }
  return CheckFlowField(field, nullptr, why);
}

// ---------------------------------------------------------------------------------------------
// Drag on bodies

bool BodyDrag(const Body& body, const Vector3d& axis, const Vector3d& velocity,
              const FluidState& fluid, DragCoefficientModel* coefficients, Vector3d* force,
              Matrix3d* d_force_d_velocity, std::string* why) {
  force->setZero();
  d_force_d_velocity->setZero();
  if (body.cylinder()) {
    SegmentDrag s;
    if (!FixedSegmentDrag(axis, body.length, velocity, body.diameter, fluid, DragShape::kCylinder,
                          body.drag_code, coefficients, &s, why)) {
      return false;
    }
    *force = s.force;
    *d_force_d_velocity = s.d_force_d_velocity;
    return true;
  }
  SphereDrag s;
  if (!SphereBodyDrag(velocity, body.diameter, fluid, body.drag_code, coefficients, &s, why)) {
    return false;
  }
  *force = s.force;
  *d_force_d_velocity = s.d_force_d_velocity;
  return true;
}

std::array<int, 2> CylinderAxisElements(const Model& model, NodeId node) {
  std::array<int, 2> found{-1, -1};
  int count = 0;
  for (int e = 0; e < model.element_count() && count < 2; ++e) {
    const Element& el = model.elements[static_cast<std::size_t>(e)];
    if (el.nodes[0] == node || el.nodes[1] == node) found[static_cast<std::size_t>(count++)] = e;
  }
  return found;
}

Vector3d CylinderAxis(const Model& model, const Eigen::VectorXd& positions,
                      const std::array<int, 2>& elements) {
  Vector3d sum = Vector3d::Zero();
  bool first = true;
  Vector3d u1 = Vector3d::Zero();
  for (int e : elements) {
    if (e < 0) continue;
    const Element& el = model.elements[static_cast<std::size_t>(e)];
    const Vector3d d = positions.segment<3>(3 * el.nodes[1].index()) -
                       positions.segment<3>(3 * el.nodes[0].index());
    const double l = d.norm();
    if (l <= 0.0) continue;
    Vector3d u = d / l;
    if (first) {
      u1 = u;
      first = false;
    } else if (u.dot(u1) < 0.0) {
      u = -u;  // the two elements' node orders may disagree: only the line matters
    }
    sum += u;
  }
  const double n = sum.norm();
  return n > 0.0 ? Vector3d(sum / n) : Vector3d::Zero();
}

}  // namespace seadyn::model
