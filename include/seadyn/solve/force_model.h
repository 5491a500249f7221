#pragma once
/// \file
/// The structure's force model of one subanalysis (DEAD, LIVE, DYN, TSSS, MODE): the SAO's
/// loads and constraints (FIX, FREE, MOVE, limits, the elastic seabed), the degree-of-freedom
/// map, the nodal residual and the sparse tangent stiffness, the drag's velocity derivatives.
/// The manual readings behind the load setup and the constraints are in doc/readings.md.
///
/// Conventions:
///  - Component c = 3·i + j (0-based node index i, direction j = 0 X, 1 Y, 2 Z) indexes every
///    full vector (size 3·NN): positions x, residuals r.
///  - The residual R(λ, x) is the external loads at load factor λ plus the element end forces
///    (forces ON the nodes). Equilibrium is R = 0 on the free components; at a constrained
///    component the reaction (the force the constraint applies) is −R.
///  - The tangent K = −∂R/∂x has one fixed sparsity pattern over all 3·NN components (lower
///    triangle, for SimplicialLDLT<Lower>); the rows and columns of the constrained components
///    are the identity, so a change of the active set never changes the pattern.
///  - Create allocates; Residual, Tangent and the limit functions do not.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/model/subanalysis.h"
#include "seadyn/physics/drag.h"
#include "seadyn/physics/material_law.h"
#include "seadyn/physics/time_function.h"
#include "seadyn/solve/rigid_bodies.h"
#include "seadyn/solve/summary.h"
#include "seadyn/solve/surface_loads.h"

namespace seadyn::physics {
class UserModels;
class UserModelEvaluator;
}  // namespace seadyn::physics

namespace seadyn::solve {

/// Column-major sparse matrix with int indices (the type every static solver uses).
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// What a solver needs besides the model, the resolved subanalysis and the start State.
struct StaticContext {
  /// Where the setup errors no record names go besides the failed Summary (may be empty).
  SetupErrorSink setup_errors;
  /// The problem's user models (DRAG, CURU expressions), needed when a component calls a user
  /// drag model or the CURR flow field is a user field; null: the model's own
  /// (model::Model::user_models). Must outlive the problem.
  const physics::UserModels* user_models = nullptr;
  /// DEAD, LIVE: the load factor λ0 in [0, 1) from which a continued SAO resumes (REST; the
  /// start State is the state at λ0, the load steps follow λ0, and a MOVE component's
  /// start-of-SAO value is its start position minus f(λ0)·AMP). 0: a fresh SAO. Ignored by
  /// DYN, TSSS and MODE.
  double start_load_factor = 0.0;
  /// TSSS (solve/tsss.h): the start State is a restart point of the same TSSS run; the run
  /// resumes at its state.time instead of TIME word 4. Ignored by the static methods.
  bool continuation = false;
};

/// The free components and their equation numbers.
class DofMap {
 public:
  DofMap() = default;
  /// `free[c]`: component c is free (code 0, not prescribed, not held by a limit).
  explicit DofMap(const std::vector<bool>& free);
  /// Re-maps in place (reuses the storage).
  void Assign(const std::vector<bool>& free);

  int component_count() const { return static_cast<int>(equation_.size()); }
  /// N, the number of free components (the equations of the reduced system).
  int free_count() const { return static_cast<int>(free_components_.size()); }
  bool is_free(int component) const { return equation_[component] >= 0; }
  /// 0-based equation number of a free component, −1 for a constrained one.
  int equation(int component) const { return equation_[component]; }
  /// The free components in increasing order (equation e is free_components()[e]).
  const std::vector<int>& free_components() const { return free_components_; }

