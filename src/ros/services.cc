#include "seadyn/ros/services.h"

#include <cmath>
#include <utility>

#include "seadyn/analysis/check.h"
#include "seadyn/analysis/mode.h"
#include "seadyn/ros/msg_conversion.h"
#include "seadyn/run/check.h"

namespace seadyn::rosnode {
namespace {

double FiniteOrZero(double v) { return std::isfinite(v) ? v : 0.0; }

bool FailRunStatic(const std::string& message, seadyn::RunStatic::Response* res) {
  res->success = false;
  res->status = "failed";
  res->message = message;
  return false;
}

/// Each node's deck position in the world frame (m).
std::vector<geometry_msgs::Point> WorldPositions(const model::Model& m, const model::State& s,
                                                 const FrameMap& frames) {
  std::vector<geometry_msgs::Point> out;
  for (int i = 0; i < m.node_count(); ++i) {
    out.push_back(ToPoint(frames.PointToWorld(s.position(model::NodeId::FromIndex(i)))));
  }
  return out;
}

/// The drawn amplitude (deck length units) when the request gives none: a fraction of the
/// state's extent (the diagonal of its bounding box).
double DefaultAmplitude(const model::Model& m, const model::State& s) {
  const int nn = m.node_count();
  if (nn == 0) return 0.0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;  // an empty box
  for (int i = 0; i < nn; ++i) {
    lo = lo.cwiseMin(s.position(model::NodeId::FromIndex(i)));
    hi = hi.cwiseMax(s.position(model::NodeId::FromIndex(i)));
  }
  return kDefaultModeAmplitude * (hi - lo).norm();
}

/// Fills the frequencies, modal masses and shapes (world axes) of `modes` into `res`, and the
/// shapes to draw.
void FillModes(const std::vector<analysis::Mode>& modes, int node_count, const FrameMap& f,
               seadyn::RunMode::Response* res, std::vector<ModeShapeToDraw>* draw) {
  const double mass_to_si = f.units().force / f.units().length;  // F T²/L → kg
  for (const analysis::Mode& mode : modes) {
    res->omega.push_back(FiniteOrZero(mode.omega));
    res->frequencies.push_back(FiniteOrZero(mode.frequency));
    res->periods.push_back(FiniteOrZero(mode.period));
    res->modal_masses.push_back(FiniteOrZero(mode.modal_mass * mass_to_si));
    for (int i = 0; i < node_count; ++i) {
      // Shapes are normalised (largest component 1): rotated to the world axes, not scaled.
      const Eigen::Vector3d v = f.rotation() * mode.shape.segment<3>(3 * i);
      geometry_msgs::Vector3 g;
      g.x = FiniteOrZero(v.x());
      g.y = FiniteOrZero(v.y());
      g.z = FiniteOrZero(v.z());
      res->shapes.push_back(g);
    }
    draw->push_back({mode.shape, FiniteOrZero(mode.frequency)});
  }
}

}  // namespace

std::string Join(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) AppendMessage(&out, p);
  return out;
}

void AppendMessage(std::string* message, const std::string& part) {
  *message += (message->empty() ? "" : "; ") + part;
}

std::optional<LiveModel> StartLiveModel(const NodeOptions& options, const std::string& text,
                                        const std::string& name, StartupReport* report) {
  LiveOptions lo;
  lo.deck_text = text;
  lo.deck_name = name;
  lo.solver = options.solver;
  lo.apply_init = options.apply_init;
  lo.dt = options.dt;
  for (const AttachmentSpec& a : options.attachments) lo.attached_nodes.push_back(a.node);
  std::optional<LiveModel> m = LiveModel::Create(lo, report);
  if (!m) return m;
  for (const AttachmentSpec& a : options.attachments) {
    if (a.node > m->model().node_count()) {
      report->errors.push_back({"~attachments: node " + std::to_string(a.node) +
                                    " is not in the deck (" +
                                    std::to_string(m->model().node_count()) + " nodes)",
                                0, 0});
      return std::nullopt;
    }
  }
  return m;
}

