// Benchmarks of the time-domain integrators: the OrcaFlex chain moorings of the OrcaFlex
// reference data in test/solve/reference/orcaflex-chain as MoorDyn's replica models them
// (orcaflex::MoordynReplicaModel: MoorDyn's drag and elastic frictional seabed, its 41, 76 and
// 170 segments of 10 m), under the A1 heave (2 m, 10 s) ramped in over 10 s of a 30 s run-in
// and continued for 3600 s of simulated time from the DEAD equilibrium:
//  - BM_NewmarkCoarse/N: iterated implicit Newmark (ours), trapezoidal rule (β 1/4, γ 1/2), at
//    Δt = 0.1 s, RERR 1e-4, DERR −1e-5, at the accuracy test/solve/dynamics_orcaflex_test.cc
//    (BenchConfigurationIsWithinThreePercent) checks;
//  - BM_Newmark/N: the same at Δt = 0.05 s;
//  - BM_NewmarkHht/N (the speed figure, checked by the same test), BM_NewmarkHhtFine/N: at
//    Δt = 0.1 / 0.05 s with HHT α = −0.05 (ALPNEW; γ = 1/2 − α, β = (1 − α)²/4), the small
//    numerical damping of the unresolved axial modes (EA/l ≈ 1.7e8 N/m against
//    M/(βΔt²) ≈ 6e6 N/m);
//  - BM_Dim/N: DIM at its own estimated stable step (DT ≤ 0);
// each reported as the real-time factor (counter rt_factor = simulated / CPU seconds), with the
// step count, µs a step, Newton/corrector iterations a step and step reductions. Setup
// (reading, DEAD, Create) is outside the timed region. Untimed, each configuration is also run
// from −30 s to 20 s and the fairlead tension extremes over 0-20 s are compared with
// OrcaFlex's (counters dmin_pct, dmax_pct: the accuracy the speed is measured at; omitted when
// the reference files are not found: set SEADYN_SOURCE_DIR to the source tree).
//
// Live stepping: BM_LiveTether/N
// does what seadyn_node does on test/ros/decks/tether_N.sdn (N = 100, 1000) under
// scripts/demo_figures: the deck's DEAD, then its DYN with the iterated Newmark (the node's
// default solver), stepped by Stepper::AdvanceTo in calls of 0.02 s (one per 50 Hz publish) with
// node 1 moved as the demo driver's Odometry moves it (1 m/s along −X from rest, a 30° turn over
// 10-15 s; velocity from the twist, acceleration by differencing successive velocities, as the
// node does) and the payout end at node 1 paying out 0.2 m/s over 5-10 s (live growth, a new
// element per deck PAYO length). Counters: rt_factor = simulated / wall seconds of the
// AdvanceTo calls (what the node's diagnostics report; the machine's load counts),
// rt_factor_cpu = simulated / process CPU seconds, us_per_call, substeps, Newton iterations a
// call (mean, and largest after the first second), step reductions, the smallest step.
// BM_LiveTetherLagging/1000: the first 8 s with the inputs of a node lagging at 0.4× (the
// vehicle 2.5× further each call than its velocity says). SEADYN_BENCH_TRACE=1
// prints every call that did not take one step at DT (time, sub-steps, iterations, reductions,
// last Δt, first message).

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../sao_shims.h"
#include "../solve/orcaflex_chain_deck.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/reader.h"
#include "seadyn/model/builder.h"
#include "seadyn/solve/dynamics.h"
#include "seadyn/solve/static_solver.h"
#include "seadyn/solve/stepper.h"

