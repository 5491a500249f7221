#include "seadyn/solve/sparse_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "seadyn/common/format.h"
#include "seadyn/common/large_memory.h"

namespace seadyn::solve {

namespace {

/// Relative pivot size below which a pivot counts as zero (singular).
constexpr double kPivotTolerance = 1e-11;

}  // namespace

std::string DecompositionFailedMessage(int component) {
  static const char* const kDir[] = {"X", "Y", "Z"};
  const int c = std::max(component, 0);
  return "EQUATION DECOMPOSITION FAILED ON ROW " + std::to_string(c + 1) + " (node " +
         std::to_string(c / 3 + 1) + ", direction " + kDir[c % 3] + ")";
}

std::string NegativeDiagonalMessage(int component, double pivot) {
  return "ROW " + std::to_string(std::max(component, 0) + 1) +
         " OF STIFFNESS MATRIX HAS NEGATIVE DIAGONAL TERM = " + common::FormatG(pivot);
}

namespace {

/// The fill-reducing order of the components of the symmetric matrix whose lower triangle is
/// `lower` (file comment of the header): pivot k is component (*order)[k].
void FillReducingOrder(const SparseMatrix& lower, std::vector<int>* order) {
  const int n = static_cast<int>(lower.rows());
  order->resize(static_cast<std::size_t>(n));
  if (n == 0) return;
  using Perm = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;
  Perm perm;
  if (n % 3 != 0) {
    const SparseMatrix full = lower.selfadjointView<Eigen::Lower>();
    Eigen::AMDOrdering<int> amd;
    amd(full, perm);
    for (int k = 0; k < n; ++k) (*order)[k] = perm.indices()[k];
    return;
  }
  // The node graph, both triangles, from the lower triangle: count, then fill (linear time).
  const int nodes = n / 3;
  const int* outer = lower.outerIndexPtr();
  const int* inner = lower.innerIndexPtr();
  std::vector<int> mark(static_cast<std::size_t>(nodes), -1);
  std::vector<int> count(static_cast<std::size_t>(nodes) + 1, 0);
  auto for_each_edge = [&](auto&& visit) {
    std::fill(mark.begin(), mark.end(), -1);
    for (int cn = 0; cn < nodes; ++cn) {
      for (int col = 3 * cn; col < 3 * cn + 3; ++col) {
        for (int q = outer[col]; q < outer[col + 1]; ++q) {
          const int rn = inner[q] / 3;
          if (rn < cn || mark[static_cast<std::size_t>(rn)] == cn) continue;
          mark[static_cast<std::size_t>(rn)] = cn;
          visit(rn, cn);
        }
      }
    }
  };
  for_each_edge([&](int rn, int cn) {
    ++count[static_cast<std::size_t>(cn) + 1];
    if (rn != cn) ++count[static_cast<std::size_t>(rn) + 1];
  });
  for (int i = 0; i < nodes; ++i) count[i + 1] += count[i];
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> graph(nodes, nodes);
  graph.resizeNonZeros(count[static_cast<std::size_t>(nodes)]);
  std::copy(count.begin(), count.end(), graph.outerIndexPtr());
  int* gi = graph.innerIndexPtr();
  for_each_edge([&](int rn, int cn) {
    gi[count[static_cast<std::size_t>(cn)]++] = rn;
    if (rn != cn) gi[count[static_cast<std::size_t>(rn)]++] = cn;
  });
  std::fill(graph.valuePtr(), graph.valuePtr() + graph.nonZeros(), 1.0);
  // AMD proper on the (already symmetric) graph, without AMDOrdering's A + Aᵀ (Eigen's internal
  // routine, stable in Eigen 3.3 and 3.4). It returns the elimination order.
  Eigen::internal::minimum_degree_ordering(graph, perm);
  for (int k = 0; k < nodes; ++k) {
    const int node = perm.indices()[k];
    for (int j = 0; j < 3; ++j) (*order)[3 * k + j] = 3 * node + j;
  }
}

/// Sizes `v` to `n` elements, advising a large new block for huge pages first.
template <typename T>
void Size(std::vector<T>* v, std::size_t n, T value) {
  v->clear();
  common::ReserveLarge(v, n);
  v->assign(n, value);
}

}  // namespace

void SparseSolver::Analyze(const SparseMatrix& k) {
  analyzed_ = false;
  factorized_ = false;
  n_ = static_cast<int>(k.rows());
  input_nonzeros_ = static_cast<long>(k.nonZeros());
  const std::size_t n = static_cast<std::size_t>(n_);
  const int* outer = k.outerIndexPtr();
  const int* inner = k.innerIndexPtr();
  const int* nnz_per_col = k.innerNonZeroPtr();  // non-null when uncompressed
  auto col_end = [&](int col) {
    return nnz_per_col != nullptr ? outer[col] + nnz_per_col[col] : outer[col + 1];
  };

  FillReducingOrder(k, &order_);
  new_index_.assign(n, 0);
  for (int p = 0; p < n_; ++p) new_index_[static_cast<std::size_t>(order_[p])] = p;

  // P K Pᵀ, upper triangle: the entry (r, c), r ≥ c, of K goes to column max(a, b), row
  // min(a, b), a and b the pivots of r and c.
  diag_slot_.assign(n, -1);
  Size(&ap_, n + 1, 0);
  for (int col = 0; col < n_; ++col) {
    for (int q = outer[col]; q < col_end(col); ++q) {
      const int row = inner[q];
      if (row < col) continue;
      const int a = new_index_[row], b = new_index_[col];
      ++ap_[static_cast<std::size_t>(std::max(a, b)) + 1];
    }
  }
  for (std::size_t j = 0; j < n; ++j) ap_[j + 1] += ap_[j];
  const std::size_t upper_nnz = static_cast<std::size_t>(ap_[n]);
  Size(&ai_, upper_nnz, 0);
  Size(&src_, upper_nnz, 0);
  {
    std::vector<int> next(ap_.begin(), ap_.end() - 1);
    for (int col = 0; col < n_; ++col) {
      for (int q = outer[col]; q < col_end(col); ++q) {
        const int row = inner[q];
        if (row < col) continue;
        if (row == col) diag_slot_[static_cast<std::size_t>(col)] = q;
        const int a = new_index_[row], b = new_index_[col];
        const int slot = next[static_cast<std::size_t>(std::max(a, b))]++;
        ai_[static_cast<std::size_t>(slot)] = std::min(a, b);
        src_[static_cast<std::size_t>(slot)] = q;
      }
    }
  }

  // Elimination tree and column counts of L (Davis, LDL: ldl_symbolic).
  Size(&parent_, n, -1);
  Size(&lnz_, n, 0);
  Size(&flag_, n, 0);
  for (int kk = 0; kk < n_; ++kk) {
    flag_[kk] = kk;
    for (int p = ap_[kk]; p < ap_[kk + 1]; ++p) {
      for (int i = ai_[p]; i < kk && flag_[i] != kk; i = parent_[i]) {
        if (parent_[i] == -1) parent_[i] = kk;
        ++lnz_[i];
        flag_[i] = kk;
      }
    }
  }
  Size(&lp_, n + 1, 0);
  for (std::size_t j = 0; j < n; ++j) lp_[j + 1] = lp_[j] + lnz_[j];
  const std::size_t l_nnz = static_cast<std::size_t>(lp_[n]);
  Size(&li_, l_nnz, 0);
  Size(&lx_, l_nnz, 0.0);
  Size(&d_, n, 0.0);
  Size(&pattern_, n, 0);
  Size(&y_, n, 0.0);
  w_.setZero(n_);
  analyzed_ = true;
}

FactorResult SparseSolver::Factorize(const SparseMatrix& k) {
  FactorResult result;
  factorized_ = false;
  if (!analyzed_ || k.rows() != n_ || static_cast<long>(k.nonZeros()) != input_nonzeros_) {
    Analyze(k);
  }
  const double* kv = k.valuePtr();
  // K's diagonal: non-finite entries first, and the pivot scale.
  double max_diag = 0.0;
  for (int c = 0; c < n_; ++c) {
    const int q = diag_slot_[static_cast<std::size_t>(c)];
    const double v = q >= 0 ? kv[q] : 0.0;
    if (!std::isfinite(v)) {
      result.status = FactorStatus::kNotFinite;
      result.component = c;
      result.pivot = v;
      return result;
    }
    max_diag = std::max(max_diag, std::abs(v));
  }
  // Numeric factorisation, row by row (Davis, LDL: ldl_numeric): row k of L from the sparse
  // triangular solve L(0:k−1, 0:k−1) D y = PKPᵀ(0:k−1, k), whose pattern is the reach of
  // column k's entries in the elimination tree. PKPᵀ's values are read from `k` in place.
  int* const parent = parent_.data();
  int* const lnz = lnz_.data();
  int* const flag = flag_.data();
  int* const pattern = pattern_.data();
  int* const li = li_.data();
  double* const lx = lx_.data();
  double* const y = y_.data();
  double* const d = d_.data();
  const int* const lp = lp_.data();
  for (int kk = 0; kk < n_; ++kk) {
    y[kk] = 0.0;
    int top = n_;
    flag[kk] = kk;
    lnz[kk] = 0;
    for (int p = ap_[kk]; p < ap_[kk + 1]; ++p) {
      int i = ai_[p];
      y[i] += kv[src_[p]];
      int len = 0;
      for (; flag[i] != kk; i = parent[i]) {
        pattern[len++] = i;
        flag[i] = kk;
      }
      while (len > 0) pattern[--top] = pattern[--len];
    }
    double dk = y[kk];
    y[kk] = 0.0;
    for (; top < n_; ++top) {
      const int i = pattern[top];
      const double yi = y[i];
      y[i] = 0.0;
      const int p2 = lp[i] + lnz[i];
      for (int p = lp[i]; p < p2; ++p) y[li[p]] -= lx[p] * yi;
      const double l_ki = yi / d[i];
      dk -= l_ki * yi;
      li[p2] = kk;
      lx[p2] = l_ki;
      ++lnz[i];
    }
    d[kk] = dk;
    const int c = order_[static_cast<std::size_t>(kk)];
    const int q = diag_slot_[static_cast<std::size_t>(c)];
    const double scale = std::max(q >= 0 ? std::abs(kv[q]) : 0.0, 1e-30 * max_diag);
    if (!std::isfinite(dk)) {
      result.status = FactorStatus::kNotFinite;
    } else if (std::abs(dk) <= kPivotTolerance * scale) {
      result.status = FactorStatus::kSingular;
    } else if (dk < 0.0 && policy_ == PivotPolicy::kPositiveDefinite) {
      result.status = FactorStatus::kNegativePivot;
    } else {
      continue;
    }
    // Stopped here: the workspace y is clean (every entry touched in row kk was reset).
    result.component = c;
    result.pivot = dk;
    return result;
  }
  factorized_ = true;
  return result;
}

bool SparseSolver::Solve(const Eigen::VectorXd& b, Eigen::VectorXd* x) {
  if (!factorized_ || b.size() != n_) return false;
  if (x->size() != n_) x->resize(n_);
  double* const w = w_.data();
  const int* const lp = lp_.data();
  const int* const li = li_.data();
  const double* const lx = lx_.data();
  for (int p = 0; p < n_; ++p) w[p] = b[order_[static_cast<std::size_t>(p)]];
  for (int j = 0; j < n_; ++j) {  // L w = P b
    const double wj = w[j];
    if (wj != 0.0) {
      for (int p = lp[j]; p < lp[j + 1]; ++p) w[li[p]] -= lx[p] * wj;
    }
  }
  for (int j = 0; j < n_; ++j) w[j] /= d_[static_cast<std::size_t>(j)];
  for (int j = n_ - 1; j >= 0; --j) {  // Lᵀ w = D⁻¹ w
    double s = w[j];
    for (int p = lp[j]; p < lp[j + 1]; ++p) s -= lx[p] * w[li[p]];
    w[j] = s;
  }
  for (int p = 0; p < n_; ++p) (*x)[order_[static_cast<std::size_t>(p)]] = w[p];
  return x->allFinite();
}

}  // namespace seadyn::solve
