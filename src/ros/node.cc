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
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "seadyn/ros/diagnostics.h"
#include "seadyn/ros/live_session.h"
#include "seadyn/ros/params.h"
#include "seadyn/ros/service_handlers.h"
#include "seadyn/ros/services.h"
#include "seadyn/run/check.h"

namespace seadyn::rosnode {
namespace {

/// s: the wall timer's period when unthrottled (~realtime false): steps back to back.
constexpr double kUnthrottledPeriod = 1e-4;
/// Subscriber queues: /clock keeps every message (each is a step), the inputs a few.
constexpr std::uint32_t kClockQueue = 1000;
constexpr std::uint32_t kInputQueue = 10;

}  // namespace

struct SeadynNode::Impl {
  ::ros::NodeHandle nh, pnh, snh;  ///< public, private, private on the service queue
  ::ros::CallbackQueue service_queue;
  std::unique_ptr<::ros::AsyncSpinner> service_spinner;
  NodeOptions opt;
  bool ok = false;
  std::mutex mutex;  ///< guards the session (inputs, stepping, the services' copies)
  std::unique_ptr<tf2_ros::Buffer> tf_buffer;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener;
  std::optional<LiveSession> session;
  std::optional<ServiceHandlers> handlers;
  std::unique_ptr<diagnostic_updater::Updater> updater;
  std::vector<::ros::Subscriber> subscribers;
  std::vector<::ros::ServiceServer> services;
  ::ros::Timer timer;
  ::ros::WallTimer wall_timer;

  Impl(const ::ros::NodeHandle& n, const ::ros::NodeHandle& p) : nh(n), pnh(p), snh(p) {
    snh.setCallbackQueue(&service_queue);
    std::optional<LiveModel> live = LoadStartupModel();
    if (!live) return;
    tf_buffer = std::make_unique<tf2_ros::Buffer>();
    tf_listener = std::make_unique<tf2_ros::TransformListener>(*tf_buffer, nh);
    session.emplace(opt, std::move(*live), tf_buffer.get(), pnh);
    handlers.emplace(mutex, *session, opt, pnh);
    Subscribe();
    AdvertiseServices();
    updater = std::make_unique<diagnostic_updater::Updater>(nh, pnh);
    updater->setHardwareID("seadyn");
    updater->add("solver", this, &Impl::SolverDiagnostics);
    updater->add("inputs", this, &Impl::InputDiagnostics);
    StartStepping();
    ok = true;
    const LiveModel& m = session->live();
    ROS_INFO("seadyn_node: %d nodes, %d elements, %s, publishing at %g Hz%s",
             m.model().node_count(), m.model().element_count(),
             std::string(solve::ToString(m.dynamic_options().method)).c_str(), opt.publish_rate,
             opt.realtime ? "" : " (unthrottled)");
  }

  ~Impl() {
    if (service_spinner) service_spinner->stop();
    timer.stop();
    wall_timer.stop();
  }

  /// The parameters and the start-up deck (~deck_text, else ~deck) started; nullopt (fatal)
  /// on an error.
  std::optional<LiveModel> LoadStartupModel() {
    std::string why;
    if (!LoadNodeOptions(pnh, &opt, &why)) {
      ROS_FATAL("seadyn_node: %s", why.c_str());
      return std::nullopt;
    }
    std::string text = opt.deck_text;
    std::string name = "<deck_text>";
    if (text.empty()) {
      name = opt.deck;
      if (!run::ReadFile(opt.deck, &text, &why)) {
        ROS_FATAL("seadyn_node: ~deck: %s", why.c_str());
        return std::nullopt;
      }
    }
    if (!pnh.hasParam("attachments")) AttachDefaultTowPoint(text);
    StartupReport report;
    std::optional<LiveModel> live = StartLiveModel(opt, text, name, &report);
    for (const std::string& m : report.messages) ROS_INFO("seadyn_node: %s", m.c_str());
    if (!live) {
      for (const DeckError& e : report.errors) ROS_FATAL("seadyn_node: %s", e.text.c_str());
    }
    return live;
  }

  /// Without ~attachments: the deck's tow point (DeckTowNode) follows nav_msgs/Odometry on
  /// ~tow_point/odom, or the tf frame ~tow_point/frame when that is set, held where the deck
  /// puts it until the first sample; one line says so.
  void AttachDefaultTowPoint(const std::string& text) {
    const int node = DeckTowNode(text);
    if (node <= 0) return;
    AttachmentSpec a;
    a.node = node;
    a.offset = opt.attachment_offset;
    pnh.param<std::string>("tow_point/frame", a.frame, "");
    a.source = a.frame.empty() ? AttachmentSource::kOdometry : AttachmentSource::kTf;
    if (a.frame.empty()) a.topic = pnh.resolveName("tow_point/odom");
    opt.attachments.push_back(a);
    const std::string from =
        a.frame.empty() ? "nav_msgs/Odometry arrives on " + a.topic : "tf has frame " + a.frame;
    ROS_INFO(
        "seadyn_node: the tow point (deck node %d) is held until %s (or set ~tow_point/frame or "
        "~attachments); its force is on %s",
        node, from.c_str(), pnh.resolveName("tow_wrench").c_str());
  }

