#pragma once
/// \file
/// TSSS, the time-sequenced static solution (User's Manual 7.1): a LIVE solution at each time
/// step, inertia neglected, with the loads, motions and payout of the SAO at that time.
/// doc/readings.md gives the time steps, the drag velocities, the iteration and the payout
/// prediction.
///
/// Units are the deck's (L, T, F). Status completed when TMAX is reached; failed with
/// "DIVERGENCE ON STEP s AT T = t" (after KONVRT halvings) and the last converged state.

#include <optional>
#include <vector>

#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/model/subanalysis.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/static_solver.h"
#include "seadyn/solve/summary.h"

namespace seadyn::solve {

struct TsssResult {
  Summary summary;  ///< iterations: all Newton iterations; residual: the last step's RNORM
  /// The final state (state.time = the time reached; the last converged one on failure; the
  /// start state when the setup failed). Velocities are zero (a static state).
  model::State state;
  /// Output records: start, DTOUT/NIPR, end. Frame::load_factor is the time t.
  std::vector<Frame> frames;
  /// The States to write to the restart file (SAVE), in time order (state.time = t).
  std::vector<model::State> restart_points;
  /// The model as changed by payout mitosis or reel-in, when it changed; nullopt otherwise.
  std::optional<model::Model> grown_model;
  int steps = 0;  ///< converged time steps
};

/// Runs the TSSS subanalysis `sub` from `start`. `context.continuation` (a REST of the same
/// TSSS): start at start.time instead of TIME word 4. Never throws or aborts; never a NaN in
/// the result.
TsssResult SolveTsss(const model::Model& model, const model::Subanalysis& sub,
                     const StaticContext& context, model::State start);

}  // namespace seadyn::solve
