#pragma once
/// \file
/// A ship's wind and current loads from an appendix B load table, scaled to the analysed ship
/// by appendix F's similarity rules (F-1..F-12, after NAVFAC DM-26, Harbors / Fleet moorings).
///
/// Readings (doc/readings.md, "Appendixes B and F: ship load tables"):
///  - Units: the table's forces are multiplied by FSFRW (wind) or FSFRC (current), its lengths
///    by FSLEN (areas FSLEN², the displacement FSLEN³, TDEPTH FSLEN), its velocities by FSVEL,
///    its moments by the force factor times FSLEN (SHIP words 15-18, 6.15 note 3).
///  - Axes: the table's end force is along local axis 1 (aft), its side force along 2
///    (starboard), its moment about 3 (up); headings are the relative heading θ of
///    ship_particulars.h. θ is folded into [0, 360) (360 reads a 0 entry); one below the first
///    table heading is also tried as θ + 360 (a table may end at 360).
///  - Headings: linear interpolation between neighbouring entries. When the last heading is
///    180 the table is mirrored (appendix B note 2): for θ > 180 it is read at 360 − θ, the end
///    force unchanged, the side force and the moment negated. A heading outside the table
///    (after the mirror) is the fatal "ERROR IN WIND/CURRENT LOAD TABLE ON SHIP n" of 10.1,
///    with HEADING = θ folded, LAST TABLE ENTRY = the last heading, SYMMETRY FLAG = 1 if
///    mirrored, else 0.
///  - Velocity table: of the table velocities v_j the one minimising max(v/v_j, v_j/v), i.e.
///    |ln(v²/v_j²)| (the "squares of the velocity ratios"), the first on a tie; its loads are
///    then scaled by v²/v_j².
///  - Wind (F-1..F-5): F_e = S² (V/V_T)² F_me A_e/A_te, F_s = S² (V/V_T)² F_ms A_s/A_ts,
///    M = S³ (V/V_T)² M_m (A_s/A_ts)(L/L_t), S = SCALE: the table holds model measurements,
///    the table ship's particulars (TSLT, TSAE, TSAS) are full scale. S applies to the table
///    ship itself too; S ≤ 0 (a blank field) is an error.
///  - Current (F-6..F-12; the table is full scale): h_2 = h_1 L_W2/L_W1, v_1 = v_2
///    (L_W1/L_W2)^½, the table nearest v_1 (v_t1), r = v_1²/v_t1², D = Δ_2/Δ_1 (volume
///    displacements). F'_s = f_h r D F_s1; M' = f_h r D (L_W2/L_W1) M_1;
///    F'_e = f_h r D (F_e1 − ½ρC_p A_1 v_t1² cos θ) + ½ρC_p A_2 v_2² cos θ, A_1 the table
///    ship's TSAP, A_2 the analysed ship's APROP, C_p its CPROP: the propeller drag acts along
///    the longitudinal flow component (DM-26's ½ρC_pA v² cos θ; the OCR of F-11 drops cos θ).
///  - Depth factor f_h: given (SHIP word 25, FH), or 1 when WDEPTH equals h_2 (relative
///    tolerance 1e-9). DM-26's Graph 124 (EC-2) is not reproduced: a current evaluation with
///    WDEPTH ≠ h_2 and no f_h fails.
///  - A ship equal to its table ship (ShipScaling::kTableShip) has every similarity ratio 1
///    exactly and the table ship's draft and propeller area (converted); its CPROP and WDEPTH
///    are its own.
///  - Speed 0 gives zero loads without consulting the table. Evaluation allocates nothing on
///    success (a failure writes its message), throws nothing, and never gives NaN.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "seadyn/physics/ship_particulars.h"

namespace seadyn::physics {

/// One wind or current table of the ship load data (appendix B), in the data's own units.
struct ShipForceTable {
  std::vector<double> velocities;  ///< WNDVEL / CURVEL (L T⁻¹); none: no table (NWIND, NCRNT 0)
  std::vector<double> headings;    ///< WNDHED / CURHED (degrees), increasing
  /// loads[j][i] at velocity j, heading i: aft = the end force WDCOE/CURCOE(I,1,J) (F),
  /// starboard = the side force (I,2,J) (F), yaw = the moment (I,3,J) (F·L).
  std::vector<std::vector<ShipLocalLoad>> loads;
};

/// A ship of the ship load data (appendix B) as the scaling reads it, in the data's own units.
/// The model builder fills it from deck::ShipLoadData (physics/ does not read the deck).
struct ShipLoadTableData {
  /// The table ship: TSLT, TSAE, TSAS, TSWL, TSB, TSD, TSDSP, TSAP as length, end_wind_area,
  /// side_wind_area, waterline_length, beam, draft, displacement, propeller_area (its other
  /// fields are not used).
  ShipParticulars particulars;
  double wind_scale = 0.0;  ///< SCALE: test scale factor (A means 1/A scale)
  double test_depth = 0.0;  ///< TDEPTH: test water depth (L)
  ShipForceTable wind;
  ShipForceTable current;
};

/// Whether the analysed ship is the table ship itself (6.15 note 2: LSHP = n with words 7-14
/// omitted) or a similar ship scaled from it (LSHP ≠ 0 with words 7-14 given).
enum class ShipScaling {
  kTableShip,    ///< no similarity scaling: the table ship's particulars are used
  kSimilarShip,  ///< the ShipParticulars' dimensions, scaled by appendix F
};

/// The load table conversion factors (SHIP words 15-18, 6.15 note 3): they multiply the
/// table's force, length and velocity to give deck units.
struct ShipTableFactors {
  double wind_force = 1.0;     ///< FSFRW (word 15)
  double current_force = 1.0;  ///< FSFRC (word 16)
  double length = 1.0;         ///< FSLEN (word 17)
  double velocity = 1.0;       ///< FSVEL (word 18)

