// Tests of MODE (include/seadyn/analysis/mode.h): the hanging chain against the discrete
// lumped model and the continuum (Bessel) frequencies, the taut string's transverse and axial
// frequencies, dense against sparse, MSOL ordering and flags, MODE's FIX/FREE/MOVE, failures.

#include "seadyn/analysis/mode.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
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

namespace seadyn::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 32.17;

using Case = test_support::DeckCase;

std::unique_ptr<Case> Load(const std::string& text) { return test_support::LoadDeck(text); }

std::string Num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string Join(const std::vector<std::string>& v) { return test_support::JoinLines(v); }

// A chain of unstretched length kL, mass 1 per length (G3 = g), EA = 1e9, in vacuum (no FLUI),
// hanging from node 1 (fixed) along -Y in its lumped equilibrium: element j (1-based, from the
// top) carries T_j = w h (N - j + 1/2) and is stretched to h (1 + T_j/EA).
constexpr double kL = 100.0;
constexpr double kEA = 1e9;

double ChainTension(int n, int j) { return kG * (kL / n) * (n - j + 0.5); }
double ChainLength(int n, int j) { return (kL / n) * (1.0 + ChainTension(n, j) / kEA); }

std::string ChainDeck(int n, const std::string& sao = "MODE\n") {
  const double h = kL / n;
  std::string t = "CHAIN;\nPROB\n" + std::to_string(n + 1) + "," + std::to_string(n) + ",-2\n";
  t += "MATE\n1,,0," + Num(kG) + ",,,,0," + Num(kEA) + ",1\n";
  t += "NODE\n1,,0,0,0,1,1,1\n";
  double y = 0.0;
  for (int j = 1; j <= n; ++j) {
    y -= ChainLength(n, j);
    t += std::to_string(j + 1) + ",,0," + Num(y) + ",0\n";
  }
  t += "ELEM\n1,1,2,,1,W8,2,," + Num(h) + "\n";
  for (int j = 2; j <= n; ++j) {
    t += std::to_string(j) + "," + std::to_string(j) + "," + std::to_string(j + 1) + ",,1,W10," +
         Num(h) + "\n";
  }
  return t + sao + "END\n";
}

// The discrete lumped chain's transverse eigenproblem, independently: masses h (interior) and
// h/2 (bottom), spring T_j / l_j between node j-1 and j. Ascending λ; `vectors` M-normalised
// (rows: nodes 2..N+1).
struct Discrete {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  Eigen::VectorXd mass;
};
// The tensions and lengths come from the state's positions as the program sees them (the
// deck's rounded coordinates change a strain of 1e-6 by 1e-8 relative).
Discrete ChainDiscrete(int n, const model::State& state) {
  const double h = kL / n;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd m = Eigen::VectorXd::Constant(n, h);
  m[n - 1] = h / 2;
  for (int j = 1; j <= n; ++j) {
    const double l =
        (state.positions.segment<3>(3 * j) - state.positions.segment<3>(3 * (j - 1))).norm();
    const double s = kEA * (l - h) / h / l;
    const int below = j - 1;  // row of node j+1
    k(below, below) += s;
    if (below > 0) {
      k(below - 1, below - 1) += s;
      k(below, below - 1) -= s;
      k(below - 1, below) -= s;
    }
  }
  const Eigen::VectorXd is = m.cwiseSqrt().cwiseInverse();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(is.asDiagonal() * k * is.asDiagonal());
  return {es.eigenvalues(), is.asDiagonal() * es.eigenvectors(), m};
}

// The X or Z (j = 0, 2) part of a shape on nodes 2..N+1.
Eigen::VectorXd Part(const Eigen::VectorXd& shape, int j) {
  const int n = static_cast<int>(shape.size()) / 3 - 1;
  Eigen::VectorXd p(n);
  for (int i = 0; i < n; ++i) p[i] = shape[3 * (i + 1) + j];
  return p;
}

