#include "seadyn/physics/line_element.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "seadyn/common/format.h"

namespace seadyn::physics {

// =============================================================================================
// Straight element

LineResponse StraightElement(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                             double unstretched_length, const MaterialLaw& law,
                             Compression compression, bool with_stiffness) {
  LineResponse r;
  const Eigen::Vector3d d = x2 - x1;
  const double l0 = unstretched_length;
  if (!d.allFinite() || !std::isfinite(l0) || !(l0 > 0.0)) {
    // No strain can be formed (reserved payout element, garbage): everything zero, flagged.
    r.degenerate = true;
    r.length = d.allFinite() ? d.norm() : 0.0;
    return r;
  }
  const double l = d.norm();
  const double strain = (l - l0) / l0;
  r.length = l;
  r.strain = strain;
  r.tension = law.Tension(strain, compression);
  if (!with_stiffness) {
    r.slack = compression == Compression::kTensionOnly && !(r.tension > 0.0);
    if (r.slack) r.tension = 0.0;
    if (l <= kCoincidentFraction * l0) {
      r.degenerate = true;
      return r;
    }
    const Eigen::Vector3d n = d / l;
    r.direction = n;
    r.f1 = r.tension * n;
    r.f2 = -r.f1;
    return r;
  }
  double dtde = law.Stiffness(strain, compression);
  if (!std::isfinite(dtde)) {
    // Power law with b < 1 exactly at ε = 0 (compression): the tangent is infinite. Use the
    // secant over a tiny strain instead, a finite and consistent stand-in.
    constexpr double kSecantStrain = 1e-9;
    dtde = law.Tension(kSecantStrain, compression) / kSecantStrain;
  }
  r.axial_stiffness = dtde / l0;
  r.slack = compression == Compression::kTensionOnly && !(r.tension > 0.0);
  if (r.slack) {
    r.tension = 0.0;
    r.axial_stiffness = 0.0;
  }
  if (l <= kCoincidentFraction * l0) {
    // Coincident nodes: no direction, so no force; a compression element keeps a finite
    // isotropic stiffness (its axial stiffness in every direction).
    r.degenerate = true;
    if (compression == Compression::kSupported) {
      r.k = r.axial_stiffness * Eigen::Matrix3d::Identity();
    }
    return r;
  }
  const Eigen::Vector3d n = d / l;
  r.direction = n;
  r.f1 = r.tension * n;
  r.f2 = -r.f1;
  const Eigen::Matrix3d nn = n * n.transpose();
  r.k = r.axial_stiffness * nn + (r.tension / l) * (Eigen::Matrix3d::Identity() - nn);
  return r;
}

// =============================================================================================
// Catenary element

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// 8-point Gauss–Legendre rule on [−1, 1]: positive nodes and their weights.
constexpr std::array<double, 4> kGaussNodes = {0.96028985649753623, 0.79666647741362674,
                                               0.52553240991632899, 0.18343464249564980};
constexpr std::array<double, 4> kGaussWeights = {0.10122853629037626, 0.22238103445337447,
                                                 0.31370664587788729, 0.36268378337836198};

// ∫ f over [lo, lo + length] by the 8-point rule on equal panels no wider than `panel`. The
// length is given (not hi − lo) so that a short interval far from 0 keeps its accuracy.
template <typename F>
double PanelGauss(const F& f, double lo, double length, double panel) {
  if (!(length > 0.0)) return 0.0;
  constexpr int kMaxPanels = 20000;
  const int panels =
      static_cast<int>(std::min<double>(kMaxPanels, std::max(1.0, std::ceil(length / panel))));
  const double width = length / panels;
  const double half = 0.5 * width;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = lo + (p + 0.5) * width;
    double panel_sum = 0.0;
    for (std::size_t i = 0; i < kGaussNodes.size(); ++i) {
      const double du = half * kGaussNodes[i];
      panel_sum += kGaussWeights[i] * (f(mid - du) + f(mid + du));
    }
    sum += panel_sum * half;
  }
  return sum;
}

// asinh(a) − asinh(b) for a ≥ b ≥ 0, given a − b accurately, without cancellation:
// sinh(A − B) = a·sqrt(1 + b²) − b·sqrt(1 + a²) = (a² − b²)/(a·sqrt(1 + b²) + b·sqrt(1 + a²)).
double AsinhDifference(double a, double b, double a_minus_b) {
  if (b == 0.0) return std::asinh(a);
  const double ra = std::sqrt(1.0 + a * a);
  const double rb = std::sqrt(1.0 + b * b);
  return std::asinh(a_minus_b * (a + b) / (a * rb + b * ra));
}

