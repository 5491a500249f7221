#include "seadyn/ros/node.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Header.h>
#include <std_msgs/String.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <mutex>
#include <optional>

#include "seadyn/LoadDeck.h"
#include "seadyn/RunCheck.h"
#include "seadyn/RunMode.h"
#include "seadyn/RunStatic.h"
#include "seadyn/ros/params.h"
#include "seadyn/run/check.h"

namespace seadyn::rosnode {
namespace {

Eigen::Isometry3d ToIsometry(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z)
          .normalized()
          .toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

Eigen::Isometry3d ToIsometry(const geometry_msgs::Transform& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.translation.x, p.translation.y, p.translation.z);
  return t;
}

Eigen::Vector3d ToEigen(const geometry_msgs::Vector3& v) { return {v.x, v.y, v.z}; }

double QuaternionNorm(const geometry_msgs::Quaternion& q) {
  return std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
}

geometry_msgs::Point ToPoint(const Eigen::Vector3d& v) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

std::optional<deck::SolutionMethod> ParseMethod(const std::string& m) {
  if (m == "MNR") return deck::SolutionMethod::kMnr;
  if (m == "RFB") return deck::SolutionMethod::kRfb;
  if (m == "SLI") return deck::SolutionMethod::kSli;
  if (m == "VRR") return deck::SolutionMethod::kVrr;
  if (m == "VRS") return deck::SolutionMethod::kVrs;
  return std::nullopt;
}

}  // namespace

struct SeadynNode::Impl {
  struct Attachment {
    AttachmentSpec spec;
    InputGate gate;
    PoseDifferencer diff;
    ::ros::Subscriber sub;
    bool has = false;
    double stamp = 0.0;
    Eigen::Isometry3d vehicle = Eigen::Isometry3d::Identity();  ///< vehicle frame in world
    Eigen::Vector3d v = Eigen::Vector3d::Zero();                ///< vehicle origin velocity (world)
    Eigen::Vector3d w = Eigen::Vector3d::Zero();                ///< angular velocity (world)
    Eigen::Vector3d a = Eigen::Vector3d::Zero();                ///< origin acceleration (world)
    Eigen::Vector3d last_v = Eigen::Vector3d::Zero();
    Eigen::Vector3d held = Eigen::Vector3d::Zero();   ///< world position when held
    Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< last wrench force (world, N)
  };

  ::ros::NodeHandle nh, pnh, snh;
  ::ros::CallbackQueue service_queue;
  std::unique_ptr<::ros::AsyncSpinner> service_spinner;
  NodeOptions opt;
  std::mutex mutex;
  std::optional<LiveModel> live;
  FrameMap frames;
  bool ok = false;
  bool paused = false;
  int generation = 0;  ///< bumped when the live model is replaced or reset

  // Clock: stamp = t0 + (state.time − sim_base).
  bool clock_started = false;
  ::ros::Time t0;
  double sim_base = 0.0;
  ::ros::Time last_now;
  // use_sim_time with ~realtime: stepped by each /clock message, on the grid
  // sim_base + k·period (k = grid_k; period = period_ns, exactly in nanoseconds).
  bool clock_driven = false;
  ::ros::Subscriber clock_sub;
  std::int64_t period_ns = 0;
  std::int64_t grid_k = 0;

  std::vector<Attachment> attachments;
  InputGate payout_gate, current_gate;
  double payout_rate = 0.0;                ///< m/s requested
  std::vector<double> payout_in_use;       ///< m/s per end, after the stops
  std::optional<Eigen::Vector3d> current;  ///< world m/s
  double current_stamp = 0.0;

  ::ros::Subscriber payout_sub, current_twist_sub, current_vector_sub;
  ::ros::Publisher state_pub, markers_pub, points_pub, wrench_pub, winch_pub;
  ::ros::Publisher mode_pub, check_pub;  ///< latched, published by run_mode / run_check
  ::ros::ServiceServer run_static_srv, load_deck_srv, reset_srv, pause_srv, mode_srv, check_srv;
  ::ros::Timer timer;
  ::ros::WallTimer wall_timer;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_broadcaster;
  std::unique_ptr<diagnostic_updater::Updater> updater;
  StampGuard tf_guard;
  int free_end = 0;
  bool topology_pending = true;
  double last_published_time = std::numeric_limits<double>::quiet_NaN();

  // Statistics for the diagnostics.
  double step_wall = 0.0, rtf = 0.0, max_tension_ratio = 0.0, max_tension = 0.0;
  int overruns = 0, steps = 0, iterations = 0, slack = 0, failures = 0;
  /// Wall-clock ticks that found the model more than kMaxLag behind the clock (the process was
  /// not scheduled, or the model is slower than real time) and skipped ahead: simulation time
  /// lost. (Up to kMaxLag the node catches up, kCatchUpPeriods periods a tick.)
  int skips = 0;
  double skipped = 0.0;  ///< s of simulation time skipped
  double residual = 0.0;
  // Step wall times since the last diagnostics report (mean and largest there).
  double wall_sum = 0.0, wall_max = 0.0;
  int wall_count = 0;
  std::string solver_message;
  uint8_t status = seadyn::CableState::STATUS_OK;
  std::chrono::steady_clock::time_point rtf_wall0;
  double rtf_sim0 = 0.0;

  seadyn::CableState state_msg;
  visualization_msgs::MarkerArray markers_msg;
  sensor_msgs::PointCloud2 points_msg;
  std::vector<geometry_msgs::TransformStamped> transforms;

