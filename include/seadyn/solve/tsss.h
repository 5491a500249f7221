#pragma once
/// \file
/// TSSS, the time-sequenced static solution (User's Manual 7.1, issue 4 item 4): a LIVE
/// solution at each time step, inertia neglected, with the loads and motions of the SAO at that
/// time.
///
/// Readings (README):
///  - Time steps: TIME word 2 DT > 0 is the step; DT ≤ 0 or not given (TSSS has no stability
///    limit to estimate from): the step is OUTP word 3 DTOUT when given, else (TMAX − T)/10,
///    times A for DT = −A. From T (TIME word 4; the start State's time for a continuation) to
///    TMAX, the last step shortened to land on TMAX.
///  - At each time t the structure is in static equilibrium under: gravity (held at 1), the
///    LOAD sets times their LVAR TFUN F(t) (1 when ILF = 0), the CURR field with its velocity
///    times the CURR TFUN F(t) (7.1.1 note 1) and the MOVE components at their values at t.
///    MOVE code 1: x = x_start + F(t)·AMP; code 2 (velocity F(t)·AMP) and code 3 (acceleration
///    F(t)·AMP) are integrated over each step (Simpson's rule on F; code 3 integrates its
///    velocity, which starts at 0, by the trapezoidal rule).
///  - Drag uses the fluid velocity relative to the nodes. Inertia is neglected but the nodes
///    move: their velocity over a step is (x(t) − x(t − Δt))/Δt (backward Euler; prescribed
///    components: their motion's rate), so a towed line feels its tow speed. The iteration's
///    tangent gets the drag damping C/Δt on its diagonal (ForceModel::drag_damping), which
///    also steadies it. Without a FLUI record this changes nothing: each step is exactly the
///    LIVE solution at t.
///  - Iteration per step: Newton with a new tangent every iteration (K_T + DMU·D + C/Δt),
///    SOLU's RERR, DERR (section 7.1.14 note 2 forms), LMITER; limits imposed when crossed and
///    released at convergence as in MNR. A step that fails is halved ("STEP SIZE REDUCED TO
///    Δt AT T = t ..."), at most KONVRT times in a row; then "DIVERGENCE ON STEP s AT T = t"
///    and status failed with the last converged state. The singular-tangent damping ladder
///    (DMU 0.001, then 0.1) as MNR's.
///  - Payout (PAYO): each step's equilibrium is solved with the topology and the payout
///    elements' unstretched lengths at the step's end, from a predicted start (tsss.cc,
///    PredictPayout): (1) the part of the line that hangs from each payout element (the nodes
///    below its inner node, none of them fixed, moved, held by a limit, a body pair or a
///    slave) is moved rigidly away from the payout point along the payout element by the
///    length paid out times the payout element's stretch l/l0 (towards it for reel-in), so
///    the payout element keeps its strain and every other element its length; (2) then
///    solve/payout.h's Payout advances the lengths and performs the events due on that
///    configuration (a mitosis places the new node on the carried, taut payout element's chord
///    at the line's strain; a reel-in merge puts the inner node at the payout point); (3) a
///    reel-in that merged past the payout element's own length is carried on by the rest;
///    (4) the nodes that changed place take, for the drag velocities, the position of the
///    same material at the step's start. A topology change rebuilds the ForceModel on a
///    copy of the model; a step that fails is undone (Payout::Snapshot, the previous problem)
///    and halved as any other. Without (1) a step paying out more than the payout element's
///    stretch starts from a slack payout element with everything below it unsupported
///    (EQUATION DECOMPOSITION FAILED). A line supported elsewhere (anchored) is not moved.
///    Every output frame is the equilibrium of the topology it shows. MOVE components keep
///    their start-of-SAO values across a rebuild; a MOVE of the payout node passes to the new
///    payout node.
///  - Output (OUTP): a frame at the start, every DTOUT of time (DTOUT > 0; else every NIPR
///    steps, NIPR > 0), and at the end; Frame::load_factor and state.time are t. Restart points
///    (SAVE DTRSRT > 0) every DTRSRT; the final state is always one when SAVE is given. A
///    restart record of TSSS is a LIVE start (state.time = t, velocities zero).
///  - Status: completed when TMAX is reached (every step converged).

#include <optional>
#include <vector>

#include "seadyn/deck/sao_records.h"
#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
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

/// Runs the TSSS subanalysis `sao` from `start`. `context.continuation` (a REST of the same
/// TSSS): start at start.time instead of TIME word 4. Never throws or aborts; never a NaN in
/// the result.
TsssResult SolveTsss(const model::Model& model, const deck::Sao& sao, const StaticContext& context,
                     model::State start);

}  // namespace seadyn::solve
