// CHEK: the component checks of the present state (check.h); the State is unchanged.

#include <memory>
#include <utility>

#include "analysis_parts.h"
#include "seadyn/analysis/analysis.h"
#include "seadyn/analysis/check.h"

namespace seadyn::analysis::internal {
namespace {

class ChekAnalysis : public Analysis {
 public:
  deck::SaoType type() const override { return deck::SaoType::kChek; }

  AnalysisOutput Run(const AnalysisInput& in) const override {
    // RunChecks names what it cannot do itself.
    model::Subanalysis sub;
    std::vector<std::string> why;
    if (!Resolve(in, &sub, &why)) return NotRun(in, std::move(why));
    CheckContext context;
    context.diags = in.context.diags;
    context.previous = in.context.previous;
    CheckResult r = RunChecks(in.model, sub, context, in.start);
    AnalysisOutput out;
    out.summary = SummaryOf(in.sao, std::move(r.summary), false);
    out.state = in.start;
    if (out.summary.failed()) return out;
    CheckDetail detail;
    detail.table = CheckTable(r);
    detail.inventory_listing = std::move(r.inventory_listing);
    detail.checks = std::move(r.checks);
    out.detail = std::move(detail);
    return out;
  }
};

}  // namespace

std::unique_ptr<Analysis> MakeChekAnalysis() { return std::make_unique<ChekAnalysis>(); }

}  // namespace seadyn::analysis::internal
