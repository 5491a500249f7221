#pragma once
/// \file
/// MODE (User's Manual section 7.2): natural frequencies and mode shapes of the linearised
/// structure about the current State, K_T φ = ω² M φ on the free components.
///
///  - K_T is the static tangent stiffness −∂R/∂x of solve::ForceModel (force_model.h)
///    at the State's positions (element axial and geometric stiffness, catenary elements'
///    stiffness; drag is not in the tangent). Load factor 1.
///  - M is the nodal mass of solve/mass.h, by default the manual's diagonal lumped mass with
///    the line added mass applied in every direction (section 3: "only a diagonal mass matrix is
///    used, and no correction is made for the lack of a tangential added mass"). Options: the
///    corrected 3×3 lumped blocks (added mass normal to the lines) or the consistent mass.
///  - Constraints: the State's fixity, then the MODE SAO's own FIX and FREE records in deck
///    order (they persist after the SAO, 7.1.2/7.1.3 notes 1), the MOVE components (motion code
///    1: the node is displaced by the full amplitude — MVC 0 and 1 both end at factor 1 — and the
///    component is held during the mode calculation; its code is restored after the SAO, 7.1.9
///    note 6), and the limits held at the State (nodes on a bottom or surface limit are held in
///    the limited components, as in statics). Reading: MODE does not re-solve equilibrium after
///    a MOVE: the modes are those of the moved configuration (the manual: "linearized
///    representation of the current state").
///  - MSOL: MODEI1 = 0 lists the modes by increasing frequency, 1 "in order calculated" (here:
///    the order the eigen solver returned them: the dense solver's ascending order, Spectra's
///    Ritz order). MODEI2 = 0 prints every computed mode's shape, n > 0 the first n, −n the first
///    n and also writes them to the mode-shape file (the manual's logical unit 20; here the text
///    of FormatModeShapeFile, written by the session as `modes.txt` next to results.json).
///  - How many modes: ModeContext::mode_count; 0 means the manual's "all modes" (SEADYN's Jacobi
///    solves the whole eigenproblem) when there are at most kAllModesLimit free components, else
///    the lowest max(kDefaultModeCount, |MODEI2|).
///  - Solver (ModeSolver::kAutomatic): dense (Eigen GeneralizedSelfAdjointEigenSolver, every
///    eigenpair) when the free component count n ≤ kDenseLimit or more than n/3 modes are
///    wanted; otherwise Spectra's shift-and-invert Lanczos (SymGEigsShiftSolver) about a small
///    negative shift σ = −1e-9·tr(K)/tr(M) (so a singular K — a mechanism, ω = 0 — factorises),
///    with the sparse LDLᵀ of K − σM in the node AMD ordering (sparse_solver.h).
///  - Shapes: each mode's full 3NN component vector (constrained components 0), normalised to a
///    largest |component| of 1, that component positive. modal_mass = φᵀ M φ for that shape.
///  - ω = √λ (rad/T), frequency ω/2π (cycles/T), period 2π/ω (T). A negative eigenvalue (an
///    unstable state, e.g. a compressed compression element) is reported with ω = −√|λ| and the
///    message "MODE n HAS NEGATIVE EIGENVALUE <λ>: THE STATE IS NOT STABLE"; λ = 0 (a mechanism)
///    gives ω = 0 and period = +infinity (the JSON writer writes null).
///
/// Failures (Summary status failed, message, no modes): what ForceModel::Create refuses
/// (unsupported features, bad FIX/FREE/MOVE records, "... not supported yet"), no free
/// component ("MODE subanalysis: NO FREE COMPONENTS: EVERY COMPONENT IS CONSTRAINED"), a free
/// component without mass ("MODE subanalysis: NODE 5 COMPONENT Y IS FREE BUT HAS NO MASS"),
/// PROB JDYN = −1 ("MODE subanalysis: PROB JDYN = -1: NO MASS TERMS (MODE NOT ALLOWED)"), the
/// eigen solver not converging ("MODE subanalysis: EIGENSOLUTION FAILED: ..."). Success: status
/// converged, iterations = Lanczos restarts (sparse) or 1 (dense), residual = the largest
/// backward error ‖Kφ − λMφ‖/((‖K‖₁ + |λ|‖M‖₁)‖φ‖) of the returned modes. Each λ is the
/// Rayleigh quotient φᵀKφ/φᵀMφ of the computed vector (accurate to about eps relative even for
/// the lowest modes of a line whose axial stiffness is 1e6 times its lateral stiffness).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/model/subanalysis.h"
#include "seadyn/physics/user_models.h"
#include "seadyn/solve/mass.h"
#include "seadyn/solve/summary.h"

