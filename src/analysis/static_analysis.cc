// DEAD and LIVE: the static solver (solve/static_solver.h) from the start State.

#include <memory>
#include <utility>

#include "analysis_parts.h"
#include "seadyn/analysis/analysis.h"

namespace seadyn::analysis::internal {
namespace {

/// What the static solver returns when its subanalysis cannot be set up: the messages, the
/// start State and its frame.
solve::StaticResult NotSetUp(std::vector<std::string> messages, const model::State& start) {
  solve::StaticResult r;
  r.summary.status = solve::SolveStatus::kFailed;
  r.summary.messages = std::move(messages);
  r.state = start;
  solve::Frame f;
  f.load_factor = 0.0;
  f.state = r.state;
  r.frames.push_back(std::move(f));
  return r;
}

class StaticAnalysis : public Analysis {
 public:
  explicit StaticAnalysis(deck::SaoType type) : type_(type) {}
  deck::SaoType type() const override { return type_; }

  AnalysisOutput Run(const AnalysisInput& in) const override {
    std::vector<std::string> why = Unsupported(in);
    if (!why.empty()) return NotRun(in, std::move(why));
    model::Subanalysis sub;
    solve::StaticResult r;
    if (!Resolve(in, &sub, &why)) {
      r = NotSetUp(std::move(why), in.start);
    } else {
      solve::StaticContext context;
      context.setup_errors = SetupSink(in.context.diags);
      context.user_models = in.model.user_models.get();  // DRAG, CURU expressions (may be null)
      // A continued DEAD or LIVE resumes at its restart record's load factor.
      const double t = in.start.time;
      if (in.context.continuation && t > 0.0 && t < 1.0) context.start_load_factor = t;
      r = in.context.solve_static ? in.context.solve_static(in.model, sub, context, in.start)
                                  : solve::SolveStatic(in.model, sub, context, in.start);
    }
    AnalysisOutput out;
    out.summary = SummaryOf(in.sao, std::move(r.summary), true);
    out.summary.heading_iterations = std::move(r.heading_iterations);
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
