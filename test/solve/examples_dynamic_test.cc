// The User's Manual section 8 examples through the time domain, run as
// `seadyn run` runs them (run::RunSession on the shipped decks of config/decks, TMAX and the
// output interval changed where a test needs a longer or finer run):
//  - 8.1 with 8.4's turn manoeuvre (towed_body_dynamic.sdn) runs its 30 s;
//  - 8.2 (buoy_relaxation.sdn): the released buoy returns to its DEAD equilibrium;
//  - 8.3 (anchor_last.sdn) runs to 1000 s;
//  - 8.4 as DYN (payout_dyn.sdn, table 8-8) and as TSSS (payout_tsss.sdn, table 8-9): the
//    anchor (node 4) comes to rest on the bottom, the two positions within 2 % of the line
//    length of each other.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "seadyn/run/check.h"
#include "seadyn/run/session.h"

namespace seadyn {
namespace {

std::string ReadDeck(const std::string& name) {
  std::string text, why;
  EXPECT_TRUE(run::ReadFile(std::string(SEADYN_SOURCE_DIR) + "/config/decks/" + name, &text, &why))
      << why;
  return text;
}

/// `text` with the first occurrence of `from` replaced by `to` (which must be there).
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) text.replace(p, from.size(), to);
  return text;
}

std::string Messages(const run::AnalysisResult& a) {
  std::string s;
  for (const std::string& m : a.messages) s += m + "\n";
  return s;
}

run::RunResult RunDeck(const std::string& text) {
  deck::Diagnostics diags("example.sdn");
  run::CheckedDeck checked = run::CheckDeck(text, &diags);
  EXPECT_FALSE(diags.has_errors()) << diags.FormatAll();
  run::SessionOptions options;
  options.deck_file = "example.sdn";
  options.deck_text = text;
  return run::RunSession(checked, options);
}

const model::State& Final(const run::AnalysisResult& a) { return a.frames.back().state; }

TEST(ExamplesDynamic, TowedBodyTurnRuns30Seconds) {
  const run::RunResult r = RunDeck(ReadDeck("towed_body_dynamic.sdn"));
  ASSERT_EQ(r.problems.size(), 1u);
  const run::AnalysisResult& dyn = r.problems[0].analyses.back();
  ASSERT_EQ(dyn.status, solve::SolveStatus::kCompleted) << Messages(dyn);
  EXPECT_NEAR(Final(dyn).time, 30.0, 1e-9);
  // The tow point (node 11) turned at t = 1 s: x = −212.8·(1 + 0.866·29), z = 106.4·29, less
  // the trapezoidal rule's error on the one step across the TFUN's jump (½·Δt·Δv, Δt ≈ 5 ms:
  // measured 0.063 and 0.235 in).
  const model::State& s = Final(dyn);
  EXPECT_NEAR(s.positions[30], -212.8 * (1.0 + 0.866 * 29.0), 0.5);
  EXPECT_NEAR(s.positions[32], 212.8 * 0.5 * 29.0, 0.5);
  // Physical throughout: every element within 1 % strain (the static tow is 0.3-0.4 %), the
  // body (node 1) trailing the tow point by less than the cable length.
  double max_strain = 0.0;
  for (const run::Frame& f : dyn.frames) {
    for (int e = 0; e < f.state.tensions.size(); ++e) {
      max_strain = std::max(max_strain, f.state.tensions[e] / 1.92e5);
    }
    const Eigen::Vector3d d = f.state.positions.segment<3>(0) - f.state.positions.segment<3>(30);
    EXPECT_LT(d.norm(), 3360.0 * 1.01) << "t = " << f.state.time;
  }
  std::printf("8.1 + 8.4 turn: largest strain %.5f, final body position %.2f %.2f %.2f\n",
              max_strain, s.positions[0], s.positions[1], s.positions[2]);
  EXPECT_LT(max_strain, 0.01);
}

