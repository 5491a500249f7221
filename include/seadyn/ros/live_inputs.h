#pragma once
/// \file
/// The node's live inputs: each attachment's vehicle motion (nav_msgs/Odometry, PoseStamped or
/// a tf frame), the payout rate and the current, each through its input gate (input_gate.h),
/// and the solver inputs built from the latest accepted samples for one step. Not thread-safe:
/// the node calls it under its lock. Needs a tf buffer (frames of the messages, tf attachments)
/// but no node handle: subscribing is the node's.

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Vector3.h>
#include <nav_msgs/Odometry.h>
#include <std_msgs/Header.h>
#include <tf2_ros/buffer.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "seadyn/ros/attachment.h"
#include "seadyn/ros/frames.h"
#include "seadyn/ros/input_gate.h"
#include "seadyn/ros/live_model.h"
#include "seadyn/ros/msg_conversion.h"
#include "seadyn/ros/params.h"
#include "seadyn/solve/stepper.h"

namespace seadyn::rosnode {

/// One attachment at run time: its entry of ~attachments, its gate and its latest accepted
/// vehicle sample (world frame, SI).
struct Attachment {
  AttachmentSpec spec;
  InputGate gate;
  PoseDifferencer diff;  ///< velocities of pose and tf inputs
  bool has = false;      ///< a sample was accepted since the last reset
  double stamp = 0.0;    ///< s: the accepted sample's stamp
  Eigen::Isometry3d vehicle = Eigen::Isometry3d::Identity();  ///< vehicle frame in world
  Eigen::Vector3d v = Eigen::Vector3d::Zero();                ///< vehicle origin velocity (m/s)
  Eigen::Vector3d w = Eigen::Vector3d::Zero();                ///< angular velocity (rad/s)
  Eigen::Vector3d a = Eigen::Vector3d::Zero();                ///< origin acceleration (m/s²)
  Eigen::Vector3d held = Eigen::Vector3d::Zero();             ///< world position when held (m)
};

class LiveInputs {
 public:
  /// m/s: the payout gate's magnitude limit (no winch pays out faster).
  static constexpr double kMaxPayoutRate = 100.0;
  /// m/s: the current gate's magnitude limit (no ocean current is faster).
  static constexpr double kMaxCurrentSpeed = 20.0;
  /// m/s²: a vehicle acceleration (differenced from poses or odometry twists) above this is
  /// differencing noise (about 10 g) and taken as zero.
  static constexpr double kMaxVehicleAcceleration = 100.0;
  /// A pose's quaternion whose norm is further than this from 1 is implausible.
  static constexpr double kQuaternionNormTolerance = 0.1;
  /// s: the most an attachment sample is extrapolated to a step's stamp, either way.
  static constexpr double kMaxExtrapolation = 0.5;
  /// s: the shortest step the payout stops are judged over.
  static constexpr double kMinPayoutStep = 1e-6;
  /// s: the period of the throttled "rejected input" warning.
  static constexpr double kWarnPeriod = 2.0;

  /// The gates of `options` (attachments, payout rate, current); `tf` is looked up for message
  /// frames and tf attachments (kept, must outlive this). Adopt seeds them.
  LiveInputs(const NodeOptions& options, const tf2_ros::Buffer* tf);

  /// After a new model or a reset: no samples, every attachment held at its node of `live`,
  /// no payout in use.
  void Adopt(const LiveModel& live, const FrameMap& frames);
  /// Inputs without samples count as stale from ROS time `now` (s).
  void Start(double now);

  /// The attachment callbacks (`i` indexes attachments()).
  void OnOdometry(std::size_t i, const nav_msgs::Odometry& m);
  void OnPose(std::size_t i, const geometry_msgs::PoseStamped& m);
  /// ~payout_rate (m/s) and ~current / ~current_vector (m/s, in the header's frame).
  void OnPayout(double rate);
  void OnCurrent(const std_msgs::Header& header, const geometry_msgs::Vector3& velocity);

  /// The solver's inputs for a step of the model to `target` (s, simulation time) stamped
  /// `target_stamp` (s, ROS time), staleness judged at ROS time `now` (s): each attachment's
  /// motion (tf attachments polled first), the payout rate within the stops, the current. Deck
  /// units and axes.
  solve::StepInputs MakeInputs(const LiveModel& live, const FrameMap& frames, double target,
                               double target_stamp, double now);

  const std::vector<Attachment>& attachments() const { return attachments_; }
  const InputGate& payout_gate() const { return payout_gate_; }
  const InputGate& current_gate() const { return current_gate_; }
  /// The last accepted current (world, m/s), if any.
  const std::optional<Eigen::Vector3d>& current() const { return current_; }
  /// The payout rate in use per end (m/s, after the stops) at the last MakeInputs.
  const std::vector<double>& payout_in_use() const { return payout_in_use_; }

 private:
  /// The vehicle's velocities of an odometry sample (world).
  struct Twist {
    Eigen::Vector3d v, w, a;
  };

  /// The pose of `frame` in the world frame at `stamp` (else the latest; identity for the
  /// world frame). False when tf has none or it is not finite.
  bool WorldFromFrame(const std::string& frame, const ::ros::Time& stamp,
                      Eigen::Isometry3d* world_from_frame) const;
  /// The checks every pose input passes (finite, a frame, a unit quaternion, a known frame);
  /// a rejection is counted and warned about. On success `world_from_frame` is the frame's.
  bool CheckPose(Attachment& a, const std_msgs::Header& header, const geometry_msgs::Pose& pose,
                 const PoseValues& raw, Eigen::Isometry3d* world_from_frame);
  /// The common end of every attachment input: the attachment point of `vehicle` through the
  /// gate; on acceptance the sample is stored with `twist` (odometry) or, without one, the
  /// velocities of the differenced poses (pose and tf inputs; a rejected pose is not fed to
  /// the differencer).
  void Accept(Attachment& a, double stamp, const Eigen::Isometry3d& vehicle, const PoseValues& raw,
              const Twist* twist);
  /// A tf attachment: the latest transform of its frame, when newer than the last.
  void PollTf(Attachment& a);
  solve::StepInputs::Motion MotionOf(Attachment& a, const LiveModel& live, const FrameMap& frames,
                                     double target_stamp, double now);

  const NodeOptions& options_;
  const tf2_ros::Buffer* tf_;
  std::vector<Attachment> attachments_;
  InputGate payout_gate_, current_gate_;
  double payout_rate_ = 0.0;                ///< m/s requested
  std::vector<double> payout_in_use_;       ///< m/s per end, after the stops
  std::optional<Eigen::Vector3d> current_;  ///< world m/s
};

}  // namespace seadyn::rosnode
