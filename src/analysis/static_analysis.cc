// DEAD and LIVE: the static solver (solve/static_solver.h) from the start State.

#include <memory>
#include <utility>

#include "analysis_parts.h"
#include "seadyn/analysis/analysis.h"
#include "seadyn/common/format.h"

namespace seadyn::analysis::internal {
namespace {

/// Strumming: drag amplification on the STRU strings, computed in LIVE when CEPS != 0 (SOLU
/// word 10, default 0.0001; DEAD has no flow, so no drag to amplify).
void CheckStrumming(const AnalysisInput& in, std::vector<std::string>* why) {
  const deck::Sao& sao = in.sao;
  const double ceps = sao.solu ? sao.solu->ceps : 0.0001;
  if (sao.type != deck::SaoType::kLive || ceps == 0.0 || in.model.strum_strings.empty()) return;
  const deck::ProblemDefinition* definition = in.context.definition;
  std::string rec = "STRU records";
  if (definition != nullptr && !definition->stru.empty()) {
    rec = "STRU record " + std::to_string(definition->stru.front().ordinal) + " (" +
          Line(definition->stru.front().raw) + ")";
  }
  why->push_back(rec + ": strumming (drag amplification) is" + kLater + ": this LIVE has " +
                 "CEPS (SOLU word 10) = " + common::FormatG(ceps) +
                 (sao.solu ? "" : " (the default)") + "; give CEPS = 0 to run it without");
}

class StaticAnalysis : public Analysis {
 public:
  explicit StaticAnalysis(deck::SaoType type) : type_(type) {}
  deck::SaoType type() const override { return type_; }

  std::vector<std::string> Unsupported(const AnalysisInput& in) const override {
    std::vector<std::string> why = UnsupportedLoads(in);
    CheckStrumming(in, &why);
    return why;
  }

  AnalysisOutput Run(const AnalysisInput& in) const override {
    std::vector<std::string> why = Unsupported(in);
    if (!why.empty()) return NotRun(in, std::move(why));
    solve::StaticContext context;
    context.diags = in.context.diags;
    context.label = in.context.label;
    context.user_models = in.model.user_models.get();  // DRAG, CURU expressions (may be null)
    // A continued DEAD or LIVE resumes at its restart record's load factor.
    const double t = in.start.time;
    if (in.context.continuation && t > 0.0 && t < 1.0) context.start_load_factor = t;
    solve::StaticResult r = in.context.solve_static
                                ? in.context.solve_static(in.model, in.sao, context, in.start)
                                : solve::SolveStatic(in.model, in.sao, context, in.start);
    AnalysisOutput out;
    out.summary = SummaryOf(in.sao, std::move(r.summary), true);
    out.frames = TakeFrames(&r.frames);
    out.state = std::move(r.state);
    return out;
  }

 private:
  deck::SaoType type_;
};

}  // namespace

std::unique_ptr<Analysis> MakeStaticAnalysis(deck::SaoType type) {
  return std::make_unique<StaticAnalysis>(type);
}

}  // namespace seadyn::analysis::internal
