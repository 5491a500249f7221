// The registry of the analyses (analysis.h) and the pieces they share (analysis_parts.h).

#include "seadyn/analysis/analysis.h"

#include <cstdio>
#include <utility>

#include "analysis_parts.h"
#include "seadyn/common/format.h"
#include "seadyn/model/subanalysis_builder.h"

namespace seadyn::analysis {

std::vector<std::string> Analysis::Unsupported(const AnalysisInput& in) const {
  return model::UnsupportedRecords(in.model, in.sao, in.context.definition);
}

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

bool Resolve(const AnalysisInput& in, model::Subanalysis* sub, std::vector<std::string>* messages) {
  model::SubanalysisContext context;
  context.diags = in.context.diags;
  context.label = in.context.label;
  context.user_models = in.model.user_models.get();  // DRAG, CURU expressions (may be null)
  context.definition = in.context.definition;
  return model::BuildSubanalysis(in.model, in.sao, in.start, context, sub, messages);
}

solve::SetupErrorSink SetupSink(deck::Diagnostics* diags) {
  if (diags == nullptr) return {};
  return [diags](const std::string& text) { diags->Error(deck::SourcePos{}, text); };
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
    frame.heading = f.heading;
    out.push_back(std::move(frame));
  }
  return out;
}

}  // namespace internal
}  // namespace seadyn::analysis