  Impl(const ::ros::NodeHandle& n, const ::ros::NodeHandle& p) : nh(n), pnh(p), snh(p) {
    snh.setCallbackQueue(&service_queue);
    std::string why;
    if (!LoadNodeOptions(pnh, &opt, &why)) {
      ROS_FATAL("seadyn_node: %s", why.c_str());
      return;
    }
    paused = opt.start_paused;
    std::string text = opt.deck_text;
    std::string name = "<deck_text>";
    if (text.empty()) {
      name = opt.deck;
      if (!run::ReadFile(opt.deck, &text, &why)) {
        ROS_FATAL("seadyn_node: ~deck: %s", why.c_str());
        return;
      }
    }
    StartupReport report;
    std::optional<LiveModel> created = CreateLive(text, name, &report);
    for (const std::string& m : report.messages) ROS_INFO("seadyn_node: %s", m.c_str());
    if (!created) {
      for (const DeckError& e : report.errors) ROS_FATAL("seadyn_node: %s", e.text.c_str());
      return;
    }
    live = std::move(created);
    AdoptFrames();
    tf_buffer = std::make_unique<tf2_ros::Buffer>();
    tf_listener = std::make_unique<tf2_ros::TransformListener>(*tf_buffer, nh);
    tf_broadcaster = std::make_unique<tf2_ros::TransformBroadcaster>();
    MakeGates();

    state_pub = pnh.advertise<seadyn::CableState>("state", 10);
    markers_pub = pnh.advertise<visualization_msgs::MarkerArray>("markers", 2);
    points_pub = pnh.advertise<sensor_msgs::PointCloud2>("points", 2);
    wrench_pub = pnh.advertise<geometry_msgs::WrenchStamped>("tow_wrench", 10);
    winch_pub = pnh.advertise<sensor_msgs::JointState>("winch", 10);
    mode_pub = pnh.advertise<visualization_msgs::MarkerArray>("mode_shapes", 1, true);
    check_pub = pnh.advertise<std_msgs::String>("check_report", 1, true);
    for (std::size_t i = 0; i < attachments.size(); ++i) {
      Attachment& a = attachments[i];
      if (a.spec.source == AttachmentSource::kOdometry) {
        a.sub = nh.subscribe<nav_msgs::Odometry>(
            a.spec.topic, 10,
            [this, i](const nav_msgs::Odometry::ConstPtr& m) { OnOdometry(i, *m); },
            ::ros::VoidConstPtr(), ::ros::TransportHints().tcpNoDelay());
      } else if (a.spec.source == AttachmentSource::kPose) {
        a.sub = nh.subscribe<geometry_msgs::PoseStamped>(
            a.spec.topic, 10,
            [this, i](const geometry_msgs::PoseStamped::ConstPtr& m) { OnPose(i, *m); },
            ::ros::VoidConstPtr(), ::ros::TransportHints().tcpNoDelay());
      }
    }
    payout_sub = pnh.subscribe<std_msgs::Float64>(
        "payout_rate", 10, [this](const std_msgs::Float64::ConstPtr& m) { OnPayout(m->data); });
    current_twist_sub = pnh.subscribe<geometry_msgs::TwistStamped>(
        "current", 10, [this](const geometry_msgs::TwistStamped::ConstPtr& m) {
          OnCurrent(m->header, m->twist.linear);
        });
    current_vector_sub = pnh.subscribe<geometry_msgs::Vector3Stamped>(
        "current_vector", 10, [this](const geometry_msgs::Vector3Stamped::ConstPtr& m) {
          OnCurrent(m->header, m->vector);
        });

    run_static_srv = snh.advertiseService("run_static", &Impl::OnRunStatic, this);
    load_deck_srv = snh.advertiseService("load_deck", &Impl::OnLoadDeck, this);
    reset_srv = snh.advertiseService("reset", &Impl::OnReset, this);
    pause_srv = snh.advertiseService("pause", &Impl::OnPause, this);
    mode_srv = snh.advertiseService("run_mode", &Impl::OnRunMode, this);
    check_srv = snh.advertiseService("run_check", &Impl::OnRunCheck, this);
    service_spinner = std::make_unique<::ros::AsyncSpinner>(1, &service_queue);
    service_spinner->start();

    updater = std::make_unique<diagnostic_updater::Updater>(nh, pnh);
    updater->setHardwareID("seadyn");
    updater->add("solver", this, &Impl::SolverDiagnostics);
    updater->add("inputs", this, &Impl::InputDiagnostics);

    const double period = 1.0 / opt.publish_rate;
    period_ns = std::max<std::int64_t>(1, std::llround(1e9 / opt.publish_rate));
    clock_driven = opt.realtime && ::ros::Time::isSimTime();
    if (clock_driven) {
      // Simulation time: every /clock message in order (a timer's events coalesce under load,
      // and which ones do depends on the scheduler: stepping would not be reproducible).
      clock_sub = nh.subscribe<rosgraph_msgs::Clock>(
          "/clock", 1000, [this](const rosgraph_msgs::Clock::ConstPtr& m) { OnClock(m->clock); },
          ::ros::VoidConstPtr(), ::ros::TransportHints().tcpNoDelay());
    } else if (opt.realtime) {
      timer = nh.createTimer(::ros::Duration(period), [this](const ::ros::TimerEvent&) { Tick(); });
    } else {
      wall_timer = nh.createWallTimer(::ros::WallDuration(1e-4),
                                      [this](const ::ros::WallTimerEvent&) { Tick(); });
    }
    ok = true;
    ROS_INFO("seadyn_node: %d nodes, %d elements, %s, publishing at %g Hz%s",
             live->model().node_count(), live->model().element_count(),
             std::string(solve::ToString(live->dynamic_options().method)).c_str(), opt.publish_rate,
             opt.realtime ? "" : " (unthrottled)");
  }

  ~Impl() {
    if (service_spinner) service_spinner->stop();
    timer.stop();
    wall_timer.stop();
  }

  std::optional<LiveModel> CreateLive(const std::string& text, const std::string& name,
                                      StartupReport* report) {
    LiveOptions lo;
    lo.deck_text = text;
    lo.deck_name = name;
    lo.solver = opt.solver;
    lo.apply_init = opt.apply_init;
    lo.dt = opt.dt;
    for (const AttachmentSpec& a : opt.attachments) lo.attached_nodes.push_back(a.node);
    std::optional<LiveModel> m = LiveModel::Create(lo, report);
    if (!m) return m;
    for (const AttachmentSpec& a : opt.attachments) {
      if (a.node > m->model().node_count()) {
        report->errors.push_back({"~attachments: node " + std::to_string(a.node) +
                                      " is not in the deck (" +
                                      std::to_string(m->model().node_count()) + " nodes)",
                                  0, 0});
        return std::nullopt;
      }
    }
    return m;
  }

  // Called with the lock held (or before the threads start).
  void AdoptFrames() {
    const model::Gravity& g = live->model().flags.gravity;
    frames =
        FrameMap(opt.units, opt.rotation.value_or(GravityToWorldRotation(g)), opt.world_offset);
    std::vector<int> fixed = live->moved_nodes();
    for (const AttachmentSpec& a : opt.attachments) fixed.push_back(a.node);
    free_end = FreeEndNode(live->model(), fixed);
    topology_pending = true;
    clock_started = false;
    last_published_time = std::numeric_limits<double>::quiet_NaN();
    payout_in_use.assign(static_cast<std::size_t>(std::max(1, live->payout_count())), 0.0);
    for (Attachment& a : attachments) {
      a.has = false;
      a.diff.Reset();
      a.held = frames.PointToWorld(live->state().position(model::NodeId{a.spec.node}));
      a.gate.Seed(a.held);
    }
  }

