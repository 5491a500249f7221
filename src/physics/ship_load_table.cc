// Appendix B ship load tables with appendix F's similarity scaling (see ship_load_table.h).

#include "seadyn/physics/ship_load_table.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "seadyn/common/format.h"

namespace seadyn::physics {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;
/// WDEPTH equals h_2 when they agree to this relative tolerance (f_h = 1 then).
constexpr double kDepthTolerance = 1e-9;

std::string Real(double v) { return common::FormatGNoNegativeZero(v, 10); }
std::string Num(std::size_t n) { return std::to_string(n); }

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }
bool NonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

void Set(std::string* why, std::string text) {
  if (why != nullptr) *why = std::move(text);
}

/// "ERROR IN WIND LOAD TABLE ON SHIP n".
std::string TableHeader(const char* kind, int ship_number) {
  return std::string("ERROR IN ") + kind + " LOAD TABLE ON SHIP " + std::to_string(ship_number);
}

/// θ (degrees) folded into [0, 360).
double Fold(double degrees) {
  double t = std::fmod(degrees, 360.0);
  if (t < 0.0) t += 360.0;
  return t >= 360.0 ? 0.0 : t;
}

/// cos θ for θ in [0, 360) degrees: exactly 0 at 90 and 270, exactly ±1 at 0 and 180.
double CosDegrees(double theta) {
  const double t = theta > 180.0 ? 360.0 - theta : theta;  // cos is even about 180
  if (t <= 45.0) return std::cos(t * kDegree);
  if (t <= 135.0) return std::sin((90.0 - t) * kDegree);
  return -std::cos((180.0 - t) * kDegree);
}

/// A particular the similarity scaling divides by (the table ship's, deck units): > 0.
bool CheckDivisor(const char* kind, int ship_number, double value, const char* name,
                  const char* what, const char* equation, std::string* why) {
  if (Positive(value)) return true;
  Set(why, TableHeader(kind, ship_number) + ": the similarity scaling (" + equation +
               ") divides by the table ship's " + name + " (" + what + "), which is " +
               Real(value));
  return false;
}

/// A particular of the analysed ship that the scaling multiplies by: finite and ≥ 0.
bool CheckFactor(const char* kind, int ship_number, double value, const char* name, int word,
                 std::string* why) {
  if (NonNegative(value)) return true;
  Set(why, TableHeader(kind, ship_number) + ": the ship's " + name + " (SHIP word " +
               std::to_string(word) + ") is " + Real(value) + "; it must be 0 or more");
  return false;
}

/// ∇/(L_W·B·H), or −1 when a dimension is not positive.
double BlockCoefficient(double displacement, double waterline_length, double beam, double draft) {
  if (!Positive(displacement) || !Positive(waterline_length) || !Positive(beam) ||
      !Positive(draft)) {
    return -1.0;
  }
  return displacement / (waterline_length * beam * draft);
}

}  // namespace

bool ShipTableFactors::IsValid(std::string* why) const {
  const struct {
    double value;
    const char* name;
    int word;
  } factors[] = {{wind_force, "FSFRW", 15},
                 {current_force, "FSFRC", 16},
                 {length, "FSLEN", 17},
                 {velocity, "FSVEL", 18}};
  for (const auto& f : factors) {
    if (!Positive(f.value)) {
      Set(why, std::string("the load table conversion factor ") + f.name + " (SHIP word " +
                   std::to_string(f.word) + ") is " + Real(f.value) + "; it must be positive");
      return false;
    }
  }
  return true;
}