// Checks that modes a, a+1 of `r` are the discrete transverse mode k in both planes.
void ExpectPairInBothPlanes(const ModeResult& r, int a, const Discrete& d, int k, double tol) {
  const double lambda = d.values[k];
  for (int q = a; q < a + 2; ++q) {
    EXPECT_NEAR(r.modes[q].eigenvalue / lambda, 1.0, tol) << "mode " << q + 1;
    EXPECT_NEAR(r.modes[q].omega / std::sqrt(lambda), 1.0, tol) << "mode " << q + 1;
    EXPECT_NEAR(Part(r.modes[q].shape, 1).norm(), 0.0, 1e-9) << "no vertical motion";
  }
  // Coordinates of the pair's X and Z parts along the discrete shape u: orthogonal, full rank.
  const Eigen::VectorXd mu = d.mass.asDiagonal() * d.vectors.col(k);
  Eigen::Matrix2d c;
  for (int q = 0; q < 2; ++q) {
    const Eigen::VectorXd& s = r.modes[a + q].shape;
    c(q, 0) = Part(s, 0).dot(mu);
    c(q, 1) = Part(s, 2).dot(mu);
    // The parts are multiples of u.
    const Eigen::VectorXd u = d.vectors.col(k);
    EXPECT_NEAR((Part(s, 0) - c(q, 0) * u).norm(), 0.0, 1e-6 * u.norm() * (1 + std::abs(c(q, 0))));
    EXPECT_NEAR((Part(s, 2) - c(q, 1) * u).norm(), 0.0, 1e-6 * u.norm() * (1 + std::abs(c(q, 1))));
  }
  EXPECT_NEAR(std::abs(c.determinant()) / (c.row(0).norm() * c.row(1).norm()), 1.0, 1e-6);
}

TEST(ModeTest, HangingChainMatchesTheDiscreteLumpedModel) {
  const int n = 20;
  auto c = Load(ChainDeck(n));
  ASSERT_TRUE(c->built);
  const ModeResult r = SolveModes(c->model(), c->sao(0), ModeContext{}, c->state());
  ASSERT_FALSE(r.summary.failed()) << Join(r.summary.messages);
  EXPECT_EQ(r.summary.status, solve::SolveStatus::kConverged);
  EXPECT_TRUE(r.summary.messages.empty()) << Join(r.summary.messages);
  EXPECT_EQ(r.free_count, 3 * n);
  ASSERT_EQ(static_cast<int>(r.modes.size()), 3 * n);  // n <= kAllModesLimit: every mode
  EXPECT_TRUE(r.dense);
  EXPECT_LT(r.summary.residual, 1e-14);
  const Discrete d = ChainDiscrete(n, c->state());
  // The 2n transverse modes in pairs, then the n axial ones (EA/h >> T/h).
  for (int k = 0; k < n; ++k) ExpectPairInBothPlanes(r, 2 * k, d, k, 1e-9);
  EXPECT_GT(r.modes[2 * n].eigenvalue, 100 * d.values[n - 1]);
  for (int q = 0; q < 3 * n; ++q) {
    EXPECT_EQ(r.modes[q].number, q + 1);
    EXPECT_NEAR(r.modes[q].frequency, r.modes[q].omega / (2 * kPi), 1e-15 * r.modes[q].omega);
    EXPECT_NEAR(r.modes[q].period * r.modes[q].omega, 2 * kPi, 1e-12);
    EXPECT_EQ(r.modes[q].shape.cwiseAbs().maxCoeff(), 1.0);
    EXPECT_EQ(r.modes[q].shape.maxCoeff(), 1.0);
    EXPECT_EQ(r.modes[q].shape.head<3>(), Eigen::Vector3d::Zero());  // the fixed top
    EXPECT_GT(r.modes[q].modal_mass, 0.0);
  }
}

