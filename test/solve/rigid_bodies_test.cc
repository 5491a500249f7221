// Tests of the rigid bodies of the statics (include/seadyn/solve/rigid_bodies.h): the slaves'
// kinematics, the tangent of the folded residual against its central differences, and the
// equilibrium identities of a submerged buoy on one tether in a current.

#include "seadyn/solve/rigid_bodies.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../deck_case.h"
#include "../sao_shims.h"
#include "seadyn/physics/rotation.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/static_solver.h"
#include "tangent_difference.h"

namespace seadyn::solve {
namespace {

using test_support::LoadDeck;

std::string Join(const std::vector<std::string>& v) { return test_support::JoinLines(v); }

// A buoy (nodes 4, 5) on three stretched lines from three anchors, its slaves 6-8, gravity −Z,
// in still water (the tangent leaves out the drag): three lines, so no roll is held.
const char* const kThreeLines =
    "BUOY ON THREE LINES;\nPROB\n8,3,-3\nFLUI\n0,1,1.3e-5,64\n"
    "MATE\n1,,0.1,0.2,1,W8,0,1e5,1\nBODY\n1,,800,4\n"
    "NODE\n1,,-50,0,-60,1,1,1\n2,,30,40,-60,1,1,1\n3,,30,-40,-60,1,1,1\n4,,0,0,-5\n5,,0,0,0\n"
    "6,,-1,0,-6,4,4,4\n7,,0.5,0.8,-6,4,4,4\n8,,0.5,-0.8,-6,4,4,4\n"
    "ELEM\n1,1,6,,1,W10,70\n2,2,7,,1,W10,72\n3,3,8,,1,W10,72\n"
    "BLOC;1,4\nDEAD\nSOLU,,,1e-9,1e-9\nEND\n";

TEST(RigidBodiesTest, SlavesFollowTheirBodyUnderFiniteRotation) {
  auto c = LoadDeck(kThreeLines);
  ASSERT_TRUE(c->built) << c->diags.FormatAll();
  RigidBodies rb;
  rb.Setup(c->model());
  ASSERT_EQ(rb.bodies().size(), 1u);
  ASSERT_EQ(rb.slaves().size(), 3u);
  EXPECT_TRUE(rb.held_components().empty());  // three lines: nothing held
  Eigen::VectorXd x = c->built->state.positions;
  const Eigen::Vector3d xk(2.0, -1.0, -4.0);
  x.segment<3>(9) = xk;
  double worst = 0.0;
  for (const double angle : {0.0, 0.2, 1.0, 1.5707963267948966}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
    x.segment<3>(12) = angle * axis;
    rb.Position(&x);
    const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    for (int s = 5; s < 8; ++s) {
      const Eigen::Vector3d d0 =
          c->model().nodes[static_cast<std::size_t>(s)].position - c->model().nodes[3].position;
      worst = std::max(worst, (x.segment<3>(3 * s) - (xk + r * d0)).norm());
    }
  }
  std::printf("slave positions against Rodrigues' formula up to 90 degrees: %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(RigidBodiesTest, TangentIsTheDerivativeOfTheFoldedResidual) {
  auto c = LoadDeck(kThreeLines);
  ASSERT_TRUE(c->built) << c->diags.FormatAll();
  Summary failure;
  StaticContext ctx;
  std::optional<ForceModel> p =
      CreateForceModel(c->model(), c->sao(0), ctx, c->built->state, &failure);
  ASSERT_TRUE(p) << Join(failure.messages);
  const double lambda = 0.7;
  Eigen::VectorXd x = p->start_positions();
  x.segment<3>(9) += Eigen::Vector3d(1.0, -0.5, 0.7);
  x.segment<3>(12) = Eigen::Vector3d(0.3, -0.2, 0.5);
  ASSERT_EQ(p->dofs().free_count(), 6);  // the pair; the slaves are eliminated
  const test_support::TangentDifference d = test_support::CompareTangent(&*p, lambda, x);
  const double max_err = d.max_error, max_k = d.max_entry;
  std::printf("rigid-body tangent against central differences: %.2e of %.3g\n", max_err, max_k);
  EXPECT_GT(max_k, 100.0);
  EXPECT_LT(max_err, 1e-6 * max_k);
}

TEST(RigidBodiesTest, TimeDomainRefusesThem) {
  std::string text = kThreeLines;
  text.replace(text.find("END\n"), 4, "DYN\nTIME,0.01,1\nEND\n");
  auto c = LoadDeck(text);
  ASSERT_TRUE(c->built) << c->diags.FormatAll();
  Summary failure;
  StaticContext ctx;
  const std::optional<ForceModel> p =
      CreateForceModel(c->model(), c->sao(1), ctx, c->built->state, &failure);
  EXPECT_FALSE(p);
  EXPECT_EQ(
      Join(failure.messages),
      "DYN subanalysis: slave nodes and rigid bodies (ships and mooring buoys, NODE "
      "constraint codes N > 3, SHIP) are supported in DEAD, LIVE and MODE only yet (node 4)\n");
}

TEST(RigidBodiesTest, AFreeRotationIsNamed) {
  // A buoy held in place (node 4 fixed) whose slaves carry no line: its roll about X (the line
  // 6-7) is held, and nothing resists its rotations about Y and Z.
  auto c = LoadDeck(
      "FREE ROTATION;\nPROB\n7,2,-3\nFLUI;0,1\nMATE;1,,0.1,0.2,1,W8,0,1e5,1\nBODY;1,,800,4\n"
      "NODE\n1,,0,0,0,1,1,1\n2,,10,0,-1\n3,,20,0,0,1,1,1\n4,,0,30,-5,1,1,1\n5,,0,0,0\n"
      "6,,-1,30,-6,4,4,4\n7,,1,30,-6,4,4,4\nELEM\n1,1,2,,1\n2,2,3,,1\nBLOC;1,4\nDEAD\nEND\n");
  ASSERT_TRUE(c->built) << c->diags.FormatAll();
  const StaticResult r = SolveStatic(c->model(), c->sao(0), StaticContext{}, c->built->state);
  EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
  const std::string messages = Join(r.summary.messages);
  EXPECT_NE(messages.find("EQUATION DECOMPOSITION FAILED ON ROW 14 (node 5, direction Y)\n"
                          "node 5 holds the angles of the rigid body at node 4: its rotation "
                          "about Y is free (no line or load resists it): hold that angle (FIX) "
                          "or attach a line that resists it\n"),
            std::string::npos)
      << messages;
}

/// A submerged spherical buoy (net buoyancy 500, diameter 4; nodes 10, 11) on one tether of
/// nine elements from an anchor 100 below, its attachment slave 12 at the buoy's bottom and a
/// second slave 13 at its top (one line: the roll about the line 12-13, global Y, is held);
/// gravity −Y; DEAD, then a LIVE in a uniform current of 3 along X.
std::string OneTether() {
  std::string t = "SUBMERGED BUOY ON ONE TETHER;\nPROB\n13,9,-2\nFLUI;0,1\n";
  t += "MATE;1,,.1,.5,W9,1.E4,1\nBODY;1,,500,4\nNODE\n";
  for (int k = 1; k <= 9; ++k) {
    t += std::to_string(k) + ",,0," + std::to_string(-102 + 10 * (k - 1)) + ",0" +
         (k == 1 ? ",1,1,1" : "") + "\n";
  }
  t += "10,,0,-10,0\n11,,0,0,0\n12,,0,-12,0,10,10,10\n13,,0,-8,0,10,10,10\n";
  t += "ELEM\n1,1,2,,1\n8,8,9,,1\n9,9,12,,1\nBLOC;1,10\nFLOW;1,1,3.0\n";
  t += "DEAD\nSOLU,,.1\nLIVE\nCURR,1,1,1\nSOLU,,,1e-10,1e-10\nEND\n";
  return t;
}

TEST(RigidBodiesTest, TetheredBuoyInACurrentPullsThroughItsCentre) {
  auto c = LoadDeck(OneTether());
  ASSERT_TRUE(c->built) << c->diags.FormatAll();
  const StaticResult dead = SolveStatic(c->model(), c->sao(0), StaticContext{}, c->built->state);
  ASSERT_EQ(dead.summary.status, SolveStatus::kConverged) << Join(dead.summary.messages);
  const StaticResult live = SolveStatic(c->model(), c->sao(1), StaticContext{}, dead.state);
  ASSERT_EQ(live.summary.status, SolveStatus::kConverged) << Join(live.summary.messages);
  // The force on the body at its attachment: the top element's tension with the loads lumped
  // at the slave (half that element's weight and drag), from the force model at equilibrium.
  Summary failure;
  std::optional<ForceModel> p =
      CreateForceModel(c->model(), c->sao(1), StaticContext{}, live.state, &failure);
  ASSERT_TRUE(p) << Join(failure.messages);
  Eigen::VectorXd r;
  std::string why;
  ASSERT_TRUE(p->Residual(1.0, live.state.positions, &r, &why)) << why;
  const RigidBodies& rb = p->rigid_bodies();
  ASSERT_EQ(rb.slaves().size(), 2u);
  EXPECT_EQ(rb.held_components(), std::vector<int>{3 * 10 + 1});  // node 11's Y angle
  const Eigen::Vector3d f = rb.slaves()[0].force;
  const Eigen::Vector3d xk = live.state.positions.segment<3>(3 * 9);
  const Eigen::Vector3d xs = live.state.positions.segment<3>(3 * 11);
  const Eigen::Vector3d arm = xs - xk;
  // Buoyancy and the buoy's drag act at its centre, so the attachment force's line of action
  // passes through it.
  const double miss = std::atan2(arm.cross(f).norm(), arm.dot(f));
  const Eigen::Vector3d theta = live.state.positions.segment<3>(3 * 10);
  const double tilt = std::atan2(arm.x(), -arm.y());  // from straight down, about +Z
  std::printf(
      "buoy in a current: offset %.4f, %.4f; attachment force %.4f, %.4f at %.2e rad "
      "from the centre; rotation %.9f, tilt %.9f\n",
      xk.x(), xk.y(), f.x(), f.y(), miss, theta.z(), tilt);
  EXPECT_GT(xk.x(), 1.0);      // the current carries it downstream
  EXPECT_GT(f.norm(), 100.0);  // the tether is taut
  EXPECT_LT(miss, 1e-6);
  EXPECT_NEAR(theta.z(), tilt, 1e-9);
  EXPECT_NEAR(arm.norm(), 2.0, 1e-12);  // the offset is rigid
  EXPECT_NEAR(theta.x(), 0.0, 1e-12);   // a plane problem stays plane
  EXPECT_EQ(theta.y(), 0.0);            // held
}

TEST(RigidBodiesTest, TwoLineExampleIsMirrorSymmetricAtRest) {
  // config/decks/mooring_buoy_two_lines.sdn: the DEAD equilibrium of a layout symmetric about
  // X = 0 is symmetric (node i of line 1 mirrors node i + 10 of line 2), the buoy unturned;
  // the current of its LIVE pitches it.
  std::ifstream in(std::string(SEADYN_SOURCE_DIR) + "/config/decks/mooring_buoy_two_lines.sdn");
  ASSERT_TRUE(in) << "the example deck is not found";
  std::stringstream text;
  text << in.rdbuf();
  auto c = LoadDeck(text.str());
  ASSERT_TRUE(c->built) << c->diags.FormatAll();
  const StaticResult dead = SolveStatic(c->model(), c->sao(0), StaticContext{}, c->built->state);
  ASSERT_EQ(dead.summary.status, SolveStatus::kConverged) << Join(dead.summary.messages);
  const Eigen::VectorXd& x = dead.state.positions;
  double mirror = 0.0;
  for (int i = 1; i < 10; ++i) {  // nodes 2-10 against 12-20 (0-based 1-9, 11-19)
    const Eigen::Vector3d a = x.segment<3>(3 * i), b = x.segment<3>(3 * (i + 10));
    mirror = std::max({mirror, std::abs(a.x() + b.x()), std::abs(a.z() - b.z())});
  }
  const double t1 = dead.state.tensions[9], t2 = dead.state.tensions[19];
  std::printf("two-line buoy at rest: mirror error %.2e m, top tensions %.6f / %.6f N\n", mirror,
              t1, t2);
  EXPECT_LT(mirror, 1e-9);
  EXPECT_NEAR(t1 / t2, 1.0, 1e-9);
  EXPECT_LT(x.segment<3>(3 * 21).norm(), 1e-9);  // the buoy's rotation
  const StaticResult live = SolveStatic(c->model(), c->sao(1), StaticContext{}, dead.state);
  ASSERT_EQ(live.summary.status, SolveStatus::kConverged) << Join(live.summary.messages);
  EXPECT_GT(std::abs(live.state.positions[3 * 21 + 1]), 1e-3);  // pitched about Y
  EXPECT_EQ(live.state.positions[3 * 21], 0.0);                 // its roll held
}

}  // namespace
}  // namespace seadyn::solve
