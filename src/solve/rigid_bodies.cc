// The rigid bodies of the statics: slave kinematics, the fold of the slaves' forces onto their
// node pairs and the curvature of the folded residual (see rigid_bodies.h).

#include "seadyn/solve/rigid_bodies.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "seadyn/physics/rotation.h"

namespace seadyn::solve {

namespace {

/// The number of distinct elements with an end at one of `slaves` (the buoy's lines).
int LineCount(const model::Model& m, const std::vector<model::NodeId>& slaves) {
  int count = 0;
  for (const model::Element& el : m.elements) {
    const bool attached = std::any_of(slaves.begin(), slaves.end(), [&](const model::NodeId& s) {
      return el.nodes[0] == s || el.nodes[1] == s;
    });
    if (attached) ++count;
  }
  return count;
}

/// The global axis (0, 1, 2) that `e` lies along within 1e-9 rad, or −1.
int GlobalAxis(const Eigen::Vector3d& e) {
  const double n = e.norm();
  if (!(n > 0.0)) return -1;
  Eigen::Index j = 0;
  const double largest = e.cwiseAbs().maxCoeff(&j);
  return e.cwiseAbs().sum() - largest <= 1e-9 * n ? static_cast<int>(j) : -1;
}

}  // namespace

void RigidBodies::Setup(const model::Model& m) {
  bodies_.clear();
  slaves_.clear();
  held_.clear();
  errors_.clear();
  slave_of_.assign(static_cast<std::size_t>(m.node_count()), -1);
  for (const model::RigidBody& rb : m.rigid_bodies) {
    Body b;
    b.position = rb.position_node.index();
    b.angle = rb.angle_node.index();
    const Eigen::Vector3d xk = m.nodes[static_cast<std::size_t>(b.position)].position;
    const Eigen::Matrix3d r0 =
        physics::RotationMatrix(m.nodes[static_cast<std::size_t>(b.angle)].position);
    for (const model::NodeId& s : rb.slaves) {
      Slave sl;
      sl.node = s.index();
      sl.body = static_cast<int>(bodies_.size());
      sl.offset = r0.transpose() * (m.nodes[static_cast<std::size_t>(sl.node)].position - xk);
      b.slaves.push_back(static_cast<int>(slaves_.size()));
      slave_of_[static_cast<std::size_t>(sl.node)] = static_cast<int>(slaves_.size());
      slaves_.push_back(sl);
    }
    // BLOC note 2: fewer than three lines, the roll about the line between the first two
    // slaves is held (the builder guarantees a buoy two slaves).
    if (rb.kind == model::RigidBodyKind::kMooringBuoy && rb.slaves.size() >= 2 &&
        LineCount(m, rb.slaves) < 3) {
      const Eigen::Vector3d axis =
          m.nodes[static_cast<std::size_t>(rb.slaves[1].index())].position -
          m.nodes[static_cast<std::size_t>(rb.slaves[0].index())].position;
      const int j = GlobalAxis(axis);
      if (j >= 0) {
        held_.push_back(3 * b.angle + j);
      } else {
        errors_.push_back("MOORING BUOY AT NODE " + std::to_string(rb.position_node.number) +
                          " HAS FEWER THAN THREE LINES: its roll about the line between its "
                          "first two slaves (nodes " +
                          std::to_string(rb.slaves[0].number) + " and " +
                          std::to_string(rb.slaves[1].number) +
                          ") is held, and that line must lie along a global axis");
      }
    }
    if (rb.kind == model::RigidBodyKind::kShip) {
      b.ship = rb.ship_index;
      HoldShip(m, rb, b);
    }
    bodies_.push_back(std::move(b));
  }
  theta_.assign(bodies_.size(), Eigen::Vector3d::Zero());
}

void RigidBodies::HoldShip(const model::Model& m, const model::RigidBody& rb, const Body& b) {
  // 6.15 note 1: without restoring coefficients a ship is held in heave, roll and pitch. A
  // coefficient of kHeldRestoring or more (the default 1e22) holds its motion.
  const model::Ship& ship = m.ships[static_cast<std::size_t>(rb.ship_index)];
  const model::Gravity& g = m.flags.gravity;
  const std::string name = "SHIP AT NODE " + std::to_string(rb.position_node.number);
  if (g.axis < 0) {
    errors_.push_back(name +
                      ": a ship needs gravity (IDIR on the PROB record) to know its "
                      "heave, roll and pitch");
    return;
  }
  if (ship.restoring[0] >= kHeldRestoring) held_.push_back(3 * b.position + g.axis);
  const bool roll = ship.restoring[1] >= kHeldRestoring;
  const bool pitch = ship.restoring[2] >= kHeldRestoring;
  if (roll != pitch) {
    errors_.push_back(name +
                      ": roll and pitch are held together or restored together (SHIP "
                      "words 20 and 21 both given or both left at their default)");
    return;
  }
  if (!roll) return;
  const Eigen::Vector3d theta0 = m.nodes[static_cast<std::size_t>(b.angle)].position;
  for (int j = 0; j < 3; ++j) {
    if (j == g.axis) continue;
    if (theta0[j] != 0.0) {
      errors_.push_back(name + ": a ship held in roll and pitch starts level: its angle node " +
                        std::to_string(b.angle + 1) + " must have 0 in its horizontal components");
      return;
    }
    held_.push_back(3 * b.angle + j);
  }
}

void RigidBodies::Position(Eigen::VectorXd* x) const {
  for (const Body& b : bodies_) {
    const Eigen::Vector3d xk = x->segment<3>(3 * b.position);
    const Eigen::Matrix3d r = physics::RotationMatrix(x->segment<3>(3 * b.angle));
    for (int s : b.slaves) {
      const Slave& sl = slaves_[static_cast<std::size_t>(s)];
      x->segment<3>(3 * sl.node) = xk + r * sl.offset;
    }
  }
}

void RigidBodies::Place(Eigen::VectorXd* x) {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    theta_[i] = x->segment<3>(3 * b.angle);
    const Eigen::Vector3d xk = x->segment<3>(3 * b.position);
    for (int s : b.slaves) {
      Slave& sl = slaves_[static_cast<std::size_t>(s)];
      const physics::RotatedOffset g = physics::RotateOffset(theta_[i], sl.offset);
      sl.jacobian = g.jacobian;
      x->segment<3>(3 * sl.node) = xk + g.value;
    }
  }
}

