// The force model's setup from the SAO: the checks, FIX/FREE, MOVE, the loads and their
// variation, the element data, gravity, the flow field and the drag models, the limits.

#include <algorithm>
#include <cmath>
#include <string>

#include "seadyn/deck/record_reader.h"
#include "seadyn/model/environment.h"
#include "seadyn/physics/drag.h"
#include "seadyn/physics/user_models.h"
#include "seadyn/solve/force_model.h"

namespace seadyn::solve {

using deck::SetupErrors;

namespace {

using model::Constraint;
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

/// "node N is not defined (PROB declares NN nodes)".
std::string UndefinedNode(int node, int nn) {
  return deck::NotDeclared("node " + Num(node), nn, "node");
}

}  // namespace

bool ForceModel::Setup(const StaticContext& context, const model::State& start, Summary* summary) {
  const deck::Sao& sao = *sao_;
  SetupErrors errors(context.diags, summary != nullptr ? &summary->messages : nullptr);
  label_ =
      context.label.empty() ? std::string(deck::Keyword(sao.type)) + " subanalysis" : context.label;
  const bool is_static = sao.type == deck::SaoType::kDead || sao.type == deck::SaoType::kLive;
  time_domain_ = deck::IsTimeDomain(sao.type);
  if (!CheckSubanalysis(is_static, start, &errors)) return false;
  CheckNotSupported(&errors);
  if (errors.any()) return false;

  start_ = start;
  start_positions_ = start.positions;
  start_load_factor_ = is_static && std::isfinite(context.start_load_factor)
                           ? std::clamp(context.start_load_factor, 0.0, 1.0)
                           : 0.0;
  constraints_.fixity = start.fixity;
  SetupFixity(&errors);
  bool needs_user_tfun = false;
  flow_.user_models =
      context.user_models != nullptr ? context.user_models : model_->user_models.get();
  SetupMoves(is_static, start, &errors, &needs_user_tfun);
  SetupPointLoads(&errors);
  SetupLoadVariation(&errors, &needs_user_tfun);
  SetupElements(start);
  SetupGravity(start);
  SetupFlow(&errors, &needs_user_tfun);
  SetupDragModels(needs_user_tfun, &errors);
  if (errors.any()) return false;
  if (!SetupFlowOnce(&errors)) return false;

  SetupLimits();
  if (!CheckSeabedAreas(&errors)) return false;
  // Initial imposition: a node at its limit (within TOLIM) or beyond is put on it.
  ApplyPrescribed(start_load_factor_, &start_positions_);
  kinematics_.time = time_domain_ && sao.time ? sao.time->t0 : 0.0;
  RebuildDofs();
  ImposeLimitsImpl(&start_positions_, /*at_start=*/true);
  SetupAssembly();
  return true;
}

bool ForceModel::CheckSubanalysis(bool is_static, const model::State& start, SetupErrors* errors) {
  const model::Model& m = *model_;
  const deck::Sao& sao = *sao_;
  const int nn = m.node_count();
  const int ne = m.element_count();
  const int nc = 3 * nn;
  if (!is_static && !time_domain_ && sao.type != deck::SaoType::kMode) {
    errors->General(label_ +
                    ": the structure's force model needs a DEAD, LIVE, TSSS, DYN or MODE "
                    "subanalysis");
    return false;
  }
  if (is_static && sao.method == deck::SolutionMethod::kDim) {
    errors->General(label_ + ": DIM is a dynamic method (section 7.1.14)");
    return false;
  }
  // The start state must match the model.
  if (start.positions.size() != nc || start.unstretched_lengths.size() != ne ||
      start.tensions.size() != ne || static_cast<int>(start.active.size()) != ne ||
      static_cast<int>(start.fixity.size()) != nc) {
    errors->General(label_ + ": the start state does not match the model (" + Num(nn) + " nodes, " +
                    Num(ne) + " elements)");
    return false;
  }
  for (int c = 0; c < nc; ++c) {
    if (!std::isfinite(start.positions[c])) {
      errors->General(label_ + ": the start position of " + ComponentName(c) +
                      " is not a finite number");
      return false;
    }
  }
  return true;
}

void ForceModel::CheckNotSupported(SetupErrors* errors) {
  const model::Model& m = *model_;
  const deck::Sao& sao = *sao_;
  if (m.slave_count > 0 || !m.rigid_bodies.empty()) {
    int first = -1;
    for (const model::Node& node : m.nodes) {
      if (node.role != model::NodeRole::kPoint) {
        first = node.id.number;
        break;
      }
    }
    errors->General(label_ +
                    ": slave nodes and rigid bodies (ships and mooring buoys, NODE "
                    "constraint codes N > 3, SHIP) are not supported yet" +
                    (first > 0 ? " (node " + Num(first) + ")" : std::string()));
  }
  if (sao.surf)
    errors->Record(sao.surf->raw, label_ + ", SURF record",
                   "surface current loads are not supported yet");
  if (sao.wind)
    errors->Record(sao.wind->raw, label_ + ", WIND record", "wind loads are not supported yet");
  if (sao.step && (sao.step->heading_increment != 0.0 || sao.step->heading_total != 0.0)) {
    errors->Word(sao.step->raw, label_ + ", STEP record", 4, "HEDINC",
                 "surface load heading changes are not supported yet");
  }
  if (sao.type != deck::SaoType::kDead && sao.type != deck::SaoType::kMode &&
      !m.strum_strings.empty()) {
    const double ceps = sao.solu ? sao.solu->ceps : 0.0001;
    if (ceps != 0.0) {
      errors->General(label_ +
                      ": strumming drag amplification (STRU strings with CEPS != 0) is "
                      "not supported yet; give SOLU word 10 (CEPS) = 0 to run without it");
    }
  }
}

void ForceModel::SetupFixity(SetupErrors* errors) {
  // FIX and FREE in deck order.
  const int nn = model_->node_count();
  int fix_count = 0;
  int free_count = 0;
  for (const deck::FixRecord& rec : sao_->fixity) {
    const bool is_free = rec.code == deck::FixCode::kFree;
    const std::string label = label_ + (is_free ? ", FREE record " + Num(++free_count)
                                                : ", FIX record " + Num(++fix_count));
    const int first_word = is_free ? 2 : 3;
    for (std::size_t k = 0; k < rec.components.size(); ++k) {
      const deck::NodeComponent& nc = rec.components[k];
      const int word = first_word + static_cast<int>(k);
      if (nc.node < 1 || nc.node > nn) {
        errors->Word(rec.raw, label, word, "CODE", UndefinedNode(nc.node, nn));
        continue;
      }
      if (nc.direction < 1 || nc.direction > 3) {
        errors->Word(rec.raw, label, word, "CODE",
                     "direction " + Num(nc.direction) + " is not 1, 2 or 3 (X, Y, Z)");
        continue;
      }
      constraints_.fixity[static_cast<std::size_t>(3 * (nc.node - 1) + nc.direction - 1)] =
          ToConstraint(rec.code);
    }
  }
}

void ForceModel::SetupMoves(bool is_static, const model::State& start, SetupErrors* errors,
                            bool* needs_user_tfun) {
  // Prescribed displacements (motion code 1; DYN/TSSS also velocities, accelerations).
  const int nn = model_->node_count();
  std::vector<PrescribedComponent>& prescribed = constraints_.prescribed;
  std::vector<int>& index = constraints_.prescribed_index;
  index.assign(static_cast<std::size_t>(3 * nn), -1);
  for (std::size_t i = 0; i < sao_->move.size(); ++i) {
    const deck::MoveRecord& rec = sao_->move[i];
    const std::string label = label_ + ", MOVE record " + Num(static_cast<int>(i) + 1);
    if (rec.node < 1 || rec.node > nn) {
      errors->Word(rec.raw, label, 2, "INOD", UndefinedNode(rec.node, nn));
      continue;
    }
    for (int j = 0; j < 3; ++j) {
      const deck::MoveComponent& mc = rec.components[static_cast<std::size_t>(j)];
      if (mc.motion == deck::MotionCode::kNone) continue;
      if (is_static && mc.motion != deck::MotionCode::kDisplacement) {
        static const char* const kMc[] = {"MC(1)", "MC(2)", "MC(3)"};
        errors->Word(rec.raw, label, 3 + 3 * j, kMc[j],
                     "only displacements (motion code 1) can be imposed in a static subanalysis");
        continue;
      }
      const int c = 3 * (rec.node - 1) + j;
      PrescribedComponent pr;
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
          pr.time_function =
              CheckTfun(mc.variation, rec.raw, label, 4 + 3 * j, kMvc[j], errors, needs_user_tfun);
        }
        loads_.incremental = true;
      } else {
        pr.ramp = mc.variation == 0 ? deck::Ramp::kHold : deck::RampOf(mc.variation);
        // A continued SAO starts at λ0: its start-of-SAO value is the start position less the
        // part of the motion applied by λ0.
        if (start_load_factor_ > 0.0)
          pr.start -= RampFactor(pr.ramp, start_load_factor_) * pr.amplitude;
      }
      if (index[static_cast<std::size_t>(c)] >= 0) {
        // A later MOVE of the same component replaces the earlier one.
        prescribed[static_cast<std::size_t>(index[static_cast<std::size_t>(c)])] = pr;
      } else {
        index[static_cast<std::size_t>(c)] = static_cast<int>(prescribed.size());
        prescribed.push_back(pr);
      }
      if (pr.ramp != deck::Ramp::kHold) loads_.incremental = true;
    }
  }
}

