// Issue 4: the damping features of DYN and SBUO against closed forms, through the deck path
// (deck read and built, DynamicOptions::FromSao, Stepper::Create and Step as SolveDynamic runs
// them):
//  - DALPHA/DBETA proportional damping (SOLU words 6/7, 7.1.14 note 3, [C] = α[M] + β[K]),
//  - Kelvin material damping (MATE word 11 CA1, 6.13 note 4),
//  - Reid-NOAA material damping (MATE words 11/12: CA1 in series with EA1, the Maxwell branch
//    in parallel with the law), the standard linear solid,
//  - HHT-α algorithmic damping (TIME words 6-8 ALPNEW, BETNEW, GAMNEW),
//  - SBUO (7.1.13): a buoy held at the surface limit follows its motion, and is released from
//    the motion and the limit when the line pulls it down (note 1; RELFAC, 6.10 note 3).
//
// The spring-mass: a body of weight W hangs in vacuum on one light element (EA, l0) from a fixed
// node; its node moves in Y only (X and Z fixed): a linear single-degree-of-freedom oscillator
// about its static equilibrium, m = W/g, k = EA/l0, ω = √(k/m), as long as the element stays
// taut (the static stretch is 5 times the start displacement).
//
// The measurement: the run's displacement samples u_n (uniform step h) of a damped linear
// oscillation satisfy u_(n+1) = p u_n + q u_(n−1) with λ = p/2 + i√(−q − p²/4) the step's
// eigenvalue; a least-squares fit of (p, q) over the run (after the start transient of the
// non-oscillating modes) gives λ, s = ln(λ)/h, the damping ratio ζ = −Re s/|s| (the
// logarithmic decrement per period is 2π ζ/√(1 − ζ²)) and the damped frequency Im s. These are
// compared with
//  (1) the exact eigenvalue of the integrator's own difference equations for the oscillator
//      (the amplification matrix, built below from α, β, γ, h and the Maxwell update the stepper
//      uses): agreement to the iteration tolerance, and
//  (2) the continuous closed form: agreement within the time discretisation error, O((ωh)²).

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "../sao_shims.h"
#include "dynamics_test_util.h"
#include "seadyn/physics/material_law.h"

