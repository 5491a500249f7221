#pragma once
// The difference between a force model's tangent and the central difference of its residual, on
// the free components (the force model's and the rigid-body tests).

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "seadyn/solve/force_model.h"

namespace seadyn::test_support {

struct TangentDifference {
  double max_error = 0.0;  ///< max |K_ij − FD_ij| over the free components
  double max_entry = 0.0;  ///< max |K_ij|
  Eigen::MatrixXd k;       ///< K as a dense symmetric matrix (every component)
};

/// K = −∂R/∂x at (λ, x) against −(R(x + h e_j) − R(x − h e_j))/(2h), h = 1e-6; a failed
/// evaluation is a test failure (and zeros).
inline TangentDifference CompareTangent(solve::ForceModel* p, double lambda,
                                        const Eigen::VectorXd& x) {
  TangentDifference out;
  solve::SparseMatrix k = p->MakeTangentMatrix();
  std::string why;
  if (!p->Tangent(lambda, x, solve::TangentOptions{}, &k, &why)) {
    ADD_FAILURE() << why;
    return out;
  }
  out.k = Eigen::MatrixXd(solve::SparseMatrix(k.selfadjointView<Eigen::Lower>()));
  const solve::DofMap& dofs = p->dofs();
  Eigen::VectorXd rp, rm;
  for (int j : dofs.free_components()) {
    const double h = 1e-6;
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    if (!p->Residual(lambda, xp, &rp, &why) || !p->Residual(lambda, xm, &rm, &why)) {
      ADD_FAILURE() << why;
      return out;
    }
    for (int i : dofs.free_components()) {
      const double fd = -(rp[i] - rm[i]) / (2 * h);
      out.max_error = std::max(out.max_error, std::abs(fd - out.k(i, j)));
      out.max_entry = std::max(out.max_entry, std::abs(out.k(i, j)));
    }
  }
  return out;
}

}  // namespace seadyn::test_support
