// Tests of the appendix B ship load tables with appendix F's similarity scaling.
//
// Tolerances: a scaled load is a product of about ten rounded factors, so its rounding error is
// some 1e-15 relative; 1e-12 relative (or 1e-12 of the interpolated entries' size, where the
// interpolated value crosses zero) is far above that and far below any formula slip.

#include "seadyn/physics/ship_load_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace seadyn::physics {
namespace {

constexpr double kRel = 1e-12;
constexpr double kDegree = 3.14159265358979323846 / 180.0;

/// Entries with distinct values, sign changes and a zero crossing: velocity j, heading i.
double End(std::size_t j, std::size_t i) { return (j + 1.0) * (50.0 - 13.0 * i); }
double Side(std::size_t j, std::size_t i) { return (j + 1.0) * (3.0 + 11.0 * i); }
double Moment(std::size_t j, std::size_t i) { return (j + 1.0) * (1000.0 - 170.0 * i); }

/// A table of the entries above times `size`.
ShipForceTable Table(const std::vector<double>& velocities, const std::vector<double>& headings,
                     double size) {
  ShipForceTable t;
  t.velocities = velocities;
  t.headings = headings;
  t.loads.resize(velocities.size());
  for (std::size_t j = 0; j < velocities.size(); ++j) {
    for (std::size_t i = 0; i < headings.size(); ++i) {
      t.loads[j].push_back({size * End(j, i), size * Side(j, i), size * Moment(j, i)});
    }
  }
  return t;
}

/// A table ship: wind at 10 and 20 over 0..360 (not mirrored), current at 1, 2, 3 over 0..180
/// (mirrored), full-scale wind data (SCALE 1), test depth 40.
ShipLoadTableData Tanker() {
  ShipLoadTableData s;
  s.particulars.length = 300.0;
  s.particulars.end_wind_area = 2000.0;
  s.particulars.side_wind_area = 9000.0;
  s.particulars.waterline_length = 290.0;
  s.particulars.beam = 50.0;
  s.particulars.draft = 12.0;
  s.particulars.displacement = 150000.0;
  s.particulars.propeller_area = 40.0;
  s.wind_scale = 1.0;
  s.wind = Table({10.0, 20.0}, {0.0, 30.0, 90.0, 150.0, 200.0, 300.0, 360.0}, 1.0);
  s.test_depth = 40.0;
  s.current = Table({1.0, 2.0, 3.0}, {0.0, 60.0, 120.0, 180.0}, 1000.0);
  return s;
}

/// The analysed ship when it is the table ship: only CPROP and WDEPTH are its own.
ShipParticulars TankerItself() {
  ShipParticulars p;
  p.propeller_coefficient = 1.0;
  p.water_depth = 40.0;
  return p;
}

std::optional<ShipLoadTableModel> Make(const ShipLoadTableData& t, const ShipParticulars& p,
                                       ShipScaling scaling, const ShipTableFactors& f = {},
                                       double rho = 1.99, std::optional<double> fh = std::nullopt) {
  std::string why;
  std::optional<ShipLoadTableModel> m =
      ShipLoadTableModel::Create(t, 3, p, scaling, f, rho, fh, &why);
  if (!m) ADD_FAILURE() << why;
  return m;
}

/// Create's message (and that it failed).
std::string CreateError(const ShipLoadTableData& t, const ShipParticulars& p, ShipScaling scaling,
                        const ShipTableFactors& f = {}, double rho = 1.99,
                        std::optional<double> fh = std::nullopt) {
  std::string why;
  EXPECT_FALSE(ShipLoadTableModel::Create(t, 3, p, scaling, f, rho, fh, &why));
  return why;
}

ShipLocalLoad Wind(const ShipLoadTableModel& m, double v, double heading) {
  ShipLocalLoad out;
  std::string why;
  EXPECT_TRUE(m.Wind(v, heading, &out, &why)) << why;
  return out;
}

ShipLocalLoad Current(const ShipLoadTableModel& m, double v, double heading) {
  ShipLocalLoad out;
  std::string why;
  EXPECT_TRUE(m.Current(v, heading, &out, &why)) << why;
  return out;
}

void ExpectLoad(const ShipLocalLoad& got, double aft, double starboard, double yaw,
                double tolerance_scale = 0.0) {
  const auto tol = [&](double want) { return kRel * std::max(std::fabs(want), tolerance_scale); };
  EXPECT_NEAR(got.aft, aft, tol(aft));
  EXPECT_NEAR(got.starboard, starboard, tol(starboard));
  EXPECT_NEAR(got.yaw, yaw, tol(yaw));
}

TEST(ShipLoadTableTest, TableShipReproducesEntriesAndInterpolatesLinearly) {
  const ShipLoadTableData t = Tanker();
  const auto m = Make(t, TankerItself(), ShipScaling::kTableShip);
  ASSERT_TRUE(m);
  for (std::size_t j = 0; j < 2; ++j) {
    const std::vector<double>& h = t.wind.headings;
    for (std::size_t i = 0; i + 1 < h.size(); ++i) {  // 360 folds to 0 (below)
      const ShipLocalLoad w = Wind(*m, t.wind.velocities[j], h[i]);
      EXPECT_EQ(w.aft, End(j, i));
      EXPECT_EQ(w.starboard, Side(j, i));
      EXPECT_EQ(w.yaw, Moment(j, i));
      // A third of the way to the next heading.
      const double s = 1.0 / 3.0;
      const ShipLocalLoad b = Wind(*m, t.wind.velocities[j], h[i] + s * (h[i + 1] - h[i]));
      ExpectLoad(b, (1 - s) * End(j, i) + s * End(j, i + 1),
                 (1 - s) * Side(j, i) + s * Side(j, i + 1),
                 (1 - s) * Moment(j, i) + s * Moment(j, i + 1),
                 std::fabs(End(j, i)) + std::fabs(End(j, i + 1)));
    }
  }
  for (std::size_t j = 0; j < 3; ++j) {
    const std::vector<double>& h = t.current.headings;
    for (std::size_t i = 0; i < h.size(); ++i) {
      const ShipLocalLoad c = Current(*m, t.current.velocities[j], h[i]);
      EXPECT_EQ(c.aft, 1000.0 * End(j, i));  // the propeller terms cancel exactly
      EXPECT_EQ(c.starboard, 1000.0 * Side(j, i));
      EXPECT_EQ(c.yaw, 1000.0 * Moment(j, i));
      if (i + 1 == h.size()) continue;
      const ShipLocalLoad mid = Current(*m, t.current.velocities[j], h[i] + 15.0);  // 1/4
      ExpectLoad(mid, 1000.0 * (0.75 * End(j, i) + 0.25 * End(j, i + 1)),
                 1000.0 * (0.75 * Side(j, i) + 0.25 * Side(j, i + 1)),
                 1000.0 * (0.75 * Moment(j, i) + 0.25 * Moment(j, i + 1)),
                 1000.0 * (std::fabs(End(j, i)) + std::fabs(End(j, i + 1))));
    }
  }
  // 360 folds to 0, the first entry (not the 360 entry); -30 folds to 330, halfway from 300.
  EXPECT_EQ(Wind(*m, 10.0, 360.0).aft, End(0, 0));
  ExpectLoad(Wind(*m, 10.0, -30.0), 0.5 * End(0, 5) + 0.5 * End(0, 6),
             0.5 * Side(0, 5) + 0.5 * Side(0, 6), 0.5 * Moment(0, 5) + 0.5 * Moment(0, 6));
}

TEST(ShipLoadTableTest, ConversionFactorsGiveDeckUnits) {
  const ShipLoadTableData t = Tanker();
  ShipTableFactors f;
  f.wind_force = 2.0;
  f.current_force = 3.0;
  f.length = 0.5;
  f.velocity = 4.0;
  ShipParticulars p = TankerItself();
  p.water_depth = 20.0;  // TDEPTH 40 x FSLEN
  const auto m = Make(t, p, ShipScaling::kTableShip, f);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->scaled_test_depth(), 20.0);
  ExpectLoad(Wind(*m, 4.0 * 20.0, 90.0), 2.0 * End(1, 2), 2.0 * Side(1, 2),
             2.0 * 0.5 * Moment(1, 2));
  ExpectLoad(Current(*m, 4.0 * 3.0, 60.0), 3000.0 * End(2, 1), 3000.0 * Side(2, 1),
             3000.0 * 0.5 * Moment(2, 1));
}