namespace seadyn::solve {
namespace {

using Complex = std::complex<double>;
using dyntest::Join;
using dyntest::Load;

constexpr double kGrav = 9.81;      // m/s²
constexpr double kWeight = 1000.0;  // N → m = 101.94 kg
constexpr double kEA = 1e6;         // N
constexpr double kL0 = 10.0;        // m → k = 1e5 N/m, ω = 31.32 rad/s, period 0.2006 s
constexpr double kStart = 0.002;    // m below the equilibrium, at rest

double Omega() { return std::sqrt(kEA / kL0 / (kWeight / kGrav)); }
double Period() { return 2.0 * M_PI / Omega(); }

/// The spring-mass deck: node 1 fixed at the origin, node 2 (the body) kStart below its static
/// equilibrium, Y free only; the element's tension at that length given (ISIGO 0) so that
/// l0 = kL0. MATE words 11/12 = CA1/EA1 (0: none).
std::string SpringDeck(double ca1, double ea1, const std::string& dyn) {
  const double length = kL0 * (1.0 + kWeight / kEA) + kStart;
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "SPRING MASS;\nPROB\n2,1,-2,,,,%.17g\n"
                "MATE\n1,,0.01,0,1,W8,0,%.17g,1,%.17g,%.17g\n"
                "BODY\n1,,-%.17g,0.1\nBLOC\n1,2\n"
                "NODE\n1,,0,0,0,1,1,1\n2,,0,%.17g,0,1,0,1\n"
                "ELEM\n1,1,2,,1,,,0,%.17g\n",
                kGrav, kEA, ca1, ea1, kWeight, -length, kEA * (length / kL0 - 1.0));
  return std::string(buf) + dyn + "END\n";
}

/// A run of the spring-mass: the samples of node 2's displacement from its equilibrium.
struct SpringRun {
  bool ok = false;
  std::vector<double> t, u;
  double h = 0.0;   // the (uniform) step
  double m = 0.0;   // node 2's Y mass (F T²/L)
  double l0 = 0.0;  // the element's unstretched length
  DynamicOptions options;
};

SpringRun RunSpring(double ca1, double ea1, const std::string& dyn) {
  SpringRun out;
  auto c = Load(SpringDeck(ca1, ea1, dyn));
  if (!c->built) return out;
  out.options = DynamicOptionsOf(c->sao(0));
  model::State state = c->built->state;
  out.l0 = state.unstretched_lengths[0];
  const double y_eq = -out.l0 * (1.0 + kWeight / kEA);
  Summary failure;
  DynamicContext ctx;
  std::optional<Stepper> stepper =
      CreateStepper(c->model(), &c->sao(0), out.options, ctx, &state, &failure);
  EXPECT_TRUE(stepper.has_value()) << Join(failure.messages);
  if (!stepper) return out;
  out.m = stepper->mass().diagonal[4];
  out.t.push_back(state.time);
  out.u.push_back(state.positions[4] - y_eq);
  const double tmax = out.options.tmax;
  while (state.time < tmax - 1e-9) {
    const StepReport r = stepper->Step(&state, tmax - state.time);
    EXPECT_FALSE(r.failed()) << Join(r.messages);
    if (r.failed()) return out;
    EXPECT_EQ(r.reductions, 0);
    out.t.push_back(state.time);
    out.u.push_back(state.positions[4] - y_eq);
  }
  // Uniform steps (the last one may be shortened to land on TMAX: dropped).
  out.h = out.t[1] - out.t[0];
  if (out.t.size() > 2 &&
      std::abs((out.t.back() - out.t[out.t.size() - 2]) - out.h) > 1e-9 * out.h) {
    out.t.pop_back();
    out.u.pop_back();
  }
  for (std::size_t i = 1; i < out.t.size(); ++i) {
    EXPECT_NEAR(out.t[i] - out.t[i - 1], out.h, 1e-9 * out.h) << "step " << i;
  }
  out.ok = true;
  return out;
}

/// λ from the least-squares fit of u_(n+1) = p u_n + q u_(n−1), n ≥ `first` (see the file
/// comment). The imaginary part is positive.
Complex FitPole(const std::vector<double>& u, std::size_t first) {
  double a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;
  for (std::size_t n = std::max<std::size_t>(first, 1); n + 1 < u.size(); ++n) {
    a11 += u[n] * u[n];
    a12 += u[n] * u[n - 1];
    a22 += u[n - 1] * u[n - 1];
    b1 += u[n + 1] * u[n];
    b2 += u[n + 1] * u[n - 1];
  }
  const double det = a11 * a22 - a12 * a12;
  const double p = (b1 * a22 - b2 * a12) / det;
  const double q = (a11 * b2 - a12 * b1) / det;
  return Complex(0.5 * p, std::sqrt(std::max(0.0, -q - 0.25 * p * p)));
}

/// The linear oscillator m a + c v + k x + T = 0 with the Maxwell branch Ṫ + T/τ = k1 ẋ (τ ≤ 0:
/// none), integrated as the stepper does: Newmark (β, γ) with the HHT weighting (1 + α)F_(n+1) −
/// αF_n of all forces, and the Maxwell tension updated exactly for a constant strain rate over
/// the step, T_(n+1) = e^(−h/τ) T_n + k1 τ (1 − e^(−h/τ))/h · (x_(n+1) − x_n).
struct Oscillator {
  double m = 1.0, c = 0.0, k = 1.0;
  double k1 = 0.0, tau = 0.0;
  double alpha = 0.0, beta = 0.25, gamma = 0.5;
};

/// The amplification matrix G, y_(n+1) = G y_n, y = (x, v, a, T), for the step h.
Eigen::Matrix4d Amplification(const Oscillator& o, double h) {
  Eigen::Matrix4d a1 = Eigen::Matrix4d::Zero(), a0 = Eigen::Matrix4d::Zero();
  // x1 − βh² a1 = x0 + h v0 + (½ − β)h² a0
  a1(0, 0) = 1.0;
  a1(0, 2) = -o.beta * h * h;
  a0(0, 0) = 1.0;
  a0(0, 1) = h;
  a0(0, 2) = (0.5 - o.beta) * h * h;
  // v1 − γh a1 = v0 + (1 − γ)h a0
  a1(1, 1) = 1.0;
  a1(1, 2) = -o.gamma * h;
  a0(1, 1) = 1.0;
  a0(1, 2) = (1.0 - o.gamma) * h;
  // m a1 + (1 + α)(c v1 + k x1 + T1) = α(c v0 + k x0 + T0)
  const double w = 1.0 + o.alpha;
  a1(2, 0) = w * o.k;
  a1(2, 1) = w * o.c;
  a1(2, 2) = o.m;
  a1(2, 3) = w;
  a0(2, 0) = o.alpha * o.k;
  a0(2, 1) = o.alpha * o.c;
  a0(2, 3) = o.alpha;
  // T1 − g x1 = d T0 − g x0 (none: T1 = 0)
  a1(3, 3) = 1.0;
  if (o.tau > 0.0) {
    const double d = std::exp(-h / o.tau);
    const double g = o.k1 * o.tau * (1.0 - d) / h;
    a1(3, 0) = -g;
    a0(3, 3) = d;
    a0(3, 0) = -g;
  }
  return a1.partialPivLu().solve(a0);
}

/// The oscillatory eigenvalue of the amplification matrix (largest imaginary part), and its
/// spectral radius.
Complex DiscretePole(const Oscillator& o, double h, double* spectral_radius = nullptr) {
  Eigen::EigenSolver<Eigen::Matrix4d> es(Amplification(o, h));
  Complex best(0.0, 0.0);
  double rho = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Complex z = es.eigenvalues()[i];
    rho = std::max(rho, std::abs(z));
    if (z.imag() > best.imag()) best = z;
  }
  if (spectral_radius != nullptr) *spectral_radius = rho;
  return best;
}

