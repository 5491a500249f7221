// The elastic, frictional seabed (LIMI words 6 to 9, our extension; force_model.h) against
// closed forms, through the deck path (read, built, SolveStatic, Stepper as SolveDynamic runs
// them).
//
// The model: one horizontal element of length l (G3 w per length, DIAM d) in vacuum (no FLUI:
// the mass per length is w/g, no added mass, no drag), both nodes on limit set 1, a bottom
// limit at z_b with KBOT k, CBOT c, FRIC μ, VFRIC v_c. Both nodes move alike, so the element
// stays at its unstretched length (no tension) and each node is a single mass m = w·l/(2g)
// resting on a spring k·a and a dashpot c·a, a = d·l/2 its contact area, with its weight
// W = w·l/2 as the load:
//  - statics: the penetration is W/(k·a) = w/(k·d);
//  - dropped at rest from z_b, the node oscillates about that depth with ω = √(k·a/m) and
//    ζ = c·a/(2mω) while the contact force k·p + c·dp/dt stays positive (it does for the
//    parameters below);
//  - slid along the seabed at v0 (resting at its penetration), friction decelerates it at
//    μ·g (N = W) down to v_c, and below v_c exponentially (F = μ N u/v_c): it stops after
//    (v0² + v_c²)/(2μg).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../sao_shims.h"
#include "dynamics_test_util.h"

namespace seadyn::solve {
namespace {

using dyntest::Join;
using dyntest::Load;

constexpr double kGrav = 9.81;                         // m/s²
constexpr double kW = 100.0;                           // N/m
constexpr double kD = 0.2;                             // m
constexpr double kL = 10.0;                            // m
constexpr double kZb = -10.0;                          // m: the seabed
constexpr double kStiff = 1e4;                         // KBOT, Pa/m: penetration w/(k d) = 0.05 m
constexpr double kNodeMass = kW * kL / (2.0 * kGrav);  // kg
constexpr double kArea = kD * kL / 2.0;                // m²
double Omega() { return std::sqrt(kStiff * kArea / kNodeMass); }  // 14.0 rad/s
double Penetration() { return kW / (kStiff * kD); }

/// The deck: `seabed` the LIMI words 6 to 9 ("" the rigid limit), node codes `codes` (X, Y,
/// Z of both nodes), then the SAOs `saos`; `diameter` the MATE DIAM, `tolim` LIMI word 3 (the
/// penetration over which the dashpot engages).
std::string SeabedDeck(const std::string& seabed, const char* codes, const std::string& saos,
                       double diameter = kD, double tolim = 0.001) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "SEABED;\nPROB\n2,1,-3,,,,%.17g\nMATE\n1,,%.17g,%.17g,1,,,0,1e7,1\n"
                "LIMI\n1,%.17g,%.17g,,1%s%s\nLLOC\n1,1,2\n"
                "NODE\n1,,0,0,%.17g,%s\n2,,%.17g,0,%.17g,%s\nELEM\n1,1,2,,1,0,1,,0,%.17g\n",
                kGrav, diameter, kW, kZb, tolim, seabed.empty() ? "" : ",", seabed.c_str(), kZb,
                codes, kL, kZb, codes, kL);
  return std::string(buf) + saos + "END\n";
}

std::string SeabedWords(double c, double mu, double vc) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g", kStiff, c, mu, vc);
  return buf;
}

TEST(Seabed, StaticPenetrationIsWeightOverStiffness) {
  const std::string dead = "DEAD\nSOLU,MNR,,1e-12,1e-12\n";
  auto cs = Load(SeabedDeck(SeabedWords(0.0, 0.0, 0.0), "1,1,0", dead));
  ASSERT_TRUE(cs->built);
  StaticContext sctx;
  const StaticResult r = SolveStatic(cs->model(), cs->sao(0), sctx, cs->built->state);
  ASSERT_FALSE(r.summary.failed()) << Join(r.summary.messages);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(r.state.positions[3 * k + 2], kZb - Penetration(), 1e-10) << "node " << k + 1;
  }
  // The manual's rigid limit holds the same line at z_b.
  auto rigid = Load(SeabedDeck("", "1,1,0", dead));
  ASSERT_TRUE(rigid->built);
  const StaticResult rr = SolveStatic(rigid->model(), rigid->sao(0), sctx, rigid->built->state);
  ASSERT_FALSE(rr.summary.failed()) << Join(rr.summary.messages);
  EXPECT_DOUBLE_EQ(rr.state.positions[2], kZb);
  // Half the stiffness, twice the penetration.
  char half[96];
  std::snprintf(half, sizeof half, "%.17g", kStiff / 2.0);
  auto soft = Load(SeabedDeck(half, "1,1,0", dead));
  ASSERT_TRUE(soft->built);
  const StaticResult rs = SolveStatic(soft->model(), soft->sao(0), sctx, soft->built->state);
  ASSERT_FALSE(rs.summary.failed()) << Join(rs.summary.messages);
  EXPECT_NEAR(rs.state.positions[5], kZb - 2.0 * Penetration(), 1e-10);
}

