#pragma once
/// \file
/// Reference solution (test only, independent of the code under test): the steady towed
/// cable — a uniform elastic cable held at its upper end (the tow point) in a uniform current,
/// with a towed spherical body at its lower end — from the continuous cable equations,
/// integrated with the classical fourth-order Runge–Kutta method at a fine fixed step.
///
/// Plane coordinates: x horizontal along the current U (the fluid velocity relative to the
/// cable and body; towing at speed U in still water is the same problem), z up. p is the
/// unstretched arc length from the body (p = 0) to the tow point (p = S). F(p) = T·τ is the
/// tension vector, τ the unit tangent towards the tow point. A cable piece is in equilibrium
/// under F at its ends and the distributed load f per unit unstretched length:
///   dF/dp = −f(τ, T),   dr/dp = (1 + T/EA)·τ,   τ = F/|F|,  T = |F|,
///   f = (0, −w) + (1 + T/EA)·½ρd·[C_N(Re_n)·|V_n|·V_n + C_T(Re_t)·|V_t|·V_t],
///   V_t = (V·τ)·τ, V_n = V − V_t, Re_n = |V_n|·d/ν, Re_t = |V_t|·d/ν  (V = (U, 0)),
/// i.e. the drag per unit stretched length of doc/readings.md, the weight w per unit unstretched
/// length (in the fluid). In tangent/angle form (τ = (−cos φ, sin φ), φ the angle below the
/// horizontal seen from the tow point) these are the classical towed-cable equations
///   dT/dp = −f·τ,   T·dφ/dp = ±f·ν̂ (the normal component);
/// the vector form is used because it has no singularity at any angle.
/// At the body (p = 0) the cable holds the body against its weight and drag:
///   F(0) = −(body weight vector + ½ρ·C_D(Re_b)·(πD²/4)·|V|·V),  Re_b = |V|·D/ν.
///
/// Drag coefficients are functions given by the caller; AppendixCCable, AppendixCSphere and
/// Table85Cable below are this file's own transcriptions of User's Manual appendix C (with
/// the reading (doc/readings.md) of the garbled sphere branch) and of table 8-5's DRAGCO.

#include <array>
#include <cmath>
#include <functional>
#include <vector>