/// The largest |u_n − û_n| / |u_0| over the run, û_n = (Gⁿ y_0)_x the integrator's own
/// difference equations from the start state (x = u_0, v = 0, a = −k u_0/m, T = 0).
double MaxDeviation(const Oscillator& o, const SpringRun& run) {
  const Eigen::Matrix4d g = Amplification(o, run.h);
  Eigen::Vector4d y(run.u[0], 0.0, -o.k * run.u[0] / o.m, 0.0);
  double worst = 0.0;
  for (std::size_t n = 1; n < run.u.size(); ++n) {
    y = g * y;
    worst = std::max(worst, std::abs(run.u[n] - y[0]));
  }
  return worst / std::abs(run.u[0]);
}

/// The continuous oscillatory root of m s³ + (m/τ) s² + (k + k1) s + k/τ = 0 (the standard
/// linear solid: (m s² + k)(s + 1/τ) + k1 s = 0), by Newton's method from the undamped root.
Complex StandardLinearSolidRoot(double m, double k, double k1, double tau) {
  Complex s(0.0, std::sqrt(k / m));
  for (int i = 0; i < 50; ++i) {
    const Complex p = ((m * s + m / tau) * s + (k + k1)) * s + k / tau;
    const Complex dp = (3.0 * m * s + 2.0 * m / tau) * s + (k + k1);
    s -= p / dp;
  }
  return s;
}

/// ζ = −Re s/|s| and ω_d = Im s of s = ln(λ)/h.
struct Modal {
  double zeta = 0.0, omega_d = 0.0;
};
Modal FromPole(Complex lambda, double h) {
  const Complex s = std::log(lambda) / h;
  return Modal{-s.real() / std::abs(s), s.imag()};
}
Modal FromRoot(Complex s) { return Modal{-s.real() / std::abs(s), s.imag()}; }

/// Runs the spring-mass with the given damping and checks the measured pole against the
/// integrator's exact discrete pole (to `discrete_tol`, relative; the history too) and the
/// continuous modal values (ζ and ω_d to (ωh)², relative, see kStepsPerPeriod). Returns the
/// measured values.
Modal CheckSpring(const char* name, double ca1, double ea1, const std::string& dyn, Oscillator o,
                  Modal exact, double discrete_tol, double skip_periods = 0.0) {
  const SpringRun run = RunSpring(ca1, ea1, dyn);
  if (!run.ok) return {};
  EXPECT_NEAR(run.m, kWeight / kGrav, 1e-12 * kWeight / kGrav);  // in vacuum: W/g, no added mass
  EXPECT_NEAR(run.l0, kL0, 1e-12 * kL0);
  o.m = run.m;
  o.alpha = run.options.method == DynamicMethod::kDim ? 0.0 : run.options.alpha;
  o.beta = run.options.beta;
  o.gamma = run.options.gamma;
  const std::size_t first = static_cast<std::size_t>(skip_periods * Period() / run.h);
  const double continuous_tol = (Omega() * run.h) * (Omega() * run.h);
  const Complex measured = FitPole(run.u, first);
  const Complex discrete = DiscretePole(o, run.h);
  const Modal mm = FromPole(measured, run.h), md = FromPole(discrete, run.h);
  std::printf(
      "%s: %zu steps of %.6g s (ωh %.4f), ζ measured %.7f, integrator %.7f, closed form %.7f "
      "(%+.3f %%); ω_d measured %.6f, closed form %.6f rad/s (%+.4f %%); log decrement %.6f\n",
      name, run.t.size() - 1, run.h, Omega() * run.h, mm.zeta, md.zeta, exact.zeta,
      100.0 * (mm.zeta / exact.zeta - 1.0), mm.omega_d, exact.omega_d,
      100.0 * (mm.omega_d / exact.omega_d - 1.0),
      2.0 * M_PI * mm.zeta / std::sqrt(1.0 - mm.zeta * mm.zeta));
  EXPECT_LT(std::abs(measured - discrete), discrete_tol * std::abs(discrete))
      << "measured " << measured << " integrator " << discrete;
  const double deviation = MaxDeviation(o, run);
  std::printf("%s: history vs the difference equations: max deviation %.3g of the start\n", name,
              deviation);
  EXPECT_LT(deviation, discrete_tol);
  EXPECT_NEAR(mm.zeta, exact.zeta, continuous_tol * exact.zeta);
  EXPECT_NEAR(mm.omega_d, exact.omega_d, continuous_tol * exact.omega_d);
  return mm;
}

Modal ViscousModal(double zeta) { return Modal{zeta, Omega() * std::sqrt(1.0 - zeta * zeta)}; }

// The tolerances against the continuous closed form. Trapezoidal Newmark (β = 1/4, γ = ½) is
// the trapezoidal rule on (x, v): its step eigenvalue is λ = (1 + sh/2)/(1 − sh/2), so the
// measured ln(λ)/h = 2 artanh(sh/2)/h = s + s³h²/12 + ..., which for small ζ shifts ζ by
// −(ωh)²/6 and ω_d by −(ωh)²/12 (relative); it has no numerical damping of its own (|λ| = 1
// for c = 0). At 100 steps per period ωh = 0.0628: −0.066 % and −0.033 %, as measured; the
// tolerance is (ωh)² = 0.39 %.
// DIM (β = 1/12, γ = ½, the manual's defaults) is run at 0.03 times its estimated step (TIME
// DT = −0.03, note 1; the estimate itself is ωh ≈ 2.2, near the method's stability bound √6,
// where the damping maps far from its continuous value), the same (ωh)² tolerance.
constexpr double kStepsPerPeriod = 100.0;

