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

using Block = Eigen::Matrix3d;  // column-major, as lx_, dinv_ and y_ store them
using BlockMap = Eigen::Map<Block>;
using ConstBlockMap = Eigen::Map<const Block>;

/// The fill-reducing order of the node blocks of the symmetric matrix whose lower triangle is
/// `lower` (file comment of the header; component c is in block c / 3): pivot block k is block
/// (*order)[k].
void FillReducingOrder(const SparseMatrix& lower, int blocks, std::vector<int>* order) {
  order->resize(static_cast<std::size_t>(blocks));
  if (blocks == 0) return;
  // The node graph, both triangles, from the lower triangle: count, then fill (linear time).
  const int n = static_cast<int>(lower.rows());
  const int* outer = lower.outerIndexPtr();
  const int* inner = lower.innerIndexPtr();
  const int* nnz_per_col = lower.innerNonZeroPtr();
  std::vector<int> mark(static_cast<std::size_t>(blocks), -1);
  std::vector<int> count(static_cast<std::size_t>(blocks) + 1, 0);
  auto for_each_edge = [&](auto&& visit) {
    std::fill(mark.begin(), mark.end(), -1);
    for (int cn = 0; cn < blocks; ++cn) {
      for (int col = 3 * cn; col < std::min(3 * cn + 3, n); ++col) {
        const int end = nnz_per_col != nullptr ? outer[col] + nnz_per_col[col] : outer[col + 1];
        for (int q = outer[col]; q < end; ++q) {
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
  for (int i = 0; i < blocks; ++i) count[i + 1] += count[i];
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> graph(blocks, blocks);
  graph.resizeNonZeros(count[static_cast<std::size_t>(blocks)]);
  std::copy(count.begin(), count.end(), graph.outerIndexPtr());
  int* gi = graph.innerIndexPtr();
  for_each_edge([&](int rn, int cn) {
    gi[count[static_cast<std::size_t>(cn)]++] = rn;
    if (rn != cn) gi[count[static_cast<std::size_t>(rn)]++] = cn;
  });
  std::fill(graph.valuePtr(), graph.valuePtr() + graph.nonZeros(), 1.0);
  // AMD proper on the (already symmetric) graph, without AMDOrdering's A + Aᵀ (Eigen's internal
  // routine, stable in Eigen 3.3 and 3.4). It returns the elimination order.
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;
  Eigen::internal::minimum_degree_ordering(graph, perm);
  for (int k = 0; k < blocks; ++k) (*order)[k] = perm.indices()[k];
}

/// Sizes `v` to `n` elements, advising a large new block for huge pages first.
template <typename T>
void Size(std::vector<T>* v, std::size_t n, T value) {
  v->clear();
  common::ReserveLarge(v, n);
  v->assign(n, value);
}

/// Adds the values of the block at `slots` (row-major, −1: none) to `out` (column-major).
inline void AddBlock(const std::array<int, 9>& slots, const double* kv, double* out) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const int q = slots[static_cast<std::size_t>(3 * r + c)];
      if (q >= 0) out[r + 3 * c] += kv[q];
    }
  }
}

}  // namespace

