// Tests of the sparse symmetric solver (include/seadyn/solve/sparse_solver.h): solutions,
// the failing pivot mapped back through the AMD permutation to its row, node and direction,
// numbering independence (of the fill and of a whole static solution), and no heap allocation
// in Factorize, Solve and the MNR iterations (the counting malloc hook of
// dynamics_alloc_test.cc, one per test executable).

#include "seadyn/solve/sparse_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "../sao_shims.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/reader.h"
#include "seadyn/model/builder.h"
#include "seadyn/solve/static_solver.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SEADYN_NO_MALLOC_HOOK 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define SEADYN_NO_MALLOC_HOOK 1
#endif
#endif
#if !defined(SEADYN_NO_MALLOC_HOOK) && defined(__GLIBC__)
#define SEADYN_MALLOC_HOOK 1
// Defined with the hook in test/solve/dynamics_alloc_test.cc.
namespace seadyn::alloc_hook {
extern thread_local bool counting;
extern thread_local long allocations;
}  // namespace seadyn::alloc_hook
#endif

namespace seadyn::solve {
namespace {

#ifdef SEADYN_MALLOC_HOOK
/// Counts the heap allocations of this thread while alive.
struct CountAllocations {
  CountAllocations() {
    alloc_hook::allocations = 0;
    alloc_hook::counting = true;
  }
  ~CountAllocations() { alloc_hook::counting = false; }
  long count() const { return alloc_hook::allocations; }
};
#endif

/// A block-tridiagonal SPD matrix (a chain of 3x3 blocks) in lower-triangular storage.
SparseMatrix Chain(int nodes, std::vector<Eigen::Triplet<double, int>>* extra = nullptr) {
  std::vector<Eigen::Triplet<double, int>> t;
  const int n = 3 * nodes;
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, 4.0 + (i % 3));
  for (int i = 3; i < n; ++i) t.emplace_back(i, i - 3, -1.0);
  for (int i = 1; i < n; ++i) {
    if (i % 3 != 0) t.emplace_back(i, i - 1, 0.5);
  }
  if (extra != nullptr) t.insert(t.end(), extra->begin(), extra->end());
  SparseMatrix k(n, n);
  k.setFromTriplets(t.begin(), t.end());
  k.makeCompressed();
  return k;
}

TEST(SparseSolverTest, SolvesLikeADenseFactorisation) {
  const SparseMatrix k = Chain(20);
  const Eigen::MatrixXd dense = Eigen::MatrixXd(SparseMatrix(k.selfadjointView<Eigen::Lower>()));
  Eigen::VectorXd b(k.rows());
  for (int i = 0; i < b.size(); ++i) b[i] = std::sin(0.7 * i) + 0.1 * i;
  SparseSolver s;
  s.Analyze(k);
  const FactorResult f = s.Factorize(k);
  ASSERT_TRUE(f.ok());
  Eigen::VectorXd x;
  ASSERT_TRUE(s.Solve(b, &x));
  const Eigen::VectorXd xd = dense.ldlt().solve(b);
  EXPECT_LT((x - xd).norm(), 1e-12 * xd.norm());
  // Refactorise new values in the same pattern and solve again.
  SparseMatrix k2 = k;
  for (int i = 0; i < k2.nonZeros(); ++i) k2.valuePtr()[i] *= 2.0;
  ASSERT_TRUE(s.Factorize(k2).ok());
  ASSERT_TRUE(s.Solve(b, &x));
  EXPECT_LT((2.0 * x - xd).norm(), 1e-12 * xd.norm());
}

TEST(SparseSolverTest, SingularPivotIsMappedToItsRowNodeAndDirection) {
  // Component 7 (node 3, Y) decoupled with a zero diagonal.
  SparseMatrix k = Chain(5);
  for (int c = 0; c < k.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(k, c); it; ++it) {
      if (it.row() == 7 || it.col() == 7) it.valueRef() = 0.0;
    }
  }
  SparseSolver s;
  s.Analyze(k);
  const FactorResult f = s.Factorize(k);
  EXPECT_EQ(f.status, FactorStatus::kSingular);
  EXPECT_EQ(f.component, 7);
  EXPECT_EQ(DecompositionFailedMessage(f.component),
            "EQUATION DECOMPOSITION FAILED ON ROW 8 (node 3, direction Y)");
  Eigen::VectorXd x;
  EXPECT_FALSE(s.Solve(Eigen::VectorXd::Ones(15), &x));
}

