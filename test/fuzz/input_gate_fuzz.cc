// libFuzzer target: the node's input gate (rosnode::InputGate, ROS-free: Eigen only).
//
// The bytes are a script, one command a line (numbers as strtod reads them: nan, inf, 0x1p-3):
//   options TIMEOUT MAX_MAGNITUDE MAX_JUMP MAX_SPEED CHECK_ORDER   a new gate (defaults if left
//   out) seed X Y Z          Seed          start T         Start offer STAMP V...    Offer(STAMP,
//   values V...) without a position (at most 8 values) pose STAMP X Y Z V...   Offer(STAMP, values
//   X Y Z V..., position X Y Z) reject N            Reject(verdict N, 1-6)        stale T Stale(T)
// Unknown lines are skipped. Besides the sanitizers' checks it stops when a verdict breaks the
// gate's contract: an accepted sample with a non-finite number or stamp, a magnitude above the
// limit, a stamp not after the last accepted one (order checked), a jump beyond the allowance;
// counts that do not add up to the samples offered; a summary that disagrees with the counts.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "seadyn/ros/input_gate.h"

namespace {

using seadyn::rosnode::GateOptions;
using seadyn::rosnode::InputGate;
using seadyn::rosnode::Verdict;

constexpr int kMaxValues = 8;

[[noreturn]] void Fail(const char* what, int line) {
  std::fprintf(stderr, "input_gate_fuzz: line %d: %s\n", line, what);
  std::abort();
}

/// The whitespace-separated words of `line`.
std::vector<std::string> Words(std::string_view line) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) words.emplace_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

/// Word `k` of `w` as a number, or `fallback` when there is no such word.
double Number(const std::vector<std::string>& w, std::size_t k, double fallback) {
  return k < w.size() ? std::strtod(w[k].c_str(), nullptr) : fallback;
}

/// The gate under test with what the checks need to know about its past.
class Harness {
 public:
  void Reset(const GateOptions& o) {
    options_ = o;
    gate_ = InputGate("fuzz", o);
    offered_ = 0;
    last_position_.reset();
  }
  void Seed(const Eigen::Vector3d& p) {
    gate_.Seed(p);
    last_position_ = p;
  }
  void Start(double t) { gate_.Start(t); }
  void Stale(double t) { static_cast<void>(gate_.Stale(t)); }
  void Reject(int n, int line) {
    const auto v = static_cast<Verdict>(1 + (n % 6 + 6) % 6);
    if (gate_.Reject(v) != v) Fail("Reject returned another verdict", line);
    ++offered_;
    CheckCounts(line);
  }
  void Offer(double stamp, const Eigen::VectorXd& values,
             const std::optional<Eigen::Vector3d>& position, int line);

 private:
  void CheckAccepted(double stamp, const Eigen::VectorXd& values,
                     const std::optional<Eigen::Vector3d>& position, int line) const;
  void CheckCounts(int line) const;

  GateOptions options_;
  InputGate gate_{"fuzz", GateOptions{}};
  int offered_ = 0;
  std::optional<Eigen::Vector3d> last_position_;  ///< the seed or the last accepted position
};

void Harness::Offer(double stamp, const Eigen::VectorXd& values,
                    const std::optional<Eigen::Vector3d>& position, int line) {
  const bool had_sample = gate_.has_sample();
  const double last_stamp = gate_.last_stamp();
  const Verdict v = gate_.Offer(stamp, values, position);
  ++offered_;
  if (static_cast<int>(v) < 0 || static_cast<int>(v) >= seadyn::rosnode::kVerdictCount) {
    Fail("a verdict out of range", line);
  }
  if (v == Verdict::kAccepted) {
    CheckAccepted(stamp, values, position, line);
    if (options_.check_order && had_sample && !(stamp > last_stamp)) {
      Fail("accepted a stamp not after the last accepted one", line);
    }
    if (position && last_position_) {
      const double dt = had_sample ? std::max(0.0, stamp - last_stamp) : 0.0;
      const double allowed = options_.max_jump + options_.max_speed * dt;
      if (!std::isnan(allowed) && (*position - *last_position_).norm() > allowed) {
        Fail("accepted a jump beyond the allowance", line);
      }
    }
    if (!gate_.has_sample()) Fail("accepted but has no sample", line);
    if (position) last_position_ = *position;
  } else if (v == Verdict::kEmptyFrame || v == Verdict::kUnknownFrame) {
    Fail("Offer gave a frame verdict", line);
  }
  CheckCounts(line);
}