void SparseSolver::Analyze(const SparseMatrix& k) {
  analyzed_ = false;
  factorized_ = false;
  n_ = static_cast<int>(k.rows());
  blocks_ = (n_ + 2) / 3;
  input_nonzeros_ = static_cast<long>(k.nonZeros());
  const std::size_t n = static_cast<std::size_t>(n_);
  const std::size_t nb = static_cast<std::size_t>(blocks_);
  const int* outer = k.outerIndexPtr();
  const int* inner = k.innerIndexPtr();
  const int* nnz_per_col = k.innerNonZeroPtr();  // non-null when uncompressed
  auto col_end = [&](int col) {
    return nnz_per_col != nullptr ? outer[col] + nnz_per_col[col] : outer[col + 1];
  };

  std::vector<int> block_order;
  FillReducingOrder(k, blocks_, &block_order);
  std::vector<int> new_block(nb, 0);  // block → pivot block
  for (int p = 0; p < blocks_; ++p) new_block[static_cast<std::size_t>(block_order[p])] = p;
  order_.clear();
  order_.reserve(n);
  position_.assign(n, 0);
  component_.assign(3 * nb, -1);
  for (int p = 0; p < blocks_; ++p) {
    for (int j = 0; j < 3; ++j) {
      const int c = 3 * block_order[static_cast<std::size_t>(p)] + j;
      if (c >= n_) continue;  // a virtual component of the padding
      order_.push_back(c);
      position_[static_cast<std::size_t>(c)] = 3 * p + j;
      component_[static_cast<std::size_t>(3 * p + j)] = c;
    }
  }

  // P K Pᵀ in upper blocks: the entry (r, c), r ≥ c, of K is entry (r mod 3, c mod 3) of block
  // (a, b) and (c mod 3, r mod 3) of block (b, a), a and b the pivot blocks of r and c; the
  // diagonal blocks get both, the upper triangle keeps the block of column max(a, b).
  diag_slot_.assign(n, -1);
  BlockSlots none;
  none.fill(-1);
  diag_src_.assign(nb, none);
  // Distinct off-diagonal blocks per pivot column, by a marker over each node column.
  std::vector<int> mark(nb, -1), slot_of(nb, -1);
  Size(&ap_, nb + 1, 0);
  for (int bc = 0; bc < blocks_; ++bc) {  // input block column bc (lower: rows ≥ cols)
    for (int col = 3 * bc; col < std::min(3 * bc + 3, n_); ++col) {
      for (int q = outer[col]; q < col_end(col); ++q) {
        const int br = inner[q] / 3;
        if (inner[q] < col || br == bc || mark[static_cast<std::size_t>(br)] == bc) continue;
        mark[static_cast<std::size_t>(br)] = bc;
        const int a = new_block[static_cast<std::size_t>(br)];
        const int b = new_block[static_cast<std::size_t>(bc)];
        ++ap_[static_cast<std::size_t>(std::max(a, b)) + 1];
      }
    }
  }
  for (std::size_t j = 0; j < nb; ++j) ap_[j + 1] += ap_[j];
  const std::size_t upper_blocks = static_cast<std::size_t>(ap_[nb]);
  Size(&ai_, upper_blocks, 0);
  src_.assign(upper_blocks, none);
  {
    std::vector<int> next(ap_.begin(), ap_.end() - 1);
    std::fill(mark.begin(), mark.end(), -1);
    for (int bc = 0; bc < blocks_; ++bc) {
      for (int col = 3 * bc; col < std::min(3 * bc + 3, n_); ++col) {
        for (int q = outer[col]; q < col_end(col); ++q) {
          const int row = inner[q];
          if (row < col) continue;
          const int br = row / 3;
          const int i = row % 3, j = col % 3;
          if (br == bc) {
            if (row == col) diag_slot_[static_cast<std::size_t>(col)] = q;
            BlockSlots& d = diag_src_[static_cast<std::size_t>(new_block[bc])];
            d[static_cast<std::size_t>(3 * i + j)] = q;
            if (i != j) d[static_cast<std::size_t>(3 * j + i)] = q;
            continue;
          }
          if (mark[static_cast<std::size_t>(br)] != bc) {
            mark[static_cast<std::size_t>(br)] = bc;
            const int a = new_block[static_cast<std::size_t>(br)];
            const int b = new_block[static_cast<std::size_t>(bc)];
            const int s = next[static_cast<std::size_t>(std::max(a, b))]++;
            ai_[static_cast<std::size_t>(s)] = std::min(a, b);
            slot_of[static_cast<std::size_t>(br)] = s;
          }
          // Block (min, max) of P K Pᵀ: rows of the lower pivot block.
          const int a = new_block[static_cast<std::size_t>(br)];
          const int b = new_block[static_cast<std::size_t>(bc)];
          BlockSlots& u = src_[static_cast<std::size_t>(slot_of[static_cast<std::size_t>(br)])];
          if (a < b) {
            u[static_cast<std::size_t>(3 * i + j)] = q;  // rows of br (pivot a), cols of bc
          } else {
            u[static_cast<std::size_t>(3 * j + i)] = q;  // rows of bc (pivot b), cols of br
          }
        }
      }
    }
  }

  // Elimination tree and block column counts of L (Davis, LDL: ldl_symbolic, on blocks).
  Size(&parent_, nb, -1);
  Size(&lnz_, nb, 0);
  Size(&flag_, nb, 0);
  for (int kk = 0; kk < blocks_; ++kk) {
    flag_[kk] = kk;
    for (int p = ap_[kk]; p < ap_[kk + 1]; ++p) {
      for (int i = ai_[p]; i < kk && flag_[i] != kk; i = parent_[i]) {
        if (parent_[i] == -1) parent_[i] = kk;
        ++lnz_[i];
        flag_[i] = kk;
      }
    }
  }
  Size(&lp_, nb + 1, 0);
  for (std::size_t j = 0; j < nb; ++j) lp_[j + 1] = lp_[j] + lnz_[j];
  const std::size_t l_blocks = static_cast<std::size_t>(lp_[nb]);
  Size(&li_, l_blocks, 0);
  Size(&lx_, 9 * l_blocks, 0.0);
  Size(&dinv_, 9 * nb, 0.0);
  Size(&pattern_, nb, 0);
  Size(&y_, 9 * nb, 0.0);
  w_.setZero(3 * blocks_);
  analyzed_ = true;
}

