#pragma once
/// \file
/// The State of a model: what the subanalyses change. A plain value; solvers take a
/// `const Model&` and a State, and return a new State (doc/architecture.md).
///
/// Layout: node i (0-based, deck node i + 1) owns entries 3i, 3i+1, 3i+2 (X, Y, Z) of
/// `positions`, `velocities` and `fixity`; element e (0-based) owns entry e of
/// `unstretched_lengths`, `tensions` and `active`. Units are the deck's own (L, L/T, F);
/// the components of an angle node are radians and radians per unit time.

#include <Eigen/Core>
#include <vector>

#include "seadyn/model/model.h"

namespace seadyn::model {

struct State {
  double time = 0.0;                    ///< T (DYN, TSSS) or the load factor of a static analysis
  Eigen::VectorXd positions;            ///< 3 NN (L; radians for angle nodes)
  Eigen::VectorXd velocities;           ///< 3 NN (L/T); zero initially
  Eigen::VectorXd unstretched_lengths;  ///< NE (L)
  Eigen::VectorXd tensions;             ///< NE (F)
  /// NE: the element takes part in the solution. Initially every element of nonzero length;
  /// a zero-length element (both nodes at one position, e.g. a payout element waiting for
  /// mitosis, example 8.4) starts inactive.
  std::vector<bool> active;
  std::vector<Constraint> fixity;  ///< 3 NN: current constraint code per component

  // --- Time-domain additions (DYN; solve/dynamics.h, solve/stepper.h) ----------------------
  /// 3 NN (L/T²): the nodal accelerations at `time` of the last DYN step, or empty when not
  /// known (every static analysis; a DYN then computes them from the equations of motion at
  /// its start). A restart file carries them: continuing a DYN needs them bit for bit.
  Eigen::VectorXd accelerations;
  /// 3 NN (L): DYN, the positions at the start of the DYN run, from which MOVE code 1
  /// displacements are measured (x = origin + AMP·F(t)); kept so that a continuation measures
  /// from the same origin. Empty: none (a fresh DYN sets it).
  Eigen::VectorXd move_origins;
  /// NE (F): the tension in the Maxwell branch (spring EA1 in series with the dashpot CA1) of
  /// each element with Reid-NOAA material damping (6.13 note 4), or empty (zero).
  Eigen::VectorXd viscous_tensions;
  /// The step control of a DYN run at `time`, for a continuation that reproduces the
  /// uninterrupted run bit for bit (solve::DynamicContext::continuation). All zero: none (a
  /// DYN that does not continue ignores them and starts afresh).
  struct StepControl {
    double time_step = 0.0;        ///< the current (nominal) time step DT (T); 0 = none
    double time_step_limit = 0.0;  ///< its upper bound (DT given or estimated, T)
    int reductions = 0;            ///< successive time-step reductions (KONVRT count)
    int good_steps = 0;            ///< converged steps since the last change (JMPDT count)
    int steps = 0;                 ///< DYN steps taken in the run so far
    double last_output = 0.0;      ///< time of the last output frame (DTOUT schedule)
    double last_save = 0.0;        ///< time of the last restart point (DTRSRT schedule)
  } step_control;

  Eigen::Vector3d position(NodeId n) const { return positions.segment<3>(3 * n.index()); }
  Eigen::Vector3d velocity(NodeId n) const { return velocities.segment<3>(3 * n.index()); }
  Constraint constraint(NodeId n, int component) const {
    return fixity[static_cast<std::size_t>(3 * n.index() + component)];
  }
};

/// The initial state of `model`: node positions, zero velocities, the elements' initial
/// unstretched lengths and tensions, every element of nonzero length active, the nodes'
/// constraint codes, time 0.
State MakeInitialState(const Model& model);

}  // namespace seadyn::model
