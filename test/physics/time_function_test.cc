// Tests of the TFUN time functions (physics/time_function.h).

#include "seadyn/physics/time_function.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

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

// Code 4: a function with TPARM `tparm` on the tapes `tapes` sampled at `times`.
TimeFunction MakeTape(int number, std::initializer_list<double> tparm, std::vector<double> times,
                      const std::vector<std::vector<double>>& tapes) {
  TimeFunction f = Make(number, 4, tparm);
  f.tape = std::make_shared<const TapeRecord>(
      CombineTapes("t.tape", std::move(times), tapes, f.parameters));
  return f;
}

// The straight line through the samples around `tau` (x increasing), held outside them, by a
// linear scan; `*slope` its slope (that of the segment starting at a sample, 0 outside).
double Interpolate(const std::vector<double>& x, const std::vector<double>& y, double tau,
                   double* slope) {
  *slope = 0.0;
  if (tau < x.front()) return y.front();
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    if (tau >= x[i] && tau < x[i + 1]) {
      *slope = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
      return y[i] + (tau - x[i]) / (x[i + 1] - x[i]) * (y[i + 1] - y[i]);
    }
  }
  return y.back();
}

TEST(TimeFunctionRandomFile, OneTapeInterpolatedLinearlyAndHeldOutside) {
  const std::vector<double> times{0.0, 0.4, 1.0, 2.5, 2.75};
  const std::vector<double> heave{1.0, 3.0, -1.0, 0.5, 0.5};
  const TimeFunction f = MakeTape(3, {1, 0, 2.0}, times, {heave});
  std::string why;
  EXPECT_TRUE(CheckTimeFunction(f, nullptr, &why)) << why;
  for (double t = -0.5; t <= 3.25; t += 0.0625) {
    double slope = 0.0;
    const double expected = 2.0 * Interpolate(times, heave, t, &slope);
    const TimeFunctionValue v = Eval(f, t);
    EXPECT_NEAR(v.value, expected, 1e-14) << t;
    EXPECT_NEAR(v.rate, 2.0 * slope, 1e-13) << t;
    EXPECT_EQ(v.acceleration, 0.0) << t;
  }
  // At a sample: its value and the slope of the segment that starts there.
  EXPECT_EQ(Eval(f, 0.4).value, 6.0);
  EXPECT_DOUBLE_EQ(Eval(f, 0.4).rate, 2.0 * (-4.0 / 0.6));
  EXPECT_EQ(Eval(f, 0.0).rate, 2.0 * 2.0 / 0.4);
  // Held before the first and from the last sample on.
  EXPECT_EQ(Eval(f, -7.0).value, 2.0);
  EXPECT_EQ(Eval(f, -7.0).rate, 0.0);
  EXPECT_EQ(Eval(f, 2.75).value, 1.0);
  EXPECT_EQ(Eval(f, 2.75).rate, 0.0);
  EXPECT_EQ(Eval(f, 1e9).value, 1.0);
  EXPECT_EQ(Eval(f, std::nan("")).value, 2.0);  // no read outside the samples
}

TEST(TimeFunctionRandomFile, TwoTapesCombinedWithTheirMultipliers) {
  const std::vector<double> times{0.0, 1.0, 3.0, 4.0};
  const std::vector<double> a{0.0, 2.0, 2.0, -1.0}, b{1.0, 1.0, 5.0, 0.0};
  // NOTAPES 2, TTZERO 0, SCAFACT 1.5 and -0.25 (SCAFACT(3) beyond NOTAPES is not used).
  const TimeFunction f = MakeTape(4, {2, 0, 1.5, -0.25, 9.0}, times, {a, b});
  EXPECT_EQ(f.tape->tapes, 2);
  for (double t = -0.25; t <= 4.5; t += 0.125) {
    double sa = 0.0, sb = 0.0;
    const double fa = Interpolate(times, a, t, &sa), fb = Interpolate(times, b, t, &sb);
    const TimeFunctionValue v = Eval(f, t);
    EXPECT_NEAR(v.value, 1.5 * fa - 0.25 * fb, 1e-14) << t;
    EXPECT_NEAR(v.rate, 1.5 * sa - 0.25 * sb, 1e-14) << t;
  }
  EXPECT_EQ(Eval(f, 2.0).value, 1.5 * 2.0 - 0.25 * 3.0);
  EXPECT_EQ(Eval(f, 2.0).rate, -0.25 * 2.0);
}

TEST(TimeFunctionRandomFile, TtzeroIsTheTapeTimeAtTZero) {
  // The tape runs from 100 to 103; TTZERO 101 reads it from 101 at T = 0.
  const std::vector<double> times{100.0, 101.0, 102.0, 103.0};
  const std::vector<double> surge{5.0, 7.0, 4.0, 6.0};
  const TimeFunction f = MakeTape(5, {1, 101.0, 1.0}, times, {surge});
  for (double t = -2.0; t <= 3.0; t += 0.25) {
    double slope = 0.0;
    const double expected = Interpolate(times, surge, t + 101.0, &slope);
    EXPECT_NEAR(Eval(f, t).value, expected, 1e-13) << t;
    EXPECT_NEAR(Eval(f, t).rate, slope, 1e-13) << t;
  }
  EXPECT_EQ(Eval(f, 0.0).value, 7.0);
  EXPECT_EQ(Eval(f, 0.5).value, 5.5);
  EXPECT_EQ(Eval(f, -1.5).value, 5.0);  // tape time 99.5: before the tape, held
  EXPECT_EQ(Eval(f, 2.5).value, 6.0);   // tape time 103.5: after it, held
}

TEST(TimeFunctionRandomFile, LongTapeBinarySearch) {
  // 20001 unevenly spaced samples; the search must find the same segment as the scan.
  std::vector<double> times, values;
  double t = 0.0;
  for (int i = 0; i <= 20000; ++i) {
    times.push_back(t);
    values.push_back(std::sin(0.37 * i) + 0.1 * (i % 7));
    t += 0.01 + 0.005 * ((i * 7919) % 13);
  }
  const TimeFunction f = MakeTape(6, {1, 0, 1.0}, times, {values});
  for (int j = 0; j < 2000; ++j) {
    const double tau = times.back() * (j + 0.5) / 2000.0;
    double slope = 0.0;
    const double expected = Interpolate(times, values, tau, &slope);
    EXPECT_NEAR(Eval(f, tau).value, expected, 1e-12) << tau;
    EXPECT_NEAR(Eval(f, tau).rate, slope, 1e-9 * (1 + std::fabs(slope))) << tau;
  }
}

TEST(TimeFunctionCodes, RandomFileUserAndUnknown) {
  std::string why;
  TimeFunctionValue v;
  const TimeFunction random = Make(7, 4, {1, 0, 1});  // no tape read
  EXPECT_FALSE(CheckTimeFunction(random, nullptr, &why));
  EXPECT_EQ(why, "TFUN 7: code 4 (random file input): no tape file was read");
  EXPECT_FALSE(EvaluateTimeFunction(random, 1.0, nullptr, &v, &why));
  EXPECT_EQ(why, "TFUN 7: code 4 (random file input): no tape file was read");
  EXPECT_EQ(v.value, 0.0);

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
