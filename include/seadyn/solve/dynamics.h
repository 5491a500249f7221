#pragma once
/// \file
/// The DYN subanalysis (User's Manual 7.1, 7.1.10, 7.1.12, 7.1.17): runs the SAO's method
/// (solve/stepper.h) from T to TMAX and returns the final State, the output frames (OUTP) and
/// the restart points (SAVE), with a Summary. A restart point continued with
/// DynamicContext::continuation reproduces the uninterrupted run bit for bit.
///
/// Units are the deck's (L, T, F). Status completed when TMAX was reached (or the progress
/// callback stopped the run), failed with the manual's message otherwise (the state is then the
/// last good one; no NaN). summary.iterations counts every corrector/Newton iteration;
/// summary.residual is the last step's DNORM.

#include <optional>
#include <vector>

#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/model/subanalysis.h"
#include "seadyn/solve/static_solver.h"  // Frame
#include "seadyn/solve/stepper.h"
#include "seadyn/solve/summary.h"

namespace seadyn::solve {

struct DynamicResult {
  Summary summary;
  /// The final state (the last good one on failure; the start state when the setup failed).
  model::State state;
  /// Output records: start, DTOUT/NIPR intervals (plus extra records at restart points), end.
  /// Frame::load_factor is the time; reactions are those of the frame's state.
  std::vector<Frame> frames;
  /// The States to write to the restart file (SAVE), in time order.
  std::vector<model::State> restart_points;
  /// The model as grown by payout mitosis or shrunk by reel-in, when it changed (later SAOs
  /// and the frames of this one belong to it); nullopt: the input model, unchanged.
  std::optional<model::Model> grown_model;
  int steps = 0;        ///< accepted time steps
  double min_dt = 0.0;  ///< the smallest and largest step taken (T)
  double max_dt = 0.0;
  DynamicMethod method = DynamicMethod::kDim;
};

/// Runs the DYN subanalysis `sub` from `start` (a fresh run: T from TIME word 4, INIT and IMPA
/// applied; a continuation: see DynamicContext::continuation). Never throws or aborts.
DynamicResult SolveDynamic(const model::Model& model, const model::Subanalysis& sub,
                           const DynamicContext& context, model::State start);

/// As SolveDynamic with explicit options (the subanalysis still gives the loads, motion and
/// output requests); for tests and benchmarks that pick kNewmarkIterated or a step.
DynamicResult SolveDynamic(const model::Model& model, const model::Subanalysis& sub,
                           const DynamicOptions& options, const DynamicContext& context,
                           model::State start);

}  // namespace seadyn::solve
