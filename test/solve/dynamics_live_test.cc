// Live stepping (Stepper::AdvanceTo) on the node's decks (test/ros/decks): the step control of
// the iterated Newmark under the inputs seadyn_node gives it. The latency rostest's motion on
// hanging.sdn (node 1 stepped by +1 / −0.5 cm with zero velocity at random instants): no
// failure, no step reduction. (The tether's payout start still costs step reductions:
// doc/known-issues.md.)

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "../sao_shims.h"
#include "dynamics_test_util.h"

namespace seadyn::solve {
namespace {

using dyntest::Join;
using dyntest::Load;

std::string ReadDeckFile(const std::string& name) {
  std::ifstream in(std::string(SEADYN_SOURCE_DIR) + "/test/ros/decks/" + name);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// What LiveModel does at start-up: the static SAOs up to the DYN, then the DYN's options with
/// the iterated Newmark, live growth and no end.
struct Live {
  std::unique_ptr<dyntest::Case> c;
  const deck::Sao* dyn = nullptr;
  model::State state;
  std::optional<Stepper> stepper;
};

std::unique_ptr<Live> StartLive(const std::string& text) {
  auto live = std::make_unique<Live>();
  live->c = Load(text);
  if (!live->c->built) return live;
  live->state = live->c->built->state;
  for (const deck::Sao& sao : live->c->deck.problems[0].saos) {
    if (sao.type == deck::SaoType::kDyn) {
      live->dyn = &sao;
      break;
    }
    StaticContext sctx;
    StaticResult r = SolveStatic(live->c->model(), sao, sctx, live->state);
    EXPECT_FALSE(r.summary.failed()) << Join(r.summary.messages);
    live->state = std::move(r.state);
  }
  if (live->dyn == nullptr) {
    ADD_FAILURE() << "no DYN";
    return live;
  }
  DynamicOptions o = DynamicOptionsOf(*live->dyn).WithMethod(DynamicMethod::kNewmarkIterated);
  o.payout.grow_without_reserve = true;
  o.tmax = 1e30;
  live->state.time = 0.0;
  Summary failure;
  DynamicContext ctx;
  model::SubanalysisContext resolve;
  resolve.label = "live DYN";
  live->stepper =
      CreateStepper(live->c->model(), live->dyn, o, ctx, &live->state, &failure, resolve);
  EXPECT_TRUE(live->stepper.has_value()) << Join(failure.messages);
  return live;
}

constexpr double kPeriod = 0.02;  // s, one AdvanceTo per 50 Hz publish

TEST(DynamicsLive, HangingLineUnderLatencyTestSteps) {
  // test/ros/latency_test.py: Odometry with zero twist moving node 1 by +1 cm / −0.5 cm in
  // turn, 60-120 ms apart; the node hands the latest position, zero velocity, to every call.
  auto live = StartLive(ReadDeckFile("hanging.sdn"));
  ASSERT_TRUE(live->stepper.has_value());
  Stepper& st = *live->stepper;
  model::State& state = live->state;
  StepInputs in;
  in.moved.resize(1);
  in.moved[0].node = 1;
  in.moved[0].position = state.positions.segment<3>(0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> gap(0.06, 0.12);
  double x = 0.001, next = 0.5;
  int k = 0, reductions = 0;
  for (int trial = 0; trial < 60; ++trial) {
    while ((k + 1) * kPeriod < next) {
      const StepReport r = st.AdvanceTo((k + 1) * kPeriod, in, &state);
      ASSERT_FALSE(r.failed()) << "t " << state.time << "\n" << Join(r.messages);
      reductions += r.reductions;
      ++k;
    }
    x += trial % 2 == 0 ? 0.01 : -0.005;
    in.moved[0].position.x() = x;
    next += gap(rng);
  }
  EXPECT_EQ(reductions, 0);
  EXPECT_TRUE(state.positions.allFinite());
}

}  // namespace
}  // namespace seadyn::solve
