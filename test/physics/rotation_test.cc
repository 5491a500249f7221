#include "seadyn/physics/rotation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace seadyn::physics {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

/// [v]×: [v]× u = v × u.
Matrix3d Cross(const Vector3d& v) {
  Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

/// Unit rotation axes: two coordinate axes and two general directions.
std::vector<Vector3d> Axes() {
  return {Vector3d::UnitX(), Vector3d::UnitZ(), Vector3d(1.0, 2.0, -2.0).normalized(),
          Vector3d(-0.3, 0.5, 0.8).normalized()};
}

/// Unit-size body offsets: along, across and oblique to the axes above.
std::vector<Vector3d> Offsets() {
  return {Vector3d::UnitX(), Vector3d(0.6, -0.8, 0.0), Vector3d(0.2, 0.7, -0.4).normalized()};
}

/// Forces for the curvature (not unit, not special).
std::vector<Vector3d> Forces() { return {Vector3d(0.3, -1.2, 0.7), Vector3d(-0.9, 0.1, 0.4)}; }

/// Central difference of g(θ) = R(θ)·d with respect to θ.
Matrix3d JacobianFd(const Vector3d& theta, const Vector3d& d, double h) {
  Matrix3d g;
  for (int j = 0; j < 3; ++j) {
    const Vector3d step = h * Vector3d::Unit(j);
    g.col(j) =
        (RotateOffset(theta + step, d).value - RotateOffset(theta - step, d).value) / (2.0 * h);
  }
  return g;
}

/// Central difference of Gᵀf = Σ_i f_i ∂g_i/∂θ with respect to θ.
Matrix3d CurvatureFd(const Vector3d& theta, const Vector3d& d, const Vector3d& f, double h) {
  Matrix3d c;
  for (int j = 0; j < 3; ++j) {
    const Vector3d step = h * Vector3d::Unit(j);
    c.col(j) = (RotateOffset(theta + step, d).jacobian.transpose() * f -
                RotateOffset(theta - step, d).jacobian.transpose() * f) /
               (2.0 * h);
  }
  return c;
}

TEST(RotationTest, MatrixAndOffsetMatchAngleAxis) {
  const std::vector<double> angles = {0.0, 1e-12, 1e-8,    1e-4, 0.3, 0.999,
                                      1.0, 1.001, kPi / 2, 2.5,  kPi};
  double worst = 0.0;
  for (const Vector3d& axis : Axes()) {
    for (double angle : angles) {
      const Vector3d theta = angle * axis;
      const Matrix3d r = RotationMatrix(theta);
      if (angle == 0.0) {
        EXPECT_TRUE(r == Matrix3d::Identity());
        for (const Vector3d& d : Offsets()) EXPECT_TRUE(RotateOffset(theta, d).value == d);
        continue;
      }
      const Matrix3d expected =
          Eigen::AngleAxisd(theta.norm(), theta / theta.norm()).toRotationMatrix();
      const double error = (r - expected).cwiseAbs().maxCoeff();
      EXPECT_LE(error, 1e-12) << "axis " << axis.transpose() << " angle " << angle;
      worst = std::max(worst, error);
      for (const Vector3d& d : Offsets()) {
        const double offset_error = (RotateOffset(theta, d).value - expected * d).norm();
        EXPECT_LE(offset_error, 1e-12) << "axis " << axis.transpose() << " angle " << angle;
        worst = std::max(worst, offset_error);
      }
    }
  }
  std::printf("worst |R - AngleAxis|, |g - AngleAxis d|: %.3g\n", worst);
}

TEST(RotationTest, JacobianMatchesFiniteDifferencesAndLeftJacobian) {
  const std::vector<double> angles = {1e-9, 0.2, 0.999, 1.001, kPi / 2, 3.0};
  double worst_fd = 0.0;
  double worst_identity = 0.0;
  for (const Vector3d& axis : Axes()) {
    for (double angle : angles) {
      const Vector3d theta = angle * axis;
      for (const Vector3d& d : Offsets()) {
        const RotatedOffset g = RotateOffset(theta, d);
        const double fd = (g.jacobian - JacobianFd(theta, d, 1e-6)).norm() / g.jacobian.norm();
        EXPECT_LE(fd, 1e-8) << "axis " << axis.transpose() << " angle " << angle;
        const Matrix3d identity = -Cross(g.value) * RotationJacobian(theta);
        const double id = (g.jacobian - identity).cwiseAbs().maxCoeff();
        EXPECT_LE(id, 1e-13) << "axis " << axis.transpose() << " angle " << angle;
        worst_fd = std::max(worst_fd, fd);
        worst_identity = std::max(worst_identity, id);
      }
    }
  }
  std::printf("worst relative |G - FD|: %.3g, worst |G + [g]x J|: %.3g\n", worst_fd,
              worst_identity);
}

TEST(RotationTest, CurvatureMatchesFiniteDifferencesAndIsSymmetric) {
  const std::vector<double> angles = {1e-9, 0.2, 0.999, 1.001, kPi / 2, 3.0};
  double worst_fd = 0.0;
  double worst_asymmetry = 0.0;
  for (const Vector3d& axis : Axes()) {
    for (double angle : angles) {
      const Vector3d theta = angle * axis;
      for (const Vector3d& d : Offsets()) {
        for (const Vector3d& f : Forces()) {
          const Matrix3d h = OffsetCurvature(theta, d, f);
          const double fd = (h - CurvatureFd(theta, d, f, 1e-6)).norm() / h.norm();
          const double asymmetry = (h - h.transpose()).norm() / h.norm();
          EXPECT_LE(fd, 1e-7) << "axis " << axis.transpose() << " angle " << angle;
          EXPECT_LE(asymmetry, 1e-14) << "axis " << axis.transpose() << " angle " << angle;
          worst_fd = std::max(worst_fd, fd);
          worst_asymmetry = std::max(worst_asymmetry, asymmetry);
        }
      }
    }
  }
  std::printf("worst relative |H - FD|: %.3g, worst relative asymmetry: %.3g\n", worst_fd,
              worst_asymmetry);
}

/// g, G and the curvature for one (d, f), stacked in a 3×7 matrix to compare them at once.
Eigen::Matrix<double, 3, 7> Everything(const Vector3d& theta, const Vector3d& d,
                                       const Vector3d& f) {
  const RotatedOffset g = RotateOffset(theta, d);
  Eigen::Matrix<double, 3, 7> all;
  all << g.value, g.jacobian, OffsetCurvature(theta, d, f);
  return all;
}

TEST(RotationTest, SeriesMeetsClosedFormAtTheSwitch) {
  // s = 1 ± 1e-12 lie on either side of the switch. Over that step the functions themselves
  // change by up to their slope × 1e-12 (about 1e-12), so each side is first extrapolated
  // linearly to s = 1 from its own two points (s = 1 ± 1e-12, 1 ± 2e-12; error ~1e-24): what
  // remains is the mismatch of the series and the closed forms.
  constexpr double kEps = 1e-12;
  double worst = 0.0;
  double worst_raw = 0.0;
  for (const Vector3d& axis : Axes()) {
    const Vector3d below1 = std::sqrt(1.0 - kEps) * axis;
    const Vector3d below2 = std::sqrt(1.0 - 2.0 * kEps) * axis;
    const Vector3d above1 = std::sqrt(1.0 + kEps) * axis;
    const Vector3d above2 = std::sqrt(1.0 + 2.0 * kEps) * axis;
    ASSERT_LT(below1.squaredNorm(), 1.0);
    ASSERT_GE(above1.squaredNorm(), 1.0);
    for (const Vector3d& d : Offsets()) {
      for (const Vector3d& f : Forces()) {
        const Eigen::Matrix<double, 3, 7> left =
            2.0 * Everything(below1, d, f) - Everything(below2, d, f);
        const Eigen::Matrix<double, 3, 7> right =
            2.0 * Everything(above1, d, f) - Everything(above2, d, f);
        const double jump = (left - right).cwiseAbs().maxCoeff();
        EXPECT_LE(jump, 1e-12) << "axis " << axis.transpose();
        worst = std::max(worst, jump);
        worst_raw = std::max(
            worst_raw, (Everything(below1, d, f) - Everything(above1, d, f)).cwiseAbs().maxCoeff());
      }
    }
  }
  std::printf("worst jump at s = 1: %.3g (unextrapolated difference across 2e-12: %.3g)\n", worst,
              worst_raw);
}

TEST(RotationTest, LeftJacobianGivesTheSmallRotation) {
  const std::vector<Vector3d> thetas = {
      Vector3d::Zero(),  Vector3d(1e-9, -2e-9, 0.5e-9), Vector3d(0.3, -0.2, 0.1), 0.999 * Axes()[2],
      1.001 * Axes()[3], Vector3d(1.2, 0.4, -0.9),      (kPi - 0.1) * Axes()[3]};
  const std::vector<Vector3d> deltas = {Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ(),
                                        Vector3d(0.5, -0.7, 0.2)};
  constexpr double kH = 1e-6;
  double worst = 0.0;
  for (const Vector3d& theta : thetas) {
    const Matrix3d rt = RotationMatrix(theta).transpose();
    const Matrix3d j = RotationJacobian(theta);
    for (const Vector3d& delta : deltas) {
      const Matrix3d fd =
          (RotationMatrix(theta + kH * delta) * rt - RotationMatrix(theta - kH * delta) * rt) /
          (2.0 * kH);
      const double error = (fd - Cross(j * delta)).cwiseAbs().maxCoeff();
      EXPECT_LE(error, 1e-8) << "theta " << theta.transpose() << " delta " << delta.transpose();
      worst = std::max(worst, error);
    }
  }
  std::printf("worst |FD of R(theta + h delta) R^T - [J delta]x|: %.3g\n", worst);
}

}  // namespace
}  // namespace seadyn::physics
