#include "seadyn/run/results.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

namespace seadyn::run {

namespace {

using Json = nlohmann::ordered_json;

/// A finite number (−0 written as 0), or null.
Json Number(double v) { return std::isfinite(v) ? Json(v == 0.0 ? 0.0 : v) : Json(nullptr); }

/// True when `j` is written on one line: a scalar, an array of scalars (but not a list of
/// several messages), or an object whose members are scalars or such arrays.
bool Flat(const Json& j) {
  if (!j.is_structured()) return true;
  if (j.is_array()) {
    if (j.size() > 1 && j.front().is_string()) return false;  // messages: one per line
    for (const auto& item : j) {
      if (item.is_structured()) return false;
    }
    return true;
  }
  for (const auto& item : j) {
    if (item.is_object() || !Flat(item)) return false;
  }
  return true;
}

/// JSON text with a line per node, element, reaction and message ("x": [0, 1, 2] on one line),
/// instead of one line per number.
void Write(const Json& j, int indent, std::string* out) {
  auto scalar = [](const Json& v) {
    return v.dump(-1, ' ', false, Json::error_handler_t::replace);
  };
  if (!j.is_structured()) {
    *out += scalar(j);
    return;
  }
  const bool object = j.is_object();
  if (j.empty()) {
    *out += object ? "{}" : "[]";
    return;
  }
  if (Flat(j)) {
    *out += object ? "{" : "[";
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!first) *out += ", ";
      first = false;
      if (object)
        *out += Json(it.key()).dump(-1, ' ', false, Json::error_handler_t::replace) + ": ";
      Write(*it, indent, out);
    }
    *out += object ? "}" : "]";
    return;
  }
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  *out += object ? "{\n" : "[\n";
  bool first = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!first) *out += ",\n";
    first = false;
    *out += pad;
    if (object) *out += Json(it.key()).dump(-1, ' ', false, Json::error_handler_t::replace) + ": ";
    Write(*it, indent + 2, out);
  }
  *out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + (object ? "}" : "]");
}

Json Vec3(const Eigen::Vector3d& v) {
  Json a = Json::array();
  for (int k = 0; k < 3; ++k) a.push_back(Number(v[k]));
  return a;
}

Json FrameJson(const model::Model& m, const Frame& f) {
  const model::State& s = f.state;
  Json frame;
  frame["time"] = Number(s.time);
  if (f.heading) {
    Json h;
    h["current"] = Number(f.heading->current);
    h["wind"] = Number(f.heading->wind);
    frame["heading"] = std::move(h);
  }
  Json nodes = Json::array();
  for (int i = 0; i < m.node_count() && 3 * i + 2 < s.positions.size(); ++i) {
    const model::NodeId id = model::NodeId::FromIndex(i);
    Json n;
    n["id"] = id.number;
    n["x"] = Vec3(s.position(id));
    n["v"] = Vec3(3 * i + 2 < s.velocities.size() ? s.velocities.segment<3>(3 * i).eval()
                                                  : Eigen::Vector3d::Zero().eval());
    // A rigid body's angle node: x is its rotation vector (radians), v its rate.
    if (m.nodes[static_cast<std::size_t>(i)].role == model::NodeRole::kBodyAngle) {
      n["angles"] = true;
    }
    // A slave: the position node of the body it is attached to.
    const model::NodeId master = m.nodes[static_cast<std::size_t>(i)].master;
    if (master.valid()) n["slave_of"] = master.number;
    nodes.push_back(std::move(n));
  }
  frame["nodes"] = std::move(nodes);
  Json elements = Json::array();
  for (int e = 0; e < m.element_count() && e < s.unstretched_lengths.size(); ++e) {
    const model::Element& el = m.elements[static_cast<std::size_t>(e)];
    Json j;
    j["id"] = el.id.number;
    j["n1"] = el.nodes[0].number;
    j["n2"] = el.nodes[1].number;
    j["tension"] = Number(e < s.tensions.size() ? s.tensions[e] : 0.0);
    j["length"] = Number(ElementLength(m, s, e));
    j["unstretched"] = Number(s.unstretched_lengths[e]);
    j["active"] =
        static_cast<std::size_t>(e) < s.active.size() && s.active[static_cast<std::size_t>(e)];
    elements.push_back(std::move(j));
  }
  frame["elements"] = std::move(elements);
  Json reactions = Json::array();
  for (const solve::Reaction& r : f.reactions) {
    Json j;
    j["id"] = r.node.number;
    j["f"] = Vec3(r.force);
    if (r.moment) j["moment"] = true;  // a rigid body's angle node: f is a moment (F·L)
    reactions.push_back(std::move(j));
  }
  frame["reactions"] = std::move(reactions);
  return frame;
}

