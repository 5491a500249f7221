#include "seadyn/ros/frames.h"

#include <cmath>
#include <sstream>

#include "seadyn/common/format.h"

namespace seadyn::rosnode {

bool Units::IsValid(std::string* why) const {
  if (!(std::isfinite(length) && length > 0.0)) {
    if (why)
      *why = "~length_unit must be a finite positive number (metres per deck length unit), got " +
             common::FormatG(length);
    return false;
  }
  if (!(std::isfinite(force) && force > 0.0)) {
    if (why)
      *why = "~force_unit must be a finite positive number (newtons per deck force unit), got " +
             common::FormatG(force);
    return false;
  }
  return true;
}

Eigen::Matrix3d GravityToWorldRotation(const model::Gravity& gravity) {
  if (!gravity.active()) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d up = gravity.up();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  if (up.dot(z) < -0.5) {
    // Gravity along +Z: the half turn about X (Y -> -Y, Z -> -Z).
    return Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  }
  // The smallest rotation sending `up` to +Z (exact for the axis-aligned cases).
  Eigen::Matrix3d r = Eigen::Quaterniond::FromTwoVectors(up, z).toRotationMatrix();
  // Clean the round-off of the axis-aligned rotations to exact 0 / ±1.
  for (int i = 0; i < 9; ++i) {
    double& v = r.data()[i];
    const double rounded = std::round(v);
    if (std::abs(v - rounded) < 1e-12) v = rounded;
  }
  return r;
}

bool ParseRotation(const std::vector<double>& values, Eigen::Matrix3d* rotation, std::string* why) {
  for (double v : values) {
    if (!std::isfinite(v)) {
      if (why) *why = "~deck_rotation has a non-finite entry";
      return false;
    }
  }
  if (values.size() == 4) {
    Eigen::Quaterniond q(values[3], values[0], values[1], values[2]);
    if (q.norm() < 1e-9) {
      if (why) *why = "~deck_rotation quaternion (x y z w) is zero";
      return false;
    }
    *rotation = q.normalized().toRotationMatrix();
    return true;
  }
  if (values.size() == 9) {
    Eigen::Matrix3d r;
    r << values[0], values[1], values[2], values[3], values[4], values[5], values[6], values[7],
        values[8];
    const double orth = (r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (orth > 1e-6 || r.determinant() < 0.0) {
      if (why) *why = "~deck_rotation is not a proper rotation (orthonormal with determinant +1)";
      return false;
    }
    *rotation = r;
    return true;
  }
  if (why) {
    *why = "~deck_rotation must have 9 numbers (row-major matrix) or 4 (quaternion x y z w), got " +
           std::to_string(values.size());
  }
  return false;
}

FrameMap::FrameMap(const Units& units, const Eigen::Matrix3d& rotation,
                   const Eigen::Vector3d& offset)
    : units_(units), rotation_(rotation), offset_(offset) {}

Eigen::Vector3d FrameMap::PointToWorld(const Eigen::Vector3d& deck) const {
  return rotation_ * (units_.length * deck) + offset_;
}
Eigen::Vector3d FrameMap::PointToDeck(const Eigen::Vector3d& world) const {
  return rotation_.transpose() * (world - offset_) / units_.length;
}
Eigen::Vector3d FrameMap::LengthVectorToWorld(const Eigen::Vector3d& deck) const {
  return rotation_ * (units_.length * deck);
}
Eigen::Vector3d FrameMap::LengthVectorToDeck(const Eigen::Vector3d& world) const {
  return rotation_.transpose() * world / units_.length;
}
Eigen::Vector3d FrameMap::ForceToWorld(const Eigen::Vector3d& deck) const {
  return rotation_ * (units_.force * deck);
}
Eigen::Vector3d FrameMap::ForceToDeck(const Eigen::Vector3d& world) const {
  return rotation_.transpose() * world / units_.force;
}

}  // namespace seadyn::rosnode