namespace {

using seadyn::orcaflex::ChainCase;
using seadyn::orcaflex::kChainCases;
namespace solve = seadyn::solve;

constexpr double kSimulated = 3600.0;  // s after the run-in

struct Prepared {
  seadyn::deck::Deck deck;
  std::optional<seadyn::model::BuildResult> built;
  seadyn::model::State equilibrium;
  bool ok = false;
};

Prepared Prepare(const ChainCase& c, const std::string& solu, double dt, double tmax) {
  Prepared p;
  seadyn::deck::Diagnostics diags("bench.sdn");
  p.deck =
      seadyn::deck::ReadDeck(seadyn::orcaflex::ChainDeck(c, 2.0, solu, dt, tmax, 10.0,
                                                         seadyn::orcaflex::MoordynReplicaModel()),
                             &diags);
  if (p.deck.problems.empty()) return p;
  p.built = seadyn::model::BuildModel(p.deck.problems[0].definition, &diags);
  if (!p.built) return p;
  solve::StaticContext sctx;
  solve::StaticResult dead =
      solve::SolveStatic(p.built->model, p.deck.problems[0].saos[0], sctx, p.built->state);
  if (dead.summary.failed()) return p;
  p.equilibrium = dead.state;
  p.ok = true;
  return p;
}

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

/// The integrator's configuration.
struct Config {
  solve::DynamicMethod method = solve::DynamicMethod::kNewmarkIterated;
  double alpha = 0.0;  // HHT α (ALPNEW); γ = 1/2 − α, β = (1 − α)²/4 when not 0
};

/// The stepping statistics of one run.
struct RunStats {
  double cpu = 0.0;  // s
  long steps = 0;
  long iterations = 0;
  long reductions = 0;
  double min_kn = 1e300;  // fairlead tension extremes over [0, 20] s (with_extremes)
  double max_kn = -1e300;
};

std::optional<solve::Stepper> MakeStepper(const Prepared& p, const Config& cfg,
                                          seadyn::model::State* state) {
  const seadyn::deck::Sao& sao = p.deck.problems[0].saos[1];
  solve::DynamicOptions o = solve::DynamicOptionsOf(sao);
  o.method = cfg.method;
  o.mass.kind = solve::MassMatrixKind::kLumpedBlock;
  if (cfg.alpha != 0.0) {
    o.alpha = cfg.alpha;
    o.gamma = 0.5 - cfg.alpha;
    o.beta = 0.25 * (1.0 - cfg.alpha) * (1.0 - cfg.alpha);
    o.beta_given = true;
  }
  *state = p.equilibrium;
  solve::Summary failure;
  solve::DynamicContext ctx;
  return solve::CreateStepper(p.built->model, &sao, o, ctx, state, &failure);
}

/// Steps from the run-in's start to `t_end`. With `fairlead` > 0 (untimed accuracy pass) it records
/// the fairlead tension extremes over [0, 20] s after every step.
bool RunOnce(const Prepared& p, const Config& cfg, double t_end, int fairlead, RunStats* out) {
  seadyn::model::State state;
  std::optional<solve::Stepper> st = MakeStepper(p, cfg, &state);
  if (!st) return false;
  *out = RunStats{};
  const double t0 = CpuSeconds();
  while (state.time < t_end - 1e-9) {
    const solve::StepReport r = st->Step(&state, t_end - state.time);
    if (r.failed()) return false;
    ++out->steps;
    out->iterations += r.iterations;
    out->reductions += r.reductions;
    if (fairlead > 0 && state.time >= -1e-9 && state.time <= 20.0 + 1e-9) {
      for (const solve::Reaction& rc : st->Reactions(state)) {
        if (rc.node.number != fairlead) continue;
        out->min_kn = std::min(out->min_kn, rc.force.norm() / 1e3);
        out->max_kn = std::max(out->max_kn, rc.force.norm() / 1e3);
      }
    }
  }
  out->cpu = CpuSeconds() - t0;
  return true;
}

/// Where the source tree may be: $SEADYN_SOURCE_DIR, this file's tree, then the working
/// directory and its parents (the reference files and decks are read from there).
std::vector<std::string> SourceRoots() {
  std::vector<std::string> roots;
  if (const char* env = std::getenv("SEADYN_SOURCE_DIR")) roots.emplace_back(env);
  const std::string here = __FILE__;  // .../test/bench/dynamics_bench.cc
  const std::size_t cut = here.rfind("test/bench/");
  if (cut != std::string::npos) roots.push_back(here.substr(0, cut));
  roots.emplace_back(".");
  roots.emplace_back("..");
  roots.emplace_back("../..");
  return roots;
}

/// OrcaFlex's fairlead tension extremes (kN) of case `c`, A1; false when the file is missing.
bool ReferenceExtremes(const ChainCase& c, double* min_kn, double* max_kn) {
  for (const std::string& root : SourceRoots()) {
    std::vector<double> t, ref;
    const std::string path =
        root + "/test/solve/reference/orcaflex-chain/" + c.name + "_Chain_ZZP1_A1.txt";
    if (seadyn::orcaflex::ReadReference(path, &t, &ref)) {
      *min_kn = *std::min_element(ref.begin(), ref.end());
      *max_kn = *std::max_element(ref.begin(), ref.end());
      return true;
    }
  }
  return false;
}

void Bench(benchmark::State& bs, const Config& cfg, const std::string& solu, double dt) {
  const ChainCase& c = kChainCases[bs.range(0)];
  // The accuracy pass: the 30 s of the OrcaFlex comparison (its own deck, TMAX 20 s).
  {
    const Prepared short_run = Prepare(c, solu, dt, 20.0);
    RunStats acc;
    double ref_min = 0.0, ref_max = 0.0;
    if (short_run.ok && RunOnce(short_run, cfg, 20.0, c.segments + 1, &acc) &&
        ReferenceExtremes(c, &ref_min, &ref_max)) {
      bs.counters["dmin_pct"] = 100.0 * (acc.min_kn / ref_min - 1.0);
      bs.counters["dmax_pct"] = 100.0 * (acc.max_kn / ref_max - 1.0);
    }
  }
  const Prepared p = Prepare(c, solu, dt, kSimulated);
  if (!p.ok) {
    bs.SkipWithError("setup failed");
    return;
  }
  RunStats run;
  for (auto _ : bs) {
    if (!RunOnce(p, cfg, kSimulated, 0, &run)) {
      bs.SkipWithError("run failed");
      return;
    }
  }
  const double steps = static_cast<double>(std::max(run.steps, 1L));
  const double run_in = seadyn::orcaflex::MoordynReplicaModel().run_in;
  bs.counters["rt_factor"] = (kSimulated + run_in) / run.cpu;
  bs.counters["steps"] = static_cast<double>(run.steps);
  bs.counters["us_per_step"] = 1e6 * run.cpu / steps;
  bs.counters["it_per_step"] = static_cast<double>(run.iterations) / steps;
  bs.counters["reductions"] = static_cast<double>(run.reductions);
  bs.SetLabel(c.name);
}

constexpr const char* kNewmarkSolu = "SOLU,RFB,,1e-4,-1e-5,W13,30";

void BM_Newmark(benchmark::State& bs) { Bench(bs, Config{}, kNewmarkSolu, 0.05); }
void BM_NewmarkCoarse(benchmark::State& bs) { Bench(bs, Config{}, kNewmarkSolu, 0.1); }
void BM_NewmarkHht(benchmark::State& bs) {
  Bench(bs, Config{solve::DynamicMethod::kNewmarkIterated, -0.05}, kNewmarkSolu, 0.1);
}
void BM_NewmarkHhtFine(benchmark::State& bs) {
  Bench(bs, Config{solve::DynamicMethod::kNewmarkIterated, -0.05}, kNewmarkSolu, 0.05);
}
void BM_Dim(benchmark::State& bs) {
  Bench(bs, Config{solve::DynamicMethod::kDim, 0.0}, "SOLU,DIM", 0.0);
}

// ---------------------------------------------------------------------------------------------
// Live stepping of the node's tether decks.

constexpr double kLiveDt = 0.02;       // s, one AdvanceTo per 50 Hz publish
constexpr double kLiveSeconds = 20.0;  // simulated
constexpr double kTowSpeed = 1.0;      // m/s (scripts/demo_figures: speed:=1.0)
constexpr double kTurnStart = 10.0, kTurnDuration = 5.0, kTurnDeg = 30.0;  // demo driver
constexpr double kPayoutRate = 0.2, kPayoutStart = 5.0, kPayoutDuration = 5.0;

/// Reads `relative` (a path in the source tree), or returns false.
bool ReadSourceFile(const std::string& relative, std::string* text) {
  for (const std::string& root : SourceRoots()) {
    std::ifstream in(root + "/" + relative);
    if (!in) continue;
    std::ostringstream ss;
    ss << in.rdbuf();
    *text = ss.str();
    return true;
  }
  return false;
}

/// The node's start-up on a deck: its DEAD/LIVE SAOs up to the first DYN, then the DYN's
/// options as LiveModel sets them (iterated Newmark, live growth, no end).
struct LiveSetup {
  seadyn::deck::Deck deck;
  std::optional<seadyn::model::BuildResult> built;
  seadyn::model::State state;
  const seadyn::deck::Sao* dyn = nullptr;
  solve::DynamicOptions options;
  bool ok = false;
};

bool PrepareLive(const std::string& deck_path, LiveSetup* p) {
  std::string text;
  if (!ReadSourceFile(deck_path, &text)) return false;
  seadyn::deck::Diagnostics diags(deck_path);
  p->deck = seadyn::deck::ReadDeck(text, &diags);
  if (diags.has_errors() || p->deck.problems.empty()) return false;
  const seadyn::deck::Problem& prob = p->deck.problems[0];
  p->built = seadyn::model::BuildModel(prob.definition, &diags);
  if (!p->built) return false;
  p->state = p->built->state;
  for (const seadyn::deck::Sao& sao : prob.saos) {
    if (sao.type == seadyn::deck::SaoType::kDyn) {
      p->dyn = &sao;
      break;
    }
    if (sao.type != seadyn::deck::SaoType::kDead && sao.type != seadyn::deck::SaoType::kLive) {
      continue;
    }
    solve::StaticContext sctx;
    solve::StaticResult r = solve::SolveStatic(p->built->model, sao, sctx, p->state);
    if (r.summary.failed()) return false;
    p->state = std::move(r.state);
  }
  if (p->dyn == nullptr) return false;
  p->state.time = 0.0;
  p->options = solve::DynamicOptionsOf(*p->dyn).WithMethod(solve::DynamicMethod::kNewmarkIterated);
  p->options.payout.grow_without_reserve = true;
  p->options.tmax = 1e30;
  p->ok = true;
  return true;
}

/// The demo driver's tow point: 1 m/s along −X from rest, turning by kTurnDeg over the turn.
struct TowDriver {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d previous_velocity = Eigen::Vector3d::Zero();
  bool has_sample = false;

