// External static reference: the three chain moorings of the OrcaFlex reference data in
// test/solve/reference/orcaflex-chain (OrcaFlex / MoorDyn quasi-static case, 50, 200 and 600 m of
// water; README's static fairlead / anchor tensions 991.6 / 2065.4 / 5232.6 kN and 826.2 / 1402.2 /
// 3244.2 kN).
//
// Two SEADYN models of each line, both in SI units (N, m), Z up, no fluid record (G3 is the
// chain's weight in water, 3324.39 N/m):
//  - one catenary element (KOMP −1, the bottom-limited elastic catenary of 6.6 note 4) between
//    the fixed anchor and fairlead;
//  - MoorDyn's segment count of straight tension-only elements, every interior node on a
//    bottom limit (LIMI JANCR 1 at the anchor depth, LLOC), from a guessed layout.
// Each against this package's independent references (test/solve/reference): the continuous
// elastic catenary with a frictionless seabed (elastic_catenary.h, SolveMooringLine) and the
// exact discrete lumped chain on the seabed (discrete_chain.h, SolveMooringChain); then all
// against the README's figures.
//
// Tolerance against the README (1.5 %): the continuous elastic catenary itself differs from
// the README's figures by 1.05 % / 0.26 % / 0.10 % (fairlead) and 1.17 % / 0.31 % / 0.13 %
// (anchor). That is not a discretisation effect (the lumped chains of 41, 76 and 170 segments
// are within 0.01 % of the continuous line at the fairlead reaction): the 50 m line is nearly
// taut, its tension changes by 1 % for a 0.06 m (1.5e-4) change of its 410 m length, and
// the README's codes model the seabed (elastic, with friction) and the end tension in their
// own ways, which SEADYN's frictionless rigid limit does not (doc/validation.md: "a few per cent of
// difference in the anchor tension is expected, less in the fairlead tension").

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "orcaflex_chain_deck.h"
#include "reference/discrete_chain.h"
#include "reference/elastic_catenary.h"
#include "reference/solve_harness.h"

namespace seadyn {
namespace {

using validation::Node;
using validation::ReactionAt;
using validation::RunStaticDeck;
using validation::StaticRun;

constexpr double kEa = 1.674e9;
const double kWeight = (390.0 - 1025.0 * M_PI * 0.252 * 0.252 / 4.0) * 9.81;  // N/m in water

struct MooringCase {
  const char* name;
  double span;         // anchor to fairlead, horizontal (m)
  double depth;        // fairlead height above the anchor (m)
  double length;       // unstretched (m)
  int segments;        // MoorDyn's
  double fairlead_kn;  // README
  double anchor_kn;    // README
};

const MooringCase kCases[] = {
    {"WD0050", 400.0, 50.0, 410.0, 41, 991.6, 826.2},
    {"WD0200", 700.0, 200.0, 760.0, 76, 2065.4, 1402.2},
    {"WD0600", 1500.0, 600.0, 1700.0, 170, 5232.6, 3244.2},
};

double Rel(double a, double b) { return std::abs(a / b - 1.0); }

TEST(OrcaflexStaticReferenceTest, LumpedChainOnTheSeabedConvergesToTheContinuousLine) {
  for (const MooringCase& c : kCases) {
    const auto line = reference::SolveMooringLine(c.span, c.depth, c.length, kWeight, kEa);
    ASSERT_TRUE(line.has_value()) << c.name;
    EXPECT_GT(line->grounded_length, 0.0) << c.name;
    // The anchor tension is H (no friction); T_F − H = w·h − (stretch term) exactly.
    EXPECT_EQ(line->anchor_tension, line->horizontal_tension);
    const double ss = line->fairlead_vertical / kWeight;
    EXPECT_NEAR(line->fairlead_tension - line->anchor_tension,
                kWeight * c.depth - kWeight * kWeight * ss * ss / (2.0 * kEa), 1e-6 * kWeight);
    double previous = 0.0;
    for (int n : {c.segments, 2 * c.segments, 4 * c.segments}) {
      const auto chain = reference::SolveMooringChain(c.span, c.depth, c.length, kWeight, kEa, n);
      ASSERT_TRUE(chain.has_value()) << c.name << " " << n;
      // The fairlead reaction converges to the continuous fairlead tension.
      const double reaction = std::hypot(chain->fairlead_reaction[0], chain->fairlead_reaction[1]);
      // (not monotonic: the touchdown point falls between nodes)
      EXPECT_LT(Rel(reaction, line->fairlead_tension), 5e-4) << c.name << " " << n;
      EXPECT_LT(Rel(chain->anchor_tension, line->anchor_tension), 5e-4) << c.name << " " << n;
      if (n == c.segments) {
        EXPECT_LT(Rel(reaction, line->fairlead_tension), 1e-4) << c.name;
      }
      // The top element's tension is the tension half an element below the fairlead: it
      // converges at first order.
      const double top_error = line->fairlead_tension - chain->fairlead_tension;
      EXPECT_GT(top_error, 0.0);
      if (previous > 0.0) {
        EXPECT_NEAR(previous / top_error, 2.0, 0.6) << c.name << " " << n;
      }
      previous = top_error;
    }
  }
}

// --- One catenary element per line. ---

std::string CatenaryElementDeck(const MooringCase& c) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "ORCAFLEX CHAIN %s, ONE CATENARY ELEMENT;\nPROB\n2,1,-3,,-1,,9.81\n"
                "MATE\n1,0,.252,%.17g,,,,0,1.674E9,1\n"
                "NODE\n1,,%.17g,0,%.17g,1,1,1\n2,,0,0,0,1,1,1\n"
                "ELEM\n1,1,2,,1,-1,,,,%.17g\nDEAD\nEND\n",
                c.name, kWeight, c.span, -c.depth, c.length);
  return buf;
}