TEST(ShipLoadTableTest, LastHeading180MirrorsTheTable) {
  ShipLoadTableData t = Tanker();
  t.wind = Table({10.0}, {0.0, 45.0, 90.0, 135.0, 180.0}, 1.0);
  const auto m = Make(t, TankerItself(), ShipScaling::kTableShip);
  ASSERT_TRUE(m);
  for (std::size_t i = 1; i < 4; ++i) {  // 315, 270, 225
    const ShipLocalLoad w = Wind(*m, 10.0, 360.0 - 45.0 * i);
    EXPECT_EQ(w.aft, End(0, i));
    EXPECT_EQ(w.starboard, -Side(0, i));
    EXPECT_EQ(w.yaw, -Moment(0, i));
  }
  // 300 = 360 - 60, a third of the way from 45 to 90; -60 and 660 fold to 300.
  for (double heading : {300.0, -60.0, 660.0}) {
    ExpectLoad(Wind(*m, 10.0, heading), (2 * End(0, 1) + End(0, 2)) / 3,
               -(2 * Side(0, 1) + Side(0, 2)) / 3, -(2 * Moment(0, 1) + Moment(0, 2)) / 3);
  }
  const ShipLocalLoad astern = Wind(*m, 10.0, 540.0);  // 180
  EXPECT_EQ(astern.aft, End(0, 4));
  EXPECT_EQ(astern.starboard, Side(0, 4));
  // The current table of Tanker() is mirrored too: 240 is 120 with side and moment negated.
  const ShipLocalLoad c = Current(*m, 2.0, 240.0);
  EXPECT_EQ(c.aft, 1000.0 * End(1, 2));
  EXPECT_EQ(c.starboard, -1000.0 * Side(1, 2));
  EXPECT_EQ(c.yaw, -1000.0 * Moment(1, 2));
}