// f(s) = asinh(s) − s/sqrt(1 + s²) = ∫_0^s t²(1 + t²)^(−3/2) dt (s ≥ 0), by its series below
// 0.1 (the direct form cancels there).
double AsinhMinusSine(double s) {
  if (s < 0.1) {
    // Σ c_n s^(2n+3)/(2n+3), c_n the binomial coefficients of (1 + t²)^(−3/2).
    const double s2 = s * s;
    double term = s * s2;  // s^(2n+3)
    double c = 1.0;
    double sum = 0.0;
    for (int n = 0; n < 10; ++n) {
      sum += c * term / (2 * n + 3);
      c *= -(1.5 + n) / (n + 1.0);
      term *= s2;
    }
    return sum;
  }
  return std::asinh(s) - s / std::sqrt(1.0 + s * s);
}

// The strain of the line as a function of its tension, ε(T) = law.StrainAt(T) (tension-only),
// with the integrals the catenary needs. Laws whose ε(T) is piecewise linear (tables, power law
// b = 1) are integrated in closed form; the power law with b ≠ 1 by quadrature.
class StrainOfTension {
 public:
  // False when ε(T) jumps at a positive tension (a flat table segment there).
  bool Init(const MaterialLaw& law) {
    count_ = 0;
    if (law.kind() == MaterialLaw::Kind::kPowerLaw && law.b() != 1.0) {
      power_ = true;
      a_ = law.a();
      p_ = 1.0 / law.b();
      return true;
    }
    power_ = false;
    if (law.kind() == MaterialLaw::Kind::kPowerLaw) {
      AddRaw(0.0, 0.0, 1.0 / law.a());
    } else if (law.point_count() == 1) {
      AddRaw(0.0, 0.0, law.point(0).strain / law.point(0).tension);
    } else {
      // Raw inverse of the table: segment k covers (T_k, T_{k+1}], the end segments extend.
      const int n = law.point_count();
      for (int k = 0; k + 1 < n; ++k) {
        const TablePoint& lo = law.point(k);
        const TablePoint& hi = law.point(k + 1);
        const bool last = k + 2 == n;
        if (!last && !(hi.tension > 0.0)) continue;  // wholly at T ≤ 0
        if (hi.tension == lo.tension) {
          if (hi.strain > 0.0 && hi.tension > 0.0) return false;  // jump in ε(T) at T > 0
          continue;
        }
        const double beta = (hi.strain - lo.strain) / (hi.tension - lo.tension);
        const double alpha = lo.strain - beta * lo.tension;
        AddRaw(count_ == 0 ? 0.0 : std::max(0.0, lo.tension), alpha, beta);
      }
    }
    // Clamp at ε = 0 (tension-only: never a negative strain), splitting at the zero crossing.
    std::array<Piece, kMaxPieces> clamped{};
    int m = 0;
    for (int i = 0; i < count_; ++i) {
      const Piece& q = pieces_[i];
      const double t_hi = i + 1 < count_ ? pieces_[i + 1].t_lo : kInf;
      const double e_lo = q.alpha + q.beta * q.t_lo;
      const double e_hi = t_hi == kInf ? (q.beta > 0.0 ? kInf : q.alpha) : q.alpha + q.beta * t_hi;
      if (e_lo >= 0.0) {
        clamped[m++] = q;
      } else if (e_hi <= 0.0) {
        clamped[m++] = Piece{q.t_lo, 0.0, 0.0, 0.0};
      } else {
        const double t_zero = -q.alpha / q.beta;
        clamped[m++] = Piece{q.t_lo, 0.0, 0.0, 0.0};
        clamped[m++] = Piece{t_zero, q.alpha, q.beta, 0.0};
      }
    }
    // Merge runs of zero pieces, then accumulate E1 at each piece start.
    count_ = 0;
    for (int i = 0; i < m; ++i) {
      if (count_ > 0 && clamped[i].alpha == pieces_[count_ - 1].alpha &&
          clamped[i].beta == pieces_[count_ - 1].beta) {
        continue;
      }
      pieces_[count_++] = clamped[i];
    }
    double e1 = 0.0;
    for (int i = 0; i < count_; ++i) {
      pieces_[i].e1_lo = e1;
      if (i + 1 < count_) e1 += PieceIntegral(pieces_[i], pieces_[i].t_lo, pieces_[i + 1].t_lo);
    }
    return true;
  }

