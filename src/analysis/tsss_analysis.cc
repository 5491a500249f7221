// TSSS: the time sequence of static solutions (solve/tsss.h).

#include <memory>
#include <utility>

#include "analysis_parts.h"
#include "seadyn/analysis/analysis.h"
#include "seadyn/solve/tsss.h"

namespace seadyn::analysis::internal {
namespace {

class TsssAnalysis : public Analysis {
 public:
  deck::SaoType type() const override { return deck::SaoType::kTsss; }

  AnalysisOutput Run(const AnalysisInput& in) const override {
    std::vector<std::string> why = Unsupported(in);
    if (!why.empty()) return NotRun(in, std::move(why));
    const deck::Sao& sao = in.sao;
    const bool continued = in.context.continuation.has_value();
    model::Subanalysis sub;
    const bool resolved = Resolve(in, &sub, &why);
    solve::StaticContext context;
    context.setup_errors = SetupSink(in.context.diags);
    context.user_models = in.model.user_models.get();
    // REST TYPE LIVE of a record a TSSS saved continues that TSSS at the record's time.
    context.continuation = continued;
    const double t0 = continued ? in.start.time : (sub.time ? sub.time->t0 : 0.0);
    const double tmax = sub.time ? sub.time->tmax : t0;
    // SolveTsss has no progress callback: the start and the end are reported.
    ProgressObserver* progress = in.context.progress;
    if (progress != nullptr) {
      progress->Begin("TSSS (line " + std::to_string(sao.pos.line) + ")", t0, tmax);
    }
    solve::TsssResult r;
    if (resolved) {
      r = solve::SolveTsss(in.model, sub, context, in.start);
    } else {
      r.summary.status = solve::SolveStatus::kFailed;
      r.summary.messages = std::move(why);
      r.state = in.start;
      solve::Frame f;
      f.load_factor = in.start.time;
      f.state = in.start;
      r.frames.push_back(std::move(f));
    }
    if (progress != nullptr) progress->End(r.state.time);
    TimeDomainDetail detail;
    AnalysisOutput out = TimeDomainOutput(sao, &r, &detail);
    out.detail = std::move(detail);
    return out;
  }
};

}  // namespace

std::unique_ptr<Analysis> MakeTsssAnalysis() { return std::make_unique<TsssAnalysis>(); }

}  // namespace seadyn::analysis::internal