TEST(ExamplesDynamic, BuoyReturnsToItsDeadEquilibrium) {
  // Problem 1 of table 8-6 with its DYN (DIM, estimated step) run to 1500 s, output every 5 s.
  // The buoy, released 4 ft aside, swings back about its DEAD position like an inverted
  // pendulum (period about 150 s: 0.129 lb of net buoyancy against 12.5 slug of mass and added
  // mass on 5.55 ft of line) damped by quadratic drag: the swings decay (4, 2.23, 1.58, 1.20,
  // ... 0.24 ft at 1440 s) about the DEAD equilibrium.
  std::string text = ReadDeck("buoy_relaxation.sdn");
  text = Replace(text, "TIME,,10", "TIME,,1500");
  text = Replace(text, "OUTP,,1", "OUTP,,5");
  const run::RunResult r = RunDeck(text);
  ASSERT_GE(r.problems.size(), 1u);
  const run::ProblemResult& p = r.problems[0];
  ASSERT_EQ(p.analyses.size(), 3u);
  const model::State& dead = Final(p.analyses[0]);
  const run::AnalysisResult& dyn = p.analyses[2];
  ASSERT_EQ(dyn.status, solve::SolveStatus::kCompleted) << Messages(dyn);
  EXPECT_NEAR(Final(dyn).time, 1500.0, 1e-9);
  // The turning points of the buoy's X (node 1).
  std::vector<double> extremes;
  for (std::size_t k = 1; k + 1 < dyn.frames.size(); ++k) {
    const double a = dyn.frames[k - 1].state.positions[0], b = dyn.frames[k].state.positions[0],
                 c = dyn.frames[k + 1].state.positions[0];
    if ((b - a) * (c - b) < 0.0) extremes.push_back(b);
  }
  ASSERT_GE(extremes.size(), 10u);
  for (std::size_t k = 1; k < extremes.size(); ++k) {
    EXPECT_LT(std::abs(extremes[k]), std::abs(extremes[k - 1])) << k;
    EXPECT_LT(extremes[k] * extremes[k - 1], 0.0) << k;  // alternating sides
  }
  const double last = extremes.back(), before = extremes[extremes.size() - 2];
  std::printf(
      "8.2: %zu swings, the first %.3f, the last two %.4f %.4f ft; centre %.4f (DEAD X %g)\n",
      extremes.size(), extremes.front(), before, last, 0.5 * (last + before), dead.positions[0]);
  EXPECT_LT(std::abs(last), 0.3);
  EXPECT_NEAR(0.5 * (last + before), dead.positions[0], 0.02);
}

TEST(ExamplesDynamic, AnchorLastRunsTo1000Seconds) {
  const run::RunResult r = RunDeck(ReadDeck("anchor_last.sdn"));
  ASSERT_EQ(r.problems.size(), 1u);
  const run::ProblemResult& p = r.problems[0];
  ASSERT_EQ(p.analyses.size(), 3u);
  for (const run::AnalysisResult& a : p.analyses) ASSERT_FALSE(a.failed()) << Messages(a);
  EXPECT_EQ(p.analyses[2].status, solve::SolveStatus::kCompleted);
  const model::State& s = Final(p.analyses[2]);
  EXPECT_NEAR(s.time, 1000.0, 1e-9);
  // X is down: the anchor (node 10) on the bottom limit at X = 5000, the buoys (nodes 1, 4)
  // pulled under but above it.
  std::printf("8.3: anchor at X = %.3f, buoy 1 at X = %.3f, buoy 2 at X = %.3f\n", s.positions[27],
              s.positions[0], s.positions[9]);
  EXPECT_NEAR(s.positions[27], 5000.0, 1e-6);
  EXPECT_LT(s.positions[0], 5000.0);
  EXPECT_LT(s.positions[9], 5000.0);
}

