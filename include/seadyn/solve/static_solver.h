#pragma once
/// \file
/// The static subanalyses DEAD and LIVE (User's Manual sections 3, 7.1.14, 7.1.15, 9, 10.3):
/// SolveStatic runs the SAO's solution method (SOLU SOPTN: MNR, the default, RFB, SLI; VRR
/// and VRS are dispatched to solve/viscous_relaxation.h) on its ForceModel and returns the
/// final State, the output frames (OUTP) and the reactions, with a Summary. doc/readings.md
/// gives the load stepping, the norms, the damping, the step control and the readings taken.
///
/// Units are the deck's (L, F). Failure is a Summary with status failed and the manual's
/// section-10.3 messages; the State returned is then the last good one (never a NaN).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/model/subanalysis.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/summary.h"

namespace seadyn::solve {

/// One output record of a static analysis.
struct Frame {
  double load_factor = 0.0;  ///< λ (also state.time)
  model::State state;
  std::vector<Reaction> reactions;
  /// A LIVE with a heading sweep: the SURF and WIND headings of this frame.
  std::optional<SurfaceHeadings> heading;
};

struct StaticResult {
  Summary summary;
  /// The final state (the last converged or completed one when the analysis failed; the start
  /// state when it failed before the first step).
  model::State state;
  std::vector<Frame> frames;        ///< start, OUTP intervals, end (the end frame is `state`)
  std::vector<Reaction> reactions;  ///< at the final state
  /// A heading sweep: the MNR iterations each heading took, in sweep order.
  std::vector<int> heading_iterations;
};

/// The solution words of SOLU, STEP and OUTP for a static method, with their defaults.
using model::DisplacementNormForm;
using model::ResidualNormForm;
using model::StepGrowth;

struct StaticOptions {
  model::SolutionMethod method = model::SolutionMethod::kMnr;
  /// DMU (SOLU word 3): numerical damping (none when not given; VR picks its own default).
  double numerical_damping = 0.0;
  bool numerical_damping_given = false;
  double residual_tolerance = 0.001;  ///< |RERR| (SOLU word 4)
  ResidualNormForm residual_norm = ResidualNormForm::kRelativeToMaxTension;  ///< sign of RERR
  double displacement_tolerance = 0.001;                                ///< |DERR| (SOLU word 5)
  DisplacementNormForm displacement_norm = DisplacementNormForm::kRms;  ///< sign of DERR
  double dalpha = 0.0;  ///< DALPHA with its default for the method (1.0 for VR)
  double dbeta = 0.0;   ///< DBETA with its default for the method (1.0 for VR)
  double search_factor = 0.0;
  double extrapolation = 0.5;  ///< PARMT (word 9): MNR's extrapolation of the next step
  StepGrowth step_growth = StepGrowth::kAfterGoodSteps;  ///< JMPDT's sign
  int good_steps_before_growth = 2;                      ///< JMPDT when > 0
  int iteration_limit = 200;                             ///< LMITER (word 13)
  int divergence_trials = 3;  ///< KONVRT (word 14): trials before a divergence abort
  int kt_update_steps = 5;
  int kt_alternating_trials = 2;
  int steps = 1;             ///< JSTEPR
  int startup_substeps = 0;  ///< NSTUP
  int print_steps = 0;       ///< NIPR (0: start and end only)
  /// LIVE STEP words 4-5 (degrees): the heading sweep after the load steps (0: none).
  double heading_increment = 0.0;
  double heading_total = 0.0;
  double heading_output_interval = 0.0;  ///< OUTP DTOUT: the sweep's output interval (degrees)
  /// NUP (SOLU word 11, "update option flag (let default)"), our reading: NUP = n > 0 makes
  /// MNR correct each iteration for the drag's position derivative (left out of the symmetric
  /// K_T): n defect-correction sweeps δ ← K̃⁻¹(R − K_d δ), K_d = −∂(drag)/∂x
  /// (ForceModel::DragStiffnessProduct), with the factorised K̃; they converge when the
  /// spectral radius of K̃⁻¹K_d is below 1 (towed body of 8.1: about 0.27). 0: none (default).
  int drag_corrections = 0;

  /// From a DEAD, LIVE or TSSS subanalysis (SOLU, STEP, OUTP).
  static StaticOptions FromSubanalysis(const model::Subanalysis& sub);
  /// Checks the ranges (tolerances finite and >= 0, LMITER >= 1, KONVRT >= 0, JSTEPR >= 1).
  /// False with `*why`, e.g. "LMITER must be at least 1, got -3".
  bool IsValid(std::string* why) const;
};

/// RNORM of SOLU note 2 for the residual `r` (full vector) with the sign of `rerr` choosing
/// the form; `t_max` the largest element tension (see the file comment for its fallback,
/// `load_scale` the largest |load| used when t_max ≤ 0).
double ResidualNorm(const DofMap& dofs, const Eigen::VectorXd& r, ResidualNormForm form,
                    double t_max, double load_scale);
/// DNORM of SOLU note 2: `correction` Δ(Δq) and `increment` Δq (full vectors), the sign of
/// `derr` choosing the form.
double DisplacementNorm(const DofMap& dofs, const Eigen::VectorXd& correction,
                        const Eigen::VectorXd& increment, DisplacementNormForm form);

/// The output record schedule of OUTP note 1 for a static analysis.
class OutputSchedule {
 public:
  /// `print_steps` NIPR, `first_step` the nominal first step size 1/JSTEPR.
  OutputSchedule(int print_steps, double first_step);
  /// True when a frame is due at load factor λ after a step (and records it as the last).
  bool Due(double load_factor);
  /// Sets the load factor of the last frame (the start λ0 of a continued SAO; 0 otherwise).
  void set_last(double load_factor) { last_ = load_factor; }

 private:
  int print_steps_ = 0;
  double interval_ = 0.0;
  double last_ = 0.0;
};

/// Appends the frame at (λ, x) to `frames`: the state (ForceModel::MakeState) and the
/// reactions of the residual `r` at x.
void AppendFrame(ForceModel& problem, double load_factor, const Eigen::VectorXd& x,
                 const Eigen::VectorXd& r, std::vector<Frame>* frames);

/// Runs the DEAD or LIVE subanalysis `sub` from `state` (the start state; its tensions are the
/// dummy tensions of the first step). Never throws or aborts: a failure is a Summary with
/// status failed and the manual's message, and the last good state. Never a NaN in the result.
StaticResult SolveStatic(const model::Model& model, const model::Subanalysis& sub,
                         const StaticContext& context, model::State state);

/// VRR and VRS, implemented in src/solve/viscous_relaxation.cc (declared here so that
/// SolveStatic can dispatch to it). `problem` is set up for the SAO from its start state.
StaticResult SolveViscousRelaxation(ForceModel& problem, const StaticOptions& options);

}  // namespace seadyn::solve
