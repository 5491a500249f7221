// Tests of the CHEK subanalysis (include/seadyn/analysis/check.h) and the component inventory
// (include/seadyn/analysis/inventory.h): every anchor type, the buoys and every line type
// against hand computations from appendix D, the anchor lifted off the bottom, and every
// section 10.2 message with its exact text. States come from decks read with deck::ReadDeck,
// built with model::BuildModel and solved with solve::SolveStatic.

#include "seadyn/analysis/check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../sao_shims.h"
#include "seadyn/analysis/inventory.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/reader.h"
#include "seadyn/model/builder.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::analysis {
namespace {

struct Case {
  deck::Diagnostics diags{"t.sdn"};
  deck::Deck deck;
  std::optional<model::BuildResult> built;

  const model::Model& model() const { return built->model; }
  const deck::Sao& sao(int i) const { return deck.problems[0].saos[static_cast<std::size_t>(i)]; }
  int sao_count() const { return static_cast<int>(deck.problems[0].saos.size()); }
};

std::unique_ptr<Case> Load(const std::string& text, bool expect_clean = true) {
  auto c = std::make_unique<Case>();
  c->deck = deck::ReadDeck(text, &c->diags);
  if (c->deck.problems.empty()) {
    ADD_FAILURE() << "no problem read:\n" << c->diags.FormatAll();
    return c;
  }
  if (expect_clean) {
    EXPECT_FALSE(c->diags.has_errors()) << c->diags.FormatAll();
  }
  c->built = model::BuildModel(c->deck.problems[0].definition, &c->diags);
  if (!c->built) ADD_FAILURE() << "build failed:\n" << c->diags.FormatAll();
  return c;
}

/// Runs the static SAOs before SAO `chek` from the initial state and returns the state.
model::State StateBefore(const Case& c, int chek) {
  model::State state = c.built->state;
  for (int i = 0; i < chek; ++i) {
    solve::StaticContext ctx;
    const solve::StaticResult r = solve::SolveStatic(c.model(), c.sao(i), ctx, state);
    EXPECT_FALSE(r.summary.failed()) << "SAO " << i;
    for (const std::string& m : r.summary.messages) ADD_FAILURE() << m;
    state = r.state;
  }
  return state;
}

/// The CHEK result of the case's last SAO (a CHEK), the static SAOs before it solved.
CheckResult RunLast(const Case& c, CheckContext ctx = CheckContext()) {
  const int last = c.sao_count() - 1;
  EXPECT_EQ(c.sao(last).type, deck::SaoType::kChek);
  return RunChecks(c.model(), c.sao(last), ctx, StateBefore(c, last));
}

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& m : v) s += m + "\n";
  return s;
}

void ExpectCheck(const ComponentCheck& c, double demand, double capacity, double safac,
                 bool adequate, const char* what) {
  SCOPED_TRACE(what);
  EXPECT_FALSE(c.skipped) << c.message;
  EXPECT_NEAR(c.demand, demand, 1e-6 * std::max(1.0, demand));
  EXPECT_NEAR(c.capacity, capacity, 1e-9 * capacity);
  EXPECT_DOUBLE_EQ(c.safety_factor, safac);
  EXPECT_NEAR(c.allowable, capacity / safac, 1e-9 * capacity);
  ASSERT_TRUE(c.ratio.has_value());
  EXPECT_NEAR(*c.ratio, capacity / demand, 1e-6 * capacity / demand);
  EXPECT_EQ(c.adequate, adequate);
}

// ---------------------------------------------------------------------------------------------
// Deck A: a weightless straight line (EA = 1e6) from the anchor, node 1 fixed at the origin, to
// node 2, free, pulled by the point load (3000, 4000, 0) (a buoy's net lift and a horizontal
// pull). At equilibrium the line lies along (0.6, 0.8) with T = |(3000, 4000)| = 5000 exactly
// whatever its stretch: the line pulls node 1 with (3000, 4000, 0) (horizontal 3000, vertical
// 4000 up, resultant 5000) and node 2 with (-3000, -4000, 0) (4000 down on the buoy).
// Node 3 is fixed and has no lines. INVE with the given words; CHEK requests `chek`.

std::string DeckA(const std::string& inve, const std::string& chek) {
  return "CHECK DECK A;\n"
         "PROB;3,1,-2\n"
         "MATE;1,,.1,0,W9,1.E6,1\n" +
         inve +
         "NODE\n"
         "1,,0,0,0,1,1,1     *ANCHOR\n"
         "2,,60,80,0         *BUOY\n"
         "3,,0,0,50,1,1,1    *NO LINES\n"
         "ELEM\n"
         "1,1,2,,1,W8,1,5000\n"
         "DEAD\n"
         "    LOAD,1,3000,4000,0,2\n"
         "    SOLU,MNR,,1e-10,1e-10\n"
         "CHEK\n" +
         chek +
         "    DONE\n"
         "END\n";
}

TEST(CheckTest, StaticStateOfDeckAIsTheHandSolution) {
  auto c = Load(DeckA("INVE;1\n", "    LINE,1,0,,,1.0\n"));
  ASSERT_TRUE(c->built);
  const model::State s = StateBefore(*c, 1);
  EXPECT_NEAR(s.tensions[0], 5000.0, 1e-6);
  const Eigen::Vector3d x2 = s.position(model::NodeId{2});
  EXPECT_NEAR(x2.x() / x2.norm(), 0.6, 1e-9);
  EXPECT_NEAR(x2.y() / x2.norm(), 0.8, 1e-9);
}