bool ShipLoadTableModel::ConvertTable(const ShipForceTable& in, const char* kind,
                                      double force_factor, double length_factor,
                                      double velocity_factor, Table* out, std::string* why) const {
  const std::string header = TableHeader(kind, ship_number_);
  *out = Table{};
  if (in.velocities.empty()) return true;  // absent: evaluating it fails
  const std::size_t nv = in.velocities.size();
  const std::size_t nh = in.headings.size();
  if (nh == 0) {
    Set(why, header + ": the table has velocities but no headings");
    return false;
  }
  bool shape = in.loads.size() == nv;
  for (std::size_t j = 0; shape && j < nv; ++j) shape = in.loads[j].size() == nh;
  if (!shape) {
    Set(why, header + ": the force array does not hold " + Num(nh) + " headings for each of " +
                 Num(nv) + " velocities");
    return false;
  }
  for (std::size_t i = 0; i < nh; ++i) {
    const double h = in.headings[i];
    if (!(h >= 0.0 && h <= 360.0)) {
      Set(why, header + ": heading " + Num(i + 1) + " = " + Real(h) +
                   " is outside 0 to 360 degrees (appendix B note 1)");
      return false;
    }
    if (i > 0 && !(h > in.headings[i - 1])) {
      Set(why, header + ": the headings do not increase: heading " + Num(i + 1) + " = " + Real(h) +
                   " follows heading " + Num(i) + " = " + Real(in.headings[i - 1]) +
                   " (appendix B note 1 lists them from the smallest to the largest)");
      return false;
    }
  }
  for (std::size_t j = 0; j < nv; ++j) {
    if (!Positive(in.velocities[j])) {
      Set(why, header + ": velocity " + Num(j + 1) + " = " + Real(in.velocities[j]) +
                   " is not positive (the loads scale by the square of the velocity ratio)");
      return false;
    }
  }
  out->headings = in.headings;
  out->mirrored = in.headings.back() == 180.0;
  out->velocities.reserve(nv);
  for (double v : in.velocities) out->velocities.push_back(v * velocity_factor);
  out->entries.reserve(nv * nh);
  const double moment_factor = force_factor * length_factor;
  for (const std::vector<ShipLocalLoad>& row : in.loads) {
    for (const ShipLocalLoad& c : row) {
      out->entries.push_back(
          {c.aft * force_factor, c.starboard * force_factor, c.yaw * moment_factor});
    }
  }
  return true;
}

bool ShipLoadTableModel::ScaleWind(const ShipLoadTableData& table, const ShipParticulars& ship,
                                   bool similar, double len, std::string* why) {
  if (wind_.velocities.empty()) return true;
  const int n = ship_number_;
  const double s = table.wind_scale;
  if (!Positive(s)) {
    Set(why, TableHeader("WIND", n) + ": SCALE = " + Real(s) +
                 ": the test scale factor must be positive (F-4, F-5; 1 for full-scale data)");
    return false;
  }
  wind_end_ratio_ = wind_side_ratio_ = s * s;  // F-4
  wind_moment_ratio_ = s * s * s;              // F-5
  if (!similar) return true;
  const double ate = table.particulars.end_wind_area * len * len;
  const double ats = table.particulars.side_wind_area * len * len;
  const double lt = table.particulars.length * len;
  if (!CheckDivisor("WIND", n, ate, "TSAE", "end projected wind area", "F-2", why) ||
      !CheckDivisor("WIND", n, ats, "TSAS", "side projected wind area", "F-1", why) ||
      !CheckDivisor("WIND", n, lt, "TSLT", "total length", "F-3", why) ||
      !CheckFactor("WIND", n, ship.length, "SLT", 7, why) ||
      !CheckFactor("WIND", n, ship.end_wind_area, "SAE", 8, why) ||
      !CheckFactor("WIND", n, ship.side_wind_area, "SAS", 9, why)) {
    return false;
  }
  wind_end_ratio_ *= ship.end_wind_area / ate;                             // F-2
  wind_side_ratio_ *= ship.side_wind_area / ats;                           // F-1
  wind_moment_ratio_ *= (ship.side_wind_area / ats) * (ship.length / lt);  // F-3
  return true;
}

