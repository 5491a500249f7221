#pragma once
/// \file
/// The node's live model between its callbacks: the LiveModel with its frames, inputs,
/// clock, statistics and outputs, stepped by the wall clock or by /clock (see node.h) and
/// published after each step; reset, replaced, paused and copied for the services. Not
/// thread-safe: the node calls every method under its lock.

#include <ros/node_handle.h>
#include <ros/time.h>
#include <tf2_ros/buffer.h>

#include <string>

#include "seadyn/model/state.h"
#include "seadyn/ros/diagnostics.h"
#include "seadyn/ros/frames.h"
#include "seadyn/ros/live_inputs.h"
#include "seadyn/ros/live_model.h"
#include "seadyn/ros/params.h"
#include "seadyn/ros/services.h"
#include "seadyn/ros/sim_clock.h"
#include "seadyn/ros/state_publisher.h"
#include "seadyn/solve/stepper.h"

namespace seadyn::rosnode {

class LiveSession {
 public:
  /// Wall clock: the largest lag (s) caught up; beyond it the clock skips ahead.
  static constexpr double kMaxLag = 1.0;
  /// Wall clock: the most publish periods one tick steps while catching up.
  static constexpr double kCatchUpPeriods = 5.0;
  /// s: a wall-clock target no further than this past the model's time is not stepped to.
  static constexpr double kMinStep = 1e-9;

  /// Runs `live` with the node's `options` (kept, must outlive this; ~start_paused), its
  /// inputs' frames looked up in `tf` and its outputs advertised on `pnh`.
  LiveSession(const NodeOptions& options, LiveModel live, const tf2_ros::Buffer* tf,
              ::ros::NodeHandle& pnh);

  /// A wall-clock tick (a ros::Timer at ~publish_rate) or, without ~realtime, the next period.
  void Tick();
  /// One /clock message (use_sim_time with ~realtime; every message, in order).
  void OnClock(const ::ros::Time& now);

  LiveInputs& inputs() { return inputs_; }
  const LiveModel& live() const { return live_; }
  const FrameMap& frames() const { return frames_; }
  bool paused() const { return paused_; }
  StepStatistics& statistics() { return stats_; }

  /// A copy of the model with `state`, for a service to solve on.
  ModelSnapshot Snapshot(model::State state) const;
  /// Makes `state` (run_static's result on a snapshot of `generation`) the live state.
  /// Appended to `message` when it is not adopted: the model changed meanwhile, or it does
  /// not fit.
  void AdoptStatic(const model::State& state, int generation, std::string* message);
  /// A new deck's model (load_deck): the clock and tf start afresh.
  void Replace(LiveModel live);
  /// Back to the start-up state (reset); the clock restarts at the next step.
  void Reset();
  /// Pauses (the state is held, published with STATUS_HELD) or resumes from the held state.
  void SetPaused(bool paused);

 private:
  void AdoptFrames();
  int FreeEnd() const;
  void StartClock(const ::ros::Time& now);
  void ResetIfClockWentBack(const ::ros::Time& now);
  solve::StepReport Step(double target, const ::ros::Time& now, double budget);
  double WallTarget(const ::ros::Time& now, double period);
  void Publish();
  void PublishNew();

  const NodeOptions& options_;
  LiveModel live_;
  FrameMap frames_;
  bool paused_ = false;
  int generation_ = 0;  ///< bumped when the live model is replaced or reset
  SimClock clock_;
  double last_published_time_;
  StepStatistics stats_;
  LiveInputs inputs_;
  StatePublisher publisher_;
};

}  // namespace seadyn::rosnode