TEST(CheckTest, AnchorsOfEveryTypeAgainstTheInventory) {
  // Holding power (firm sand, appendix D) × FRCVY 1 × bottom factor 1 (code 1, compacted sand).
  auto c = Load(DeckA("INVE;1\n",
                      "    ANCH,1,1,1,,3000,1.5\n"     // stockless 3000 lb: 21000
                      "    ANCH,1,-1,1,,3000,1.5\n"    // the same with the vertical load
                      "    ANCH,1,2,1,,100\n"          // NAVSHIPS LWT 100 lb: 2837.4
                      "    ANCH,1,2,1,,13000,2\n"      // NAVSHIPS LWT 13000 lb: 153580
                      "    ANCH,1,3,1,,200,1.5\n"      // STATO 200 lb: 4000
                      "    ANCH,1,3,1,,200,1.2\n"      // the same, SAFAC 1.2
                      "    ANCH,1,4,,10000,,2\n"       // imbedment: CAPY
                      "    ANCH,1,5,,2500\n"           // stock (Admiralty): CAPY
                      "    ANCH,1,-6,,6000,,1.1\n"));  // mushroom, vertical: CAPY
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(r.summary.status, solve::SolveStatus::kCompleted);
  EXPECT_EQ(Join(r.summary.messages), "");
  ASSERT_EQ(r.checks.size(), 9u);
  for (const ComponentCheck& k : r.checks) {
    EXPECT_EQ(k.kind, deck::CheckKind::kAnchor);
    EXPECT_EQ(k.id, 1);
    EXPECT_EQ(k.lines, 1);
    EXPECT_NEAR(k.horizontal, 3000.0, 1e-6);
    EXPECT_NEAR(k.vertical, 4000.0, 1e-6);
    EXPECT_NEAR(k.line_force.x(), 3000.0, 1e-6);
    EXPECT_NEAR(k.line_force.y(), 4000.0, 1e-6);
    EXPECT_NEAR(k.line_force.z(), 0.0, 1e-9);
  }
  // 21000 / 3000 = 7 >= 1.5: adequate.
  ExpectCheck(r.checks[0], 3000, 21000, 1.5, true, "stockless");
  EXPECT_EQ(r.checks[0].component, "NAVY STD STOCKLESS");
  EXPECT_EQ(r.checks[0].stock_number, "C2040-516-7758");
  EXPECT_TRUE(r.checks[0].from_inventory);
  EXPECT_DOUBLE_EQ(r.checks[0].component_weight, 3000.0);
  EXPECT_DOUBLE_EQ(r.checks[0].bottom_factor, 1.0);
  // Vertical load: demand |(3000, 4000)| = 5000; 21000 / 5000 = 4.2 >= 1.5.
  ExpectCheck(r.checks[1], 5000, 21000, 1.5, true, "stockless, vertical load");
  EXPECT_TRUE(r.checks[1].vertical_load);
  // 2837.4 / 3000 = 0.9458 < 1: inadequate.
  ExpectCheck(r.checks[2], 3000, 2837.4, 1.0, false, "NAVSHIPS 100 lb");
  EXPECT_EQ(r.checks[2].stock_number, "H2040-377-8600");
  // 153580 / 3000 = 51.19 >= 2.
  ExpectCheck(r.checks[3], 3000, 153580, 2.0, true, "NAVSHIPS 13000 lb");
  // 4000 < 1.5 × 3000 = 4500: inadequate; 4000 >= 1.2 × 3000 = 3600: adequate.
  ExpectCheck(r.checks[4], 3000, 4000, 1.5, false, "STATO SAFAC 1.5");
  ExpectCheck(r.checks[5], 3000, 4000, 1.2, true, "STATO SAFAC 1.2");
  EXPECT_EQ(r.checks[5].stock_number, "2CF2040-800-9659");
  // Given capacities: 10000 >= 2 × 3000; 2500 < 3000; 6000 >= 1.1 × 5000 = 5500.
  ExpectCheck(r.checks[6], 3000, 10000, 2.0, true, "imbedment");
  EXPECT_FALSE(r.checks[6].from_inventory);
  EXPECT_EQ(r.checks[6].component, "IMBEDMENT");
  ExpectCheck(r.checks[7], 3000, 2500, 1.0, false, "stock");
  EXPECT_EQ(r.checks[7].component, "STOCK (ADMIRALTY)");
  ExpectCheck(r.checks[8], 5000, 6000, 1.1, true, "mushroom, vertical");
  EXPECT_EQ(r.checks[8].component, "MUSHROOM");
}

TEST(CheckTest, BuoysAgainstTheInventory) {
  auto c = Load(DeckA("INVE;1\n",
                      "    BUOY,2,1,,,7.03125,1.5\n"  // bar riser 7.03125 ft: max buoyancy 7518
                      "    BUOY,2,1,,,6.53\n"         // 6.53 finds 6.53125 ft: 4300 < 4000? no
                      "    BUOY,2,1,,,10.5,3\n"       // two of O.D. 10.5: the first, 20879
                      "    BUOY,2,2,,5000\n"));       // spherical: CAPY
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  ASSERT_EQ(r.checks.size(), 4u);
  for (const ComponentCheck& k : r.checks) {
    EXPECT_EQ(k.lines, 1);
    EXPECT_NEAR(k.vertical, -4000.0, 1e-6);  // the line pulls the buoy down
    EXPECT_NEAR(k.horizontal, 3000.0, 1e-6);
  }
  // Demand: the net downward pull 4000. 7518 / 4000 = 1.8795 >= 1.5.
  ExpectCheck(r.checks[0], 4000, 7518, 1.5, true, "7.03125 ft");
  EXPECT_EQ(r.checks[0].stock_number, "C2050-264-4497");
  EXPECT_DOUBLE_EQ(r.checks[0].component_weight, 2500.0);
  EXPECT_DOUBLE_EQ(r.checks[0].size, 7.03125);
  EXPECT_EQ(r.checks[0].component, "BAR RISER CHAIN");
  // 4300 / 4000 = 1.075 >= 1.
  ExpectCheck(r.checks[1], 4000, 4300, 1.0, true, "6.53 ft");
  // 20879 < 3 × 4000 = 12000? no: 20879 >= 12000, adequate; with the note.
  ExpectCheck(r.checks[2], 4000, 20879, 3.0, true, "10.5 ft");
  EXPECT_EQ(r.checks[2].stock_number, "C2050-223-3662");
  EXPECT_EQ(r.checks[2].message,
            "TWO BUOYS OF O.D. 10.5 IN THE INVENTORY: THE FIRST (HEIGHT 6.5) IS USED");
  ExpectCheck(r.checks[3], 4000, 5000, 1.0, true, "spherical");
  EXPECT_EQ(Join(r.summary.messages),
            "TWO BUOYS OF O.D. 10.5 IN THE INVENTORY: THE FIRST (HEIGHT 6.5) IS USED (CHEK "
            "subanalysis, BUOY record 3)\n");
}

TEST(CheckTest, LinesOfEveryTypeAgainstTheInventory) {
  auto c = Load(DeckA("INVE;1\n",
                      "    LINE,1,0,,,1.0,2\n"   // chain 1 in: 84500
                      "    LINE,1,1,,,1.0\n"     // 2-in-1 nylon 1 in: 31300
                      "    LINE,1,2,,,.5\n"      // power braid 1/2 in: 7500
                      "    LINE,1,3,,,.75,4\n"   // stable braid 3/4 in: 16000
                      "    LINE,1,4,,,1.0,5\n"   // Blue Streak 1 in: 23500
                      "    LINE,1,5,,4000\n"));  // other: CAPY
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(Join(r.summary.messages), "");
  ASSERT_EQ(r.checks.size(), 6u);
  // Demand: the element tension 5000.
  ExpectCheck(r.checks[0], 5000, 84500, 2.0, true, "chain");  // 16.9 >= 2
  EXPECT_DOUBLE_EQ(r.checks[0].weight_per_length, 9.4444);
  EXPECT_DOUBLE_EQ(r.checks[0].size, 1.0);
  EXPECT_EQ(r.checks[0].component, "CHAIN");
  ExpectCheck(r.checks[1], 5000, 31300, 1.0, true, "nylon");  // 6.26
  EXPECT_DOUBLE_EQ(r.checks[1].weight_per_length, 26.0 / 100.0);
  ExpectCheck(r.checks[2], 5000, 7500, 1.0, true, "power braid");  // 1.5
  EXPECT_DOUBLE_EQ(r.checks[2].weight_per_length, 5.90 / 100.0);
  ExpectCheck(r.checks[3], 5000, 16000, 4.0, false, "stable braid");  // 3.2 < 4
  ExpectCheck(r.checks[4], 5000, 23500, 5.0, false, "Blue Streak");   // 4.7 < 5
  EXPECT_DOUBLE_EQ(r.checks[4].weight_per_length, 25.0 / 100.0);
  ExpectCheck(r.checks[5], 5000, 4000, 1.0, false, "other");  // 0.8 < 1
  EXPECT_EQ(r.checks[5].component, "OTHER LINE");
}