// --- The lumped chain on the seabed. ---

std::string LumpedChainDeck(const MooringCase& c, int n,
                            const char* solu = "SOLU,MNR,,1E-10,1E-10") {
  char buf[256];
  std::string d = std::string("ORCAFLEX CHAIN ") + c.name + ", LUMPED ON A BOTTOM LIMIT;\nPROB\n";
  std::snprintf(buf, sizeof buf, "%d,%d,-3,,-1,,9.81\nMATE\n1,0,.252,%.17g,,,,0,1.674E9,1\n", n + 1,
                n, kWeight);
  d += buf;
  std::snprintf(buf, sizeof buf, "LIMI\n1,%.17g,.001,,1\nLLOC\n1,2,%d\nNODE\n", -c.depth, n);
  d += buf;
  const std::vector<std::array<double, 2>> p = orcaflex::GuessLayout(c.span, c.depth, c.length, n);
  for (int k = 0; k <= n; ++k) {
    // Deck frame: anchor at (span, 0, −depth), fairlead at the origin.
    std::snprintf(buf, sizeof buf, "%d,,%.17g,0,%.17g%s\n", k + 1, c.span - p[k][0],
                  p[k][1] - c.depth, k == 0 || k == n ? ",1,1,1" : "");
    d += buf;
  }
  d += "ELEM\n";
  for (int i = 1; i <= n; ++i) {
    std::snprintf(buf, sizeof buf, "%d,%d,%d,,1,0,1,%s,0,%.17g\n", i, i, i + 1, i == 1 ? "2" : "",
                  c.length / n);
    d += buf;
  }
  return d + "DEAD\n" + solu + "\nEND\n";
}

