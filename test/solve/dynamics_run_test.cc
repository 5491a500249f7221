// SolveDynamic (include/seadyn/solve/dynamics.h): output and restart schedules, the
// bit-for-bit continuation from a restart point (the solver side), the divergence
// messages of section 10.3 ("bad runs"), INIT, IMPA and MOVE.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../sao_shims.h"
#include "dynamics_test_util.h"

namespace seadyn::solve {
namespace {

using dyntest::Join;
using dyntest::Load;

/// A hanging chain of 4 elements (node 1 fixed at the origin, −Y gravity, in vacuum), pulled
/// sideways at its end by a point load set 1 that ramps with TFUN 1, with Kelvin damping.
std::string ChainDeck(const std::string& dyn) {
  return "CHAIN;\nPROB\n5,4,-2,,,,9.81\n"
         "MATE\n1,,0.02,20,1,W8,0,1e4,1,5\n"
         "TFUN\n1,1,0,0,1,1\n"
         "NODE\n1,,0,0,0,1,1,1\n2,,0,-1,0,0,0,1\n5,1,0,-4,0,0,0,1\n"
         "ELEM\n1,1,2,,1,,,1\n4,4,5,,1,,1\n" +
         dyn + "END\n";
}

/// The DEAD equilibrium of the chain, then the DYN SAO (index 1) run from it.
struct Chain {
  std::unique_ptr<dyntest::Case> c;
  model::State equilibrium;
};

Chain MakeChain(const std::string& dyn) {
  Chain out;
  out.c = Load(ChainDeck("DEAD\nSOLU,,0.001,1e-10,1e-10\n" + dyn));
  if (!out.c->built) return out;
  StaticContext sctx;
  StaticResult dead = SolveStatic(out.c->model(), out.c->sao(0), sctx, out.c->built->state);
  EXPECT_FALSE(dead.summary.failed()) << Join(dead.summary.messages);
  out.equilibrium = dead.state;
  return out;
}

void ExpectBitwiseEqual(const model::State& a, const model::State& b) {
  EXPECT_EQ(a.time, b.time);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (int i = 0; i < a.positions.size(); ++i) {
    EXPECT_EQ(a.positions[i], b.positions[i]) << "component " << i;
    EXPECT_EQ(a.velocities[i], b.velocities[i]) << "component " << i;
    EXPECT_EQ(a.accelerations[i], b.accelerations[i]) << "component " << i;
  }
  for (int e = 0; e < a.tensions.size(); ++e) EXPECT_EQ(a.tensions[e], b.tensions[e]);
}

const char* const kDynWords = "LOAD,1,5,0,0,5\nLVAR,1\nTIME,0.01,2\nOUTP,,0.25\nSAVE,-1,0.5\n";

TEST(DynamicsRun, OutputAndRestartSchedule) {
  for (const char* method : {"DIM", "RFB"}) {
    Chain ch = MakeChain(std::string("DYN\nSOLU,") + method + "\n" + kDynWords);
    ASSERT_TRUE(ch.c->built);
    DynamicContext ctx;
    const DynamicResult r = SolveDynamic(ch.c->model(), ch.c->sao(1), ctx, ch.equilibrium);
    ASSERT_EQ(r.summary.status, SolveStatus::kCompleted) << Join(r.summary.messages);
    EXPECT_EQ(r.steps, 200);
    // Frames at 0, every 0.25 and the end (2.0 is both).
    ASSERT_EQ(r.frames.size(), 9u) << method;
    for (std::size_t i = 0; i < r.frames.size(); ++i) {
      EXPECT_NEAR(r.frames[i].load_factor, 0.25 * static_cast<double>(i), 1e-9);
    }
    // Restart points at 0.5, 1, 1.5, 2.
    ASSERT_EQ(r.restart_points.size(), 4u);
    EXPECT_NEAR(r.restart_points[1].time, 1.0, 1e-9);
    EXPECT_TRUE(r.state.positions.allFinite());
    EXPECT_GT(r.state.positions[12], 0.01);  // the end moved sideways (+X)
  }
}

TEST(DynamicsRun, ContinuationFromRestartPointIsBitForBit) {
  for (const char* method : {"DIM", "RFB", "RFB,,1e-8,1e-8,W13,20"}) {
    Chain ch = MakeChain(std::string("DYN\nSOLU,") + method + "\n" + kDynWords);
    ASSERT_TRUE(ch.c->built);
    DynamicContext ctx;
    const DynamicResult full = SolveDynamic(ch.c->model(), ch.c->sao(1), ctx, ch.equilibrium);
    ASSERT_EQ(full.summary.status, SolveStatus::kCompleted) << Join(full.summary.messages);
    ASSERT_GE(full.restart_points.size(), 2u);
    const model::State& point = full.restart_points[1];  // t = 1
    DynamicContext cont;
    cont.continuation = true;
    const DynamicResult rest = SolveDynamic(ch.c->model(), ch.c->sao(1), cont, point);
    ASSERT_EQ(rest.summary.status, SolveStatus::kCompleted) << Join(rest.summary.messages);
    SCOPED_TRACE(method);
    ExpectBitwiseEqual(rest.state, full.state);
    // The frames after the restart point match too (the continuation's first frame is the
    // restart point itself).
    ASSERT_EQ(rest.frames.size(), 5u);
    for (std::size_t i = 1; i < rest.frames.size(); ++i) {
      ExpectBitwiseEqual(rest.frames[i].state, full.frames[i + 4].state);
    }
  }
}

TEST(DynamicsRun, ContinuationAfterStepReductionsIsBitForBit) {
  // DT far above DIM's stable step: the run reduces and grows its step (JMPDT 2) all along;
  // the step control travels in the restart point.
  Chain ch = MakeChain("DYN\nSOLU,DIM\nLOAD,1,5,0,0,5\nLVAR,1\nTIME,0.2,2\nSAVE,-1,0.5\n");
  ASSERT_TRUE(ch.c->built);
  DynamicContext ctx;
  const DynamicResult full = SolveDynamic(ch.c->model(), ch.c->sao(1), ctx, ch.equilibrium);
  ASSERT_EQ(full.summary.status, SolveStatus::kCompleted) << Join(full.summary.messages);
  EXPECT_LT(full.min_dt, 0.1);
  ASSERT_GE(full.restart_points.size(), 2u);
  DynamicContext cont;
  cont.continuation = true;
  const DynamicResult rest =
      SolveDynamic(ch.c->model(), ch.c->sao(1), cont, full.restart_points[1]);
  ASSERT_EQ(rest.summary.status, SolveStatus::kCompleted) << Join(rest.summary.messages);
  ExpectBitwiseEqual(rest.state, full.state);
}

TEST(DynamicsRun, StoppedAndContinuedRunIsBitForBit) {
  // The same DYN stopped at TMAX = 1 (its final state saved) and continued to 2.
  Chain ch = MakeChain(std::string("DYN\nSOLU,DIM\n") + kDynWords);
  ASSERT_TRUE(ch.c->built);
  DynamicContext ctx;
  const DynamicResult full = SolveDynamic(ch.c->model(), ch.c->sao(1), ctx, ch.equilibrium);
  deck::Sao first = ch.c->sao(1);
  first.time->tmax = 1.0;
  const DynamicResult part = SolveDynamic(ch.c->model(), first, ctx, ch.equilibrium);
  ASSERT_EQ(part.summary.status, SolveStatus::kCompleted);
  EXPECT_EQ(part.steps, 100);
  DynamicContext cont;
  cont.continuation = true;
  const DynamicResult rest = SolveDynamic(ch.c->model(), ch.c->sao(1), cont, part.state);
  EXPECT_EQ(rest.steps, 100);
  ExpectBitwiseEqual(rest.state, full.state);
}

TEST(DynamicsRun, ForcedLargeStepDivergesWithTheManualsMessage) {
  // DT far above the stable step with JMPDT = -1: the first step diverges and the run stops.
  Chain ch = MakeChain("DYN\nSOLU,DIM,,,,,,,,,,-1\nTIME,0.5,2\n");
  ASSERT_TRUE(ch.c->built);
  DynamicContext ctx;
  const DynamicResult r = SolveDynamic(ch.c->model(), ch.c->sao(1), ctx, ch.equilibrium);
  EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
  ASSERT_EQ(r.summary.messages.size(), 2u) << Join(r.summary.messages);
  EXPECT_EQ(r.summary.messages[0].rfind("DIVERGING NONLINEAR ITERATION AT TIME 0.5 STEP 1 WITH A "
                                        "TIME INCREMENT OF 0.5 LAST TWO NORMS ",
                                        0),
            0u)
      << r.summary.messages[0];
  EXPECT_EQ(r.summary.messages[1].rfind(
                "DYNAMIC SOLUTION DOES NOT CONVERGE AT TIME 0.5 WITH A TIME INCREMENT OF 0.5 "
                "LAST TWO NORMS ",
                0),
            0u)
      << r.summary.messages[1];
  // The last good state: the start, finite.
  EXPECT_EQ(r.state.time, 0.0);
  EXPECT_TRUE(r.state.positions.allFinite());
  for (const Frame& f : r.frames) {
    EXPECT_TRUE(f.state.positions.allFinite());
    EXPECT_TRUE(f.state.velocities.allFinite());
    EXPECT_TRUE(f.state.tensions.allFinite());
    for (const Reaction& rc : f.reactions) EXPECT_TRUE(rc.force.allFinite());
  }
}

TEST(DynamicsRun, LargeStepIsReducedAndRecovers) {
  // The same step with the default JMPDT: reduced (messages), then the run completes.
  Chain ch = MakeChain("DYN\nSOLU,DIM\nTIME,0.5,2\n");
  ASSERT_TRUE(ch.c->built);
  DynamicContext ctx;
  const DynamicResult r = SolveDynamic(ch.c->model(), ch.c->sao(1), ctx, ch.equilibrium);
  EXPECT_EQ(r.summary.status, SolveStatus::kCompleted) << Join(r.summary.messages);
  ASSERT_GE(r.summary.messages.size(), 2u);
  EXPECT_EQ(r.summary.messages[1].rfind("TIME STEP REDUCED TO ", 0), 0u) << r.summary.messages[1];
  EXPECT_LT(r.min_dt, 0.5);
  EXPECT_NEAR(r.state.time, 2.0, 1e-9);
}

TEST(DynamicsRun, IteratedNewmarkStepBoundRecovers) {
  // A run continued from a state whose step bound is DT/4 (as a reduction leaves it): the
  // iterated Newmark doubles the bound back after 50 converged steps at it, to DT/2 and then to
  // DT, with the manual's NEW STEP SIZE message each time, and takes the rest at DT.
  Chain ch = MakeChain("DYN\nSOLU,RFB,,1e-6,-1e-8,W13,30\nTIME,0.01,1.5\n");
  ASSERT_TRUE(ch.c->built);
  model::State start = ch.equilibrium;
  start.time = 0.0;
  start.step_control.time_step = 0.0025;
  start.step_control.time_step_limit = 0.0025;
  DynamicContext cont;
  cont.continuation = true;
  const DynamicResult r = SolveDynamic(ch.c->model(), ch.c->sao(1), cont, start);
  ASSERT_EQ(r.summary.status, SolveStatus::kCompleted) << Join(r.summary.messages);
  std::vector<std::string> growth;
  for (const std::string& m : r.summary.messages) {
    if (m.rfind("NEW STEP SIZE = ", 0) == 0) growth.push_back(m);
  }
  EXPECT_EQ(growth, (std::vector<std::string>{"NEW STEP SIZE = 0.005", "NEW STEP SIZE = 0.01"}))
      << Join(r.summary.messages);
  // 50 steps at 0.0025 s, 50 at 0.005 s (0.375 s), the remaining 1.125 s at 0.01 s.
  EXPECT_EQ(r.steps, 50 + 50 + 113);
  EXPECT_NEAR(r.state.time, 1.5, 1e-9);
  EXPECT_EQ(r.state.step_control.time_step_limit, 0.01);
}

TEST(DynamicsRun, InitSetsFreeVelocities) {
  Chain ch = MakeChain("DYN\nINIT,1,2,0\nINIT,0,0,0,3,4\nTIME,0.01,0.01\n");
  ASSERT_TRUE(ch.c->built);
  model::State s = ch.equilibrium;
  Summary failure;
  DynamicContext ctx;
  const DynamicOptions o = DynamicOptionsOf(ch.c->sao(1));
  std::optional<Stepper> st = CreateStepper(ch.c->model(), &ch.c->sao(1), o, ctx, &s, &failure);
  ASSERT_TRUE(st) << Join(failure.messages);
  EXPECT_EQ(s.velocity(model::NodeId{1}), Eigen::Vector3d(0, 0, 0));  // fixed
  EXPECT_EQ(s.velocity(model::NodeId{2}), Eigen::Vector3d(1, 2, 0));  // Z fixed
  EXPECT_EQ(s.velocity(model::NodeId{3}), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(s.velocity(model::NodeId{5}), Eigen::Vector3d(1, 2, 0));
}

TEST(DynamicsRun, InitNodeNotDefined) {
  Chain ch = MakeChain("DYN\nINIT,1,2,0,9\nTIME,0.01,0.01\n");
  ASSERT_TRUE(ch.c->built);
  DynamicContext ctx;
  const DynamicResult r = SolveDynamic(ch.c->model(), ch.c->sao(1), ctx, ch.equilibrium);
  EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
  EXPECT_EQ(Join(r.summary.messages),
            "DYN subanalysis, INIT record 1, word 5 (NBEG): node 9 is not defined (PROB declares 5 "
            "nodes)\n");
}

TEST(DynamicsRun, ImpactConservesMomentum) {
  // A body of weight 100 (mass 100/9.81) hits node 5 at 2 m/s in +X, IOPT 1.
  Chain ch = MakeChain("DYN\nIMPA,5,1,2,0,0,1\nTIME,0.01,0.01\n");
  ASSERT_TRUE(ch.c->built);
  // The chain deck has no BODY: add one to a copy of the model.
  model::Model m = ch.c->model();
  model::Body b;
  b.number = 1;
  b.buoyancy = -100.0;
  b.diameter = 0.1;
  m.bodies.push_back(b);
  model::State s = ch.equilibrium;
  Summary failure;
  DynamicContext ctx;
  const DynamicOptions o = DynamicOptionsOf(ch.c->sao(1));
  std::optional<Stepper> st = CreateStepper(m, &ch.c->sao(1), o, ctx, &s, &failure);
  ASSERT_TRUE(st) << Join(failure.messages);
  const double node_mass = 20.0 * 1.0 / 2.0 / 9.81;  // half an element of G3 = 20 N/m, l0 ≈ 1
  const double body_mass = 100.0 / 9.81;
  const double m_total = st->mass().diagonal[12];
  EXPECT_NEAR(m_total - body_mass, node_mass, 1e-3 * node_mass);
  EXPECT_NEAR(s.velocities[12], 2.0 * body_mass / m_total, 1e-12);
  EXPECT_EQ(st->model().body_locations.size(), 1u);
}

TEST(DynamicsRun, MoveVelocityTowsTheTopNode) {
  // Node 1 towed at 0.5 m/s in +X (code 2, MVC 0: constant), the others follow.
  Chain ch = MakeChain("DYN\nMOVE,1,2,0,0.5,1,0,0,1,0,0\nTIME,0.01,1\nSOLU,DIM\n");
  ASSERT_TRUE(ch.c->built);
  DynamicContext ctx;
  const DynamicResult r = SolveDynamic(ch.c->model(), ch.c->sao(1), ctx, ch.equilibrium);
  ASSERT_EQ(r.summary.status, SolveStatus::kCompleted) << Join(r.summary.messages);
  EXPECT_NEAR(r.state.positions[0], 0.5, 1e-12);
  EXPECT_EQ(r.state.positions[1], 0.0);
  EXPECT_EQ(r.state.velocities[0], 0.5);
  EXPECT_GT(r.state.positions[12], 0.0);
  // The constraint code of the moved node is restored (it was fixed).
  EXPECT_EQ(r.state.fixity[0], model::Constraint::kFixed);
}

TEST(DynamicsRun, MoveFollowsATapeFile) {
  // TFUN 2 code 4: one tape (0 -> 1 -> 0.5 over T = 0 to 1), node 1 moved in X by 0.2 F(T).
  const std::filesystem::path tape =
      (std::filesystem::path(::testing::TempDir()) / "seadyn_dynamics_run_move.tape")
          .lexically_normal();
  std::ofstream(tape) << "# T  F\n0 0\n0.5 1\n1 0.5\n";
  std::string deck = ChainDeck(
      "DEAD\nSOLU,,0.001,1e-10,1e-10\n"
      "DYN\nMOVE,1,1,2,0.2,1,0,0,1,0,0\nTIME,0.01,0.75\nSOLU,DIM\n");
  const std::string tfun1 = "TFUN\n1,1,0,0,1,1\n";
  deck.replace(deck.find(tfun1), tfun1.size(), tfun1 + "2,4,1,0,1,W15 '" + tape.string() + "'\n");
  auto c = Load(deck);
  ASSERT_TRUE(c->built);
  StaticContext sctx;
  const StaticResult dead = SolveStatic(c->model(), c->sao(0), sctx, c->built->state);
  ASSERT_FALSE(dead.summary.failed()) << Join(dead.summary.messages);
  DynamicContext ctx;
  const DynamicResult r = SolveDynamic(c->model(), c->sao(1), ctx, dead.state);
  ASSERT_EQ(r.summary.status, SolveStatus::kCompleted) << Join(r.summary.messages);
  // F(0.75) = 1 + (0.5 - 1) (0.25 / 0.5) = 0.75, dF/dT = -1.
  EXPECT_NEAR(r.state.positions[0], 0.2 * 0.75, 1e-12);
  EXPECT_NEAR(r.state.velocities[0], 0.2 * -1.0, 1e-12);
  EXPECT_EQ(r.state.positions[1], 0.0);
  EXPECT_GT(r.state.positions[12], 0.0);  // the chain follows
}

TEST(DynamicsRun, MasslessComponentIsAnImproperlyDefinedProblem) {
  // Section 10.3: a free component without mass (here a weightless material in vacuum) stops
  // the DYN before its first step with the manual's message, row = 3(N − 1) + J.
  auto c = Load(
      "MASSLESS;\nPROB\n3,2,-2,,,,9.81\nMATE\n1,,0.02,0,1,W8,0,1e4,1\n"
      "NODE\n1,,0,0,0,1,1,1\n2,,0,-1,0,0,0,1\n3,,0,-2,0,0,0,1\n"
      "ELEM\n1,1,2,,1,,,1\n2,2,3,,1\nDYN\nTIME,0.01,1\nEND\n");
  ASSERT_TRUE(c->built);
  DynamicContext ctx;
  const DynamicResult r = SolveDynamic(c->model(), c->sao(0), ctx, c->built->state);
  EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
  const std::string m = Join(r.summary.messages);
  EXPECT_NE(m.find("IMPROPERLY DEFINED DYNAMIC PROBLEM COMPONENT 4 HAS NO MASS"), std::string::npos)
      << m;
  EXPECT_EQ(r.steps, 0);
  EXPECT_TRUE(r.state.positions.allFinite());
}

}  // namespace
}  // namespace seadyn::solve
