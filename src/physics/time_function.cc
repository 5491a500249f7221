// TFUN time functions (see time_function.h for the readings).

#include "seadyn/physics/time_function.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "seadyn/common/demand.h"
#include "seadyn/common/format.h"

namespace seadyn::physics {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Label(const TimeFunction& f) { return "TFUN " + std::to_string(f.number); }

}  // namespace

TimeFunctionValue RampFunction(const TimeFunctionParameters& p, double t) {
  const double t1 = p[0], f1 = p[1], t2 = p[2], f2 = p[3];
  TimeFunctionValue v;
  if (t < t1) {
    v.value = f1;
  } else if (t2 > t1 && t < t2) {
    v.rate = (f2 - f1) / (t2 - t1);
    v.value = f1 + v.rate * (t - t1);
  } else {
    v.value = f2;
  }
  return v;
}

TimeFunctionValue SineFunction(const TimeFunctionParameters& p, double t) {
  const double a = p[0], period = p[1], ts = p[2], b = p[3], tr = p[4], te = p[5];
  // Amplitude envelope e(t) and its derivatives.
  double e = 1.0, de = 0.0, dde = 0.0;
  const double decay_start = ts + (tr > 0.0 ? tr : 0.0);
  if (tr > 0.0 && t < ts) {
    e = 0.0;
  } else if (tr > 0.0 && t < ts + tr) {
    e = (t - ts) / tr;
    de = 1.0 / tr;
  } else if (te > 0.0 && t >= decay_start) {
    e = std::exp(-(t - decay_start) / te);
    de = -e / te;
    dde = e / (te * te);
  }
  const double w = 2.0 * kPi / period;
  const double s = std::sin(w * (t - ts));
  const double c = std::cos(w * (t - ts));
  TimeFunctionValue v;
  v.value = e * a * s + b;
  v.rate = de * a * s + e * a * w * c;
  v.acceleration = dde * a * s + 2.0 * de * a * w * c - e * a * w * w * s;
  return v;
}

int TabularPointCount(const TimeFunctionParameters& p) {
  int n = 0;
  for (int k = 0; k < 9; ++k) {
    const double tk = p[static_cast<std::size_t>(1 + 2 * k)];
    const double fk = p[static_cast<std::size_t>(2 + 2 * k)];
    if (k > 0) {
      const double previous = p[static_cast<std::size_t>(2 * k - 1)];
      if (tk < previous || (tk == 0.0 && fk == 0.0)) break;
    }
    ++n;
  }
  return n;
}

TimeFunctionValue TabularFunction(const TimeFunctionParameters& p, double t) {
  const int n = TabularPointCount(p);
  const auto time = [&](int k) { return p[static_cast<std::size_t>(1 + 2 * k)]; };
  const auto value = [&](int k) { return p[static_cast<std::size_t>(2 + 2 * k)]; };
  TimeFunctionValue v;
  if (t < time(0)) {
    v.value = p[0];  // F0
    return v;
  }
  if (t > time(n - 1)) {
    v.value = p[19];  // FB
    return v;
  }
  if (t == time(n - 1)) {
    v.value = value(n - 1);
    return v;
  }
  // The last point at or before t (the later one of equal times), then the segment after it.
  int k = 0;
  while (k + 1 < n && time(k + 1) <= t) ++k;
  const double t0 = time(k), t1 = time(k + 1);
  v.rate = (value(k + 1) - value(k)) / (t1 - t0);
  v.value = value(k) + v.rate * (t - t0);
  return v;
}

TapeRecord CombineTapes(std::string file, std::vector<double> times,
                        const std::vector<std::vector<double>>& tapes,
                        const TimeFunctionParameters& p) {
  const int n = static_cast<int>(p[0]);
  SEADYN_DEMAND(n >= 1 && n <= 5 && static_cast<int>(tapes.size()) == n);
  SEADYN_DEMAND(times.size() >= 2);
  for (std::size_t i = 1; i < times.size(); ++i) SEADYN_DEMAND(times[i] > times[i - 1]);
  TapeRecord r;
  r.file = std::move(file);
  r.tapes = n;
  r.values.assign(times.size(), 0.0);
  for (std::size_t k = 0; k < tapes.size(); ++k) {
    SEADYN_DEMAND(tapes[k].size() == times.size());
    const double scale = p[2 + k];  // SCAFACT(k + 1)
    for (std::size_t i = 0; i < times.size(); ++i) r.values[i] += scale * tapes[k][i];
  }
  r.times = std::move(times);
  return r;
}