  /// Runs `f` on the session's inputs under the lock.
  template <typename F>
  void WithInputs(F&& f) {
    std::lock_guard<std::mutex> lock(mutex);
    f(session->inputs());
  }

  /// The attachments' odometry and pose topics (tf attachments are polled at each step), the
  /// payout rate and the current.
  void Subscribe() {
    const ::ros::TransportHints no_delay = ::ros::TransportHints().tcpNoDelay();
    for (std::size_t i = 0; i < opt.attachments.size(); ++i) {
      const AttachmentSpec& s = opt.attachments[i];
      if (s.source == AttachmentSource::kOdometry) {
        subscribers.push_back(nh.subscribe<nav_msgs::Odometry>(
            s.topic, kInputQueue,
            [this, i](const nav_msgs::Odometry::ConstPtr& m) {
              WithInputs([&](LiveInputs& in) { in.OnOdometry(i, *m); });
            },
            ::ros::VoidConstPtr(), no_delay));
      } else if (s.source == AttachmentSource::kPose) {
        subscribers.push_back(nh.subscribe<geometry_msgs::PoseStamped>(
            s.topic, kInputQueue,
            [this, i](const geometry_msgs::PoseStamped::ConstPtr& m) {
              WithInputs([&](LiveInputs& in) { in.OnPose(i, *m); });
            },
            ::ros::VoidConstPtr(), no_delay));
      }
    }
    subscribers.push_back(pnh.subscribe<std_msgs::Float64>(
        "payout_rate", kInputQueue, [this](const std_msgs::Float64::ConstPtr& m) {
          WithInputs([&](LiveInputs& in) { in.OnPayout(m->data); });
        }));
    subscribers.push_back(pnh.subscribe<geometry_msgs::TwistStamped>(
        "current", kInputQueue, [this](const geometry_msgs::TwistStamped::ConstPtr& m) {
          WithInputs([&](LiveInputs& in) { in.OnCurrent(m->header, m->twist.linear); });
        }));
    subscribers.push_back(pnh.subscribe<geometry_msgs::Vector3Stamped>(
        "current_vector", kInputQueue, [this](const geometry_msgs::Vector3Stamped::ConstPtr& m) {
          WithInputs([&](LiveInputs& in) { in.OnCurrent(m->header, m->vector); });
        }));
  }

  /// The services, on their own queue and thread (they solve on copies, outside the lock).
  void AdvertiseServices() {
    ServiceHandlers* h = &*handlers;
    services.push_back(snh.advertiseService("run_static", &ServiceHandlers::OnRunStatic, h));
    services.push_back(snh.advertiseService("load_deck", &ServiceHandlers::OnLoadDeck, h));
    services.push_back(snh.advertiseService("reset", &ServiceHandlers::OnReset, h));
    services.push_back(snh.advertiseService("pause", &ServiceHandlers::OnPause, h));
    services.push_back(snh.advertiseService("run_mode", &ServiceHandlers::OnRunMode, h));
    services.push_back(snh.advertiseService("run_check", &ServiceHandlers::OnRunCheck, h));
    service_spinner = std::make_unique<::ros::AsyncSpinner>(1, &service_queue);
    service_spinner->start();
  }

  /// Under use_sim_time with ~realtime, every /clock message in order (a timer's events
  /// coalesce under load, and which ones do depends on the scheduler: stepping would not be
  /// reproducible); else a timer at ~publish_rate, or back to back without ~realtime.
  void StartStepping() {
    if (opt.realtime && ::ros::Time::isSimTime()) {
      subscribers.push_back(nh.subscribe<rosgraph_msgs::Clock>(
          "/clock", kClockQueue,
          [this](const rosgraph_msgs::Clock::ConstPtr& m) {
            Step([&] { session->OnClock(m->clock); });
          },
          ::ros::VoidConstPtr(), ::ros::TransportHints().tcpNoDelay()));
    } else if (opt.realtime) {
      timer = nh.createTimer(::ros::Duration(1.0 / opt.publish_rate),
                             [this](const ::ros::TimerEvent&) { Step([&] { session->Tick(); }); });
    } else {
      wall_timer = nh.createWallTimer(
          ::ros::WallDuration(kUnthrottledPeriod),
          [this](const ::ros::WallTimerEvent&) { Step([&] { session->Tick(); }); });
    }
  }

  /// Steps under the lock, then lets the diagnostics report (at their own rate).
  template <typename F>
  void Step(F&& step) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      step();
    }
    updater->update();
  }

  void SolverDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& d) {
    std::lock_guard<std::mutex> lock(mutex);
    FillSolverDiagnostics(&session->live(), session->frames(), session->paused(), opt.realtime,
                          opt.publish_rate, &session->statistics(), d);
  }

  void InputDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& d) {
    std::lock_guard<std::mutex> lock(mutex);
    FillInputDiagnostics(session->inputs(), ::ros::Time::now().toSec(), d);
  }
};

SeadynNode::SeadynNode(const ::ros::NodeHandle& nh, const ::ros::NodeHandle& pnh)
    : impl_(std::make_unique<Impl>(nh, pnh)) {}
SeadynNode::~SeadynNode() = default;
bool SeadynNode::ok() const { return impl_->ok; }

}  // namespace seadyn::rosnode