std::string NewmarkDyn(double periods, const std::string& solu_extra) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "DYN\nTIME,%.17g,%.17g\nSOLU,RFB,,1e-10,1e-10%s,W13,50\n",
                Period() / kStepsPerPeriod, periods * Period(), solu_extra.c_str());
  return buf;
}

constexpr double kZeta = 0.02;

TEST(DynamicsDamping, MassProportionalDalpha) {
  // ζ = DALPHA/(2ω): DALPHA = 2ζω.
  const double dalpha = 2.0 * kZeta * Omega();
  char extra[64];
  std::snprintf(extra, sizeof extra, ",%.17g", dalpha);
  Oscillator o;
  o.k = kEA / kL0;
  o.c = dalpha * kWeight / kGrav;
  CheckSpring("DALPHA", 0, 0, NewmarkDyn(20, extra), o, ViscousModal(kZeta), 1e-9);
}

TEST(DynamicsDamping, StiffnessProportionalDbeta) {
  // ζ = DBETA·ω/2: DBETA = 2ζ/ω.
  const double dbeta = 2.0 * kZeta / Omega();
  char extra[64];
  std::snprintf(extra, sizeof extra, ",,%.17g", dbeta);
  Oscillator o;
  o.k = kEA / kL0;
  o.c = dbeta * o.k;
  CheckSpring("DBETA", 0, 0, NewmarkDyn(20, extra), o, ViscousModal(kZeta), 1e-9);
}

TEST(DynamicsDamping, ProportionalDampingBothWords) {
  // ζ = DALPHA/(2ω) + DBETA·ω/2, half from each.
  const double dalpha = kZeta * Omega(), dbeta = kZeta / Omega();
  char extra[96];
  std::snprintf(extra, sizeof extra, ",%.17g,%.17g", dalpha, dbeta);
  Oscillator o;
  o.k = kEA / kL0;
  o.c = dalpha * kWeight / kGrav + dbeta * o.k;
  CheckSpring("DALPHA+DBETA", 0, 0, NewmarkDyn(20, extra), o, ViscousModal(kZeta), 1e-9);
}

TEST(DynamicsDamping, ProportionalDampingWithDim) {
  // The manual's DIM at its estimated step (DT 0), DERR tight: the corrector's fixed point is the
  // implicit Newmark solution (β = 1/12, γ = ½) to DERR.
  const double dalpha = kZeta * Omega(), dbeta = kZeta / Omega();
  char dyn[160];
  std::snprintf(dyn, sizeof dyn, "DYN\nTIME,-0.03,%.17g\nSOLU,DIM,,,1e-9,%.17g,%.17g\n",
                20.0 * Period(), dalpha, dbeta);
  Oscillator o;
  o.k = kEA / kL0;
  o.c = dalpha * kWeight / kGrav + dbeta * o.k;
  CheckSpring("DIM DALPHA+DBETA", 0, 0, dyn, o, ViscousModal(kZeta), 1e-7);
}

TEST(DynamicsDamping, KelvinDashpot) {
  // Kelvin (6.13 note 4): the dashpot CA1 (MATE word 11, F·T) in parallel with the law; the
  // code adds CA1·dε/dt to the tension (ε = (l − l0)/l0), so CA1 is a force per unit strain
  // rate and the element's dashpot is c = CA1/l0 (F T/L). Reading taken: CA1 in F·T (the
  // manual's unit for word 11), not F·T/L. ζ = c/(2√(k m)) = CA1/(2 l0 √(k m)), k = EA/l0.
  const double k = kEA / kL0, m = kWeight / kGrav;
  const double ca1 = kZeta * 2.0 * std::sqrt(k * m) * kL0;
  Oscillator o;
  o.k = k;
  o.c = ca1 / kL0;
  CheckSpring("Kelvin", ca1, 0, NewmarkDyn(20, ""), o, ViscousModal(kZeta), 1e-9);
  // DIM.
  char dyn[128];
  std::snprintf(dyn, sizeof dyn, "DYN\nTIME,-0.03,%.17g\nSOLU,DIM,,,1e-9\n", 20.0 * Period());
  CheckSpring("Kelvin DIM", ca1, 0, dyn, o, ViscousModal(kZeta), 1e-7);
}