  void MakeGates() {
    attachments.clear();
    for (const AttachmentSpec& s : opt.attachments) {
      Attachment a;
      a.spec = s;
      const char* kind = s.source == AttachmentSource::kOdometry ? "odometry "
                         : s.source == AttachmentSource::kPose   ? "pose "
                                                                 : "tf ";
      a.gate = InputGate(kind + (s.source == AttachmentSource::kTf ? s.frame : s.topic) +
                             " (node " + std::to_string(s.node) + ")",
                         opt.gate);
      a.held = frames.PointToWorld(live->state().position(model::NodeId{s.node}));
      a.gate.Seed(a.held);
      attachments.push_back(std::move(a));
    }
    GateOptions pg = opt.gate;
    pg.check_order = false;
    pg.max_magnitude = 100.0;  // m/s: no winch pays out faster
    pg.timeout = 0.0;          // a rate holds until changed
    payout_gate = InputGate("payout_rate", pg);
    GateOptions cg = opt.gate;
    cg.max_magnitude = 20.0;  // m/s: no ocean current is faster
    current_gate = InputGate("current", cg);
  }

  double NowSec() const { return ::ros::Time::now().toSec(); }

  /// The pose of `frame` in the world frame at `stamp` (identity when frame is the world).
  bool WorldFromFrame(const std::string& frame, const ::ros::Time& stamp, Eigen::Isometry3d* t) {
    if (frame == opt.world_frame) {
      *t = Eigen::Isometry3d::Identity();
      return true;
    }
    try {
      const geometry_msgs::TransformStamped ts =
          tf_buffer->lookupTransform(opt.world_frame, frame, stamp, ::ros::Duration(0.0));
      *t = ToIsometry(ts.transform);
      return t->matrix().allFinite();
    } catch (const std::exception&) {
      try {  // the latest available
        const geometry_msgs::TransformStamped ts =
            tf_buffer->lookupTransform(opt.world_frame, frame, ::ros::Time(0));
        *t = ToIsometry(ts.transform);
        return t->matrix().allFinite();
      } catch (const std::exception&) {
        return false;
      }
    }
  }

  void Warn(const InputGate& g) {
    ROS_WARN_THROTTLE(2.0, "seadyn_node: rejected input: %s", g.Describe().c_str());
  }

  /// Common end of the attachment callbacks: gate the attachment point, store on success.
  void AcceptVehicle(Attachment& a, double stamp, const Eigen::Isometry3d& vehicle,
                     const Eigen::Vector3d& v, const Eigen::Vector3d& w, const Eigen::Vector3d& acc,
                     const Eigen::Matrix<double, 13, 1>& raw) {
    const Eigen::Vector3d point = (vehicle * a.spec.link_in_vehicle) * a.spec.offset;
    const Verdict verdict = a.gate.Offer(stamp, raw, point);
    if (verdict != Verdict::kAccepted) {
      Warn(a.gate);
      return;
    }
    a.has = true;
    a.stamp = stamp;
    a.vehicle = vehicle;
    a.v = v;
    a.w = w;
    a.a = acc;
  }

  /// The checks every pose input passes (finite, a frame, a unit quaternion, a known frame);
  /// a rejection is counted and warned about. On success `world_from_frame` is the frame's pose.
  template <int N>
  bool CheckPose(Attachment& a, const std_msgs::Header& header, const geometry_msgs::Pose& p,
                 const Eigen::Matrix<double, N, 1>& raw, Eigen::Isometry3d* world_from_frame) {
    Verdict bad = Verdict::kAccepted;
    if (!raw.allFinite()) {
      bad = Verdict::kNonFinite;
    } else if (header.frame_id.empty()) {
      bad = Verdict::kEmptyFrame;
    } else if (std::abs(QuaternionNorm(p.orientation) - 1.0) > 0.1) {
      bad = Verdict::kImplausible;
    } else if (!WorldFromFrame(header.frame_id, header.stamp, world_from_frame)) {
      bad = Verdict::kUnknownFrame;
    }
    if (bad == Verdict::kAccepted) return true;
    a.gate.Reject(bad);
    Warn(a.gate);
    return false;
  }

