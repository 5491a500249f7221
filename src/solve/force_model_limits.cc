// The force model's limits (surface and bottom limits as an active set) and the elastic,
// frictional seabed (LIMI KBOT > 0, our extension: a force, not a constraint).

#include <algorithm>
#include <cmath>
#include <vector>

#include "seadyn/solve/force_model.h"

namespace seadyn::solve {

using model::Constraint;

// ---------------------------------------------------------------------------------------------
// Setup

void ForceModel::SetupLimits() {
  // The limit locations (LIMI with LLOC, BLOC word 5, LINE LIMCAT): rigid limits on the
  // components with code 0 or 1 that are not prescribed (6.14 note 4), elastic seabed nodes.
  const model::Model& m = *model_;
  if (!m.flags.gravity.active()) return;
  const int axis = m.flags.gravity.axis;
  seabed_.of_node.assign(static_cast<std::size_t>(m.node_count()), -1);
  for (const model::LimitLocation& ll : m.limit_locations) {
    LimitPoint lp;
    lp.node = ll.node.index();
    lp.limit_index = ll.limit_index;
    const model::LimitSet& ls = m.limits[static_cast<std::size_t>(ll.limit_index)];
    if (ls.elastic()) {
      // A later LLOC of the same node replaces the earlier one (as for the rigid limits,
      // where the last one listed acts last).
      int& slot = seabed_.of_node[static_cast<std::size_t>(lp.node)];
      if (slot < 0) {
        slot = static_cast<int>(seabed_.contacts.size());
        seabed_.contacts.push_back({lp.node, ll.limit_index, 0.0});
      } else {
        seabed_.contacts[static_cast<std::size_t>(slot)].limit_index = ll.limit_index;
      }
      continue;
    }
    for (int j = 0; j < 3; ++j) {
      const bool affected = ls.kind == model::LimitKind::kBottomAllComponents || j == axis;
      const int c = 3 * lp.node + j;
      const Constraint code = constraints_.fixity[static_cast<std::size_t>(c)];
      lp.controls[static_cast<std::size_t>(j)] =
          affected && (code == Constraint::kFree || code == Constraint::kFixed) &&
          !is_prescribed(c);
    }
    // The vertical component must be controllable for the limit to act at all.
    if (!lp.controls[static_cast<std::size_t>(axis)]) continue;
    constraints_.limits.push_back(lp);
  }
}

// ---------------------------------------------------------------------------------------------
// Limits

double ForceModel::LimitHeight(const LimitPoint& lp) const {
  const model::Gravity& g = model_->flags.gravity;
  return -g.sign * model_->limits[static_cast<std::size_t>(lp.limit_index)].coordinate;
}

double ForceModel::Height(int node, const Eigen::VectorXd& x) const {
  const model::Gravity& g = model_->flags.gravity;
  return -g.sign * x[3 * node + g.axis];
}

LimitChange ForceModel::ImposeLimits(Eigen::VectorXd* x) {
  return ImposeLimitsImpl(x, /*at_start=*/false);
}

LimitChange ForceModel::ImposeLimitsAtOrBeyond(Eigen::VectorXd* x) {
  return ImposeLimitsImpl(x, /*at_start=*/true);
}

LimitChange ForceModel::ImposeLimitsImpl(Eigen::VectorXd* x, bool at_start) {
  LimitChange change;
  if (constraints_.limits.empty()) return change;
  const model::Gravity& g = model_->flags.gravity;
  const int axis = g.axis;
  for (LimitPoint& lp : constraints_.limits) {
    if (lp.imposed) continue;
    const model::LimitSet& ls = model_->limits[static_cast<std::size_t>(lp.limit_index)];
    const int cv = 3 * lp.node + axis;
    const Constraint code = constraints_.fixity[static_cast<std::size_t>(cv)];
    const double h = Height(lp.node, *x);
    const double hl = LimitHeight(lp);
    const double tol = at_start ? ls.tolerance + 1e-9 * (1.0 + std::abs(hl)) : ls.tolerance;
    const bool bottom = ls.kind != model::LimitKind::kSurface;
    const bool beyond = bottom ? h < hl - tol : h > hl + tol;
    const bool at = std::abs(h - hl) <= tol;
    if (code == Constraint::kFree) {
      if (!(beyond || (at_start && at))) continue;
    } else if (code == Constraint::kFixed) {
      // A fixed component (code 1) at its limit is held by the limit (releasable); elsewhere it
      // is simply fixed.
      if (!at_start || !(at || beyond)) continue;
    } else {
      continue;
    }
    lp.imposed = true;
    if (code == Constraint::kFree) (*x)[cv] = -g.sign * hl;  // onto the limit
    for (int j = 0; j < 3; ++j) {
      if (lp.controls[static_cast<std::size_t>(j)]) {
        constraints_.fixity[static_cast<std::size_t>(3 * lp.node + j)] = Constraint::kFixed;
      }
    }
    ++change.imposed;
  }
  if (change.any()) RebuildDofs();
  return change;
}

LimitChange ForceModel::ReleaseLimits(const Eigen::VectorXd& r) {
  LimitChange change;
  if (constraints_.limits.empty()) return change;
  const Eigen::Vector3d up = model_->flags.gravity.up();
  for (LimitPoint& lp : constraints_.limits) {
    if (!lp.imposed) continue;
    const model::LimitSet& ls = model_->limits[static_cast<std::size_t>(lp.limit_index)];
    const bool bottom = ls.kind != model::LimitKind::kSurface;
    const double rup = r.segment<3>(3 * lp.node).dot(up);
    // Release factor 1.0 (statics): released as soon as the net vertical force pulls the node
    // off its limit; a relative 1e-9 of the forces at the node guards against round-off.
    const double guard = 1e-9 * (assembly_.node_force_scale[lp.node] +
                                 loads_.gravity.segment<3>(3 * lp.node).norm());
    const bool pulls_off = bottom ? rup > guard : rup < -guard;
    if (!pulls_off) continue;
    lp.imposed = false;
    for (int j = 0; j < 3; ++j) {
      if (lp.controls[static_cast<std::size_t>(j)]) {
        constraints_.fixity[static_cast<std::size_t>(3 * lp.node + j)] = Constraint::kFree;
      }
    }
    ++change.released;
  }
  if (change.any()) RebuildDofs();
  return change;
}

double ForceModel::LimitCrossingFraction(const Eigen::VectorXd& x0,
                                         const Eigen::VectorXd& x1) const {
  double alpha = 1.0;
  for (const LimitPoint& lp : constraints_.limits) {
    if (lp.imposed) continue;
    const int cv = 3 * lp.node + model_->flags.gravity.axis;
    if (constraints_.fixity[static_cast<std::size_t>(cv)] != Constraint::kFree) continue;
    const model::LimitSet& ls = model_->limits[static_cast<std::size_t>(lp.limit_index)];
    const bool bottom = ls.kind != model::LimitKind::kSurface;
    const double h0 = Height(lp.node, x0);
    const double h1 = Height(lp.node, x1);
    const double hl = LimitHeight(lp);
    const bool crosses =
        bottom ? (h1 < hl - ls.tolerance && h0 >= hl) : (h1 > hl + ls.tolerance && h0 <= hl);
    if (!crosses || h0 == h1) continue;
    alpha = std::min(alpha, std::clamp((h0 - hl) / (h0 - h1), 0.0, 1.0));
  }
  return alpha;
}

void ForceModel::SaveLimits() {
  constraints_.saved_fixity = constraints_.fixity;
  constraints_.saved_imposed.resize(constraints_.limits.size());
  for (std::size_t i = 0; i < constraints_.limits.size(); ++i)
    constraints_.saved_imposed[i] = constraints_.limits[i].imposed;
}

void ForceModel::RestoreLimits() {
  if (constraints_.saved_fixity.size() != constraints_.fixity.size()) return;
  constraints_.fixity = constraints_.saved_fixity;
  for (std::size_t i = 0; i < constraints_.limits.size() && i < constraints_.saved_imposed.size();
       ++i) {
    constraints_.limits[i].imposed = constraints_.saved_imposed[i];
  }
  RebuildDofs();
}

int ForceModel::imposed_limit_count() const {
  int n = 0;
  for (const LimitPoint& lp : constraints_.limits) n += lp.imposed ? 1 : 0;
  return n;
}

// ---------------------------------------------------------------------------------------------
// Elastic seabed

void ForceModel::SeabedAreas() {
  for (SeabedContact& sc : seabed_.contacts) sc.area = 0.0;
  for (const ElementData& d : elements_) {
    if (!d.active || !(d.l0 > 0.0)) continue;
    const double half = 0.5 * d.diameter * d.l0;
    for (int node : {d.a, d.b}) {
      const int i = seabed_.of_node[static_cast<std::size_t>(node)];
      if (i >= 0) seabed_.contacts[static_cast<std::size_t>(i)].area += half;
    }
  }
}

void ForceModel::SeabedPressure(const SeabedContact& sc, const Eigen::VectorXd& x, double* p,
                                double* pressure) const {
  const model::Gravity& g = model_->flags.gravity;
  const model::LimitSet& ls = model_->limits[static_cast<std::size_t>(sc.limit_index)];
  *p = -g.sign * ls.coordinate - Height(sc.node, x);
  // dp/dt = −(upward velocity); at rest (statics) 0.
  const double pdot =
      kinematics_.moving ? g.sign * kinematics_.velocities[3 * sc.node + g.axis] : 0.0;
  *pressure = ls.seabed_stiffness * *p + ls.seabed_damping * DashpotEngagement(ls, *p) * pdot;
}

double ForceModel::DashpotEngagement(const model::LimitSet& ls, double p, double* slope) {
  // The dashpot engages linearly over the first TOLIM of penetration, so that the contact force
  // stays continuous when a node reaches the seabed moving (Newton's iteration cannot converge
  // on a force that jumps there).
  const bool ramp = p > 0.0 && p < ls.tolerance;
  if (slope != nullptr) *slope = ramp ? 1.0 / ls.tolerance : 0.0;
  if (!(p > 0.0)) return 0.0;
  return ramp ? p / ls.tolerance : 1.0;
}

void ForceModel::AddSeabed(const Eigen::VectorXd& x, Eigen::VectorXd* r) {
  // A node below the seabed by p > 0: N·up, N = max(0, KBOT·p + CBOT·dp/dt)·a, a its contact
  // area (Σ over its active elements of DIAM·l0/2), and the friction along the seabed.
  SeabedAreas();
  const model::Gravity& g = model_->flags.gravity;
  const int axis = g.axis;
  const double up = -g.sign;  // the up direction is `up` times axis `axis`
  for (const SeabedContact& sc : seabed_.contacts) {
    double p = 0.0, pressure = 0.0;
    SeabedPressure(sc, x, &p, &pressure);
    if (!(p > 0.0) || !(pressure > 0.0)) continue;
    const model::LimitSet& ls = model_->limits[static_cast<std::size_t>(sc.limit_index)];
    const int n3 = 3 * sc.node;
    const double normal = pressure * sc.area;
    (*r)[n3 + axis] += up * normal;
    damping_.node[n3 + axis] += ls.seabed_damping * DashpotEngagement(ls, p) * sc.area;
    if (!(ls.friction > 0.0) || !kinematics_.moving) continue;
    AddSeabedFriction(sc, p, r);
  }
}

void ForceModel::AddSeabedFriction(const SeabedContact& sc, double penetration,
                                   Eigen::VectorXd* r) {
  // Friction against the velocity along the seabed (the two horizontal components),
  // saturated-damping regularisation: full μN at and above VFRIC, linear below. N is the
  // spring's bearing force KBOT·p·a, not the dashpot's share: with it the friction would
  // depend on the vertical velocity, a coupling the symmetric effective tangent cannot carry
  // (with MoorDyn's default KBOT 3e6, CBOT 3e5 the 50 m chain's Newton iteration stalled).
  const model::LimitSet& ls = model_->limits[static_cast<std::size_t>(sc.limit_index)];
  const int axis = model_->flags.gravity.axis;
  const Eigen::VectorXd& velocities = kinematics_.velocities;
  const int n3 = 3 * sc.node;
  const double limit = ls.friction * ls.seabed_stiffness * penetration * sc.area;
  double u2 = 0.0;
  for (int j = 0; j < 3; ++j) {
    if (j != axis) u2 += velocities[n3 + j] * velocities[n3 + j];
  }
  const double speed = std::sqrt(u2);
  const bool sliding = speed >= ls.friction_velocity;
  for (int j = 0; j < 3; ++j) {
    if (j == axis) continue;
    const double uj = velocities[n3 + j];
    if (sliding) {
      // F = −μN·u/|u|; −∂F_j/∂u_j = μN/|u|·(1 − û_j²).
      (*r)[n3 + j] -= limit * uj / speed;
      damping_.node[n3 + j] += limit / speed * (1.0 - uj * uj / u2);
    } else {
      // F = −μN·u/VFRIC (also at rest, where it is zero).
      (*r)[n3 + j] -= limit * uj / ls.friction_velocity;
      damping_.node[n3 + j] += limit / ls.friction_velocity;
    }
  }
}

void ForceModel::AddSeabedStiffness(const Eigen::VectorXd& x, double* v) const {
  // KBOT·a on the vertical diagonal of every free node on or below the seabed: also at p = 0,
  // so that a node resting exactly on it (a DEAD start laid on the bottom) is not left without
  // vertical stiffness.
  const int axis = model_->flags.gravity.axis;
  for (const SeabedContact& sc : seabed_.contacts) {
    double p = 0.0, pressure = 0.0;
    SeabedPressure(sc, x, &p, &pressure);
    if (p < 0.0 || pressure < 0.0) continue;
    const int c = 3 * sc.node + axis;
    if (!constraints_.free[static_cast<std::size_t>(c)]) continue;
    const model::LimitSet& ls = model_->limits[static_cast<std::size_t>(sc.limit_index)];
    double k = ls.seabed_stiffness;
    double slope = 0.0;
    DashpotEngagement(ls, p, &slope);
    if (kinematics_.moving && slope != 0.0) {
      // The engaging dashpot's CBOT·(dp/dt)·ds/dp (negative while the node rises).
      const model::Gravity& g = model_->flags.gravity;
      k += ls.seabed_damping * g.sign * kinematics_.velocities[c] * slope;
    }
    v[assembly_.diagonal_slot[static_cast<std::size_t>(c)]] += k * sc.area;
  }
}

}  // namespace seadyn::solve