bool ReadLoadDeck(const seadyn::LoadDeck::Request& req, std::string* text, std::string* name,
                  seadyn::LoadDeck::Response* res) {
  *text = req.text;
  *name = "<load_deck text>";
  if (req.path.empty()) return true;
  *name = req.path;
  std::string why;
  if (run::ReadFile(req.path, text, &why)) return true;
  res->success = false;
  res->message = why;
  res->errors.push_back(req.path + ": error: " + why);
  res->lines.push_back(0);
  res->columns.push_back(0);
  return false;
}

void FailLoadDeck(const StartupReport& report, seadyn::LoadDeck::Response* res) {
  res->success = false;
  for (const DeckError& e : report.errors) {
    res->errors.push_back(e.text);
    res->lines.push_back(e.line);
    res->columns.push_back(e.column);
  }
  res->message = res->errors.empty() ? "the deck could not be started" : res->errors.front();
  res->message += " (the old model keeps running)";
}

bool ParseRunStatic(const seadyn::RunStatic::Request& req, StaticRequest* request,
                    seadyn::RunStatic::Response* res) {
  StaticRequest& r = *request;
  if (req.analysis == "DEAD") {
    r.type = deck::SaoType::kDead;
  } else if (req.analysis.empty() || req.analysis == "LIVE") {
    r.type = deck::SaoType::kLive;
  } else {
    return FailRunStatic("analysis must be DEAD or LIVE, got '" + req.analysis + "'", res);
  }
  if (!req.method.empty()) {
    r.method = ParseSolutionMethod(req.method);
    if (!r.method) {
      return FailRunStatic("method must be MNR, RFB, SLI, VRR or VRS, got '" + req.method + "'",
                           res);
    }
  }
  r.rerr = req.rerr;
  r.derr = req.derr;
  r.steps = req.steps;
  r.from_live_state = req.from_live_state;
  if (req.load_nodes.size() != req.load_forces.size()) {
    return FailRunStatic("load_nodes and load_forces must have the same length", res);
  }
  return true;
}

bool AddRunStaticLoads(const seadyn::RunStatic::Request& req, const FrameMap& frames,
                       StaticRequest* request, seadyn::RunStatic::Response* res) {
  for (std::size_t i = 0; i < req.load_nodes.size(); ++i) {
    const Eigen::Vector3d fw = ToEigen(req.load_forces[i]);
    if (!fw.allFinite()) return FailRunStatic("load_forces has a non-finite value", res);
    request->loads.emplace_back(req.load_nodes[i], frames.ForceToDeck(fw));
  }
  return true;
}

analysis::AnalysisOutput SolveRunStatic(const ModelSnapshot& snapshot, const StaticRequest& request,
                                        seadyn::RunStatic::Response* res) {
  const model::Model& m = *snapshot.model;
  const FrameMap& f = snapshot.frames;
  analysis::AnalysisOutput result = SolveStaticRequest(m, snapshot.state, request);
  res->success = !result.summary.failed();
  res->status = std::string(solve::ToString(result.summary.status));
  for (const std::string& s : result.summary.messages) AppendMessage(&res->message, s);
  res->iterations = result.summary.iterations;
  res->residual = result.summary.residual;
  const model::State& s = result.state;
  for (int i = 0; i < m.node_count(); ++i) res->node_ids.push_back(i + 1);
  res->positions = WorldPositions(m, s, f);
  for (int e = 0; e < m.element_count(); ++e) {
    res->element_ids.push_back(e + 1);
    res->tensions.push_back(f.ForceToSi(s.tensions[e]));
  }
  return result;
}

bool CheckRunMode(const seadyn::RunMode::Request& req, seadyn::RunMode::Response* res) {
  res->success = false;
  if (req.modes < 0) {
    res->message = "modes must be >= 0 (0 = 10), got " + std::to_string(req.modes);
    return false;
  }
  if (!std::isfinite(req.amplitude) || req.amplitude < 0.0) {
    res->message = "amplitude must be a finite number >= 0 (m; 0 = 10 % of the cable's extent)";
    return false;
  }
  return true;
}

