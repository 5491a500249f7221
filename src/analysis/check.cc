#include "seadyn/analysis/check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>
#include <vector>

#include "seadyn/common/format.h"
#include "seadyn/deck/record_reader.h"
#include "seadyn/model/environment.h"
#include "seadyn/physics/line_element.h"

namespace seadyn::analysis {
namespace {

deck::SourcePos Position(const model::SourcePoint& p) { return deck::SourcePos{p.line, p.column}; }

// The messages of this file. Section 10.2 texts (first part, upper case, exactly as the manual
// prints them, with the numbers filled in):
//   ANCHOR NOT ON BOTTOM AT NODE n
//   CAPACITY AND COMPONENT ID BOTH ZERO
//   INVALID COMPONENT TYPE
//   MORE THAN TWENTY LINES ON ANCHOR AT NODE n
//   NO LINES CONNECTED TO NODE n
//   INVALID NODE NUMBER = n
// each followed by "; SKIP REQUEST FOR <CTYPE> <NELD> (<SAO label>, <CTYPE> record <k>)" and,
// where it helps, ": <what exactly>". This version's own, in the same form:
//   MORE THAN TEN LINES ON ANCHOR|BUOY AT NODE n   (7.4.2 note 5, a node with limits)
//   MORE THAN TWENTY LINES ON BUOY AT NODE n       (as for anchors at fixed nodes)
//   INVALID ELEMENT NUMBER = n
//   LINE n IS NOT ACTIVE
//   NO INVENTORY                                    (6.9 note 2: no INVE record)
//   NO BOTTOM FACTOR CODE                           (JCODE missing for an inventory anchor)
//   BOTTOM FACTOR NOT AVAILABLE FOR CODE j (name)   (inventory.h: codes 2-5 unknown unless a
//                                                    BFAC record or the caller gives them)
//   ANCHOR AND BUOY CHECKS NEED GRAVITY             (IDIR = 0: no vertical)
//   CATENARY ELEMENT n FAILED: ...                  (line_element.h)
// and the notes (no request skipped):
//   CONF (WAVE HEADING SET n) IGNORED: ...
//   FREQ IS NOT SUPPORTED YET: ...
//   TWO BUOYS OF O.D. x IN THE INVENTORY: ...

int CodeOf(const model::ComponentCheckRequest& r) {
  return std::visit([](auto t) { return static_cast<int>(t); }, r.component);
}

std::string NameOf(const model::ComponentCheckRequest& r) {
  return std::visit([](auto t) { return std::string(ComponentName(t)); }, r.component);
}

/// The lines connected to a node: active elements with an end at the node or (for a rigid
/// body's position node) at one of its slaves.
struct Attachment {
  int element = 0;  // 0-based
  int end = 0;      // 0 or 1: which end of the element is at the node
};

std::vector<Attachment> LinesAt(const model::Model& model, const model::State& state, int node) {
  std::vector<int> nodes{node};
  const int rb = model.FindRigidBody(model::NodeId{node});
  if (rb >= 0) {
    for (model::NodeId s : model.rigid_bodies[static_cast<std::size_t>(rb)].slaves) {
      nodes.push_back(s.number);
    }
  }
  std::vector<Attachment> out;
  for (int e = 0; e < model.element_count(); ++e) {
    if (!state.active[static_cast<std::size_t>(e)]) continue;
    const model::Element& el = model.elements[static_cast<std::size_t>(e)];
    for (int end = 0; end < 2; ++end) {
      if (std::find(nodes.begin(), nodes.end(), el.nodes[static_cast<std::size_t>(end)].number) !=
          nodes.end()) {
        out.push_back({e, end});
        break;
      }
    }
  }
  return out;
}

/// The force element `a.element` exerts on its end `a.end` (F). False with `*why` when a
/// catenary element cannot be evaluated.
bool EndForce(const model::Model& model, const model::State& state, const Attachment& a,
              Eigen::Vector3d* f, std::string* why) {
  const model::Element& el = model.elements[static_cast<std::size_t>(a.element)];
  const Eigen::Vector3d x1 = state.position(el.nodes[0]);
  const Eigen::Vector3d x2 = state.position(el.nodes[1]);
  if (el.kind == model::ElementKind::kCatenary) {
    const model::Material& m = model.material_of(el);
    const physics::CatenaryResponse c = physics::CatenaryElement(
        x1, x2, state.unstretched_lengths[a.element],
        model::LineWeightPerLength(model, m, el.fluid_index), m.law, model.flags.gravity.up());
    if (c.status != physics::CatenaryStatus::kSolved) {
      *why = physics::CatenaryMessage(c.status, a.element + 1);
      return false;
    }
    *f = a.end == 0 ? c.line.f1 : c.line.f2;
    return true;
  }
  // Straight element: the state's tension along the element, pulling the node towards the
  // other end (f1 = +T n on node 1, f2 = −T n on node 2, line_element.h).
  const Eigen::Vector3d d = x2 - x1;
  const double l = d.norm();
  if (!(l > 0.0)) {
    f->setZero();
    return true;
  }
  const Eigen::Vector3d n = d / l;
  const double t = state.tensions[a.element];
  *f = a.end == 0 ? Eigen::Vector3d(t * n) : Eigen::Vector3d(-t * n);
  return true;
}

/// The caller's factors with the SAO's BFAC records applied (check.h, CheckContext).
BottomFactors EffectiveBottomFactors(const model::ComponentChecks& checks,
                                     const CheckContext& context, const std::string& label) {
  BottomFactors f = context.bottom_factors;
  constexpr model::AnchorType kTypes[] = {model::AnchorType::kNavyStockless,
                                          model::AnchorType::kNavshipsLightweight,
                                          model::AnchorType::kNavfacStato};
  for (const bool specific : {false, true}) {
    for (const model::BottomFactorRequest& b : checks.bottom_factors) {
      if (b.anchor.has_value() != specific) continue;
      const std::string from = label + ", " + deck::RecordLabel("BFAC", b.ordinal) + " (line " +
                               std::to_string(b.source.line) + ")";
      for (model::AnchorType t : kTypes) {
        if (!b.anchor || *b.anchor == t) f.Set(t, b.bottom, b.factor, from);
      }
    }
  }
  return f;
}

bool HasLimits(const model::Model& model, int node, bool* bottom_limit) {
  bool any = false;
  *bottom_limit = false;
  for (const model::LimitLocation& l : model.limit_locations) {
    if (l.node.number != node) continue;
    any = true;
    if (model.limits[static_cast<std::size_t>(l.limit_index)].kind != model::LimitKind::kSurface) {
      *bottom_limit = true;
    }
  }
  return any;
}

/// On an elastic seabed (LIMI KBOT > 0, our extension): the node is at or below it in `state`
/// (within TOLIM). Such a node is never held by a constraint: the seabed's spring carries it.
bool OnElasticSeabed(const model::Model& model, const model::State& state, int node) {
  const model::Gravity& g = model.flags.gravity;
  if (!g.active()) return false;
  for (const model::LimitLocation& l : model.limit_locations) {
    if (l.node.number != node) continue;
    const model::LimitSet& ls = model.limits[static_cast<std::size_t>(l.limit_index)];
    if (!ls.elastic()) continue;
    // Heights (up): the node's, and the limit's (its vertical coordinate CORDLM).
    if (g.Height(state.position(model::NodeId{node})) <= -g.sign * ls.coordinate + ls.tolerance) {
      return true;
    }
  }
  return false;
}

/// FREQ and CONF (7.4.1, 7.4.2 note 3): the notes (no request is skipped).
void NoteConfAndFreq(const model::ComponentChecks& checks, const CheckContext& context,
                     const std::string& label, solve::Summary* summary) {
  const bool after_freq = context.previous && *context.previous == model::SaoType::kFreq;
  if (checks.conf_heading_set) {
    const std::string head =
        "CONF (WAVE HEADING SET " + std::to_string(*checks.conf_heading_set) + ") IGNORED: ";
    std::string why = after_freq ? "FREQ is not supported yet, so there are no dynamic tensions"
                                 : "the previous subanalysis is not FREQ (section 7.4.1)";
    const std::string msg =
        head + why + "; the present state is checked (" + label + ", CONF record)";
    summary->messages.push_back(msg);
    if (context.diags != nullptr) {
      context.diags->Warning(Position(checks.conf_source), label + ", CONF record: " + head + why);
    }
  } else if (after_freq) {
    summary->messages.push_back(
        "FREQ IS NOT SUPPORTED YET: no dynamic tensions; the present state is checked (" + label +
        ")");
  }
}

/// Why a request is skipped: the section 10.2 head ("INVALID NODE NUMBER = 12") and what
/// exactly (may be empty).
struct Skip {
  std::string head;
  std::string detail;
};

/// What every request of a CHEK reads.
struct RequestContext {
  const model::Model& model;
  const model::State& state;
  const Inventory& inventory;
  model::InventoryFactors factors;
  BottomFactors bottom_factors;
};

/// The request's words in its outcome.
ComponentCheck NewCheck(const model::ComponentCheckRequest& req) {
  ComponentCheck c;
  c.kind = req.kind;
  c.id = req.id;
  c.code = CodeOf(req);
  c.component = NameOf(req);
  c.vertical_load = req.vertical_load;
  c.bottom = req.bottom;
  c.component_id = req.component_id;
  c.safety_factor = req.safety_factor;
  return c;
}

/// The request's node or element number.
std::optional<Skip> CheckNumber(const RequestContext& rc, const model::ComponentCheckRequest& req) {
  const int nn = rc.model.node_count();
  const int ne = rc.model.element_count();
  const bool on_node = req.kind != model::CheckKind::kLine;
  if (on_node && (req.id < 1 || req.id > nn)) {
    return Skip{"INVALID NODE NUMBER = " + std::to_string(req.id),
                "the model has " + std::to_string(nn) + " nodes"};
  }
  if (!on_node && (req.id < 1 || req.id > ne)) {
    return Skip{"INVALID ELEMENT NUMBER = " + std::to_string(req.id),
                "the model has " + std::to_string(ne) + " elements"};
  }
  return std::nullopt;
}

/// The component's entry in the inventory (CMPID): its capacity (before the bottom factor),
/// stock number, weight, size. Skip "INVALID COMPONENT TYPE" when there is none.
std::optional<Skip> InventoryEntry(const RequestContext& rc,
                                   const model::ComponentCheckRequest& req, ComponentCheck* c) {
  const Inventory& inventory = rc.inventory;
  const model::InventoryFactors& factors = rc.factors;
  const std::string of_size = " of size " + common::FormatG(req.component_id);
  const std::string in_appendix = " in the inventory (appendix D)";
  const std::string invalid = "INVALID COMPONENT TYPE";
  if (const auto* a = std::get_if<model::AnchorType>(&req.component)) {
    const AnchorInventoryEntry* e = FindAnchor(inventory, *a, req.component_id);
    if (e == nullptr) {
      return Skip{invalid, "no " + c->component + " anchor of weight " +
                               common::FormatG(req.component_id) + in_appendix};
    }
    c->capacity = e->holding_power * factors.force_factor;
    c->stock_number = e->stock_number;
    c->component_weight = e->weight * factors.force_factor;
    return std::nullopt;
  }
  if (std::holds_alternative<model::BuoyType>(req.component)) {
    const BuoyInventoryEntry* e = FindBuoy(inventory, req.component_id);
    if (e == nullptr) {
      return Skip{invalid, "no bar riser chain buoy of O.D. " + common::FormatG(req.component_id) +
                               in_appendix};
    }
    c->capacity = e->max_buoyancy * factors.force_factor;
    c->stock_number = e->stock_number;
    c->component_weight = e->weight * factors.force_factor;
    c->size = e->outside_diameter * factors.buoy_length_factor;
    return std::nullopt;
  }
  const model::LineType lt = std::get<model::LineType>(req.component);
  if (lt == model::LineType::kChain) {
    const ChainInventoryEntry* e = FindChain(inventory, req.component_id);
    if (e == nullptr) return Skip{invalid, "no CHAIN" + of_size + in_appendix};
    c->capacity = e->strength * factors.force_factor;
    c->size = e->size * factors.line_diameter_factor;
    // lb/ft: FRCVY per FLNVY (the factor for lengths).
    c->weight_per_length = e->weight_per_length * factors.force_factor / factors.buoy_length_factor;
    return std::nullopt;
  }
  const HawserInventoryEntry* e = FindHawser(inventory, req.component_id);
  const std::size_t k = static_cast<std::size_t>(static_cast<int>(lt) - 1);
  if (e == nullptr) return Skip{invalid, "no " + c->component + of_size + in_appendix};
  if (e->strength[k] <= 0.0) {
    return Skip{invalid, "the inventory (appendix D) gives no strength for " + c->component +
                             " of size " + common::FormatG(e->size)};
  }
  c->capacity = e->strength[k] * factors.force_factor;
  c->size = e->size * factors.line_diameter_factor;
  c->weight_per_length =
      e->weight_per_100_length[k] / 100.0 * factors.force_factor / factors.buoy_length_factor;
  return std::nullopt;
}

/// The capacity: CAPY, or the inventory's (with the anchor's bottom factor). `*note`: a note
/// on the inventory entry used (empty: none).
std::optional<Skip> Capacity(const RequestContext& rc, const model::ComponentCheckRequest& req,
                             ComponentCheck* c, std::string* note) {
  if (req.capacity) {
    c->capacity = *req.capacity;
    return std::nullopt;
  }
  bool no_inventory_code = false;
  if (const auto* a = std::get_if<model::AnchorType>(&req.component)) {
    no_inventory_code = static_cast<int>(*a) >= 4;
  } else if (const auto* b = std::get_if<model::BuoyType>(&req.component)) {
    no_inventory_code = *b == model::BuoyType::kSpherical;
  } else if (const auto* l = std::get_if<model::LineType>(&req.component)) {
    no_inventory_code = *l == model::LineType::kOther;
  }
  if (req.component_id == 0.0) {
    return Skip{"CAPACITY AND COMPONENT ID BOTH ZERO", "give CAPY (word 5) or CMPID (word 6)"};
  }
  if (no_inventory_code) {
    return Skip{"INVALID COMPONENT TYPE",
                "component code " + std::to_string(c->code) + " (" + c->component +
                    ") has no inventory: give the capacity CAPY (word 5)"};
  }
  if (!rc.model.inventory) {
    return Skip{"NO INVENTORY",
                "the inventory is used only when the INVE record is given (section 6.9 note 2); "
                "give INVE or the capacity CAPY (word 5)"};
  }
  if (std::optional<Skip> skip = InventoryEntry(rc, req, c)) return skip;
  if (const auto* a = std::get_if<model::AnchorType>(&req.component)) {
    if (!req.bottom) {
      return Skip{"NO BOTTOM FACTOR CODE",
                  "an inventory anchor needs the bottom factor code JCODE (word 4, 1 to 5)"};
    }
    const std::optional<double> f = rc.bottom_factors.Get(*a, *req.bottom);
    if (!f) {
      return Skip{"BOTTOM FACTOR NOT AVAILABLE FOR CODE " +
                      std::to_string(static_cast<int>(*req.bottom)) + " (" +
                      std::string(BottomName(*req.bottom)) + ")",
                  "the manual does not give the bottom factors for codes 2 to 5 and they were "
                  "not found in its sources (NAVFAC DM-26, the NCEL handbooks); give the "
                  "factor on a BFAC record before the requests, or the capacity CAPY (word 5)"};
    }
    c->bottom_factor = *f;
    c->bottom_factor_source = std::string(rc.bottom_factors.Source(*a, *req.bottom));
    c->capacity *= *f;
  }
  c->from_inventory = true;
  if (std::holds_alternative<model::BuoyType>(req.component) &&
      CountBuoys(rc.inventory, req.component_id) > 1) {
    *note = "TWO BUOYS OF O.D. " + common::FormatG(req.component_id) +
            " IN THE INVENTORY: THE FIRST (HEIGHT " +
            common::FormatG(FindBuoy(rc.inventory, req.component_id)->height) + ") IS USED";
  }
  return std::nullopt;
}

/// LINE: the demand is the element's tension.
std::optional<Skip> LineDemand(const RequestContext& rc, const model::ComponentCheckRequest& req,
                               ComponentCheck* c) {
  const int e = req.id - 1;
  if (!rc.state.active[static_cast<std::size_t>(e)]) {
    return Skip{"LINE " + std::to_string(req.id) + " IS NOT ACTIVE",
                "the element takes no part in the present state (payout)"};
  }
  c->demand = std::max(0.0, rc.state.tensions[e]);
  return std::nullopt;
}

/// ANCH, BUOY: the lines' force on the node; the demand is its horizontal part (its magnitude
/// for a vertical-load anchor) or, for a buoy, its downward part.
std::optional<Skip> NodeDemand(const RequestContext& rc, const model::ComponentCheckRequest& req,
                               ComponentCheck* c) {
  const model::Model& model = rc.model;
  const model::State& state = rc.state;
  const model::Gravity& gravity = model.flags.gravity;
  if (!gravity.active()) {
    return Skip{"ANCHOR AND BUOY CHECKS NEED GRAVITY",
                "the problem has no gravity (PROB IDIR = 0), so no vertical direction"};
  }
  const std::vector<Attachment> lines = LinesAt(model, state, req.id);
  c->lines = static_cast<int>(lines.size());
  const std::string what = req.kind == model::CheckKind::kAnchor ? "ANCHOR" : "BUOY";
  const std::string at = " AT NODE " + std::to_string(req.id);
  if (lines.empty()) return Skip{"NO LINES CONNECTED TO NODE " + std::to_string(req.id), ""};
  bool bottom_limit = false;
  const bool limited = HasLimits(model, req.id, &bottom_limit);
  if (limited && c->lines > 10) {
    return Skip{"MORE THAN TEN LINES ON " + what + at,
                std::to_string(c->lines) +
                    " lines; at most 10 at a node with limits (section 7.4.2 note 5)"};
  }
  if (c->lines > 20) {
    return Skip{"MORE THAN TWENTY LINES ON " + what + at, std::to_string(c->lines) + " lines"};
  }
  if (req.kind == model::CheckKind::kAnchor) {
    // On the bottom: held in its vertical component in the state (a fixed node, or an
    // imposed bottom limit); a node with only a bottom limit that is not imposed, or a
    // free node, has lifted off (or never reached) the bottom (reading of 7.4.2 note 4).
    // On an elastic seabed: at or below it.
    const bool held =
        state.constraint(model::NodeId{req.id}, gravity.axis) != model::Constraint::kFree ||
        OnElasticSeabed(model, state, req.id);
    if (!held) return Skip{"ANCHOR NOT ON BOTTOM" + at, ""};
  }
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  std::string why;
  for (const Attachment& a : lines) {
    Eigen::Vector3d f;
    if (!EndForce(model, state, a, &f, &why)) return Skip{why, ""};
    total += f;
  }
  const Eigen::Vector3d up = gravity.up();
  c->line_force = total;
  c->vertical = total.dot(up);
  c->horizontal = (total - c->vertical * up).norm();
  if (req.kind == model::CheckKind::kAnchor) {
    c->demand = req.vertical_load ? total.norm() : c->horizontal;
  } else {
    c->demand = std::max(0.0, -c->vertical);
  }
  return std::nullopt;
}

}  // namespace

std::string_view KindKeyword(model::CheckKind kind) {
  switch (kind) {
    case model::CheckKind::kAnchor:
      return "ANCH";
    case model::CheckKind::kBuoy:
      return "BUOY";
    case model::CheckKind::kLine:
      return "LINE";
  }
  return "?";
}

CheckResult RunChecks(const model::Model& model, const model::Subanalysis& sub,
                      const CheckContext& context, const model::State& state) {
  CheckResult result;
  solve::Summary& summary = result.summary;
  const std::string label = sub.label.empty() ? "CHEK subanalysis" : sub.label;
  const Inventory& inventory =
      context.inventory != nullptr ? *context.inventory : StandardInventory();
  const int nn = model.node_count();
  const int ne = model.element_count();
  if (state.positions.size() != 3 * nn || state.tensions.size() != ne ||
      state.unstretched_lengths.size() != ne ||
      state.active.size() != static_cast<std::size_t>(ne) ||
      state.fixity.size() != static_cast<std::size_t>(3 * nn)) {
    summary.status = solve::SolveStatus::kFailed;
    summary.messages.push_back(label + ": the state does not fit the model (" + std::to_string(nn) +
                               " nodes, " + std::to_string(ne) + " elements)");
    return result;
  }
  summary.status = solve::SolveStatus::kCompleted;
  NoteConfAndFreq(sub.checks, context, label, &summary);
  if (model.inventory && model.inventory->print_inventory) {
    result.inventory_listing = InventoryListing(inventory);
  }
  const RequestContext rc{model, state, inventory,
                          model.inventory ? *model.inventory : model::InventoryFactors{},
                          EffectiveBottomFactors(sub.checks, context, label)};

  int counts[3] = {0, 0, 0};
  for (const model::ComponentCheckRequest& req : sub.checks.requests) {
    const std::string_view kw = KindKeyword(req.kind);
    const int ordinal = ++counts[static_cast<int>(req.kind)];
    const std::string rec_label = label + ", " + deck::RecordLabel(kw, ordinal);
    ComponentCheck c = NewCheck(req);
    std::string note;
    std::optional<Skip> skip = CheckNumber(rc, req);
    if (!skip) skip = Capacity(rc, req, &c, &note);
    if (!note.empty()) {
      c.message = note;
      summary.messages.push_back(note + " (" + rec_label + ")");
    }
    if (!skip)
      skip =
          req.kind == model::CheckKind::kLine ? LineDemand(rc, req, &c) : NodeDemand(rc, req, &c);
    if (skip) {
      const std::string head = skip->head;
      const std::string& detail = skip->detail;
      const std::string skipped =
          "SKIP REQUEST FOR " + std::string(kw) + " " + std::to_string(req.id);
      c.skipped = true;
      c.adequate = false;
      c.message =
          head + "; " + skipped + " (" + rec_label + ")" + (detail.empty() ? "" : ": " + detail);
      summary.messages.push_back(c.message);
      if (context.diags != nullptr) {
        context.diags->Warning(Position(req.source), rec_label + ": " + head + "; " + skipped +
                                                         (detail.empty() ? "" : ": " + detail));
      }
      result.checks.push_back(c);
      continue;
    }
    c.allowable = c.safety_factor > 0.0 ? c.capacity / c.safety_factor : c.capacity;
    if (c.demand > 0.0) c.ratio = c.capacity / c.demand;
    c.adequate = c.capacity >= c.safety_factor * c.demand;
    result.checks.push_back(c);
  }
  return result;
}

std::string CheckTable(const CheckResult& result) {
  std::string s = "COMPONENT ADEQUACY CHECK\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-5s %6s  %-22s %10s %5s %12s %12s %6s %8s  %s\n", "TYPE", "ID",
                "COMPONENT", "CMPID", "LINES", "DEMAND", "CAPACITY", "SAFAC", "RATIO", "VERDICT");
  s += buf;
  for (const ComponentCheck& c : result.checks) {
    const std::string cmpid = c.component_id != 0.0 ? common::FormatG(c.component_id) : "-";
    const std::string lines = c.kind == model::CheckKind::kLine ? "-" : std::to_string(c.lines);
    if (c.skipped) {
      std::snprintf(buf, sizeof buf, "%-5s %6d  %-22s %10s %5s %12s %12s %6s %8s  %s\n",
                    std::string(KindKeyword(c.kind)).c_str(), c.id, c.component.c_str(),
                    cmpid.c_str(), lines.c_str(), "-", "-",
                    common::FormatG(c.safety_factor).c_str(), "-", "SKIPPED");
      s += buf;
      s += "      " + c.message + "\n";
      continue;
    }
    const std::string ratio = c.ratio ? common::FormatG(*c.ratio) : "-";
    std::snprintf(buf, sizeof buf, "%-5s %6d  %-22s %10s %5s %12s %12s %6s %8s  %s\n",
                  std::string(KindKeyword(c.kind)).c_str(), c.id, c.component.c_str(),
                  cmpid.c_str(), lines.c_str(), common::FormatG(c.demand).c_str(),
                  common::FormatG(c.capacity).c_str(), common::FormatG(c.safety_factor).c_str(),
                  ratio.c_str(), c.adequate ? "ADEQUATE" : "INADEQUATE");
    s += buf;
    if (!c.message.empty()) s += "      " + c.message + "\n";
    if (c.bottom && !c.bottom_factor_source.empty()) {
      s += "      BOTTOM FACTOR " + common::FormatG(c.bottom_factor) + " FOR CODE " +
           std::to_string(static_cast<int>(*c.bottom)) + " (" + std::string(BottomName(*c.bottom)) +
           "): " + c.bottom_factor_source + "\n";
    }
  }
  return s;
}

}  // namespace seadyn::analysis
