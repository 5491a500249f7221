// Tests of the TFUN time functions (physics/time_function.h).

#include "seadyn/physics/time_function.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>

namespace seadyn::physics {
namespace {

constexpr double kPi = 3.14159265358979323846;

TimeFunction Make(int number, int code, std::initializer_list<double> tparm) {
  TimeFunction f;
  f.number = number;
  f.code = code;
  std::size_t i = 0;
  for (double p : tparm) f.parameters[i++] = p;
  return f;
}

TimeFunctionValue Eval(const TimeFunction& f, double t) {
  TimeFunctionValue v;
  std::string why;
  EXPECT_TRUE(EvaluateTimeFunction(f, t, nullptr, &v, &why)) << why;
  return v;
}

// Checks rate and acceleration against central differences of the values.
void ExpectDerivatives(const TimeFunction& f, double t) {
  const double h = 1e-5;
  const TimeFunctionValue v = Eval(f, t);
  const double fp = Eval(f, t + h).value, fm = Eval(f, t - h).value;
  const double rp = Eval(f, t + h).rate, rm = Eval(f, t - h).rate;
  EXPECT_NEAR(v.rate, (fp - fm) / (2 * h), 1e-6 * (1 + std::fabs(v.rate))) << t;
  EXPECT_NEAR(v.acceleration, (rp - rm) / (2 * h), 1e-5 * (1 + std::fabs(v.acceleration))) << t;
}

TEST(TimeFunctionRamp, BuildUpAndHold) {
  const TimeFunction f = Make(1, 1, {1.0, 0.0, 3.0, 2.0});
  EXPECT_EQ(Eval(f, 0.0).value, 0.0);
  EXPECT_EQ(Eval(f, 0.0).rate, 0.0);
  EXPECT_EQ(Eval(f, 1.0).value, 0.0);
  EXPECT_EQ(Eval(f, 1.0).rate, 1.0);  // the slope of the segment starting at T1
  EXPECT_EQ(Eval(f, 2.5).value, 1.5);
  EXPECT_EQ(Eval(f, 3.0).value, 2.0);
  EXPECT_EQ(Eval(f, 3.0).rate, 0.0);
  EXPECT_EQ(Eval(f, 100.0).value, 2.0);  // held, not extrapolated
  // Decay from 5 to 1 between T = 0 and 8.
  const TimeFunction decay = Make(2, 1, {0.0, 5.0, 8.0, 1.0});
  EXPECT_EQ(Eval(decay, 2.0).value, 4.0);
  EXPECT_EQ(Eval(decay, 2.0).rate, -0.5);
  // T2 <= T1: a step at T1.
  const TimeFunction step = Make(3, 1, {2.0, 1.0, 2.0, 3.0});
  EXPECT_EQ(Eval(step, 1.999).value, 1.0);
  EXPECT_EQ(Eval(step, 2.0).value, 3.0);
  EXPECT_EQ(Eval(step, 2.0).rate, 0.0);
}

TEST(TimeFunctionSine, ShiftedRampedDecayed) {
  // A = 2, To = 4 (w = pi/2), Ts = 1, B = 0.5.
  const TimeFunction plain = Make(1, 2, {2.0, 4.0, 1.0, 0.5});
  const double w = kPi / 2;
  EXPECT_DOUBLE_EQ(Eval(plain, 2.0).value, 2.5);  // 2 sin(pi/2) + 0.5
  EXPECT_NEAR(Eval(plain, 2.0).rate, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(Eval(plain, 2.0).acceleration, -2.0 * w * w);
  EXPECT_DOUBLE_EQ(Eval(plain, 0.0).value, 2.0 * std::sin(-w) + 0.5);  // a phase shift only
  for (double t : {0.3, 1.7, 2.9}) ExpectDerivatives(plain, t);

  // TR = 2: the amplitude ramps from 0 at Ts = 1 to A at 3.
  const TimeFunction ramped = Make(2, 2, {2.0, 4.0, 1.0, 0.5, 2.0});
  EXPECT_EQ(Eval(ramped, 0.5).value, 0.5);
  EXPECT_EQ(Eval(ramped, 0.5).rate, 0.0);
  EXPECT_DOUBLE_EQ(Eval(ramped, 2.0).value, 0.5 * 2.0 * 1.0 + 0.5);
  EXPECT_DOUBLE_EQ(Eval(ramped, 4.0).value, 2.0 * std::sin(3 * w) + 0.5);
  for (double t : {1.5, 2.2, 3.5}) ExpectDerivatives(ramped, t);

  // TR = 2, TE = 3: decays exponentially after Ts + TR = 3.
  const TimeFunction decayed = Make(3, 2, {2.0, 4.0, 1.0, 0.5, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(Eval(decayed, 2.0).value, Eval(ramped, 2.0).value);
  EXPECT_DOUBLE_EQ(Eval(decayed, 6.0).value, std::exp(-1.0) * 2.0 * std::sin(5 * w) + 0.5);
  for (double t : {3.4, 5.0, 8.1}) ExpectDerivatives(decayed, t);
  // TE without TR: full amplitude until Ts, then the decay.
  const TimeFunction decay_only = Make(4, 2, {2.0, 4.0, 1.0, 0.0, 0.0, 3.0});
  EXPECT_DOUBLE_EQ(Eval(decay_only, 0.5).value, 2.0 * std::sin(-0.5 * w));
  EXPECT_DOUBLE_EQ(Eval(decay_only, 4.0).value, std::exp(-1.0) * 2.0 * std::sin(3 * w));

  std::string why;
  TimeFunctionValue v;
  const TimeFunction no_period = Make(5, 2, {2.0, 0.0});
  EXPECT_FALSE(CheckTimeFunction(no_period, nullptr, &why));
  EXPECT_EQ(why, "TFUN 5: the sine's period To (TPARM 2) must be positive, found 0");
  EXPECT_FALSE(EvaluateTimeFunction(no_period, 1.0, nullptr, &v, &why));
  EXPECT_EQ(v.value, 0.0);
}

// Table 8-4: the tow turns by 30 degrees at T = 1.
TEST(TimeFunctionTabular, Table84) {
  const TimeFunction x = Make(1, 3, {1, 1, 1, 1, .866, 90, .866});
  const TimeFunction y = Make(2, 3, {0, 1, 0, 1, .5, 90, .5});
  EXPECT_EQ(TabularPointCount(x.parameters), 3);
  EXPECT_EQ(TabularPointCount(y.parameters), 3);
  for (double t : {0.0, 0.5, 0.999}) {
    EXPECT_EQ(Eval(x, t).value, 1.0) << t;
    EXPECT_EQ(Eval(y, t).value, 0.0) << t;
  }
  for (double t : {1.0, 1.5, 30.0, 90.0}) {
    EXPECT_EQ(Eval(x, t).value, .866) << t;
    EXPECT_EQ(Eval(y, t).value, .5) << t;
    EXPECT_EQ(Eval(x, t).rate, 0.0) << t;
  }
  // After the last time: FB (TPARM 20, blank = 0 as in SEADYN).
  EXPECT_EQ(Eval(x, 90.5).value, 0.0);
}

TEST(TimeFunctionTabular, InterpolationAndEnds) {
  TimeFunction f = Make(4, 3, {-1.0, 0.0, 0.0, 2.0, 4.0, 3.0, 1.0, 5.0, 1.0});
  f.parameters[19] = 7.0;  // FB
  EXPECT_EQ(TabularPointCount(f.parameters), 4);
  EXPECT_EQ(Eval(f, -0.5).value, -1.0);  // F0
  EXPECT_EQ(Eval(f, 0.0).value, 0.0);
  EXPECT_EQ(Eval(f, 0.0).rate, 2.0);
  EXPECT_EQ(Eval(f, 1.0).value, 2.0);
  EXPECT_EQ(Eval(f, 2.5).value, 2.5);
  EXPECT_EQ(Eval(f, 2.5).rate, -3.0);
  EXPECT_EQ(Eval(f, 4.0).value, 1.0);
  EXPECT_EQ(Eval(f, 5.0).value, 1.0);  // the last point
  EXPECT_EQ(Eval(f, 5.1).value, 7.0);  // FB
  EXPECT_EQ(Eval(f, 5.1).acceleration, 0.0);
  // Nine points fill TPARM 2..19.
  TimeFunction full;
  full.code = 3;
  for (int k = 0; k < 9; ++k) {
    full.parameters[static_cast<std::size_t>(1 + 2 * k)] = k;
    full.parameters[static_cast<std::size_t>(2 + 2 * k)] = k * k;
  }
  EXPECT_EQ(TabularPointCount(full.parameters), 9);
  EXPECT_EQ(Eval(full, 7.5).value, 56.5);
  // A decreasing time ends the table.
  const TimeFunction stop = Make(6, 3, {0, 1, 1, 2, 2, 1.5, 9});
  EXPECT_EQ(TabularPointCount(stop.parameters), 2);
}

TEST(TimeFunctionCodes, RandomFileUserAndUnknown) {
  std::string why;
  TimeFunctionValue v;
  const TimeFunction random = Make(7, 4, {1, 0, 1});
  EXPECT_FALSE(CheckTimeFunction(random, nullptr, &why));
  EXPECT_EQ(why, "TFUN 7: code 4 (random file input) is not supported yet");
  EXPECT_FALSE(EvaluateTimeFunction(random, 1.0, nullptr, &v, &why));
  EXPECT_EQ(why, "TFUN 7: code 4 (random file input) is not supported yet");

  const TimeFunction unknown = Make(8, 5, {});
  EXPECT_FALSE(CheckTimeFunction(unknown, nullptr, &why));
  EXPECT_EQ(why,
            "TFUN 8: code 5: no such built-in time function (1 ramp, 2 sine, 3 tabular, 4 "
            "random file)");

  const TimeFunction user = Make(9, -2, {3.0, 0.5});
  EXPECT_FALSE(CheckTimeFunction(user, nullptr, &why));
  EXPECT_EQ(why, "TFUN 9: code -2: user time function 2 (TFNU) is not defined");
  EXPECT_FALSE(EvaluateTimeFunction(user, 1.0, nullptr, &v, &why));
  EXPECT_EQ(why, "TFUN 9: code -2: user time function 2 (TFNU) is not defined");

  UserModels models;
  models.AddTimeFunction({2, "P1*T^2 + P2"});
  EXPECT_TRUE(CheckTimeFunction(user, &models, &why));
  auto eval = UserModelEvaluator::Create(models);
  ASSERT_TRUE(EvaluateTimeFunction(user, 2.0, eval.get(), &v, &why)) << why;
  EXPECT_DOUBLE_EQ(v.value, 12.5);
  EXPECT_NEAR(v.rate, 12.0, 1e-8);
  EXPECT_NEAR(v.acceleration, 6.0, 1e-5);

  models.AddTimeFunction({3, "1/(T - 1)"});
  auto eval3 = UserModelEvaluator::Create(models);
  EXPECT_FALSE(EvaluateTimeFunction(Make(10, -3, {}), 1.0, eval3.get(), &v, &why));
  EXPECT_EQ(why, "TFUN 10: TFNU model 3 gives F = inf at T = 1");
}

TEST(TimeFunctionRamp, StaticVariationFactor) {
  EXPECT_EQ(RampFactor(common::Ramp::kUp, 0.25), 0.25);
  EXPECT_EQ(RampFactor(common::Ramp::kHold, 0.25), 1.0);
  EXPECT_EQ(RampFactor(common::Ramp::kDown, 0.25), 0.75);
}

}  // namespace
}  // namespace seadyn::physics