bool SolveRunMode(const ModelSnapshot& snapshot, const std::vector<int>& held_nodes,
                  const MarkerOptions& markers, const std::string& world_frame,
                  const seadyn::RunMode::Request& req, seadyn::RunMode::Response* res,
                  visualization_msgs::MarkerArray* shapes) {
  const model::Model& m = *snapshot.model;
  const FrameMap& f = snapshot.frames;
  model::State state = snapshot.state;
  std::vector<std::string> notes;
  if (req.fresh_equilibrium) {
    StaticRequest sr;
    sr.type = deck::SaoType::kLive;
    sr.from_live_state = true;
    sr.held_nodes = held_nodes;
    analysis::AnalysisOutput r = SolveStaticRequest(m, state, sr);
    if (r.summary.failed()) {
      res->message = "the fresh equilibrium failed: " + Join(r.summary.messages);
      return false;
    }
    notes.push_back("about a fresh LIVE equilibrium (" + std::to_string(r.summary.iterations) +
                    " iterations)");
    state = std::move(r.state);
  }
  const analysis::AnalysisOutput r = SolveModesRequest(m, state, req.modes, held_nodes);
  for (const std::string& s : r.summary.messages) notes.push_back(s);
  res->message = Join(notes);
  const analysis::ModeDetail* modes = std::get_if<analysis::ModeDetail>(&r.detail);
  if (r.summary.failed() || modes == nullptr) return false;
  std::vector<ModeShapeToDraw> draw;
  FillModes(modes->modes, m.node_count(), f, res, &draw);
  res->node_count = m.node_count();
  res->free_components = modes->free_count;
  res->dense = modes->dense;
  res->positions = WorldPositions(m, state, f);
  res->report = modes->report;
  res->success = true;
  // The shapes for rviz: amplitude in deck units.
  double amplitude = f.LengthToDeck(req.amplitude);
  if (!(amplitude > 0.0)) amplitude = DefaultAmplitude(m, state);
  if (BuildModeMarkers(m, state, f, world_frame, markers, draw, amplitude, shapes)) return true;
  AppendMessage(&res->message, "the shapes could not be drawn (a non-finite value)");
  return false;
}

bool ParseRunCheck(const seadyn::RunCheck::Request& req, deck::Sao* sao,
                   seadyn::RunCheck::Response* res) {
  res->success = false;
  if (req.requests.empty()) return true;
  std::vector<std::string> errors;
  if (ParseCheckRequests(req.requests, sao, &errors)) return true;
  res->message = Join(errors);
  return false;
}

bool SolveRunCheck(const ModelSnapshot& snapshot, const deck::Sao& sao,
                   seadyn::RunCheck::Response* res) {
  const FrameMap& f = snapshot.frames;
  const analysis::AnalysisOutput r = RunCheckRequest(*snapshot.model, snapshot.state, sao);
  res->message = Join(r.summary.messages);
  const analysis::CheckDetail* checks = std::get_if<analysis::CheckDetail>(&r.detail);
  if (r.summary.failed() || checks == nullptr) return false;
  for (const analysis::ComponentCheck& c : checks->checks) {
    res->kinds.emplace_back(analysis::KindKeyword(c.kind));
    res->ids.push_back(c.id);
    res->components.push_back(c.component);
    res->lines.push_back(c.lines);
    res->demands.push_back(f.ForceToSi(c.demand));
    res->capacities.push_back(f.ForceToSi(c.capacity));
    res->safety_factors.push_back(c.safety_factor);
    res->achieved.push_back(c.ratio && std::isfinite(*c.ratio) ? *c.ratio : 0.0);
    res->adequate.push_back(c.adequate);
    res->skipped.push_back(c.skipped);
    res->notes.push_back(c.message);
  }
  res->report = checks->table;
  res->success = true;
  return true;
}

}  // namespace seadyn::rosnode
