#pragma once
/// \file
/// The mooring component inventory of the CHEK subanalysis (User's Manual appendix D), as
/// data, its listing as appendix D prints it, and the anchor bottom factors (7.4.2 note 7).
///
/// Units are the inventory's own (appendix D): weights, buoyancies and strengths in pounds,
/// buoy dimensions in feet, chain and hawser sizes in inches, chain weight per foot, hawser
/// weight per 100 feet. The INVE record's factors (section 6.9, model::InventoryFactors)
/// convert them to the problem's units: FRCVY weights and strengths, FLNVY buoy dimensions and
/// lengths, FDIVY line diameters. A CHEK request's component identifier CMPID is given in
/// inventory units (7.4.2 word 6) and looked up here unconverted.
///
/// Everything here is immutable: StandardInventory() returns one shared constant table.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "seadyn/model/subanalysis.h"

namespace seadyn::analysis {

/// One anchor of an anchor table: its weight in air, federal stock number and holding power
/// in firm sand (appendix D's column "HOLD. POWER (FIRM SAND)").
struct AnchorInventoryEntry {
  double weight = 0.0;         ///< lb; the anchor's CMPID
  std::string stock_number;    ///< "FED. STOCK NO."
  double holding_power = 0.0;  ///< lb, firm sand
};

/// The anchors of one type (ICODE 1, 2 or 3 of an ANCH request).
struct AnchorInventoryTable {
  model::AnchorType type = model::AnchorType::kNavyStockless;
  std::string name;  ///< appendix D's "ANCHOR TYPE = ..." text, e.g. "NAVY STD STOCKLESS"
  std::vector<AnchorInventoryEntry> entries;
};

/// Steel stud-link chain (LINE ICODE 0).
struct ChainInventoryEntry {
  double size = 0.0;               ///< in (nominal bar diameter); the chain's CMPID
  double strength = 0.0;           ///< lb (breaking strength)
  double weight_per_length = 0.0;  ///< lb/ft
};

/// Bar riser chain buoys (BUOY ICODE 1).
struct BuoyInventoryEntry {
  double outside_diameter = 0.0;  ///< ft; the buoy's CMPID ("O. D.")
  double height = 0.0;            ///< ft
  double weight = 0.0;            ///< lb
  double nominal_buoyancy = 0.0;  ///< lb ("NOM. BUOYANCY")
  double max_buoyancy = 0.0;      ///< lb ("MAX. BUOYANCY")
  std::string stock_number;       ///< "FED. STOCK NO." as appendix D prints it
};

/// One hawser size with the four Samson braids (LINE ICODE 1-4, index ICODE - 1):
/// 2-in-1 nylon, 2-in-1 power braid, 2-in-1 stable braid, 12 strand Blue Streak.
/// Appendix D lists 12-strand Blue Streak 1.0625 in with strength 0 (not made in that size).
struct HawserInventoryEntry {
  double size = 0.0;                              ///< in (diameter); the hawser's CMPID
  std::array<double, 4> strength{};               ///< lb
  std::array<double, 4> weight_per_100_length{};  ///< lb per 100 ft
};

/// The whole inventory of appendix D.
struct Inventory {
  std::vector<AnchorInventoryTable> anchors;  ///< ICODE 1, 2, 3 in that order
  std::vector<ChainInventoryEntry> chain;
  std::vector<BuoyInventoryEntry> bar_riser_buoys;
  std::vector<HawserInventoryEntry> hawsers;
};

/// Appendix D of the manual, entry for entry (the listing's numbers exactly, including the
/// stock number "C2050-264-44981" as printed).
const Inventory& StandardInventory();

/// The inventory listing as appendix D shows it ("C O M P O N E N T   I N V E N T O R Y",
/// the three anchor tables, the chain, "B U O Y   D A T A", "H A W S E R   D A T A"), in
/// inventory units; numbers in appendix D's formats (".30000E+04", "1.1250", "48550.").
std::string InventoryListing(const Inventory& inventory);

/// Identifiers match when they agree to this relative tolerance (CMPID 6.53 finds the
/// 6.53125 ft buoy; 1.0 never finds 1.0625).
inline constexpr double kComponentIdTolerance = 1e-3;

/// Look-ups by identifier (inventory units); nullptr when the inventory has no such entry.
/// Anchors: types 1-3 only (4-6 have no inventory). Buoys: the first match in appendix D's
/// order (two buoys have O.D. 10.5 ft; the first, 6.5 ft high, is the one found).
const AnchorInventoryEntry* FindAnchor(const Inventory& inventory, model::AnchorType type,
                                       double weight);
const AnchorInventoryTable* FindAnchorTable(const Inventory& inventory, model::AnchorType type);
const ChainInventoryEntry* FindChain(const Inventory& inventory, double size);
const HawserInventoryEntry* FindHawser(const Inventory& inventory, double size);
const BuoyInventoryEntry* FindBuoy(const Inventory& inventory, double outside_diameter);
/// Number of buoys with that O.D. (2 for 10.5 ft), for the ambiguity note.
int CountBuoys(const Inventory& inventory, double outside_diameter);

// ---------------------------------------------------------------------------------------------
// Bottom factors (7.4.2 note 7, JCODE)

/// The factor by which an inventory anchor's firm-sand holding power is multiplied for the
/// bottom of JCODE, per anchor type (ICODE 1-3) and bottom code (1-5): factor[type - 1]
/// [code - 1], with where each factor came from (source[type - 1][code - 1]). nullopt: not
/// known; a request that needs it is skipped with a message naming the code (give CAPY, or
/// the factor on a CHEK BFAC record, model::BottomFactorRequest).
///
/// The manual does not print these factors; it cites NAVFAC DM-26 (Harbor and coastal
/// facilities, July 1968; manual reference 17) and the NCEL handbooks. What the default
/// table holds and where each number comes from:
///
/// | code | bottom (7.4.2 note 7)                      | factor | source                    |
/// | ---- | ------------------------------------------ | ------ | ------------------------- |
/// | 1    | compacted sand                             | 1.0    | manual appendix D (a)     |
/// | 2    | stiff dense clay                           | none   | not found (b)             |
/// | 3    | sticky clay of medium density (cohesive)   | none   | not found (b)             |
/// | 4    | soft mud (fluid), loose coarse sand, gravel| none   | not found (b)             |
/// | 5    | hard bottom (rock, shale, boulders)        | none   | not found (b)             |
///
/// (a) Appendix D's anchor tables give "HOLD. POWER (FIRM SAND)": the inventory values are
///     the holding powers in a firm (compacted) sand bottom, so code 1 multiplies them by 1
///     (a reading of the manual, not a number from DM-26).
/// (b) Not found in the sources the manual names: the DM-26 (1968) text and the NCEL
///     handbooks' tables of these five bottom classes were not in the public material searched
///     (not in the public sources searched: DM-26's later volumes
///     26.5/26.6 of 1985-86, UFC 4-159-03 and NCEL TDS 83-08R give size-dependent holding
///     curves for mud and sand, H = H_R (W/W_R)^b, not per-class factors). No number is made up:
///     these codes need CAPY or a factor on a BFAC record.
///
/// A candidate found but NOT adopted, because it is not one of the manual's sources and was
/// seen only second-hand: a boating article (waterwayguide.com, "Anchoring Blog: Anchor vs.
/// Sea Bottom vs. Fluke Angle") quotes R. S. Crenshaw Jr., "Naval Shiphandling" (U.S. Naval
/// Institute), for holding coefficients relative to firm sand: stiff dense clay 1.5, firm sand
/// 1, sticky clay 0.66, soft mud 0.33, coarse loose sand 0.33, gravel 0.33, hard (rock) bottom
/// 0, one value for all anchor types. Its classes are exactly the manual's five codes (code 4
/// groups the three 0.33 classes), so SEADYN's codes likely descend from that table; a user
/// who accepts it gives BFAC,2,1.5 / BFAC,3,.66 / BFAC,4,.33 / BFAC,5,0.
struct BottomFactors {
  std::array<std::array<std::optional<double>, 5>, 3> factor{};
  /// Where each known factor came from (results.json / the report): e.g. kAppendixDSource,
  /// "CHEK subanalysis, BFAC record 1 (line 14)"; empty when the factor is not known.
  std::array<std::array<std::string, 5>, 3> source{};

