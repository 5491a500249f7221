#include "seadyn/run/report.h"

#include <cmath>
#include <cstdio>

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
