#include "seadyn/ros/live_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "seadyn/common/text.h"
#include "seadyn/deck/reader.h"
#include "seadyn/deck/tokenizer.h"
#include "seadyn/model/subanalysis_builder.h"
#include "seadyn/run/check.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::rosnode {
namespace {

double ActiveLength(const model::State& s) {
  double l = 0.0;
  for (int e = 0; e < s.unstretched_lengths.size(); ++e) {
    if (s.active[static_cast<std::size_t>(e)]) l += s.unstretched_lengths[e];
  }
  return l;
}

/// Copies the deck's errors into the report; true when there were any.
bool ReportDeckErrors(const deck::Diagnostics& diags, StartupReport* report) {
  if (!diags.has_errors()) return false;
  for (const deck::Diagnostic& d : diags.all()) {
    if (d.severity != deck::Severity::kError) continue;
    report->errors.push_back({diags.Format(d), d.pos.line, d.pos.column});
  }
  return true;
}

/// The index of the first problem that built, or -1.
int FirstBuiltProblem(const run::CheckedDeck& checked) {
  for (std::size_t i = 0; i < checked.builds.size(); ++i) {
    if (checked.builds[i]) return static_cast<int>(i);
  }
  return -1;
}

/// Runs the problem's DEAD and LIVE SAOs in order up to its first DYN or TSSS (which goes to
/// `*dyn_sao`; a TSSS is replaced by an empty DYN), each through its Analysis from `*state`.
/// False (with the error in the report) when one fails.
bool RunStartupStatics(const model::Model& m, const deck::Problem& p, const std::string& deck_name,
                       deck::Diagnostics* diags, model::State* state, deck::Sao* dyn_sao,
                       bool* has_dyn, StartupReport* report) {
  std::vector<std::string>& msgs = report->messages;
  for (const deck::Sao& sao : p.saos) {
    if (sao.type == deck::SaoType::kDyn || sao.type == deck::SaoType::kTsss) {
      *dyn_sao = sao;
      *has_dyn = sao.type == deck::SaoType::kDyn;
      if (sao.type == deck::SaoType::kTsss) {
        msgs.push_back("TSSS live stepping is not available yet: stepping with Newmark");
        *dyn_sao = deck::Sao{};
        dyn_sao->type = deck::SaoType::kDyn;
      }
      return true;
    }
    const std::string name(deck::Keyword(sao.type));
    if (sao.type != deck::SaoType::kDead && sao.type != deck::SaoType::kLive) {
      msgs.push_back(name + " skipped at start-up (line " + std::to_string(sao.pos.line) + ")");
      continue;
    }
    analysis::AnalysisContext context;
    context.diags = diags;
    analysis::AnalysisOutput r = analysis::MakeAnalysis(sao.type)->Run({m, sao, *state, context});
    const std::string line = name + " (line " + std::to_string(sao.pos.line) +
                             "): " + std::string(solve::ToString(r.summary.status)) + ", " +
                             std::to_string(r.summary.iterations) + " iterations";
    msgs.push_back(line);
    for (const std::string& s : r.summary.messages) msgs.push_back("  " + s);
    if (r.summary.failed()) {
      report->errors.push_back({deck_name + ":" + std::to_string(sao.pos.line) + ":" +
                                    std::to_string(sao.pos.column) + ": error: " + line,
                                sao.pos.line, sao.pos.column});
      return false;
    }
    *state = std::move(r.state);
  }
  return true;
}

/// The live DYN SAO: the deck's (or an empty DYN), without the MOVE records of the attached
/// nodes (the attachments move them) and without INIT unless asked for.
void PrepareLiveDyn(const LiveOptions& options, bool has_dyn, deck::Sao* dyn_sao) {
  if (!has_dyn && dyn_sao->move.empty()) dyn_sao->type = deck::SaoType::kDyn;
  auto& moves = dyn_sao->move;
  moves.erase(std::remove_if(moves.begin(), moves.end(),
                             [&](const deck::MoveRecord& mv) {
                               return std::find(options.attached_nodes.begin(),
                                                options.attached_nodes.end(),
                                                mv.node) != options.attached_nodes.end();
                             }),
              moves.end());
  if (!options.apply_init) dyn_sao->init.clear();
}

/// The live stepper's options: the DYN's, the ~solver choice, ~dt, live payout growth and no
/// end time.
solve::DynamicOptions LiveDynamicOptions(const LiveOptions& options, bool has_dyn,
                                         const deck::Sao& dyn_sao, std::vector<std::string>* msgs) {
  solve::DynamicOptions o =
      has_dyn ? solve::DynamicOptions::FromSubanalysis(model::SubanalysisOptions(dyn_sao))
              : solve::DynamicOptions{};
  switch (options.solver) {
    case SolverChoice::kDeck:
      break;
    case SolverChoice::kDim:
      o = o.WithMethod(solve::DynamicMethod::kDim);
      break;
    case SolverChoice::kTsss:
      msgs->push_back(
          "~solver TSSS: TSSS live stepping is not available yet: stepping with Newmark");
      [[fallthrough]];
    case SolverChoice::kNewmark:
      o = o.WithMethod(solve::DynamicMethod::kNewmarkIterated);
      break;
  }
  if (options.dt > 0.0) o.dt = options.dt;
  // Live growth: a payout end appends nodes and elements as it needs them (no reserve).
  o.payout.grow_without_reserve = true;
  o.tmax = 1e30;  // live stepping has no end
  return o;
}

}  // namespace

