// Tests of SURF and WIND on ships (include/seadyn/solve/surface_loads.h) through the statics:
// a ship held fixed while the flows turn (its reactions are minus appendix G, written out here
// independently), a ship weathervaning on one line (against a scalar root-find), the spread
// mooring example's mirror symmetry over its heading sweep, the ships' restoring, and the
// surface buoys' BSCD and BWND.

#include "seadyn/solve/surface_loads.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../deck_case.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::solve {
namespace {

using test_support::LoadDeck;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::string Join(const std::vector<std::string>& v) { return test_support::JoinLines(v); }

/// SAO `i` of `c` solved from `start`; a test failure (and nullopt) unless it converged.
std::optional<StaticResult> Converged(const test_support::DeckCase& c, int i,
                                      const model::State& start) {
  StaticResult r = SolveStatic(c.model(), c.sao(i), StaticContext{}, start);
  if (r.summary.status != SolveStatus::kConverged) {
    ADD_FAILURE() << Join(r.summary.messages);
    return std::nullopt;
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// Appendix G as printed, with the readings of doc/readings.md, in the ship's local axes.

struct Local {
  double aft = 0.0, starboard = 0.0, yaw = 0.0;
};

struct TestShip {
  double length = 100, end_area = 300, side_area = 1000, waterline = 95, draft = 6;
  double volume = 6000, propeller = 10, cprop = 1.0, cr = 0.002, cs = 2.70, depth = 50;
  double l90 = 0.05;
};

double AlphaPolynomial(double t) {
  return 0.0715608 + 7.954381 * t - 0.3254561 * std::pow(t, 2) + 0.0073131 * std::pow(t, 3) -
         9.3966e-5 * std::pow(t, 4) + 6.85008e-7 * std::pow(t, 5) - 2.6323e-9 * std::pow(t, 6) +
         4.1453e-12 * std::pow(t, 7);
}

double Fold(double t) {
  t = std::fmod(t, 360.0);
  return t < 0.0 ? t + 360.0 : t;
}

// G-2 with the end correction (α(0) = 0, α(180) = 180), mirrored above 180.
double Alpha(double t) {
  t = Fold(t);
  const double u = t <= 180.0 ? t : 360.0 - t;
  const double a = AlphaPolynomial(u) - AlphaPolynomial(0.0) -
                   (AlphaPolynomial(180.0) - 180.0 - AlphaPolynomial(0.0)) * u / 180.0;
  return t <= 180.0 ? a : 360.0 - a;
}

double Xcp(double t) {  // G-3
  t = Fold(t);
  const double u = t <= 180.0 ? t : 360.0 - t;
  return 0.2004112 + 0.0048641 * u - 4.52442e-5 * u * u + 5.45736e-7 * std::pow(u, 3) -
         3.78789e-9 * std::pow(u, 4) + 1.02881e-11 * std::pow(u, 5);
}

Local Wind(const TestShip& s, double rho_air, double v, double t) {
  const double th = Fold(t) * kDeg, al = Alpha(t) * kDeg;
  const double f =
      0.6 * rho_air * v * v *
      (s.side_area * std::pow(std::sin(th), 2) + s.end_area * std::pow(std::cos(th), 2)) *
      std::cos(al - th);  // G-1
  Local l;
  l.aft = f * std::cos(al);
  l.starboard = f * std::sin(al);
  l.yaw = -f * s.length * std::sin(al) * (0.5 - Xcp(t));  // G-4, about the up axis
  return l;
}

Local Current(const TestShip& s, double rho, double nu, double v, double t) {
  const double th = Fold(t) * kDeg;
  const double hh = s.depth / s.draft;
  const double fs = 0.215 * rho * v * v * s.waterline * s.draft * std::sin(th) *
                    (1.0 + 10.0 / (hh * hh - 1.0));  // G-5, G-6
  const double re = std::abs(v * std::cos(th)) * s.length / nu;
  const double cf =
      re >= 5e5 ? 0.456 / std::pow(std::log10(re), 2.58) - 1700.0 / re : 0.002;  // G-10
  const double sw = s.cs * std::sqrt(s.volume * s.waterline);                    // G-11
  const double fe =
      0.5 * rho * v * v * (sw * (s.cr + cf) + s.propeller * s.cprop) * std::cos(th);  // G-7
  const double u = Fold(t);
  const double lcp = s.length * (u <= 180.0 ? s.l90 + 0.00226 * (90.0 - u)
                                            : s.l90 + 0.00226 * (u - 270.0));  // G-12
  Local l;
  l.aft = fe;
  l.starboard = fs;
  l.yaw = -fs * lcp;  // G-8, about the up axis
  return l;
}

// Z up: heading h points along (cos h, sin h, 0); a ship at heading ψ has aft = −bow and
// starboard = up × aft.
Eigen::Vector3d Dir(double h) { return {std::cos(h * kDeg), std::sin(h * kDeg), 0.0}; }

struct Global {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  double yaw = 0.0;
};

Global ToGlobal(const Local& l, double psi) {
  const Eigen::Vector3d aft = -Dir(psi);
  const Eigen::Vector3d starboard = Eigen::Vector3d::UnitZ().cross(aft);
  return {l.aft * aft + l.starboard * starboard, l.yaw};
}

double Relative(double flow_heading, double psi) {
  const Eigen::Vector3d u = Dir(flow_heading);
  const Eigen::Vector3d aft = -Dir(psi);
  const Eigen::Vector3d starboard = Eigen::Vector3d::UnitZ().cross(aft);
  return std::atan2(u.dot(starboard), u.dot(aft)) / kDeg;
}

const double kRhoWater = 10050.0 / 9.81;
const double kRhoAir = 12.02 / 9.81;
const double kNu = 1.19e-6;

const char* const kFluids = "FLUI\n0,0,1.19e-6,10050\n,0,1.5e-5,12.02\n";

TEST(SurfaceLoadsTest, AHeldShipsReactionsAreMinusAppendixG) {
  // A ship at heading 30 held fixed (its node pair 1-2 fixed), a free pendulum elsewhere so
  // that the LIVE has equations; the current starts at heading 0 and the wind at 40, both
  // turn through 360 by 15 degrees, a frame at every heading.
  const std::string deck =
      std::string("HELD SHIP;\nPROB\n4,1,-3,,,1,9.81\n") + kFluids +
      "MATE\n1,0,.05,10,1,1,,0,1e7,1\n"
      "NODE\n1,,0,0,0,1,1,1\n2,,0,0,30,1,1,1,DEGREE\n3,,500,0,0,1,1,1\n4,,500,0,-10\n"
      "ELEM\n1,3,4,,1\n"
      "SHIP\n1,0,1.0,0.002,2.70,0.98,100,300,1000,95,16,6,6000,10,,,,,,,,,50,0.05\n"
      "LIVE\nSURF,1.5,0,0,1\nWIND,25,40,0,1\nSTEP,1,,15,360\nOUTP,,15\nEND\n";
  auto c = LoadDeck(deck);
  ASSERT_TRUE(c->built) << c->diags.FormatAll();
  const std::optional<StaticResult> r = Converged(*c, 0, c->state());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->frames.size(), 26U);  // the start, λ = 1, then 24 headings (the last the end)
  const TestShip s;
  double worst = 0.0;
  int checked = 0;
  for (const Frame& f : r->frames) {
    ASSERT_TRUE(f.heading.has_value());
    if (f.load_factor != 1.0) continue;
    const double current = f.heading->current, wind = f.heading->wind;
    const Global gc = ToGlobal(Current(s, kRhoWater, kNu, 1.5, Relative(current, 30.0)), 30.0);
    const Global gw = ToGlobal(Wind(s, kRhoAir, 25.0, Relative(wind, 30.0)), 30.0);
    const Eigen::Vector3d force = gc.force + gw.force;
    const double yaw = gc.yaw + gw.yaw;
    const Reaction* at1 = nullptr;
    const Reaction* at2 = nullptr;
    for (const Reaction& re : f.reactions) {
      if (re.node.number == 1) at1 = &re;
      if (re.node.number == 2) at2 = &re;
    }
    ASSERT_NE(at1, nullptr);
    ASSERT_NE(at2, nullptr);
    EXPECT_TRUE(at2->moment);
    const double scale = force.norm() + std::abs(yaw) / s.length;
    worst = std::max({worst, (at1->force + force).norm() / scale,
                      (at2->force + Eigen::Vector3d(0, 0, yaw)).norm() / (scale * s.length)});
    ++checked;
  }
  std::printf("held ship, 25 headings: worst relative difference from -G %.2e\n", worst);
  EXPECT_EQ(checked, 25);
  EXPECT_LT(worst, 1e-12);
}

TEST(SurfaceLoadsTest, AShipOnOneLineWeathervanesWhereItsYawMomentVanishes) {
  // A wind of 20 m/s toward +X; the ship on one weightless line (EA 1e8 N, 200 m long at its
  // initial tension of 88 kN, ISIGO 0: about the head wind's load, so that the line is taut
  // from the start) from a fairlead 45 m forward and 3 m to starboard of its centre to an
  // anchor upwind. The ship turns until the wind's yaw moment balances the line's moment about
  // the centre.
  const std::string deck =
      std::string("WEATHERVANE;\nPROB\n6,1,-3,,,1,9.81\n") + kFluids +
      "MATE\n1,0,.05,0,1,1,,0,1e8,1\n"
      "NODE\n1,,-245,3,0,1,1,1\n2,,0,50,0,1,1,1\n3,,0,60,0,1,1,1\n4,,0,0,0\n"
      "5,,0,0,180,,,,DEGREE\n6,,-45,3,0,4,4,4\n"
      "ELEM\n1,1,6,,1,,,,8.8e4\n"
      "SHIP\n4,0,1.0,0.002,2.70,0.98,100,300,1000,95,16,6,6000,10,,,,,,,,,50,0.05\n"
      "LIVE\nWIND,20,0\nSOLU,,,1e-12,1e-12\nEND\n";
  auto c = LoadDeck(deck);
  ASSERT_TRUE(c->built) << c->diags.FormatAll();
  const std::optional<StaticResult> r = Converged(*c, 0, c->state());
  ASSERT_TRUE(r);
  const Eigen::VectorXd& x = r->state.positions;
  const double psi = x[3 * 4 + 2] / kDeg;  // the rotation about +Z: the ship's heading
  // Independent: g(ψ) = M(ψ) + ((r_f(ψ) × (−F(ψ)))·z, r_f = 45 bow + 3 starboard.
  const TestShip s;
  const auto loads = [&](double p) {
    return ToGlobal(Wind(s, kRhoAir, 20.0, Relative(0.0, p)), p);
  };
  const auto arm = [&](double p) {
    const Eigen::Vector3d bow = Dir(p);
    return Eigen::Vector3d(45.0 * bow + 3.0 * Eigen::Vector3d::UnitZ().cross(-bow));
  };
  const auto g = [&](double p) {
    const Global l = loads(p);
    return l.yaw + arm(p).cross(-l.force).z();
  };
  double lo = 170.0, hi = 190.0;
  ASSERT_LT(g(lo) * g(hi), 0.0);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (g(lo) * g(mid) <= 0.0 ? hi : lo) = mid;
  }
  const double psi_ref = 0.5 * (lo + hi);
  const Global l = loads(psi_ref);
  const double tension = l.force.norm();
  const double l0 = 200.0 / (1.0 + 8.8e4 / 1e8);
  const double length = l0 * (1.0 + tension / 1e8);
  const Eigen::Vector3d anchor(-245, 3, 0);
  const Eigen::Vector3d fairlead = anchor + length * l.force / tension;
  const Eigen::Vector3d centre = fairlead - arm(psi_ref);
  std::printf(
      "weathervane: heading %.9f (root-find %.9f), tension %.6f (%.6f) N, centre "
      "(%.6f, %.6f) (%.6f, %.6f)\n",
      psi, psi_ref, r->state.tensions[0], tension, x[9], x[10], centre.x(), centre.y());
  EXPECT_NEAR(psi, psi_ref, 1e-6);
  EXPECT_NEAR(r->state.tensions[0] / tension, 1.0, 1e-6);
  EXPECT_NEAR((x.segment<3>(9) - centre).norm(), 0.0, 1e-6 * length);
  EXPECT_GT(std::abs(psi - 180.0), 0.1);  // the offset fairlead turns it off the wind
}

TEST(SurfaceLoadsTest, TheSpreadMooringsSweepIsMirrorSymmetric) {
  // config/decks/spread_moored_ship.sdn: the layout is symmetric about the ship's axis (X), so
  // the flows at heading h and −h give mirrored states: line 1 (bow, starboard) against line 2
  // (bow, port), line 4 against line 3, the offset across the axis and the yaw reversed.
  std::ifstream in(std::string(SEADYN_SOURCE_DIR) + "/config/decks/spread_moored_ship.sdn");
  ASSERT_TRUE(in) << "the example deck is not found";
  std::stringstream text;
  text << in.rdbuf();
  std::string deck = text.str();
  const std::size_t live = deck.find("LIVE\n");
  ASSERT_NE(live, std::string::npos);
  deck.insert(live + 5, "SOLU,,,1e-11,1e-11\n");
  auto c = LoadDeck(deck);
  ASSERT_TRUE(c->built) << c->diags.FormatAll();
  const std::optional<StaticResult> dead = Converged(*c, 0, c->state());
  ASSERT_TRUE(dead);
  const std::optional<StaticResult> r = Converged(*c, 1, dead->state);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->heading_iterations.size(), 36U);
  int most = 0;
  for (int n : r->heading_iterations) most = std::max(most, n);
  std::map<int, const Frame*> at;
  for (const Frame& f : r->frames) {
    if (f.heading && f.load_factor == 1.0) {
      at[static_cast<int>(std::lround(Fold(f.heading->current)))] = &f;
    }
  }
  double worst = 0.0;
  for (int h : {30, 60, 90, 120, 150}) {
    ASSERT_TRUE(at.count(h) && at.count(360 - h)) << h;
    const model::State& a = at[h]->state;
    const model::State& b = at[360 - h]->state;
    const auto rel = [](double p, double q) { return std::abs(p - q) / std::abs(q); };
    worst =
        std::max({worst, rel(a.tensions[99], b.tensions[199]), rel(a.tensions[199], b.tensions[99]),
                  rel(a.tensions[299], b.tensions[399]), rel(a.tensions[399], b.tensions[299])});
    const Eigen::Vector3d pa = a.positions.segment<3>(3 * 400);
    const Eigen::Vector3d pb = b.positions.segment<3>(3 * 400);
    EXPECT_NEAR(pa.x(), pb.x(), 1e-9);
    EXPECT_NEAR(pa.y(), -pb.y(), 1e-9);
    EXPECT_NEAR(a.positions[3 * 401 + 2], -b.positions[3 * 401 + 2], 1e-10);  // yaw
  }
  // Each heading starts from the last equilibrium: fewer iterations than the same LIVE brought
  // to one heading (240) from the DEAD state.
  std::string cold_deck = deck;
  const std::size_t step = cold_deck.find("STEP,5,,10,360");
  ASSERT_NE(step, std::string::npos);
  cold_deck.replace(step, 14, "STEP,5");
  for (const char* flow : {"SURF,1.0,90", "WIND,20,90"}) {
    const std::size_t at_flow = cold_deck.find(flow);
    ASSERT_NE(at_flow, std::string::npos);
    cold_deck.replace(at_flow + std::string(flow).size() - 2, 2, "240");
  }
  auto cold_case = LoadDeck(cold_deck);
  ASSERT_TRUE(cold_case->built);
  const std::optional<StaticResult> cold = Converged(*cold_case, 1, dead->state);
  ASSERT_TRUE(cold);
  double mean = 0.0;
  for (int n : r->heading_iterations) mean += n;
  mean /= static_cast<double>(r->heading_iterations.size());
  std::printf(
      "spread mooring: mirrored tensions agree to %.2e; %d headings, %.1f MNR "
      "iterations each on average (at most %d); one heading from the DEAD state: %d\n",
      worst, static_cast<int>(r->heading_iterations.size()), mean, most, cold->summary.iterations);
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(mean, 0.5 * cold->summary.iterations);
}