  /// The Odometry sample at time t (the driver integrates x += v·Δt at its own rate).
  void Advance(double t, double dt) {
    const double u = std::clamp((t - kTurnStart) / kTurnDuration, 0.0, 1.0);
    const double heading = M_PI - kTurnDeg * M_PI / 180.0 * (3 * u * u - 2 * u * u * u);
    previous_velocity = velocity;
    velocity = kTowSpeed * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
    position += velocity * dt;
  }
  /// The node's differenced acceleration (zero for the first sample).
  Eigen::Vector3d acceleration(double dt) const {
    return has_sample ? Eigen::Vector3d((velocity - previous_velocity) / dt)
                      : Eigen::Vector3d::Zero();
  }
};

struct LiveStats {
  double wall = 0.0;  // s in AdvanceTo
  double cpu = 0.0;   // process CPU s in AdvanceTo
  double simulated = 0.0;
  long calls = 0, substeps = 0, iterations = 0, reductions = 0, rebuilt = 0;
  int max_iterations = 0;  // in one call, after the first second
  double min_dt = 1e300;
  bool failed = false;
  std::string failure;
};

/// `drag` > 1: the inputs of a node that lags the vehicle by that factor (src/ros/node.cc before
/// its input fix: each call's position is the latest sample, drag·Δt of motion ahead, with the
/// sample's velocity): positions inconsistent with the velocities.
void RunLive(const LiveSetup& p, double seconds, bool trace, LiveStats* st, double drag = 1.0) {
  *st = LiveStats{};
  seadyn::model::State state = p.state;
  solve::Summary failure;
  solve::DynamicContext ctx;
  seadyn::model::SubanalysisContext resolve;
  resolve.label = "live DYN";
  std::optional<solve::Stepper> stepper =
      solve::CreateStepper(p.built->model, p.dyn, p.options, ctx, &state, &failure, resolve);
  if (!stepper) {
    st->failed = true;
    st->failure = failure.messages.empty() ? "Create failed" : failure.messages.back();
    return;
  }
  TowDriver drive;
  drive.position = state.positions.segment<3>(0);
  solve::StepInputs in;
  in.moved.resize(1);
  in.moved[0].node = 1;
  in.payout_rate.assign(1, 0.0);
  const long calls = std::lround(seconds / kLiveDt);
  for (long k = 0; k < calls; ++k) {
    const double t0 = state.time;
    const double target = static_cast<double>(k + 1) * kLiveDt;
    drive.Advance(t0, drag * kLiveDt);
    in.moved[0].position = drive.position;
    in.moved[0].velocity = drive.velocity;
    in.moved[0].acceleration = drive.acceleration(kLiveDt);
    drive.has_sample = true;
    const bool paying = t0 >= kPayoutStart - 1e-9 && t0 < kPayoutStart + kPayoutDuration - 1e-9;
    in.payout_rate[0] = paying ? kPayoutRate : 0.0;
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = CpuSeconds();
    const solve::StepReport r = stepper->AdvanceTo(target, in, &state);
    st->cpu += CpuSeconds() - c0;
    st->wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    ++st->calls;
    st->substeps += r.substeps;
    st->iterations += r.iterations;
    st->reductions += r.reductions;
    st->rebuilt += r.rebuilt ? 1 : 0;
    if (target > 1.0) st->max_iterations = std::max(st->max_iterations, r.iterations);
    if (r.substeps > 0) st->min_dt = std::min(st->min_dt, r.dt);
    if (trace && (r.substeps != 1 || r.reductions > 0 || r.failed())) {
      std::fprintf(stderr, "t %.2f substeps %d iterations %d reductions %d dt %.3g%s%s\n",
                   state.time, r.substeps, r.iterations, r.reductions, r.dt,
                   r.messages.empty() ? "" : " : ",
                   r.messages.empty() ? "" : r.messages.front().c_str());
    }
    if (r.failed()) {
      st->failed = true;
      st->failure = r.messages.empty() ? "step failed" : r.messages.back();
      break;
    }
  }
  st->simulated = state.time;
}

void LiveBench(benchmark::State& bs, double seconds, double drag) {
  const int elements = static_cast<int>(bs.range(0));
  LiveSetup p;
  if (!PrepareLive("test/ros/decks/tether_" + std::to_string(elements) + ".sdn", &p)) {
    bs.SkipWithError("deck not found or its DEAD failed (set SEADYN_SOURCE_DIR)");
    return;
  }
  const char* trace_env = std::getenv("SEADYN_BENCH_TRACE");
  const bool trace = trace_env != nullptr && trace_env[0] != '\0' && trace_env[0] != '0';
  LiveStats st;
  for (auto _ : bs) {
    RunLive(p, seconds, trace, &st, drag);
    if (st.failed) {
      bs.SkipWithError(st.failure.c_str());
      return;
    }
  }
  const double calls = static_cast<double>(std::max(st.calls, 1L));
  bs.counters["rt_factor"] = st.simulated / st.wall;
  bs.counters["rt_factor_cpu"] = st.simulated / st.cpu;
  bs.counters["us_per_call"] = 1e6 * st.wall / calls;
  bs.counters["substeps"] = static_cast<double>(st.substeps) / calls;
  bs.counters["it_per_call"] = static_cast<double>(st.iterations) / calls;
  bs.counters["max_it"] = st.max_iterations;
  bs.counters["reductions"] = static_cast<double>(st.reductions);
  bs.counters["min_dt"] = st.min_dt;
  bs.SetLabel("tether_" + std::to_string(elements) + ".sdn");
}

void BM_LiveTether(benchmark::State& bs) { LiveBench(bs, kLiveSeconds, 1.0); }
/// The node's inputs when it lagged at 0.4x (the vehicle 2.5x further each call than its
/// velocity says), the first 8 s (tow and payout start): how the stepper copes with them.
void BM_LiveTetherLagging(benchmark::State& bs) { LiveBench(bs, 8.0, 2.5); }

BENCHMARK(BM_Newmark)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_NewmarkCoarse)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_NewmarkHht)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_NewmarkHhtFine)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Dim)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_LiveTether)->Arg(100)->Arg(1000)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_LiveTetherLagging)->Arg(1000)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
