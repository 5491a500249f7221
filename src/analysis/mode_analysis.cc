// MODE: the natural frequencies and mode shapes about the start State (mode.h), its report and
// its mode-shape file.

#include <fstream>
#include <memory>
#include <utility>

#include "analysis_parts.h"
#include "seadyn/analysis/analysis.h"
#include "seadyn/analysis/mode.h"

namespace seadyn::analysis::internal {
namespace {

class ModeAnalysis : public Analysis {
 public:
  deck::SaoType type() const override { return deck::SaoType::kMode; }

  AnalysisOutput Run(const AnalysisInput& in) const override {
    // SolveModes names what it cannot do itself.
    model::Subanalysis sub;
    std::vector<std::string> why;
    if (!Resolve(in, &sub, &why)) return NotRun(in, std::move(why));
    ModeContext context;
    context.setup_errors = SetupSink(in.context.diags);
    context.mode_count = in.context.mode_count;
    context.user_models = in.model.user_models.get();
    ModeResult r = SolveModes(in.model, sub, context, in.start);
    AnalysisOutput out;
    out.summary = SummaryOf(in.sao, std::move(r.summary), false);
    out.state = in.start;
    if (out.summary.failed()) return out;
    ModeDetail detail;
    detail.report = FormatModeReport(in.model, r);
    detail.print_count = r.print_count;
    detail.free_count = r.free_count;
    detail.dense = r.dense;
    if (r.write_file && in.context.mode_file) {
      const std::string path = in.context.mode_file();
      if (!path.empty()) {
        std::ofstream file(path, std::ios::binary | std::ios::trunc);
        file << FormatModeShapeFile(in.model, r);
        file.close();
        if (file) {
          detail.file = path;
        } else {
          out.summary.messages.push_back("MSOL record: cannot write the mode-shape file '" + path +
                                         "'");
        }
      }
    }
    detail.modes = std::move(r.modes);
    out.detail = std::move(detail);
    out.state = std::move(r.state);
    return out;
  }
};

}  // namespace

std::unique_ptr<Analysis> MakeModeAnalysis() { return std::make_unique<ModeAnalysis>(); }

}  // namespace seadyn::analysis::internal