bool ParseSolverChoice(const std::string& word, SolverChoice* choice) {
  const std::string w = common::Upper(word);
  if (w == "DECK") {
    *choice = SolverChoice::kDeck;
  } else if (w == "DIM") {
    *choice = SolverChoice::kDim;
  } else if (w == "NEWMARK") {
    *choice = SolverChoice::kNewmark;
  } else if (w == "TSSS") {
    *choice = SolverChoice::kTsss;
  } else {
    return false;
  }
  return true;
}

int DeckTowNode(const std::string& deck_text) {
  deck::Diagnostics diags("<deck>");
  const deck::Deck d = deck::ReadDeck(deck_text, &diags);
  if (diags.has_errors() || d.problems.empty()) return 0;
  for (const deck::Sao& sao : d.problems.front().saos) {
    if (sao.type != deck::SaoType::kDyn && sao.type != deck::SaoType::kTsss) continue;
    return sao.move.empty() ? 0 : sao.move.front().node;
  }
  return 0;
}

LiveModel::LiveModel(LiveModel&&) noexcept = default;
LiveModel& LiveModel::operator=(LiveModel&&) noexcept = default;
LiveModel::~LiveModel() = default;

std::optional<LiveModel> LiveModel::Create(const LiveOptions& options, StartupReport* report) {
  report->ok = false;
  deck::Diagnostics diags(options.deck_name);
  run::CheckedDeck checked = run::CheckDeck(options.deck_text, &diags);
  if (ReportDeckErrors(diags, report)) return std::nullopt;
  const int problem = FirstBuiltProblem(checked);
  if (problem < 0) {
    report->errors.push_back(
        {options.deck_name + ": error: the deck has no PROB problem to run live", 0, 0});
    return std::nullopt;
  }
  LiveModel live;
  live.options_ = options;
  model::BuildResult& build = *checked.builds[static_cast<std::size_t>(problem)];
  live.deck_model_ = std::make_shared<const model::Model>(std::move(build.model));
  model::State state = std::move(build.state);
  live.initial_state_ = state;

  const deck::Problem& p = checked.deck.problems[static_cast<std::size_t>(problem)];
  std::vector<std::string>& msgs = report->messages;
  for (const deck::Sao& sao : p.saos) {
    if (sao.type == deck::SaoType::kChek) {
      live.deck_check_ = sao;  // run_check's default requests
      break;
    }
  }
  if (!RunStartupStatics(*live.deck_model_, p, options.deck_name, &diags, &state, &live.dyn_sao_,
                         &live.has_dyn_, report)) {
    return std::nullopt;
  }
  PrepareLiveDyn(options, live.has_dyn_, &live.dyn_sao_);
  live.payout_count_ = static_cast<int>(live.dyn_sao_.payo.size());
  state.time = 0.0;
  live.static_state_ = state;
  live.state_ = state;
  live.dyn_options_ = LiveDynamicOptions(options, live.has_dyn_, live.dyn_sao_, &msgs);
  if (!live.StartStepper(&msgs)) {
    report->errors.push_back({options.deck_name + ": error: " + msgs.back(), 0, 0});
    return std::nullopt;
  }
  live.startup_state_ = live.state_;
  live.startup_length_ = ActiveLength(live.state_);
  live.startup_messages_ = msgs;
  report->ok = true;
  return live;
}

