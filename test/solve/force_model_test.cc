// Tests of the force model (include/seadyn/solve/force_model.h): the load setup of DEAD
// and LIVE, the constraints, the DOF map, and the residual/tangent assembly (the tangent is
// checked against central differences of the residual).

#include "seadyn/solve/force_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../deck_case.h"
#include "../sao_shims.h"
#include "tangent_difference.h"

namespace seadyn::solve {
namespace {

using Case = test_support::DeckCase;
using test_support::LoadDeck;

std::unique_ptr<Case> Load(const std::string& text) { return LoadDeck(text); }

std::string Join(const std::vector<std::string>& v) { return test_support::JoinLines(v); }

// A 3-D structure with stretched straight elements of three laws (linear, power law b = 1.5,
// a table), a compression element in compression, a slack element and a catenary element whose
// bottom node is fixed; gravity in -Z, point loads.
const char* const kSpatial =
    "SPATIAL;\nPROB\n6,7,-3\n"
    "MATE\n1,,0.1,0.3,1,W8,0,5000,1\n2,,0.1,0.2,1,W8,0,8000,1.5\n"
    "3,,0.1,0.1,1,W8,3,0,0,W13,50,0.01,400,0.05\n4,,0.2,2.0,1,W8,0,1e5,1\n"
    "NODE\n1,,0,0,0,1,1,1\n2,,3,-4,1\n3,,6,-5,-2\n4,,9,0,0,1,1,1\n5,,20,-30,-40,1,1,1\n"
    "6,,30,-10,-25\n"
    "ELEM\n1,1,2,,1,W8,2,,4.9\n2,2,3,,2,W10,3.0\n3,3,4,,3,W10,5.5\n4,2,4,,1,1,W10,7.5\n"
    "5,3,6,,1,W10,45\n6,5,6,,4,-1,W10,40\n7,1,3,,1,W10,9.0\n"
    "DEAD\nLOAD,1,10,-20,5,2\nLOAD,2,-3,0,7,3\nLVAR,1,-1\n"
    "END\n";

TEST(ForceModelTest, TangentIsTheDerivativeOfTheResidual) {
  auto c = Load(kSpatial);
  ASSERT_TRUE(c->built);
  Summary failure;
  StaticContext ctx;
  std::optional<ForceModel> p =
      CreateForceModel(c->model(), c->sao(0), ctx, c->built->state, &failure);
  ASSERT_TRUE(p) << Join(failure.messages);
  const double lambda = 0.6;
  const test_support::TangentDifference d =
      test_support::CompareTangent(&*p, lambda, p->start_positions());
  const Eigen::MatrixXd& kd = d.k;
  EXPECT_EQ(p->dofs().free_count(), 9);  // nodes 2, 3, 6
  EXPECT_GT(d.max_entry, 100.0);
  EXPECT_LT(d.max_error, 1e-6 * d.max_entry) << "max |K - FD| = " << d.max_error;
  // Constrained rows and columns are the identity.
  EXPECT_EQ(kd(0, 0), 1.0);
  EXPECT_EQ(kd(3, 0), 0.0);
  EXPECT_EQ(kd(0, 3), 0.0);
}

TEST(ForceModelTest, ResidualIsLoadsPlusElementForces) {
  auto c = Load(kSpatial);
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<ForceModel> p =
      CreateForceModel(c->model(), c->sao(0), StaticContext{}, c->built->state, &failure);
  ASSERT_TRUE(p) << Join(failure.messages);
  Eigen::VectorXd r0, r1;
  const Eigen::VectorXd& x = p->start_positions();
  ASSERT_TRUE(p->Residual(0.0, x, &r0));
  ASSERT_TRUE(p->Residual(1.0, x, &r1));
  // Between λ = 0 and 1: gravity (DEAD, +1) and set 1 (+1) come in, set 2 (-1) goes out.
  const Eigen::VectorXd d = r1 - r0;
  EXPECT_NEAR(d[3], 10.0, 1e-12);
  EXPECT_NEAR(d[4], -20.0, 1e-12);
  EXPECT_NEAR(d[6], 3.0, 1e-12);
  EXPECT_NEAR(d[8], -7.0 - 0.5 * (0.2 * 3.0 + 0.1 * 5.5 + 0.3 * 45 + 0.3 * 9.0), 1e-12);
  // Set 1's Z load and the straight element weights (G3 l0, half to each node) in -Z: node 2
  // gets half of elements 1, 2 and 4.
  EXPECT_NEAR(d[5], 5.0 - 0.5 * (0.3 * 4.9 + 0.2 * 3.0 + 0.3 * 7.5), 1e-12);
  const LoadFactors f = p->FactorsAt(0.25);
  EXPECT_EQ(f.gravity, 0.25);
  EXPECT_EQ(f.sets[0], 0.25);
  EXPECT_EQ(f.sets[1], 0.75);
  EXPECT_EQ(f.sets[2], 1.0);
}

TEST(ForceModelTest, LiveHoldsGravityUnlessJdli) {
  auto c = Load(
      "L;\nPROB\n2,1,-2\nMATE\n1,,0.1,0.5,1,W8,0,1000,1\n"
      "NODE\n1,,0,-10,0\n2,,0,0,0,1,1,1\nELEM\n1,1,2,,1,W8,1\n"
      "LIVE\nLIVE\nLVAR,0,0,0,1\nLIVE\nLVAR,0,0,0,-1\nEND\n");
  ASSERT_TRUE(c->built);
  const double expected[] = {1.0, 0.3, 0.7};
  for (int i = 0; i < 3; ++i) {
    Summary failure;
    std::optional<ForceModel> p =
        CreateForceModel(c->model(), c->sao(i), StaticContext{}, c->built->state, &failure);
    ASSERT_TRUE(p) << Join(failure.messages);
    EXPECT_EQ(p->FactorsAt(0.3).gravity, expected[i]) << i;
  }
}

TEST(ForceModelTest, TangentDampingIsNodeIsotropic) {
  // A vertical element with no tension: only its Y (axial) stiffness; DMU adds DMU times that
  // to X, Y and Z of the free node (a pseudo-tension DMU EA in the lateral directions).
  auto c = Load(
      "D;\nPROB\n2,1,-2\nMATE\n1,,0.1,0.5,1,W8,0,1000,1\n"
      "NODE\n1,,0,-10,0\n2,,0,0,0,1,1,1\nELEM\n1,1,2,,1,W8,1\nDEAD\nEND\n");
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<ForceModel> p =
      CreateForceModel(c->model(), c->sao(0), StaticContext{}, c->built->state, &failure);
  ASSERT_TRUE(p);
  SparseMatrix k = p->MakeTangentMatrix();
  TangentOptions o;
  ASSERT_TRUE(p->Tangent(1.0, p->start_positions(), o, &k));
  // At its unstretched length the element keeps its axial stiffness EA/l0 = 100.
  EXPECT_DOUBLE_EQ(k.coeff(1, 1), 100.0);
  EXPECT_DOUBLE_EQ(k.coeff(0, 0), 0.0);
  o.damping = 0.01;
  ASSERT_TRUE(p->Tangent(1.0, p->start_positions(), o, &k));
  EXPECT_DOUBLE_EQ(k.coeff(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(k.coeff(1, 1), 101.0);
  EXPECT_DOUBLE_EQ(k.coeff(2, 2), 1.0);
  EXPECT_DOUBLE_EQ(k.coeff(3, 3), 1.0);  // node 2 is fixed: identity
}

TEST(ForceModelTest, DummyTensionsStiffenTheGeometricTerm) {
  // ISIGO 1 with SIG = 50: unstretched, so T = 0, but the tangent's lateral stiffness uses
  // T_dummy / l = 5 when asked.
  auto c = Load(
      "D;\nPROB\n2,1,-2\nMATE\n1,,0.1,0.5,1,W8,0,1000,1\n"
      "NODE\n1,,0,-10,0\n2,,0,0,0,1,1,1\nELEM\n1,1,2,,1,W8,1,50\nDEAD\nEND\n");
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<ForceModel> p =
      CreateForceModel(c->model(), c->sao(0), StaticContext{}, c->built->state, &failure);
  ASSERT_TRUE(p);
  SparseMatrix k = p->MakeTangentMatrix();
  TangentOptions o;
  o.dummy_tensions = true;
  ASSERT_TRUE(p->Tangent(1.0, p->start_positions(), o, &k));
  EXPECT_DOUBLE_EQ(k.coeff(0, 0), 5.0);
  EXPECT_DOUBLE_EQ(k.coeff(2, 2), 5.0);
  EXPECT_DOUBLE_EQ(k.coeff(1, 1), 100.0);
}

TEST(ForceModelTest, FixFreeAndMoveDefineTheDofs) {
  auto c = Load(
      "F;\nPROB\n3,2,-2\nMATE\n1,,0.1,0.5,1,W8,0,1000,1\n"
      "NODE\n1,,0,0,0,1,1,1\n2,,5,0,0\n3,,10,0,0,1,1,1\n"
      "ELEM\n1,1,2,,1,W8,1,10\n2,2,3,,1\n"
      "DEAD\nFIX,,21,23\nFREE,23,31\nMOVE,3,0,0,0,1,1,2.5\nEND\n");
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<ForceModel> p =
      CreateForceModel(c->model(), c->sao(0), StaticContext{}, c->built->state, &failure);
  ASSERT_TRUE(p) << Join(failure.messages);
  const DofMap& d = p->dofs();
  EXPECT_EQ(d.free_components(), (std::vector<int>{4, 5, 6}));
  EXPECT_EQ(d.equation(6), 2);
  EXPECT_EQ(d.equation(7), -1);
  EXPECT_TRUE(p->is_prescribed(7));
  Eigen::VectorXd x = p->start_positions();
  p->ApplyPrescribed(0.4, &x);
  EXPECT_DOUBLE_EQ(x[7], 1.0);
  EXPECT_DOUBLE_EQ(p->start_positions()[7], 0.0);  // λ = 0
  const model::State s = p->MakeState(1.0, x);
  EXPECT_EQ(s.fixity[3], model::Constraint::kFixed);
  EXPECT_EQ(s.fixity[5], model::Constraint::kFree);
  EXPECT_EQ(s.fixity[6], model::Constraint::kFree);
  EXPECT_EQ(s.fixity[7], model::Constraint::kFixed);  // restored after the MOVE
}

TEST(ForceModelTest, RecordsReferringToMissingNodesAreErrors) {
  auto c = Load(
      "F;\nPROB\n3,2,-2\nMATE\n1,,0.1,0.5,1,W8,0,1000,1\n"
      "NODE\n1,,0,0,0,1,1,1\n2,,5,0,0\n3,,10,0,0,1,1,1\n"
      "ELEM\n1,1,2,,1,W8,1,10\n2,2,3,,1\n"
      "DEAD\nLOAD,1,0,-1,0,7\nMOVE,9,1,1,1\nFIX,,41\nEND\n");
  ASSERT_TRUE(c->built);
  Summary failure;
  deck::Diagnostics diags("t.sdn");
  StaticContext ctx;
  model::SubanalysisContext resolve;
  resolve.diags = &diags;
  std::optional<ForceModel> p =
      CreateForceModel(c->model(), c->sao(0), ctx, c->built->state, &failure, resolve);
  EXPECT_FALSE(p);
  EXPECT_EQ(failure.status, SolveStatus::kFailed);
  EXPECT_EQ(Join(failure.messages),
            "DEAD subanalysis, FIX record 1, word 3 (CODE): node 4 is not defined (PROB declares "
            "3 nodes)\n"
            "DEAD subanalysis, MOVE record 1, word 2 (INOD): node 9 is not defined (PROB declares "
            "3 nodes)\n"
            "DEAD subanalysis, LOAD record 1, word 6 (NBEG): node 7 is not defined (PROB declares "
            "3 nodes)\n");
  EXPECT_EQ(diags.error_count(), 3);
  EXPECT_EQ(diags.all()[2].pos.line, 14);  // the LOAD record
}

TEST(ForceModelTest, LimitsAtTheStartAreImposed) {
  // Node 2 lies on the bottom (Y = -4, limit 1): held there (code 1) from the start; node 3 is
  // 0.05 above it, within TOLIM 0.1: also put on it.
  auto c = Load(
      "B;\nPROB\n4,3,-2\nMATE\n1,,0.1,0.5,1,W8,0,1000,1\nLIMI\n1,-4,0.1,,1\n"
      "NODE\n1,,0,0,0,1,1,1\n2,,5,-4,0\n3,,10,-3.95,0\n4,,15,0,0,1,1,1\n"
      "ELEM\n1,1,2,,1,W8,1,10\n3,3,4,,1\nLLOC\n1,2,3\nDEAD\nEND\n");
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<ForceModel> p =
      CreateForceModel(c->model(), c->sao(0), StaticContext{}, c->built->state, &failure);
  ASSERT_TRUE(p) << Join(failure.messages);
  EXPECT_EQ(p->imposed_limit_count(), 2);
  EXPECT_FALSE(p->dofs().is_free(4));
  EXPECT_TRUE(p->dofs().is_free(3));
  EXPECT_DOUBLE_EQ(p->start_positions()[7], -4.0);
  // Pulled up (a residual with an upward force at node 3): released.
  Eigen::VectorXd r = Eigen::VectorXd::Zero(12);
  r[7] = 1.0;
  const LimitChange ch = p->ReleaseLimits(r);
  EXPECT_EQ(ch.released, 1);
  EXPECT_TRUE(p->dofs().is_free(7));
  EXPECT_FALSE(p->dofs().is_free(4));
  // Pushed below: imposed again, put on the limit.
  Eigen::VectorXd x = p->start_positions();
  x[7] = -4.5;
  EXPECT_EQ(p->ImposeLimits(&x).imposed, 1);
  EXPECT_DOUBLE_EQ(x[7], -4.0);
}

TEST(ForceModelTest, DofMapNumbersFreeComponents) {
  const DofMap d(std::vector<bool>{false, true, true, false, true});
  EXPECT_EQ(d.component_count(), 5);
  EXPECT_EQ(d.free_count(), 3);
  EXPECT_EQ(d.equation(0), -1);
  EXPECT_EQ(d.equation(2), 1);
  EXPECT_EQ(d.equation(4), 2);
  EXPECT_EQ(d.free_components(), (std::vector<int>{1, 2, 4}));
}

// ---------------------------------------------------------------------------------------------
// The additions for DYN, TSSS, MODE and payout (relative-velocity drag, flow override, drag
// damping, time factors, prescribed components, unstretched lengths).

// Two elements from the fixed node 1 through node 2 (a sphere) to node 3 (fixed; moved in the
// DYN SAO), in water. FLOW 2 is FLOW 1 minus w = (-10, 10, 7).
const char* const kDrag =
    "DRAG;\nPROB\n3,2,-3,,1,0,386\nFLUI\n0,0,.00252,.037\nBODY\n1,,-50,12\nBLOC;1,2\n"
    "MATE\n1,1,.35,.014112,1,W8,0,1.92E5,1\n"
    "NODE\n1,,0,0,0,1,1,1\n2,,100,-50,20\n3,,200,-80,10,1,1,1\n"
    "ELEM\n1,1,2,,1\n2,2,3,,1\nFLOW\n1,1,80,15,-5\n2,1,90,5,-12\nTFUN\n1,1,0,0,10,2\n"
    "LIVE\nCURR,1\nLIVE\nCURR,2\nLIVE\n"
    "DYN\nTIME,0.1,10\nCURR,1,,1\nLOAD,2,0,0,-5,2\nLVAR,0,1\nMOVE,3,2,1,4\n"
    "END\n";

std::optional<ForceModel> Make(const Case& c, int sao, Summary* failure,
                               const model::State* start = nullptr) {
  return CreateForceModel(c.model(), c.sao(sao), StaticContext{},
                          start != nullptr ? *start : c.built->state, failure);
}

TEST(ForceModelTest, MovingNodesFeelTheRelativeFlow) {
  auto c = Load(kDrag);
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<ForceModel> moving = Make(*c, 0, &failure);
  std::optional<ForceModel> still = Make(*c, 1, &failure);
  ASSERT_TRUE(moving && still) << Join(failure.messages);
  const Eigen::VectorXd x = moving->start_positions();
  Eigen::VectorXd v(9);
  for (int n = 0; n < 3; ++n) v.segment<3>(3 * n) = Eigen::Vector3d(-10, 10, 7);
  Eigen::VectorXd r_rest, r_moving, r_still;
  ASSERT_TRUE(moving->Residual(1.0, x, &r_rest));
  moving->SetKinematics(&v, 0.0);
  ASSERT_TRUE(moving->Residual(1.0, x, &r_moving));
  ASSERT_TRUE(still->Residual(1.0, x, &r_still));
  EXPECT_GT((r_moving - r_rest).norm(), 1e-3 * r_rest.norm());  // the motion changes the drag
  EXPECT_LT((r_moving - r_still).norm(), 1e-12 * r_still.norm());
  // Back at rest.
  moving->SetKinematics(nullptr, 0.0);
  ASSERT_TRUE(moving->Residual(1.0, x, &r_moving));
  EXPECT_EQ(r_moving, r_rest);
}

TEST(ForceModelTest, DragDampingIsTheDiagonalOfTheVelocityDerivative) {
  auto c = Load(kDrag);
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<ForceModel> p = Make(*c, 0, &failure);
  ASSERT_TRUE(p) << Join(failure.messages);
  const Eigen::VectorXd x = p->start_positions();
  Eigen::VectorXd v(9);
  v << 3, -2, 1, -12, 8, 6, 5, 4, -9;  // element velocities are the means of their ends
  p->SetKinematics(&v, 0.0);
  Eigen::VectorXd r;
  ASSERT_TRUE(p->Residual(1.0, x, &r));
  const Eigen::VectorXd damping = p->drag_damping();
  ASSERT_EQ(damping.size(), 9);
  const double scale = damping.cwiseAbs().maxCoeff();
  EXPECT_GT(scale, 0.0);
  Eigen::VectorXd rp, rm;
  for (int k = 0; k < 9; ++k) {
    const double h = 1e-4;
    Eigen::VectorXd vp = v, vm = v;
    vp[k] += h;
    vm[k] -= h;
    p->SetKinematics(&vp, 0.0);
    ASSERT_TRUE(p->Residual(1.0, x, &rp));
    p->SetKinematics(&vm, 0.0);
    ASSERT_TRUE(p->Residual(1.0, x, &rm));
    const double fd = -(rp[k] - rm[k]) / (2 * h);
    EXPECT_NEAR(damping[k], fd, 1e-6 * scale) << "component " << k;
    EXPECT_GT(damping[k], 0.0) << k;  // drag opposes the relative motion
  }
}

TEST(ForceModelTest, FlowOverrideActsAsAnEqualFlowField) {
  auto c = Load(kDrag);
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<ForceModel> field = Make(*c, 0, &failure);
  std::optional<ForceModel> none = Make(*c, 2, &failure);
  ASSERT_TRUE(field && none) << Join(failure.messages);
  const Eigen::VectorXd x = field->start_positions();
  Eigen::VectorXd r_field, r_none, r_override;
  ASSERT_TRUE(field->Residual(1.0, x, &r_field));
  ASSERT_TRUE(none->Residual(1.0, x, &r_none));
  EXPECT_GT((r_field - r_none).norm(), 1.0);  // no CURR: no drag
  none->SetFlowOverride([](const Eigen::Vector3d&, double) { return Eigen::Vector3d(80, 15, -5); });
  ASSERT_TRUE(none->Residual(1.0, x, &r_override));
  EXPECT_LT((r_override - r_field).norm(), 1e-12 * r_field.norm());
  none->SetFlowOverride(nullptr);
  ASSERT_TRUE(none->Residual(1.0, x, &r_override));
  EXPECT_EQ(r_override, r_none);
}

TEST(ForceModelTest, DynSaoGivesTimeFactorsAndPrescribedComponents) {
  auto c = Load(kDrag);
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<ForceModel> dyn = Make(*c, 3, &failure);
  std::optional<ForceModel> live = Make(*c, 0, &failure);
  std::optional<ForceModel> none = Make(*c, 2, &failure);
  ASSERT_TRUE(dyn && live && none) << Join(failure.messages);
  EXPECT_TRUE(dyn->time_domain());
  EXPECT_FALSE(live->time_domain());
  ASSERT_EQ(dyn->prescribed().size(), 1u);
  const PrescribedComponent& pc = dyn->prescribed()[0];
  EXPECT_EQ(pc.component, 6);
  EXPECT_EQ(pc.motion, deck::MotionCode::kVelocity);
  EXPECT_EQ(pc.amplitude, 4.0);
  EXPECT_EQ(pc.variation, 1);
  EXPECT_EQ(pc.time_function, 0);
  EXPECT_EQ(pc.start, 200.0);
  EXPECT_EQ(dyn->prescribed_index(6), 0);
  EXPECT_EQ(dyn->prescribed_index(7), -1);
  EXPECT_FALSE(dyn->dofs().is_free(6));
  EXPECT_EQ(dyn->dofs().free_count(), 3);
  physics::TimeFunctionValue f;
  ASSERT_TRUE(dyn->PrescribedFunction(0, 5.0, &f));
  EXPECT_DOUBLE_EQ(f.value, 1.0);
  EXPECT_DOUBLE_EQ(f.rate, 0.2);
  LoadFactors lf;
  ASSERT_TRUE(dyn->TimeFactors(2.5, &lf));
  EXPECT_EQ(lf.gravity, 1.0);
  EXPECT_EQ(lf.sets[0], 1.0);
  EXPECT_DOUBLE_EQ(lf.sets[1], 0.5);
  EXPECT_EQ(lf.sets[2], 1.0);
  EXPECT_EQ(lf.fluid, 1.0);
  EXPECT_DOUBLE_EQ(lf.flow, 0.5);
  // At t = 5 the CURR factor is 1: the LIVE residual plus the load of set 2 (factor 1).
  const Eigen::VectorXd x = dyn->start_positions();
  Eigen::VectorXd r_dyn, r_live;
  ASSERT_TRUE(dyn->TimeFactors(5.0, &lf));
  ASSERT_TRUE(dyn->Residual(lf, x, &r_dyn));
  ASSERT_TRUE(live->Residual(1.0, x, &r_live));
  r_live[5] += -5.0;
  EXPECT_LT((r_dyn - r_live).norm(), 1e-12 * r_live.norm());
  // At t = 10 the flow velocity is doubled (7.1.1 note 1: the TFUN multiplies the velocity).
  ASSERT_TRUE(dyn->TimeFactors(10.0, &lf));
  EXPECT_DOUBLE_EQ(lf.flow, 2.0);
  ASSERT_TRUE(dyn->Residual(lf, x, &r_dyn));
  none->SetFlowOverride(
      [](const Eigen::Vector3d&, double) { return Eigen::Vector3d(160, 30, -10); });
  Eigen::VectorXd r_double;
  ASSERT_TRUE(none->Residual(1.0, x, &r_double));
  r_double[5] += -10.0;  // set 2 at factor 2
  EXPECT_LT((r_dyn - r_double).norm(), 1e-12 * r_double.norm());
}

TEST(ForceModelTest, TimeDomainSaoNamesMissingTimeFunctions) {
  auto c = Load(
      "T;\nPROB\n2,1,-3\nMATE\n1,,0.1,0.5,1,W8,0,1000,1\n"
      "NODE\n1,,0,0,-10\n2,,0,0,0,1,1,1\nELEM\n1,1,2,,1\n"
      "TSSS\nTIME,1,10\nLVAR,0,0,4\nMOVE,2,1,9,1\nEND\n");
  ASSERT_TRUE(c->built);
  Summary failure;
  EXPECT_FALSE(Make(*c, 0, &failure));
  EXPECT_EQ(failure.status, SolveStatus::kFailed);
  EXPECT_EQ(Join(failure.messages),
            "TSSS subanalysis, MOVE record 1, word 4 (MVC(1)): time function 9 is not defined "
            "by a TFUN record\n"
            "TSSS subanalysis, LVAR record, word 4 (ILF(3)): time function 4 is not defined by "
            "a TFUN record\n");
}

TEST(ForceModelTest, PayoutChangesLengthsWithoutRebuilding) {
  auto c = Load(kDrag);
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<ForceModel> p = Make(*c, 0, &failure);
  ASSERT_TRUE(p) << Join(failure.messages);
  const Eigen::VectorXd x = p->start_positions();
  model::State shorter = c->built->state;
  shorter.unstretched_lengths[0] *= 0.99;
  shorter.active[1] = false;
  std::optional<ForceModel> q = Make(*c, 0, &failure, &shorter);
  ASSERT_TRUE(q) << Join(failure.messages);
  p->SetUnstretchedLength(0, shorter.unstretched_lengths[0]);
  p->SetActive(1, false);
  EXPECT_EQ(p->unstretched_length(0), shorter.unstretched_lengths[0]);
  EXPECT_FALSE(p->active(1));
  Eigen::VectorXd rp, rq;
  ASSERT_TRUE(p->Residual(1.0, x, &rp));
  ASSERT_TRUE(q->Residual(1.0, x, &rq));
  EXPECT_LT((rp - rq).norm(), 1e-12 * rq.norm());
  EXPECT_GT(p->last_tensions()[0], 1.0);  // stretched by 1 %
  EXPECT_EQ(p->last_tensions()[1], 0.0);
  const model::State s = p->MakeState(1.0, x);
  EXPECT_EQ(s.unstretched_lengths[0], shorter.unstretched_lengths[0]);
  EXPECT_FALSE(s.active[1]);
  // Reactivated at its old length: as before.
  p->SetActive(1, true);
  p->SetUnstretchedLength(0, c->built->state.unstretched_lengths[0]);
  std::optional<ForceModel> orig = Make(*c, 0, &failure);
  ASSERT_TRUE(orig);
  ASSERT_TRUE(p->Residual(1.0, x, &rp));
  ASSERT_TRUE(orig->Residual(1.0, x, &rq));
  EXPECT_LT((rp - rq).norm(), 1e-12 * rq.norm());
}

}  // namespace
}  // namespace seadyn::solve
