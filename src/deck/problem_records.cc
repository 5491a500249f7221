#include "seadyn/deck/problem_records.h"

#include <cmath>
#include <limits>
#include <utility>

#include "seadyn/common/format.h"
#include "seadyn/deck/keywords.h"
#include "seadyn/deck/record_reader.h"

namespace seadyn::deck {

const std::vector<std::string_view>& DataSetKeywords() {
  // A function-local constant (not mutable state): the flags in DataSet order.
  static const std::vector<std::string_view> kKeywords = {"BLOC", "BODY", "ELEM", "FLOW", "FLUI",
                                                          "INVE", "LIMI", "LINE", "LLOC", "MATE",
                                                          "NODE", "SHIP", "STRU", "TENS", "TFUN"};
  return kKeywords;
}

std::string_view Keyword(DataSet set) { return DataSetKeywords()[static_cast<std::size_t>(set)]; }

ConstraintKind ConstraintKindOf(int code) {
  switch (code) {
    case 1:
      return ConstraintKind::kFixed;
    case 2:
      return ConstraintKind::kPayout;
    case 3:
      return ConstraintKind::kFixedPermanent;
    default:
      return code > 3 ? ConstraintKind::kSlave : ConstraintKind::kFree;
  }
}

namespace {

// Word counts of the record tables (section 6).
constexpr int kProbWords = 8;
constexpr int kRestWords = 15;
constexpr int kBlocWords = 5;
constexpr int kBodyWords = 10;
constexpr int kElemWords = 11;
constexpr int kFlowWords = 12;
constexpr int kFluiWords = 4;
constexpr int kInveWords = 4;
constexpr int kLimiWords = 9;  // 5 of the manual, 6 to 9 our elastic seabed
constexpr int kLineWords = 10;
constexpr int kLlocWords = 4;
constexpr int kNodeWords = 9;
constexpr int kShipWords = 28;  // 23 of 6.15 and our words 24-28 (doc/extensions.md)
constexpr int kStruWords = 1 + kMaxStrumElements;
constexpr int kTensWords = 5;
constexpr int kTfunWords = 22;
constexpr int kMaxFluids = 2;  // appendix J: a program-logic limit, kept

constexpr double kDefaultGravity = 32.17;  // ft/s^2, PROB word 7

std::string Num(int v) { return std::to_string(v); }

// Reports "<label>, word N (NAME): invalid value V (allowed: ...)".
void InvalidCode(RecordReader& r, int word, std::string_view name, int value,
                 const std::string& allowed) {
  r.Error(word, name, "invalid value " + Num(value) + " (allowed: " + allowed + ")");
}

// The word as an integer, without reporting anything: used to size a record (MATE IE,
// STRU ISTRNG) before the RecordReader is constructed. Returns `fallback` for anything that
// is not a plain integer (the reader reports it afterwards).
int PeekInt(const RawRecord& rec, int word, int fallback) {
  const Word* w = rec.Find(word);
  if (w == nullptr || w->empty()) return 0;
  if (w->kind != WordKind::kNumber || w->number != std::floor(w->number) ||
      std::fabs(w->number) > 1e6) {
    return fallback;
  }
  return static_cast<int>(w->number);
}

// True when word `word` was written but is not an integer: RecordReader::IntOr has already
// reported it, so no second message is wanted.
bool BadInteger(const RawRecord& rec, int word) {
  const Word* w = rec.Find(word);
  return w != nullptr && !w->empty() &&
         (w->kind != WordKind::kNumber || w->number != std::floor(w->number) ||
          std::fabs(w->number) > static_cast<double>(std::numeric_limits<int>::max()));
}

// True when word `word` was written but is not a number (RealOr has reported it).
bool BadNumber(const RawRecord& rec, int word) {
  const Word* w = rec.Find(word);
  return w != nullptr && !w->empty() && w->kind != WordKind::kNumber;
}

// A required positive integer (an identifier: node, element, material, table number).
// Absent, zero or negative is an error; returns 0 then.
int RequiredId(RecordReader& r, int word, std::string_view name, std::string_view what) {
  const int v = r.IntOr(word, name, 0);
  if (v > 0) return v;
  if (!BadInteger(r.record(), word)) {
    r.Error(word, name,
            "expected a positive " + std::string(what) + ", found " +
                DescribeWord(r.record().Find(word)));
  }
  return 0;
}

// An optional identifier: absent or zero gives `def`; negative is an error.
int OptionalId(RecordReader& r, int word, std::string_view name, std::string_view what, int def) {
  const int v = r.Int(word, name, def);
  if (v < 0) {
    r.Error(word, name,
            "expected a positive " + std::string(what) + ", found " +
                DescribeWord(r.record().Find(word)));
    return def;
  }
  return v;
}

// A fluid medium number (1 or 2; default 1).
int Medium(RecordReader& r, int word, std::string_view name) {
  const int v = r.Int(word, name, 1);
  if (v < 1 || v > kMaxFluids) {
    InvalidCode(r, word, name, v, "1, 2; SEADYN allows two fluids");
    return 1;
  }
  return v;
}

// A length, diameter or similar that must not be negative.
double NonNegative(RecordReader& r, int word, std::string_view name, double def = 0.0) {
  const double v = r.Real(word, name, def);
  if (v < 0.0) {
    r.Error(word, name, "must not be negative, found " + DescribeWord(r.record().Find(word)));
    return def;
  }
  return v;
}

// ------------------------------------------------------------------------------------------

BlocRecord ParseBloc(RawRecord&& rec, int ordinal, Diagnostics* diags) {
  BlocRecord out;
  out.raw = std::move(rec);
  out.ordinal = ordinal;
  RecordReader r(out.raw, "BLOC", ordinal, kBlocWords, diags);
  out.body = RequiredId(r, 1, "LBODN", "body number");
  out.first_node = RequiredId(r, 2, "LBEG", "node number");
  // Note 3: words 3 and 4 are not needed for a single location.
  out.last_node = OptionalId(r, 3, "LEND", "node number", out.first_node);
  out.increment = r.Int(4, "LINC", 1);  // may be negative (LEND < LBEG)
  out.limit_set = OptionalId(r, 5, "LIMSET", "limit set number", 0);
  return out;
}

BodyRecord ParseBody(RawRecord&& rec, int ordinal, Diagnostics* diags) {
  BodyRecord out;
  out.raw = std::move(rec);
  out.ordinal = ordinal;
  RecordReader r(out.raw, "BODY", ordinal, kBodyWords, diags);
  out.number = RequiredId(r, 1, "I", "body table number");
  out.drag_code = r.IntOr(2, "IDRB", 0);
  out.buoyancy = r.Real(3, "ADM");
  out.diameter = NonNegative(r, 4, "DBU");
  out.length = NonNegative(r, 5, "BLEN");
  // BAMC: zero or absent takes the shape's default (the record-reader rule).
  out.added_mass_coefficient = r.Real(6, "BAMC", out.length > 0.0 ? 1.0 : 0.5);
  out.wind_drag = r.Real(7, "BWND");
  out.current_drag = r.Real(8, "BSCD");
  out.moment_of_inertia = r.Real(9, "BMOM");
  out.medium = Medium(r, 10, "MEDMB");
  return out;
}

ElemRecord ParseElem(RawRecord&& rec, int ordinal, Diagnostics* diags) {
  ElemRecord out;
  out.raw = std::move(rec);
  out.ordinal = ordinal;
  RecordReader r(out.raw, "ELEM", ordinal, kElemWords, diags);
  out.number = RequiredId(r, 1, "I", "element number");
  out.first_node = RequiredId(r, 2, "IT1", "node number");
  out.second_node = RequiredId(r, 3, "IT2", "node number");
  // Word 4 is not used.
  out.material = RequiredId(r, 5, "MAT", "material number");
  const int komp = r.IntOr(6, "KOMP", 0);
  switch (komp) {
    case 0:
      out.kind = ElementKind::kTensionOnly;
      break;
    case 1:
      out.kind = ElementKind::kCompression;
      break;
    case -1:
      out.kind = ElementKind::kCatenary;
      break;
    default:
      InvalidCode(r, 6, "KOMP", komp, "0 tension only, 1 compression, -1 catenary");
  }
  // KSKP: node increment of the elements generated before this record (note 1); 0 or
  // absent is 1 (the examples omit it for consecutive numbering). Negative is allowed.
  out.node_increment = r.Int(7, "KSKP", 1);
  out.initial_state_given = r.Given(8);
  const int isigo = r.IntOr(8, "ISIGO", 0);
  switch (isigo) {
    case 0:
      out.initial_state = InitialState::kEquilibrium;
      break;
    case 1:
      out.initial_state = InitialState::kUnstretched;
      break;
    case 2:
      out.initial_state = InitialState::kGuessedDeformed;
      break;
    default:
      InvalidCode(r, 8, "ISIGO", isigo, "0 equilibrium, 1 unstretched, 2 guessed deformed state");
  }
  out.tension = r.Real(9, "SIG");
  const double dso = r.RealOr(10, "DSO", 0.0);
  if (dso < 0.0) {
    // Note 4 of 6.6: -N takes the length from the N-th catenary of the LINE records.
    if (dso == std::floor(dso) && dso >= -1e6) {
      out.catenary_line = static_cast<int>(-dso);
    } else {
      r.Error(10, "DSO",
              "expected an unstretched length or minus a LINE catenary number, found " +
                  DescribeWord(out.raw.Find(10)));
    }
  } else {
    out.unstretched_length = dso;
  }
  if (out.kind == ElementKind::kCatenary && dso == 0.0 && !BadNumber(out.raw, 10)) {
    r.Error(10, "DSO",
            "a catenary element (KOMP = -1) needs its unstretched length, found " +
                DescribeWord(out.raw.Find(10)));
  }
  out.medium = Medium(r, 11, "MEDIUM");
  return out;
}

FlowRecord ParseFlow(RawRecord&& rec, int ordinal, Diagnostics* diags) {
  FlowRecord out;
  out.raw = std::move(rec);
  out.ordinal = ordinal;
  RecordReader r(out.raw, "FLOW", ordinal, kFlowWords, diags);
  out.number = RequiredId(r, 1, "I", "flow-field number");
  const bool w2_bad = BadInteger(out.raw, 2);
  out.code = r.IntOr(2, "IFLCOD", 0);
  // Note 3: the only built-in field is 1 (uniform); negative codes call CURUSR.
  if (!w2_bad && (out.code == 0 || out.code > 1)) {
    InvalidCode(r, 2, "IFLCOD", out.code,
                "1 uniform velocity field, or a negative user flow-field number");
    out.code = 0;
  }
  for (int k = 0; k < 10; ++k) {
    out.parameters[static_cast<std::size_t>(k)] = r.Real(3 + k, "FLPAR" + Num(k + 1));
  }
  return out;
}

FluiRecord ParseFlui(RawRecord&& rec, int ordinal, Diagnostics* diags) {
  FluiRecord out;
  out.raw = std::move(rec);
  out.ordinal = ordinal;
  RecordReader r(out.raw, "FLUI", ordinal, kFluiWords, diags);
  // FDEPTH: zero is a valid surface coordinate, so "given" is tracked separately.
  out.surface = r.RealOr(1, "FDEPTH", 0.0);
  out.surface_given = r.Given(1);
  const int code = r.IntOr(2, "property code", 0);
  switch (code) {
    case 0:
      out.properties = FluidProperties::kGiven;
      break;
    case 1:
      out.properties = FluidProperties::kSeawater;
      break;
    case 2:
      out.properties = FluidProperties::kAir;
      break;
    default:
      InvalidCode(r, 2, "property code", code, "0 given in words 3 and 4, 1 seawater, 2 air");
  }
  if (out.properties == FluidProperties::kGiven) {
    out.viscosity = NonNegative(r, 3, "FVISC");
    out.specific_weight = NonNegative(r, 4, "FGAM");
  } else {
    // Codes 1 and 2 are resolved here, in the manual's ft-lb-s units.
    const bool sea = out.properties == FluidProperties::kSeawater;
    out.viscosity = sea ? kSeawaterViscosity : kAirViscosity;
    out.specific_weight = sea ? kSeawaterSpecificWeight : kAirSpecificWeight;
    const char* what = sea ? "ignored: property code 1 gives the seawater value"
                           : "ignored: property code 2 gives the air value";
    if (r.Nonzero(3)) r.Warning(3, "FVISC", what);
    if (r.Nonzero(4)) r.Warning(4, "FGAM", what);
  }
  return out;
}

InveRecord ParseInve(RawRecord&& rec, int ordinal, Diagnostics* diags) {
  InveRecord out;
  out.raw = std::move(rec);
  out.ordinal = ordinal;
  RecordReader r(out.raw, "INVE", ordinal, kInveWords, diags);
  out.force_factor = r.Real(1, "FRCVY", 1.0);
  out.buoy_length_factor = r.Real(2, "FLNVY", 1.0);
  out.line_diameter_factor = r.Real(3, "FDIVY", 1.0);
  const int invent = r.IntOr(4, "INVENT", 0);
  if (invent != 0 && invent != 1) {
    InvalidCode(r, 4, "INVENT", invent, "0 do not print, 1 print all inventory entries");
  }
  out.print_inventory = invent == 1;
  return out;
}

LimiRecord ParseLimi(RawRecord&& rec, int ordinal, Diagnostics* diags) {
  LimiRecord out;
  out.raw = std::move(rec);
  out.ordinal = ordinal;
  RecordReader r(out.raw, "LIMI", ordinal, kLimiWords, diags);
  out.number = RequiredId(r, 1, "LIMIT", "limit set number");
  out.coordinate = r.RealOr(2, "CORDLM", 0.0);
  out.tolerance = NonNegative(r, 3, "TOLIM");
  out.release_factor = r.Real(4, "RELFAC", 1.001);
  const int jancr = r.IntOr(5, "JANCR", 0);
  switch (jancr) {
    case 0:
      out.kind = LimitKind::kSurface;
      break;
    case 1:
      out.kind = LimitKind::kBottom;
      break;
    case 3:
      out.kind = LimitKind::kBottomAllComponents;
      break;
    default:
      InvalidCode(r, 5, "JANCR", jancr,
                  "0 surface limit, 1 bottom limit, 3 bottom limit holding all components");
  }
  out.seabed_stiffness = NonNegative(r, 6, "KBOT");
  out.seabed_damping = NonNegative(r, 7, "CBOT");
  out.friction = NonNegative(r, 8, "FRIC");
  out.friction_velocity = NonNegative(r, 9, "VFRIC");
  const bool seabed = out.seabed_stiffness > 0.0;
  if (!seabed) {
    for (int w = 7; w <= 9; ++w) {
      if (r.Nonzero(w)) {
        r.Error(w,
                w == 7   ? "CBOT"
                : w == 8 ? "FRIC"
                         : "VFRIC",
                "needs an elastic seabed: KBOT (word 6) > 0");
        break;
      }
    }
  } else if (out.kind == LimitKind::kSurface) {
    r.Error(6, "KBOT", "an elastic seabed is a bottom limit: JANCR (word 5) must be 1 or 3");
  }
  if (seabed && out.friction > 0.0 && !(out.friction_velocity > 0.0)) {
    r.Error(9, "VFRIC",
            "friction (FRIC > 0) needs the velocity above which it is fully developed (L/T, > 0)");
  }
  return out;
}

LineRecord ParseLine(RawRecord&& rec, int ordinal, Diagnostics* diags) {
  LineRecord out;
  out.raw = std::move(rec);
  out.ordinal = ordinal;
  RecordReader r(out.raw, "LINE", ordinal, kLineWords, diags);
  out.count = r.IntOr(1, "NUMN", 0);  // 0 is allowed (note 4: catenary data pass-through)
  if (out.count < 0) {
    r.Error(1, "NUMN",
            "the number of nodes must not be negative, found " + DescribeWord(out.raw.Find(1)));
    out.count = 0;
  }
  out.start_node = RequiredId(r, 2, "NOLD", "node number");
  out.end_node = RequiredId(r, 3, "I", "node number");
  out.increment = r.Int(4, "KSKP", 1);  // may be negative (note 2)
  const int nbc = r.IntOr(5, "NBC", 0);
  switch (nbc) {
    case 0:
      out.copy = BoundaryCopy::kNone;
      break;
    case 1:
      out.copy = BoundaryCopy::kFromStart;
      break;
    case 2:
      out.copy = BoundaryCopy::kFromEnd;
      break;
    default:
      InvalidCode(r, 5, "NBC", nbc, "0 no constraints, 1 copy from node NOLD, 2 copy from node I");
  }
  // NFIRST: 0 = not given = NOLD + KSKP, resolved by the builder.
  out.first_node = OptionalId(r, 6, "NFIRST", "node number", 0);
  const int ncat = r.IntOr(7, "NCAT", 0);
  switch (ncat) {
    case 0:
      out.shape = LineShape::kStraight;
      break;
    case 1:
      out.shape = LineShape::kCatenaryOnBottom;
      break;
    case 2:
      out.shape = LineShape::kCatenaryFree;
      break;
    case 3:
      out.shape = LineShape::kCatenaryNoBottomNodes;
      break;
    default:
      InvalidCode(r, 7, "NCAT", ncat,
                  "0 straight line, 1 catenary laid flat on the bottom, 2 catenary with free "
                  "sag, 3 catenary with no nodes on the bottom");
  }
  out.catenary_weight = r.Real(8, "GCATW");
  out.catenary_tension = r.Real(9, "GCATH");
  out.catenary_limit_set = OptionalId(r, 10, "LIMCAT", "limit set number", 0);
  return out;
}

LlocRecord ParseLloc(RawRecord&& rec, int ordinal, Diagnostics* diags) {
  LlocRecord out;
  out.raw = std::move(rec);
  out.ordinal = ordinal;
  RecordReader r(out.raw, "LLOC", ordinal, kLlocWords, diags);
  out.limit_set = RequiredId(r, 1, "LIMSET", "limit set number");
  out.first_node = RequiredId(r, 2, "LBEG", "node number");
  out.last_node = OptionalId(r, 3, "LEND", "node number", out.first_node);
  out.increment = r.Int(4, "LINC", 1);
  return out;
}

MateRecord ParseMate(RawRecord&& rec, int ordinal, Diagnostics* diags) {
  MateRecord out;
  out.raw = std::move(rec);
  out.ordinal = ordinal;
  // The word count depends on IE (word 8): 12 for IE = 0 or 1, else 14 + 2*(IE-2).
  const int ie_peek = PeekInt(out.raw, 8, 0);
  const int words = (ie_peek >= 2 && ie_peek <= kMaxTablePoints) ? 14 + 2 * (ie_peek - 2) : 12;
  RecordReader r(out.raw, "MATE", ordinal, words, diags);
  out.number = RequiredId(r, 1, "I", "material number");
  out.drag_code = r.IntOr(2, "IDRG", 0);
  out.diameter = NonNegative(r, 3, "DIAM");
  out.weight = r.Real(4, "G3");
  out.medium = Medium(r, 5, "MED");
  // CAMC: zero or absent is the default 1.0 (the record-reader rule).
  out.added_mass_coefficient = r.Real(6, "CAMC", 1.0);
  out.ultimate_tension = NonNegative(r, 7, "TENULT");
  int ie = r.IntOr(8, "IE", 0);
  if (ie < 0 || ie > kMaxTablePoints) {
    InvalidCode(r, 8, "IE", ie, "0 for the power law T = a*strain^b, 1 to 20 table points");
    ie = 0;
  }
  out.table_size = ie;
  out.damping_ca = r.Real(11, "CA1");
  out.damping_ea = r.Real(12, "EA1");
  if (ie == 0) {
    out.law = MaterialLaw::kPowerLaw;
    out.power_a = r.Real(9, "a");
    // b: the manual gives no default; absent or zero reads as 1 (linear, a = EA), as every
    // example deck writes b = 1.
    out.power_b = r.Real(10, "b", 1.0);
    if (out.power_a <= 0.0 && !BadNumber(out.raw, 9)) {
      r.Error(9, "a",
              "the power law T = a*strain^b needs a positive a, found " +
                  DescribeWord(out.raw.Find(9)));
    }
  } else {
    out.law = MaterialLaw::kTable;
    out.table.reserve(static_cast<std::size_t>(ie));
    for (int k = 0; k < ie; ++k) {
      // Point 1 at words 9-10, point k+1 (k >= 1) at words 11+2k and 12+2k.
      const int tw = k == 0 ? 9 : 11 + 2 * k;
      TablePoint p;
      p.tension = r.RealOr(tw, "TT" + Num(k + 1), 0.0);
      p.strain = r.RealOr(tw + 1, "STR" + Num(k + 1), 0.0);
      if (k > 0 && p.tension <= out.table.back().tension) {
        r.Error(tw, "TT" + Num(k + 1),
                "table tensions must increase (note 2): point " + Num(k + 1) + " tension " +
                    DescribeWord(out.raw.Find(tw)) + " does not exceed point " + Num(k) + "'s");
      }
      out.table.push_back(p);
    }
  }
  return out;
}

NodeRecord ParseNode(RawRecord&& rec, int ordinal, Diagnostics* diags) {
  NodeRecord out;
  out.raw = std::move(rec);
  out.ordinal = ordinal;
  RecordReader r(out.raw, "NODE", ordinal, kNodeWords, diags);
  out.number = RequiredId(r, 1, "I", "node number");
  out.generation_increment = r.IntOr(2, "KSKP", 0);
  if (out.generation_increment < 0) {
    r.Error(2, "KSKP",
            "the node generation increment cannot be negative (note 5), found " +
                DescribeWord(out.raw.Find(2)));
    out.generation_increment = 0;
  }
  static constexpr const char* kXo[3] = {"X", "Y", "Z"};
  static constexpr const char* kFix[3] = {"NODFIX X", "NODFIX Y", "NODFIX Z"};
  for (int c = 0; c < 3; ++c) {
    const std::size_t i = static_cast<std::size_t>(c);
    out.position[i] = r.RealOr(3 + c, kXo[c], 0.0);
    const int code = r.IntOr(6 + c, kFix[c], 0);
    if (code < 0) {
      InvalidCode(r, 6 + c, kFix[c], code,
                  "0 free, 1 fixed, 2 payout, 3 fixed without release, N > 3 slaved to node "
                  "N");
    } else {
      out.constraints[i] = code;
    }
  }
  // DFLAG: "DEGREE" (first four characters, like a keyword) means degrees; "RADIAN" or
  // nothing means radians. Any other word is an error rather than a silent radian.
  const Word* w9 = out.raw.Find(9);
  if (w9 != nullptr && !w9->empty()) {
    const std::string flag = r.Alpha(9, "DFLAG");
    if (w9->kind == WordKind::kNumber) {
      r.Error(9, "DFLAG", "expected DEGREE, found " + DescribeWord(w9));
    } else if (MatchesKeyword(flag, "DEGR")) {
      out.degrees = true;
    } else if (!MatchesKeyword(flag, "RADI")) {
      r.Error(9, "DFLAG", "expected DEGREE (or RADIAN), found " + DescribeWord(w9));
    }
  }
  return out;
}

ShipRecord ParseShip(RawRecord&& rec, int ordinal, Diagnostics* diags) {
  ShipRecord out;
  out.raw = std::move(rec);
  out.ordinal = ordinal;
  RecordReader r(out.raw, "SHIP", ordinal, kShipWords, diags);
  out.node = RequiredId(r, 1, "ISHIP", "node number");
  out.load_source = r.IntOr(2, "LSHP", 0);
  if (out.load_source < -1) {
    InvalidCode(r, 2, "LSHP", out.load_source,
                "-1 search the load file, 0 analytical functions, n > 0 the n-th ship of the "
                "load file");
    out.load_source = 0;
  }
  out.propeller_coefficient = r.Real(3, "CPROP", 1.0);
  out.resistance_coefficient = r.Real(4, "CR", 0.0);
  out.wetted_surface_coefficient = r.Real(5, "CS", 2.70);
  out.midship_coefficient = r.Real(6, "CMS", 0.98);
  out.length = NonNegative(r, 7, "SLT");
  out.end_wind_area = NonNegative(r, 8, "SAE");
  out.side_wind_area = NonNegative(r, 9, "SAS");
  out.waterline_length = NonNegative(r, 10, "SLWL");
  out.beam = NonNegative(r, 11, "SBEAM");
  out.draft = NonNegative(r, 12, "SDRFT");
  out.displacement = NonNegative(r, 13, "SDSP");
  out.propeller_area = NonNegative(r, 14, "APROP");
  out.wind_force_factor = r.Real(15, "FSFRW", 1.0);
  out.current_force_factor = r.Real(16, "FSFRC", 1.0);
  out.length_factor = r.Real(17, "FSLEN", 1.0);
  out.velocity_factor = r.Real(18, "FSVEL", 1.0);
  out.restoring[0] = r.Real(19, "SHIPK1", 1e22);
  out.restoring[1] = r.Real(20, "SHIPK2", 1e22);
  out.restoring[2] = r.Real(21, "SHIPK3", 1e22);
  out.restoring[3] = r.Real(22, "SHIPK4", 0.0);
  out.water_depth = NonNegative(r, 23, "WDEPTH");
  out.water_depth_given = out.water_depth > 0.0;
  if (!out.water_depth_given) out.water_depth = 10.0 * out.draft;  // note 6 default
  // Extensions (doc/extensions.md): what the manual's lost tables would have given.
  const Word* l90 = out.raw.Find(24);
  if (l90 != nullptr && !l90->empty()) {
    out.beam_flow_centre = r.Real(24, "L90", 0.0);
    out.beam_flow_centre_given = true;
  }
  const Word* fh = out.raw.Find(25);
  if (fh != nullptr && !fh->empty()) {
    out.depth_factor = r.Real(25, "FH", 1.0);
    if (!(out.depth_factor > 0.0)) {
      r.Error(25, "FH",
              "expected a positive depth correction factor, found " +
                  common::FormatG(out.depth_factor));
      out.depth_factor = 1.0;
    }
    out.depth_factor_given = true;
  }
  static const char* const kInertia[] = {"IXX", "IYY", "IZZ"};
  for (int k = 0; k < 3; ++k)
    out.inertia[static_cast<std::size_t>(k)] = NonNegative(r, 26 + k, kInertia[k]);
  return out;
}

StruRecord ParseStru(RawRecord&& rec, int ordinal, Diagnostics* diags) {
  StruRecord out;
  out.raw = std::move(rec);
  out.ordinal = ordinal;
  const int n_peek = PeekInt(out.raw, 1, 0);
  const int words = (n_peek >= 1 && n_peek <= kMaxStrumElements) ? 1 + n_peek : kStruWords;
  RecordReader r(out.raw, "STRU", ordinal, words, diags);
  const int n = r.IntOr(1, "ISTRNG", 0);
  if (n < 1 || n > kMaxStrumElements) {
    if (!BadInteger(out.raw, 1)) {
      r.Error(1, "ISTRNG",
              "expected a number of elements from 1 to " + Num(kMaxStrumElements) + ", found " +
                  DescribeWord(out.raw.Find(1)));
    }
    return out;
  }
  out.count = n;
  out.elements.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    out.elements.push_back(RequiredId(r, 2 + k, "KSTRNG" + Num(k + 1), "element number"));
  }
  return out;
}

TensRecord ParseTens(RawRecord&& rec, int ordinal, Diagnostics* diags) {
  TensRecord out;
  out.raw = std::move(rec);
  out.ordinal = ordinal;
  RecordReader r(out.raw, "TENS", ordinal, kTensWords, diags);
  out.first_element = RequiredId(r, 1, "LBEG", "element number");
  out.last_element = OptionalId(r, 2, "LEND", "element number", out.first_element);
  out.increment = r.Int(3, "LINC", 1);
  out.catenary_line = r.IntOr(4, "LCODE", 0);
  if (out.catenary_line < 0) {
    InvalidCode(r, 4, "LCODE", out.catenary_line,
                "0 assigned tension (word 5), N > 0 the N-th catenary of the LINE records");
    out.catenary_line = 0;
  }
  out.tension = r.Real(5, "SIG");
  if (out.catenary_line > 0 && r.Nonzero(5)) {
    r.Warning(5, "SIG", "ignored: LCODE takes the tension from catenary " + Num(out.catenary_line));
  }
  return out;
}

// TFUN code 4 (random file input): words 3-14 under the manual's names, 15 the tape file.
void ParseTapeWords(RecordReader& r, TfunRecord* out) {
  const RawRecord& raw = r.record();
  auto& p = out->parameters;
  const int tapes = r.IntOr(3, "NOTAPES", 0);
  const bool tapes_good = tapes >= 1 && tapes <= kMaxTapes;
  if (!BadInteger(raw, 3) && !tapes_good) {
    r.Error(3, "NOTAPES",
            "the number of tapes must be 1 to " + Num(kMaxTapes) + ", found " +
                DescribeWord(raw.Find(3)));
  }
  p[0] = tapes;
  p[1] = r.Real(4, "TTZERO");
  bool good = tapes_good && !BadNumber(raw, 4);
  // Words 5-9 SCAFACT(1..5), then 10-14 SHIPVEL(1..5).
  for (int word = 5; word <= 14; ++word) {
    const bool speed = word >= 10;
    const int k = speed ? word - 9 : word - 4;
    const std::string name = (speed ? "SHIPVEL(" : "SCAFACT(") + Num(k) + ")";
    const double value = r.Real(word, name);
    p[static_cast<std::size_t>(word - 3)] = value;
    if (BadNumber(raw, word)) {
      good = false;
      continue;
    }
    if (!tapes_good) continue;
    if (k > tapes) {
      if (value != 0.0) r.Warning(word, name, "ignored: NOTAPES is " + Num(tapes));
    } else if (!speed && value == 0.0) {
      r.Warning(word, name, "tape " + Num(k) + " adds nothing: its multiplier is 0");
    } else if (speed && value != 0.0) {
      r.Error(word, name,
              "must be 0 (blank), found " + DescribeWord(raw.Find(word)) +
                  ": a velocity gives no time shift of one function of time without a "
                  "distance or a wave speed, which the manual does not give");
      good = false;
    }
  }
  const Word* file = raw.Find(kTapeFileWord);
  if (file == nullptr || file->kind != WordKind::kString) {
    r.Error(kTapeFileWord, "FILE",
            "expected the tape file's name as a string ('path'), found " + DescribeWord(file));
    good = false;
  } else if (file->text.empty()) {
    r.Error(kTapeFileWord, "FILE", "the tape file's name is empty");
    good = false;
  }
  for (int word = kTapeFileWord + 1; word <= kTfunWords; ++word) {
    if (!r.Nonzero(word)) continue;
    r.Error(word, "TPARM" + Num(word - 2),
            "code 4 has no word " + Num(word) +
                " (the one tape file, word 15, holds all NOTAPES tapes), found " +
                DescribeWord(raw.Find(word)));
    good = false;
  }
  if (good) out->tape_file = file->text;
}

TfunRecord ParseTfun(RawRecord&& rec, int ordinal, Diagnostics* diags) {
  TfunRecord out;
  out.raw = std::move(rec);
  out.ordinal = ordinal;
  RecordReader r(out.raw, "TFUN", ordinal, kTfunWords, diags);
  out.number = RequiredId(r, 1, "I", "time-function number");
  const bool w2_bad = BadInteger(out.raw, 2);
  out.code = r.IntOr(2, "ITFCOD", 0);
  if (!w2_bad && (out.code == 0 || out.code > 4)) {
    InvalidCode(r, 2, "ITFCOD", out.code,
                "1 ramp, 2 sine, 3 tabular, 4 random file, or a negative user function "
                "number");
    out.code = 0;
  }
  if (out.code == 4) {
    ParseTapeWords(r, &out);
    return out;
  }
  for (int k = 0; k < 20; ++k) {
    out.parameters[static_cast<std::size_t>(k)] = r.Real(3 + k, "TPARM" + Num(k + 1));
  }
  return out;
}

template <typename T>
void Append(std::vector<T>* v, T&& rec, DataSet set, ProblemDefinition* def) {
  def->order.push_back({set, static_cast<int>(v->size())});
  v->push_back(std::move(rec));
}

}  // namespace

