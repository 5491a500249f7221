#include "seadyn/ros/live_inputs.h"

#include <ros/console.h>
#include <ros/time.h>

#include <algorithm>
#include <cmath>

#include "seadyn/ros/inputs.h"

namespace seadyn::rosnode {
namespace {

double NowSec() { return ::ros::Time::now().toSec(); }

/// The header's stamp (s), or now when it is zero (an unstamped message).
double StampOrNow(const std_msgs::Header& header) {
  return header.stamp.isZero() ? NowSec() : header.stamp.toSec();
}

void Warn(const InputGate& g) {
  ROS_WARN_THROTTLE(LiveInputs::kWarnPeriod, "seadyn_node: rejected input: %s",
                    g.Describe().c_str());
}

const char* KindOf(AttachmentSource source) {
  switch (source) {
    case AttachmentSource::kOdometry:
      return "odometry ";
    case AttachmentSource::kPose:
      return "pose ";
    case AttachmentSource::kTf:
      break;
  }
  return "tf ";
}

}  // namespace

LiveInputs::LiveInputs(const NodeOptions& options, const tf2_ros::Buffer* tf)
    : options_(options), tf_(tf) {
  for (const AttachmentSpec& s : options_.attachments) {
    Attachment a;
    a.spec = s;
    a.gate = InputGate(KindOf(s.source) + (s.source == AttachmentSource::kTf ? s.frame : s.topic) +
                           " (node " + std::to_string(s.node) + ")",
                       options_.gate);
    attachments_.push_back(std::move(a));
  }
  GateOptions pg = options_.gate;
  pg.check_order = false;
  pg.max_magnitude = kMaxPayoutRate;
  pg.timeout = 0.0;  // a rate holds until changed
  payout_gate_ = InputGate("payout_rate", pg);
  GateOptions cg = options_.gate;
  cg.max_magnitude = kMaxCurrentSpeed;
  current_gate_ = InputGate("current", cg);
}

void LiveInputs::Adopt(const LiveModel& live, const FrameMap& frames) {
  payout_in_use_.assign(static_cast<std::size_t>(std::max(1, live.payout_count())), 0.0);
  for (Attachment& a : attachments_) {
    a.has = false;
    a.diff.Reset();
    a.held = frames.PointToWorld(live.state().position(model::NodeId{a.spec.node}));
    a.gate.Seed(a.held);
  }
}

void LiveInputs::Start(double now) {
  for (Attachment& a : attachments_) a.gate.Start(now);
  current_gate_.Start(now);
}

bool LiveInputs::WorldFromFrame(const std::string& frame, const ::ros::Time& stamp,
                                Eigen::Isometry3d* world_from_frame) const {
  if (frame == options_.world_frame) {
    *world_from_frame = Eigen::Isometry3d::Identity();
    return true;
  }
  try {
    const geometry_msgs::TransformStamped ts =
        tf_->lookupTransform(options_.world_frame, frame, stamp, ::ros::Duration(0.0));
    *world_from_frame = ToIsometry(ts.transform);
    return world_from_frame->matrix().allFinite();
  } catch (const std::exception&) {
    try {  // the latest available
      const geometry_msgs::TransformStamped ts =
          tf_->lookupTransform(options_.world_frame, frame, ::ros::Time(0));
      *world_from_frame = ToIsometry(ts.transform);
      return world_from_frame->matrix().allFinite();
    } catch (const std::exception&) {
      return false;
    }
  }
}

bool LiveInputs::CheckPose(Attachment& a, const std_msgs::Header& header,
                           const geometry_msgs::Pose& pose, const PoseValues& raw,
                           Eigen::Isometry3d* world_from_frame) {
  Verdict bad = Verdict::kAccepted;
  if (!raw.allFinite()) {
    bad = Verdict::kNonFinite;
  } else if (header.frame_id.empty()) {
    bad = Verdict::kEmptyFrame;
  } else if (std::abs(QuaternionNorm(pose.orientation) - 1.0) > kQuaternionNormTolerance) {
    bad = Verdict::kImplausible;
  } else if (!WorldFromFrame(header.frame_id, header.stamp, world_from_frame)) {
    bad = Verdict::kUnknownFrame;
  }
  if (bad == Verdict::kAccepted) return true;
  a.gate.Reject(bad);
  Warn(a.gate);
  return false;
}

void LiveInputs::Accept(Attachment& a, double stamp, const Eigen::Isometry3d& vehicle,
                        const PoseValues& raw, const Twist* twist) {
  const Eigen::Vector3d point = (vehicle * a.spec.link_in_vehicle) * a.spec.offset;
  if (a.gate.Offer(stamp, raw, point) != Verdict::kAccepted) return Warn(a.gate);
  if (twist) {
    a.v = twist->v;
    a.w = twist->w;
    a.a = twist->a;
  } else {
    a.diff.Add(stamp, vehicle);
    a.v = a.diff.velocity();
    a.w = a.diff.angular_velocity();
    a.a = a.diff.acceleration().norm() > kMaxVehicleAcceleration ? Eigen::Vector3d::Zero()
                                                                 : a.diff.acceleration();
  }
  a.has = true;
  a.stamp = stamp;
  a.vehicle = vehicle;
}

void LiveInputs::OnOdometry(std::size_t i, const nav_msgs::Odometry& m) {
  Attachment& a = attachments_[i];
  const double stamp = StampOrNow(m.header);
  const PoseValues raw = ValuesOf(m);
  Eigen::Isometry3d world_from_frame;
  if (!CheckPose(a, m.header, m.pose.pose, raw, &world_from_frame)) return;
  const Eigen::Isometry3d vehicle = world_from_frame * ToIsometry(m.pose.pose);
  // REP 105: the twist is in the child (vehicle) frame; else in the header's frame.
  const Eigen::Matrix3d r = options_.odometry_twist_in_child_frame
                                ? Eigen::Matrix3d(vehicle.linear())
                                : Eigen::Matrix3d(world_from_frame.linear());
  Twist twist;
  twist.v = r * ToEigen(m.twist.twist.linear);
  twist.w = r * ToEigen(m.twist.twist.angular);
  twist.a = Eigen::Vector3d::Zero();
  if (a.has && stamp > a.stamp) twist.a = (twist.v - a.v) / (stamp - a.stamp);
  if (!twist.a.allFinite() || twist.a.norm() > kMaxVehicleAcceleration) twist.a.setZero();
  Accept(a, stamp, vehicle, raw, &twist);
}

void LiveInputs::OnPose(std::size_t i, const geometry_msgs::PoseStamped& m) {
  Attachment& a = attachments_[i];
  const double stamp = StampOrNow(m.header);
  const PoseValues raw = ValuesOf(m.pose);
  Eigen::Isometry3d world_from_frame;
  if (!CheckPose(a, m.header, m.pose, raw, &world_from_frame)) return;
  Accept(a, stamp, world_from_frame * ToIsometry(m.pose), raw, nullptr);
}

void LiveInputs::PollTf(Attachment& a) {
  geometry_msgs::TransformStamped ts;
  try {
    ts = tf_->lookupTransform(options_.world_frame, a.spec.frame, ::ros::Time(0));
  } catch (const std::exception&) {
    return;  // not yet available: held (stale after the timeout)
  }
  const double stamp = ts.header.stamp.toSec();
  if (a.has && !(stamp > a.stamp)) return;  // nothing new
  const PoseValues raw = ValuesOf(ts.transform);
  if (!raw.allFinite()) {
    a.gate.Reject(Verdict::kNonFinite);
    return Warn(a.gate);
  }
  Accept(a, stamp, ToIsometry(ts.transform), raw, nullptr);
}

void LiveInputs::OnPayout(double rate) {
  Eigen::Matrix<double, 1, 1> raw;
  raw << rate;
  if (payout_gate_.Offer(NowSec(), raw) != Verdict::kAccepted) return Warn(payout_gate_);
  payout_rate_ = rate;
}

void LiveInputs::OnCurrent(const std_msgs::Header& header, const geometry_msgs::Vector3& velocity) {
  const Eigen::Vector3d u = ToEigen(velocity);
  const double stamp = StampOrNow(header);
  Verdict bad = Verdict::kAccepted;
  Eigen::Isometry3d world_from_frame;
  if (!u.allFinite()) {
    bad = Verdict::kNonFinite;
  } else if (header.frame_id.empty()) {
    bad = Verdict::kEmptyFrame;
  } else if (!tf_ || !WorldFromFrame(header.frame_id, header.stamp, &world_from_frame)) {
    bad = Verdict::kUnknownFrame;
  }
  if (bad != Verdict::kAccepted) {
    current_gate_.Reject(bad);
    return Warn(current_gate_);
  }
  if (current_gate_.Offer(stamp, u) != Verdict::kAccepted) return Warn(current_gate_);
  current_ = world_from_frame.linear() * u;
}

solve::StepInputs::Motion LiveInputs::MotionOf(Attachment& a, const LiveModel& live,
                                               const FrameMap& frames, double target_stamp,
                                               double now) {
  if (a.spec.source == AttachmentSource::kTf) PollTf(a);
  solve::StepInputs::Motion mo;
  mo.node = a.spec.node;
  if (a.has && !a.gate.Stale(now)) {
    // The sample extrapolated to the target's stamp (at most kMaxExtrapolation either way:
    // also back in time when the simulation lags the samples, so that the position handed to
    // the stepper is consistent with the velocity).
    const double lead = std::clamp(target_stamp - a.stamp, -kMaxExtrapolation, kMaxExtrapolation);
    const PointKinematics k =
        PointOnBody(a.vehicle, a.v, a.w, a.spec.link_in_vehicle * a.spec.offset, a.a);
    a.held = k.position + lead * k.velocity;
    mo.position = frames.PointToDeck(a.held);
    mo.velocity = frames.LengthVectorToDeck(k.velocity);
    mo.acceleration = frames.LengthVectorToDeck(k.acceleration);
  } else {
    mo.position = frames.PointToDeck(a.held);  // held where it was
  }
  if (!mo.position.allFinite() || !mo.velocity.allFinite() || !mo.acceleration.allFinite()) {
    mo.position = live.state().position(model::NodeId{a.spec.node});
    mo.velocity.setZero();
    mo.acceleration.setZero();
  }
  return mo;
}

solve::StepInputs LiveInputs::MakeInputs(const LiveModel& live, const FrameMap& frames,
                                         double target, double target_stamp, double now) {
  solve::StepInputs in;
  for (Attachment& a : attachments_) {
    in.moved.push_back(MotionOf(a, live, frames, target_stamp, now));
  }
  if (live.payout_count() > 0) {
    const double dt = std::max(kMinPayoutStep, target - live.time());
    const double paid = frames.LengthToSi(live.paid_out());
    const double r = LimitPayoutRate(payout_rate_, paid, dt, options_.payout_stops);
    const auto ends = static_cast<std::size_t>(live.payout_count());
    payout_in_use_.assign(ends, r);
    in.payout_rate.assign(ends, frames.LengthToDeck(r));
  }
  if (current_) {  // the latest, or held when stale
    in.uniform_flow = frames.LengthVectorToDeck(*current_);
    in.flow_depth_factor = options_.current_profile.InDeckUnits(options_.units.length);
  }
  return in;
}

}  // namespace seadyn::rosnode
