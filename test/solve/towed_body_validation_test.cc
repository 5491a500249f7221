// Validation of the static solver on the towed body of the User's Manual example 8.1 (
// acceptance):
//  - the approaches of tables 8-1, 8-2 and 8-3 (config/decks/towed_body_approach{1,2,3}.sdn,
//    with table 8-5's DRAGCO as a DRAG data set) reach the same equilibrium, node positions
//    within 1e-4 of the cable length of one another, whichever of MNR, VRR and RFB-then-MNR
//    finishes the solution;
//  - with the built-in drag (PROB INDRAG = 0) the solver matches the exact equilibrium of the
//    discrete lumped model and the continuous towed-cable equations within the discretisation
//    error (test/solve/reference/towed_cable.h), which falls ~4x per doubling of N.
// Suites ValidationReference* test the reference itself (known limits) and do not touch the
// code under test.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "reference/solve_harness.h"
#include "reference/towed_cable.h"

namespace seadyn {
namespace {

namespace fs = std::filesystem;
using reference::TowedCableProblem;
using reference::TowedCableSolution;
using validation::Node;
using validation::RunStaticDeck;
using validation::StaticRun;

// Example 8.1 (in, lb, s): 3360 in of cable, d = 0.35 in, 0.014112 lb/in in water,
// EA = 1.92e5 lb; sphere of 12 in weighing 580.9 lb in water; sea water ν = 0.00252 in²/s,
// γ = 0.037 lb/in³, g = 386 in/s²; tow speed (current) 212.8 in/s.
constexpr double kCableLength = 3360.0;

TowedCableProblem Example81() {
  TowedCableProblem q;
  q.length = kCableLength;
  q.weight = 0.014112;
  q.ea = 1.92e5;
  q.diameter = 0.35;
  q.density = 0.037 / 386.0;
  q.viscosity = 0.00252;
  q.current = 212.8;
  q.body_weight = 580.9;
  q.body_diameter = 12.0;
  return q;
}

// ---------------------------------------------------------------------------------------------
// The reference on its own.

TEST(ValidationReferenceTest, TowedCableWithoutCurrentIsTheHangingLine) {
  TowedCableProblem q = Example81();
  q.current = 0.0;
  const TowedCableSolution s = reference::SolveTowedCable(q, 10, 20);
  for (int k = 0; k <= 10; ++k) {
    const double p = 336.0 * k;
    EXPECT_NEAR(s.positions[k][0], 0.0, 1e-12);
    // z(p) = p + (W p + w p²/2)/EA, T = W + w p: exact for RK4 (a quadratic).
    EXPECT_NEAR(s.positions[k][1], p + (580.9 * p + 0.5 * 0.014112 * p * p) / 1.92e5, 1e-9);
    EXPECT_NEAR(s.tensions[k], 580.9 + 0.014112 * p, 1e-9);
  }
  // The discrete lumped model hangs the same way (linear law: exact at the nodes).
  const TowedCableSolution d = reference::SolveDiscreteTowedCable(q, 10);
  for (int k = 0; k <= 10; ++k) {
    EXPECT_NEAR(d.positions[k][0], 0.0, 1e-12);
    EXPECT_NEAR(d.positions[k][1], s.positions[k][1], 1e-9);
  }
}

TEST(ValidationReferenceTest, LongTowedCableApproachesTheCriticalAngle) {
  // Constant C_N, no tangential drag, inextensible: far from the body the cable is straight at
  // the angle φ where the normal drag balances the normal weight, w cos φ = ½ρC_N d U² sin²φ.
  TowedCableProblem q = Example81();
  q.length = 200000.0;
  q.ea = std::numeric_limits<double>::infinity();
  q.cable_drag = [](double, double) { return std::array<double, 2>{1.2, 0.0}; };
  const double k = 0.5 * q.density * 1.2 * q.diameter * q.current * q.current;
  // k sin²φ = w cos φ: with c = cos φ, k (1 − c²) = w c.
  const double c = (-q.weight + std::sqrt(q.weight * q.weight + 4.0 * k * k)) / (2.0 * k);
  const TowedCableSolution s = reference::SolveTowedCable(q, 100, 100);
  const auto& a = s.positions[98];
  const auto& b = s.positions[100];
  const double angle = std::atan2(b[1] - a[1], -(b[0] - a[0]));
  EXPECT_NEAR(angle, std::acos(c), 1e-6);
  // Along the straight part the tension grows by the tangential weight only: w sin φ.
  EXPECT_NEAR((s.tensions[100] - s.tensions[98]) / (0.02 * q.length), q.weight * std::sin(angle),
              1e-6 * q.weight);
}

TEST(ValidationReferenceTest, AppendixCCoefficientsAreContinuous) {
  EXPECT_NEAR(reference::AppendixCCable(400.0, 0.0)[0], 1.27, 0.011);
  EXPECT_NEAR(reference::AppendixCCable(0.0, 100.55)[1], 0.062, 2e-4);
  EXPECT_NEAR(reference::AppendixCSphere(1000.0), 0.47, 0.002);
  EXPECT_EQ(reference::AppendixCSphere(2e5), 0.12);
  EXPECT_EQ(reference::AppendixCCable(0.05, 0.05)[0], 0.0);
}

TEST(ValidationReferenceTest, DiscreteTowedCableConvergesToTheContinuousAtSecondOrder) {
  const TowedCableProblem q = Example81();
  const TowedCableSolution c = reference::SolveTowedCable(q, 80, 25);
  double previous = 0.0;
  for (int n : {10, 20, 40, 80}) {
    const TowedCableSolution d = reference::SolveDiscreteTowedCable(q, n);
    double worst = 0.0;  // node positions relative to the tow point
    for (int k = 0; k <= n; ++k) {
      const auto& pc = c.positions[static_cast<std::size_t>(k * (80 / n))];
      worst = std::max(worst,
                       std::hypot((d.positions[k][0] - d.tow_point[0]) - (pc[0] - c.tow_point[0]),
                                  (d.positions[k][1] - d.tow_point[1]) - (pc[1] - c.tow_point[1])));
    }
    if (previous > 0.0) {
      EXPECT_GT(previous / worst, 3.5) << n;
      EXPECT_LT(previous / worst, 4.5) << n;
    }
    previous = worst;
  }
  // RK4 at this step is converged far below the discretisation error.
  const TowedCableSolution c2 = reference::SolveTowedCable(q, 80, 50);
  EXPECT_NEAR(c2.tow_point[0], c.tow_point[0], 1e-7);
  EXPECT_NEAR(c2.tow_point[1], c.tow_point[1], 1e-7);
}

// ---------------------------------------------------------------------------------------------
// The decks.

const fs::path kExamples = fs::path(SEADYN_SOURCE_DIR) / "config" / "decks";

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Replaces the first occurrence of `from` (which must be there).
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "not found: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// True when the deck has a DRAG (DRAGCO) data set: a record starting with DRAG.
bool HasDragDataSet(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t b = line.find_first_not_of(" \t");
    if (b != std::string::npos &&
        (line.compare(b, 4, "DRAG") == 0 || line.compare(b, 4, "drag") == 0)) {
      return true;
    }
  }
  return false;
}

/// Table 8-5's DRAGCO as a DRAG data set, as printed: C_N = 0.47 for the sphere (ITYPE 1),
/// 1.5 + 4/√Re for cables and cylinders, both 0 below Re = 100; C_T = 0.02·C_N for cables
/// (table 8-5 prints 0.02; the text of 8.1 says 0.2), 0 for the sphere.
const char kTable85DragSet[] =
    "DRAGCO\n"
    "1,'REN<100 ? 0 : (ITYPE==1 ? .47 : 1.5+4/SQRT(REN))','ITYPE==1 ? 0 : .02*CN'\n";

enum class Drag { kTable85, kBuiltIn };

/// The shipped deck of approach `k`: with table 8-5 (added when the deck does not carry it),
/// or with PROB INDRAG = 0 (the built-in coefficients of appendix C everywhere).
std::string ApproachDeck(int k, Drag drag) {
  std::string text = ReadText(kExamples / ("towed_body_approach" + std::to_string(k) + ".sdn"));
  EXPECT_FALSE(text.empty()) << "approach " << k;
  if (drag == Drag::kBuiltIn) {
    // PROB word 6 (INDRAG) 1 -> 0 (every occurrence: the comments quote the record too).
    for (std::size_t at; (at = text.find(",,1,1,386")) != std::string::npos;) {
      text.replace(at, 9, ",,1,0,386");
    }
    return text;
  }
  if (!HasDragDataSet(text)) {
    const std::size_t mate = text.find("\nMATE");
    EXPECT_NE(mate, std::string::npos);
    text.insert(mate + 1, kTable85DragSet);
  }
  return text;
}

/// Node positions relative to the tow point (node n + 1), in the deck's frame.
std::vector<Eigen::Vector3d> RelativeNodes(const model::State& s, int n) {
  std::vector<Eigen::Vector3d> p;
  const Eigen::Vector3d tow = Node(s, n + 1);
  for (int k = 1; k <= n + 1; ++k) p.push_back(Node(s, k) - tow);
  return p;
}

double MaxDistance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  return worst;
}

