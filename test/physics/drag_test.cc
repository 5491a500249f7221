// Tests of the drag coefficients and drag forces (physics/drag.h).

#include "seadyn/physics/drag.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "seadyn/model/environment.h"

namespace seadyn::physics {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using model::BodyDrag;
using model::CylinderAxis;
using model::CylinderAxisElements;

constexpr double kPi = 3.14159265358979323846;

FluidState Water(double rho = 2.0, double nu = 1e-3) {
  FluidState f;
  f.index = 0;
  f.density = rho;
  f.viscosity = nu;
  f.specific_weight = rho * 386.0;
  return f;
}

// ---------------------------------------------------------------------------------------------
// Appendix C, every branch

TEST(DragBuiltIns, SphereBranches) {
  EXPECT_EQ(SphereDragCoefficient(0.0), 0.0);
  EXPECT_EQ(SphereDragCoefficient(0.1), 0.0);
  EXPECT_DOUBLE_EQ(SphereDragCoefficient(0.25), 0.044 + 13.46 / 0.5);
  EXPECT_DOUBLE_EQ(SphereDragCoefficient(100.0), 0.044 + 1.346);
  EXPECT_DOUBLE_EQ(SphereDragCoefficient(1000.0), 0.044 + 13.46 / std::sqrt(1000.0));
  EXPECT_NEAR(SphereDragCoefficient(1000.0), 0.4696, 1e-4);  // continuous with 0.47
  EXPECT_EQ(SphereDragCoefficient(1000.001), 0.47);
  EXPECT_EQ(SphereDragCoefficient(1e5), 0.47);
  EXPECT_EQ(SphereDragCoefficient(1.00001e5), 0.12);
  EXPECT_EQ(SphereDragCoefficient(1e9), 0.12);
}

TEST(DragBuiltIns, NormalBranches) {
  EXPECT_EQ(NormalDragCoefficient(0.1), 0.0);
  EXPECT_DOUBLE_EQ(NormalDragCoefficient(1.0), 0.45 + 5.93);
  EXPECT_DOUBLE_EQ(NormalDragCoefficient(100.0), 0.45 + 5.93 * std::pow(100.0, -0.33));
  // Re = 400 is in the formula's branch: 1.27106, within 0.1 % of 1.27.
  EXPECT_DOUBLE_EQ(NormalDragCoefficient(400.0), 0.45 + 5.93 * std::pow(400.0, -0.33));
  EXPECT_NEAR(NormalDragCoefficient(400.0), 1.27106, 1e-5);
  EXPECT_EQ(NormalDragCoefficient(400.0001), 1.27);
  EXPECT_EQ(NormalDragCoefficient(1e5), 1.27);
  EXPECT_EQ(NormalDragCoefficient(1.00001e5), 0.3);
}

TEST(DragBuiltIns, TangentialBranches) {
  EXPECT_EQ(TangentialDragCoefficient(0.05), 0.0);
  EXPECT_EQ(TangentialDragCoefficient(0.1), 0.0);
  EXPECT_DOUBLE_EQ(TangentialDragCoefficient(1.0), 1.88);
  EXPECT_DOUBLE_EQ(TangentialDragCoefficient(100.55), 1.88 * std::pow(100.55, -0.74));
  EXPECT_NEAR(TangentialDragCoefficient(100.55), 0.0620005, 1e-7);
  EXPECT_EQ(TangentialDragCoefficient(100.56), 0.062);
  EXPECT_EQ(TangentialDragCoefficient(1e7), 0.062);
}

TEST(DragBuiltIns, SlopesMatchFiniteDifferences) {
  const auto check = [](double (*f)(double, double*), double re) {
    double slope = 0.0;
    f(re, &slope);
    const double h = 1e-6 * re;
    EXPECT_NEAR(slope, (f(re + h, nullptr) - f(re - h, nullptr)) / (2 * h),
                1e-6 * std::fabs(slope) + 1e-12)
        << re;
  };
  for (double re : {0.5, 3.0, 200.0, 999.0}) check(SphereDragCoefficient, re);
  for (double re : {0.5, 3.0, 200.0, 399.0}) check(NormalDragCoefficient, re);
  for (double re : {0.5, 3.0, 50.0, 100.0}) check(TangentialDragCoefficient, re);
  double slope = 1.0;
  SphereDragCoefficient(5000.0, &slope);
  EXPECT_EQ(slope, 0.0);
  const DragCoefficients c = BuiltInDragCoefficients(DragShape::kCable, 50.0, 20.0);
  EXPECT_EQ(c.cn, NormalDragCoefficient(50.0));
  EXPECT_EQ(c.ct, TangentialDragCoefficient(20.0));
  EXPECT_EQ(c.dcn_dret, 0.0);
  EXPECT_EQ(c.dct_dren, 0.0);
  const DragCoefficients s = BuiltInDragCoefficients(DragShape::kSphere, 50.0, 20.0);
  EXPECT_EQ(s.cn, SphereDragCoefficient(50.0));
  EXPECT_EQ(s.ct, 0.0);
}

// ---------------------------------------------------------------------------------------------
// The selection rule (appendix C, 6.3 note 2)

TEST(DragSelection, IndragAndDragCodes) {
  UserModels models;
  models.AddDrag({5, "ITYPE*10 + NUM", "RET"});
  auto eval = UserModelEvaluator::Create(models);
  DragCoefficients c;
  std::string why;

  DragCoefficientModel builtin(0, nullptr);  // INDRAG = 0: built-ins regardless of codes
  EXPECT_FALSE(builtin.UsesUserModel(5));
  ASSERT_TRUE(builtin.Evaluate(DragShape::kCable, 5, 50.0, 20.0, &c));
  EXPECT_EQ(c.cn, NormalDragCoefficient(50.0));

  DragCoefficientModel user(1, eval.get());
  EXPECT_FALSE(user.UsesUserModel(0));
  EXPECT_TRUE(user.UsesUserModel(5));
  ASSERT_TRUE(user.Evaluate(DragShape::kCable, 0, 50.0, 20.0, &c));  // code 0: built-in
  EXPECT_EQ(c.ct, TangentialDragCoefficient(20.0));
  ASSERT_TRUE(user.Evaluate(DragShape::kCable, 5, 50.0, 20.0, &c, &why)) << why;
  EXPECT_EQ(c.cn, 35.0);
  EXPECT_EQ(c.ct, 20.0);
  EXPECT_NEAR(c.dct_dret, 1.0, 1e-6);
  EXPECT_NEAR(c.dcn_dren, 0.0, 1e-9);
  ASSERT_TRUE(user.Evaluate(DragShape::kCylinder, 5, 50.0, 20.0, &c));
  EXPECT_EQ(c.cn, 25.0);
  ASSERT_TRUE(user.Evaluate(DragShape::kSphere, 5, 50.0, 20.0, &c));
  EXPECT_EQ(c.cn, 15.0);
  EXPECT_EQ(c.ct, 0.0);  // RET is 0 and CT unused for a sphere

  EXPECT_FALSE(user.Evaluate(DragShape::kCable, 7, 50.0, 20.0, &c, &why));
  EXPECT_EQ(why, "drag model 7 (DRAG) is not defined (INDRAG != 0 calls it for drag code 7)");
  EXPECT_EQ(c.cn, 0.0);
}

// ---------------------------------------------------------------------------------------------
// Forces

// An element at 30 degrees to a flow along X: the normal/tangential split by hand.
TEST(DragForces, InclinedElementByHand) {
  const double c30 = std::cos(kPi / 6), s30 = std::sin(kPi / 6);
  const Vector3d axis = 10.0 * Vector3d(c30, s30, 0.0);
  const Vector3d v(2.0, 0.0, 0.0);
  DragCoefficientModel model(0, nullptr);
  SegmentDrag d;
  ASSERT_TRUE(LineDrag(axis, v, 0.1, Water(), 0, &model, &d));
  // V_t = 2 cos30 n, |V_t| = 1.732; V_n = (0.5, -0.866, 0), |V_n| = 1.
  const Vector3d n(c30, s30, 0.0);
  const Vector3d vt = 2.0 * c30 * n;
  const Vector3d vn = v - vt;
  EXPECT_NEAR(vn.norm(), 1.0, 1e-15);
  EXPECT_NEAR(d.normal_speed, 1.0, 1e-14);
  EXPECT_NEAR(d.tangential_speed, std::sqrt(3.0), 1e-14);
  EXPECT_NEAR(d.reynolds_normal, 100.0, 1e-11);             // 1 * 0.1 / 1e-3
  EXPECT_NEAR(d.reynolds_tangential, 173.205080757, 1e-8);  // > 100.55: C_T = 0.062
  const double cn = 0.45 + 5.93 * std::pow(100.0, -0.33);
  EXPECT_NEAR(d.coefficients.cn, cn, 1e-12);
  EXPECT_EQ(d.coefficients.ct, 0.062);
  // 1/2 rho d l = 0.5 * 2 * 0.1 * 10 = 1.
  const Vector3d want = cn * 1.0 * vn + 0.062 * std::sqrt(3.0) * vt;
  EXPECT_NEAR((d.force - want).norm(), 0.0, 1e-12);
  EXPECT_NEAR(d.force[0], cn * 0.5 + 0.062 * std::sqrt(3.0) * 1.5, 1e-12);
  EXPECT_NEAR(d.force[1], -cn * c30 + 0.062 * std::sqrt(3.0) * std::sqrt(3.0) * 0.5, 1e-12);
}

// Central differences of a vector function of a vector.
Matrix3d NumericJacobian(const std::function<Vector3d(const Vector3d&)>& f, const Vector3d& x) {
  Matrix3d j;
  for (int k = 0; k < 3; ++k) {
    const double h = 1e-6 * std::max(1.0, x.norm());
    Vector3d a = x, b = x;
    a[k] += h;
    b[k] -= h;
    j.col(k) = (f(a) - f(b)) / (2 * h);
  }
  return j;
}

void ExpectLineDerivatives(const Vector3d& axis, const Vector3d& v, DragCoefficientModel* model,
                           int code) {
  const FluidState fluid = Water(1.9, 1.2e-3);
  SegmentDrag d;
  ASSERT_TRUE(LineDrag(axis, v, 0.35, fluid, code, model, &d));
  const auto by_axis = [&](const Vector3d& a) {
    SegmentDrag s;
    LineDrag(a, v, 0.35, fluid, code, model, &s);
    return s.force;
  };
  const auto by_velocity = [&](const Vector3d& u) {
    SegmentDrag s;
    LineDrag(axis, u, 0.35, fluid, code, model, &s);
    return s.force;
  };
  const Matrix3d ja = NumericJacobian(by_axis, axis);
  const Matrix3d jv = NumericJacobian(by_velocity, v);
  const double scale = d.force.norm() / std::max(axis.norm(), 1.0) + 1e-12;
  EXPECT_LT((d.d_force_d_axis - ja).norm(), 1e-6 * (ja.norm() + scale))
      << "analytic\n"
      << d.d_force_d_axis << "\nnumeric\n"
      << ja;
  EXPECT_LT((d.d_force_d_velocity - jv).norm(), 1e-6 * (jv.norm() + 1e-12))
      << "analytic\n"
      << d.d_force_d_velocity << "\nnumeric\n"
      << jv;
  // The damping matrix's block: the symmetric part of the numeric Jacobian, with its diagonal
  // (LineDragForce's); the axis derivative from the coefficients found equals LineDrag's.
  const Matrix3d sym = LineDragVelocityJacobian(axis, v, 0.35, fluid, d.coefficients);
  EXPECT_LT((sym - sym.transpose()).norm(), 1e-15 * (sym.norm() + 1e-300));
  EXPECT_LT((sym - 0.5 * (jv + jv.transpose())).norm(), 1e-6 * (jv.norm() + 1e-12))
      << "symmetric part\n"
      << sym << "\nnumeric\n"
      << jv;
  Vector3d force, diagonal;
  DragCoefficients found;
  ASSERT_TRUE(LineDragForce(axis, v, 0.35, fluid, code, model, &force, &diagonal, &found));
  EXPECT_LT((sym.diagonal() - diagonal).norm(), 1e-12 * (diagonal.norm() + 1e-300));
  EXPECT_LT(
      (LineDragAxisDerivative(axis, v, 0.35, fluid, d.coefficients) - d.d_force_d_axis).norm(),
      1e-12 * (d.d_force_d_axis.norm() + 1e-300));
}

TEST(DragForces, ElementDerivativesMatchFiniteDifferences) {
  DragCoefficientModel builtin(0, nullptr);
  // Re in the smooth branches: normal ~ 0.35*3/1.2e-3 ~ 800 (flat) and smaller ones.
  ExpectLineDerivatives(Vector3d(3.0, 4.0, 1.0), Vector3d(2.0, -1.0, 0.5), &builtin, 0);
  ExpectLineDerivatives(Vector3d(3.0, 4.0, 1.0), Vector3d(0.002, -0.001, 0.0005), &builtin, 0);
  ExpectLineDerivatives(Vector3d(-1.0, 0.2, 7.0), Vector3d(0.01, 0.3, -0.02), &builtin, 0);
  // Table 8-5's model (a user model: slopes by differences).
  UserModels models;
  models.AddDrag(
      {1, "REN < 100 ? 0 : (ITYPE == 1 ? 0.47 : 1.5 + 4/sqrt(REN))", "ITYPE == 1 ? 0 : 0.02*CN"});
  auto eval = UserModelEvaluator::Create(models);
  DragCoefficientModel user(1, eval.get());
  ExpectLineDerivatives(Vector3d(3.0, 4.0, 1.0), Vector3d(2.0, -1.0, 0.5), &user, 1);
  ExpectLineDerivatives(Vector3d(0.0, 336.0, 0.0), Vector3d(212.8, 0.0, 0.0), &user, 1);
}

TEST(DragForces, DegenerateCasesAreZeroNotNan) {
  DragCoefficientModel model(0, nullptr);
  SegmentDrag d;
  // No relative velocity.
  ASSERT_TRUE(LineDrag(Vector3d(1, 0, 0), Vector3d::Zero(), 0.1, Water(), 0, &model, &d));
  EXPECT_EQ(d.force, Vector3d::Zero());
  EXPECT_EQ(d.d_force_d_axis, Matrix3d::Zero());
  EXPECT_EQ(d.d_force_d_velocity, Matrix3d::Zero());
  // Flow along the element: no normal part; finite derivatives.
  ASSERT_TRUE(LineDrag(Vector3d(2, 0, 0), Vector3d(3, 0, 0), 0.1, Water(), 0, &model, &d));
  EXPECT_EQ(d.normal_speed, 0.0);
  EXPECT_DOUBLE_EQ(d.force[0], 0.5 * 2.0 * 0.1 * 2.0 * 0.062 * 9.0);
  EXPECT_TRUE(d.d_force_d_axis.allFinite());
  EXPECT_TRUE(d.d_force_d_velocity.allFinite());
  // Zero length, no fluid, zero diameter.
  ASSERT_TRUE(LineDrag(Vector3d::Zero(), Vector3d(3, 0, 0), 0.1, Water(), 0, &model, &d));
  EXPECT_EQ(d.force, Vector3d::Zero());
  ASSERT_TRUE(LineDrag(Vector3d(1, 1, 0), Vector3d(3, 0, 0), 0.1, FluidState{}, 0, &model, &d));
  EXPECT_EQ(d.force, Vector3d::Zero());
  ASSERT_TRUE(LineDrag(Vector3d(1, 1, 0), Vector3d(3, 0, 0), 0.0, Water(), 0, &model, &d));
  EXPECT_EQ(d.force, Vector3d::Zero());
  // Zero viscosity: an error, not an infinite Reynolds number.
  std::string why;
  EXPECT_FALSE(
      LineDrag(Vector3d(1, 1, 0), Vector3d(3, 0, 0), 0.1, Water(2.0, 0.0), 0, &model, &d, &why));
  EXPECT_EQ(why,
            "fluid 1 has a kinematic viscosity of 0: the Reynolds number of the drag "
            "coefficients is undefined (FLUI word 3 must be positive)");
}

TEST(DragForces, SphereBody) {
  DragCoefficientModel model(0, nullptr);
  const FluidState fluid = Water(0.037 / 386.0, 0.00252);
  const Vector3d v(-212.8, 10.0, 0.0);
  SphereDrag d;
  ASSERT_TRUE(SphereBodyDrag(v, 12.0, fluid, 0, &model, &d));
  EXPECT_NEAR(d.reynolds, v.norm() * 12.0 / 0.00252, 1e-6);
  EXPECT_EQ(d.coefficients.cn, 0.12);  // Re ~ 1.0e6
  const Vector3d want = 0.5 * fluid.density * 0.12 * (kPi * 144.0 / 4.0) * v.norm() * v;
  EXPECT_NEAR((d.force - want).norm(), 0.0, 1e-9 * want.norm());
  // The derivative in the smooth branch (Re ~ 500).
  const Vector3d slow(0.06, 0.04, -0.03);
  ASSERT_TRUE(SphereBodyDrag(slow, 12.0, fluid, 0, &model, &d));
  EXPECT_GT(d.reynolds, 0.1);
  EXPECT_LT(d.reynolds, 1000.0);
  const auto f = [&](const Vector3d& u) {
    SphereDrag s;
    SphereBodyDrag(u, 12.0, fluid, 0, &model, &s);
    return s.force;
  };
  const Matrix3d j = NumericJacobian(f, slow);
  EXPECT_LT((d.d_force_d_velocity - j).norm(), 1e-6 * j.norm());

  // BodyDrag dispatches a sphere.
  model::Body body;
  body.diameter = 12.0;
  Vector3d force;
  Matrix3d jac;
  ASSERT_TRUE(BodyDrag(body, Vector3d::Zero(), slow, fluid, &model, &force, &jac));
  EXPECT_EQ(force, d.force);
}

TEST(DragForces, CylinderBodyIsACableSegment) {
  UserModels models;
  models.AddDrag({2, "ITYPE", "0.1*ITYPE"});
  auto eval = UserModelEvaluator::Create(models);
  DragCoefficientModel model(1, eval.get());
  model::Body can;
  can.diameter = 2.0;
  can.length = 3.0;
  can.drag_code = 2;
  const Vector3d axis = Vector3d(1, 1, 0).normalized();
  const Vector3d v(1.0, 0.0, 0.0);
  Vector3d force;
  Matrix3d jac;
  ASSERT_TRUE(BodyDrag(can, axis, v, Water(), &model, &force, &jac));
  // C_N = 2, C_T = 0.2 (ITYPE 2); 1/2 rho d l = 0.5 * 2 * 2 * 3 = 6; |V_n| = |V_t| = 1/sqrt2.
  const Vector3d vt = v.dot(axis) * axis, vn = v - vt;
  const Vector3d want = 6.0 * (2.0 * vn.norm() * vn + 0.2 * vt.norm() * vt);
  EXPECT_NEAR((force - want).norm(), 0.0, 1e-14);
  // The same body as a line element (ITYPE 3) differs only through ITYPE.
  SegmentDrag line;
  ASSERT_TRUE(LineDrag(3.0 * axis, v, 2.0, Water(), 2, &model, &line));
  EXPECT_NEAR((line.force - 1.5 * want).norm(), 0.0, 1e-14);
  // No attached element: all of V is normal.
  ASSERT_TRUE(BodyDrag(can, Vector3d::Zero(), v, Water(), &model, &force, &jac));
  EXPECT_NEAR((force - Vector3d(12.0, 0, 0)).norm(), 0.0, 1e-14);
}

TEST(DragForces, CylinderAxisFromAttachedElements) {
  model::Model m;
  m.nodes.resize(4);
  for (int i = 0; i < 4; ++i) m.nodes[static_cast<std::size_t>(i)].id = model::NodeId{i + 1};
  const auto element = [](int n1, int n2) {
    model::Element e;
    e.nodes = {model::NodeId{n1}, model::NodeId{n2}};
    return e;
  };
  // Node 2 is the body: element 1 runs 1 -> 2, element 2 runs 3 -> 2 (opposite sense),
  // element 3 runs 2 -> 4 (not used: only the first two).
  m.elements = {element(1, 2), element(3, 2), element(2, 4)};
  const std::array<int, 2> els = CylinderAxisElements(m, model::NodeId{2});
  EXPECT_EQ(els, (std::array<int, 2>{0, 1}));
  Eigen::VectorXd x(12);
  x << 0, 0, 0,   //
      0, 10, 0,   // body
      10, 20, 0,  //
      50, 50, 50;
  const Vector3d axis = CylinderAxis(m, x, els);
  // Directions (0,1,0) and, turned, (1,1,0)/sqrt2: average normalised.
  const Vector3d want = (Vector3d(0, 1, 0) + Vector3d(1, 1, 0).normalized()).normalized();
  EXPECT_NEAR((axis - want).norm(), 0.0, 1e-15);
  EXPECT_EQ(CylinderAxisElements(m, model::NodeId{4}), (std::array<int, 2>{2, -1}));
  EXPECT_NEAR((CylinderAxis(m, x, {2, -1}) - Vector3d(50, 40, 50).normalized()).norm(), 0.0, 1e-15);
  EXPECT_EQ(CylinderAxis(m, x, {-1, -1}), Vector3d::Zero());
}

}  // namespace
}  // namespace seadyn::physics
