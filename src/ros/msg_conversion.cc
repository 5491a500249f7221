#include "seadyn/ros/msg_conversion.h"

#include <cmath>

namespace seadyn::rosnode {

Eigen::Isometry3d ToIsometry(const geometry_msgs::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const geometry_msgs::Quaternion& q = pose.orientation;
  t.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

Eigen::Isometry3d ToIsometry(const geometry_msgs::Transform& transform) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const geometry_msgs::Quaternion& q = transform.rotation;
  t.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
  t.translation() = ToEigen(transform.translation);
  return t;
}

Eigen::Vector3d ToEigen(const geometry_msgs::Vector3& v) { return {v.x, v.y, v.z}; }

geometry_msgs::Point ToPoint(const Eigen::Vector3d& v) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

geometry_msgs::Vector3 ToVector(const Eigen::Vector3d& v) {
  geometry_msgs::Vector3 p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

double QuaternionNorm(const geometry_msgs::Quaternion& q) {
  return std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
}

PoseValues ValuesOf(const geometry_msgs::Pose& pose) {
  PoseValues raw = PoseValues::Zero();
  const geometry_msgs::Point& p = pose.position;
  const geometry_msgs::Quaternion& q = pose.orientation;
  raw.head<7>() << p.x, p.y, p.z, q.x, q.y, q.z, q.w;
  return raw;
}

PoseValues ValuesOf(const geometry_msgs::Transform& transform) {
  PoseValues raw = PoseValues::Zero();
  const geometry_msgs::Vector3& p = transform.translation;
  const geometry_msgs::Quaternion& q = transform.rotation;
  raw.head<7>() << p.x, p.y, p.z, q.x, q.y, q.z, q.w;
  return raw;
}

PoseValues ValuesOf(const nav_msgs::Odometry& odometry) {
  PoseValues raw = ValuesOf(odometry.pose.pose);
  const geometry_msgs::Twist& t = odometry.twist.twist;
  raw.tail<6>() << t.linear.x, t.linear.y, t.linear.z, t.angular.x, t.angular.y, t.angular.z;
  return raw;
}

std::optional<deck::SolutionMethod> ParseSolutionMethod(const std::string& word) {
  if (word == "MNR") return deck::SolutionMethod::kMnr;
  if (word == "RFB") return deck::SolutionMethod::kRfb;
  if (word == "SLI") return deck::SolutionMethod::kSli;
  if (word == "VRR") return deck::SolutionMethod::kVrr;
  if (word == "VRS") return deck::SolutionMethod::kVrs;
  return std::nullopt;
}

}  // namespace seadyn::rosnode