  // ε(T), T ≥ 0.
  double Strain(double t) const {
    if (power_) return std::pow(t / a_, p_);
    const Piece& q = pieces_[Find(t)];
    return q.alpha + q.beta * t;
  }
  // dε/dT (the piece above a breakpoint), T > 0.
  double StrainSlope(double t) const {
    if (power_) return p_ * std::pow(t / a_, p_) / t;
    return pieces_[Find(t)].beta;
  }
  // E1(T) = ∫_0^T ε dt.
  double E1(double t) const {
    if (power_) return a_ / (p_ + 1.0) * std::pow(t / a_, p_ + 1.0);
    const Piece& q = pieces_[Find(t)];
    return q.e1_lo + PieceIntegral(q, q.t_lo, t);
  }
  // E1(t2) − E1(t1) = ∫_{t1}^{t2} ε dt, 0 ≤ t1 ≤ t2, with dt = t2 − t1 given accurately (a taut
  // line has t2 − t1 ≪ t2: the plain difference of E1 would cancel).
  double E1Difference(double t1, double t2, double dt) const {
    if (power_) {
      if (dt < 0.5 * t2) {
        return PanelGauss([&](double t) { return Strain(t); }, t1, dt, 0.5 * dt);
      }
      return E1(t2) - E1(t1);
    }
    const int i1 = Find(t1);
    const int i2 = Find(t2);
    if (i1 == i2) {
      const Piece& q = pieces_[i1];
      return q.alpha * dt + 0.5 * q.beta * dt * (t1 + t2);
    }
    return PieceIntegral(pieces_[i1], t1, pieces_[i1 + 1].t_lo) +
           (pieces_[i2].e1_lo - pieces_[i1 + 1].e1_lo) +
           PieceIntegral(pieces_[i2], pieces_[i2].t_lo, t2);
  }

  // Q = ∫_{v1}^{v2} ε(T)/T dV with T = sqrt(H² + V²), H > 0, 0 ≤ v1 ≤ v2, dv = v2 − v1 given
  // accurately, and its derivative with respect to H at fixed limits, *q_h.
  double Q(double h, double v1, double v2, double dv, double* q_h) const {
    if (power_) {
      // V = H sinh u: ∫ ε(H cosh u) du. dε/dT = p ε/T gives ∂Q/∂H = p Q/H − [ε V/T]/H.
      const double u1 = std::asinh(v1 / h);
      const double du = AsinhDifference(v2 / h, v1 / h, dv / h);
      const double q = PanelGauss([&](double u) { return std::pow(h * std::cosh(u) / a_, p_); }, u1,
                                  du, std::min(1.0, 1.0 / p_));
      const double t1 = std::hypot(h, v1);
      const double t2 = std::hypot(h, v2);
      *q_h = (p_ * q - (Strain(t2) * v2 / t2 - Strain(t1) * v1 / t1)) / h;
      return q;
    }
    // Piece i (ε = α + βT): ∫ α/T + β dV = α·asinh(V/H) + β·V; ∂/∂H: −(α/H)·V/T. The piece
    // boundaries move with H but ε is continuous, so their terms cancel.
    double q = 0.0;
    double dq = 0.0;
    const double t1 = std::hypot(h, v1);
    const double t2 = std::hypot(h, v2);
    for (int i = Find(t1); i < count_; ++i) {
      const Piece& p = pieces_[i];
      const double t_hi = i + 1 < count_ ? pieces_[i + 1].t_lo : kInf;
      const double a = std::max(v1, VAt(h, p.t_lo));
      const double b = std::min(v2, VAt(h, t_hi));
      if (b > a) {
        const double width = a == v1 && b == v2 ? dv : b - a;
        q += p.alpha * AsinhDifference(b / h, a / h, width / h) + p.beta * width;
        dq -= p.alpha / h * (b / std::hypot(h, b) - a / std::hypot(h, a));
      }
      if (t_hi >= t2) break;
    }
    *q_h = dq;
    return q;
  }
  // Q at H = 0: ∫_{v1}^{v2} ε(V)/V dV, 0 < v1 ≤ v2, dv = v2 − v1.
  double Q0(double v1, double v2, double dv) const {
    if (power_) return (Strain(v2) - Strain(v1)) / p_;
    double q = 0.0;
    for (int i = Find(v1); i < count_; ++i) {
      const Piece& p = pieces_[i];
      const double t_hi = i + 1 < count_ ? pieces_[i + 1].t_lo : kInf;
      const double a = std::max(v1, p.t_lo);
      const double b = std::min(v2, t_hi);
      if (b > a) {
        const double width = a == v1 && b == v2 ? dv : b - a;
        q += p.alpha * std::log1p(width / a) + p.beta * width;
      }
      if (t_hi >= v2) break;
    }
    return q;
  }
  // R = ∫_{v1}^{v2} ε(T) dV, T = sqrt(H² + V²), H ≥ 0 (the stretch of the suspended part, ×w).
  double R(double h, double v1, double v2) const {
    if (power_) {
      if (h == 0.0) return E1(v2) - E1(v1);
      const double u1 = std::asinh(v1 / h);
      const double u2 = std::asinh(v2 / h);
      return PanelGauss(
          [&](double u) {
            const double c = std::cosh(u);
            return std::pow(h * c / a_, p_) * h * c;
          },
          u1, u2 - u1, std::min(1.0, 1.0 / (p_ + 1.0)));
    }
    // ∫ α + β·sqrt(H² + V²) dV = α·V + (β/2)(V·T + H²·asinh(V/H)).
    const auto prim = [h](double v) {
      return 0.5 * (v * std::hypot(h, v) + (h > 0.0 ? h * h * std::asinh(v / h) : 0.0));
    };
    double r = 0.0;
    const double t1 = std::hypot(h, v1);
    const double t2 = std::hypot(h, v2);
    for (int i = Find(t1); i < count_; ++i) {
      const Piece& p = pieces_[i];
      const double t_hi = i + 1 < count_ ? pieces_[i + 1].t_lo : kInf;
      const double a = std::max(v1, VAt(h, p.t_lo));
      const double b = std::min(v2, VAt(h, t_hi));
      if (b > a) r += p.alpha * (b - a) + p.beta * (prim(b) - prim(a));
      if (t_hi >= t2) break;
    }
    return r;
  }

