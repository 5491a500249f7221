// BuildSubanalysis: the SAO's records resolved against the model and the start State, and
// UnsupportedRecords. The payout ends are read in
// subanalysis_builder_payout.cc.

#include "seadyn/model/subanalysis_builder.h"

#include <algorithm>
#include <string>

#include "seadyn/common/format.h"
#include "seadyn/model/environment.h"
#include "seadyn/physics/time_function.h"
#include "subanalysis_builder_internal.h"

namespace seadyn::model {

namespace {

const char* const kLater = " not supported yet";

std::string Line(const deck::RawRecord& raw) { return "line " + std::to_string(raw.pos.line); }

/// SURF and WIND in DYN and TSSS (LIVE runs them; DEAD refuses them at the deck): not yet.
void UnsupportedLoads(const deck::Sao& sao, std::vector<std::string>* why) {
  if (sao.type != SaoType::kTsss && sao.type != SaoType::kDyn) return;
  const std::string in = std::string(" in ") + (sao.type == SaoType::kDyn ? "DYN" : "TSSS");
  if (sao.surf) {
    why->push_back("SURF record (" + Line(sao.surf->raw) + "): surface currents" + in + " are" +
                   kLater + " (LIVE runs them)");
  }
  if (sao.wind) {
    why->push_back("WIND record (" + Line(sao.wind->raw) + "): surface winds" + in + " are" +
                   kLater + " (LIVE runs them)");
  }
}

/// Strumming: drag amplification on the STRU strings, computed in LIVE when CEPS != 0 (SOLU
/// word 10, default 0.0001; DEAD has no flow, so no drag to amplify).
void UnsupportedStrumming(const Model& model, const deck::Sao& sao,
                          const deck::ProblemDefinition* definition,
                          std::vector<std::string>* why) {
  const double ceps = sao.solu ? sao.solu->ceps : 0.0001;
  if (sao.type != SaoType::kLive || ceps == 0.0 || model.strum_strings.empty()) return;
  std::string rec = "STRU records";
  if (definition != nullptr && !definition->stru.empty()) {
    rec = "STRU record " + std::to_string(definition->stru.front().ordinal) + " (" +
          Line(definition->stru.front().raw) + ")";
  }
  why->push_back(rec + ": strumming (drag amplification) is" + kLater + ": this LIVE has " +
                 "CEPS (SOLU word 10) = " + common::FormatG(ceps) +
                 (sao.solu ? "" : " (the default)") + "; give CEPS = 0 to run it without");
}

Constraint ToConstraint(common::FixCode code) {
  switch (code) {
    case common::FixCode::kFree:
      return Constraint::kFree;
    case common::FixCode::kFixed:
      return Constraint::kFixed;
    case common::FixCode::kPayout:
      return Constraint::kPayoutReserved;
    case common::FixCode::kPermanent:
      return Constraint::kFixedNoRelease;
  }
  return Constraint::kFixed;
}

bool HasForceModel(SaoType type) {
  return type == SaoType::kDead || type == SaoType::kLive || type == SaoType::kDyn ||
         type == SaoType::kTsss || type == SaoType::kMode;
}

SourcePoint PointOf(const deck::RawRecord& raw) { return {raw.pos.line, raw.pos.column}; }

void CheckSurfaceFlows(const Model& model_, const deck::Sao& sao_, const std::string& sao_label,
                       deck::SetupErrors* errors) {
  // 7.1.16, 7.1.18 and design readings: headings turn about the up axis; the water is FLUI's
  // first fluid, the air its second.
  const auto check = [&](const deck::SurfaceLoadRecord& r, bool wind) {
    const std::string label = sao_label + (wind ? ", WIND record" : ", SURF record");
    const char* name = wind ? "WIND" : "CURNT";
    if (r.speed < 0.0) {
      errors->Word(r.raw, label, 2, name,
                   "expected a speed of 0 or more, found " + common::FormatG(r.speed) +
                       " (the heading, word 3, gives its direction)");
    }
    if (r.speed == 0.0) return;
    if (model_.flags.gravity.axis < 0) {
      errors->Word(r.raw, label, 3, wind ? "WAD" : "CAD",
                   "headings turn about the up axis, and this problem has no gravity (IDIR on "
                   "the PROB record)");
    } else if (wind && (model_.fluids.size() < 2 || !(model_.fluids[1].specific_weight > 0.0))) {
      errors->Word(r.raw, label, 2, name,
                   "wind loads need the air: a second fluid with its specific weight (FLUI "
                   "record 2, above the water's surface, section 6.8)");
    } else if (!wind && (model_.fluids.empty() || !(model_.fluids[0].specific_weight > 0.0))) {
      errors->Word(r.raw, label, 2, name,
                   "a surface current needs the water: FLUI record 1 with its specific weight");
    } else if (!wind && !model_.ships.empty() && !(model_.fluids[0].viscosity > 0.0)) {
      errors->Word(r.raw, label, 2, name,
                   "the ships' current loads need the water's kinematic viscosity (FLUI record "
                   "1, word 3) for appendix G-10's Reynolds number");
    }
  };
  if (sao_.type != SaoType::kLive) return;  // DYN, TSSS: not supported yet (UnsupportedRecords)
  if (sao_.surf) check(*sao_.surf, false);
  if (sao_.wind) check(*sao_.wind, true);
}

void CheckHeadingSweep(const deck::Sao& sao_, const std::string& sao_label,
                       deck::SetupErrors* errors) {
  if (sao_.type != SaoType::kLive || !sao_.step || sao_.step->heading_increment == 0.0) return;
  const deck::StepRecord& st = *sao_.step;
  const std::string label = sao_label + ", STEP record";
  if (st.heading_total / st.heading_increment < 0.0) {
    errors->Word(sao_.step->raw, label, 5, "HEDEND",
                 "the total heading change " + common::FormatG(st.heading_total) +
                     " turns against the increment HEDINC = " +
                     common::FormatG(st.heading_increment) + "; give them the same sign");
  } else if (!sao_.surf && !sao_.wind) {
    errors->Word(sao_.step->raw, label, 4, "HEDINC",
                 "a heading sweep turns the SURF current and the WIND (section 7.1.15 note 1), "
                 "and this LIVE has neither");
  } else if (sao_.method != SolutionMethod::kMnr) {
    errors->Word(sao_.step->raw, label, 4, "HEDINC",
                 "a heading sweep runs with MNR (SOLU SOPTN); this LIVE uses " +
                     std::string(common::Keyword(sao_.method)));
  }
}

}  // namespace

std::vector<std::string> UnsupportedRecords(const Model& model, const deck::Sao& sao,
                                            const deck::ProblemDefinition* definition) {
  std::vector<std::string> why;
  if (sao.type == SaoType::kMode || sao.type == SaoType::kChek || sao.type == SaoType::kFreq) {
    return why;
  }
  UnsupportedLoads(sao, &why);
  UnsupportedStrumming(model, sao, definition, &why);
  return why;
}

void CheckSurfaceRecords(const Model& model, const deck::Sao& sao, const std::string& label,
                         deck::SetupErrors* errors) {
  CheckSurfaceFlows(model, sao, label, errors);
  CheckHeadingSweep(sao, label, errors);
}

Subanalysis SubanalysisOptions(const deck::Sao& sao, const std::string& label) {
  const Model empty;
  const State start;
  SubanalysisContext context;
  context.label = label;
  Subanalysis sub;
  subanalysis_internal::SubanalysisReader reader(empty, sao, start, context, &sub, nullptr);
  return sub;
}

bool BuildSubanalysis(const Model& model, const deck::Sao& sao, const State& start,
                      const SubanalysisContext& context, Subanalysis* out,
                      std::vector<std::string>* messages) {
  std::vector<std::string> local;
  if (messages == nullptr) messages = &local;
  subanalysis_internal::SubanalysisReader reader(model, sao, start, context, out, messages);
  const std::vector<std::string> unsupported = UnsupportedRecords(model, sao, context.definition);
  if (!unsupported.empty()) {
    messages->insert(messages->end(), unsupported.begin(), unsupported.end());
    return false;
  }
  return reader.Build();
}

namespace subanalysis_internal {

SubanalysisReader::SubanalysisReader(const Model& model, const deck::Sao& sao, const State& start,
                                     const SubanalysisContext& context, Subanalysis* out,
                                     std::vector<std::string>* messages)
    : model_(model),
      sao_(sao),
      start_(start),
      context_(context),
      user_models_(context.user_models != nullptr ? context.user_models : model.user_models.get()),
      sub_(*out),
      errors_(context.diags, messages),
      nn_(model.node_count()),
      ne_(model.element_count()) {
  sub_ = Subanalysis{};
  sub_.type = sao.type;
  sub_.method = sao.method;
  sub_.label = context.label.empty() ? std::string(common::Keyword(sao.type)) + " subanalysis"
                                     : context.label;
  ReadOptions();
}

bool SubanalysisReader::Build() {
  if (sub_.type == SaoType::kDyn) {
    ReadImpacts();
    ReadInitialVelocities();
    if (errors_.any()) return false;
  }
  if (HasForceModel(sub_.type)) {
    CheckStrumming();
    if (errors_.any()) return false;
    ReadFixity();
    ReadMotions();
    ReadLoads();
    ReadLoadVariation();
    ReadFlow();
    if (errors_.any()) return false;
  }
  if (sub_.type == SaoType::kDyn) {
    ReadSurfaceMotions();
    if (errors_.any()) return false;
  }
  if (sub_.time_domain()) {
    ReadPayoutEnds();
    if (errors_.any()) return false;
  }
  return true;
}

std::string SubanalysisReader::UndefinedNode(int node) const {
  return common::NotDeclared("node " + Num(node), nn_, "node");
}

int SubanalysisReader::TimeFunction(int number, const deck::RawRecord& raw,
                                    const std::string& label, int word, const char* name) {
  const int index = model_.FindTimeFunction(number);
  if (index < 0) {
    errors_.Word(raw, label, word, name,
                 "time function " + Num(number) + " is not defined by a TFUN record");
    return -1;
  }
  std::string why;
  if (!physics::CheckTimeFunction(model_.time_functions[U(index)], user_models_, &why)) {
    errors_.Word(raw, label, word, name, why);
    return -1;
  }
  return index;
}

// --- Options ----------------------------------------------------------------------------------

void SubanalysisReader::ReadOptions() {
  if (sao_.outp) {
    const deck::OutpRecord& o = *sao_.outp;
    sub_.output = OutputRequest{o.print_steps, o.interval, o.debug, o.list_fixity};
  }
  if (sao_.save) {
    const deck::SaveRecord& s = *sao_.save;
    sub_.save = SaveRequest{s.mode, s.every, s.interval, s.suppress_extra_output};
  }
  ReadSolution();
  if (sao_.step) {
    sub_.steps = LoadStepping{sao_.step->steps, sao_.step->startup_substeps,
                              sub_.type == SaoType::kLive ? sao_.step->heading_increment : 0.0,
                              sub_.type == SaoType::kLive ? sao_.step->heading_total : 0.0};
  }
  const auto surface = [](const deck::SurfaceLoadRecord& r) {
    return SurfaceFlow{r.speed, r.heading, static_cast<Ramp>(r.magnitude_variation),
                       r.heading_variation == 1};
  };
  if (sao_.surf) sub_.surface_current = surface(*sao_.surf);
  if (sao_.wind) sub_.wind = surface(*sao_.wind);
  CheckSurfaceRecords(model_, sao_, sub_.label, &errors_);
  ReadTime();
  if (sao_.msol) {
    sub_.mode = ModeRequest{sao_.msol->order, sao_.msol->print_count, sao_.msol->write_file};
  }
  ReadChecks();
}

void SubanalysisReader::ReadSolution() {
  // SOLU: the signs of RERR, DERR and JMPDT decoded; DERR's as DYN or the statics read it.
  SolutionControl& c = sub_.solution;
  if (!sao_.solu) return;
  const deck::SoluRecord& s = *sao_.solu;
  const bool dyn = sub_.type == SaoType::kDyn;
  c.given = true;
  c.numerical_damping = s.dmu;
  c.residual_tolerance = std::abs(s.rerr);
  c.residual_norm =
      s.rerr > 0.0 ? ResidualNormForm::kRelativeToMaxTension : ResidualNormForm::kRmsAllComponents;
  c.displacement_tolerance = std::abs(s.derr);
  if (dyn) {
    c.displacement_norm =
        s.derr > 0.0 ? DisplacementNormForm::kRelativeToIncrement : DisplacementNormForm::kRms;
  } else {
    c.displacement_norm =
        s.derr > 0.0 ? DisplacementNormForm::kRms : DisplacementNormForm::kRelativeToIncrement;
  }
  c.dalpha = s.dalpha;
  c.dbeta = s.dbeta;
  c.search_factor = s.search_factor;
  c.parmt = s.parmt;
  c.ceps = s.ceps;
  c.nup = s.nup;
  c.step_growth = s.jmpdt < 0    ? StepGrowth::kForced
                  : s.jmpdt == 0 ? StepGrowth::kNone
                                 : StepGrowth::kAfterGoodSteps;
  c.good_steps_before_growth = std::max(s.jmpdt, 0);
  c.iteration_limit = s.lmiter;
  c.iteration_limit_given = s.raw.Find(13) != nullptr;
  c.divergence_trials = s.konvrt;
  c.kt_update_steps = s.kt_update_steps;
  c.kt_alternating_trials = s.kt_alternating_trials;
}

void SubanalysisReader::ReadTime() {
  if (!sao_.time) return;
  const deck::TimeRecord& t = *sao_.time;
  TimeControl tc;
  tc.dt = TimeStep{t.dt.estimate, t.dt.value};
  tc.tmax = t.tmax;
  tc.t0 = t.t0;
  if (t.dtu) tc.dtu = TimeStep{t.dtu->estimate, t.dtu->value};
  tc.alpha = t.alpha;
  tc.beta = t.beta;
  tc.beta_given = t.raw.Find(7) != nullptr;
  tc.gamma = t.gamma;
  sub_.time = tc;
}

void SubanalysisReader::ReadChecks() {
  ComponentChecks& c = sub_.checks;
  if (sao_.conf) {
    c.conf_heading_set = sao_.conf->heading_set;
    c.conf_source = PointOf(sao_.conf->raw);
  }
  for (const deck::CheckRequest& r : sao_.checks) {
    c.requests.push_back(ComponentCheckRequest{r.kind, r.id, r.component, r.vertical_load, r.bottom,
                                               r.capacity, r.component_id, r.safety_factor,
                                               PointOf(r.raw)});
  }
  for (const deck::BottomFactorRecord& b : sao_.bottom_factors) {
    c.bottom_factors.push_back(
        BottomFactorRequest{b.bottom, b.factor, b.anchor, b.ordinal, PointOf(b.raw)});
  }
}

// --- DYN: IMPA, INIT, SBUO --------------------------------------------------------------------

void SubanalysisReader::ReadImpacts() {
  for (std::size_t i = 0; i < sao_.impa.size(); ++i) {
    const deck::ImpaRecord& rec = sao_.impa[i];
    const std::string label = sub_.label + ", IMPA record " + Num(static_cast<int>(i) + 1);
    if (rec.node < 1 || rec.node > nn_) {
      errors_.Word(rec.raw, label, 2, "IMPNOB", UndefinedNode(rec.node));
      continue;
    }
    const int body = model_.FindBody(rec.body);
    if (body < 0) {
      errors_.Word(rec.raw, label, 3, "IMPBOB", "body " + Num(rec.body) + " is not defined (BODY)");
      continue;
    }
    Impact impact;
    impact.node = rec.node - 1;
    impact.body = body;
    impact.adds_body = rec.weight == deck::ImpactWeight::kNewBody;
    impact.velocity = Eigen::Vector3d(rec.velocity[0], rec.velocity[1], rec.velocity[2]);
    sub_.impacts.push_back(impact);
  }
}

void SubanalysisReader::ReadInitialVelocities() {
  for (std::size_t i = 0; i < sao_.init.size(); ++i) {
    const deck::InitRecord& rec = sao_.init[i];
    InitialVelocity iv;
    iv.velocity = Eigen::Vector3d(rec.velocity[0], rec.velocity[1], rec.velocity[2]);
    iv.all_nodes = rec.all_nodes;
    if (!rec.all_nodes) {
      const std::string label = sub_.label + ", INIT record " + Num(static_cast<int>(i) + 1);
      const int last = rec.last > 0 ? rec.last : rec.first;
      bool bad = false;
      for (int nd : {rec.first, last}) {
        if (nd < 1 || nd > nn_) {
          const int word = nd == rec.first ? 5 : 6;
          errors_.Word(rec.raw, label, word, word == 5 ? "NBEG" : "NEND", UndefinedNode(nd));
          bad = true;
          break;
        }
      }
      if (bad) continue;
      iv.first = rec.first - 1;
      iv.last = last - 1;
      iv.increment = rec.increment > 0 ? rec.increment : 1;
    }
    sub_.initial_velocities.push_back(iv);
  }
}

void SubanalysisReader::ReadSurfaceMotions() {
  const Gravity& grav = model_.flags.gravity;
  for (std::size_t i = 0; i < sao_.sbuo.size(); ++i) {
    const deck::SbuoRecord& rec = sao_.sbuo[i];
    const std::string label = sub_.label + ", SBUO record " + Num(static_cast<int>(i) + 1);
    if (rec.node < 1 || rec.node > nn_) {
      errors_.Word(rec.raw, label, 2, "NODSUR", UndefinedNode(rec.node));
      continue;
    }
    int limit = -1;
    for (const LimitLocation& loc : model_.limit_locations) {
      if (loc.node.number == rec.node) limit = loc.limit_index;
    }
    if (limit < 0 || grav.axis < 0) {
      errors_.Word(rec.raw, label, 2, "NODSUR",
                   "node " + Num(rec.node) + " has no limit (LLOC) to hold it");
      continue;
    }
    SurfaceBodyMotion s;
    s.node = rec.node - 1;
    s.limit = limit;
    s.motion = rec.motion;
    s.amplitude = rec.amplitude;
    if (rec.time_function > 0) {
      s.time_function = model_.FindTimeFunction(rec.time_function);
      if (s.time_function < 0) {
        errors_.Word(rec.raw, label, 4, "IBS",
                     "time function " + Num(rec.time_function) + " is not defined (TFUN)");
        continue;
      }
    }
    sub_.surface_motions.push_back(s);
  }
}

// --- The force model's records ----------------------------------------------------------------

void SubanalysisReader::CheckStrumming() {
  // DYN and TSSS: strumming is not computed in the time domain yet (LIVE's is named by
  // UnsupportedRecords).
  if (!sub_.time_domain() || model_.strum_strings.empty()) return;
  if (sub_.solution.ceps != 0.0) {
    errors_.General(sub_.label +
                    ": strumming drag amplification (STRU strings with CEPS != 0) is "
                    "not supported yet; give SOLU word 10 (CEPS) = 0 to run without it");
  }
}

void SubanalysisReader::ReadFixity() {
  // FIX and FREE in deck order.
  int fix_count = 0;
  int free_count = 0;
  for (const deck::FixRecord& rec : sao_.fixity) {
    const bool is_free = rec.code == common::FixCode::kFree;
    const std::string label = sub_.label + (is_free ? ", FREE record " + Num(++free_count)
                                                    : ", FIX record " + Num(++fix_count));
    const int first_word = is_free ? 2 : 3;
    for (std::size_t k = 0; k < rec.components.size(); ++k) {
      const deck::NodeComponent& nc = rec.components[k];
      const int word = first_word + static_cast<int>(k);
      if (nc.node < 1 || nc.node > nn_) {
        errors_.Word(rec.raw, label, word, "CODE", UndefinedNode(nc.node));
        continue;
      }
      if (nc.direction < 1 || nc.direction > 3) {
        errors_.Word(rec.raw, label, word, "CODE",
                     "direction " + Num(nc.direction) + " is not 1, 2 or 3 (X, Y, Z)");
        continue;
      }
      if (model_.nodes[static_cast<std::size_t>(nc.node - 1)].role == NodeRole::kSlave) {
        // 7.1.4 and 7.1.5: "Do not FIX (FREE) any components of a slave node."
        errors_.Word(rec.raw, label, word, "CODE",
                     "node " + Num(nc.node) + " is a slave of node " +
                         Num(model_.nodes[static_cast<std::size_t>(nc.node - 1)].master.number) +
                         ": its components follow its body, and cannot be " +
                         (is_free ? "freed" : "fixed"));
        continue;
      }
      sub_.fixity.push_back({3 * (nc.node - 1) + nc.direction - 1, ToConstraint(rec.code)});
    }
  }
}

void SubanalysisReader::ReadMotions() {
  // Prescribed displacements (motion code 1; DYN/TSSS also velocities, accelerations).
  const bool is_static = sub_.type == SaoType::kDead || sub_.type == SaoType::kLive;
  static const char* const kMc[] = {"MC(1)", "MC(2)", "MC(3)"};
  static const char* const kMvc[] = {"MVC(1)", "MVC(2)", "MVC(3)"};
  for (std::size_t i = 0; i < sao_.move.size(); ++i) {
    const deck::MoveRecord& rec = sao_.move[i];
    const std::string label = sub_.label + ", MOVE record " + Num(static_cast<int>(i) + 1);
    if (rec.node < 1 || rec.node > nn_) {
      errors_.Word(rec.raw, label, 2, "INOD", UndefinedNode(rec.node));
      continue;
    }
    const Node& moved = model_.nodes[static_cast<std::size_t>(rec.node - 1)];
    if (moved.role == NodeRole::kSlave) {
      // A slave's position is its body's kinematics: the body's node pair is what moves.
      errors_.Word(rec.raw, label, 2, "INOD",
                   "node " + Num(rec.node) + " is a slave of node " + Num(moved.master.number) +
                       ": its position follows its body; MOVE the body's nodes " +
                       Num(moved.master.number) + " and " + Num(moved.master.number + 1) +
                       " instead");
      continue;
    }
    for (int j = 0; j < 3; ++j) {
      const deck::MoveComponent& mc = rec.components[U(j)];
      if (mc.motion == MotionCode::kNone) continue;
      if (is_static && mc.motion != MotionCode::kDisplacement) {
        errors_.Word(rec.raw, label, 3 + 3 * j, kMc[j],
                     "only displacements (motion code 1) can be imposed in a static subanalysis");
        continue;
      }
      PrescribedMotion pm;
      pm.component = 3 * (rec.node - 1) + j;
      pm.motion = mc.motion;
      pm.amplitude = mc.amplitude;
      pm.variation = mc.variation;
      if (sub_.time_domain()) {
        // DYN, TSSS: MVC 0 holds the factor at 1, n > 0 is TFUN n.
        if (mc.variation > 0) {
          pm.time_function = TimeFunction(mc.variation, rec.raw, label, 4 + 3 * j, kMvc[j]);
        }
      } else {
        pm.ramp = mc.variation == 0 ? Ramp::kHold : deck::RampOf(mc.variation);
      }
      sub_.motions.push_back(pm);
    }
  }
}

void SubanalysisReader::ReadLoads() {
  // LOAD, three sets. Within a set, a later record for a node replaces the earlier values (FP
  // is "placed"); the sets add.
  std::vector<PointLoad>& points = sub_.loads;
  std::vector<int> slot(U(3 * nn_), -1);  // per set: reset below
  for (int set = 0; set < 3; ++set) {
    std::fill(slot.begin(), slot.end(), -1);
    for (std::size_t i = 0; i < sao_.load.size(); ++i) {
      const deck::LoadRecord& rec = sao_.load[i];
      if (rec.load_set != set + 1) continue;
      const std::string label = sub_.label + ", LOAD record " + Num(static_cast<int>(i) + 1);
      const int last = rec.last > 0 ? rec.last : rec.first;
      const int inc = rec.increment > 0 ? rec.increment : 1;
      if (rec.first < 1 || rec.first > nn_) {
        errors_.Word(rec.raw, label, 6, "NBEG", UndefinedNode(rec.first));
        continue;
      }
      if (last > nn_) {
        errors_.Word(rec.raw, label, 7, "NEND", UndefinedNode(last));
        continue;
      }
      for (int node = rec.first; node <= last; node += inc) {
        for (int j = 0; j < 3; ++j) {
          const int c = 3 * (node - 1) + j;
          const double v = rec.force[U(j)];
          int& s = slot[U(c)];
          if (s >= 0) {
            points[U(s)].value = v;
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

void SubanalysisReader::ReadLoadVariation() {
  // Gravity: LVAR JDLI (LIVE only); the LOAD sets: LVAR ILF.
  LoadVariation& v = sub_.variation;
  if (sub_.type == SaoType::kDead) {
    v.gravity = Ramp::kUp;  // 7.1.8 note 2: always +1 in DEAD
  } else if (sub_.type != SaoType::kLive) {
    v.gravity = Ramp::kHold;  // JDLI is LIVE's only (7.1.8 word 5)
  } else {
    v.gravity = sao_.lvar ? deck::RampOf(sao_.lvar->gravity) : Ramp::kHold;
  }
  static const char* const kIlf[] = {"ILF(1)", "ILF(2)", "ILF(3)"};
  for (int set = 0; set < 3; ++set) {
    const int code = sao_.lvar ? sao_.lvar->load_set[U(set)] : 0;
    if (sub_.time_domain()) {
      // DYN, TSSS: ILF 0 steady, n > 0 TFUN n (7.1.8).
      if (code > 0) {
        v.set_time_functions[U(set)] =
            TimeFunction(code, sao_.lvar->raw, sub_.label + ", LVAR record", 2 + set, kIlf[set]);
      }
    } else {
      v.sets[U(set)] = sao_.lvar ? deck::RampOf(code) : Ramp::kHold;
    }
  }
}

void SubanalysisReader::ReadFlow() {
  // The CURR flow field.
  if (!sao_.curr || sao_.curr->flow_field == 0) return;
  const deck::CurrRecord& rec = *sao_.curr;
  const std::string label = sub_.label + ", CURR record";
  FlowRequest f;
  f.flow_index = model_.FindFlow(rec.flow_field);
  if (f.flow_index < 0) {
    errors_.Word(rec.raw, label, 2, "NFLUID",
                 "flow field " + Num(rec.flow_field) + " is not defined by a FLOW record");
  } else {
    std::string why;
    if (!CheckFlowField(model_.flows[U(f.flow_index)], user_models_, &why)) {
      errors_.Word(rec.raw, label, 2, "NFLUID", why);
    }
  }
  f.scale = rec.scale;
  f.evaluate_once = rec.evaluate_once;
  if (sub_.time_domain()) {
    // DYN, TSSS: NFLVRY 0 constant, n > 0 TFUN n multiplying the flow velocity (note 1).
    if (rec.variation > 0)
      f.time_function = TimeFunction(rec.variation, rec.raw, label, 4, "NFLVRY");
  } else {
    f.ramp = rec.variation == 0 ? Ramp::kHold : deck::RampOf(rec.variation);
  }
  if (model_.fluids.empty()) f.flow_index = -1;  // no fluid: no drag (6.8)
  sub_.flow = f;
}

}  // namespace subanalysis_internal
}  // namespace seadyn::model