  void OnOdometry(std::size_t i, const nav_msgs::Odometry& m) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!live) return;
    Attachment& a = attachments[i];
    const double stamp = m.header.stamp.isZero() ? NowSec() : m.header.stamp.toSec();
    Eigen::Matrix<double, 13, 1> raw;
    const auto& p = m.pose.pose;
    raw << p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y,
        p.orientation.z, p.orientation.w, m.twist.twist.linear.x, m.twist.twist.linear.y,
        m.twist.twist.linear.z, m.twist.twist.angular.x, m.twist.twist.angular.y,
        m.twist.twist.angular.z;
    Eigen::Isometry3d world_from_frame;
    if (!CheckPose(a, m.header, p, raw, &world_from_frame)) return;
    const Eigen::Isometry3d vehicle = world_from_frame * ToIsometry(p);
    Eigen::Vector3d v = ToEigen(m.twist.twist.linear), w = ToEigen(m.twist.twist.angular);
    const Eigen::Matrix3d r = opt.odometry_twist_in_child_frame
                                  ? Eigen::Matrix3d(vehicle.linear())
                                  : Eigen::Matrix3d(world_from_frame.linear());
    v = r * v;
    w = r * w;
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    if (a.has && stamp > a.stamp) acc = (v - a.v) / (stamp - a.stamp);
    if (!acc.allFinite() || acc.norm() > 100.0) acc.setZero();  // differencing noise
    AcceptVehicle(a, stamp, vehicle, v, w, acc, raw);
  }

  void OnPose(std::size_t i, const geometry_msgs::PoseStamped& m) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!live) return;
    Attachment& a = attachments[i];
    const double stamp = m.header.stamp.isZero() ? NowSec() : m.header.stamp.toSec();
    Eigen::Matrix<double, 13, 1> raw = Eigen::Matrix<double, 13, 1>::Zero();
    const auto& p = m.pose;
    raw.head<7>() << p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y,
        p.orientation.z, p.orientation.w;
    Eigen::Isometry3d world_from_frame;
    if (!CheckPose(a, m.header, p, raw, &world_from_frame)) return;
    const Eigen::Isometry3d vehicle = world_from_frame * ToIsometry(p);
    // Gate first (so a rejected pose does not enter the differencer), then difference.
    const Eigen::Vector3d point = (vehicle * a.spec.link_in_vehicle) * a.spec.offset;
    if (a.gate.Offer(stamp, raw, point) != Verdict::kAccepted) return Warn(a.gate);
    a.diff.Add(stamp, vehicle);
    a.has = true;
    a.stamp = stamp;
    a.vehicle = vehicle;
    a.v = a.diff.velocity();
    a.w = a.diff.angular_velocity();
    a.a = a.diff.acceleration().norm() > 100.0 ? Eigen::Vector3d::Zero() : a.diff.acceleration();
  }

  void PollTf(Attachment& a) {
    Eigen::Isometry3d vehicle;
    geometry_msgs::TransformStamped ts;
    try {
      ts = tf_buffer->lookupTransform(opt.world_frame, a.spec.frame, ::ros::Time(0));
    } catch (const std::exception&) {
      return;  // not yet available: held (stale after the timeout)
    }
    const double stamp = ts.header.stamp.toSec();
    if (a.has && !(stamp > a.stamp)) return;  // nothing new
    Eigen::Matrix<double, 13, 1> raw = Eigen::Matrix<double, 13, 1>::Zero();
    raw.head<7>() << ts.transform.translation.x, ts.transform.translation.y,
        ts.transform.translation.z, ts.transform.rotation.x, ts.transform.rotation.y,
        ts.transform.rotation.z, ts.transform.rotation.w;
    if (!raw.allFinite()) {
      a.gate.Reject(Verdict::kNonFinite);
      return Warn(a.gate);
    }
    vehicle = ToIsometry(ts.transform);
    const Eigen::Vector3d point = (vehicle * a.spec.link_in_vehicle) * a.spec.offset;
    if (a.gate.Offer(stamp, raw, point) != Verdict::kAccepted) return Warn(a.gate);
    a.diff.Add(stamp, vehicle);
    a.has = true;
    a.stamp = stamp;
    a.vehicle = vehicle;
    a.v = a.diff.velocity();
    a.w = a.diff.angular_velocity();
    a.a = a.diff.acceleration().norm() > 100.0 ? Eigen::Vector3d::Zero() : a.diff.acceleration();
  }

  void OnPayout(double rate) {
    std::lock_guard<std::mutex> lock(mutex);
    Eigen::Matrix<double, 1, 1> raw;
    raw << rate;
    if (payout_gate.Offer(NowSec(), raw) != Verdict::kAccepted) return Warn(payout_gate);
    payout_rate = rate;
  }

  void OnCurrent(const std_msgs::Header& h, const geometry_msgs::Vector3& v) {
    std::lock_guard<std::mutex> lock(mutex);
    const Eigen::Vector3d u = ToEigen(v);
    const double stamp = h.stamp.isZero() ? NowSec() : h.stamp.toSec();
    if (!u.allFinite()) {
      current_gate.Reject(Verdict::kNonFinite);
      return Warn(current_gate);
    }
    if (h.frame_id.empty()) {
      current_gate.Reject(Verdict::kEmptyFrame);
      return Warn(current_gate);
    }
    Eigen::Isometry3d world_from_frame;
    if (!tf_buffer || !WorldFromFrame(h.frame_id, h.stamp, &world_from_frame)) {
      current_gate.Reject(Verdict::kUnknownFrame);
      return Warn(current_gate);
    }
    if (current_gate.Offer(stamp, u) != Verdict::kAccepted) return Warn(current_gate);
    current = world_from_frame.linear() * u;
    current_stamp = stamp;
  }

  void StartClock(const ::ros::Time& now) {
    clock_started = true;
    t0 = now;
    sim_base = live->time();
    last_now = now;
    rtf_wall0 = std::chrono::steady_clock::now();
    rtf_sim0 = live->time();
    const double n = now.toSec();
    for (Attachment& a : attachments) a.gate.Start(n);
    current_gate.Start(n);
  }

  /// Time went backwards (a simulator restarted): back to the start-up state; the clock then
  /// restarts at `now` (AdoptFrames clears clock_started). Returns whether it did.
  bool ResetIfClockWentBack(const ::ros::Time& now) {
    if (!clock_started || !(now < last_now)) return false;
    ROS_WARN("seadyn_node: time went backwards (%.3f -> %.3f): model reset", last_now.toSec(),
             now.toSec());
    live->Reset();
    ++generation;
    AdoptFrames();
    return true;
  }

  ::ros::Time StampOf(double sim_time) const {
    // t0 + a Duration (not a sum of seconds: a double of 1.8e9 s resolves only 0.2 µs).
    const double d = sim_time - sim_base;
    if (!std::isfinite(d) || d <= -t0.toSec() || d > 4.0e9) return ::ros::Time(0, 1);
    const ::ros::Time s = t0 + ::ros::Duration(d);
    return s.isZero() ? ::ros::Time(0, 1) : s;
  }

  void Tick() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (live) StepAndPublish();
    }
    updater->update();
  }

  /// One /clock message (use_sim_time with ~realtime; every message, in order).
  void OnClock(const ::ros::Time& now) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (live) StepToClock(now);
    }
    updater->update();
  }

  /// Simulation time, deterministic: the first /clock message (after start-up, a reset, a new
  /// deck or a resume) is t0 and publishes the state there; then every grid time
  /// sim_base + k·period the clock passes is one AdvanceTo to exactly that time (the same
  /// doubles in every replay) and one published state, however the messages arrive. The inputs
  /// are the latest accepted samples, their staleness judged at the message's clock time. So the
  /// same /clock sequence with the same inputs gives the same states bit for bit.
  void StepToClock(const ::ros::Time& now) {
    if (now.isZero()) return;
    ResetIfClockWentBack(now);
    const double period = 1e-9 * static_cast<double>(period_ns);
    if (!clock_started) {
      StartClock(now);
      grid_k = 0;
      if (paused) {
        status = seadyn::CableState::STATUS_HELD;
      } else if (status == seadyn::CableState::STATUS_HELD) {
        status = seadyn::CableState::STATUS_OK;
      }
      last_published_time = live->time();
      Publish();
      return;
    }
    last_now = now;
    // A clock within 1 µs short of a grid time has reached it (rospy's Time.from_sec truncates
    // to the nanosecond below: 10.02 s arrives as 10.019999999 s).
    constexpr std::int64_t kClockSlackNs = 1000;
    const std::int64_t k_now = ((now - t0).toNSec() + kClockSlackNs) / period_ns;
    if (k_now <= grid_k) return;
    if (paused) {
      grid_k = k_now;
      status = seadyn::CableState::STATUS_HELD;
      Publish();
      return;
    }
    while (grid_k < k_now) {
      const double t = sim_base + static_cast<double>(grid_k + 1) * period;
      const auto w0 = std::chrono::steady_clock::now();
      const solve::StepReport report = live->AdvanceTo(t, MakeInputs(t, now.toSec()));
      ++grid_k;
      Record(report, std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count(),
             period);
      if (report.failed()) {
        // Held: the clock is re-based at this message's last grid time, so the held state is
        // stamped there and the next grid time retries one period from it with the inputs of
        // then (not an ever longer catch-up). The simulation time lags the clock from now on.
        ::ros::Duration advance;
        advance.fromNSec(k_now * period_ns);
        t0 += advance;
        sim_base = live->time();
        grid_k = 0;
        last_published_time = live->time();
        Publish();
        break;
      }
      last_published_time = live->time();
      Publish();
    }
  }

  /// The statistics and status of one stepping call that took `wall` s of wall time.
  void Record(const solve::StepReport& report, double wall, double period) {
    step_wall = wall;
    wall_sum += wall;
    wall_max = std::max(wall_max, wall);
    ++wall_count;
    ++steps;
    if (opt.realtime && step_wall > period) ++overruns;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - rtf_wall0).count();
    if (elapsed > 0.0) rtf = (live->time() - rtf_sim0) / elapsed;
    iterations = report.iterations;
    residual = std::isfinite(report.residual) ? report.residual : 0.0;
    if (report.topology_changed) {
      topology_pending = true;
      std::vector<int> fixed = live->moved_nodes();
      for (const AttachmentSpec& a : opt.attachments) fixed.push_back(a.node);
      free_end = FreeEndNode(live->model(), fixed);
    }
    if (report.failed()) {
      // The manual's own message (section 10.3), e.g. DYNAMIC SOLUTION DOES NOT CONVERGE AT
      // TIME t WITH A TIME INCREMENT OF dt LAST TWO NORMS n1 n2; LiveModel kept the last good
      // state (never a non-finite one), which is what is published.
      ++failures;
      status = seadyn::CableState::STATUS_FAILED;
      solver_message = report.messages.empty() ? "the step failed" : report.messages.back();
      ROS_WARN_THROTTLE(2.0, "seadyn_node: %s (the last good state, t = %.6g s, is kept)",
                        solver_message.c_str(), live->time());
    } else {
      status = seadyn::CableState::STATUS_OK;
      if (!report.messages.empty()) solver_message = report.messages.back();
    }
  }

  /// Wall clock: the largest lag (s) caught up; beyond it the clock skips ahead.
  static constexpr double kMaxLag = 1.0;
  /// Wall clock: the most publish periods one tick steps while catching up.
  static constexpr double kCatchUpPeriods = 5.0;

  /// Wall clock (a ros::Timer at ~publish_rate) or unthrottled (~realtime false).
  void StepAndPublish() {
    const ::ros::Time now = ::ros::Time::now();
    if (now.isZero()) return;  // use_sim_time without /clock yet
    ResetIfClockWentBack(now);
    if (!clock_started) StartClock(now);
    last_now = now;
    const double period = 1.0 / opt.publish_rate;
    double target = opt.realtime ? sim_base + (now - t0).toSec() : live->time() + period;
    if (opt.realtime && target - live->time() > kMaxLag) {
      // Far behind (a long stall, or a model slower than real time): skip ahead rather than
      // try to catch up; the simulation time lost is counted.
      ++skips;
      const double skip = target - live->time() - period;
      skipped += skip;
      t0 += ::ros::Duration(skip);
      target = live->time() + period;
    } else if (opt.realtime && target - live->time() > kCatchUpPeriods * period) {
      // Behind after a short stall: catch up at most kCatchUpPeriods periods a tick (the states
      // keep their own simulation time stamps meanwhile), so no simulation time is lost and the
      // attachments' motion stays continuous.
      target = live->time() + kCatchUpPeriods * period;
    }
    bool stepped = false;
    if (!paused && target > live->time() + 1e-9) {
      const auto w0 = std::chrono::steady_clock::now();
      const solve::StepReport report = live->AdvanceTo(target, MakeInputs(target, now.toSec()));
      Record(report, std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count(),
             period);
      stepped = true;
      if (report.failed() && opt.realtime) {
        // Held: the clock is re-based so the held state is stamped now and the next tick retries
        // one period from it (not an ever longer catch-up).
        const double behind = (now - t0).toSec() - (live->time() - sim_base);
        if (behind > 0.0) t0 += ::ros::Duration(behind);
      }
    }
    if (paused) status = seadyn::CableState::STATUS_HELD;
    // Running but nothing stepped (the clock did not advance, e.g. two timer events at one
    // time): no second message with the same state and stamp.
    if (!paused && !stepped && live->time() == last_published_time) return;
    last_published_time = live->time();
    Publish();
  }

  solve::StepInputs MakeInputs(double target, double now) {
    solve::StepInputs in;
    const double dt = std::max(1e-6, target - live->time());
    const double target_stamp = StampOf(target).toSec();
    for (Attachment& a : attachments) {
      if (a.spec.source == AttachmentSource::kTf) PollTf(a);
      solve::StepInputs::Motion mo;
      mo.node = a.spec.node;
      if (a.has && !a.gate.Stale(now)) {
        // The sample extrapolated to the target's stamp (at most half a second either way:
        // also back in time when the simulation lags the samples, so that the position handed
        // to the stepper is consistent with the velocity).
        const double lead = std::clamp(target_stamp - a.stamp, -0.5, 0.5);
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
        mo.position = live->state().position(model::NodeId{a.spec.node});
        mo.velocity.setZero();
        mo.acceleration.setZero();
      }
      in.moved.push_back(mo);
    }
    if (live->payout_count() > 0) {
      const double paid = frames.LengthToSi(live->paid_out());
      const double r = LimitPayoutRate(payout_rate, paid, dt, opt.payout_stops);
      payout_in_use.assign(static_cast<std::size_t>(live->payout_count()), r);
      in.payout_rate.assign(static_cast<std::size_t>(live->payout_count()), frames.LengthToDeck(r));
    }
    if (current && !current_gate.Stale(now)) {
      in.uniform_flow = frames.LengthVectorToDeck(*current);
      in.flow_depth_factor = opt.current_profile.InDeckUnits(opt.units.length);
    } else if (current) {
      in.uniform_flow = frames.LengthVectorToDeck(*current);  // held
      in.flow_depth_factor = opt.current_profile.InDeckUnits(opt.units.length);
    }
    return in;
  }

  void Publish() {
    const model::Model& m = live->model();
    const model::State& s = live->state();
    const ::ros::Time stamp = StampOf(s.time);
    SolverStatus st;
    st.status = status;
    st.message = solver_message;
    st.iterations = iterations;
    st.residual = residual;
    const std::vector<double> paid(payout_in_use.size(), frames.LengthToSi(live->paid_out()));
    if (!BuildCableState(m, s, frames, opt.world_frame, paid, payout_in_use, st, &state_msg)) {
      ROS_ERROR_THROTTLE(2.0, "seadyn_node: a non-finite value in the state: not published");
      return;
    }
    state_msg.header.stamp = stamp;
    state_pub.publish(state_msg);
    // Tension statistics.
    max_tension = 0.0;
    max_tension_ratio = 0.0;
    slack = 0;
    for (int e = 0; e < m.element_count(); ++e) {
      if (!s.active[static_cast<std::size_t>(e)]) continue;
      const double t = s.tensions[e];
      if (t <= 0.0) ++slack;
      max_tension = std::max(max_tension, frames.ForceToSi(t));
      const double ult = m.material_of(m.elements[static_cast<std::size_t>(e)]).ultimate_tension;
      if (ult > 0.0) max_tension_ratio = std::max(max_tension_ratio, t / ult);
    }
    if (markers_pub.getNumSubscribers() > 0 || topology_pending) {
      if (BuildMarkers(m, s, frames, opt.world_frame, opt.markers, topology_pending,
                       &markers_msg)) {
        for (auto& mk : markers_msg.markers) mk.header.stamp = stamp;
        markers_pub.publish(markers_msg);
        topology_pending = false;
      }
    }
    if (points_pub.getNumSubscribers() > 0) {
      if (BuildPointCloud(
              m, s, frames, opt.world_frame,
              [this](const Eigen::Vector3d& p) { return live->DepthOf(p); }, &points_msg)) {
        points_msg.header.stamp = stamp;
        points_pub.publish(points_msg);
      }
    }
    // Wrenches and winch.
    std::optional<Eigen::Vector3d> flow;
    std::vector<std::pair<double, double>> profile;
    if (current) {
      flow = frames.LengthVectorToDeck(*current);
      profile = opt.current_profile.InDeckUnits(opt.units.length);
    }
    for (Attachment& a : attachments) {
      const Eigen::Vector3d f = frames.ForceToWorld(live->ForceAtNode(a.spec.node, flow, profile));
      a.force = f;
      geometry_msgs::WrenchStamped w;
      const bool has_frame = !a.spec.frame.empty() && a.has;
      const Eigen::Isometry3d link = has_frame
                                         ? Eigen::Isometry3d(a.vehicle * a.spec.link_in_vehicle)
                                         : Eigen::Isometry3d::Identity();
      const std::string frame_id = !a.spec.link.empty() ? a.spec.link
                                   : has_frame          ? a.spec.frame
                                                        : opt.world_frame;
      const Eigen::Vector3d r = has_frame ? a.spec.offset : Eigen::Vector3d::Zero();
      if (BuildWrench(f, link, r, frame_id, &w)) {
        w.header.stamp = stamp;
        wrench_pub.publish(w);
      }
    }
    if (live->payout_count() > 0) {
      sensor_msgs::JointState js;
      std::vector<double> tensions(payout_in_use.size(), 0.0);
      for (std::size_t k = 0; k < tensions.size() && k < live->dyn_payout_elements().size(); ++k) {
        const int e = live->dyn_payout_elements()[k] - 1;
        if (e >= 0 && e < m.element_count()) tensions[k] = frames.ForceToSi(s.tensions[e]);
      }
      if (BuildWinch(paid, payout_in_use, tensions, &js)) {
        js.header.stamp = stamp;
        winch_pub.publish(js);
      }
    }
    // tf: one sendTransform per step, never a repeated stamp.
    if (tf_guard.Due(stamp.toSec())) {
      transforms.clear();
      for (const Attachment& a : attachments) {
        transforms.push_back(PointTransform(
            opt.world_frame, opt.tf_prefix + "attachment_" + std::to_string(a.spec.node),
            frames.PointToWorld(s.position(model::NodeId{a.spec.node}))));
      }
      BuildNodeTransforms(m, s, frames, opt.world_frame, opt.tf_prefix, opt.tf_node_every, free_end,
                          &transforms);
      for (auto& t : transforms) t.header.stamp = stamp;
      if (!transforms.empty()) tf_broadcaster->sendTransform(transforms);
    }
  }

  void SolverDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& d) {
    std::lock_guard<std::mutex> lock(mutex);
    const double budget = 1.0 / opt.publish_rate;
    unsigned char level = diagnostic_msgs::DiagnosticStatus::OK;
    std::string summary = "stepping";
    if (!live) {
      level = diagnostic_msgs::DiagnosticStatus::ERROR;
      summary = "no model";
    } else if (status == seadyn::CableState::STATUS_FAILED) {
      level = diagnostic_msgs::DiagnosticStatus::ERROR;
      // Says why in the manual's terms and that the last good state is what is shown.
      char kept[96];
      std::snprintf(kept, sizeof(kept), "; the last good state (t = %.6g s) is kept", live->time());
      summary = "solver failed: " + solver_message + kept;
    } else if (paused) {
      summary = "paused";
    } else if (opt.realtime && step_wall > budget) {
      level = diagnostic_msgs::DiagnosticStatus::WARN;
      summary = "step wall time over budget";
    } else if (max_tension_ratio > 1.0) {
      level = diagnostic_msgs::DiagnosticStatus::WARN;
      summary = "tension above TENULT";
    }
    d.summary(level, summary);
    d.add("simulation time (s)", live ? live->time() : 0.0);
    d.add("real-time factor", rtf);
    d.add("step wall time (s)", step_wall);
    // Over the steps since the previous report (then reset).
    d.add("step wall time mean (s)", wall_count > 0 ? wall_sum / wall_count : 0.0);
    d.add("step wall time max (s)", wall_max);
    d.add("steps since last report", wall_count);
    wall_sum = wall_max = 0.0;
    wall_count = 0;
    d.add("step budget (s)", budget);
    d.add("overruns", overruns);  // steps whose wall time exceeded the budget
    d.add("skips", skips);
    d.add("skipped time (s)", skipped);
    d.add("steps", steps);
    d.add("iterations", iterations);
    d.add("residual", residual);
    d.add("failures", failures);
    d.add("max tension (N)", max_tension);
    d.add("max tension / TENULT", max_tension_ratio);
    d.add("slack elements", slack);
    d.add("paid out (m)", live ? frames.LengthToSi(live->paid_out()) : 0.0);
    d.add("message", solver_message);
  }

  void InputDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& d) {
    std::lock_guard<std::mutex> lock(mutex);
    const double now = NowSec();
    int stale = 0, rejected = 0;
    for (const Attachment& a : attachments) {
      const bool is_stale = a.gate.Stale(now);
      stale += is_stale;
      rejected += a.gate.rejected();
      d.add(a.gate.name(), a.gate.Describe() + (is_stale ? " (stale: held)" : "") +
                               (a.has ? "" : " (no sample yet)"));
    }
    d.add("payout_rate", payout_gate.Describe());
    d.add("current",
          current_gate.Describe() + (current && current_gate.Stale(now) ? " (stale: held)" : ""));
    rejected += payout_gate.rejected() + current_gate.rejected();
    if (stale > 0) {
      d.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                std::to_string(stale) + " stale input(s) held; " + std::to_string(rejected) +
                    " message(s) rejected");
    } else if (rejected > 0) {
      d.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                std::to_string(rejected) + " message(s) rejected");
    } else {
      d.summary(diagnostic_msgs::DiagnosticStatus::OK, "inputs ok");
    }
  }

  // ------------------------------------------------------------------ services (own queue)
  bool OnRunStatic(seadyn::RunStatic::Request& req, seadyn::RunStatic::Response& res) {
    StaticRequest r;
    if (req.analysis == "DEAD") {
      r.type = deck::SaoType::kDead;
    } else if (req.analysis.empty() || req.analysis == "LIVE") {
      r.type = deck::SaoType::kLive;
    } else {
      res.success = false;
      res.status = "failed";
      res.message = "analysis must be DEAD or LIVE, got '" + req.analysis + "'";
      return true;
    }
    if (!req.method.empty()) {
      r.method = ParseMethod(req.method);
      if (!r.method) {
        res.success = false;
        res.status = "failed";
        res.message = "method must be MNR, RFB, SLI, VRR or VRS, got '" + req.method + "'";
        return true;
      }
    }
    r.rerr = req.rerr;
    r.derr = req.derr;
    r.steps = req.steps;
    r.from_live_state = req.from_live_state;
    if (req.load_nodes.size() != req.load_forces.size()) {
      res.success = false;
      res.status = "failed";
      res.message = "load_nodes and load_forces must have the same length";
      return true;
    }
    std::optional<model::Model> m;
    model::State start;
    FrameMap f;
    int gen = 0;
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (!live) return false;
      m = live->model();
      start = live->StaticStart(r);
      f = frames;
      gen = generation;
    }
    for (std::size_t i = 0; i < req.load_nodes.size(); ++i) {
      const Eigen::Vector3d fw = ToEigen(req.load_forces[i]);
      if (!fw.allFinite()) {
        res.success = false;
        res.status = "failed";
        res.message = "load_forces has a non-finite value";
        return true;
      }
      r.loads.emplace_back(req.load_nodes[i], f.ForceToDeck(fw));
    }
    const solve::StaticResult result = SolveStaticRequest(*m, start, r);
    res.success = !result.summary.failed();
    res.status = std::string(solve::ToString(result.summary.status));
    for (const std::string& s : result.summary.messages) {
      res.message += (res.message.empty() ? "" : "; ") + s;
    }
    res.iterations = result.summary.iterations;
    res.residual = result.summary.residual;
    const model::State& s = result.state;
    for (int i = 0; i < m->node_count(); ++i) {
      res.node_ids.push_back(i + 1);
      res.positions.push_back(ToPoint(f.PointToWorld(s.position(model::NodeId::FromIndex(i)))));
    }
    for (int e = 0; e < m->element_count(); ++e) {
      res.element_ids.push_back(e + 1);
      res.tensions.push_back(f.ForceToSi(s.tensions[e]));
    }
    if (req.adopt && res.success) {
      std::lock_guard<std::mutex> lock(mutex);
      std::string why;
      if (gen != generation) {
        res.message += (res.message.empty() ? "" : "; ") +
                       std::string("not adopted: the model changed meanwhile");
      } else if (!live->Adopt(s, &why)) {
        res.message += (res.message.empty() ? "" : "; ") + ("not adopted: " + why);
      } else {
        topology_pending = true;
      }
    }
    return true;
  }

  bool OnLoadDeck(seadyn::LoadDeck::Request& req, seadyn::LoadDeck::Response& res) {
    std::string text = req.text, name = "<load_deck text>", why;
    if (!req.path.empty()) {
      name = req.path;
      if (!run::ReadFile(req.path, &text, &why)) {
        res.success = false;
        res.message = why;
        res.errors.push_back(req.path + ": error: " + why);
        res.lines.push_back(0);
        res.columns.push_back(0);
        return true;
      }
    }
    StartupReport report;
    std::optional<LiveModel> created = CreateLive(text, name, &report);
    if (!created) {
      res.success = false;
      for (const DeckError& e : report.errors) {
        res.errors.push_back(e.text);
        res.lines.push_back(e.line);
        res.columns.push_back(e.column);
      }
      res.message = res.errors.empty() ? "the deck could not be started" : res.errors.front();
      res.message += " (the old model keeps running)";
      return true;
    }
    std::lock_guard<std::mutex> lock(mutex);
    live = std::move(created);
    ++generation;
    AdoptFrames();
    tf_guard = StampGuard();  // a fresh clock
    res.success = true;
    res.message = "loaded " + name + ": " + std::to_string(live->model().node_count()) +
                  " nodes, " + std::to_string(live->model().element_count()) + " elements";
    ROS_INFO("seadyn_node: %s", res.message.c_str());
    return true;
  }

  bool OnReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!live) return false;
    live->Reset();
    ++generation;
    AdoptFrames();
    res.success = true;
    res.message = "reset to the start-up state";
    return true;
  }

  bool OnPause(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
    std::lock_guard<std::mutex> lock(mutex);
    const bool was = paused;
    paused = req.data;
    if (was && !paused && live) {
      // Resume from where it stopped: the clock restarts at the held state.
      clock_started = false;
    }
    res.success = true;
    res.message = paused ? "paused" : "running";
    return true;
  }

  /// Joins messages with "; ".
  static std::string Join(const std::vector<std::string>& parts) {
    std::string out;
    for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
    return out;
  }

  bool OnRunMode(seadyn::RunMode::Request& req, seadyn::RunMode::Response& res) {
    res.success = false;
    if (req.modes < 0) {
      res.message = "modes must be >= 0 (0 = 10), got " + std::to_string(req.modes);
      return true;
    }
    if (!std::isfinite(req.amplitude) || req.amplitude < 0.0) {
      res.message = "amplitude must be a finite number >= 0 (m; 0 = 10 % of the cable's extent)";
      return true;
    }
    // Copies under the lock; the solve runs outside it (stepping never waits).
    std::optional<model::Model> m;
    model::State state;
    FrameMap f;
    std::vector<int> held;
    MarkerOptions mo;
    std::string world;
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (!live) {
        res.message = "no model";
        return true;
      }
      m = live->model();
      state = live->state();
      f = frames;
      held = live->held_nodes();
      mo = opt.markers;
      world = opt.world_frame;
    }
    std::vector<std::string> notes;
    if (req.fresh_equilibrium) {
      StaticRequest sr;
      sr.type = deck::SaoType::kLive;
      sr.from_live_state = true;
      sr.held_nodes = held;
      solve::StaticResult r = SolveStaticRequest(*m, state, sr);
      if (r.summary.failed()) {
        res.message = "the fresh equilibrium failed: " + Join(r.summary.messages);
        return true;
      }
      notes.push_back("about a fresh LIVE equilibrium (" + std::to_string(r.summary.iterations) +
                      " iterations)");
      state = std::move(r.state);
    }
    const analysis::ModeResult r = SolveModesRequest(*m, state, req.modes, held);
    for (const std::string& s : r.summary.messages) notes.push_back(s);
    res.message = Join(notes);
    if (r.summary.failed()) return true;
    const int nn = m->node_count();
    const double mass_to_si = f.units().force / f.units().length;  // F T²/L → kg
    const auto finite_or_zero = [](double v) { return std::isfinite(v) ? v : 0.0; };
    std::vector<ModeShapeToDraw> draw;
    for (const analysis::Mode& mode : r.modes) {
      res.omega.push_back(finite_or_zero(mode.omega));
      res.frequencies.push_back(finite_or_zero(mode.frequency));
      res.periods.push_back(finite_or_zero(mode.period));
      res.modal_masses.push_back(finite_or_zero(mode.modal_mass * mass_to_si));
      for (int i = 0; i < nn; ++i) {
        // Shapes are normalised (largest component 1): rotated to the world axes, not scaled.
        const Eigen::Vector3d v = f.rotation() * mode.shape.segment<3>(3 * i);
        geometry_msgs::Vector3 g;
        g.x = finite_or_zero(v.x());
        g.y = finite_or_zero(v.y());
        g.z = finite_or_zero(v.z());
        res.shapes.push_back(g);
      }
      draw.push_back({mode.shape, finite_or_zero(mode.frequency)});
    }
    res.node_count = nn;
    res.free_components = r.free_count;
    res.dense = r.dense;
    for (int i = 0; i < nn; ++i) {
      res.positions.push_back(ToPoint(f.PointToWorld(state.position(model::NodeId::FromIndex(i)))));
    }
    res.report = analysis::FormatModeReport(*m, r);
    res.success = true;
    // The shapes for rviz, latched: amplitude in deck units.
    double amplitude = f.LengthToDeck(req.amplitude);
    if (!(amplitude > 0.0)) {
      Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
      for (int i = 0; i < nn; ++i) {
        lo = lo.cwiseMin(state.position(model::NodeId::FromIndex(i)));
        hi = hi.cwiseMax(state.position(model::NodeId::FromIndex(i)));
      }
      amplitude = nn > 0 ? 0.1 * (hi - lo).norm() : 0.0;
    }
    visualization_msgs::MarkerArray shapes;
    if (BuildModeMarkers(*m, state, f, world, mo, draw, amplitude, &shapes)) {
      const ::ros::Time now = ::ros::Time::now();
      for (auto& mk : shapes.markers) mk.header.stamp = now;
      mode_pub.publish(shapes);
    } else {
      res.message += std::string(res.message.empty() ? "" : "; ") +
                     "the shapes could not be drawn (a non-finite value)";
    }
    return true;
  }

  bool OnRunCheck(seadyn::RunCheck::Request& req, seadyn::RunCheck::Response& res) {
    res.success = false;
    deck::Sao sao;
    if (!req.requests.empty()) {
      std::vector<std::string> errors;
      if (!ParseCheckRequests(req.requests, &sao, &errors)) {
        res.message = Join(errors);
        return true;
      }
    }
    std::optional<model::Model> m;
    model::State state;
    FrameMap f;
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (!live) {
        res.message = "no model";
        return true;
      }
      if (req.requests.empty()) {
        if (!live->deck_check()) {
          res.message = "no requests given and the deck has no CHEK subanalysis";
          return true;
        }
        sao = *live->deck_check();
      }
      m = live->model();
      state = live->state();
      f = frames;
    }
    analysis::CheckContext context;
    context.label = "run_check";
    const analysis::CheckResult r = analysis::RunChecks(*m, sao, context, state);
    res.message = Join(r.summary.messages);
    if (r.summary.failed()) return true;
    for (const analysis::ComponentCheck& c : r.checks) {
      res.kinds.emplace_back(analysis::KindKeyword(c.kind));
      res.ids.push_back(c.id);
      res.components.push_back(c.component);
      res.lines.push_back(c.lines);
      res.demands.push_back(f.ForceToSi(c.demand));
      res.capacities.push_back(f.ForceToSi(c.capacity));
      res.safety_factors.push_back(c.safety_factor);
      res.achieved.push_back(c.ratio && std::isfinite(*c.ratio) ? *c.ratio : 0.0);
      res.adequate.push_back(c.adequate);
      res.skipped.push_back(c.skipped);
      res.notes.push_back(c.message);
    }
    res.report = analysis::CheckTable(r);
    res.success = true;
    std_msgs::String text;
    text.data = res.report;
    check_pub.publish(text);
    return true;
  }
};

SeadynNode::SeadynNode(const ::ros::NodeHandle& nh, const ::ros::NodeHandle& pnh)
    : impl_(std::make_unique<Impl>(nh, pnh)) {}
SeadynNode::~SeadynNode() = default;
bool SeadynNode::ok() const { return impl_->ok; }

}  // namespace seadyn::rosnode
