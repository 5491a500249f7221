// Node numbering does not matter (section 9's numbering advice made
// unnecessary by the fill-reducing ordering): a 100-element catenary numbered in order and the
// same catenary with its nodes numbered in a scrambled order (and reversed) give the same
// answer to 1e-9, in the same number of iterations. The solve-time ratio is measured in
// test/bench/static_bench.cc (BM_Catenary100Ordered / BM_Catenary100Scrambled).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "reference/discrete_chain.h"
#include "reference/solve_harness.h"

namespace seadyn {
namespace {

using validation::Node;
using validation::ReactionAt;
using validation::RunStaticDeck;
using validation::StaticRun;

constexpr int kElements = 100;
constexpr double kSpan = 100.0, kRise = 20.0, kLength = 130.0, kWeight = 10.0, kEa = 1e5;
// (kLength: the scale of the position tolerance; the LINE line is 129.7 long)

/// The ordered deck: nodes 1..101 along the line, interior nodes from a LINE catenary guess,
/// ISIGO 1 with TENS dummy tensions from that catenary (as catenary_validation_test.cc).
std::string OrderedDeck() {
  return "NUMBERING: 100-ELEMENT CATENARY, ORDERED;\nPROB\n101,100,-3,,-1,,9.81\n"
         "MATE\n1,0,.05,10,,,,0,1E5,1\nNODE\n1,,0,0,0,1,1,1\n101,,100,0,20,1,1,1\n"
         "LINE\n99,1,101,1,0,2,2,10,400\nELEM\n1,1,2,,1,0,1,1\n100,100,101,,1,0,1\n"
         "TENS\n1,100,1,1\nDEAD\nSOLU,MNR,,1E-11,1E-11\nEND\n";
}

/// The same model with node k (1-based along the line) numbered number[k − 1]; the node
/// positions and the dummy tensions are written out (those the ordered deck's LINE and TENS
/// records generated).
std::string RenumberedDeck(const std::vector<int>& number, const model::State& guess,
                           const char* title) {
  char buf[256];
  std::string d = std::string("NUMBERING: 100-ELEMENT CATENARY, ") + title + ";\nPROB\n" +
                  "101,100,-3,,-1,,9.81\nMATE\n1,0,.05,10,,,,0,1E5,1\nNODE\n";
  const Eigen::VectorXd& x = guess.positions;
  for (int k = 0; k <= kElements; ++k) {
    const bool support = k == 0 || k == kElements;
    std::snprintf(buf, sizeof buf, "%d,,%.17g,%.17g,%.17g%s\n", number[k], x[3 * k], x[3 * k + 1],
                  x[3 * k + 2], support ? ",1,1,1" : "");
    d += buf;
  }
  d += "ELEM\n";
  for (int i = 1; i <= kElements; ++i) {
    std::snprintf(buf, sizeof buf, "%d,%d,%d,,1,0,1,%s,%.17g\n", i, number[i - 1], number[i],
                  i == 1 ? "1" : "", guess.tensions[i - 1]);
    d += buf;
  }
  return d + "DEAD\nSOLU,MNR,,1E-11,1E-11\nEND\n";
}

/// A Fisher–Yates shuffle of 1..101 driven by mt19937 (whose output the standard fixes), so
/// the scrambled numbering is the same on every platform.
std::vector<int> Scrambled(std::uint32_t seed) {
  std::vector<int> v(kElements + 1);
  std::iota(v.begin(), v.end(), 1);
  std::mt19937 rng(seed);
  for (int i = kElements; i > 0; --i) {
    const int j = static_cast<int>(rng() % static_cast<std::uint32_t>(i + 1));
    std::swap(v[i], v[j]);
  }
  return v;
}

/// The largest node-number difference over the elements (SEADYN's bandwidth measure).
int Bandwidth(const std::vector<int>& number) {
  int b = 0;
  for (int i = 0; i < kElements; ++i) b = std::max(b, std::abs(number[i + 1] - number[i]));
  return b;
}

void ExpectSameAnswer(const StaticRun& ordered, const StaticRun& other,
                      const std::vector<int>& number, const char* what) {
  const model::State& a = ordered.last().state;
  const model::State& b = other.last().state;
  double worst_node = 0.0, worst_tension = 0.0, worst_reaction = 0.0;
  for (int k = 0; k <= kElements; ++k) {
    worst_node = std::max(worst_node, (Node(a, k + 1) - Node(b, number[k])).norm());
  }
  for (int e = 0; e < kElements; ++e) {
    worst_tension = std::max(worst_tension, std::abs(b.tensions[e] / a.tensions[e] - 1.0));
  }
  for (int k : {0, kElements}) {
    const Eigen::Vector3d ra = ReactionAt(ordered.last(), k + 1);
    const Eigen::Vector3d rb = ReactionAt(other.last(), number[k]);
    worst_reaction = std::max(worst_reaction, (ra - rb).norm() / ra.norm());
  }
  std::printf(
      "%-10s bandwidth %3d: %d iterations (ordered %d), max node difference %.2e "
      "(%.1e of the length), tension %.1e, reaction %.1e relative\n",
      what, Bandwidth(number), other.last().summary.iterations, ordered.last().summary.iterations,
      worst_node, worst_node / kLength, worst_tension, worst_reaction);
  EXPECT_LT(worst_node, 1e-9 * kLength) << what;
  EXPECT_LT(worst_tension, 1e-9) << what;
  EXPECT_LT(worst_reaction, 1e-9) << what;
  EXPECT_EQ(other.last().summary.iterations, ordered.last().summary.iterations) << what;
}

TEST(NumberingTest, ScrambledAndReversedNumberingsGiveTheSameAnswer) {
  const StaticRun ordered = RunStaticDeck(OrderedDeck(), "ordered.sdn");
  ASSERT_TRUE(ordered.ok()) << ordered.Messages();
  ASSERT_EQ(ordered.last().summary.status, solve::SolveStatus::kConverged);
  // The ordered answer is the discrete exact one.
  reference::ChainProblem p;
  p.span = kSpan;
  p.rise = kRise;
  for (int e = 0; e < kElements; ++e) {
    const double l0 = ordered.initial().unstretched_lengths[e];
    p.elements.push_back({l0, kEa, kWeight * l0});
  }
  const std::optional<reference::ChainSolution> ref = reference::SolveDiscreteChain(p);
  ASSERT_TRUE(ref.has_value());
  EXPECT_NEAR(ReactionAt(ordered.last(), 101).x(), ref->horizontal_tension,
              1e-9 * ref->horizontal_tension);

  const model::State& guess = ordered.initial();
  std::vector<int> identity(kElements + 1);
  std::iota(identity.begin(), identity.end(), 1);
  std::vector<int> reversed(identity.rbegin(), identity.rend());
  const std::vector<int> scrambled = Scrambled(20240613u);
  ASSERT_GT(Bandwidth(scrambled), 50);
  std::printf("\n");
  for (const auto& [number, title] :
       {std::pair{identity, "RENUMBERED IDENTITY"}, std::pair{reversed, "REVERSED"},
        std::pair{scrambled, "SCRAMBLED"}}) {
    const StaticRun run = RunStaticDeck(RenumberedDeck(number, guess, title), "renumbered.sdn");
    ASSERT_TRUE(run.ok()) << title << "\n" << run.Messages();
    ASSERT_EQ(run.last().summary.status, solve::SolveStatus::kConverged);
    ExpectSameAnswer(ordered, run, number, title);
  }
}

TEST(NumberingTest, TheFailingRowOfASingularSystemNamesTheUsersNode) {
  // A scrambled-numbered slack line: whatever the ordering, the decomposition message names a
  // node of the deck (an interior node: the supports are fixed) by its own number.
  const std::vector<int> number = Scrambled(7u);
  std::string d =
      "SCRAMBLED SLACK LINE;\nPROB\n101,100,-3,,-1,,9.81\nMATE\n1,0,.05,10,,,,0,1E5,1\n"
      "NODE\n";
  char buf[128];
  for (int k = 0; k <= kElements; ++k) {
    std::snprintf(buf, sizeof buf, "%d,,%g,0,0%s\n", number[k], 0.9 * k,
                  k == 0 || k == kElements ? ",1,1,1" : "");
    d += buf;
  }
  d += "ELEM\n";
  for (int i = 1; i <= kElements; ++i) {
    std::snprintf(buf, sizeof buf, "%d,%d,%d,,1,0,1,%s,0,1\n", i, number[i - 1], number[i],
                  i == 1 ? "2" : "");
    d += buf;
  }
  d += "DEAD\nSOLU,RFB\nEND\n";
  const StaticRun run = RunStaticDeck(d, "slack.sdn");
  ASSERT_TRUE(run.built) << run.Messages();
  ASSERT_FALSE(run.results.empty());
  const solve::Summary& s = run.last().summary;
  EXPECT_EQ(s.status, solve::SolveStatus::kFailed);
  bool found = false;
  for (const std::string& m : s.messages) {
    int row = 0, node = 0;
    char dir = 0;
    if (std::sscanf(m.c_str(), "EQUATION DECOMPOSITION FAILED ON ROW %d (node %d, direction %c)",
                    &row, &node, &dir) == 3) {
      found = true;
      EXPECT_EQ(row, 3 * (node - 1) + (dir - 'X') + 1) << m;
      EXPECT_NE(node, number.front()) << m;
      EXPECT_NE(node, number.back()) << m;
    }
  }
  EXPECT_TRUE(found) << run.Messages();
}

}  // namespace
}  // namespace seadyn
