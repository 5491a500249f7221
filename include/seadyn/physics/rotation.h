#pragma once
/// \file
/// Finite rotations of a rigid body given by a rotation vector θ (global components, radians):
/// the rotation matrix R(θ) (Rodrigues' formula), a body-fixed offset d carried by the rotation,
/// g(θ) = R(θ)·d, with its first and second derivatives with respect to θ, and the left
/// Jacobian J(θ) relating a change of θ to the small rotation it causes.
///
/// With s = θ·θ and t = √s, R(θ) = c I + a [θ]× + b θθᵀ, a = sin t / t, b = (1 − cos t)/s,
/// c = cos t. These are entire functions of s: below s = 1 they are evaluated by their power
/// series (so θ = 0 and tiny angles are exact to rounding), from s = 1 on by the closed forms.
/// Any angle is accepted; no allocation, no exceptions.

#include <Eigen/Core>

namespace seadyn::physics {

/// R(θ) of the rotation vector θ (radians), Rodrigues' formula. R(0) = I exactly.
Eigen::Matrix3d RotationMatrix(const Eigen::Vector3d& theta);

/// g(θ) = R(θ)·d and its Jacobian ∂g/∂θ.
struct RotatedOffset {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();     ///< g = R(θ)·d
  Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();  ///< G_ij = ∂g_i/∂θ_j
};

/// The body-fixed offset d rotated by θ, g(θ) = R(θ)·d, and its Jacobian ∂g/∂θ.
RotatedOffset RotateOffset(const Eigen::Vector3d& theta, const Eigen::Vector3d& d);

/// Σ_i f_i ∂²g_i/∂θ∂θ for g(θ) = R(θ)·d: symmetric. It is the derivative of Gᵀf with respect
/// to θ (the curvature term of a force f applied at the offset).
Eigen::Matrix3d OffsetCurvature(const Eigen::Vector3d& theta, const Eigen::Vector3d& d,
                                const Eigen::Vector3d& f);

/// The left Jacobian J(θ) = I + b [θ]× + ((1 − a)/s) [θ]×²:
/// R(θ + δ)R(θ)ᵀ = I + [J(θ)δ]× + O(δ²). Also ∂g/∂θ = −[g]× J(θ).
Eigen::Matrix3d RotationJacobian(const Eigen::Vector3d& theta);

}  // namespace seadyn::physics