TEST(SurfaceLoadsTest, RestoringCoefficientsGiveLinearHeaveAndRoll) {
  // SHIPK 2e6 N/m in heave and 4e8 N·m/rad in roll and pitch: a LOAD of 1e5 N down and a
  // moment of 2e6 N·m about X heave and roll the ship by F/K and M/K (the ship has no lines).
  const std::string deck =
      std::string("RESTORED SHIP;\nPROB\n4,1,-3,,,1,9.81\n") + kFluids +
      "MATE\n1,0,.05,10,1,1,,0,1e7,1\n"
      "NODE\n1,,0,0,0,1,1,0\n2,,0,0,0,0,0,1\n3,,500,0,0,1,1,1\n4,,500,0,-10\nELEM\n1,3,4,,1\n"
      "SHIP\n1,0,1.0,0.002,2.70,0.98,100,300,1000,95,16,6,6000,10,,,,,2e6,4e8,4e8,,50,0.05\n"
      "LIVE\nLOAD,1,0,0,-1e5,1\nLOAD,1,2e6,0,0,2\nSOLU,,,1e-12,1e-12\nEND\n";
  auto c = LoadDeck(deck);
  ASSERT_TRUE(c->built) << c->diags.FormatAll();
  const std::optional<StaticResult> r = Converged(*c, 0, c->state());
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->state.positions[2], -1e5 / 2e6, 1e-12);
  EXPECT_NEAR(r->state.positions[3], 2e6 / 4e8, 1e-12);
}

