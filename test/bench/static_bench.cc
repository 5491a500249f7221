// Benchmarks of the static solver:
//  - BM_Catenary1000: a 1,000-element elastic catenary between supports at different heights,
//    from its LINE (NCAT 2) guess to RERR = 1e-6 with MNR (target: at most 20 ms on the
//    project's 2-core machine);
//  - BM_CatenaryIteration/N: the same problem for N = 100 ... 100,000 elements, reported as
//    time per MNR iteration (counter us_per_iteration), which must grow linearly with N;
//  - BM_IterationKernel/N: one full Newton iteration's work through the solver's own pieces
//    (ForceModel::Residual, Tangent, SparseSolver::Factorize, Solve) on the start state,
//    without the once-per-solve setup (ForceModel::Create, the pattern and its AMD
//    analysis), which the whole-solve figure above amortises over only 3-4 iterations;
//  - BM_Catenary100Ordered / BM_Catenary100Scrambled: a 100-element catenary numbered along
//    the line and in a scrambled order (same positions): the solve times agree within 20 %.
// After the Google Benchmark run, main() prints the table from its own timing (median
// process CPU time of repeated solves): per element count the setup, one iteration's kernels,
// the iterations, the whole solve and its page faults, with glibc's default allocator and with
// freed memory kept in the process; then scrambled/ordered.

#include <benchmark/benchmark.h>
#include <malloc.h>
#include <sys/resource.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "../sao_shims.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/run/check.h"
#include "seadyn/solve/sparse_solver.h"
#include "seadyn/solve/static_solver.h"

namespace {

using seadyn::deck::Diagnostics;
using seadyn::run::CheckedDeck;

// The elastic catenary of test/solve/catenary_validation_test.cc: span 100, rise 20, 10 N/m,
// EA 1e5 N; interior nodes from a LINE free-sag catenary (NCAT 2, H = 400), ISIGO 1 (the LINE
// positions are the unstretched state) with TENS dummy tensions from that catenary.
std::string CatenaryDeck(int n, const char* rerr) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "BENCHMARK CATENARY;\nPROB\n%d,%d,-3,,-1,,9.81\nMATE\n1,0,.05,10,,,,0,1E5,1\n"
                "NODE\n1,,0,0,0,1,1,1\n%d,,100,0,20,1,1,1\nLINE\n%d,1,%d,1,0,2,2,10,400\n"
                "ELEM\n1,1,2,,1,0,1,1\n%d,%d,%d,,1,0,1\nTENS\n1,%d,1,1\nDEAD\nSOLU,MNR,,%s\nEND\n",
                n + 1, n, n + 1, n - 1, n + 1, n, n, n + 1, n, rerr);
  return buf;
}

/// The same catenary with node k along the line numbered number[k]; positions and dummy
/// tensions are those LINE and TENS generated in the ordered deck (`guess`).
std::string RenumberedDeck(const std::vector<int>& number, const seadyn::model::State& guess,
                           const char* rerr) {
  const int n = static_cast<int>(number.size()) - 1;
  const Eigen::VectorXd& x = guess.positions;
  std::string d = "BENCHMARK CATENARY, RENUMBERED;\nPROB\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "%d,%d,-3,,-1,,9.81\nMATE\n1,0,.05,10,,,,0,1E5,1\nNODE\n", n + 1,
                n);
  d += buf;
  for (int k = 0; k <= n; ++k) {
    std::snprintf(buf, sizeof buf, "%d,,%.17g,%.17g,%.17g%s\n", number[k], x[3 * k], x[3 * k + 1],
                  x[3 * k + 2], k == 0 || k == n ? ",1,1,1" : "");
    d += buf;
  }
  d += "ELEM\n";
  for (int i = 1; i <= n; ++i) {
    std::snprintf(buf, sizeof buf, "%d,%d,%d,,1,0,1,%s,%.17g\n", i, number[i - 1], number[i],
                  i == 1 ? "1" : "", guess.tensions[i - 1]);
    d += buf;
  }
  d += std::string("DEAD\nSOLU,MNR,,") + rerr + "\nEND\n";
  return d;
}

std::vector<int> Scrambled(int count, std::uint32_t seed) {
  std::vector<int> v(static_cast<std::size_t>(count));
  std::iota(v.begin(), v.end(), 1);
  std::mt19937 rng(seed);
  for (int i = count - 1; i > 0; --i) {
    const int j = static_cast<int>(rng() % static_cast<std::uint32_t>(i + 1));
    std::swap(v[static_cast<std::size_t>(i)], v[static_cast<std::size_t>(j)]);
  }
  return v;
}