bool ShipLoadTableModel::ScaleCurrent(const ShipLoadTableData& table, const ShipParticulars& ship,
                                      bool similar, double len, std::optional<double> depth_factor,
                                      std::string* why) {
  const int n = ship_number_;
  scaled_test_depth_ = table.test_depth * len;
  table_propeller_area_ = table.particulars.propeller_area * len * len;
  ship_propeller_area_ = table_propeller_area_;
  if (current_.velocities.empty()) return true;
  const double draft = similar ? ship.draft : table.particulars.draft * len;
  if (!(draft < ship.water_depth)) {
    Set(why, "DEPTH CORRECTION ERROR -- SHIP DRAFT EXCEEDS WATER DEPTH: ship " + std::to_string(n) +
                 "'s draft " + Real(draft) +
                 " is not less than the water depth WDEPTH = " + Real(ship.water_depth));
    return false;
  }
  if (similar) {
    const double lw1 = table.particulars.waterline_length * len;
    const double d1 = table.particulars.displacement * len * len * len;
    if (!CheckDivisor("CURRENT", n, lw1, "TSWL", "water line length", "F-6, F-7", why) ||
        !CheckDivisor("CURRENT", n, d1, "TSDSP", "volume displacement", "F-8", why) ||
        !CheckFactor("CURRENT", n, ship.displacement, "SDSP", 13, why) ||
        !CheckFactor("CURRENT", n, ship.propeller_area, "APROP", 14, why)) {
      return false;
    }
    if (!Positive(ship.waterline_length)) {
      Set(why, TableHeader("CURRENT", n) +
                   ": the similarity scaling (F-7) divides by the ship's water line length SLWL "
                   "(SHIP word 10), which is " +
                   Real(ship.waterline_length));
      return false;
    }
    const double lw_ratio = ship.waterline_length / lw1;               // L_W2/L_W1
    current_force_ratio_ = ship.displacement / d1;                     // F-8
    current_moment_ratio_ = current_force_ratio_ * lw_ratio;           // F-9
    current_velocity_ratio_ = std::sqrt(lw1 / ship.waterline_length);  // F-7
    scaled_test_depth_ *= lw_ratio;                                    // F-6
    ship_propeller_area_ = ship.propeller_area;
  }
  if (depth_factor) {
    depth_factor_ = *depth_factor;
  } else {
    const double h2 = scaled_test_depth_;
    const double h = ship.water_depth;
    depth_factor_known_ =
        std::fabs(h - h2) <= kDepthTolerance * std::max(std::fabs(h), std::fabs(h2));
  }
  return true;
}

std::optional<ShipLoadTableModel> ShipLoadTableModel::Create(
    const ShipLoadTableData& table, int ship_number, const ShipParticulars& ship,
    ShipScaling scaling, const ShipTableFactors& factors, double water_density,
    std::optional<double> depth_factor, std::string* why) {
  if (!factors.IsValid(why)) return std::nullopt;
  if (!Positive(water_density)) {
    Set(why, "the water density " + Real(water_density) + " is not positive");
    return std::nullopt;
  }
  if (depth_factor && !Positive(*depth_factor)) {
    Set(why,
        "the depth factor FH (SHIP word 25) is " + Real(*depth_factor) + "; it must be positive");
    return std::nullopt;
  }
  if (!NonNegative(ship.propeller_coefficient)) {
    Set(why, "the propeller resistance coefficient CPROP (SHIP word 3) is " +
                 Real(ship.propeller_coefficient) + "; it must be 0 or more");
    return std::nullopt;
  }
  ShipLoadTableModel m;
  m.ship_number_ = ship_number;
  const double len = factors.length;
  if (!m.ConvertTable(table.wind, "WIND", factors.wind_force, len, factors.velocity, &m.wind_,
                      why) ||
      !m.ConvertTable(table.current, "CURRENT", factors.current_force, len, factors.velocity,
                      &m.current_, why)) {
    return std::nullopt;
  }
  const bool similar = scaling == ShipScaling::kSimilarShip;
  m.water_depth_ = ship.water_depth;
  m.half_rho_cp_ = 0.5 * water_density * ship.propeller_coefficient;
  if (!m.ScaleWind(table, ship, similar, len, why) ||
      !m.ScaleCurrent(table, ship, similar, len, depth_factor, why)) {
    return std::nullopt;
  }
  return m;
}