namespace seadyn::reference {

/// (C_N, C_T) of a cable from its normal and tangential Reynolds numbers.
using CableDrag = std::function<std::array<double, 2>(double re_n, double re_t)>;
/// C_D of a sphere from its Reynolds number.
using SphereDrag = std::function<double(double re)>;

/// Appendix C, equations C-5 and C-6 (cylinders and cable elements).
inline std::array<double, 2> AppendixCCable(double re_n, double re_t) {
  double cn = 0.0, ct = 0.0;
  if (re_n <= 0.1) {
    cn = 0.0;
  } else if (re_n <= 400.0) {
    cn = 0.45 + 5.93 / std::pow(re_n, 0.33);
  } else if (re_n <= 1e5) {
    cn = 1.27;
  } else {
    cn = 0.3;
  }
  if (re_t <= 0.1) {
    ct = 0.0;
  } else if (re_t <= 100.55) {
    ct = 1.88 / std::pow(re_t, 0.74);
  } else {
    ct = 0.062;
  }
  return {cn, ct};
}

/// Appendix C, equation C-2 (spheres); the second branch read as 0.044 + 13.46/√Re
/// (doc/readings.md).
inline double AppendixCSphere(double re) {
  if (re <= 0.1) return 0.0;
  if (re <= 1000.0) return 0.044 + 13.46 / std::sqrt(re);
  if (re <= 1e5) return 0.47;
  return 0.12;
}

/// Table 8-5's DRAGCO for the cable (ITYPE 3): C_N = 1.5 + 4/√Re_n, C_T = ct_factor·C_N for
/// Re_n ≥ 100, both 0 below. Table 8-5 prints CT = 0.02·CN; the text of 8.1 says 0.2·C_N.
inline std::array<double, 2> Table85Cable(double re_n, double ct_factor) {
  if (re_n < 100.0) return {0.0, 0.0};
  const double cn = 1.5 + 4.0 / std::sqrt(re_n);
  return {cn, ct_factor * cn};
}

struct TowedCableProblem {
  double length = 0.0;         ///< S, unstretched (L)
  double weight = 0.0;         ///< w, per unit unstretched length in the fluid (F/L); > 0 sinks
  double ea = 0.0;             ///< EA (F); +infinity for an inextensible cable
  double diameter = 0.0;       ///< d, the drag diameter (L)
  double density = 0.0;        ///< ρ = γ/g (F T² L⁻⁴)
  double viscosity = 0.0;      ///< ν (L² T⁻¹)
  double current = 0.0;        ///< U (L/T), along +x
  double body_weight = 0.0;    ///< in the fluid (F); > 0 sinks
  double body_diameter = 0.0;  ///< D (L)
  CableDrag cable_drag = AppendixCCable;
  SphereDrag body_drag = AppendixCSphere;
};

struct TowedCableSolution {
  /// Stations p_k = k·S/n_stations, k = 0..n_stations (0 the body): positions relative to the
  /// body (x, z) and tensions (SolveTowedCable: the n_stations + 1 station tensions;
  /// SolveDiscreteTowedCable: the N element tensions, element 0 at the body).
  std::vector<std::array<double, 2>> positions;
  std::vector<double> tensions;
  std::array<double, 2> tow_point{};        ///< position of the tow point relative to the body
  std::array<double, 2> tow_force{};        ///< F(S): the force the cable exerts on the tow point
                                            ///< is −F(S); the tow point holds it with +F(S)
  double body_tension = 0.0;                ///< T(0) (F)
  std::array<double, 2> body_drag_force{};  ///< drag on the body (F)
};

namespace detail {

/// dY/dp for Y = (Fx, Fz, x, z).
inline std::array<double, 4> TowedCableRate(const TowedCableProblem& q,
                                            const std::array<double, 4>& y) {
  const double t = std::hypot(y[0], y[1]);
  const double tx = y[0] / t, tz = y[1] / t;
  const double stretch = std::isfinite(q.ea) ? 1.0 + t / q.ea : 1.0;
  const double vt = q.current * tx;  // V·τ, V = (U, 0)
  const double vtx = vt * tx, vtz = vt * tz;
  const double vnx = q.current - vtx, vnz = -vtz;
  const double vn = std::hypot(vnx, vnz);
  const double avt = std::abs(vt);
  const std::array<double, 2> c =
      q.cable_drag(vn * q.diameter / q.viscosity, avt * q.diameter / q.viscosity);
  const double k = 0.5 * q.density * q.diameter * stretch;
  const double fx = k * (c[0] * vn * vnx + c[1] * avt * vtx);
  const double fz = k * (c[0] * vn * vnz + c[1] * avt * vtz) - q.weight;
  return {-fx, -fz, stretch * tx, stretch * tz};
}

}  // namespace detail

/// Integrates from the body to the tow point with RK4, `steps_per_station` steps between
/// consecutive output stations.
inline TowedCableSolution SolveTowedCable(const TowedCableProblem& q, int n_stations,
                                          int steps_per_station) {
  TowedCableSolution s;
  const double u = q.current;
  const double re_b = std::abs(u) * q.body_diameter / q.viscosity;
  const double area = M_PI * q.body_diameter * q.body_diameter / 4.0;
  const double drag_b = 0.5 * q.density * q.body_drag(re_b) * area * std::abs(u) * u;
  s.body_drag_force = {drag_b, 0.0};
  std::array<double, 4> y = {-drag_b, q.body_weight, 0.0, 0.0};
  s.body_tension = std::hypot(y[0], y[1]);
  s.positions.push_back({0.0, 0.0});
  s.tensions.push_back(s.body_tension);
  const int steps = n_stations * steps_per_station;
  const double h = q.length / steps;
  for (int i = 0; i < steps; ++i) {
    const auto add = [](const std::array<double, 4>& a, const std::array<double, 4>& b, double f) {
      return std::array<double, 4>{a[0] + f * b[0], a[1] + f * b[1], a[2] + f * b[2],
                                   a[3] + f * b[3]};
    };
    const std::array<double, 4> k1 = detail::TowedCableRate(q, y);
    const std::array<double, 4> k2 = detail::TowedCableRate(q, add(y, k1, 0.5 * h));
    const std::array<double, 4> k3 = detail::TowedCableRate(q, add(y, k2, 0.5 * h));
    const std::array<double, 4> k4 = detail::TowedCableRate(q, add(y, k3, h));
    for (int c = 0; c < 4; ++c) y[c] += h / 6.0 * (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c]);
    if ((i + 1) % steps_per_station == 0) {
      s.positions.push_back({y[2], y[3]});
      s.tensions.push_back(std::hypot(y[0], y[1]));
    }
  }
  s.tow_point = {y[2], y[3]};
  s.tow_force = {y[0], y[1]};
  return s;
}