void Harness::CheckAccepted(double stamp, const Eigen::VectorXd& values,
                            const std::optional<Eigen::Vector3d>& position, int line) const {
  if (!std::isfinite(stamp) || !values.allFinite() || (position && !position->allFinite())) {
    Fail("accepted a non-finite number or stamp", line);
  }
  const double limit = options_.max_magnitude;
  if (!std::isnan(limit) && ((values.size() > 0 && values.cwiseAbs().maxCoeff() > limit) ||
                             (position && position->cwiseAbs().maxCoeff() > limit))) {
    Fail("accepted a magnitude above the limit", line);
  }
}

void Harness::CheckCounts(int line) const {
  int sum = 0;
  for (int i = 0; i < seadyn::rosnode::kVerdictCount; ++i) {
    sum += gate_.count(static_cast<Verdict>(i));
  }
  if (sum != offered_ || gate_.rejected() != offered_ - gate_.count(Verdict::kAccepted)) {
    Fail("the counts do not add up", line);
  }
  const std::string s = gate_.Describe();
  if (s.rfind("fuzz:", 0) != 0) Fail("the summary does not start with the name", line);
  if ((gate_.rejected() == 0) != (s == "fuzz: ok")) Fail("the summary is not the counts'", line);
  if (gate_.rejected() > 0 && *gate_.last_rejection() == '\0') Fail("no last rejection", line);
}

/// Runs one command line.
void Run(const std::vector<std::string>& w, int line, Harness* h) {
  const std::string& cmd = w[0];
  if (cmd == "options") {
    GateOptions o;
    o.timeout = Number(w, 1, o.timeout);
    o.max_magnitude = Number(w, 2, o.max_magnitude);
    o.max_jump = Number(w, 3, o.max_jump);
    o.max_speed = Number(w, 4, o.max_speed);
    o.check_order = Number(w, 5, 1.0) != 0.0;
    h->Reset(o);
  } else if (cmd == "seed") {
    h->Seed(Eigen::Vector3d(Number(w, 1, 0.0), Number(w, 2, 0.0), Number(w, 3, 0.0)));
  } else if (cmd == "start") {
    h->Start(Number(w, 1, 0.0));
  } else if (cmd == "stale") {
    h->Stale(Number(w, 1, 0.0));
  } else if (cmd == "reject") {
    const double n = Number(w, 1, 1.0);
    h->Reject(std::isfinite(n) ? static_cast<int>(std::fmod(n, 6.0)) : 1, line);
  } else if (cmd == "offer" || cmd == "pose") {
    const bool pose = cmd == "pose";
    const auto n = static_cast<Eigen::Index>(
        std::min<std::size_t>(w.size() > 2 ? w.size() - 2 : 0, kMaxValues));
    Eigen::VectorXd values(pose ? std::max<Eigen::Index>(n, 3) : n);
    for (Eigen::Index k = 0; k < values.size(); ++k) {
      values[k] = Number(w, static_cast<std::size_t>(k) + 2, 0.0);
    }
    std::optional<Eigen::Vector3d> position;
    if (pose) position = values.head<3>();
    h->Offer(Number(w, 1, 0.0), values, position, line);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Harness h;
  int line = 0;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    ++line;
    const std::vector<std::string> w = Words(text.substr(at, end - at));
    if (!w.empty()) Run(w, line, &h);
    at = end + 1;
  }
  return 0;
}