TEST(ModeTest, HangingChainConvergesToTheBesselFrequencies) {
  const double z[3] = {2.404825557695773, 5.520078110286311, 8.653727912911013};
  std::vector<std::array<double, 3>> errors;
  for (int n : {10, 20, 40, 80, 160, 320}) {
    auto c = Load(ChainDeck(n));
    ASSERT_TRUE(c->built);
    ModeContext ctx;
    ctx.mode_count = 6;
    const ModeResult r = SolveModes(c->model(), c->sao(0), ctx, c->state());
    ASSERT_FALSE(r.summary.failed()) << Join(r.summary.messages);
    ASSERT_EQ(r.modes.size(), 6u);
    EXPECT_EQ(r.dense, 3 * n <= kDenseLimit);
    double length = 0.0;
    for (int j = 1; j <= n; ++j) length += ChainLength(n, j);
    const Discrete d = ChainDiscrete(n, c->state());
    std::array<double, 3> e{};
    for (int k = 0; k < 3; ++k) {
      ExpectPairInBothPlanes(r, 2 * k, d, k, 1e-6);
      const double exact = z[k] / 2 * std::sqrt(kG / length);
      e[static_cast<std::size_t>(k)] = std::abs(r.modes[2 * k].omega / exact - 1.0);
    }
    std::printf("chain N=%4d (%s): relative error of w1 %.3e  w2 %.3e  w3 %.3e\n", n,
                r.dense ? "dense " : "sparse", e[0], e[1], e[2]);
    errors.push_back(e);
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      // The error falls, and at least halves with each doubling of the element count.
      EXPECT_LT(errors[i][k], 0.5 * errors[i - 1][k]) << "N step " << i << " mode " << k + 1;
    }
  }
  EXPECT_LT(errors.back()[2], 1e-3);
}

// A string of N elements along X, both ends fixed, no gravity (IDIR 0; GRAV converts G3 to
// mass), tension kT, mass per unstretched length kMass.
constexpr double kT = 100.0;
constexpr double kMass = 0.25;
constexpr double kStringEA = 1e5;

std::string StringDeck(int n, double span, double g3 = kMass * kG) {
  const double h = span / n;
  const double l0 = h / (1.0 + kT / kStringEA);
  std::string t = "STRING;\nPROB\n" + std::to_string(n + 1) + "," + std::to_string(n) + ",0,,,," +
                  Num(kG) + "\n";
  t += "MATE\n1,,0.1," + Num(g3) + ",,,,0," + Num(kStringEA) + ",1\n";
  t += "NODE\n1,,0,0,0,1,1,1\n";
  for (int i = 1; i < n; ++i) t += std::to_string(i + 1) + ",," + Num(i * h) + ",0,0\n";
  t += std::to_string(n + 1) + ",," + Num(span) + ",0,0,1,1,1\n";
  t += "ELEM\n1,1,2,,1,W8,2,," + Num(l0) + "\n";
  for (int j = 2; j <= n; ++j) {
    t += std::to_string(j) + "," + std::to_string(j) + "," + std::to_string(j + 1) + ",,1,W10," +
         Num(l0) + "\n";
  }
  return t + "MODE\nEND\n";
}

TEST(ModeTest, RigidBodyRotationOnATautLine) {
  // A buoy held at its centre (node 4 fixed, its X and Y angles fixed) turning about Z, BMOM I,
  // a slave at offset a along X pulled radially by a taut line (tension T, length L, mass per
  // length μ, half its mass lumped at the slave) to an anchor; no gravity. Turning by φ moves
  // the slave a·φ across the line (the line's T/L) and draws it in by a(1 − cos φ) against T:
  // ω² = T·a·(1 + a/L) / (I + μ·l0/2·a²), exactly for this discrete model.
  const double a = 2.0, length = 10.0, inertia = 3.0;
  const double l0 = length / (1.0 + kT / kStringEA);
  std::string t = "TURNING BUOY;\nPROB\n7,2,0,,,," + Num(kG) + "\n";
  t += "MATE\n1,,0.1," + Num(kMass * kG) + ",,,,0," + Num(kStringEA) + ",1\n";
  t += "BODY;1,,-10,1,,,,," + Num(inertia) + "\n";
  t += "NODE\n1,," + Num(a + length) + ",0,0,1,1,1\n2,,100,0,0,1,1,1\n3,,101,0,0,1,1,1\n";
  t +=
      "4,,0,0,0,1,1,1\n5,,0,0,0,1,1,0\n6,," + Num(a) + ",0,0,4,4,4\n7,," + Num(-a) + ",0,0,4,4,4\n";
  t += "ELEM\n1,6,1,,1,W8,2,," + Num(l0) + "\n2,2,3,,1,W10,1\nBLOC;1,4\nMODE\nEND\n";
  auto c = Load(t);
  ASSERT_TRUE(c->built);
  for (ModeSolver solver : {ModeSolver::kDense, ModeSolver::kSparse}) {
    ModeContext ctx;
    ctx.solver = solver;
    const ModeResult r = SolveModes(c->model(), c->sao(0), ctx, c->state());
    ASSERT_FALSE(r.summary.failed()) << Join(r.summary.messages);
    ASSERT_EQ(r.free_count, 1);
    ASSERT_EQ(r.modes.size(), 1u);
    const double expected =
        std::sqrt(kT * a * (1.0 + a / length) / (inertia + 0.5 * kMass * l0 * a * a));
    std::printf("rigid body on a taut line: omega %.12f, expected %.12f\n", r.modes[0].omega,
                expected);
    EXPECT_NEAR(r.modes[0].omega / expected, 1.0, 1e-9);
  }
}

