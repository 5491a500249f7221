#pragma once
/// \file
/// The two element forms of SEADYN (User's Manual section 3, 6.6): the straight element
/// (KOMP = 0 tension-only, KOMP = 1 compression) and the bottom-limited catenary element
/// (KOMP = −1, 6.6 note 4). Each gives its end forces, its tension and a 3×3 tangent stiffness.
///
/// Conventions (doc/architecture.md): an element exerts f1 on its node 1 and f2 on its
/// node 2 (forces ON the nodes). The structure's residual is R = loads + Σ element end forces,
/// the tangent K = −dR/dx. For a two-node element whose end forces depend only on
/// d = x2 − x1 and with f1 = −f2, K_e = [k −k; −k k], k = −∂f2/∂x2.
/// Units: the deck's own (F force, L length). No allocation, no exceptions, never a NaN: a
/// degenerate input is reported by a flag or a status, with finite (zero) outputs.

#include <Eigen/Core>
#include <string>

#include "seadyn/physics/material_law.h"

namespace seadyn::physics {

// ---------------------------------------------------------------------------------------------
// Straight element

/// Response of a straight element (also the common part of the catenary response).
struct LineResponse {
  double length = 0.0;   ///< l = |x2 − x1| (L); the stretched arc length for a catenary
  double strain = 0.0;   ///< engineering strain (l − l0)/l0; 0 when l0 ≤ 0 (degenerate)
  double tension = 0.0;  ///< T (F); negative in compression (KOMP = 1); top tension of a catenary
  /// dT/dl = law.Stiffness(ε)/l0 (F/L): the axial stiffness (0 when slack or degenerate).
  double axial_stiffness = 0.0;
  /// Tension-only element carrying no tension (l ≤ l0, or a table giving T ≤ 0): T = 0 and
  /// k = 0. Not a failure: the element is restored as soon as it is stretched.
  bool slack = false;
  /// No response could be formed: coincident nodes (l ≤ kCoincidentFraction·l0), l0 ≤ 0 (e.g.
  /// an element reserved for payout with no length yet) or a non-finite input. Then f1 = f2 = 0
  /// and direction = 0. With coincident nodes and l0 > 0 the strain (−1), the law's tension
  /// (0 for tension-only, which is also slack) and axial_stiffness are reported, k = 0 for a
  /// tension-only element and the finite isotropic k = axial_stiffness·I (the axial stiffness
  /// in every direction, the direction being unknown) for a compression element. With l0 ≤ 0
  /// or a non-finite input everything is zero. The solver decides whether this is an error.
  bool degenerate = false;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< n = (x2 − x1)/l (zero if degenerate)
  Eigen::Vector3d f1 = Eigen::Vector3d::Zero();         ///< force on node 1 (F): +T n
  Eigen::Vector3d f2 = Eigen::Vector3d::Zero();         ///< force on node 2 (F): −T n
  /// k = −∂f2/∂x2 = (dT/dl)·n nᵀ + (T/l)(I − n nᵀ) (F/L), symmetric. K_e = [k −k; −k k].
  Eigen::Matrix3d k = Eigen::Matrix3d::Zero();
};

/// Nodes closer than this fraction of the unstretched length count as coincident.
inline constexpr double kCoincidentFraction = 1e-12;

/// The straight element between x1 and x2 (L) with unstretched length `unstretched_length`
/// (L, > 0) and tension–strain law `law`; `compression` is kTensionOnly for KOMP = 0 and
/// kSupported for KOMP = 1. Strain ε = (l − l0)/l0, T = law.Tension(ε, compression).
/// Never fails: see LineResponse::slack and LineResponse::degenerate. Where the law's tangent
/// is infinite (power law b < 1 exactly at ε = 0 with compression) the secant over ε = 1e-9
/// stands in for it.
/// `with_stiffness` false (a residual that needs no tangent): k and axial_stiffness are left
/// zero and the law's stiffness is not evaluated; everything else is as with true.
LineResponse StraightElement(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                             double unstretched_length, const MaterialLaw& law,
                             Compression compression, bool with_stiffness = true);

// ---------------------------------------------------------------------------------------------
// Catenary element (KOMP = −1)
//
// Readings of 6.6 note 4 taken here (doc/readings.md):
//  - The lower of the two nodes (by height along `up`) is the bottom-limited one: the seabed is
//    the horizontal plane through it, rigid and frictionless. The other node is the top.
//  - The elastic catenary (Irvine; as in MoorDyn's catenary routine): s is the unstretched arc
//    coordinate, the line weighs w per unit unstretched length (its weight in its own medium,
//    computed by the caller), the strain at tension T is ε(T) = law.StrainAt(T) (tension-only),
//    one local strain per point of the line (not one uniform tension per element). Linear laws
//    (power law b = 1, or tables: ε(T) is then piecewise linear) are integrated in closed form;
//    the power law with b ≠ 1 by Gauss–Legendre quadrature (relative accuracy ~1e-14).
//  - Unknowns: the horizontal tension H and the vertical tension V at the top. With
//    V_A = max(V − w·l0, 0) the vertical tension at the bottom node, the suspended length is
//    L_s = (V − V_A)/w and the length L_B = l0 − L_s lies on the seabed (stretched at T = H).
//    Regimes: kSuspended (V_A > 0; also covers the taut line stretched beyond its chord),
//    kOnBottom (part on the seabed, touchdown between the nodes), kVertical (the nodes are
//    vertically aligned and the line hangs straight and clear of the bottom: H = 0, lateral
//    stiffness its pendulum limit), kSlack (the line is long enough to hang straight down from
//    the top node to the seabed with the rest lying slack on the bottom: H = 0, the bottom
//    node carries nothing; this is the limit of kOnBottom as H → 0 and covers a horizontal
//    distance shorter than the slack length, including 0).
//  - Forces: on the top node f_top = −H e_h − V up (e_h the unit horizontal direction from the
//    bottom node to the top node); on the bottom node f_bottom = +H e_h + V_A up. The part on
//    the seabed rests on it, so the nodes carry only the suspended weight:
//        f1 + f2 = −w·L_s·up.
//    The element therefore carries its own weight: the solver must NOT lump the weight of a
//    catenary element at its nodes (nor its buoyancy: w is the weight in the element's medium).
//  - Stiffness: k = −∂f_top/∂x_top, from the inverse of the 2×2 flexibility ∂(X, Z)/∂(H, V)
//    in the vertical plane plus the out-of-plane term (H/X)(P_h − e_h e_hᵀ), P_h = I − up upᵀ;
//    symmetric. The end forces depend only on d = x_top − x_bottom, so the exact element
//    Jacobian is K_e = −∂(f1, f2)/∂(x1, x2) = [k −k; −k k] + the rows of the bottom node
//    changed by −w·up·∇L_sᵀ (nonzero only while part of the line lies on the seabed, kOnBottom
//    and kSlack, and only in the bottom node's vertical row: V_A stays 0 there). The symmetric
//    form
//    [k −k; −k k] is exact whenever the bottom node's vertical component is fixed or limited
//    (the bottom-limited condition of the note) and is what a symmetric solver should assemble;
//    `element_jacobian` holds the exact matrix for tests and nonsymmetric uses.
//  - Not supported (status): w ≤ 0 (a buoyant or weightless line has no bottom-limited
//    catenary: model it with straight elements), both nodes at the same height ("the present
//    algorithm fails when the top node of a catenary element is on the bottom"), a table law
//    with a flat segment at positive tension (ε(T) would jump), `up` not a unit vector.

/// Outcome of a catenary element evaluation. Everything but kSolved leaves the forces and the
/// stiffness zero (finite), with CatenaryMessage() to report.
enum class CatenaryStatus {
  kSolved,         ///< converged; the response is valid
  kTopOnBottom,    ///< both nodes at the same height (|Z| ≤ 1e-12·max(l0, X)): top on the bottom
  kNotHeavy,       ///< w ≤ 0: the catenary element needs a heavy line
  kInvalidInput,   ///< l0 ≤ 0, a non-finite input, `up` not unit, or an unsuitable law
  kNoConvergence,  ///< the catenary equations did not converge in max_iterations
};

/// Which shape the line takes (see the readings above). Meaningful when kSolved.
enum class CatenaryRegime { kSuspended, kOnBottom, kVertical, kSlack };

/// Controls of the catenary iteration. Plain struct (Ceres style).
struct CatenaryOptions {
  /// Convergence: both end-point offset errors ≤ relative_tolerance·max(l0, chord).
  double relative_tolerance = 1e-13;
  int max_iterations = 100;
  /// Warm start (e.g. the previous solution of this element): H and V at the top (F), both
  /// > 0 to be used. It is taken only when it fits the geometry better than the built-in
  /// estimate (Peyrot–Goulois for a slack line, the straight elastic chord for a taut one), and
  /// if Newton's method fails from it the estimate is tried as well. Only the 2-D regimes
  /// (kSuspended, kOnBottom) iterate; kSlack and kVertical are solved directly.
  double start_horizontal_tension = 0.0;
  double start_vertical_tension = 0.0;