TEST(CheckTest, InveConversionFactorsAndPrintFlag) {
  // A problem in newtons and metres: FRCVY 4.4482216152605 N/lb, FLNVY 0.3048 m/ft, FDIVY
  // 0.0254 m/in; INVENT 1 prints the inventory.
  const double lbf = 4.4482216152605;
  auto c = Load(DeckA("INVE;4.4482216152605,.3048,.0254,1\n",
                      "    ANCH,1,1,1,,3000\n"
                      "    BUOY,2,1,,,7.03125\n"
                      "    LINE,1,0,,,1.0\n"
                      "    LINE,1,1,,,1.0\n"));
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  ASSERT_EQ(r.checks.size(), 4u);
  // Anchor: 21000 lb × 4.4482 = 93412.65 N; weight 3000 lb = 13344.66 N.
  ExpectCheck(r.checks[0], 3000, 21000 * lbf, 1.0, true, "anchor in N");
  EXPECT_DOUBLE_EQ(r.checks[0].component_weight, 3000 * lbf);
  // Buoy: 7518 lb = 33441.73 N; O.D. 7.03125 ft × 0.3048 = 2.143125 m.
  ExpectCheck(r.checks[1], 4000, 7518 * lbf, 1.0, true, "buoy in N");
  EXPECT_DOUBLE_EQ(r.checks[1].size, 7.03125 * 0.3048);
  // Chain 1 in: 84500 lb = 375874.7 N; 0.0254 m; 9.4444 lb/ft × 4.4482 / 0.3048 = 137.83 N/m.
  ExpectCheck(r.checks[2], 5000, 84500 * lbf, 1.0, true, "chain in N");
  EXPECT_DOUBLE_EQ(r.checks[2].size, 0.0254);
  EXPECT_NEAR(r.checks[2].weight_per_length, 9.4444 * lbf / 0.3048, 1e-12);
  EXPECT_NEAR(r.checks[2].weight_per_length, 137.83, 0.01);
  // Nylon 1 in: 26 lb/100 ft = 0.26 lb/ft = 3.7945 N/m.
  EXPECT_NEAR(r.checks[3].weight_per_length, 0.26 * lbf / 0.3048, 1e-12);
  EXPECT_EQ(r.inventory_listing, InventoryListing(StandardInventory()));
}

TEST(CheckTest, NoPrintFlagNoListing) {
  auto c = Load(DeckA("INVE;1\n", "    LINE,1,0,,,1.0\n"));
  ASSERT_TRUE(c->built);
  EXPECT_EQ(RunLast(*c).inventory_listing, "");
}

TEST(CheckTest, BottomFactorCodes) {
  auto c = Load(DeckA("INVE;1\n",
                      "    ANCH,1,1,2,,3000\n"     // stiff dense clay: no default factor
                      "    ANCH,1,1,5,,3000\n"     // hard bottom: no default factor
                      "    ANCH,1,1,2,10000\n"));  // CAPY given: no factor needed
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  ASSERT_EQ(r.checks.size(), 3u);
  EXPECT_TRUE(r.checks[0].skipped);
  EXPECT_TRUE(r.checks[1].skipped);
  ExpectCheck(r.checks[2], 3000, 10000, 1.0, true, "given");
  EXPECT_EQ(Join(r.summary.messages),
            "BOTTOM FACTOR NOT AVAILABLE FOR CODE 2 (STIFF DENSE CLAY); SKIP REQUEST FOR ANCH 1 "
            "(CHEK subanalysis, ANCH record 1): the manual does not give the bottom factors for "
            "codes 2 to 5 and they were not found in its sources (NAVFAC DM-26, the NCEL "
            "handbooks); give the factor on a BFAC record before the requests, or the capacity "
            "CAPY (word 5)\n"
            "BOTTOM FACTOR NOT AVAILABLE FOR CODE 5 (HARD BOTTOM (ROCK, SHALE, BOULDERS)); SKIP "
            "REQUEST FOR ANCH 1 (CHEK subanalysis, ANCH record 2): the manual does not give the "
            "bottom factors for codes 2 to 5 and they were not found in its sources (NAVFAC "
            "DM-26, the NCEL handbooks); give the factor on a BFAC record before the requests, or "
            "the capacity CAPY (word 5)\n");

  // A factor supplied by the caller multiplies the firm-sand holding power (a test value).
  CheckContext ctx;
  ctx.bottom_factors.Set(deck::AnchorType::kNavyStockless, deck::BottomType::kStiffDenseClay, 0.5);
  const CheckResult f = RunLast(*c, ctx);
  ExpectCheck(f.checks[0], 3000, 21000 * 0.5, 1.0, true, "factor 0.5");
  EXPECT_DOUBLE_EQ(f.checks[0].bottom_factor, 0.5);
  EXPECT_TRUE(f.checks[1].skipped);
}

TEST(CheckTest, DefaultBottomFactorTable) {
  const BottomFactors f = DefaultBottomFactors();
  for (deck::AnchorType t :
       {deck::AnchorType::kNavyStockless, deck::AnchorType::kNavshipsLightweight,
        deck::AnchorType::kNavfacStato}) {
    EXPECT_EQ(f.Get(t, deck::BottomType::kCompactedSand), 1.0);
    EXPECT_FALSE(f.Get(t, deck::BottomType::kStiffDenseClay));
    EXPECT_FALSE(f.Get(t, deck::BottomType::kStickyClay));
    EXPECT_FALSE(f.Get(t, deck::BottomType::kSoftMud));
    EXPECT_FALSE(f.Get(t, deck::BottomType::kHardBottom));
  }
  EXPECT_FALSE(f.Get(deck::AnchorType::kMushroom, deck::BottomType::kCompactedSand));
}

// ---------------------------------------------------------------------------------------------
// BFAC, our extension: bottom factors given in the deck (sao_records.h, BottomFactorRecord).

