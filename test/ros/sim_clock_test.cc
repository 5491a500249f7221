#include "seadyn/ros/sim_clock.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace seadyn::rosnode {
namespace {

TEST(RosSimClock, StampsFollowTheClockFromItsStart) {
  SimClock c(50.0);
  EXPECT_FALSE(c.started());
  c.Start(::ros::Time(100, 0), 2.5);
  EXPECT_TRUE(c.started());
  EXPECT_EQ(c.StampOf(2.5), ::ros::Time(100, 0));
  EXPECT_EQ(c.StampOf(3.0), ::ros::Time(100, 500000000));
  EXPECT_DOUBLE_EQ(c.SimTimeAt(::ros::Time(101, 0)), 3.5);
  EXPECT_DOUBLE_EQ(c.Lag(::ros::Time(101, 0), 3.0), 0.5);
  c.Delay(0.25);
  EXPECT_EQ(c.StampOf(2.5), ::ros::Time(100, 250000000));
}

TEST(RosSimClock, StampsNeverZeroOrOutOfRange) {
  SimClock c(50.0);
  c.Start(::ros::Time(10, 0), 0.0);
  EXPECT_EQ(c.StampOf(-10.0), ::ros::Time(0, 1));  // t0 + d would be zero
  EXPECT_EQ(c.StampOf(-20.0), ::ros::Time(0, 1));
  EXPECT_EQ(c.StampOf(std::numeric_limits<double>::quiet_NaN()), ::ros::Time(0, 1));
  EXPECT_EQ(c.StampOf(5.0e9), ::ros::Time(0, 1));
}

TEST(RosSimClock, TimeGoingBack) {
  SimClock c(50.0);
  EXPECT_FALSE(c.WentBack(::ros::Time(5, 0)));  // not started
  c.Start(::ros::Time(10, 0), 0.0);
  c.Observe(::ros::Time(12, 0));
  EXPECT_FALSE(c.WentBack(::ros::Time(12, 0)));
  EXPECT_TRUE(c.WentBack(::ros::Time(11, 0)));
  EXPECT_EQ(c.last_now(), ::ros::Time(12, 0));
  c.Stop();
  EXPECT_FALSE(c.WentBack(::ros::Time(11, 0)));
}

TEST(RosSimClock, GridWithTheClockSlack) {
  SimClock c(50.0);  // 20 ms
  EXPECT_DOUBLE_EQ(c.period(), 0.02);
  c.Start(::ros::Time(10, 0), 1.0);
  EXPECT_EQ(c.grid_index(), 0);
  EXPECT_EQ(c.GridIndexAt(::ros::Time(10, 19000000)), 0);
  // 10.02 s as rospy sends it (the nanosecond below) reaches the first grid time.
  EXPECT_EQ(c.GridIndexAt(::ros::Time(10, 19999999)), 1);
  EXPECT_EQ(c.GridIndexAt(::ros::Time(10, 19998999)), 0);  // more than 1 µs short
  EXPECT_EQ(c.GridIndexAt(::ros::Time(10, 100000000)), 5);
  EXPECT_EQ(c.NextGridTime(), 1.0 + 1.0 * (1e-9 * 20000000.0));
  c.SetGridIndex(3);
  EXPECT_EQ(c.NextGridTime(), 1.0 + 4.0 * (1e-9 * 20000000.0));
}

TEST(RosSimClock, RebasedGridRestartsThere) {
  SimClock c(50.0);
  c.Start(::ros::Time(10, 0), 1.0);
  c.SetGridIndex(2);
  c.RebaseGrid(4, 1.04);  // held at the second grid time, the clock at the fourth
  EXPECT_EQ(c.grid_index(), 0);
  EXPECT_EQ(c.StampOf(1.04), ::ros::Time(10, 80000000));
  EXPECT_EQ(c.GridIndexAt(::ros::Time(10, 100000000)), 1);
  EXPECT_EQ(c.NextGridTime(), 1.04 + 1.0 * c.period());
}

TEST(RosSimClock, PeriodInWholeNanoseconds) {
  EXPECT_EQ(SimClock(3.0).period(), 1e-9 * 333333333.0);
  EXPECT_EQ(SimClock(1e12).period(), 1e-9);  // at least 1 ns
}

}  // namespace
}  // namespace seadyn::rosnode