/// A similar ship in SI units scaled from Tanker() (feet, knots, pounds in the table).
struct SiShip {
  ShipTableFactors factors;
  ShipParticulars ship;
  SiShip() {
    factors.wind_force = 4.448;
    factors.current_force = 4.448;
    factors.length = 0.3048;
    factors.velocity = 0.5144;
    ship.length = 80.0;
    ship.end_wind_area = 150.0;
    ship.side_wind_area = 700.0;
    ship.waterline_length = 100.0;
    ship.beam = 15.0;
    ship.draft = 6.0;
    ship.displacement = 20000.0;
    ship.propeller_area = 8.0;
    ship.propeller_coefficient = 1.1;
    ship.water_depth = 25.0;
  }
};

TEST(ShipLoadTableTest, SimilarShipWindFollowsF1ToF5) {
  ShipLoadTableData t = Tanker();
  t.wind_scale = 50.0;
  const SiShip si;
  const auto m = Make(t, si.ship, ShipScaling::kSimilarShip, si.factors);
  ASSERT_TRUE(m);
  // V = 15 m/s; the table velocities are 5.144 and 10.288 m/s: the second is nearer.
  const double v = 15.0;
  const double vt = 20.0 * 0.5144;
  const double s = (100.0 - 90.0) / (150.0 - 90.0);  // heading 100, between 90 and 150
  const double fme = ((1 - s) * End(1, 2) + s * End(1, 3)) * 4.448;
  const double fms = ((1 - s) * Side(1, 2) + s * Side(1, 3)) * 4.448;
  const double mm = ((1 - s) * Moment(1, 2) + s * Moment(1, 3)) * 4.448 * 0.3048;
  const double ate = 2000.0 * 0.3048 * 0.3048;
  const double ats = 9000.0 * 0.3048 * 0.3048;
  const double lt = 300.0 * 0.3048;
  const double cf = 50.0 * 50.0 / (vt * vt);                        // F-4
  const double cm = 50.0 * 50.0 * 50.0 / (vt * vt);                 // F-5
  const double fe = cf * v * v * fme * (150.0 / ate);               // F-2
  const double fs = cf * v * v * fms * (700.0 / ats);               // F-1
  const double mw = cm * v * v * mm * (700.0 / ats) * (80.0 / lt);  // F-3
  ExpectLoad(Wind(*m, v, 100.0), fe, fs, mw);
}