Json ModeJson(const model::Model* m, const analysis::Mode& mode) {
  Json j;
  j["omega"] = Number(mode.omega);
  j["period"] = Number(mode.period);  // null for ω = 0 (an infinite period)
  Json shape = Json::array();
  const int nodes = m != nullptr ? m->node_count() : static_cast<int>(mode.shape.size() / 3);
  for (int i = 0; i < nodes && 3 * i + 2 < mode.shape.size(); ++i) {
    shape.push_back(Vec3(mode.shape.segment<3>(3 * i)));
  }
  j["shape"] = std::move(shape);
  j["number"] = mode.number;
  j["frequency"] = Number(mode.frequency);
  j["eigenvalue"] = Number(mode.eigenvalue);
  j["modal_mass"] = Number(mode.modal_mass);
  return j;
}

Json CheckJson(const analysis::ComponentCheck& c) {
  Json j;
  j["kind"] = std::string(analysis::KindKeyword(c.kind));
  j["id"] = c.id;
  j["demand"] = Number(c.demand);
  j["capacity"] = Number(c.capacity);
  j["safety_factor"] = Number(c.safety_factor);
  j["adequate"] = c.adequate;
  j["component"] = c.component;
  j["code"] = c.code;
  if (c.component_id != 0.0) j["component_id"] = Number(c.component_id);
  j["from_inventory"] = c.from_inventory;
  if (c.bottom) j["bottom_factor"] = Number(c.bottom_factor);
  if (!c.bottom_factor_source.empty()) j["bottom_factor_source"] = c.bottom_factor_source;
  j["lines"] = c.lines;
  j["ratio"] = c.ratio ? Number(*c.ratio) : Json(nullptr);
  if (c.skipped) j["skipped"] = true;
  if (!c.message.empty()) j["message"] = c.message;
  return j;
}

Json AnalysisJson(const model::Model* m, const AnalysisResult& a) {
  if (a.model) m = a.model.get();  // the grown model of a DYN with payout (and later SAOs)
  Json j;
  j["type"] = std::string(deck::Keyword(a.type));
  if (a.method) j["method"] = std::string(deck::Keyword(*a.method));
  j["status"] = std::string(solve::ToString(a.status));
  j["messages"] = a.messages;
  j["iterations"] = a.iterations;
  if (!a.heading_iterations.empty()) j["heading_iterations"] = a.heading_iterations;
  j["residual"] = Number(a.residual);
  j["line"] = a.pos.line;
  if (a.restarted) j["restarted"] = true;
  if (a.skipped) j["skipped"] = true;
  const analysis::TimeDomainDetail* td = a.time_domain();
  if (td != nullptr && !td->integrator.empty()) {
    j["integrator"] = td->integrator;
    j["steps"] = td->steps;
    j["min_dt"] = Number(td->min_dt);
    j["max_dt"] = Number(td->max_dt);
  }
  if (a.model) {
    j["nodes"] = a.model->node_count();
    j["elements"] = a.model->element_count();
  }
  const analysis::ModeDetail* md = a.mode();
  if (md != nullptr && !md->file.empty()) j["mode_file"] = md->file;
  if (a.saved_file > 0) {
    Json saved;
    saved["file"] = a.saved_file;
    saved["records"] = a.saved_records;
    j["saved"] = std::move(saved);
  }
  Json frames = Json::array();
  if (m != nullptr) {
    for (const Frame& f : a.frames) frames.push_back(FrameJson(*m, f));
  }
  j["frames"] = std::move(frames);
  if (a.type == deck::SaoType::kMode && !a.failed()) {
    Json modes = Json::array();
    if (md != nullptr) {
      for (const analysis::Mode& mode : md->modes) modes.push_back(ModeJson(m, mode));
    }
    j["modes"] = std::move(modes);
  }
  if (a.type == deck::SaoType::kChek && !a.failed()) {
    Json checks = Json::array();
    if (const analysis::CheckDetail* cd = a.check()) {
      for (const analysis::ComponentCheck& c : cd->checks) checks.push_back(CheckJson(c));
    }
    j["checks"] = std::move(checks);
  }
  return j;
}

void AppendCsvNumber(double v, std::string* out) {
  out->push_back(',');
  *out += FormatNumber(v);
}

}  // namespace