TEST(CheckTest, BfacRecordsSupplyTheBottomFactors) {
  // Deck A's CHEK starts at line 15: BFAC records 1-3 are lines 15-17. Test values, not
  // published factors.
  auto c = Load(DeckA("INVE;1\n",
                      "    BFAC,2,.5\n"           // stiff dense clay, all inventory types
                      "    BFAC,5,0\n"            // hard bottom: holds nothing
                      "    BFAC,4,.33,1\n"        // soft mud, stockless only
                      "    ANCH,1,1,2,,3000\n"    // 21000 × 0.5 = 10500
                      "    ANCH,1,2,2,,100\n"     // 2837.4 × 0.5 = 1418.7
                      "    ANCH,1,1,5,,3000\n"    // 21000 × 0 = 0
                      "    ANCH,1,1,4,,3000\n"    // 21000 × 0.33 = 6930
                      "    ANCH,1,3,4,,200\n"     // STATO in soft mud: not given
                      "    ANCH,1,1,1,,3000\n"    // code 1: appendix D's firm sand
                      "    ANCH,1,1,2,5000\n"));  // CAPY given: no factor
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  ASSERT_EQ(r.checks.size(), 7u);
  ExpectCheck(r.checks[0], 3000, 10500, 1.0, true, "clay 0.5");
  EXPECT_DOUBLE_EQ(r.checks[0].bottom_factor, 0.5);
  EXPECT_EQ(r.checks[0].bottom_factor_source, "CHEK subanalysis, BFAC record 1 (line 15)");
  ExpectCheck(r.checks[1], 3000, 1418.7, 1.0, false, "NAVSHIPS clay 0.5");
  EXPECT_EQ(r.checks[1].bottom_factor_source, "CHEK subanalysis, BFAC record 1 (line 15)");
  // Capacity 0: inadequate for any demand, ratio 0.
  EXPECT_FALSE(r.checks[2].skipped);
  EXPECT_EQ(r.checks[2].capacity, 0.0);
  ASSERT_TRUE(r.checks[2].ratio.has_value());
  EXPECT_EQ(*r.checks[2].ratio, 0.0);
  EXPECT_FALSE(r.checks[2].adequate);
  EXPECT_EQ(r.checks[2].bottom_factor_source, "CHEK subanalysis, BFAC record 2 (line 16)");
  ExpectCheck(r.checks[3], 3000, 21000 * 0.33, 1.0, true, "soft mud 0.33");
  EXPECT_EQ(r.checks[3].bottom_factor_source, "CHEK subanalysis, BFAC record 3 (line 17)");
  EXPECT_TRUE(r.checks[4].skipped);
  EXPECT_EQ(r.checks[4].bottom_factor_source, "");
  ExpectCheck(r.checks[5], 3000, 21000, 1.0, true, "firm sand");
  EXPECT_EQ(r.checks[5].bottom_factor_source,
            "manual appendix D: the inventory holding powers are for firm sand");
  ExpectCheck(r.checks[6], 3000, 5000, 1.0, true, "given");
  EXPECT_EQ(r.checks[6].bottom_factor_source, "");
  EXPECT_FALSE(r.checks[6].from_inventory);
  EXPECT_EQ(Join(r.summary.messages),
            "BOTTOM FACTOR NOT AVAILABLE FOR CODE 4 (SOFT MUD, LOOSE COARSE SAND, GRAVEL); SKIP "
            "REQUEST FOR ANCH 1 (CHEK subanalysis, ANCH record 5): the manual does not give the "
            "bottom factors for codes 2 to 5 and they were not found in its sources (NAVFAC "
            "DM-26, the NCEL handbooks); give the factor on a BFAC record before the requests, "
            "or the capacity CAPY (word 5)\n");
  // The report says where each factor came from.
  EXPECT_EQ(
      CheckTable(r),
      "COMPONENT ADEQUACY CHECK\n"
      "TYPE      ID  COMPONENT                   CMPID LINES       DEMAND     CAPACITY  "
      "SAFAC    RATIO  VERDICT\n"
      "ANCH       1  NAVY STD STOCKLESS           3000     1         3000        10500    "
      "  1      3.5  ADEQUATE\n"
      "      BOTTOM FACTOR 0.5 FOR CODE 2 (STIFF DENSE CLAY): CHEK subanalysis, BFAC record 1 "
      "(line 15)\n"
      "ANCH       1  NAVSHIPS LIGHTWEIGHT          100     1         3000       1418.7    "
      "  1   0.4729  INADEQUATE\n"
      "      BOTTOM FACTOR 0.5 FOR CODE 2 (STIFF DENSE CLAY): CHEK subanalysis, BFAC record 1 "
      "(line 15)\n"
      "ANCH       1  NAVY STD STOCKLESS           3000     1         3000            0    "
      "  1        0  INADEQUATE\n"
      "      BOTTOM FACTOR 0 FOR CODE 5 (HARD BOTTOM (ROCK, SHALE, BOULDERS)): CHEK "
      "subanalysis, BFAC record 2 (line 16)\n"
      "ANCH       1  NAVY STD STOCKLESS           3000     1         3000         6930    "
      "  1     2.31  ADEQUATE\n"
      "      BOTTOM FACTOR 0.33 FOR CODE 4 (SOFT MUD, LOOSE COARSE SAND, GRAVEL): CHEK "
      "subanalysis, BFAC record 3 (line 17)\n"
      "ANCH       1  NAVFAC STATO                  200     0            -            -    "
      "  1        -  SKIPPED\n"
      "      " +
          r.checks[4].message +
          "\n"
          "ANCH       1  NAVY STD STOCKLESS           3000     1         3000        21000 "
          "     1        7  ADEQUATE\n"
          "      BOTTOM FACTOR 1 FOR CODE 1 (COMPACTED SAND): manual appendix D: the "
          "inventory holding powers are for firm sand\n"
          "ANCH       1  NAVY STD STOCKLESS              -     1         3000         5000 "
          "     1  1.66667  ADEQUATE\n");
}

TEST(CheckTest, BfacForOneAnchorTypeTakesPrecedence) {
  // The record for the stockless anchor wins over the later one for all types, whatever the
  // order; the caller's factors are the base the records are applied over.
  auto c = Load(DeckA("INVE;1\n",
                      "    BFAC,2,.4,1\n"
                      "    BFAC,2,.8\n"
                      "    ANCH,1,1,2,,3000\n"
                      "    ANCH,1,2,2,,100\n"
                      "    ANCH,1,3,3,,200\n"));
  ASSERT_TRUE(c->built);
  CheckContext ctx;
  ctx.bottom_factors.Set(deck::AnchorType::kNavfacStato, deck::BottomType::kStickyClay, 0.25,
                         "test table");
  ctx.bottom_factors.Set(deck::AnchorType::kNavyStockless, deck::BottomType::kStiffDenseClay, 9);
  const CheckResult r = RunLast(*c, ctx);
  ASSERT_EQ(r.checks.size(), 3u);
  ExpectCheck(r.checks[0], 3000, 21000 * 0.4, 1.0, true, "stockless 0.4");
  EXPECT_EQ(r.checks[0].bottom_factor_source, "CHEK subanalysis, BFAC record 1 (line 15)");
  ExpectCheck(r.checks[1], 3000, 2837.4 * 0.8, 1.0, false, "NAVSHIPS 0.8");
  EXPECT_EQ(r.checks[1].bottom_factor_source, "CHEK subanalysis, BFAC record 2 (line 16)");
  ExpectCheck(r.checks[2], 3000, 4000 * 0.25, 1.0, false, "STATO from the caller");
  EXPECT_EQ(r.checks[2].bottom_factor_source, "test table");
  // A factor set without a source.
  CheckContext plain;
  plain.bottom_factors.Set(deck::AnchorType::kNavfacStato, deck::BottomType::kStickyClay, 0.5);
  EXPECT_EQ(RunLast(*c, plain).checks[2].bottom_factor_source, "supplied by the caller");
}

/// The deck errors of the CHEK records in `chek` (deck A; its CHEK starts at line 15).
std::string DeckErrors(const std::string& chek) {
  deck::Diagnostics diags("t.sdn");
  deck::ReadDeck(DeckA("INVE;1\n", chek), &diags);
  return diags.FormatAll();
}

TEST(CheckTest, BfacDeckErrors) {
  EXPECT_EQ(DeckErrors("    BFAC\n    LINE,1,0,,,1\n"),
            "t.sdn:15:5: error: CHEK subanalysis, BFAC record 1, word 2 (JCODE): the bottom "
            "factor code (1 to 5) must be given\n"
            "t.sdn:15:5: error: CHEK subanalysis, BFAC record 1, word 3 (FACTOR): the bottom "
            "factor must be given (a number >= 0)\n");
  EXPECT_EQ(DeckErrors("    BFAC,6,.5\n    BFAC,0,.5\n    BFAC,2.5,.5\n"),
            "t.sdn:15:10: error: CHEK subanalysis, BFAC record 1, word 2 (JCODE): invalid bottom "
            "factor code 6 (expected 1 to 5)\n"
            "t.sdn:16:10: error: CHEK subanalysis, BFAC record 2, word 2 (JCODE): invalid bottom "
            "factor code 0 (expected 1 to 5)\n"
            "t.sdn:17:10: error: CHEK subanalysis, BFAC record 3, word 2 (JCODE): expected an "
            "integer, found '2.5'\n");
  // A blank FACTOR is an error, never a zero; negative and alphanumeric factors.
  EXPECT_EQ(DeckErrors("    BFAC,2,,1\n    BFAC,2,-1\n    BFAC,2,X\n"),
            "t.sdn:15:12: error: CHEK subanalysis, BFAC record 1, word 3 (FACTOR): the bottom "
            "factor must be given (a number >= 0)\n"
            "t.sdn:16:12: error: CHEK subanalysis, BFAC record 2, word 3 (FACTOR): expected a "
            "bottom factor >= 0, found -1\n"
            "t.sdn:17:12: error: CHEK subanalysis, BFAC record 3, word 3 (FACTOR): expected a "
            "number, found 'X'\n");
  EXPECT_EQ(DeckErrors("    BFAC,2,.5,4\n    BFAC,2,.5,7\n    BFAC,2,.5,-1\n"),
            "t.sdn:15:15: error: CHEK subanalysis, BFAC record 1, word 4 (ICODE): anchor "
            "component code 4 has no inventory, so no bottom factor applies (give CAPY on its "
            "ANCH request)\n"
            "t.sdn:16:15: error: CHEK subanalysis, BFAC record 2, word 4 (ICODE): invalid anchor "
            "component code 7 (expected 1, 2 or 3, or 0 for all three inventory anchor types)\n"
            "t.sdn:17:15: error: CHEK subanalysis, BFAC record 3, word 4 (ICODE): invalid anchor "
            "component code -1 (expected 1, 2 or 3, or 0 for all three inventory anchor types)\n");
  EXPECT_EQ(DeckErrors("    BFAC,2,.5,1,9\n"),
            "t.sdn:15:17: error: CHEK subanalysis, BFAC record 1, word 5: unexpected '9' (this "
            "record has 4 words)\n");
}