TEST(ShipLoadTableTest, SimilarShipCurrentFollowsF6ToF12WithDepthFactorAndPropeller) {
  const ShipLoadTableData t = Tanker();
  const SiShip si;
  const double rho = 1025.0;
  const double fh = 0.85;
  const auto m = Make(t, si.ship, ShipScaling::kSimilarShip, si.factors, rho, fh);
  ASSERT_TRUE(m);
  const double lw1 = 290.0 * 0.3048;
  const double lw2 = 100.0;
  EXPECT_NEAR(m->scaled_test_depth(), 40.0 * 0.3048 * lw2 / lw1, kRel * 40.0);  // F-6
  const double d = 20000.0 / (150000.0 * 0.3048 * 0.3048 * 0.3048);             // Δ_2/Δ_1
  const double a1 = 40.0 * 0.3048 * 0.3048;
  const double a2 = 8.0;
  const double cp = 1.1;
  const double v2 = 1.2;
  const double v1 = v2 * std::sqrt(lw1 / lw2);  // F-7: 1.128; nearest table 2 kn = 1.0288
  const double vt1 = 2.0 * 0.5144;
  const double r = v1 * v1 / (vt1 * vt1);
  struct Case {
    double heading;
    double table_heading;  // where the (mirrored) table is read
    double sign;           // of side force and moment
  };
  for (const Case& k : {Case{30.0, 30.0, 1.0}, Case{250.0, 110.0, -1.0}}) {
    SCOPED_TRACE(k.heading);
    // The table's headings are 0, 60, 120, 180.
    const std::size_t i = static_cast<std::size_t>(k.table_heading / 60.0);
    const double s = (k.table_heading - 60.0 * i) / 60.0;
    const double fe1 = 1000.0 * ((1 - s) * End(1, i) + s * End(1, i + 1)) * 4.448;
    const double fs1 = 1000.0 * ((1 - s) * Side(1, i) + s * Side(1, i + 1)) * 4.448;
    const double m1 = 1000.0 * ((1 - s) * Moment(1, i) + s * Moment(1, i + 1)) * 4.448 * 0.3048;
    const double cos_theta = std::cos(k.heading * kDegree);
    const double fs2 = k.sign * fs1 * d;              // F-8
    const double m2 = k.sign * m1 * d * (lw2 / lw1);  // F-9
    const double fs = fh * r * fs2;                   // F-10
    const double fe = fh * d * r * (fe1 - 0.5 * rho * cp * a1 * vt1 * vt1 * cos_theta) +
                      0.5 * rho * cp * a2 * v2 * v2 * cos_theta;  // F-11 with cos θ
    const double mo = fh * r * m2;                                // F-12
    ExpectLoad(Current(*m, v2, k.heading), fe, fs, mo);
  }
}