ShipLoadTableModel::Flow ShipLoadTableModel::CheckFlow(const Table& t, const char* kind,
                                                       double speed, double heading_deg,
                                                       double* theta, ShipLocalLoad* out,
                                                       std::string* why) const {
  if (!NonNegative(speed) || !std::isfinite(heading_deg)) {
    Set(why, TableHeader(kind, ship_number_) + ": the speed " + Real(speed) + " and heading " +
                 Real(heading_deg) + " must be finite and the speed 0 or more");
    return Flow::kError;
  }
  if (speed == 0.0) {
    *out = ShipLocalLoad{};
    return Flow::kZero;
  }
  if (t.velocities.empty()) {
    Set(why, TableHeader(kind, ship_number_) + ": the ship load data give no " +
                 (kind[0] == 'W' ? "wind table (NWIND = 0)" : "current table (NCRNT = 0)"));
    return Flow::kError;
  }
  *theta = Fold(heading_deg);
  return Flow::kTable;
}

bool ShipLoadTableModel::Lookup(const Table& t, const char* kind, std::size_t j, double theta,
                                ShipLocalLoad* value, std::string* why) const {
  const std::vector<double>& h = t.headings;
  const double first = h.front();
  const double last = h.back();
  double at = theta;
  double sign = 1.0;
  if (t.mirrored && at > 180.0) {  // appendix B note 2
    at = 360.0 - at;
    sign = -1.0;
  }
  if (at < first && at + 360.0 <= last) at += 360.0;
  if (at < first || at > last) {
    const double covered = t.mirrored ? 360.0 - first : last;
    Set(why, TableHeader(kind, ship_number_) + ": HEADING = " + Real(theta) +
                 ", LAST TABLE ENTRY = " + Real(last) +
                 ", SYMMETRY FLAG = " + (t.mirrored ? "1" : "0") + " (the table covers headings " +
                 Real(first) + " to " + Real(covered) +
                 (t.mirrored ? " degrees, mirrored about 180 by appendix B note 2)" : " degrees)"));
    return false;
  }
  const std::size_t nh = h.size();
  const ShipLocalLoad* row = t.entries.data() + j * nh;
  // The first heading above `at` (at ≥ first, so k ≥ 1); an entry's own heading gives the
  // entry exactly.
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(h.begin(), h.end(), at) - h.begin());
  const std::size_t i = k - 1;
  ShipLocalLoad v = row[i];
  if (i + 1 < nh) {
    const double s = (at - h[i]) / (h[i + 1] - h[i]);
    const ShipLocalLoad& b = row[i + 1];
    v.aft += s * (b.aft - v.aft);
    v.starboard += s * (b.starboard - v.starboard);
    v.yaw += s * (b.yaw - v.yaw);
  }
  *value = {v.aft, sign * v.starboard, sign * v.yaw};
  return true;
}

std::size_t ShipLoadTableModel::NearestVelocity(const Table& t, double speed) {
  std::size_t best = 0;
  double best_ratio = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < t.velocities.size(); ++j) {
    const double vj = t.velocities[j];
    const double ratio = speed >= vj ? speed / vj : vj / speed;  // ≥ 1; its square is compared
    if (ratio < best_ratio) {
      best_ratio = ratio;
      best = j;
    }
  }
  return best;
}

bool ShipLoadTableModel::Wind(double speed, double heading_deg, ShipLocalLoad* out,
                              std::string* why) const {
  double theta = 0.0;
  const Flow flow = CheckFlow(wind_, "WIND", speed, heading_deg, &theta, out, why);
  if (flow != Flow::kTable) return flow == Flow::kZero;
  const std::size_t j = NearestVelocity(wind_, speed);
  ShipLocalLoad m;
  if (!Lookup(wind_, "WIND", j, theta, &m, why)) return false;
  const double q = speed / wind_.velocities[j];
  const double r = q * q;  // V²/V_T² (F-4, F-5)
  const ShipLocalLoad load{r * wind_end_ratio_ * m.aft, r * wind_side_ratio_ * m.starboard,
                           r * wind_moment_ratio_ * m.yaw};
  if (!std::isfinite(load.aft) || !std::isfinite(load.starboard) || !std::isfinite(load.yaw)) {
    Set(why, TableHeader("WIND", ship_number_) + ": the load at speed " + Real(speed) +
                 " is not finite");
    return false;
  }
  *out = load;
  return true;
}

