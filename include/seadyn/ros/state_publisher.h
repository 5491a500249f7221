#pragma once
/// \file
/// The node's outputs for one state: ~state, ~markers (when subscribed or the topology
/// changed), ~points (when subscribed), one ~tow_wrench per attachment, ~winch (with payout)
/// and tf (the attachments, every ~tf_node_every-th node and the free end; never a repeated
/// stamp). The messages are built by outputs.h; this holds the publishers and what persists
/// between states.

#include <ros/node_handle.h>
#include <ros/publisher.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <string>
#include <vector>

#include "seadyn/ros/diagnostics.h"
#include "seadyn/ros/frames.h"
#include "seadyn/ros/live_inputs.h"
#include "seadyn/ros/live_model.h"
#include "seadyn/ros/outputs.h"
#include "seadyn/ros/params.h"

namespace seadyn::rosnode {

class StatePublisher {
 public:
  /// s: the period of the throttled error for a state with a non-finite value.
  static constexpr double kErrorPeriod = 2.0;

  /// Advertises the topics on `pnh` (private names); `options` is kept (must outlive this).
  StatePublisher(::ros::NodeHandle& pnh, const NodeOptions& options);

  /// Publishes the live state stamped `stamp` with `status`, the attachments' wrenches and
  /// the payout of `inputs`; records the tension statistics in `stats`. A state with a
  /// non-finite value is not published (an error, throttled) and nothing else is.
  void Publish(LiveModel& live, const FrameMap& frames, const ::ros::Time& stamp,
               const SolverStatus& status, const LiveInputs& inputs, StepStatistics* stats);

  /// The next markers start with a DELETEALL (the elements or bodies changed); `free_end` is
  /// the free-end node for tf (FreeEndNode; 0 none), when it may have changed.
  void TopologyChanged() { topology_pending_ = true; }
  void TopologyChanged(int free_end) {
    topology_pending_ = true;
    free_end_ = free_end;
  }
  /// A fresh clock (a new deck): tf may go back to earlier stamps.
  void ResetTfStamps() { tf_guard_ = StampGuard(); }

 private:
  void PublishAttachments(LiveModel& live, const FrameMap& frames, const ::ros::Time& stamp,
                          const LiveInputs& inputs);
  void PublishTf(const LiveModel& live, const FrameMap& frames, const ::ros::Time& stamp,
                 const LiveInputs& inputs);

  const NodeOptions& options_;
  ::ros::Publisher state_pub_, markers_pub_, points_pub_, wrench_pub_, winch_pub_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  StampGuard tf_guard_;
  int free_end_ = 0;
  bool topology_pending_ = true;
  seadyn::CableState state_msg_;
  visualization_msgs::MarkerArray markers_msg_;
  sensor_msgs::PointCloud2 points_msg_;
  std::vector<geometry_msgs::TransformStamped> transforms_;
};

}  // namespace seadyn::rosnode
