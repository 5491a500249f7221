#include "seadyn/solve/force_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "seadyn/deck/record_reader.h"
#include "seadyn/physics/drag.h"
#include "seadyn/physics/environment.h"
#include "seadyn/physics/line_element.h"
#include "seadyn/physics/user_models.h"

namespace seadyn::solve {

namespace {

using model::Constraint;

/// A tension-only element this close to its unstretched length (relative strain) keeps the
/// axial stiffness of its law in the tangent (section 2: the stiffness is zero only when the
/// element is shortened beyond its unstretched length). ISIGO 1 starts exactly there.
constexpr double kUnstretchedWindow = 1e-9;
/// The strain at which that axial stiffness is taken (the loading side of ε = 0).
constexpr double kLoadingStrain = 1e-9;

const char* DirectionName(int j) {
  static const char* const kNames[] = {"X", "Y", "Z"};
  return kNames[j];
}

using physics::RampFactor;

Constraint ToConstraint(deck::FixCode code) {
  switch (code) {
    case deck::FixCode::kFree:
      return Constraint::kFree;
    case deck::FixCode::kFixed:
      return Constraint::kFixed;
    case deck::FixCode::kPayout:
      return Constraint::kPayoutReserved;
    case deck::FixCode::kPermanent:
      return Constraint::kFixedNoRelease;
  }
  return Constraint::kFixed;
}

std::string Num(int n) { return std::to_string(n); }

/// Collects the setup errors in the Summary and the Diagnostics.
class SetupErrors {
 public:
  SetupErrors(deck::Diagnostics* diags, Summary* summary) : diags_(diags), summary_(summary) {}

  void Word(const deck::RawRecord& raw, const std::string& label, int word, const char* name,
            const std::string& what) {
    std::string text = label + ", word " + Num(word);
    if (name != nullptr && name[0] != '\0') text += std::string(" (") + name + ")";
    text += ": " + what;
    if (diags_ != nullptr) diags_->Error(deck::WordPos(raw, word), text);
    Add(text);
  }
  void Record(const deck::RawRecord& raw, const std::string& label, const std::string& what) {
    const std::string text = label + ": " + what;
    if (diags_ != nullptr) diags_->Error(raw.pos, text);
    Add(text);
  }
  void General(const std::string& text) {
    if (diags_ != nullptr) diags_->Error(deck::SourcePos{}, text);
    Add(text);
  }
  bool any() const { return count_ > 0; }

