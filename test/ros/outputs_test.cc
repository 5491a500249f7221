#include "seadyn/ros/outputs.h"

#include <gtest/gtest.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <limits>

namespace seadyn::rosnode {
namespace {

// Three nodes in a line along deck X (Y down), two elements, a body at node 1.
struct Fixture {
  model::Model m;
  model::State s;
  FrameMap frames;
  Fixture() {
    m.nodes.resize(3);
    for (int i = 0; i < 3; ++i) m.nodes[i].id = model::NodeId::FromIndex(i);
    m.nodes[2].constraints = {model::Constraint::kFixed, model::Constraint::kFixed,
                              model::Constraint::kFixed};
    m.elements.resize(2);
    for (int e = 0; e < 2; ++e) {
      m.elements[e].id = model::ElementId::FromIndex(e);
      m.elements[e].nodes = {model::NodeId::FromIndex(e), model::NodeId::FromIndex(e + 1)};
    }
    model::Body b;
    b.diameter = 20.0;
    m.bodies.push_back(b);
    model::BodyLocation bl;
    bl.node = model::NodeId{1};
    m.body_locations.push_back(bl);
    s.positions.resize(9);
    s.positions << 0, 0, 0, 100, 0, 0, 200, 0, 0;
    s.velocities = Eigen::VectorXd::Zero(9);
    s.velocities[3] = 10.0;
    s.unstretched_lengths.resize(2);
    s.unstretched_lengths << 99.0, 100.0;
    s.tensions.resize(2);
    s.tensions << 10.0, 20.0;
    s.active = {true, true};
    s.time = 1.5;
    model::Gravity g;
    g.axis = 1;
    g.sign = 1;
    frames = FrameMap(Units{0.0254, 4.448222}, GravityToWorldRotation(g));
  }
};

TEST(RosOutputs, CableState) {
  Fixture f;
  seadyn::CableState msg;
  SolverStatus st;
  st.iterations = 4;
  st.residual = 1e-5;
  ASSERT_TRUE(BuildCableState(f.m, f.s, f.frames, "world", {0.5}, {0.1}, st, &msg));
  ASSERT_EQ(msg.positions.size(), 3u);
  ASSERT_EQ(msg.tensions.size(), 2u);
  EXPECT_EQ(msg.header.frame_id, "world");
  EXPECT_EQ(msg.node_ids[2], 3);
  EXPECT_EQ(msg.element_nodes[2], 2);
  EXPECT_EQ(msg.element_nodes[3], 3);
  EXPECT_NEAR(msg.positions[1].x, 2.54, 1e-12);
  EXPECT_NEAR(msg.velocities[1].x, 0.254, 1e-12);
  EXPECT_NEAR(msg.tensions[1], 88.96444, 1e-9);
  EXPECT_NEAR(msg.unstretched_lengths[0], 99.0 * 0.0254, 1e-12);
  EXPECT_NEAR(msg.strains[0], 1.0 / 99.0, 1e-12);
  EXPECT_EQ(msg.strains[1], 0.0);
  EXPECT_TRUE(msg.active[1]);
  EXPECT_EQ(msg.sim_time, 1.5);
  EXPECT_EQ(msg.iterations, 4);
  EXPECT_EQ(msg.paid_out_lengths[0], 0.5);
  // A non-finite value is never published.
  f.s.tensions[0] = std::numeric_limits<double>::quiet_NaN();
  seadyn::CableState untouched;
  EXPECT_FALSE(BuildCableState(f.m, f.s, f.frames, "world", {}, {}, st, &untouched));
  EXPECT_TRUE(untouched.positions.empty());
}

TEST(RosOutputs, TensionColours) {
  const auto lo = TensionColour(0.0, 0.0, 100.0);
  EXPECT_EQ(lo.b, 1.0f);
  EXPECT_EQ(lo.r, 0.0f);
  const auto mid = TensionColour(50.0, 0.0, 100.0);
  EXPECT_EQ(mid.g, 1.0f);
  const auto hi = TensionColour(1e9, 0.0, 100.0);
  EXPECT_EQ(hi.r, 1.0f);
  EXPECT_EQ(hi.b, 0.0f);
  EXPECT_EQ(TensionColour(std::numeric_limits<double>::quiet_NaN(), 0, 100).b, 1.0f);
}

TEST(RosOutputs, MarkersStripBodyAndDeleteAll) {
  Fixture f;
  visualization_msgs::MarkerArray a;
  MarkerOptions o;
  o.tension_max = 100.0;
  ASSERT_TRUE(BuildMarkers(f.m, f.s, f.frames, "world", o, true, &a));
  ASSERT_EQ(a.markers.size(), 3u);
  EXPECT_EQ(a.markers[0].action, visualization_msgs::Marker::DELETEALL);
  EXPECT_EQ(a.markers[1].type, visualization_msgs::Marker::LINE_STRIP);
  ASSERT_EQ(a.markers[1].points.size(), 3u);
  ASSERT_EQ(a.markers[1].colors.size(), 3u);
  EXPECT_EQ(a.markers[1].colors[1], TensionColour(0.5 * (10 + 20) * 4.448222, 0, 100));
  EXPECT_EQ(a.markers[2].type, visualization_msgs::Marker::SPHERE);
  EXPECT_NEAR(a.markers[2].scale.x, 0.508, 1e-12);
  // An inactive middle element splits nothing away here but drops its segment.
  f.s.active[1] = false;
  ASSERT_TRUE(BuildMarkers(f.m, f.s, f.frames, "world", o, false, &a));
  ASSERT_EQ(a.markers.size(), 2u);
  EXPECT_EQ(a.markers[0].points.size(), 2u);
}

TEST(RosOutputs, SeabedBoxUnderTheCableAtTheBottomLimit) {
  // Deck Y is down (the fixture's gravity): a bottom limit at Y = 50 in is 1.27 m below the
  // world origin. The cable spans 0 to 200 in (5.08 m) along world X, at y = 0.
  Fixture f;
  f.m.flags.gravity.axis = 1;
  f.m.flags.gravity.sign = 1;
  model::LimitSet surface, bottom;
  surface.kind = model::LimitKind::kSurface;
  bottom.kind = model::LimitKind::kBottom;
  bottom.coordinate = 50.0;
  f.m.limits = {surface, bottom};
  model::LimitLocation at_surface, on_bottom;
  at_surface.node = model::NodeId{1};
  at_surface.limit_index = 0;
  on_bottom.node = model::NodeId{3};
  on_bottom.limit_index = 1;
  f.m.limit_locations = {at_surface, on_bottom};
  visualization_msgs::MarkerArray a;
  MarkerOptions o;
  ASSERT_TRUE(BuildMarkers(f.m, f.s, f.frames, "world", o, false, &a));
  ASSERT_EQ(a.markers.size(), 3u);  // strip, sphere, one box (the surface limit draws none)
  const visualization_msgs::Marker& box = a.markers[2];
  EXPECT_EQ(box.type, visualization_msgs::Marker::CUBE);
  EXPECT_EQ(box.ns, "seadyn_seabed");
  EXPECT_EQ(box.id, 2001);
  EXPECT_NEAR(box.pose.position.z + 0.5 * box.scale.z, -1.27, 1e-12);  // its top on the limit
  EXPECT_NEAR(box.pose.position.x, 2.54, 1e-12);
  EXPECT_NEAR(box.scale.x, 5.08 + 2 * 5.0, 1e-12);  // the 5 m minimum margin each side
  EXPECT_NEAR(box.scale.y, 2 * 5.0, 1e-12);
  EXPECT_LT(box.color.b, box.color.r);  // sand
  const float rigid_red = box.color.r;
  f.m.limits[1].seabed_stiffness = 1e5;  // elastic: darker sand
  ASSERT_TRUE(BuildMarkers(f.m, f.s, f.frames, "world", o, false, &a));
  EXPECT_LT(a.markers[2].color.r, rigid_red);
  o.seabed = false;
  ASSERT_TRUE(BuildMarkers(f.m, f.s, f.frames, "world", o, false, &a));
  EXPECT_EQ(a.markers.size(), 2u);
}

TEST(RosOutputs, ModeShapeMarkersOneNamespacePerMode) {
  Fixture f;
  visualization_msgs::MarkerArray a;
  MarkerOptions o;
  ModeShapeToDraw m1, m2;
  m1.shape = Eigen::VectorXd::Zero(9);
  m1.shape[4] = 1.0;  // node 2 along deck Y (down): world -Z
  m1.frequency = 0.125;
  m2.shape = Eigen::VectorXd::Zero(9);
  m2.shape[3] = -0.5;
  m2.shape[5] = 1.0;
  m2.frequency = 2.5;
  ASSERT_TRUE(BuildModeMarkers(f.m, f.s, f.frames, "world", o, {m1, m2}, 10.0, &a));
  // DELETEALL, then per namespace: a strip and the body sphere, and per mode its label.
  ASSERT_EQ(a.markers.size(), 1u + 2u + 3u + 3u);
  EXPECT_EQ(a.markers[0].action, visualization_msgs::Marker::DELETEALL);
  EXPECT_EQ(a.markers[1].ns, "equilibrium");
  EXPECT_EQ(a.markers[3].ns, "mode_1");
  EXPECT_EQ(a.markers[6].ns, "mode_2");
  const visualization_msgs::Marker& strip = a.markers[3];
  ASSERT_EQ(strip.type, visualization_msgs::Marker::LINE_STRIP);
  ASSERT_EQ(strip.points.size(), 3u);
  // Node 2 at deck (100, 10, 0) in inches: world (2.54, 0, -0.254) m.
  EXPECT_NEAR(strip.points[1].x, 2.54, 1e-12);
  EXPECT_NEAR(strip.points[1].z, -0.254, 1e-12);
  EXPECT_NEAR(strip.points[0].z, 0.0, 1e-12);
  EXPECT_EQ(strip.colors[0], strip.color);  // one colour per mode
  EXPECT_NE(a.markers[6].color, strip.color);
  const visualization_msgs::Marker& label = a.markers[5];
  EXPECT_EQ(label.type, visualization_msgs::Marker::TEXT_VIEW_FACING);
  EXPECT_EQ(label.id, 2000);
  EXPECT_EQ(label.text, "mode 1: 0.125 Hz");
  EXPECT_EQ(a.markers[8].text, "mode 2: 2.5 Hz");
  EXPECT_NEAR(label.pose.position.x, 2.54, 1e-12);  // at node 2, which moves most
  // A shape that does not fit, or a non-finite one: nothing.
  m2.shape.resize(6);
  EXPECT_FALSE(BuildModeMarkers(f.m, f.s, f.frames, "world", o, {m1, m2}, 10.0, &a));
  m1.shape[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(BuildModeMarkers(f.m, f.s, f.frames, "world", o, {m1}, 10.0, &a));
  EXPECT_EQ(a.markers.size(), 9u);  // untouched
}

TEST(RosOutputs, PointCloudFields) {
  Fixture f;
  sensor_msgs::PointCloud2 pc;
  ASSERT_TRUE(BuildPointCloud(
      f.m, f.s, f.frames, "world", [](const Eigen::Vector3d& p) { return p.x() / 10.0; }, &pc));
  EXPECT_EQ(pc.width, 3u);
  ASSERT_EQ(pc.fields.size(), 6u);
  EXPECT_EQ(pc.fields[3].name, "tension");
  EXPECT_EQ(pc.fields[5].name, "depth");
  sensor_msgs::PointCloud2ConstIterator<float> t(pc, "tension"), d(pc, "depth"), x(pc, "x");
  ++t;
  ++d;
  ++x;
  EXPECT_FLOAT_EQ(*t, static_cast<float>(15.0 * 4.448222));  // node 2: mean of both elements
  EXPECT_FLOAT_EQ(*d, static_cast<float>(10.0 * 0.0254));
  EXPECT_FLOAT_EQ(*x, 2.54f);
}

TEST(RosOutputs, WrenchInVehicleFrameWithMoment) {
  geometry_msgs::WrenchStamped w;
  Eigen::Isometry3d vehicle = Eigen::Isometry3d::Identity();
  vehicle.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  ASSERT_TRUE(
      BuildWrench(Eigen::Vector3d(0, 10, 0), vehicle, Eigen::Vector3d(0, 0, -1), "rov", &w));
  EXPECT_EQ(w.header.frame_id, "rov");
  EXPECT_NEAR(w.wrench.force.x, 10.0, 1e-12);  // world +Y is the vehicle's +X
  EXPECT_NEAR(w.wrench.force.y, 0.0, 1e-12);
  // r × f = (0, 0, −1) × (10, 0, 0) = (0, −10, 0).
  EXPECT_NEAR(w.wrench.torque.y, -10.0, 1e-12);
  EXPECT_FALSE(BuildWrench(Eigen::Vector3d(std::nan(""), 0, 0), vehicle, Eigen::Vector3d::Zero(),
                           "rov", &w));
}

TEST(RosOutputs, WinchAndTransforms) {
  sensor_msgs::JointState js;
  ASSERT_TRUE(BuildWinch({1.0}, {0.5}, {200.0}, &js));
  EXPECT_EQ(js.name[0], "payout_1");
  EXPECT_EQ(js.position[0], 1.0);
  EXPECT_EQ(js.velocity[0], 0.5);
  EXPECT_EQ(js.effort[0], 200.0);
  EXPECT_FALSE(BuildWinch({1.0}, {}, {200.0}, &js));
  Fixture f;
  std::vector<geometry_msgs::TransformStamped> t;
  BuildNodeTransforms(f.m, f.s, f.frames, "world", "seadyn/", 2, FreeEndNode(f.m, {}), &t);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].child_frame_id, "seadyn/node_1");
  EXPECT_EQ(t[1].child_frame_id, "seadyn/node_3");
  EXPECT_EQ(t[2].child_frame_id, "seadyn/free_end");
  EXPECT_NEAR(t[2].transform.translation.x, 0.0, 1e-12);  // node 1: node 3 is fixed
  EXPECT_EQ(FreeEndNode(f.m, {1}), 0);
  StampGuard g;
  EXPECT_TRUE(g.Due(1.0));
  EXPECT_FALSE(g.Due(1.0));
  EXPECT_FALSE(g.Due(0.5));
  EXPECT_TRUE(g.Due(1.1));
}

}  // namespace
}  // namespace seadyn::rosnode
