// Tests of the nodal mass (include/seadyn/solve/mass.h): totals against the element and body
// masses of the doc/readings.md, the direction of the line added mass in each kind, the
// consistent element blocks, and the allocation-free Update after a payout.

#include "seadyn/solve/mass.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "../deck_case.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/reader.h"
#include "seadyn/model/builder.h"

namespace seadyn::solve {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Case = test_support::DeckCase;

std::unique_ptr<Case> Load(const std::string& text) { return test_support::LoadDeck(text); }

// Water (gamma 64) below Y = 0, air (gamma 0.0765) above; gravity -Y, g = 32.2. Two materials
// (material 2's G3 is given in air), three elements (element 3 in air), a sphere at node 2 and
// an in-line cylinder at node 3 (oriented by elements 2 and 3), a sphere in air at node 4
// (its ADM given in air, MEDMB 2).
const char* const kDeck =
    "MASS;\nPROB\n4,3,-2,,,,32.2\nFLUI\n0,0,1e-5,64\n,0,1.6e-4,0.0765\n"
    "MATE\n1,,0.5,2.0,1,0.8,,0,1e6,1\n2,,0.3,0.7,2,,,0,2e6,1\n"
    "BODY\n1,,-100,2\n2,,-40,1,3\n3,,-5,1.5,,0.7,,,,2\n"
    "NODE\n1,,0,-100,0,1,1,1\n2,,30,-60,40\n3,,30,-20,40\n4,,30,10,40\n"
    "ELEM\n1,1,2,,1,W8,2,,51\n2,2,3,,2,W10,40.5\n3,3,4,,2,,,,,30.2,2\n"
    "BLOC\n1,2\n2,3\n3,4\n"
    "MODE\nEND\n";

double Circle(double d) { return kPi * d * d / 4.0; }

// The masses by hand from the readings.
struct Hand {
  double g = 32.2, gw = 64.0, ga = 0.0765;
  double rho_w = 64.0 / 32.2, rho_a = 0.0765 / 32.2;
  // per unstretched length
  double ms1 = (2.0 + 64.0 * Circle(0.5)) / 32.2;     // material 1, MED water
  double ms2 = (0.7 + 0.0765 * Circle(0.3)) / 32.2;   // material 2, MED air
  double ma1 = 0.8 * (64.0 / 32.2) * Circle(0.5);     // CAMC 0.8 in water
  double ma2w = 1.0 * (64.0 / 32.2) * Circle(0.3);    // element 2 in water (MEDIUM 1)
  double ma2a = 1.0 * (0.0765 / 32.2) * Circle(0.3);  // element 3 in air (MEDIUM 2)
  double v1 = kPi * 8.0 / 6.0, v2 = Circle(1.0) * 3.0, v3 = kPi * 1.5 * 1.5 * 1.5 / 6.0;
  double mb1 = (64.0 * v1 + 100.0) / 32.2;
  double mb2 = (64.0 * v2 + 40.0) / 32.2;
  double mb3 = (0.0765 * v3 + 5.0) / 32.2;  // ADM given in air (MEDMB 2)
  double ab1 = 0.5 * (64.0 / 32.2) * v1;    // default sphere BAMC 0.5, node 2 in water
  double ab2 = 1.0 * (64.0 / 32.2) * v2;    // default cylinder BAMC 1.0, node 3 in water
  double ab3 = 0.7 * (0.0765 / 32.2) * v3;  // node 4 in air
};

TEST(MassTest, TotalsAreTheElementAndBodyMasses) {
  auto c = Load(kDeck);
  ASSERT_TRUE(c->built);
  const model::State& s = c->state();
  ASSERT_DOUBLE_EQ(s.unstretched_lengths[0], 51.0);
  const Hand h;
  const double l1 = 51.0, l2 = 40.5, l3 = 30.2;
  const NodalMass m = ComputeNodalMass(c->model(), s, MassOptions{});
  ASSERT_EQ(m.node_count(), 4);
  const double structural = h.ms1 * l1 + h.ms2 * (l2 + l3) + h.mb1 + h.mb2 + h.mb3;
  const double added = h.ma1 * l1 + h.ma2w * l2 + h.ma2a * l3 + h.ab1 + h.ab2 + h.ab3;
  EXPECT_DOUBLE_EQ(m.TotalStructural(), structural);
  EXPECT_DOUBLE_EQ(m.TotalAdded(), added);
  EXPECT_DOUBLE_EQ(ElementStructuralMass(c->model(), s, 0), h.ms1 * l1);
  EXPECT_DOUBLE_EQ(ElementAddedMass(c->model(), s, 2), h.ma2a * l3);
  // Per node: node 2 gets half of elements 1 and 2 and body 1.
  EXPECT_DOUBLE_EQ(m.structural[1], 0.5 * h.ms1 * l1 + 0.5 * h.ms2 * l2 + h.mb1);
  EXPECT_DOUBLE_EQ(m.added[1], 0.5 * h.ma1 * l1 + 0.5 * h.ma2w * l2 + h.ab1);
  EXPECT_DOUBLE_EQ(m.structural[0], 0.5 * h.ms1 * l1);
  // The diagonal kind: isotropic, structural + added on each component.
  for (int i = 0; i < 4; ++i) {
    const Eigen::Matrix3d expected = (m.structural[i] + m.added[i]) * Eigen::Matrix3d::Identity();
    EXPECT_TRUE(m.blocks[static_cast<std::size_t>(i)].isApprox(expected, 1e-15)) << i;
    for (int j = 0; j < 3; ++j) EXPECT_EQ(m.diagonal[3 * i + j], m.blocks[i](j, j));
  }
  EXPECT_EQ(m.consistent.rows(), 0);
  // Structural only.
  MassOptions dry;
  dry.added_mass = false;
  const NodalMass md = ComputeNodalMass(c->model(), s, dry);
  EXPECT_DOUBLE_EQ(md.TotalStructural(), structural);
  EXPECT_EQ(md.TotalAdded(), 0.0);
  EXPECT_DOUBLE_EQ(md.diagonal.sum(), 3.0 * structural);
}

TEST(MassTest, BlockKindPutsLineAddedMassNormalToTheElement) {
  auto c = Load(kDeck);
  ASSERT_TRUE(c->built);
  const model::State& s = c->state();
  const Hand h;
  MassOptions o;
  o.kind = MassMatrixKind::kLumpedBlock;
  const NodalMass m = ComputeNodalMass(c->model(), s, o);
  // Node 1 has element 1 only: tangential mass = structural, normal = structural + added.
  const Eigen::Vector3d t =
      (s.position(model::NodeId{2}) - s.position(model::NodeId{1})).normalized();
  const Eigen::Vector3d n1 = t.cross(Eigen::Vector3d::UnitY()).normalized();
  const Eigen::Vector3d n2 = t.cross(n1);
  const Eigen::Matrix3d& b = m.blocks[0];
  EXPECT_NEAR(t.dot(b * t), 0.5 * h.ms1 * 51.0, 1e-12);
  EXPECT_NEAR(n1.dot(b * n1), 0.5 * (h.ms1 + h.ma1) * 51.0, 1e-12);
  EXPECT_NEAR(n2.dot(b * n2), 0.5 * (h.ms1 + h.ma1) * 51.0, 1e-12);
  EXPECT_NEAR((b * t - t.dot(b * t) * t).norm(), 0.0, 1e-12);  // t is an eigenvector
  EXPECT_TRUE(b.isApprox(b.transpose(), 0.0));
  // The cylinder at node 4's neighbour node 3 is vertical (elements 2 and 3 along Y): its
  // added mass is horizontal only; the sphere at node 4 is isotropic.
  const Eigen::Matrix3d& b3 = m.blocks[2];
  EXPECT_NEAR(b3(1, 1), 0.5 * h.ms2 * (40.5 + 30.2) + h.mb2, 1e-12);
  EXPECT_NEAR(b3(0, 0),
              0.5 * h.ms2 * (40.5 + 30.2) + 0.5 * (h.ma2w * 40.5 + h.ma2a * 30.2) + h.mb2 + h.ab2,
              1e-12);
  EXPECT_NEAR(b3(0, 0), b3(2, 2), 1e-12);
  EXPECT_NEAR(m.blocks[3](1, 1), 0.5 * h.ms2 * 30.2 + h.mb3 + h.ab3, 1e-13);
  // The totals do not depend on the kind.
  const NodalMass md = ComputeNodalMass(c->model(), s, MassOptions{});
  EXPECT_DOUBLE_EQ(m.TotalStructural(), md.TotalStructural());
  EXPECT_DOUBLE_EQ(m.TotalAdded(), md.TotalAdded());
}

TEST(MassTest, ConsistentKindHasTheElementMatrices) {
  auto c = Load(kDeck);
  ASSERT_TRUE(c->built);
  const model::State& s = c->state();
  const Hand h;
  MassOptions o;
  o.kind = MassMatrixKind::kConsistent;
  const NodalMass m = ComputeNodalMass(c->model(), s, o);
  ASSERT_EQ(m.consistent.rows(), 12);
  const Eigen::MatrixXd k(m.consistent);
  EXPECT_TRUE(k.isApprox(k.transpose(), 0.0));
  // Element 1 (nodes 1, 2): M = ms I + ma (I - t t^T) times l0; (1,1) block M/3, (1,2) M/6.
  const Eigen::Vector3d t =
      (s.position(model::NodeId{2}) - s.position(model::NodeId{1})).normalized();
  const Eigen::Matrix3d me = 51.0 * (h.ms1 * Eigen::Matrix3d::Identity() +
                                     h.ma1 * (Eigen::Matrix3d::Identity() - t * t.transpose()));
  EXPECT_TRUE(Eigen::Matrix3d(k.block<3, 3>(0, 0)).isApprox(me / 3.0, 1e-14));
  EXPECT_TRUE(Eigen::Matrix3d(k.block<3, 3>(0, 3)).isApprox(me / 6.0, 1e-14));
  EXPECT_TRUE(Eigen::Matrix3d(k.block<3, 3>(0, 6)).isZero(0.0));  // nodes 1, 3 not connected
  // Row sums are the lumped blocks (the block kind's).
  MassOptions ob;
  ob.kind = MassMatrixKind::kLumpedBlock;
  const NodalMass mb = ComputeNodalMass(c->model(), s, ob);
  for (int i = 0; i < 4; ++i) {
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
    for (int j = 0; j < 4; ++j) sum += k.block<3, 3>(3 * i, 3 * j);
    EXPECT_TRUE(sum.isApprox(mb.blocks[i], 1e-13)) << i;
    EXPECT_TRUE(m.blocks[i].isApprox(mb.blocks[i], 1e-15)) << i;
  }
  // Total: 1ᵀ M 1 per direction = total mass in that direction.
  Eigen::VectorXd ex = Eigen::VectorXd::Zero(12);
  for (int i = 0; i < 4; ++i) ex[3 * i] = 1.0;
  EXPECT_NEAR(ex.dot(k * ex), mb.diagonal.dot(ex), 1e-12);
}

TEST(MassTest, UpdateFollowsPayoutWithoutAllocating) {
  auto c = Load(kDeck);
  ASSERT_TRUE(c->built);
  model::State s = c->state();
  const Hand h;
  for (MassMatrixKind kind : {MassMatrixKind::kLumpedDiagonal, MassMatrixKind::kLumpedBlock,
                              MassMatrixKind::kConsistent}) {
    MassOptions o;
    o.kind = kind;
    NodalMass m = ComputeNodalMass(c->model(), s, o);
    const double* blocks = m.blocks.data()->data();
    const double* diag = m.diagonal.data();
    const double* values = m.consistent.valuePtr();
    model::State paid = s;
    paid.unstretched_lengths[0] = 60.0;  // element 1 paid out by 9
    paid.active[2] = false;              // element 3 taken out
    ASSERT_TRUE(Update(c->model(), paid, o, &m));
    EXPECT_EQ(m.blocks.data()->data(), blocks);
    EXPECT_EQ(m.diagonal.data(), diag);
    EXPECT_EQ(m.consistent.valuePtr(), values);
    const NodalMass fresh = ComputeNodalMass(c->model(), paid, o);
    EXPECT_DOUBLE_EQ(m.TotalStructural(), h.ms1 * 60.0 + h.ms2 * 40.5 + h.mb1 + h.mb2 + h.mb3);
    EXPECT_DOUBLE_EQ(m.TotalStructural(), fresh.TotalStructural());
    EXPECT_EQ(m.diagonal, fresh.diagonal);
    if (kind == MassMatrixKind::kConsistent) {
      EXPECT_EQ(Eigen::MatrixXd(m.consistent), Eigen::MatrixXd(fresh.consistent));
    }
    // A wrong kind or size is refused, the mass unchanged.
    MassOptions other;
    other.kind = kind == MassMatrixKind::kLumpedDiagonal ? MassMatrixKind::kLumpedBlock
                                                         : MassMatrixKind::kLumpedDiagonal;
    EXPECT_FALSE(Update(c->model(), s, other, &m));
    model::State bad = s;
    bad.unstretched_lengths.resize(2);
    EXPECT_FALSE(Update(c->model(), bad, o, &m));
    EXPECT_EQ(m.diagonal, fresh.diagonal);
  }
}

TEST(MassTest, WrongStateSizeGivesNoNodes) {
  auto c = Load(kDeck);
  ASSERT_TRUE(c->built);
  model::State s = c->state();
  s.positions.resize(3);
  EXPECT_EQ(ComputeNodalMass(c->model(), s, MassOptions{}).node_count(), 0);
}

}  // namespace
}  // namespace seadyn::solve