 private:
  std::vector<int> equation_;
  std::vector<int> free_components_;
};

/// The tangent's options.
struct TangentOptions {
  /// Geometric stiffness of each straight element with max(T, T_dummy) instead of T, T_dummy
  /// the larger of its start-State tension and its ISIGO 1/2 dummy tension SIG/TENS
  /// (model::Element::dummy_tension): a predictor for an unstressed start (section 3). MNR
  /// uses it in the first load step, SLI and RFB in every step.
  bool dummy_tensions = false;
  /// Numerical damping DMU (SOLU word 3): K + DMU·D, D diagonal with, on each of a node's
  /// three free components, the largest of the node's three diagonal terms of the assembled
  /// element stiffness (a pseudo-tension DMU·EA, section 3). 0 = none.
  double damping = 0.0;
};
/// A reaction: the force the constraints apply to the structure at a node (F). Components of
/// the node that are free are zero.
struct Reaction {
  model::NodeId node;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  /// A rigid body's angle node: `force` is the moment about the body's reference point (F·L).
  bool moment = false;
};

/// What a limit check changed.
struct LimitChange {
  int imposed = 0;   ///< limits imposed (node put on its limit)
  int released = 0;  ///< limits released
  bool any() const { return imposed + released > 0; }
};

/// The load factors of the SAO's load groups: at load factor λ (FactorsAt) in DEAD and LIVE,
/// at time t (TimeFactors) in DYN and TSSS, or given directly by the caller (Residual).
struct LoadFactors {
  double gravity = 1.0;                 ///< weights and buoyancy
  std::array<double, 3> sets{1, 1, 1};  ///< LOAD sets 1-3
  double fluid = 1.0;                   ///< multiplies the drag forces (LIVE CURR NFLVRY)
  /// Multiplies the flow velocity of the CURR field (DYN, TSSS: CURR NFLVRY's TFUN, 7.1.1
  /// note 1: "the flow velocity ... will be multiplied by CURMUL and the appropriate time
  /// variation code for DYN and TSSS"); 1 in statics. Not applied to a flow override.
  double flow = 1.0;
  double current = 1.0;  ///< multiplies the SURF loads (LIVE KODEC(1))
  double wind = 1.0;     ///< multiplies the WIND loads (LIVE KODEW(1))
};

/// A component prescribed by a MOVE record (7.1.9), as the SAO gives it. DEAD, LIVE, MODE: a
/// displacement x = start + f(λ)·amplitude, f = λ (MVC 1) or 1 (MVC 0) (ApplyPrescribed does
/// it). DYN, TSSS: motion code 1 displacement x = start + F(t)·amplitude, 2 velocity
/// v = F(t)·amplitude, 3 acceleration a = F(t)·amplitude, F the TFUN `time_function` (F = 1
/// when MVC is 0); the caller sets the component's position in x (and its velocity) itself.
struct PrescribedComponent {
  int component = 0;  ///< 3·(node index) + direction (0 X, 1 Y, 2 Z)
  model::MotionCode motion = model::MotionCode::kDisplacement;  ///< MC
  double amplitude = 0.0;                                       ///< AMP (L, L/T or L/T²)
  /// MVC as written: static SAOs 0 hold, 1 ramp; DYN/TSSS 0 hold at 1, n > 0 TFUN n.
  int variation = 0;
  model::Ramp ramp = model::Ramp::kHold;  ///< static SAOs: the ramp of MVC
  /// DYN/TSSS: index into model.time_functions of TFUN `variation`, −1 when MVC = 0.
  int time_function = -1;
  double start = 0.0;  ///< the component's position in the start State (L)
};

/// The force model: created once per subanalysis (or rebuilt after a topology change), then
/// evaluated at many states. Non-const evaluation because its scratch is preallocated.
class ForceModel {
 public:
  /// The model of the subanalysis `sub` (DEAD or LIVE statics, DYN, TSSS or MODE) starting
  /// from `start`: its FIX/FREE changes, MOVE components, LOAD sets, their variation and the
  /// CURR flow (DYN and TSSS read the variations as time functions, accept motion codes 2 and 3
  /// and hold gravity at 1). Returns nullopt and fills `failure` (status failed, every message,
  /// also to context.setup_errors) when it cannot run: slave nodes and rigid bodies ("... not
  /// supported yet"), DIM in a static SAO, a start state of the wrong size or with a
  /// non-finite position, a user model that is missing, a flow field that cannot be evaluated
  /// once, an elastic seabed node without a contact area. `model` must outlive the force
  /// model; `sub` need not (what it says is copied).
  static std::optional<ForceModel> Create(const model::Model& model, const model::Subanalysis& sub,
                                          const StaticContext& context, const model::State& start,
                                          Summary* failure);

  ForceModel(ForceModel&&) noexcept;
  ForceModel& operator=(ForceModel&&) noexcept;
  ~ForceModel();