 private:
  struct Piece {
    double t_lo;   // the piece covers [t_lo, next t_lo)
    double alpha;  // ε = α + β T
    double beta;
    double e1_lo;  // E1(t_lo)
  };
  static constexpr int kMaxPieces = 2 * kMaxMaterialTablePoints + 4;

  void AddRaw(double t_lo, double alpha, double beta) {
    pieces_[count_++] = Piece{t_lo, alpha, beta, 0.0};
  }
  static double PieceIntegral(const Piece& q, double t1, double t2) {
    return q.alpha * (t2 - t1) + 0.5 * q.beta * (t2 - t1) * (t2 + t1);
  }
  // The V at which the tension is t: sqrt(t² − H²), 0 below H.
  static double VAt(double h, double t) {
    if (t == kInf) return kInf;
    return t > h ? std::sqrt((t - h) * (t + h)) : 0.0;
  }
  int Find(double t) const {
    int i = 0;
    while (i + 1 < count_ && t >= pieces_[i + 1].t_lo) ++i;
    return i;
  }

  bool power_ = false;
  double a_ = 1.0;
  double p_ = 1.0;
  int count_ = 0;
  std::array<Piece, kMaxPieces> pieces_{};
};

// The end-point offsets (X, Z) of the top relative to the bottom node for (H, V) at the top,
// and the flexibility ∂(X, Z)/∂(H, V). H > 0, V > 0.
struct Offsets {
  double x = 0.0;
  double z = 0.0;
  double x_h = 0.0;
  double x_v = 0.0;  // = z_h (symmetric)
  double z_v = 0.0;
  double va = 0.0;  // vertical tension at the bottom node
  double ls = 0.0;  // suspended length
  double lb = 0.0;  // length on the bottom
};

Offsets Evaluate(const StrainOfTension& eps, double w, double l0, double h, double v) {
  Offsets o;
  o.va = std::max(v - w * l0, 0.0);
  o.ls = o.va > 0.0 ? l0 : v / w;
  o.lb = l0 - o.ls;
  const double va = o.va;
  // V − V_A, exactly w·l0 when suspended (not the rounded difference: a taut line has V_A ≈ V).
  const double dv = va > 0.0 ? w * l0 : v;
  const double tf = std::hypot(h, v);
  const double ta = std::hypot(h, va);
  const double ef = eps.Strain(tf);
  const double ea = eps.Strain(ta);
  const double eh = o.lb > 0.0 ? eps.Strain(h) : 0.0;
  double q_h = 0.0;
  const double q = eps.Q(h, va, v, dv, &q_h);
  const double sf = v / h;
  const double sa = va / h;
  // X = L_B(1 + ε(H)) + (H/w)[asinh(V/H) − asinh(V_A/H)] + (H/w)·Q
  // Z = (T_F − T_A)/w + (E1(T_F) − E1(T_A))/w
  const double dt = dv * (v + va) / (tf + ta);  // T_F − T_A
  o.x = o.lb * (1.0 + eh) + h / w * (AsinhDifference(sf, sa, dv / h) + q);
  o.z = (dt + eps.E1Difference(ta, tf, dt)) / w;
  const double lb_term = o.lb > 0.0 ? o.lb * eps.StrainSlope(h) : 0.0;
  o.x_h = lb_term + (AsinhMinusSine(sf) - AsinhMinusSine(sa) + q + h * q_h) / w;
  o.x_v = h / w * ((1.0 + ef) / tf - (1.0 + ea) / ta);
  o.z_v = ((1.0 + ef) * v / tf - (1.0 + ea) * va / ta) / w;
  return o;
}