TEST(SparseSolverTest, NearlySingularPivotIsDetected) {
  // A rigid mode of two coupled components (k, -k; -k, k) after elimination: the second pivot
  // is round-off small.
  std::vector<Eigen::Triplet<double, int>> t = {
      {0, 0, 3.0}, {1, 1, 3.0}, {1, 0, -3.0}, {2, 2, 1.0}};
  SparseMatrix k(3, 3);
  k.setFromTriplets(t.begin(), t.end());
  SparseSolver s;
  s.Analyze(k);
  const FactorResult f = s.Factorize(k);
  EXPECT_EQ(f.status, FactorStatus::kSingular);
  EXPECT_TRUE(f.component == 0 || f.component == 1);
}

TEST(SparseSolverTest, NegativePivotIsReported) {
  std::vector<Eigen::Triplet<double, int>> extra;
  SparseMatrix k = Chain(3);
  k.coeffRef(4, 4) = -2.0;
  k.coeffRef(4, 3) = 0.0;
  k.coeffRef(5, 4) = 0.0;
  k.coeffRef(7, 4) = 0.0;
  k.coeffRef(4, 1) = 0.0;
  SparseSolver s;
  s.Analyze(k);
  const FactorResult f = s.Factorize(k);
  EXPECT_EQ(f.status, FactorStatus::kNegativePivot);
  EXPECT_EQ(f.component, 4);
  EXPECT_EQ(f.pivot, -2.0);
  EXPECT_EQ(NegativeDiagonalMessage(f.component, f.pivot),
            "ROW 5 OF STIFFNESS MATRIX HAS NEGATIVE DIAGONAL TERM = -2");
}

TEST(SparseSolverTest, NonFiniteMatrixIsReported) {
  SparseMatrix k = Chain(2);
  k.coeffRef(2, 2) = std::nan("");
  SparseSolver s;
  s.Analyze(k);
  const FactorResult f = s.Factorize(k);
  EXPECT_EQ(f.status, FactorStatus::kNotFinite);
  EXPECT_EQ(f.component, 2);
}

TEST(SparseSolverTest, IndefinitePolicyAcceptsNegativePivots) {
  SparseMatrix k = Chain(4);
  for (int i = 0; i < k.nonZeros(); ++i) k.valuePtr()[i] = -k.valuePtr()[i];  // −K: all d < 0
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(k.rows(), 1.0, 2.0);
  SparseSolver definite;
  EXPECT_EQ(definite.Factorize(k).status, FactorStatus::kNegativePivot);
  SparseSolver indefinite(PivotPolicy::kIndefinite);
  ASSERT_TRUE(indefinite.Factorize(k).ok());
  Eigen::VectorXd x;
  ASSERT_TRUE(indefinite.Solve(b, &x));
  const Eigen::VectorXd r = SparseMatrix(k.selfadjointView<Eigen::Lower>()) * x - b;
  EXPECT_LT(r.norm(), 1e-13 * b.norm());
}

TEST(SparseSolverTest, FailedFactorisationIsNotUsedAndTheNextOneRecovers) {
  SparseMatrix k = Chain(6);
  const SparseMatrix good = k;
  k.coeffRef(9, 9) = 0.0;
  k.coeffRef(10, 9) = 0.0;
  k.coeffRef(12, 9) = 0.0;
  k.coeffRef(9, 6) = 0.0;
  SparseSolver s;
  s.Analyze(good);
  EXPECT_EQ(s.Factorize(k).status, FactorStatus::kSingular);
  EXPECT_EQ(s.Factorize(k).component, 9);
  Eigen::VectorXd b = Eigen::VectorXd::Ones(18), x;
  EXPECT_FALSE(s.Solve(b, &x));
  ASSERT_TRUE(s.Factorize(good).ok());
  ASSERT_TRUE(s.Solve(b, &x));
  const Eigen::VectorXd r = SparseMatrix(good.selfadjointView<Eigen::Lower>()) * x - b;
  EXPECT_LT(r.norm(), 1e-13);
}