  const model::Model& model() const { return *model_; }
  /// The rigid bodies (empty without slaves).
  const RigidBodies& rigid_bodies() const { return rigid_; }
  /// SURF, WIND and the ships' restoring.
  const SurfaceLoads& surface_loads() const { return surface_; }
  /// A LIVE with a heading sweep (STEP words 4-5): its frames carry the headings.
  bool heading_sweep() const { return heading_sweep_; }
  /// The ships' angle components, whose turn changes the SURF and WIND loads (3 per ship;
  /// empty without a flow). Allocates.
  std::vector<int> heading_load_columns() const;
  /// The columns (3NN × heading_load_columns().size()) of L = −∂(SURF, WIND loads)/∂x at those
  /// components at (λ, x), zero at constrained rows and held angles: the non-symmetric part of
  /// the tangent (solve/heading_load_tangent.h). `x` with the slaves placed. No allocation.
  void HeadingLoadJacobian(double load_factor, const Eigen::VectorXd& x,
                           Eigen::MatrixXd* columns) const;
  /// The headings of SURF and WIND for the following Residual calls (a heading sweep).
  void SetSurfaceHeadings(const SurfaceHeadings& h) { surface_.set_headings(h); }
  /// StaticContext::start_load_factor (clamped to [0, 1]; 0 for DYN, TSSS, MODE).
  double start_load_factor() const { return start_load_factor_; }
  /// The start State as given (its tensions are the dummy tensions of TangentOptions).
  const model::State& start_state() const { return start_; }
  /// The start positions (L) with the prescribed components at the start load factor and the
  /// nodes found at or beyond a limit put on it.
  const Eigen::VectorXd& start_positions() const { return start_positions_; }
  int component_count() const { return 3 * model_->node_count(); }
  int element_count() const { return model_->element_count(); }

  /// The current free components (changes when a limit is imposed or released).
  const DofMap& dofs() const { return constraints_.dofs; }
  /// The current constraint code of every component: the start State's, then FIX and FREE in
  /// deck order, then the limit changes made so far (prescribed components keep their code
  /// here; see is_prescribed). It persists after the SAO (MakeState).
  const std::vector<model::Constraint>& fixity() const { return constraints_.fixity; }
  /// Component c is prescribed by a MOVE record in this SAO.
  bool is_prescribed(int component) const { return constraints_.prescribed_index[component] >= 0; }
  /// Every MOVE component of the SAO (a later MOVE of the same component replaces the
  /// earlier one), in the order first given. Their components are constrained (not in dofs()).
  const std::vector<PrescribedComponent>& prescribed() const { return constraints_.prescribed; }
  /// Index into prescribed() of component c's MOVE, or −1.
  int prescribed_index(int component) const { return constraints_.prescribed_index[component]; }
  /// True for DYN and TSSS (variation codes are TFUN numbers; see TimeFactors).
  bool time_domain() const { return time_domain_; }
  /// True when the SAO has loads that vary with λ or MOVE components (false: a LIVE with every
  /// load held and nothing moved, so reducing the step size cannot help).
  bool has_incremental_loading() const { return loads_.incremental; }

  /// The factors of the load groups at λ: gravity λ in DEAD, in LIVE by LVAR JDLI; each LOAD
  /// set by its LVAR ILF and the fluid loads by CURR NFLVRY (+1 λ, 0 held at 1, −1 1 − λ).
  LoadFactors FactorsAt(double load_factor) const;

  /// DYN, TSSS: the factors at time t (T): gravity 1, each LOAD set its LVAR TFUN F(t) (1 when
  /// ILF = 0), fluid 1, flow the CURR TFUN F(t) (1 when NFLVRY = 0). In DEAD/LIVE/MODE it is
  /// FactorsAt(1). False (with `*why`, factors as far as computed) when a user time function
  /// fails. No allocation.
  bool TimeFactors(double time, LoadFactors* factors, std::string* why = nullptr);
  /// The value and derivatives of prescribed()[i]'s TFUN at time t (value 1, rates 0 when MVC
  /// = 0). False (with `*why`) when a user time function fails. No allocation.
  bool PrescribedFunction(int i, double time, physics::TimeFunctionValue* out,
                          std::string* why = nullptr);