TEST(CheckTest, BfacPlacement) {
  // After a request, after DONE (deck A's DONE follows `chek`: a second DONE ends the
  // requests here).
  EXPECT_EQ(DeckErrors("    LINE,1,0,,,1\n    BFAC,2,.5\n"),
            "t.sdn:16:5: error: CHEK subanalysis, BFAC record 1: BFAC must come before the ANCH, "
            "BUOY and LINE requests\n");
  EXPECT_EQ(DeckErrors("    DONE\n    BFAC,2,.5\n"),
            "t.sdn:16:5: error: CHEK subanalysis, BFAC record 1: BFAC must come before the ANCH, "
            "BUOY and LINE requests\n"
            "t.sdn:17:5: warning: CHEK subanalysis, DONE record 2: ignored: the CHEK requests "
            "were already ended by DONE\n");
  // Twice for the same code and type: a warning, the last one is used.
  auto c = Load(DeckA("INVE;1\n", "    BFAC,2,.5\n    BFAC,2,.6\n    ANCH,1,1,2,,3000\n"), false);
  ASSERT_TRUE(c->built);
  EXPECT_EQ(c->diags.FormatAll(),
            "t.sdn:16:5: warning: CHEK subanalysis, BFAC record 2: replaces BFAC record 1 for "
            "bottom factor code 2 (the last one given is used)\n");
  const CheckResult r = RunLast(*c);
  ExpectCheck(r.checks[0], 3000, 21000 * 0.6, 1.0, true, "the last BFAC");
  EXPECT_EQ(r.checks[0].bottom_factor_source, "CHEK subanalysis, BFAC record 2 (line 16)");
  // Outside CHEK.
  deck::Diagnostics dead("t.sdn");
  deck::ReadDeck("T;\nPROB;1,0,-2\nNODE\n1,,0,0,0,1,1,1\nDEAD\n    BFAC,2,.5\nEND\n", &dead);
  EXPECT_EQ(dead.FormatAll(),
            "t.sdn:6:5: error: BFAC is not allowed in a DEAD subanalysis (BFAC is a CHEK record, "
            "this version's extension for the anchor bottom factors)\n");
  deck::Diagnostics problem("t.sdn");
  deck::ReadDeck("T;\nPROB;1,0,-2\nBFAC,2,.5\nNODE\n1,,0,0,0,1,1,1\nEND\n", &problem);
  EXPECT_EQ(problem.FormatAll(),
            "t.sdn:3:1: error: BFAC is a subanalysis record (section 7): it must follow an SAO "
            "flag (DEAD, LIVE, TSSS, DYN, FREQ, MODE or CHEK), not a problem data set\n");
}

// ---------------------------------------------------------------------------------------------
// Deck B: the anchor, node 1, at the origin on a bottom limit at Y = 0 that holds all three
// components (JANCR 3), loaded with its weight W (a point load -W in Y); the line (EA = 1e4,
// SIG 10000 at ISIGO 0, so l0 = l / (1 + 10000 / 1e4) = l / 2) runs to node 2, fixed at `top`.
//  - top (60, 80, 0), W = 12000: l = 100, l0 = 50; the line pulls node 1 with 10000 × (0.6,
//    0.8) = (6000, 8000) and 12000 > 8000 keeps the anchor on the bottom.
//  - top (0, 80, 0), W = 5000: l0 = 40; the pull 10000 up exceeds W, the limit is released and
//    the anchor hangs below node 2 at T = W = 5000, l = 40 × (1 + 0.5) = 60, Y = 80 − 60 = 20
//    above the bottom: ANCHOR NOT ON BOTTOM.

std::string DeckB(double weight, const std::string& top, const std::string& chek) {
  return "CHECK DECK B;\n"
         "PROB;2,1,-2\n"
         "MATE;1,,.1,0,W9,1.E4,1\n"
         "INVE;1\n"
         "LIMI;1,0,.001,,3\n"
         "LLOC;1,1,1\n"
         "NODE\n"
         "1,,0,0,0\n"
         "2,," +
         top +
         ",1,1,1\n"
         "ELEM\n"
         "1,1,2,,1,W8,0,10000\n"
         "DEAD\n"
         "    LOAD,1,0," +
         std::to_string(-weight) +
         ",0,1\n"
         "    SOLU,MNR,,1e-10,1e-10\n"
         "CHEK\n" +
         chek + "    DONE\nEND\n";
}

TEST(CheckTest, AnchorOnTheBottomHeldByItsLimit) {
  auto c = Load(DeckB(12000, "60,80,0", "    ANCH,1,1,1,,3000,2\n    ANCH,1,-1,1,,3000,2\n"));
  ASSERT_TRUE(c->built);
  const model::State s = StateBefore(*c, 1);
  EXPECT_NEAR(s.position(model::NodeId{1}).y(), 0.0, 1e-12);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(Join(r.summary.messages), "");
  ASSERT_EQ(r.checks.size(), 2u);
  // 21000 / 6000 = 3.5 >= 2; with the vertical load 21000 / 10000 = 2.1 >= 2.
  ExpectCheck(r.checks[0], 6000, 21000, 2.0, true, "horizontal");
  ExpectCheck(r.checks[1], 10000, 21000, 2.0, true, "with vertical");
}

TEST(CheckTest, AnchorLiftedOffTheBottomIsSkipped) {
  auto c = Load(DeckB(5000, "0,80,0", "    ANCH,1,1,1,,3000,2\n    LINE,1,0,,,1.0\n"));
  ASSERT_TRUE(c->built);
  const model::State s = StateBefore(*c, 1);
  EXPECT_NEAR(s.position(model::NodeId{1}).x(), 0.0, 1e-9);
  EXPECT_NEAR(s.position(model::NodeId{1}).y(), 20.0, 1e-6);
  EXPECT_NEAR(s.tensions[0], 5000.0, 1e-6);
  deck::Diagnostics diags("t.sdn");
  CheckContext ctx;
  ctx.diags = &diags;
  const CheckResult r = RunLast(*c, ctx);
  EXPECT_EQ(r.summary.status, solve::SolveStatus::kCompleted);
  EXPECT_EQ(Join(r.summary.messages),
            "ANCHOR NOT ON BOTTOM AT NODE 1; SKIP REQUEST FOR ANCH 1 (CHEK subanalysis, ANCH "
            "record 1)\n");
  EXPECT_EQ(diags.FormatAll(),
            "t.sdn:16:5: warning: CHEK subanalysis, ANCH record 1: ANCHOR NOT ON BOTTOM AT NODE "
            "1; SKIP REQUEST FOR ANCH 1\n");
  ASSERT_EQ(r.checks.size(), 2u);
  EXPECT_TRUE(r.checks[0].skipped);
  EXPECT_FALSE(r.checks[0].adequate);
  // The next request is still made: the hanging line's tension 5000 against 84500.
  ExpectCheck(r.checks[1], 5000, 84500, 1.0, true, "line");
}

