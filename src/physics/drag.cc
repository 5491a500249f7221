// Drag coefficients (appendix C, user DRAG models) and drag forces (see drag.h).

#include "seadyn/physics/drag.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

namespace seadyn::physics {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

void SetSlope(double* slope, double value) {
  if (slope != nullptr) *slope = value;
}

std::string FluidViscosityError(const FluidState& fluid) {
  std::ostringstream nu;
  nu << fluid.viscosity;
  return "fluid " + std::to_string(fluid.index + 1) + " has a kinematic viscosity of " + nu.str() +
         ": the Reynolds number of the drag coefficients is undefined (FLUI word 3 must be "
         "positive)";
}

/// The part of `v` along the unit (or zero) vector `n` and the rest.
struct Split {
  Vector3d normal;
  Vector3d tangential;
  double normal_speed = 0.0;
  double tangential_speed = 0.0;
  Vector3d un = Vector3d::Zero();  ///< unit normal velocity (zero when none)
  Vector3d ut = Vector3d::Zero();  ///< unit tangential velocity
};

inline __attribute__((always_inline)) Split SplitVelocity(const Vector3d& v, const Vector3d& n) {
  // |Vt| = |V·n| (n unit, or zero: then Vt is zero); one square root and two reciprocals (this
  // runs for every element at every drag evaluation).
  Split s;
  const double vn = v.dot(n);
  s.tangential = vn * n;
  s.normal = v - s.tangential;
  s.normal_speed = s.normal.norm();
  s.tangential_speed = std::abs(vn);
  if (s.normal_speed > 0.0) s.un = s.normal * (1.0 / s.normal_speed);
  if (s.tangential_speed > 0.0) s.ut = s.tangential * (1.0 / s.tangential_speed);
  return s;
}

/// d g / d V of a line segment along the unit `n` (g = force / (1/2 rho d l)): DragJacobian with
/// A_n = I − n nᵀ and A_t = n nᵀ, simplified with un ⊥ n and ut = ±n (or zero):
/// Q(|Vn|, un) A_n = |Vn| (A_n + un unᵀ), Q(|Vt|, ut) A_t = 2 |Vt| n nᵀ, unᵀ A_n = unᵀ,
/// utᵀ A_t = utᵀ (equal to DragJacobian's product to round-off, far cheaper).
Matrix3d LineVelocityJacobian(const Split& s, const Vector3d& n, double re_per_speed,
                              const DragCoefficients& c) {
  const Matrix3d nnt = n * n.transpose();
  Matrix3d jac = (c.cn * s.normal_speed) * (Matrix3d::Identity() - nnt + s.un * s.un.transpose()) +
                 (2.0 * c.ct * s.tangential_speed) * nnt;
  if (c.dcn_dren != 0.0 || c.dcn_dret != 0.0 || c.dct_dren != 0.0 || c.dct_dret != 0.0) {
    const Eigen::RowVector3d dren = re_per_speed * s.un.transpose();
    const Eigen::RowVector3d dret = re_per_speed * s.ut.transpose();
    const Vector3d qn = s.normal_speed * s.normal;
    const Vector3d qt = s.tangential_speed * s.tangential;
    jac +=
        qn * (c.dcn_dren * dren + c.dcn_dret * dret) + qt * (c.dct_dren * dren + c.dct_dret * dret);
  }
  return jac;
}

/// d(|w| w)/dw = |w| (I + u u^T).
Matrix3d QuadraticJacobian(double speed, const Vector3d& u) {
  return speed * (Matrix3d::Identity() + u * u.transpose());
}

/// d g / d X for g = C_N |Vn| Vn + C_T |Vt| Vt, given A_n = dVn/dX and A_t = dVt/dX.
/// `re_per_speed` = d / nu.
Matrix3d DragJacobian(const Split& s, const DragCoefficients& c, double re_per_speed,
                      const Matrix3d& a_n, const Matrix3d& a_t) {
  const Eigen::RowVector3d dren = re_per_speed * s.un.transpose() * a_n;
  const Eigen::RowVector3d dret = re_per_speed * s.ut.transpose() * a_t;
  const Vector3d qn = s.normal_speed * s.normal;
  const Vector3d qt = s.tangential_speed * s.tangential;
  return c.cn * QuadraticJacobian(s.normal_speed, s.un) * a_n +
         c.ct * QuadraticJacobian(s.tangential_speed, s.ut) * a_t +
         qn * (c.dcn_dren * dren + c.dcn_dret * dret) +
         qt * (c.dct_dren * dren + c.dct_dret * dret);
}

/// Force and derivatives on a segment along the unit (or zero) vector `n`, length `l`.
/// `d_g_d_n` (when non-null) gets dg/dn (g = force / (1/2 rho d l)).
bool SegmentCore(const Vector3d& n, double l, const Vector3d& v, double d, const FluidState& fluid,
                 DragShape shape, int drag_code, DragCoefficientModel* model, SegmentDrag* out,
                 Vector3d* g_out, Matrix3d* d_g_d_n, std::string* why) {
  *out = SegmentDrag{};
  if (g_out != nullptr) g_out->setZero();
  if (d_g_d_n != nullptr) d_g_d_n->setZero();
  if (!fluid.valid() || l <= 0.0 || d <= 0.0) return true;
  if (!(fluid.viscosity > 0.0)) {
    if (why != nullptr) *why = FluidViscosityError(fluid);
    return false;
  }
  const Split s = SplitVelocity(v, n);
  const double re_per_speed = d / fluid.viscosity;
  out->normal_speed = s.normal_speed;
  out->tangential_speed = s.tangential_speed;
  out->reynolds_normal = re_per_speed * s.normal_speed;
  out->reynolds_tangential = re_per_speed * s.tangential_speed;
  if (!model->Evaluate(shape, drag_code, out->reynolds_normal, out->reynolds_tangential,
                       &out->coefficients, why)) {
    return false;
  }
  const DragCoefficients& c = out->coefficients;
  const double k = 0.5 * fluid.density * d * l;
  const Vector3d g = c.cn * s.normal_speed * s.normal + c.ct * s.tangential_speed * s.tangential;
  out->force = k * g;
  const Matrix3d jac = LineVelocityJacobian(s, n, re_per_speed, c);
  out->d_force_d_velocity = k * jac;
  if (g_out != nullptr) *g_out = g;
  if (d_g_d_n != nullptr) {
    // Vt = (V.n) n: dVt/dn = n V^T + (V.n) I; Vn = V - Vt.
    const Matrix3d a_t = n * v.transpose() + v.dot(n) * Matrix3d::Identity();
    *d_g_d_n = DragJacobian(s, c, re_per_speed, -a_t, a_t);
  }
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Appendix C

double SphereDragCoefficient(double re, double* slope) {
  if (re <= 0.1) {
    SetSlope(slope, 0.0);
    return 0.0;
  }
  if (re <= 1000.0) {
    // "0.004 = 13.46/(Re)^0.5" in the OCR: read as 0.044 + 13.46/sqrt(Re) (doc/readings.md).
    const double r = std::sqrt(re);
    SetSlope(slope, -0.5 * 13.46 / (re * r));
    return 0.044 + 13.46 / r;
  }
  SetSlope(slope, 0.0);
  return re <= 1e5 ? 0.47 : 0.12;
}

double NormalDragCoefficient(double re, double* slope) {
  if (re <= 0.1) {
    SetSlope(slope, 0.0);
    return 0.0;
  }
  if (re <= 400.0) {
    // Re = 400 belongs to this branch (the manual writes both "<= 400" and "400 <=").
    const double p = std::pow(re, -0.33);
    SetSlope(slope, -0.33 * 5.93 * p / re);
    return 0.45 + 5.93 * p;
  }
  SetSlope(slope, 0.0);
  return re <= 1e5 ? 1.27 : 0.3;
}

double TangentialDragCoefficient(double ret, double* slope) {
  if (ret <= 0.1) {
    SetSlope(slope, 0.0);
    return 0.0;
  }
  if (ret <= 100.55) {
    const double p = 1.88 * std::pow(ret, -0.74);
    SetSlope(slope, -0.74 * p / ret);
    return p;
  }
  SetSlope(slope, 0.0);
  return 0.062;
}

DragCoefficients BuiltInDragCoefficients(DragShape shape, double ren, double ret) {
  DragCoefficients c;
  if (shape == DragShape::kSphere) {
    c.cn = SphereDragCoefficient(ren, &c.dcn_dren);
    return c;
  }
  c.cn = NormalDragCoefficient(ren, &c.dcn_dren);
  c.ct = TangentialDragCoefficient(ret, &c.dct_dret);
  return c;
}

// ---------------------------------------------------------------------------------------------
// Selection

bool DragCoefficientModel::Evaluate(DragShape shape, int drag_code, double ren, double ret,
                                    DragCoefficients* out, std::string* why) {
  *out = DragCoefficients{};
  if (!UsesUserModel(drag_code)) {
    *out = BuiltInDragCoefficients(shape, ren, ret);
    return true;
  }
  for (int i = 0; i < constant_count_; ++i) {
    const ConstantEntry& e = constants_[static_cast<std::size_t>(i)];
    if (e.drag_code == drag_code && e.shape == shape) {
      out->cn = e.cn;
      out->ct = e.ct;
      return true;
    }
  }
  if (user_ == nullptr || !user_->HasDrag(drag_code)) {
    if (why != nullptr) {
      *why = "drag model " + std::to_string(drag_code) +
             " (DRAG) is not defined (INDRAG != 0 calls it for drag code " +
             std::to_string(drag_code) + ")";
    }
    return false;
  }
  const int itype = static_cast<int>(shape);
  if (shape == DragShape::kSphere) ret = 0.0;  // "not given for spheres" (appendix H)
  DragCoefficients c;
  if (!user_->Drag(indrag_, itype, drag_code, ren, ret, &c.cn, &c.ct, why)) return false;
  if (shape == DragShape::kSphere) c.ct = 0.0;  // "not used for spheres"
  if (!user_->DragDependsOnReynolds(drag_code)) {
    // The same value at every Reynolds number: the differences below would be exactly zero.
    if (constant_count_ < kConstantCapacity) {
      constants_[static_cast<std::size_t>(constant_count_++)] =
          ConstantEntry{drag_code, shape, c.cn, c.ct};
    }
    *out = c;
    return true;
  }
  // Slopes by central differences (one-sided near Re = 0).
  const auto slopes = [&](double re, bool normal, double* dcn, double* dct) {
    const double h = 1e-6 * std::max(re, 1.0);
    const double lo = std::max(re - h, 0.0);
    const double hi = re + h;
    double cn_hi = 0.0, ct_hi = 0.0, cn_lo = 0.0, ct_lo = 0.0;
    const double ren_hi = normal ? hi : ren, ret_hi = normal ? ret : hi;
    const double ren_lo = normal ? lo : ren, ret_lo = normal ? ret : lo;
    if (!user_->Drag(indrag_, itype, drag_code, ren_hi, ret_hi, &cn_hi, &ct_hi, why) ||
        !user_->Drag(indrag_, itype, drag_code, ren_lo, ret_lo, &cn_lo, &ct_lo, why)) {
      return false;
    }
    *dcn = (cn_hi - cn_lo) / (hi - lo);
    *dct = (ct_hi - ct_lo) / (hi - lo);
    return true;
  };
  if (!slopes(ren, true, &c.dcn_dren, &c.dct_dren)) return false;
  if (shape != DragShape::kSphere) {
    if (!slopes(ret, false, &c.dcn_dret, &c.dct_dret)) return false;
  } else {
    c.dct_dren = 0.0;
  }
  *out = c;
  return true;
}

// ---------------------------------------------------------------------------------------------
// Forces

bool LineDrag(const Vector3d& axis, const Vector3d& velocity, double diameter,
              const FluidState& fluid, int drag_code, DragCoefficientModel* coefficients,
              SegmentDrag* out, std::string* why, bool axis_derivative) {
  const double l = axis.norm();
  const Vector3d n = l > 0.0 ? Vector3d(axis / l) : Vector3d::Zero();
  if (!SegmentCore(n, l, velocity, diameter, fluid, DragShape::kCable, drag_code, coefficients, out,
                   nullptr, nullptr, why)) {
    return false;
  }
  if (axis_derivative) {
    out->d_force_d_axis =
        LineDragAxisDerivative(axis, velocity, diameter, fluid, out->coefficients);
  }
  return true;
}

bool LineDragForce(const Vector3d& axis, const Vector3d& velocity, double diameter,
                   const FluidState& fluid, int drag_code, DragCoefficientModel* coefficients,
                   Vector3d* force, Vector3d* d_force_d_velocity_diagonal, DragCoefficients* found,
                   std::string* why) {
  // The arithmetic of LineDrag → SegmentCore, in the same order, for the force and the
  // diagonal only.
  force->setZero();
  d_force_d_velocity_diagonal->setZero();
  *found = DragCoefficients{};
  const double l = axis.norm();
  if (!fluid.valid() || l <= 0.0 || diameter <= 0.0) return true;
  if (!(fluid.viscosity > 0.0)) {
    if (why != nullptr) *why = FluidViscosityError(fluid);
    return false;
  }
  const Vector3d n = axis / l;
  const Split s = SplitVelocity(velocity, n);
  const double re_per_speed = diameter / fluid.viscosity;
  if (!coefficients->Evaluate(DragShape::kCable, drag_code, re_per_speed * s.normal_speed,
                              re_per_speed * s.tangential_speed, found, why)) {
    return false;
  }
  const DragCoefficients& c = *found;
  const double k = 0.5 * fluid.density * diameter * l;
  const Vector3d g = c.cn * s.normal_speed * s.normal + c.ct * s.tangential_speed * s.tangential;
  *force = k * g;
  const double an = c.cn * s.normal_speed;
  const double at = 2.0 * c.ct * s.tangential_speed;
  const bool slopes =
      c.dcn_dren != 0.0 || c.dcn_dret != 0.0 || c.dct_dren != 0.0 || c.dct_dret != 0.0;
  for (int i = 0; i < 3; ++i) {
    const double nn = n[i] * n[i];
    double jac = an * ((1.0 - nn) + s.un[i] * s.un[i]) + at * nn;
    if (slopes) {
      const double dren = re_per_speed * s.un[i];
      const double dret = re_per_speed * s.ut[i];
      const double qn = s.normal_speed * s.normal[i];
      const double qt = s.tangential_speed * s.tangential[i];
      jac += qn * (c.dcn_dren * dren + c.dcn_dret * dret) +
             qt * (c.dct_dren * dren + c.dct_dret * dret);
    }
    (*d_force_d_velocity_diagonal)[i] = k * jac;
  }
  return true;
}

/// What LineDragVelocityJacobian and LineDragAxisDerivative start from: the length, the unit
/// axis, the velocity split and Re per speed. Empty where LineDrag's drag is zero (no fluid,
/// zero length or diameter, or no viscosity).
struct SegmentFrame {
  double l = 0.0;
  Vector3d n;
  Split s;
  double re_per_speed = 0.0;
};
static std::optional<SegmentFrame> FrameOf(const Vector3d& axis, const Vector3d& velocity,
                                           double diameter, const FluidState& fluid) {
  const double l = axis.norm();
  if (!(l > 0.0) || !fluid.valid() || !(diameter > 0.0) || !(fluid.viscosity > 0.0)) return {};
  const Vector3d n = axis / l;
  return SegmentFrame{l, n, SplitVelocity(velocity, n), diameter / fluid.viscosity};
}

Matrix3d LineDragVelocityJacobian(const Vector3d& axis, const Vector3d& velocity, double diameter,
                                  const FluidState& fluid, const DragCoefficients& c) {
  // SegmentCore's d_force_d_velocity from the coefficients found, then its symmetric part.
  const std::optional<SegmentFrame> f = FrameOf(axis, velocity, diameter, fluid);
  if (!f) return Matrix3d::Zero();
  const auto& [l, n, s, re_per_speed] = *f;
  const double k = 0.5 * fluid.density * diameter * l;
  const Matrix3d jac = LineVelocityJacobian(s, n, re_per_speed, c);
  // Without Reynolds slopes jac is symmetric entry for entry (sums of outer products of one
  // vector with itself): its symmetric part is itself, exactly.
  if (c.dcn_dren == 0.0 && c.dcn_dret == 0.0 && c.dct_dren == 0.0 && c.dct_dret == 0.0) {
    return k * jac;
  }
  return (0.5 * k) * (jac + jac.transpose());
}

Matrix3d LineDragAxisDerivative(const Vector3d& axis, const Vector3d& velocity, double diameter,
                                const FluidState& fluid, const DragCoefficients& c) {
  const std::optional<SegmentFrame> f = FrameOf(axis, velocity, diameter, fluid);
  if (!f) return Matrix3d::Zero();
  const auto& [l, n, s, re_per_speed] = *f;
  const Vector3d g = c.cn * s.normal_speed * s.normal + c.ct * s.tangential_speed * s.tangential;
  // Vt = (V.n) n: dVt/dn = n V^T + (V.n) I; Vn = V - Vt.
  const Matrix3d a_t = n * velocity.transpose() + velocity.dot(n) * Matrix3d::Identity();
  const Matrix3d dg_dn = DragJacobian(s, c, re_per_speed, -a_t, a_t);
  // F = 1/2 rho d l g(n), l = |a|, n = a / l: dF/da = 1/2 rho d (g n^T + dg/dn (I - n n^T)).
  const Matrix3d p = Matrix3d::Identity() - n * n.transpose();
  return 0.5 * fluid.density * diameter * (g * n.transpose() + dg_dn * p);
}

bool FixedSegmentDrag(const Vector3d& direction, double length, const Vector3d& velocity,
                      double diameter, const FluidState& fluid, DragShape shape, int drag_code,
                      DragCoefficientModel* coefficients, SegmentDrag* out, std::string* why) {
  return SegmentCore(direction, length, velocity, diameter, fluid, shape, drag_code, coefficients,
                     out, nullptr, nullptr, why);
}

bool SphereBodyDrag(const Vector3d& velocity, double diameter, const FluidState& fluid,
                    int drag_code, DragCoefficientModel* coefficients, SphereDrag* out,
                    std::string* why) {
  *out = SphereDrag{};
  if (!fluid.valid() || diameter <= 0.0) return true;
  if (!(fluid.viscosity > 0.0)) {
    if (why != nullptr) *why = FluidViscosityError(fluid);
    return false;
  }
  const double speed = velocity.norm();
  const double re_per_speed = diameter / fluid.viscosity;
  out->reynolds = re_per_speed * speed;
  if (!coefficients->Evaluate(DragShape::kSphere, drag_code, out->reynolds, 0.0, &out->coefficients,
                              why)) {
    return false;
  }
  const double cd = out->coefficients.cn;
  const double k = 0.5 * fluid.density * CircleArea(diameter);
  out->force = k * cd * speed * velocity;
  if (speed > 0.0) {
    const Vector3d u = velocity / speed;
    out->d_force_d_velocity =
        k * (cd * QuadraticJacobian(speed, u) +
             out->coefficients.dcn_dren * re_per_speed * speed * speed * u * u.transpose());
  }
  return true;
}

}  // namespace seadyn::physics
