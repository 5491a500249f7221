// Issue 4.6: no heap allocation in the steady stepping loop (Stepper::Step and
// Stepper::AdvanceTo with unchanged inputs), measured with a counting hook on malloc.
//
// The hook: this file defines malloc, calloc and realloc for the test executable (symbol
// interposition; they forward to glibc's __libc_malloc, __libc_calloc and __libc_realloc and
// count calls while a thread-local flag is set). Every allocation goes through them: operator
// new (libstdc++ calls malloc) and Eigen (aligned_malloc calls std::malloc). A test-only
// mutable global is unavoidable for such a hook; nothing else reads it. Not built under the
// sanitizers (they interpose malloc themselves): the test is skipped there.

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

#include "../sao_shims.h"
#include "dynamics_test_util.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SEADYN_NO_MALLOC_HOOK 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define SEADYN_NO_MALLOC_HOOK 1
#endif
#endif

#if !defined(SEADYN_NO_MALLOC_HOOK) && defined(__GLIBC__)
#define SEADYN_MALLOC_HOOK 1
// External linkage: test/solve/sparse_solver_test.cc reads them too (one hook per executable).
namespace seadyn::alloc_hook {
thread_local bool counting = false;  // NOLINT: test-only hook state
thread_local long allocations = 0;   // NOLINT
}  // namespace seadyn::alloc_hook
using seadyn::alloc_hook::allocations;
using seadyn::alloc_hook::counting;
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t n) {
  if (counting) ++allocations;
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  if (counting) ++allocations;
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  if (counting) ++allocations;
  return __libc_realloc(p, n);
}
}
#endif