struct Variant {
  std::string name;
  std::string deck;
};

void CheckApproachesAgree(Drag drag) {
  const std::string a1 = ApproachDeck(1, drag), a2 = ApproachDeck(2, drag),
                    a3 = ApproachDeck(3, drag);
  std::vector<Variant> variants = {
      {"8-1: DEAD MNR+DMU, LIVE RFB x10, LIVE MNR", a1},
      {"8-1, last LIVE by VRR", Replace(a1, "CURR,1\nEND", "CURR,1\nSOLU,VRR\nEND")},
      {"8-2: LIVE RFB x100 (JDLI), LIVE VRR", a2},
      {"8-2, last LIVE by MNR", Replace(a2, "SOLU,VRR", "SOLU,MNR")},
      {"8-3: LIVE VRR from the sloped guess", a3},
      {"8-3, then LIVE MNR", Replace(a3, "CURR,1\nEND", "CURR,1\nLIVE\nSOLU,MNR\nCURR,1\nEND")},
  };
  std::printf("\nTowed body (example 8.1, %s), 10 elements: final states\n",
              drag == Drag::kTable85 ? "table 8-5 drag" : "built-in drag, INDRAG = 0");
  std::printf("%-44s %9s %6s %12s %12s %10s\n", "approach", "status", "iter", "body X", "body Y",
              "T top");
  std::vector<std::vector<Eigen::Vector3d>> finals;
  std::vector<std::string> names;
  for (const Variant& v : variants) {
    const StaticRun run = RunStaticDeck(v.deck, v.name);
    for (const solve::StaticResult& r : run.results)
      EXPECT_TRUE(validation::AllFinite(r)) << v.name;
    // Every variant must converge; a failed one is reported and left out of the comparison.
    EXPECT_TRUE(run.ok()) << v.name << "\n" << run.Messages();
    if (!run.ok()) {
      std::printf("%-44s %9s\n", v.name.c_str(), "FAILED");
      continue;
    }
    EXPECT_EQ(run.last().summary.status, solve::SolveStatus::kConverged) << v.name;
    int iterations = 0;
    for (const solve::StaticResult& r : run.results) iterations += r.summary.iterations;
    const model::State& s = run.last().state;
    finals.push_back(RelativeNodes(s, 10));
    names.push_back(v.name);
    std::printf("%-44s %9s %6d %12.4f %12.4f %10.3f\n", v.name.c_str(),
                validation::StatusName(run.last().summary.status), iterations, finals.back()[0].x(),
                finals.back()[0].y(), s.tensions[9]);
    // The tow is in the X-Y plane, the body trails downstream (+X) and below (+Y is down).
    EXPECT_GT(finals.back()[0].x(), 1000.0) << v.name;
    EXPECT_GT(finals.back()[0].y(), 500.0) << v.name;
    for (const Eigen::Vector3d& p : finals.back()) EXPECT_EQ(p.z(), 0.0) << v.name;
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < finals.size(); ++i) {
    for (std::size_t j = i + 1; j < finals.size(); ++j) {
      const double d = MaxDistance(finals[i], finals[j]);
      worst = std::max(worst, d);
      EXPECT_LT(d, 1e-4 * kCableLength) << names[i] << " vs " << names[j];
    }
  }
  std::printf(
      "largest node position difference between approaches: %.3e in = %.2e of the "
      "cable length\n",
      worst, worst / kCableLength);
  // And every one is the exact equilibrium of the discrete model (towed_cable.h) with that
  // drag: table 8-5 as printed (C_T = 0.02 C_N) on the cable, the built-in C_D on the sphere
  // (BODY IDRB = 0 in all three decks).
  TowedCableProblem q = Example81();
  if (drag == Drag::kTable85) {
    q.cable_drag = [](double re_n, double) { return reference::Table85Cable(re_n, 0.02); };
  }
  const TowedCableSolution exact = reference::SolveDiscreteTowedCable(q, 10);
  std::vector<Eigen::Vector3d> reference_nodes;
  for (int k = 0; k <= 10; ++k) {
    reference_nodes.emplace_back(exact.positions[k][0] - exact.tow_point[0],
                                 -(exact.positions[k][1] - exact.tow_point[1]), 0.0);
  }
  double off = 0.0;
  for (std::size_t i = 0; i < finals.size(); ++i) {
    const double d = MaxDistance(finals[i], reference_nodes);
    off = std::max(off, d);
    EXPECT_LT(d, 1e-4 * kCableLength) << names[i] << " vs the discrete exact equilibrium";
  }
  std::printf(
      "discrete exact equilibrium (reference): body at (%.4f, %.4f), top tension %.3f; "
      "largest distance of an approach from it %.3e in = %.2e of the cable length\n",
      reference_nodes[0].x(), reference_nodes[0].y(), exact.tensions.back(), off,
      off / kCableLength);
}