// Solves g(v) = target for an increasing g on [lo, ∞) (g(lo) ≤ target) by Newton's method
// safeguarded with bisection. `g` returns the value and sets the derivative.
template <typename G>
double SolveIncreasing(const G& g, double lo, double guess, double target, double tol) {
  double a = lo;
  double b = kInf;
  double v = std::max(guess, lo);
  for (int it = 0; it < 200; ++it) {
    double dg = 0.0;
    const double r = g(v, &dg) - target;
    if (std::abs(r) <= tol) return v;
    if (r < 0.0)
      a = v;
    else
      b = v;
    double next = dg > 0.0 ? v - r / dg : kInf;
    if (!(next > a && next < b)) next = b == kInf ? std::max(2.0 * v, v + 1.0) : 0.5 * (a + b);
    if (next == v) return v;
    v = next;
  }
  return v;
}

// The element's geometry, from the bottom node to the top node (the higher one).
struct CatenaryGeometry {
  double x = 0.0;      // X, the horizontal distance
  double z = 0.0;      // Z, the height of the top above the bottom
  double scale = 0.0;  // max(l0, chord): the length scale of the tolerances
  Eigen::Vector3d e_h = Eigen::Vector3d::Zero();  // the horizontal unit towards the top
};

// Sets the top node and the distances of `r`. False (status set) when the top is not
// above the bottom.
bool CatenaryGeometryOf(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                        const Eigen::Vector3d& up, double l0, CatenaryResponse* r,
                        CatenaryGeometry* g) {
  // Geometry: the top is the higher node; d = x_top − x_bottom.
  const double height1 = x1.dot(up);
  const double height2 = x2.dot(up);
  r->top_node = height2 >= height1 ? 1 : 0;
  const Eigen::Vector3d& x_top = r->top_node == 1 ? x2 : x1;
  const Eigen::Vector3d& x_bottom = r->top_node == 1 ? x1 : x2;
  const Eigen::Vector3d d = x_top - x_bottom;
  const double z = d.dot(up);
  const Eigen::Vector3d dh = d - z * up;
  const double x = dh.norm();
  r->horizontal_distance = x;
  r->vertical_distance = z;
  r->line.length = d.norm();
  if (r->line.length > 0.0) r->line.direction = (x2 - x1) / r->line.length;
  g->x = x;
  g->z = z;
  g->scale = std::max(l0, r->line.length);
  if (!(z > 1e-12 * std::max(l0, x))) {
    r->status = CatenaryStatus::kTopOnBottom;
    return false;
  }
  // e_h, the horizontal unit from the bottom node towards the top node (any horizontal unit
  // when they are vertically aligned).
  if (x > 0.0) {
    g->e_h = dh / x;
  } else {
    const Eigen::Vector3d trial =
        std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    g->e_h = (trial - trial.dot(up) * up).normalized();
  }
  return true;
}

// Solution: H, V at the top, V_A at the bottom, suspended length, and the in-plane stiffness
// ∂(H, V)/∂(X, Z) (hx, hz = vx, vz); k_out the out-of-plane stiffness H/X.
struct CatenarySolution {
  double h = 0.0, v = 0.0, va = 0.0, ls = 0.0;
  double hx = 0.0, hz = 0.0, vz = 0.0, k_out = 0.0;
  double length = 0.0;
  // Gradient of the suspended weight w·L_s with respect to d, for the exact Jacobian.
  Eigen::Vector3d grad_weight = Eigen::Vector3d::Zero();
};

