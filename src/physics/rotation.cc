// Finite rotations by a rotation vector (see rotation.h).

#include "seadyn/physics/rotation.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>

namespace seadyn::physics {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

/// A function of s with its first and second derivatives with respect to s.
struct Smooth {
  double value = 0.0;
  double first = 0.0;
  double second = 0.0;
};

/// Σ_{n=0}^{14} (−1)^n s^n/(2n+m)! and its first two derivatives in s (Horner), for s < 1.
Smooth AlternatingSeries(double s, int m) {
  constexpr int kTerms = 15;
  std::array<double, kTerms> coefficient{};
  double factorial = 1.0;
  for (int k = 2; k <= m; ++k) factorial *= k;
  coefficient[0] = 1.0 / factorial;
  for (int n = 1; n < kTerms; ++n) {
    coefficient[n] = -coefficient[n - 1] / ((2 * n + m - 1) * (2 * n + m));
  }
  Smooth r;
  r.value = coefficient[kTerms - 1];
  for (int n = kTerms - 2; n >= 0; --n) {
    r.second = r.second * s + r.first;
    r.first = r.first * s + r.value;
    r.value = r.value * s + coefficient[n];
  }
  r.second *= 2.0;
  return r;
}

/// The scalar functions of Rodrigues' formula and of the left Jacobian, of s = θ·θ.
struct RotationScalars {
  Smooth a;        ///< sin t / t
  Smooth b;        ///< (1 − cos t)/s
  Smooth c;        ///< cos t = 1 − s·b
  double e = 0.0;  ///< (1 − a)/s
};

/// a, b, c with their derivatives, and e: series below s = 1, closed forms from s = 1 on.
RotationScalars Scalars(double s) {
  RotationScalars r;
  if (s < 1.0) {
    r.a = AlternatingSeries(s, 1);
    r.b = AlternatingSeries(s, 2);
    r.e = AlternatingSeries(s, 3).value;
    r.c.value = 1.0 - s * r.b.value;
  } else {
    const double t = std::sqrt(s);
    r.c.value = std::cos(t);
    r.a.value = std::sin(t) / t;
    r.b.value = (1.0 - r.c.value) / s;
    r.e = (1.0 - r.a.value) / s;
    r.a.first = (r.c.value - r.a.value) / (2.0 * s);
    r.a.second = (-0.5 * r.a.value - 3.0 * r.a.first) / (2.0 * s);
    r.b.first = (0.5 * r.a.value - r.b.value) / s;
    r.b.second = (0.5 * r.a.first - 2.0 * r.b.first) / s;
  }
  r.c.first = -0.5 * r.a.value;
  r.c.second = -0.5 * r.a.first;
  return r;
}

/// ∇φ = 2φ'θ of a function φ(s), s = θ·θ.
Vector3d Gradient(const Smooth& phi, const Vector3d& theta) { return 2.0 * phi.first * theta; }

/// ∇²φ = 4φ''θθᵀ + 2φ'I of a function φ(s), s = θ·θ.
Matrix3d Hessian(const Smooth& phi, const Vector3d& theta) {
  return 4.0 * phi.second * theta * theta.transpose() + 2.0 * phi.first * Matrix3d::Identity();
}

/// The cross-product matrix [v]×: [v]× u = v × u.
Matrix3d Cross(const Vector3d& v) {
  Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace

Matrix3d RotationMatrix(const Vector3d& theta) {
  const RotationScalars k = Scalars(theta.squaredNorm());
  return k.c.value * Matrix3d::Identity() + k.a.value * Cross(theta) +
         k.b.value * theta * theta.transpose();
}

RotatedOffset RotateOffset(const Vector3d& theta, const Vector3d& d) {
  const RotationScalars k = Scalars(theta.squaredNorm());
  const Vector3d w = theta.cross(d);
  const double q = theta.dot(d);
  RotatedOffset r;
  r.value = k.c.value * d + k.a.value * w + k.b.value * q * theta;
  r.jacobian = d * Gradient(k.c, theta).transpose() + w * Gradient(k.a, theta).transpose() +
               k.a.value * Cross(d).transpose() + q * theta * Gradient(k.b, theta).transpose() +
               k.b.value * (q * Matrix3d::Identity() + theta * d.transpose());
  return r;
}

Matrix3d OffsetCurvature(const Vector3d& theta, const Vector3d& d, const Vector3d& f) {
  // f·g = c (f·d) + a θ·(d × f) + b (f·θ)(θ·d), differentiated twice by the product rule.
  const RotationScalars k = Scalars(theta.squaredNorm());
  const Vector3d w = theta.cross(d);
  const Vector3d p = d.cross(f);
  const double q = theta.dot(d);
  const double ft = f.dot(theta);
  const Vector3d grad_a = Gradient(k.a, theta);
  const Vector3d grad_b = Gradient(k.b, theta);
  const Vector3d grad_h = q * f + ft * d;  // ∇((f·θ)(θ·d))
  return f.dot(d) * Hessian(k.c, theta) + f.dot(w) * Hessian(k.a, theta) + grad_a * p.transpose() +
         p * grad_a.transpose() + ft * q * Hessian(k.b, theta) + grad_b * grad_h.transpose() +
         grad_h * grad_b.transpose() + k.b.value * (f * d.transpose() + d * f.transpose());
}

Matrix3d RotationJacobian(const Vector3d& theta) {
  const RotationScalars k = Scalars(theta.squaredNorm());
  const Matrix3d x = Cross(theta);
  return Matrix3d::Identity() + k.b.value * x + k.e * x * x;
}

}  // namespace seadyn::physics