  /// True when every factor is finite and positive; otherwise false with the reason in *why.
  bool IsValid(std::string* why) const;
};

/// One ship's table loads: a value, cheap to evaluate, safe to share between threads (const).
class ShipLoadTableModel {
 public:
  /// Converts `table` to deck units and fixes the similarity ratios. `ship_number` is the
  /// number the messages name (the moored ship's, SHIP input order). `water_density` ρ (deck
  /// units) enters F-11; `depth_factor` is f_h when given. Returns nullopt with the message in
  /// *why for: invalid factors, ρ ≤ 0, f_h not finite and positive, table headings outside
  /// [0, 360] or not increasing, a table with velocities but no headings (or a force array of
  /// another shape), a table velocity ≤ 0, SCALE ≤ 0, a particular that scaling divides by
  /// being ≤ 0 (a similar ship), and (with a current table) the draft not less than WDEPTH.
  /// A table with no velocities (NWIND or NCRNT 0) is absent: evaluating it fails.
  static std::optional<ShipLoadTableModel> Create(const ShipLoadTableData& table, int ship_number,
                                                  const ShipParticulars& ship, ShipScaling scaling,
                                                  const ShipTableFactors& factors,
                                                  double water_density,
                                                  std::optional<double> depth_factor,
                                                  std::string* why);

  /// The wind load for a wind of `speed` (deck units, ≥ 0) at relative heading `heading_deg`
  /// (F-1..F-5). False (out untouched, the message in *why) for a heading outside the table, no
  /// wind table, a negative or non-finite speed or a non-finite heading.
  bool Wind(double speed, double heading_deg, ShipLocalLoad* out, std::string* why) const;

  /// The current load for a current of `speed` (deck units, ≥ 0) at relative heading
  /// `heading_deg` (F-6..F-12). False as Wind, and when f_h is needed but not given.
  bool Current(double speed, double heading_deg, ShipLocalLoad* out, std::string* why) const;

  /// h_2 of F-6: the table's test depth scaled to the analysed ship (L).
  double scaled_test_depth() const { return scaled_test_depth_; }

 private:
  /// One table in deck units; entries[j * headings.size() + i] at velocity j, heading i, with
  /// aft = end force, starboard = side force, yaw = moment.
  struct Table {
    std::vector<double> velocities;
    std::vector<double> headings;
    std::vector<ShipLocalLoad> entries;
    bool mirrored = false;  ///< last heading 180 (appendix B note 2)
  };

  /// What an evaluation does after checking its flow.
  enum class Flow { kError, kZero, kTable };

  ShipLoadTableModel() = default;

  /// Converts one appendix B table to deck units and checks it (Create's rules).
  bool ConvertTable(const ShipForceTable& in, const char* kind, double force_factor,
                    double length_factor, double velocity_factor, Table* out,
                    std::string* why) const;
  /// The wind ratios of F-1..F-5 (Create's rules); `len` is FSLEN.
  bool ScaleWind(const ShipLoadTableData& table, const ShipParticulars& ship, bool similar,
                 double len, std::string* why);
  /// The current ratios of F-6..F-9, h_2, the propeller areas and f_h (Create's rules).
  bool ScaleCurrent(const ShipLoadTableData& table, const ShipParticulars& ship, bool similar,
                    double len, std::optional<double> depth_factor, std::string* why);
  /// Checks speed and heading: kZero (out zeroed) for speed 0, kTable with `*theta` folded
  /// into [0, 360), kError with the message in *why.
  Flow CheckFlow(const Table& t, const char* kind, double speed, double heading_deg, double* theta,
                 ShipLocalLoad* out, std::string* why) const;
  /// The entry interpolated at heading `theta` (folded) for velocity `j`, mirrored as note 2
  /// says. False (with the message of 10.1) when θ is outside the table.
  bool Lookup(const Table& t, const char* kind, std::size_t j, double theta, ShipLocalLoad* value,
              std::string* why) const;
  /// The index of the table velocity nearest `speed` (> 0).
  static std::size_t NearestVelocity(const Table& t, double speed);

  int ship_number_ = 0;
  Table wind_;
  Table current_;
  // Wind: S² A_e/A_te, S² A_s/A_ts, S³ (A_s/A_ts)(L/L_t).
  double wind_end_ratio_ = 1.0;
  double wind_side_ratio_ = 1.0;
  double wind_moment_ratio_ = 1.0;
  // Current: Δ_2/Δ_1, (Δ_2/Δ_1)(L_W2/L_W1), (L_W1/L_W2)^½ = v_1/v_2.
  double current_force_ratio_ = 1.0;
  double current_moment_ratio_ = 1.0;
  double current_velocity_ratio_ = 1.0;
  double scaled_test_depth_ = 0.0;  ///< h_2
  double water_depth_ = 0.0;        ///< WDEPTH
  double depth_factor_ = 1.0;       ///< f_h (when known)
  bool depth_factor_known_ = true;
  double half_rho_cp_ = 0.0;           ///< ½ρC_p
  double table_propeller_area_ = 0.0;  ///< A_1 (deck units)
  double ship_propeller_area_ = 0.0;   ///< A_2
};

/// LSHP = −1: the 0-based index of the ship of `ships` whose block coefficient
/// TSDSP/(TSWL·TSB·TSD) is nearest the analysed ship's ∇/(L_W·B·H) (the first on a tie; ships
/// without the four dimensions are passed over). −1 with the reason in *why when the analysed
/// ship lacks a dimension (≤ 0) or no ship qualifies.
int FindEquivalentShip(const std::vector<ShipLoadTableData>& ships, const ShipParticulars& ship,
                       std::string* why);

}  // namespace seadyn::physics