TEST(ModeTest, AShipOnItsRestoringHeavesRollsAndPitches) {
  // A ship (displacement 6000 m³ of water 10050 N/m³, g 9.81: mass ρ∇) with SHIPK 2e6 N/m in
  // heave, 4e8 and 6e8 N·m/rad in roll and pitch, inertias 1e9 and 2e9 kg·m² (SHIP words
  // 26-27), its surge, sway and yaw held: ω² = K/m in heave and K/I in roll and pitch.
  const std::string t =
      "SHIP ON ITS RESTORING;\nPROB\n4,1,-3,,,1,9.81\nFLUI\n0,0,1.19e-6,10050\n"
      "MATE\n1,0,.05,10,1,1,,0,1e7,1\n"
      "NODE\n1,,0,0,0,1,1,0\n2,,0,0,0,0,0,1\n3,,500,0,0,1,1,1\n4,,500,0,-10,1,1,1\n"
      "ELEM\n1,3,4,,1\n"
      "SHIP\n1,0,1.0,0.002,2.70,0.98,100,300,1000,95,16,6,6000,10,,,,,2e6,4e8,6e8,,50,0.05,,"
      "1e9,2e9,3e9\nMODE\nEND\n";
  auto c = Load(t);
  ASSERT_TRUE(c->built);
  const ModeResult r = SolveModes(c->model(), c->sao(0), ModeContext{}, c->state());
  ASSERT_FALSE(r.summary.failed()) << Join(r.summary.messages);
  ASSERT_EQ(r.modes.size(), 3u);
  const double mass = 6000.0 * 10050.0 / 9.81;
  std::vector<double> expected = {std::sqrt(6e8 / 2e9), std::sqrt(2e6 / mass),
                                  std::sqrt(4e8 / 1e9)};
  std::sort(expected.begin(), expected.end());
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(r.modes[k].omega / expected[k], 1.0, 1e-12) << k;
  }
}

TEST(ModeTest, AShipThatTurnsNeedsItsInertia) {
  const std::string t =
      "TURNING SHIP;\nPROB\n4,1,-3,,,1,9.81\nFLUI\n0,0,1.19e-6,10050\n"
      "MATE\n1,0,.05,10,1,1,,0,1e7,1\n"
      "NODE\n1,,0,0,0,1,1,0\n2,,0,0,0\n3,,500,0,0,1,1,1\n4,,500,0,-10,1,1,1\n"
      "ELEM\n1,3,4,,1\n"
      "SHIP\n1,0,1.0,0.002,2.70,0.98,100,300,1000,95,16,6,6000,10,,,,,2e6,,,,50,0.05\n"
      "MODE\nEND\n";
  auto c = Load(t);
  ASSERT_TRUE(c->built);
  const ModeResult r = SolveModes(c->model(), c->sao(0), ModeContext{}, c->state());
  ASSERT_TRUE(r.summary.failed());
  EXPECT_EQ(Join(r.summary.messages),
            "MODE subanalysis: THE SHIP AT NODE 1 TURNS FREELY ABOUT Z BUT HAS NO MOMENT OF "
            "INERTIA: give SHIP word 28 (IZZ, yaw; F L T^2, doc/extensions.md), or hold that "
            "angle (FIX)\n");
}

