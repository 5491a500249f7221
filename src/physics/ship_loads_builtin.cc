// The built-in ship loads of appendix G (see ship_loads_builtin.h for the readings).

#include "seadyn/physics/ship_loads_builtin.h"

#include <cmath>

namespace seadyn::physics {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

/// Σ c_k t^k by Horner's rule.
template <int N>
double Polynomial(const double (&c)[N], double t) {
  double v = 0.0;
  for (int k = N - 1; k >= 0; --k) v = v * t + c[k];
  return v;
}

// G-2 and G-3 as printed (θ in degrees).
constexpr double kAlpha[] = {0.0715608,  7.954381,   -0.3254561, 0.0073131,
                             -9.3966e-5, 6.85008e-7, -2.6323e-9, 4.1453e-12};
constexpr double kPressureCentre[] = {0.2004112,  0.0048641,   -4.52442e-5,
                                      5.45736e-7, -3.78789e-9, 1.02881e-11};

constexpr double kWindConstant = 0.6;             // G-1's K
constexpr double kLateralCurrent = 0.215;         // G-6
constexpr double kPressureCentreSlope = 0.00226;  // G-12, per degree

}  // namespace

double FoldHeading(double heading_deg) {
  double t = std::fmod(heading_deg, 360.0);
  if (t < 0.0) t += 360.0;
  return t >= 360.0 ? 0.0 : t;
}

double WindForceHeading(double heading_deg) {
  // G-2's fit gives α(0) = 0.07° and α(180) = 180.23°; the line through those misses is taken
  // off, so that the mirrored α is continuous at 0° and 180° (a flow along the ship's axis
  // pushes it along the axis). The change is at most 0.23°.
  const auto alpha = [](double t) {
    const double miss0 = Polynomial(kAlpha, 0.0);
    const double miss180 = Polynomial(kAlpha, 180.0) - 180.0;
    return Polynomial(kAlpha, t) - miss0 - (miss180 - miss0) * t / 180.0;
  };
  const double t = FoldHeading(heading_deg);
  if (t <= 180.0) return alpha(t);
  return 360.0 - alpha(360.0 - t);
}

double WindPressureCentre(double heading_deg) {
  const double t = FoldHeading(heading_deg);
  return Polynomial(kPressureCentre, t <= 180.0 ? t : 360.0 - t);
}

double CurrentPressureCentre(double heading_deg, double l90) {
  const double t = FoldHeading(heading_deg);
  return t <= 180.0 ? l90 + kPressureCentreSlope * (90.0 - t)
                    : l90 + kPressureCentreSlope * (t - 270.0);
}

double FrictionCoefficient(double re) {
  if (!(re >= 5e5)) return 0.002;
  const double lg = std::log10(re);
  return 0.456 / std::pow(lg, 2.58) - 1700.0 / re;
}

ShipLocalLoad BuiltinWindLoad(const ShipParticulars& ship, double air_density, double speed,
                              double heading_deg) {
  const double theta = FoldHeading(heading_deg) * kDegree;
  const double alpha = WindForceHeading(heading_deg) * kDegree;
  const double s = std::sin(theta);
  const double c = std::cos(theta);
  const double area = ship.side_wind_area * s * s + ship.end_wind_area * c * c;
  const double f = kWindConstant * air_density * speed * speed * area * std::cos(alpha - theta);
  ShipLocalLoad out;
  out.aft = f * std::cos(alpha);
  out.starboard = f * std::sin(alpha);
  // G-4: the lateral force at X_CP aft of the bow, (L/2 − X_CP) forward of midships.
  const double arm = ship.length * (0.5 - WindPressureCentre(heading_deg));
  out.yaw = -out.starboard * arm;
  return out;
}

ShipLocalLoad BuiltinCurrentLoad(const ShipParticulars& ship, const BuiltinCurrentData& data,
                                 double speed, double heading_deg) {
  const double theta = FoldHeading(heading_deg) * kDegree;
  const double s = std::sin(theta);
  const double c = std::cos(theta);
  const double v2 = speed * speed;
  const double depth_ratio = ship.water_depth / ship.draft;
  const double lateral_deep =
      kLateralCurrent * data.water_density * v2 * ship.waterline_length * ship.draft * s;
  const double lateral = lateral_deep * (1.0 + 10.0 / (depth_ratio * depth_ratio - 1.0));
  const double re = data.viscosity > 0.0 ? std::abs(speed * c) * ship.length / data.viscosity : 0.0;
  const double cr = ship.resistance_coefficient + FrictionCoefficient(re);
  const double wetted =
      ship.wetted_surface_coefficient * std::sqrt(ship.displacement * ship.waterline_length);
  const double end = 0.5 * data.water_density * v2 *
                     (wetted * cr + ship.propeller_area * ship.propeller_coefficient) * c;
  ShipLocalLoad out;
  out.aft = end;
  out.starboard = lateral;
  out.yaw = -lateral * ship.length * CurrentPressureCentre(heading_deg, data.l90);
  return out;
}

}  // namespace seadyn::physics