  /// Sets the prescribed (MOVE) components of `x` to their values at λ (DEAD, LIVE, MODE;
  /// in DYN/TSSS it does nothing: the caller sets them). No allocation.
  void ApplyPrescribed(double load_factor, Eigen::VectorXd* x) const;

  /// Node velocities (3NN, L/T) for the drag (fluid velocity relative to the nodes: an
  /// element's velocity is the mean of its end velocities) and the time (T) at which flow
  /// fields and user CURU fields are evaluated, for the following Residual calls. Null:
  /// nodes at rest (statics). The velocities are copied (no allocation after the first call
  /// with velocities). A NFLUID < 0 field keeps its once-evaluated velocities (7.1.1 note 2).
  void SetKinematics(const Eigen::VectorXd* node_velocities, double time);
  /// Replaces the SAO's CURR flow field by `flow(x, t)` (L/T, at position x (L) and the
  /// SetKinematics time t; CURMUL and the CURR TFUN are not applied, LoadFactors::fluid is),
  /// also when the SAO has no CURR record (the live node's current input). Empty: back to
  /// the deck's field. Without a FLUI record there is no drag at all.
  void SetFlowOverride(std::function<Eigen::Vector3d(const Eigen::Vector3d& x, double t)> flow);
  /// −∂(drag force on the node)/∂(node velocity) per component (3NN, F·T/L): the diagonal of
  /// the drag's velocity Jacobian, from the last Residual (zero where no drag acts, and zero
  /// before any Residual). An element contributes (factor/4)·diag(∂F/∂V) to each end node (F
  /// its drag, V = U − (v_a + v_b)/2), a body factor·diag(∂F/∂V), the elastic seabed CBOT·a
  /// vertically and its friction's diagonal horizontally. For DYN and MODE.
  const Eigen::VectorXd& drag_damping() const { return damping_.diagonal; }
  /// Adds `scale` times the damping matrix C = −∂(forces)/∂(node velocities) of the last
  /// Residual to `m` (a matrix of MakeTangentMatrix's pattern), at the entries whose two
  /// components are free (the constrained rows keep their identity): each element's drag block
  /// (factor/4)·J in its four node blocks, J = physics::LineDragVelocityJacobian (symmetric),
  /// and the bodies' and the elastic seabed's diagonals. Its diagonal is drag_damping(). For
  /// Newmark's effective tangent (scale γ/(βh)) and TSSS (1/Δt). No allocation.
  void AddDampingMatrix(double scale, SparseMatrix* m) const;

  /// Payout without rebuilding: the unstretched length l0 (L, > 0) of element `element`
  /// (0-based), in the residual, tangent and gravity loads (weight w·l0) from now on.
  /// MakeState reports it. A topology change (mitosis) rebuilds the force model instead.
  void SetUnstretchedLength(int element, double l0);
  /// Activates or deactivates element `element` (0-based): an inactive element has no force,
  /// stiffness, weight or drag. MakeState reports it.
  void SetActive(int element, bool active);
  /// Payout: the MOVE components of node `from_node` (0-based) pass to node `to_node` (a
  /// mitosis made `to_node` the payout node): `to_node`'s components become prescribed, and
  /// `from_node`'s take their fixity() codes again. prescribed() keeps each entry's start
  /// value (the caller owns the motion). No allocation.
  void MovePrescribed(int from_node, int to_node);
  /// The drag's position stiffness applied to `dx`: out = −∂(drag forces)/∂x · dx (3NN, F) at
  /// the state of the last Residual, from the line elements' drag (the dependence of a flow
  /// field on position and of a cylindrical body's axis are not included). Not symmetric.
  /// Zero without drag. `out` is resized when needed (no allocation otherwise).
  void DragStiffnessProduct(const Eigen::VectorXd& dx, Eigen::VectorXd* out) const;
  double unstretched_length(int element) const { return elements_[element].l0; }
  bool active(int element) const { return elements_[element].active; }

