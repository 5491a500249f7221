// Bad states: a structure with a free rigid-body motion, a slack
// structure with no dummy tension and an MNR run that diverges each end failed, with the
// manual's section 10.3 messages (EQUATION DECOMPOSITION FAILED ON ROW r naming its node and
// direction, SINGULAR EQUATIONS WITH NUMERICAL DAMPING FACTOR OF v, DIVERGENCE ON STEP s AT λ),
// and never a NaN; through `seadyn run` the exit status is 1 and results.json says failed.
// The well-posed counterparts (the same line with a dummy tension) converge to the exact
// discrete solution, so the failures are the states', not the solver's.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "reference/discrete_chain.h"
#include "reference/solve_harness.h"

namespace seadyn {
namespace {

namespace fs = std::filesystem;
using validation::Node;
using validation::ReactionAt;
using validation::RunStaticDeck;
using validation::StaticRun;

/// The EQUATION DECOMPOSITION FAILED messages of `s`, parsed; each checked for the manual's
/// row formula r = 3(I − 1) + J.
struct RowMessage {
  int row = 0;
  int node = 0;
  int direction = 0;  // 1 X, 2 Y, 3 Z
};
std::vector<RowMessage> DecompositionFailures(const solve::Summary& s) {
  static const std::regex kPattern(
      R"(^EQUATION DECOMPOSITION FAILED ON ROW ([0-9]+) \(node ([0-9]+), direction ([XYZ])\)$)");
  std::vector<RowMessage> out;
  for (const std::string& m : s.messages) {
    std::smatch match;
    if (m.find("EQUATION DECOMPOSITION FAILED") == std::string::npos) continue;
    EXPECT_TRUE(std::regex_match(m, match, kPattern)) << "malformed: " << m;
    if (match.empty()) continue;
    RowMessage r{std::stoi(match[1]), std::stoi(match[2]), match[3].str()[0] - 'X' + 1};
    EXPECT_EQ(r.row, 3 * (r.node - 1) + r.direction) << m;
    out.push_back(r);
  }
  return out;
}

bool HasMessageStartingWith(const solve::Summary& s, const std::string& prefix) {
  for (const std::string& m : s.messages) {
    if (m.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

/// "DIVERGENCE ON STEP s AT λ" as the last message: returns λ (−1 when it is not).
double DivergenceLoadFactor(const solve::Summary& s) {
  static const std::regex kPattern(R"(^DIVERGENCE ON STEP ([0-9]+) AT ([-+0-9.eE]+)$)");
  if (s.messages.empty()) return -1.0;
  std::smatch match;
  if (!std::regex_match(s.messages.back(), match, kPattern)) return -1.0;
  return std::stod(match[2]);
}

void ExpectFailedWithoutNan(const StaticRun& run) {
  ASSERT_TRUE(run.built) << run.Messages();
  ASSERT_EQ(run.results.size(), 1u);
  const solve::StaticResult& r = run.last();
  EXPECT_EQ(r.summary.status, solve::SolveStatus::kFailed) << run.Messages();
  EXPECT_TRUE(validation::AllFinite(r)) << run.Messages();
  EXPECT_FALSE(r.frames.empty());
  // The state returned is the last good one: here the start (no step converged).
  EXPECT_EQ(r.state.positions, run.initial().positions);
}

// ---------------------------------------------------------------------------------------------
// A free rigid-body motion: one element along X between two nodes held in Y and Z only, a
// 50 N load along X on node 2. Nothing holds the structure in X (K is singular on x1, x2) and
// the load has no equilibrium.
std::string FreeBodyDeck(const std::string& solu) {
  return "FREE RIGID-BODY MOTION;\nPROB\n2,1,-3,,-1,,9.81\nMATE\n1,0,.05,10,,,,0,1E5,1\n"
         "NODE\n1,,0,0,0,0,1,1\n2,,10,0,0,0,1,1\nELEM\n1,1,2,,1,0,,0,100\n"
         "DEAD\nLOAD,1,50,0,0,2\n" +
         solu + "END\n";
}

TEST(BadStatesTest, FreeRigidBodyMotionWithMnr) {
  const StaticRun run = RunStaticDeck(FreeBodyDeck(""), "free_body.sdn");
  ExpectFailedWithoutNan(run);
  const solve::Summary& s = run.last().summary;
  const std::vector<RowMessage> rows = DecompositionFailures(s);
  ASSERT_FALSE(rows.empty()) << run.Messages();
  // The free components are X of node 1 (row 1) and X of node 2 (row 4).
  EXPECT_EQ(rows.front().direction, 1) << run.Messages();
  EXPECT_TRUE(rows.front().row == 1 || rows.front().row == 4) << run.Messages();
  EXPECT_EQ(s.messages.front().rfind("EQUATION DECOMPOSITION FAILED ON ROW ", 0), 0u)
      << run.Messages();
  // MNR tries the numerical damping of 7.1.14 note 1 (which makes the matrix regular here),
  // then cannot converge: the run ends in divergence after KONVRT step reductions.
  EXPECT_TRUE(HasMessageStartingWith(s, "NEW DAMPING = ")) << run.Messages();
  const double lambda = DivergenceLoadFactor(s);
  EXPECT_GT(lambda, 0.0) << run.Messages();
  EXPECT_LE(lambda, 1.0) << run.Messages();
}

TEST(BadStatesTest, FreeRigidBodyMotionWithRfbTerminatesAtTheDecomposition) {
  const StaticRun run = RunStaticDeck(FreeBodyDeck("SOLU,RFB\n"), "free_body_rfb.sdn");
  ExpectFailedWithoutNan(run);
  const solve::Summary& s = run.last().summary;
  const std::vector<RowMessage> rows = DecompositionFailures(s);
  ASSERT_EQ(rows.size(), 1u) << run.Messages();
  EXPECT_EQ(rows[0].direction, 1);
  EXPECT_TRUE(rows[0].row == 1 || rows[0].row == 4) << run.Messages();
  // Section 10.3: with SLI or RFB the case is terminated at the decomposition failure.
  EXPECT_EQ(s.messages.back().rfind("EQUATION DECOMPOSITION FAILED ON ROW ", 0), 0u)
      << run.Messages();
}

// ---------------------------------------------------------------------------------------------
// Slack structures. A line of 10 tension-only elements between fixed supports, gravity −Z.
//  - slack: unstretched length 10 each, supports 90 apart (every element shorter than its
//    unstretched length: no stiffness at all, section 2), no dummy tension;
//  - unstressed: supports 100 apart, ISIGO 1 (the positions are the unstretched state), no
//    lateral stiffness without a tension;
//  - the same with a dummy tension of 100 N (section 3): converges to the discrete catenary.
std::string LineDeck(double span, int isigo, double sig, double dso, const std::string& solu) {
  char buf[256];
  std::string d = "SLACK LINE;\nPROB\n11,10,-3,,-1,,9.81\nMATE\n1,0,.05,10,,,,0,1E5,1\nNODE\n";
  for (int k = 0; k <= 10; ++k) {
    std::snprintf(buf, sizeof buf, "%d,,%.17g,0,0%s\n", k + 1, span * k / 10.0,
                  k == 0 || k == 10 ? ",1,1,1" : "");
    d += buf;
  }
  d += "ELEM\n";
  // (no trailing comma: a record ending in a comma continues on the next line, section 5)
  const std::string l0 = isigo == 2 ? "," + std::to_string(dso) : std::string();
  for (int i = 1; i <= 10; ++i) {
    std::snprintf(buf, sizeof buf, "%d,%d,%d,,1,0,1,%s,%.17g%s\n", i, i, i + 1,
                  i == 1 ? std::to_string(isigo).c_str() : "", sig, l0.c_str());
    d += buf;
  }
  return d + "DEAD\n" + solu + "END\n";
}

TEST(BadStatesTest, SlackStructureWithoutDummyTension) {
  const StaticRun run = RunStaticDeck(LineDeck(90.0, 2, 0.0, 10.0, ""), "slack.sdn");
  ExpectFailedWithoutNan(run);
  const solve::Summary& s = run.last().summary;
  const std::vector<RowMessage> rows = DecompositionFailures(s);
  ASSERT_FALSE(rows.empty()) << run.Messages();
  for (const RowMessage& r : rows) {
    EXPECT_GE(r.node, 2) << run.Messages();  // an interior (free) node
    EXPECT_LE(r.node, 10) << run.Messages();
  }
  // Damping cannot help a structure with no stiffness at all (7.1.14 note 1: 0.001, then 0.1).
  EXPECT_TRUE(HasMessageStartingWith(s, "SINGULAR EQUATIONS WITH NUMERICAL DAMPING FACTOR OF"))
      << run.Messages();
  EXPECT_GT(DivergenceLoadFactor(s), 0.0) << run.Messages();
}

TEST(BadStatesTest, UnstressedLineWithoutDummyTensionFailsWithRfb) {
  const StaticRun run = RunStaticDeck(LineDeck(100.0, 1, 0.0, 0.0, "SOLU,RFB\n"), "unstressed.sdn");
  ExpectFailedWithoutNan(run);
  const std::vector<RowMessage> rows = DecompositionFailures(run.last().summary);
  ASSERT_EQ(rows.size(), 1u) << run.Messages();
  EXPECT_GE(rows[0].node, 2);
  EXPECT_LE(rows[0].node, 10);
  EXPECT_NE(rows[0].direction, 1) << "the line is stiff along X; Y or Z has no stiffness";
}

TEST(BadStatesTest, TheSameLineWithADummyTensionConverges) {
  // RFB then MNR from the taut unstressed line with SIG = 100 N dummy tensions; the answer is
  // the discrete catenary of 10 elements of 10 m between supports 100 m apart.
  std::string d = LineDeck(100.0, 1, 100.0, 0.0, "SOLU,RFB\nSTEP,4\n");
  d.replace(d.find("END\n"), 4, "LIVE\nSOLU,MNR,,1E-10,1E-10\nEND\n");
  const StaticRun run = RunStaticDeck(d, "dummy.sdn");
  ASSERT_TRUE(run.ok()) << run.Messages();
  EXPECT_EQ(run.results[0].summary.status, solve::SolveStatus::kCompleted);
  EXPECT_EQ(run.last().summary.status, solve::SolveStatus::kConverged);
  const std::optional<reference::ChainSolution> ref =
      reference::SolveDiscreteChain(reference::UniformChain(100.0, 0.0, 100.0, 10.0, 1e5, 10));
  ASSERT_TRUE(ref.has_value());
  EXPECT_NEAR(ReactionAt(run.last(), 11).x(), ref->horizontal_tension,
              1e-6 * ref->horizontal_tension);
  for (int k = 0; k <= 10; ++k) {
    EXPECT_NEAR(Node(run.last().state, k + 1).x(), ref->nodes[k][0], 1e-6);
    EXPECT_NEAR(Node(run.last().state, k + 1).z(), ref->nodes[k][1], 1e-6);
  }
}

TEST(BadStatesTest, TheSameLineGuessedDeformedWithADummyTensionCompletes) {
  // ISIGO 2 (6.6 word 8): "guessed deformed state. Unstretched lengths given in Word (10).
  // Dummy tensions given in Word (9)." The taut line at its unstretched length (DSO = 10, 100
  // apart) with SIG = 100 N must be stabilised by the dummy tension as with ISIGO 1.
  const StaticRun run =
      RunStaticDeck(LineDeck(100.0, 2, 100.0, 10.0, "SOLU,RFB\nSTEP,4\n"), "guessed_dummy.sdn");
  ASSERT_TRUE(run.ok()) << run.Messages();
  EXPECT_EQ(run.last().summary.status, solve::SolveStatus::kCompleted);
  EXPECT_TRUE(DecompositionFailures(run.last().summary).empty()) << run.Messages();
}

// ---------------------------------------------------------------------------------------------
// An MNR run that diverges: the free body with its load along the free motion, damped from
// the start (DMU = 1: the matrix is regular, so no decomposition fails). Every iteration moves
// the body along X and the residual never falls: LMITER, step reductions, then abort.
TEST(BadStatesTest, MnrRunThatDiverges) {
  const StaticRun run = RunStaticDeck(FreeBodyDeck("SOLU,MNR,1.0\n"), "diverge.sdn");
  ExpectFailedWithoutNan(run);
  const solve::Summary& s = run.last().summary;
  EXPECT_TRUE(DecompositionFailures(s).empty()) << run.Messages();
  EXPECT_TRUE(HasMessageStartingWith(s, "LAST TWO RESIDUAL AND DISPLACEMENT NORMS "))
      << run.Messages();
  const double lambda = DivergenceLoadFactor(s);
  EXPECT_GT(lambda, 0.0) << run.Messages();
  EXPECT_LE(lambda, 1.0) << run.Messages();
  EXPECT_TRUE(std::isfinite(s.residual));
}

// ---------------------------------------------------------------------------------------------
// Through the CLI: exit status 1, results.json written with status failed, no NaN anywhere.

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(BadStatesTest, CliExitsWithStatusOneAndAFailedResultsFile) {
  const fs::path dir = fs::temp_directory_path() / "seadyn_bad_states_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::vector<std::pair<std::string, std::string>> decks = {
      {"free_body", FreeBodyDeck("")},
      {"slack", LineDeck(90.0, 2, 0.0, 10.0, "")},
      {"diverge", FreeBodyDeck("SOLU,MNR,1.0\n")}};
  for (const auto& [name, text] : decks) {
    const fs::path deck = dir / (name + ".sdn");
    const fs::path out = dir / (name + "_out");
    std::ofstream(deck) << text;
    const std::string cmd = std::string(SEADYN_CLI) + " run " + deck.string() + " --out " +
                            out.string() + " > " + (dir / (name + ".log")).string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_NE(status, -1);
    EXPECT_TRUE(WIFEXITED(status)) << name;
    EXPECT_EQ(WEXITSTATUS(status), 1) << name << ": " << ReadText(dir / (name + ".log"));
    const std::string json = ReadText(out / "results.json");
    ASSERT_FALSE(json.empty()) << name;
    EXPECT_TRUE(std::regex_search(json, std::regex(R"("status"\s*:\s*"failed")"))) << name;
    EXPECT_FALSE(std::regex_search(json, std::regex(R"(\b(nan|NaN|inf|Infinity)\b)"))) << name;
    EXPECT_TRUE(json.find("EQUATION DECOMPOSITION FAILED ON ROW") != std::string::npos ||
                json.find("DIVERGENCE ON STEP") != std::string::npos)
        << name;
    const std::string report = ReadText(out / "report.txt");
    EXPECT_FALSE(std::regex_search(report, std::regex(R"(\b(nan|NaN|inf|Infinity)\b)"))) << name;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace seadyn