TEST(CheckTest, AnchorOnAnElasticSeabedIsOnTheBottom) {
  // Deck B's anchor on an elastic seabed (LIMI KBOT 1e6, our extension) instead of the rigid
  // limit: X held (statics has no friction), Y free. It rests in the seabed, 4000 N net down on
  // a contact area DIAM·l0/2 = 0.1 × 50 / 2 = 2.5: p = 4000 / (1e6 × 2.5) = 1.6e-3, a little
  // less as the line lengthens. It is on the bottom; lifted by the 5000 N deck, it is not.
  auto elastic = [](double weight, const std::string& top) {
    std::string d = DeckB(weight, top, "    ANCH,1,1,1,,3000,2\n");
    const std::string lim = "LIMI;1,0,.001,,3\n";
    d.replace(d.find(lim), lim.size(), "LIMI;1,0,.001,,1,1e6\n");
    const std::string node = "1,,0,0,0\n";
    d.replace(d.find(node), node.size(), "1,,0,0,0,1,0,1\n");
    return d;
  };
  auto c = Load(elastic(12000, "60,80,0"));
  ASSERT_TRUE(c->built);
  const model::State s = StateBefore(*c, 1);
  EXPECT_LT(s.position(model::NodeId{1}).y(), -1.5e-3);
  EXPECT_GT(s.position(model::NodeId{1}).y(), -1.6e-3);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(Join(r.summary.messages), "");
  ASSERT_EQ(r.checks.size(), 1u);
  EXPECT_FALSE(r.checks[0].skipped);
  EXPECT_NEAR(r.checks[0].capacity, 21000, 1e-9 * 21000);
  auto lifted = Load(elastic(5000, "0,80,0"));
  ASSERT_TRUE(lifted->built);
  const CheckResult rl = RunLast(*lifted);
  EXPECT_EQ(Join(rl.summary.messages),
            "ANCHOR NOT ON BOTTOM AT NODE 1; SKIP REQUEST FOR ANCH 1 (CHEK subanalysis, ANCH "
            "record 1)\n");
}

TEST(CheckTest, FreeAnchorNodeIsNotOnTheBottom) {
  auto c = Load(DeckA("INVE;1\n", "    ANCH,2,1,1,,3000\n"));
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(Join(r.summary.messages),
            "ANCHOR NOT ON BOTTOM AT NODE 2; SKIP REQUEST FOR ANCH 2 (CHEK subanalysis, ANCH "
            "record 1)\n");
}

// ---------------------------------------------------------------------------------------------
// The other messages.

TEST(CheckTest, NoLinesConnected) {
  auto c = Load(DeckA("INVE;1\n", "    ANCH,3,1,1,,3000\n    BUOY,3,2,,100\n"));
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(Join(r.summary.messages),
            "NO LINES CONNECTED TO NODE 3; SKIP REQUEST FOR ANCH 3 (CHEK subanalysis, ANCH "
            "record 1)\n"
            "NO LINES CONNECTED TO NODE 3; SKIP REQUEST FOR BUOY 3 (CHEK subanalysis, BUOY "
            "record 1)\n");
  ASSERT_EQ(r.checks.size(), 2u);
  EXPECT_TRUE(r.checks[0].skipped);
  EXPECT_TRUE(r.checks[1].skipped);
}

/// A star of `n` lines from node 1 (fixed at the origin) to fixed nodes on a circle; node 1
/// on a bottom limit when `limited`. No statics: the initial state is checked.
std::string Star(int n, bool limited) {
  std::string t = "STAR;\nPROB;" + std::to_string(n + 1) + "," + std::to_string(n) + ",-2\n";
  t += "MATE;1,,.1,0,W9,1.E6,1\nINVE;1\n";
  if (limited) t += "LIMI;1,0,.001,,1\nLLOC;1,1,1\n";
  t += "NODE\n1,,0,0,0,1,1,1\n";
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    t += std::to_string(i + 2) + ",," + std::to_string(100 * std::cos(a)) + ",10," +
         std::to_string(100 * std::sin(a)) + ",1,1,1\n";
  }
  t += "ELEM\n";
  for (int i = 0; i < n; ++i) {
    t += std::to_string(i + 1) + ",1," + std::to_string(i + 2) +
         (i == 0 ? ",,1,W8,0,100\n" : ",,1,W9,100\n");
  }
  t += "CHEK\n    ANCH,1,1,1,,3000\n    BUOY,1,2,,1000\n    DONE\nEND\n";
  return t;
}

TEST(CheckTest, TwentyLinesOnAFixedNodeAreChecked) {
  auto c = Load(Star(20, false));
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(Join(r.summary.messages), "");
  ASSERT_EQ(r.checks.size(), 2u);
  EXPECT_EQ(r.checks[0].lines, 20);
  // Twenty lines of tension 100 spread evenly around: the horizontal parts cancel; each pulls
  // up with 100 × 10 / sqrt(100² + 10²).
  EXPECT_NEAR(r.checks[0].horizontal, 0.0, 1e-6);
  // (The circle's coordinates are written with 6 decimals: 1e-6 relative.)
  EXPECT_NEAR(r.checks[0].vertical, 20 * 100 * 10 / std::sqrt(10100.0), 1e-6);
}

TEST(CheckTest, MoreThanTwentyLines) {
  auto c = Load(Star(21, false));
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(Join(r.summary.messages),
            "MORE THAN TWENTY LINES ON ANCHOR AT NODE 1; SKIP REQUEST FOR ANCH 1 (CHEK "
            "subanalysis, ANCH record 1): 21 lines\n"
            "MORE THAN TWENTY LINES ON BUOY AT NODE 1; SKIP REQUEST FOR BUOY 1 (CHEK "
            "subanalysis, BUOY record 1): 21 lines\n");
}

TEST(CheckTest, MoreThanTenLinesAtALimitedNode) {
  auto c = Load(Star(11, true));
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(Join(r.summary.messages),
            "MORE THAN TEN LINES ON ANCHOR AT NODE 1; SKIP REQUEST FOR ANCH 1 (CHEK subanalysis, "
            "ANCH record 1): 11 lines; at most 10 at a node with limits (section 7.4.2 note 5)\n"
            "MORE THAN TEN LINES ON BUOY AT NODE 1; SKIP REQUEST FOR BUOY 1 (CHEK subanalysis, "
            "BUOY record 1): 11 lines; at most 10 at a node with limits (section 7.4.2 note 5)\n");
  auto ten = Load(Star(10, true));
  ASSERT_TRUE(ten->built);
  EXPECT_EQ(Join(RunLast(*ten).summary.messages), "");
}

TEST(CheckTest, InvalidNodeAndElementNumbers) {
  auto c = Load(DeckA("INVE;1\n", "    ANCH,4,1,1,,3000\n    BUOY,9,2,,100\n    LINE,2,0,,,1\n"));
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(Join(r.summary.messages),
            "INVALID NODE NUMBER = 4; SKIP REQUEST FOR ANCH 4 (CHEK subanalysis, ANCH record 1): "
            "the model has 3 nodes\n"
            "INVALID NODE NUMBER = 9; SKIP REQUEST FOR BUOY 9 (CHEK subanalysis, BUOY record 1): "
            "the model has 3 nodes\n"
            "INVALID ELEMENT NUMBER = 2; SKIP REQUEST FOR LINE 2 (CHEK subanalysis, LINE record "
            "1): the model has 1 elements\n");
  EXPECT_EQ(r.checks.size(), 3u);
}

