#include "seadyn/model/builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <utility>

#include "seadyn/deck/memory.h"
#include "seadyn/deck/record_reader.h"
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

namespace {

using deck::DataSet;
using deck::RawRecord;
using deck::RecordRef;

// Models larger than this are refused with a message rather than risking an allocation
// failure: appendix J sets no node or element limit, storage does.
constexpr int kMaxModelCount = 10'000'000;
constexpr double kDegree = 3.14159265358979323846 / 180.0;

std::string Num(long long v) { return std::to_string(v); }

std::string Real(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

std::string Plural(long long n, const char* singular, const char* plural) {
  return Num(n) + " " + (n == 1 ? singular : plural);
}

Eigen::Vector3d ToVector(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

/// Resolved constraint codes of a NODE record (section 6.14 note 2).
struct Codes {
  std::array<Constraint, 3> constraints{Constraint::kFree, Constraint::kFree, Constraint::kFree};
  NodeId master;
};

Constraint ConstraintOf(int code) {
  switch (code) {
    case 0:
      return Constraint::kFree;
    case 1:
      return Constraint::kFixed;
    case 2:
      return Constraint::kPayoutReserved;
    case 3:
      return Constraint::kFixedNoRelease;
    default:
      return code > 3 ? Constraint::kSlave : Constraint::kFree;
  }
}

// Fortran DO-loop style range LBEG, LBEG+LINC, ... up to LEND. Returns false (nothing
// visited) when the increment runs away from LEND.
template <typename F>
bool ForRange(int first, int last, int increment, F&& visit) {
  if (increment == 0 || (static_cast<long long>(last) - first) * increment < 0) return false;
  if (increment > 0) {
    for (long long n = first; n <= last; n += increment) visit(static_cast<int>(n));
  } else {
    for (long long n = first; n >= last; n += increment) visit(static_cast<int>(n));
  }
  return true;
}

class Builder {
 public:
  Builder(const deck::ProblemDefinition& def, deck::Diagnostics* diags,
          const std::vector<deck::ShipLoadData>* ship_loads)
      : def_(def), diags_(diags), ship_loads_(ship_loads) {}

  std::optional<BuildResult> Build();

 private:
  // --- diagnostics ----------------------------------------------------------------------
  template <typename R>
  void Err(const R& rec, std::string_view keyword, int word, std::string_view name,
           const std::string& what) {
    deck::WordError(diags_, rec.raw, deck::RecordLabel(keyword, rec.ordinal), word, name, what);
    failed_ = true;
  }
  template <typename R>
  void RecordErr(const R& rec, std::string_view keyword, const std::string& what) {
    diags_->Error(rec.raw.pos, deck::RecordLabel(keyword, rec.ordinal) + ": " + what);
    failed_ = true;
  }
  template <typename R>
  void Warn(const R& rec, std::string_view keyword, int word, std::string_view name,
            const std::string& what) {
    diags_->Warning(deck::WordPos(rec.raw, word), deck::RecordLabel(keyword, rec.ordinal) +
                                                      ", word " + Num(word) + " (" +
                                                      std::string(name) + "): " + what);
  }
  void ProbErr(int word, std::string_view name, const std::string& what) {
    deck::WordError(diags_, def_.prob.raw, "PROB record", word, name, what);
    failed_ = true;
  }
  // An error about a node, at the record that (last) defined it: for constraint problems the
  // word that gave the codes (NODE NODFIX, NODE KSKP for generated nodes, LINE NBC).
  void NodeErr(int index, const std::string& what);

  std::string NodeOutOfRange(int n) const {
    return "node " + Num(n) + " is not defined (PROB declares " + Plural(nn_, "node", "nodes") +
           ")";
  }
  std::string ElementOutOfRange(int e) const {
    return "element " + Num(e) + " is not defined (PROB declares " +
           Plural(ne_, "element", "elements") + ")";
  }

  // --- phases ---------------------------------------------------------------------------
  bool Flags();
  void CheckOrder();
  void Fluids();
  bool FluidIndex(int medium, int* index, std::string* why) const;
  void Materials();
  void Bodies();
  void Limits();
  void Libraries();
  void Nodes();
  void NodeRecord(int index, int previous);
  void NodeLine(int index, int previous);
  void LineRecord(int index, int order_pos);
  bool ResolveCodes(const deck::NodeRecord& rec, bool report, model::Codes* out);
  void Define(int number, const Eigen::Vector3d& p, const model::Codes& codes, NodeOrigin origin,
              RecordRef record);
  void Cover(long long first, long long increment, int count);
  void CheckNodesDefined();
  void Ships();
  void Slaves();
  void BodyLocations();
  void RigidBodies();
  void AngleNodes();
  void LimitLocations();
  void Elements();
  bool ElementFromRecord(const deck::ElemRecord& rec, int record_index, Element* out);
  bool CheckAttachment(const deck::ElemRecord& rec, int word, const char* name, int node);
  void Tensions();
  void InitialState();
  void StrumStrings();

  const deck::ProblemDefinition& def_;
  deck::Diagnostics* diags_;
  const std::vector<deck::ShipLoadData>* ship_loads_;
  bool failed_ = false;

  Model model_;
  int nn_ = 0;
  int ne_ = 0;
  // Per node: kUndefined, kDefined (by a NODE or LINE record) or kCovered (a generation
  // that would have defined it failed, with an error).
  enum : char { kUndefined = 0, kDefined = 1, kCovered = 2 };
  std::vector<char> defined_;
  bool generation_failed_ = false;
  std::vector<char> degrees_;  // per node: its last defining NODE record said DEGREE
  bool nodes_complete_ = false;
  // Per LINE catenary (number - 1): the built catenary (empty when it failed) and its
  // position in def_.order.
  std::vector<std::optional<LineCatenary>> catenaries_;
  std::vector<int> catenary_order_;
  std::vector<int> tens_order_;   // per TENS record: its position in def_.order
  std::vector<int> slave_count_;  // per node: number of slaves naming it as master
  std::vector<int> first_slave_;  // per node: index of its lowest-numbered slave, or -1
  std::vector<int> ship_at_;      // per node: index into model_.ships, or -1
  std::vector<int> buoy_at_;      // per node: index into model_.body_locations of its buoy
  std::vector<int> tens_record_;  // per element: TENS record that set its tension, or -1
};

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
// Nodes: NODE and LINE records in input order (sections 6.11, 6.14)

void Builder::Nodes() {
  deck::ReserveLarge(&model_.nodes, static_cast<std::size_t>(nn_));  // huge pages (memory.h)
  model_.nodes.resize(static_cast<std::size_t>(nn_));
  for (int i = 0; i < nn_; ++i) model_.nodes[static_cast<std::size_t>(i)].id = NodeId::FromIndex(i);
  defined_.assign(static_cast<std::size_t>(nn_), 0);
  degrees_.assign(static_cast<std::size_t>(nn_), 0);
  int previous_node_record = -1;  // the NODE record input before the current one (note 5)
  for (std::size_t pos = 0; pos < def_.order.size(); ++pos) {
    const RecordRef& ref = def_.order[pos];
    if (ref.set == DataSet::kNode) {
      NodeRecord(ref.index, previous_node_record);
      previous_node_record = ref.index;
    } else if (ref.set == DataSet::kLine) {
      LineRecord(ref.index, static_cast<int>(pos));
    }
  }
}

// Constraint codes of a NODE record. Reading taken (section 6.14 note 2, "N - means the node
// is slaved to node N"): a code N > 3 slaves the whole node, so all three codes must name the
// same master; codes 1, 2 and 3 are constraints, so a master is node 4 or above.
bool Builder::ResolveCodes(const deck::NodeRecord& rec, bool report, model::Codes* out) {
  *out = model::Codes{};
  if (!rec.slave()) {
    for (int c = 0; c < 3; ++c) {
      out->constraints[static_cast<std::size_t>(c)] =
          ConstraintOf(rec.constraints[static_cast<std::size_t>(c)]);
    }
    return true;
  }
  const auto& k = rec.constraints;
  if (k[0] != k[1] || k[1] != k[2]) {
    if (report) {
      Err(rec, "NODE", 6, "NODFIX X",
          "a slave node names its master in all three constraint codes (section 6.14 note 2), "
          "found " +
              Num(k[0]) + ", " + Num(k[1]) + ", " + Num(k[2]));
    }
    return false;
  }
  const int master = k[0];
  if (master > nn_) {
    if (report) {
      Err(rec, "NODE", 6, "NODFIX X",
          "master node " + Num(master) + " is not defined (PROB declares " +
              Plural(nn_, "node", "nodes") + ")");
    }
    return false;
  }
  if (master == rec.number) {
    if (report)
      Err(rec, "NODE", 6, "NODFIX X", "node " + Num(master) + " cannot be slaved to itself");
    return false;
  }
  out->constraints = {Constraint::kSlave, Constraint::kSlave, Constraint::kSlave};
  out->master = NodeId{master};
  return true;
}

void Builder::Define(int number, const Eigen::Vector3d& p, const model::Codes& codes,
                     NodeOrigin origin, RecordRef record) {
  const auto i = static_cast<std::size_t>(number - 1);
  Node& n = model_.nodes[i];
  n.position = p;
  n.constraints = codes.constraints;
  n.master = codes.master;
  n.source = {origin, record};
  defined_[i] = kDefined;
  degrees_[i] = 0;
}

void Builder::NodeRecord(int index, int previous) {
  const deck::NodeRecord& r = def_.node[static_cast<std::size_t>(index)];
  if (r.number <= 0) {
    failed_ = true;  // reported by the parser
    return;
  }
  if (r.number > nn_) {
    Err(r, "NODE", 1, "I", NodeOutOfRange(r.number));
    return;
  }
  model::Codes codes;
  if (!ResolveCodes(r, /*report=*/true, &codes)) codes = model::Codes{};
  Define(r.number, ToVector(r.position), codes, NodeOrigin::kNodeRecord, {DataSet::kNode, index});
  degrees_[static_cast<std::size_t>(r.number - 1)] = r.degrees ? 1 : 0;
  if (r.generation_increment > 0) NodeLine(index, previous);
}

// Section 6.14 note 5: KSKP != 0 makes this node the last of a straight line whose first node
// is the one input before it (the previous NODE record); the nodes between are generated
// evenly, numbers incremented by KSKP, with the first node's constraint codes.
void Builder::NodeLine(int index, int previous) {
  const deck::NodeRecord& last = def_.node[static_cast<std::size_t>(index)];
  const int k = last.generation_increment;
  if (previous < 0) {
    Err(last, "NODE", 2, "KSKP",
        "no NODE record comes before this one to start the line of generated nodes (section "
        "6.14 note 5)");
    return;
  }
  const deck::NodeRecord& first = def_.node[static_cast<std::size_t>(previous)];
  if (first.number <= 0 || first.number > nn_) {
    failed_ = true;  // reported with the first record
    return;
  }
  const int f = first.number;
  const int l = last.number;
  if (l <= f) {
    Err(last, "NODE", 2, "KSKP",
        "the generated line runs from node " + Num(f) + " (the NODE record before) to node " +
            Num(l) + ", which must have the higher number (section 6.14 note 5)");
    return;
  }
  if ((l - f) % k != 0) {
    Err(last, "NODE", 2, "KSKP",
        "the node numbers of the line ends " + Num(f) + " and " + Num(l) + " differ by " +
            Num(l - f) + ", not a multiple of KSKP = " + Num(k) + " (section 6.14 note 5)");
    Cover(f + 1, 1, l - f - 1);  // the nodes between are accounted for by this error
    return;
  }
  model::Codes codes;
  if (!ResolveCodes(first, /*report=*/false, &codes)) codes = model::Codes{};
  const Eigen::Vector3d p0 = ToVector(first.position);
  const Eigen::Vector3d p1 = ToVector(last.position);
  const int steps = (l - f) / k;
  for (int j = 1; j < steps; ++j) {
    const double t = static_cast<double>(j) / steps;
    Define(f + j * k, p0 + t * (p1 - p0), codes, NodeOrigin::kNodeGeneration,
           {DataSet::kNode, index});
  }
}

void Builder::LineRecord(int index, int order_pos) {
  const deck::LineRecord& r = def_.line[static_cast<std::size_t>(index)];
  int number = 0;  // catenary number (1, 2, ... in input order), 0 for a straight line
  if (r.catenary()) {
    catenaries_.emplace_back();
    catenary_order_.push_back(order_pos);
    number = static_cast<int>(catenaries_.size());
  }
  if (r.start_node <= 0 || r.end_node <= 0) {
    failed_ = true;  // reported by the parser
    return;
  }
  const int nold = r.start_node;
  const int iend = r.end_node;
  const int k = r.increment;
  const long long nfirst = r.first_node > 0 ? r.first_node : static_cast<long long>(nold) + k;
  if (r.count > 0) {
    const long long nlast = nfirst + static_cast<long long>(r.count - 1) * k;
    if (std::min(nfirst, nlast) < 1 || std::max(nfirst, nlast) > nn_) {
      Err(r, "LINE", r.first_node > 0 ? 6 : 1, r.first_node > 0 ? "NFIRST" : "NUMN",
          "the generated node numbers run from " + Num(nfirst) + " to " + Num(nlast) +
              " (NFIRST = " + Num(nfirst) + ", KSKP = " + Num(k) + ", NUMN = " + Num(r.count) +
              "), outside 1.." + Num(nn_) + " (PROB declares " + Plural(nn_, "node", "nodes") +
              ")");
      return;
    }
  }
  // From here on a failure leaves the nodes this record would generate "accounted for", so
  // that they are not also reported as omitted.
  const auto fail = [&] { Cover(nfirst, k, r.count); };
  bool ok = true;
  const int ends[2] = {nold, iend};
  for (int e = 0; e < 2; ++e) {
    const int n = ends[e];
    const int word = 2 + e;
    const char* name = e == 0 ? "NOLD" : "I";
    if (n > nn_) {
      Err(r, "LINE", word, name, NodeOutOfRange(n));
      ok = false;
    } else if (defined_[static_cast<std::size_t>(n - 1)] == kCovered) {
      failed_ = true;  // left undefined by an earlier failed generation (reported there)
      ok = false;
    } else if (defined_[static_cast<std::size_t>(n - 1)] == kUndefined) {
      Err(r, "LINE", word, name,
          "node " + Num(n) +
              " must be defined by a NODE or LINE record before this LINE record (section 6.11 "
              "note 1)");
      ok = false;
    }
  }
  if (!ok) return fail();
  if (nold == iend && (r.count > 0 || r.catenary())) {
    Err(r, "LINE", 3, "I", "the line must end at a node other than NOLD = " + Num(nold));
    return fail();
  }
  // NBC (word 5): constraint codes of the generated nodes.
  model::Codes codes;
  if (r.copy != deck::BoundaryCopy::kNone) {
    const Node& from = model_.nodes[static_cast<std::size_t>(
        (r.copy == deck::BoundaryCopy::kFromStart ? nold : iend) - 1)];
    codes.constraints = from.constraints;
    codes.master = from.master;
  }
  const Eigen::Vector3d p0 = model_.nodes[static_cast<std::size_t>(nold - 1)].position;
  const Eigen::Vector3d p1 = model_.nodes[static_cast<std::size_t>(iend - 1)].position;
  const RecordRef ref{DataSet::kLine, index};

  if (!r.catenary()) {
    // NCAT = 0: NUMN nodes evenly spaced between NOLD and I (note 3).
    if (r.catenary_limit_set > 0) {
      Warn(r, "LINE", 10, "LIMCAT", "ignored: LIMCAT is used only with NCAT = 1");
    }
    for (int j = 0; j < r.count; ++j) {
      const double t = static_cast<double>(j + 1) / (r.count + 1);
      Define(static_cast<int>(nfirst + static_cast<long long>(j) * k), p0 + t * (p1 - p0), codes,
             NodeOrigin::kLineGeneration, ref);
    }
    return;
  }

  // Catenary (NCAT = 1, 2, 3): in the vertical plane through NOLD and I (catenary.h).
  const Gravity& g = model_.flags.gravity;
  if (!g.active()) {
    Err(r, "LINE", 7, "NCAT", "catenary generation needs gravity (IDIR != 0 on the PROB record)");
    return fail();
  }
  const bool laid = r.shape != deck::LineShape::kCatenaryFree;
  bool params_ok = true;
  if (!(r.catenary_weight != 0.0)) {
    Err(r, "LINE", 8, "GCATW",
        "a catenary needs its weight per unit length (a weightless line is straight: NCAT = 0)");
    params_ok = false;
  } else if (laid && r.catenary_weight < 0.0) {
    Err(r, "LINE", 8, "GCATW",
        "a buoyant line (negative weight " + Real(r.catenary_weight) +
            ") cannot be laid on the bottom (NCAT = " + Num(static_cast<int>(r.shape)) + ")");
    params_ok = false;
  }
  if (!(r.catenary_tension > 0.0)) {
    Err(r, "LINE", 9, "GCATH",
        "a catenary needs a positive horizontal tension component, found " +
            deck::DescribeWord(r.raw.Find(9)));
    params_ok = false;
  }
  int limit_index = -1;
  if (r.catenary_limit_set > 0) {
    if (r.shape == deck::LineShape::kCatenaryFree) {
      Warn(r, "LINE", 10, "LIMCAT", "ignored: LIMCAT is used only with NCAT = 1");
    } else {
      limit_index = model_.FindLimit(r.catenary_limit_set);
      if (limit_index < 0) {
        Err(r, "LINE", 10, "LIMCAT",
            "limit set " + Num(r.catenary_limit_set) + " is not defined by a LIMI record");
      }
    }
  }
  if (!params_ok) return fail();
  const Eigen::Vector3d down = g.direction();
  const Eigen::Vector3d up = -down;
  const Eigen::Vector3d d = p1 - p0;
  const double rise = d.dot(up);
  const Eigen::Vector3d horizontal = d - rise * up;
  const double span = horizontal.norm();
  if (rise < 0.0) {
    Err(r, "LINE", 2, "NOLD",
        "NOLD must be the lowest node of a catenary (section 6.11 word 2), but node " + Num(nold) +
            " is " + Real(-rise) + " above node " + Num(iend));
    return fail();
  }
  physics::CatenaryMode mode = physics::CatenaryMode::kFreeSag;
  if (r.shape == deck::LineShape::kCatenaryOnBottom) mode = physics::CatenaryMode::kLaidOnBottom;
  if (r.shape == deck::LineShape::kCatenaryNoBottomNodes) {
    mode = physics::CatenaryMode::kLaidNoBottomNodes;
  }
  std::string why;
  std::optional<physics::CatenaryLayout> layout = physics::CatenaryLayout::Create(
      mode, span, rise, r.catenary_weight, r.catenary_tension, &why);
  if (!layout) {
    Err(r, "LINE", 7, "NCAT",
        "cannot generate catenary " + Num(number) + " from node " + Num(nold) + " to node " +
            Num(iend) + ": " + why);
    return fail();
  }
  // Reading of catenary.h: a laid line lies on the horizontal through NOLD (the manual's
  // default level). When LIMCAT names a limit at another level, say so.
  if (limit_index >= 0) {
    const LimitSet& ls = model_.limits[static_cast<std::size_t>(limit_index)];
    const double at = p0[g.axis];
    if (std::abs(at - ls.coordinate) > std::max(ls.tolerance, 1e-9 * (1.0 + std::abs(at)))) {
      Warn(r, "LINE", 10, "LIMCAT",
           "the line is laid on the level of NOLD (node " + Num(nold) + " at coordinate " +
               Real(at) + "), not at the coordinate " + Real(ls.coordinate) + " of limit set " +
               Num(ls.number));
    }
  }
  LineCatenary cat(*layout);
  cat.number = number;
  cat.low_node = NodeId{nold};
  cat.high_node = NodeId{iend};
  cat.origin = p0;
  cat.horizontal = span > 0.0 ? Eigen::Vector3d(horizontal / span) : Eigen::Vector3d::Zero();
  cat.up = up;
  cat.limit_index = limit_index;
  cat.record_index = index;
  cat.order_index = order_pos;
  const std::vector<physics::LineStation> stations = layout->Stations(r.count);
  for (std::size_t j = 0; j < stations.size() && static_cast<int>(j) < r.count; ++j) {
    const int n = static_cast<int>(nfirst + static_cast<long long>(j) * k);
    Define(n, cat.ToSpace(stations[j].x, stations[j].y), codes, NodeOrigin::kLineGeneration, ref);
    if (stations[j].on_bottom && limit_index >= 0) {
      model_.limit_locations.push_back({NodeId{n}, limit_index, LimitSource::kLimcat, index});
    }
  }
  catenaries_[static_cast<std::size_t>(number - 1)] = std::move(cat);
}

void Builder::Cover(long long first, long long increment, int count) {
  generation_failed_ = true;
  for (int j = 0; j < count; ++j) {
    const long long n = first + j * increment;
    if (n < 1 || n > nn_) break;
    char& d = defined_[static_cast<std::size_t>(n - 1)];
    if (d == kUndefined) d = kCovered;
  }
}

// Section 6.14 note 6 and 10.1 "NODES OMITTED IN GENERATION" (SEADYN lists ones and zeros;
// we list the missing node numbers compactly).
void Builder::CheckNodesDefined() {
  std::vector<int> missing;
  for (int i = 0; i < nn_; ++i) {
    if (defined_[static_cast<std::size_t>(i)] == kUndefined) missing.push_back(i + 1);
  }
  nodes_complete_ = missing.empty() && !generation_failed_;
  if (missing.empty()) return;
  const bool one = missing.size() == 1;
  ProbErr(1, "NN",
          "NODES OMITTED IN GENERATION: " + CompactNumberList(missing, "node", "nodes") + " (" +
              Num(static_cast<long long>(missing.size())) + " of " + Num(nn_) + ") " +
              (one ? "is" : "are") + " not defined by NODE or LINE records (section 6.14 note 6)");
}

// ---------------------------------------------------------------------------------------------
// Masters, slaves, ships, bodies (sections 6.4, 6.5, 6.14, 6.15)

void Builder::Slaves() {
  slave_count_.assign(static_cast<std::size_t>(nn_), 0);
  int slaves = 0;
  int lowest_slave = 0;
  int highest_other = 0;
  first_slave_.assign(static_cast<std::size_t>(nn_), -1);
  for (int i = 0; i < nn_; ++i) {
    const Node& n = model_.nodes[static_cast<std::size_t>(i)];
    if (!n.master.valid()) {
      // (An undefined node was reported as omitted; it does not count here.)
      if (defined_[static_cast<std::size_t>(i)] == kDefined) highest_other = i + 1;
      continue;
    }
    ++slaves;
    if (lowest_slave == 0) lowest_slave = i + 1;
    const Node& m = model_.nodes[static_cast<std::size_t>(n.master.index())];
    if (m.master.valid()) {
      NodeErr(i, "node " + Num(i + 1) + " is slaved to node " + Num(n.master.number) +
                     ", which is itself a slave (of node " + Num(m.master.number) + ")");
      continue;
    }
    ++slave_count_[static_cast<std::size_t>(n.master.index())];
    int& first = first_slave_[static_cast<std::size_t>(n.master.index())];
    if (first < 0) first = i;
  }
  model_.slave_count = slaves;
  if (lowest_slave != 0 && lowest_slave < highest_other) {
    NodeErr(lowest_slave - 1,
            "slave node " + Num(lowest_slave) + " is numbered before node " + Num(highest_other) +
                ", which is not a slave: slave nodes must be numbered last (section 6.14 note 3)");
  }
}

void Builder::Ships() {
  ship_at_.assign(static_cast<std::size_t>(nn_), -1);
  const int nsfile = model_.flags.ship_file;
  const int on_file = nsfile < 0 ? -nsfile : nsfile;
  for (std::size_t i = 0; i < def_.ship.size(); ++i) {
    const deck::ShipRecord& r = def_.ship[i];
    const int ship_number = static_cast<int>(i) + 1;
    if (r.node <= 0) {
      failed_ = true;
      continue;
    }
    if (r.node > nn_) {
      Err(r, "SHIP", 1, "ISHIP", NodeOutOfRange(r.node));
      continue;
    }
    const Node& node = model_.nodes[static_cast<std::size_t>(r.node - 1)];
    if (node.master.valid()) {
      Err(r, "SHIP", 1, "ISHIP",
          "node " + Num(r.node) + " is a slave (of node " + Num(node.master.number) +
              ") and cannot be a ship's position node");
      continue;
    }
    if (ship_at_[static_cast<std::size_t>(r.node - 1)] >= 0) {
      const deck::ShipRecord& other = def_.ship[static_cast<std::size_t>(
          model_.ships[static_cast<std::size_t>(ship_at_[static_cast<std::size_t>(r.node - 1)])]
              .record_index)];
      Err(r, "SHIP", 1, "ISHIP",
          "a ship is already located at node " + Num(r.node) + " by " +
              deck::RecordLabel("SHIP", other.ordinal));
      continue;
    }
    if (r.node + 1 > nn_) {
      Err(r, "SHIP", 1, "ISHIP",
          "the ship at node " + Num(r.node) + " needs node " + Num(r.node + 1) +
              " for its angles (a rigid body is a node pair, section 6.14 note 1), but PROB "
              "declares " +
              Plural(nn_, "node", "nodes"));
    }
    // 10.1 SHIP DATA INPUT ERROR: a ship (or ship scaling) from a load file that does not
    // exist, or a ship number beyond those on the file.
    const std::string header = "SHIP DATA INPUT ERROR ON " + Num(ship_number) +
                               ": NO. OF SHIPS ON FILE = " + Num(on_file) +
                               ", LOAD FUNCTION OPTION = " + Num(r.load_source);
    if (r.load_source != 0 && nsfile == 0) {
      Err(r, "SHIP", 2, "LSHP",
          header +
              " (the loads are to come from a ship load file, but NSFILE = 0 on the PROB "
              "record gives none)");
    } else if (r.load_source > on_file && nsfile != 0) {
      Err(r, "SHIP", 2, "LSHP",
          header + " (the ship load file has no ship " + Num(r.load_source) + ")");
    }
    Ship s;
    s.node = NodeId{r.node};
    s.load_source = r.load_source;
    s.propeller_coefficient = r.propeller_coefficient;
    s.resistance_coefficient = r.resistance_coefficient;
    s.wetted_surface_coefficient = r.wetted_surface_coefficient;
    s.midship_coefficient = r.midship_coefficient;
    s.length = r.length;
    s.end_wind_area = r.end_wind_area;
    s.side_wind_area = r.side_wind_area;
    s.waterline_length = r.waterline_length;
    s.beam = r.beam;
    s.draft = r.draft;
    s.displacement = r.displacement;
    s.propeller_area = r.propeller_area;
    s.wind_force_factor = r.wind_force_factor;
    s.current_force_factor = r.current_force_factor;
    s.length_factor = r.length_factor;
    s.velocity_factor = r.velocity_factor;
    s.restoring = r.restoring;
    s.record_index = static_cast<int>(i);
    bool dimensions_given = false;
    for (int w = 7; w <= 14; ++w) {
      const deck::Word* word = r.raw.Find(w);
      if (word != nullptr && !word->empty() && word->number != 0.0) dimensions_given = true;
    }
    s.scaled = r.load_source != 0 && dimensions_given;
    // Analytical load functions (appendix G) and the search for an equivalent ship use the
    // moored ship's own dimensions: they must be given (not silently zero).
    if (r.load_source <= 0) {
      const char* use = r.load_source == 0 ? "analytical load functions (LSHP = 0, appendix G) need"
                                           : "the search for an equivalent ship (LSHP = -1) needs";
      const struct {
        int word;
        const char* name;
        double value;
        const char* what;
      } needed[] = {{7, "SLT", r.length, "total length"},
                    {10, "SLWL", r.waterline_length, "waterline length"},
                    {11, "SBEAM", r.beam, "beam"},
                    {12, "SDRFT", r.draft, "draft"},
                    {13, "SDSP", r.displacement, "volume displacement"}};
      for (const auto& n : needed) {
        if (!(n.value > 0.0)) {
          Err(r, "SHIP", n.word, n.name, std::string(use) + " the ship's " + n.what);
        }
      }
    }
    // The draft: given, or the load file ship's (converted by FSLEN, note 3).
    double draft = r.draft;
    if (!(draft > 0.0) && r.load_source > 0 && ship_loads_ != nullptr &&
        r.load_source <= static_cast<int>(ship_loads_->size())) {
      draft = (*ship_loads_)[static_cast<std::size_t>(r.load_source - 1)].draft * r.length_factor;
    }
    if (r.water_depth_given) {
      s.water_depth = r.water_depth;
      // The depth correction of appendix G (G-5) divides by (h/H)^2 - 1: it needs h > H.
      if (draft > 0.0 && draft >= r.water_depth) {
        Err(r, "SHIP", 23, "WDEPTH",
            "DEPTH CORRECTION ERROR -- SHIP DRAFT EXCEEDS WATER DEPTH: the draft " + Real(draft) +
                " is not less than the water depth " + Real(r.water_depth));
      }
    } else {
      s.water_depth = 10.0 * draft;  // note 6 default (0 when the draft is unknown)
    }
    ship_at_[static_cast<std::size_t>(r.node - 1)] = static_cast<int>(model_.ships.size());
    model_.ships.push_back(s);
  }
}

void Builder::BodyLocations() {
  buoy_at_.assign(static_cast<std::size_t>(nn_), -1);
  const bool gravity = model_.flags.gravity.active();
  for (std::size_t i = 0; i < def_.bloc.size(); ++i) {
    const deck::BlocRecord& r = def_.bloc[i];
    if (r.body <= 0 || r.first_node <= 0 || r.last_node <= 0) {
      failed_ = true;
      continue;
    }
    const int body_index = model_.FindBody(r.body);
    if (body_index < 0) {
      Err(r, "BLOC", 1, "LBODN", "body " + Num(r.body) + " is not defined by a BODY record");
    }
    int limit_index = -1;
    if (r.limit_set > 0) {
      if (!gravity) {
        Err(r, "BLOC", 5, "LIMSET",
            "limits need gravity (IDIR != 0 on the PROB record, section 6.10)");
      } else {
        limit_index = model_.FindLimit(r.limit_set);
        if (limit_index < 0) {
          Err(r, "BLOC", 5, "LIMSET",
              "limit set " + Num(r.limit_set) + " is not defined by a LIMI record");
        }
      }
    }
    bool range_ok = true;
    if (r.first_node > nn_) {
      Err(r, "BLOC", 2, "LBEG", NodeOutOfRange(r.first_node));
      range_ok = false;
    }
    if (r.last_node > nn_ && r.last_node != r.first_node) {  // LEND defaults to LBEG
      Err(r, "BLOC", 3, "LEND", NodeOutOfRange(r.last_node));
      range_ok = false;
    }
    if (!range_ok) continue;
    const bool walked = ForRange(r.first_node, r.last_node, r.increment, [&](int n) {
      const auto ni = static_cast<std::size_t>(n - 1);
      if (n >= 2 && (slave_count_[ni - 1] > 0 || ship_at_[ni - 1] >= 0)) {
        Err(r, "BLOC", 2, "LBEG",
            "node " + Num(n) + " is the angle node of the rigid body at node " + Num(n - 1) +
                ": a body cannot be located there");
        return;
      }
      if (body_index < 0) return;
      const Body& body = model_.bodies[static_cast<std::size_t>(body_index)];
      BodyLocation loc;
      loc.body_index = body_index;
      loc.node = NodeId{n};
      loc.record_index = static_cast<int>(i);
      if (slave_count_[ni] > 0) {
        // A body at a master node is a mooring buoy (a rigid body, section 6.4 note 2).
        if (ship_at_[ni] >= 0) {
          Err(r, "BLOC", 2, "LBEG",
              "node " + Num(n) +
                  " is a ship's position node and cannot also be a mooring buoy location");
          return;
        }
        if (buoy_at_[ni] >= 0) {
          const deck::BlocRecord& other = def_.bloc[static_cast<std::size_t>(
              model_.body_locations[static_cast<std::size_t>(buoy_at_[ni])].record_index)];
          Err(r, "BLOC", 2, "LBEG",
              "a mooring buoy is already located at node " + Num(n) + " by " +
                  deck::RecordLabel("BLOC", other.ordinal));
          return;
        }
        if (slave_count_[ni] < 2) {
          Err(r, "BLOC", 2, "LBEG",
              "IMPROPERLY DEFINED MOORING BUOY AT NODE " + Num(n) +
                  ": NO. OF SLAVES FOUND = " + Num(slave_count_[ni]) +
                  " (moorings require at least two slaves, section 6.4 note 2)");
        }
        if (body.cylinder()) {
          Err(r, "BLOC", 1, "LBODN",
              "body " + Num(body.number) + " is cylindrical (BLEN = " + Real(body.length) +
                  ") and cannot be the mooring buoy at node " + Num(n) + " (section 6.5 note 2)");
        }
        loc.mooring_buoy = true;
        buoy_at_[ni] = static_cast<int>(model_.body_locations.size());
      }
      model_.body_locations.push_back(loc);
      if (limit_index >= 0) {
        model_.limit_locations.push_back(
            {NodeId{n}, limit_index, LimitSource::kBloc, static_cast<int>(i)});
      }
    });
    if (!walked) {
      Err(r, "BLOC", 4, "LINC",
          "LINC = " + Num(r.increment) + " does not lead from LBEG = " + Num(r.first_node) +
              " to LEND = " + Num(r.last_node));
    }
  }
}

void Builder::RigidBodies() {
  std::vector<int> body_of(static_cast<std::size_t>(nn_), -1);
  for (int i = 0; i < nn_; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const bool master = slave_count_[ui] > 0;
    if (!master && ship_at_[ui] < 0) continue;
    RigidBody b;
    if (ship_at_[ui] >= 0) {
      b.kind = RigidBodyKind::kShip;
      b.ship_index = ship_at_[ui];
    } else if (buoy_at_[ui] >= 0) {
      b.kind = RigidBodyKind::kMooringBuoy;
      b.body_location_index = buoy_at_[ui];
    } else {
      // Section 6.14 notes 1 and 8: a master is the position node of a ship or mooring buoy.
      const int first_slave = first_slave_[ui];
      if (first_slave >= 0) {
        NodeErr(first_slave, "node " + Num(first_slave + 1) + " is slaved to node " + Num(i + 1) +
                                 ", which is neither a ship (SHIP) nor a mooring buoy (BLOC): a "
                                 "master is the position node of a rigid body (section 6.14 "
                                 "notes 1, 8)");
      } else {
        failed_ = true;
      }
      continue;
    }
    b.position_node = NodeId::FromIndex(i);
    b.angle_node = NodeId::FromIndex(i + 1);
    if (i + 1 >= nn_) {
      if (b.kind == RigidBodyKind::kMooringBuoy) {
        const deck::BlocRecord& r = def_.bloc[static_cast<std::size_t>(
            model_.body_locations[static_cast<std::size_t>(b.body_location_index)].record_index)];
        Err(r, "BLOC", 2, "LBEG",
            "the mooring buoy at node " + Num(i + 1) + " needs node " + Num(i + 2) +
                " for its angles (a rigid body is a node pair, section 6.14 note 1), but PROB "
                "declares " +
                Plural(nn_, "node", "nodes"));
      } else {
        failed_ = true;  // reported with the SHIP record
      }
      continue;
    }
    const Node& angle = model_.nodes[ui + 1];
    if (angle.master.valid()) {
      NodeErr(i + 1, "node " + Num(i + 2) + " is the angle node of the rigid body at node " +
                         Num(i + 1) + " and cannot be a slave");
    }
    if (slave_count_[ui + 1] > 0 || ship_at_[ui + 1] >= 0) {
      NodeErr(i + 1, "node " + Num(i + 2) + " is the angle node of the rigid body at node " +
                         Num(i + 1) + " and cannot be the position node of another");
    }
    body_of[ui] = static_cast<int>(model_.rigid_bodies.size());
    model_.rigid_bodies.push_back(std::move(b));
  }
  for (int i = 0; i < nn_; ++i) {
    Node& n = model_.nodes[static_cast<std::size_t>(i)];
    if (!n.master.valid()) continue;
    n.role = NodeRole::kSlave;
    const int b = body_of[static_cast<std::size_t>(n.master.index())];
    if (b >= 0) model_.rigid_bodies[static_cast<std::size_t>(b)].slaves.push_back(n.id);
  }
  for (const RigidBody& b : model_.rigid_bodies) {
    model_.nodes[static_cast<std::size_t>(b.position_node.index())].role = NodeRole::kBodyPosition;
    model_.nodes[static_cast<std::size_t>(b.angle_node.index())].role = NodeRole::kBodyAngle;
  }
}

// DFLAG (section 6.14 word 9, note 1): angle nodes given in degrees are converted to radians.
void Builder::AngleNodes() {
  for (int i = 0; i < nn_; ++i) {
    if (!degrees_[static_cast<std::size_t>(i)]) continue;
    Node& n = model_.nodes[static_cast<std::size_t>(i)];
    if (n.role == NodeRole::kBodyAngle) {
      n.position *= kDegree;
    } else {
      Warn(def_.node[static_cast<std::size_t>(n.source.record.index)], "NODE", 9, "DFLAG",
           "ignored: DEGREE applies to angle nodes, and node " + Num(i + 1) +
               " is not the angle node of a ship or mooring buoy (section 6.14 note 1)");
    }
  }
}

void Builder::LimitLocations() {
  if (!model_.flags.gravity.active()) return;  // reported by Limits()
  for (std::size_t i = 0; i < def_.lloc.size(); ++i) {
    const deck::LlocRecord& r = def_.lloc[i];
    if (r.limit_set <= 0 || r.first_node <= 0 || r.last_node <= 0) {
      failed_ = true;
      continue;
    }
    const int limit_index = model_.FindLimit(r.limit_set);
    if (limit_index < 0) {
      Err(r, "LLOC", 1, "LIMSET",
          "limit set " + Num(r.limit_set) + " is not defined by a LIMI record");
    }
    bool range_ok = true;
    if (r.first_node > nn_) {
      Err(r, "LLOC", 2, "LBEG", NodeOutOfRange(r.first_node));
      range_ok = false;
    }
    if (r.last_node > nn_ && r.last_node != r.first_node) {  // LEND defaults to LBEG
      Err(r, "LLOC", 3, "LEND", NodeOutOfRange(r.last_node));
      range_ok = false;
    }
    if (!range_ok || limit_index < 0) continue;
    bool angle_reported = false;
    const bool walked = ForRange(r.first_node, r.last_node, r.increment, [&](int n) {
      if (model_.nodes[static_cast<std::size_t>(n - 1)].role == NodeRole::kBodyAngle) {
        if (!angle_reported) {
          Err(r, "LLOC", 2, "LBEG",
              "node " + Num(n) + " is the angle node of the rigid body at node " + Num(n - 1) +
                  ": limits cannot be applied to it");
        }
        angle_reported = true;
        return;
      }
      model_.limit_locations.push_back(
          {NodeId{n}, limit_index, LimitSource::kLloc, static_cast<int>(i)});
    });
    if (!walked) {
      Err(r, "LLOC", 4, "LINC",
          "LINC = " + Num(r.increment) + " does not lead from LBEG = " + Num(r.first_node) +
              " to LEND = " + Num(r.last_node));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Elements (section 6.6), TENS (6.17), the initial state (6.6 note 2)

// Why an element cannot be attached to node n ("" when it can).
std::string AttachmentProblem(const Model& model, int n) {
  const Node& node = model.nodes[static_cast<std::size_t>(n - 1)];
  if (node.role == NodeRole::kBodyAngle) {
    return "node " + Num(n) + " is the angle node of the rigid body at node " + Num(n - 1) +
           " (its coordinates are angles): elements cannot be attached to it";
  }
  if (node.role == NodeRole::kBodyPosition) {
    return "node " + Num(n) +
           " is the position node of a rigid body: lines attach to ships and mooring buoys "
           "through slave nodes (section 6.14 note 8)";
  }
  return {};
}

bool Builder::ElementFromRecord(const deck::ElemRecord& r, int record_index, Element* el) {
  bool ok = true;
  const int ends[2] = {r.first_node, r.second_node};
  for (int e = 0; e < 2; ++e) {
    const int n = ends[e];
    const int word = 2 + e;
    const char* name = e == 0 ? "IT1" : "IT2";
    if (n <= 0) {
      failed_ = true;  // reported by the parser
      ok = false;
    } else if (n > nn_) {
      Err(r, "ELEM", word, name, NodeOutOfRange(n));
      ok = false;
    } else {
      const std::string problem = AttachmentProblem(model_, n);
      if (!problem.empty()) {
        Err(r, "ELEM", word, name, problem);
        ok = false;
      }
    }
  }
  if (ok && r.first_node == r.second_node) {
    Err(r, "ELEM", 3, "IT2", "both ends of the element are node " + Num(r.first_node));
    ok = false;
  }
  int material_index = -1;
  if (r.material <= 0) {
    failed_ = true;
    ok = false;
  } else {
    material_index = model_.FindMaterial(r.material);
    if (material_index < 0) {
      Err(r, "ELEM", 5, "MAT", "material " + Num(r.material) + " is not defined by a MATE record");
      ok = false;
    }
  }
  int fluid_index = 0;
  std::string why;
  if (!FluidIndex(r.medium, &fluid_index, &why)) {
    Err(r, "ELEM", 11, "MEDIUM", why);
    ok = false;
  }
  // DSO: used with ISIGO = 2 and by catenary elements (note 4); -N names LINE catenary N.
  const bool uses_dso =
      model_.initial_state == InitialState::kGuessedDeformed || r.kind == ElementKind::kCatenary;
  const int ncat = static_cast<int>(catenaries_.size());
  if (r.catenary_line > 0 && uses_dso && r.catenary_line > ncat) {
    Err(r, "ELEM", 10, "DSO",
        "catenary " + Num(r.catenary_line) + " is not defined (the LINE records define " +
            Plural(ncat, "catenary", "catenaries") + ")");
    ok = false;
  }
  if (uses_dso && r.catenary_line == 0 && !(r.unstretched_length > 0.0)) {
    if (r.kind == ElementKind::kCatenary) {
      failed_ = true;  // the parser reported the missing DSO
    } else {
      Err(r, "ELEM", 10, "DSO",
          "ISIGO = 2 needs the unstretched length DSO (section 6.6 note 2), found " +
              deck::DescribeWord(r.raw.Find(10)));
    }
    ok = false;
  }
  if (!uses_dso && (r.catenary_line > 0 || r.unstretched_length != 0.0)) {
    Warn(r, "ELEM", 10, "DSO",
         "ignored: DSO is used only with ISIGO = 2 and by catenary elements (KOMP = -1)");
  }
  if (r.kind != ElementKind::kCompression && r.tension < 0.0) {
    Err(r, "ELEM", 9, "SIG",
        "an element that cannot support compression (KOMP = " + Num(static_cast<int>(r.kind)) +
            ") cannot have the initial tension " + Real(r.tension));
    ok = false;
  }
  el->id = ElementId{r.number};
  el->nodes = {NodeId{r.first_node}, NodeId{r.second_node}};
  el->material_index = material_index;
  el->kind = r.kind;
  el->fluid_index = fluid_index;
  el->initial_tension = r.tension;
  el->unstretched_length = uses_dso ? r.unstretched_length : 0.0;
  el->catenary_line = uses_dso ? r.catenary_line : 0;
  el->source = {record_index, false};
  return ok;
}

// Section 6.6 note 1 (and 10.1 ELEMENT GENERATION ERROR): records in ascending element order,
// the first and the last (NE) given; the elements omitted between two records are generated
// from the one before the gap, node numbers incremented by the KSKP of the record after it,
// with the same properties.
void Builder::Elements() {
  const auto& recs = def_.elem;
  deck::ReserveLarge(&model_.elements, static_cast<std::size_t>(ne_));  // huge pages
  model_.elements.resize(static_cast<std::size_t>(ne_));                // id 0 until defined
  if (recs.empty()) {
    if (ne_ > 0) {
      ProbErr(2, "NE",
              "ELEMENT GENERATION ERROR: no ELEM record was input (PROB declares " +
                  Plural(ne_, "element", "elements") + ")");
    }
    return;
  }
  for (const deck::ElemRecord& r : recs) {
    if (r.number <= 0) {
      failed_ = true;  // the parser reported it; the numbering cannot be followed
      model_.elements.assign(static_cast<std::size_t>(ne_), Element{});
      return;
    }
  }
  // ISIGO is given on the first record only (word 8, note 2).
  model_.initial_state = recs.front().initial_state;
  int previous = 0;  // element number of the last accepted record
  bool previous_ok = false;
  for (std::size_t i = 0; i < recs.size(); ++i) {
    const deck::ElemRecord& r = recs[i];
    if (i > 0 && r.initial_state_given && r.initial_state != model_.initial_state) {
      Warn(r, "ELEM", 8, "ISIGO",
           "ignored: ISIGO is taken from the first ELEM record (section 6.6 word 8), which gives " +
               Num(static_cast<int>(model_.initial_state)));
    }
    if (r.number > ne_) {
      Err(r, "ELEM", 1, "I",
          "ELEMENT GENERATION ERROR: element " + Num(r.number) + " is beyond the " +
              Plural(ne_, "element", "elements") + " PROB declares");
      continue;
    }
    if (i == 0 && r.number != 1) {
      Err(r, "ELEM", 1, "I",
          "ELEMENT GENERATION ERROR: the first element was not input (the first ELEM record "
          "gives element " +
              Num(r.number) + ", section 6.6 note 1)");
    }
    if (r.number <= previous) {
      Err(r, "ELEM", 1, "I",
          "ELEMENT GENERATION ERROR: element cards are not in increasing element number order "
          "(element " +
              Num(r.number) + " follows element " + Num(previous) + ", section 6.6 note 1)");
      continue;
    }
    Element el;
    const bool ok = ElementFromRecord(r, static_cast<int>(i), &el);
    if (previous > 0 && r.number > previous + 1 && previous_ok) {
      const Element base = model_.elements[static_cast<std::size_t>(previous - 1)];
      const int k = r.node_increment;  // the parser made 0 or absent 1
      for (int e = previous + 1; e < r.number; ++e) {
        const long long d = static_cast<long long>(e - previous) * k;
        const long long n1 = base.nodes[0].number + d;
        const long long n2 = base.nodes[1].number + d;
        if (std::min(n1, n2) < 1 || std::max(n1, n2) > nn_) {
          Err(r, "ELEM", 7, "KSKP",
              "ELEMENT GENERATION ERROR: generated element " + Num(e) + " would join nodes " +
                  Num(n1) + " and " + Num(n2) + ", outside 1.." + Num(nn_) + " (PROB declares " +
                  Plural(nn_, "node", "nodes") + ")");
          break;
        }
        std::string problem = AttachmentProblem(model_, static_cast<int>(n1));
        if (problem.empty()) problem = AttachmentProblem(model_, static_cast<int>(n2));
        if (!problem.empty()) {
          Err(r, "ELEM", 7, "KSKP", "generated element " + Num(e) + ": " + problem);
          break;
        }
        Element g = base;
        g.id = ElementId{e};
        g.nodes = {NodeId{static_cast<int>(n1)}, NodeId{static_cast<int>(n2)}};
        g.source = {base.source.record_index, true};
        model_.elements[static_cast<std::size_t>(e - 1)] = g;
      }
    }
    if (ok) model_.elements[static_cast<std::size_t>(r.number - 1)] = el;
    previous = r.number;
    previous_ok = ok;
  }
  if (previous < ne_) {
    Err(recs.back(), "ELEM", 1, "I",
        "ELEMENT GENERATION ERROR: the last element was not input (the last ELEM record gives "
        "element " +
            Num(previous) + ", PROB declares " + Plural(ne_, "element", "elements") +
            ", section 6.6 note 1)");
  }
  // An element left undefined by an error keeps id 0; make sure the model is not returned.
  for (const Element& e : model_.elements) {
    if (!e.id.valid()) {
      failed_ = true;
      break;
    }
  }
}

void Builder::Tensions() {
  tens_record_.assign(static_cast<std::size_t>(ne_), -1);
  const int ncat = static_cast<int>(catenaries_.size());
  for (std::size_t t = 0; t < def_.tens.size(); ++t) {
    const deck::TensRecord& r = def_.tens[t];
    if (r.first_element <= 0 || r.last_element <= 0) {
      failed_ = true;
      continue;
    }
    bool range_ok = true;
    if (r.first_element > ne_) {
      Err(r, "TENS", 1, "LBEG", ElementOutOfRange(r.first_element));
      range_ok = false;
    }
    if (r.last_element > ne_ && r.last_element != r.first_element) {  // LEND defaults to LBEG
      Err(r, "TENS", 2, "LEND", ElementOutOfRange(r.last_element));
      range_ok = false;
    }
    const LineCatenary* cat = nullptr;
    const int n = r.catenary_line;
    if (n > 0) {
      if (n > ncat) {
        Err(r, "TENS", 4, "LCODE",
            "catenary " + Num(n) + " is not defined (the LINE records define " +
                Plural(ncat, "catenary", "catenaries") + ")");
        continue;
      }
      if (catenary_order_[static_cast<std::size_t>(n - 1)] > tens_order_[t]) {
        const RecordRef& line_ref =
            def_.order[static_cast<std::size_t>(catenary_order_[static_cast<std::size_t>(n - 1)])];
        Err(r, "TENS", 4, "LCODE",
            "the TENS record must not precede the LINE record that generates catenary " + Num(n) +
                " (section 6.17 note 2), but " +
                deck::RecordLabel("LINE",
                                  def_.line[static_cast<std::size_t>(line_ref.index)].ordinal) +
                " comes after it");
        continue;
      }
      if (!catenaries_[static_cast<std::size_t>(n - 1)]) {
        failed_ = true;  // the catenary's own error was reported
        continue;
      }
      cat = &*catenaries_[static_cast<std::size_t>(n - 1)];
    }
    if (!range_ok) continue;
    bool reported = false;
    const bool walked = ForRange(r.first_element, r.last_element, r.increment, [&](int e) {
      Element& el = model_.elements[static_cast<std::size_t>(e - 1)];
      if (!el.id.valid() || reported) return;
      double tension = r.tension;
      if (cat != nullptr) {
        if (!nodes_complete_) return;
        const double span = cat->layout.span();
        const double tol = 1e-6 * std::max(span, 1.0);
        double x[2];
        for (int k = 0; k < 2; ++k) {
          x[k] = cat->PlaneX(model_.nodes[static_cast<std::size_t>(el.nodes[k].index())].position);
          if (x[k] < -tol || x[k] > span + tol) {
            Err(r, "TENS", 4, "LCODE",
                "element " + Num(e) + " is not on catenary " + Num(n) + ": its node " +
                    Num(el.nodes[k].number) +
                    " lies outside the catenary's horizontal span "
                    "from node " +
                    Num(cat->low_node.number) + " to node " + Num(cat->high_node.number));
            reported = true;
            return;
          }
          x[k] = std::clamp(x[k], 0.0, span);
        }
        tension = cat->layout.TensionAtArcMidpoint(std::min(x[0], x[1]), std::max(x[0], x[1]));
      } else if (tension < 0.0 && el.kind != ElementKind::kCompression) {
        Err(r, "TENS", 5, "SIG",
            "element " + Num(e) +
                " cannot support compression (KOMP = " + Num(static_cast<int>(el.kind)) +
                ") and cannot have the initial tension " + Real(tension));
        reported = true;
        return;
      }
      el.initial_tension = tension;
      tens_record_[static_cast<std::size_t>(e - 1)] = static_cast<int>(t);
    });
    if (!walked) {
      Err(r, "TENS", 3, "LINC",
          "LINC = " + Num(r.increment) + " does not lead from LBEG = " + Num(r.first_element) +
              " to LEND = " + Num(r.last_element));
    }
  }
}

// Section 6.6 note 2: unstretched lengths and tensions from ISIGO (l = the distance between
// the element's initial node positions).
//   ISIGO 0: l0 = l / (1 + eps(SIG)), the tension SIG (equilibrium);
//   ISIGO 1: l0 = l, SIG a dummy tension;
//   ISIGO 2: l0 = DSO, tension from the law at eps = (l - l0) / l0 (0 when a tension-only
//            element is slack).
// Catenary elements (KOMP = -1) always take l0 from DSO (note 4); their tension is the SIG (or
// TENS) estimate, since the catenary element computes its own end forces. DSO = -N is the
// unstretched length along LINE catenary N between the element's nodes (for the element's
// material law). An element of zero length (both nodes at one position: the payout element of
// example 8.4 before its mitosis) is accepted: l0 = 0 unless DSO gives one; it starts
// inactive (state.h).
void Builder::InitialState() {
  if (!nodes_complete_) return;
  for (int e = 0; e < ne_; ++e) {
    Element& el = model_.elements[static_cast<std::size_t>(e)];
    if (!el.id.valid()) continue;
    const deck::ElemRecord& rec = def_.elem[static_cast<std::size_t>(el.source.record_index)];
    const auto who = [&] {
      return (el.source.generated ? "generated element " : "element ") + Num(e + 1);
    };
    const Material& m = model_.materials[static_cast<std::size_t>(el.material_index)];
    const Eigen::Vector3d& p1 =
        model_.nodes[static_cast<std::size_t>(el.nodes[0].index())].position;
    const Eigen::Vector3d& p2 =
        model_.nodes[static_cast<std::size_t>(el.nodes[1].index())].position;
    const double l = (p2 - p1).norm();
    el.initial_length = l;
    const physics::Compression compression = el.kind == ElementKind::kCompression
                                                 ? physics::Compression::kSupported
                                                 : physics::Compression::kTensionOnly;
    const bool uses_dso =
        model_.initial_state == InitialState::kGuessedDeformed || el.kind == ElementKind::kCatenary;
    double l0 = l;
    double tension = el.initial_tension;
    if (uses_dso) {
      if (el.catenary_line > 0) {
        const auto& opt = catenaries_[static_cast<std::size_t>(el.catenary_line - 1)];
        if (!opt) {
          failed_ = true;
          continue;
        }
        const LineCatenary& cat = *opt;
        const double span = cat.layout.span();
        const double tol = 1e-6 * std::max(span, 1.0);
        double x[2] = {cat.PlaneX(p1), cat.PlaneX(p2)};
        bool on = true;
        for (int k = 0; k < 2 && on; ++k) {
          if (x[k] < -tol || x[k] > span + tol) {
            Err(rec, "ELEM", 10, "DSO",
                who() + " is not on catenary " + Num(el.catenary_line) + ": its node " +
                    Num(el.nodes[k].number) +
                    " lies outside the catenary's horizontal span "
                    "from node " +
                    Num(cat.low_node.number) + " to node " + Num(cat.high_node.number));
            on = false;
          }
          x[k] = std::clamp(x[k], 0.0, span);
        }
        if (!on) continue;
        l0 = std::abs(
            cat.layout.UnstretchedLength(std::min(x[0], x[1]), std::max(x[0], x[1]), m.law));
        if (!(l0 > 0.0) && l > 0.0) {
          Err(rec, "ELEM", 10, "DSO",
              who() + " has no length along catenary " + Num(el.catenary_line));
          continue;
        }
      } else {
        l0 = el.unstretched_length;
      }
      if (el.kind != ElementKind::kCatenary && l0 > 0.0) {
        tension = m.law.Tension((l - l0) / l0, compression);
      }
    } else if (model_.initial_state == InitialState::kEquilibrium) {
      const double strain = m.law.StrainAt(tension, compression);
      if (!std::isfinite(strain) || !(1.0 + strain > 0.0)) {
        Err(rec, "ELEM", 9, "SIG",
            who() + ": the initial tension " + Real(tension) + " gives the strain " + Real(strain) +
                ", which leaves no unstretched length (ISIGO = 0)");
        continue;
      }
      l0 = l / (1.0 + strain);
    }
    // ISIGO 1, 2: SIG (or TENS) are dummy tensions (6.6 note 2), kept for the solvers' first
    // tangent (solve/force_model.h) even where ISIGO 2 computes the actual tension.
    if (model_.initial_state != InitialState::kEquilibrium) el.dummy_tension = el.initial_tension;
    el.unstretched_length = l0;
    el.initial_tension = tension;
  }
}

void Builder::StrumStrings() {
  for (std::size_t i = 0; i < def_.stru.size(); ++i) {
    const deck::StruRecord& r = def_.stru[i];
    if (r.count <= 0) {
      failed_ = true;  // reported by the parser
      continue;
    }
    StrumString s;
    s.record_index = static_cast<int>(i);
    int previous = 0;
    for (std::size_t k = 0; k < r.elements.size(); ++k) {
      const int e = r.elements[k];
      const int word = 2 + static_cast<int>(k);
      const std::string name = "KSTRNG" + Num(static_cast<long long>(k) + 1);
      if (e <= 0) {
        failed_ = true;
        previous = 0;
        continue;
      }
      if (e > ne_) {
        Err(r, "STRU", word, name, ElementOutOfRange(e));
        previous = 0;
        continue;
      }
      // Note 1 and word 2: contiguous elements, in sequence along the string.
      if (previous > 0) {
        const Element& a = model_.elements[static_cast<std::size_t>(previous - 1)];
        const Element& b = model_.elements[static_cast<std::size_t>(e - 1)];
        if (a.id.valid() && b.id.valid() && a.nodes[0] != b.nodes[0] && a.nodes[0] != b.nodes[1] &&
            a.nodes[1] != b.nodes[0] && a.nodes[1] != b.nodes[1]) {
          Err(r, "STRU", word, name,
              "element " + Num(e) + " does not share a node with element " + Num(previous) +
                  " listed before it: a strum string lists contiguous elements in sequence "
                  "(section 6.16)");
        }
      }
      s.elements.push_back(ElementId{e});
      previous = e;
    }
    model_.strum_strings.push_back(std::move(s));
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
  model_.user_models = physics::UserModels::FromRecords(def_.user_models);
  if (!physics::CheckUserModelReferences(def_, model_.user_models.get(), diags_)) failed_ = true;
  if (failed_) return std::nullopt;
  for (auto& c : catenaries_) {
    if (!c) return std::nullopt;  // cannot happen without an error
    model_.catenaries.push_back(std::move(*c));
  }
  BuildResult result{std::move(model_), State{}};
  result.state = MakeInitialState(result.model);
  return result;
}

}  // namespace

std::optional<BuildResult> BuildModel(const deck::ProblemDefinition& def, deck::Diagnostics* diags,
                                      const std::vector<deck::ShipLoadData>* ship_loads) {
  Builder builder(def, diags, ship_loads);
  return builder.Build();
}

}  // namespace seadyn::model