/// A symmetric matrix on a random graph of `nodes` nodes (a ring with random chords: fill),
/// its node blocks dense but for a few entries left out of the pattern, diagonally dominant
/// (SPD) unless `shift` moves the diagonal down. Lower triangle; `n` components (n ≤ 3·nodes:
/// the last node's block is cut to n).
SparseMatrix RandomBlockGraph(int nodes, int n, unsigned seed, double shift) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::pair<int, int>> edges;
  for (int a = 0; a + 1 < nodes; ++a) edges.emplace_back(a + 1, a);
  for (int k = 0; k < nodes / 3; ++k) {
    const int a = static_cast<int>(rng() % nodes), b = static_cast<int>(rng() % nodes);
    if (a != b) edges.emplace_back(std::max(a, b), std::min(a, b));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<Eigen::Triplet<double, int>> t;
  std::vector<double> row_sum(static_cast<std::size_t>(n), 0.0);
  auto put = [&](int r, int c, double v) {
    if (r >= n || c >= n) return;
    if (rng() % 7 == 0) return;  // not in the pattern
    t.emplace_back(r, c, v);
    row_sum[static_cast<std::size_t>(r)] += std::abs(v);
    row_sum[static_cast<std::size_t>(c)] += std::abs(v);
  };
  for (const auto& [a, b] : edges) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) put(3 * a + i, 3 * b + j, u(rng));
    }
  }
  for (int a = 0; a < nodes; ++a) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < i; ++j) put(3 * a + i, 3 * a + j, u(rng));
    }
  }
  for (int c = 0; c < n; ++c)
    t.emplace_back(c, c, 1.0 + row_sum[static_cast<std::size_t>(c)] - shift);
  SparseMatrix k(n, n);
  k.setFromTriplets(t.begin(), t.end());
  k.makeCompressed();
  return k;
}

/// The pivots d of the scalar LDLᵀ (no pivoting) of the dense symmetric `a` in the order
/// `order` (pivot k is component order[k]).
std::vector<double> ScalarPivots(const Eigen::MatrixXd& a, const std::vector<int>& order) {
  const int n = static_cast<int>(a.rows());
  Eigen::MatrixXd p(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) p(i, j) = a(order[i], order[j]);
  }
  std::vector<double> d(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    d[static_cast<std::size_t>(k)] = p(k, k);
    for (int i = k + 1; i < n; ++i) {
      const double l = p(i, k) / p(k, k);
      for (int j = k + 1; j < n; ++j) p(i, j) -= l * p(k, j);
    }
  }
  return d;
}