  /// The factor for an anchor type with inventory (1-3) and a bottom code; nullopt when not
  /// known or `type` has no inventory.
  std::optional<double> Get(model::AnchorType type, model::BottomType bottom) const;
  /// Where Get's factor came from; "" when not known or `type` has no inventory.
  std::string_view Source(model::AnchorType type, model::BottomType bottom) const;
  /// Sets one factor (>= 0; 0 is a bottom that holds nothing) and its source. Types without
  /// inventory (4-6) are ignored.
  void Set(model::AnchorType type, model::BottomType bottom, double value,
           std::string_view source = kCallerSource);

  /// The source of the default code-1 factors.
  static constexpr std::string_view kAppendixDSource =
      "manual appendix D: the inventory holding powers are for firm sand";
  /// The source of a factor set without one (a program, e.g. the node's service).
  static constexpr std::string_view kCallerSource = "supplied by the caller";
};

/// The default table above (code 1 = 1.0 for every inventory anchor type; codes 2-5 unknown).
BottomFactors DefaultBottomFactors();

/// "COMPACTED SAND", "STIFF DENSE CLAY", "STICKY CLAY OF MEDIUM DENSITY", "SOFT MUD, LOOSE
/// COARSE SAND, GRAVEL", "HARD BOTTOM (ROCK, SHALE, BOULDERS)".
std::string_view BottomName(model::BottomType bottom);

/// The component names (7.4.2 note 6) in upper case: "NAVY STD STOCKLESS", "NAVSHIPS
/// LIGHTWEIGHT", "NAVFAC STATO", "IMBEDMENT", "STOCK (ADMIRALTY)", "MUSHROOM"; "BAR RISER
/// CHAIN", "SPHERICAL OR OTHER"; "CHAIN", "2-IN-1 NYLON", "2-IN-1 POWER BRAID", "2-IN-1
/// STABLE BRAID", "BLUE STREAK", "OTHER LINE".
std::string_view ComponentName(model::AnchorType type);
std::string_view ComponentName(model::BuoyType type);
std::string_view ComponentName(model::LineType type);

}  // namespace seadyn::analysis