TEST(DynamicsDamping, ReidNoaaStandardLinearSolid) {
  // Reid-NOAA (6.13 note 4), the code's reading: the law EA in parallel with a Maxwell branch,
  // the spring EA1 (word 12, F) in series with the dashpot CA1 (word 11, F·T): the branch
  // tension obeys dT_v/dt + T_v/τ = EA1 dε/dt, τ = CA1/EA1. For the spring-mass (k = EA/l0,
  // k1 = EA1/l0): m ẍ + k x + T_v = 0, Ṫ_v + T_v/τ = k1 ẋ, characteristic polynomial
  // m s³ + (m/τ) s² + (k + k1) s + k/τ. EA1 = 0.2 EA and τ = 1/ω (near the largest loss):
  // ζ ≈ 0.047 for the oscillatory pair and a real root near −0.9ω, whose transient is left
  // out of the fit (the first 5 periods: e^(−0.9·2π·5) ≈ 5e-13).
  const double k = kEA / kL0, m = kWeight / kGrav;
  const double ea1 = 0.2 * kEA, tau = 1.0 / Omega(), ca1 = ea1 * tau;
  const Complex s = StandardLinearSolidRoot(m, k, ea1 / kL0, tau);
  const Complex p = ((m * s + m / tau) * s + (k + ea1 / kL0)) * s + k / tau;
  EXPECT_LT(std::abs(p), 1e-9 * k * Omega());
  Oscillator o;
  o.k = k;
  o.k1 = ea1 / kL0;
  o.tau = tau;
  const Modal mm =
      CheckSpring("Reid-NOAA", ca1, ea1, NewmarkDyn(25, ""), o, FromRoot(s), 1e-9, 5.0);
  EXPECT_GT(mm.zeta, 0.04);
  char dyn[128];
  std::snprintf(dyn, sizeof dyn, "DYN\nTIME,-0.03,%.17g\nSOLU,DIM,,,1e-9\n", 25.0 * Period());
  CheckSpring("Reid-NOAA DIM", ca1, ea1, dyn, o, FromRoot(s), 1e-7, 5.0);
}

// Reid-NOAA at an instant: the Maxwell branch's tension belongs to the state. After 7 steps
// the branch carries T_v ≠ 0 (State::viscous_tensions, in State::tensions too); the reaction at
// the fixed node is the element's whole tension, and a following DYN (a new Stepper from that
// state, not a continuation) starts from the acceleration (T − W)/m with that tension. (It failed
// while the Maxwell branch was left out of the forces at h = 0.)
TEST(DynamicsDamping, ReidNoaaBranchTensionAtAnInstant) {
  const double ea1 = 0.2 * kEA, ca1 = ea1 / Omega();
  char dyn[128];
  std::snprintf(dyn, sizeof dyn, "DYN\nTIME,%.17g,1\nSOLU,RFB,,1e-10,1e-10,W13,50\n",
                Period() / kStepsPerPeriod);
  auto c = Load(SpringDeck(ca1, ea1, dyn));
  ASSERT_TRUE(c->built);
  const DynamicOptions options = DynamicOptionsOf(c->sao(0));
  model::State state = c->built->state;
  Summary failure;
  DynamicContext ctx;
  std::optional<Stepper> stepper =
      CreateStepper(c->model(), &c->sao(0), options, ctx, &state, &failure);
  ASSERT_TRUE(stepper.has_value()) << Join(failure.messages);
  for (int i = 0; i < 7; ++i) ASSERT_FALSE(stepper->Step(&state).failed());
  ASSERT_EQ(state.viscous_tensions.size(), 1);
  const double tv = state.viscous_tensions[0];
  const double l = -state.positions[4], l0 = state.unstretched_lengths[0];
  const double t_law = kEA * (l / l0 - 1.0);
  EXPECT_GT(std::abs(tv), 1.0);  // N
  EXPECT_NEAR(state.tensions[0], t_law + tv, 1e-9 * t_law);
  const std::vector<Reaction> reactions = stepper->Reactions(state);
  ASSERT_EQ(reactions.size(), 2u);
  EXPECT_EQ(reactions[0].node.number, 1);
  EXPECT_NEAR(reactions[0].force[1], state.tensions[0], 1e-9 * t_law);
  model::State next = state;
  next.accelerations.resize(0);
  std::optional<Stepper> following =
      CreateStepper(c->model(), &c->sao(0), options, ctx, &next, &failure);
  ASSERT_TRUE(following.has_value()) << Join(failure.messages);
  const double m = kWeight / kGrav;
  EXPECT_NEAR(next.accelerations[4], (state.tensions[0] - kWeight) / m, 1e-9 * kGrav);
  EXPECT_NEAR(next.accelerations[4], state.accelerations[4], 1e-9 * kGrav);
}