// The line hanging with H = 0: slack on the bottom, or vertical and clear of it. False when
// neither applies (the 2-D catenary is solved instead).
bool SolveHangingCatenary(const StrainOfTension& eps, double w, double l0,
                          const CatenaryGeometry& g, const Eigen::Vector3d& up, CatenaryResponse* r,
                          CatenarySolution* s) {
  const double x = g.x;
  const double z = g.z;
  // The line hanging straight down from the top (H = 0) reaches the seabed when Z is below
  // Z_max0 = l0 + E1(w l0)/w; it then hangs with V0: (V0 + E1(V0))/w = Z.
  const double z_max0 = l0 + eps.E1(w * l0) / w;
  const double vertical_x = 1e-9 * g.scale;
  if (z < z_max0) {
    const double v0 = SolveIncreasing(
        [&](double vv, double* dg) {
          *dg = (1.0 + eps.Strain(vv)) / w;
          return (vv + eps.E1(vv)) / w;
        },
        0.0, std::min(w * z, w * l0), z, 1e-15 * z);
    const double slack_length = l0 - v0 / w;
    if (!(x <= slack_length)) return false;
    // Slack: H = 0, the top carries the hanging part, the rest lies slack on the bottom.
    r->regime = CatenaryRegime::kSlack;
    s->h = 0.0;
    s->v = v0;
    s->va = 0.0;
    s->ls = v0 / w;
    s->vz = w / (1.0 + eps.Strain(v0));
    s->grad_weight = s->vz * up;
    s->length = slack_length + z;
    return true;
  }
  if (!(x <= vertical_x)) return false;
  // Vertical and clear of the bottom: Z = l0 + (E1(V) − E1(V − w l0))/w.
  r->regime = CatenaryRegime::kVertical;
  const double wl = w * l0;
  s->v = SolveIncreasing(
      [&](double vv, double* dg) {
        *dg = (eps.Strain(vv) - eps.Strain(vv - wl)) / w;
        return l0 + eps.E1Difference(vv - wl, vv, wl) / w;
      },
      wl, wl, z, 1e-15 * z);
  const double v = s->v;
  const double va = v - wl;
  s->va = va;
  s->ls = l0;
  const double dz = (eps.Strain(v) - eps.Strain(va)) / w;
  s->vz = dz > 0.0 ? 1.0 / dz : 0.0;
  // Lateral (pendulum) stiffness: X/H → (ln(V/V_A) + Q0)/w as H → 0.
  const double flex = va > 0.0 ? (std::log1p(wl / va) + eps.Q0(va, v, wl)) / w : kInf;
  s->hx = flex > 0.0 && std::isfinite(flex) ? 1.0 / flex : 0.0;
  s->k_out = s->hx;
  s->h = s->hx * x;
  s->length = z;
  return true;
}

// The start of the 2-D catenary's Newton iteration: (H, V) from the taut straight chord or
// the inextensible estimate.
void CatenaryEstimate(const StrainOfTension& eps, const MaterialLaw& law, double w, double l0,
                      double x, double z, double chord, double* h_guess, double* v_guess) {
  const double stretched = l0 * (1.0 + eps.Strain(0.0));
  if (stretched < chord) {
    // Taut: the tension of a straight element of the chord, plus half the weight at the top.
    const double t = law.Tension(chord / l0 - 1.0);
    *h_guess = t * x / chord;
    *v_guess = t * z / chord + 0.5 * w * l0;
    if (!(*h_guess > 0.0)) *h_guess = w * l0;
  } else {
    // Inextensible estimate (Peyrot and Goulois): λ from l0² − Z² ≈ X²(1 + λ²/3).
    const double ratio = (l0 * l0 - z * z) / (x * x) - 1.0;
    const double lambda = ratio > 0.0 ? std::sqrt(3.0 * ratio) : 0.2;
    *h_guess = std::max(std::abs(0.5 * w * x / lambda), 1e-12 * w * l0);
    *v_guess = 0.5 * w * (z / std::tanh(lambda) + l0);
  }
  if (!(*v_guess > 0.0)) *v_guess = 0.5 * w * l0;
}

// The offset error of `o` against the element's (X, Z).
inline double OffsetError(const Offsets& o, double x, double z) {
  return std::max(std::abs(o.x - x), std::abs(o.z - z));
}

// The state of the Newton iteration on (H, V).
struct CatenaryIterate {
  double h = 0.0;
  double v = 0.0;
  Offsets o;
  double err = 0.0;
  int iterations = 0;
};

// Newton's method on (H, V) from `it`, safeguarded (H, V stay positive; the step is halved
// until the offset error decreases). True when converged.
bool CatenaryNewton(const StrainOfTension& eps, double w, double l0, double x, double z, double tol,
                    int max_iterations, CatenaryIterate* it) {
  double& h = it->h;
  double& v = it->v;
  Offsets& o = it->o;
  double& err = it->err;
  while (!(err <= tol) && it->iterations < max_iterations) {
    ++it->iterations;
    const double det = o.x_h * o.z_v - o.x_v * o.x_v;
    if (!(det > 0.0) || !std::isfinite(det)) return false;
    const double rx = o.x - x;
    const double rz = o.z - z;
    const double dh_step = -(o.z_v * rx - o.x_v * rz) / det;
    const double dv_step = -(o.x_h * rz - o.x_v * rx) / det;
    double t = 1.0;
    if (h + dh_step < 0.1 * h) t = std::min(t, 0.9 * h / -dh_step);
    if (v + dv_step < 0.1 * v) t = std::min(t, 0.9 * v / -dv_step);
    bool accepted = false;
    for (int halving = 0; halving < 40 && !accepted; ++halving, t *= 0.5) {
      const double h_new = h + t * dh_step;
      const double v_new = v + t * dv_step;
      const Offsets trial = Evaluate(eps, w, l0, h_new, v_new);
      const double err_new = OffsetError(trial, x, z);
      if (err_new < err || err_new <= tol) {
        h = h_new;
        v = v_new;
        o = trial;
        err = err_new;
        accepted = true;
      }
    }
    if (!accepted) return false;
  }
  return err <= tol && std::isfinite(h) && std::isfinite(v);
}

