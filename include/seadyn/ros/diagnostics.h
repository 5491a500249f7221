#pragma once
/// \file
/// The node's statistics of its stepping and its two diagnostic_updater tasks: "solver" (the
/// status, step wall times against the publish period, real-time factor, failures, tensions)
/// and "inputs" (each input gate's counts and staleness).

#include <diagnostic_updater/DiagnosticStatusWrapper.h>

#include <chrono>
#include <cstdint>
#include <string>

#include "seadyn/CableState.h"
#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/ros/frames.h"
#include "seadyn/ros/live_inputs.h"
#include "seadyn/ros/live_model.h"
#include "seadyn/solve/stepper.h"

namespace seadyn::rosnode {

/// What the node counts while it steps (SI: seconds, newtons).
struct StepStatistics {
  /// s: the period of the throttled warning of a failed step.
  static constexpr double kWarnPeriod = 2.0;

  std::uint8_t status = seadyn::CableState::STATUS_OK;  ///< the published CableState status
  std::string solver_message;  ///< the stepper's last message (the failure's, when failed)
  double step_wall = 0.0;      ///< s: wall time of the last stepping call
  double rtf = 0.0;            ///< real-time factor since the clock started
  int overruns = 0;            ///< stepping calls longer than the publish period (~realtime)
  int steps = 0, iterations = 0, failures = 0;
  double residual = 0.0;
  /// Wall-clock ticks that found the model too far behind the clock (the process was not
  /// scheduled, or the model is slower than real time) and skipped ahead, and the simulation
  /// time (s) so lost.
  int skips = 0;
  double skipped = 0.0;
  // Over the published states: the largest tension (N), its largest ratio to TENULT and the
  // number of slack (tension ≤ 0) active elements.
  double max_tension = 0.0, max_tension_ratio = 0.0;
  int slack = 0;
  // Step wall times since the last diagnostics report (mean and largest there).
  double wall_sum = 0.0, wall_max = 0.0;
  int wall_count = 0;
  std::chrono::steady_clock::time_point rtf_wall0;
  double rtf_sim0 = 0.0;

  /// The real-time factor counts from now, with the model at `sim_time` (s).
  void StartRealTimeFactor(double sim_time);
  /// One stepping call that took `wall` s of wall time, against the period `budget` (s; an
  /// overrun only when `realtime`), the model then at `sim_time`. A failure is counted, sets
  /// STATUS_FAILED with the stepper's message and is warned about (throttled); else STATUS_OK.
  void Record(const solve::StepReport& report, double wall, double budget, bool realtime,
              double sim_time);
  /// The tension statistics of a published state.
  void RecordTensions(const model::Model& m, const model::State& s, const FrameMap& frames);
};

/// The "solver" task: ERROR without a model or after a failed step ("solver failed: <the
/// manual's message>; the last good state (t = ... s) is kept"), WARN for a step over the
/// budget (1/`publish_rate` s, when `realtime`) or a tension above TENULT. Resets the
/// per-report wall time window of `stats`.
void FillSolverDiagnostics(const LiveModel* live, const FrameMap& frames, bool paused,
                           bool realtime, double publish_rate, StepStatistics* stats,
                           diagnostic_updater::DiagnosticStatusWrapper& d);

/// The "inputs" task at ROS time `now` (s): WARN with stale or rejected inputs.
void FillInputDiagnostics(const LiveInputs& inputs, double now,
                          diagnostic_updater::DiagnosticStatusWrapper& d);

}  // namespace seadyn::rosnode
