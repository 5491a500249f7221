#pragma once
/// \file
/// The classical inextensible catenary, for LINE node generation (User's Manual 6.11, NCAT =
/// 1, 2, 3), TENS initial tensions (6.17) and the unstretched length pass-through of a catenary
/// element (6.6 note 4, LINE NCAT = 3).
///
/// Everything works in the vertical plane through the two end nodes: x is horizontal, from the
/// first end (NOLD) towards the second (I), y is vertical, up = against gravity. The builder
/// maps 3-D positions to (x, y) and back: with g the unit gravity direction,
///   y = −(p − p_NOLD)·g,  e_h = horizontal part of (p_I − p_NOLD), normalised,  x = (p −
///   p_NOLD)·e_h.
///
/// Curve: y(x) = y0 + a·(cosh((x − x0)/a) − 1), a = H/w, (x0, y0) the vertex. Tension
/// T(x) = H·cosh((x − x0)/a) = H + w·(y − y0) = sqrt(H² + (w·s)²), s the arc from the vertex.
///
/// Readings taken here (doc/readings.md):
///  - w (GCATW) > 0 hangs down. w < 0 (buoyant) is accepted for the free catenary and hangs
///    upward (a < 0, the mirror image); it is rejected for a line laid on the bottom.
///    w = 0, H ≤ 0, ends vertically aligned (h = 0) and coincident ends are errors (a
///    weightless line is the straight line of NCAT = 0; a vertical line has no catenary).
///  - "Uniform angle change" (note 3): the tangent angle atan(dy/dx) changes by equal steps from
///    one end of the generated stretch to the other.
///  - "Half-way between the two nodes" (6.6 note 3, 6.17 note 1): the midpoint by arc length.
///  - NCAT = 1 (sag laid flat): the bottom is the horizontal through NOLD (the manual's default
///    level); I must be above it. When the free catenary through both ends would sag below it
///    the line lies on the bottom from NOLD to the tangent point at horizontal distance d and
///    hangs from there (vertex at the tangent) to I. The "uniform spacing distance" of note 3 is
///    s = (total line length, bottom part + hanging arc) / (NUMN + 1). If d > 0.75·s a node goes
///    at the tangent; if also d > 1.5·s (and NUMN ≥ 2) NFIRST goes half-way, at d/2, and the
///    tangent node is the next one. The other generated nodes are at uniform angle change
///    strictly between the tangent point and I (also when no node is at the tangent). Bottom
///    nodes (half-way and tangent) are marked on_bottom (they get LIMCAT).
///  - NCAT = 3: the same layout, but every generated node is on the hanging part (uniform angle
///    change between the tangent and I; none at the tangent, which is on the bottom).
///  - On the bottom the tension is H (no friction).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "seadyn/physics/material_law.h"

namespace seadyn::physics {

/// One catenary curve in the vertical plane (see the file comment). A value type.
class CatenaryCurve {
 public:
  /// The catenary through (0, 0) and (h, v): h ≥ 0 horizontal distance, v rise of the second
  /// end (any sign), w weight per unit length (F/L, nonzero; < 0 buoyant), H horizontal tension
  /// (F, > 0). Vertex x0 = h/2 − a·asinh(v / (2a·sinh(h/(2a)))).
  /// On failure returns nullopt and sets `*why`, e.g. "the end nodes are vertically aligned
  /// (no horizontal separation): a catenary needs horizontal separation".
  static std::optional<CatenaryCurve> Create(double h, double v, double w,
                                             double horizontal_tension, std::string* why);
  /// The catenary with its vertex at (x_vertex, y_vertex). Same checks on w and H.
  static std::optional<CatenaryCurve> FromVertex(double x_vertex, double y_vertex, double w,
                                                 double horizontal_tension, std::string* why);

  /// a = H/w (L), negative for a buoyant line.
  double parameter() const { return a_; }
  double vertex_x() const { return x0_; }
  double vertex_y() const { return y0_; }
  double weight() const { return w_; }
  double horizontal_tension() const { return h_tension_; }

