#pragma once
/// \file
/// What the ship load functions (appendixes B, F and G) need to know of a ship, and the loads
/// they give, in the ship's local axes (6.15 note 4: 1 aft, 2 starboard, 3 up).
///
/// Relative heading θ (degrees, any value; folded into [0, 360)): the angle about local axis 3
/// from local axis 1 (aft) to the direction the flow travels toward. θ = 0 is a head wind or
/// current (flowing from the bow toward the stern), θ = 90 a flow from port travelling to
/// starboard, θ = 180 a flow from astern.

namespace seadyn::physics {

/// A ship's particulars (SHIP words 3-14 and 23, in the deck's units; ρ from FLUI).
struct ShipParticulars {
  double length = 0.0;                      ///< SLT: total length L (L)
  double end_wind_area = 0.0;               ///< SAE: A_e (L²)
  double side_wind_area = 0.0;              ///< SAS: A_s (L²)
  double waterline_length = 0.0;            ///< SLWL: L_w (L)
  double beam = 0.0;                        ///< SBEAM (L)
  double draft = 0.0;                       ///< SDRFT: H (L)
  double displacement = 0.0;                ///< SDSP: ∇ (L³)
  double propeller_area = 0.0;              ///< APROP: A_p (L²)
  double propeller_coefficient = 1.0;       ///< CPROP: C_p
  double resistance_coefficient = 0.0;      ///< CR (6.15 note 5); 0: not given
  double wetted_surface_coefficient = 2.70; ///< CS: C_s
  double midship_coefficient = 0.98;        ///< CMS
  double water_depth = 0.0;                 ///< WDEPTH: h (L)
};

/// A load on a ship at its reference point, in its local axes.
struct ShipLocalLoad {
  double aft = 0.0;        ///< force along local axis 1 (F)
  double starboard = 0.0;  ///< force along local axis 2 (F)
  double yaw = 0.0;        ///< moment about local axis 3, up (F·L)
};

}  // namespace seadyn::physics