// A tension-only element (KOMP 0) with material damping does not push: the spring-mass
// released 0.05 m above the element's unstretched length falls, snaps the element taut and
// rebounds; while the element is taut (l > l0) and contracting fast, the damping force must not
// take the total tension below zero (without the limit Kelvin CA1 6000 N·s gave −319 N and
// Reid-NOAA −273 N).
void CheckNoCompression(double ca1, double ea1) {
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "SNAP;\nPROB\n2,1,-2,,,,%.17g\n"
                "MATE\n1,,0.01,0,1,W8,0,%.17g,1,%.17g,%.17g\n"
                "BODY\n1,,-%.17g,0.1\nBLOC\n1,2\n"
                "NODE\n1,,0,0,0,1,1,1\n2,,0,%.17g,0,1,0,1\n"
                "ELEM\n1,1,2,,1,,,2,0,%.17g\n"
                "DYN\nTIME,0.001,3\nSOLU,RFB,,1e-10,1e-10,W13,50\nEND\n",
                kGrav, kEA, ca1, ea1, kWeight, -(kL0 - 0.05), kL0);
  auto c = Load(buf);
  ASSERT_TRUE(c->built);
  model::State state = c->built->state;
  ASSERT_EQ(state.unstretched_lengths[0], kL0);  // ISIGO 2: l0 as given
  Summary failure;
  DynamicContext ctx;
  std::optional<Stepper> stepper =
      CreateStepper(c->model(), &c->sao(0), DynamicOptionsOf(c->sao(0)), ctx, &state, &failure);
  ASSERT_TRUE(stepper.has_value()) << Join(failure.messages);
  int taut = 0, slack = 0;
  double lowest = 0.0;
  while (state.time < 3.0 - 1e-9) {
    const StepReport r = stepper->Step(&state);
    ASSERT_FALSE(r.failed()) << Join(r.messages);
    if (-state.positions[4] > kL0) {
      ++taut;
      lowest = std::min(lowest, state.tensions[0]);
    } else {
      ++slack;
      EXPECT_EQ(state.tensions[0], 0.0) << "slack at t = " << state.time;
    }
  }
  EXPECT_GT(slack, 50);  // it did go slack again after the first snap
  EXPECT_GT(taut, 1000);
  EXPECT_GE(lowest, 0.0) << "a taut tension-only element pushed";
}

TEST(DynamicsDamping, TensionOnlyDampedElementDoesNotPush) {
  CheckNoCompression(6000.0, 0.0);                     // Kelvin
  CheckNoCompression(0.2 * kEA / Omega(), 0.2 * kEA);  // Reid-NOAA
}

/// HHT-α on the undamped spring-mass at Ω = ωh: the measured amplitude ratio per step |λ|
/// against the spectral radius of the amplification matrix, and the decay over the run.
void CheckHht(double alpha, double big_omega, DynamicMethod method) {
  const double beta = 0.25 * (1.0 - alpha) * (1.0 - alpha), gamma = 0.5 - alpha;
  const double h = big_omega / Omega();
  const double periods = 40.0;
  char dyn[256];
  std::snprintf(dyn, sizeof dyn,
                "DYN\nTIME,%.17g,%.17g,,,%.17g,%.17g,%.17g\nSOLU,RFB,,1e-10,1e-10%s\n", h,
                periods * Period(), alpha, beta, gamma,
                method == DynamicMethod::kNewmarkIterated ? ",W13,50" : "");
  const SpringRun run = RunSpring(0, 0, dyn);
  if (!run.ok) return;
  EXPECT_EQ(run.options.method, method);
  EXPECT_EQ(run.options.alpha, alpha);
  Oscillator o;
  o.m = run.m;
  o.k = kEA / kL0;
  o.alpha = alpha;
  o.beta = beta;
  o.gamma = gamma;
  double rho = 0.0;
  const Complex discrete = DiscretePole(o, run.h, &rho);
  // The third (spurious) root of HHT is small; its transient is out after 20 steps.
  const Complex measured = FitPole(run.u, 20);
  // The amplitude decay over the run: the peaks of the last and the first period.
  const std::size_t per = static_cast<std::size_t>(std::ceil(Period() / run.h));
  auto peak = [&](std::size_t from) {
    double best = 0.0;
    for (std::size_t i = from; i < from + per && i < run.u.size(); ++i) {
      best = std::max(best, std::abs(run.u[i]));
    }
    return best;
  };
  const std::size_t steps = run.u.size() - 1;
  const std::size_t last = run.u.size() - per;
  const double decay_measured = peak(last) / peak(0);
  std::printf(
      "HHT %s α %.2f Ω %.3f: |λ| measured %.9f, spectral radius %.9f; amplitude after %zu "
      "steps %.5f of the start (ρ^n %.5f)\n",
      std::string(ToString(method)).c_str(), alpha, big_omega, std::abs(measured), rho, last,
      decay_measured, std::pow(rho, static_cast<double>(last)));
  EXPECT_NEAR(std::abs(discrete), rho, 1e-12);  // the principal pair has the spectral radius
  EXPECT_LT(rho, 1.0);
  EXPECT_NEAR(std::abs(measured), rho, 1e-9);
  EXPECT_NEAR(std::arg(measured), std::arg(discrete), 1e-9);
  // The whole history against the difference equations' own (the amplitude decay step by
  // step over the run).
  EXPECT_LT(MaxDeviation(o, run), 1e-8);
  EXPECT_GT(steps, 40u * static_cast<std::size_t>(2.0 * M_PI / big_omega) - 1);
}

TEST(DynamicsDamping, HhtAlphaMinusPointZeroFive) {
  CheckHht(-0.05, 0.5, DynamicMethod::kNewmarkIterated);
  CheckHht(-0.05, 1.0, DynamicMethod::kNewmarkIterated);
}

TEST(DynamicsDamping, HhtAlphaMinusPointThree) {
  CheckHht(-0.3, 0.5, DynamicMethod::kNewmarkIterated);
  CheckHht(-0.3, 0.5, DynamicMethod::kNewmarkRfb);
}