TEST(CheckTest, InvalidComponentTypeForIdentifiersNotInTheInventory) {
  auto c = Load(DeckA("INVE;1\n",
                      "    ANCH,1,1,1,,3100\n"
                      "    ANCH,1,3,1,,100\n"
                      "    BUOY,2,1,,,8\n"
                      "    LINE,1,0,,,.8\n"
                      "    LINE,1,2,,,6\n"
                      "    LINE,1,4,,,1.0625\n"));
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(Join(r.summary.messages),
            "INVALID COMPONENT TYPE; SKIP REQUEST FOR ANCH 1 (CHEK subanalysis, ANCH record 1): "
            "no NAVY STD STOCKLESS anchor of weight 3100 in the inventory (appendix D)\n"
            "INVALID COMPONENT TYPE; SKIP REQUEST FOR ANCH 1 (CHEK subanalysis, ANCH record 2): "
            "no NAVFAC STATO anchor of weight 100 in the inventory (appendix D)\n"
            "INVALID COMPONENT TYPE; SKIP REQUEST FOR BUOY 2 (CHEK subanalysis, BUOY record 1): "
            "no bar riser chain buoy of O.D. 8 in the inventory (appendix D)\n"
            "INVALID COMPONENT TYPE; SKIP REQUEST FOR LINE 1 (CHEK subanalysis, LINE record 1): "
            "no CHAIN of size 0.8 in the inventory (appendix D)\n"
            "INVALID COMPONENT TYPE; SKIP REQUEST FOR LINE 1 (CHEK subanalysis, LINE record 2): "
            "no 2-IN-1 POWER BRAID of size 6 in the inventory (appendix D)\n"
            "INVALID COMPONENT TYPE; SKIP REQUEST FOR LINE 1 (CHEK subanalysis, LINE record 3): "
            "the inventory (appendix D) gives no strength for BLUE STREAK of size 1.0625\n");
  for (const ComponentCheck& k : r.checks) EXPECT_TRUE(k.skipped);
}

/// The CHEK SAO of deck A with its first request replaced by `edit` (requests built by a
/// program, as the node's service does, are not checked by the deck reader).
template <typename Edit>
CheckResult RunEdited(const Case& c, Edit edit, CheckContext ctx = CheckContext()) {
  deck::Sao sao = c.sao(1);
  edit(sao.checks.at(0));
  return RunChecks(c.model(), sao, ctx, StateBefore(c, 1));
}

TEST(CheckTest, CapacityAndComponentIdBothZero) {
  auto c = Load(DeckA("INVE;1\n", "    LINE,1,0,,,1.0\n"));
  ASSERT_TRUE(c->built);
  const CheckResult r = RunEdited(*c, [](deck::CheckRequest& q) { q.component_id = 0.0; });
  EXPECT_EQ(Join(r.summary.messages),
            "CAPACITY AND COMPONENT ID BOTH ZERO; SKIP REQUEST FOR LINE 1 (CHEK subanalysis, LINE "
            "record 1): give CAPY (word 5) or CMPID (word 6)\n");
  ASSERT_EQ(r.checks.size(), 1u);
  EXPECT_TRUE(r.checks[0].skipped);

  // The deck reader reports the same condition in a deck, at the record.
  auto bad = Load(DeckA("INVE;1\n", "    LINE,1,0\n"), false);
  EXPECT_NE(bad->diags.FormatAll().find("CAPACITY AND COMPONENT ID BOTH ZERO"), std::string::npos);
}

TEST(CheckTest, NoInventoryCodesNeedACapacity) {
  auto c = Load(DeckA("INVE;1\n", "    ANCH,1,4,,1000\n"));
  ASSERT_TRUE(c->built);
  const CheckResult r = RunEdited(*c, [](deck::CheckRequest& q) {
    q.capacity.reset();
    q.component_id = 500.0;
  });
  EXPECT_EQ(Join(r.summary.messages),
            "INVALID COMPONENT TYPE; SKIP REQUEST FOR ANCH 1 (CHEK subanalysis, ANCH record 1): "
            "component code 4 (IMBEDMENT) has no inventory: give the capacity CAPY (word 5)\n");
}

TEST(CheckTest, NoBottomFactorCode) {
  auto c = Load(DeckA("INVE;1\n", "    ANCH,1,1,1,,3000\n"));
  ASSERT_TRUE(c->built);
  const CheckResult r = RunEdited(*c, [](deck::CheckRequest& q) { q.bottom.reset(); });
  EXPECT_EQ(Join(r.summary.messages),
            "NO BOTTOM FACTOR CODE; SKIP REQUEST FOR ANCH 1 (CHEK subanalysis, ANCH record 1): an "
            "inventory anchor needs the bottom factor code JCODE (word 4, 1 to 5)\n");
}

TEST(CheckTest, NoInveRecordNoInventory) {
  auto c = Load(DeckA("", "    LINE,1,0,,,1.0\n    LINE,1,0,,90000\n"));
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(Join(r.summary.messages),
            "NO INVENTORY; SKIP REQUEST FOR LINE 1 (CHEK subanalysis, LINE record 1): the "
            "inventory is used only when the INVE record is given (section 6.9 note 2); give "
            "INVE or the capacity CAPY (word 5)\n");
  ASSERT_EQ(r.checks.size(), 2u);
  ExpectCheck(r.checks[1], 5000, 90000, 1.0, true, "given capacity");
}

TEST(CheckTest, AnchorAndBuoyChecksNeedGravity) {
  const std::string text =
      "NO GRAVITY;\nPROB;2,1,0\nMATE;1,,.1,0,W9,1.E6,1\nINVE;1\n"
      "NODE\n1,,0,0,0,1,1,1\n2,,100,0,0,1,1,1\n"
      "ELEM\n1,1,2,,1,W8,0,700\n"
      "CHEK\n    ANCH,1,1,1,,3000\n    LINE,1,0,,,1.0\n    DONE\nEND\n";
  auto c = Load(text);
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(Join(r.summary.messages),
            "ANCHOR AND BUOY CHECKS NEED GRAVITY; SKIP REQUEST FOR ANCH 1 (CHEK subanalysis, ANCH "
            "record 1): the problem has no gravity (PROB IDIR = 0), so no vertical direction\n");
  ASSERT_EQ(r.checks.size(), 2u);
  ExpectCheck(r.checks[1], 700, 84500, 1.0, true, "line without gravity");
}

TEST(CheckTest, InactiveLine) {
  // Element 2's nodes coincide: it starts inactive (a payout element waiting for mitosis).
  const std::string text =
      "INACTIVE;\nPROB;3,2,-2\nMATE;1,,.1,0,W9,1.E6,1\nINVE;1\n"
      "NODE\n1,,0,0,0,1,1,1\n2,,100,0,0,1,1,1\n3,,100,0,0,1,1,1\n"
      "ELEM\n1,1,2,,1,W8,0,700\n2,2,3,,1\n"
      "CHEK\n    LINE,2,0,,,1.0\n    DONE\nEND\n";
  auto c = Load(text);
  ASSERT_TRUE(c->built);
  ASSERT_FALSE(c->built->state.active[1]);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(Join(r.summary.messages),
            "LINE 2 IS NOT ACTIVE; SKIP REQUEST FOR LINE 2 (CHEK subanalysis, LINE record 1): the "
            "element takes no part in the present state (payout)\n");
}

