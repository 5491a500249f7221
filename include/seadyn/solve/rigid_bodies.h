#pragma once
/// \file
/// The rigid bodies of the statics (section 3; NODE notes 1, 3, 8; BLOC note 2): each a node
/// pair, its position node k and at node k + 1 its orientation as a rotation vector θ in global
/// components (doc/readings.md), with slaves that keep their body-fixed offsets d_s exactly:
/// x_s = x_k + R(θ)·d_s, d_s = R(θ₀)ᵀ(x_s0 − x_k0) from the input positions and angles.
///
/// The slaves' components are eliminated (the manual's NF3 = 3(NN − NSLAVE) equations): the
/// force model evaluates its forces at the slaves' kinematic positions (Place), then folds each
/// slave's force f_s onto its pair (Fold): Σ f_s on k, the generalised moment Σ G_sᵀ f_s on θ,
/// G_s = ∂(R d_s)/∂θ. Its tangent is the same transformation of the element blocks plus the
/// curvature −Σ_s Σ_i f_si ∂²(R d_s)_i/∂θ∂θ on the (θ, θ) block (Curvature): the exact
/// derivative of the folded residual, symmetric.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "seadyn/model/model.h"

namespace seadyn::solve {

class RigidBodies {
 public:
  struct Slave {
    int node = 0;                                      ///< 0-based
    int body = 0;                                      ///< into bodies()
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< d_s, body-fixed (L)
    // At the last Place: the Jacobian G_s of R(θ)·d_s; at the last Fold: the force f_s.
    Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
  };
  struct Body {
    int position = 0;         ///< node k (0-based)
    int angle = 0;            ///< node k + 1
    std::vector<int> slaves;  ///< into slaves(), in numerical order
    int ship = -1;            ///< into model::Model::ships, −1 for a mooring buoy
  };

  /// A ship's restoring coefficient (SHIP words 19-21) at or above which its motion is held.
  static constexpr double kHeldRestoring = 1e20;

  /// The bodies and slave offsets of `m` (its input positions and angles).
  void Setup(const model::Model& m);
  bool empty() const { return bodies_.empty(); }
  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<Slave>& slaves() const { return slaves_; }
  /// Index into slaves() of node n (0-based), or −1 when n is no slave.
  int slave_index(int node) const {
    return node < static_cast<int>(slave_of_.size()) ? slave_of_[static_cast<std::size_t>(node)]
                                                     : -1;
  }

  /// Sets every slave's components of `x` from its body's pair. No allocation.
  void Position(Eigen::VectorXd* x) const;
  /// As Position, keeping each slave's R(θ)·d_s and G_s at `x` for Fold and the tangent.
  void Place(Eigen::VectorXd* x);
  /// r_k += Σ f_s, r_θ += Σ G_sᵀ f_s with f_s = r at slave s (kept), then r_s = 0 (at the
  /// state of the last Place).
  void Fold(Eigen::VectorXd* r);
  /// −Σ_s Σ_i f_si ∂²(R d_s)_i/∂θ∂θ of body b at the last Place and Fold (symmetric): its
  /// share of the tangent K = −∂R/∂x on the (θ, θ) block.
  Eigen::Matrix3d Curvature(int body) const;
  /// The moment about body b's reference point (F·L) whose generalised force on θ is `q`:
  /// J(θ)⁻ᵀ·q at the last Place (J the rotation vector's left Jacobian).
  Eigen::Vector3d Moment(int body, const Eigen::Vector3d& q) const;

  /// The components held to keep the equations well posed: a mooring buoy with fewer than
  /// three lines has its roll about the line between its first two slaves held (BLOC note 2),
  /// here the rotation-vector component along that line, which must be a global axis; a ship
  /// without restoring coefficients (6.15 note 1) its heave (the vertical component of its
  /// position) and its roll and pitch (the horizontal components of its angles, level at the
  /// start).
  /// Setup's messages (in the manual's style) for a buoy where it is not, one per buoy.
  const std::vector<int>& held_components() const { return held_; }
  /// For a failed factorisation at `component`: when it is a body's angle component, what that
  /// means (section 10's DECOMPOSITION FAILED explained); else empty.
  std::string FreeMotionNote(int component) const;
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  void HoldShip(const model::Model& m, const model::RigidBody& rb, const Body& b);

  std::vector<Body> bodies_;
  std::vector<Slave> slaves_;
  std::vector<int> slave_of_;           // NN
  std::vector<Eigen::Vector3d> theta_;  // per body: θ at the last Place
  std::vector<int> held_;
  std::vector<std::string> errors_;
};

}  // namespace seadyn::solve