// The 2-D elastic catenary: Newton on (H, V) from the estimate or the options' warm start.
// False (status set) when it does not converge.
bool SolveElasticCatenary(const StrainOfTension& eps, const MaterialLaw& law, double w, double l0,
                          const CatenaryGeometry& g, const Eigen::Vector3d& up,
                          const CatenaryOptions& options, CatenaryResponse* r,
                          CatenarySolution* s) {
  const double x = g.x;
  const double z = g.z;
  const double tol = options.relative_tolerance * g.scale;
  double h_guess = 0.0, v_guess = 0.0;
  CatenaryEstimate(eps, law, w, l0, x, z, r->line.length, &h_guess, &v_guess);
  CatenaryIterate it;
  it.o = Evaluate(eps, w, l0, h_guess, v_guess);
  it.err = OffsetError(it.o, x, z);
  it.h = h_guess;
  it.v = v_guess;
  // The warm start, when given and better than the estimate.
  bool warm = false;
  if (options.start_horizontal_tension > 0.0 && options.start_vertical_tension > 0.0 &&
      std::isfinite(options.start_horizontal_tension) &&
      std::isfinite(options.start_vertical_tension)) {
    const Offsets ow =
        Evaluate(eps, w, l0, options.start_horizontal_tension, options.start_vertical_tension);
    const double err_w = OffsetError(ow, x, z);
    if (err_w < it.err) {
      warm = true;
      it.o = ow;
      it.err = err_w;
      it.h = options.start_horizontal_tension;
      it.v = options.start_vertical_tension;
    }
  }
  bool converged = CatenaryNewton(eps, w, l0, x, z, tol, options.max_iterations, &it);
  if (!converged && warm) {
    // A misleading warm start: start again from the estimate.
    it.h = h_guess;
    it.v = v_guess;
    it.o = Evaluate(eps, w, l0, it.h, it.v);
    it.err = OffsetError(it.o, x, z);
    converged = CatenaryNewton(eps, w, l0, x, z, tol, options.max_iterations, &it);
  }
  r->iterations = it.iterations;
  if (!converged) {
    r->status = CatenaryStatus::kNoConvergence;
    return false;
  }
  const Offsets& o = it.o;
  const double h = it.h;
  r->regime = o.va > 0.0 ? CatenaryRegime::kSuspended : CatenaryRegime::kOnBottom;
  s->h = h;
  s->v = it.v;
  s->va = o.va;
  s->ls = o.ls;
  const double det = o.x_h * o.z_v - o.x_v * o.x_v;
  s->hx = o.z_v / det;
  s->hz = -o.x_v / det;
  s->vz = o.x_h / det;
  s->k_out = h / x;
  if (r->regime == CatenaryRegime::kOnBottom) s->grad_weight = s->hz * g.e_h + s->vz * up;  // ∇V
  s->length = l0 + o.lb * eps.Strain(h) + eps.R(h, s->va, s->v) / w;
  return true;
}