TEST(SurfaceLoadsTest, ALoadAtASlaveActsOnItsBody) {
  // The restored ship (nodes 4-5, surge, sway and yaw held) with a slave 5 m to its port side
  // (node 6): 1e5 N down there heaves it by F/K33 and rolls it by the moment −5F about X over
  // K44 (to the small angle's cos θ, 1e-6).
  const std::string deck =
      std::string("LOADED SLAVE;\nPROB\n6,1,-3,,,1,9.81\n") + kFluids +
      "MATE\n1,0,.05,10,1,1,,0,1e7,1\n"
      "NODE\n1,,500,0,0,1,1,1\n2,,500,0,-10,1,1,1\n3,,600,0,0,1,1,1\n4,,0,0,0,1,1,0\n"
      "5,,0,0,0,0,0,1\n6,,0,5,0,4,4,4\nELEM\n1,1,2,,1\n"
      "SHIP\n4,0,1.0,0.002,2.70,0.98,100,300,1000,95,16,6,6000,10,,,,,2e6,4e8,4e8,,50,0.05\n"
      "LIVE\nLOAD,1,0,0,-1e5,6\nSOLU,,,1e-12,1e-12\nEND\n";
  auto c = LoadDeck(deck);
  ASSERT_TRUE(c->built) << c->diags.FormatAll();
  const std::optional<StaticResult> r = Converged(*c, 0, c->state());
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->state.positions[3 * 3 + 2], -1e5 / 2e6, 1e-12);
  EXPECT_NEAR(r->state.positions[3 * 4] / (-5e5 / 4e8), 1.0, 1e-5);
}