 private:
  void Add(const std::string& text) {
    if (summary_ != nullptr) summary_->messages.push_back(text);
    ++count_;
  }
  deck::Diagnostics* diags_;
  Summary* summary_;
  int count_ = 0;
};

/// DYN/TSSS: the index of TFUN `number` named at `word` of `raw`, or −1 with an error when it
/// is not defined or cannot be evaluated. Sets `*needs_user` for a user time function.
int CheckTfun(const model::Model& m, int number, const deck::RawRecord& raw,
              const std::string& label, int word, const char* name, const physics::UserModels* user,
              SetupErrors* errors, bool* needs_user) {
  const int index = m.FindTimeFunction(number);
  if (index < 0) {
    errors->Word(raw, label, word, name,
                 "time function " + Num(number) + " is not defined by a TFUN record");
    return -1;
  }
  const model::TimeFunction& f = m.time_functions[static_cast<std::size_t>(index)];
  if (f.code < 0) *needs_user = true;
  std::string why;
  if (!physics::CheckTimeFunction(f, user, &why)) {
    errors->Word(raw, label, word, name, why);
    return -1;
  }
  return index;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// DofMap

DofMap::DofMap(const std::vector<bool>& free) { Assign(free); }

void DofMap::Assign(const std::vector<bool>& free) {
  equation_.resize(free.size());
  free_components_.clear();
  free_components_.reserve(free.size());
  for (std::size_t c = 0; c < free.size(); ++c) {
    if (free[c]) {
      equation_[c] = static_cast<int>(free_components_.size());
      free_components_.push_back(static_cast<int>(c));
    } else {
      equation_[c] = -1;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// ForceModel: setup

ForceModel::ForceModel() = default;
ForceModel::ForceModel(ForceModel&&) noexcept = default;
ForceModel& ForceModel::operator=(ForceModel&&) noexcept = default;
ForceModel::~ForceModel() = default;

std::optional<ForceModel> ForceModel::Create(const model::Model& model, const deck::Sao& sao,
                                             const StaticContext& context,
                                             const model::State& start, Summary* failure) {
  ForceModel p;
  p.model_ = &model;
  p.sao_ = &sao;
  Summary local;
  Summary* summary = failure != nullptr ? failure : &local;
  if (!p.Setup(context, start, summary)) {
    summary->status = SolveStatus::kFailed;
    return std::nullopt;
  }
  return std::optional<ForceModel>(std::move(p));
}

bool ForceModel::Setup(const StaticContext& context, const model::State& start, Summary* summary) {
  const model::Model& m = *model_;
  const deck::Sao& sao = *sao_;
  SetupErrors errors(context.diags, summary);
  label_ =
      context.label.empty() ? std::string(deck::Keyword(sao.type)) + " subanalysis" : context.label;
  const int nn = m.node_count();
  const int ne = m.element_count();
  const int nc = 3 * nn;

  const bool is_static = sao.type == deck::SaoType::kDead || sao.type == deck::SaoType::kLive;
  time_domain_ = deck::IsTimeDomain(sao.type);
  if (!is_static && !time_domain_ && sao.type != deck::SaoType::kMode) {
    errors.General(label_ +
                   ": the structure's force model needs a DEAD, LIVE, TSSS, DYN or MODE "
                   "subanalysis");
    return false;
  }
  if (is_static && sao.method == deck::SolutionMethod::kDim) {
    errors.General(label_ + ": DIM is a dynamic method (section 7.1.14)");
    return false;
  }
  // The start state must match the model.
  if (start.positions.size() != nc || start.unstretched_lengths.size() != ne ||
      start.tensions.size() != ne || static_cast<int>(start.active.size()) != ne ||
      static_cast<int>(start.fixity.size()) != nc) {
    errors.General(label_ + ": the start state does not match the model (" + Num(nn) + " nodes, " +
                   Num(ne) + " elements)");
    return false;
  }
  for (int c = 0; c < nc; ++c) {
    if (!std::isfinite(start.positions[c])) {
      errors.General(label_ + ": the start position of node " + Num(c / 3 + 1) + ", direction " +
                     DirectionName(c % 3) + " is not a finite number");
      return false;
    }
  }

  // ---- Not supported yet (issue 3 scope; the session checks too).
  if (m.slave_count > 0 || !m.rigid_bodies.empty()) {
    int first = -1;
    for (const model::Node& node : m.nodes) {
      if (node.role != model::NodeRole::kPoint) {
        first = node.id.number;
        break;
      }
    }
    errors.General(label_ +
                   ": slave nodes and rigid bodies (ships and mooring buoys, NODE "
                   "constraint codes N > 3, SHIP) are not supported yet" +
                   (first > 0 ? " (node " + Num(first) + ")" : std::string()));
  }
  if (sao.surf)
    errors.Record(sao.surf->raw, label_ + ", SURF record",
                  "surface current loads are not supported yet");
  if (sao.wind)
    errors.Record(sao.wind->raw, label_ + ", WIND record", "wind loads are not supported yet");
  if (sao.step && (sao.step->heading_increment != 0.0 || sao.step->heading_total != 0.0)) {
    errors.Word(sao.step->raw, label_ + ", STEP record", 4, "HEDINC",
                "surface load heading changes are not supported yet");
  }
  if (sao.type != deck::SaoType::kDead && sao.type != deck::SaoType::kMode &&
      !m.strum_strings.empty()) {
    const double ceps = sao.solu ? sao.solu->ceps : 0.0001;
    if (ceps != 0.0) {
      errors.General(label_ +
                     ": strumming drag amplification (STRU strings with CEPS != 0) is "
                     "not supported yet; give SOLU word 10 (CEPS) = 0 to run without it");
    }
  }
  if (errors.any()) return false;

  start_ = start;
  start_positions_ = start.positions;
  start_load_factor_ = is_static && std::isfinite(context.start_load_factor)
                           ? std::clamp(context.start_load_factor, 0.0, 1.0)
                           : 0.0;
  fixity_ = start.fixity;

  // ---- FIX and FREE in deck order.
  int fix_count = 0;
  int free_count = 0;
  for (const deck::FixRecord& rec : sao.fixity) {
    const bool is_free = rec.code == deck::FixCode::kFree;
    const std::string label = label_ + (is_free ? ", FREE record " + Num(++free_count)
                                                : ", FIX record " + Num(++fix_count));
    const int first_word = is_free ? 2 : 3;
    for (std::size_t k = 0; k < rec.components.size(); ++k) {
      const deck::NodeComponent& nc_ = rec.components[k];
      const int word = first_word + static_cast<int>(k);
      if (nc_.node < 1 || nc_.node > nn) {
        errors.Word(
            rec.raw, label, word, "CODE",
            "node " + Num(nc_.node) + " is not defined (PROB declares " + Num(nn) + " nodes)");
        continue;
      }
      if (nc_.direction < 1 || nc_.direction > 3) {
        errors.Word(rec.raw, label, word, "CODE",
                    "direction " + Num(nc_.direction) + " is not 1, 2 or 3 (X, Y, Z)");
        continue;
      }
      fixity_[static_cast<std::size_t>(3 * (nc_.node - 1) + nc_.direction - 1)] =
          ToConstraint(rec.code);
    }
  }

  // ---- MOVE: prescribed displacements (motion code 1; DYN/TSSS also velocities, accelerations).
  bool needs_user_tfun = false;
  user_models_ = context.user_models != nullptr ? context.user_models : m.user_models.get();
  prescribed_index_.assign(static_cast<std::size_t>(nc), -1);
  for (std::size_t i = 0; i < sao.move.size(); ++i) {
    const deck::MoveRecord& rec = sao.move[i];
    const std::string label = label_ + ", MOVE record " + Num(static_cast<int>(i) + 1);
    if (rec.node < 1 || rec.node > nn) {
      errors.Word(
          rec.raw, label, 2, "INOD",
          "node " + Num(rec.node) + " is not defined (PROB declares " + Num(nn) + " nodes)");
      continue;
    }
    for (int j = 0; j < 3; ++j) {
      const deck::MoveComponent& mc = rec.components[static_cast<std::size_t>(j)];
      if (mc.motion == deck::MotionCode::kNone) continue;
      if (is_static && mc.motion != deck::MotionCode::kDisplacement) {
        static const char* const kMc[] = {"MC(1)", "MC(2)", "MC(3)"};
        errors.Word(rec.raw, label, 3 + 3 * j, kMc[j],
                    "only displacements (motion code 1) can be imposed in a static subanalysis");
        continue;
      }
      const int c = 3 * (rec.node - 1) + j;
      Prescribed pr;
      pr.component = c;
      pr.motion = mc.motion;
      pr.start = start.positions[c];
      pr.amplitude = mc.amplitude;
      pr.variation = mc.variation;
      if (time_domain_) {
        // DYN, TSSS: MVC 0 holds the factor at 1, n > 0 is TFUN n.
        pr.ramp = deck::Ramp::kHold;
        if (mc.variation > 0) {
          static const char* const kMvc[] = {"MVC(1)", "MVC(2)", "MVC(3)"};
          pr.time_function = CheckTfun(m, mc.variation, rec.raw, label, 4 + 3 * j, kMvc[j],
                                       user_models_, &errors, &needs_user_tfun);
        }
        incremental_ = true;
      } else {
        pr.ramp = mc.variation == 0 ? deck::Ramp::kHold : deck::RampOf(mc.variation);
        // A continued SAO starts at λ0: its start-of-SAO value is the start position less the
        // part of the motion applied by λ0.
        if (start_load_factor_ > 0.0)
          pr.start -= RampFactor(pr.ramp, start_load_factor_) * pr.amplitude;
      }
      if (prescribed_index_[static_cast<std::size_t>(c)] >= 0) {
        // A later MOVE of the same component replaces the earlier one.
        prescribed_[static_cast<std::size_t>(prescribed_index_[static_cast<std::size_t>(c)])] = pr;
      } else {
        prescribed_index_[static_cast<std::size_t>(c)] = static_cast<int>(prescribed_.size());
        prescribed_.push_back(pr);
      }
      if (pr.ramp != deck::Ramp::kHold) incremental_ = true;
    }
  }

  // ---- Point loads (LOAD), three sets; LVAR codes.
  {
    // Within a set, a later record for a node replaces the earlier values (FP is "placed").
    std::vector<int> slot(static_cast<std::size_t>(3 * nn), -1);  // per set: reset below
    for (int set = 0; set < 3; ++set) {
      std::fill(slot.begin(), slot.end(), -1);
      for (std::size_t i = 0; i < sao.load.size(); ++i) {
        const deck::LoadRecord& rec = sao.load[i];
        if (rec.load_set != set + 1) continue;
        const std::string label = label_ + ", LOAD record " + Num(static_cast<int>(i) + 1);
        const int last = rec.last > 0 ? rec.last : rec.first;
        const int inc = rec.increment > 0 ? rec.increment : 1;
        if (rec.first < 1 || rec.first > nn) {
          errors.Word(
              rec.raw, label, 6, "NBEG",
              "node " + Num(rec.first) + " is not defined (PROB declares " + Num(nn) + " nodes)");
          continue;
        }
        if (last > nn) {
          errors.Word(
              rec.raw, label, 7, "NEND",
              "node " + Num(last) + " is not defined (PROB declares " + Num(nn) + " nodes)");
          continue;
        }
        for (int node = rec.first; node <= last; node += inc) {
          for (int j = 0; j < 3; ++j) {
            const int c = 3 * (node - 1) + j;
            const double v = rec.force[static_cast<std::size_t>(j)];
            int& s = slot[static_cast<std::size_t>(c)];
            if (s >= 0) {
              point_loads_[static_cast<std::size_t>(s)].value = v;
            } else {
              s = static_cast<int>(point_loads_.size());
              point_loads_.push_back(PointLoad{c, set, v});
            }
          }
        }
      }
    }
    // Zero loads are dropped (they contribute nothing).
    point_loads_.erase(std::remove_if(point_loads_.begin(), point_loads_.end(),
                                      [](const PointLoad& l) { return l.value == 0.0; }),
                       point_loads_.end());
  }
  if (sao.type == deck::SaoType::kDead) {
    gravity_ramp_ = deck::Ramp::kUp;  // 7.1.8 note 2: always +1 in DEAD
  } else if (sao.type != deck::SaoType::kLive) {
    gravity_ramp_ = deck::Ramp::kHold;  // JDLI is LIVE's only (7.1.8 word 5)
  } else {
    gravity_ramp_ = sao.lvar ? deck::RampOf(sao.lvar->gravity) : deck::Ramp::kHold;
  }
  for (int set = 0; set < 3; ++set) {
    const int code = sao.lvar ? sao.lvar->load_set[static_cast<std::size_t>(set)] : 0;
    if (time_domain_) {
      // DYN, TSSS: ILF 0 steady, n > 0 TFUN n (7.1.8).
      set_ramps_[static_cast<std::size_t>(set)] = deck::Ramp::kHold;
      if (code > 0) {
        static const char* const kIlf[] = {"ILF(1)", "ILF(2)", "ILF(3)"};
        set_tfun_[static_cast<std::size_t>(set)] =
            CheckTfun(m, code, sao.lvar->raw, label_ + ", LVAR record", 2 + set, kIlf[set],
                      user_models_, &errors, &needs_user_tfun);
        incremental_ = true;
      }
    } else {
      set_ramps_[static_cast<std::size_t>(set)] = sao.lvar ? deck::RampOf(code) : deck::Ramp::kHold;
    }
  }

  // ---- Element data.
  elements_.resize(static_cast<std::size_t>(ne));
  for (int e = 0; e < ne; ++e) {
    const model::Element& el = m.elements[static_cast<std::size_t>(e)];
    ElementData& d = elements_[static_cast<std::size_t>(e)];
    d.a = el.nodes[0].index();
    d.b = el.nodes[1].index();
    d.active = start.active[static_cast<std::size_t>(e)];
    d.l0 = start.unstretched_lengths[e];
    d.law = &m.materials[static_cast<std::size_t>(el.material_index)].law;
    d.kind = el.kind;
    d.compression = el.kind == model::ElementKind::kCompression
                        ? physics::Compression::kSupported
                        : physics::Compression::kTensionOnly;
    {
      const model::Material& mat = m.materials[static_cast<std::size_t>(el.material_index)];
      d.fluid = physics::FluidOf(m, el.fluid_index);
      d.diameter = mat.diameter;
      d.drag_code = mat.drag_code;
    }
    if (el.kind == model::ElementKind::kCatenary) {
      d.weight = physics::LineWeightPerLength(
          m, m.materials[static_cast<std::size_t>(el.material_index)], el.fluid_index);
    }
  }
  // Dummy tensions: the start state's tensions (ISIGO 1: SIG/TENS; the previous SAO's
  // tensions after the first), and never below the model's ISIGO 1/2 dummy tension SIG/TENS
  // (ISIGO 2 computes the start tension from DSO, so SIG is kept in the model).
  dummy_tension_.resize(static_cast<std::size_t>(ne));
  for (int e = 0; e < ne; ++e) {
    dummy_tension_[static_cast<std::size_t>(e)] =
        std::max(start.tensions[e], m.elements[static_cast<std::size_t>(e)].dummy_tension);
  }
  catenary_h_.assign(static_cast<std::size_t>(ne), 0.0);
  catenary_v_.assign(static_cast<std::size_t>(ne), 0.0);

  // ---- Gravity/buoyancy: straight elements and bodies, constant over the SAO.
  gravity_load_ = Eigen::VectorXd::Zero(nc);
  if (m.flags.gravity.active()) {
    for (int e = 0; e < ne; ++e) {
      const ElementData& d = elements_[static_cast<std::size_t>(e)];
      if (!d.active || d.kind == model::ElementKind::kCatenary) continue;
      const Eigen::Vector3d w =
          physics::ElementGravityLoad(m, m.elements[static_cast<std::size_t>(e)], d.l0);
      gravity_load_.segment<3>(3 * d.a) += 0.5 * w;
      gravity_load_.segment<3>(3 * d.b) += 0.5 * w;
    }
    // Reading: a body's medium is the fluid at its node's start-of-SAO position (environment.h).
    for (const model::BodyLocation& bl : m.body_locations) {
      const model::Body& body = m.bodies[static_cast<std::size_t>(bl.body_index)];
      const Eigen::Vector3d p = start.positions.segment<3>(3 * bl.node.index());
      gravity_load_.segment<3>(3 * bl.node.index()) +=
          physics::BodyGravityLoad(m, body, physics::FluidIndexAt(m, p));
    }
  }
  if (gravity_ramp_ != deck::Ramp::kHold && gravity_load_.squaredNorm() > 0.0) incremental_ = true;
  for (const PointLoad& l : point_loads_) {
    if (set_ramps_[static_cast<std::size_t>(l.set)] != deck::Ramp::kHold) incremental_ = true;
  }

  // ---- Flow field (CURR) and drag.
  if (sao.curr && sao.curr->flow_field != 0) {
    const deck::CurrRecord& rec = *sao.curr;
    const std::string label = label_ + ", CURR record";
    flow_index_ = m.FindFlow(rec.flow_field);
    if (flow_index_ < 0) {
      errors.Word(rec.raw, label, 2, "NFLUID",
                  "flow field " + Num(rec.flow_field) + " is not defined by a FLOW record");
    } else {
      std::string why;
      if (!physics::CheckFlowField(m.flows[static_cast<std::size_t>(flow_index_)], user_models_,
                                   &why)) {
        errors.Word(rec.raw, label, 2, "NFLUID", why);
      }
    }
    flow_scale_ = rec.scale;
    flow_once_ = rec.evaluate_once;
    if (time_domain_) {
      // DYN, TSSS: NFLVRY 0 constant, n > 0 TFUN n multiplying the flow velocity (note 1).
      fluid_ramp_ = deck::Ramp::kHold;
      if (rec.variation > 0) {
        flow_tfun_ = CheckTfun(m, rec.variation, rec.raw, label, 4, "NFLVRY", user_models_, &errors,
                               &needs_user_tfun);
        incremental_ = true;
      }
    } else {
      fluid_ramp_ = rec.variation == 0 ? deck::Ramp::kHold : deck::RampOf(rec.variation);
      if (fluid_ramp_ != deck::Ramp::kHold) incremental_ = true;
    }
    if (m.fluids.empty()) flow_index_ = -1;  // no fluid: no drag (6.8)
  }
  bool needs_user = needs_user_tfun;
  if (flow_index_ >= 0) {
    if (m.flows[static_cast<std::size_t>(flow_index_)].code < 0) needs_user = true;
    if (m.flags.user_drag) {
      for (const model::Material& mat : m.materials) needs_user |= mat.drag_code != 0;
      for (const model::Body& b : m.bodies) needs_user |= b.drag_code != 0;
    }
  }
  if (!needs_user && user_models_ != nullptr && m.flags.user_drag && !m.fluids.empty()) {
    // A flow override (SetFlowOverride) may bring drag to a SAO without CURR: have the user
    // drag models ready when they exist (their absence is then reported by the drag model).
    std::string why;
    user_ = physics::UserModelEvaluator::Create(*user_models_, &why);
  }
  if (needs_user) {
    if (user_models_ == nullptr) {
      errors.General(label_ +
                     ": the CURR flow field or a drag code calls a user model, but no "
                     "user models (DRAG, CURU records) were given");
    } else {
      std::string why;
      user_ = physics::UserModelEvaluator::Create(*user_models_, &why);
      if (!user_) errors.General(label_ + ": " + why);
    }
  }
  // INDRAG as written goes to the user drag models (their INDRAG variable); 0 = built-ins.
  drag_model_ = std::make_unique<physics::DragCoefficientModel>(
      m.flags.user_drag ? (m.flags.user_drag_flag != 0 ? m.flags.user_drag_flag : 1) : 0,
      user_.get());
  {
    for (std::size_t i = 0; i < m.body_locations.size(); ++i) {
      const model::BodyLocation& bl = m.body_locations[i];
      if (m.bodies[static_cast<std::size_t>(bl.body_index)].cylinder()) {
        body_axes_.push_back(physics::CylinderAxisElements(m, bl.node));
      } else {
        body_axes_.push_back({-1, -1});
      }
    }
  }
  if (errors.any()) return false;

  if (flow_index_ >= 0 && flow_once_) {
    cached_element_flow_ = Eigen::VectorXd::Zero(3 * ne);
    cached_node_flow_ = Eigen::VectorXd::Zero(nc);
    std::string why;
    time_ = time_domain_ && sao.time ? sao.time->t0 : 0.0;  // the SAO's start time
    if (!EvaluateFlows(start_positions_, &why)) {
      errors.General(label_ + ", CURR record: " + why);
      return false;
    }
  }

  // ---- Limits.
  if (m.flags.gravity.active()) {
    const int axis = m.flags.gravity.axis;
    seabed_of_node_.assign(static_cast<std::size_t>(nn), -1);
    for (const model::LimitLocation& ll : m.limit_locations) {
      LimitPoint lp;
      lp.node = ll.node.index();
      lp.limit_index = ll.limit_index;
      const model::LimitSet& ls = m.limits[static_cast<std::size_t>(ll.limit_index)];
      if (ls.elastic()) {
        // A later LLOC of the same node replaces the earlier one (as for the rigid limits,
        // where the last one listed acts last).
        int& slot = seabed_of_node_[static_cast<std::size_t>(lp.node)];
        if (slot < 0) {
          slot = static_cast<int>(seabed_.size());
          seabed_.push_back({lp.node, ll.limit_index, 0.0});
        } else {
          seabed_[static_cast<std::size_t>(slot)].limit_index = ll.limit_index;
        }
        continue;
      }
      for (int j = 0; j < 3; ++j) {
        const bool affected = ls.kind == model::LimitKind::kBottomAllComponents || j == axis;
        const int c = 3 * lp.node + j;
        const Constraint code = fixity_[static_cast<std::size_t>(c)];
        lp.controls[static_cast<std::size_t>(j)] =
            affected && (code == Constraint::kFree || code == Constraint::kFixed) &&
            !is_prescribed(c);
      }
      // The vertical component must be controllable for the limit to act at all.
      if (!lp.controls[static_cast<std::size_t>(axis)]) continue;
      limits_.push_back(lp);
    }
  }
  if (!seabed_.empty()) {
    SeabedAreas();
    for (const SeabedContact& sc : seabed_) {
      if (sc.area > 0.0) continue;
      const model::LimitSet& ls = m.limits[static_cast<std::size_t>(sc.limit_index)];
      errors.General(label_ + ": node " + Num(sc.node + 1) +
                     " is on the elastic seabed of limit set " + Num(ls.number) +
                     " (LIMI KBOT > 0) but has no contact area: none of its active elements has a "
                     "diameter (MATE DIAM) and a length");
    }
    if (errors.any()) return false;
  }
  // Initial imposition: a node at its limit (within TOLIM) or beyond is put on it.
  ApplyPrescribed(start_load_factor_, &start_positions_);
  time_ = time_domain_ && sao.time ? sao.time->t0 : 0.0;
  RebuildDofs();
  ImposeLimitsImpl(&start_positions_, /*at_start=*/true);

  // ---- Sparsity pattern and scratch.
  BuildPattern();
  element_tension_.assign(static_cast<std::size_t>(ne), 0.0);
  node_force_scale_ = Eigen::VectorXd::Zero(nn);
  damping_scratch_ = Eigen::VectorXd::Zero(nc);
  drag_damping_ = Eigen::VectorXd::Zero(nc);
  node_damping_ = Eigen::VectorXd::Zero(nc);
  // Only where drag can act (a FLUI record): the residual needs no such entries otherwise.
  if (!m.fluids.empty()) element_drag_.assign(static_cast<std::size_t>(ne), ElementDrag{});
  load_scale_ = 0.0;
  for (int c = 0; c < nc; ++c) load_scale_ = std::max(load_scale_, std::abs(gravity_load_[c]));
  for (const PointLoad& l : point_loads_) load_scale_ = std::max(load_scale_, std::abs(l.value));
  return true;
}

void ForceModel::BuildPattern() {
  // The lower triangle in 3x3 node blocks, built column by column in linear time: node n's
  // neighbours m > n (through any element) in increasing order; column 3n + j holds rows
  // 3n + j .. 3n + 2 of its own block, then the three rows of each neighbour.
  const int nn = model_->node_count();
  const int nc = component_count();
  std::vector<int> start(static_cast<std::size_t>(nn) + 1, 0);
  for (const ElementData& d : elements_) {
    if (d.a != d.b) ++start[static_cast<std::size_t>(std::min(d.a, d.b)) + 1];
  }
  for (int n = 0; n < nn; ++n) start[n + 1] += start[n];
  std::vector<int> neighbours(static_cast<std::size_t>(start[nn]));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (const ElementData& d : elements_) {
      if (d.a == d.b) continue;
      neighbours[static_cast<std::size_t>(fill[std::min(d.a, d.b)]++)] = std::max(d.a, d.b);
    }
  }
  // Sort and deduplicate each node's list in place (parallel elements share a block).
  std::vector<int> count(static_cast<std::size_t>(nn), 0);
  for (int n = 0; n < nn; ++n) {
    auto b = neighbours.begin() + start[n];
    auto e = neighbours.begin() + start[n + 1];
    std::sort(b, e);
    count[n] = static_cast<int>(std::unique(b, e) - b);
  }
  std::vector<int> outer(static_cast<std::size_t>(nc) + 1, 0);
  for (int n = 0; n < nn; ++n) {
    for (int j = 0; j < 3; ++j) {
      const int c = 3 * n + j;
      outer[c + 1] = outer[c] + (3 - j) + 3 * count[n];
    }
  }
  // Held by pointer: Eigen 3.4.0's SparseMatrix has no move constructor, so a member would be
  // deep-copied every time the problem is moved (Create's optional).
  pattern_ = std::make_unique<SparseMatrix>(nc, nc);
  pattern_->resizeNonZeros(outer[nc]);
  std::copy(outer.begin(), outer.end(), pattern_->outerIndexPtr());
  int* inner = pattern_->innerIndexPtr();
  for (int n = 0; n < nn; ++n) {
    for (int j = 0; j < 3; ++j) {
      int q = outer[3 * n + j];
      for (int i = j; i < 3; ++i) inner[q++] = 3 * n + i;
      for (int k = 0; k < count[n]; ++k) {
        const int m = neighbours[static_cast<std::size_t>(start[n] + k)];
        for (int i = 0; i < 3; ++i) inner[q++] = 3 * m + i;
      }
    }
  }
  std::fill(pattern_->valuePtr(), pattern_->valuePtr() + outer[nc], 0.0);
  // Slots: (3n + i, 3n + j), i >= j, is outer[3n + j] + i - j; (3m + i, 3n + j) for the k-th
  // neighbour m of n is outer[3n + j] + (3 - j) + 3k + i.
  auto block = [&](int n, int i, int j) { return outer[3 * n + j] + i - j; };
  diagonal_slot_.resize(static_cast<std::size_t>(nc));
  for (int c = 0; c < nc; ++c) diagonal_slot_[static_cast<std::size_t>(c)] = outer[c];
  element_slots_.resize(elements_.size());
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const ElementData& d = elements_[e];
    ElementSlots& sl = element_slots_[e];
    int q = 0;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j <= i; ++j, ++q) {
        sl.da[static_cast<std::size_t>(q)] = block(d.a, i, j);
        sl.db[static_cast<std::size_t>(q)] = block(d.b, i, j);
      }
    }
    if (d.a == d.b) continue;
    const int lo = std::min(d.a, d.b);
    const int hi = std::max(d.a, d.b);
    const auto b = neighbours.begin() + start[lo];
    const int k = static_cast<int>(std::lower_bound(b, b + count[lo], hi) - b);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        sl.off[static_cast<std::size_t>(3 * i + j)] = outer[3 * lo + j] + (3 - j) + 3 * k + i;
      }
    }
  }
}