/// Node 1's history of a DYN from the deck's start (at rest on z_b unless `dead` first).
struct SeabedRun {
  bool ok = false;
  std::vector<double> t, z, x, vx;
  double min_normal = 1e300;  // the smallest k·p + c·dp/dt over the steps (Pa)
};

SeabedRun RunDyn(const std::string& deck, bool dead, double c) {
  SeabedRun out;
  auto cs = Load(deck);
  if (!cs->built) return out;
  model::State state = cs->built->state;
  int sao = 0;
  if (dead) {
    StaticContext sctx;
    const StaticResult r = SolveStatic(cs->model(), cs->sao(0), sctx, state);
    EXPECT_FALSE(r.summary.failed()) << Join(r.summary.messages);
    if (r.summary.failed()) return out;
    state = r.state;
    sao = 1;
  }
  const DynamicOptions o = DynamicOptionsOf(cs->sao(sao));
  Summary failure;
  DynamicContext ctx;
  std::optional<Stepper> st = CreateStepper(cs->model(), &cs->sao(sao), o, ctx, &state, &failure);
  EXPECT_TRUE(st) << Join(failure.messages);
  if (!st) return out;
  auto sample = [&] {
    out.t.push_back(state.time);
    out.z.push_back(state.positions[2]);
    out.x.push_back(state.positions[0]);
    out.vx.push_back(state.velocities[0]);
    const double p = kZb - state.positions[2];
    if (p > 0.0) out.min_normal = std::min(out.min_normal, kStiff * p - c * state.velocities[2]);
  };
  sample();
  while (state.time < o.tmax - 1e-12) {
    const StepReport r = st->Step(&state, o.tmax - state.time);
    EXPECT_FALSE(r.failed()) << Join(r.messages);
    if (r.failed()) return out;
    sample();
  }
  out.ok = true;
  return out;
}

/// The trapezoidal rule's own history of m ü + c_n u̇ + k_n u = −W from u = u̇ = 0 (u the
/// vertical displacement from z_b): the exact discrete solution of the linear oscillator the
/// node is while in contact (the independent computation the run is checked against).
std::vector<double> TrapezoidalOscillator(double h, int steps, double cn) {
  const double kn = kStiff * kArea, m = kNodeMass, f = -kW * kL / 2.0;
  double u = 0.0, v = 0.0, a = f / m;  // at rest at z_b: no contact force yet
  std::vector<double> out{u};
  const double keff = kn + 2.0 * cn / h + 4.0 * m / (h * h);
  for (int n = 0; n < steps; ++n) {
    // Newmark β = 1/4, γ = 1/2 in displacement form.
    const double rhs = f + m * (4.0 * u / (h * h) + 4.0 * v / h + a) + cn * (2.0 * u / h + v);
    const double un = rhs / keff;
    const double vn = 2.0 * (un - u) / h - v;
    const double an = 4.0 * (un - u) / (h * h) - 4.0 * v / h - a;
    u = un;
    v = vn;
    a = an;
    out.push_back(u);
  }
  return out;
}