TEST(SparseSolverTest, BlockFactorisationWithFillSolvesLikeDense) {
  // Random graphs with fill and entries missing inside the node blocks, SPD and indefinite,
  // a size a multiple of 3 and two that are not (padded with virtual components).
  for (const int n : {120, 119, 118}) {
    for (const double shift : {0.0, 2.5}) {
      const SparseMatrix k = RandomBlockGraph(40, n, 31u + static_cast<unsigned>(n), shift);
      const Eigen::MatrixXd dense =
          Eigen::MatrixXd(SparseMatrix(k.selfadjointView<Eigen::Lower>()));
      Eigen::VectorXd b(n);
      for (int i = 0; i < n; ++i) b[i] = std::sin(1.3 * i) + 0.2;
      SparseSolver s(PivotPolicy::kIndefinite);
      ASSERT_TRUE(s.Factorize(k).ok()) << "n " << n << " shift " << shift;
      EXPECT_GT(s.factor_nonzeros(), static_cast<long>(k.nonZeros()) - k.rows());  // fill
      Eigen::VectorXd x;
      ASSERT_TRUE(s.Solve(b, &x));
      const Eigen::VectorXd xd = dense.lu().solve(b);
      EXPECT_LT((x - xd).norm(), 1e-10 * xd.norm()) << "n " << n << " shift " << shift;
      // The pivots' signs are the scalar LDLᵀ's in the solver's order: an SPD matrix passes
      // the definite policy, and an indefinite one fails at its first negative scalar pivot.
      const std::vector<int>& order = s.pivot_order();
      ASSERT_EQ(order.size(), static_cast<std::size_t>(n));
      const std::vector<double> d = ScalarPivots(dense, order);
      const auto negative = std::find_if(d.begin(), d.end(), [](double v) { return v < 0.0; });
      SparseSolver definite;
      const FactorResult f = definite.Factorize(k);
      if (negative == d.end()) {
        EXPECT_TRUE(f.ok()) << "n " << n << " shift " << shift;
      } else {
        const std::size_t at = static_cast<std::size_t>(negative - d.begin());
        EXPECT_EQ(f.status, FactorStatus::kNegativePivot) << "n " << n << " shift " << shift;
        EXPECT_EQ(f.component, order[at]);
        EXPECT_NEAR(f.pivot, *negative, 1e-9 * std::abs(*negative));
      }
    }
  }
}

TEST(SparseSolverTest, PaddedSizeReportsOnlyRealComponents) {
  // 7 components: nodes 0 and 1 whole, node 2 only its X; component 6 (node 3, X) singular.
  SparseMatrix k = Chain(3);
  SparseMatrix cut = k.topLeftCorner(7, 7);
  cut.makeCompressed();
  for (int c = 0; c < cut.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(cut, c); it; ++it) {
      if (it.row() == 6 || it.col() == 6) it.valueRef() = 0.0;
    }
  }
  SparseSolver s;
  const FactorResult f = s.Factorize(cut);
  EXPECT_EQ(f.status, FactorStatus::kSingular);
  EXPECT_EQ(f.component, 6);
  const std::vector<int>& order = s.pivot_order();
  ASSERT_EQ(order.size(), 7u);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int c = 0; c < 7; ++c) EXPECT_EQ(sorted[static_cast<std::size_t>(c)], c);
}

/// `k` (lower triangle) with its nodes renumbered: node i becomes node_of[i].
SparseMatrix Renumbered(const SparseMatrix& k, const std::vector<int>& node_of) {
  std::vector<Eigen::Triplet<double, int>> t;
  for (int c = 0; c < k.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(k, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      const int a = 3 * node_of[r / 3] + r % 3, b = 3 * node_of[c / 3] + c % 3;
      t.emplace_back(std::max(a, b), std::min(a, b), it.value());
    }
  }
  SparseMatrix out(k.rows(), k.cols());
  out.setFromTriplets(t.begin(), t.end());
  out.makeCompressed();
  return out;
}

/// A chain of full 3x3 node blocks (the pattern of a line of elements), SPD, lower triangle.
SparseMatrix BlockChain(int nodes) {
  std::vector<Eigen::Triplet<double, int>> t;
  for (int a = 0; a < nodes; ++a) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j <= i; ++j) t.emplace_back(3 * a + i, 3 * a + j, i == j ? 10.0 + i : 0.5);
      if (a + 1 < nodes) {
        for (int j = 0; j < 3; ++j) {
          t.emplace_back(3 * (a + 1) + i, 3 * a + j, i == j ? -2.0 : 0.1 * (i - j));
        }
      }
    }
  }
  SparseMatrix k(3 * nodes, 3 * nodes);
  k.setFromTriplets(t.begin(), t.end());
  k.makeCompressed();
  return k;
}

