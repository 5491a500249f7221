// Issue 4 acceptance, pendulum: a heavy mass on one light, stiff element in vacuum, released
// from rest at θ0: the period within 0.2 % of 4√(l/g)·K(sin(θ0/2)), with DIM and with Newmark
// (the manual's RFB and our iterated form).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../sao_shims.h"
#include "dynamics_test_util.h"

namespace seadyn::solve {
namespace {

using dyntest::EllipticK;
using dyntest::Join;
using dyntest::Load;
using dyntest::MeanPeriod;
using dyntest::UpCrossings;

constexpr double kLength = 10.0;    // m
constexpr double kWeight = 1000.0;  // N
constexpr double kGrav = 9.81;      // m/s²
constexpr double kTheta0 = 0.4;     // rad

/// The pendulum deck: node 1 fixed at the origin, node 2 (the body) at angle θ0 from the
/// downward vertical (−Y), at rest, the element at its tension W cos θ0 (ISIGO 0).
std::string PendulumDeck(const std::string& dyn) {
  const double x = kLength * std::sin(kTheta0), y = -kLength * std::cos(kTheta0);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "PENDULUM;\nPROB\n2,1,-2,,,,%.17g\n"
                "MATE\n1,,0.01,0,1,W8,0,1e8,1\n"
                "BODY\n1,,-%.17g,0.1\nBLOC\n1,2\n"
                "NODE\n1,,0,0,0,1,1,1\n2,,%.17g,%.17g,0,0,0,1\n"
                "ELEM\n1,1,2,,1,,,0,%.17g\n",
                kGrav, kWeight, x, y, kWeight * std::cos(kTheta0));
  return std::string(buf) + dyn + "END\n";
}

double ExactPeriod() {
  return 4.0 * std::sqrt(kLength / kGrav) * EllipticK(std::sin(kTheta0 / 2.0));
}

/// Runs the DYN of the deck with `options` (from the SAO, method replaced) and returns the
/// mean period of node 2's X motion.
double MeasurePeriod(const std::string& dyn, DynamicMethod method, double dt, int* steps) {
  auto c = Load(PendulumDeck(dyn));
  if (!c->built) return 0.0;
  DynamicOptions options = DynamicOptionsOf(c->sao(0)).WithMethod(method);
  if (dt > 0.0) options.dt = dt;
  model::State state = c->built->state;
  Summary failure;
  DynamicContext ctx;
  std::optional<Stepper> stepper =
      CreateStepper(c->model(), &c->sao(0), options, ctx, &state, &failure);
  EXPECT_TRUE(stepper.has_value()) << Join(failure.messages);
  if (!stepper) return 0.0;
  std::vector<double> t{state.time}, xs{state.positions[3]};
  while (state.time < options.tmax - 1e-9) {
    const StepReport r = stepper->Step(&state, options.tmax - state.time);
    EXPECT_FALSE(r.failed()) << Join(r.messages);
    if (r.failed()) return 0.0;
    t.push_back(state.time);
    xs.push_back(state.positions[3]);
  }
  *steps = static_cast<int>(t.size()) - 1;
  return MeanPeriod(UpCrossings(t, xs));
}

TEST(DynamicsPendulum, DimPeriodWithinPointTwoPercent) {
  int steps = 0;
  // DT estimated (DT ≤ 0), the manual's defaults (β = 1/12, γ = 1/2).
  const double period =
      MeasurePeriod("DYN\nTIME,0,30\nSOLU,DIM,,,1e-6\n", DynamicMethod::kDim, 0.0, &steps);
  const double exact = ExactPeriod();
  std::printf("pendulum: period %.6f s, exact %.6f s, error %+.4f %%, %d steps\n", period, exact,
              100.0 * (period / exact - 1.0), steps);
  EXPECT_NEAR(period / exact, 1.0, 0.002) << "period " << period << " exact " << exact;
  EXPECT_GT(steps, 100);
}

TEST(DynamicsPendulum, IteratedNewmarkPeriodWithinPointTwoPercent) {
  int steps = 0;
  const double period = MeasurePeriod("DYN\nTIME,0.02,30\nSOLU,RFB,,1e-8,1e-8,W13,50\n",
                                      DynamicMethod::kNewmarkIterated, 0.0, &steps);
  const double exact = ExactPeriod();
  std::printf("pendulum: period %.6f s, exact %.6f s, error %+.4f %%, %d steps\n", period, exact,
              100.0 * (period / exact - 1.0), steps);
  EXPECT_NEAR(period / exact, 1.0, 0.002) << "period " << period << " exact " << exact;
  EXPECT_EQ(steps, 1500);
}

TEST(DynamicsPendulum, RfbNewmarkPeriodWithinPointTwoPercent) {
  int steps = 0;
  // The manual's RFB: one linear solve per step, β = 1/4 given (BETNEW), small step.
  const double period = MeasurePeriod("DYN\nTIME,0.002,30,,,0,0.25,0.5\nSOLU,RFB\n",
                                      DynamicMethod::kNewmarkRfb, 0.0, &steps);
  const double exact = ExactPeriod();
  std::printf("pendulum: period %.6f s, exact %.6f s, error %+.4f %%, %d steps\n", period, exact,
              100.0 * (period / exact - 1.0), steps);
  EXPECT_NEAR(period / exact, 1.0, 0.002) << "period " << period << " exact " << exact;
}

}  // namespace
}  // namespace seadyn::solve