void CheckBounce(double zeta) {
  const double period = 2.0 * M_PI / Omega();
  const double h = period / 100.0;
  const int steps = 1000;                                     // 10 periods
  const double c = 2.0 * zeta * kNodeMass * Omega() / kArea;  // CBOT
  char dyn[160];
  std::snprintf(dyn, sizeof dyn, "DYN\nTIME,%.17g,%.17g\nSOLU,RFB,,1e-12,1e-12,W13,50\n", h,
                steps * h);
  // TOLIM 0: the dashpot acts from the first penetration, so that the node is the linear
  // oscillator from the start (DashpotEngagesOverTolim checks the engagement).
  const SeabedRun run =
      RunDyn(SeabedDeck(SeabedWords(c, 0.0, 0.0), "1,1,0", dyn, kD, 0.0), false, c);
  ASSERT_TRUE(run.ok);
  ASSERT_EQ(static_cast<int>(run.t.size()), steps + 1);
  // The contact force stays positive after the start (where it is 0), so the oscillator is
  // linear throughout.
  EXPECT_GT(run.min_normal, -1e-6) << "zeta " << zeta;
  // (1) The run is the trapezoidal rule's exact discrete oscillator (to the iteration
  // tolerance).
  const std::vector<double> ref = TrapezoidalOscillator(h, steps, c * kArea);
  double worst = 0.0;
  for (int n = 0; n <= steps; ++n) worst = std::max(worst, std::abs(run.z[n] - kZb - ref[n]));
  EXPECT_LT(worst, 1e-9 * Penetration()) << "zeta " << zeta;
  // (2) Against the continuous closed form: the first maximum of the penetration is at half
  // the damped period, p_s·(1 + exp(−ζπ/√(1 − ζ²))), within the rule's period error (ωh)²/12
  // of a period.
  const double wd = Omega() * std::sqrt(1.0 - zeta * zeta);
  int imax = 0;
  for (int n = 0; n < 100; ++n) {
    if (run.z[n] < run.z[imax]) imax = n;
  }
  const double pmax = kZb - run.z[imax];
  const double expected =
      Penetration() * (1.0 + std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta)));
  const double oh = Omega() * h;
  std::printf("zeta %.2f: first maximum %.9f m at %.5f s; closed form %.9f m at %.5f s\n", zeta,
              pmax, run.t[imax], expected, M_PI / wd);
  EXPECT_NEAR(run.t[imax], M_PI / wd, 0.5 * h + oh * oh / 12.0 * period);
  EXPECT_NEAR(pmax / expected, 1.0, oh * oh);
  if (zeta > 0.0) {
    // It settles at the static penetration.
    const SeabedRun settle = RunDyn(SeabedDeck(SeabedWords(c, 0.0, 0.0), "1,1,0",
                                               "DYN\nTIME,0.01,20\nSOLU,RFB,,1e-12,1e-12,W13,50\n"),
                                    false, c);
    ASSERT_TRUE(settle.ok);
    EXPECT_NEAR(kZb - settle.z.back(), Penetration(), 1e-9);
  }
}

TEST(Seabed, UndampedBounceIsTheSpringOscillator) { CheckBounce(0.0); }
TEST(Seabed, DampedBounceHasTheSeabedDampingRatio) { CheckBounce(0.1); }

TEST(Seabed, DashpotEngagesOverTolim) {
  // A node moving down through the seabed's surface at 1 m/s: the contact force is
  // a·(k·p + c·s(p)·dp/dt), s rising linearly from 0 at p = 0 to 1 at p = TOLIM, so that it is
  // continuous where the node reaches the seabed; the tangent carries its derivative.
  const double c = 500.0, tolim = 0.004, speed = 1.0;
  const std::string dyn = "DYN\nTIME,0.01,1\nSOLU,RFB,,1e-12,1e-12,W13,50\n";
  auto cs = Load(SeabedDeck(SeabedWords(c, 0.0, 0.0), "1,1,0", dyn, kD, tolim));
  ASSERT_TRUE(cs->built);
  Summary failure;
  std::optional<ForceModel> fm =
      CreateForceModel(cs->model(), cs->sao(0), StaticContext{}, cs->built->state, &failure);
  ASSERT_TRUE(fm) << Join(failure.messages);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(6);
  v[2] = v[5] = -speed;
  fm->SetKinematics(&v, 0.0);
  const Eigen::VectorXd x0 = fm->start_positions();
  // The upward force on node 1 at penetration p, less its weight.
  auto contact = [&](double p) {
    Eigen::VectorXd x = x0, r;
    x[2] = x[5] = kZb - p;
    EXPECT_TRUE(fm->Residual(1.0, x, &r));
    return r[2] + kW * kL / 2.0;
  };
  auto expected = [&](double p) {
    const double s = p <= 0.0 ? 0.0 : std::min(p / tolim, 1.0);
    return p <= 0.0 ? 0.0 : kArea * (kStiff * p + c * s * speed);
  };
  for (double p : {-1e-3, 0.0, 1e-9, 1e-6, 0.25 * tolim, 0.5 * tolim, tolim, 2.0 * tolim}) {
    EXPECT_NEAR(contact(p), expected(p), 1e-9 * kW * kL) << "p " << p;
  }
  // Continuous at the surface: a nanometre in, the force is a nanometre's worth.
  EXPECT_LT(contact(1e-9), 1e-9 / tolim * kArea * c * speed * 1.01 + 1e-9 * kArea * kStiff);
  // The vertical tangent at p = TOLIM/2 is the force's derivative there, the dashpot's
  // c·(dp/dt)/TOLIM·a with the spring's k·a.
  Eigen::VectorXd x = x0;
  x[2] = x[5] = kZb - 0.5 * tolim;
  Eigen::VectorXd r;
  ASSERT_TRUE(fm->Residual(1.0, x, &r));  // the kinematics of the force evaluation
  SparseMatrix k = fm->MakeTangentMatrix();
  ASSERT_TRUE(fm->Tangent(1.0, x, TangentOptions{}, &k));
  const double dp = 1e-7;
  const double slope = (contact(0.5 * tolim + dp) - contact(0.5 * tolim - dp)) / (2.0 * dp);
  EXPECT_NEAR(slope, kArea * (kStiff + c * speed / tolim), 1e-6 * slope);
  EXPECT_NEAR(k.coeff(2, 2), slope, 1e-6 * slope);
}