void ForceModel::SetupPointLoads(SetupErrors* errors) {
  // LOAD, three sets. Within a set, a later record for a node replaces the earlier values (FP
  // is "placed"); the sets add.
  const int nn = model_->node_count();
  std::vector<PointLoad>& points = loads_.points;
  std::vector<int> slot(static_cast<std::size_t>(3 * nn), -1);  // per set: reset below
  for (int set = 0; set < 3; ++set) {
    std::fill(slot.begin(), slot.end(), -1);
    for (std::size_t i = 0; i < sao_->load.size(); ++i) {
      const deck::LoadRecord& rec = sao_->load[i];
      if (rec.load_set != set + 1) continue;
      const std::string label = label_ + ", LOAD record " + Num(static_cast<int>(i) + 1);
      const int last = rec.last > 0 ? rec.last : rec.first;
      const int inc = rec.increment > 0 ? rec.increment : 1;
      if (rec.first < 1 || rec.first > nn) {
        errors->Word(rec.raw, label, 6, "NBEG", UndefinedNode(rec.first, nn));
        continue;
      }
      if (last > nn) {
        errors->Word(rec.raw, label, 7, "NEND", UndefinedNode(last, nn));
        continue;
      }
      for (int node = rec.first; node <= last; node += inc) {
        for (int j = 0; j < 3; ++j) {
          const int c = 3 * (node - 1) + j;
          const double v = rec.force[static_cast<std::size_t>(j)];
          int& s = slot[static_cast<std::size_t>(c)];
          if (s >= 0) {
            points[static_cast<std::size_t>(s)].value = v;
          } else {
            s = static_cast<int>(points.size());
            points.push_back(PointLoad{c, set, v});
          }
        }
      }
    }
  }
  // Zero loads are dropped (they contribute nothing).
  points.erase(std::remove_if(points.begin(), points.end(),
                              [](const PointLoad& l) { return l.value == 0.0; }),
               points.end());
}

