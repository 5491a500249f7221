#include "seadyn/run/echo.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "seadyn/common/format.h"
#include "seadyn/deck/word_names.h"

namespace seadyn::run {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string Pad(std::string s, std::size_t width) {
  if (s.size() < width) s.insert(0, width - s.size(), ' ');
  return s;
}

std::string PadRight(std::string s, std::size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}

/// "NAME=value" for every written word of `raw`.
std::string NamedWords(std::string_view keyword, const deck::RawRecord& raw) {
  std::string out;
  for (const deck::Word& w : raw.words) {
    out += "  " + deck::WordName(keyword, w.position) + "=";
    if (w.empty()) {
      out += "0";
    } else if (w.kind == deck::WordKind::kString) {
      out += "'" + w.text + "'";
    } else {
      out += w.text;
    }
  }
  return out;
}

std::string RecordLine(std::string_view keyword, int ordinal, const deck::RawRecord& raw) {
  std::string head = std::string(keyword);
  if (ordinal > 0) head += " record " + std::to_string(ordinal);
  return "  " + PadRight(head, 16) + " line " + Pad(std::to_string(raw.pos.line), 4) + ":" +
         NamedWords(keyword, raw) + "\n";
}

struct SaoLine {
  const deck::RawRecord* raw;
  std::string keyword;
};

std::string Upper4(const deck::RawRecord& raw) {
  const deck::Word* w = raw.Find(1);
  if (w == nullptr) return "?";
  std::string k = w->text.substr(0, std::min<std::size_t>(4, w->text.size()));
  for (char& c : k) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return k == "FIX," ? "FIX" : k;
}

template <typename T>
void Collect(const std::optional<T>& r, std::vector<SaoLine>* out) {
  if (r) out->push_back({&r->raw, Upper4(r->raw)});
}
template <typename T>
void Collect(const std::vector<T>& v, std::vector<SaoLine>* out) {
  for (const T& r : v) out->push_back({&r.raw, Upper4(r.raw)});
}

std::string EchoSao(const deck::Sao& sao, int number) {
  std::string out = "\n SUBANALYSIS " + std::to_string(number) + ": " +
                    std::string(deck::Keyword(sao.type)) + " (line " +
                    std::to_string(sao.pos.line) + ")";
  if (sao.type != deck::SaoType::kMode && sao.type != deck::SaoType::kChek) {
    out += ", solution method " + std::string(deck::Keyword(sao.method));
  }
  if (sao.keep) out += ", KEEP: starts from the preceding subanalysis's data";
  out += "\n";
  std::vector<SaoLine> lines;
  Collect(sao.curr, &lines);
  Collect(sao.fixity, &lines);
  Collect(sao.impa, &lines);
  Collect(sao.init, &lines);
  Collect(sao.load, &lines);
  Collect(sao.lvar, &lines);
  Collect(sao.move, &lines);
  Collect(sao.outp, &lines);
  Collect(sao.payo, &lines);
  Collect(sao.save, &lines);
  Collect(sao.sbuo, &lines);
  Collect(sao.solu, &lines);
  Collect(sao.step, &lines);
  Collect(sao.surf, &lines);
  Collect(sao.time, &lines);
  Collect(sao.wind, &lines);
  Collect(sao.msol, &lines);
  Collect(sao.fsol, &lines);
  Collect(sao.spec, &lines);
  Collect(sao.exte, &lines);
  Collect(sao.resu, &lines);
  Collect(sao.conf, &lines);
  for (const deck::Heading& h : sao.headings) {
    lines.push_back({&h.raw, "HEAD"});
    for (const deck::RandRecord& r : h.random) {
      lines.push_back({&r.raw, "RAND"});
      for (const deck::RandomRequest& q : r.requests) lines.push_back({&q.raw, "RAND-LINE"});
    }
    for (const deck::ReguRecord& r : h.regular) {
      lines.push_back({&r.raw, "REGU"});
      for (const deck::RegularRequest& q : r.requests) lines.push_back({&q.raw, "REGU-LINE"});
    }
  }
  for (const deck::CheckRequest& c : sao.checks) lines.push_back({&c.raw, "CHEK-LINE"});
  std::stable_sort(lines.begin(), lines.end(), [](const SaoLine& a, const SaoLine& b) {
    return std::make_pair(a.raw->pos.line, a.raw->pos.column) <
           std::make_pair(b.raw->pos.line, b.raw->pos.column);
  });
  for (const SaoLine& l : lines) {
    // KEEP copies records of the preceding SAO: they keep their original lines.
    out += RecordLine(l.keyword, 0, *l.raw);
  }
  return out;
}

char ConstraintChar(model::Constraint c) {
  switch (c) {
    case model::Constraint::kFree:
      return '0';
    case model::Constraint::kFixed:
      return '1';
    case model::Constraint::kPayoutReserved:
      return '2';
    case model::Constraint::kFixedNoRelease:
      return '3';
    case model::Constraint::kSlave:
      return 'S';
  }
  return '?';
}

std::string NodeOrigin(const deck::ProblemDefinition& def, const model::Node& n) {
  const deck::RecordRef& ref = n.source.record;
  std::string rec;
  int line = 0;
  if (ref.set == deck::DataSet::kNode && ref.index < static_cast<int>(def.node.size())) {
    rec = "NODE record " + std::to_string(def.node[ref.index].ordinal);
    line = def.node[ref.index].raw.pos.line;
  } else if (ref.set == deck::DataSet::kLine && ref.index < static_cast<int>(def.line.size())) {
    rec = "LINE record " + std::to_string(def.line[ref.index].ordinal);
    line = def.line[ref.index].raw.pos.line;
  }
  std::string how;
  switch (n.source.origin) {
    case model::NodeOrigin::kNodeRecord:
      how = "";
      break;
    case model::NodeOrigin::kNodeGeneration:
      how = "generated by ";
      break;
    case model::NodeOrigin::kLineGeneration:
      how = "generated by ";
      break;
  }
  return how + rec + " (line " + std::to_string(line) + ")";
}

std::string DescribeLaw(const physics::MaterialLaw& law) {
  if (law.kind() == physics::MaterialLaw::Kind::kPowerLaw) {
    return "T = " + common::FormatG(law.a()) + " * strain^" + common::FormatG(law.b());
  }
  std::string out = "table of " + std::to_string(law.point_count()) + " points:";
  for (int k = 0; k < law.point_count(); ++k) {
    out += " (" + common::FormatG(law.point(k).tension) + ", " +
           common::FormatG(law.point(k).strain) + ")";
  }
  return out;
}

void EchoGravity(const model::Gravity& g, std::string* out) {
  *out += "\n GRAVITY: ";
  if (g.active()) {
    *out += std::string(g.sign > 0 ? "+" : "-") + "XYZ"[g.axis] + " direction, " +
            common::FormatG(g.acceleration) + " (L/T^2)\n";
  } else {
    *out += "none (IDIR = 0)\n";
  }
}

void EchoNodes(const deck::ProblemDefinition& def, const model::Model& m, std::string* out) {
  *out += "\n NODES (" + std::to_string(m.node_count()) + ", of which " +
          std::to_string(m.slave_count) + " slaves)\n";
  *out += "     NODE            X            Y            Z  FIX  ORIGIN\n";
  for (const model::Node& n : m.nodes) {
    *out += Pad(std::to_string(n.id.number), 9);
    for (int k = 0; k < 3; ++k) *out += Pad(Fmt("%.6g", n.position[k]), 13);
    *out += "  ";
    for (model::Constraint c : n.constraints) *out += ConstraintChar(c);
    *out += "  " + NodeOrigin(def, n);
    if (n.role == model::NodeRole::kSlave)
      *out += ", slave of node " + std::to_string(n.master.number);
    if (n.role == model::NodeRole::kBodyAngle) *out += ", angles (radians)";
    *out += "\n";
  }
}

/// The SLOPE(deg) and TRANSIT(T) columns of an element ("-" where they do not apply).
std::string ElementSlopeAndTransit(const model::Model& m, const model::State& s,
                                   const model::Element& e) {
  const model::Gravity& g = m.flags.gravity;
  const int i = e.id.index();
  const model::Material& mat = m.material_of(e);
  const Eigen::Vector3d d = m.node(e.nodes[1]).position - m.node(e.nodes[0]).position;
  const double len = d.norm();
  std::string slope = "-";
  std::string transit = "-";
  if (len > 0 && g.active()) {
    const double rise = d.dot(g.up());
    slope = Fmt("%.3f", std::asin(std::clamp(rise / len, -1.0, 1.0)) * 180.0 / kPi);
    const double l0 = s.unstretched_lengths[i];
    const double strain = l0 > 0 ? (len - l0) / l0 : 0.0;
    // EA at the initial strain; for a slack or unstrained element, at the onset of tension.
    const double ea = mat.law.Stiffness(strain > 0 ? strain : 1e-12);
    double gamma_ref = 0.0;
    if (!m.fluids.empty() && mat.fluid_index < static_cast<int>(m.fluids.size())) {
      gamma_ref = m.fluids[mat.fluid_index].specific_weight;
    }
    const double mass =
        (mat.weight + gamma_ref * kPi * mat.diameter * mat.diameter / 4.0) / g.acceleration;
    if (ea > 0 && mass > 0) transit = common::FormatG(len / std::sqrt(ea / mass));
  }
  return Pad(slope, 13) + Pad(transit, 12);
}

void EchoElements(const deck::ProblemDefinition& def, const model::Model& m, const model::State& s,
                  std::string* out) {
  const bool slopes = m.flags.echo == model::InputEcho::kEchoWithSlopes;
  *out += "\n ELEMENTS (" + std::to_string(m.element_count()) +
          "; initial state ISIGO = " + std::to_string(static_cast<int>(m.initial_state)) + ")\n";
  *out += "     ELEM  NODE1  NODE2   MAT  KOMP       LENGTH  UNSTRETCHED      TENSION";
  if (slopes) *out += "   SLOPE(deg)  TRANSIT(T)";
  *out += "  ORIGIN\n";
  for (const model::Element& e : m.elements) {
    const int i = e.id.index();
    const model::Material& mat = m.material_of(e);
    *out += Pad(std::to_string(e.id.number), 9) + Pad(std::to_string(e.nodes[0].number), 7) +
            Pad(std::to_string(e.nodes[1].number), 7) + Pad(std::to_string(mat.number), 6) +
            Pad(std::to_string(static_cast<int>(e.kind)), 6) +
            Pad(common::FormatG(e.initial_length), 13) +
            Pad(common::FormatG(s.unstretched_lengths[i]), 13) +
            Pad(common::FormatG(s.tensions[i]), 13);
    if (slopes) *out += ElementSlopeAndTransit(m, s, e);
    *out += "  " + std::string(e.source.generated ? "generated after " : "") + "ELEM record " +
            std::to_string(def.elem[e.source.record_index].ordinal) + "\n";
  }
}

void EchoMaterialsAndFluids(const model::Model& m, std::string* out) {
  if (!m.materials.empty()) {
    *out +=
        "\n MATERIALS\n      MAT  IDRG         DIAM           G3  MED   CAMC       TENULT  LAW\n";
    for (const model::Material& mat : m.materials) {
      *out += Pad(std::to_string(mat.number), 9) + Pad(std::to_string(mat.drag_code), 6) +
              Pad(common::FormatG(mat.diameter), 13) + Pad(common::FormatG(mat.weight), 13) +
              Pad(std::to_string(mat.fluid_index + 1), 5) +
              Pad(common::FormatG(mat.added_mass_coefficient), 7) +
              Pad(common::FormatG(mat.ultimate_tension), 13) + "  " + DescribeLaw(mat.law) + "\n";
    }
  }
  if (!m.fluids.empty()) {
    *out += "\n FLUIDS\n    FLUID      SURFACE    VISCOSITY  SPEC.WEIGHT\n";
    for (std::size_t i = 0; i < m.fluids.size(); ++i) {
      const model::Fluid& f = m.fluids[i];
      *out += Pad(std::to_string(i + 1), 9) +
              Pad(f.surface_given ? common::FormatG(f.surface) : "-", 13) +
              Pad(common::FormatG(f.viscosity), 13) + Pad(common::FormatG(f.specific_weight), 13) +
              "\n";
    }
  }
}

void EchoBodies(const model::Model& m, std::string* out) {
  if (m.bodies.empty()) return;
  *out += "\n BODIES\n     BODY  IDRB          ADM          DBU         BLEN   BAMC  MEDMB\n";
  for (const model::Body& b : m.bodies) {
    *out += Pad(std::to_string(b.number), 9) + Pad(std::to_string(b.drag_code), 6) +
            Pad(common::FormatG(b.buoyancy), 13) + Pad(common::FormatG(b.diameter), 13) +
            Pad(common::FormatG(b.length), 13) + Pad(common::FormatG(b.added_mass_coefficient), 7) +
            Pad(std::to_string(b.fluid_index + 1), 7) + "\n";
  }
  *out += "\n BODY LOCATIONS\n";
  for (const model::BodyLocation& l : m.body_locations) {
    *out += "     body " + std::to_string(m.bodies[l.body_index].number) + " at node " +
            std::to_string(l.node.number) + (l.mooring_buoy ? " (mooring buoy)" : "") + "\n";
  }
}

void EchoLimits(const model::Model& m, std::string* out) {
  if (m.limits.empty()) return;
  *out += "\n LIMIT SETS\n    LIMIT       CORDLM        TOLIM       RELFAC  JANCR\n";
  for (const model::LimitSet& l : m.limits) {
    *out += Pad(std::to_string(l.number), 9) + Pad(common::FormatG(l.coordinate), 13) +
            Pad(common::FormatG(l.tolerance), 13) + Pad(common::FormatG(l.release_factor), 13) +
            Pad(std::to_string(static_cast<int>(l.kind)), 7) + "\n";
    if (l.elastic()) {  // our extension, LIMI words 6 to 9
      *out += "         elastic seabed: KBOT " + common::FormatG(l.seabed_stiffness) + ", CBOT " +
              common::FormatG(l.seabed_damping) + ", FRIC " + common::FormatG(l.friction) +
              ", VFRIC " + common::FormatG(l.friction_velocity) + "\n";
    }
  }
  *out += "\n LIMIT LOCATIONS\n";
  for (const model::LimitLocation& l : m.limit_locations) {
    const char* src = l.source == model::LimitSource::kLloc   ? "LLOC"
                      : l.source == model::LimitSource::kBloc ? "BLOC"
                                                              : "LINE LIMCAT";
    *out += "     node " + std::to_string(l.node.number) + ": limit set " +
            std::to_string(m.limits[l.limit_index].number) + " (" + src + ")\n";
  }
}

void EchoFlowsAndTimeFunctions(const model::Model& m, std::string* out) {
  if (!m.flows.empty()) {
    *out += "\n FLOW FIELDS\n";
    for (const model::FlowField& f : m.flows) {
      *out += "     field " + std::to_string(f.number) + ": code " + std::to_string(f.code) +
              (f.code == 1  ? " (uniform)"
               : f.code < 0 ? " (user)"
                            : "") +
              ", velocity " + common::FormatG(f.parameters[0]) + " " +
              common::FormatG(f.parameters[1]) + " " + common::FormatG(f.parameters[2]) + "\n";
    }
  }
  if (!m.time_functions.empty()) {
    *out += "\n TIME FUNCTIONS\n";
    for (const model::TimeFunction& f : m.time_functions) {
      *out += "     function " + std::to_string(f.number) + ": code " + std::to_string(f.code) +
              ", parameters";
      int last = 0;
      for (int k = 0; k < 20; ++k) {
        if (f.parameters[k] != 0.0) last = k + 1;
      }
      for (int k = 0; k < std::max(last, 1); ++k) *out += " " + common::FormatG(f.parameters[k]);
      *out += "\n";
      if (f.tape != nullptr) {
        const physics::TapeRecord& t = *f.tape;
        *out += "       tape file " + t.file + ": " + std::to_string(t.tapes) +
                (t.tapes == 1 ? " tape, " : " tapes, ") + std::to_string(t.times.size()) +
                " samples, tape time " + common::FormatG(t.times.front()) + " to " +
                common::FormatG(t.times.back()) + "\n";
      }
    }
  }
}

std::string EchoModel(const deck::ProblemDefinition& def, const model::BuildResult& built) {
  const model::Model& m = built.model;
  std::string out;
  EchoGravity(m.flags.gravity, &out);
  EchoNodes(def, m, &out);
  EchoElements(def, m, built.state, &out);
  EchoMaterialsAndFluids(m, &out);
  EchoBodies(m, &out);
  EchoLimits(m, &out);
  EchoFlowsAndTimeFunctions(m, &out);
  return out;
}

void EchoDefinition(const deck::ProblemDefinition& def, std::string* out) {
  *out += RecordLine("PROB", 0, def.prob.raw);
  for (const deck::RecordRef& ref : def.order) {
    const std::string_view key = deck::Keyword(ref.set);
    auto line = [&](const auto& v) {
      *out += RecordLine(key, v[ref.index].ordinal, v[ref.index].raw);
    };
    switch (ref.set) {
      case deck::DataSet::kBloc:
        line(def.bloc);
        break;
      case deck::DataSet::kBody:
        line(def.body);
        break;
      case deck::DataSet::kElem:
        line(def.elem);
        break;
      case deck::DataSet::kFlow:
        line(def.flow);
        break;
      case deck::DataSet::kFlui:
        line(def.flui);
        break;
      case deck::DataSet::kInve:
        line(def.inve);
        break;
      case deck::DataSet::kLimi:
        line(def.limi);
        break;
      case deck::DataSet::kLine:
        line(def.line);
        break;
      case deck::DataSet::kLloc:
        line(def.lloc);
        break;
      case deck::DataSet::kMate:
        line(def.mate);
        break;
      case deck::DataSet::kNode:
        line(def.node);
        break;
      case deck::DataSet::kShip:
        line(def.ship);
        break;
      case deck::DataSet::kStru:
        line(def.stru);
        break;
      case deck::DataSet::kTens:
        line(def.tens);
        break;
      case deck::DataSet::kTfun:
        line(def.tfun);
        break;
    }
  }
  // The user-model data sets (DRAG, TFNU, CURU; our extension), in input order.
  for (const deck::UserModelRecord& u : def.user_models) {
    *out += RecordLine(deck::Keyword(u.kind), u.ordinal, u.raw);
  }
}

}  // namespace