TEST(ShipLoadTableTest, PropellerDragActsAlongTheLongitudinalFlow) {
  ShipLoadTableData t = Tanker();
  t.particulars.propeller_area = 0.0;
  t.current = Table({2.0}, {0.0, 90.0, 180.0}, 0.0);  // no hull loads
  ShipParticulars p;  // the table ship's dimensions, with a propeller
  p.length = 300.0;
  p.waterline_length = 290.0;
  p.draft = 12.0;
  p.displacement = 150000.0;
  p.propeller_area = 10.0;
  p.water_depth = 40.0;
  const auto m = Make(t, p, ShipScaling::kSimilarShip, {}, 1000.0);
  ASSERT_TRUE(m);
  // ½ ρ C_p A v² cos θ = ½ 1000 · 1 · 10 · 4 cos θ.
  ExpectLoad(Current(*m, 2.0, 0.0), 20000.0, 0.0, 0.0);
  ExpectLoad(Current(*m, 2.0, 60.0), 10000.0, 0.0, 0.0);
  ExpectLoad(Current(*m, 2.0, 90.0), 0.0, 0.0, 0.0);
  ExpectLoad(Current(*m, 2.0, 180.0), -20000.0, 0.0, 0.0);
  ExpectLoad(Current(*m, 2.0, 240.0), -10000.0, 0.0, 0.0);
}

TEST(ShipLoadTableTest, NearestVelocityComparesSquaredRatios) {
  ShipLoadTableData t = Tanker();
  t.wind = Table({10.0, 40.0}, {0.0, 180.0}, 1.0);  // End(0, 0) = 50, End(1, 0) = 100
  t.current = Table({10.0, 40.0}, {0.0, 180.0}, 1.0);
  t.particulars.propeller_area = 0.0;
  const auto m = Make(t, TankerItself(), ShipScaling::kTableShip);
  ASSERT_TRUE(m);
  // The boundary is the geometric mean 20, not the arithmetic 25.
  EXPECT_NEAR(Wind(*m, 19.0, 0.0).aft, 1.9 * 1.9 * 50.0, kRel * 200.0);
  EXPECT_NEAR(Wind(*m, 21.0, 0.0).aft, 21.0 * 21.0 / 1600.0 * 100.0, kRel * 50.0);
  EXPECT_EQ(Wind(*m, 20.0, 0.0).aft, 4.0 * 50.0);  // a tie: the first table
  EXPECT_EQ(Wind(*m, 5.0, 0.0).aft, 0.25 * 50.0);
  EXPECT_EQ(Wind(*m, 100.0, 0.0).aft, 6.25 * 100.0);
  // Current: the choice is made on v_1 of F-7. A ship 4 times as long on the water line has
  // v_1 = v_2/2: v_2 = 38 gives v_1 = 19, the 10 table (38 alone would choose 40).
  ShipParticulars p;
  p.length = 300.0;
  p.waterline_length = 4.0 * 290.0;
  p.draft = 12.0;
  p.displacement = 150000.0;
  p.water_depth = 160.0;  // h_2 = 40 x 4
  const auto longer = Make(t, p, ShipScaling::kSimilarShip);
  ASSERT_TRUE(longer);
  const ShipLocalLoad c = Current(*longer, 38.0, 0.0);
  EXPECT_NEAR(c.aft, 1.9 * 1.9 * End(0, 0), kRel * 200.0);
  EXPECT_NEAR(c.yaw, 1.9 * 1.9 * 4.0 * Moment(0, 0), kRel * 20000.0);  // F-9's L_W2/L_W1
}

TEST(ShipLoadTableTest, HeadingOutsideTheTableIsTheManualsError) {
  ShipLoadTableData t = Tanker();
  t.wind = Table({10.0}, {30.0, 90.0, 150.0}, 1.0);
  t.current = Table({2.0}, {30.0, 90.0, 180.0}, 1.0);
  const auto m = Make(t, TankerItself(), ShipScaling::kTableShip);
  ASSERT_TRUE(m);
  ShipLocalLoad out{7.0, 8.0, 9.0};
  std::string why;
  EXPECT_FALSE(m->Wind(10.0, 160.0, &out, &why));
  EXPECT_EQ(why,
            "ERROR IN WIND LOAD TABLE ON SHIP 3: HEADING = 160, LAST TABLE ENTRY = 150, SYMMETRY "
            "FLAG = 0 (the table covers headings 30 to 150 degrees)");
  EXPECT_FALSE(m->Wind(10.0, -340.0, &out, &why));  // 20
  EXPECT_EQ(why,
            "ERROR IN WIND LOAD TABLE ON SHIP 3: HEADING = 20, LAST TABLE ENTRY = 150, SYMMETRY "
            "FLAG = 0 (the table covers headings 30 to 150 degrees)");
  EXPECT_FALSE(m->Current(2.0, 337.5, &out, &why));  // mirrored: 22.5 < 30
  EXPECT_EQ(why,
            "ERROR IN CURRENT LOAD TABLE ON SHIP 3: HEADING = 337.5, LAST TABLE ENTRY = 180, "
            "SYMMETRY FLAG = 1 (the table covers headings 30 to 330 degrees, mirrored about 180 "
            "by appendix B note 2)");
  EXPECT_EQ(out.aft, 7.0);  // untouched
  EXPECT_EQ(out.yaw, 9.0);
  EXPECT_EQ(Current(*m, 2.0, 330.0).starboard, -Side(0, 0));  // the mirror of 30
}