/// The exact equilibrium of the discrete towed cable: N equal straight elements (l0 = S/N),
/// each with its weight w·l0 and its drag (the drag per unit stretched length above, from the
/// element's direction, times its stretched length l0·(1 + T/EA)) lumped half to each end
/// node; the body's weight and drag at node 0, the tow point node N fixed. No shooting is
/// needed: from the body, the tension vector of element j solves the node-j balance
///   t_j = t_{j−1} − ½E_{j−1}(t_{j−1}) − ½E_j(t_j)     (t_{−1} − ½E_{−1} := −body loads),
/// E(t) the element's total load, an implicit 2-vector equation solved by Newton's method
/// (finite-difference Jacobian) to round-off; then r_{j+1} = r_j + l0·(1 + T_j/EA)·t_j/T_j.
/// Returns the node positions relative to the body (node 0) and the element tensions.
inline TowedCableSolution SolveDiscreteTowedCable(const TowedCableProblem& q, int n) {
  TowedCableSolution s;
  const double l0 = q.length / n;
  const auto element_load = [&q, l0](const std::array<double, 2>& t) {
    const std::array<double, 4> rate = detail::TowedCableRate(q, {t[0], t[1], 0.0, 0.0});
    // rate = −f per unit unstretched length.
    return std::array<double, 2>{-rate[0] * l0, -rate[1] * l0};
  };
  const double u = q.current;
  const double re_b = std::abs(u) * q.body_diameter / q.viscosity;
  const double area = M_PI * q.body_diameter * q.body_diameter / 4.0;
  const double drag_b = 0.5 * q.density * q.body_drag(re_b) * area * std::abs(u) * u;
  s.body_drag_force = {drag_b, 0.0};
  // known = t_{j−1} − ½E_{j−1}(t_{j−1}); for j = 0 minus the body loads.
  std::array<double, 2> known = {-drag_b, q.body_weight};
  std::array<double, 2> t = known;
  std::array<double, 2> r = {0.0, 0.0};
  s.positions.push_back(r);
  for (int j = 0; j < n; ++j) {
    // Solve g(t) = t + ½E(t) − known = 0.
    const auto g = [&](const std::array<double, 2>& tt) {
      const std::array<double, 2> e = element_load(tt);
      return std::array<double, 2>{tt[0] + 0.5 * e[0] - known[0], tt[1] + 0.5 * e[1] - known[1]};
    };
    for (int it = 0; it < 100; ++it) {
      const std::array<double, 2> g0 = g(t);
      const double scale = std::hypot(t[0], t[1]);
      if (std::hypot(g0[0], g0[1]) <= 1e-14 * scale) break;
      const double eps = 1e-7 * scale;
      const std::array<double, 2> gx = g({t[0] + eps, t[1]});
      const std::array<double, 2> gz = g({t[0], t[1] + eps});
      const double j11 = (gx[0] - g0[0]) / eps, j21 = (gx[1] - g0[1]) / eps;
      const double j12 = (gz[0] - g0[0]) / eps, j22 = (gz[1] - g0[1]) / eps;
      const double det = j11 * j22 - j12 * j21;
      t[0] -= (j22 * g0[0] - j12 * g0[1]) / det;
      t[1] -= (-j21 * g0[0] + j11 * g0[1]) / det;
    }
    const double tension = std::hypot(t[0], t[1]);
    if (j == 0) s.body_tension = tension;
    s.tensions.push_back(tension);
    const double l = std::isfinite(q.ea) ? l0 * (1.0 + tension / q.ea) : l0;
    r = {r[0] + l * t[0] / tension, r[1] + l * t[1] / tension};
    s.positions.push_back(r);
    const std::array<double, 2> e = element_load(t);
    known = {t[0] - 0.5 * e[0], t[1] - 0.5 * e[1]};
  }
  s.tow_point = r;
  s.tow_force = known;  // what the tow point holds: t_{N−1} − ½E_{N−1}
  return s;
}

}  // namespace seadyn::reference