void ForceModel::RebuildDofs() {
  const int nc = component_count();
  free_scratch_.resize(static_cast<std::size_t>(nc));
  for (int c = 0; c < nc; ++c) {
    free_scratch_[static_cast<std::size_t>(c)] =
        fixity_[static_cast<std::size_t>(c)] == Constraint::kFree && !is_prescribed(c);
  }
  dofs_.Assign(free_scratch_);
}

// ---------------------------------------------------------------------------------------------
// Loads and constraints

LoadFactors ForceModel::FactorsAt(double load_factor) const {
  LoadFactors f;
  f.gravity = RampFactor(gravity_ramp_, load_factor);
  for (int s = 0; s < 3; ++s) {
    f.sets[static_cast<std::size_t>(s)] =
        RampFactor(set_ramps_[static_cast<std::size_t>(s)], load_factor);
  }
  f.fluid = RampFactor(fluid_ramp_, load_factor);
  return f;
}

void ForceModel::ApplyPrescribed(double load_factor, Eigen::VectorXd* x) const {
  if (time_domain_) return;  // DYN/TSSS: the caller sets them from the TFUNs
  for (const Prescribed& p : prescribed_) {
    if (p.motion != deck::MotionCode::kDisplacement) continue;  // MODE: held at the start
    (*x)[p.component] = p.start + RampFactor(p.ramp, load_factor) * p.amplitude;
  }
}