  /// R with the load factors given directly (DYN computes them from TFUNs; TimeFactors), at
  /// the SetKinematics velocities and time. As the λ form otherwise. No allocation.
  bool Residual(const LoadFactors& factors, const Eigen::VectorXd& x, Eigen::VectorXd* r,
                std::string* why = nullptr);
  /// R(λ, x) at every component (size 3·NN, F): gravity and buoyancy, the LOAD sets, the
  /// drag, the elastic seabed and the element end forces. Returns false with `*why` set when
  /// something non-finite came out (R is then zeroed) or a catenary element failed (its
  /// message, e.g. "CATENARY ELEMENT 12 FAILED: ..."). No allocation.
  bool Residual(double load_factor, const Eigen::VectorXd& x, Eigen::VectorXd* r,
                std::string* why = nullptr);

  /// A matrix with the tangent's sparsity pattern (lower triangle, every component's diagonal;
  /// values zero). Allocates: call once and reuse it with Tangent.
  SparseMatrix MakeTangentMatrix() const;
  /// Fills the values of `k` (made by MakeTangentMatrix) with K = −∂R/∂x at (λ, x), the
  /// constrained rows and columns set to the identity, in place (no allocation). The element
  /// blocks: straight elements (dT/dl) n nᵀ + (T'/l)(I − n nᵀ), T' the tension or, with
  /// options.dummy_tensions, max(T, T_dummy); a tension-only element exactly at its
  /// unstretched length (−1e-9 ≤ ε ≤ 0) gets the axial stiffness of its law at ε = 0+;
  /// catenary elements their symmetric k; the elastic seabed KBOT·a on the vertical diagonal
  /// of a free node on or below it. The drag's derivative is not in K (MNR converges without
  /// it). Returns false with `*why` when a value is not finite.
  bool Tangent(double load_factor, const Eigen::VectorXd& x, const TangentOptions& options,
               SparseMatrix* k, std::string* why = nullptr);

  /// The tension of every element at `x` (F; size NE; 0 for inactive elements). No allocation
  /// when `t` has the right size.
  void Tensions(const Eigen::VectorXd& x, Eigen::VectorXd* t);
  /// The largest element tension at `x` (F), as RNORM's T_max; 0 when none is positive.
  double MaxTension(const Eigen::VectorXd& x);

  /// The reactions (−R at the constrained components) of every node with a constrained
  /// component (fixed, prescribed or held by a limit), in node order. Allocates.
  std::vector<Reaction> Reactions(const Eigen::VectorXd& r) const;

  /// Limits: imposes every limit whose free node is beyond it by more than TOLIM (moves the
  /// node onto the limit in `x`, sets its code(s) to 1, updates dofs()). No allocation.
  LimitChange ImposeLimits(Eigen::VectorXd* x);
  /// Limits: releases every imposed limit whose node the residual `r` pulls off the limit
  /// (updates dofs()). Call at a converged state. No allocation.
  LimitChange ReleaseLimits(const Eigen::VectorXd& r);
  /// As ImposeLimits, but also imposes the limits whose free node lies within TOLIM of the
  /// limit (the start-of-SAO rule; SLI/RFB after a divided step brought a node onto it).
  LimitChange ImposeLimitsAtOrBeyond(Eigen::VectorXd* x);
  /// For a linear step from x0 to x1 (SLI, RFB): the smallest fraction α in (0, 1) of the
  /// step at which a free limited node reaches its limit, or 1 when none does.
  double LimitCrossingFraction(const Eigen::VectorXd& x0, const Eigen::VectorXd& x1) const;
  /// Saves / restores the active set (limit states and the fixity they changed), for a step
  /// that is retried. No allocation after the first call.
  void SaveLimits();
  void RestoreLimits();
  /// Number of limit locations with an imposed limit.
  int imposed_limit_count() const;

  /// The State at (λ, x): positions x, zero velocities, the current unstretched lengths and
  /// active flags, the tensions at x, time = λ, and the fixity as it persists after the SAO
  /// (FIX/FREE applied, limit changes kept, MOVE components restored to their codes before
  /// the SAO).
  model::State MakeState(double load_factor, const Eigen::VectorXd& x);

  /// "DEAD subanalysis" (or the context's label).
  const std::string& label() const { return label_; }
  /// The largest |component| of the gravity and point loads at full factor (F): the RNORM
  /// fallback scale when no element is in tension.
  double load_scale() const { return loads_.scale; }
  /// The largest element tension of the last Residual call (F), 0 when none is positive.
  double LastMaxTension() const;
  /// The tensions of the last Residual call (F, NE entries).
  const std::vector<double>& last_tensions() const { return assembly_.element_tension; }

