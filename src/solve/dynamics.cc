#include "seadyn/solve/dynamics.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace seadyn::solve {

namespace {

/// A remaining interval within this fraction of Δt is taken as a whole step; the output and
/// save schedules allow the same slack.
constexpr double kSlack = 1e-9;

void AddFrame(Stepper& stepper, const model::State& state, std::vector<Frame>* frames) {
  Frame f;
  f.load_factor = state.time;
  f.state = state;
  f.reactions = stepper.Reactions(state);
  frames->push_back(std::move(f));
}

}  // namespace

DynamicResult SolveDynamic(const model::Model& model, const model::Subanalysis& sub,
                           const DynamicContext& context, model::State start) {
  return SolveDynamic(model, sub, DynamicOptions::FromSubanalysis(sub), context, std::move(start));
}

DynamicResult SolveDynamic(const model::Model& model, const model::Subanalysis& sub,
                           const DynamicOptions& options, const DynamicContext& context,
                           model::State start) {
  DynamicResult result;
  result.method = options.method;
  const std::string label = sub.label.empty() ? std::string("DYN subanalysis") : sub.label;
  if (!sub.time) {
    result.summary.status = SolveStatus::kFailed;
    result.summary.messages.push_back(label + ": a TIME record is required");
    result.state = std::move(start);
    return result;
  }
  model::State state = start;
  Summary failure;
  std::optional<Stepper> stepper = Stepper::Create(model, sub, options, context, &state, &failure);
  if (!stepper) {
    result.summary = failure;
    result.state = std::move(start);
    return result;
  }
  result.summary.messages = failure.messages;

  const int nipr = sub.output.print_steps;
  const double dtout = sub.output.interval;
  const model::SaveMode save_mode = sub.save.mode;
  const int save_every = sub.save.every;
  const double dtrsrt = sub.save.interval;
  const bool suppress_extra = sub.save.suppress_extra_output;
  const bool saving = dtrsrt > 0.0 || (save_mode != model::SaveMode::kNone && save_every > 0);
  const double tmax = options.tmax;
  int output_count = 0;

  AddFrame(*stepper, state, &result.frames);
  result.min_dt = std::numeric_limits<double>::infinity();
  result.max_dt = 0.0;
  bool failed = false;
  double last_residual = 0.0;
  while (tmax - state.time > kSlack * stepper->time_step()) {
    StepReport r = stepper->Step(&state, tmax - state.time);
    result.summary.iterations += r.iterations;
    for (std::string& m : r.messages) result.summary.messages.push_back(std::move(m));
    if (r.failed()) {
      failed = true;
      break;
    }
    ++result.steps;
    last_residual = r.residual;
    result.min_dt = std::min(result.min_dt, r.dt);
    result.max_dt = std::max(result.max_dt, r.dt);
    const double t = state.time;
    const double slack = kSlack * std::max(r.dt, stepper->time_step());
    bool output = false;
    if (dtout > 0.0) {
      output = t >= state.step_control.last_output + dtout - slack;
    } else if (nipr > 0) {
      output = state.step_control.steps % nipr == 0;
    }
    bool save = false;
    if (dtrsrt > 0.0) {
      save = t >= state.step_control.last_save + dtrsrt - slack;
    } else if (output && saving) {
      save = (output_count + 1) % save_every == 0;
    }
    const bool at_end = tmax - t <= kSlack * stepper->time_step();
    if (output) {
      state.step_control.last_output = t;
      ++output_count;
    }
    if (save) state.step_control.last_save = t;
    if ((output || (save && !suppress_extra)) && !at_end) AddFrame(*stepper, state, &result.frames);
    if (save) result.restart_points.push_back(state);
    if (context.progress && !context.progress(t, tmax)) break;
  }
  // The end frame (the last good state on failure), and a last restart point when saving.
  if (result.frames.back().state.time != state.time) AddFrame(*stepper, state, &result.frames);
  if (saving &&
      (result.restart_points.empty() || result.restart_points.back().time != state.time)) {
    result.restart_points.push_back(state);
  }
  if (result.steps == 0) {
    result.min_dt = 0.0;
    result.max_dt = 0.0;
  }
  result.summary.status = failed ? SolveStatus::kFailed : SolveStatus::kCompleted;
  result.summary.residual = last_residual;
  if (stepper->model().body_locations.size() != model.body_locations.size() ||
      stepper->model().element_count() != model.element_count() ||
      stepper->model().node_count() != model.node_count()) {
    result.grown_model = stepper->model();
  }
  result.state = std::move(state);
  return result;
}

}  // namespace seadyn::solve
