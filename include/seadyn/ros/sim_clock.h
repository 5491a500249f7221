#pragma once
/// \file
/// The node's clock: the map between the model's simulation time and ROS time stamps, and the
/// grid of step times under use_sim_time. A value type on ros::Time (no master, no node):
///   stamp = t0 + (sim_time − sim_base),
/// where t0 is the ROS time the clock started (or was re-based) at and sim_base the model's
/// time then. Under use_sim_time with ~realtime the steps land on the grid
/// sim_base + k·period (k = 1, 2, ...; the period exactly in nanoseconds): the same /clock
/// sequence gives the same step times bit for bit.

#include <ros/time.h>

#include <cstdint>

namespace seadyn::rosnode {

class SimClock {
 public:
  /// A clock within this much short of a grid time has reached it (rospy's Time.from_sec
  /// truncates to the nanosecond below: 10.02 s arrives as 10.019999999 s).
  static constexpr std::int64_t kClockSlackNs = 1000;
  /// Stamps further than this (s) from t0 are not representable: StampOf gives the earliest.
  static constexpr double kMaxStampOffset = 4.0e9;

  SimClock() = default;
  /// `publish_rate` (Hz, > 0): the grid period is 1/rate rounded to the nanosecond (≥ 1 ns).
  explicit SimClock(double publish_rate);

  bool started() const { return started_; }
  /// Starts at ROS time `now` with the model at `sim_time`; the grid restarts (k = 0).
  void Start(const ::ros::Time& now, double sim_time);
  /// The next Observe'd time starts the clock again (after a reset, a new deck, a resume).
  void Stop() { started_ = false; }
  /// Started, and `now` is before the last observed time (a simulator restarted).
  bool WentBack(const ::ros::Time& now) const { return started_ && now < last_now_; }
  /// Remembers `now` as the last time seen (for WentBack).
  void Observe(const ::ros::Time& now) { last_now_ = now; }
  const ::ros::Time& last_now() const { return last_now_; }

  /// The stamp of simulation time `sim_time`: t0 + a Duration (not a sum of seconds: a double
  /// of 1.8e9 s resolves only 0.2 µs). Never zero: ros::Time(0, 1) when not representable.
  ::ros::Time StampOf(double sim_time) const;
  /// The simulation time the wall clock has reached at `now`: sim_base + (now − t0) (s).
  double SimTimeAt(const ::ros::Time& now) const { return sim_base_ + (now - t0_).toSec(); }
  /// Seconds of ROS time since t0 minus the simulation time since sim_base at `sim_time`: how
  /// far the model lags the clock (> 0 behind).
  double Lag(const ::ros::Time& now, double sim_time) const {
    return (now - t0_).toSec() - (sim_time - sim_base_);
  }
  /// Moves t0 later by `seconds` (the model's stamps shift with it).
  void Delay(double seconds) { t0_ += ::ros::Duration(seconds); }

  // ---- The use_sim_time grid.
  /// The grid period (s): the nanosecond period as a double.
  double period() const { return 1e-9 * static_cast<double>(period_ns_); }
  /// The grid index `now` has reached (within kClockSlackNs).
  std::int64_t GridIndexAt(const ::ros::Time& now) const {
    return ((now - t0_).toNSec() + kClockSlackNs) / period_ns_;
  }
  /// The last grid index stepped to (0 at the start).
  std::int64_t grid_index() const { return grid_k_; }
  /// The simulation time of grid index k + 1 after the current one: sim_base + (k+1)·period.
  double NextGridTime() const { return sim_base_ + static_cast<double>(grid_k_ + 1) * period(); }
  /// The current grid index becomes `k` (a step made, or held while paused).
  void SetGridIndex(std::int64_t k) { grid_k_ = k; }
  /// Re-bases the grid at index `k` (t0 moves k periods on) with the model at `sim_time`: the
  /// grid restarts there (k = 0). For a failed step: the held state is stamped at that grid
  /// time and the next one retries one period from it.
  void RebaseGrid(std::int64_t k, double sim_time);

 private:
  bool started_ = false;
  ::ros::Time t0_;
  double sim_base_ = 0.0;
  ::ros::Time last_now_;
  std::int64_t period_ns_ = 1;
  std::int64_t grid_k_ = 0;
};

}  // namespace seadyn::rosnode