TEST(ValidationTowedBodyTest, ApproachesOfTables81To83ReachTheSameEquilibrium) {
  CheckApproachesAgree(Drag::kTable85);
}

TEST(ValidationTowedBodyTest, ApproachesReachTheSameEquilibriumWithTheBuiltInDrag) {
  CheckApproachesAgree(Drag::kBuiltIn);
}

// The built-in drag problem: approach 1's sequence (hanging start, DEAD damped MNR, LIVE RFB
// with the current ramped, LIVE MNR) with INDRAG = 0, N elements, tight error bounds on the
// last LIVE.
std::string BuiltInDragDeck(int n) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "TOWED BODY, BUILT-IN DRAG;\n"
                "PROB\n%d,%d,2,,-1,0,386\n"
                "FLUI\n0,0,.00252,.037\n"
                "BODY\n1,,-580.9,12\n"
                "MATE\n1,0,.35,.014112,1,W8,0,1.92E5,1\n"
                "NODE\n1,,,3360\n%d,1,W6,1,1,1\n"
                "ELEM\n1,1,2,,1,W8,1\n%d,%d,%d,,1\n"
                "BLOC;1,1\n"
                "FLOW\n1,1,212.8\n"
                "DEAD\nSOLU,,.001\n"
                "LIVE\nCURR,1,1,1\nSOLU,RFB\nSTEP,10\n"
                "LIVE\nCURR,1\nSOLU,MNR,,1E-10,1E-10\n"
                "END\n",
                n + 1, n, n + 1, n, n, n + 1);
  return buf;
}

