#include "seadyn/analysis/inventory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace seadyn::analysis {
namespace {

// Appendix D, "C O M P O N E N T   I N V E N T O R Y", transcribed entry for entry (weights,
// buoyancies and strengths lb; buoy dimensions ft; chain and hawser sizes in; chain lb/ft,
// hawser lb per 100 ft).
Inventory MakeStandardInventory() {
  Inventory inv;
  inv.anchors = {
      {model::AnchorType::kNavyStockless,
       "NAVY STD STOCKLESS",
       {
           {.30000E+04, "C2040-516-7758", .21000E+05},
           {.50000E+04, "C2040-516-7757", .35000E+05},
           {.60000E+04, "C2040-516-7756", .42000E+05},
           {.70000E+04, "C2040-516-7755", .49000E+05},
           {.90000E+04, "C2040-516-7754", .63000E+05},
           {.10000E+05, "C2040-272-2244", .70000E+05},
           {.13000E+05, "C2040-272-2245", .91000E+05},
           {.14500E+05, "C2040-272-2246", .10150E+06},
           {.18000E+05, "C2040-516-7753", .12600E+06},
           {.20000E+05, "C2040-272-2247", .14000E+06},
           {.25000E+05, "C2040-272-2242", .17500E+06},
           {.30000E+05, "C2040-272-2243", .21000E+06},
           {.40000E+05, "C2040-277-2423", .28000E+06},
       }},
      {model::AnchorType::kNavshipsLightweight,
       "NAVSHIP(LWT)",
       {
           {.10000E+03, "H2040-377-8600", .28374E+04},
           {.15000E+03, "H2040-377-8601", .39565E+04},
           {.20000E+03, "H2040-377-8602", .50091E+04},
           {.30000E+03, "H2040-377-8603", .69848E+04},
           {.50000E+03, "H2040-377-8604", .10619E+05},
           {.75000E+03, "H2040-377-8605", .14807E+05},
           {.10000E+04, "H2040-377-8606", .18746E+05},
           {.15000E+04, "H2040-377-8607", .26140E+05},
           {.20000E+04, "H2040-377-8608", .33095E+05},
           {.25000E+04, "H2040-377-8609", .39740E+05},
           {.30000E+04, "H2040-377-8610", .46148E+05},
           {.40000E+04, "H2040-377-8611", .58426E+05},
           {.50000E+04, "H2040-378-5633", .70157E+05},
           {.60000E+04, "H2040-378-5634", .81470E+05},
           {.10000E+05, "H2040-377-8612", .12385E+06},
           {.13000E+05, "H2040-377-8613", .15358E+06},
       }},
      {model::AnchorType::kNavfacStato,
       "NAVFAC STATO",
       {
           {.20000E+03, "2CF2040-800-9659", .40000E+04},
           {.30000E+04, "2CF2040-702-7864", .60000E+05},
           {.60000E+04, "2CF2040-702-6785", .12000E+06},
           {.90000E+04, "2CF2040-702-6786", .18000E+06},
           {.12000E+05, "2CF2040-702-6787", .24000E+06},
           {.15000E+05, "2CF2040-801-7938", .30000E+06},
       }},
  };
  // STEEL STUD-LINK CHAIN: SIZE, STRENGTH, WEIGHT/LENGTH.
  inv.chain = {
      {.7500, 48550., 5.5556},      {.8750, 65280., 7.7778},      {1.0000, 84500., 9.4444},
      {1.1250, 106080., 12.2222},   {1.2500, 130070., 15.0000},   {1.3750, 156330., 17.7778},
      {1.5000, 185060., 21.1111},   {1.6250, 216030., 24.4444},   {1.7500, 249210., 28.3333},
      {1.8750, 284540., 32.7778},   {2.0000, 322000., 36.6667},   {2.1250, 361530., 41.1111},
      {2.2500, 403100., 46.6667},   {2.3750, 446660., 51.6667},   {2.5000, 492190., 57.7778},
      {2.6250, 539620., 63.3333},   {2.7500, 588930., 70.0000},   {2.8750, 640070., 76.6667},
      {3.0000, 693000., 83.3333},   {3.1250, 747680., 91.1111},   {3.2500, 804070., 98.3333},
      {3.3750, 862130., 106.1111},  {3.5000, 921810., 114.4444},  {3.6250, 983080., 122.7778},
      {3.7500, 1045900., 131.1111}, {3.8750, 1110210., 140.0000}, {4.0000, 1176000., 148.8889},
      {4.1250, 1234200., 158.8889}, {4.2500, 1311790., 170.0000}, {4.3750, 1381330., 183.8889},
      {4.5000, 1452930., 198.3333},
  };
  // BUOY TYPE = BAR RISER CHAIN: O. D., HEIGHT, WEIGHT, NOM. BUOYANCY, MAX. BUOYANCY, FED.
  // STOCK NO. (the last stock number has a digit too many in the manual; kept as printed).
  inv.bar_riser_buoys = {
      {6.53125, 4.03125, 2200., 3562., 4300., "C2050-223-3657"},
      {7.03125, 5.03125, 2500., 5835., 7518., "C2050-264-4497"},
      {9.50000, 5.00000, 7700., 7420., 10445., "C2050-223-3665"},
      {10.50000, 6.50000, 9600., 14414., 20879., "C2050-223-3662"},
      {10.50000, 7.50000, 10100., 17608., 25921., "C2050-264-44981"},
  };
  // H A W S E R   D A T A: SIZE; STRENGTH of 2-IN-1 NYLON, 2-IN-1 POWER BRAID, 2-IN-1 STABL
  // BRAID, 12 ST. BLUESTREAK; then their WEIGHT/100L.
  inv.hawsers = {
      {.5000, {8300., 7500., 7500., 6300.}, {6.60, 5.90, 7.90, 6.40}},
      {.7500, {18000., 16000., 16000., 13600.}, {15.00, 13.00, 18.00, 14.00}},
      {1.0000, {31300., 28400., 28400., 23500.}, {26.00, 24.00, 32.00, 25.00}},
      {1.0625, {36500., 33200., 33200., 0.}, {31.00, 28.00, 37.00, .10}},
      {1.1250, {42000., 38000., 38000., 31500.}, {36.00, 32.00, 43.00, 33.00}},
      {1.2500, {47700., 43600., 43600., 36000.}, {41.00, 37.00, 49.00, 38.00}},
      {1.3125, {54000., 49000., 49000., 40600.}, {47.00, 42.00, 56.00, 44.00}},
      {1.5000, {67500., 61400., 61400., 50800.}, {60.00, 53.00, 71.00, 55.00}},
      {1.6250, {82600., 75000., 75000., 62200.}, {74.00, 66.00, 88.00, 68.00}},
      {1.7500, {99000., 90000., 90000., 74400.}, {89.00, 80.00, 106.00, 82.00}},
      {2.0000, {117000., 106000., 106000., 86000.}, {106.00, 95.00, 126.00, 99.00}},
      {2.1250, {136000., 124000., 124000., 102000.}, {124.00, 111.00, 148.00, 115.00}},
      {2.2500, {156000., 142000., 142000., 117000.}, {144.00, 129.00, 172.00, 134.00}},
      {2.5000, {179000., 162000., 162000., 134000.}, {165.00, 148.00, 197.00, 153.00}},
      {2.6250, {202000., 183000., 183000., 151000.}, {188.00, 168.00, 224.00, 175.00}},
      {2.7500, {226000., 205000., 205000., 170000.}, {212.00, 190.00, 253.00, 197.00}},
      {3.0000, {252000., 229000., 229000., 190000.}, {238.00, 213.00, 284.00, 222.00}},
      {3.2500, {308000., 280000., 280000., 232000.}, {294.00, 263.00, 350.00, 274.00}},
      {3.6250, {369000., 336000., 336000., 278000.}, {356.00, 318.00, 424.00, 332.00}},
      {4.0000, {436000., 396000., 396000., 327000.}, {423.00, 379.00, 504.00, 395.00}},
      {4.2500, {504000., 461000., 461000., 381000.}, {497.00, 444.00, 592.00, 463.00}},
      {4.6250, {586000., 531000., 531000., 439000.}, {576.00, 515.00, 686.00, 537.00}},
      {5.0000, {666000., 606000., 606000., 500000.}, {662.00, 592.00, 788.00, 617.00}},
  };
  return inv;
}

bool Matches(double a, double b) {
  return std::abs(a - b) <= kComponentIdTolerance * std::max(std::abs(a), std::abs(b));
}

/// Fortran E12.5 without the leading zero: ".30000E+04".
std::string FortranE(double v) {
  if (v == 0.0) return ".00000E+00";
  int exponent = static_cast<int>(std::floor(std::log10(std::abs(v)))) + 1;
  double mantissa = v / std::pow(10.0, exponent);
  // Rounding to five digits can carry into a sixth (0.999995 -> 1.00000).
  if (std::abs(mantissa) >= 0.999995) {
    mantissa /= 10.0;
    ++exponent;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5f", mantissa);
  std::string m = buf;
  if (m.rfind("0.", 0) == 0) m.erase(0, 1);
  if (m.rfind("-0.", 0) == 0) m.erase(1, 1);
  std::snprintf(buf, sizeof buf, "E%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
  return m + buf;
}

/// Fortran F format with `decimals` digits and no leading zero: ".7500", "48550.".
std::string FortranF(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (decimals == 0) return s + ".";  // "48550.", "0."
  if (s.rfind("0.", 0) == 0) s.erase(0, 1);
  if (s.rfind("-0.", 0) == 0) s.erase(1, 1);
  return s;
}

std::string Pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}

std::string PadRight(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

}  // namespace

const Inventory& StandardInventory() {
  static const Inventory kInventory = MakeStandardInventory();
  return kInventory;
}

const AnchorInventoryTable* FindAnchorTable(const Inventory& inventory, model::AnchorType type) {
  for (const AnchorInventoryTable& t : inventory.anchors) {
    if (t.type == type) return &t;
  }
  return nullptr;
}

const AnchorInventoryEntry* FindAnchor(const Inventory& inventory, model::AnchorType type,
                                       double weight) {
  const AnchorInventoryTable* t = FindAnchorTable(inventory, type);
  if (t == nullptr) return nullptr;
  for (const AnchorInventoryEntry& e : t->entries) {
    if (Matches(e.weight, weight)) return &e;
  }
  return nullptr;
}

const ChainInventoryEntry* FindChain(const Inventory& inventory, double size) {
  for (const ChainInventoryEntry& e : inventory.chain) {
    if (Matches(e.size, size)) return &e;
  }
  return nullptr;
}

const HawserInventoryEntry* FindHawser(const Inventory& inventory, double size) {
  for (const HawserInventoryEntry& e : inventory.hawsers) {
    if (Matches(e.size, size)) return &e;
  }
  return nullptr;
}

const BuoyInventoryEntry* FindBuoy(const Inventory& inventory, double outside_diameter) {
  for (const BuoyInventoryEntry& e : inventory.bar_riser_buoys) {
    if (Matches(e.outside_diameter, outside_diameter)) return &e;
  }
  return nullptr;
}

int CountBuoys(const Inventory& inventory, double outside_diameter) {
  int n = 0;
  for (const BuoyInventoryEntry& e : inventory.bar_riser_buoys) {
    if (Matches(e.outside_diameter, outside_diameter)) ++n;
  }
  return n;
}

std::string InventoryListing(const Inventory& inventory) {
  std::string s = "C O M P O N E N T   I N V E N T O R Y\n";
  for (const AnchorInventoryTable& t : inventory.anchors) {
    s += "\nANCHOR TYPE = " + t.name + "\n\n";
    s += "      WEIGHT    FED. STOCK NO.      HOLD. POWER (FIRM SAND)\n";
    for (const AnchorInventoryEntry& e : t.entries) {
      s += Pad(FortranE(e.weight), 12) + "    " + PadRight(e.stock_number, 20) +
           FortranE(e.holding_power) + "\n";
    }
  }
  s += "\nSTEEL STUD-LINK CHAIN\n\n";
  s += "      SIZE    STRENGTH  WEIGHT/LENGTH\n";
  for (const ChainInventoryEntry& e : inventory.chain) {
    s += Pad(FortranF(e.size, 4), 10) + Pad(FortranF(e.strength, 0), 12) +
         Pad(FortranF(e.weight_per_length, 4), 15) + "\n";
  }
  s += "\nB U O Y   D A T A\n\nBUOY TYPE = BAR RISER CHAIN\n\n";
  s += "     O. D.     HEIGHT     WEIGHT  NOM. BUOYANCY  MAX. BUOYANCY  FED. STOCK NO.\n";
  for (const BuoyInventoryEntry& e : inventory.bar_riser_buoys) {
    s += Pad(FortranF(e.outside_diameter, 5), 10) + Pad(FortranF(e.height, 5), 11) +
         Pad(FortranF(e.weight, 0), 11) + Pad(FortranF(e.nominal_buoyancy, 0), 15) +
         Pad(FortranF(e.max_buoyancy, 0), 15) + "  " + e.stock_number + "\n";
  }
  s += "\nH A W S E R   D A T A\n\n";
  s += "          2-IN-1 NYLON          2-IN-1 POWER BRAID    2-IN-1 STABL BRAID    "
       "12 ST. BLUESTREAK\n";
  s += "    SIZE";
  for (int k = 0; k < 4; ++k) s += "  STRENGTH WEIGHT/100L";
  s += "\n";
  for (const HawserInventoryEntry& e : inventory.hawsers) {
    s += Pad(FortranF(e.size, 4), 8);
    for (int k = 0; k < 4; ++k) {
      s += Pad(FortranF(e.strength[static_cast<std::size_t>(k)], 0), 10) +
           Pad(FortranF(e.weight_per_100_length[static_cast<std::size_t>(k)], 2), 12);
    }
    s += "\n";
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// Bottom factors

std::optional<double> BottomFactors::Get(model::AnchorType type, model::BottomType bottom) const {
  const int t = static_cast<int>(type);
  const int b = static_cast<int>(bottom);
  if (t < 1 || t > 3 || b < 1 || b > 5) return std::nullopt;
  return factor[static_cast<std::size_t>(t - 1)][static_cast<std::size_t>(b - 1)];
}

std::string_view BottomFactors::Source(model::AnchorType type, model::BottomType bottom) const {
  const int t = static_cast<int>(type);
  const int b = static_cast<int>(bottom);
  if (t < 1 || t > 3 || b < 1 || b > 5) return {};
  return source[static_cast<std::size_t>(t - 1)][static_cast<std::size_t>(b - 1)];
}

void BottomFactors::Set(model::AnchorType type, model::BottomType bottom, double value,
                        std::string_view from) {
  const int t = static_cast<int>(type);
  const int b = static_cast<int>(bottom);
  if (t < 1 || t > 3 || b < 1 || b > 5) return;
  factor[static_cast<std::size_t>(t - 1)][static_cast<std::size_t>(b - 1)] = value;
  source[static_cast<std::size_t>(t - 1)][static_cast<std::size_t>(b - 1)] = std::string(from);
}

BottomFactors DefaultBottomFactors() {
  BottomFactors f;
  // Code 1, compacted sand: 1.0. Source: the manual, appendix D: the inventory's holding
  // powers are "HOLD. POWER (FIRM SAND)", i.e. already the values for a compacted (firm) sand
  // bottom (reading). Codes 2-5: not found in the public sources the manual cites (NAVFAC
  // DM-26, 1968; the NCEL handbooks): left unknown, never guessed (inventory.h, which also
  // records the second-hand Crenshaw table found and not adopted).
  for (model::AnchorType t :
       {model::AnchorType::kNavyStockless, model::AnchorType::kNavshipsLightweight,
        model::AnchorType::kNavfacStato}) {
    f.Set(t, model::BottomType::kCompactedSand, 1.0, BottomFactors::kAppendixDSource);
  }
  return f;
}

std::string_view BottomName(model::BottomType bottom) {
  switch (bottom) {
    case model::BottomType::kCompactedSand:
      return "COMPACTED SAND";
    case model::BottomType::kStiffDenseClay:
      return "STIFF DENSE CLAY";
    case model::BottomType::kStickyClay:
      return "STICKY CLAY OF MEDIUM DENSITY";
    case model::BottomType::kSoftMud:
      return "SOFT MUD, LOOSE COARSE SAND, GRAVEL";
    case model::BottomType::kHardBottom:
      return "HARD BOTTOM (ROCK, SHALE, BOULDERS)";
  }
  return "?";
}

std::string_view ComponentName(model::AnchorType type) {
  switch (type) {
    case model::AnchorType::kNavyStockless:
      return "NAVY STD STOCKLESS";
    case model::AnchorType::kNavshipsLightweight:
      return "NAVSHIPS LIGHTWEIGHT";
    case model::AnchorType::kNavfacStato:
      return "NAVFAC STATO";
    case model::AnchorType::kImbedment:
      return "IMBEDMENT";
    case model::AnchorType::kStock:
      return "STOCK (ADMIRALTY)";
    case model::AnchorType::kMushroom:
      return "MUSHROOM";
  }
  return "?";
}

std::string_view ComponentName(model::BuoyType type) {
  switch (type) {
    case model::BuoyType::kBarRiserChain:
      return "BAR RISER CHAIN";
    case model::BuoyType::kSpherical:
      return "SPHERICAL OR OTHER";
  }
  return "?";
}

std::string_view ComponentName(model::LineType type) {
  switch (type) {
    case model::LineType::kChain:
      return "CHAIN";
    case model::LineType::kNylon2in1:
      return "2-IN-1 NYLON";
    case model::LineType::kPowerBraid:
      return "2-IN-1 POWER BRAID";
    case model::LineType::kStableBraid:
      return "2-IN-1 STABLE BRAID";
    case model::LineType::kBlueStreak:
      return "BLUE STREAK";
    case model::LineType::kOther:
      return "OTHER LINE";
  }
  return "?";
}

}  // namespace seadyn::analysis