TimeFunctionValue RandomFileFunction(const TapeRecord& record, double ttzero, double t) {
  const std::vector<double>& times = record.times;
  const std::vector<double>& values = record.values;
  const double tau = t + ttzero;
  TimeFunctionValue v;
  // Held outside the span (a NaN time holds the first value).
  if (!(tau >= times.front())) {
    v.value = values.front();
    return v;
  }
  if (!(tau < times.back())) {
    v.value = values.back();
    return v;
  }
  // The segment [k, k + 1] with times[k] <= tau < times[k + 1].
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), tau) - times.begin()) -
      1;
  v.rate = (values[k + 1] - values[k]) / (times[k + 1] - times[k]);
  v.value = values[k] + v.rate * (tau - times[k]);
  return v;
}

bool CheckTimeFunction(const TimeFunction& function, const UserModels* user, std::string* why) {
  const auto fail = [&](const std::string& what) {
    if (why != nullptr) *why = Label(function) + ": " + what;
    return false;
  };
  switch (function.code) {
    case 1:
    case 3:
      return true;
    case 2:
      if (!(function.parameters[1] > 0.0)) {
        return fail("the sine's period To (TPARM 2) must be positive, found " +
                    common::FormatG(function.parameters[1]));
      }
      return true;
    case 4:
      if (function.tape == nullptr)
        return fail("code 4 (random file input): no tape file was read");
      return true;
    default:
      break;
  }
  if (function.code < 0) {
    if (user != nullptr && user->FindTimeFunction(-function.code) >= 0) return true;
    return fail("code " + std::to_string(function.code) + ": user time function " +
                std::to_string(-function.code) + " (TFNU) is not defined");
  }
  return fail("code " + std::to_string(function.code) +
              ": no such built-in time function (1 ramp, 2 sine, 3 tabular, 4 random file)");
}

bool EvaluateTimeFunction(const TimeFunction& function, double t, UserModelEvaluator* user,
                          TimeFunctionValue* out, std::string* why) {
  *out = TimeFunctionValue{};
  switch (function.code) {
    case 1:
      *out = RampFunction(function.parameters, t);
      return true;
    case 2:
      if (!CheckTimeFunction(function, nullptr, why)) return false;
      *out = SineFunction(function.parameters, t);
      return true;
    case 3:
      *out = TabularFunction(function.parameters, t);
      return true;
    case 4:
      if (!CheckTimeFunction(function, nullptr, why)) return false;
      *out = RandomFileFunction(*function.tape, function.parameters[1], t);
      return true;
    default:
      break;
  }
  if (function.code >= 0 || user == nullptr) return CheckTimeFunction(function, nullptr, why);
  const int n = -function.code;
  const double h = 1e-4 * std::max(std::fabs(t), 1.0);
  double f = 0.0, fp = 0.0, fm = 0.0;
  if (!user->TimeFunction(n, t, function.parameters, &f, why) ||
      !user->TimeFunction(n, t + h, function.parameters, &fp, why) ||
      !user->TimeFunction(n, t - h, function.parameters, &fm, why)) {
    if (why != nullptr) *why = Label(function) + ": " + *why;
    return false;
  }
  out->value = f;
  out->rate = (fp - fm) / (2.0 * h);
  out->acceleration = (fp - 2.0 * f + fm) / (h * h);
  return true;
}

double RampFactor(common::Ramp ramp, double lambda) {
  switch (ramp) {
    case common::Ramp::kUp:
      return lambda;
    case common::Ramp::kDown:
      return 1.0 - lambda;
    case common::Ramp::kHold:
      break;
  }
  return 1.0;
}

}  // namespace seadyn::physics