// The response from the solution: end forces, tensions, stiffness and the exact Jacobian.
// False (status set) when a value is not finite.
bool CatenaryOutputs(const CatenarySolution& s, double l0, const CatenaryGeometry& g,
                     const Eigen::Vector3d& up, CatenaryResponse* r) {
  const double h = s.h, v = s.v, va = s.va, hx = s.hx, hz = s.hz, vz = s.vz, k_out = s.k_out;
  const double length = s.length;
  // Outputs (a law giving non-finite values at these tensions is a failure, never a NaN).
  if (!std::isfinite(h) || !std::isfinite(v) || !std::isfinite(va) || !std::isfinite(hx) ||
      !std::isfinite(hz) || !std::isfinite(vz) || !std::isfinite(k_out) || !std::isfinite(length) ||
      !s.grad_weight.allFinite()) {
    r->status = CatenaryStatus::kNoConvergence;
    return false;
  }
  const Eigen::Vector3d& e_h = g.e_h;
  r->status = CatenaryStatus::kSolved;
  r->horizontal_tension = h;
  r->top_vertical_tension = v;
  r->bottom_vertical_tension = va;
  r->top_tension = std::hypot(h, v);
  const bool slack = r->regime == CatenaryRegime::kSlack;
  r->bottom_tension = slack ? 0.0 : std::hypot(h, va);
  r->suspended_length = s.ls;
  r->bottom_length = l0 - s.ls;
  const Eigen::Vector3d f_top = -h * e_h - v * up;
  const Eigen::Vector3d f_bottom = h * e_h + va * up;
  // k = −∂f_top/∂x_top.
  const Eigen::Matrix3d p_h = Eigen::Matrix3d::Identity() - up * up.transpose();
  const Eigen::Matrix3d ee = e_h * e_h.transpose();
  const Eigen::Matrix3d eu = e_h * up.transpose();
  Eigen::Matrix3d k =
      hx * ee + hz * (eu + eu.transpose()) + vz * up * up.transpose() + k_out * (p_h - ee);
  LineResponse& line = r->line;
  line.degenerate = false;
  line.slack = slack;
  line.length = length;
  line.strain = length / l0 - 1.0;
  line.tension = r->top_tension;
  line.axial_stiffness = 0.0;
  line.f1 = r->top_node == 0 ? f_top : f_bottom;
  line.f2 = r->top_node == 0 ? f_bottom : f_top;
  line.k = k;
  // Exact Jacobian: blocks (top, top) = k, (top, bottom) = −k, (bottom, top) = −k + up ∇(wL_s)ᵀ,
  // (bottom, bottom) = k − up ∇(wL_s)ᵀ.
  const Eigen::Matrix3d c = up * s.grad_weight.transpose();
  const int t = 3 * r->top_node;
  const int b = 3 - t;
  r->element_jacobian.block<3, 3>(t, t) = k;
  r->element_jacobian.block<3, 3>(t, b) = -k;
  r->element_jacobian.block<3, 3>(b, t) = -k + c;
  r->element_jacobian.block<3, 3>(b, b) = k - c;
  return true;
}

}  // namespace

bool CatenaryOptions::IsValid(std::string* why) const {
  if (!(relative_tolerance > 0.0) || !std::isfinite(relative_tolerance)) {
    if (why != nullptr)
      *why = "relative_tolerance must be positive, found " + common::FormatG(relative_tolerance);
    return false;
  }
  if (max_iterations < 1) {
    if (why != nullptr)
      *why = "max_iterations must be at least 1, found " + std::to_string(max_iterations);
    return false;
  }
  return true;
}

CatenaryResponse CatenaryElement(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                                 double unstretched_length, double weight_per_length,
                                 const MaterialLaw& law, const Eigen::Vector3d& up,
                                 const CatenaryOptions& options) {
  CatenaryResponse r;
  r.line.degenerate = true;
  const double l0 = unstretched_length;
  const double w = weight_per_length;
  if (!x1.allFinite() || !x2.allFinite() || !up.allFinite() || !std::isfinite(l0) ||
      !std::isfinite(w) || !(l0 > 0.0) || std::abs(up.norm() - 1.0) > 1e-9 ||
      !options.IsValid(nullptr)) {
    r.status = CatenaryStatus::kInvalidInput;
    return r;
  }
  if (!(w > 0.0)) {
    r.status = CatenaryStatus::kNotHeavy;
    return r;
  }
  StrainOfTension eps;
  if (!eps.Init(law)) {
    r.status = CatenaryStatus::kInvalidInput;
    return r;
  }
  CatenaryGeometry g;
  if (!CatenaryGeometryOf(x1, x2, up, l0, &r, &g)) return r;
  CatenarySolution s;
  if (!SolveHangingCatenary(eps, w, l0, g, up, &r, &s) &&
      !SolveElasticCatenary(eps, law, w, l0, g, up, options, &r, &s)) {
    return r;
  }
  CatenaryOutputs(s, l0, g, up, &r);
  return r;
}

std::string CatenaryMessage(CatenaryStatus status, int element) {
  const std::string prefix = "CATENARY ELEMENT " + std::to_string(element) + " FAILED: ";
  switch (status) {
    case CatenaryStatus::kSolved:
      return "";
    case CatenaryStatus::kTopOnBottom:
      return prefix + "THE TOP NODE IS ON THE BOTTOM";
    case CatenaryStatus::kNotHeavy:
      return prefix + "THE LINE HAS NO POSITIVE WEIGHT IN ITS MEDIUM";
    case CatenaryStatus::kInvalidInput:
      return prefix + "INVALID INPUT (UNSTRETCHED LENGTH, POSITIONS OR TENSION-STRAIN TABLE)";
    case CatenaryStatus::kNoConvergence:
      return prefix + "THE CATENARY EQUATIONS DID NOT CONVERGE";
  }
  return prefix;
}

}  // namespace seadyn::physics
