// The registry of the analyses (analysis.h) and the pieces they share (analysis_parts.h).

#include "seadyn/analysis/analysis.h"

#include <cstdio>
#include <utility>

#include "analysis_parts.h"
#include "seadyn/common/format.h"

namespace seadyn::analysis {

std::vector<std::string> Analysis::Unsupported(const AnalysisInput&) const { return {}; }

std::unique_ptr<Analysis> MakeAnalysis(deck::SaoType type) {
  switch (type) {
    case deck::SaoType::kDead:
    case deck::SaoType::kLive:
      return internal::MakeStaticAnalysis(type);
    case deck::SaoType::kTsss:
      return internal::MakeTsssAnalysis();
    case deck::SaoType::kDyn:
      return internal::MakeDynAnalysis();
    case deck::SaoType::kMode:
      return internal::MakeModeAnalysis();
    case deck::SaoType::kChek:
      return internal::MakeChekAnalysis();
    default:
      return nullptr;
  }
}

std::string NoAnalysisMessage(const deck::Sao& sao) {
  return std::string(deck::Keyword(sao.type)) + " subanalysis (line " +
         std::to_string(sao.pos.line) + "):" + internal::kLater +
         ": this version runs DEAD, LIVE, TSSS, DYN, MODE and CHEK";
}

namespace internal {

const char* const kLater = " not supported yet";

std::string Line(const deck::RawRecord& raw) { return "line " + std::to_string(raw.pos.line); }

std::vector<std::string> UnsupportedLoads(const AnalysisInput& in) {
  const deck::Sao& sao = in.sao;
  const deck::ProblemDefinition* definition = in.context.definition;
  std::vector<std::string> why;
  if (definition != nullptr) {
    for (const deck::ShipRecord& s : definition->ship) {
      why.push_back("SHIP record " + std::to_string(s.ordinal) + " (" + Line(s.raw) +
                    "): ships are" + kLater);
    }
  } else if (!in.model.ships.empty()) {
    why.push_back("SHIP records: ships are" + std::string(kLater));
  }
  if (sao.surf) {
    why.push_back("SURF record (" + Line(sao.surf->raw) + "): surface currents are" + kLater);
  }
  if (sao.wind) {
    why.push_back("WIND record (" + Line(sao.wind->raw) + "): surface winds are" + kLater);
  }
  if (sao.step && (sao.step->heading_increment != 0.0 || sao.step->heading_total != 0.0)) {
    why.push_back("STEP record (" + Line(sao.step->raw) +
                  "), words 4-5 (HEDINC, HEDEND): heading sweeps are" + kLater);
  }
  return why;
}

AnalysisOutput NotRun(const AnalysisInput& in, std::vector<std::string> messages) {
  AnalysisOutput out;
  out.summary.type = in.sao.type;
  if (in.sao.type != deck::SaoType::kMode && in.sao.type != deck::SaoType::kChek) {
    out.summary.method = in.sao.method;
  }
  out.summary.status = solve::SolveStatus::kFailed;
  out.summary.messages = std::move(messages);
  out.state = in.start;
  return out;
}

AnalysisSummary SummaryOf(const deck::Sao& sao, solve::Summary&& s, bool with_method) {
  AnalysisSummary summary;
  summary.type = sao.type;
  if (with_method) summary.method = sao.method;
  summary.status = s.status;
  summary.messages = std::move(s.messages);
  summary.iterations = s.iterations;
  summary.residual = s.residual;
  return summary;
}

std::vector<Frame> TakeFrames(std::vector<solve::Frame>* frames) {
  std::vector<Frame> out;
  out.reserve(frames->size());
  for (solve::Frame& f : *frames) {
    Frame frame;
    frame.state = std::move(f.state);
    frame.state.time = f.load_factor;
    frame.reactions = std::move(f.reactions);
    out.push_back(std::move(frame));
  }
  return out;
}

}  // namespace internal
}  // namespace seadyn::analysis