void ForceModel::SetupLoadVariation(SetupErrors* errors, bool* needs_user_tfun) {
  // Gravity: LVAR JDLI (LIVE only); the LOAD sets: LVAR ILF.
  const deck::Sao& sao = *sao_;
  if (sao.type == deck::SaoType::kDead) {
    loads_.gravity_ramp = deck::Ramp::kUp;  // 7.1.8 note 2: always +1 in DEAD
  } else if (sao.type != deck::SaoType::kLive) {
    loads_.gravity_ramp = deck::Ramp::kHold;  // JDLI is LIVE's only (7.1.8 word 5)
  } else {
    loads_.gravity_ramp = sao.lvar ? deck::RampOf(sao.lvar->gravity) : deck::Ramp::kHold;
  }
  for (int set = 0; set < 3; ++set) {
    const std::size_t s = static_cast<std::size_t>(set);
    const int code = sao.lvar ? sao.lvar->load_set[s] : 0;
    if (time_domain_) {
      // DYN, TSSS: ILF 0 steady, n > 0 TFUN n (7.1.8).
      loads_.set_ramps[s] = deck::Ramp::kHold;
      if (code > 0) {
        static const char* const kIlf[] = {"ILF(1)", "ILF(2)", "ILF(3)"};
        loads_.set_tfun[s] = CheckTfun(code, sao.lvar->raw, label_ + ", LVAR record", 2 + set,
                                       kIlf[set], errors, needs_user_tfun);
        loads_.incremental = true;
      }
    } else {
      loads_.set_ramps[s] = sao.lvar ? deck::RampOf(code) : deck::Ramp::kHold;
    }
  }
}

void ForceModel::SetupFlow(SetupErrors* errors, bool* needs_user_tfun) {
  // The CURR flow field.
  const model::Model& m = *model_;
  if (!sao_->curr || sao_->curr->flow_field == 0) return;
  const deck::CurrRecord& rec = *sao_->curr;
  const std::string label = label_ + ", CURR record";
  flow_.index = m.FindFlow(rec.flow_field);
  if (flow_.index < 0) {
    errors->Word(rec.raw, label, 2, "NFLUID",
                 "flow field " + Num(rec.flow_field) + " is not defined by a FLOW record");
  } else {
    std::string why;
    if (!model::CheckFlowField(m.flows[static_cast<std::size_t>(flow_.index)], flow_.user_models,
                               &why)) {
      errors->Word(rec.raw, label, 2, "NFLUID", why);
    }
  }
  flow_.scale = rec.scale;
  flow_.once = rec.evaluate_once;
  if (time_domain_) {
    // DYN, TSSS: NFLVRY 0 constant, n > 0 TFUN n multiplying the flow velocity (note 1).
    loads_.fluid_ramp = deck::Ramp::kHold;
    if (rec.variation > 0) {
      loads_.flow_tfun =
          CheckTfun(rec.variation, rec.raw, label, 4, "NFLVRY", errors, needs_user_tfun);
      loads_.incremental = true;
    }
  } else {
    loads_.fluid_ramp = rec.variation == 0 ? deck::Ramp::kHold : deck::RampOf(rec.variation);
    if (loads_.fluid_ramp != deck::Ramp::kHold) loads_.incremental = true;
  }
  if (m.fluids.empty()) flow_.index = -1;  // no fluid: no drag (6.8)
}

