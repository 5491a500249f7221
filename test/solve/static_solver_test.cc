// Tests of the static solver (include/seadyn/solve/static_solver.h): MNR, RFB and SLI on
// decks read with deck::ReadDeck and built with model::BuildModel, against closed forms and
// hand calculations; the section 10.3 messages compared exactly.

#include "seadyn/solve/static_solver.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../deck_case.h"
#include "../sao_shims.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/reader.h"
#include "seadyn/model/builder.h"

namespace seadyn::solve {
namespace {

using Case = test_support::DeckCase;

std::unique_ptr<Case> Load(const std::string& text) { return test_support::LoadDeck(text); }

std::vector<StaticResult> RunAll(const Case& c) { return test_support::RunStaticSaos(c); }

std::string Join(const std::vector<std::string>& v) { return test_support::JoinLines(v); }

Eigen::Vector3d Position(const model::State& s, int node) {
  return s.positions.segment<3>(3 * (node - 1));
}

Eigen::Vector3d ReactionAt(const StaticResult& r, int node) {
  for (const Reaction& rc : r.reactions) {
    if (rc.node.number == node) return rc.force;
  }
  ADD_FAILURE() << "no reaction at node " << node;
  return Eigen::Vector3d::Zero();
}

void ExpectAllFinite(const StaticResult& r) {
  for (const Frame& f : r.frames) {
    EXPECT_TRUE(std::isfinite(f.load_factor));
    EXPECT_TRUE(f.state.positions.allFinite());
    EXPECT_TRUE(f.state.tensions.allFinite());
    for (const Reaction& rc : f.reactions) EXPECT_TRUE(rc.force.allFinite());
  }
  EXPECT_TRUE(r.state.positions.allFinite());
  EXPECT_TRUE(std::isfinite(r.summary.residual));
}

// ---------------------------------------------------------------------------------------------
// A vertical line of n elements, length L, hanging from node n+1 (fixed, at the origin) with a
// body of weight W at node 1 (IDIR = -2: gravity in -Y; no fluid). `mate` is the MATE record,
// `elem1` the first ELEM record's words after the material (KOMP, KSKP, ISIGO, SIG, ...).

constexpr double kLength = 10.0;
constexpr double kBodyWeight = 10.0;
constexpr double kLineWeight = 0.5;  // G3

std::string VerticalLine(int n, const std::string& mate, const std::string& elem1_tail,
                         const std::string& saos, const std::string& last_tail = "") {
  std::string t =
      "VERTICAL LINE;\nPROB\n" + std::to_string(n + 1) + "," + std::to_string(n) + ",-2\n";
  t += "MATE\n" + mate + "\n";
  t += "BODY\n1,,-10,1\n";
  t += "NODE\n1,,0,-10,0\n" + std::to_string(n + 1) + "," + (n > 1 ? "1" : "") + ",0,0,0,1,1,1\n";
  t += "ELEM\n1,1,2,,1" + elem1_tail + "\n";
  if (n > 1) {
    t += std::to_string(n) + "," + std::to_string(n) + "," + std::to_string(n + 1) + ",,1" +
         last_tail + "\n";
  }
  t += "BLOC\n1,1\n";
  t += saos;
  t += "END\n";
  return t;
}

/// Element i (1 at the bottom) carries T_i = W + (i - 1/2) w l0 (weights lumped half to each
/// end node); the top reaction is W + w L whatever n.
double ExactTension(int n, int i) {
  const double l0 = kLength / n;
  return kBodyWeight + (i - 0.5) * kLineWeight * l0;
}

TEST(StaticSolverTest, VerticalLinePowerLawIsExactForAnyElementCount) {
  for (int n : {1, 2, 5, 13}) {
    // EA = 1000, linear (b = 1); ISIGO 1: unstretched at the node positions, no tension.
    auto c = Load(
        VerticalLine(n, "1,,0.1,0.5,1,W8,0,1000,1", ",W8,1", "DEAD\nSOLU,,.001,1e-11,1e-11\n"));
    ASSERT_TRUE(c->built);
    const std::vector<StaticResult> r = RunAll(*c);
    ASSERT_EQ(r.size(), 1u);
    ASSERT_EQ(r[0].summary.status, SolveStatus::kConverged) << Join(r[0].summary.messages);
    EXPECT_EQ(Join(r[0].summary.messages), "");
    double stretch = 0.0;
    for (int i = 1; i <= n; ++i) stretch += (kLength / n) * ExactTension(n, i) / 1000.0;
    const double y1 = Position(r[0].state, 1).y();
    EXPECT_NEAR(-y1, kLength + stretch, 1e-6 * stretch) << "n = " << n;
    // The closed form of the continuous line is the same here: L/EA (W + wL/2).
    EXPECT_NEAR(stretch, kLength / 1000.0 * (kBodyWeight + kLineWeight * kLength / 2), 1e-12);
    const Eigen::Vector3d top = ReactionAt(r[0], n + 1);
    const double w_total = kBodyWeight + kLineWeight * kLength;
    EXPECT_NEAR(top.y(), w_total, 1e-6 * w_total) << "n = " << n;
    EXPECT_NEAR(top.x(), 0.0, 1e-12);
    EXPECT_NEAR(top.z(), 0.0, 1e-12);
    for (int i = 1; i <= n; ++i) {
      EXPECT_NEAR(r[0].state.tensions[i - 1], ExactTension(n, i), 1e-6 * ExactTension(n, i));
    }
    ExpectAllFinite(r[0]);
  }
}

TEST(StaticSolverTest, VerticalLineNonlinearPowerLawIsExact) {
  // T = a eps^2 (b = 2), a = 1e5; ISIGO 0 with SIG 5 on every element: l0 = l/(1 + eps(5)).
  for (int n : {1, 4, 9}) {
    auto c = Load(VerticalLine(n, "1,,0.1,0.5,1,W8,0,1e5,2", ",W8,0,5",
                               "DEAD\nSOLU,,,1e-11,1e-11\n", ",W9,5"));
    ASSERT_TRUE(c->built);
    const std::vector<StaticResult> r = RunAll(*c);
    ASSERT_EQ(r[0].summary.status, SolveStatus::kConverged) << Join(r[0].summary.messages);
    double length = 0.0;
    for (int i = 1; i <= n; ++i) {
      const double l0 = c->built->state.unstretched_lengths[i - 1];
      // The weight of element i is w l0_i; all l0 are equal here (same SIG, same spacing).
      const double t = kBodyWeight + (i - 0.5) * kLineWeight * l0;
      length += l0 * (1.0 + std::sqrt(t / 1e5));
    }
    EXPECT_NEAR(-Position(r[0].state, 1).y(), length, 1e-6 * (length - kLength));
    double w_total = kBodyWeight;
    for (int i = 0; i < n; ++i) w_total += kLineWeight * c->built->state.unstretched_lengths[i];
    EXPECT_NEAR(ReactionAt(r[0], n + 1).y(), w_total, 1e-6 * w_total);
  }
}

TEST(StaticSolverTest, VerticalLineTableLawIsExact) {
  // Table (T, eps): (0, 0), (10, 0.01), (30, 0.015): eps = T/1000 up to 10, then
  // 0.01 + (T - 10)/4000.
  const std::string mate = "1,,0.1,0.5,1,W8,3,0,0,W13,10,0.01,30,0.015";
  auto strain = [](double t) { return t <= 10.0 ? t / 1000.0 : 0.01 + (t - 10.0) / 4000.0; };
  for (int n : {1, 3, 8}) {
    auto c = Load(VerticalLine(n, mate, ",W8,1", "DEAD\nSOLU,,.001,1e-11,1e-11\n"));
    ASSERT_TRUE(c->built);
    const std::vector<StaticResult> r = RunAll(*c);
    ASSERT_EQ(r[0].summary.status, SolveStatus::kConverged) << Join(r[0].summary.messages);
    double stretch = 0.0;
    for (int i = 1; i <= n; ++i) stretch += (kLength / n) * strain(ExactTension(n, i));
    EXPECT_NEAR(-Position(r[0].state, 1).y(), kLength + stretch, 1e-6 * stretch) << n;
    const double w_total = kBodyWeight + kLineWeight * kLength;
    EXPECT_NEAR(ReactionAt(r[0], n + 1).y(), w_total, 1e-6 * w_total);
  }
}

// ---------------------------------------------------------------------------------------------
// A two-element V: supports at (-a, 0) and (a, 0), the apex node 2 at (0, -b) loaded by P down.

/// Hand calculation: by symmetry each element carries T = P/(2 sin t), t the angle below the
/// horizontal, with l = a/cos t = l0 (1 + T/EA). Solved for t by bisection.
double VAngle(double a, double l0, double ea, double p) {
  auto f = [&](double t) { return a / std::cos(t) - l0 * (1.0 + p / (2.0 * std::sin(t)) / ea); };
  double lo = 1e-6;
  double hi = 1.5;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (f(lo) * f(mid) <= 0.0) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return 0.5 * (lo + hi);
}

std::string VDeck(const std::string& sao) {
  // IDIR = 0: no gravity; l0 = 5 (ISIGO 1 at the node distances: (3, -4) -> 5).
  return "V;\nPROB\n3,2,0\nMATE\n1,,0.1,0,1,W8,0,2000,1\n"
         "NODE\n1,,-3,0,0,1,1,1\n2,,0,-4,0,0,0,1\n3,,3,0,0,1,1,1\n"
         "ELEM\n1,1,2,,1,W8,1,50\n2,2,3,,1\n" +
         sao + "END\n";
}

TEST(StaticSolverTest, TwoElementVMatchesHandCalculation) {
  const double p = 300.0;
  auto c = Load(VDeck("DEAD\nLOAD,1,0,-300,0,2\nSOLU,,,1e-12,1e-12\n"));
  ASSERT_TRUE(c->built);
  const std::vector<StaticResult> r = RunAll(*c);
  ASSERT_EQ(r[0].summary.status, SolveStatus::kConverged) << Join(r[0].summary.messages);
  const double t = VAngle(3.0, 5.0, 2000.0, p);
  const double tension = p / (2.0 * std::sin(t));
  const Eigen::Vector3d x2 = Position(r[0].state, 2);
  EXPECT_NEAR(x2.x(), 0.0, 1e-10);
  EXPECT_NEAR(x2.y(), -3.0 * std::tan(t), 1e-9);
  EXPECT_NEAR(r[0].state.tensions[0], tension, 1e-8 * tension);
  EXPECT_NEAR(r[0].state.tensions[1], tension, 1e-8 * tension);
  // Support reactions: each carries half the load upwards and the horizontal pull.
  const Eigen::Vector3d r1 = ReactionAt(r[0], 1);
  const Eigen::Vector3d r3 = ReactionAt(r[0], 3);
  EXPECT_NEAR(r1.y(), p / 2, 1e-8 * p);
  EXPECT_NEAR(r3.y(), p / 2, 1e-8 * p);
  EXPECT_NEAR(r1.x(), -tension * std::cos(t), 1e-8 * p);
  EXPECT_NEAR(r3.x(), tension * std::cos(t), 1e-8 * p);
  // Loads + reactions sum to zero (node 2's Z is fixed: its reaction is zero there).
  const Eigen::Vector3d sum = r1 + r3 + ReactionAt(r[0], 2) + Eigen::Vector3d(0, -p, 0);
  EXPECT_NEAR(sum.norm(), 0.0, 1e-8 * p);
}

TEST(StaticSolverTest, MethodsAgreeOnALinearProblem) {
  // The vertical line with a linear law is a linear problem in Y: one SLI or RFB step from the
  // unstretched state is exact, as is MNR.
  std::vector<double> y;
  for (const char* method : {"MNR", "RFB", "SLI"}) {
    auto c = Load(VerticalLine(6, "1,,0.1,0.5,1,W8,0,1000,1", ",W8,1,3",
                               std::string("DEAD\nSOLU,") + method + ",,1e-11,1e-11\nSTEP,4\n",
                               ",W9,3"));
    ASSERT_TRUE(c->built);
    const std::vector<StaticResult> r = RunAll(*c);
    ASSERT_FALSE(r[0].summary.failed()) << method << "\n" << Join(r[0].summary.messages);
    EXPECT_EQ(r[0].summary.status,
              std::string(method) == "MNR" ? SolveStatus::kConverged : SolveStatus::kCompleted);
    y.push_back(Position(r[0].state, 1).y());
  }
  EXPECT_NEAR(y[1], y[0], 1e-9);
  EXPECT_NEAR(y[2], y[0], 1e-9);
}

TEST(StaticSolverTest, RfbApproachesMnrOnTheV) {
  // Geometrically nonlinear: RFB's residual feedback keeps it near the MNR answer; SLI drifts.
  auto run = [](const char* solu, const char* step) {
    auto c = Load(VDeck(std::string("DEAD\nLOAD,1,0,-300,0,2\nLVAR,1\n") + solu + step));
    return RunAll(*c)[0];
  };
  const StaticResult mnr = run("SOLU,MNR,,1e-12,1e-12\n", "STEP,5\n");
  const StaticResult rfb = run("SOLU,RFB\n", "STEP,40\n");
  const StaticResult sli = run("SOLU,SLI\n", "STEP,40\n");
  ASSERT_EQ(mnr.summary.status, SolveStatus::kConverged) << Join(mnr.summary.messages);
  ASSERT_EQ(rfb.summary.status, SolveStatus::kCompleted) << Join(rfb.summary.messages);
  ASSERT_EQ(sli.summary.status, SolveStatus::kCompleted) << Join(sli.summary.messages);
  const double y = Position(mnr.state, 2).y();
  const double e_rfb = std::abs(Position(rfb.state, 2).y() - y);
  const double e_sli = std::abs(Position(sli.state, 2).y() - y);
  EXPECT_LT(e_rfb, 1e-3 * std::abs(y));
  EXPECT_LT(e_rfb, e_sli);
}

TEST(StaticSolverTest, OutputFramesFollowNipr) {
  auto frames = [](const std::string& extra) {
    auto c = Load(VDeck("DEAD\nLOAD,1,0,-300,0,2\nLVAR,1\n" + extra));
    const StaticResult r = RunAll(*c)[0];
    EXPECT_FALSE(r.summary.failed()) << Join(r.summary.messages);
    std::vector<double> l;
    for (const Frame& f : r.frames) l.push_back(f.load_factor);
    return l;
  };
  EXPECT_EQ(frames("STEP,4\n"), (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(frames("STEP,4\nOUTP,1\n"), (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
  EXPECT_EQ(frames("STEP,4\nOUTP,2\n"), (std::vector<double>{0.0, 0.5, 1.0}));
  // NSTUP 3: the first step (1/2) in substeps 1/12, 2/12, 3/12 of... (1, 2, 3)/6 of 1/2.
  const std::vector<double> l = frames("STEP,2,3\nOUTP,1\n");
  ASSERT_EQ(l.size(), 5u);
  EXPECT_NEAR(l[1], 0.5 / 6, 1e-15);
  EXPECT_NEAR(l[2], 0.5 * 3 / 6, 1e-15);
  EXPECT_NEAR(l[3], 0.5, 1e-15);
  EXPECT_EQ(l[4], 1.0);
}

TEST(StaticSolverTest, ContinuedSaoResumesFromItsSavedLoadFactor) {
  // The V loaded in 4 steps with node 3 moved (ramped): the run stopped at λ = 0.5 (its frame,
  // as a REST record stores it: state.time = 0.5) and continued from there with
  // StaticContext::start_load_factor gives the uninterrupted run's frames and final state.
  auto c = Load(
      VDeck("DEAD\nLOAD,1,0,-300,0,2\nLVAR,1\nMOVE,3,1,1,1\nSTEP,4\nOUTP,1\nSOLU,,,1e-12,1e-12\n"));
  ASSERT_TRUE(c->built);
  const StaticResult full = RunAll(*c)[0];
  ASSERT_EQ(full.summary.status, SolveStatus::kConverged) << Join(full.summary.messages);
  ASSERT_EQ(full.frames.size(), 5u);
  const model::State saved = full.frames[2].state;
  ASSERT_EQ(saved.time, 0.5);
  for (deck::SolutionMethod method : {deck::SolutionMethod::kMnr, deck::SolutionMethod::kVrr}) {
    deck::Sao sao = c->sao(0);
    sao.method = method;
    if (method == deck::SolutionMethod::kVrr) sao.solu->rerr = sao.solu->derr = 1e-10;
    StaticContext ctx;
    ctx.start_load_factor = saved.time;
    const StaticResult cont = SolveStatic(c->model(), sao, ctx, saved);
    ASSERT_EQ(cont.summary.status, SolveStatus::kConverged) << Join(cont.summary.messages);
    std::vector<double> l;
    for (const Frame& f : cont.frames) l.push_back(f.load_factor);
    EXPECT_EQ(l, (std::vector<double>{0.5, 0.75, 1.0})) << deck::Keyword(method);
    EXPECT_DOUBLE_EQ(Position(cont.state, 3).x(), 4.0);  // start 3 + λ·1, not 3.5 + λ·1
    EXPECT_NEAR((cont.state.positions - full.state.positions).norm(), 0.0, 1e-7)
        << deck::Keyword(method);
    EXPECT_EQ(cont.state.fixity[6], model::Constraint::kFixed);
  }
}

// ---------------------------------------------------------------------------------------------
// Constraints

TEST(StaticSolverTest, MoveImposesTheDisplacementAndRestoresTheCode) {
  // The V with node 3 moved 1 to the right (ramped): its X follows, and after the SAO node 3's
  // X constraint code (1) is back; node 2 settles in between.
  auto c = Load(VDeck("DEAD\nLOAD,1,0,-300,0,2\nMOVE,3,1,1,1\nSTEP,2\nSOLU,,,1e-12,1e-12\n"));
  ASSERT_TRUE(c->built);
  const StaticResult r = RunAll(*c)[0];
  ASSERT_EQ(r.summary.status, SolveStatus::kConverged) << Join(r.summary.messages);
  EXPECT_DOUBLE_EQ(Position(r.state, 3).x(), 4.0);
  EXPECT_NEAR(Position(r.state, 2).x(), 0.5, 1e-9);
  const double t = VAngle(3.5, 5.0, 2000.0, 300.0);
  EXPECT_NEAR(Position(r.state, 2).y(), -3.5 * std::tan(t), 1e-9);
  EXPECT_EQ(r.state.fixity[6], model::Constraint::kFixed);
}

TEST(StaticSolverTest, MoveRelativeToTheStartOfTheSao) {
  // Two SAOs, each moving node 3 by +0.5 in X with the motion held (MVC 0): the second starts
  // from where the first left it.
  auto c =
      Load(VDeck("DEAD\nLOAD,1,0,-300,0,2\nMOVE,3,1,0,0.5\n"
                 "LIVE\nLOAD,1,0,-300,0,2\nMOVE,3,1,0,0.5\n"));
  ASSERT_TRUE(c->built);
  const std::vector<StaticResult> r = RunAll(*c);
  ASSERT_EQ(r[1].summary.status, SolveStatus::kConverged) << Join(r[1].summary.messages);
  EXPECT_DOUBLE_EQ(Position(r[0].state, 3).x(), 3.5);
  EXPECT_DOUBLE_EQ(Position(r[1].state, 3).x(), 4.0);
}

TEST(StaticSolverTest, FixAndFreePersist) {
  // FIX 21 (node 2 X) in DEAD: a reaction appears there under a sideways load; the code stays 1
  // in the next SAO, where FREE 21 releases it and node 2 swings sideways.
  auto c =
      Load(VDeck("DEAD\nLOAD,1,20,-300,0,2\nFIX,,21\nSOLU,,,1e-12,1e-12\n"
                 "LIVE\nLOAD,1,20,-300,0,2\nFREE,21\nSOLU,,,1e-12,1e-12\n"));
  ASSERT_TRUE(c->built);
  const std::vector<StaticResult> r = RunAll(*c);
  ASSERT_EQ(r[0].summary.status, SolveStatus::kConverged) << Join(r[0].summary.messages);
  ASSERT_EQ(r[1].summary.status, SolveStatus::kConverged) << Join(r[1].summary.messages);
  EXPECT_DOUBLE_EQ(Position(r[0].state, 2).x(), 0.0);
  EXPECT_NEAR(ReactionAt(r[0], 2).x(), -20.0, 1e-8);
  EXPECT_EQ(r[0].state.fixity[3], model::Constraint::kFixed);
  EXPECT_EQ(r[1].state.fixity[3], model::Constraint::kFree);
  EXPECT_GT(Position(r[1].state, 2).x(), 0.01);
}

TEST(StaticSolverTest, NodeRestsOnTheBottomAndIsReleasedWhenPulledUp) {
  // Node 1 (a 10 lb body) hangs from node 2 by a line 12 long but starts 10 below it, on the
  // bottom (limit 1 at Y = -10, JANCR 3): it rests there, the line slack. The LIVE lifts node 2
  // by 5: once the line is taut the limit is released and node 1 hangs free.
  const std::string text =
      "BOTTOM;\nPROB\n2,1,-2\nMATE\n1,,0.1,0,1,W8,0,1000,1\nBODY\n1,,-10,1\nLIMI\n1,-10,,,3\n"
      "NODE\n1,,0,-10,0\n2,,0,0,0,1,1,1\nELEM\n1,1,2,,1,W8,2,,12\nBLOC\n1,1\nLLOC\n1,1\n"
      "DEAD\nSOLU,,,1e-12,1e-12\n"
      "LIVE\nMOVE,2,0,0,0,1,1,5\nSTEP,10\nSOLU,,,1e-12,1e-12\nEND\n";
  auto c = Load(text);
  ASSERT_TRUE(c->built);
  const std::vector<StaticResult> r = RunAll(*c);
  ASSERT_EQ(r[0].summary.status, SolveStatus::kConverged) << Join(r[0].summary.messages);
  EXPECT_DOUBLE_EQ(Position(r[0].state, 1).y(), -10.0);
  EXPECT_EQ(r[0].state.tensions[0], 0.0);
  EXPECT_NEAR(ReactionAt(r[0], 1).y(), 10.0, 1e-12);  // the bottom carries the body
  EXPECT_EQ(r[0].state.fixity[1], model::Constraint::kFixed);
  ASSERT_EQ(r[1].summary.status, SolveStatus::kConverged) << Join(r[1].summary.messages);
  EXPECT_EQ(r[1].state.fixity[0], model::Constraint::kFree);
  EXPECT_EQ(r[1].state.fixity[1], model::Constraint::kFree);
  EXPECT_EQ(r[1].state.fixity[2], model::Constraint::kFree);
  EXPECT_NEAR(Position(r[1].state, 1).y(), 5.0 - 12.0 * (1.0 + 10.0 / 1000.0), 1e-9);
  EXPECT_NEAR(r[1].state.tensions[0], 10.0, 1e-9);
  EXPECT_NEAR(ReactionAt(r[1], 2).y(), 10.0, 1e-9);
}

TEST(StaticSolverTest, FreeNodeLandsOnTheBottom) {
  // The V's apex would sink to Y = -4.9 under its load; a bottom limit at Y = -4.5 (JANCR 1)
  // stops it there and carries the rest of the load.
  const std::string text =
      "V;\nPROB\n3,2,-2\nMATE\n1,,0.1,0,1,W8,0,2000,1\nLIMI\n1,-4.5,,,1\n"
      "NODE\n1,,-3,0,0,1,1,1\n2,,0,-4,0,0,0,1\n3,,3,0,0,1,1,1\n"
      "ELEM\n1,1,2,,1,W8,1,50\n2,2,3,,1\nLLOC\n1,2\n"
      "DEAD\nLOAD,1,0,-3000,0,2\nSOLU,,,1e-12,1e-12\nEND\n";
  auto c = Load(text);
  ASSERT_TRUE(c->built);
  const StaticResult r = RunAll(*c)[0];
  ASSERT_EQ(r.summary.status, SolveStatus::kConverged) << Join(r.summary.messages);
  EXPECT_DOUBLE_EQ(Position(r.state, 2).y(), -4.5);
  // Tension from the geometry: l = sqrt(9 + 4.5^2), T = EA (l/5 - 1).
  const double l = std::sqrt(9.0 + 4.5 * 4.5);
  const double t = 2000.0 * (l / 5.0 - 1.0);
  EXPECT_NEAR(r.state.tensions[0], t, 1e-8 * t);
  EXPECT_NEAR(ReactionAt(r, 2).y(), 3000.0 - 2.0 * t * 4.5 / l, 1e-7);
  EXPECT_EQ(r.state.fixity[4], model::Constraint::kFixed);
}

TEST(StaticSolverTest, RfbDividesAStepAtALimit) {
  const std::string text =
      "V;\nPROB\n3,2,-2\nMATE\n1,,0.1,0,1,W8,0,2000,1\nLIMI\n1,-4.5,,,1\n"
      "NODE\n1,,-3,0,0,1,1,1\n2,,0,-4,0,0,0,1\n3,,3,0,0,1,1,1\n"
      "ELEM\n1,1,2,,1,W8,1,50\n2,2,3,,1\nLLOC\n1,2\n"
      "DEAD\nLOAD,1,0,-3000,0,2\nLVAR,1\nSOLU,RFB\nSTEP,4\nEND\n";
  auto c = Load(text);
  ASSERT_TRUE(c->built);
  const StaticResult r = RunAll(*c)[0];
  ASSERT_EQ(r.summary.status, SolveStatus::kCompleted) << Join(r.summary.messages);
  ASSERT_FALSE(r.summary.messages.empty());
  EXPECT_EQ(r.summary.messages[0].rfind("DIVIDED STEP SIZES ", 0), 0u) << r.summary.messages[0];
  EXPECT_DOUBLE_EQ(Position(r.state, 2).y(), -4.5);
}

// ---------------------------------------------------------------------------------------------
// Bad states

TEST(StaticSolverTest, FreeRigidBodyMotionFailsDecomposition) {
  // The V with its supports free in Z: nothing holds the structure in Z.
  auto c = Load(
      "V;\nPROB\n3,2,0\nMATE\n1,,0.1,0,1,W8,0,2000,1\n"
      "NODE\n1,,-3,0,0,1,1,0\n2,,0,-4,0,0,0,0\n3,,3,0,0,1,1,0\n"
      "ELEM\n1,1,2,,1,W8,1,50\n2,2,3,,1\n"
      "DEAD\nLOAD,1,0,-300,0,2\nSOLU,RFB\nEND\n");
  ASSERT_TRUE(c->built);
  const StaticResult r = RunAll(*c)[0];
  EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
  // The Z rows of nodes 1-3 form the rigid mode; the pivot that vanishes is the last of them
  // in the fill-reducing order (RFB terminates the case).
  EXPECT_EQ(Join(r.summary.messages),
            "EQUATION DECOMPOSITION FAILED ON ROW 6 (node 2, direction Z)\n");
  ExpectAllFinite(r);
}

TEST(StaticSolverTest, MnrDampsAnUnloadedRigidBodyMode) {
  // The same structure with MNR: the damping ladder removes the singularity (SOLU note 1) and,
  // nothing loading the free Z motion, the iterations converge with Z untouched.
  auto c = Load(
      "V;\nPROB\n3,2,0\nMATE\n1,,0.1,0,1,W8,0,2000,1\n"
      "NODE\n1,,-3,0,0,1,1,0\n2,,0,-4,0,0,0,0\n3,,3,0,0,1,1,0\n"
      "ELEM\n1,1,2,,1,W8,1,50\n2,2,3,,1\n"
      "DEAD\nLOAD,1,0,-300,0,2\nEND\n");
  ASSERT_TRUE(c->built);
  const StaticResult r = RunAll(*c)[0];
  EXPECT_EQ(r.summary.status, SolveStatus::kConverged);
  EXPECT_EQ(Join(r.summary.messages),
            "EQUATION DECOMPOSITION FAILED ON ROW 6 (node 2, direction Z)\nNEW DAMPING = 0.001\n");
  for (int node = 1; node <= 3; ++node) EXPECT_EQ(Position(r.state, node).z(), 0.0);
}

TEST(StaticSolverTest, SlackStructureWithoutDummyTensionFails) {
  // A horizontal line between fixed supports, unstretched (ISIGO 1), no tension, under gravity:
  // no lateral stiffness at all. With RFB the case is terminated on node 2's Y row.
  const std::string base =
      "SLACK;\nPROB\n3,2,-2\nMATE\n1,,0.1,0.5,1,W8,0,2000,1\n"
      "NODE\n1,,0,0,0,1,1,1\n2,,5,0,0,0,0,1\n3,,10,0,0,1,1,1\n";
  auto c = Load(base + "ELEM\n1,1,2,,1,W8,1\n2,2,3,,1\nDEAD\nSOLU,RFB\nEND\n");
  ASSERT_TRUE(c->built);
  const StaticResult r = RunAll(*c)[0];
  EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
  EXPECT_EQ(Join(r.summary.messages),
            "EQUATION DECOMPOSITION FAILED ON ROW 5 (node 2, direction Y)\n");
  ExpectAllFinite(r);
  // With dummy tensions (SIG = 100) the same deck completes.
  auto d = Load(base + "ELEM\n1,1,2,,1,W8,1,100\n2,2,3,,1\nDEAD\nSOLU,RFB\nSTEP,10\nEND\n");
  const StaticResult rd = RunAll(*d)[0];
  EXPECT_EQ(rd.summary.status, SolveStatus::kCompleted) << Join(rd.summary.messages);
  EXPECT_LT(Position(rd.state, 2).y(), 0.0);
}

TEST(StaticSolverTest, NupCorrectsForTheDragDerivativeOnTheTowedBody) {
  // Example 8.1's towed body (table 8-1 approach, table 8-5 drag written as built-ins here):
  // the final LIVE by MNR converges linearly without the drag's position derivative; NUP = 3
  // defect-correction sweeps reach the same equilibrium in fewer iterations.
  const auto deck = [](const std::string& nup) {
    return "TOWED;\nPROB\n11,10,2,,1,0,386\nFLUI\n0,0,.00252,.037\nBODY\n1,,-580.9,12\n"
           "MATE\n1,1,.35,.014112,1,W8,0,1.92E5,1\nNODE\n1,,,3360\n11,1,W6,1,1,1\n"
           "ELEM\n1,1,2,,1,W8,1\n10 10 11,,1\nBLOC;1,1\nFLOW\n1,1, 212.8\n"
           "DEAD\nSOLU,,.001\nLIVE\nCURR,1,1,1\nSOLU,RFB\nSTEP,10\n"
           "LIVE\nCURR,1\nSOLU,,,1E-10,1E-10" +
           nup + "\nEND\n";
  };
  auto a = Load(deck(""));
  auto b = Load(deck(",W11,3"));
  ASSERT_TRUE(a->built && b->built);
  const std::vector<StaticResult> ra = RunAll(*a), rb = RunAll(*b);
  ASSERT_EQ(ra[2].summary.status, SolveStatus::kConverged) << Join(ra[2].summary.messages);
  ASSERT_EQ(rb[2].summary.status, SolveStatus::kConverged) << Join(rb[2].summary.messages);
  EXPECT_LT((ra[2].state.positions - rb[2].state.positions).cwiseAbs().maxCoeff(), 1e-5);
  std::printf("towed body final LIVE: MNR %d iterations, MNR with NUP 3: %d\n",
              ra[2].summary.iterations, rb[2].summary.iterations);
  EXPECT_LT(rb[2].summary.iterations, ra[2].summary.iterations);
}

/// Example 8.1's towed body (table 8-1 deck, constant drag coefficients) up to its first
/// LIVE record, followed by `tail` (the rest of the deck after the DEAD of the hanging line).
std::string TowedBody(const std::string& tail) {
  return "TOWED BODY;\nPROB\n11,10,2,,1,1,386\nFLUI\n0,0,.00252,.037\nBODY\n1,,-580.9,12\n"
         "MATE\n1,1,.35,.014112,1,W8,0,1.92E5,1\nNODE\n1,,,3360\n11,1,W6,1,1,1\n"
         "ELEM\n1,1,2,,1,W8,1\n10 10 11,,1\nBLOC;1,1\nDRAG\n1,'1.5','0.03'\nFLOW\n1,1, 212.8\n"
         "DEAD\nSOLU,,.001,1E-10,1E-10\n" +
         tail + "END\n";
}
constexpr double kTowedCableLength = 3360.0;

double MaxDifference(const model::State& a, const model::State& b) {
  return (a.positions - b.positions).cwiseAbs().maxCoeff();
}

TEST(StaticSolverTest, MnrTakesTheHangingTowedBodyStraightIntoTheFullCurrent) {
  // From the hanging line, the full current in 1, 2 or 10 MNR steps. The first correction from
  // the hanging line is 14 element lengths (the drag against the hanging line's lateral
  // stiffness T/l): without the step-length control MNR went through states with every element
  // slack (a singular tangent, the damping ladder), and the ladder's DMU 0.001, kept for the
  // whole step, slowed the final contraction to 0.86 per iteration (200 iterations short of
  // DERR 1e-10). The equilibrium is the one RFB then MNR reaches.
  auto ref =
      Load(TowedBody("LIVE\nCURR,1,1,1\nSOLU,RFB\nSTEP,10\nLIVE\nCURR,1\nSOLU,MNR,,1e-10,1e-10\n"));
  ASSERT_TRUE(ref->built);
  const std::vector<StaticResult> rr = RunAll(*ref);
  ASSERT_EQ(rr[2].summary.status, SolveStatus::kConverged) << Join(rr[2].summary.messages);
  // The line trails: the body (node 1) well downstream.
  EXPECT_GT(Position(rr[2].state, 1).x(), 2900.0);
  for (int steps : {1, 2, 10}) {
    SCOPED_TRACE(steps);
    auto c = Load(
        TowedBody("LIVE\nCURR,1,1,1\nSTEP," + std::to_string(steps) + "\nSOLU,MNR,,1e-10,1e-10\n"));
    ASSERT_TRUE(c->built);
    const std::vector<StaticResult> r = RunAll(*c);
    ASSERT_EQ(r[1].summary.status, SolveStatus::kConverged) << Join(r[1].summary.messages);
    EXPECT_EQ(Join(r[1].summary.messages), "");
    EXPECT_LT(MaxDifference(r[1].state, rr[2].state), 1e-6 * kTowedCableLength);
  }
}

TEST(StaticSolverTest, MnrRemovesTheCurrentFromTheTowedBody) {
  // From the towed equilibrium (RFB then MNR), LIVE CURR,1,1,-1 in 2 MNR steps takes the
  // current away: the line swings back to the hanging line (the DEAD's equilibrium). Without
  // the step-length control the second step's first corrections stretched the swinging line
  // into a state with slack elements, singular even with DMU 0.1, then crept and diverged.
  auto c =
      Load(TowedBody("LIVE\nCURR,1,1,1\nSOLU,RFB\nSTEP,10\nLIVE\nCURR,1\nSOLU,MNR,,1e-10,1e-10\n"
                     "LIVE\nCURR,1,1,-1\nSTEP,2\nOUTP,1\nSOLU,MNR,,1e-10,1e-10\n"));
  ASSERT_TRUE(c->built);
  const std::vector<StaticResult> r = RunAll(*c);
  ASSERT_EQ(r[0].summary.status, SolveStatus::kConverged) << Join(r[0].summary.messages);
  ASSERT_EQ(r[2].summary.status, SolveStatus::kConverged) << Join(r[2].summary.messages);
  ASSERT_EQ(r[3].summary.status, SolveStatus::kConverged) << Join(r[3].summary.messages);
  EXPECT_EQ(Join(r[3].summary.messages), "");
  // Back to the hanging line: straight below the tow point, the same as the DEAD's.
  EXPECT_LT(MaxDifference(r[3].state, r[0].state), 1e-6 * kTowedCableLength);
  EXPECT_NEAR(Position(r[3].state, 1).x(), 0.0, 1e-6 * kTowedCableLength);
  EXPECT_GT(Position(r[2].state, 1).x(), 2900.0);
}

TEST(StaticSolverTest, MnrRetriesASingularTangentWithDamping) {
  // The same slack line with MNR: the damping ladder makes the first tangent solvable, and the
  // iterations converge to the sagged equilibrium.
  auto c = Load(
      "SLACK;\nPROB\n3,2,-2\nMATE\n1,,0.1,0.5,1,W8,0,2000,1\n"
      "NODE\n1,,0,0,0,1,1,1\n2,,5,0,0,0,0,1\n3,,10,0,0,1,1,1\n"
      "ELEM\n1,1,2,,1,W8,1\n2,2,3,,1\nDEAD\nSOLU,,,1e-10,1e-10\nEND\n");
  ASSERT_TRUE(c->built);
  const StaticResult r = RunAll(*c)[0];
  ASSERT_GE(r.summary.messages.size(), 2u) << Join(r.summary.messages);
  EXPECT_EQ(r.summary.messages[0], "EQUATION DECOMPOSITION FAILED ON ROW 5 (node 2, direction Y)");
  EXPECT_EQ(r.summary.messages[1], "NEW DAMPING = 0.001");
  EXPECT_EQ(r.summary.status, SolveStatus::kConverged) << Join(r.summary.messages);
  // Node 2 carries half the weight of each element (w l0 / 2 = 1.25 each): 2 T sin t = 2.5
  // with T = EA (l/5 - 1).
  const double y = -Position(r.state, 2).y();
  const double l = std::hypot(5.0, y);
  EXPECT_NEAR(2.0 * 2000.0 * (l / 5.0 - 1.0) * y / l, 2.5, 1e-8);
  ExpectAllFinite(r);
}

TEST(StaticSolverTest, ForcedDivergenceEndsWithTheMessage) {
  // LMITER 1 with tight bounds: every trial stops after one iteration; KONVRT 2 reductions
  // (the load ramped by LVAR).
  auto c = Load(VDeck("DEAD\nLOAD,1,0,-300,0,2\nLVAR,1\nSOLU,,,1e-14,1e-14,W13,1,2\n"));
  ASSERT_TRUE(c->built);
  const StaticResult r = RunAll(*c)[0];
  EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
  const std::vector<std::string>& m = r.summary.messages;
  ASSERT_EQ(m.size(), 6u) << Join(m);
  EXPECT_EQ(m[0].rfind("LAST TWO RESIDUAL AND DISPLACEMENT NORMS ", 0), 0u);
  EXPECT_NE(m[0].find(" KOUNT = 1"), std::string::npos);
  EXPECT_EQ(
      m[1].rfind("STEP SIZE REDUCED TO 0.5 ON INCREMENT 1 RESIDUAL AND DISPLACEMENT NORMS ", 0),
      0u);
  EXPECT_EQ(m[2].rfind("LAST TWO RESIDUAL AND DISPLACEMENT NORMS ", 0), 0u);
  EXPECT_EQ(
      m[3].rfind("STEP SIZE REDUCED TO 0.25 ON INCREMENT 1 RESIDUAL AND DISPLACEMENT NORMS ", 0),
      0u);
  EXPECT_EQ(m[4].rfind("LAST TWO RESIDUAL AND DISPLACEMENT NORMS ", 0), 0u);
  EXPECT_EQ(m[5], "DIVERGENCE ON STEP 1 AT 0.25");
  // The state is the start (nothing converged), finite.
  EXPECT_EQ(r.state.positions, c->built->state.positions);
  ExpectAllFinite(r);
}

TEST(StaticSolverTest, StepSizeGrowsBackAfterJmpdtGoodSteps) {
  // A heavy load on the V from its unstressed start: LMITER 5 is too few iterations for the
  // first step of 0.5 and its halvings down to 0.0625; after every JMPDT = 2 good steps the
  // size doubles again, back to 0.5.
  auto c = Load(
      "V;\nPROB\n3,2,0\nMATE\n1,,0.1,0,1,W8,0,2000,1\n"
      "NODE\n1,,-3,0,0,1,1,1\n2,,0,-4,0,0,0,1\n3,,3,0,0,1,1,1\n"
      "ELEM\n1,1,2,,1,W8,1\n2,2,3,,1\n"
      "DEAD\nLOAD,1,0,-3000,0,2\nLVAR,1\nSTEP,2\nSOLU,,,1e-9,1e-9,W13,5\nOUTP,1\nEND\n");
  ASSERT_TRUE(c->built);
  const StaticResult r = RunAll(*c)[0];
  ASSERT_EQ(r.summary.status, SolveStatus::kConverged) << Join(r.summary.messages);
  const std::vector<std::string>& m = r.summary.messages;
  ASSERT_EQ(m.size(), 9u) << Join(m);
  const char* const reduced[] = {"0.25", "0.125", "0.0625"};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m[2 * i].rfind("LAST TWO RESIDUAL AND DISPLACEMENT NORMS ", 0), 0u);
    EXPECT_NE(m[2 * i].find(" KOUNT = 5"), std::string::npos);
    EXPECT_EQ(m[2 * i + 1].rfind(std::string("STEP SIZE REDUCED TO ") + reduced[i] +
                                     " ON INCREMENT 1 RESIDUAL AND DISPLACEMENT NORMS ",
                                 0),
              0u);
  }
  EXPECT_EQ(m[6], "NEW STEP SIZE = 0.125");
  EXPECT_EQ(m[7], "NEW STEP SIZE = 0.25");
  EXPECT_EQ(m[8], "NEW STEP SIZE = 0.5");
  std::vector<double> l;
  for (const Frame& f : r.frames) l.push_back(f.load_factor);
  EXPECT_EQ(l, (std::vector<double>{0.0, 0.0625, 0.125, 0.25, 0.375, 0.625, 0.875, 1.0}));
  const double t = VAngle(3.0, 5.0, 2000.0, 3000.0);
  EXPECT_NEAR(Position(r.state, 2).y(), -3.0 * std::tan(t), 1e-8);
}

TEST(StaticSolverTest, ASurfaceCurrentWithoutGravityFailsClearly) {
  auto c = Load(VDeck("LIVE\nSURF,2,45\n"));
  ASSERT_TRUE(c->built);
  const StaticResult r = RunAll(*c)[0];
  EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
  EXPECT_EQ(Join(r.summary.messages),
            "LIVE subanalysis, SURF record, word 3 (CAD): headings turn about the up axis, and "
            "this problem has no gravity (IDIR on the PROB record)\n");
}

// ---------------------------------------------------------------------------------------------
// Speed: a catenary of 1,000 elements from its LINE guess to RERR = 1e-6 (optimised builds).

TEST(StaticSolverTest, ThousandElementCatenaryIsFast) {
  const int n = 1000;
  std::string t = "CATENARY;\nPROB\n" + std::to_string(n + 1) + "," + std::to_string(n) + ",-2\n";
  t += "MATE\n1,,0.1,1.0,1,W8,0,1e6,1\n";
  t += "NODE\n1,,0,0,0,1,1,1\n" + std::to_string(n + 1) + ",,800,300,0,1,1,1\n";
  t += "LINE\n" + std::to_string(n - 1) + ",1," + std::to_string(n + 1) + ",1,0,,2,1.0,1200\n";
  t += "ELEM\n1,1,2,,1,W8,1\n" + std::to_string(n) + "," + std::to_string(n) + "," +
       std::to_string(n + 1) + ",,1\n";
  t += "TENS\n1," + std::to_string(n) + ",1,1\n";
  t += "DEAD\nSOLU,,,1e-6\nEND\n";
  auto c = Load(t);
  ASSERT_TRUE(c->built) << c->diags.FormatAll();
  StaticContext ctx;
  const auto start = std::chrono::steady_clock::now();
  const StaticResult r = SolveStatic(c->model(), c->sao(0), ctx, c->built->state);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.summary.status, SolveStatus::kConverged) << Join(r.summary.messages);
  EXPECT_LE(r.summary.residual, 1e-6);
  std::printf("1000-element catenary: %d iterations, %.2f ms\n", r.summary.iterations, ms);
#ifdef NDEBUG
  EXPECT_LE(ms, 20.0);
#endif
}

}  // namespace
}  // namespace seadyn::solve