TEST(SurfaceLoadsTest, ABuoyAtTheSurfaceTakesBscdAndBwnd) {
  // A surface buoy held at its surface limit on one weightless horizontal line (EA 1e6 N):
  // the current (1 m/s toward +X) and the wind (10 m/s toward +Y) pull it by ½ρ C_D A V² each.
  const std::string deck = std::string("SURFACE BUOY;\nPROB\n2,1,-3,,,1,9.81\n") + kFluids +
                           "MATE\n1,0,.05,0,1,1,,0,1e6,1\nBODY\n1,,5000,1,,,3,2\n"
                           "NODE\n1,,-50,0,0,1,1,1\n2,,0,0,0\nELEM\n1,1,2,,1,,,1\n"
                           "LIMI\n1,0,0.01,,0\nLLOC\n1,2\nBLOC\n1,2\n"
                           "LIVE\nSURF,1,0\nWIND,10,90\nSOLU,,,1e-12,1e-12\nEND\n";
  auto c = LoadDeck(deck);
  ASSERT_TRUE(c->built) << c->diags.FormatAll();
  const std::optional<StaticResult> r = Converged(*c, 0, c->state());
  ASSERT_TRUE(r);
  const Eigen::Vector3d drag(0.5 * kRhoWater * 2.0 * 1.0, 0.5 * kRhoAir * 3.0 * 100.0, 0.0);
  const Eigen::Vector3d d = r->state.positions.segment<3>(3) - Eigen::Vector3d(-50, 0, 0);
  const double t = r->state.tensions[0];
  EXPECT_NEAR(t, drag.norm(), 1e-9 * drag.norm());
  EXPECT_NEAR((d.normalized() - drag.normalized()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(r->state.positions[5], 0.0, 1e-12);  // held at the surface
}

// A table ship (LSHP 1, words 7-14 omitted: no similarity scaling) at heading 0, held fixed,
// its wind and current tables given at the flows' speeds (SCALE 1, WDEPTH = TDEPTH): the
// reactions are minus the tables, interpolated in heading and mirrored about 180 (appendix B
// note 2), at every 45 degrees of a sweep.
std::string E10(std::initializer_list<const char*> fields) {
  std::string line;
  for (const char* f : fields) {
    std::string v(f);
    line += std::string(10 - v.size(), ' ') + v;
  }
  return line + "\n";
}

struct TableRow {
  double heading, end, side, moment;
};

Local FromTable(const std::vector<TableRow>& rows, double t) {
  t = Fold(t);
  double sign = 1.0;
  if (t > 180.0) {  // mirrored
    t = 360.0 - t;
    sign = -1.0;
  }
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    if (t >= rows[i].heading && t <= rows[i + 1].heading) {
      const double u = (t - rows[i].heading) / (rows[i + 1].heading - rows[i].heading);
      Local l;
      l.aft = rows[i].end + u * (rows[i + 1].end - rows[i].end);
      l.starboard = sign * (rows[i].side + u * (rows[i + 1].side - rows[i].side));
      l.yaw = sign * (rows[i].moment + u * (rows[i + 1].moment - rows[i].moment));
      return l;
    }
  }
  ADD_FAILURE() << "heading " << t << " outside the table";
  return {};
}

TEST(SurfaceLoadsTest, ATableShipsReactionsAreMinusItsTables) {
  const std::vector<TableRow> wind = {{0, 8000, 0, 0}, {90, 1000, 60000, -3e5}, {180, -4000, 0, 0}};
  const std::vector<TableRow> current = {
      {0, 30000, 0, 0}, {90, 2000, 150000, 1e6}, {180, -25000, 0, 0}};
  const std::string block = std::string("(\nTABLE SHIP\nNEWTON    NEWTON    METRE     M/S\n") +
                            E10({"100", "300", "1000", "95", "16", "6", "6000", "10"}) +
                            "    1    3" + E10({"1.0", "20"}) + E10({"0", "90", "180"}) +
                            E10({"8000", "0", "0"}) + E10({"1000", "60000", "-3.E5"}) +
                            E10({"-4000", "0", "0"}) + "    1    3" + E10({"200", "1.0"}) +
                            E10({"0", "90", "180"}) + E10({"30000", "0", "0"}) +
                            E10({"2000", "150000", "1.E6"}) + E10({"-25000", "0", "0"}) + ")\n";
  const std::string deck = "TABLE SHIP;\n" + block + "PROB\n4,1,-3,,,1,9.81,1\n" + kFluids +
                           "MATE\n1,0,.05,10,1,1,,0,1e7,1\n"
                           "NODE\n1,,0,0,0,1,1,1\n2,,0,0,0,1,1,1\n3,,500,0,0,1,1,1\n4,,500,0,-10\n"
                           "ELEM\n1,3,4,,1\nSHIP\n1,1,W23,200\n"
                           "LIVE\nSURF,1.0,0,0,1\nWIND,20,0,0,1\nSTEP,1,,45,360\nEND\n";
  auto c = LoadDeck(deck);
  ASSERT_TRUE(c->built) << c->diags.FormatAll();
  ASSERT_EQ(c->model().ship_load_tables.size(), 1U);
  const std::optional<StaticResult> r = Converged(*c, 0, c->state());
  ASSERT_TRUE(r);
  double worst = 0.0;
  int checked = 0;
  for (const Frame& f : r->frames) {
    if (!f.heading || f.load_factor != 1.0) continue;
    const Global gc = ToGlobal(FromTable(current, Relative(f.heading->current, 0.0)), 0.0);
    const Global gw = ToGlobal(FromTable(wind, Relative(f.heading->wind, 0.0)), 0.0);
    const Eigen::Vector3d force = gc.force + gw.force;
    const double yaw = gc.yaw + gw.yaw;
    for (const Reaction& re : f.reactions) {
      if (re.node.number == 1) worst = std::max(worst, (re.force + force).norm() / 2e5);
      if (re.node.number == 2) {
        worst = std::max(worst, (re.force + Eigen::Vector3d(0, 0, yaw)).norm() / 1e6);
      }
    }
    ++checked;
  }
  std::printf("table ship, %d headings: worst difference from -(tables) %.2e\n", checked, worst);
  EXPECT_EQ(checked, 9);
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace seadyn::solve
