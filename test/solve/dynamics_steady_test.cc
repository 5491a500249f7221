// A DYN started from a static equilibrium with constant inputs must stay at that equilibrium
//: the dynamic force model (drag from the velocity relative to the fluid, the towing
// velocity of moved nodes, bodies, added mass) must agree with the static one. Example 8.1's
// towed body (config/decks/towed_body_approach1.sdn): its final LIVE equilibrium in the current
// of 212.8 in/s, then a DYN (DIM, RFB, iterated Newmark)
//  - in the same current with the tow point fixed, the velocities zero;
//  - in still water, every node at the tow velocity (INIT) and the tow point moved at it
//    (MOVE code 2): the same relative flow, the shape must travel unchanged.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../sao_shims.h"
#include "dynamics_test_util.h"

namespace seadyn::solve {
namespace {

namespace fs = std::filesystem;
using dyntest::Join;
using dyntest::Load;

constexpr double kTow = 212.8;           // in/s
constexpr double kCableLength = 3360.0;  // in

std::string ReadDeck(const std::string& name) {
  const fs::path p = fs::path(SEADYN_SOURCE_DIR) / "config" / "decks" / name;
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Approach 1 of 8.1 with `dyn` appended in place of its END.
std::string TowedDeck(const std::string& dyn) {
  std::string text = ReadDeck("towed_body_approach1.sdn");
  const std::size_t end = text.rfind("END");
  EXPECT_NE(end, std::string::npos);
  return text.substr(0, end) + dyn + "END\n";
}

struct TowRun {
  std::unique_ptr<dyntest::Case> c;
  model::State equilibrium;
};

/// The three static SAOs (DEAD, LIVE RFB, LIVE MNR) of approach 1; the DYN is SAO 3.
TowRun Equilibrium(const std::string& dyn) {
  TowRun r;
  r.c = Load(TowedDeck(dyn));
  if (!r.c->built) return r;
  model::State s = r.c->built->state;
  for (int i = 0; i < 3; ++i) {
    StaticContext ctx;
    StaticResult res = SolveStatic(r.c->model(), r.c->sao(i), ctx, s);
    EXPECT_FALSE(res.summary.failed()) << "SAO " << i << ": " << Join(res.summary.messages);
    s = res.state;
  }
  // Tighten the last LIVE: the equilibrium to a residual far below the test's tolerances.
  deck::Sao tight = r.c->sao(2);
  deck::SoluRecord solu;
  if (tight.solu) solu = *tight.solu;
  solu.derr = 1e-12;
  solu.rerr = 1e-12;
  tight.solu = solu;
  StaticContext ctx;
  StaticResult res = SolveStatic(r.c->model(), tight, ctx, s);
  EXPECT_FALSE(res.summary.failed()) << Join(res.summary.messages);
  r.equilibrium = res.state;
  return r;
}

struct Drift {
  double position = 0.0;  // largest |x − x_eq − shift| over the run, / cable length
  double tension = 0.0;   // largest relative tension change
};

/// Runs the DYN with `method` from the equilibrium for `steps` steps of `dt`; positions are
/// compared after removing the tow point's displacement (`towed`).
Drift RunSteady(const TowRun& r, DynamicMethod method, double dt, int steps, bool towed) {
  Drift d;
  DynamicOptions o = DynamicOptionsOf(r.c->sao(3)).WithMethod(method);
  o.dt = dt;
  o.displacement_tolerance = 1e-10;  // relative to the step's increment
  o.residual_tolerance = 1e-9;       // the RMS (F)
  o.residual_norm = model::ResidualNormForm::kRmsAllComponents;
  model::State s = r.equilibrium;
  DynamicContext ctx;
  Summary failure;
  std::optional<Stepper> st = CreateStepper(r.c->model(), &r.c->sao(3), o, ctx, &s, &failure);
  EXPECT_TRUE(st) << Join(failure.messages);
  if (!st) return d;
  const int nn = r.c->model().node_count();
  for (int k = 0; k < steps; ++k) {
    const StepReport rep = st->Step(&s);
    EXPECT_FALSE(rep.failed()) << Join(rep.messages);
    if (rep.failed()) break;
    const double shift = towed ? -kTow * s.time : 0.0;
    for (int i = 0; i < nn; ++i) {
      for (int j = 0; j < 3; ++j) {
        const double exp = r.equilibrium.positions[3 * i + j] + (j == 0 ? shift : 0.0);
        d.position = std::max(d.position, std::abs(s.positions[3 * i + j] - exp) / kCableLength);
      }
    }
    for (int e = 0; e < s.tensions.size(); ++e) {
      const double t0 = r.equilibrium.tensions[e];
      d.tension = std::max(d.tension, std::abs(s.tensions[e] - t0) / t0);
    }
  }
  return d;
}

const char* const kInCurrent = "DYN\nCURR,1\nTIME,0.002,1\n";
const char* const kTowed = "DYN\nINIT,-212.8\nMOVE,11,2,0,-212.8\nTIME,0.002,1\n";

TEST(DynamicsSteady, TowedBodyInCurrentStaysAtEquilibrium) {
  const TowRun r = Equilibrium(kInCurrent);
  ASSERT_TRUE(r.c->built);
  for (DynamicMethod m :
       {DynamicMethod::kDim, DynamicMethod::kNewmarkRfb, DynamicMethod::kNewmarkIterated}) {
    const Drift d = RunSteady(r, m, 0.002, 200, false);
    std::printf("in current, %s: position drift %.3g of the cable length, tension %.3g\n",
                std::string(ToString(m)).c_str(), d.position, d.tension);
    EXPECT_LT(d.position, 1e-6) << ToString(m);
    EXPECT_LT(d.tension, 1e-6) << ToString(m);
  }
}

TEST(DynamicsSteady, TowedBodyTowedInStillWaterKeepsItsShape) {
  const TowRun r = Equilibrium(kTowed);
  ASSERT_TRUE(r.c->built);
  for (DynamicMethod m :
       {DynamicMethod::kDim, DynamicMethod::kNewmarkRfb, DynamicMethod::kNewmarkIterated}) {
    const Drift d = RunSteady(r, m, 0.002, 200, true);
    std::printf("towed, %s: position drift %.3g of the cable length, tension %.3g\n",
                std::string(ToString(m)).c_str(), d.position, d.tension);
    EXPECT_LT(d.position, 1e-6) << ToString(m);
    EXPECT_LT(d.tension, 1e-6) << ToString(m);
  }
}

}  // namespace
}  // namespace seadyn::solve