namespace seadyn::analysis {

/// Free component count up to which the automatic solver is dense. Measured (test/bench/
/// mode_bench.cc, lowest 20 modes of a hanging line, Release, CPU time): 87 free components
/// dense 0.69 ms / sparse 0.67 ms, 177: 4.0 / 1.1 ms, 297: 18 / 1.6 ms — the crossover is
/// near 90.
inline constexpr int kDenseLimit = 90;
/// Free component count up to which mode_count = 0 means every mode.
inline constexpr int kAllModesLimit = 240;
/// Modes computed for mode_count = 0 above kAllModesLimit (or |MODEI2| when larger).
inline constexpr int kDefaultModeCount = 20;

enum class ModeSolver {
  kAutomatic,  ///< dense or sparse by size (see the file comment)
  kDense,      ///< Eigen GeneralizedSelfAdjointEigenSolver on the dense free-component matrices
  kSparse,     ///< Spectra shift-and-invert Lanczos on the sparse matrices
};

/// What the session (or the node) passes to MODE besides the model, the SAO and the state.
struct ModeContext {
  /// Where the setup errors no record names go besides the failed Summary (may be empty).
  solve::SetupErrorSink setup_errors;
  /// The problem's user models (null: the model's own). Not used by the tangent at present.
  const physics::UserModels* user_models = nullptr;
  /// Number of modes wanted, the lowest ones; 0: the MSOL reading (file comment). Clamped to
  /// the free component count.
  int mode_count = 0;
  ModeSolver solver = ModeSolver::kAutomatic;
  solve::MassOptions mass;  ///< default: the manual's diagonal lumped mass with added mass
  /// Sparse solver: relative tolerance of the Lanczos iteration and its restart limit.
  double tolerance = 1e-12;
  int max_restarts = 1000;

  bool IsValid(std::string* why = nullptr) const;
};

/// One natural mode.
struct Mode {
  int number = 0;           ///< 1-based position in the listing (MSOL order)
  int calculated = 0;       ///< 1-based position in the order calculated
  double eigenvalue = 0.0;  ///< λ = ω² (T⁻²)
  double omega = 0.0;       ///< ω (rad/T); negative for λ < 0 (see the file comment)
  double frequency = 0.0;   ///< ω/2π (cycles/T)
  double period = 0.0;      ///< 2π/|ω| (T); +infinity when ω = 0
  /// 3NN (component c = 3i + j): the shape, max |component| = 1 and positive; 0 at the
  /// constrained components. Deck units (L per unit amplitude), node order.
  Eigen::VectorXd shape;
  double modal_mass = 0.0;  ///< φᵀ M φ of `shape` (F T²/L)
};

struct ModeResult {
  solve::Summary summary;
  /// The modes in MSOL order (MODEI1): by increasing frequency, or as calculated.
  std::vector<Mode> modes;
  /// The State after MODE: the input State with the FIX/FREE fixity changes of the SAO (they
  /// persist); positions, velocities, tensions unchanged (MODE "provides information only").
  model::State state;
  int free_count = 0;  ///< n, the free components
  bool dense = true;   ///< which solver ran
  /// MSOL: how many shapes the report prints (every mode when MODEI2 = 0, else min(|MODEI2|,
  /// modes.size())), and whether they go to the mode-shape file too (MODEI2 < 0).
  int print_count = 0;
  bool write_file = false;
  model::ModeOrder order = model::ModeOrder::kIncreasingFrequency;
};

/// Runs the MODE subanalysis `sub` (type kMode; its FIX, FREE, MOVE and MSOL requests) about
/// `state`. Never throws; failures are in the Summary (file comment). `model` and `sub` need
/// not outlive the call.
ModeResult SolveModes(const model::Model& model, const model::Subanalysis& sub,
                      const ModeContext& context, const model::State& state);

/// The report text of a MODE result: a table (mode, ω, frequency, period, modal mass) of every
/// mode, then the shapes of the first print_count modes (node, X, Y, Z per node, deck node
/// numbers). Ends with a newline.
std::string FormatModeReport(const model::Model& model, const ModeResult& result);

/// The mode-shape file (the manual's logical unit 20, MODEI2 < 0): one block per printed mode,
/// "MODE n OMEGA w FREQUENCY f PERIOD p" then "node x y z" per node, full precision (%.17g).
/// Empty when write_file is false.
std::string FormatModeShapeFile(const model::Model& model, const ModeResult& result);

}  // namespace seadyn::analysis