TEST(OrcaflexStaticTest, ChainMooringsMatchTheReferenceStaticTensions) {
  std::printf(
      "\nChain moorings (kN): README (OrcaFlex/MoorDyn quasi-static) vs this solver and "
      "the independent references\n");
  std::printf("%-7s %-26s %10s %10s %8s %8s\n", "case", "model", "fairlead", "anchor", "dF/F",
              "dA/A");
  for (const MooringCase& c : kCases) {
    const auto line = reference::SolveMooringLine(c.span, c.depth, c.length, kWeight, kEa);
    const auto chain =
        reference::SolveMooringChain(c.span, c.depth, c.length, kWeight, kEa, c.segments);
    ASSERT_TRUE(line.has_value() && chain.has_value()) << c.name;
    const auto row = [&](const char* model, double f, double a) {
      std::printf("%-7s %-26s %10.2f %10.2f %+7.2f%% %+7.2f%%\n", c.name, model, f / 1e3, a / 1e3,
                  100.0 * (f / 1e3 / c.fairlead_kn - 1.0), 100.0 * (a / 1e3 / c.anchor_kn - 1.0));
    };
    std::printf("%-7s %-26s %10.2f %10.2f\n", c.name, "README", c.fairlead_kn, c.anchor_kn);
    row("ref. continuous catenary", line->fairlead_tension, line->anchor_tension);
    row("ref. discrete chain", std::hypot(chain->fairlead_reaction[0], chain->fairlead_reaction[1]),
        chain->anchor_tension);

    // One catenary element: the continuous line.
    {
      const StaticRun run = RunStaticDeck(CatenaryElementDeck(c), "catenary_element.sdn");
      ASSERT_TRUE(run.ok()) << c.name << "\n" << run.Messages();
      EXPECT_TRUE(validation::AllFinite(run.last()));
      const double fairlead = ReactionAt(run.last(), 2).norm();
      const double anchor = ReactionAt(run.last(), 1).norm();
      row("SEADYN 1 catenary element", fairlead, anchor);
      EXPECT_LT(Rel(fairlead, line->fairlead_tension), 1e-6) << c.name;
      EXPECT_LT(Rel(anchor, line->anchor_tension), 1e-6) << c.name;
      EXPECT_LT(Rel(run.last().state.tensions[0], line->fairlead_tension), 1e-6) << c.name;
      EXPECT_LT(Rel(fairlead / 1e3, c.fairlead_kn), 0.015) << c.name;
      EXPECT_LT(Rel(anchor / 1e3, c.anchor_kn), 0.015) << c.name;
    }
    // The lumped chain on the bottom limit: the discrete exact solution.
    {
      const StaticRun run = RunStaticDeck(LumpedChainDeck(c, c.segments), "lumped_chain.sdn");
      ASSERT_TRUE(run.ok()) << c.name << "\n" << run.Messages();
      ASSERT_EQ(run.last().summary.status, solve::SolveStatus::kConverged);
      EXPECT_TRUE(validation::AllFinite(run.last()));
      const model::State& s = run.last().state;
      const double fairlead = ReactionAt(run.last(), c.segments + 1).norm();
      const double anchor = s.tensions[0];
      char label[64];
      std::snprintf(label, sizeof label, "SEADYN %d straight elements", c.segments);
      row(label, fairlead, anchor);
      std::printf("%-7s %-26s %10.2f            (top element tension; ref. %.2f)\n", c.name, "",
                  s.tensions[c.segments - 1] / 1e3, chain->fairlead_tension / 1e3);
      const double ref_reaction =
          std::hypot(chain->fairlead_reaction[0], chain->fairlead_reaction[1]);
      EXPECT_LT(Rel(fairlead, ref_reaction), 1e-4) << c.name;
      EXPECT_LT(Rel(anchor, chain->anchor_tension), 1e-4) << c.name;
      EXPECT_LT(Rel(s.tensions[c.segments - 1], chain->fairlead_tension), 1e-4) << c.name;
      double worst = 0.0;
      for (int k = 0; k <= c.segments; ++k) {
        const Eigen::Vector3d p = Node(s, k + 1);
        worst = std::max(worst, std::hypot(c.span - p.x() - chain->nodes[k][0],
                                           p.z() + c.depth - chain->nodes[k][1]));
        EXPECT_GE(p.z(), -c.depth - 1e-3) << c.name << " node " << k + 1 << " below the seabed";
      }
      EXPECT_LT(worst, 1e-4 * c.length) << c.name;
      EXPECT_LT(Rel(fairlead / 1e3, c.fairlead_kn), 0.015) << c.name;
      EXPECT_LT(Rel(anchor / 1e3, c.anchor_kn), 0.015) << c.name;
    }
  }
}

TEST(OrcaflexStaticTest, DampedMnrConvergesOnTheChainStartLikeVrr) {
  // MNR with numerical damping from the guessed layout: DMU·EA (EA = 1.674e9 N) is a
  // pseudo-tension far above the chain's real tensions, so an undecayed damping made MNR crawl
  // (0.2 % per iteration; LMITER reached on every step reduction) where VRR converges. The
  // damping now decays with the residual (static_solver.h): every form gives VRR's answer.
  const MooringCase& c = kCases[0];
  const StaticRun vrr =
      RunStaticDeck(LumpedChainDeck(c, c.segments, "SOLU,VRR,,1E-10,1E-10"), "vrr.sdn");
  ASSERT_TRUE(vrr.ok()) << vrr.Messages();
  ASSERT_EQ(vrr.last().summary.status, solve::SolveStatus::kConverged);
  for (const char* solu : {"SOLU,MNR,.001,1E-10,1E-10", "SOLU,MNR,.1,1E-10,1E-10"}) {
    const StaticRun mnr = RunStaticDeck(LumpedChainDeck(c, c.segments, solu), "mnr.sdn");
    ASSERT_TRUE(mnr.ok()) << solu << "\n" << mnr.Messages();
    ASSERT_EQ(mnr.last().summary.status, solve::SolveStatus::kConverged) << solu;
    EXPECT_LT(mnr.last().summary.iterations, 60) << solu;
    const double f_mnr = ReactionAt(mnr.last(), c.segments + 1).norm();
    const double f_vrr = ReactionAt(vrr.last(), c.segments + 1).norm();
    EXPECT_LT(Rel(f_mnr, f_vrr), 1e-6) << solu;
    EXPECT_LT((mnr.last().state.positions - vrr.last().state.positions).cwiseAbs().maxCoeff(), 1e-4)
        << solu;
  }
}

}  // namespace
}  // namespace seadyn