bool ForceModel::EvaluateFlows(const Eigen::VectorXd& x, std::string* why) {
  // NFLUID < 0: the field (times CURMUL, without the TFUN factor, which is applied at each
  // evaluation) at the start positions and the SAO's start time.
  const model::Model& m = *model_;
  const model::FlowField& field = m.flows[static_cast<std::size_t>(flow_index_)];
  Eigen::Vector3d v;
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const ElementData& d = elements_[e];
    const Eigen::Vector3d mid = 0.5 * (x.segment<3>(3 * d.a) + x.segment<3>(3 * d.b));
    if (!physics::FlowVelocity(field, mid, time_, flow_scale_, user_.get(), &v, why)) return false;
    cached_element_flow_.segment<3>(3 * static_cast<int>(e)) = v;
  }
  for (int n = 0; n < m.node_count(); ++n) {
    if (!physics::FlowVelocity(field, x.segment<3>(3 * n), time_, flow_scale_, user_.get(), &v,
                               why)) {
      return false;
    }
    cached_node_flow_.segment<3>(3 * n) = v;
  }
  return true;
}

bool ForceModel::FlowAt(const Eigen::Vector3d& p, double flow_factor, Eigen::Vector3d* v,
                        std::string* why) {
  if (flow_override_) {
    *v = flow_override_(p, time_);
    if (!v->allFinite()) {
      if (why != nullptr) *why = "the flow override gave a velocity that is not a finite number";
      return false;
    }
    return true;
  }
  if (flow_index_ < 0) {  // no CURR: still water (the nodes may move, DYN)
    v->setZero();
    return true;
  }
  const model::FlowField& field = model_->flows[static_cast<std::size_t>(flow_index_)];
  return physics::FlowVelocity(field, p, time_, flow_scale_ * flow_factor, user_.get(), v, why);
}

