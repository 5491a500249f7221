#pragma once
/// \file
/// The resolved properties of one fluid (FLUI, section 6.8), as the drag and buoyancy laws use
/// them, and the circle area they share.

namespace seadyn::physics {

/// The properties of one fluid, resolved.
struct FluidState {
  int index = -1;                ///< 0-based fluid index; -1 = no fluid (none defined)
  double specific_weight = 0.0;  ///< gamma (F/L^3)
  double density = 0.0;          ///< rho = gamma / g (F T^2 / L^4)
  double viscosity = 0.0;        ///< kinematic viscosity nu (L^2/T)

  bool valid() const { return index >= 0; }
};

/// Area pi d^2 / 4 of a diameter d.
inline double CircleArea(double diameter) {
  return 3.14159265358979323846 * diameter * diameter / 4.0;
}

}  // namespace seadyn::physics
