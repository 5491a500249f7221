// Tests of TSSS (include/seadyn/solve/tsss.h): each time step is the static (LIVE) solution
// with the loads and motions of that time.

#include "seadyn/solve/tsss.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../deck_case.h"
#include "../sao_shims.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::solve {
namespace {

using test_support::JoinLines;
using test_support::LoadDeck;

constexpr int kElements = 10;

/// A chain of 10 elements (w = 10 N/m, EA = 1e5 N) hanging between node 1 at the origin and
/// node 11 at (100, 0, 0), gravity in −Z; nodes guessed on a parabola with every element 1 %
/// stretched. Then `saos`.
std::string ChainDeck(const std::string& saos) {
  std::string d = "TSSS CHAIN;\nPROB\n11,10,-3,,-1,,9.81\nMATE\n1,0,.05,10,,,,0,1E5,1\n";
  d += "TFUN\n1,1,0,0,10,1\n2,1,0,0,10,1\nNODE\n";
  char buf[256];
  std::vector<double> x(kElements + 1), z(kElements + 1);
  for (int k = 0; k <= kElements; ++k) {
    x[k] = 100.0 * k / kElements;
    z[k] = -0.004 * x[k] * (100.0 - x[k]);
    std::snprintf(buf, sizeof buf, "%d,,%.17g,0,%.17g%s\n", k + 1, x[k], z[k],
                  k == 0 || k == kElements ? ",1,1,1" : "");
    d += buf;
  }
  d += "ELEM\n";
  for (int i = 1; i <= kElements; ++i) {
    const double l = std::hypot(x[i] - x[i - 1], z[i] - z[i - 1]);
    std::snprintf(buf, sizeof buf, "%d,%d,%d,,1,0,1,%s,0,%.17g\n", i, i, i + 1, i == 1 ? "2" : "",
                  0.99 * l);
    d += buf;
  }
  return d + "DEAD\nSOLU,MNR,,1E-11,1E-11\n" + saos + "END\n";
}

/// The static solution from `start` of a LIVE with `records` (in 4 load steps).
StaticResult Live(const model::Model& model, const model::State& start,
                  const std::string& records) {
  auto c = LoadDeck(ChainDeck("LIVE\n" + records + "SOLU,,,1E-11,1E-11\n"), true);
  EXPECT_TRUE(c->built);
  if (!c->built) return StaticResult{};
  const StaticResult r = SolveStatic(model, c->sao(1), StaticContext{}, start);
  EXPECT_EQ(r.summary.status, SolveStatus::kConverged) << JoinLines(r.summary.messages);
  return r;
}

TEST(TsssTest, MovedEndFollowsTheStaticSolutionAtEachTime) {
  // Node 11 moves by −10 in X as TFUN 1 (0 at T = 0 to 1 at T = 10).
  auto c =
      LoadDeck(ChainDeck("TSSS\nTIME,1,10\nMOVE,11,1,1,-10\nOUTP,,2\nSOLU,,,1E-11,1E-11\n"), true);
  ASSERT_TRUE(c->built);
  const StaticResult dead = SolveStatic(c->model(), c->sao(0), StaticContext{}, c->built->state);
  ASSERT_EQ(dead.summary.status, SolveStatus::kConverged) << JoinLines(dead.summary.messages);
  const TsssResult r = SolveTsss(c->model(), c->sao(1), StaticContext{}, dead.state);
  ASSERT_EQ(r.summary.status, SolveStatus::kCompleted) << JoinLines(r.summary.messages);
  EXPECT_EQ(r.steps, 10);
  std::vector<double> times;
  for (const Frame& f : r.frames) times.push_back(f.load_factor);
  EXPECT_EQ(times, (std::vector<double>{0, 2, 4, 6, 8, 10}));
  for (const Frame& f : r.frames) {
    EXPECT_EQ(f.state.time, f.load_factor);
    if (f.load_factor == 0.0) continue;
    const double a = -10.0 * f.load_factor / 10.0;
    char move[64];
    std::snprintf(move, sizeof move, "MOVE,11,1,0,%.17g\n", a);
    const StaticResult ref = Live(c->model(), dead.state, move);
    EXPECT_NEAR(f.state.positions[30], 100.0 + a, 1e-12);
    EXPECT_LT((f.state.positions - ref.state.positions).cwiseAbs().maxCoeff(), 1e-7)
        << "T = " << f.load_factor;
    for (int e = 0; e < kElements; ++e) {
      EXPECT_NEAR(f.state.tensions[e], ref.state.tensions[e], 1e-6 * ref.state.tensions[e]);
    }
  }
  // A static (LIVE) start: time TMAX, at rest, the moved component's code restored.
  EXPECT_EQ(r.state.time, 10.0);
  EXPECT_EQ(r.state.velocities.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(r.state.fixity[30], model::Constraint::kFixed);
}

TEST(TsssTest, RampedLoadMatchesStaticsAtItsFactor) {
  // A point load of −500 N at node 6 ramped by TFUN 2 through LVAR set 1.
  auto c = LoadDeck(ChainDeck("TSSS\nTIME,2.5,10\nLOAD,1,0,0,-500,6\nLVAR,2\nOUTP,1\n"
                              "SOLU,,,1E-11,1E-11\n"),
                    true);
  ASSERT_TRUE(c->built);
  const StaticResult dead = SolveStatic(c->model(), c->sao(0), StaticContext{}, c->built->state);
  ASSERT_EQ(dead.summary.status, SolveStatus::kConverged) << JoinLines(dead.summary.messages);
  const TsssResult r = SolveTsss(c->model(), c->sao(1), StaticContext{}, dead.state);
  ASSERT_EQ(r.summary.status, SolveStatus::kCompleted) << JoinLines(r.summary.messages);
  ASSERT_EQ(r.frames.size(), 5u);  // 0, 2.5, 5, 7.5, 10 (NIPR 1)
  for (std::size_t i = 1; i < r.frames.size(); ++i) {
    const Frame& f = r.frames[i];
    EXPECT_EQ(f.load_factor, 2.5 * static_cast<double>(i));
    char load[64];
    std::snprintf(load, sizeof load, "LOAD,1,0,0,%.17g,6\nLVAR,1\n", -500.0 * f.load_factor / 10.0);
    const StaticResult ref = Live(c->model(), dead.state, load);
    EXPECT_LT((f.state.positions - ref.state.positions).cwiseAbs().maxCoeff(), 1e-7)
        << "T = " << f.load_factor;
    // The supports carry the chain's weight and the load: vertical reactions sum to it.
    double fz = 0.0;
    for (const Reaction& rc : f.reactions) fz += rc.force.z();
    double weight = 0.0;
    for (int e = 0; e < kElements; ++e) weight += 10.0 * f.state.unstretched_lengths[e];
    EXPECT_NEAR(fz, weight + 500.0 * f.load_factor / 10.0, 1e-6 * weight);
  }
}

TEST(TsssTest, VelocityMotionIsIntegratedAndTowedLineFeelsTheDrag) {
  // Node 11 moves in X at the velocity −1 × TFUN 1 (0 → 1 over 10 s): displacement −t²/20, so
  // −5 at T = 10. Without a fluid the path does not matter: the same as the static solution.
  auto c = LoadDeck(ChainDeck("TSSS\nTIME,1,10\nMOVE,11,2,1,-1\nSOLU,,,1E-11,1E-11\n"), true);
  ASSERT_TRUE(c->built);
  const StaticResult dead = SolveStatic(c->model(), c->sao(0), StaticContext{}, c->built->state);
  ASSERT_EQ(dead.summary.status, SolveStatus::kConverged);
  const TsssResult r = SolveTsss(c->model(), c->sao(1), StaticContext{}, dead.state);
  ASSERT_EQ(r.summary.status, SolveStatus::kCompleted) << JoinLines(r.summary.messages);
  EXPECT_NEAR(r.state.positions[30], 95.0, 1e-12);  // Simpson's rule is exact here
  const StaticResult ref = Live(c->model(), dead.state, "MOVE,11,1,1,-5\n");
  EXPECT_LT((r.state.positions - ref.state.positions).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(TsssTest, ContinuationResumesAtTheRestartTime) {
  // A restart point at T = 4 (SAVE DTRSRT 4) continued to TMAX = 10 gives the uninterrupted
  // run's final state; a start time past TMAX is refused with the TIME record's words.
  auto c =
      LoadDeck(ChainDeck("TSSS\nTIME,1,10\nMOVE,11,1,1,-10\nSAVE,1,4\nSOLU,,,1E-11,1E-11\n"), true);
  ASSERT_TRUE(c->built);
  const StaticResult dead = SolveStatic(c->model(), c->sao(0), StaticContext{}, c->built->state);
  ASSERT_EQ(dead.summary.status, SolveStatus::kConverged);
  const TsssResult full = SolveTsss(c->model(), c->sao(1), StaticContext{}, dead.state);
  ASSERT_EQ(full.summary.status, SolveStatus::kCompleted) << JoinLines(full.summary.messages);
  std::vector<double> saved;
  for (const model::State& s : full.restart_points) saved.push_back(s.time);
  EXPECT_EQ(saved, (std::vector<double>{4, 8, 10}));
  StaticContext ctx;
  ctx.continuation = true;
  const TsssResult cont = SolveTsss(c->model(), c->sao(1), ctx, full.restart_points[0]);
  ASSERT_EQ(cont.summary.status, SolveStatus::kCompleted) << JoinLines(cont.summary.messages);
  EXPECT_EQ(cont.steps, 6);
  EXPECT_EQ(cont.frames.front().load_factor, 4.0);
  EXPECT_LT((cont.state.positions - full.state.positions).cwiseAbs().maxCoeff(), 1e-9);

  model::State late = dead.state;
  late.time = 12.0;
  const TsssResult bad = SolveTsss(c->model(), c->sao(1), ctx, late);
  EXPECT_EQ(bad.summary.status, SolveStatus::kFailed);
  EXPECT_EQ(JoinLines(bad.summary.messages),
            "TSSS subanalysis, TIME record, word 3 (TMAX): TMAX = 10 is not after the start "
            "time 12\n");
  ASSERT_EQ(bad.frames.size(), 1u);
}

// ---------------------------------------------------------------------------------------------
// Payout and reel-in from the top of a hanging line. Vacuum (or water with a current), SI: the
// line w = 10 N/m, EA = 1e5 N, the end weight W = 100 N at node 1. The payout element's
// stretch is l0·T/EA, 40 mm at the start: a step paying out more than that starts, without the
// payout predictor (tsss.cc, PredictPayout), from a slack payout element with everything below
// it unsupported.

constexpr double kW = 10.0;
constexpr double kBody = 100.0;
constexpr double kEa = 1e5;

/// 20 m of line (elements 1 and 2, node 3 the payout node at the origin) with five reserved
/// elements and nodes (3-7, nodes 4-8 at the payout point, node 8 code 1), gravity in −Z;
/// `water`: FLUI, a 0.5 m/s current in +X (FLOW 1) and TFUN 1 (0 → 1 over 10 s), TFUN 2
/// (1 until 50 s, → 0 at 60 s). Then `saos`.
std::string PayoutLineDeck(bool water, const std::string& saos) {
  std::string d = "PAYOUT;\nPROB\n8,7,-3,,,,9.81\n";
  if (water) d += "FLUI\n10,0,1.2e-6,10050\n";
  d += "MATE\n1,0,.05,10,,,,0,1E5,1\nBODY\n1,,-100,.3\nNODE\n1,,0,0,-20\n2,,0,0,-10\n";
  d += "3,,0,0,0,2,2,2\n4,,0,0,0,2,2,2\n5,,0,0,0,2,2,2\n6,,0,0,0,2,2,2\n7,,0,0,0,2,2,2\n";
  d += "8,,0,0,0,1,1,1\nELEM\n1,1,2,,1,0,1,,0,10\n2,2,3,,1,0,1,,0,10\n";
  for (int e = 3; e <= 7; ++e) {
    d += std::to_string(e) + "," + std::to_string(e) + "," + std::to_string(e + 1) + ",,1\n";
  }
  d += "BLOC\n1,1\n";
  if (water) d += "FLOW\n1,1,.5\nTFUN\n1,1,0,0,40,1\n2,1,60,1,80,0\n";
  return d + "DEAD\nSOLU,MNR,.1,1E-12,1E-12\n" + saos + "END\n";
}

/// 70 m of line in seven 10 m elements from node 1 (the end weight, Z = −70) to node 8 (the
/// payout node at the origin, code 1), reeled in at 0.5 m/s by PAYO,8,7,-.5,10,0,5 (NSHRINK
/// 5: elements 6 to 2 merge in turn) with TIME DT `dt` to 100 s (20 m left).
std::string ReelInDeck(double dt) {
  std::string d = "REEL-IN;\nPROB\n8,7,-3,,,,9.81\nMATE\n1,0,.05,10,,,,0,1E5,1\n";
  d += "BODY\n1,,-100,.3\nNODE\n";
  for (int n = 1; n <= 8; ++n) {
    d += std::to_string(n) + ",,0,0," + std::to_string(-70 + 10 * (n - 1)) +
         (n == 8 ? ",1,1,1\n" : "\n");
  }
  d += "ELEM\n1,1,2,,1\n7,7,8,,1\nBLOC\n1,1\nDEAD\nSOLU,MNR,.1,1E-12,1E-12\nTSSS\n";
  char buf[64];
  std::snprintf(buf, sizeof buf, "TIME,%.17g,100\n", dt);
  return d + buf + "PAYO,8,7,-.5,10,0,5\nOUTP,,5\nSOLU,,,1E-12,1E-12\nEND\n";
}

/// The TSSS run of a case's SAO 2 from its DEAD equilibrium.
TsssResult RunTsss(const test_support::DeckCase& c) {
  const StaticResult dead = SolveStatic(c.model(), c.sao(0), StaticContext{}, c.state());
  EXPECT_EQ(dead.summary.status, SolveStatus::kConverged) << JoinLines(dead.summary.messages);
  return SolveTsss(c.model(), c.sao(1), StaticContext{}, dead.state);
}

/// Checks every frame of a vertical line's run against the closed form: the paid-out
/// (active) length is L(t) to 1e-9 m, the end depth L + (W L + w L²/2)/EA within 1e-5 L (the
/// issue's 1 mm per 100 m; exact for the lumped model too: element i carries W plus the weight
/// below its middle). Returns the largest depth error relative to L.
double CheckVerticalLine(const TsssResult& r, double l_start, double rate) {
  double worst = 0.0;
  for (const Frame& f : r.frames) {
    const double t = f.load_factor;
    const double l = l_start + rate * t;
    double paid = 0.0;
    for (int e = 0; e < f.state.unstretched_lengths.size(); ++e) {
      if (f.state.active[static_cast<std::size_t>(e)]) paid += f.state.unstretched_lengths[e];
    }
    EXPECT_NEAR(paid, l, 1e-9) << "t = " << t;
    const double depth = -f.state.positions[2];
    const double exact = l + (kBody * l + 0.5 * kW * l * l) / kEa;
    EXPECT_NEAR(depth, exact, 1e-5 * l) << "t = " << t;
    worst = std::max(worst, std::abs(depth - exact) / l);
  }
  return worst;
}

int ActiveCount(const model::State& s) {
  int n = 0;
  for (bool a : s.active) n += a ? 1 : 0;
  return n;
}

int CountMessages(const std::vector<std::string>& messages, const std::string& part) {
  int n = 0;
  for (const std::string& m : messages) n += m.find(part) != std::string::npos ? 1 : 0;
  return n;
}

TEST(TsssTest, PaidOutVerticalLineEndDepthIsTheElasticHangingLength) {
  // Issue 4 acceptance: a vertical line with an end weight W, paid out at a constant rate from
  // its fixed top: the end depth is L(t) + (W·L + w·L²/2)/EA at every output within 1 mm per
  // 100 m of line. L(t) = 20 + 0.5 t m, four mitoses of the payout element (AMAXL 10 m). The
  // step pays out 25 mm, less than the payout element's stretch (the large steps follow).
  auto c = LoadDeck(PayoutLineDeck(false,
                                   "TSSS\nTIME,.05,100\nPAYO,3,2,.5,10,5\nOUTP,,5\n"
                                   "SOLU,,,1E-12,1E-12\n"),
                    true);
  ASSERT_TRUE(c->built);
  const TsssResult r = RunTsss(*c);
  ASSERT_EQ(r.summary.status, SolveStatus::kCompleted) << JoinLines(r.summary.messages);
  ASSERT_EQ(r.frames.size(), 21u);
  CheckVerticalLine(r, 20.0, 0.5);
  EXPECT_EQ(ActiveCount(r.state), 6);  // 70 m: elements 1-2 and four mitoses
}

TEST(TsssTest, PaidOutVerticalLineAtLargeStepsWithThePredictor) {
  // The same payout at steps that pay out 0.5 m, 1 m and 12.5 m (12 to 300 times the payout
  // element's stretch; 12.5 m is more than AMAXL: the mitosis splits a 22.5 m payout element).
  // Each step starts from the line carried away from the payout point (the payout element at
  // its strain): no step is reduced, a few Newton iterations a step, and the end depth is the
  // closed form at every output. (Before the predictor each of them failed on its first step
  // with EQUATION DECOMPOSITION FAILED and went on halving.)
  struct Run {
    double dt;
    std::size_t frames;  // OUTP DTOUT 5: every 5 s (DT 2: every 6 s, and 100), DT 25: every step
    int max_iterations;  // total Newton iterations
  };
  for (const Run& run : {Run{1.0, 21u, 300}, Run{2.0, 18u, 150}, Run{25.0, 5u, 12}}) {
    SCOPED_TRACE("DT " + std::to_string(run.dt));
    char time[64];
    std::snprintf(time, sizeof time, "TIME,%.17g,100\n", run.dt);
    auto c = LoadDeck(PayoutLineDeck(false, std::string("TSSS\n") + time +
                                                "PAYO,3,2,.5,10,5\nOUTP,,5\nSOLU,,,1E-12,1E-12\n"),
                      true);
    ASSERT_TRUE(c->built);
    const TsssResult r = RunTsss(*c);
    ASSERT_EQ(r.summary.status, SolveStatus::kCompleted) << JoinLines(r.summary.messages);
    EXPECT_EQ(CountMessages(r.summary.messages, "STEP SIZE REDUCED"), 0)
        << JoinLines(r.summary.messages);
    EXPECT_EQ(CountMessages(r.summary.messages, "MITOSIS"), 4);
    EXPECT_EQ(r.steps, static_cast<int>(std::lround(100.0 / run.dt)));
    ASSERT_EQ(r.frames.size(), run.frames);
    const double worst = CheckVerticalLine(r, 20.0, 0.5);
    EXPECT_EQ(ActiveCount(r.state), 6);
    EXPECT_LE(r.summary.iterations, run.max_iterations);
    std::printf(
        "payout DT %g: %d steps, %d Newton iterations (%.2f a step), largest end depth "
        "error %.3g L\n",
        run.dt, r.steps, r.summary.iterations, static_cast<double>(r.summary.iterations) / r.steps,
        worst);
  }
}

TEST(TsssTest, ReeledInVerticalLineEndDepthIsTheElasticHangingLength) {
  // The reverse: 70 m reeled in at 0.5 m/s to 20 m, five reel-in merges (7.1.11 note 1: the
  // payout element below AMAXL merges into the one before it, whose outer node takes the
  // payout node's place). Steps of 25 mm, 1 m and 12.5 m (12.5 m: two merges in one step, the
  // line carried by more than the payout element's own length). The end depth is the closed
  // form L + (W L + w L²/2)/EA with L = 70 − 0.5 t at every output.
  struct Run {
    double dt;
    std::size_t frames;
  };
  for (const Run& run : {Run{0.05, 21u}, Run{2.0, 18u}, Run{25.0, 5u}}) {
    SCOPED_TRACE("DT " + std::to_string(run.dt));
    auto c = LoadDeck(ReelInDeck(run.dt), true);
    ASSERT_TRUE(c->built);
    const TsssResult r = RunTsss(*c);
    ASSERT_EQ(r.summary.status, SolveStatus::kCompleted) << JoinLines(r.summary.messages);
    EXPECT_EQ(CountMessages(r.summary.messages, "STEP SIZE REDUCED"), 0)
        << JoinLines(r.summary.messages);
    EXPECT_EQ(CountMessages(r.summary.messages, "REEL-IN"), 5);
    ASSERT_EQ(r.frames.size(), run.frames);
    const double worst = CheckVerticalLine(r, 70.0, -0.5);
    EXPECT_EQ(ActiveCount(r.state), 2);  // 20 m: element 1 and the payout element 2
    // The payout node is node 2's outer node, at the origin (the codes of node 8 passed on).
    EXPECT_EQ(r.state.positions.segment<3>(6).norm(), 0.0);
    EXPECT_EQ(r.state.fixity[6], model::Constraint::kFixed);
    std::printf(
        "reel-in DT %g: %d steps, %d Newton iterations (%.2f a step), largest end depth "
        "error %.3g L\n",
        run.dt, r.steps, r.summary.iterations, static_cast<double>(r.summary.iterations) / r.steps,
        worst);
  }
}

void CheckPayoutInCurrent(const std::string& tsss_solu, const char* label, int* reductions) {
  // Payout from the top of a line hanging in a 0.5 m/s current (ramped in over 40 s), the
  // line inclined and curved by the drag: 0.5 m/s for 60 s, down to 0 at 80 s (35 m paid out,
  // 55 m of line, two mitoses), DT 20 s (10 m a step, 250 times the payout element's
  // stretch), then held to 1400 s. At the end the line is at rest (the backward-Euler node
  // velocities decay by about 0.74 a step: C/(C + K Δt) with C/K about 57 s), so it must be
  // the static LIVE solution of the same line in the same current: compared with a LIVE on the
  // TSSS's grown model started from the line hanging straight down at its unstretched lengths.
  auto c = LoadDeck(PayoutLineDeck(true,
                                   "TSSS\nTIME,20,1400\nCURR,1,1,1\nPAYO,3,2,.5,10,5,,,2\n"
                                   "OUTP,,20\n" +
                                       tsss_solu + "LIVE\nCURR,1,1,1\nSOLU,MNR,,1E-10,1E-10\n"),
                    true);
  ASSERT_TRUE(c->built);
  const TsssResult r = RunTsss(*c);
  ASSERT_EQ(r.summary.status, SolveStatus::kCompleted) << JoinLines(r.summary.messages);
  *reductions = CountMessages(r.summary.messages, "STEP SIZE REDUCED");
  EXPECT_EQ(CountMessages(r.summary.messages, "MITOSIS"), 2);
  ASSERT_TRUE(r.grown_model);
  const model::Model& grown = *r.grown_model;
  double paid = 0.0;
  for (int e = 0; e < r.state.unstretched_lengths.size(); ++e) {
    if (r.state.active[static_cast<std::size_t>(e)]) paid += r.state.unstretched_lengths[e];
  }
  EXPECT_NEAR(paid, 55.0, 1e-9);
  // The line hangs inclined downstream (+X) from the payout point: the end 25 m off.
  EXPECT_GT(r.state.positions[0], 20.0);
  // The independent LIVE: every active node straight below the payout node at the
  // unstretched distance along the line.
  model::State start = r.state;
  int top = -1;
  for (int n = 0; n < grown.node_count(); ++n) {
    bool fixed = start.fixity[static_cast<std::size_t>(3 * n)] != model::Constraint::kFree;
    bool linked = false;
    for (int e = 0; e < grown.element_count(); ++e) {
      const model::Element& el = grown.elements[static_cast<std::size_t>(e)];
      if (start.active[static_cast<std::size_t>(e)] &&
          (el.nodes[0].index() == n || el.nodes[1].index() == n)) {
        linked = true;
      }
    }
    if (fixed && linked) top = n;
  }
  ASSERT_GE(top, 0);
  std::vector<bool> placed(static_cast<std::size_t>(grown.node_count()), false);
  placed[static_cast<std::size_t>(top)] = true;
  for (bool more = true; more;) {
    more = false;
    for (int e = 0; e < grown.element_count(); ++e) {
      const model::Element& el = grown.elements[static_cast<std::size_t>(e)];
      if (!start.active[static_cast<std::size_t>(e)]) continue;
      const int a = el.nodes[0].index(), b = el.nodes[1].index();
      const bool pa = placed[static_cast<std::size_t>(a)], pb = placed[static_cast<std::size_t>(b)];
      if (pa == pb) continue;
      const int from = pa ? a : b, to = pa ? b : a;
      start.positions.segment<3>(3 * to) = start.positions.segment<3>(3 * from) -
                                           Eigen::Vector3d(0.0, 0.0, start.unstretched_lengths[e]);
      placed[static_cast<std::size_t>(to)] = true;
      more = true;
    }
  }
  const StaticResult live = SolveStatic(grown, c->sao(2), StaticContext{}, start);
  ASSERT_EQ(live.summary.status, SolveStatus::kConverged) << JoinLines(live.summary.messages);
  double diff = 0.0;
  for (int e = 0; e < grown.element_count(); ++e) {
    if (!r.state.active[static_cast<std::size_t>(e)]) continue;
    const model::Element& el = grown.elements[static_cast<std::size_t>(e)];
    for (const model::NodeId n : el.nodes) {
      diff = std::max(diff, (r.state.positions.segment<3>(3 * n.index()) -
                             live.state.positions.segment<3>(3 * n.index()))
                                .norm());
    }
  }
  std::printf(
      "in current (%s): %d steps, %d Newton iterations, LIVE %d iterations, largest node "
      "distance TSSS - LIVE %.3g m\n",
      label, r.steps, r.summary.iterations, live.summary.iterations, diff);
  EXPECT_LT(diff, 1e-6);
}

TEST(TsssTest, PaidOutLineInCurrentEndsAtTheStaticSolution) {
  int reductions = -1;
  CheckPayoutInCurrent("SOLU,,,1E-10,1E-10\n", "LMITER 200", &reductions);
  EXPECT_EQ(reductions, 0);
}

TEST(TsssTest, FailedPayoutStepIsUndoneWithItsMitosis) {
  // The same run with LMITER 6 (KONVRT 8). The first step (0 to 20 s) converges only at reduced
  // steps and reaches 20 s. The step from 20 s, whose mitosis PredictPayout performs before the
  // iteration (element 2 at 30 m > AMAXL + 10), converges neither in 6 iterations nor at any of
  // its 8 halvings. Every failed attempt is undone (the Payout's snapshot, the problem and the
  // model before the mitosis). So the run ends with the state at 20 s as it was: no mitosis,
  // node 3 still the reserved payout node, element 2 at 20 m, no grown model, and no message
  // of a mitosis that did not happen. (With LMITER 14 this failed before the damping matrix
  // carried the drag's element blocks whole; now that step converges.)
  auto c = LoadDeck(PayoutLineDeck(true,
                                   "TSSS\nTIME,20,1400\nCURR,1,1,1\nPAYO,3,2,.5,10,5,,,2\n"
                                   "OUTP,,20\nSOLU,,,1E-10,1E-10,,,,,,,,6,8\n"),
                    true);
  ASSERT_TRUE(c->built);
  const TsssResult r = RunTsss(*c);
  EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
  EXPECT_GE(CountMessages(r.summary.messages, "STEP SIZE REDUCED"), 8);
  EXPECT_EQ(CountMessages(r.summary.messages, "MITOSIS"), 0) << JoinLines(r.summary.messages);
  ASSERT_FALSE(r.summary.messages.empty());
  const std::string last = r.summary.messages.back();
  EXPECT_EQ(last.rfind("DIVERGENCE ON STEP " + std::to_string(r.steps + 1) + " AT T = 20.000", 0),
            0u)
      << last;
  EXPECT_EQ(r.state.time, 20.0);
  EXPECT_FALSE(r.grown_model);
  EXPECT_EQ(ActiveCount(r.state), 2);
  EXPECT_NEAR(r.state.unstretched_lengths[1], 20.0, 1e-12);
  EXPECT_EQ(r.state.fixity[6], model::Constraint::kPayoutReserved);
  EXPECT_TRUE(r.state.positions.allFinite());
  ASSERT_EQ(r.frames.size(), 3u);  // 0, 20 and the final state (20)
  EXPECT_EQ(r.frames[1].state.positions, r.state.positions);
}

}  // namespace
}  // namespace seadyn::solve