TEST(ShipLoadTableTest, DepthFactorIsNeededWhenTheSiteDepthDiffers) {
  const ShipLoadTableData t = Tanker();
  const SiShip si;  // WDEPTH 25; h_2 = 40 x 0.3048 x 100/88.392 = 13.79...
  const auto m = Make(t, si.ship, ShipScaling::kSimilarShip, si.factors);
  ASSERT_TRUE(m);
  ShipLocalLoad out;
  std::string why;
  EXPECT_FALSE(m->Current(1.0, 0.0, &out, &why));
  EXPECT_EQ(why,
            "DEPTH CORRECTION ERROR ON SHIP 3 -- NO DEPTH FACTOR: the water depth WDEPTH = 25 "
            "differs from the test depth scaled by F-6, h2 = 13.79310345, and the depth "
            "correction curve of NAVFAC DM-26 (Harbors / Fleet moorings), Graph 124 (EC-2), is "
            "not reproduced: give the depth factor f_h as SHIP word 25 (FH)");
  EXPECT_TRUE(m->Current(0.0, 0.0, &out, &why));  // no flow, no table
  EXPECT_EQ(out.aft, 0.0);
  Wind(*m, 10.0, 0.0);  // the wind needs no depth
  // WDEPTH = h_2 (to 1e-9) means f_h = 1; f_h given scales the side force (F-10).
  ShipParticulars at_h2 = si.ship;
  at_h2.water_depth = m->scaled_test_depth() * (1.0 + 1e-11);
  const auto same = Make(t, at_h2, ShipScaling::kSimilarShip, si.factors);
  const auto half = Make(t, si.ship, ShipScaling::kSimilarShip, si.factors, 1.99, 0.5);
  ASSERT_TRUE(same && half);
  const double fs = Current(*same, 1.0, 90.0).starboard;
  EXPECT_NEAR(Current(*half, 1.0, 90.0).starboard, 0.5 * fs, kRel * std::fabs(fs));
  EXPECT_EQ(CreateError(t, si.ship, ShipScaling::kSimilarShip, si.factors, 1.99, 0.0),
            "the depth factor FH (SHIP word 25) is 0; it must be positive");
}

TEST(ShipLoadTableTest, DraftNotLessThanWaterDepthIsAnError) {
  ShipLoadTableData t = Tanker();
  ShipParticulars p = TankerItself();
  p.water_depth = 12.0;  // the table ship's draft
  EXPECT_EQ(CreateError(t, p, ShipScaling::kTableShip),
            "DEPTH CORRECTION ERROR -- SHIP DRAFT EXCEEDS WATER DEPTH: ship 3's draft 12 is not "
            "less than the water depth WDEPTH = 12");
  SiShip si;
  si.ship.water_depth = 5.0;  // draft 6
  EXPECT_EQ(CreateError(t, si.ship, ShipScaling::kSimilarShip, si.factors),
            "DEPTH CORRECTION ERROR -- SHIP DRAFT EXCEEDS WATER DEPTH: ship 3's draft 6 is not "
            "less than the water depth WDEPTH = 5");
  t.current = ShipForceTable{};  // no current table: the depth is not used (6.15 note 6)
  EXPECT_TRUE(Make(t, p, ShipScaling::kTableShip));
}