std::string FormatNumber(double v) {
  if (!std::isfinite(v)) return "";
  if (v == 0.0) v = 0.0;  // -0 as 0
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

double ElementLength(const model::Model& model, const model::State& state, int element_index) {
  const model::Element& e = model.elements[static_cast<std::size_t>(element_index)];
  return (state.position(e.nodes[1]) - state.position(e.nodes[0])).norm();
}

double ElementStrain(const model::Model& model, const model::State& state, int element_index) {
  const double l0 = state.unstretched_lengths[element_index];
  if (l0 == 0.0) return 0.0;
  return (ElementLength(model, state, element_index) - l0) / l0;
}

std::string ResultsJson(const RunResult& result) {
  Json root;
  root["title"] = result.title;
  Json problems = Json::array();
  for (const ProblemResult& p : result.problems) {
    Json j;
    j["title"] = p.title;
    j["nodes"] = p.model ? p.model->node_count() : 0;
    j["elements"] = p.model ? p.model->element_count() : 0;
    // The direction gravity acts (zero without gravity): `seadyn plot` draws up at the top.
    if (p.model) j["gravity"] = Vec3(p.model->flags.gravity.direction());
    if (p.restart) j["restart"] = p.restart_from;
    if (!p.messages.empty()) j["messages"] = p.messages;
    Json analyses = Json::array();
    for (const AnalysisResult& a : p.analyses) analyses.push_back(AnalysisJson(p.model.get(), a));
    j["analyses"] = std::move(analyses);
    problems.push_back(std::move(j));
  }
  root["problems"] = std::move(problems);
  // Strings from the deck may hold any bytes: invalid UTF-8 is replaced rather than thrown on.
  std::string out;
  Write(root, 0, &out);
  return out + "\n";
}

std::vector<CsvFile> CsvTables(const RunResult& result) {
  std::vector<CsvFile> files;
  for (std::size_t pi = 0; pi < result.problems.size(); ++pi) {
    const ProblemResult& p = result.problems[pi];
    if (!p.model) continue;
    for (std::size_t ai = 0; ai < p.analyses.size(); ++ai) {
      const AnalysisResult& a = p.analyses[ai];
      if (a.frames.empty()) continue;
      const model::Model& m = a.model ? *a.model : *p.model;
      const std::string dir = "problem" + std::to_string(pi + 1) + "/analysis" +
                              std::to_string(ai + 1) + "_" + std::string(deck::Keyword(a.type)) +
                              "/";
      std::string nodes = "frame,time,node,x,y,z,vx,vy,vz,dx,dy,dz\n";
      std::string elements = "frame,time,element,n1,n2,tension,strain,length,unstretched,active\n";
      std::string reactions = "frame,time,node,fx,fy,fz\n";
      for (std::size_t fi = 0; fi < a.frames.size(); ++fi) {
        const model::State& s = a.frames[fi].state;
        const std::string head = std::to_string(fi + 1) + "," + FormatNumber(s.time);
        for (int i = 0; i < m.node_count() && 3 * i + 2 < s.positions.size(); ++i) {
          nodes += head + "," + std::to_string(i + 1);
          for (int k = 0; k < 3; ++k) AppendCsvNumber(s.positions[3 * i + k], &nodes);
          for (int k = 0; k < 3; ++k) {
            AppendCsvNumber(3 * i + k < s.velocities.size() ? s.velocities[3 * i + k] : 0.0,
                            &nodes);
          }
          for (int k = 0; k < 3; ++k) {
            const bool have = 3 * i + k < a.start.positions.size();
            AppendCsvNumber(have ? s.positions[3 * i + k] - a.start.positions[3 * i + k] : 0.0,
                            &nodes);
          }
          nodes += "\n";
        }
        for (int e = 0; e < m.element_count() && e < s.unstretched_lengths.size(); ++e) {
          const model::Element& el = m.elements[static_cast<std::size_t>(e)];
          elements += head + "," + std::to_string(el.id.number) + "," +
                      std::to_string(el.nodes[0].number) + "," + std::to_string(el.nodes[1].number);
          AppendCsvNumber(e < s.tensions.size() ? s.tensions[e] : 0.0, &elements);
          AppendCsvNumber(ElementStrain(m, s, e), &elements);
          AppendCsvNumber(ElementLength(m, s, e), &elements);
          AppendCsvNumber(s.unstretched_lengths[e], &elements);
          const bool active = static_cast<std::size_t>(e) < s.active.size() &&
                              s.active[static_cast<std::size_t>(e)];
          elements += active ? ",1\n" : ",0\n";
        }
        for (const solve::Reaction& r : a.frames[fi].reactions) {
          reactions += head + "," + std::to_string(r.node.number);
          for (int k = 0; k < 3; ++k) AppendCsvNumber(r.force[k], &reactions);
          reactions += "\n";
        }
      }
      files.push_back({dir + "nodes.csv", std::move(nodes)});
      files.push_back({dir + "elements.csv", std::move(elements)});
      files.push_back({dir + "reactions.csv", std::move(reactions)});
    }
  }
  return files;
}

bool WriteTextFile(const std::string& path, const std::string& text, std::string* why) {
  std::error_code ec;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec) {
    *why = "cannot create directory '" + parent.string() + "': " + ec.message();
    return false;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    *why = "cannot write '" + path + "'";
    return false;
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) {
    *why = "cannot write '" + path + "'";
    return false;
  }
  return true;
}

}  // namespace seadyn::run