ProbRecord ParseProbRecord(RawRecord&& rec, Diagnostics* diags) {
  ProbRecord out;
  out.raw = std::move(rec);
  RecordReader r(out.raw, "PROB record", kProbWords, diags);
  out.nodes = RequiredId(r, 1, "NN", "number of nodes");
  out.elements = r.IntOr(2, "NE", 0);
  if (out.elements < 0) {
    r.Error(2, "NE",
            "the number of elements must not be negative, found " + DescribeWord(out.raw.Find(2)));
    out.elements = 0;
  }
  out.gravity_direction = r.IntOr(3, "IDIR", 0);
  if (out.gravity_direction < -3 || out.gravity_direction > 3) {
    InvalidCode(r, 3, "IDIR", out.gravity_direction, "0 no gravity, +-1 X, +-2 Y, +-3 Z direction");
    out.gravity_direction = 0;
  }
  const int jdyn = r.IntOr(4, "JDYN", 0);
  if (jdyn < -1) {
    InvalidCode(r, 4, "JDYN", jdyn, "0 or more with dynamics storage, -1 without");
  }
  out.dynamics = jdyn != -1;
  const int ipro = r.IntOr(5, "IPRO", 0);
  switch (ipro) {
    case 0:
      out.echo = InputEcho::kEcho;
      break;
    case -1:
      out.echo = InputEcho::kSuppress;
      break;
    case 1:
      out.echo = InputEcho::kEchoWithSlopes;
      break;
    default:
      InvalidCode(r, 5, "IPRO", ipro,
                  "0 echo input, -1 suppress echo, 1 echo with slopes and transit times");
  }
  out.user_drag_flag = r.IntOr(6, "INDRAG", 0);
  out.user_drag = out.user_drag_flag != 0;
  if (out.gravity_direction != 0) {
    out.gravity = r.Real(7, "GRAV", kDefaultGravity);
  } else {
    out.gravity = r.Real(7, "GRAV", 0.0);
    if (out.gravity != 0.0) {
      r.Warning(7, "GRAV",
                "IDIR is 0, so no weight acts; GRAV only turns the weights into masses "
                "(mass = weight / GRAV)");
    }
  }
  out.ship_file = r.IntOr(8, "NSFILE", 0);
  return out;
}