TEST(ShipLoadTableTest, HeadingsMustIncreaseWithin0To360) {
  ShipLoadTableData t = Tanker();
  t.wind = Table({10.0}, {0.0, 90.0, 90.0, 180.0}, 1.0);
  EXPECT_EQ(CreateError(t, TankerItself(), ShipScaling::kTableShip),
            "ERROR IN WIND LOAD TABLE ON SHIP 3: the headings do not increase: heading 3 = 90 "
            "follows heading 2 = 90 (appendix B note 1 lists them from the smallest to the "
            "largest)");
  t = Tanker();
  t.current = Table({1.0}, {0.0, 100.0, 50.0}, 1.0);
  EXPECT_EQ(CreateError(t, TankerItself(), ShipScaling::kTableShip),
            "ERROR IN CURRENT LOAD TABLE ON SHIP 3: the headings do not increase: heading 3 = 50 "
            "follows heading 2 = 100 (appendix B note 1 lists them from the smallest to the "
            "largest)");
  t.current = Table({1.0}, {0.0, 400.0}, 1.0);
  EXPECT_EQ(CreateError(t, TankerItself(), ShipScaling::kTableShip),
            "ERROR IN CURRENT LOAD TABLE ON SHIP 3: heading 2 = 400 is outside 0 to 360 degrees "
            "(appendix B note 1)");
  t.current = Table({1.0, 0.0}, {0.0, 180.0}, 1.0);
  EXPECT_EQ(CreateError(t, TankerItself(), ShipScaling::kTableShip),
            "ERROR IN CURRENT LOAD TABLE ON SHIP 3: velocity 2 = 0 is not positive (the loads "
            "scale by the square of the velocity ratio)");
  t.current = Table({1.0}, {}, 1.0);
  EXPECT_EQ(CreateError(t, TankerItself(), ShipScaling::kTableShip),
            "ERROR IN CURRENT LOAD TABLE ON SHIP 3: the table has velocities but no headings");
}

TEST(ShipLoadTableTest, ScaleIsTheModelScaleAndMustBePositive) {
  ShipLoadTableData t = Tanker();
  t.wind_scale = 50.0;  // model measurements: the table ship itself gets S² and S³
  const auto m = Make(t, TankerItself(), ShipScaling::kTableShip);
  ASSERT_TRUE(m);
  ExpectLoad(Wind(*m, 20.0, 30.0), 2500.0 * End(1, 1), 2500.0 * Side(1, 1),
             125000.0 * Moment(1, 1));
  t.wind_scale = 0.0;  // a blank field
  EXPECT_EQ(CreateError(t, TankerItself(), ShipScaling::kTableShip),
            "ERROR IN WIND LOAD TABLE ON SHIP 3: SCALE = 0: the test scale factor must be "
            "positive (F-4, F-5; 1 for full-scale data)");
  t.wind = ShipForceTable{};  // NWIND = 0: SCALE is not used; a wind then has no table
  const auto no_wind = Make(t, TankerItself(), ShipScaling::kTableShip);
  ASSERT_TRUE(no_wind);
  ShipLocalLoad out;
  std::string why;
  EXPECT_FALSE(no_wind->Wind(5.0, 0.0, &out, &why));
  EXPECT_EQ(why,
            "ERROR IN WIND LOAD TABLE ON SHIP 3: the ship load data give no wind table "
            "(NWIND = 0)");
  EXPECT_TRUE(no_wind->Wind(0.0, 0.0, &out, &why));
}