TEST(ModeTest, TautStringTransverseAndAxialFrequencies) {
  const int n = 12;
  const double span = 60.0;
  const double h = span / n;
  const double l0 = h / (1.0 + kT / kStringEA);
  for (ModeSolver solver : {ModeSolver::kDense, ModeSolver::kSparse}) {
    auto c = Load(StringDeck(n, span));
    ASSERT_TRUE(c->built);
    ModeContext ctx;
    ctx.solver = solver;
    ctx.mode_count = solver == ModeSolver::kDense ? 0 : 3 * (n - 1) - 1;
    const ModeResult r = SolveModes(c->model(), c->sao(0), ctx, c->state());
    ASSERT_FALSE(r.summary.failed()) << Join(r.summary.messages);
    EXPECT_EQ(r.dense, solver == ModeSolver::kDense);
    // Transverse: node mass kMass l0, lateral spring T/h; axial: spring EA/l0.
    std::vector<std::pair<double, int>> expected;  // (omega, direction)
    for (int k = 1; k < n; ++k) {
      const double s = std::sin(k * kPi / (2.0 * n));
      const double wt = 2.0 * std::sqrt(kT / (h * kMass * l0)) * s;
      expected.push_back({wt, 1});
      expected.push_back({wt, 2});
      expected.push_back({2.0 * std::sqrt(kStringEA / (l0 * kMass * l0)) * s, 0});
    }
    std::sort(expected.begin(), expected.end());
    const std::size_t count = r.modes.size();
    ASSERT_EQ(count, solver == ModeSolver::kDense ? expected.size() : expected.size() - 1);
    for (std::size_t q = 0; q < count; ++q) {
      EXPECT_NEAR(r.modes[q].omega / expected[q].first, 1.0, 1e-8) << "mode " << q + 1;
      // The motion is along the expected direction only (a transverse pair may mix Y and Z).
      const Eigen::VectorXd& s = r.modes[q].shape;
      double along_x = 0.0, across = 0.0;
      for (int i = 0; i <= n; ++i) {
        along_x += s[3 * i] * s[3 * i];
        across += s[3 * i + 1] * s[3 * i + 1] + s[3 * i + 2] * s[3 * i + 2];
      }
      if (expected[q].second == 0) {
        EXPECT_LT(across, 1e-16 * along_x) << "mode " << q + 1;
      } else {
        EXPECT_LT(along_x, 1e-16 * across) << "mode " << q + 1;
      }
    }
    // Each transverse frequency in both planes: Y and Z motion of the pair.
    for (std::size_t q = 0; q + 1 < count; ++q) {
      if (expected[q].second == 0 || expected[q + 1].second == 0) continue;
      if (std::abs(expected[q].first - expected[q + 1].first) > 1e-9 * expected[q].first) continue;
      Eigen::Matrix2d m;
      for (int a = 0; a < 2; ++a) {
        double y = 0.0, z = 0.0;
        for (int i = 0; i <= n; ++i) {
          y += std::abs(r.modes[q + a].shape[3 * i + 1]);
          z += std::abs(r.modes[q + a].shape[3 * i + 2]);
        }
        m(a, 0) = y;
        m(a, 1) = z;
      }
      EXPECT_GT(std::abs(m.determinant()), 1e-3 * m.row(0).norm() * m.row(1).norm());
      ++q;
    }
  }
}