 private:
  struct ElementResult;  // force_model_assembly.cc

  struct PointLoad {
    int component = 0;
    int set = 0;  // 0-based load set
    double value = 0.0;
  };
  /// The SAO's loads at full factor and how each group varies.
  struct Loads {
    Eigen::VectorXd gravity;  // 3NN: straight element and body weights/buoyancy
    std::vector<PointLoad> points;
    model::Ramp gravity_ramp = model::Ramp::kUp;
    std::array<model::Ramp, 3> set_ramps{model::Ramp::kHold, model::Ramp::kHold,
                                         model::Ramp::kHold};
    model::Ramp fluid_ramp = model::Ramp::kHold;
    std::array<int, 3> set_tfun{-1, -1, -1};  // DYN/TSSS: LVAR ILF TFUN indices
    int flow_tfun = -1;                       // DYN/TSSS: CURR NFLVRY TFUN index
    double scale = 0.0;                       // load_scale()
    bool incremental = false;                 // has_incremental_loading()
  };
  /// The fluid's velocity (CURR field or override) and the drag models.
  struct Flow {
    int index = -1;  // into model.flows; -1 no flow (or no fluid)
    double scale = 1.0;
    bool once = false;  // NFLUID < 0: evaluated once, at the start (cached_*)
    const physics::UserModels* user_models = nullptr;
    std::unique_ptr<physics::UserModelEvaluator> user;
    std::unique_ptr<physics::DragCoefficientModel> drag_model;
    std::vector<std::array<int, 2>> body_axes;  // per body location: cylinder axis elements
    Eigen::VectorXd cached_element;             // 3NE: flow at element midpoints
    Eigen::VectorXd cached_node;                // 3NN: flow at nodes
    std::function<Eigen::Vector3d(const Eigen::Vector3d&, double)> override_field;
  };
  /// SetKinematics.
  struct Kinematics {
    Eigen::VectorXd velocities;  // 3NN (empty: at rest)
    bool moving = false;
    double time = 0.0;
  };
  struct LimitPoint {
    int node = 0;         // 0-based
    int limit_index = 0;  // into model.limits
    bool imposed = false;
    std::array<bool, 3> controls{false, false, false};  // components this limit may hold
  };
  /// FIX/FREE, MOVE and the rigid limits: what is free.
  struct Constraints {
    std::vector<model::Constraint> fixity;  // 3NN: FIX/FREE applied, limit changes
    std::vector<PrescribedComponent> prescribed;
    std::vector<int> prescribed_index;  // 3NN: index into prescribed, or -1
    std::vector<LimitPoint> limits;
    DofMap dofs;
    std::vector<bool> free;          // 3NN: dofs as flags
    std::vector<bool> held_by_body;  // 3NN: RigidBodies::held_components
    std::vector<model::Constraint> saved_fixity;
    std::vector<bool> saved_imposed;
  };
  struct SeabedContact {
    int node = 0;         // 0-based
    int limit_index = 0;  // into model.limits (an elastic() set)
    double area = 0.0;    // contact area a (L²), from the last Residual
  };
  /// The elastic seabed's contact nodes.
  struct Seabed {
    std::vector<SeabedContact> contacts;
    std::vector<int> of_node;  // NN: index into contacts, −1 none
  };
  struct ElementData {
    int a = 0;  // 0-based nodes
    int b = 0;
    bool active = true;
    double l0 = 0.0;
    const physics::MaterialLaw* law = nullptr;
    model::ElementKind kind = model::ElementKind::kTensionOnly;
    physics::Compression compression = physics::Compression::kTensionOnly;
    double weight = 0.0;  // catenary: weight per unstretched length in its medium (F/L)
    // Drag constants (the model is fixed for the force model's life): the element's fluid,
    // its material's DIAM and IDRG.
    physics::FluidState fluid;
    double diameter = 0.0;
    int drag_code = 0;
    double dummy_tension = 0.0;  // TangentOptions::dummy_tensions (F)
    double catenary_h = 0.0;     // warm start of the catenary iteration
    double catenary_v = 0.0;
  };
  /// The line drag of an element at the last Residual, for DragStiffnessProduct and
  /// AddDampingMatrix (which compute their derivatives from it on demand).
  struct ElementDrag {
    bool valid = false;
    double factor = 0.0;
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // relative (fluid − element)
    physics::DragCoefficients coefficients;
  };
  /// The velocity derivatives of the last Residual.
  struct Damping {
    Eigen::VectorXd diagonal;           // 3NN: drag_damping()
    Eigen::VectorXd node;               // 3NN: the bodies' and the seabed's share
    std::vector<ElementDrag> elements;  // NE (empty without a fluid)
  };
  /// Where an element's 3x3 blocks go in the CSC value array: the lower triangles of its two
  /// node blocks ((i, j), j <= i, row by row) and the full block (rows of the higher-indexed
  /// node, columns of the lower).
  struct ElementSlots {
    std::array<int, 6> da{};
    std::array<int, 6> db{};
    std::array<int, 9> off{};
  };
  /// The tangent's pattern and the residual's and tangent's scratch.
  struct Assembly {
    // Held by pointer: Eigen 3.4.0's SparseMatrix has no move constructor, so a member would
    // be deep-copied every time the force model is moved (Create's optional).
    std::unique_ptr<SparseMatrix> pattern;
    std::vector<int> diagonal_slot;  // 3NN
    std::vector<ElementSlots> element_slots;
    std::vector<double> element_tension;  // NE: tensions of the last Residual
    Eigen::VectorXd node_force_scale;     // NN: Σ|element end forces| of the last Residual
    Eigen::VectorXd damping_scratch;      // 3NN
  };