// 8.4: the anchor (node 4) lowered by the payout line from the ship (+Y up, the bottom limit
// at Y = 0). Table 8-8's DYN stops at 3600 s and table 8-9's TSSS at 4000 s, before the anchor
// (5700 ft up at the start, sinking about 1.3 ft/s) lands at about 4200 s: both are run to
// 6000 s here.
TEST(ExamplesDynamic, PayoutAnchorComesToRestOnTheBottomInDynAndTsss) {
  std::string dyn_text = Replace(ReadDeck("payout_dyn.sdn"), "TIME,.5,3600", "TIME,.5,6000");
  dyn_text = Replace(dyn_text, "OUTP,,100", "OUTP,,50");
  std::string tsss_text = Replace(ReadDeck("payout_tsss.sdn"), "TIME,100,4000", "TIME,100,6000");
  const run::RunResult dyn = RunDeck(dyn_text);
  const run::RunResult tsss = RunDeck(tsss_text);
  ASSERT_EQ(dyn.problems.size(), 1u);
  ASSERT_EQ(tsss.problems.size(), 1u);
  const run::AnalysisResult& a = dyn.problems[0].analyses.back();
  const run::AnalysisResult& b = tsss.problems[0].analyses.back();
  ASSERT_EQ(a.status, solve::SolveStatus::kCompleted) << Messages(a);
  ASSERT_EQ(b.status, solve::SolveStatus::kCompleted) << Messages(b);
  const model::State& sa = Final(a);
  const model::State& sb = Final(b);
  EXPECT_NEAR(sa.time, 6000.0, 1e-9);
  EXPECT_NEAR(sb.time, 6000.0, 1e-9);
  // The first time each run has the anchor on the bottom.
  auto landing = [](const run::AnalysisResult& r) {
    for (const run::Frame& f : r.frames) {
      if (f.state.positions[10] <= 1e-6) return f.state.time;
    }
    return -1.0;
  };
  // The lowering line: elements 4 and 5 after the mitosis.
  const double line = sa.unstretched_lengths[3] + sa.unstretched_lengths[4];
  const Eigen::Vector3d pa = sa.positions.segment<3>(9), pb = sb.positions.segment<3>(9);
  std::printf(
      "8.4: anchor at rest, DYN (%.2f, %.2f) landed by %.0f s, TSSS (%.2f, %.2f) landed by %.0f "
      "s; apart %.2f ft = %.3f %% of the %.1f ft line\n",
      pa[0], pa[1], landing(a), pb[0], pb[1], landing(b), (pa - pb).norm(),
      100.0 * (pa - pb).norm() / line, line);
  EXPECT_NEAR(pa[1], 0.0, 1e-6);
  EXPECT_NEAR(pb[1], 0.0, 1e-6);
  EXPECT_GT(landing(a), 3600.0);
  EXPECT_GT(landing(b), 3600.0);
  EXPECT_LT((pa - pb).norm(), 0.02 * line);
  // On the bottom limit as printed (JANCR 1 holds the vertical only) the anchor slides on the
  // frictionless bottom, pulled back by element 3 (1.3 ft/s at 6000 s): 8.4's text holds it in
  // three components once it lands (JANCR 3): then it stays where it landed.
  EXPECT_GT(sa.velocities.segment<3>(9).norm(), 0.5);
  const run::RunResult dyn3 = RunDeck(Replace(dyn_text, "LIMI;1,0,5,,1", "LIMI;1,0,5,,3"));
  const run::RunResult tsss3 = RunDeck(Replace(tsss_text, "LIMI;1,0,5,,1", "LIMI;1,0,5,,3"));
  const run::AnalysisResult& a3 = dyn3.problems[0].analyses.back();
  const run::AnalysisResult& b3 = tsss3.problems[0].analyses.back();
  ASSERT_EQ(a3.status, solve::SolveStatus::kCompleted) << Messages(a3);
  ASSERT_EQ(b3.status, solve::SolveStatus::kCompleted) << Messages(b3);
  const Eigen::Vector3d qa = Final(a3).positions.segment<3>(9);
  const Eigen::Vector3d qb = Final(b3).positions.segment<3>(9);
  std::printf(
      "8.4 JANCR 3: anchor at rest, DYN (%.2f, %.2f), TSSS (%.2f, %.2f); apart %.2f ft = "
      "%.3f %% of the line\n",
      qa[0], qa[1], qb[0], qb[1], (qa - qb).norm(), 100.0 * (qa - qb).norm() / line);
  EXPECT_NEAR(qa[1], 0.0, 1e-6);
  EXPECT_NEAR(qb[1], 0.0, 1e-6);
  EXPECT_LT(Final(a3).velocities.segment<3>(9).norm(), 1e-9);
  EXPECT_LT((qa - qb).norm(), 0.02 * line);
}

}  // namespace
}  // namespace seadyn
