#include "seadyn/ros/msg_conversion.h"

#include <gtest/gtest.h>

#include <cmath>

namespace seadyn::rosnode {
namespace {

geometry_msgs::Quaternion Quaternion(double x, double y, double z, double w) {
  geometry_msgs::Quaternion q;
  q.x = x;
  q.y = y;
  q.z = z;
  q.w = w;
  return q;
}

TEST(RosMsgConversion, PoseAndTransformGiveTheSameIsometry) {
  geometry_msgs::Pose p;
  p.position.x = 1.0;
  p.position.y = -2.0;
  p.position.z = 3.0;
  // A quarter turn about z, not normalised (twice the unit quaternion).
  p.orientation = Quaternion(0.0, 0.0, 2.0 * std::sqrt(0.5), 2.0 * std::sqrt(0.5));
  geometry_msgs::Transform t;
  t.translation.x = 1.0;
  t.translation.y = -2.0;
  t.translation.z = 3.0;
  t.rotation = p.orientation;
  const Eigen::Isometry3d a = ToIsometry(p), b = ToIsometry(t);
  EXPECT_TRUE(a.isApprox(b, 0.0)) << a.matrix() << "\n" << b.matrix();
  const Eigen::Vector3d x = a * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x.x(), 1.0, 1e-12);
  EXPECT_NEAR(x.y(), -1.0, 1e-12);
  EXPECT_NEAR(x.z(), 3.0, 1e-12);
  EXPECT_NEAR(a.linear().determinant(), 1.0, 1e-12);
}

TEST(RosMsgConversion, VectorsAndPoints) {
  geometry_msgs::Vector3 v;
  v.x = 0.5;
  v.y = -1.5;
  v.z = 2.5;
  EXPECT_EQ(ToEigen(v), Eigen::Vector3d(0.5, -1.5, 2.5));
  const geometry_msgs::Point p = ToPoint(Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(p.x, 1.0);
  EXPECT_EQ(p.y, 2.0);
  EXPECT_EQ(p.z, 3.0);
  const geometry_msgs::Vector3 w = ToVector(Eigen::Vector3d(-1.0, 0.0, 4.0));
  EXPECT_EQ(ToEigen(w), Eigen::Vector3d(-1.0, 0.0, 4.0));
}

TEST(RosMsgConversion, QuaternionNorm) {
  EXPECT_DOUBLE_EQ(QuaternionNorm(Quaternion(0.0, 0.0, 0.0, 1.0)), 1.0);
  EXPECT_DOUBLE_EQ(QuaternionNorm(Quaternion(1.0, 2.0, 2.0, 4.0)), 5.0);
  EXPECT_EQ(QuaternionNorm(Quaternion(0.0, 0.0, 0.0, 0.0)), 0.0);
}

TEST(RosMsgConversion, GateValuesOfPosesAndOdometry) {
  nav_msgs::Odometry o;
  o.pose.pose.position.x = 1.0;
  o.pose.pose.position.y = 2.0;
  o.pose.pose.position.z = 3.0;
  o.pose.pose.orientation = Quaternion(0.1, 0.2, 0.3, 0.9);
  o.twist.twist.linear.x = 4.0;
  o.twist.twist.linear.y = 5.0;
  o.twist.twist.linear.z = 6.0;
  o.twist.twist.angular.x = 7.0;
  o.twist.twist.angular.y = 8.0;
  o.twist.twist.angular.z = 9.0;
  PoseValues expected;
  expected << 1.0, 2.0, 3.0, 0.1, 0.2, 0.3, 0.9, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0;
  EXPECT_EQ(ValuesOf(o), expected);
  PoseValues pose_only = expected;
  pose_only.tail<6>().setZero();
  EXPECT_EQ(ValuesOf(o.pose.pose), pose_only);
  geometry_msgs::Transform t;
  t.translation.x = 1.0;
  t.translation.y = 2.0;
  t.translation.z = 3.0;
  t.rotation = o.pose.pose.orientation;
  EXPECT_EQ(ValuesOf(t), pose_only);
}

TEST(RosMsgConversion, SolutionMethods) {
  EXPECT_EQ(ParseSolutionMethod("MNR"), deck::SolutionMethod::kMnr);
  EXPECT_EQ(ParseSolutionMethod("RFB"), deck::SolutionMethod::kRfb);
  EXPECT_EQ(ParseSolutionMethod("SLI"), deck::SolutionMethod::kSli);
  EXPECT_EQ(ParseSolutionMethod("VRR"), deck::SolutionMethod::kVrr);
  EXPECT_EQ(ParseSolutionMethod("VRS"), deck::SolutionMethod::kVrs);
  EXPECT_FALSE(ParseSolutionMethod("mnr"));
  EXPECT_FALSE(ParseSolutionMethod(""));
  EXPECT_FALSE(ParseSolutionMethod("MNR "));
}

}  // namespace
}  // namespace seadyn::rosnode