  ForceModel();

  // Setup from the subanalysis (force_model_setup.cc; Setup calls the steps in this order).
  bool Setup(const model::Subanalysis& sub, const StaticContext& context, const model::State& start,
             Summary* failure);
  bool CheckSubanalysis(const model::Subanalysis& sub, bool is_static, const model::State& start,
                        SetupErrors* errors);
  void CheckNotSupported(bool bodies_supported, SetupErrors* errors);
  void SetupFixity(const model::Subanalysis& sub);
  void SetupMoves(const model::Subanalysis& sub, const model::State& start);
  void SetupLoads(const model::Subanalysis& sub);
  void SetupFlow(const model::Subanalysis& sub);
  void SetupDragModels(bool needs_user_tfun, SetupErrors* errors);
  bool SetupFlowOnce(SetupErrors* errors);
  bool CheckSeabedAreas(SetupErrors* errors);

  // Loads, constraints and payout changes (force_model.cc).
  void SetupGravity(const model::State& start);
  void AddElementGravity(int e, double sign);
  void RebuildDofs();
  bool EvaluateTfun(int index, double time, physics::TimeFunctionValue* out, std::string* why);
  /// "node N, direction X" for component c (messages).
  static std::string ComponentName(int c);

  // Element data, pattern, residual and tangent (force_model_assembly.cc).
  void SetupElements(const model::State& start);
  void SetupAssembly();
  void BuildPattern();
  /// `stiffness` false: the straight element's k is not formed (residual, tensions).
  bool EvaluateElement(int e, const Eigen::VectorXd& x, ElementResult* out, std::string* why,
                       bool stiffness = true);
  bool AddElementForces(const Eigen::VectorXd& x, Eigen::VectorXd* r, std::string* why);
  bool AddElementStiffness(const Eigen::VectorXd& x, const TangentOptions& options, double* v,
                           std::string* why);
  void AddNumericalDamping(double damping, double* v) const;