// SBUO (7.1.13): a buoy (BODY buoyancy B = 1000 N in water, a 1 m sphere) at node 2 on a
// surface limit (LIMI JANCR 0 at Y = 0, RELFAC 1.05), held by a light vertical line (EA 1e4 N,
// no weight in water) to node 1, 20 m below, at 500 N. SBUO moves the held buoy with the TFUN 1
// sine, Y = 0 + SBAMP·sin(2πt/20), SBAMP 0.1 m; MOVE pulls node 1 down 2 m with the TFUN 2 ramp
// over 20 s. Both ends of the line are prescribed while the buoy is held, so the tension is
// T(t) = EA (l(t)/l0 − 1), l(t) = Y_2(t) − Y_1(t). The limit is released (6.10 note 3) when
// the line's vertical pull exceeds RELFAC times the external load at the node (B, plus the drag
// of the buoy's motion, below 0.4 N here: ½ρ C_D (π/4) (SBAMP 2π/20)² with C_D ≤ 1): at the
// first step with T > 1.05 B; from there the buoy is free (it follows the line down) and no
// longer follows the SBUO motion.
constexpr double kSbuoAmp = 0.1, kSbuoPeriod = 20.0, kPullDown = 2.0, kPullTime = 20.0;
constexpr double kBuoyancy = 1000.0, kRelfac = 1.05, kLineEA = 1e4, kLineLength = 20.0;
constexpr double kLineTension = 500.0, kDragBound = 0.4;

std::string SbuoDeck(const std::string& sbuo) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "SBUO BUOY;\nPROB\n2,1,-2,,,,9.81\nFLUI\n0,0,1e-6,10050\n"
                "BODY\n1,,%.17g,1\nBLOC\n1,2\nLIMI\n1,0,0.01,%.17g,0\nLLOC\n1,2\n"
                "MATE\n1,,0.01,0,1,W8,0,%.17g,1\n"
                "NODE\n1,,0,-%.17g,0,1,1,1\n2,,0,0,0,0,0,0\n"
                "ELEM\n1,1,2,,1,,,0,%.17g\n"
                "TFUN\n1,2,1,%.17g,0,0\n2,1,0,0,%.17g,1\n"
                "DYN\nTIME,0.05,30\nSOLU,RFB,,1e-9,1e-9,W13,50\n"
                "MOVE,1,1,0,0,1,2,-%.17g,1,0,0\n",
                kBuoyancy, kRelfac, kLineEA, kLineLength, kLineTension, kSbuoPeriod, kPullTime,
                kPullDown);
  return std::string(buf) + sbuo + "END\n";
}

double SbuoY(double t) { return kSbuoAmp * std::sin(2.0 * M_PI * t / kSbuoPeriod); }
double AnchorY(double t) { return -kLineLength - kPullDown * std::min(t / kPullTime, 1.0); }

TEST(DynamicsDamping, SbuoHeldBuoyFollowsItsMotionUntilPulledOff) {
  auto c = Load(SbuoDeck("SBUO,2,1,1,0.1\n"));
  ASSERT_TRUE(c->built);
  const DynamicOptions options = DynamicOptionsOf(c->sao(0));
  ASSERT_EQ(options.method, DynamicMethod::kNewmarkIterated);
  model::State state = c->built->state;
  const double l0 = state.unstretched_lengths[0];
  EXPECT_NEAR(l0, kLineLength / (1.0 + kLineTension / kLineEA), 1e-12);
  auto tension = [&](double t) { return kLineEA * ((SbuoY(t) - AnchorY(t)) / l0 - 1.0); };
  Summary failure;
  DynamicContext ctx;
  std::optional<Stepper> stepper =
      CreateStepper(c->model(), &c->sao(0), options, ctx, &state, &failure);
  ASSERT_TRUE(stepper.has_value()) << Join(failure.messages);
  const int cy = 4;  // node 2, Y
  double release_time = -1.0, t_before = 0.0, y_end = 0.0, max_y_after = -1e9;
  double held_error = 0.0, tension_error = 0.0;
  int held_steps = 0, steps = 0;
  while (state.time < options.tmax - 1e-9) {
    const double t_prev = state.time;
    const StepReport r = stepper->Step(&state);
    ASSERT_FALSE(r.failed()) << Join(r.messages);
    ++steps;
    const double t = state.time, y = state.positions[cy];
    if (release_time < 0.0) {
      // Held up to and including the step at which it is released: on the SBUO motion.
      held_error = std::max(held_error, std::abs(y - SbuoY(t)));
      tension_error = std::max(tension_error, std::abs(state.tensions[0] - tension(t)));
      ++held_steps;
      if (steps == 1) {
        EXPECT_EQ(state.fixity[cy], model::Constraint::kFixed) << "held";
      }
      if (state.fixity[cy] == model::Constraint::kFree) {
        // Released with the motion's velocity.
        const double w = 2.0 * M_PI / kSbuoPeriod;
        EXPECT_NEAR(state.velocities[cy], kSbuoAmp * w * std::cos(w * t), 1e-12);
        release_time = t;
        t_before = t_prev;
      }
    } else {
      EXPECT_EQ(state.fixity[cy], model::Constraint::kFree) << "re-imposed at t = " << t;
      max_y_after = std::max(max_y_after, y);
    }
    y_end = y;
  }
  // The closed-form release time: T(t) = RELFAC·B (bisection; T rises monotonically).
  double lo = 0.0, hi = kPullTime;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (tension(mid) < kRelfac * kBuoyancy ? lo : hi) = mid;
  }
  const double t_closed = 0.5 * (lo + hi);
  std::printf(
      "SBUO: held %d steps, |Y - SBAMP f(t)| <= %.3g m, |T - T(t)| <= %.3g N; released at "
      "t = %.2f s (T %.2f N), closed form T(t) = RELFAC B at %.4f s; after release Y <= %.4f m, "
      "Y(30 s) = %.4f m\n",
      held_steps, held_error, tension_error, release_time, tension(release_time), t_closed,
      max_y_after, y_end);
  EXPECT_LT(held_error, 1e-12);
  EXPECT_LT(tension_error, 1e-9 * kBuoyancy);
  ASSERT_GT(release_time, 0.0) << "never released";
  // The release step is the first at which the pull exceeds RELFAC·B (to the drag bound).
  EXPECT_GT(tension(release_time), kRelfac * kBuoyancy - kDragBound);
  EXPECT_LT(tension(t_before), kRelfac * kBuoyancy + kDragBound);
  EXPECT_GE(release_time, t_closed - 1e-9);
  EXPECT_LT(release_time, t_closed + options.dt + 1e-9);
  // Released from the motion: pulled under (the SBUO motion never goes below −SBAMP), towards
  // its equilibrium on the line, T = B, at Y_1 + l0 (1 + B/EA) = −1.05 m once node 1 stops.
  EXPECT_LT(max_y_after, 0.0);
  EXPECT_NEAR(y_end, AnchorY(30.0) + l0 * (1.0 + kBuoyancy / kLineEA), 0.3);
  EXPECT_EQ(steps, 600);
}

