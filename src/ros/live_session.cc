#include "seadyn/ros/live_session.h"

#include <ros/console.h>

#include <chrono>
#include <cstdint>
#include <limits>
#include <utility>

namespace seadyn::rosnode {

LiveSession::LiveSession(const NodeOptions& options, LiveModel live, const tf2_ros::Buffer* tf,
                         ::ros::NodeHandle& pnh)
    : options_(options),
      live_(std::move(live)),
      paused_(options.start_paused),
      clock_(options.publish_rate),
      last_published_time_(std::numeric_limits<double>::quiet_NaN()),
      inputs_(options, tf),
      publisher_(pnh, options) {
  AdoptFrames();
}

void LiveSession::AdoptFrames() {
  const model::Gravity& g = live_.model().flags.gravity;
  frames_ = FrameMap(options_.units, options_.rotation.value_or(GravityToWorldRotation(g)),
                     options_.world_offset);
  publisher_.TopologyChanged(FreeEnd());
  clock_.Stop();
  last_published_time_ = std::numeric_limits<double>::quiet_NaN();
  inputs_.Adopt(live_, frames_);
}

int LiveSession::FreeEnd() const {
  std::vector<int> fixed = live_.moved_nodes();
  for (const AttachmentSpec& a : options_.attachments) fixed.push_back(a.node);
  return FreeEndNode(live_.model(), fixed);
}

ModelSnapshot LiveSession::Snapshot(model::State state) const {
  ModelSnapshot s;
  s.model = live_.model();
  s.state = std::move(state);
  s.frames = frames_;
  s.generation = generation_;
  return s;
}

void LiveSession::AdoptStatic(const model::State& state, int generation, std::string* message) {
  std::string why;
  if (generation != generation_) {
    AppendMessage(message, "not adopted: the model changed meanwhile");
  } else if (!live_.Adopt(state, &why)) {
    AppendMessage(message, "not adopted: " + why);
  } else {
    publisher_.TopologyChanged();
  }
}

void LiveSession::Replace(LiveModel live) {
  live_ = std::move(live);
  ++generation_;
  AdoptFrames();
  publisher_.ResetTfStamps();  // a fresh clock
}

void LiveSession::Reset() {
  live_.Reset();
  ++generation_;
  AdoptFrames();
}

void LiveSession::SetPaused(bool paused) {
  const bool was = paused_;
  paused_ = paused;
  if (was && !paused_) clock_.Stop();  // resumes from the held state
}

void LiveSession::StartClock(const ::ros::Time& now) {
  clock_.Start(now, live_.time());
  stats_.StartRealTimeFactor(live_.time());
  inputs_.Start(now.toSec());
}

void LiveSession::ResetIfClockWentBack(const ::ros::Time& now) {
  if (!clock_.WentBack(now)) return;
  ROS_WARN("seadyn_node: time went backwards (%.3f -> %.3f): model reset",
           clock_.last_now().toSec(), now.toSec());
  Reset();  // the clock then restarts at `now`
}

solve::StepReport LiveSession::Step(double target, const ::ros::Time& now, double budget) {
  const auto w0 = std::chrono::steady_clock::now();
  const solve::StepReport report = live_.AdvanceTo(
      target,
      inputs_.MakeInputs(live_, frames_, target, clock_.StampOf(target).toSec(), now.toSec()));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  stats_.Record(report, wall, budget, options_.realtime, live_.time());
  if (report.topology_changed) publisher_.TopologyChanged(FreeEnd());
  return report;
}

void LiveSession::OnClock(const ::ros::Time& now) {
  // Deterministic: the first message (after start-up, a reset, a new deck or a resume) is t0
  // and publishes the state there; then every grid time the clock passes is one AdvanceTo to
  // exactly that time (the same doubles in every replay) and one published state, however the
  // messages arrive. The inputs are the latest accepted samples, their staleness judged at the
  // message's clock time.
  if (now.isZero()) return;
  ResetIfClockWentBack(now);
  if (!clock_.started()) {
    StartClock(now);
    if (paused_) {
      stats_.status = seadyn::CableState::STATUS_HELD;
    } else if (stats_.status == seadyn::CableState::STATUS_HELD) {
      stats_.status = seadyn::CableState::STATUS_OK;
    }
    PublishNew();
    return;
  }
  clock_.Observe(now);
  const std::int64_t k_now = clock_.GridIndexAt(now);
  if (k_now <= clock_.grid_index()) return;
  if (paused_) {
    clock_.SetGridIndex(k_now);
    stats_.status = seadyn::CableState::STATUS_HELD;
    Publish();
    return;
  }
  while (clock_.grid_index() < k_now) {
    const solve::StepReport report = Step(clock_.NextGridTime(), now, clock_.period());
    clock_.SetGridIndex(clock_.grid_index() + 1);
    if (report.failed()) {
      // Held: the clock is re-based at this message's last grid time, so the held state is
      // stamped there and the next grid time retries one period from it with the inputs of
      // then (not an ever longer catch-up). The simulation time lags the clock from now on.
      clock_.RebaseGrid(k_now, live_.time());
      PublishNew();
      break;
    }
    PublishNew();
  }
}

double LiveSession::WallTarget(const ::ros::Time& now, double period) {
  if (!options_.realtime) return live_.time() + period;
  const double target = clock_.SimTimeAt(now);
  const double behind = target - live_.time();
  if (behind > kMaxLag) {
    // Far behind (a long stall, or a model slower than real time): skip ahead rather than try
    // to catch up; the simulation time lost is counted.
    ++stats_.skips;
    const double skip = target - live_.time() - period;
    stats_.skipped += skip;
    clock_.Delay(skip);
    return live_.time() + period;
  }
  // Behind after a short stall: catch up at most kCatchUpPeriods periods a tick (the states
  // keep their own simulation time stamps meanwhile), so no simulation time is lost and the
  // attachments' motion stays continuous.
  if (behind > kCatchUpPeriods * period) return live_.time() + kCatchUpPeriods * period;
  return target;
}

void LiveSession::Tick() {
  const ::ros::Time now = ::ros::Time::now();
  if (now.isZero()) return;  // use_sim_time without /clock yet
  ResetIfClockWentBack(now);
  if (!clock_.started()) StartClock(now);
  clock_.Observe(now);
  const double period = 1.0 / options_.publish_rate;
  const double target = WallTarget(now, period);
  bool stepped = false;
  if (!paused_ && target > live_.time() + kMinStep) {
    const solve::StepReport report = Step(target, now, period);
    stepped = true;
    if (report.failed() && options_.realtime) {
      // Held: the clock is re-based so the held state is stamped now and the next tick
      // retries one period from it (not an ever longer catch-up).
      const double behind = clock_.Lag(now, live_.time());
      if (behind > 0.0) clock_.Delay(behind);
    }
  }
  if (paused_) stats_.status = seadyn::CableState::STATUS_HELD;
  // Running but nothing stepped (the clock did not advance, e.g. two timer events at one
  // time): no second message with the same state and stamp.
  if (!paused_ && !stepped && live_.time() == last_published_time_) return;
  PublishNew();
}

void LiveSession::Publish() {
  SolverStatus st;
  st.status = stats_.status;
  st.message = stats_.solver_message;
  st.iterations = stats_.iterations;
  st.residual = stats_.residual;
  publisher_.Publish(live_, frames_, clock_.StampOf(live_.time()), st, inputs_, &stats_);
}

void LiveSession::PublishNew() {
  last_published_time_ = live_.time();
  Publish();
}

}  // namespace seadyn::rosnode