TEST(SparseSolverTest, FillAndSolutionDoNotDependOnTheNumbering) {
  // A line of 300 nodes: in order (banded) and scrambled (a profile solver's worst case).
  const int nodes = 300;
  const SparseMatrix k = BlockChain(nodes);
  std::vector<int> node_of(nodes);
  std::iota(node_of.begin(), node_of.end(), 0);
  std::mt19937 rng(777);
  std::shuffle(node_of.begin(), node_of.end(), rng);
  const SparseMatrix ks = Renumbered(k, node_of);
  Eigen::VectorXd b(k.rows()), bs(k.rows());
  for (int i = 0; i < b.size(); ++i) b[i] = std::cos(0.3 * i);
  for (int i = 0; i < b.size(); ++i) bs[3 * node_of[i / 3] + i % 3] = b[i];
  SparseSolver s, ss;
  ASSERT_TRUE(s.Factorize(k).ok());
  ASSERT_TRUE(ss.Factorize(ks).ok());
  // A line has no fill under the node ordering: L has exactly K's off-diagonal entries.
  const long off_diagonal = static_cast<long>(k.nonZeros()) - k.rows();
  EXPECT_EQ(s.factor_nonzeros(), off_diagonal);
  EXPECT_EQ(ss.factor_nonzeros(), off_diagonal);
  Eigen::VectorXd x, xs;
  ASSERT_TRUE(s.Solve(b, &x));
  ASSERT_TRUE(ss.Solve(bs, &xs));
  double diff = 0.0;
  for (int i = 0; i < x.size(); ++i) {
    diff = std::max(diff, std::abs(x[i] - xs[3 * node_of[i / 3] + i % 3]));
  }
  EXPECT_LT(diff, 1e-13 * x.cwiseAbs().maxCoeff());
  // Each node's three components are pivoted together, in order.
  const std::vector<int>& order = ss.pivot_order();
  ASSERT_EQ(order.size(), static_cast<std::size_t>(3 * nodes));
  for (int p = 0; p < 3 * nodes; p += 3) {
    EXPECT_EQ(order[p] % 3, 0);
    EXPECT_EQ(order[p + 1], order[p] + 1);
    EXPECT_EQ(order[p + 2], order[p] + 2);
  }
}

#ifdef SEADYN_MALLOC_HOOK
TEST(SparseSolverTest, FactorizeAndSolveAllocateNothingAfterAnalyze) {
  // A chain with a cross-link (some fill), factorised and solved repeatedly with new values.
  std::vector<Eigen::Triplet<double, int>> extra = {{270, 3, -0.5}, {271, 4, -0.25}};
  SparseMatrix k = Chain(200, &extra);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(k.rows(), -1.0, 1.0), x(k.rows());
  SparseSolver s;
  s.Analyze(k);
  EXPECT_GT(s.factor_nonzeros(), static_cast<long>(k.nonZeros()) - k.rows());  // some fill
  SparseMatrix bad = k;  // component 5 decoupled with a zero diagonal
  for (auto [r, c] : {std::pair{5, 5}, {5, 4}, {5, 2}, {8, 5}}) bad.coeffRef(r, c) = 0.0;
  long count = 0;
  bool ok = true;
  {
    CountAllocations counter;
    for (int i = 0; i < 5; ++i) {
      for (int q = 0; q < k.nonZeros(); ++q) k.valuePtr()[q] *= 1.1;
      ok = ok && s.Factorize(k).ok() && s.Solve(b, &x);
    }
    // A failing factorisation allocates nothing either.
    ok = ok && s.Factorize(bad).status == FactorStatus::kSingular && !s.Solve(b, &x);
    count = counter.count();
  }
  EXPECT_TRUE(ok);
  EXPECT_EQ(count, 0);
}
#endif

// ---------------------------------------------------------------------------------------------
// A hanging chain of 100 elements between two supports, numbered in order and scrambled: the
// fill-reducing ordering makes the solution independent of the numbering.