  /// (x, y(x)).
  Eigen::Vector2d Point(double x) const;
  double Height(double x) const;
  /// dy/dx = sinh((x − x0)/a).
  double Slope(double x) const;
  /// atan(dy/dx), radians in (−π/2, π/2).
  double Angle(double x) const;
  /// The x where the tangent angle is `angle` (|angle| < π/2).
  double XAtAngle(double angle) const;
  /// Signed arc length from the vertex to x: a·sinh((x − x0)/a), negative left of the vertex.
  double ArcFromVertex(double x) const;
  /// Arc length from x1 to x2 (L), negative when x2 < x1.
  double ArcLength(double x1, double x2) const;
  /// H·cosh((x − x0)/a) (F).
  double Tension(double x) const;
  /// Tension at the arc-length midpoint between x1 and x2: sqrt(H² + (w·(s1 + s2)/2)²).
  double TensionAtArcMidpoint(double x1, double x2) const;
  /// ∫ ds / (1 + ε(T(s))) from x1 to x2, ε from law.StrainAt (tension-only), by adaptive
  /// Gauss–Legendre quadrature split at the table breakpoints (relative accuracy ~1e-12).
  /// Negative when x2 < x1.
  double UnstretchedLength(double x1, double x2, const MaterialLaw& law) const;
  /// The x of `n_interior` stations strictly between x_begin and x_end at which the tangent
  /// angle steps uniformly: angle_k = θ(x_begin) + k·(θ(x_end) − θ(x_begin))/(n + 1), k = 1..n.
  /// Ordered from x_begin to x_end. Empty when n_interior ≤ 0.
  std::vector<double> UniformAngleStations(double x_begin, double x_end, int n_interior) const;

 private:
  CatenaryCurve() = default;
  double a_ = 1.0;
  double x0_ = 0.0;
  double y0_ = 0.0;
  double w_ = 1.0;
  double h_tension_ = 1.0;
};

/// LINE NCAT codes 1, 2, 3.
enum class CatenaryMode {
  kLaidOnBottom,       ///< NCAT = 1: sag laid flat on the bottom, nodes on the bottom too
  kFreeSag,            ///< NCAT = 2: unconstrained sag
  kLaidNoBottomNodes,  ///< NCAT = 3: as 1, but no generated node on the bottom
};

/// A generated node position in the plane (see the file comment), in order from NOLD to I.
struct LineStation {
  double x = 0.0;
  double y = 0.0;
  bool on_bottom = false;  ///< lies on the bottom (NCAT = 1): give it LIMCAT
};

/// The whole line from NOLD (at the origin) to I at (h, v): possibly a stretch on the bottom
/// (y = 0, 0 ≤ x ≤ tangent_x()) followed by the hanging catenary up to I.
class CatenaryLayout {
 public:
  /// NOLD at (0, 0), I at (h, v). For the laid modes v > 0 and w > 0 are required.
  /// On failure returns nullopt and sets `*why`.
  static std::optional<CatenaryLayout> Create(CatenaryMode mode, double h, double v, double w,
                                              double horizontal_tension, std::string* why);

  CatenaryMode mode() const { return mode_; }
  double span() const { return h_; }
  double rise() const { return v_; }
  /// True when part of the line lies on the bottom (laid modes only).
  bool touches_bottom() const { return tangent_x_ > 0.0; }
  /// Horizontal distance from NOLD to the tangent point d (0 when not touching).
  double tangent_x() const { return tangent_x_; }
  /// The hanging catenary (from the tangent point, or from NOLD, to I).
  const CatenaryCurve& hanging() const { return curve_; }

  /// Length along the line: bottom part plus hanging arc (L).
  double TotalLength() const;
  /// Position on the line at horizontal coordinate x (on the bottom for x ≤ tangent_x()).
  Eigen::Vector2d Point(double x) const;
  /// Tension at x (H on the bottom).
  double Tension(double x) const;
  /// Length along the line from x1 to x2 (negative when x2 < x1).
  double ArcLength(double x1, double x2) const;
  /// Tension at the midpoint by length along the line between x1 and x2 (the TENS value of an
  /// element whose nodes are at x1 and x2; H when that midpoint is on the bottom).
  double TensionAtArcMidpoint(double x1, double x2) const;
  /// Unstretched length from x1 to x2 for the material law (bottom part at tension H).
  double UnstretchedLength(double x1, double x2, const MaterialLaw& law) const;
  /// Unstretched length of the whole line, NOLD to I.
  double UnstretchedLength(const MaterialLaw& law) const;
  /// The NUMN generated node positions by the rules of note 3 (see the file comment), ordered
  /// from NOLD to I. Empty for numn ≤ 0.
  std::vector<LineStation> Stations(int numn) const;

 private:
  CatenaryLayout(CatenaryMode mode, double h, double v, double tangent_x, CatenaryCurve curve)
      : mode_(mode), h_(h), v_(v), tangent_x_(tangent_x), curve_(curve) {}
  /// Length along the line from NOLD to x.
  double LineCoordinate(double x) const;

  CatenaryMode mode_;
  double h_;
  double v_;
  double tangent_x_;
  CatenaryCurve curve_;
};

}  // namespace seadyn::physics
