// Benchmark of the heading sweep (STEP words 4-5) on the spread-moored ship example
// (config/decks/spread_moored_ship.sdn: four lines of 100 elements, 400 in all):
//  - BM_HeadingSweep36: its LIVE from the DEAD equilibrium, the current and wind ramped in
//    over 5 steps and then turned through 360 degrees by 10, 36 equilibria (target: at most
//    50 ms on the project's 2-core machine). Counters: the MNR iterations of the whole LIVE
//    and their mean per heading.

#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "seadyn/deck/diagnostics.h"
#include "seadyn/model/subanalysis_builder.h"
#include "seadyn/run/check.h"
#include "seadyn/solve/static_solver.h"

namespace {

std::string ReadExample() {
  std::ifstream in(std::string(SEADYN_SOURCE_DIR) + "/config/decks/spread_moored_ship.sdn");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void BM_HeadingSweep36(benchmark::State& bench) {
  seadyn::deck::Diagnostics diags("spread_moored_ship.sdn");
  const seadyn::run::CheckedDeck checked = seadyn::run::CheckDeck(ReadExample(), &diags);
  if (diags.has_errors() || checked.builds.empty() || !checked.builds[0]) {
    bench.SkipWithError("the example deck did not build");
    return;
  }
  const seadyn::model::Model& model = checked.builds[0]->model;
  const auto& saos = checked.deck.problems[0].saos;
  seadyn::model::Subanalysis dead, live;
  std::vector<std::string> why;
  seadyn::model::SubanalysisContext context;
  if (!seadyn::model::BuildSubanalysis(model, saos[0], checked.builds[0]->state, context, &dead,
                                       &why)) {
    bench.SkipWithError("DEAD did not resolve");
    return;
  }
  const seadyn::solve::StaticResult rest =
      seadyn::solve::SolveStatic(model, dead, {}, checked.builds[0]->state);
  if (!seadyn::model::BuildSubanalysis(model, saos[1], rest.state, context, &live, &why)) {
    bench.SkipWithError("LIVE did not resolve");
    return;
  }
  int iterations = 0;
  double per_heading = 0.0;
  for (auto _ : bench) {
    const seadyn::solve::StaticResult r = seadyn::solve::SolveStatic(model, live, {}, rest.state);
    if (r.summary.status != seadyn::solve::SolveStatus::kConverged ||
        r.heading_iterations.size() != 36) {
      bench.SkipWithError("the sweep did not converge");
      return;
    }
    iterations = r.summary.iterations;
    per_heading = 0.0;
    for (int n : r.heading_iterations) per_heading += n;
    per_heading /= 36.0;
    benchmark::DoNotOptimize(r.state.positions.data());
  }
  bench.counters["iterations"] = iterations;
  bench.counters["per_heading"] = per_heading;
}

}  // namespace

BENCHMARK(BM_HeadingSweep36)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
