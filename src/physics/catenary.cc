#include "seadyn/physics/catenary.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "seadyn/common/format.h"

namespace seadyn::physics {
namespace {

// |(x − x0)/a| beyond this and cosh overflows a double (cosh(710) ≈ 1.1e308).
constexpr double kMaxArgument = 700.0;

std::nullopt_t Fail(const std::string& what, std::string* why) {
  if (why != nullptr) *why = what;
  return std::nullopt;
}

// acosh(1 + t) for t ≥ 0 without the cancellation of acosh near 1.
double AcoshOnePlus(double t) { return std::log1p(t + std::sqrt(t * (2.0 + t))); }

// 10-point Gauss–Legendre rule on [−1, 1]: the positive nodes and their weights.
constexpr std::array<double, 5> kGaussNodes = {0.97390652851717174, 0.86506336668898454,
                                               0.67940956829902444, 0.43339539412924716,
                                               0.14887433898163122};
constexpr std::array<double, 5> kGaussWeights = {0.066671344308688027, 0.14945134915058053,
                                                 0.21908636251598207, 0.26926671930999624,
                                                 0.29552422471475293};

template <typename F>
double GaussLegendre(const F& f, double lo, double hi) {
  const double mid = 0.5 * (lo + hi);
  const double half = 0.5 * (hi - lo);
  double sum = 0.0;
  for (std::size_t i = 0; i < kGaussNodes.size(); ++i) {
    const double dx = half * kGaussNodes[i];
    sum += kGaussWeights[i] * (f(mid - dx) + f(mid + dx));
  }
  return sum * half;
}

// Adaptive bisection: accept a panel when its two halves agree with it to `tol` (absolute).
template <typename F>
double AdaptiveGauss(const F& f, double lo, double hi, double whole, double tol, int depth) {
  const double mid = 0.5 * (lo + hi);
  const double left = GaussLegendre(f, lo, mid);
  const double right = GaussLegendre(f, mid, hi);
  if (depth >= 40 || std::abs(left + right - whole) <= tol) return left + right;
  return AdaptiveGauss(f, lo, mid, left, 0.5 * tol, depth + 1) +
         AdaptiveGauss(f, mid, hi, right, 0.5 * tol, depth + 1);
}

// ∫ f over [lo, hi] (lo ≤ hi) with f bounded by 1 in magnitude, to about 1e-13·(hi − lo).
template <typename F>
double Integrate(const F& f, double lo, double hi) {
  if (!(hi > lo)) return 0.0;
  return AdaptiveGauss(f, lo, hi, GaussLegendre(f, lo, hi), 1e-13 * (hi - lo), 0);
}

std::optional<std::string> CheckWeightAndTension(double w, double horizontal_tension) {
  if (!std::isfinite(horizontal_tension) || !(horizontal_tension > 0.0)) {
    return "catenary horizontal tension GCATH must be positive, found " +
           common::FormatG(horizontal_tension);
  }
  if (!std::isfinite(w)) {
    return "catenary weight per unit length GCATW must be a finite number, found " +
           common::FormatG(w);
  }
  if (w == 0.0) {
    return std::string(
        "catenary weight per unit length GCATW is zero: a weightless line is straight (use "
        "NCAT = 0)");
  }
  return std::nullopt;
}

std::optional<std::string> CheckEnds(double h, double v) {
  if (!std::isfinite(h) || !std::isfinite(v)) {
    return std::string("the catenary end positions must be finite numbers");
  }
  if (h < 0.0) {
    return "the horizontal distance between the catenary ends must not be negative, found " +
           common::FormatG(h);
  }
  if (h == 0.0 && v == 0.0) {
    return std::string("the end nodes coincide: a catenary needs two distinct ends");
  }
  if (h == 0.0) {
    return std::string(
        "the end nodes are vertically aligned: a catenary needs horizontal separation");
  }
  return std::nullopt;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// CatenaryCurve

std::optional<CatenaryCurve> CatenaryCurve::Create(double h, double v, double w,
                                                   double horizontal_tension, std::string* why) {
  if (auto problem = CheckEnds(h, v)) return Fail(*problem, why);
  if (auto problem = CheckWeightAndTension(w, horizontal_tension)) return Fail(*problem, why);

  const double a = horizontal_tension / w;
  const double half = h / (2.0 * a);
  if (std::abs(half) > kMaxArgument) {
    return Fail("the catenary is too slack to compute: the span is " + common::FormatG(h / a) +
                    " times H/w (GCATH too small for GCATW)",
                why);
  }
  // v = a·[cosh((h − x0)/a) − cosh(x0/a)] = 2a·sinh(h/(2a))·sinh((h − 2x0)/(2a)), so
  // x0 = h/2 − a·asinh(v / (2a·sinh(h/(2a)))). The denominator is positive for either sign of a.
  const double x0 = 0.5 * h - a * std::asinh(v / (2.0 * a * std::sinh(half)));
  if (std::max(std::abs(x0 / a), std::abs((h - x0) / a)) > kMaxArgument) {
    return Fail("the catenary is too slack to compute: the span is " + common::FormatG(h / a) +
                    " times H/w and the ends differ in height by " + common::FormatG(v / a) +
                    " times H/w",
                why);
  }
  CatenaryCurve curve;
  curve.a_ = a;
  curve.x0_ = x0;
  const double sh = std::sinh(x0 / (2.0 * a));
  curve.y0_ = -2.0 * a * sh * sh;  // so that y(0) = 0
  curve.w_ = w;
  curve.h_tension_ = horizontal_tension;
  return curve;
}

std::optional<CatenaryCurve> CatenaryCurve::FromVertex(double x_vertex, double y_vertex, double w,
                                                       double horizontal_tension,
                                                       std::string* why) {
  if (!std::isfinite(x_vertex) || !std::isfinite(y_vertex)) {
    return Fail("the catenary vertex must be a finite position", why);
  }
  if (auto problem = CheckWeightAndTension(w, horizontal_tension)) return Fail(*problem, why);
  CatenaryCurve curve;
  curve.a_ = horizontal_tension / w;
  curve.x0_ = x_vertex;
  curve.y0_ = y_vertex;
  curve.w_ = w;
  curve.h_tension_ = horizontal_tension;
  return curve;
}

Eigen::Vector2d CatenaryCurve::Point(double x) const { return Eigen::Vector2d(x, Height(x)); }

double CatenaryCurve::Height(double x) const {
  // a·(cosh(u) − 1) = 2a·sinh²(u/2), without the cancellation near the vertex.
  const double sh = std::sinh((x - x0_) / (2.0 * a_));
  return y0_ + 2.0 * a_ * sh * sh;
}

double CatenaryCurve::Slope(double x) const { return std::sinh((x - x0_) / a_); }

double CatenaryCurve::Angle(double x) const { return std::atan(Slope(x)); }

double CatenaryCurve::XAtAngle(double angle) const {
  return x0_ + a_ * std::asinh(std::tan(angle));
}

double CatenaryCurve::ArcFromVertex(double x) const { return a_ * std::sinh((x - x0_) / a_); }

double CatenaryCurve::ArcLength(double x1, double x2) const {
  // a·(sinh(u2) − sinh(u1)) = 2a·cosh((u1 + u2)/2)·sinh((u2 − u1)/2): no cancellation for
  // close stations.
  const double u1 = (x1 - x0_) / a_;
  const double u2 = (x2 - x0_) / a_;
  return 2.0 * a_ * std::cosh(0.5 * (u1 + u2)) * std::sinh(0.5 * (u2 - u1));
}

double CatenaryCurve::Tension(double x) const { return h_tension_ * std::cosh((x - x0_) / a_); }

double CatenaryCurve::TensionAtArcMidpoint(double x1, double x2) const {
  const double s_mid = 0.5 * (ArcFromVertex(x1) + ArcFromVertex(x2));
  return std::hypot(h_tension_, w_ * s_mid);
}

double CatenaryCurve::UnstretchedLength(double x1, double x2, const MaterialLaw& law) const {
  if (x2 < x1) return -UnstretchedLength(x2, x1, law);
  // Integrate over the arc s from the vertex, where T(s) = sqrt(H² + (w·s)²).
  const double s1 = ArcFromVertex(x1);
  const double s2 = ArcFromVertex(x2);
  const double lo = std::min(s1, s2);
  const double hi = std::max(s1, s2);
  const double abs_w = std::abs(w_);
  auto integrand = [&](double s) {
    return 1.0 / (1.0 + law.StrainAt(std::hypot(h_tension_, w_ * s)));
  };
  // Split where the strain is not smooth in the tension: at the table points and where a
  // tension-only law leaves its slack clamp (law value at zero strain).
  std::array<double, 2 * kMaxMaterialTablePoints + 3> cuts{};
  std::size_t n_cuts = 0;
  cuts[n_cuts++] = lo;
  auto add_tension_cut = [&](double t) {
    if (!(t > h_tension_)) return;
    const double s = std::sqrt((t - h_tension_) * (t + h_tension_)) / abs_w;
    for (double c : {-s, s}) {
      if (c > lo && c < hi) cuts[n_cuts++] = c;
    }
  };
  if (law.kind() == MaterialLaw::Kind::kTable) {
    for (int k = 0; k < law.point_count(); ++k) add_tension_cut(law.point(k).tension);
  }
  add_tension_cut(law.Tension(0.0, Compression::kSupported));
  cuts[n_cuts++] = hi;
  std::sort(cuts.begin(), cuts.begin() + n_cuts);
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < n_cuts; ++i) length += Integrate(integrand, cuts[i], cuts[i + 1]);
  return length;  // s(x) increases with x for either sign of a, so lo = s1, hi = s2
}

std::vector<double> CatenaryCurve::UniformAngleStations(double x_begin, double x_end,
                                                        int n_interior) const {
  std::vector<double> stations;
  if (n_interior <= 0) return stations;
  stations.reserve(static_cast<std::size_t>(n_interior));
  const double theta_begin = Angle(x_begin);
  const double step = (Angle(x_end) - theta_begin) / (n_interior + 1);
  for (int k = 1; k <= n_interior; ++k) stations.push_back(XAtAngle(theta_begin + k * step));
  return stations;
}

// ---------------------------------------------------------------------------------------------
// CatenaryLayout

std::optional<CatenaryLayout> CatenaryLayout::Create(CatenaryMode mode, double h, double v,
                                                     double w, double horizontal_tension,
                                                     std::string* why) {
  if (mode == CatenaryMode::kFreeSag) {
    std::optional<CatenaryCurve> curve = CatenaryCurve::Create(h, v, w, horizontal_tension, why);
    if (!curve) return std::nullopt;
    return CatenaryLayout(mode, h, v, 0.0, *curve);
  }
  if (auto problem = CheckEnds(h, v)) return Fail(*problem, why);
  if (auto problem = CheckWeightAndTension(w, horizontal_tension)) return Fail(*problem, why);
  if (w < 0.0) {
    return Fail("a buoyant line (GCATW = " + common::FormatG(w) +
                    ") cannot be laid on the bottom (NCAT = 1 or 3)",
                why);
  }
  if (!(v > 0.0)) {
    return Fail(
        "the ending node I must be above the beginning node NOLD for a catenary laid on "
        "the bottom (NCAT = 1 or 3), but it rises " +
            common::FormatG(v),
        why);
  }
  // The bottom is the horizontal through NOLD. A catenary hanging from I with its vertex on the
  // bottom spans h − d = a·acosh(1 + v/a); when d > 0 the free catenary through both ends would
  // sag below the bottom (its vertex lies beyond NOLD, x0 > 0: both conditions change sign at
  // the same span, as x0 and d increase with h), so the line lies on the bottom from NOLD to
  // the tangent point at d and hangs from there. Computed directly, so a long line mostly on
  // the bottom works even when the free catenary over the whole span would overflow.
  const double a = horizontal_tension / w;
  const double d = h - a * AcoshOnePlus(v / a);
  if (d > 0.0) {
    std::optional<CatenaryCurve> hanging =
        CatenaryCurve::FromVertex(d, 0.0, w, horizontal_tension, why);
    if (!hanging) return std::nullopt;
    return CatenaryLayout(mode, h, v, d, *hanging);
  }
  std::optional<CatenaryCurve> curve = CatenaryCurve::Create(h, v, w, horizontal_tension, why);
  if (!curve) return std::nullopt;
  return CatenaryLayout(mode, h, v, 0.0, *curve);
}

double CatenaryLayout::LineCoordinate(double x) const {
  if (touches_bottom()) {
    if (x <= tangent_x_) return x;
    return tangent_x_ + curve_.ArcLength(tangent_x_, x);
  }
  return curve_.ArcLength(0.0, x);
}

double CatenaryLayout::TotalLength() const { return LineCoordinate(h_); }

Eigen::Vector2d CatenaryLayout::Point(double x) const {
  if (touches_bottom() && x <= tangent_x_) return Eigen::Vector2d(x, 0.0);
  return curve_.Point(x);
}

double CatenaryLayout::Tension(double x) const {
  if (touches_bottom() && x <= tangent_x_) return curve_.horizontal_tension();
  return curve_.Tension(x);
}

double CatenaryLayout::ArcLength(double x1, double x2) const {
  return LineCoordinate(x2) - LineCoordinate(x1);
}

double CatenaryLayout::TensionAtArcMidpoint(double x1, double x2) const {
  if (!touches_bottom()) return curve_.TensionAtArcMidpoint(x1, x2);
  const double mid = 0.5 * (LineCoordinate(x1) + LineCoordinate(x2));
  const double horizontal_tension = curve_.horizontal_tension();
  if (mid <= tangent_x_) return horizontal_tension;
  // The vertex of the hanging part is at the tangent point: s = line coordinate − d.
  return std::hypot(horizontal_tension, curve_.weight() * (mid - tangent_x_));
}

double CatenaryLayout::UnstretchedLength(double x1, double x2, const MaterialLaw& law) const {
  if (x2 < x1) return -UnstretchedLength(x2, x1, law);
  if (!touches_bottom()) return curve_.UnstretchedLength(x1, x2, law);
  double length = 0.0;
  if (x1 < tangent_x_) {
    length += (std::min(x2, tangent_x_) - x1) / (1.0 + law.StrainAt(curve_.horizontal_tension()));
  }
  if (x2 > tangent_x_) length += curve_.UnstretchedLength(std::max(x1, tangent_x_), x2, law);
  return length;
}

double CatenaryLayout::UnstretchedLength(const MaterialLaw& law) const {
  return UnstretchedLength(0.0, h_, law);
}

std::vector<LineStation> CatenaryLayout::Stations(int numn) const {
  std::vector<LineStation> stations;
  if (numn <= 0) return stations;
  stations.reserve(static_cast<std::size_t>(numn));
  double hang_from = 0.0;
  int bottom_nodes = 0;
  if (touches_bottom()) {
    hang_from = tangent_x_;
    if (mode_ == CatenaryMode::kLaidOnBottom) {
      // Note 3, with s the uniform spacing of NUMN nodes along the whole line.
      const double spacing = TotalLength() / (numn + 1);
      if (tangent_x_ > 0.75 * spacing) bottom_nodes = 1;
      if (tangent_x_ > 1.5 * spacing && numn >= 2) bottom_nodes = 2;
      if (bottom_nodes == 2) stations.push_back(LineStation{0.5 * tangent_x_, 0.0, true});
      if (bottom_nodes >= 1) stations.push_back(LineStation{tangent_x_, 0.0, true});
    }
  }
  for (double x : curve_.UniformAngleStations(hang_from, h_, numn - bottom_nodes)) {
    stations.push_back(LineStation{x, curve_.Height(x), false});
  }
  return stations;
}

}  // namespace seadyn::physics
