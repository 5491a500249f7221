#pragma once
/// \file
/// The built-in wind and current loads on a ship (appendix G, SHIP LSHP = 0), in the ship's
/// local axes at its reference point (physics/ship_particulars.h gives the axes and the
/// relative heading θ). The readings (doc/readings.md, "Appendix G"):
///  - G-2 (α) and G-3 (X_CP/L) are polynomials for 0 ≤ θ ≤ 180; a flow from the other side,
///    θ' = 360 − θ, mirrors them: α(θ) = 360 − α(θ'), X_CP(θ) = X_CP(θ'). G-2's fit misses
///    α(0) = 0 by 0.07° and α(180) = 180 by 0.23°: the line through the misses is taken off, so
///    that the mirrored wind load is continuous at 0° and 180°.
///  - The wind force F of G-1 acts at angle α (measured as θ is): F cos α aft, F sin α to
///    starboard, through the centre of pressure X_CP aft of the bow; G-5 to G-7 give the current
///    forces F_s to starboard and F_e aft, through L_CP forward of midships.
///  - The moments G-4 and G-8 are the lateral force times its arm forward of midships (positive
///    turning the bow to starboard); about local axis 3 (up) the yaw moment is their negative.
///  - G-12 as printed jumps at θ = 180; its first branch is read L[L̄90 + 0.00226(90° − θ)]
///    (continuous, forward of midships for a flow from the bow), its second as printed.
///  - C_R = CR + C_f (6.15 note 5: "C_f is always calculated", so the given CR is C_r + ΔC_f);
///    C_f from G-10 with the Reynolds number of the longitudinal flow over the ship length L.
///  - S_w = C_s √(∇ L_w) (G-11, the OCR lost the root).
///  - The residuary coefficient table (Altman's Figure 38) and the block coefficients that
///    interpolate L̄90 are not in the manual: CR and L̄90 are inputs (SHIP words 4 and 24).
/// No allocation; any finite input gives finite loads (speed 0 gives zero loads).

#include "seadyn/physics/ship_particulars.h"

namespace seadyn::physics {

/// G-2 (with its end correction): the heading α (degrees) of the resultant wind force.
double WindForceHeading(double heading_deg);
/// G-3: X_CP/L, the wind's centre of pressure aft of the forward perpendicular over L.
double WindPressureCentre(double heading_deg);
/// G-12 (read as above): L_CP/L, the current's centre of pressure forward of midships over L,
/// for the beam-flow ratio l90 (L̄90).
double CurrentPressureCentre(double heading_deg, double l90);
/// G-10: the frictional resistance coefficient C_f at Reynolds number `re`.
double FrictionCoefficient(double re);

/// G-1 to G-4: the wind load at wind speed `speed` and relative heading θ; `air_density` ρ_a
/// (F T²/L⁴). Needs L, A_s and A_e.
ShipLocalLoad BuiltinWindLoad(const ShipParticulars& ship, double air_density, double speed,
                              double heading_deg);

/// The water's properties and the beam-flow ratio the current load needs.
struct BuiltinCurrentData {
  double water_density = 0.0;  ///< ρ_w (F T²/L⁴)
  double viscosity = 0.0;      ///< kinematic viscosity ν (L²/T), for G-10's Reynolds number
  double l90 = 0.0;            ///< L̄90 (SHIP word 24)
};

/// G-5 to G-12: the current load at speed `speed` and relative heading θ. Needs L, L_w, H,
/// ∇ and the depth h > H (the caller checks them; a depth at or below the draft gives F_s of
/// the deep-water formula's pole, so it is refused at setup).
ShipLocalLoad BuiltinCurrentLoad(const ShipParticulars& ship, const BuiltinCurrentData& data,
                                 double speed, double heading_deg);

/// θ folded into [0, 360).
double FoldHeading(double heading_deg);

}  // namespace seadyn::physics
