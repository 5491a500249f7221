#pragma once
/// \file
/// The symmetric sparse solver of the static and dynamic methods: an up-looking LDLᵀ
/// factorisation (T. A. Davis' LDL algorithm: elimination tree and column counts once, the
/// numeric factorisation row by row) of the matrix permuted ONCE by a fill-reducing ordering,
/// so neither the answer nor the cost depends on the node numbering (unlike SEADYN's banded
/// SLVBAN: section 9's numbering advice is unnecessary).
///
/// The matrices are made of 3x3 node blocks, and the factorisation works on them: L is unit
/// block lower triangular with dense 3x3 blocks, D block diagonal, each diagonal block the
/// Schur complement of its node, factorised in turn as l d lᵀ (unit lower l, diagonal d) in
/// the node's component order. Its pivots d are those of the scalar LDLᵀ with the same order
/// (the block elimination is the scalar one grouped), so failures are detected and reported
/// per component as below. A matrix whose size is not a multiple of 3 is padded to one with
/// virtual identity components, which never fail and are not reported.
///
/// Analyze computes the ordering, the permuted upper block pattern PKPᵀ (each entry with the
/// slots of its values in the input's value array, read in place), the elimination tree and
/// the pattern of L, and allocates every buffer. Factorize (new values in the same pattern)
/// and Solve then allocate nothing and cost O(nnz(L)) operations: linear in the element count
/// for cable structures.
///
/// The ordering is AMD on the node graph (node i adjacent to node j when any entry of block
/// (i, j) is in the pattern), each node's three components kept together in order: the same
/// fill as ordering the 3NN components, about 50 times faster (Eigen's AMD on the component
/// graph of a 1,000-element line takes 20 ms, more than a whole MNR solution).
///
/// Failure detection: a pivot d_k of L D Lᵀ = P K Pᵀ is singular when |d_k| ≤ 1e-11·s_k and
/// negative when d_k < −1e-11·s_k, s_k = max(|K_ii|, 1e-30·max_j |K_jj|) with i the component
/// of pivot k (the permutation mapped back); the factorisation stops at the first failing pivot
/// in elimination order. A non-finite diagonal entry of K is reported first (lowest component),
/// before any elimination. The failing component is reported as the manual's row
/// r = 3(I − 1) + J (node I, direction J), section 10.3.

#include <Eigen/Core>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "seadyn/solve/force_model.h"

namespace seadyn::solve {

/// A fill-reducing ordering for SimplicialLDLT (its OrderingType): Eigen's AMD on the graph of
/// the 3x3 blocks (node i adjacent to node j when any entry of block (i, j) is in the pattern),
/// expanded to the components 3i, 3i+1, 3i+2 in order. A matrix whose size is not a multiple
/// of 3 is ordered by AMD on its components.
template <typename StorageIndex>
class NodeAmdOrdering {
 public:
  using PermutationType = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, StorageIndex>;

  /// `mat`: the full symmetric pattern (SimplicialLDLT passes it so).
  template <typename MatrixType>
  void operator()(const MatrixType& mat, PermutationType& perm) {
    const Eigen::Index n = mat.rows();
    if (n % 3 != 0 || n == 0) {
      Eigen::AMDOrdering<StorageIndex> amd;
      amd(mat, perm);
      return;
    }
    const Eigen::Index nodes = n / 3;
    // The node graph, CSC, built column by column with a marker (linear time).
    std::vector<StorageIndex> outer(static_cast<std::size_t>(nodes) + 1, 0);
    std::vector<StorageIndex> inner;
    inner.reserve(static_cast<std::size_t>(mat.nonZeros() / 3 + nodes));
    std::vector<Eigen::Index> mark(static_cast<std::size_t>(nodes), -1);
    for (Eigen::Index cn = 0; cn < nodes; ++cn) {
      for (Eigen::Index j = 0; j < 3; ++j) {
        for (typename MatrixType::InnerIterator it(mat, 3 * cn + j); it; ++it) {
          const Eigen::Index rn = it.row() / 3;
          if (mark[static_cast<std::size_t>(rn)] != cn) {
            mark[static_cast<std::size_t>(rn)] = cn;
            inner.push_back(static_cast<StorageIndex>(rn));
          }
        }
      }
      outer[static_cast<std::size_t>(cn) + 1] = static_cast<StorageIndex>(inner.size());
    }
    // The graph is symmetric already (from the full pattern): AMD proper, without AMDOrdering's
    // A + Aᵀ (Eigen's internal routine, stable in Eigen 3.3 and 3.4).
    Eigen::SparseMatrix<double, Eigen::ColMajor, StorageIndex> graph(nodes, nodes);
    graph.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
    std::copy(outer.begin(), outer.end(), graph.outerIndexPtr());
    std::copy(inner.begin(), inner.end(), graph.innerIndexPtr());
    std::fill(graph.valuePtr(), graph.valuePtr() + inner.size(), 1.0);
    PermutationType node_perm;
    Eigen::internal::minimum_degree_ordering(graph, node_perm);
    perm.resize(n);
    for (Eigen::Index k = 0; k < nodes; ++k) {
      const StorageIndex node = node_perm.indices()[k];
      for (StorageIndex j = 0; j < 3; ++j) perm.indices()[3 * k + j] = 3 * node + j;
    }
  }
};

enum class FactorStatus {
  kOk,
  kSingular,       ///< a zero (or relatively negligible) pivot: singular or ill-conditioned
  kNegativePivot,  ///< a negative pivot: the matrix is not positive definite
  kNotFinite,      ///< a NaN or infinite value in the matrix or its factors
};

struct FactorResult {
  FactorStatus status = FactorStatus::kOk;
  int component = -1;  ///< 0-based component of the failing pivot (row − 1); −1 when kOk
  double pivot = 0.0;  ///< the failing pivot d_k
  bool ok() const { return status == FactorStatus::kOk; }
};

/// "EQUATION DECOMPOSITION FAILED ON ROW 14 (node 5, direction Y)": row = component + 1.
std::string DecompositionFailedMessage(int component);
/// "ROW 14 OF STIFFNESS MATRIX HAS NEGATIVE DIAGONAL TERM = -3.2e-05" (section 10.3, SLI/RFB).
std::string NegativeDiagonalMessage(int component, double pivot);

/// What a negative pivot means to Factorize.
enum class PivotPolicy {
  kPositiveDefinite,  ///< a negative pivot fails the factorisation (kNegativePivot): statics
  kIndefinite,        ///< negative pivots are accepted; only singular or non-finite ones fail
};

/// See the file comment. Not copyable cheaply (it owns the factor); movable.
class SparseSolver {
 public:
  explicit SparseSolver(PivotPolicy policy = PivotPolicy::kPositiveDefinite) : policy_(policy) {}

