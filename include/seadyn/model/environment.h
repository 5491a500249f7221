#pragma once
/// \file
/// The environment of a model: the fluids at a point (FLUI, section 6.8), weights and
/// buoyancy of lines and bodies in them, mass and added mass, and flow velocities (FLOW 6.7,
/// CURR 7.1.1). Units are the deck's own (F, L, T).
///
/// Readings (doc/readings.md):
///  - Vertical. "Up" is against gravity: model.flags.gravity.Height(p) = -sign * p[axis].
///    FDEPTH is a coordinate along the gravity axis, so the surface of fluid i lies at the
///    height Height(FDEPTH e_axis) = -sign * FDEPTH. With IDIR = +2 (gravity acts in +Y, "up"
///    is -Y) and FDEPTH 0, table 8-1's body at Y = 3360 below the tow point at Y = 0 has
///    height -3360 < 0: it is in fluid 1 (water). With IDIR = -2 (+Y up; table 8-8 corrected)
///    and FDEPTH 14400 the surface is at Y = 14400 and the anchor at Y = 5700 is in water.
///  - Fluid 1 (index 0) extends infinitely below its surface, fluid 2 everything above it
///    (note 1, 2). A point exactly on the surface is in fluid 1. With one fluid, it is
///    everywhere; with none (no FLUI, or IDIR = 0) there is no fluid: no buoyancy, no drag.
///  - Mass density rho = gamma / g (g = GRAV); 0 when g = 0.
///  - A line element stays in its medium MEDIUM at all times (6.6 word 11). G3 is its weight
///    per unit unstretched length in its reference medium MED (6.13); in medium j it weighs
///    w_j = G3 + (gamma_MED - gamma_j) * pi d^2 / 4, d = DIAM. Lumped half to each end node.
///  - A body (BODY) has buoyancy ADM (negative = weight) in medium MEDMB and volume
///    pi D^3 / 6 (sphere, BLEN = 0) or pi D^2 / 4 * BLEN (in-line cylinder); in medium j its
///    net buoyancy is ADM + (gamma_j - gamma_MEDMB) * volume. The body's medium is the fluid at
///    its node.
///  - Masses (doc/readings.md): line mass per unstretched length (G3 + gamma_MED pi d^2/4) / g;
///  body
///    mass (gamma_MEDMB volume - ADM) / g. Added mass: CAMC rho_j pi d^2/4 per length (normal
///    direction) for lines, BAMC rho_j volume for bodies.
///  - Flow (FLOW): code 1 is the uniform field FLPAR(1..3); a negative code -N is the user
///    field CURU N evaluated at the point. CURR scales it by CURMUL and by the variation factor
///    (a TFUN value in DYN/TSSS; the LIVE ramp multiplies the fluid loads instead, note 1 of
///    7.1.1: that is the caller's business). The flow is the same in both fluids.

#include <Eigen/Core>
#include <string>

#include "seadyn/model/model.h"
#include "seadyn/physics/drag.h"
#include "seadyn/physics/fluid.h"
#include "seadyn/physics/user_models.h"