bool SparseSolver::FactorDiagonal(int kb, const double* dk, const double* kv, double max_diag,
                                  FactorResult* result) {
  // dk = l diag(d) lᵀ in the block's component order, each pivot checked as it is formed:
  // d0 = a00; l10 = a10/d0, l20 = a20/d0; d1 = a11 − l10·a10; t = a21 − l20·a10,
  // l21 = t/d1; d2 = a22 − l20·a20 − l21·t (a the lower triangle of dk, row-major).
  double r[3];
  double l10 = 0.0, l20 = 0.0, l21 = 0.0;
  for (int j = 0; j < 3; ++j) {
    double pivot;
    if (j == 0) {
      pivot = dk[0];
    } else if (j == 1) {
      l10 = dk[3] * r[0];
      l20 = dk[6] * r[0];
      pivot = dk[4] - l10 * dk[3];
    } else {
      const double t = dk[7] - l20 * dk[3];
      l21 = t * r[1];
      pivot = dk[8] - l20 * dk[6] - l21 * t;
    }
    r[j] = 1.0 / pivot;
    const int c = component_[static_cast<std::size_t>(3 * kb + j)];
    if (c < 0) continue;  // a virtual component of the padding (its identity row: d = 1)
    const int q = diag_slot_[static_cast<std::size_t>(c)];
    const double scale = std::max(q >= 0 ? std::abs(kv[q]) : 0.0, 1e-30 * max_diag);
    if (!std::isfinite(pivot)) {
      result->status = FactorStatus::kNotFinite;
    } else if (std::abs(pivot) <= kPivotTolerance * scale) {
      result->status = FactorStatus::kSingular;
    } else if (pivot < 0.0 && policy_ == PivotPolicy::kPositiveDefinite) {
      result->status = FactorStatus::kNegativePivot;
    } else {
      continue;
    }
    result->component = c;
    result->pivot = pivot;
    return false;
  }
  // D⁻¹ = mᵀ diag(r) m, m = l⁻¹ (unit lower: m10 = −l10, m21 = −l21, m20 = l10·l21 − l20).
  const double m10 = -l10, m21 = -l21, m20 = l10 * l21 - l20;
  double* const inv = dinv_.data() + 9 * kb;  // column-major, symmetric
  inv[0] = r[0] + m10 * m10 * r[1] + m20 * m20 * r[2];
  inv[1] = inv[3] = m10 * r[1] + m20 * m21 * r[2];
  inv[2] = inv[6] = m20 * r[2];
  inv[4] = r[1] + m21 * m21 * r[2];
  inv[5] = inv[7] = m21 * r[2];
  inv[8] = r[2];
  return true;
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
  // Numeric factorisation, block row by block row (Davis, LDL: ldl_numeric, on blocks): with
  // Y_i = D_i L_Kiᵀ from the sparse block triangular solve over the reach of block column K's
  // entries in the elimination tree, L_Ki = Y_iᵀ D_i⁻¹ and D_K = K_KK − Σ L_Ki Y_i.
  int* const parent = parent_.data();
  int* const lnz = lnz_.data();
  int* const flag = flag_.data();
  int* const pattern = pattern_.data();
  int* const li = li_.data();
  double* const lx = lx_.data();
  double* const y = y_.data();
  const int* const lp = lp_.data();
  Block dk;
  for (int kk = 0; kk < blocks_; ++kk) {
    int top = blocks_;
    flag[kk] = kk;
    lnz[kk] = 0;
    dk.setZero();
    AddBlock(diag_src_[static_cast<std::size_t>(kk)], kv, dk.data());
    for (int j = 0; j < 3; ++j) {  // the padding's virtual components: identity rows
      if (component_[static_cast<std::size_t>(3 * kk + j)] < 0) dk(j, j) = 1.0;
    }
    for (int p = ap_[kk]; p < ap_[kk + 1]; ++p) {
      int i = ai_[p];
      AddBlock(src_[static_cast<std::size_t>(p)], kv, y + 9 * i);
      int len = 0;
      for (; flag[i] != kk; i = parent[i]) {
        pattern[len++] = i;
        flag[i] = kk;
      }
      while (len > 0) pattern[--top] = pattern[--len];
    }
    for (; top < blocks_; ++top) {
      const int i = pattern[top];
      BlockMap yi_store(y + 9 * i);
      const Block yi = yi_store;
      yi_store.setZero();
      const int p2 = lp[i] + lnz[i];
      for (int p = lp[i]; p < p2; ++p) {
        BlockMap(y + 9 * li[p]).noalias() -= ConstBlockMap(lx + 9 * p) * yi;
      }
      const Block l_ki = yi.transpose() * ConstBlockMap(dinv_.data() + 9 * i);
      dk.noalias() -= l_ki * yi;
      li[p2] = kk;
      BlockMap(lx + 9 * p2) = l_ki;
      ++lnz[i];
    }
    // Row-major and column-major agree on the symmetric lower triangle FactorDiagonal reads
    // (entries 0, 3, 4, 6, 7, 8 row-major: (0,0), (1,0), (1,1), (2,0), (2,1), (2,2)).
    const Block dk_rows = dk.transpose();
    // Stopped here: the workspace y is clean (every block touched in row kk was reset).
    if (!FactorDiagonal(kk, dk_rows.data(), kv, max_diag, &result)) return result;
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
  if (3 * blocks_ != n_) w_.setZero();  // the padding's virtual components stay 0
  for (int c = 0; c < n_; ++c) w[position_[static_cast<std::size_t>(c)]] = b[c];
  using Vec = Eigen::Map<Eigen::Vector3d>;
  for (int j = 0; j < blocks_; ++j) {  // L w = P b, then D w' = w as each w_j is final
    const Eigen::Vector3d wj = Vec(w + 3 * j);
    for (int p = lp[j]; p < lp[j + 1]; ++p) {
      Vec(w + 3 * li[p]).noalias() -= ConstBlockMap(lx + 9 * p) * wj;
    }
    Vec(w + 3 * j).noalias() = ConstBlockMap(dinv_.data() + 9 * j) * wj;
  }
  for (int j = blocks_ - 1; j >= 0; --j) {  // Lᵀ w = w'
    Eigen::Vector3d s = Vec(w + 3 * j);
    for (int p = lp[j]; p < lp[j + 1]; ++p) {
      s.noalias() -= ConstBlockMap(lx + 9 * p).transpose() * Vec(w + 3 * li[p]);
    }
    Vec(w + 3 * j) = s;
  }
  for (int c = 0; c < n_; ++c) (*x)[c] = w[position_[static_cast<std::size_t>(c)]];
  return x->allFinite();
}

}  // namespace seadyn::solve
