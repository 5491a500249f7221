// The OrcaFlex chain: the three chain moorings of the OrcaFlex reference data in
// test/solve/reference/orcaflex-chain under the fairlead heave A1 (2 m) and A2 (5 m), period
// 10 s, added mass normal to the line (MassMatrixKind::kLumpedBlock; the reference README's
// tangential C_A is 0): the maximum and minimum fairlead tensions over OrcaFlex's 20 s within
// 3 % of OrcaFlex's.
//  - With the reference README's model (the seabed a rigid bottom limit, C_N 1.37 and C_T 2.01
//    about d, user drag model DRAG 1): met for A1 at all three depths; A2 is printed and only
//    sanity-checked (see below; doc/known-issues.md).
//  - With the reference's own model (ReferenceModelWithinThreePercent: the seabed elastic and
//    frictional, OrcaFlex's chain drag): met for A1 and A2 at all three depths.
// The fairlead tension is the force the line applies to the fairlead (the reaction at the
// moved node, its half-segment weight and inertia included, as the static reference test
// takes it).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "../sao_shims.h"
#include "dynamics_test_util.h"
#include "orcaflex_chain_deck.h"

namespace seadyn::solve {
namespace {

using dyntest::Join;
using dyntest::Load;
using orcaflex::ChainCase;
using orcaflex::ChainDeck;
using orcaflex::kChainCases;

struct Extremes {
  double min_kn = 0.0;
  double max_kn = 0.0;
  int steps = 0;
  long iterations = 0;  ///< Newton iterations, all steps
  long reductions = 0;  ///< step reductions
  bool ok = false;
  double iterations_per_step() const {
    return static_cast<double>(iterations) / std::max(steps, 1);
  }
};

std::string ReferencePath(const ChainCase& c, const char* motion) {
  return std::string(SEADYN_SOURCE_DIR) + "/test/solve/reference/orcaflex-chain/" + c.name +
         "_Chain_ZZP1_" + motion + ".txt";
}

/// OrcaFlex's fairlead tension extremes (kN) of case `c` under `motion` ("A1", "A2").
struct Reference {
  double min_kn = 0.0;
  double max_kn = 0.0;
  bool ok = false;  ///< the file was read
};

Reference ReadExtremes(const ChainCase& c, const char* motion) {
  Reference out;
  std::vector<double> t, ref;
  if (!orcaflex::ReadReference(ReferencePath(c, motion), &t, &ref) || ref.empty()) return out;
  out.min_kn = *std::min_element(ref.begin(), ref.end());
  out.max_kn = *std::max_element(ref.begin(), ref.end());
  out.ok = true;
  return out;
}

/// Runs DEAD then the DYN from −10 s to 20 s and takes the fairlead tension extremes over
/// [0, 20] s (the reaction at the fairlead after every step).
/// A variation of the integrator: HHT α (`alpha`, with γ = 1/2 − α and β = (1 − α)²/4).
struct Variant {
  double alpha = 0.0;
};

Extremes RunChain(const ChainCase& c, double amplitude, DynamicMethod method, double dt,
                  const Variant& var = {}, const orcaflex::ChainModel& model = {}) {
  Extremes out;
  const char* solu = method == DynamicMethod::kDim ? "SOLU,DIM" : "SOLU,RFB,,1e-4,-1e-5,W13,30";
  const std::string text = ChainDeck(c, amplitude, solu, dt, 20.0, 0.1, model);
  auto cs = Load(text);
  if (!cs->built) return out;
  StaticContext sctx;
  const StaticResult dead = SolveStatic(cs->model(), cs->sao(0), sctx, cs->built->state);
  EXPECT_FALSE(dead.summary.failed()) << Join(dead.summary.messages);
  if (dead.summary.failed()) return out;
  DynamicOptions o = DynamicOptionsOf(cs->sao(1));
  o.mass.kind = MassMatrixKind::kLumpedBlock;
  if (var.alpha != 0.0) {
    o.alpha = var.alpha;
    o.gamma = 0.5 - var.alpha;
    o.beta = 0.25 * (1.0 - var.alpha) * (1.0 - var.alpha);
  }
  model::State state = dead.state;
  Summary failure;
  DynamicContext ctx;
  std::optional<Stepper> st = CreateStepper(cs->model(), &cs->sao(1), o, ctx, &state, &failure);
  EXPECT_TRUE(st) << Join(failure.messages);
  if (!st) return out;
  const int fair = (model.segments > 0 ? model.segments : c.segments) + 1;
  out.min_kn = 1e300;
  out.max_kn = -1e300;
  while (state.time < 20.0 - 1e-9) {
    const StepReport r = st->Step(&state, 20.0 - state.time);
    EXPECT_FALSE(r.failed()) << Join(r.messages);
    if (r.failed()) return out;
    ++out.steps;
    out.iterations += r.iterations;
    out.reductions += r.reductions;
    if (state.time < -1e-9) continue;
    for (const Reaction& rc : st->Reactions(state)) {
      if (rc.node.number != fair) continue;
      const double t_kn = rc.force.norm() / 1e3;
      out.min_kn = std::min(out.min_kn, t_kn);
      out.max_kn = std::max(out.max_kn, t_kn);
    }
  }
  out.ok = true;
  return out;
}

TEST(DynamicsOrcaflex, FairleadTensionExtremesWithinThreePercent) {
  std::printf("\nOrcaFlex chain, fairlead tension extremes over 0-20 s (kN)\n");
  std::printf("%-7s %-3s %-8s %9s %9s %9s %9s %7s %7s %6s\n", "case", "mot", "method", "OF min",
              "min", "OF max", "max", "dmin", "dmax", "steps");
  for (const ChainCase& c : kChainCases) {
    for (const auto& [motion, amplitude] :
         {std::pair<const char*, double>{"A1", 2.0}, {"A2", 5.0}}) {
      const Reference of = ReadExtremes(c, motion);
      ASSERT_TRUE(of.ok) << ReferencePath(c, motion);
      const double ref_min = of.min_kn, ref_max = of.max_kn;
      for (DynamicMethod method : {DynamicMethod::kNewmarkIterated}) {
        // A2 at Δt 0.01 s: on this model (tension-only elements slackening on a rigid,
        // frictionless bottom, no damping of the axial modes) the trapezoidal rule's energy
        // error at the slack/taut switches makes WD0050's A2 grow without bound at Δt 0.02 s
        // and above (doc/known-issues.md).
        const Extremes e = RunChain(c, amplitude, method, amplitude == 2.0 ? 0.05 : 0.01);
        ASSERT_TRUE(e.ok) << c.name << " " << motion;
        std::printf("%-7s %-3s %-8s %9.1f %9.1f %9.1f %9.1f %+6.2f%% %+6.2f%% %6d\n", c.name,
                    motion, std::string(ToString(method)).c_str(), ref_min, e.min_kn, ref_max,
                    e.max_kn, 100.0 * (e.min_kn / ref_min - 1.0),
                    100.0 * (e.max_kn / ref_max - 1.0), e.steps);
        if (amplitude == 2.0) {
          EXPECT_NEAR(e.max_kn / ref_max, 1.0, 0.03) << c.name << " " << motion;
          EXPECT_NEAR(e.min_kn / ref_min, 1.0, 0.03) << c.name << " " << motion;
        } else {
          // A2 (5 m) with the README model: not within 3 % (the range comes out wider than
          // OrcaFlex's: lower minimum, higher maximum; the frictionless grounded chain goes
          // slack near the bottom of the heave and snaps). ReferenceModelWithinThreePercent
          // meets it with the reference's own seabed and drag. Only sanity is asserted here.
          EXPECT_LT(e.min_kn, ref_min * 1.5) << c.name << " " << motion;
          EXPECT_GT(e.max_kn, ref_max * 0.9) << c.name << " " << motion;
          EXPECT_LT(e.max_kn, ref_max * 1.5) << c.name << " " << motion;
        }
      }
    }
  }
}

// The reference's own model: the seabed elastic and frictional as OrcaFlex's is (LIMI words
// 6 to 9 with the parameters of MoorDyn's replica of this case, orcaflex::kMoordynSeabed),
// OrcaFlex's chain drag (orcaflex::kOrcaflexDrag: C_N 1.333, C_T 0.639 about d; the reference
// README's 2.01 is MoorDyn's convention), 2.5 m elements (4 times MoorDyn's segment count), a
// 30 s run-in (10 s ramp, then 20 s at full amplitude: with a 10 s run-in the window still
// holds the start transient, 1137.6 kN at t = 0 against a periodic 1106.3 at 10 s and 20 s
// in WD0050 A1), Δt 0.05 s. Every extreme, A1 and A2 at all three depths, within 3 % of
// OrcaFlex's. The element length is what the 50 m A2 minimum needs: the chain, grounded part
// included, goes nearly slack at the bottom of the heave, and that minimum converges slowly
// with the mesh (doc/validation.md); every other extreme moves by less than 1 % from 5 m
// elements to 2.5 m.
/// The reference's model (above) of case `c`: 2.5 m elements.
orcaflex::ChainModel ReferenceModel(const ChainCase& c) {
  orcaflex::ChainModel model;
  model.drag = orcaflex::kOrcaflexDrag;
  model.seabed = orcaflex::kMoordynSeabed;
  model.run_in = 30.0;
  model.segments = static_cast<int>(std::lround(c.length / 2.5));
  return model;
}

TEST(DynamicsOrcaflex, ReferenceModelWithinThreePercent) {
  std::printf(
      "\nOrcaFlex chain, the reference's model (elastic frictional seabed, OrcaFlex chain"
      " drag, 2.5 m elements, 30 s run-in), fairlead tension extremes over 0-20 s (kN)\n");
  std::printf("%-7s %-3s %9s %9s %9s %9s %7s %7s\n", "case", "mot", "OF min", "min", "OF max",
              "max", "dmin", "dmax");
  for (const ChainCase& c : kChainCases) {
    const orcaflex::ChainModel model = ReferenceModel(c);
    for (const auto& [motion, amplitude] :
         {std::pair<const char*, double>{"A1", 2.0}, {"A2", 5.0}}) {
      const Reference of = ReadExtremes(c, motion);
      ASSERT_TRUE(of.ok) << ReferencePath(c, motion);
      const double ref_min = of.min_kn, ref_max = of.max_kn;
      const Extremes e = RunChain(c, amplitude, DynamicMethod::kNewmarkIterated, 0.05, {}, model);
      ASSERT_TRUE(e.ok) << c.name << " " << motion;
      std::printf("%-7s %-3s %9.1f %9.1f %9.1f %9.1f %+6.2f%% %+6.2f%%\n", c.name, motion, ref_min,
                  e.min_kn, ref_max, e.max_kn, 100.0 * (e.min_kn / ref_min - 1.0),
                  100.0 * (e.max_kn / ref_max - 1.0));
      EXPECT_NEAR(e.max_kn / ref_max, 1.0, 0.03) << c.name << " " << motion;
      EXPECT_NEAR(e.min_kn / ref_min, 1.0, 0.03) << c.name << " " << motion;
    }
  }
}

TEST(DynamicsOrcaflex, ReferenceModelTrapezoidalAtCoarseStepWithoutReductions) {
  // The trapezoidal rule (α 0, no numerical damping) at Δt 0.1 s on the reference's model: the
  // damped semi-smooth Newton iteration converges at every step (no step reduction, from the
  // run-in's start at −30 s to 20 s), every extreme within 3 % of OrcaFlex's.
  std::printf("\nthe reference's model, trapezoidal rule, dt 0.1 s\n");
  for (const ChainCase& c : kChainCases) {
    const orcaflex::ChainModel model = ReferenceModel(c);
    for (const auto& [motion, amplitude] :
         {std::pair<const char*, double>{"A1", 2.0}, {"A2", 5.0}}) {
      const Reference of = ReadExtremes(c, motion);
      ASSERT_TRUE(of.ok) << ReferencePath(c, motion);
      const double ref_min = of.min_kn, ref_max = of.max_kn;
      const Extremes e = RunChain(c, amplitude, DynamicMethod::kNewmarkIterated, 0.1, {}, model);
      ASSERT_TRUE(e.ok) << c.name << " " << motion;
      std::printf(
          "%-7s %-3s min %+6.2f%% max %+6.2f%% steps %d iterations a step %.2f"
          " reductions %ld\n",
          c.name, motion, 100.0 * (e.min_kn / ref_min - 1.0), 100.0 * (e.max_kn / ref_max - 1.0),
          e.steps, e.iterations_per_step(), e.reductions);
      EXPECT_EQ(e.reductions, 0) << c.name << " " << motion;
      EXPECT_EQ(e.steps, 500) << c.name << " " << motion;  // 50 s at 0.1 s
      EXPECT_NEAR(e.max_kn / ref_max, 1.0, 0.03) << c.name << " " << motion;
      EXPECT_NEAR(e.min_kn / ref_min, 1.0, 0.03) << c.name << " " << motion;
    }
  }
}

TEST(DynamicsOrcaflex, ShippedSeabedDeckIsTheReferenceModel) {
  // config/decks/orcaflex_chain_seabed.sdn is WD0050 A2 of ReferenceModelWithinThreePercent
  // (outputs every 0.5 s) with a comment block: the same deck, record for record.
  std::ifstream in(std::string(SEADYN_SOURCE_DIR) + "/config/decks/orcaflex_chain_seabed.sdn");
  ASSERT_TRUE(in);
  std::string shipped, line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '*') continue;
    shipped += line + "\n";
  }
  const ChainCase& c = kChainCases[0];
  EXPECT_EQ(shipped,
            ChainDeck(c, 5.0, "SOLU,RFB,,1e-4,-1e-5,W13,30", 0.05, 20.0, 0.5, ReferenceModel(c)));
}