bool ForceModel::EvaluateTfun(int index, double time, physics::TimeFunctionValue* out,
                              std::string* why) {
  if (index < 0) {
    *out = physics::TimeFunctionValue{1.0, 0.0, 0.0};
    return true;
  }
  return physics::EvaluateTimeFunction(model_->time_functions[static_cast<std::size_t>(index)],
                                       time, user_.get(), out, why);
}

bool ForceModel::TimeFactors(double time, LoadFactors* factors, std::string* why) {
  if (!time_domain_) {
    *factors = FactorsAt(1.0);
    return true;
  }
  *factors = LoadFactors{};
  physics::TimeFunctionValue f;
  for (int s = 0; s < 3; ++s) {
    if (!EvaluateTfun(set_tfun_[static_cast<std::size_t>(s)], time, &f, why)) return false;
    factors->sets[static_cast<std::size_t>(s)] = f.value;
  }
  if (!EvaluateTfun(flow_tfun_, time, &f, why)) return false;
  factors->flow = f.value;
  return true;
}

bool ForceModel::PrescribedFunction(int i, double time, physics::TimeFunctionValue* out,
                                    std::string* why) {
  return EvaluateTfun(prescribed_[static_cast<std::size_t>(i)].time_function, time, out, why);
}

void ForceModel::SetKinematics(const Eigen::VectorXd* node_velocities, double time) {
  time_ = time;
  moving_ = node_velocities != nullptr;
  if (moving_) velocities_ = *node_velocities;
}

void ForceModel::SetFlowOverride(
    std::function<Eigen::Vector3d(const Eigen::Vector3d& x, double t)> flow) {
  flow_override_ = std::move(flow);
}

void ForceModel::AddElementGravity(int e, double sign) {
  const ElementData& d = elements_[static_cast<std::size_t>(e)];
  if (!d.active || d.kind == model::ElementKind::kCatenary || !model_->flags.gravity.active()) {
    return;
  }
  const Eigen::Vector3d w =
      physics::ElementGravityLoad(*model_, model_->elements[static_cast<std::size_t>(e)], d.l0);
  gravity_load_.segment<3>(3 * d.a) += 0.5 * sign * w;
  gravity_load_.segment<3>(3 * d.b) += 0.5 * sign * w;
}

void ForceModel::SetUnstretchedLength(int element, double l0) {
  AddElementGravity(element, -1.0);
  elements_[static_cast<std::size_t>(element)].l0 = l0;
  AddElementGravity(element, 1.0);
}

void ForceModel::MovePrescribed(int from_node, int to_node) {
  if (from_node == to_node) return;
  for (std::size_t i = 0; i < prescribed_.size(); ++i) {
    Prescribed& p = prescribed_[i];
    if (p.component / 3 != from_node) continue;
    const int c = 3 * to_node + p.component % 3;
    prescribed_index_[static_cast<std::size_t>(p.component)] = -1;
    prescribed_index_[static_cast<std::size_t>(c)] = static_cast<int>(i);
    p.component = c;
  }
  RebuildDofs();
}

void ForceModel::DragStiffnessProduct(const Eigen::VectorXd& dx, Eigen::VectorXd* out) const {
  if (out->size() != dx.size()) out->resize(dx.size());
  out->setZero();
  if (element_drag_.size() != elements_.size()) return;  // no fluid: no drag
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const ElementData& d = elements_[e];
    const ElementDrag& ed = element_drag_[e];
    if (!d.active || !ed.valid) continue;
    const Eigen::Matrix3d da =
        ed.factor *
        physics::LineDragAxisDerivative(ed.axis, ed.velocity, d.diameter, d.fluid, ed.coefficients);
    if (da.isZero(0.0)) continue;
    // Each end gets F/2, F a function of axis = x_b − x_a: −∂(F/2)/∂x · dx = −½ D (dx_b − dx_a).
    const Eigen::Vector3d f = -0.5 * (da * (dx.segment<3>(3 * d.b) - dx.segment<3>(3 * d.a)));
    out->segment<3>(3 * d.a) += f;
    out->segment<3>(3 * d.b) += f;
  }
}

void ForceModel::ScatterElementBlock(int e, const Eigen::Matrix3d& block, double off_sign,
                                     double* v) const {
  const ElementData& d = elements_[static_cast<std::size_t>(e)];
  const ElementSlots& s = element_slots_[static_cast<std::size_t>(e)];
  const std::vector<bool>& free = free_scratch_;
  const auto is_free = [&](int c) { return free[static_cast<std::size_t>(c)]; };
  const int a3 = 3 * d.a;
  const int b3 = 3 * d.b;
  int q = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j <= i; ++j, ++q) {
      if (is_free(a3 + i) && is_free(a3 + j)) v[s.da[static_cast<std::size_t>(q)]] += block(i, j);
      if (is_free(b3 + i) && is_free(b3 + j)) v[s.db[static_cast<std::size_t>(q)]] += block(i, j);
    }
  }
  if (d.a == d.b) return;
  const int lo3 = 3 * std::min(d.a, d.b);
  const int hi3 = 3 * std::max(d.a, d.b);
  for (int i = 0; i < 3; ++i) {
    if (!is_free(hi3 + i)) continue;
    for (int j = 0; j < 3; ++j) {
      // Entry (hi i, lo j) of the off-diagonal node block off_sign·block (block symmetric).
      if (is_free(lo3 + j)) v[s.off[static_cast<std::size_t>(3 * i + j)]] += off_sign * block(i, j);
    }
  }
}

