#include "seadyn/ros/state_publisher.h"

#include <ros/console.h>

#include <optional>
#include <utility>

namespace seadyn::rosnode {

StatePublisher::StatePublisher(::ros::NodeHandle& pnh, const NodeOptions& options)
    : options_(options) {
  state_pub_ = pnh.advertise<seadyn::CableState>("state", 10);
  markers_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("markers", 2);
  points_pub_ = pnh.advertise<sensor_msgs::PointCloud2>("points", 2);
  wrench_pub_ = pnh.advertise<geometry_msgs::WrenchStamped>("tow_wrench", 10);
  winch_pub_ = pnh.advertise<sensor_msgs::JointState>("winch", 10);
}

void StatePublisher::Publish(LiveModel& live, const FrameMap& frames, const ::ros::Time& stamp,
                             const SolverStatus& status, const LiveInputs& inputs,
                             StepStatistics* stats) {
  const model::Model& m = live.model();
  const model::State& s = live.state();
  const std::vector<double>& rates = inputs.payout_in_use();
  const std::vector<double> paid(rates.size(), frames.LengthToSi(live.paid_out()));
  if (!BuildCableState(m, s, frames, options_.world_frame, paid, rates, status, &state_msg_)) {
    ROS_ERROR_THROTTLE(kErrorPeriod, "seadyn_node: a non-finite value in the state: not published");
    return;
  }
  state_msg_.header.stamp = stamp;
  state_pub_.publish(state_msg_);
  stats->RecordTensions(m, s, frames);
  if (markers_pub_.getNumSubscribers() > 0 || topology_pending_) {
    if (BuildMarkers(m, s, frames, options_.world_frame, options_.markers, topology_pending_,
                     &markers_msg_)) {
      for (auto& mk : markers_msg_.markers) mk.header.stamp = stamp;
      markers_pub_.publish(markers_msg_);
      topology_pending_ = false;
    }
  }
  if (points_pub_.getNumSubscribers() > 0) {
    if (BuildPointCloud(
            m, s, frames, options_.world_frame,
            [&live](const Eigen::Vector3d& p) { return live.DepthOf(p); }, &points_msg_)) {
      points_msg_.header.stamp = stamp;
      points_pub_.publish(points_msg_);
    }
  }
  PublishAttachments(live, frames, stamp, inputs);
  if (live.payout_count() > 0) {
    sensor_msgs::JointState js;
    std::vector<double> tensions(rates.size(), 0.0);
    const std::vector<int> payout_elements = live.dyn_payout_elements();
    for (std::size_t k = 0; k < tensions.size() && k < payout_elements.size(); ++k) {
      const int e = payout_elements[k] - 1;
      if (e >= 0 && e < m.element_count()) tensions[k] = frames.ForceToSi(s.tensions[e]);
    }
    if (BuildWinch(paid, rates, tensions, &js)) {
      js.header.stamp = stamp;
      winch_pub_.publish(js);
    }
  }
  PublishTf(live, frames, stamp, inputs);
}

void StatePublisher::PublishAttachments(LiveModel& live, const FrameMap& frames,
                                        const ::ros::Time& stamp, const LiveInputs& inputs) {
  std::optional<Eigen::Vector3d> flow;
  std::vector<std::pair<double, double>> profile;
  if (inputs.current()) {
    flow = frames.LengthVectorToDeck(*inputs.current());
    profile = options_.current_profile.InDeckUnits(options_.units.length);
  }
  for (const Attachment& a : inputs.attachments()) {
    const Eigen::Vector3d f = frames.ForceToWorld(live.ForceAtNode(a.spec.node, flow, profile));
    geometry_msgs::WrenchStamped w;
    const bool has_frame = !a.spec.frame.empty() && a.has;
    const Eigen::Isometry3d link = has_frame ? Eigen::Isometry3d(a.vehicle * a.spec.link_in_vehicle)
                                             : Eigen::Isometry3d::Identity();
    const std::string frame_id = !a.spec.link.empty() ? a.spec.link
                                 : has_frame          ? a.spec.frame
                                                      : options_.world_frame;
    const Eigen::Vector3d r = has_frame ? a.spec.offset : Eigen::Vector3d::Zero();
    if (BuildWrench(f, link, r, frame_id, &w)) {
      w.header.stamp = stamp;
      wrench_pub_.publish(w);
    }
  }
}

void StatePublisher::PublishTf(const LiveModel& live, const FrameMap& frames,
                               const ::ros::Time& stamp, const LiveInputs& inputs) {
  // One sendTransform per step, never a repeated stamp.
  if (!tf_guard_.Due(stamp.toSec())) return;
  const model::State& s = live.state();
  transforms_.clear();
  for (const Attachment& a : inputs.attachments()) {
    transforms_.push_back(PointTransform(
        options_.world_frame, options_.tf_prefix + "attachment_" + std::to_string(a.spec.node),
        frames.PointToWorld(s.position(model::NodeId{a.spec.node}))));
  }
  BuildNodeTransforms(live.model(), s, frames, options_.world_frame, options_.tf_prefix,
                      options_.tf_node_every, free_end_, &transforms_);
  for (auto& t : transforms_) t.header.stamp = stamp;
  if (!transforms_.empty()) tf_broadcaster_.sendTransform(transforms_);
}

}  // namespace seadyn::rosnode
