// Benchmarks of MODE: the lowest 20 modes of a hanging line in
// water (lumped mass with added mass, fixed at the top) of N nodes, through SolveModes as the
// session calls it (static problem setup, tangent, mass, reduction, eigensolution, shapes):
//  - BM_Mode/N, the automatic solver: N = 3,000 must take at most 0.5 s, N = 100 at most 5 ms
//    (Release);
//  - BM_ModeDense/N and BM_ModeSparse/N, each solver forced, for the dense/sparse threshold
//    (analysis::kDenseLimit, in free components).

#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "seadyn/analysis/mode.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/reader.h"
#include "seadyn/model/builder.h"
#include "seadyn/model/subanalysis_builder.h"

namespace {

using seadyn::analysis::ModeContext;
using seadyn::analysis::ModeResult;
using seadyn::analysis::ModeSolver;

std::string Num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// A line of N nodes (N − 1 elements, 1,000 ft, 0.25 ft diameter, 20 lb/ft in water, EA 1e7 lb)
// hanging from node 1 in seawater, in its lumped equilibrium.
std::string LineDeck(int nodes) {
  const int n = nodes - 1;
  const double length = 1000.0, w = 20.0, ea = 1e7, h = length / n;
  std::string t = "MODE BENCHMARK;\nPROB\n" + std::to_string(nodes) + "," + std::to_string(n) +
                  ",-2,,-1\nFLUI\n1000,1\nMATE\n1,,0.25," + Num(w) + ",,,,0," + Num(ea) + ",1\n";
  t += "NODE\n1,,0,0,0,1,1,1\n";
  double y = 0.0;
  for (int j = 1; j <= n; ++j) {
    const double tension = w * h * (n - j + 0.5);
    y -= h * (1.0 + tension / ea);
    t += std::to_string(j + 1) + ",,0," + Num(y) + ",0\n";
  }
  t += "ELEM\n1,1,2,,1,W8,2,," + Num(h) + "\n";
  for (int j = 2; j <= n; ++j) {
    t += std::to_string(j) + "," + std::to_string(j) + "," + std::to_string(j + 1) + ",,1,W10," +
         Num(h) + "\n";
  }
  return t + "MODE\nEND\n";
}

struct Loaded {
  seadyn::deck::Diagnostics diags{"bench.sdn"};
  seadyn::deck::Deck deck;
  std::optional<seadyn::model::BuildResult> built;
};

std::unique_ptr<Loaded> Load(int nodes) {
  auto l = std::make_unique<Loaded>();
  l->deck = seadyn::deck::ReadDeck(LineDeck(nodes), &l->diags);
  if (!l->deck.problems.empty()) {
    l->built = seadyn::model::BuildModel(l->deck.problems[0].definition, &l->diags);
  }
  return l;
}

void Run(benchmark::State& st, ModeSolver solver) {
  const int nodes = static_cast<int>(st.range(0));
  auto l = Load(nodes);
  if (!l->built) {
    st.SkipWithError(l->diags.FormatAll().c_str());
    return;
  }
  ModeContext ctx;
  ctx.mode_count = 20;
  ctx.solver = solver;
  const seadyn::deck::Sao& sao = l->deck.problems[0].saos[0];
  seadyn::model::Subanalysis sub;
  std::vector<std::string> messages;
  if (!seadyn::model::BuildSubanalysis(l->built->model, sao, l->built->state, {}, &sub,
                                       &messages)) {
    st.SkipWithError(messages.empty() ? "the MODE SAO does not resolve" : messages[0].c_str());
    return;
  }
  ModeResult r;
  for (auto _ : st) {
    r = seadyn::analysis::SolveModes(l->built->model, sub, ctx, l->built->state);
    benchmark::DoNotOptimize(r.modes.data());
  }
  if (r.summary.failed() || r.modes.size() != 20) {
    st.SkipWithError(r.summary.messages.empty() ? "wrong mode count"
                                                : r.summary.messages[0].c_str());
    return;
  }
  st.counters["free"] = r.free_count;
  st.counters["dense"] = r.dense ? 1 : 0;
  st.counters["omega1"] = r.modes[0].omega;
  st.counters["omega20"] = r.modes[19].omega;
}

void BM_Mode(benchmark::State& st) { Run(st, ModeSolver::kAutomatic); }
void BM_ModeDense(benchmark::State& st) { Run(st, ModeSolver::kDense); }
void BM_ModeSparse(benchmark::State& st) { Run(st, ModeSolver::kSparse); }

BENCHMARK(BM_Mode)->Arg(100)->Arg(3000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ModeDense)->Arg(30)->Arg(60)->Arg(80)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ModeSparse)->Arg(30)->Arg(60)->Arg(80)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
