// Issue 4 acceptance, taut string: a string of 10 elements in vacuum under tension T0,
// displaced in its first mode and released: the period within 0.5 % of the lumped-mass
// string formula ω1 = 2√(T0/(m d))·sin(π/(2(N+1))), and the undamped vibration energy drifts
// less than 0.5 % in 50 periods, with DIM and with iterated Newmark.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../sao_shims.h"
#include "dynamics_test_util.h"

namespace seadyn::solve {
namespace {

using dyntest::Join;
using dyntest::Load;
using dyntest::MeanPeriod;
using dyntest::UpCrossings;

constexpr int kElements = 10;
constexpr double kSpacing = 1.0;           // m (stretched)
constexpr double kTension = 1000.0;        // N
constexpr double kEA = 1e6;                // N
constexpr double kWeightPerLength = 9.81;  // N/m → 1 kg/m with g = 9.81
constexpr double kAmplitude = 0.01;        // m at mid-span

/// X along the string, nodes 1 and 11 fixed, Z fixed on the others (planar), motion in Y. IDIR 0
/// with GRAV given: no gravity loads, masses from the weights (solve/mass.h).
std::string StringDeck(const std::string& dyn) {
  std::string s = "STRING;\nPROB\n11,10,0,,,,9.81\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "MATE\n1,,0.01,%.17g,1,W8,0,%.17g,1\n", kWeightPerLength, kEA);
  s += buf;
  s += "NODE\n1,,0,0,0,1,1,1\n2,,1,0,0,0,0,1\n10,1,9,0,0,0,0,1\n11,,10,0,0,1,1,1\n";
  std::snprintf(buf, sizeof buf, "ELEM\n1,1,2,,1,,,0,%.17g\n10,10,11,,1,,1\n", kTension);
  s += buf;
  return s + dyn + "END\n";
}

struct StringRun {
  double period = 0.0;
  double energy_drift = 0.0;  // max |E(t) − E(0)| / (E(0) − E_eq)
  int steps = 0;
};

StringRun RunString(const std::string& dyn, DynamicMethod method, double tmax_periods) {
  StringRun out;
  auto c = Load(StringDeck(dyn));
  if (!c->built) return out;
  DynamicOptions options = DynamicOptionsOf(c->sao(0)).WithMethod(method);
  const int n = kElements - 1;
  const double omega =
      2.0 * std::sqrt(kTension / (1.0 * kSpacing)) * std::sin(M_PI / (2.0 * (n + 1)));
  options.tmax = tmax_periods * 2.0 * M_PI / omega;
  model::State eq = c->built->state;
  // Every element at T0 (the generated elements do not take element 1's SIG).
  for (int e = 0; e < kElements; ++e) {
    eq.unstretched_lengths[e] = kSpacing / (1.0 + kTension / kEA);
    eq.tensions[e] = kTension;
  }
  model::State state = eq;
  for (int i = 1; i <= n; ++i) {
    state.positions[3 * i + 1] = kAmplitude * std::sin(M_PI * i / (n + 1));
  }
  Summary failure;
  DynamicContext ctx;
  std::optional<Stepper> stepper =
      CreateStepper(c->model(), &c->sao(0), options, ctx, &state, &failure);
  EXPECT_TRUE(stepper.has_value()) << Join(failure.messages);
  if (!stepper) return out;
  const double e_eq = stepper->ElasticEnergy(eq);
  const double e0 = stepper->KineticEnergy(state) + stepper->ElasticEnergy(state);
  const int mid = 3 * 5 + 1;
  std::vector<double> t{state.time}, ys{state.positions[mid]};
  double drift = 0.0;
  while (state.time < options.tmax - 1e-9) {
    const StepReport r = stepper->Step(&state, options.tmax - state.time);
    EXPECT_FALSE(r.failed()) << Join(r.messages);
    if (r.failed()) return out;
    t.push_back(state.time);
    ys.push_back(state.positions[mid]);
    const double e = stepper->KineticEnergy(state) + stepper->ElasticEnergy(state);
    drift = std::max(drift, std::abs(e - e0));
  }
  out.steps = static_cast<int>(t.size()) - 1;
  // Period from the down-going crossings too (the mode starts at its maximum).
  std::vector<double> neg(ys.size());
  for (std::size_t i = 0; i < ys.size(); ++i) neg[i] = -ys[i];
  const double p1 = MeanPeriod(UpCrossings(t, ys));
  const double p2 = MeanPeriod(UpCrossings(t, neg));
  out.period = 0.5 * (p1 + p2);
  out.energy_drift = drift / (e0 - e_eq);
  return out;
}

double ExactPeriod() {
  const int n = kElements - 1;
  const double omega =
      2.0 * std::sqrt(kTension / (1.0 * kSpacing)) * std::sin(M_PI / (2.0 * (n + 1)));
  return 2.0 * M_PI / omega;
}

TEST(DynamicsString, DimFirstModePeriodAndEnergy) {
  const StringRun r = RunString("DYN\nTIME,0,1\nSOLU,DIM,,,1e-7\n", DynamicMethod::kDim, 50.0);
  EXPECT_NEAR(r.period / ExactPeriod(), 1.0, 0.005) << r.period << " vs " << ExactPeriod();
  std::printf(
      "string: period %.6f s, lumped-mass formula %.6f s, error %+.4f %%, energy drift "
      "%.4f %%, %d steps\n",
      r.period, ExactPeriod(), 100.0 * (r.period / ExactPeriod() - 1.0), 100.0 * r.energy_drift,
      r.steps);
  EXPECT_LT(r.energy_drift, 0.005);
  EXPECT_GT(r.steps, 1000);
}

TEST(DynamicsString, IteratedNewmarkFirstModePeriodAndEnergy) {
  // 40 steps per period.
  const double dt = ExactPeriod() / 40.0;
  char buf[128];
  std::snprintf(buf, sizeof buf, "DYN\nTIME,%.17g,1\nSOLU,RFB,,1e-9,1e-9,W13,50\n", dt);
  const StringRun r = RunString(buf, DynamicMethod::kNewmarkIterated, 50.0);
  EXPECT_NEAR(r.period / ExactPeriod(), 1.0, 0.005) << r.period << " vs " << ExactPeriod();
  std::printf(
      "string: period %.6f s, lumped-mass formula %.6f s, error %+.4f %%, energy drift "
      "%.4f %%, %d steps\n",
      r.period, ExactPeriod(), 100.0 * (r.period / ExactPeriod() - 1.0), 100.0 * r.energy_drift,
      r.steps);
  EXPECT_LT(r.energy_drift, 0.005);
  EXPECT_EQ(r.steps, 2000);
}

}  // namespace
}  // namespace seadyn::solve