  // Rigid bodies (force_model_rigid.cc).
  /// `x` with every slave at its kinematic position (x itself without rigid bodies); keeps the
  /// slaves' kinematics for the fold and the tangent.
  const Eigen::VectorXd& Kinematic(const Eigen::VectorXd& x);
  /// The slaves' forces in r folded onto their pairs, at the state of the last Kinematic.
  void FoldSlaves(Eigen::VectorXd* r);
  /// The element stiffness ke of element e (an end a slave) transformed by the kinematics into
  /// the blocks of the ends' pairs and free nodes, added to the values `v`; the diagonal of
  /// each node's block to `diagonal` (3NN, for DMU).
  void ScatterRigidElement(int e, const Eigen::Matrix3d& ke, double* v,
                           Eigen::VectorXd* diagonal) const;
  /// The bodies' curvature on their (θ, θ) blocks, at the last fold (refreshed at `xs`, λ, when
  /// it was not there).
  bool AddRigidCurvature(double load_factor, const Eigen::VectorXd& xs, double* v,
                         std::string* why);
  /// on_surface_ from the imposed surface limits.
  void MarkSurfaceNodes();
  /// SURF, WIND and the restoring at the kinematic `xs` into r.
  bool AddSurfaceLoads(const LoadFactors& f, const Eigen::VectorXd& xs, Eigen::VectorXd* r,
                       std::string* why);
  /// The ships' restoring stiffness at the free entries of the tangent values `v`.
  void AddSurfaceStiffness(const Eigen::VectorXd& xs, double* v) const;
  /// The slot of entry (row, col), row ≥ col, in the tangent pattern's values, or −1.
  int PatternSlot(int row, int col) const;
  /// Adds a symmetric 3×3 `block` of element e to the matrix values `v` (the tangent's
  /// pattern) at its free components: to both end nodes' diagonal blocks, and off_sign·block
  /// to the off-diagonal node block.
  void ScatterElementBlock(int e, const Eigen::Matrix3d& block, double off_sign, double* v) const;

  // Flow and drag (force_model_drag.cc).
  bool EvaluateFlows(const Eigen::VectorXd& x, std::string* why);
  bool FlowAt(const Eigen::Vector3d& p, double flow_factor, Eigen::Vector3d* v, std::string* why);
  bool AddDrag(double factor, double flow_factor, const Eigen::VectorXd& x, Eigen::VectorXd* r,
               std::string* why);
  bool AddLineDrag(double factor, double flow_factor, const Eigen::VectorXd& x, Eigen::VectorXd* r,
                   std::string* why);
  bool AddBodyDrag(double factor, double flow_factor, const Eigen::VectorXd& x, Eigen::VectorXd* r,
                   std::string* why);

  // Limits and the elastic seabed (force_model_limits.cc).
  void SetupLimits();
  LimitChange ImposeLimitsImpl(Eigen::VectorXd* x, bool at_start);
  double LimitHeight(const LimitPoint& lp) const;
  double Height(int node, const Eigen::VectorXd& x) const;
  void SeabedAreas();
  void AddSeabed(const Eigen::VectorXd& x, Eigen::VectorXd* r);
  void AddSeabedFriction(const SeabedContact& sc, double penetration, Eigen::VectorXd* r);
  void AddSeabedStiffness(const Eigen::VectorXd& x, double* v) const;
  /// The contact state of sc at x: penetration p (L, > 0 below), and the normal pressure per
  /// area KBOT·p + s·CBOT·dp/dt (before the clip at 0), s = DashpotEngagement(p).
  void SeabedPressure(const SeabedContact& sc, const Eigen::VectorXd& x, double* p,
                      double* pressure) const;
  /// The share of the seabed's dashpot at penetration p: 0 above the seabed, p/TOLIM over the
  /// first TOLIM of penetration, then 1; its derivative in p into `*slope` when given.
  static double DashpotEngagement(const model::LimitSet& ls, double p, double* slope = nullptr);

  const model::Model* model_ = nullptr;
  model::State start_;
  Eigen::VectorXd start_positions_;
  std::string label_;
  bool time_domain_ = false;
  bool heading_sweep_ = false;
  double start_load_factor_ = 0.0;

  Loads loads_;
  Flow flow_;
  Kinematics kinematics_;
  std::vector<ElementData> elements_;  // NE
  Constraints constraints_;
  Seabed seabed_;
  Damping damping_;
  Assembly assembly_;
  RigidBodies rigid_;
  SurfaceLoads surface_;
  std::vector<bool> on_surface_;     // NN: held at a surface limit (the last Residual)
  Eigen::VectorXd rigid_x_;          // 3NN: Kinematic's result
  Eigen::VectorXd rigid_folded_at_;  // 3NN: the state of the last fold (empty: none)
  Eigen::VectorXd rigid_r_;          // 3NN: a residual for AddRigidCurvature's refresh
};

}  // namespace seadyn::solve