namespace seadyn::model {

using physics::FluidState;
using physics::UserModelEvaluator;
using physics::UserModels;

/// Fluid `index` of the model (0-based); an invalid FluidState when index is outside
/// model.fluids (e.g. no fluids at all).
FluidState FluidOf(const Model& model, int index);

/// Height (Gravity::Height units, increasing upwards) of the surface on top of fluid `index`.
/// +infinity for the highest fluid (and for the only one).
double SurfaceHeight(const Model& model, int index);

/// 0-based index of the fluid at `p`: 0 at or below fluid 1's surface, 1 above it when a
/// second fluid exists; -1 when the model has no fluids.
int FluidIndexAt(const Model& model, const Eigen::Vector3d& p);

/// FluidOf(model, FluidIndexAt(model, p)).
FluidState FluidAt(const Model& model, const Eigen::Vector3d& p);

/// gamma of fluid `index`, 0 when there is no such fluid.
double SpecificWeight(const Model& model, int index);

// ---------------------------------------------------------------------------------------------
// Lines

/// w_j (F/L): weight per unit unstretched length of a line of `material` in fluid `fluid_index`
/// (positive acts along gravity; negative is net buoyancy). G3 when the model has no fluids.
double LineWeightPerLength(const Model& model, const Material& material, int fluid_index);

/// The gravity load (F) of element `element` with unstretched length `unstretched_length`
/// in its medium: w_j l0 along gravity (zero without gravity). Half goes to each end node.
Eigen::Vector3d ElementGravityLoad(const Model& model, const Element& element,
                                   double unstretched_length);

/// Line mass per unit unstretched length (F T^2 / L^2): (G3 + gamma_MED pi d^2/4) / g; 0 when
/// g = 0.
double LineMassPerLength(const Model& model, const Material& material);

/// Line added mass per unit length in fluid `fluid_index`, normal direction: CAMC rho pi d^2/4.
double LineAddedMassPerLength(const Model& model, const Material& material, int fluid_index);

// ---------------------------------------------------------------------------------------------
// Bodies

/// Body volume (L^3): pi D^3 / 6 for a sphere (BLEN = 0), pi D^2 / 4 BLEN for a cylinder.
double BodyVolume(const Body& body);

/// Net buoyancy (F, positive up, negative = net weight) of `body` in fluid `fluid_index`:
/// ADM + (gamma_j - gamma_MEDMB) volume. ADM when the model has no fluids.
double BodyNetBuoyancy(const Model& model, const Body& body, int fluid_index);

/// The gravity/buoyancy load (F) of `body` in fluid `fluid_index`: net buoyancy times up().
Eigen::Vector3d BodyGravityLoad(const Model& model, const Body& body, int fluid_index);

/// Body mass (F T^2 / L): (gamma_MEDMB volume - ADM) / g; 0 when g = 0.
double BodyMass(const Model& model, const Body& body);

/// Body added mass in fluid `fluid_index`: BAMC rho_j volume.
double BodyAddedMass(const Model& model, const Body& body, int fluid_index);

// ---------------------------------------------------------------------------------------------
// Flow

/// Whether FLOW field `field` can be evaluated: code 1, or a negative code -N with CURU N in
/// `user` (may be null). Otherwise false with `*why`, e.g. "FLOW field 2 has code -3: user
/// flow field 3 (CURU) is not defined".
bool CheckFlowField(const FlowField& field, const UserModels* user, std::string* why);

/// Flow velocity (L/T) of FLOW field `field` at `p`, time `t`, times `scale` (CURMUL times the
/// variation factor). `user` is needed for user fields (code < 0) and may be null otherwise.
/// False (with `*why`) when the field cannot be evaluated (CheckFlowField) or the user
/// expression gives a non-finite value; `*v` is then zero.
bool FlowVelocity(const FlowField& field, const Eigen::Vector3d& p, double t, double scale,
                  UserModelEvaluator* user, Eigen::Vector3d* v, std::string* why = nullptr);

// ---------------------------------------------------------------------------------------------
// Drag on bodies

/// The drag force (F) and d force / d V on `body` at a node: sphere (BLEN = 0) or in-line
/// cylinder along `axis` (CylinderAxis; may be zero). The force acts on the body's node.
bool BodyDrag(const Body& body, const Eigen::Vector3d& axis, const Eigen::Vector3d& velocity,
              const FluidState& fluid, physics::DragCoefficientModel* coefficients,
              Eigen::Vector3d* force, Eigen::Matrix3d* d_force_d_velocity,
              std::string* why = nullptr);

/// The (at most) two elements that orient a cylindrical body at `node` (6.4 note 1): the two
/// lowest-numbered elements attached to it, as 0-based element indices (-1 when fewer).
/// O(NE): call once per topology and keep the result.
std::array<int, 2> CylinderAxisElements(const Model& model, NodeId node);

/// The axis of a cylindrical body from its orienting elements at the current `positions`
/// (State::positions): the average of the two elements' unit directions, the second turned
/// to agree in sign with the first; one element: its direction; none (or zero length): zero.
/// A unit vector or zero.
Eigen::Vector3d CylinderAxis(const Model& model, const Eigen::VectorXd& positions,
                             const std::array<int, 2>& elements);

}  // namespace seadyn::model