/// A deck checked once; Solve() runs its DEAD from the initial state.
struct Prepared {
  explicit Prepared(const std::string& text) : diags("bench.sdn") {
    checked = seadyn::run::CheckDeck(text, &diags);
    ok = !diags.has_errors() && !checked.builds.empty() && checked.builds[0].has_value();
  }
  seadyn::solve::StaticResult Solve() const {
    seadyn::solve::StaticContext context;
    return seadyn::solve::SolveStatic(checked.builds[0]->model, checked.deck.problems[0].saos[0],
                                      context, checked.builds[0]->state);
  }
  Diagnostics diags;
  CheckedDeck checked;
  bool ok = false;
};

void Run(benchmark::State& state, const Prepared& p) {
  if (!p.ok) {
    state.SkipWithError(p.diags.FormatAll().substr(0, 300).c_str());
    return;
  }
  int iterations = 0;
  for (auto _ : state) {
    const seadyn::solve::StaticResult r = p.Solve();
    if (r.summary.status != seadyn::solve::SolveStatus::kConverged) {
      state.SkipWithError(("not converged: " +
                           (r.summary.messages.empty() ? std::string() : r.summary.messages.back()))
                              .c_str());
      return;
    }
    iterations = r.summary.iterations;
    benchmark::DoNotOptimize(r.state.positions.data());
  }
  state.counters["mnr_iterations"] = iterations;
  state.counters["us_per_iteration"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * std::max(iterations, 1),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}

void BM_Catenary1000(benchmark::State& state) {
  static const Prepared p(CatenaryDeck(1000, "1E-6"));  // built once; const afterwards
  Run(state, p);
}

void BM_CatenaryIteration(benchmark::State& state) {
  const Prepared p(CatenaryDeck(static_cast<int>(state.range(0)), "1E-6"));
  Run(state, p);
}

const std::vector<int>& ScrambledNumbers() {
  static const std::vector<int> v = Scrambled(101, 20240613u);
  return v;
}

const Prepared& Ordered100() {
  static const Prepared p(CatenaryDeck(100, "1E-6"));
  return p;
}

void BM_Catenary100Ordered(benchmark::State& state) {
  std::vector<int> identity(101);
  std::iota(identity.begin(), identity.end(), 1);
  static const Prepared p(RenumberedDeck(identity, Ordered100().checked.builds[0]->state, "1E-6"));
  Run(state, p);
}

void BM_Catenary100Scrambled(benchmark::State& state) {
  static const Prepared p(
      RenumberedDeck(ScrambledNumbers(), Ordered100().checked.builds[0]->state, "1E-6"));
  Run(state, p);
}

/// One iteration's kernels on a prepared deck: residual, tangent, factorisation, solve.
struct Kernel {
  explicit Kernel(const Prepared& p) {
    if (!p.ok) return;
    seadyn::solve::StaticContext context;
    seadyn::solve::Summary failure;
    problem = seadyn::solve::CreateForceModel(p.checked.builds[0]->model,
                                              p.checked.deck.problems[0].saos[0], context,
                                              p.checked.builds[0]->state, &failure);
    if (!problem) return;
    k = problem->MakeTangentMatrix();
    solver.Analyze(k);
    x = problem->start_positions();
    r.resize(x.size());
    dx.resize(x.size());
    options.dummy_tensions = true;
  }
  /// False when a piece failed.
  bool Iterate() {
    return problem->Residual(1.0, x, &r) && problem->Tangent(1.0, x, options, &k) &&
           solver.Factorize(k).ok() && solver.Solve(r, &dx);
  }
  std::optional<seadyn::solve::ForceModel> problem;
  seadyn::solve::SparseMatrix k;
  seadyn::solve::SparseSolver solver;
  seadyn::solve::TangentOptions options;
  Eigen::VectorXd x, r, dx;
};

void BM_IterationKernel(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Prepared p(CatenaryDeck(n, "1E-6"));
  Kernel kernel(p);
  if (!kernel.problem) {
    state.SkipWithError("setup failed");
    return;
  }
  for (auto _ : state) {
    if (!kernel.Iterate()) {
      state.SkipWithError("an iteration kernel failed");
      return;
    }
    benchmark::DoNotOptimize(kernel.dx.data());
  }
  state.counters["ns_per_element"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_Catenary1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CatenaryIteration)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IterationKernel)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Catenary100Ordered)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Catenary100Scrambled)->Unit(benchmark::kMicrosecond);

/// Process CPU time (s): the machine is shared, so CPU time, not wall time, is what the
/// tables report (Google Benchmark's "CPU" column likewise).
double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