namespace seadyn::solve {
namespace {

using dyntest::Join;
using dyntest::Load;

#ifdef SEADYN_MALLOC_HOOK
struct Counting {
  Counting() {
    allocations = 0;
    counting = true;
  }
  ~Counting() { counting = false; }
  long count() const { return allocations; }
};
#endif

/// A towed line: 10 elements hanging in water from node 1, drag, Kelvin damping, a bottom
/// limit at node 11; node 1 moved by the live inputs.
std::string LineDeck() {
  return "LINE;\nPROB\n11,10,-3,,,,9.81\nFLUI\n0,0,1.2e-6,10050\n"
         "MATE\n1,,0.05,30,1,W8,0,1e6,1,100\n"
         "LIMI\n1,-10.5,0.01,,1\nLLOC\n1,11\n"
         "NODE\n1,,0,0,0,1,1,1\n2,,0,0,-1,0,0,0\n11,1,0,0,-10,0,0,0\n"
         "ELEM\n1,1,2,,1,,,1\n10,10,11,,1,,1\n"
         "DEAD\nSOLU,,0.001,1e-8,1e-8\n"
         "DYN\nTIME,0,100\nSOLU,DIM\nEND\n";
}

TEST(DynamicsAlloc, SteadyStepLoopDoesNotAllocate) {
#ifndef SEADYN_MALLOC_HOOK
  GTEST_SKIP() << "no malloc hook in this build";
#else
  auto c = Load(LineDeck());
  ASSERT_TRUE(c->built);
  StaticContext sctx;
  StaticResult dead = SolveStatic(c->model(), c->sao(0), sctx, c->built->state);
  ASSERT_FALSE(dead.summary.failed()) << Join(dead.summary.messages);
  // The iterated Newmark on this slack-prone hanging line needs many Newton iterations (and
  // step reductions, whose messages allocate): it is measured on a taut string below.
  for (DynamicMethod method : {DynamicMethod::kDim, DynamicMethod::kNewmarkRfb}) {
    SCOPED_TRACE(std::string(ToString(method)));
    model::State state = dead.state;
    DynamicOptions o = DynamicOptionsOf(c->sao(1)).WithMethod(method);
    if (method != DynamicMethod::kDim) {
      o.dt = 0.05;
      o.beta = 0.25;  // RFB with the manual's β = 1/12 is only conditionally stable
      // DNORM absolute (L): the line barely moves, a relative norm is too strict.
      o.displacement_tolerance = 1e-6;
      o.displacement_norm = model::DisplacementNormForm::kRms;
      o.residual_tolerance = 1e-4;
    }
    Summary failure;
    DynamicContext ctx;
    std::optional<Stepper> st = CreateStepper(c->model(), &c->sao(1), o, ctx, &state, &failure);
    ASSERT_TRUE(st) << Join(failure.messages);
    StepInputs inputs;
    // Node 1 oscillates in X: x = 0.2 sin(t).
    auto motion = [](double t) {
      return StepInputs::Motion{1, Eigen::Vector3d(0.2 * std::sin(t), 0, 0),
                                Eigen::Vector3d(0.2 * std::cos(t), 0, 0),
                                Eigen::Vector3d(-0.2 * std::sin(t), 0, 0)};
    };
    inputs.moved.push_back(motion(state.time + 0.1));
    inputs.uniform_flow = Eigen::Vector3d(0.5, 0, 0);
    inputs.flow_depth_factor = {{0.0, 1.0}, {10.0, 0.5}};
    // Warm-up: the first call rebuilds the problem for the moved node and sets the flow.
    StepReport r = st->AdvanceTo(state.time + 0.1, inputs, &state);
    ASSERT_FALSE(r.failed()) << Join(r.messages);
    EXPECT_TRUE(r.rebuilt);
    long steady = 0;
    int substeps = 0;
    {
      Counting count;
      for (int call = 0; call < 20; ++call) {
        inputs.moved[0] = motion(state.time + 0.1);
        r = st->AdvanceTo(state.time + 0.1, inputs, &state);
        substeps += r.substeps;
        if (r.failed()) break;
      }
      steady = count.count();
    }
    ASSERT_FALSE(r.failed()) << Join(r.messages);
    EXPECT_GT(substeps, 20);
    EXPECT_TRUE(r.messages.empty()) << Join(r.messages);
    EXPECT_EQ(steady, 0) << "allocations in " << substeps << " sub-steps";
    EXPECT_NEAR(state.positions[0], 0.2 * std::sin(state.time), 1e-12);
  }
#endif
}

TEST(DynamicsAlloc, IteratedNewmarkStepDoesNotAllocate) {
#ifndef SEADYN_MALLOC_HOOK
  GTEST_SKIP() << "no malloc hook in this build";
#else
  // A taut string in vacuum (test/solve/dynamics_string_test.cc), plucked.
  auto c = Load(
      "STRING;\nPROB\n11,10,0,,,,9.81\nMATE\n1,,0.01,9.81,1,W8,0,1e6,1\n"
      "NODE\n1,,0,0,0,1,1,1\n2,,1,0,0,0,0,1\n10,1,9,0,0,0,0,1\n11,,10,0,0,1,1,1\n"
      "ELEM\n1,1,2,,1,,,0,1000\n10,10,11,,1,,1\n"
      "DYN\nTIME,0.01,10\nSOLU,RFB,,1e-9,1e-9,W13,50\nEND\n");
  ASSERT_TRUE(c->built);
  model::State state = c->built->state;
  for (int e = 0; e < 10; ++e) {
    state.unstretched_lengths[e] = 1.0 / 1.001;
    state.tensions[e] = 1000.0;
  }
  for (int i = 1; i <= 9; ++i) state.positions[3 * i + 1] = 0.01 * std::sin(M_PI * i / 10.0);
  const DynamicOptions o = DynamicOptionsOf(c->sao(0));
  ASSERT_EQ(o.method, DynamicMethod::kNewmarkIterated);
  Summary failure;
  DynamicContext ctx;
  std::optional<Stepper> st = CreateStepper(c->model(), &c->sao(0), o, ctx, &state, &failure);
  ASSERT_TRUE(st) << Join(failure.messages);
  for (int k = 0; k < 3; ++k) st->Step(&state);
  long steady = 0;
  int iterations = 0;
  StepReport r;
  {
    Counting count;
    for (int k = 0; k < 100; ++k) {
      r = st->Step(&state);
      iterations += r.iterations;
      if (r.failed()) break;
    }
    steady = count.count();
  }
  ASSERT_FALSE(r.failed()) << Join(r.messages);
  EXPECT_GT(iterations, 100);
  EXPECT_EQ(steady, 0) << "allocations in 100 steps, " << iterations << " iterations";
#endif
}

TEST(DynamicsAlloc, SameInputsGiveTheSameNumbers) {
  auto c = Load(LineDeck());
  ASSERT_TRUE(c->built);
  StaticContext sctx;
  StaticResult dead = SolveStatic(c->model(), c->sao(0), sctx, c->built->state);
  ASSERT_FALSE(dead.summary.failed());
  std::vector<model::State> finals;
  for (int run = 0; run < 2; ++run) {
    model::State state = dead.state;
    DynamicOptions o = DynamicOptionsOf(c->sao(1)).WithMethod(DynamicMethod::kNewmarkIterated);
    o.dt = 0.05;
    Summary failure;
    DynamicContext ctx;
    std::optional<Stepper> st = CreateStepper(c->model(), &c->sao(1), o, ctx, &state, &failure);
    ASSERT_TRUE(st);
    StepInputs inputs;
    inputs.moved.push_back(
        {1, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
    inputs.uniform_flow = Eigen::Vector3d(0.3, 0.1, 0);
    for (int call = 1; call <= 30; ++call) {
      inputs.moved[0].position = Eigen::Vector3d(0.05 * call, 0, 0.01 * std::sin(call));
      inputs.moved[0].velocity = Eigen::Vector3d(0.5, 0, 0.1 * std::cos(call));
      const StepReport r = st->AdvanceTo(0.1 * call, inputs, &state);
      ASSERT_FALSE(r.failed()) << Join(r.messages);
      EXPECT_EQ(state.positions.segment<3>(0), inputs.moved[0].position);
    }
    EXPECT_NEAR(state.time, 3.0, 1e-12);
    finals.push_back(state);
  }
  for (int i = 0; i < finals[0].positions.size(); ++i) {
    EXPECT_EQ(finals[0].positions[i], finals[1].positions[i]);
    EXPECT_EQ(finals[0].velocities[i], finals[1].velocities[i]);
  }
}

}  // namespace
}  // namespace seadyn::solve