TEST(ModeTest, DenseAndSparseAgree) {
  const int n = 50;
  auto c = Load(ChainDeck(n));
  ASSERT_TRUE(c->built);
  ModeContext dense_ctx, sparse_ctx;
  dense_ctx.mode_count = sparse_ctx.mode_count = 16;
  dense_ctx.solver = ModeSolver::kDense;
  sparse_ctx.solver = ModeSolver::kSparse;
  for (solve::MassMatrixKind kind :
       {solve::MassMatrixKind::kLumpedDiagonal, solve::MassMatrixKind::kConsistent}) {
    dense_ctx.mass.kind = sparse_ctx.mass.kind = kind;
    const ModeResult a = SolveModes(c->model(), c->sao(0), dense_ctx, c->state());
    const ModeResult b = SolveModes(c->model(), c->sao(0), sparse_ctx, c->state());
    ASSERT_FALSE(a.summary.failed()) << Join(a.summary.messages);
    ASSERT_FALSE(b.summary.failed()) << Join(b.summary.messages);
    EXPECT_TRUE(a.dense);
    EXPECT_FALSE(b.dense);
    ASSERT_EQ(a.modes.size(), 16u);
    ASSERT_EQ(b.modes.size(), 16u);
    EXPECT_LT(b.summary.residual, 1e-12);
    for (int q = 0; q < 16; ++q) {
      EXPECT_NEAR(a.modes[q].omega / b.modes[q].omega, 1.0, 1e-10) << q;
    }
    // Paired modes span the same plane pair; single modes would match up to sign: compare
    // the pair subspaces by their X/Z energy.
    for (int q = 0; q < 16; q += 2) {
      double ea = 0.0, eb = 0.0;
      for (int p = q; p < q + 2; ++p) {
        ea += a.modes[p].shape.squaredNorm() / a.modes[p].modal_mass;
        eb += b.modes[p].shape.squaredNorm() / b.modes[p].modal_mass;
      }
      EXPECT_NEAR(ea / eb, 1.0, 1e-6) << q;
    }
  }
  // The consistent mass gives higher frequencies than the lumped one for the chain (the
  // consistent matrix is "stiffer" in inertia distribution): here just different and close.
  dense_ctx.mass.kind = solve::MassMatrixKind::kLumpedDiagonal;
  const ModeResult lumped = SolveModes(c->model(), c->sao(0), dense_ctx, c->state());
  dense_ctx.mass.kind = solve::MassMatrixKind::kConsistent;
  const ModeResult consistent = SolveModes(c->model(), c->sao(0), dense_ctx, c->state());
  EXPECT_NEAR(consistent.modes[0].omega / lumped.modes[0].omega, 1.0, 1e-3);
  EXPECT_NE(consistent.modes[0].omega, lumped.modes[0].omega);
}

TEST(ModeTest, MsolFlagsAndModeConstraints) {
  // MODEI1 = 1 (as calculated), MODEI2 = -2 (two shapes, and the file). FIX node 3 X and Z,
  // FREE nothing, MOVE node 5 by 0.5 in X (held there).
  const std::string sao = "MODE\nMSOL,1,-2\nFIX,1,31,33\nMOVE,5,1,0,0.5\n";
  auto c = Load(ChainDeck(6, sao));
  ASSERT_TRUE(c->built) << c->diags.FormatAll();
  const ModeResult r = SolveModes(c->model(), c->sao(0), ModeContext{}, c->state());
  ASSERT_FALSE(r.summary.failed()) << Join(r.summary.messages);
  EXPECT_EQ(r.free_count, 18 - 2 - 1);
  EXPECT_EQ(r.order, deck::ModeOrder::kAsCalculated);
  EXPECT_EQ(r.print_count, 2);
  EXPECT_TRUE(r.write_file);
  ASSERT_EQ(r.modes.size(), 15u);
  for (int q = 0; q < 15; ++q) {
    EXPECT_EQ(r.modes[q].calculated, q + 1);
    EXPECT_EQ(r.modes[q].shape[3 * 2 + 0], 0.0);  // node 3 X fixed
    EXPECT_EQ(r.modes[q].shape[3 * 2 + 2], 0.0);  // node 3 Z fixed
    EXPECT_EQ(r.modes[q].shape[3 * 4 + 0], 0.0);  // node 5 X moved and held
  }
  // FIX persists after MODE; the MOVE component's code is restored; positions unchanged.
  EXPECT_EQ(r.state.constraint(model::NodeId{3}, 0), model::Constraint::kFixed);
  EXPECT_EQ(r.state.constraint(model::NodeId{3}, 1), model::Constraint::kFree);
  EXPECT_EQ(r.state.constraint(model::NodeId{5}, 0), model::Constraint::kFree);
  EXPECT_EQ(r.state.positions, c->state().positions);
  // The file: two blocks of a header and 7 node lines.
  const std::string file = FormatModeShapeFile(c->model(), r);
  EXPECT_EQ(std::count(file.begin(), file.end(), '\n'), 2 * 8);
  EXPECT_EQ(file.rfind("MODE 1 OMEGA ", 0), 0u);
  EXPECT_NE(file.find("\nMODE 2 OMEGA "), std::string::npos);
  const std::string report = FormatModeReport(c->model(), r);
  EXPECT_EQ(report.rfind("MODE: 15 modes of 15 free components (dense solver)\n", 0), 0u);
  EXPECT_NE(report.find("MODE SHAPE 2 "), std::string::npos);
  EXPECT_EQ(report.find("MODE SHAPE 3 "), std::string::npos);
  // Without the file flag the file text is empty.
  auto c2 = Load(ChainDeck(6, "MODE\nMSOL,0,3\n"));
  const ModeResult r2 = SolveModes(c2->model(), c2->sao(0), ModeContext{}, c2->state());
  EXPECT_FALSE(r2.write_file);
  EXPECT_EQ(r2.print_count, 3);
  EXPECT_EQ(FormatModeShapeFile(c2->model(), r2), "");
  // The moved configuration changes the modes (the MOVE is applied, not ignored).
  auto c3 = Load(ChainDeck(6, "MODE\nFIX,1,31,33,51\n"));
  const ModeResult r3 = SolveModes(c3->model(), c3->sao(0), ModeContext{}, c3->state());
  ASSERT_EQ(r3.modes.size(), 15u);
  std::vector<double> w, w3;
  for (const Mode& md : r.modes) w.push_back(md.omega);
  for (const Mode& md : r3.modes) w3.push_back(md.omega);
  std::sort(w.begin(), w.end());
  std::sort(w3.begin(), w3.end());
  EXPECT_NE(w, w3);
}