TEST(Seabed, FrictionStopsASlidingLineAtTheCoulombDistance) {
  const double mu = 0.5, vc = 0.01, v0 = 1.0, h = 1e-3, tmax = 0.4;
  // DEAD (X fixed) puts the line at its penetration; the DYN frees X and slides it at v0.
  char saos[320];
  std::snprintf(saos, sizeof saos,
                "DEAD\nSOLU,MNR,,1e-12,1e-12\nDYN\nFREE,11,21\nINIT,%.17g,0,0,1,2,1\n"
                "TIME,%.17g,%.17g\nSOLU,RFB,,1e-12,1e-12,W13,50\n",
                v0, h, tmax);
  const SeabedRun run = RunDyn(SeabedDeck(SeabedWords(0.0, mu, vc), "1,1,0", saos), true, 0.0);
  ASSERT_TRUE(run.ok);
  const double decel = mu * kGrav;
  const double expected = (v0 * v0 + vc * vc) / (2.0 * decel);
  const double slid = run.x.back() - run.x.front();
  std::printf("slid %.9f m, closed form %.9f m; final velocity %.3g m/s\n", slid, expected,
              run.vx.back());
  // The trapezoidal rule is exact while the friction is saturated (constant deceleration);
  // the regularised tail (time constant v_c/(μg) = 2 ms, 2 steps) carries its O(h²) error
  // on a distance of order v_c²/(μg) = 2e-5 m.
  EXPECT_NEAR(slid, expected, 2e-6);
  // Friction never reverses the motion, and the line is at rest at the end.
  for (double v : run.vx) EXPECT_GT(v, -1e-9);
  EXPECT_LT(std::abs(run.vx.back()), 1e-9);
  // Without friction it slides on at v0.
  std::snprintf(saos, sizeof saos,
                "DEAD\nSOLU,MNR,,1e-12,1e-12\nDYN\nFREE,11,21\nINIT,%.17g,0,0,1,2,1\n"
                "TIME,%.17g,%.17g\nSOLU,RFB,,1e-12,1e-12,W13,50\n",
                v0, h, tmax);
  const SeabedRun sliding =
      RunDyn(SeabedDeck(SeabedWords(0.0, 0.0, 0.0), "1,1,0", saos), true, 0.0);
  ASSERT_TRUE(sliding.ok);
  EXPECT_NEAR(sliding.x.back() - sliding.x.front(), v0 * tmax, 1e-9);
}

TEST(Seabed, BadWordsAreDeckErrors) {
  struct Case {
    const char* words;  // LIMI words 2 to 9
    const char* expected;
  };
  const Case cases[] = {
      {"-10,.001,,1,,5", "word 7 (CBOT): needs an elastic seabed: KBOT (word 6) > 0"},
      {"-10,.001,,0,1e4", "word 6 (KBOT): an elastic seabed is a bottom limit"},
      {"-10,.001,,1,1e4,,0.5", "word 9 (VFRIC): friction (FRIC > 0) needs the velocity"},
      {"-10,.001,,1,-1e4", "word 6 (KBOT): must not be negative"},
  };
  for (const Case& c : cases) {
    std::string deck = SeabedDeck("", "1,1,0", "DEAD\n");
    const std::string key = "LIMI\n1,-10,0.001,,1\n";
    deck.replace(deck.find(key), key.size(), std::string("LIMI\n1,") + c.words + "\n");
    deck::Diagnostics diags("t.sdn");
    const deck::Deck d = deck::ReadDeck(deck, &diags);
    const std::string all = diags.FormatAll();
    EXPECT_NE(all.find(c.expected), std::string::npos) << c.words << ":\n" << all;
    EXPECT_NE(all.find("t.sdn:7:"), std::string::npos) << all;  // file and line of the LIMI
  }
}

TEST(Seabed, NodeWithoutContactAreaIsAnError) {
  // DIAM 0: the seabed has nothing to push on, which would let the line fall through it.
  auto cs = Load(SeabedDeck(SeabedWords(0.0, 0.0, 0.0), "1,1,0", "DEAD\n", 0.0));
  ASSERT_TRUE(cs->built);
  StaticContext sctx;
  const StaticResult r = SolveStatic(cs->model(), cs->sao(0), sctx, cs->built->state);
  ASSERT_TRUE(r.summary.failed());
  EXPECT_NE(Join(r.summary.messages).find("node 1 is on the elastic seabed of limit set 1"),
            std::string::npos)
      << Join(r.summary.messages);
}

}  // namespace
}  // namespace seadyn::solve