/// Minor page faults of the process so far (first touches of fresh memory).
long MinorFaults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Median CPU time (s) of `repeats` solves, the iteration count and the median page faults.
struct Timing {
  double seconds = 0.0;
  int iterations = -1;
  double faults = 0.0;
};
Timing Time(const Prepared& p, int repeats) {
  std::vector<double> t, f;
  Timing out;
  for (int i = 0; i < repeats; ++i) {
    const long f0 = MinorFaults();
    const double t0 = CpuSeconds();
    const seadyn::solve::StaticResult r = p.Solve();
    t.push_back(CpuSeconds() - t0);
    f.push_back(static_cast<double>(MinorFaults() - f0));
    out.iterations =
        r.summary.status == seadyn::solve::SolveStatus::kConverged ? r.summary.iterations : -1;
  }
  out.seconds = Median(t);
  out.faults = Median(f);
  return out;
}

/// The table: per element count the setup (ForceModel::Create, the tangent pattern
/// and SparseSolver::Analyze, as SolveStatic does them), one MNR iteration's kernels, the MNR
/// iterations and the whole solve (LINE guess to RERR = 1e-6), with its page faults.
void PrintScalingTable(const char* title) {
  std::printf("\n%s\n", title);
  // iter: one iteration's kernels (residual, tangent, factorisation, solve); solve/it: (whole
  // solve − setup) / MNR iterations, the output frames included (MNR re-forms the tangent only
  // when it must, so this can be below "iter").
  std::printf("%8s %9s %9s %9s %5s %9s %11s %10s %10s %11s %9s\n", "elements", "setup ms",
              "iter ms", "solve/it", "iters", "solve ms", "setup us/el", "iter us/el", "s/it us/el",
              "solve us/el", "faults/el");
  for (int n : {100, 1000, 10000, 100000}) {
    const Prepared p(CatenaryDeck(n, "1E-6"));
    if (!p.ok) {
      std::printf("%8d  deck error\n", n);
      continue;
    }
    const int repeats = n >= 100000 ? 5 : n >= 10000 ? 11 : 41;
    std::vector<double> setup, iteration;
    bool ok = true;
    for (int i = 0; i < repeats && ok; ++i) {
      const double t0 = CpuSeconds();
      Kernel kernel(p);
      setup.push_back(CpuSeconds() - t0);
      if (!kernel.problem) {
        ok = false;
        break;
      }
      for (int j = 0; j < 3 && ok; ++j) {
        const double t1 = CpuSeconds();
        ok = kernel.Iterate();
        iteration.push_back(CpuSeconds() - t1);
      }
    }
    const Timing solve = Time(p, repeats);
    if (!ok || solve.iterations <= 0) {
      std::printf("%8d  failed\n", n);
      continue;
    }
    const double ts = Median(setup), ti = Median(iteration);
    const double per = (solve.seconds - ts) / solve.iterations;
    std::printf("%8d %9.3f %9.4f %9.4f %5d %9.3f %11.3f %10.3f %10.3f %11.3f %9.3f\n", n, 1e3 * ts,
                1e3 * ti, 1e3 * per, solve.iterations, 1e3 * solve.seconds, 1e6 * ts / n,
                1e6 * ti / n, 1e6 * per / n, 1e6 * solve.seconds / n, solve.faults / n);
  }
}

void PrintTables() {
  PrintScalingTable(
      "Static MNR, elastic catenary from its LINE guess to RERR = 1e-6 (median process CPU "
      "time), glibc's default allocator");
  // glibc returns large freed blocks to the system (mmap above a dynamic threshold, heap
  // trimming), so a repeated large solve touches fresh pages every time while a small one
  // reuses its memory: keep freed memory in the process for the second table (the algorithm's
  // own cost, every size alike).
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  PrintScalingTable(
      "The same with freed memory kept in the process (mallopt M_MMAP_THRESHOLD 1 GiB, no "
      "trimming): no page faults after the first repetition");
  std::vector<int> identity(101);
  std::iota(identity.begin(), identity.end(), 1);
  const Prepared ordered(RenumberedDeck(identity, Ordered100().checked.builds[0]->state, "1E-6"));
  const Prepared scrambled(
      RenumberedDeck(ScrambledNumbers(), Ordered100().checked.builds[0]->state, "1E-6"));
  if (ordered.ok && scrambled.ok) {
    const Timing to = Time(ordered, 101);
    const Timing ts = Time(scrambled, 101);
    std::printf(
        "\n100-element catenary: ordered %.1f us (%d iterations), scrambled %.1f us (%d "
        "iterations), ratio scrambled/ordered %.3f (acceptance: within 20 %%)\n",
        1e6 * to.seconds, to.iterations, 1e6 * ts.seconds, ts.iterations, ts.seconds / to.seconds);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  PrintTables();
  return 0;
}