void ForceModel::AddDampingMatrix(double scale, SparseMatrix* m) const {
  double* v = m->valuePtr();
  const int nc = component_count();
  for (int c = 0; c < nc; ++c) {
    if (node_damping_[c] != 0.0 && dofs_.is_free(c)) {
      v[diagonal_slot_[static_cast<std::size_t>(c)]] += scale * node_damping_[c];
    }
  }
  if (element_drag_.size() != elements_.size()) return;  // no fluid: no drag
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const ElementData& d = elements_[e];
    const ElementDrag& ed = element_drag_[e];
    if (!d.active || !ed.valid) continue;
    const Eigen::Matrix3d ce = (0.25 * ed.factor * scale) *
                               physics::LineDragVelocityJacobian(ed.axis, ed.velocity, d.diameter,
                                                                 d.fluid, ed.coefficients);
    // C's off-diagonal node block is +(factor/4)·J (the drag depends on the mean velocity).
    ScatterElementBlock(static_cast<int>(e), ce, 1.0, v);
  }
}

void ForceModel::SetActive(int element, bool active) {
  if (elements_[static_cast<std::size_t>(element)].active == active) return;
  AddElementGravity(element, -1.0);
  elements_[static_cast<std::size_t>(element)].active = active;
  AddElementGravity(element, 1.0);
  if (!active) element_tension_[static_cast<std::size_t>(element)] = 0.0;
}

