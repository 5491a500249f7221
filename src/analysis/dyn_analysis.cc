// DYN: the time integration (solve/dynamics.h).

#include <memory>
#include <utility>

#include "analysis_parts.h"
#include "seadyn/analysis/analysis.h"
#include "seadyn/solve/dynamics.h"

namespace seadyn::analysis::internal {
namespace {

class DynAnalysis : public Analysis {
 public:
  deck::SaoType type() const override { return deck::SaoType::kDyn; }

  AnalysisOutput Run(const AnalysisInput& in) const override {
    std::vector<std::string> why = Unsupported(in);
    if (!why.empty()) return NotRun(in, std::move(why));
    const deck::Sao& sao = in.sao;
    const std::optional<Continuation>& continuation = in.context.continuation;
    model::Subanalysis sub;
    const bool resolved = Resolve(in, &sub, &why);
    solve::DynamicContext context;
    context.setup_errors = SetupSink(in.context.diags);
    context.user_models = in.model.user_models.get();
    context.continuation = continuation.has_value();
    solve::DynamicOptions options = solve::DynamicOptions::FromSubanalysis(sub);
    model::State from = in.start;
    if (continuation) {
      // BETNEW of the REST record counts as given (the subanalysis has the TIME record's words).
      if (continuation->beta != 0.0) {
        options.beta = continuation->beta;
        options.beta_given = true;
      }
      // A new DTT replaces the saved step control's step (reading: DTT is the step from here).
      if (continuation->time_step > 0.0) {
        from.step_control.time_step = continuation->time_step;
        from.step_control.time_step_limit = continuation->time_step;
      }
    }
    ProgressObserver* progress = in.context.progress;
    if (progress != nullptr) {
      progress->Begin("DYN (line " + std::to_string(sao.pos.line) + ")",
                      continuation ? in.start.time : options.t0, options.tmax);
      context.progress = [progress](double t, double tmax) { return progress->Update(t, tmax); };
    }
    solve::DynamicResult r;
    if (resolved) {
      r = solve::SolveDynamic(in.model, sub, options, context, std::move(from));
    } else {
      r.method = options.method;
      r.summary.status = solve::SolveStatus::kFailed;
      r.summary.messages = std::move(why);
      r.state = in.start;
    }
    if (progress != nullptr) progress->End(r.state.time);
    TimeDomainDetail detail;
    detail.integrator = std::string(solve::ToString(r.method));
    detail.min_dt = r.min_dt;
    detail.max_dt = r.max_dt;
    AnalysisOutput out = TimeDomainOutput(sao, &r, &detail);
    out.detail = std::move(detail);
    return out;
  }
};

}  // namespace

std::unique_ptr<Analysis> MakeDynAnalysis() { return std::make_unique<DynAnalysis>(); }

}  // namespace seadyn::analysis::internal
