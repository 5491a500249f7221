#include "seadyn/run/report.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "seadyn/common/format.h"
#include "seadyn/run/echo.h"
#include "seadyn/run/results.h"

namespace seadyn::run {

namespace {

std::string Pad(std::string s, std::size_t width) {
  if (s.size() < width) s.insert(0, width - s.size(), ' ');
  return s;
}

bool Static(deck::SaoType t) { return !deck::IsTimeDomain(t); }

std::string Heading(const AnalysisResult& a, std::size_t number) {
  std::string out =
      "\n ---- SUBANALYSIS " + std::to_string(number) + ": " + std::string(deck::Keyword(a.type));
  if (a.restarted) out += " (continued from the restart record)";
  out += " (line " + std::to_string(a.pos.line) + ")";
  if (a.method) out += ", method " + std::string(deck::Keyword(*a.method));
  out += ": ";
  if (a.skipped) {
    out += "not run\n";
    return out;
  }
  out += std::string(solve::ToString(a.status)) + ", " + std::to_string(a.iterations) +
         " iterations, residual " + common::FormatGNoNegativeZero(a.residual) + "\n";
  const analysis::TimeDomainDetail* td = a.time_domain();
  if (td != nullptr && !td->integrator.empty()) {
    out += "   integrator " + td->integrator + ": " + std::to_string(td->steps) +
           " time steps, step from " + common::FormatGNoNegativeZero(td->min_dt) + " to " +
           common::FormatGNoNegativeZero(td->max_dt) + "\n";
  }
  if (a.model) {
    out += "   model grown by payout: " + std::to_string(a.model->node_count()) + " nodes, " +
           std::to_string(a.model->element_count()) + " elements\n";
  }
  return out;
}

std::string FrameText(const model::Model& m, const AnalysisResult& a, std::size_t k) {
  const Frame& f = a.frames[k];
  const model::State& s = f.state;
  std::string out =
      "\n OUTPUT RECORD " + std::to_string(k + 1) + " OF " + std::to_string(a.frames.size()) +
      ": " + (Static(a.type) ? "LOAD FACTOR " : "TIME ") + common::FormatGNoNegativeZero(s.time);
  if (f.heading) {
    out += ", CURRENT HEADING " + common::FormatGNoNegativeZero(f.heading->current) +
           ", WIND HEADING " + common::FormatGNoNegativeZero(f.heading->wind);
  }
  if (k + 1 == a.frames.size()) out += " (final state)";
  out += "\n\n   NODE POSITIONS AND DISPLACEMENTS (from the start of the subanalysis)\n";
  out +=
      "     NODE            X            Y            Z           DX           DY           DZ\n";
  for (int i = 0; i < m.node_count() && 3 * i + 2 < s.positions.size(); ++i) {
    out += Pad(std::to_string(i + 1), 9);
    for (int c = 0; c < 3; ++c)
      out += Pad(common::FormatGNoNegativeZero(s.positions[3 * i + c]), 13);
    for (int c = 0; c < 3; ++c) {
      const bool have = 3 * i + c < a.start.positions.size();
      out += Pad(common::FormatGNoNegativeZero(
                     have ? s.positions[3 * i + c] - a.start.positions[3 * i + c] : 0.0),
                 13);
    }
    if (m.nodes[static_cast<std::size_t>(i)].role == model::NodeRole::kBodyAngle) {
      out += "  angles (radians)";
    }
    out += "\n";
  }
  if (m.element_count() > 0) {
    out += "\n   ELEMENT TENSIONS, STRAINS AND LENGTHS\n";
    out += "     ELEM  NODE1  NODE2      TENSION       STRAIN       LENGTH  UNSTRETCHED\n";
    for (int e = 0; e < m.element_count() && e < s.unstretched_lengths.size(); ++e) {
      const model::Element& el = m.elements[static_cast<std::size_t>(e)];
      const bool active =
          static_cast<std::size_t>(e) < s.active.size() && s.active[static_cast<std::size_t>(e)];
      out += Pad(std::to_string(el.id.number), 9) + Pad(std::to_string(el.nodes[0].number), 7) +
             Pad(std::to_string(el.nodes[1].number), 7) +
             Pad(common::FormatGNoNegativeZero(e < s.tensions.size() ? s.tensions[e] : 0.0), 13) +
             Pad(common::FormatGNoNegativeZero(ElementStrain(m, s, e)), 13) +
             Pad(common::FormatGNoNegativeZero(ElementLength(m, s, e)), 13) +
             Pad(common::FormatGNoNegativeZero(s.unstretched_lengths[e]), 13) +
             (active ? "" : "  inactive") + "\n";
    }
  }
  if (!f.reactions.empty()) {
    out += "\n   REACTIONS (forces the constraints apply to the structure)\n";
    out += "     NODE           FX           FY           FZ\n";
    for (const solve::Reaction& r : f.reactions) {
      out += Pad(std::to_string(r.node.number), 9);
      for (int c = 0; c < 3; ++c) out += Pad(common::FormatGNoNegativeZero(r.force[c]), 13);
      if (r.moment) out += "  moment (F*L) about the body's reference point";
      out += "\n";
    }
  }
  return out;
}

/// A heading sweep's table (7.1.15 note 1): per output heading the SURF and WIND headings,
/// each rigid body's horizontal offset from the start and its yaw (the up component of its
/// rotation vector, degrees), the tension of every element attached to a body (the lines at
/// their fairleads) and the load on every other constrained node (the anchors).
std::string SweepTable(const model::Model& m, const AnalysisResult& a) {
  const model::Gravity& g = m.flags.gravity;
  if (a.frames.empty() || !a.frames.front().heading || g.axis < 0) return {};
  const int h0 = g.axis == 0 ? 1 : 0;
  const int h1 = 3 - g.axis - h0;
  std::vector<int> lines;
  for (int e = 0; e < m.element_count(); ++e) {
    const model::Element& el = m.elements[static_cast<std::size_t>(e)];
    for (const model::NodeId& n : el.nodes) {
      if (m.nodes[static_cast<std::size_t>(n.index())].role == model::NodeRole::kSlave) {
        lines.push_back(e);
        break;
      }
    }
  }
  const auto fmt = [](double v) { return Pad(common::FormatGNoNegativeZero(v), 12); };
  std::string head = "     CURRENT        WIND";
  for (const model::RigidBody& b : m.rigid_bodies) {
    const std::string n = std::to_string(b.position_node.number);
    head += Pad("DX" + n, 12) + Pad("DY" + n, 12) + Pad("YAW" + n, 12);
  }
  for (int e : lines)
    head += Pad("T" + std::to_string(m.elements[static_cast<std::size_t>(e)].id.number), 12);
  for (const solve::Reaction& r : a.frames.front().reactions) {
    if (m.nodes[static_cast<std::size_t>(r.node.index())].role == model::NodeRole::kPoint) {
      head += Pad("R" + std::to_string(r.node.number), 12);
    }
  }
  std::string out =
      "\n   HEADING SWEEP (headings in degrees; DX, DY the horizontal offsets of each "
      "body from the start; YAW its turn in degrees; T the tensions of the lines at "
      "the bodies; R the load on each anchor)\n" +
      head + "\n";
  constexpr double kDegree = 3.14159265358979323846 / 180.0;
  for (const Frame& f : a.frames) {
    if (!f.heading) continue;
    const model::State& s = f.state;
    out += fmt(f.heading->current) + fmt(f.heading->wind);
    for (const model::RigidBody& b : m.rigid_bodies) {
      const int p = 3 * b.position_node.index();
      const int q = 3 * b.angle_node.index();
      const auto d = [&](int c) {
        return c < s.positions.size() && c < a.start.positions.size()
                   ? s.positions[c] - a.start.positions[c]
                   : 0.0;
      };
      out += fmt(d(p + h0)) + fmt(d(p + h1)) + fmt(-g.sign * d(q + g.axis) / kDegree);
    }
    for (int e : lines) out += fmt(e < s.tensions.size() ? s.tensions[e] : 0.0);
    for (const solve::Reaction& r : f.reactions) {
      if (m.nodes[static_cast<std::size_t>(r.node.index())].role == model::NodeRole::kPoint) {
        out += fmt(r.force.norm());
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace

std::string Report(const CheckedDeck& checked, const RunResult& result, const std::string& file) {
  std::string out = "SEADYN run: " + file + "\n";
  for (const ProblemResult& p : result.problems) {
    const std::size_t index = static_cast<std::size_t>(p.index);
    if (index < checked.deck.problems.size()) {
      out += EchoProblem(checked, index);
    } else {
      out += "\n==== PROBLEM " + std::to_string(index + 1) + ": " + p.title + "\n";
    }
    out += "\n ==== RESULTS OF PROBLEM " + std::to_string(index + 1) + "\n";
    // (A REST problem's first message says where its state came from.)
    if (p.model) {
      out += " model: " + std::to_string(p.model->node_count()) + " nodes, " +
             std::to_string(p.model->element_count()) + " elements\n";
    }
    for (const std::string& msg : p.messages) out += " " + msg + "\n";
    for (std::size_t k = 0; k < p.analyses.size(); ++k) {
      const AnalysisResult& a = p.analyses[k];
      out += Heading(a, k + 1);
      const model::Model* m = a.model ? a.model.get() : p.model.get();
      if (m != nullptr) {
        for (std::size_t f = 0; f < a.frames.size(); ++f) out += FrameText(*m, a, f);
        out += SweepTable(*m, a);
      }
      if (const analysis::ModeDetail* md = a.mode()) {
        if (!md->report.empty()) out += "\n" + md->report;
        if (!md->file.empty()) out += "   mode shapes written to " + md->file + "\n";
      }
      if (const analysis::CheckDetail* cd = a.check()) {
        if (!cd->table.empty()) out += "\n" + cd->table;
        if (!cd->inventory_listing.empty()) out += "\n" + cd->inventory_listing;
      }
      if (a.saved_file > 0 && !a.saved_records.empty()) {
        out += "\n   SAVED on restart file " + std::string(a.saved_file < 10 ? "0" : "") +
               std::to_string(a.saved_file) + ", record";
        out += a.saved_records.size() > 1 ? "s" : "";
        for (std::size_t r = 0; r < a.saved_records.size(); ++r) {
          out += (r == 0 ? " " : ", ") + std::to_string(a.saved_records[r]);
        }
        out += "\n";
      }
      if (!a.messages.empty()) {
        out += "\n   MESSAGES\n";
        for (const std::string& msg : a.messages) out += "     " + msg + "\n";
      }
    }
  }
  out += result.failed() ? "\nRUN ENDED WITH FAILURES\n" : "\nRUN COMPLETED\n";
  return out;
}

}  // namespace seadyn::run
