// The force model's rigid bodies: the slaves' kinematic positions, the fold of their forces onto
// the node pairs, the transformed element blocks and the bodies' curvature (rigid_bodies.h).

#include <algorithm>
#include <array>
#include <string>
#include <utility>

#include "seadyn/solve/force_model.h"

namespace seadyn::solve {

namespace {

/// A node of an element end's kinematics: the node and ∂x_end/∂x_node (I, or G_s for a
/// slave's angle node).
struct EndTerm {
  int node = 0;
  Eigen::Matrix3d t = Eigen::Matrix3d::Identity();
};

}  // namespace

const Eigen::VectorXd& ForceModel::Kinematic(const Eigen::VectorXd& x) {
  if (rigid_.empty()) return x;
  if (&x != &rigid_x_) rigid_x_ = x;
  rigid_.Place(&rigid_x_);
  return rigid_x_;
}

void ForceModel::FoldSlaves(Eigen::VectorXd* r) {
  if (rigid_.empty()) return;
  rigid_.Fold(r);
  rigid_folded_at_ = rigid_x_;
}

int ForceModel::PatternSlot(int row, int col) const {
  const SparseMatrix& k = *assembly_.pattern;
  const int* inner = k.innerIndexPtr();
  const int* b = inner + k.outerIndexPtr()[col];
  const int* e = inner + k.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(b, e, row);
  return (it != e && *it == row) ? static_cast<int>(it - inner) : -1;
}

void ForceModel::ScatterRigidElement(int e, const Eigen::Matrix3d& ke, double* v,
                                     Eigen::VectorXd* diagonal) const {
  const ElementData& d = elements_[static_cast<std::size_t>(e)];
  // Each end's terms: a free node itself; a slave its body's position node (I) and angle node
  // (G_s). K_e = [[ke, −ke], [−ke, ke]] becomes Σ T_pᵀ (±ke) T_q on the blocks (p, q).
  std::array<std::array<EndTerm, 2>, 2> terms;
  std::array<int, 2> count{1, 1};
  const std::array<int, 2> ends{d.a, d.b};
  for (int i = 0; i < 2; ++i) {
    const int s = rigid_.slave_index(ends[static_cast<std::size_t>(i)]);
    auto& t = terms[static_cast<std::size_t>(i)];
    if (s < 0) {
      t[0].node = ends[static_cast<std::size_t>(i)];
      continue;
    }
    const RigidBodies::Slave& sl = rigid_.slaves()[static_cast<std::size_t>(s)];
    const RigidBodies::Body& b = rigid_.bodies()[static_cast<std::size_t>(sl.body)];
    t[0].node = b.position;
    t[1].node = b.angle;
    t[1].t = sl.jacobian;
    count[static_cast<std::size_t>(i)] = 2;
  }
  const DofMap& dofs = constraints_.dofs;
  for (int i = 0; i < 2; ++i) {
    for (int pi = 0; pi < count[static_cast<std::size_t>(i)]; ++pi) {
      const EndTerm& p = terms[static_cast<std::size_t>(i)][static_cast<std::size_t>(pi)];
      for (int j = 0; j < 2; ++j) {
        for (int qj = 0; qj < count[static_cast<std::size_t>(j)]; ++qj) {
          const EndTerm& q = terms[static_cast<std::size_t>(j)][static_cast<std::size_t>(qj)];
          if (p.node < q.node) continue;  // the lower triangle: (q, p) is its transpose
          const Eigen::Matrix3d blk = (i == j ? 1.0 : -1.0) * (p.t.transpose() * ke * q.t);
          if (p.node == q.node) {
            for (int r = 0; r < 3; ++r) (*diagonal)[3 * p.node + r] += blk(r, r);
          }
          for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) {
              if (p.node == q.node && c > r) continue;
              const int row = 3 * p.node + r, col = 3 * q.node + c;
              if (!dofs.is_free(row) || !dofs.is_free(col)) continue;
              const int slot = PatternSlot(row, col);
              if (slot >= 0) v[slot] += blk(r, c);
            }
          }
        }
      }
    }
  }
}