void ForceModel::SetupDragModels(bool needs_user_tfun, SetupErrors* errors) {
  // The user models (when the flow field, a drag code or a TFUN calls one) and the drag
  // coefficient model.
  const model::Model& m = *model_;
  bool needs_user = needs_user_tfun;
  if (flow_.index >= 0) {
    if (m.flows[static_cast<std::size_t>(flow_.index)].code < 0) needs_user = true;
    if (m.flags.user_drag) {
      for (const model::Material& mat : m.materials) needs_user |= mat.drag_code != 0;
      for (const model::Body& b : m.bodies) needs_user |= b.drag_code != 0;
    }
  }
  if (!needs_user && flow_.user_models != nullptr && m.flags.user_drag && !m.fluids.empty()) {
    // A flow override (SetFlowOverride) may bring drag to a SAO without CURR: have the user
    // drag models ready when they exist (their absence is then reported by the drag model).
    std::string why;
    flow_.user = physics::UserModelEvaluator::Create(*flow_.user_models, &why);
  }
  if (needs_user) {
    if (flow_.user_models == nullptr) {
      errors->General(label_ +
                      ": the CURR flow field or a drag code calls a user model, but no "
                      "user models (DRAG, CURU records) were given");
    } else {
      std::string why;
      flow_.user = physics::UserModelEvaluator::Create(*flow_.user_models, &why);
      if (!flow_.user) errors->General(label_ + ": " + why);
    }
  }
  // INDRAG as written goes to the user drag models (their INDRAG variable); 0 = built-ins.
  flow_.drag_model = std::make_unique<physics::DragCoefficientModel>(
      m.flags.user_drag ? (m.flags.user_drag_flag != 0 ? m.flags.user_drag_flag : 1) : 0,
      flow_.user.get());
  for (const model::BodyLocation& bl : m.body_locations) {
    if (m.bodies[static_cast<std::size_t>(bl.body_index)].cylinder()) {
      flow_.body_axes.push_back(model::CylinderAxisElements(m, bl.node));
    } else {
      flow_.body_axes.push_back({-1, -1});
    }
  }
}

bool ForceModel::SetupFlowOnce(SetupErrors* errors) {
  // NFLUID < 0: the field at the start positions and the SAO's start time.
  if (flow_.index < 0 || !flow_.once) return true;
  flow_.cached_element = Eigen::VectorXd::Zero(3 * element_count());
  flow_.cached_node = Eigen::VectorXd::Zero(component_count());
  std::string why;
  kinematics_.time = time_domain_ && sao_->time ? sao_->time->t0 : 0.0;
  if (!EvaluateFlows(start_positions_, &why)) {
    errors->General(label_ + ", CURR record: " + why);
    return false;
  }
  return true;
}

bool ForceModel::CheckSeabedAreas(SetupErrors* errors) {
  if (seabed_.contacts.empty()) return true;
  SeabedAreas();
  for (const SeabedContact& sc : seabed_.contacts) {
    if (sc.area > 0.0) continue;
    const model::LimitSet& ls = model_->limits[static_cast<std::size_t>(sc.limit_index)];
    errors->General(label_ + ": node " + Num(sc.node + 1) +
                    " is on the elastic seabed of limit set " + Num(ls.number) +
                    " (LIMI KBOT > 0) but has no contact area: none of its active elements has "
                    "a diameter (MATE DIAM) and a length");
  }
  return !errors->any();
}

int ForceModel::CheckTfun(int number, const deck::RawRecord& raw, const std::string& label,
                          int word, const char* name, SetupErrors* errors, bool* needs_user) const {
  // DYN/TSSS: the index of TFUN `number` named at `word` of `raw`, or −1 with an error when it
  // is not defined or cannot be evaluated. Sets `*needs_user` for a user time function.
  const int index = model_->FindTimeFunction(number);
  if (index < 0) {
    errors->Word(raw, label, word, name,
                 "time function " + Num(number) + " is not defined by a TFUN record");
    return -1;
  }
  const model::TimeFunction& f = model_->time_functions[static_cast<std::size_t>(index)];
  if (f.code < 0) *needs_user = true;
  std::string why;
  if (!physics::CheckTimeFunction(f, flow_.user_models, &why)) {
    errors->Word(raw, label, word, name, why);
    return -1;
  }
  return index;
}

}  // namespace seadyn::solve
