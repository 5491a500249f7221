#include "seadyn/model/builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "builder_internal.h"
#include "seadyn/common/demand.h"
#include "seadyn/common/format.h"
#include "seadyn/deck/record_reader.h"
#include "seadyn/deck/tape_file.h"
#include "seadyn/model/user_model_builder.h"
#include "seadyn/physics/user_models.h"

namespace seadyn::model {

std::string CompactNumberList(const std::vector<int>& numbers, const char* singular,
                              const char* plural, int max_ranges) {
  std::string out = numbers.size() == 1 ? singular : plural;
  int ranges = 0;
  for (std::size_t i = 0; i < numbers.size();) {
    std::size_t j = i;
    while (j + 1 < numbers.size() && numbers[j + 1] == numbers[j] + 1) ++j;
    if (ranges == max_ranges) {
      out += ", ...";
      break;
    }
    out += ranges == 0 ? " " : ", ";
    out += std::to_string(numbers[i]);
    if (j > i) out += "-" + std::to_string(numbers[j]);
    ++ranges;
    i = j + 1;
  }
  return out;
}

namespace builder_internal {

std::string Num(long long v) { return std::to_string(v); }

std::string Plural(long long n, const char* singular, const char* plural) {
  return Num(n) + " " + (n == 1 ? singular : plural);
}

std::string TooFarApart(int a, int b) {
  return "nodes " + Num(a) + " and " + Num(b) +
         " are too far apart: their distance is not a finite number (expected nodes less than " +
         common::FormatG(std::sqrt(std::numeric_limits<double>::max()), 2) + " apart)";
}

namespace {

// Models larger than this are refused with a message rather than risking an allocation
// failure: appendix J sets no node or element limit, storage does.
constexpr int kMaxModelCount = 10'000'000;

// The indices of the records of a table with a valid number, sorted by number (stably: of
// two records with one number, the earlier comes first and the later is the duplicate).
template <typename R>
void SortedTable(const std::vector<R>& records, std::vector<int>* order) {
  order->clear();
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (records[i].number > 0) order->push_back(static_cast<int>(i));
  }
  std::stable_sort(order->begin(), order->end(), [&](int a, int b) {
    return records[static_cast<std::size_t>(a)].number <
           records[static_cast<std::size_t>(b)].number;
  });
}

}  // namespace

void Builder::NodeErr(int index, const std::string& what) {
  const NodeSource& s = model_.nodes[static_cast<std::size_t>(index)].source;
  if (s.record.set == DataSet::kLine) {
    Err(def_.line[static_cast<std::size_t>(s.record.index)], "LINE", 5, "NBC", what);
  } else if (s.origin == NodeOrigin::kNodeGeneration) {
    Err(def_.node[static_cast<std::size_t>(s.record.index)], "NODE", 2, "KSKP", what);
  } else {
    Err(def_.node[static_cast<std::size_t>(s.record.index)], "NODE", 6, "NODFIX X", what);
  }
}

// ---------------------------------------------------------------------------------------------
// PROB (section 6.3)

bool Builder::Flags() {
  const deck::ProbRecord& p = def_.prob;
  if (p.nodes <= 0) {
    failed_ = true;  // the PROB parser reported it; nothing can be built without nodes
    return false;
  }
  bool ok = true;
  if (p.nodes > kMaxModelCount) {
    ProbErr(1, "NN",
            "NN = " + Num(p.nodes) + " is too large (at most " + Num(kMaxModelCount) + " nodes)");
    ok = false;
  }
  if (p.elements > kMaxModelCount) {
    ProbErr(
        2, "NE",
        "NE = " + Num(p.elements) + " is too large (at most " + Num(kMaxModelCount) + " elements)");
    ok = false;
  }
  if (!ok) return false;
  nn_ = p.nodes;
  ne_ = p.elements;
  ProblemFlags& f = model_.flags;
  f.node_count = nn_;
  f.element_count = ne_;
  f.gravity.axis = p.gravity_axis();
  f.gravity.sign = p.gravity_sign();
  f.gravity.acceleration = p.gravity;  // the parser applied the 32.17 default (IDIR != 0)
  f.dynamics = p.dynamics;
  f.echo = p.echo;
  f.user_drag = p.user_drag;
  f.user_drag_flag = p.user_drag_flag;
  f.ship_file = p.ship_file;
  return true;
}

// Section 6.8 heading: FLUI must precede MATE and BODY (their weights are referred to the
// fluids). Also records each TENS record's position in the input order (section 6.17 note 2).
void Builder::CheckOrder() {
  tens_order_.assign(def_.tens.size(), 0);
  const deck::MateRecord* first_mate = nullptr;
  const deck::BodyRecord* first_body = nullptr;
  for (std::size_t pos = 0; pos < def_.order.size(); ++pos) {
    const RecordRef& ref = def_.order[pos];
    const auto i = static_cast<std::size_t>(ref.index);
    switch (ref.set) {
      case DataSet::kMate:
        if (first_mate == nullptr) first_mate = &def_.mate[i];
        break;
      case DataSet::kBody:
        if (first_body == nullptr) first_body = &def_.body[i];
        break;
      case DataSet::kTens:
        tens_order_[i] = static_cast<int>(pos);
        break;
      case DataSet::kFlui:
        if (first_mate != nullptr || first_body != nullptr) {
          const std::string before = first_mate != nullptr
                                         ? deck::RecordLabel("MATE", first_mate->ordinal)
                                         : deck::RecordLabel("BODY", first_body->ordinal);
          RecordErr(def_.flui[i], "FLUI",
                    "FLUI records must precede the MATE and BODY records (section 6.8), but " +
                        before + " comes before it");
        }
        break;
      default:
        break;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Tables

void Builder::Fluids() {
  if (def_.flui.empty()) return;
  if (!model_.flags.gravity.active()) {
    // Section 6.8: fluids are used only when IDIR != 0. Reading taken: without gravity the
    // fluid data are ignored (no buoyancy, no fluid loads), with a warning.
    const deck::FluiRecord& r = def_.flui.front();
    diags_->Warning(r.raw.pos, deck::RecordLabel("FLUI", r.ordinal) +
                                   ": ignored: fluids are used only when IDIR != 0 (section "
                                   "6.8), and PROB word 3 (IDIR) is 0");
    return;
  }
  for (std::size_t i = 0; i < def_.flui.size() && i < 2; ++i) {
    const deck::FluiRecord& r = def_.flui[i];
    Fluid f;
    f.surface = r.surface;
    f.surface_given = r.surface_given;
    f.viscosity = r.viscosity;
    f.specific_weight = r.specific_weight;
    f.properties = r.properties;
    f.record_index = static_cast<int>(i);
    model_.fluids.push_back(f);
  }
  // Note 1: the first fluid is the lowest, so its surface must be given when a second fluid
  // lies above it (FDEPTH 0 written explicitly is a valid coordinate).
  if (model_.fluids.size() == 2 && !model_.fluids[0].surface_given) {
    Err(def_.flui[0], "FLUI", 1, "FDEPTH",
        "the surface of the lower fluid must be given when a second fluid lies above it "
        "(section 6.8 notes 1, 2)");
  }
}

// MED, MEDIUM, MEDMB (1 or 2, checked by the parser) against the fluids defined. Without
// fluids (no FLUI records, or IDIR = 0) medium 1 is accepted and means "no fluid".
bool Builder::FluidIndex(int medium, int* index, std::string* why) const {
  *index = model_.fluids.empty() ? 0 : medium - 1;
  if (!model_.flags.gravity.active() || medium <= 1) return true;
  if (medium > static_cast<int>(model_.fluids.size())) {
    *why = "fluid medium " + Num(medium) + " is not defined (" +
           (model_.fluids.empty()
                ? std::string("there are no FLUI records")
                : "FLUI defines " +
                      Plural(static_cast<long long>(model_.fluids.size()), "fluid", "fluids")) +
           ")";
    return false;
  }
  return true;
}

void Builder::Materials() {
  std::vector<int> order;
  SortedTable(def_.mate, &order);
  if (order.size() != def_.mate.size()) failed_ = true;  // a number the parser rejected
  const deck::MateRecord* previous = nullptr;
  for (int i : order) {
    const deck::MateRecord& r = def_.mate[static_cast<std::size_t>(i)];
    if (previous != nullptr && previous->number == r.number) {
      Err(r, "MATE", 1, "I",
          "material " + Num(r.number) + " is already defined by " +
              deck::RecordLabel("MATE", previous->ordinal));
      continue;
    }
    previous = &r;
    const physics::MaterialDamping damping{r.damping_ca, r.damping_ea};
    {
      // MATE words 11/12 (CA1, EA1): zero or positive (6.13 note 4).
      std::string damping_why;
      int damping_word = 11;
      if (!physics::CheckMaterialDamping(damping, &damping_why, &damping_word)) {
        diags_->Error(deck::WordPos(r.raw, damping_word),
                      deck::RecordLabel("MATE", r.ordinal) + ", " + damping_why);
        failed_ = true;
      }
    }
    std::optional<physics::MaterialLaw> law;
    std::string why;
    int why_word = 8;
    bool parser_reported = false;
    if (r.law == deck::MaterialLaw::kPowerLaw) {
      parser_reported = !(r.power_a > 0.0);
      if (!parser_reported)
        law = physics::MaterialLaw::PowerLaw(r.power_a, r.power_b, damping, &why, &why_word);
    } else {
      std::vector<physics::TablePoint> points;
      points.reserve(r.table.size());
      for (std::size_t k = 0; k < r.table.size(); ++k) {
        if (k > 0 && !(r.table[k].tension > r.table[k - 1].tension)) parser_reported = true;
        points.push_back({r.table[k].strain, r.table[k].tension});
      }
      if (!parser_reported) law = physics::MaterialLaw::Table(points, damping, &why, &why_word);
    }
    if (!law) {
      if (parser_reported) {
        failed_ = true;
      } else {
        diags_->Error(deck::WordPos(r.raw, why_word),
                      deck::RecordLabel("MATE", r.ordinal) + ", " + why);
        failed_ = true;
      }
      // A stand-in law keeps the material defined, so that elements using it are not also
      // reported; the model is not returned.
      law = physics::MaterialLaw::PowerLaw(1.0, 1.0, damping, nullptr);
    }
    Material m(*law);
    m.number = r.number;
    m.drag_code = r.drag_code;
    m.diameter = r.diameter;
    m.weight = r.weight;
    std::string fluid_why;
    if (!FluidIndex(r.medium, &m.fluid_index, &fluid_why)) Err(r, "MATE", 5, "MED", fluid_why);
    m.added_mass_coefficient = r.added_mass_coefficient;
    m.ultimate_tension = r.ultimate_tension;
    m.record_index = i;
    model_.materials.push_back(std::move(m));
  }
}

void Builder::Bodies() {
  std::vector<int> order;
  SortedTable(def_.body, &order);
  if (order.size() != def_.body.size()) failed_ = true;
  const deck::BodyRecord* previous = nullptr;
  for (int i : order) {
    const deck::BodyRecord& r = def_.body[static_cast<std::size_t>(i)];
    if (previous != nullptr && previous->number == r.number) {
      Err(r, "BODY", 1, "I",
          "body " + Num(r.number) + " is already defined by " +
              deck::RecordLabel("BODY", previous->ordinal));
      continue;
    }
    previous = &r;
    Body b;
    b.number = r.number;
    b.drag_code = r.drag_code;
    b.buoyancy = r.buoyancy;
    b.diameter = r.diameter;
    b.length = r.length;
    b.added_mass_coefficient = r.added_mass_coefficient;
    b.wind_drag = r.wind_drag;
    b.current_drag = r.current_drag;
    b.moment_of_inertia = r.moment_of_inertia;
    std::string why;
    if (!FluidIndex(r.medium, &b.fluid_index, &why)) Err(r, "BODY", 10, "MEDMB", why);
    b.record_index = i;
    model_.bodies.push_back(b);
  }
}

void Builder::Limits() {
  // Reading taken: limit sets act on the vertical coordinate, which only gravity defines
  // (sections 6.10, 6.12: "used only if IDIR != 0"); LIMI or LLOC without it is an error.
  const bool gravity = model_.flags.gravity.active();
  if (!gravity) {
    for (const deck::LimiRecord& r : def_.limi) {
      RecordErr(r, "LIMI", "limits need gravity (IDIR != 0 on the PROB record, section 6.10)");
    }
    for (const deck::LlocRecord& r : def_.lloc) {
      RecordErr(r, "LLOC", "limits need gravity (IDIR != 0 on the PROB record, section 6.10)");
    }
  }
  std::vector<int> order;
  SortedTable(def_.limi, &order);
  if (order.size() != def_.limi.size()) failed_ = true;
  const deck::LimiRecord* previous = nullptr;
  for (int i : order) {
    const deck::LimiRecord& r = def_.limi[static_cast<std::size_t>(i)];
    if (previous != nullptr && previous->number == r.number) {
      Err(r, "LIMI", 1, "LIMIT",
          "limit set " + Num(r.number) + " is already defined by " +
              deck::RecordLabel("LIMI", previous->ordinal));
      continue;
    }
    previous = &r;
    LimitSet s;
    s.number = r.number;
    s.coordinate = r.coordinate;
    s.tolerance = r.tolerance;
    s.release_factor = r.release_factor;
    s.kind = r.kind;
    s.record_index = i;
    s.seabed_stiffness = r.seabed_stiffness;
    s.seabed_damping = r.seabed_damping;
    s.friction = r.friction;
    s.friction_velocity = r.friction_velocity;
    model_.limits.push_back(s);
  }
}

void Builder::Libraries() {
  std::vector<int> order;
  SortedTable(def_.flow, &order);
  if (order.size() != def_.flow.size()) failed_ = true;
  const deck::FlowRecord* previous_flow = nullptr;
  for (int i : order) {
    const deck::FlowRecord& r = def_.flow[static_cast<std::size_t>(i)];
    if (previous_flow != nullptr && previous_flow->number == r.number) {
      Err(r, "FLOW", 1, "I",
          "flow field " + Num(r.number) + " is already defined by " +
              deck::RecordLabel("FLOW", previous_flow->ordinal));
      continue;
    }
    previous_flow = &r;
    if (r.code == 0) failed_ = true;  // the parser reported the code
    FlowField f;
    f.number = r.number;
    f.code = r.code;
    f.parameters = r.parameters;
    f.record_index = i;
    model_.flows.push_back(f);
  }

  SortedTable(def_.tfun, &order);
  if (order.size() != def_.tfun.size()) failed_ = true;
  const deck::TfunRecord* previous_tfun = nullptr;
  for (int i : order) {
    const deck::TfunRecord& r = def_.tfun[static_cast<std::size_t>(i)];
    if (previous_tfun != nullptr && previous_tfun->number == r.number) {
      Err(r, "TFUN", 1, "I",
          "time function " + Num(r.number) + " is already defined by " +
              deck::RecordLabel("TFUN", previous_tfun->ordinal));
      continue;
    }
    previous_tfun = &r;
    if (r.code == 0) failed_ = true;
    TimeFunction t;
    t.number = r.number;
    t.code = r.code;
    t.parameters = r.parameters;
    t.record_index = i;
    if (r.code == 4) {
      if (r.tape_file.empty()) {
        failed_ = true;  // the parser reported the record's error
        continue;
      }
      // The tape file, read once here: relative to the deck's directory.
      deck::TapeFile tape;
      std::vector<std::string> errors;
      const int tapes = static_cast<int>(r.parameters[0]);
      if (!deck::ReadTapeFile(r.tape_file, diags_->file(), tapes, &tape, &errors)) {
        for (const std::string& e : errors) Err(r, "TFUN", deck::kTapeFileWord, "FILE", e);
        continue;
      }
      t.tape = std::make_shared<const physics::TapeRecord>(physics::CombineTapes(
          std::move(tape.path), std::move(tape.times), tape.values, r.parameters));
      const double ttzero = r.parameters[1], first = t.tape->times.front(),
                   last = t.tape->times.back();
      if (ttzero < first || ttzero >= last) {
        Warn(r, "TFUN", 4, "TTZERO",
             "tape time " + common::FormatG(ttzero) + " at T = 0 is outside the tape (" +
                 common::FormatG(first) + " to " + common::FormatG(last) +
                 "): the function holds the value of the nearest end there");
      }
    }
    model_.time_functions.push_back(t);
  }

  // INVE (section 6.9): one set of factors; a later record replaces an earlier one.
  for (std::size_t i = 0; i < def_.inve.size(); ++i) {
    const deck::InveRecord& r = def_.inve[i];
    if (i > 0) {
      diags_->Warning(r.raw.pos, deck::RecordLabel("INVE", r.ordinal) + ": replaces " +
                                     deck::RecordLabel("INVE", def_.inve[i - 1].ordinal));
    }
    InventoryFactors f;
    f.force_factor = r.force_factor;
    f.buoy_length_factor = r.buoy_length_factor;
    f.line_diameter_factor = r.line_diameter_factor;
    f.print_inventory = r.print_inventory;
    model_.inventory = f;
  }
}

// ---------------------------------------------------------------------------------------------

std::optional<BuildResult> Builder::Build() {
  if (!Flags()) return std::nullopt;
  CheckOrder();
  Fluids();
  Materials();
  Bodies();
  Limits();
  Libraries();
  Nodes();
  CheckNodesDefined();
  Slaves();
  Ships();
  BodyLocations();
  RigidBodies();
  AngleNodes();
  LimitLocations();
  Elements();
  Tensions();
  InitialState();
  StrumStrings();
  // The user models (DRAG, TFNU, CURU data sets: compiled expressions) and the references
  // to them from drag codes and negative FLOW/TFUN codes.
  model_.user_models = UserModelsFromRecords(def_.user_models);
  if (!CheckUserModelReferences(def_, model_.user_models.get(), diags_)) failed_ = true;
  if (failed_) return std::nullopt;
  for (auto& c : catenaries_) {
    SEADYN_DEMAND(c.has_value());  // a catenary without a layout has reported an error
    model_.catenaries.push_back(std::move(*c));
  }
  BuildResult result{std::move(model_), State{}};
  result.state = MakeInitialState(result.model);
  return result;
}

}  // namespace builder_internal

std::optional<BuildResult> BuildModel(const deck::ProblemDefinition& def, deck::Diagnostics* diags,
                                      const std::vector<deck::ShipLoadData>* ship_loads) {
  builder_internal::Builder builder(def, diags, ship_loads);
  return builder.Build();
}

}  // namespace seadyn::model
