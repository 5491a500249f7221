#pragma once
/// \file
/// The ships' SURF and WIND loads turn with their headings: their derivative L = −∂R/∂x is not
/// symmetric, so the symmetric factorisation of the tangent K cannot hold it. It has nonzero
/// columns only at the ships' angle components (k = 3 per ship), so (K + L)δ = r is solved
/// exactly with K's factorisation by the Woodbury identity:
///   δ = δ₀ − W (I + Eᵀ W)⁻¹ Eᵀ δ₀,  δ₀ = K⁻¹ r,  W = K⁻¹ L_E,
/// L_E the k columns of L and Eᵀ the rows at those components. Prepare it after each
/// factorisation (k solves), then Apply it to each solution. Allocates only in Setup.

#include <Eigen/Core>
#include <Eigen/LU>
#include <vector>

#include "seadyn/solve/force_model.h"
#include "seadyn/solve/sparse_solver.h"

namespace seadyn::solve {

class HeadingLoadTangent {
 public:
  /// Sizes the columns for `problem`'s ships (none: the correction does nothing).
  void Setup(const ForceModel& problem);
  bool active() const { return !columns_.empty(); }
  /// W and (I + EᵀW)'s factorisation with `solver`'s current factorisation, at (λ, x). False
  /// (the correction then off until the next Prepare) when a solution is not finite.
  bool Prepare(ForceModel& problem, SparseSolver& solver, double load_factor,
               const Eigen::VectorXd& x);
  /// δ ← δ − W (I + EᵀW)⁻¹ Eᵀ δ (after Prepare). No allocation.
  void Apply(Eigen::VectorXd* delta);

 private:
  std::vector<int> columns_;  // the ships' angle components
  Eigen::MatrixXd load_;      // 3NN × k: L's columns
  Eigen::MatrixXd w_;         // 3NN × k
  Eigen::VectorXd b_, x_;     // one solve
  Eigen::MatrixXd s_;         // k × k: I + EᵀW
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd y_, z_;
  bool prepared_ = false;
};

}  // namespace seadyn::solve
