#pragma once
/// \file
/// Conversions between ROS messages and Eigen (and the service fields' words): free functions,
/// no ROS runtime, tested without a master. Quaternions are normalised on the way in; nothing is
/// checked here (the input gate does that, input_gate.h).

#include <geometry_msgs/Point.h>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <geometry_msgs/Vector3.h>
#include <nav_msgs/Odometry.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "seadyn/deck/sao_records.h"

namespace seadyn::rosnode {

/// The numbers of an attachment sample handed to the input gate: position (3), quaternion
/// x y z w (4), then linear and angular velocity (6, zero for a pose without a twist).
using PoseValues = Eigen::Matrix<double, 13, 1>;

/// A pose or transform as an isometry (the quaternion normalised).
Eigen::Isometry3d ToIsometry(const geometry_msgs::Pose& pose);
Eigen::Isometry3d ToIsometry(const geometry_msgs::Transform& transform);

Eigen::Vector3d ToEigen(const geometry_msgs::Vector3& v);
geometry_msgs::Point ToPoint(const Eigen::Vector3d& v);
geometry_msgs::Vector3 ToVector(const Eigen::Vector3d& v);

/// |q| of a quaternion message (1 for a rotation).
double QuaternionNorm(const geometry_msgs::Quaternion& q);

/// The gate's numbers (PoseValues) of a pose (velocities zero), a transform (likewise) and an
/// odometry message (pose, then the twist as given).
PoseValues ValuesOf(const geometry_msgs::Pose& pose);
PoseValues ValuesOf(const geometry_msgs::Transform& transform);
PoseValues ValuesOf(const nav_msgs::Odometry& odometry);

/// run_static's `method`: "MNR", "RFB", "SLI", "VRR", "VRS" (exact); nullopt for anything else.
std::optional<deck::SolutionMethod> ParseSolutionMethod(const std::string& word);

}  // namespace seadyn::rosnode