  /// False (with `*why` set when non-null) for a non-positive tolerance or iteration count.
  bool IsValid(std::string* why) const;
};

/// Response of a catenary element. The LineResponse part: `length` the stretched total length
/// (suspended plus bottom), `strain` = length/l0 − 1 (mean strain), `tension` the top tension,
/// `axial_stiffness` 0, `slack` true in the kSlack regime, `degenerate` true unless kSolved,
/// `direction` unit chord x2 − x1, f1/f2 on nodes 1/2, `k` = −∂f_top/∂x_top (see above).
struct CatenaryResponse {
  CatenaryStatus status = CatenaryStatus::kInvalidInput;
  CatenaryRegime regime = CatenaryRegime::kSuspended;
  LineResponse line;
  int top_node = 1;  ///< 0 when node 1 is the top node, 1 when node 2 is (the higher one)
  double horizontal_tension = 0.0;       ///< H (F)
  double top_vertical_tension = 0.0;     ///< V at the top (F), upward pull needed to hold it
  double bottom_vertical_tension = 0.0;  ///< V_A at the bottom node (F), ≥ 0
  double top_tension = 0.0;              ///< sqrt(H² + V²) (F)
  double bottom_tension = 0.0;           ///< tension at the bottom node sqrt(H² + V_A²) (F)
  double suspended_length = 0.0;         ///< L_s, unstretched (L)
  double bottom_length = 0.0;            ///< L_B = l0 − L_s on the seabed, unstretched (L)
  double horizontal_distance = 0.0;      ///< X between the nodes (L)
  double vertical_distance = 0.0;        ///< Z, height of the top above the bottom node (L)
  /// Exact −∂(f1, f2)/∂(x1, x2) (rows/cols: node 1 xyz, node 2 xyz); see the readings.
  Eigen::Matrix<double, 6, 6> element_jacobian = Eigen::Matrix<double, 6, 6>::Zero();
  int iterations = 0;  ///< Newton iterations used
};

/// The catenary element between x1 and x2 (L): unstretched length l0 (L, > 0), weight per
/// unit unstretched length `weight_per_length` in the element's medium (F/L, > 0), strain law
/// `law` (used tension-only), `up` the unit vector against gravity (model.flags.gravity.up()).
/// Never throws or returns NaN; see CatenaryStatus.
CatenaryResponse CatenaryElement(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                                 double unstretched_length, double weight_per_length,
                                 const MaterialLaw& law, const Eigen::Vector3d& up,
                                 const CatenaryOptions& options = CatenaryOptions());

/// The message for a status, in the manual's section 10 style, for element number `element`
/// (deck number), e.g. "CATENARY ELEMENT 12 FAILED: THE TOP NODE IS ON THE BOTTOM". Empty for
/// kSolved.
std::string CatenaryMessage(CatenaryStatus status, int element);

}  // namespace seadyn::physics
