// Validation of the static solver against independent solutions:
//  - the elastic catenary between fixed supports at different heights, against the exact
//    solution of the discrete N-element model (test/solve/reference/discrete_chain.h) and
//    Irvine's continuous elastic catenary (elastic_catenary.h), for N = 20, 40, 80;
//  - the vertical line with a weight at its end, power law and table (vertical_line.h), for
//    N = 1, 5, 50.
// Suites ValidationReference* test the reference solutions themselves (known limits); they
// do not touch the code under test.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "reference/discrete_chain.h"
#include "reference/elastic_catenary.h"
#include "reference/solve_harness.h"
#include "reference/vertical_line.h"

namespace seadyn {
namespace {

using reference::ChainSolution;
using reference::ElasticCatenary;
using validation::Node;
using validation::ReactionAt;
using validation::RunStaticDeck;
using validation::StaticRun;

// ---------------------------------------------------------------------------------------------
// The references on their own.

// Nodal balance of a discrete chain solution, recomputed from its node positions alone: each
// element's tension from its stretched length (T = EA (l − l0)/l0), then the force sum at
// every interior node. Returns the largest |sum| (F).
double ChainImbalance(const reference::ChainProblem& p, const ChainSolution& s) {
  const int n = static_cast<int>(p.elements.size());
  double worst = 0.0;
  for (int j = 1; j < n; ++j) {
    std::array<double, 2> f = {0.0, -0.5 * (p.elements[j - 1].weight + p.elements[j].weight)};
    for (int side : {-1, +1}) {
      const int e = side < 0 ? j - 1 : j;
      const auto& a = s.nodes[j];
      const auto& b = s.nodes[side < 0 ? j - 1 : j + 1];
      const double l = std::hypot(b[0] - a[0], b[1] - a[1]);
      const double l0 = p.elements[e].unstretched_length;
      const double t = p.elements[e].ea * (l - l0) / l0;
      f[0] += t * (b[0] - a[0]) / l;
      f[1] += t * (b[1] - a[1]) / l;
    }
    worst = std::max(worst, std::hypot(f[0], f[1]));
  }
  return worst;
}

TEST(ValidationReferenceTest, DiscreteChainIsInEquilibriumAndClosesOnTheSupports) {
  for (int n : {2, 7, 40}) {  // (one straight element of 130 cannot span 102)
    const reference::ChainProblem p = reference::UniformChain(100.0, 20.0, 130.0, 10.0, 1e5, n);
    const std::optional<ChainSolution> s = reference::SolveDiscreteChain(p);
    ASSERT_TRUE(s.has_value()) << n;
    EXPECT_NEAR(s->nodes.back()[0], 100.0, 1e-10);
    EXPECT_NEAR(s->nodes.back()[1], 20.0, 1e-10);
    EXPECT_LT(ChainImbalance(p, *s), 1e-9 * 1300.0) << n;
    // The supports carry the whole weight and balance each other horizontally.
    EXPECT_NEAR(s->reaction_a[1] + s->reaction_b[1], 1300.0, 1e-9);
    EXPECT_EQ(s->reaction_a[0], -s->reaction_b[0]);
  }
}

TEST(ValidationReferenceTest, DiscreteChainOfTwoSymmetricElementsByHand) {
  // Level supports 2c apart, two elements of l0 each: the middle node carries W = w·l0 and
  // each element V = W/2, so H solves l0·H·(1/T + 1/EA) = c, T = sqrt(H² + W²/4).
  const double c = 40.0, l0 = 50.0, w = 2.0, ea = 1e4, weight = w * l0;
  reference::ChainProblem p = reference::UniformChain(2 * c, 0.0, 2 * l0, w, ea, 2);
  const std::optional<ChainSolution> s = reference::SolveDiscreteChain(p);
  ASSERT_TRUE(s.has_value());
  double lo = 1.0, hi = 1e4;  // bisection, increasing in H
  for (int i = 0; i < 200; ++i) {
    const double h = 0.5 * (lo + hi);
    const double t = std::hypot(h, 0.5 * weight);
    (l0 * h * (1.0 / t + 1.0 / ea) > c ? hi : lo) = h;
  }
  EXPECT_NEAR(s->horizontal_tension, 0.5 * (lo + hi), 1e-9);
  EXPECT_NEAR(s->v0, -0.5 * weight, 1e-9);
  EXPECT_NEAR(s->reaction_a[1], 0.5 * weight + 0.5 * weight, 1e-9);  // V plus its own lump
}

TEST(ValidationReferenceTest, IrvineInextensibleLimitIsTheClassicalCatenary) {
  // Level supports 2c apart: S = 2a·sinh(c/a), H = w·a, mid-span sag a·(cosh(c/a) − 1).
  const double a = 75.0, c = 50.0, w = 3.0;
  const double s_total = 2.0 * a * std::sinh(c / a);
  const std::optional<ElasticCatenary> k =
      ElasticCatenary::Solve(2 * c, 0.0, s_total, w, std::numeric_limits<double>::infinity());
  ASSERT_TRUE(k.has_value());
  EXPECT_NEAR(k->horizontal_tension(), w * a, 1e-9 * w * a);
  EXPECT_NEAR(k->SagAt(0.5 * s_total), a * (std::cosh(c / a) - 1.0), 1e-9);
  EXPECT_NEAR(k->X(0.5 * s_total), c, 1e-9);
  EXPECT_NEAR(k->va(), -0.5 * w * s_total, 1e-9);
  // Very stiff: the elastic solution tends to the inextensible one (stretch ∝ 1/EA).
  const std::optional<ElasticCatenary> stiff = ElasticCatenary::Solve(2 * c, 0.0, s_total, w, 1e12);
  ASSERT_TRUE(stiff.has_value());
  EXPECT_NEAR(stiff->horizontal_tension(), w * a, 1e-4 * w * a);
}

TEST(ValidationReferenceTest, IrvineClosesOnTheSupportsAndStretchesByTheTension) {
  const std::optional<ElasticCatenary> k = ElasticCatenary::Solve(100.0, 20.0, 130.0, 10.0, 1e5);
  ASSERT_TRUE(k.has_value());
  EXPECT_NEAR(k->X(130.0), 100.0, 1e-10);
  EXPECT_NEAR(k->Z(130.0), 20.0, 1e-10);
  // Stretched arc length = ∫(1 + T/EA) ds, by Simpson, against the chord sum of X, Z.
  const int m = 20000;  // chord-sum error ~ S·κ²h²/24 ~ 1.5e-7
  double arc = 0.0, stretched = 0.0;
  for (int i = 0; i < m; ++i) {
    const double s0 = 130.0 * i / m, s1 = 130.0 * (i + 1) / m, sm = 0.5 * (s0 + s1);
    arc += std::hypot(k->X(s1) - k->X(s0), k->Z(s1) - k->Z(s0));
    stretched +=
        (s1 - s0) / 6.0 *
        ((1 + k->Tension(s0) / 1e5) + 4 * (1 + k->Tension(sm) / 1e5) + (1 + k->Tension(s1) / 1e5));
  }
  EXPECT_NEAR(arc, stretched, 1e-6);
  EXPECT_GT(stretched, 130.0 * (1.0 + 300.0 / 1e5));
}

TEST(ValidationReferenceTest, DiscreteChainConvergesToIrvineAtSecondOrder) {
  const std::optional<ElasticCatenary> k = ElasticCatenary::Solve(100.0, 20.0, 130.0, 10.0, 1e5);
  ASSERT_TRUE(k.has_value());
  double previous = 0.0;
  for (int n : {10, 20, 40, 80, 160}) {
    const std::optional<ChainSolution> s =
        reference::SolveDiscreteChain(reference::UniformChain(100.0, 20.0, 130.0, 10.0, 1e5, n));
    ASSERT_TRUE(s.has_value());
    const double e = std::abs(s->horizontal_tension / k->horizontal_tension() - 1.0);
    if (previous > 0.0) {
      EXPECT_NEAR(previous / e, 4.0, 0.05) << n;
    }
    previous = e;
  }
}

TEST(ValidationReferenceTest, VerticalLineClosedForms) {
  // Linear law: the midpoint sum is the continuous stretch for any N.
  const auto linear = reference::StrainOfTension::PowerLaw(2e5, 1.0);
  for (int n : {1, 3, 50}) {
    const reference::VerticalLineSolution s =
        reference::SolveVerticalLine(100.0, 4.0, 1500.0, n, linear);
    EXPECT_NEAR(s.stretch, (1500.0 * 100.0 + 0.5 * 4.0 * 100.0 * 100.0) / 2e5, 1e-12);
    EXPECT_EQ(s.top_reaction, 1900.0);
  }
  // Weightless line, power law: S·ε(W) for any N.
  const auto power = reference::StrainOfTension::PowerLaw(1e5, 1.5);
  for (int n : {1, 5}) {
    EXPECT_NEAR(reference::SolveVerticalLine(100.0, 0.0, 2000.0, n, power).stretch,
                100.0 * std::pow(0.02, 1.0 / 1.5), 1e-12);
  }
  // Table: inverse of a piecewise-linear law, continued beyond its ends.
  const auto table =
      reference::StrainOfTension::Table({{0.0, 0.0}, {0.01, 1000.0}, {0.02, 3000.0}});
  EXPECT_DOUBLE_EQ(table(500.0), 0.005);
  EXPECT_DOUBLE_EQ(table(2000.0), 0.015);
  EXPECT_DOUBLE_EQ(table(5000.0), 0.03);
}

// ---------------------------------------------------------------------------------------------
// The solver against them.

// Problem units: m, N. Supports A (node 1) at the origin and B (node N+1) at (100, 0, 20),
// Z up (IDIR = −3); weight 10 N/m, EA = 1e5 N (linear power law); no fluid (weight = G3
// exactly). As a SEADYN user sets up a catenary (table 8-7): the interior nodes from a LINE
// free-sag catenary (NCAT 2, w = 10, H = 400: a guess), ISIGO 1 (the LINE positions are the
// unstretched state: element k's unstretched length is its chord on that curve, total ≈ 129.7)
// and TENS dummy tensions from the LINE catenary (LCODE 1), tension-only elements.
// The references take the model's unstretched lengths: the discrete chain element by element,
// Irvine's catenary with their sum S_N (uniform-angle stations are a smooth grading, so the
// discrete error is still O(h²)); the mid-span sag is at node N/2 + 1, compared with Irvine's
// at the same Lagrangian coordinate.
constexpr double kSpan = 100.0, kRise = 20.0, kWeight = 10.0, kEa = 1e5;

std::string CatenaryDeck(int n) {
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "ELASTIC CATENARY BETWEEN SUPPORTS AT DIFFERENT HEIGHTS;\nPROB\n%d,%d,-3,,-1,,9.81\n"
      "MATE\n1,0,.05,10,,,,0,1E5,1\nNODE\n1,,0,0,0,1,1,1\n%d,,100,0,20,1,1,1\n"
      "LINE\n%d,1,%d,1,0,2,2,10,400\nELEM\n1,1,2,,1,0,1,1\n%d,%d,%d,,1,0,1\n"
      "TENS\n1,%d,1,1\nDEAD\nSOLU,MNR,,1E-11,1E-11\nEND\n",
      n + 1, n, n + 1, n - 1, n + 1, n, n, n + 1, n);
  return buf;
}

double Rel(double a, double b) { return std::abs(a / b - 1.0); }

struct CatenaryFigures {
  double h = 0.0, ra_x = 0.0, ra_z = 0.0, rb_x = 0.0, rb_z = 0.0, sag = 0.0;
};

TEST(ValidationCatenaryTest, MatchesTheDiscreteExactSolutionAndConvergesToIrvine) {
  std::printf(
      "\nElastic catenary: span %g, rise %g, w %g, EA %g; errors relative to the discrete "
      "exact solution (d*) and to Irvine's catenary of the same length (e*)\n",
      kSpan, kRise, kWeight, kEa);
  std::printf("%4s %4s %11s %11s %11s | %8s %8s %8s %8s %8s | %9s %9s %9s %9s\n", "N", "iter",
              "S_N", "H", "mid sag", "dH", "dRAz", "dRBz", "dsag", "dnode", "eH", "eRAz", "eRBz",
              "esag");
  std::vector<std::array<double, 4>> errors;  // vs Irvine: H, R_Az, R_Bz, sag
  for (int n : {20, 40, 80}) {
    const StaticRun run = RunStaticDeck(CatenaryDeck(n), "catenary.sdn");
    ASSERT_TRUE(run.ok()) << n << "\n" << run.Messages();
    ASSERT_EQ(run.last().summary.status, solve::SolveStatus::kConverged) << run.Messages();
    EXPECT_TRUE(validation::AllFinite(run.last()));

    // The discrete problem as the deck defines it: ISIGO 1, l0 = the initial chords.
    reference::ChainProblem p;
    p.span = kSpan;
    p.rise = kRise;
    double s_total = 0.0, s_mid = 0.0;
    for (int e = 0; e < n; ++e) {
      const double l0 = run.initial().unstretched_lengths[e];
      ASSERT_NEAR(l0, (Node(run.initial(), e + 2) - Node(run.initial(), e + 1)).norm(), 1e-12);
      p.elements.push_back({l0, kEa, kWeight * l0});
      s_total += l0;
      if (e < n / 2) s_mid += l0;
    }
    const std::optional<ChainSolution> ref = reference::SolveDiscreteChain(p);
    ASSERT_TRUE(ref.has_value());
    const std::optional<ElasticCatenary> irvine =
        ElasticCatenary::Solve(kSpan, kRise, s_total, kWeight, kEa);
    ASSERT_TRUE(irvine.has_value());
    const CatenaryFigures exact{irvine->horizontal_tension(), irvine->ReactionA()[0],
                                irvine->ReactionA()[1],       irvine->ReactionB()[0],
                                irvine->ReactionB()[1],       irvine->SagAt(s_mid)};

    const model::State& s = run.last().state;
    const Eigen::Vector3d ra = ReactionAt(run.last(), 1);
    const Eigen::Vector3d rb = ReactionAt(run.last(), n + 1);
    const Eigen::Vector3d mid = Node(s, n / 2 + 1);
    const CatenaryFigures got{rb.x(), ra.x(), ra.z(),
                              rb.x(), rb.z(), kRise * mid.x() / kSpan - mid.z()};
    const auto& rm = ref->nodes[static_cast<std::size_t>(n / 2)];
    const double ref_sag = kRise * rm[0] / kSpan - rm[1];

    // Against the exact discrete solution: 1e-4 relative (the acceptance bound).
    EXPECT_LT(Rel(got.h, ref->horizontal_tension), 1e-4) << n;
    EXPECT_LT(Rel(got.ra_x, ref->reaction_a[0]), 1e-4) << n;
    EXPECT_LT(Rel(got.ra_z, ref->reaction_a[1]), 1e-4) << n;
    EXPECT_LT(Rel(got.rb_x, ref->reaction_b[0]), 1e-4) << n;
    EXPECT_LT(Rel(got.rb_z, ref->reaction_b[1]), 1e-4) << n;
    EXPECT_LT(Rel(got.sag, ref_sag), 1e-4) << n;
    // Every node and tension too, and the structure stays in the X-Z plane.
    double worst_node = 0.0, worst_tension = 0.0;
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector3d q = Node(s, k + 1);
      worst_node =
          std::max(worst_node, std::hypot(q.x() - ref->nodes[k][0], q.z() - ref->nodes[k][1]));
      EXPECT_EQ(q.y(), 0.0);
    }
    for (int e = 0; e < n; ++e) {
      worst_tension = std::max(worst_tension, Rel(s.tensions[e], ref->tensions[e]));
    }
    EXPECT_LT(worst_node, 1e-4 * s_total) << n;
    EXPECT_LT(worst_tension, 1e-4) << n;
    // Loads and reactions balance: the supports carry the whole weight.
    EXPECT_NEAR(ra.z() + rb.z(), kWeight * s_total, 1e-9 * kWeight * s_total);

    const std::array<double, 4> e = {Rel(got.h, exact.h), Rel(got.ra_z, exact.ra_z),
                                     Rel(got.rb_z, exact.rb_z), Rel(got.sag, exact.sag)};
    errors.push_back(e);
    std::printf(
        "%4d %4d %11.6f %11.6f %11.6f | %8.1e %8.1e %8.1e %8.1e %8.1e | %9.3e %9.3e "
        "%9.3e %9.3e\n",
        n, run.last().summary.iterations, s_total, got.h, got.sag,
        Rel(got.h, ref->horizontal_tension), Rel(got.ra_z, ref->reaction_a[1]),
        Rel(got.rb_z, ref->reaction_b[1]), Rel(got.sag, ref_sag), worst_node / s_total, e[0], e[1],
        e[2], e[3]);
  }
  ASSERT_EQ(errors.size(), 3u);
  const char* names[] = {"H", "R_Az", "R_Bz", "mid sag"};
  for (int q = 0; q < 4; ++q) {
    for (int i = 0; i + 1 < 3; ++i) {
      const double ratio = errors[i][q] / errors[i + 1][q];
      std::printf("error ratio against Irvine, %-7s N %d -> %d: %.3f\n", names[q], 20 << i, 40 << i,
                  ratio);
      EXPECT_GE(ratio, 3.0) << names[q];
      EXPECT_LE(ratio, 5.0) << names[q];
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Vertical line with a weight at its end. Units m, N; Z up; the line hangs from node 1 at the
// origin (fixed) to node N+1; a point load −W in Z at node N+1 (DEAD: gravity factor λ, the
// load held at 1 by default, LVAR 7.1.8 note 2 — both reach 1 at the end). ISIGO 2 with DSO
// = S/N and the nodes at a 5 % stretch guess.
constexpr double kLineLength = 100.0, kLineWeight = 10.0, kEndWeight = 2500.0;

std::string VerticalLineDeck(int n, const std::string& mate) {
  const double l0 = kLineLength / n;
  char buf[256];
  std::string d = "VERTICAL LINE WITH A WEIGHT AT ITS END;\nPROB\n";
  std::snprintf(buf, sizeof buf, "%d,%d,-3,,-1,,9.81\nMATE\n%s\nNODE\n1,,0,0,0,1,1,1\n", n + 1, n,
                mate.c_str());
  d += buf;
  // Written out: NODE KSKP generation would copy node 1's fixity (6.14 note 5).
  for (int k = 1; k <= n; ++k) {
    std::snprintf(buf, sizeof buf, "%d,,0,0,%.17g\n", k + 1, -1.05 * l0 * k);
    d += buf;
  }
  d += "ELEM\n";
  for (int i = 1; i <= n; ++i) {
    std::snprintf(buf, sizeof buf, "%d,%d,%d,,1,0,1,%s,0,%.17g\n", i, i, i + 1, i == 1 ? "2" : "",
                  l0);
    d += buf;
  }
  std::snprintf(buf, sizeof buf, "DEAD\nLOAD,1,0,0,%.17g,%d\nSOLU,MNR,,1E-12,1E-12\nEND\n",
                -kEndWeight, n + 1);
  d += buf;
  return d;
}

void CheckVerticalLine(const std::string& mate, const reference::StrainOfTension& strain,
                       const char* label) {
  std::printf("\nVertical line, %s: S %g, w %g, end weight %g\n", label, kLineLength, kLineWeight,
              kEndWeight);
  std::printf("%4s %5s %16s %16s %16s %16s %10s %10s\n", "N", "iter", "top reaction", "exact",
              "stretch", "exact", "rel R", "rel dL");
  for (int n : {1, 5, 50}) {
    const StaticRun run = RunStaticDeck(VerticalLineDeck(n, mate), "vertical.sdn");
    ASSERT_TRUE(run.ok()) << label << " N " << n << "\n" << run.Messages();
    ASSERT_EQ(run.last().summary.status, solve::SolveStatus::kConverged) << run.Messages();
    EXPECT_TRUE(validation::AllFinite(run.last()));
    for (int e = 0; e < n; ++e) {
      ASSERT_DOUBLE_EQ(run.initial().unstretched_lengths[e], kLineLength / n);
    }
    const reference::VerticalLineSolution ref =
        reference::SolveVerticalLine(kLineLength, kLineWeight, kEndWeight, n, strain);
    const Eigen::Vector3d top = ReactionAt(run.last(), 1);
    const Eigen::Vector3d bottom = Node(run.last().state, n + 1);
    const double stretch = -bottom.z() - kLineLength;
    std::printf("%4d %5d %16.9f %16.9f %16.12f %16.12f %10.2e %10.2e\n", n,
                run.last().summary.iterations, top.z(), ref.top_reaction, stretch, ref.stretch,
                Rel(top.z(), ref.top_reaction), Rel(stretch, ref.stretch));
    EXPECT_LT(Rel(top.z(), ref.top_reaction), 1e-6) << label << " N " << n;
    EXPECT_LT(Rel(stretch, ref.stretch), 1e-6) << label << " N " << n;
    EXPECT_NEAR(top.x(), 0.0, 1e-9 * kEndWeight);
    EXPECT_NEAR(top.y(), 0.0, 1e-9 * kEndWeight);
    EXPECT_NEAR(bottom.x(), 0.0, 1e-12);
    EXPECT_NEAR(bottom.y(), 0.0, 1e-12);
    for (int k = 1; k <= n; ++k) {  // element k from the bottom is deck element n − k + 1
      EXPECT_LT(Rel(run.last().state.tensions[n - k], ref.tensions[k - 1]), 1e-6);
    }
  }
}

TEST(ValidationVerticalLineTest, PowerLawTopReactionAndStretchAreExact) {
  // T = 1e5·ε^1.5.
  CheckVerticalLine("1,0,.05,10,,,,0,1E5,1.5", reference::StrainOfTension::PowerLaw(1e5, 1.5),
                    "power law T = 1e5 eps^1.5");
}

TEST(ValidationVerticalLineTest, TableTopReactionAndStretchAreExact) {
  // Four points; the tensions (2500 to 3500) cross the break at 3000 and, above 5000 never.
  CheckVerticalLine("1,0,.05,10,,,,4,0,0,0,0,1000,.01,3000,.02,5000,.04",
                    reference::StrainOfTension::Table(
                        {{0.0, 0.0}, {0.01, 1000.0}, {0.02, 3000.0}, {0.04, 5000.0}}),
                    "table (0,0) (.01,1000) (.02,3000) (.04,5000)");
}

TEST(ValidationVerticalLineTest, LinearLawStretchIsTheContinuousOneForAnyCount) {
  // b = 1: the discrete stretch is the continuous (W·S + w·S²/2)/EA for any N.
  const double continuous =
      (kEndWeight * kLineLength + 0.5 * kLineWeight * kLineLength * kLineLength) / 2e5;
  for (int n : {1, 5, 50}) {
    const StaticRun run = RunStaticDeck(VerticalLineDeck(n, "1,0,.05,10,,,,0,2E5,1"), "lin.sdn");
    ASSERT_TRUE(run.ok()) << run.Messages();
    const double stretch = -Node(run.last().state, n + 1).z() - kLineLength;
    EXPECT_LT(Rel(stretch, continuous), 1e-6) << n;
    EXPECT_LT(Rel(ReactionAt(run.last(), 1).z(), kEndWeight + kLineWeight * kLineLength), 1e-6);
  }
}

}  // namespace
}  // namespace seadyn
