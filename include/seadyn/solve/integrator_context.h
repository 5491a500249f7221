#pragma once
/// \file
/// What the time integrators (solve/integrator.h) share: the force model of the DYN and the
/// nodal mass, the step's start and iterate vectors, the prescribed motion (SAO MOVE, SBUO,
/// the live moved nodes), the flow override, the element damping and DNORM. The Stepper owns
/// one; every vector is sized by Build, so nothing here allocates in the stepping loop.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/model/subanalysis.h"
#include "seadyn/physics/user_models.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/mass.h"
#include "seadyn/solve/stepper.h"
#include "seadyn/solve/summary.h"

namespace seadyn::solve {

struct StepContext {
  /// A straight element's ends and damping law.
  struct ElementInfo {
    int a = 0, b = 0;  ///< 0-based end nodes
    bool straight = true;
    physics::Compression compression = physics::Compression::kTensionOnly;
    const physics::MaterialLaw* law = nullptr;
    double ca1 = 0.0, ea1 = 0.0;  ///< the law's damping: dashpot (F T) and series spring (F)
  };
  /// A live moved node (StepInputs::Motion): the quintic's end values over the AdvanceTo call.
  struct Live {
    int node = 0;  ///< 0-based
    Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), v0 = Eigen::Vector3d::Zero(),
                    a0 = Eigen::Vector3d::Zero();
    Eigen::Vector3d p1 = Eigen::Vector3d::Zero(), v1 = Eigen::Vector3d::Zero(),
                    a1 = Eigen::Vector3d::Zero();
  };
  /// An SBUO record: the vertical component of a node held by a limit follows its motion.
  struct Sbuo {
    int component = 0;
    model::MotionCode motion = model::MotionCode::kDisplacement;
    int time_function = -1;
    double amplitude = 0.0;
    double coordinate = 0.0;  ///< the limit's CORDLM (L)
    double up = 1.0;          ///< +1 when the axis points up
  };

  /// Creates the force model of `*model` and `sub` at `start`, sizes every vector and collects
  /// the SBUO motions. False with `failure` filled when the problem cannot be built.
  bool Build(const model::State& start, const DynamicContext& context, Summary* failure);
  /// The nodal mass at `state` (with the IMPA mass-only bodies) and its inverse. False with
  /// `*msg` when the state does not match the model.
  bool ComputeMass(const model::State& state, std::string* msg);
  /// mass_inverse from mass (zero where a component has no mass).
  void InvertMass();
  /// acc = M⁻¹ force on the free components.
  void ApplyMinv(const Eigen::VectorXd& force, Eigen::VectorXd* acc) const;
  /// The override flow (StepInputs::uniform_flow × depth profile) at p (L/T).
  void FlowAt(const Eigen::Vector3d& p, Eigen::Vector3d* u) const;
  /// Hands FlowAt to the force model.
  void InstallFlowOverride();

  /// The dynamic force F(x, v, t) − C_R v at (xs, vs): the static residual at t's load
  /// factors with the drag at vs, the material damping over a step of h (h = 0: at an
  /// instant), and the Rayleigh damping (its K term when `rayleigh_k` and k is valid).
  /// False with `why` when a load factor or a force cannot be evaluated or is not finite.
  bool Forces(double t, double h, const Eigen::VectorXd& xs, const Eigen::VectorXd& vs,
              Eigen::VectorXd* out, bool rayleigh_k);
  /// k = K_T at xs. False with `why`.
  bool TangentAt(const Eigen::VectorXd& xs);
  /// Sets x, v, a of the prescribed components at t1 for a step of h from x0, v0, a0.
  void SetPrescribed(double t1, double h);
  /// The Newmark predictors x̃, ṽ of a step of h on the free components, and a = a0.
  void Predict(double h);
  /// x = x̃ + βh²a, v = ṽ + γh a on the free components.
  void FromAccelerations(double h);
  /// DNORM of a correction (SOLU note 2).
  double DNorm(const Eigen::VectorXd& corr) const;
  /// length_start from the positions xs.
  void StoreStartLengths(const Eigen::VectorXd& xs);
  /// The explicit DT estimate at `state` (T), times `factor`. False with `why`.
  bool EstimateStep(const model::State& state, double factor, double* est);
  /// The accelerations of `*state` from the equations of motion (and f_prev). False with
  /// `why`.
  bool StartAccelerations(model::State* state);

  // Owned copies (stable addresses: the force model keeps pointers to them).
  std::unique_ptr<model::Model> model;
  model::Subanalysis sub;
  DynamicOptions options;
  std::string label;
  const physics::UserModels* user_models = nullptr;
  std::unique_ptr<physics::UserModelEvaluator> user;
  std::optional<ForceModel> problem;

  int n = 0;   ///< 3NN
  int ne = 0;  ///< NE
  NodalMass mass;
  std::vector<Eigen::Matrix3d> mass_inverse;  ///< per node (zero where there is no mass)
  bool block_mass = false;
  std::vector<model::BodyLocation> mass_only_bodies;  ///< IMPA IOPT 0: mass, no loads

  std::vector<ElementInfo> elements;
  bool any_damping = false;
  // Per-element damping results of the last Forces call.
  Eigen::VectorXd damp_coef;   ///< NE: Kelvin CA1/l0 (per unit l̇, F T/L)
  Eigen::VectorXd damp_stiff;  ///< NE: Reid-NOAA dT_v/dl (F/L)
  std::vector<Eigen::Vector3d> damp_dir;
  Eigen::VectorXd damp_tension;  ///< NE: the damping force added to each element's tension
  Eigen::VectorXd visc_start;    ///< NE: Maxwell tensions at the step's start
  Eigen::VectorXd visc;          ///< NE: at the current iterate
  Eigen::VectorXd length_start;  ///< NE: element lengths at the step's start

  // Vectors (3NN): the step's start, predictors, iterate, forces and scratch.
  Eigen::VectorXd x0, v0, a0, xt, vt, x, v, a, f, f_prev, rhs, delta, kv, sums, elem_force, rmod;
  std::vector<bool> free_before;
  std::vector<double> relfac;  ///< per component: RELFAC of the limit at its node (1 otherwise)
  SparseMatrix k;              ///< K_T (lower triangle)
  bool k_valid = false;
  Eigen::VectorXd origins;  ///< 3NN: MOVE code 1 origins (State::move_origins)

  std::vector<Live> live;
  std::vector<int> live_index;  ///< NN: into live, −1
  double live_t0 = 0.0, live_t1 = 0.0;
  bool live_active = false;
  std::vector<Sbuo> sbuo;

  // Flow override.
  std::optional<Eigen::Vector3d> flow;
  std::vector<std::pair<double, double>> profile;
  bool override_set = false;
  double surface_height = 0.0;

  double length_ref = 1.0;   ///< mean unstretched element length (L): DNORM's floor
  double accel_floor = 0.0;  ///< DIM's signal (a) ignores accelerations below this (L/T²)
  std::string why;           ///< the reason of the last failure

 private:
  bool BuildProblem(const model::State& start, const DynamicContext& context, Summary* failure);
  void CollectElements(const model::State& start);
  void CollectReleaseFactors();
  void CollectSbuo();
  void AddMaterialDamping(double h, const Eigen::VectorXd& xs, const Eigen::VectorXd& vs,
                          Eigen::VectorXd* out);
  void AddRayleighDamping(const Eigen::VectorXd& vs, Eigen::VectorXd* out, bool rayleigh_k);
  void SetMovePrescribed(double t1, double h);
  void SetLivePrescribed(double t1);
  void SetSbuoPrescribed(double t1, double h);
};

}  // namespace seadyn::solve