std::string EchoProblem(const CheckedDeck& checked, std::size_t index) {
  std::string out;
  const deck::Problem& p = checked.deck.problems[index];
  out += "\n==== PROBLEM " + std::to_string(index + 1) + ": " + p.heading() + "\n";
  for (const deck::ListedLine& t : p.titles) out += " TITLE  " + t.text + "\n";
  if (p.is_restart()) {
    out += "\n RESTART (line " + std::to_string(p.pos.line) + ")\n";
    out += RecordLine("REST", 0, p.restart->raw);
    const int src = index < checked.restart_source.size() ? checked.restart_source[index] : -1;
    out += src >= 0 ? "     continues the file saved by problem " + std::to_string(src + 1) + "\n"
                    : "     restart file from an earlier run\n";
  } else {
    const model::InputEcho echo = p.definition.prob.echo;
    const bool have_build = index < checked.builds.size() && checked.builds[index].has_value();
    if (echo == model::InputEcho::kSuppress) {
      out += " input echo suppressed (IPRO = -1): " + std::to_string(p.definition.prob.nodes) +
             " nodes, " + std::to_string(p.definition.prob.elements) + " elements, " +
             std::to_string(p.saos.size()) + " subanalyses" + (have_build ? ", built\n" : "\n");
      return out;
    }
    out += "\n PROBLEM DEFINITION (line " + std::to_string(p.pos.line) + ")\n";
    EchoDefinition(p.definition, &out);
    if (have_build) {
      out += EchoModel(p.definition, *checked.builds[index]);
    } else {
      out += "\n (model not built: see the errors)\n";
    }
  }
  for (std::size_t k = 0; k < p.saos.size(); ++k)
    out += EchoSao(p.saos[k], static_cast<int>(k + 1));
  out += p.ends_with_new ? "\n NEW\n" : "\n END\n";
  return out;
}

std::string EchoDeck(const CheckedDeck& checked, const std::string& file) {
  std::string out = "SEADYN input check: " + file + "\n";
  for (std::size_t i = 0; i < checked.deck.problems.size(); ++i) out += EchoProblem(checked, i);
  return out;
}

}  // namespace seadyn::run