TEST(ModeTest, FreeReleasesAComponent) {
  auto c = Load(ChainDeck(4, "MODE\nFREE,12\n"));
  ASSERT_TRUE(c->built);
  const ModeResult r = SolveModes(c->model(), c->sao(0), ModeContext{}, c->state());
  ASSERT_FALSE(r.summary.failed()) << Join(r.summary.messages);
  EXPECT_EQ(r.free_count, 13);  // node 1 Y released
  EXPECT_EQ(r.state.constraint(model::NodeId{1}, 1), model::Constraint::kFree);
  // Node 1 free in Y with X and Z fixed: the whole chain can move vertically only by
  // stretching... its only support is gone: a rigid vertical mode of zero frequency.
  EXPECT_EQ(r.modes[0].eigenvalue, 0.0);
  EXPECT_EQ(r.modes[0].omega, 0.0);
  EXPECT_TRUE(std::isinf(r.modes[0].period));
}

TEST(ModeTest, Failures) {
  {
    auto c = Load(StringDeck(4, 20.0, 0.0));  // no mass
    const ModeResult r = SolveModes(c->model(), c->sao(0), ModeContext{}, c->state());
    EXPECT_TRUE(r.summary.failed());
    EXPECT_EQ(Join(r.summary.messages),
              "MODE subanalysis: NODE 2 COMPONENT X IS FREE BUT HAS NO MASS\n");
    EXPECT_TRUE(r.modes.empty());
  }
  {
    auto c = Load(ChainDeck(2, "MODE\nFIX,1,21,22,23,31,32,33\n"));
    const ModeResult r = SolveModes(c->model(), c->sao(0), ModeContext{}, c->state());
    EXPECT_EQ(Join(r.summary.messages),
              "MODE subanalysis: NO FREE COMPONENTS: EVERY COMPONENT IS CONSTRAINED\n");
  }
  {
    std::string deck = ChainDeck(2);
    deck.replace(deck.find("3,2,-2"), 6, "3,2,-2,-1");
    auto c = Load(deck);
    ASSERT_TRUE(c->built);
    EXPECT_FALSE(c->model().flags.dynamics);
    ModeContext ctx;
    model::SubanalysisContext resolve;
    resolve.label = "MODE subanalysis 2";
    const ModeResult r = SolveModes(c->model(), c->sao(0), ctx, c->state(), resolve);
    EXPECT_EQ(Join(r.summary.messages),
              "MODE subanalysis 2: PROB JDYN = -1: NO MASS TERMS (MODE NOT ALLOWED)\n");
  }
  {
    auto c = Load(ChainDeck(2));
    ModeContext ctx;
    ctx.mode_count = -1;
    const ModeResult r = SolveModes(c->model(), c->sao(0), ctx, c->state());
    EXPECT_EQ(Join(r.summary.messages),
              "MODE subanalysis: mode_count must be 0 (automatic) or positive\n");
  }
}

}  // namespace
}  // namespace seadyn::analysis