TEST(ValidationTowedBodyTest, BuiltInDragMatchesTheContinuousTowedCable) {
  const TowedCableProblem q = Example81();
  const TowedCableSolution continuous = reference::SolveTowedCable(q, 40, 50);
  std::printf(
      "\nTowed body with the built-in drag (appendix C), against the discrete exact "
      "equilibrium and the continuous towed-cable equations (RK4, 2000 steps)\n");
  std::printf(
      "continuous: body at (%.4f, %.4f) from the tow point, top tension %.4f, body "
      "tension %.4f\n",
      continuous.positions[0][0] - continuous.tow_point[0],
      -(continuous.positions[0][1] - continuous.tow_point[1]), continuous.tensions.back(),
      continuous.body_tension);
  std::printf("%4s %12s %12s %10s | %14s %14s %14s\n", "N", "body X", "body Y", "T top",
              "vs discrete", "vs continuous", "discrete-cont.");
  double previous = 0.0;
  for (int n : {10, 20, 40}) {
    const StaticRun run = RunStaticDeck(BuiltInDragDeck(n), "builtin.sdn");
    ASSERT_TRUE(run.ok()) << n << "\n" << run.Messages();
    ASSERT_EQ(run.last().summary.status, solve::SolveStatus::kConverged);
    EXPECT_TRUE(validation::AllFinite(run.last()));
    const std::vector<Eigen::Vector3d> got = RelativeNodes(run.last().state, n);
    const TowedCableSolution discrete = reference::SolveDiscreteTowedCable(q, n);
    // References in the deck frame (Y down), relative to the tow point.
    std::vector<Eigen::Vector3d> exact, cont;
    for (int k = 0; k <= n; ++k) {
      exact.emplace_back(discrete.positions[k][0] - discrete.tow_point[0],
                         -(discrete.positions[k][1] - discrete.tow_point[1]), 0.0);
      const auto& pc = continuous.positions[static_cast<std::size_t>(k * (40 / n))];
      cont.emplace_back(pc[0] - continuous.tow_point[0], -(pc[1] - continuous.tow_point[1]), 0.0);
    }
    const double vs_discrete = MaxDistance(got, exact);
    const double vs_continuous = MaxDistance(got, cont);
    const double discretisation = MaxDistance(exact, cont);
    std::printf("%4d %12.4f %12.4f %10.4f | %8.2e (%.0e L) %8.3f (%.1e L) %8.3f (%.1e L)\n", n,
                got[0].x(), got[0].y(), run.last().state.tensions[n - 1], vs_discrete,
                vs_discrete / kCableLength, vs_continuous, vs_continuous / kCableLength,
                discretisation, discretisation / kCableLength);
    // The solver solves the discrete model exactly (to its error bounds) ...
    EXPECT_LT(vs_discrete, 1e-6 * kCableLength) << n;
    for (int e = 0; e < n; ++e) {
      EXPECT_NEAR(run.last().state.tensions[e], discrete.tensions[e], 1e-6 * 721.0) << n;
    }
    // ... so it is off the continuous cable by the discretisation error, falling ~4x per
    // doubling.
    EXPECT_LT(vs_continuous, discretisation + 1e-6 * kCableLength) << n;
    if (previous > 0.0) {
      EXPECT_GT(previous / vs_continuous, 3.0) << n;
      EXPECT_LT(previous / vs_continuous, 5.0) << n;
    }
    previous = vs_continuous;
  }
}

}  // namespace
}  // namespace seadyn