TEST(DynamicsDamping, SbuoBadRecordsNameTheRecordAndWord) {
  // Node 1 has no limit; TFUN 7 is not defined.
  auto c = Load(SbuoDeck("SBUO,1,1,1,0.1\nSBUO,2,1,7,0.1\n"));
  ASSERT_TRUE(c->built);
  model::State state = c->built->state;
  Summary failure;
  DynamicContext ctx;
  deck::Diagnostics diags("t.sdn");
  model::SubanalysisContext resolve;
  resolve.diags = &diags;
  std::optional<Stepper> stepper = CreateStepper(
      c->model(), &c->sao(0), DynamicOptionsOf(c->sao(0)), ctx, &state, &failure, resolve);
  EXPECT_FALSE(stepper.has_value());
  EXPECT_EQ(failure.status, SolveStatus::kFailed);
  EXPECT_EQ(
      Join(failure.messages),
      "DYN subanalysis, SBUO record 1, word 2 (NODSUR): node 1 has no limit (LLOC) to hold "
      "it\n"
      "DYN subanalysis, SBUO record 2, word 4 (IBS): time function 7 is not defined (TFUN)\n");
  EXPECT_EQ(diags.FormatAll(),
            "t.sdn:28:6: error: DYN subanalysis, SBUO record 1, word 2 (NODSUR): node 1 has no "
            "limit (LLOC) to hold it\n"
            "t.sdn:29:10: error: DYN subanalysis, SBUO record 2, word 4 (IBS): time function 7 "
            "is not defined (TFUN)\n");
}

// MATE words 11/12: a negative or non-finite damping parameter is an error naming the word
// (physics::CheckMaterialDamping; the builder is to call it, requests in DAMP's report).
TEST(DynamicsDamping, DampingWordsMustNotBeNegative) {
  std::string why;
  int word = 0;
  EXPECT_TRUE(physics::CheckMaterialDamping({0.0, 0.0}, &why, &word));
  EXPECT_TRUE(physics::CheckMaterialDamping({1277.0, 0.0}, &why, &word));
  EXPECT_TRUE(physics::CheckMaterialDamping({6386.0, 2e5}, &why, &word));
  EXPECT_FALSE(physics::CheckMaterialDamping({-5.0, 0.0}, &why, &word));
  EXPECT_EQ(why, "word 11 (CA1): the dashpot coefficient must be zero or positive (F T), found -5");
  EXPECT_EQ(word, 11);
  EXPECT_FALSE(physics::CheckMaterialDamping({10.0, -2e5}, &why, &word));
  EXPECT_EQ(why,
            "word 12 (EA1): the Reid-NOAA stiffness must be zero or positive (F), found -200000");
  EXPECT_EQ(word, 12);
  EXPECT_FALSE(physics::CheckMaterialDamping({std::nan(""), 0.0}, &why, nullptr));
  EXPECT_EQ(why,
            "word 11 (CA1): the dashpot coefficient must be zero or positive (F T), found nan");
}

}  // namespace
}  // namespace seadyn::solve