RestartRecord ParseRestartRecord(RawRecord&& rec, Diagnostics* diags) {
  RestartRecord out;
  out.raw = std::move(rec);
  RecordReader r(out.raw, "REST record", kRestWords, diags);
  const Word* w1 = out.raw.Find(1);
  static const std::vector<std::string_view> kTypes = {"NEW", "DEAD", "LIVE", "DYN"};
  const int t =
      (w1 != nullptr && w1->kind == WordKind::kAlpha) ? FindKeyword(w1->text, kTypes) : -1;
  switch (t) {
    case 0:
      out.type = RestartType::kNew;
      break;
    case 1:
      out.type = RestartType::kDead;
      break;
    case 2:
      out.type = RestartType::kLive;
      break;
    case 3:
      out.type = RestartType::kDyn;
      break;
    default:
      r.Error(1, "TYPE", "expected NEW, DEAD, LIVE or DYN, found " + DescribeWord(w1));
  }
  out.tape = r.IntOr(2, "NTAPE", 0);
  if (out.tape < 1 || out.tape > 4) {
    if (!BadInteger(out.raw, 2)) {
      r.Error(2, "NTAPE",
              "expected a file code 1, 2, 3 or 4, found " + DescribeWord(out.raw.Find(2)));
    }
    out.tape = 0;
  }
  out.file_record = OptionalId(r, 3, "NFILE", "restart record number", 0);
  out.save_flag = r.IntOr(4, "IRST", 0);
  const int idchk = r.IntOr(5, "IDCHK", 0);
  if (idchk != 0 && idchk != 1) {
    InvalidCode(r, 5, "IDCHK", idchk, "0 no check, 1 compare the title with CHKWRD");
  }
  out.check_id = idchk == 1;
  out.print_steps = r.Int(6, "NIPR", 0);
  out.debug = r.Int(7, "IBG", 0);
  out.time_step = r.Real(8, "DTT");
  out.max_time = r.Real(9, "TMAX");
  out.gamma = r.Real(10, "GAMNEW");
  out.beta = r.Real(11, "BETNEW");
  out.alpha = r.Real(12, "ALPNEW");
  out.output_interval = r.Real(13, "DTOUT");
  out.restart_interval = r.Real(14, "DTRSRT");
  if (out.type == RestartType::kNew) {
    static constexpr const char* kNames[] = {"NIPR",   "IBG",    "DTT",   "TMAX",  "GAMNEW",
                                             "BETNEW", "ALPNEW", "DTOUT", "DTRSRT"};
    for (int w = 6; w <= 14; ++w) {
      if (r.Nonzero(w)) r.Warning(w, kNames[w - 6], "ignored when TYPE is NEW");
    }
  }
  out.check_word = r.Alpha(15, "CHKWRD");
  if (out.check_word.size() > 10) {
    r.Warning(15, "CHKWRD", "only the first 10 characters are compared");
    out.check_word.resize(10);
  }
  if (out.check_id && out.check_word.empty()) {
    r.Error(15, "CHKWRD", "IDCHK is 1 but no label check word is given");
  }
  return out;
}

