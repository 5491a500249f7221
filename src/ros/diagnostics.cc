#include "seadyn/ros/diagnostics.h"

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <ros/console.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace seadyn::rosnode {

void StepStatistics::StartRealTimeFactor(double sim_time) {
  rtf_wall0 = std::chrono::steady_clock::now();
  rtf_sim0 = sim_time;
}

void StepStatistics::Record(const solve::StepReport& report, double wall, double budget,
                            bool realtime, double sim_time) {
  step_wall = wall;
  wall_sum += wall;
  wall_max = std::max(wall_max, wall);
  ++wall_count;
  ++steps;
  if (realtime && step_wall > budget) ++overruns;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - rtf_wall0).count();
  if (elapsed > 0.0) rtf = (sim_time - rtf_sim0) / elapsed;
  iterations = report.iterations;
  residual = std::isfinite(report.residual) ? report.residual : 0.0;
  if (report.failed()) {
    // The manual's own message (section 10.3), e.g. DYNAMIC SOLUTION DOES NOT CONVERGE AT
    // TIME t WITH A TIME INCREMENT OF dt LAST TWO NORMS n1 n2; LiveModel kept the last good
    // state (never a non-finite one), which is what is published.
    ++failures;
    status = seadyn::CableState::STATUS_FAILED;
    solver_message = report.messages.empty() ? "the step failed" : report.messages.back();
    ROS_WARN_THROTTLE(kWarnPeriod, "seadyn_node: %s (the last good state, t = %.6g s, is kept)",
                      solver_message.c_str(), sim_time);
  } else {
    status = seadyn::CableState::STATUS_OK;
    if (!report.messages.empty()) solver_message = report.messages.back();
  }
}

void StepStatistics::RecordTensions(const model::Model& m, const model::State& s,
                                    const FrameMap& frames) {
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
}

void FillSolverDiagnostics(const LiveModel* live, const FrameMap& frames, bool paused,
                           bool realtime, double publish_rate, StepStatistics* stats,
                           diagnostic_updater::DiagnosticStatusWrapper& d) {
  StepStatistics& st = *stats;
  const double budget = 1.0 / publish_rate;
  unsigned char level = diagnostic_msgs::DiagnosticStatus::OK;
  std::string summary = "stepping";
  if (!live) {
    level = diagnostic_msgs::DiagnosticStatus::ERROR;
    summary = "no model";
  } else if (st.status == seadyn::CableState::STATUS_FAILED) {
    level = diagnostic_msgs::DiagnosticStatus::ERROR;
    // Says why in the manual's terms and that the last good state is what is shown.
    char kept[96];
    std::snprintf(kept, sizeof(kept), "; the last good state (t = %.6g s) is kept", live->time());
    summary = "solver failed: " + st.solver_message + kept;
  } else if (paused) {
    summary = "paused";
  } else if (realtime && st.step_wall > budget) {
    level = diagnostic_msgs::DiagnosticStatus::WARN;
    summary = "step wall time over budget";
  } else if (st.max_tension_ratio > 1.0) {
    level = diagnostic_msgs::DiagnosticStatus::WARN;
    summary = "tension above TENULT";
  }
  d.summary(level, summary);
  d.add("simulation time (s)", live ? live->time() : 0.0);
  d.add("real-time factor", st.rtf);
  d.add("step wall time (s)", st.step_wall);
  // Over the steps since the previous report (then reset).
  d.add("step wall time mean (s)", st.wall_count > 0 ? st.wall_sum / st.wall_count : 0.0);
  d.add("step wall time max (s)", st.wall_max);
  d.add("steps since last report", st.wall_count);
  st.wall_sum = st.wall_max = 0.0;
  st.wall_count = 0;
  d.add("step budget (s)", budget);
  d.add("overruns", st.overruns);  // steps whose wall time exceeded the budget
  d.add("skips", st.skips);
  d.add("skipped time (s)", st.skipped);
  d.add("steps", st.steps);
  d.add("iterations", st.iterations);
  d.add("residual", st.residual);
  d.add("failures", st.failures);
  d.add("max tension (N)", st.max_tension);
  d.add("max tension / TENULT", st.max_tension_ratio);
  d.add("slack elements", st.slack);
  d.add("paid out (m)", live ? frames.LengthToSi(live->paid_out()) : 0.0);
  d.add("message", st.solver_message);
}

void FillInputDiagnostics(const LiveInputs& inputs, double now,
                          diagnostic_updater::DiagnosticStatusWrapper& d) {
  int stale = 0, rejected = 0;
  for (const Attachment& a : inputs.attachments()) {
    const bool is_stale = a.gate.Stale(now);
    stale += is_stale;
    rejected += a.gate.rejected();
    d.add(a.gate.name(), a.gate.Describe() + (is_stale ? " (stale: held)" : "") +
                             (a.has ? "" : " (no sample yet)"));
  }
  const InputGate& payout = inputs.payout_gate();
  const InputGate& current = inputs.current_gate();
  d.add("payout_rate", payout.Describe());
  d.add("current",
        current.Describe() + (inputs.current() && current.Stale(now) ? " (stale: held)" : ""));
  rejected += payout.rejected() + current.rejected();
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

}  // namespace seadyn::rosnode