TEST(DynamicsOrcaflex, MoordynDefaultSeabedRuns) {
  // MoorDyn's default seabed (kBot 3e6 Pa/m, cBot 3e5 Pa·s/m) with friction on the 50 m A2:
  // with the dashpot's share in the friction's normal force the Newton iteration stalled 14.4 s
  // into the run (DIVERGING NONLINEAR ITERATION at every step size); the friction takes the
  // spring's bearing force only.
  orcaflex::ChainModel model = ReferenceModel(kChainCases[0]);
  model.seabed = "3e6,3e5,0.5,0.005";
  model.segments = 82;
  const Extremes e =
      RunChain(kChainCases[0], 5.0, DynamicMethod::kNewmarkIterated, 0.05, {}, model);
  ASSERT_TRUE(e.ok);
  std::printf("WD0050 A2, MoorDyn's default seabed: min %.1f max %.1f kN\n", e.min_kn, e.max_kn);
  EXPECT_GT(e.min_kn, 0.0);
  EXPECT_LT(e.max_kn, 1.5 * 1563.7);
}

TEST(DynamicsOrcaflex, BenchConfigurationIsWithinThreePercent) {
  // The configurations test/bench/dynamics_bench.cc times for its speed figures (MoorDyn's
  // replica model at Δt 0.1 s: BM_NewmarkCoarse, the trapezoidal rule, and BM_NewmarkHht, HHT
  // α −0.05): A1's fairlead extremes within 3 %, with no step reduction, so that the speed is
  // measured at the required accuracy.
  for (const double alpha : {0.0, -0.05}) {
    for (const ChainCase& c : kChainCases) {
      const Reference of = ReadExtremes(c, "A1");
      ASSERT_TRUE(of.ok) << ReferencePath(c, "A1");
      const double ref_min = of.min_kn, ref_max = of.max_kn;
      Variant var;
      var.alpha = alpha;
      const Extremes e = RunChain(c, 2.0, DynamicMethod::kNewmarkIterated, 0.1, var,
                                  orcaflex::MoordynReplicaModel());
      ASSERT_TRUE(e.ok) << c.name;
      std::printf(
          "%-7s A1 MoorDyn's replica, alpha %5.2f, dt 0.1: min %+6.2f%% max %+6.2f%%"
          " (%d steps, %.2f iterations a step, %ld reductions)\n",
          c.name, alpha, 100.0 * (e.min_kn / ref_min - 1.0), 100.0 * (e.max_kn / ref_max - 1.0),
          e.steps, e.iterations_per_step(), e.reductions);
      EXPECT_EQ(e.reductions, 0) << c.name << " alpha " << alpha;
      EXPECT_NEAR(e.max_kn / ref_max, 1.0, 0.03) << c.name << " alpha " << alpha;
      EXPECT_NEAR(e.min_kn / ref_min, 1.0, 0.03) << c.name << " alpha " << alpha;
    }
  }
}

}  // namespace
}  // namespace seadyn::solve
