#include "seadyn/ros/sim_clock.h"

#include <algorithm>
#include <cmath>

namespace seadyn::rosnode {

SimClock::SimClock(double publish_rate)
    : period_ns_(std::max<std::int64_t>(1, std::llround(1e9 / publish_rate))) {}

void SimClock::Start(const ::ros::Time& now, double sim_time) {
  started_ = true;
  t0_ = now;
  sim_base_ = sim_time;
  last_now_ = now;
  grid_k_ = 0;
}

::ros::Time SimClock::StampOf(double sim_time) const {
  const double d = sim_time - sim_base_;
  if (!std::isfinite(d) || d <= -t0_.toSec() || d > kMaxStampOffset) return ::ros::Time(0, 1);
  const ::ros::Time s = t0_ + ::ros::Duration(d);
  return s.isZero() ? ::ros::Time(0, 1) : s;
}

void SimClock::RebaseGrid(std::int64_t k, double sim_time) {
  ::ros::Duration advance;
  advance.fromNSec(k * period_ns_);
  t0_ += advance;
  sim_base_ = sim_time;
  grid_k_ = 0;
}

}  // namespace seadyn::rosnode