bool ForceModel::AddRigidCurvature(double load_factor, const Eigen::VectorXd& xs, double* v,
                                   std::string* why) {
  if (rigid_.empty()) return true;
  // The slaves' forces must be those at xs: a residual there when the last fold was elsewhere.
  // (xs is rigid_x_, Kinematic's result: the residual places the slaves there again.)
  if (rigid_folded_at_.size() != xs.size() || rigid_folded_at_ != xs) {
    if (!Residual(load_factor, rigid_x_, &rigid_r_, why)) return false;
  }
  const DofMap& dofs = constraints_.dofs;
  for (std::size_t b = 0; b < rigid_.bodies().size(); ++b) {
    const Eigen::Matrix3d h = rigid_.Curvature(static_cast<int>(b));
    const int a3 = 3 * rigid_.bodies()[b].angle;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c <= r; ++c) {
        if (!dofs.is_free(a3 + r) || !dofs.is_free(a3 + c)) continue;
        v[PatternSlot(a3 + r, a3 + c)] += h(r, c);
      }
    }
  }
  return true;
}

void ForceModel::MarkSurfaceNodes() {
  // A buoy takes BSCD and BWND while a surface limit holds it (7.1.16 note 4).
  std::fill(on_surface_.begin(), on_surface_.end(), false);
  for (const LimitPoint& lp : constraints_.limits) {
    if (lp.imposed && model_->limits[static_cast<std::size_t>(lp.limit_index)].kind ==
                          model::LimitKind::kSurface) {
      on_surface_[static_cast<std::size_t>(lp.node)] = true;
    }
  }
}

bool ForceModel::AddSurfaceLoads(const LoadFactors& f, const Eigen::VectorXd& xs,
                                 Eigen::VectorXd* r, std::string* why) {
  return surface_.Add(f.current, f.wind, xs, on_surface_, r, why);
}

void ForceModel::AddSurfaceStiffness(const Eigen::VectorXd& xs, double* v) const {
  const std::vector<bool>& free = constraints_.free;
  const auto add = [&](int row, int col, double value) {
    if (!free[static_cast<std::size_t>(row)] || !free[static_cast<std::size_t>(col)]) return;
    const int slot = PatternSlot(row, col);
    if (slot >= 0) v[slot] += value;
  };
  surface_.AddRestoringStiffness(xs, add);
}

std::vector<int> ForceModel::heading_load_columns() const {
  std::vector<int> columns;
  if (!surface_.has_flow()) return columns;
  for (int i = 0; i < surface_.ship_count(); ++i) {
    for (int j = 0; j < 3; ++j) columns.push_back(3 * surface_.ship_angle_node(i) + j);
  }
  return columns;
}

void ForceModel::HeadingLoadJacobian(double load_factor, const Eigen::VectorXd& x,
                                     Eigen::MatrixXd* columns) const {
  columns->setZero();
  if (!surface_.has_flow()) return;
  const LoadFactors f = FactorsAt(load_factor);
  const std::vector<bool>& free = constraints_.free;
  for (int i = 0; i < surface_.ship_count(); ++i) {
    const int p = 3 * surface_.ship_position_node(i);
    const int a = 3 * surface_.ship_angle_node(i);
    const Eigen::Matrix<double, 6, 3> d =
        surface_.LoadJacobian(i, f.current, f.wind, x.segment<3>(a));
    for (int j = 0; j < 3; ++j) {
      if (!free[static_cast<std::size_t>(a + j)]) continue;  // a held angle does not turn
      for (int r = 0; r < 3; ++r) {
        if (free[static_cast<std::size_t>(p + r)]) (*columns)(p + r, 3 * i + j) = d(r, j);
        if (free[static_cast<std::size_t>(a + r)]) (*columns)(a + r, 3 * i + j) = d(3 + r, j);
      }
    }
  }
}

}  // namespace seadyn::solve
