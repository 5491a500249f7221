#pragma once
// The pieces the analyses share (not a public header): the factories the registry calls, the
// resolution of the SAO, and the conversions from the solvers' results.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "seadyn/analysis/analysis.h"
#include "seadyn/model/subanalysis.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::analysis::internal {

/// The analyses of analysis.cc's registry, one per file.
std::unique_ptr<Analysis> MakeStaticAnalysis(deck::SaoType type);  // DEAD, LIVE
std::unique_ptr<Analysis> MakeTsssAnalysis();
std::unique_ptr<Analysis> MakeDynAnalysis();
std::unique_ptr<Analysis> MakeModeAnalysis();
std::unique_ptr<Analysis> MakeChekAnalysis();

/// " not supported yet".
extern const char* const kLater;

/// The SAO of `in` resolved for its model and start State (model::BuildSubanalysis with the
/// context's diagnostics, label and problem definition, and the model's user models). False
/// with the messages when it cannot run.
bool Resolve(const AnalysisInput& in, model::Subanalysis* sub, std::vector<std::string>* messages);

/// The solvers' setup errors as position-less deck errors in `diags` (empty when null).
solve::SetupErrorSink SetupSink(deck::Diagnostics* diags);

/// A failed output with `messages` (the state is the start; nothing solved).
AnalysisOutput NotRun(const AnalysisInput& in, std::vector<std::string> messages);

/// The summary of a solver's result for `sao`, with or without its method.
AnalysisSummary SummaryOf(const deck::Sao& sao, solve::Summary&& s, bool with_method);

/// The solver's frames as output records (state.time = the frame's load factor, or T).
std::vector<Frame> TakeFrames(std::vector<solve::Frame>* frames);

/// The output of a time-domain run (DYN's DynamicResult, TSSS's TsssResult): its summary, frames
/// and end state, and the detail both have (steps, restart points, a model grown by payout).
template <typename Result>
AnalysisOutput TimeDomainOutput(const deck::Sao& sao, Result* r, TimeDomainDetail* detail) {
  AnalysisOutput out;
  out.summary = SummaryOf(sao, std::move(r->summary), true);
  out.frames = TakeFrames(&r->frames);
  detail->steps = r->steps;
  detail->restart_points = std::move(r->restart_points);
  if (r->grown_model) {
    detail->grown_model = std::make_shared<const model::Model>(std::move(*r->grown_model));
  }
  out.state = std::move(r->state);
  return out;
}

}  // namespace seadyn::analysis::internal