bool ForceModel::AddDrag(double factor, double flow_factor, const Eigen::VectorXd& x,
                         Eigen::VectorXd* r, std::string* why) {
  const model::Model& m = *model_;
  const bool cached = flow_once_ && !flow_override_;
  Eigen::Vector3d v;
  physics::DragCoefficients coefficients;
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const ElementData& d = elements_[e];
    // Catenary elements get no current load (section 3); inactive ones nothing.
    if (!d.active || d.kind == model::ElementKind::kCatenary) continue;
    const Eigen::Vector3d x1 = x.segment<3>(3 * d.a);
    const Eigen::Vector3d x2 = x.segment<3>(3 * d.b);
    if (cached) {
      v = flow_factor * cached_element_flow_.segment<3>(3 * static_cast<int>(e));
    } else if (!FlowAt(0.5 * (x1 + x2), flow_factor, &v, why)) {
      return false;
    }
    if (moving_) v -= 0.5 * (velocities_.segment<3>(3 * d.a) + velocities_.segment<3>(3 * d.b));
    Eigen::Vector3d force, damping;
    if (!physics::LineDragForce(x2 - x1, v, d.diameter, d.fluid, d.drag_code, drag_model_.get(),
                                &force, &damping, &coefficients, why)) {
      return false;
    }
    const Eigen::Vector3d half = 0.5 * factor * force;
    r->segment<3>(3 * d.a) += half;
    r->segment<3>(3 * d.b) += half;
    // d(half)/d v_a = ½·factor·(∂F/∂V)·(−½): the damping is its negative.
    ElementDrag& ed = element_drag_[e];
    ed.valid = true;
    ed.factor = factor;
    ed.axis = x2 - x1;
    ed.velocity = v;
    ed.coefficients = coefficients;
    const Eigen::Vector3d dd = 0.25 * factor * damping;
    drag_damping_.segment<3>(3 * d.a) += dd;
    drag_damping_.segment<3>(3 * d.b) += dd;
  }
  for (std::size_t i = 0; i < m.body_locations.size(); ++i) {
    const model::BodyLocation& bl = m.body_locations[i];
    const model::Body& body = m.bodies[static_cast<std::size_t>(bl.body_index)];
    const int n = bl.node.index();
    const Eigen::Vector3d p = x.segment<3>(3 * n);
    if (cached) {
      v = flow_factor * cached_node_flow_.segment<3>(3 * n);
    } else if (!FlowAt(p, flow_factor, &v, why)) {
      return false;
    }
    if (moving_) v -= velocities_.segment<3>(3 * n);
    const physics::FluidState fluid = physics::FluidAt(m, p);
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    if (body.cylinder()) axis = physics::CylinderAxis(m, x, body_axes_[i]);
    Eigen::Vector3d force;
    Eigen::Matrix3d dfdv;
    if (!physics::BodyDrag(body, axis, v, fluid, drag_model_.get(), &force, &dfdv, why)) {
      return false;
    }
    r->segment<3>(3 * n) += factor * force;
    node_damping_.segment<3>(3 * n) += factor * dfdv.diagonal();
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Elements

bool ForceModel::EvaluateElement(int e, const Eigen::VectorXd& x, ElementResult* out,
                                 std::string* why, bool stiffness) {
  const ElementData& d = elements_[static_cast<std::size_t>(e)];
  const Eigen::Vector3d x1 = x.segment<3>(3 * d.a);
  const Eigen::Vector3d x2 = x.segment<3>(3 * d.b);
  if (d.kind == model::ElementKind::kCatenary) {
    physics::CatenaryOptions opt;
    opt.start_horizontal_tension = catenary_h_[static_cast<std::size_t>(e)];
    opt.start_vertical_tension = catenary_v_[static_cast<std::size_t>(e)];
    const physics::CatenaryResponse c =
        physics::CatenaryElement(x1, x2, d.l0, d.weight, *d.law, model_->flags.gravity.up(), opt);
    if (c.status != physics::CatenaryStatus::kSolved) {
      if (why != nullptr) *why = physics::CatenaryMessage(c.status, e + 1);
      return false;
    }
    catenary_h_[static_cast<std::size_t>(e)] = c.horizontal_tension;
    catenary_v_[static_cast<std::size_t>(e)] = c.top_vertical_tension;
    out->f1 = c.line.f1;
    out->f2 = c.line.f2;
    out->k = c.line.k;
    out->tension = c.top_tension;
    out->length = c.line.length;
    out->direction = c.line.direction;
    out->straight = false;
    out->slack = c.line.slack;
    out->strain = c.line.strain;
    return true;
  }
  const physics::LineResponse s =
      physics::StraightElement(x1, x2, d.l0, *d.law, d.compression, stiffness);
  out->f1 = s.f1;
  out->f2 = s.f2;
  out->k = s.k;
  out->tension = s.tension;
  out->length = s.length;
  out->direction = s.direction;
  out->straight = true;
  out->slack = s.slack;
  out->strain = s.strain;
  out->degenerate = s.degenerate;
  return true;
}

bool ForceModel::Residual(double load_factor, const Eigen::VectorXd& x, Eigen::VectorXd* r,
                          std::string* why) {
  return Residual(FactorsAt(load_factor), x, r, why);
}

bool ForceModel::Residual(const LoadFactors& f, const Eigen::VectorXd& x, Eigen::VectorXd* r,
                          std::string* why) {
  const int nc = component_count();
  if (r->size() != nc) r->resize(nc);
  *r = f.gravity * gravity_load_;
  for (const PointLoad& l : point_loads_) {
    (*r)[l.component] += f.sets[static_cast<std::size_t>(l.set)] * l.value;
  }
  drag_damping_.setZero();
  node_damping_.setZero();
  for (ElementDrag& d : element_drag_) d.valid = false;
  // DYN (SetKinematics velocities): drag from the node velocities also in still water.
  const bool flow = (flow_index_ >= 0 || flow_override_ || moving_) && !model_->fluids.empty();
  if (flow && f.fluid != 0.0) {
    if (!AddDrag(f.fluid, f.flow, x, r, why)) {
      r->setZero();
      return false;
    }
  }
  if (!seabed_.empty()) AddSeabed(x, r);
  drag_damping_ += node_damping_;  // the bodies' and the seabed's diagonal
  node_force_scale_.setZero();
  ElementResult er;
  for (int e = 0; e < element_count(); ++e) {
    const ElementData& d = elements_[static_cast<std::size_t>(e)];
    if (!d.active) {
      element_tension_[static_cast<std::size_t>(e)] = 0.0;
      continue;
    }
    if (!EvaluateElement(e, x, &er, why, /*stiffness=*/false)) {
      r->setZero();
      return false;
    }
    r->segment<3>(3 * d.a) += er.f1;
    r->segment<3>(3 * d.b) += er.f2;
    node_force_scale_[d.a] += er.f1.norm();
    node_force_scale_[d.b] += er.f2.norm();
    element_tension_[static_cast<std::size_t>(e)] = er.tension;
  }
  if (!r->allFinite()) {
    if (why != nullptr) {
      int c = 0;
      while (c < nc && std::isfinite((*r)[c])) ++c;
      *why = "the nodal residual is not a finite number at node " + Num(c / 3 + 1) +
             ", direction " + DirectionName(c % 3);
    }
    r->setZero();
    return false;
  }
  return true;
}

SparseMatrix ForceModel::MakeTangentMatrix() const { return *pattern_; }

bool ForceModel::Tangent(double /*load_factor*/, const Eigen::VectorXd& x,
                         const TangentOptions& options, SparseMatrix* k, std::string* why) {
  double* v = k->valuePtr();
  const int nnz = static_cast<int>(k->nonZeros());
  std::fill(v, v + nnz, 0.0);
  damping_scratch_.setZero();
  const std::vector<bool>& free = free_scratch_;
  ElementResult er;
  Eigen::Matrix3d ke;
  for (int e = 0; e < element_count(); ++e) {
    const ElementData& d = elements_[static_cast<std::size_t>(e)];
    if (!d.active) continue;
    if (!EvaluateElement(e, x, &er, why)) return false;
    ke = er.k;
    if (er.straight && !er.degenerate) {
      const Eigen::Vector3d& n = er.direction;
      if (er.slack && d.compression == physics::Compression::kTensionOnly &&
          er.strain >= -kUnstretchedWindow) {
        const double axial = d.law->Stiffness(kLoadingStrain) / d.l0;
        if (std::isfinite(axial)) ke.noalias() += axial * (n * n.transpose());
      }
      if (options.dummy_tensions) {
        const double dummy = dummy_tension_[static_cast<std::size_t>(e)];
        const double t = std::max(er.tension, 0.0);
        if (dummy > t && er.length > 0.0) {
          ke += ((dummy - t) / er.length) * (Eigen::Matrix3d::Identity() - n * n.transpose());
        }
      }
    }
    for (int q = 0; q < 3; ++q) {
      damping_scratch_[3 * d.a + q] += ke(q, q);
      damping_scratch_[3 * d.b + q] += ke(q, q);
    }
    // K_e's off-diagonal block is −k (k symmetric).
    ScatterElementBlock(e, ke, -1.0, v);
  }
  const int nc = component_count();
  if (!seabed_.empty()) {
    const int axis = model_->flags.gravity.axis;
    for (const SeabedContact& sc : seabed_) {
      double p = 0.0, pressure = 0.0;
      SeabedPressure(sc, x, &p, &pressure);
      // On or below the seabed: the spring's stiffness also at p = 0, so that a node resting
      // exactly on it (a DEAD start laid on the bottom) is not left without vertical stiffness.
      if (p < 0.0 || pressure < 0.0) continue;
      const int c = 3 * sc.node + axis;
      if (!free[static_cast<std::size_t>(c)]) continue;
      const model::LimitSet& ls = model_->limits[static_cast<std::size_t>(sc.limit_index)];
      v[diagonal_slot_[static_cast<std::size_t>(c)]] += ls.seabed_stiffness * sc.area;
    }
  }
  if (options.damping > 0.0) {
    for (int n = 0; n < model_->node_count(); ++n) {
      const double dn =
          options.damping * std::max({damping_scratch_[3 * n], damping_scratch_[3 * n + 1],
                                      damping_scratch_[3 * n + 2], 0.0});
      for (int j = 0; j < 3; ++j) {
        const int c = 3 * n + j;
        if (free[static_cast<std::size_t>(c)]) v[diagonal_slot_[static_cast<std::size_t>(c)]] += dn;
      }
    }
  }
  for (int c = 0; c < nc; ++c) {
    if (!free[static_cast<std::size_t>(c)]) v[diagonal_slot_[static_cast<std::size_t>(c)]] = 1.0;
  }
  for (int i = 0; i < nnz; ++i) {
    if (!std::isfinite(v[i])) {
      if (why != nullptr) *why = "the tangent stiffness matrix is not finite";
      return false;
    }
  }
  return true;
}

void ForceModel::Tensions(const Eigen::VectorXd& x, Eigen::VectorXd* t) {
  if (t->size() != element_count()) t->resize(element_count());
  ElementResult er;
  for (int e = 0; e < element_count(); ++e) {
    (*t)[e] = 0.0;
    if (!elements_[static_cast<std::size_t>(e)].active) continue;
    if (EvaluateElement(e, x, &er, nullptr, false) && std::isfinite(er.tension)) {
      (*t)[e] = er.tension;
    }
  }
}

double ForceModel::MaxTension(const Eigen::VectorXd& x) {
  ElementResult er;
  double t = 0.0;
  for (int e = 0; e < element_count(); ++e) {
    if (!elements_[static_cast<std::size_t>(e)].active) continue;
    if (EvaluateElement(e, x, &er, nullptr, false) && std::isfinite(er.tension)) {
      t = std::max(t, er.tension);
    }
  }
  return t;
}

double ForceModel::LastMaxTension() const {
  double t = 0.0;
  for (double v : element_tension_) t = std::max(t, v);
  return t;
}

std::vector<Reaction> ForceModel::Reactions(const Eigen::VectorXd& r) const {
  std::vector<Reaction> out;
  for (int n = 0; n < model_->node_count(); ++n) {
    bool any = false;
    Reaction rc;
    rc.node = model::NodeId::FromIndex(n);
    for (int j = 0; j < 3; ++j) {
      const int c = 3 * n + j;
      if (!dofs_.is_free(c)) {
        any = true;
        rc.force[j] = -r[c];
      }
    }
    if (any) out.push_back(rc);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Elastic seabed (our extension; see the header)

void ForceModel::SeabedAreas() {
  for (SeabedContact& sc : seabed_) sc.area = 0.0;
  for (const ElementData& d : elements_) {
    if (!d.active || !(d.l0 > 0.0)) continue;
    const double half = 0.5 * d.diameter * d.l0;
    for (int node : {d.a, d.b}) {
      const int i = seabed_of_node_[static_cast<std::size_t>(node)];
      if (i >= 0) seabed_[static_cast<std::size_t>(i)].area += half;
    }
  }
}

void ForceModel::SeabedPressure(const SeabedContact& sc, const Eigen::VectorXd& x, double* p,
                                double* pressure) const {
  const model::Gravity& g = model_->flags.gravity;
  const model::LimitSet& ls = model_->limits[static_cast<std::size_t>(sc.limit_index)];
  *p = -g.sign * ls.coordinate - Height(sc.node, x);
  // dp/dt = −(upward velocity); at rest (statics) 0.
  const double pdot = moving_ ? g.sign * velocities_[3 * sc.node + g.axis] : 0.0;
  *pressure = ls.seabed_stiffness * *p + ls.seabed_damping * pdot;
}

void ForceModel::AddSeabed(const Eigen::VectorXd& x, Eigen::VectorXd* r) {
  SeabedAreas();
  const model::Gravity& g = model_->flags.gravity;
  const int axis = g.axis;
  const double up = -g.sign;  // the up direction is `up` times axis `axis`
  for (const SeabedContact& sc : seabed_) {
    double p = 0.0, pressure = 0.0;
    SeabedPressure(sc, x, &p, &pressure);
    if (!(p > 0.0) || !(pressure > 0.0)) continue;
    const model::LimitSet& ls = model_->limits[static_cast<std::size_t>(sc.limit_index)];
    const int n3 = 3 * sc.node;
    const double normal = pressure * sc.area;
    (*r)[n3 + axis] += up * normal;
    node_damping_[n3 + axis] += ls.seabed_damping * sc.area;
    if (!(ls.friction > 0.0) || !moving_) continue;
    // Friction against the velocity along the seabed (the two horizontal components),
    // saturated-damping regularisation: full μN at and above VFRIC, linear below. N is the
    // spring's bearing force KBOT·p·a, not the dashpot's share: with it the friction would
    // depend on the vertical velocity, a coupling the symmetric effective tangent cannot carry
    // (with MoorDyn's default KBOT 3e6, CBOT 3e5 the 50 m chain's Newton iteration stalled).
    const double limit = ls.friction * ls.seabed_stiffness * p * sc.area;
    double u2 = 0.0;
    for (int j = 0; j < 3; ++j) {
      if (j != axis) u2 += velocities_[n3 + j] * velocities_[n3 + j];
    }
    const double speed = std::sqrt(u2);
    const bool sliding = speed >= ls.friction_velocity;
    for (int j = 0; j < 3; ++j) {
      if (j == axis) continue;
      const double uj = velocities_[n3 + j];
      if (sliding) {
        // F = −μN·u/|u|; −∂F_j/∂u_j = μN/|u|·(1 − û_j²).
        (*r)[n3 + j] -= limit * uj / speed;
        node_damping_[n3 + j] += limit / speed * (1.0 - uj * uj / u2);
      } else {
        // F = −μN·u/VFRIC (also at rest, where it is zero).
        (*r)[n3 + j] -= limit * uj / ls.friction_velocity;
        node_damping_[n3 + j] += limit / ls.friction_velocity;
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Limits

double ForceModel::LimitHeight(const LimitPoint& lp) const {
  const model::Gravity& g = model_->flags.gravity;
  return -g.sign * model_->limits[static_cast<std::size_t>(lp.limit_index)].coordinate;
}

double ForceModel::Height(int node, const Eigen::VectorXd& x) const {
  const model::Gravity& g = model_->flags.gravity;
  return -g.sign * x[3 * node + g.axis];
}

LimitChange ForceModel::ImposeLimits(Eigen::VectorXd* x) {
  return ImposeLimitsImpl(x, /*at_start=*/false);
}

LimitChange ForceModel::ImposeLimitsAtOrBeyond(Eigen::VectorXd* x) {
  return ImposeLimitsImpl(x, /*at_start=*/true);
}

LimitChange ForceModel::ImposeLimitsImpl(Eigen::VectorXd* x, bool at_start) {
  LimitChange change;
  if (limits_.empty()) return change;
  const model::Gravity& g = model_->flags.gravity;
  const int axis = g.axis;
  for (LimitPoint& lp : limits_) {
    if (lp.imposed) continue;
    const model::LimitSet& ls = model_->limits[static_cast<std::size_t>(lp.limit_index)];
    const int cv = 3 * lp.node + axis;
    const Constraint code = fixity_[static_cast<std::size_t>(cv)];
    const double h = Height(lp.node, *x);
    const double hl = LimitHeight(lp);
    const double tol = at_start ? ls.tolerance + 1e-9 * (1.0 + std::abs(hl)) : ls.tolerance;
    const bool bottom = ls.kind != model::LimitKind::kSurface;
    const bool beyond = bottom ? h < hl - tol : h > hl + tol;
    const bool at = std::abs(h - hl) <= tol;
    if (code == Constraint::kFree) {
      if (!(beyond || (at_start && at))) continue;
    } else if (code == Constraint::kFixed) {
      // A fixed component (code 1) at its limit is held by the limit (releasable); elsewhere it
      // is simply fixed.
      if (!at_start || !(at || beyond)) continue;
    } else {
      continue;
    }
    lp.imposed = true;
    if (code == Constraint::kFree) (*x)[cv] = -g.sign * hl;  // onto the limit
    for (int j = 0; j < 3; ++j) {
      if (lp.controls[static_cast<std::size_t>(j)]) {
        fixity_[static_cast<std::size_t>(3 * lp.node + j)] = Constraint::kFixed;
      }
    }
    ++change.imposed;
  }
  if (change.any()) RebuildDofs();
  return change;
}

LimitChange ForceModel::ReleaseLimits(const Eigen::VectorXd& r) {
  LimitChange change;
  if (limits_.empty()) return change;
  const Eigen::Vector3d up = model_->flags.gravity.up();
  for (LimitPoint& lp : limits_) {
    if (!lp.imposed) continue;
    const model::LimitSet& ls = model_->limits[static_cast<std::size_t>(lp.limit_index)];
    const bool bottom = ls.kind != model::LimitKind::kSurface;
    const double rup = r.segment<3>(3 * lp.node).dot(up);
    // Release factor 1.0 (statics): released as soon as the net vertical force pulls the node
    // off its limit; a relative 1e-9 of the forces at the node guards against round-off.
    const double guard =
        1e-9 * (node_force_scale_[lp.node] + gravity_load_.segment<3>(3 * lp.node).norm());
    const bool pulls_off = bottom ? rup > guard : rup < -guard;
    if (!pulls_off) continue;
    lp.imposed = false;
    for (int j = 0; j < 3; ++j) {
      if (lp.controls[static_cast<std::size_t>(j)]) {
        fixity_[static_cast<std::size_t>(3 * lp.node + j)] = Constraint::kFree;
      }
    }
    ++change.released;
  }
  if (change.any()) RebuildDofs();
  return change;
}

double ForceModel::LimitCrossingFraction(const Eigen::VectorXd& x0,
                                         const Eigen::VectorXd& x1) const {
  double alpha = 1.0;
  for (const LimitPoint& lp : limits_) {
    if (lp.imposed) continue;
    const int cv = 3 * lp.node + model_->flags.gravity.axis;
    if (fixity_[static_cast<std::size_t>(cv)] != Constraint::kFree) continue;
    const model::LimitSet& ls = model_->limits[static_cast<std::size_t>(lp.limit_index)];
    const bool bottom = ls.kind != model::LimitKind::kSurface;
    const double h0 = Height(lp.node, x0);
    const double h1 = Height(lp.node, x1);
    const double hl = LimitHeight(lp);
    const bool crosses =
        bottom ? (h1 < hl - ls.tolerance && h0 >= hl) : (h1 > hl + ls.tolerance && h0 <= hl);
    if (!crosses || h0 == h1) continue;
    alpha = std::min(alpha, std::clamp((h0 - hl) / (h0 - h1), 0.0, 1.0));
  }
  return alpha;
}

void ForceModel::SaveLimits() {
  saved_fixity_ = fixity_;
  saved_imposed_.resize(limits_.size());
  for (std::size_t i = 0; i < limits_.size(); ++i) saved_imposed_[i] = limits_[i].imposed;
}

void ForceModel::RestoreLimits() {
  if (saved_fixity_.size() != fixity_.size()) return;
  fixity_ = saved_fixity_;
  for (std::size_t i = 0; i < limits_.size() && i < saved_imposed_.size(); ++i) {
    limits_[i].imposed = saved_imposed_[i];
  }
  RebuildDofs();
}

int ForceModel::imposed_limit_count() const {
  int n = 0;
  for (const LimitPoint& lp : limits_) n += lp.imposed ? 1 : 0;
  return n;
}

model::State ForceModel::MakeState(double load_factor, const Eigen::VectorXd& x) {
  model::State s = start_;
  s.time = load_factor;
  s.positions = x;
  s.velocities = Eigen::VectorXd::Zero(x.size());
  for (int e = 0; e < element_count(); ++e) {
    s.unstretched_lengths[e] = elements_[static_cast<std::size_t>(e)].l0;
    s.active[static_cast<std::size_t>(e)] = elements_[static_cast<std::size_t>(e)].active;
  }
  Tensions(x, &s.tensions);
  // The fixity persists (FIX/FREE, limits); MOVE components keep their own code in fixity_,
  // which is the code before the MOVE superseded it (7.1.9 note 6).
  s.fixity = fixity_;
  return s;
}

}  // namespace seadyn::solve
