// The exact tangent of the ships' heading-dependent loads by the Woodbury identity (see
// heading_load_tangent.h).

#include "seadyn/solve/heading_load_tangent.h"

namespace seadyn::solve {

void HeadingLoadTangent::Setup(const ForceModel& problem) {
  columns_ = problem.heading_load_columns();
  const int nc = problem.component_count();
  const int k = static_cast<int>(columns_.size());
  load_.setZero(nc, k);
  w_.setZero(nc, k);
  b_.setZero(nc);
  x_.setZero(nc);
  s_.setZero(k, k);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(k);
  y_.setZero(k);
  z_.setZero(k);
  prepared_ = false;
}

bool HeadingLoadTangent::Prepare(ForceModel& problem, SparseSolver& solver, double load_factor,
                                 const Eigen::VectorXd& x) {
  prepared_ = false;
  if (columns_.empty()) return true;
  problem.HeadingLoadJacobian(load_factor, x, &load_);
  const DofMap& dofs = problem.dofs();
  const int k = static_cast<int>(columns_.size());
  for (int j = 0; j < k; ++j) {
    b_.setZero();
    for (int c : dofs.free_components()) b_[c] = load_(c, j);
    if (!solver.Solve(b_, &x_)) return false;
    w_.col(j) = x_;
  }
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) s_(i, j) = (i == j ? 1.0 : 0.0) + w_(columns_[i], j);
  }
  lu_.compute(s_);
  prepared_ = true;
  return true;
}

void HeadingLoadTangent::Apply(Eigen::VectorXd* delta) {
  if (!prepared_) return;
  const int k = static_cast<int>(columns_.size());
  for (int i = 0; i < k; ++i) y_[i] = (*delta)[columns_[i]];
  z_.noalias() = lu_.solve(y_);
  delta->noalias() -= w_ * z_;
}

}  // namespace seadyn::solve