bool LiveModel::StartStepper(std::vector<std::string>* messages) {
  // The deck's DYN records resolved for the model from the live state (an empty DYN when the
  // deck has none).
  model::SubanalysisContext resolve;
  resolve.label = "live DYN";
  resolve.user_models = deck_model_->user_models.get();
  deck::Sao dyn = dyn_sao_;
  dyn.type = deck::SaoType::kDyn;
  solve::Summary failure;
  model::Subanalysis sub;
  model::State start = state_;
  if (model::BuildSubanalysis(*deck_model_, dyn, start, resolve, &sub, &failure.messages)) {
    solve::DynamicContext context;
    context.user_models = deck_model_->user_models.get();
    stepper_ = solve::Stepper::Create(*deck_model_, sub, dyn_options_, context, &start, &failure);
  }
  if (!stepper_) {
    std::string why = "the live DYN cannot run";
    for (const std::string& s : failure.messages) why += ": " + s;
    messages->push_back(why);
    return false;
  }
  state_ = std::move(start);
  node_forces_.reset();
  node_forces_model_ = nullptr;
  return true;
}

const model::Model& LiveModel::model() const { return stepper_ ? stepper_->model() : *deck_model_; }

const solve::DynamicOptions& LiveModel::dynamic_options() const {
  return stepper_ ? stepper_->options() : dyn_options_;
}

double LiveModel::paid_out() const { return ActiveLength(state_) - startup_length_; }

solve::StepReport LiveModel::AdvanceTo(double t_end, const solve::StepInputs& inputs) {
  model::State next = state_;
  solve::StepReport r = stepper_->AdvanceTo(t_end, inputs, &next);
  // A failed step keeps the last good state (the stepper's contract); never a non-finite one.
  if (next.positions.allFinite() && next.velocities.allFinite() && next.tensions.allFinite()) {
    state_ = std::move(next);
  } else if (!r.failed()) {
    r.status = solve::SolveStatus::kFailed;
    r.messages.push_back("NON-FINITE RESULT in the live step: the last good state is kept");
  }
  return r;
}

void LiveModel::Reset() {
  state_ = static_state_;
  std::vector<std::string> msgs;
  if (!StartStepper(&msgs)) state_ = startup_state_;
}

analysis::AnalysisOutput SolveStaticRequest(const model::Model& m, model::State start,
                                            const StaticRequest& request) {
  deck::Sao sao;
  sao.type = request.type;
  sao.method = request.method.value_or(deck::SolutionMethod::kMnr);
  deck::SoluRecord solu;
  solu.method = request.method;
  if (request.rerr > 0.0) solu.rerr = request.rerr;
  if (request.derr > 0.0) solu.derr = request.derr;
  sao.solu = solu;
  if (request.steps > 1) {
    deck::StepRecord step;
    step.steps = request.steps;
    sao.step = step;
  }
  for (const auto& [node, f] : request.loads) {
    deck::LoadRecord l;
    l.force = {f.x(), f.y(), f.z()};
    l.first = node;
    l.last = node;
    sao.load.push_back(l);
  }
  deck::FixRecord fix;
  fix.code = deck::FixCode::kFixed;
  for (int n : request.held_nodes) {
    if (n < 1 || n > m.node_count()) continue;
    for (int c = 1; c <= 3; ++c) fix.components.push_back({n, c});
  }
  if (!fix.components.empty()) sao.fixity.push_back(std::move(fix));
  start.velocities.setZero();
  start.time = 0.0;
  const analysis::AnalysisContext context;
  return analysis::MakeAnalysis(sao.type)->Run({m, sao, start, context});
}

model::State LiveModel::StaticStart(const StaticRequest& request) const {
  if (!request.from_live_state && model().node_count() == deck_model_->node_count() &&
      model().element_count() == deck_model_->element_count()) {
    return initial_state_;
  }
  return state_;  // the live state (also when the model grew: the deck's start no longer fits)
}