std::string Chain100(const std::vector<int>& number) {
  const int n = 100;
  std::string t = "CHAIN;\nPROB\n" + std::to_string(n + 1) + "," + std::to_string(n) + ",-2\n";
  t += "MATE\n1,,0.1,0.2,1,W8,0,1e5,1\nNODE\n";
  for (int k = 0; k <= n; ++k) {
    const double x = 100.0 * k / n;
    const double y = -0.002 * x * (100.0 - x);  // a parabolic guess
    t += std::to_string(number[static_cast<std::size_t>(k)]) + ",," + std::to_string(x) + "," +
         std::to_string(y) + ",0" + (k == 0 || k == n ? ",1,1,1" : ",0,0,1") + "\n";
  }
  t += "ELEM\n";
  for (int k = 0; k < n; ++k) {
    t += std::to_string(k + 1) + "," + std::to_string(number[static_cast<std::size_t>(k)]) + "," +
         std::to_string(number[static_cast<std::size_t>(k + 1)]) + ",,1" +
         (k == 0 ? ",W8,1,20" : ",W9,20") + "\n";
  }
  t += "DEAD\nSOLU,,,1e-10,1e-10\nEND\n";
  return t;
}

std::vector<Eigen::Vector3d> SolveChain(const std::vector<int>& number) {
  deck::Diagnostics diags("chain.sdn");
  const deck::Deck d = deck::ReadDeck(Chain100(number), &diags);
  std::optional<model::BuildResult> b = model::BuildModel(d.problems[0].definition, &diags);
  EXPECT_TRUE(b) << diags.FormatAll();
  std::vector<Eigen::Vector3d> out;
  if (!b) return out;
  const StaticResult r = SolveStatic(b->model, d.problems[0].saos[0], StaticContext{}, b->state);
  EXPECT_EQ(r.summary.status, SolveStatus::kConverged);
  for (int num : number) out.push_back(r.state.positions.segment<3>(3 * (num - 1)));
  return out;
}

TEST(SparseSolverTest, ScrambledNumberingGivesTheSameSolution) {
  std::vector<int> natural(101);
  std::iota(natural.begin(), natural.end(), 1);
  std::vector<int> scrambled = natural;
  std::mt19937 rng(12345);
  std::shuffle(scrambled.begin(), scrambled.end(), rng);
  const std::vector<Eigen::Vector3d> a = SolveChain(natural);
  const std::vector<Eigen::Vector3d> b = SolveChain(scrambled);
  ASSERT_EQ(a.size(), 101u);
  ASSERT_EQ(b.size(), 101u);
  double max_diff = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) max_diff = std::max(max_diff, (a[k] - b[k]).norm());
  EXPECT_LT(max_diff, 1e-9);
  EXPECT_LT(a[50].y(), -5.1);  // it sags (and stretches) below its guess
}

#ifdef SEADYN_MALLOC_HOOK
/// Heap allocations of a whole DEAD solution of the 100-element chain with tolerance `tol`,
/// and its MNR iteration count.
std::pair<long, int> CountChainSolve(const std::string& tol) {
  std::vector<int> natural(101);
  std::iota(natural.begin(), natural.end(), 1);
  std::string text = Chain100(natural);
  const std::string solu = "SOLU,,,1e-10,1e-10";
  text.replace(text.find(solu), solu.size(), "SOLU,,," + tol + "," + tol);
  deck::Diagnostics diags("chain.sdn");
  const deck::Deck d = deck::ReadDeck(text, &diags);
  std::optional<model::BuildResult> b = model::BuildModel(d.problems[0].definition, &diags);
  if (!b) return {-1, -1};
  long count = 0;
  int iterations = 0;
  {
    CountAllocations counter;
    const StaticResult r = SolveStatic(b->model, d.problems[0].saos[0], StaticContext{}, b->state);
    count = counter.count();
    iterations = r.summary.status == SolveStatus::kConverged ? r.summary.iterations : -1;
  }
  return {count, iterations};
}

TEST(SparseSolverTest, MnrIterationsAllocateNothing) {
  // The same solution to a loose and a tight tolerance: the extra iterations (and the tangent
  // updates among them) add no allocation, so every allocation is in the once-per-solve setup
  // and the output frames.
  const auto [loose, loose_iterations] = CountChainSolve("1e-4");
  const auto [tight, tight_iterations] = CountChainSolve("1e-10");
  ASSERT_GT(loose_iterations, 0);
  EXPECT_GT(tight_iterations, loose_iterations);
  EXPECT_GT(loose, 0);
  EXPECT_EQ(tight, loose);
}
#endif

}  // namespace
}  // namespace seadyn::solve