bool ShipLoadTableModel::Current(double speed, double heading_deg, ShipLocalLoad* out,
                                 std::string* why) const {
  double theta = 0.0;
  const Flow flow = CheckFlow(current_, "CURRENT", speed, heading_deg, &theta, out, why);
  if (flow != Flow::kTable) return flow == Flow::kZero;
  if (!depth_factor_known_) {
    Set(why, "DEPTH CORRECTION ERROR ON SHIP " + std::to_string(ship_number_) +
                 " -- NO DEPTH FACTOR: the water depth WDEPTH = " + Real(water_depth_) +
                 " differs from the test depth scaled by F-6, h2 = " + Real(scaled_test_depth_) +
                 ", and the depth correction curve of NAVFAC DM-26 (Harbors / Fleet moorings), "
                 "Graph 124 (EC-2), is not reproduced: give the depth factor f_h as SHIP word "
                 "25 (FH)");
    return false;
  }
  const double v1 = speed * current_velocity_ratio_;  // F-7
  const std::size_t j = NearestVelocity(current_, v1);
  ShipLocalLoad c;
  if (!Lookup(current_, "CURRENT", j, theta, &c, why)) return false;
  const double q = v1 / current_.velocities[j];
  const double kr = depth_factor_ * (q * q);   // f_h v_1²/v_t1² (F-10..F-12)
  const double k = kr * current_force_ratio_;  // times Δ_2/Δ_1 (F-8)
  // F-11 with cos θ, rearranged with k v_t1² = f_h (Δ_2/Δ_1) v_1²: the table ship's propeller
  // drag removed, the analysed ship's added (they cancel exactly for the table ship at f_h = 1).
  const double propeller = half_rho_cp_ * CosDegrees(theta) *
                           (ship_propeller_area_ * speed * speed -
                            depth_factor_ * current_force_ratio_ * table_propeller_area_ * v1 * v1);
  const ShipLocalLoad load{k * c.aft + propeller, k * c.starboard,
                           kr * current_moment_ratio_ * c.yaw};  // F-11, F-10, F-12 (F-9)
  if (!std::isfinite(load.aft) || !std::isfinite(load.starboard) || !std::isfinite(load.yaw)) {
    Set(why, TableHeader("CURRENT", ship_number_) + ": the load at speed " + Real(speed) +
                 " is not finite");
    return false;
  }
  *out = load;
  return true;
}

int FindEquivalentShip(const std::vector<ShipLoadTableData>& ships, const ShipParticulars& ship,
                       std::string* why) {
  const double cb =
      BlockCoefficient(ship.displacement, ship.waterline_length, ship.beam, ship.draft);
  if (cb < 0.0) {
    Set(why,
        "the search for an equivalent ship (LSHP = -1) needs the ship's water line length, beam, "
        "draft and volume displacement (SHIP words 10-13) for its block coefficient");
    return -1;
  }
  int best = -1;
  double best_gap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ships.size(); ++i) {
    const ShipParticulars& s = ships[i].particulars;
    const double cbi = BlockCoefficient(s.displacement, s.waterline_length, s.beam, s.draft);
    if (cbi < 0.0) continue;
    const double gap = std::fabs(cbi - cb);
    if (gap < best_gap) {
      best_gap = gap;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) {
    Set(why,
        "the search for an equivalent ship (LSHP = -1) found no ship on the load file with a "
        "block coefficient (TSWL, TSB, TSD and TSDSP all positive)");
  }
  return best;
}

}  // namespace seadyn::physics