TEST(CheckTest, ConfAndFreq) {
  auto c = Load(DeckA("INVE;1\n", "    CONF,2\n    LINE,1,0,,,1.0\n"));
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(Join(r.summary.messages),
            "CONF (WAVE HEADING SET 2) IGNORED: the previous subanalysis is not FREQ (section "
            "7.4.1); the present state is checked (CHEK subanalysis, CONF record)\n");
  ASSERT_EQ(r.checks.size(), 1u);
  EXPECT_FALSE(r.checks[0].skipped);
  // The same as a warning at the CONF record (line 15).
  deck::Diagnostics diags("t.sdn");
  CheckContext with_diags;
  with_diags.diags = &diags;
  RunLast(*c, with_diags);
  EXPECT_EQ(diags.FormatAll(),
            "t.sdn:15:5: warning: CHEK subanalysis, CONF record: CONF (WAVE HEADING SET 2) "
            "IGNORED: the previous subanalysis is not FREQ (section 7.4.1)\n");

  CheckContext after_freq;
  after_freq.previous = deck::SaoType::kFreq;
  EXPECT_EQ(Join(RunLast(*c, after_freq).summary.messages),
            "CONF (WAVE HEADING SET 2) IGNORED: FREQ is not supported yet, so there are no "
            "dynamic tensions; the present state is checked (CHEK subanalysis, CONF record)\n");

  auto plain = Load(DeckA("INVE;1\n", "    LINE,1,0,,,1.0\n"));
  ASSERT_TRUE(plain->built);
  EXPECT_EQ(Join(RunLast(*plain, after_freq).summary.messages),
            "FREQ IS NOT SUPPORTED YET: no dynamic tensions; the present state is checked (CHEK "
            "subanalysis)\n");
}

TEST(CheckTest, StateThatDoesNotFitTheModelFails) {
  auto c = Load(DeckA("INVE;1\n", "    LINE,1,0,,,1.0\n"));
  ASSERT_TRUE(c->built);
  model::State s = c->built->state;
  s.tensions.resize(5);
  const CheckResult r = RunChecks(c->model(), c->sao(1), CheckContext(), s);
  EXPECT_EQ(r.summary.status, solve::SolveStatus::kFailed);
  EXPECT_EQ(Join(r.summary.messages),
            "CHEK subanalysis: the state does not fit the model (3 nodes, 1 elements)\n");
}

TEST(CheckTest, ReportTable) {
  auto c = Load(DeckA("INVE;1\n",
                      "    ANCH,1,1,1,,3000,1.5\n"
                      "    ANCH,2,1,1,,3000\n"
                      "    LINE,1,5,,4000\n"));
  ASSERT_TRUE(c->built);
  const CheckResult r = RunLast(*c);
  EXPECT_EQ(CheckTable(r),
            "COMPONENT ADEQUACY CHECK\n"
            "TYPE      ID  COMPONENT                   CMPID LINES       DEMAND     CAPACITY  "
            "SAFAC    RATIO  VERDICT\n"
            "ANCH       1  NAVY STD STOCKLESS           3000     1         3000        21000    "
            "1.5        7  ADEQUATE\n"
            "      BOTTOM FACTOR 1 FOR CODE 1 (COMPACTED SAND): manual appendix D: the inventory "
            "holding powers are for firm sand\n"
            "ANCH       2  NAVY STD STOCKLESS           3000     1            -            -      "
            "1        -  SKIPPED\n"
            "      ANCHOR NOT ON BOTTOM AT NODE 2; SKIP REQUEST FOR ANCH 2 (CHEK subanalysis, ANCH "
            "record 2)\n"
            "LINE       1  OTHER LINE                      -     -         5000         4000      "
            "1      0.8  INADEQUATE\n");
}

// ---------------------------------------------------------------------------------------------
// The inventory (appendix D).

TEST(InventoryTest, SizesOfTheTables) {
  const Inventory& inv = StandardInventory();
  ASSERT_EQ(inv.anchors.size(), 3u);
  EXPECT_EQ(inv.anchors[0].entries.size(), 13u);
  EXPECT_EQ(inv.anchors[1].entries.size(), 16u);
  EXPECT_EQ(inv.anchors[2].entries.size(), 6u);
  EXPECT_EQ(inv.chain.size(), 31u);
  EXPECT_EQ(inv.bar_riser_buoys.size(), 5u);
  EXPECT_EQ(inv.hawsers.size(), 23u);
  // First and last rows of each table, as appendix D prints them.
  EXPECT_EQ(inv.anchors[0].entries.back().weight, 40000.0);
  EXPECT_EQ(inv.anchors[0].entries.back().holding_power, 280000.0);
  EXPECT_EQ(inv.anchors[1].entries.back().holding_power, 153580.0);
  EXPECT_EQ(inv.anchors[2].entries.back().stock_number, "2CF2040-801-7938");
  EXPECT_EQ(inv.chain.back().size, 4.5);
  EXPECT_EQ(inv.chain.back().strength, 1452930.0);
  EXPECT_EQ(inv.chain.back().weight_per_length, 198.3333);
  EXPECT_EQ(inv.bar_riser_buoys.back().stock_number, "C2050-264-44981");
  EXPECT_EQ(inv.hawsers.back().size, 5.0);
  EXPECT_EQ(inv.hawsers.back().strength[3], 500000.0);
  EXPECT_EQ(inv.hawsers.back().weight_per_100_length[2], 788.0);
}

TEST(InventoryTest, LookUps) {
  const Inventory& inv = StandardInventory();
  EXPECT_EQ(FindAnchor(inv, deck::AnchorType::kNavyStockless, 14500)->holding_power, 101500.0);
  EXPECT_EQ(FindAnchor(inv, deck::AnchorType::kMushroom, 3000), nullptr);
  EXPECT_EQ(FindChain(inv, 2.375)->strength, 446660.0);
  EXPECT_EQ(FindHawser(inv, 1.3125)->strength[0], 54000.0);
  EXPECT_EQ(FindHawser(inv, 1.3), nullptr);  // 1% off: not 1.3125
  EXPECT_EQ(FindBuoy(inv, 9.5)->max_buoyancy, 10445.0);
  EXPECT_EQ(CountBuoys(inv, 10.5), 2);
  EXPECT_EQ(CountBuoys(inv, 9.5), 1);
}

TEST(InventoryTest, ListingAsAppendixDShowsIt) {
  const std::string s = InventoryListing(StandardInventory());
  auto has = [&](const std::string& line) {
    EXPECT_NE(s.find("\n" + line + "\n"), std::string::npos) << line;
  };
  EXPECT_EQ(
      s.rfind("C O M P O N E N T   I N V E N T O R Y\n\nANCHOR TYPE = NAVY STD STOCKLESS\n", 0),
      0u);
  has("      WEIGHT    FED. STOCK NO.      HOLD. POWER (FIRM SAND)");
  has("  .30000E+04    C2040-516-7758      .21000E+05");
  has("  .14500E+05    C2040-272-2246      .10150E+06");
  has("ANCHOR TYPE = NAVSHIP(LWT)");
  has("  .10000E+03    H2040-377-8600      .28374E+04");
  has("ANCHOR TYPE = NAVFAC STATO");
  has("  .20000E+03    2CF2040-800-9659    .40000E+04");
  has("STEEL STUD-LINK CHAIN");
  has("     .7500      48550.         5.5556");
  has("    4.5000    1452930.       198.3333");
  has("B U O Y   D A T A");
  has("BUOY TYPE = BAR RISER CHAIN");
  has("   6.53125    4.03125      2200.          3562.          4300.  C2050-223-3657");
  has("H A W S E R   D A T A");
  has("   .5000     8300.        6.60     7500.        5.90     7500.        7.90     6300.  "
      "      6.40");
  has("  1.0625    36500.       31.00    33200.       28.00    33200.       37.00        0.  "
      "       .10");
  // One line per entry plus the headings.
  int lines = 0;
  for (char ch : s) lines += ch == '\n';
  EXPECT_EQ(lines, 1 + 3 * 4 + 35 + 4 + 31 + 6 + 5 + 5 + 23);
}

}  // namespace
}  // namespace seadyn::analysis