bool LiveModel::Adopt(const model::State& s, std::string* why) {
  if (s.positions.size() != state_.positions.size() ||
      s.tensions.size() != state_.tensions.size() || !s.positions.allFinite()) {
    if (why) *why = "the result does not fit the live model";
    return false;
  }
  const model::State old = state_;
  const double t = state_.time;
  state_ = s;
  state_.time = t;
  state_.velocities.setZero();
  state_.accelerations.resize(0);
  std::vector<std::string> msgs;
  if (!StartStepper(&msgs)) {
    state_ = old;
    StartStepper(&msgs);
    if (why) *why = msgs.front();
    return false;
  }
  state_.time = t;
  return true;
}

std::vector<int> LiveModel::dyn_payout_elements() const {
  std::vector<int> elements;
  for (const deck::PayoRecord& p : dyn_sao_.payo) elements.push_back(p.element);
  return elements;
}

std::vector<int> LiveModel::moved_nodes() const {
  std::vector<int> nodes;
  for (const deck::MoveRecord& mv : dyn_sao_.move) nodes.push_back(mv.node);
  return nodes;
}

std::vector<int> LiveModel::held_nodes() const {
  std::vector<int> nodes = moved_nodes();
  for (int n : options_.attached_nodes) {
    if (std::find(nodes.begin(), nodes.end(), n) == nodes.end()) nodes.push_back(n);
  }
  return nodes;
}

analysis::AnalysisOutput SolveModesRequest(const model::Model& m, const model::State& state,
                                           int modes, const std::vector<int>& held_nodes) {
  deck::Sao sao;
  sao.type = deck::SaoType::kMode;
  if (!held_nodes.empty()) {
    deck::FixRecord fix;
    fix.code = deck::FixCode::kFixed;
    for (int n : held_nodes) {
      if (n < 1 || n > m.node_count()) continue;
      for (int c = 1; c <= 3; ++c) fix.components.push_back({n, c});
    }
    if (!fix.components.empty()) sao.fixity.push_back(std::move(fix));
  }
  analysis::AnalysisContext context;
  context.label = "run_mode";
  context.mode_count = modes > 0 ? modes : 10;
  return analysis::MakeAnalysis(sao.type)->Run({m, sao, state, context});
}

analysis::AnalysisOutput RunCheckRequest(const model::Model& m, const model::State& state,
                                         const deck::Sao& sao) {
  analysis::AnalysisContext context;
  context.label = "run_check";
  return analysis::MakeAnalysis(deck::SaoType::kChek)->Run({m, sao, state, context});
}

bool ParseCheckRequests(const std::vector<std::string>& requests, deck::Sao* sao,
                        std::vector<std::string>* errors) {
  errors->clear();
  if (requests.empty()) {
    errors->push_back("no CHEK request given");
    return false;
  }
  // One deck: a title record, then request i on line i + 2.
  std::string text = "RUN_CHECK REQUESTS;\n";
  for (std::size_t i = 0; i < requests.size(); ++i) {
    if (requests[i].find_first_of("\n\r") != std::string::npos) {
      errors->push_back("requests[" + std::to_string(i) +
                        "]: one record per request (no line breaks)");
      continue;
    }
    text += requests[i] + "\n";
  }
  if (!errors->empty()) return false;
  const auto where = [&](const deck::SourcePos& pos) {
    const int i = pos.line - 2;
    return i >= 0 && i < static_cast<int>(requests.size()) ? "requests[" + std::to_string(i) + "]: "
                                                           : std::string("requests: ");
  };
  deck::Diagnostics diags("run_check");
  deck::Tokenizer tok(text, &diags);
  std::vector<deck::ListedLine> titles;
  tok.ReadTitleSet(&titles);
  deck::SaoParser parser(deck::SaoType::kChek, deck::SourcePos{1, 1}, nullptr, &diags);
  deck::RawRecord record;
  while (tok.Next(&record)) {
    const deck::Word* w = record.Find(1);
    if (w != nullptr && w->kind == deck::WordKind::kAlpha && deck::MatchSaoFlag(w->text)) {
      errors->push_back(where(record.pos) + "'" + w->text +
                        "' is an SAO flag, not a CHEK request (ANCH, BUOY, LINE, CONF, DONE)");
      record = deck::RawRecord{};
      continue;
    }
    parser.Add(std::move(record));
    record = deck::RawRecord{};
  }
  deck::Sao parsed = parser.Finish();
  for (const deck::Diagnostic& d : diags.all()) {
    if (d.severity == deck::Severity::kError) errors->push_back(where(d.pos) + d.message);
  }
  if (errors->empty() && parsed.checks.empty()) errors->push_back("no ANCH, BUOY or LINE request");
  if (!errors->empty()) return false;
  *sao = std::move(parsed);
  return true;
}