TEST(ShipLoadTableTest, SimilarShipNeedsTheDivisors) {
  ShipLoadTableData t = Tanker();
  t.particulars.end_wind_area = 0.0;
  const SiShip si;
  EXPECT_EQ(CreateError(t, si.ship, ShipScaling::kSimilarShip, si.factors),
            "ERROR IN WIND LOAD TABLE ON SHIP 3: the similarity scaling (F-2) divides by the "
            "table ship's TSAE (end projected wind area), which is 0");
  EXPECT_TRUE(Make(t, TankerItself(), ShipScaling::kTableShip));  // no ratio: no division
  t = Tanker();
  ShipParticulars p = si.ship;
  p.waterline_length = 0.0;
  EXPECT_EQ(CreateError(t, p, ShipScaling::kSimilarShip, si.factors),
            "ERROR IN CURRENT LOAD TABLE ON SHIP 3: the similarity scaling (F-7) divides by the "
            "ship's water line length SLWL (SHIP word 10), which is 0");
}

TEST(ShipLoadTableTest, FlowAndFactorChecks) {
  const auto m = Make(Tanker(), TankerItself(), ShipScaling::kTableShip);
  ASSERT_TRUE(m);
  ShipLocalLoad out{1.0, 1.0, 1.0};
  std::string why;
  EXPECT_TRUE(m->Current(0.0, 999.0, &out, &why));  // speed 0: zero loads
  EXPECT_EQ(out.aft, 0.0);
  EXPECT_EQ(out.starboard, 0.0);
  EXPECT_EQ(out.yaw, 0.0);
  EXPECT_FALSE(m->Wind(-1.0, 0.0, &out, &why));
  EXPECT_EQ(why,
            "ERROR IN WIND LOAD TABLE ON SHIP 3: the speed -1 and heading 0 must be finite "
            "and the speed 0 or more");
  EXPECT_FALSE(m->Current(1.0, std::numeric_limits<double>::quiet_NaN(), &out, &why));
  ShipTableFactors f;
  f.velocity = 0.0;
  EXPECT_EQ(CreateError(Tanker(), TankerItself(), ShipScaling::kTableShip, f),
            "the load table conversion factor FSVEL (SHIP word 18) is 0; it must be positive");
  EXPECT_EQ(CreateError(Tanker(), TankerItself(), ShipScaling::kTableShip, {}, 0.0),
            "the water density 0 is not positive");
}

/// A file ship of block coefficient cb (L_W 10, B 10, H 20).
ShipLoadTableData Block(double cb) {
  ShipLoadTableData s;
  s.particulars.waterline_length = 10.0;
  s.particulars.beam = 10.0;
  s.particulars.draft = 20.0;
  s.particulars.displacement = cb * 2000.0;
  return s;
}

TEST(ShipLoadTableTest, EquivalentShipHasTheNearestBlockCoefficient) {
  ShipLoadTableData no_beam = Block(0.62);
  no_beam.particulars.beam = 0.0;  // passed over
  const std::vector<ShipLoadTableData> ships = {no_beam, Block(0.5), Block(0.6), Block(0.6),
                                                Block(0.8)};
  ShipParticulars p;
  p.waterline_length = 20.0;
  p.beam = 5.0;
  p.draft = 10.0;
  std::string why;
  p.displacement = 0.62 * 1000.0;
  EXPECT_EQ(FindEquivalentShip(ships, p, &why), 2);  // 0.6, the first of two
  p.displacement = 0.52 * 1000.0;
  EXPECT_EQ(FindEquivalentShip(ships, p, &why), 1);
  p.displacement = 0.95 * 1000.0;
  EXPECT_EQ(FindEquivalentShip(ships, p, &why), 4);
  EXPECT_EQ(FindEquivalentShip({no_beam}, p, &why), -1);
  EXPECT_EQ(why,
            "the search for an equivalent ship (LSHP = -1) found no ship on the load file with a "
            "block coefficient (TSWL, TSB, TSD and TSDSP all positive)");
  p.beam = 0.0;
  EXPECT_EQ(FindEquivalentShip(ships, p, &why), -1);
  EXPECT_EQ(why,
            "the search for an equivalent ship (LSHP = -1) needs the ship's water line length, "
            "beam, draft and volume displacement (SHIP words 10-13) for its block coefficient");
}

}  // namespace
}  // namespace seadyn::physics