void ParseProblemRecord(DataSet set, RawRecord&& rec, int ordinal, ProblemDefinition* def,
                        Diagnostics* diags) {
  switch (set) {
    case DataSet::kBloc:
      Append(&def->bloc, ParseBloc(std::move(rec), ordinal, diags), set, def);
      break;
    case DataSet::kBody:
      Append(&def->body, ParseBody(std::move(rec), ordinal, diags), set, def);
      break;
    case DataSet::kElem:
      Append(&def->elem, ParseElem(std::move(rec), ordinal, diags), set, def);
      break;
    case DataSet::kFlow:
      Append(&def->flow, ParseFlow(std::move(rec), ordinal, diags), set, def);
      break;
    case DataSet::kFlui:
      if (ordinal > kMaxFluids) {
        diags->Error(rec.pos,
                     RecordLabel("FLUI", ordinal) + ": SEADYN allows two fluids (appendix J)");
        return;
      }
      Append(&def->flui, ParseFlui(std::move(rec), ordinal, diags), set, def);
      break;
    case DataSet::kInve:
      Append(&def->inve, ParseInve(std::move(rec), ordinal, diags), set, def);
      break;
    case DataSet::kLimi:
      Append(&def->limi, ParseLimi(std::move(rec), ordinal, diags), set, def);
      break;
    case DataSet::kLine:
      Append(&def->line, ParseLine(std::move(rec), ordinal, diags), set, def);
      break;
    case DataSet::kLloc:
      Append(&def->lloc, ParseLloc(std::move(rec), ordinal, diags), set, def);
      break;
    case DataSet::kMate:
      Append(&def->mate, ParseMate(std::move(rec), ordinal, diags), set, def);
      break;
    case DataSet::kNode:
      Append(&def->node, ParseNode(std::move(rec), ordinal, diags), set, def);
      break;
    case DataSet::kShip:
      Append(&def->ship, ParseShip(std::move(rec), ordinal, diags), set, def);
      break;
    case DataSet::kStru:
      Append(&def->stru, ParseStru(std::move(rec), ordinal, diags), set, def);
      break;
    case DataSet::kTens:
      Append(&def->tens, ParseTens(std::move(rec), ordinal, diags), set, def);
      break;
    case DataSet::kTfun:
      Append(&def->tfun, ParseTfun(std::move(rec), ordinal, diags), set, def);
      break;
  }
}

}  // namespace seadyn::deck