  /// Computes the ordering, the permuted pattern and the symbolic factorisation of `k`'s
  /// pattern, and allocates every buffer. `k`: the lower triangle of a symmetric matrix,
  /// compressed column storage (entries above the diagonal are ignored). Call once per
  /// pattern.
  void Analyze(const SparseMatrix& k);
  /// Numeric factorisation of `k`, whose pattern is the analysed one (a matrix of another size
  /// or entry count is analysed first, which allocates). No allocation otherwise. On failure
  /// the factorisation must not be used: Solve returns false until a Factorize succeeds.
  FactorResult Factorize(const SparseMatrix& k);
  /// x = K⁻¹ b with the last successful factorisation. `x` must not alias `b`; it is resized
  /// (allocating) only when its size is not K's. Returns false when not factorised or when the
  /// result is not finite. No allocation.
  bool Solve(const Eigen::VectorXd& b, Eigen::VectorXd* x);

  bool analyzed() const { return analyzed_; }
  bool factorized() const { return factorized_; }
  /// The elimination order: pivot k is component pivot_order()[k] (for tests).
  const std::vector<int>& pivot_order() const { return order_; }
  /// Entries of L below its unit diagonal, counted as scalars: 3 in each node's diagonal block
  /// and 9 in each off-diagonal block (the fill: for tests and benchmarks).
  long factor_nonzeros() const {
    return lp_.empty() ? 0 : 3L * blocks_ + 9L * static_cast<long>(lp_.back());
  }

 private:
  /// A 3x3 block of P K Pᵀ: the slot in the input's value array of each entry (row-major),
  /// −1 where the pattern has none.
  using BlockSlots = std::array<int, 9>;

  /// Factorises node block `kb`'s Schur complement `dk` (row-major 3x3) into dinv_ with the
  /// pivot checks of the file comment; false with `*result` at the first failing pivot.
  bool FactorDiagonal(int kb, const double* dk, const double* kv, double max_diag,
                      FactorResult* result);

  PivotPolicy policy_;
  bool analyzed_ = false;
  bool factorized_ = false;
  int n_ = 0;
  int blocks_ = 0;  // node blocks (⌈n/3⌉)
  long input_nonzeros_ = 0;
  std::vector<int> order_;      // pivot k → component (the real ones)
  std::vector<int> position_;   // component → its position in the permuted vector
  std::vector<int> component_;  // position → component, −1 for the padding's virtual ones
  std::vector<int> diag_slot_;  // component → its diagonal's slot in the input values, or −1
  // The pattern of P K Pᵀ: each node block's diagonal block, and its upper off-diagonal blocks
  // by block columns, with the slots of their values in the input (read in place).
  std::vector<BlockSlots> diag_src_;
  std::vector<int> ap_, ai_;
  std::vector<BlockSlots> src_;
  // The factor: elimination tree, L by block columns (unit diagonal blocks not stored; each
  // block column-major), D's blocks inverted (column-major).
  std::vector<int> parent_, lp_, li_;
  std::vector<double> lx_, dinv_;
  // Workspaces of the numeric factorisation (3x3 blocks) and the solve.
  std::vector<int> lnz_, flag_, pattern_;
  std::vector<double> y_;
  Eigen::VectorXd w_;
};

}  // namespace seadyn::solve