analysis::AnalysisOutput LiveModel::RunStatic(const StaticRequest& request, bool adopt) {
  analysis::AnalysisOutput r = SolveStaticRequest(model(), StaticStart(request), request);
  if (adopt && !r.summary.failed()) {
    std::string why;
    if (!Adopt(r.state, &why)) r.summary.messages.push_back(why);
  }
  return r;
}

void LiveModel::RebuildNodeForces() {
  solve::StaticContext context;
  context.user_models = model().user_models.get();
  deck::Sao dyn = dyn_sao_;
  dyn.type = deck::SaoType::kDyn;
  // The forces need no payout ends (the lengths are the state's), and after a growth the PAYO
  // records no longer fit the grown model (JPELT is not the payout element any more).
  dyn.payo.clear();
  model::SubanalysisContext resolve;
  resolve.label = "live DYN";
  model::Subanalysis sub;
  std::optional<solve::ForceModel> p;
  if (model::BuildSubanalysis(model(), dyn, state_, resolve, &sub, nullptr)) {
    p = solve::ForceModel::Create(model(), sub, context, state_, nullptr);
  }
  node_forces_ = p ? std::make_unique<solve::ForceModel>(std::move(*p)) : nullptr;
  node_forces_model_ = &model();
  node_forces_residual_.resize(3 * model().node_count());
}

Eigen::Vector3d LiveModel::ForceAtNode(int node, const std::optional<Eigen::Vector3d>& uniform_flow,
                                       const std::vector<std::pair<double, double>>& depth_factor) {
  const model::Model& m = model();
  if (node < 1 || node > m.node_count()) return Eigen::Vector3d::Zero();
  if (!node_forces_ || node_forces_model_ != &m ||
      node_forces_residual_.size() != state_.positions.size()) {
    RebuildNodeForces();
  }
  if (!node_forces_) return Eigen::Vector3d::Zero();
  for (int e = 0; e < m.element_count(); ++e) {
    node_forces_->SetUnstretchedLength(e, std::max(state_.unstretched_lengths[e], 1e-12));
    node_forces_->SetActive(e, state_.active[static_cast<std::size_t>(e)]);
  }
  if (uniform_flow) {
    const Eigen::Vector3d u = *uniform_flow;
    node_forces_->SetFlowOverride([this, u, depth_factor](const Eigen::Vector3d& x, double) {
      double f = 1.0;
      if (!depth_factor.empty()) {
        const double d = DepthOf(x);
        if (d <= depth_factor.front().first) {
          f = depth_factor.front().second;
        } else if (d >= depth_factor.back().first) {
          f = depth_factor.back().second;
        } else {
          for (std::size_t i = 1; i < depth_factor.size(); ++i) {
            if (d <= depth_factor[i].first) {
              const auto& [d0, f0] = depth_factor[i - 1];
              const auto& [d1, f1] = depth_factor[i];
              f = f0 + (f1 - f0) * (d - d0) / (d1 - d0);
              break;
            }
          }
        }
      }
      return Eigen::Vector3d(f * u);
    });
  } else {
    node_forces_->SetFlowOverride(nullptr);
  }
  node_forces_->SetKinematics(&state_.velocities, state_.time);
  solve::LoadFactors factors;
  if (!node_forces_->TimeFactors(state_.time, &factors)) return Eigen::Vector3d::Zero();
  if (!node_forces_->Residual(factors, state_.positions, &node_forces_residual_)) {
    return Eigen::Vector3d::Zero();
  }
  return node_forces_residual_.segment<3>(3 * (node - 1));
}

double LiveModel::DepthOf(const Eigen::Vector3d& p) const {
  const model::Model& m = model();
  const model::Gravity& g = m.flags.gravity;
  if (!g.active()) return 0.0;
  double surface_height = 0.0;
  if (!m.fluids.empty()) {
    // The water surface: the surface of fluid 1 (the lowest; a second fluid above it is air).
    const model::Fluid& top = m.fluids.front();
    if (top.surface_given) surface_height = -g.sign * top.surface;
  }
  return surface_height - g.Height(p);
}

}  // namespace seadyn::rosnode