void RigidBodies::Fold(Eigen::VectorXd* r) {
  for (Slave& sl : slaves_) {
    const Body& b = bodies_[static_cast<std::size_t>(sl.body)];
    sl.force = r->segment<3>(3 * sl.node);
    r->segment<3>(3 * b.position) += sl.force;
    r->segment<3>(3 * b.angle) += sl.jacobian.transpose() * sl.force;
    r->segment<3>(3 * sl.node).setZero();
  }
}

Eigen::Matrix3d RigidBodies::Curvature(int body) const {
  const Body& b = bodies_[static_cast<std::size_t>(body)];
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (int s : b.slaves) {
    const Slave& sl = slaves_[static_cast<std::size_t>(s)];
    h -= physics::OffsetCurvature(theta_[static_cast<std::size_t>(body)], sl.offset, sl.force);
  }
  return h;
}

std::string RigidBodies::FreeMotionNote(int component) const {
  static const char* const kAxis[] = {"X", "Y", "Z"};
  for (const Body& b : bodies_) {
    if (component / 3 != b.angle) continue;
    return "node " + std::to_string(b.angle + 1) + " holds the angles of the rigid body at node " +
           std::to_string(b.position + 1) + ": its rotation about " + kAxis[component % 3] +
           " is free (no line or load resists it): hold that angle (FIX) or attach a line that "
           "resists it";
  }
  return {};
}

Eigen::Vector3d RigidBodies::Moment(int body, const Eigen::Vector3d& q) const {
  const Eigen::Matrix3d j = physics::RotationJacobian(theta_[static_cast<std::size_t>(body)]);
  return j.transpose().partialPivLu().solve(q);
}

}  // namespace seadyn::solve
