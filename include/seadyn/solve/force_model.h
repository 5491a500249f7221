#pragma once
/// \file
/// The static problem of one DEAD or LIVE subanalysis: its load setup, its constraints (FIX,
/// FREE, MOVE, limits), its degree-of-freedom map, and the assembly of the nodal residual and
/// the sparse tangent stiffness (User's Manual sections 3, 6.10, 6.14 note 2/4, 7.1). It is
/// also the structure's force model of DYN, TSSS and MODE: their loads at time t
/// (TimeFactors: LVAR and CURR variation codes are TFUN numbers there), their MOVE components
/// (prescribed(), set by the caller), drag from the flow relative to moving nodes
/// (SetKinematics) or from an external flow (SetFlowOverride), the drag's velocity derivative
/// (drag_damping) and payout's length changes (SetUnstretchedLength, SetActive).
///
/// Conventions (issue 3 architecture):
///  - Component c = 3·i + j (0-based node index i, direction j = 0 X, 1 Y, 2 Z) indexes every
///    full vector (size 3·NN): positions x, residuals r. The manual's row number of section
///    10.3 is c + 1 = 3(I − 1) + J.
///  - The residual is R(λ, x) = external loads at load factor λ + Σ element end forces (forces
///    ON the nodes). Equilibrium is R = 0 on the free components. At a constrained component
///    R is what the constraint must balance: the reaction (the force the constraint applies to
///    the structure) is −R, so loads + element forces + reactions sum to zero.
///  - The tangent K = −∂R/∂x is assembled over all 3·NN components in one fixed sparsity
///    pattern (lower triangle stored, for SimplicialLDLT<Lower>); the rows and columns of the
///    constrained components are replaced by the identity, so that a change of the active set
///    (a limit imposed or released) never changes the pattern: K is analysed once per SAO.
///    Solving K δ = r with r zero at the constrained components gives δ = 0 there.
///
/// Load setup (what the SAO says, manual 7.1):
///  - Gravity/buoyancy (element weights lumped half to each end node, body weights/buoyancy
///    at their nodes, in the fluid of the element's medium or at the body's node): factor λ
///    in DEAD (variation +1, 7.1.8 note 2); in LIVE LVAR JDLI: 0 (default) held at 1, +1 λ,
///    −1 1 − λ.
///  - Point loads of LOAD in three sets, each with its LVAR code ILF: +1 factor λ, 0 held at
///    1 (default), −1 factor 1 − λ. Within a set a later LOAD record for the same node
///    replaces the earlier one (7.1.7 note 2: loads are "placed" in the array FP); the sets add.
///  - CURR (LIVE only: the reader refuses it in DEAD): the FLOW field NFLUID scaled by
///    CURMUL; the drag on the elements and bodies from the fluid velocity relative to the
///    nodes (at rest in statics). The LIVE variation NFLVRY multiplies the fluid loads, not
///    the velocity (7.1.1 note 1): +1 factor λ, 0 held at 1, −1 factor 1 − λ. NFLUID < 0: the
///    field is evaluated once, at the start positions (note 2). Flow fields are evaluated at
///    the SetKinematics time: 0 in statics (a user CURU field's T is 0), t in DYN and TSSS,
///    where CURR's TFUN multiplies the flow velocity (note 1; LoadFactors::flow). The drag's
///    derivative is not in the tangent: it is not symmetric (the loads push both ends of an element
///    the same way), and its symmetric part makes K indefinite; MNR converges without it (towed
///    body of 8.1: the eigenvalues of K⁻¹J lie in (1, 1.27), J the exact Jacobian).
///  - A body's weight/buoyancy is taken in the fluid at its node's start-of-SAO position.
///  - Catenary elements (KOMP −1) carry their own weight (line_element.h) and get no drag
///    ("current loads are neglected", section 3).
///
/// Constraints:
///  - State::fixity at the start, then every FIX and FREE record of the SAO in deck order. The
///    result persists after the SAO (MakeState).
///  - MOVE components with motion code 1 are prescribed: x_c(λ) = x_c(start of SAO) + f(λ)·AMP,
///    f = λ for MVC +1, 1 for MVC 0 (held deflected from the first step). They supersede the
///    constraint code during the SAO; the code is restored at its end (7.1.9 note 6).
///  - Limits (LIMI with LLOC, BLOC word 5, LINE LIMCAT): a surface limit (JANCR 0) or a
///    bottom limit (JANCR 1) acts on the vertical component, JANCR 3 holds all three
///    components while imposed. Only components with code 0 or 1 are affected (6.14 note 4).
///    A limit is imposed when the node is found beyond its limit by more than TOLIM (it is
///    put on the limit, its components get code 1) or, at the start, when it lies within
///    TOLIM of it or beyond (a component with code 1 at the limit also counts as imposed). It
///    is released (code 0) when the net vertical force on the node, R's vertical part, pulls
///    it off the limit: up for a bottom limit, down for a surface limit (release factor 1.0 in
///    statics, 6.10 note 3). The solvers run this as an active-set loop.
///  - An elastic seabed (LIMI KBOT > 0, our extension; model::LimitSet) is not a constraint:
///    a node below it by p > 0 gets the force N·up, N = max(0, KBOT·p + CBOT·dp/dt)·a, a its
///    contact area (Σ over its active elements of DIAM·l0/2, from the current unstretched
///    lengths), and with FRIC μ > 0 the friction −μ·N_b·min(|u|/VFRIC, 1)·u/|u| (N_b = KBOT·p·a,
///    the spring's bearing force: the dashpot's share is left out) from its velocity u along the
///    seabed (SetKinematics; none at rest, so none in statics). The tangent gets KBOT·a on the
///    vertical diagonal of every free node on or below the seabed, drag_damping() the velocity
///    derivatives (CBOT·a vertically, the friction's diagonal horizontally). At a constrained
///    component the force is part of what the reaction balances, as any load.
///
/// Not supported in this version (a failed Summary naming the record; the session checks too):
/// slave nodes and rigid bodies (ships, mooring buoys), SURF, WIND, STEP heading changes
/// (HEDINC/HEDEND), strum strings (STRU) with CEPS ≠ 0 in LIVE.
///
/// Allocation: Create allocates everything; Residual, Tangent and the limit functions do not
/// allocate (scratch is preallocated members; hence they are non-const).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/sao_records.h"
#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/physics/drag.h"
#include "seadyn/physics/material_law.h"
#include "seadyn/physics/time_function.h"
#include "seadyn/solve/summary.h"

namespace seadyn::physics {
class UserModels;
class UserModelEvaluator;
}  // namespace seadyn::physics

namespace seadyn::solve {

/// Column-major sparse matrix with int indices (the type every static solver uses).
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// What the session passes to a static subanalysis besides the model, the SAO and the state.
struct StaticContext {
  /// Where input-consistency errors of the SAO against the model go (a LOAD node that does
  /// not exist, a MOVE of a slave node, ...), as deck errors at the record's word; may be null.
  /// The same messages are in the failed Summary.
  deck::Diagnostics* diags = nullptr;
  /// Names the SAO in those messages: "DEAD subanalysis" when empty (from the SAO type).
  std::string label;
  /// The problem's user models (DRAG, CURU expressions), needed when a component calls a user
  /// drag model or the CURR flow field is a user field; null: the model's own
  /// (model::Model::user_models). Must outlive the problem.
  const physics::UserModels* user_models = nullptr;
  /// DEAD, LIVE: the load factor λ0 in [0, 1) from which a continued SAO resumes (REST of a
  /// static SAO whose restart record has state.time = λ0): the start State is the state at λ0,
  /// the load steps are those after λ0 (λ0 + 1/JSTEPR, ...), the first step's dummy tensions and
  /// NSTUP substeps are not used again when λ0 > 0, and a MOVE component's start-of-SAO value is
  /// its start position minus f(λ0)·AMP. 0: a fresh SAO. Ignored by DYN, TSSS and MODE.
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
  /// the larger of the element's tension in the start State (ISIGO 1: SIG/TENS in the first
  /// SAO; the previous SAO's tensions after that) and its ISIGO 1/2 dummy tension SIG/TENS
  /// (model::Element::dummy_tension; ISIGO 2 computes its start tension from DSO). Section 3:
  /// artificial tensions make a predictor for an initially unstable (unstressed)
  /// configuration. MNR uses it for every tangent of the first load step (its NSTUP substeps
  /// included), SLI and RFB for every step (they never iterate to equilibrium).
  bool dummy_tensions = false;
  /// Numerical damping DMU (SOLU word 3): K + DMU·D, D diagonal with, on each of a node's three
  /// components, the largest of the node's three diagonal terms of the assembled element
  /// stiffness (constrained components included, before their rows become the identity; the
  /// free components get the term). Node-isotropic so that a
  /// line lying along an axis with no tension (no lateral stiffness) gets the lateral stiffness
  /// DMU·EA/l, a pseudo-tension DMU·EA (section 3: "a pseudo-tension generator called numerical
  /// damping"). 0 = none.
  double damping = 0.0;
};

/// A reaction: the force the constraints apply to the structure at a node (F). Components of
/// the node that are free are zero.
struct Reaction {
  model::NodeId node;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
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
};

/// A component prescribed by a MOVE record (7.1.9), as the SAO gives it. DEAD, LIVE, MODE: a
/// displacement x = start + f(λ)·amplitude, f = λ (MVC 1) or 1 (MVC 0) (ApplyPrescribed does
/// it). DYN, TSSS: motion code 1 displacement x = start + F(t)·amplitude, 2 velocity
/// v = F(t)·amplitude, 3 acceleration a = F(t)·amplitude, F the TFUN `time_function` (F = 1
/// when MVC is 0); the caller sets the component's position in x (and its velocity) itself.
struct PrescribedComponent {
  int component = 0;  ///< 3·(node index) + direction (0 X, 1 Y, 2 Z)
  deck::MotionCode motion = deck::MotionCode::kDisplacement;  ///< MC
  double amplitude = 0.0;                                     ///< AMP (L, L/T or L/T²)
  /// MVC as written: static SAOs 0 hold, 1 ramp; DYN/TSSS 0 hold at 1, n > 0 TFUN n.
  int variation = 0;
  deck::Ramp ramp = deck::Ramp::kHold;  ///< static SAOs: the ramp of MVC
  /// DYN/TSSS: index into model.time_functions of TFUN `variation`, −1 when MVC = 0.
  int time_function = -1;
  double start = 0.0;  ///< the component's position in the start State (L)
};

class ForceModel {
 public:
  /// The problem of `sao` starting from `start`: DEAD or LIVE (statics), or the structure's
  /// force model for DYN, TSSS and MODE (their FIX/FREE/MOVE/LOAD/LVAR/CURR records; DYN and
  /// TSSS read LVAR ILF, CURR NFLVRY and MOVE MVC as TFUN numbers, accept motion codes 2 and
  /// 3, hold gravity at 1, and every TFUN named must exist and be evaluable). Returns nullopt and
  /// fills `failure` (status failed, every message) when the SAO cannot be run: an unsupported
  /// feature ("... not supported yet"), a record that refers to something the model does not
  /// have, a start state of the wrong size, a non-finite start position. Those messages name
  /// the record and word as deck diagnostics do, e.g. "DEAD subanalysis, LOAD record 2, word 6
  /// (NBEG): node 105 is not defined (PROB declares 100 nodes)", and also go to
  /// context.diags when it is set. `model` and `sao` must outlive the problem.
  static std::optional<ForceModel> Create(const model::Model& model, const deck::Sao& sao,
                                          const StaticContext& context, const model::State& start,
                                          Summary* failure);

  ForceModel(ForceModel&&) noexcept;
  ForceModel& operator=(ForceModel&&) noexcept;
  ~ForceModel();

  const model::Model& model() const { return *model_; }
  const deck::Sao& sao() const { return *sao_; }
  /// StaticContext::start_load_factor (clamped to [0, 1]; 0 for DYN, TSSS, MODE).
  double start_load_factor() const { return start_load_factor_; }
  /// The start State as given (its tensions are the dummy tensions of TangentOptions).
  const model::State& start_state() const { return start_; }
  /// The start positions with the SAO's initial limit snapping applied (nodes found beyond a
  /// limit at the start are put on it) and the prescribed components at load factor 0.
  const Eigen::VectorXd& start_positions() const { return start_positions_; }
  int component_count() const { return 3 * model_->node_count(); }
  int element_count() const { return model_->element_count(); }

  /// The current free components (changes when a limit is imposed or released).
  const DofMap& dofs() const { return dofs_; }
  /// The current constraint code of every component, with the limit changes made so far
  /// (prescribed components keep their code here; see is_prescribed).
  const std::vector<model::Constraint>& fixity() const { return fixity_; }
  /// Component c is prescribed by a MOVE record in this SAO.
  bool is_prescribed(int component) const { return prescribed_index_[component] >= 0; }
  /// Every MOVE component of the SAO (a later MOVE of the same component replaces the
  /// earlier one), in the order first given. Their components are constrained (not in dofs()).
  const std::vector<PrescribedComponent>& prescribed() const { return prescribed_; }
  /// Index into prescribed() of component c's MOVE, or −1.
  int prescribed_index(int component) const { return prescribed_index_[component]; }
  /// True for DYN and TSSS (variation codes are TFUN numbers; see TimeFactors).
  bool time_domain() const { return time_domain_; }
  /// True when the SAO has loads that vary with λ or MOVE components (false: a LIVE with every
  /// load held and nothing moved, so reducing the step size cannot help).
  bool has_incremental_loading() const { return incremental_; }

  /// The factors of the load groups at λ (see the file comment).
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
  /// its drag, V = U − (v_a + v_b)/2), a body factor·diag(∂F/∂V). For Newmark's effective
  /// tangent (DYN) and MODE.
  const Eigen::VectorXd& drag_damping() const { return drag_damping_; }
  /// Adds `scale` times the damping matrix C = −∂(forces)/∂(node velocities) of the last
  /// Residual to `m` (a matrix of MakeTangentMatrix's pattern), at the entries whose two
  /// components are free (the constrained rows keep their identity): each element's drag block
  /// (factor/4)·J in its four node blocks, J = physics::LineDragVelocityJacobian (symmetric),
  /// and the bodies' and the elastic seabed's diagonals. Its diagonal is drag_damping(). For
  /// Newmark's effective tangent (scale γ/(βh)) and TSSS (1/Δt). No allocation.
  void AddDampingMatrix(double scale, SparseMatrix* m) const;

  /// Payout without rebuilding: the unstretched length l0 (L, > 0) of element `element`
  /// (0-based), in the residual, tangent and gravity loads (weight w·l0) from now on.
  /// MakeState reports it. A topology change (mitosis) rebuilds the problem instead.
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
  /// R(λ, x) at every component (size 3·NN, see the file comment). Returns false with
  /// `*why` set when something non-finite came out (R is then zeroed) or a catenary element
  /// failed (its message, e.g. "CATENARY ELEMENT 12 FAILED: ..."). No allocation.
  bool Residual(double load_factor, const Eigen::VectorXd& x, Eigen::VectorXd* r,
                std::string* why = nullptr);

  /// A matrix with the tangent's sparsity pattern (lower triangle, every component's diagonal;
  /// values zero). Allocates: call once and reuse it with Tangent.
  SparseMatrix MakeTangentMatrix() const;
  /// Fills the values of `k` (made by MakeTangentMatrix) with K = −∂R/∂x at (λ, x), the
  /// constrained rows and columns set to the identity, in place (no allocation). The element
  /// blocks: straight elements (dT/dl) n nᵀ + (T'/l)(I − n nᵀ), T' the tension or, with
  /// options.dummy_tensions, max(T, T_dummy); a tension-only element exactly at its
  /// unstretched length (−1e-9 ≤ ε ≤ 0) gets the axial stiffness of its law at ε = 0+ (section
  /// 2: the stiffness is zero only when the element is shortened beyond its unstretched
  /// length); catenary elements their symmetric k. Returns false with `*why` when a value
  /// is not finite.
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

  /// The State at (λ, x): positions x, zero velocities, the start's unstretched lengths and
  /// active flags, the tensions at x, time = λ, and the fixity as it persists after the SAO
  /// (FIX/FREE applied, limit changes kept, MOVE components restored to their codes before
  /// the SAO).
  model::State MakeState(double load_factor, const Eigen::VectorXd& x);

  /// "DEAD subanalysis" (or the context's label).
  const std::string& label() const { return label_; }
  /// The largest |component| of the gravity and point loads at full factor (F): the RNORM
  /// fallback scale when no element is in tension.
  double load_scale() const { return load_scale_; }
  /// The largest element tension of the last Residual call (F), 0 when none is positive.
  double LastMaxTension() const;
  /// The tensions of the last Residual call (F, NE entries).
  const std::vector<double>& last_tensions() const { return element_tension_; }

 private:
  struct PointLoad {
    int component = 0;
    int set = 0;  // 0-based load set
    double value = 0.0;
  };
  using Prescribed = PrescribedComponent;
  struct LimitPoint {
    int node = 0;         // 0-based
    int limit_index = 0;  // into model.limits
    bool imposed = false;
    std::array<bool, 3> controls{false, false, false};  // components this limit may hold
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
    // Drag constants (the model is fixed for the problem's life): the element's fluid,
    // its material's DIAM and IDRG.
    physics::FluidState fluid;
    double diameter = 0.0;
    int drag_code = 0;
  };
  struct ElementResult {
    Eigen::Vector3d f1 = Eigen::Vector3d::Zero();
    Eigen::Vector3d f2 = Eigen::Vector3d::Zero();
    Eigen::Matrix3d k = Eigen::Matrix3d::Zero();
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
    double tension = 0.0;
    double length = 0.0;
    double strain = 0.0;
    bool straight = true;
    bool slack = false;
    bool degenerate = false;
  };
  /// Where an element's 3x3 blocks go in the CSC value array: the lower triangles of its two
  /// node blocks ((i, j), j <= i, row by row) and the full block (rows of the higher-indexed
  /// node, columns of the lower).
  struct ElementSlots {
    std::array<int, 6> da{};
    std::array<int, 6> db{};
    std::array<int, 9> off{};
  };

  ForceModel();
  bool Setup(const StaticContext& context, const model::State& start, Summary* failure);
  void BuildPattern();
  void RebuildDofs();
  bool EvaluateFlows(const Eigen::VectorXd& x, std::string* why);
  bool AddDrag(double factor, double flow_factor, const Eigen::VectorXd& x, Eigen::VectorXd* r,
               std::string* why);
  bool FlowAt(const Eigen::Vector3d& p, double flow_factor, Eigen::Vector3d* v, std::string* why);
  bool EvaluateTfun(int index, double time, physics::TimeFunctionValue* out, std::string* why);
  void AddElementGravity(int e, double sign);
  /// `stiffness` false: the straight element's k is not formed (residual, tensions).
  bool EvaluateElement(int e, const Eigen::VectorXd& x, ElementResult* out, std::string* why,
                       bool stiffness = true);
  LimitChange ImposeLimitsImpl(Eigen::VectorXd* x, bool at_start);
  double LimitHeight(const LimitPoint& lp) const;
  double Height(int node, const Eigen::VectorXd& x) const;

  const model::Model* model_ = nullptr;
  const deck::Sao* sao_ = nullptr;
  model::State start_;
  Eigen::VectorXd start_positions_;
  std::string label_;

  // Load setup.
  Eigen::VectorXd gravity_load_;  // 3NN: straight element and body weights/buoyancy
  std::vector<PointLoad> point_loads_;
  deck::Ramp gravity_ramp_ = deck::Ramp::kUp;
  std::array<deck::Ramp, 3> set_ramps_{deck::Ramp::kHold, deck::Ramp::kHold, deck::Ramp::kHold};
  deck::Ramp fluid_ramp_ = deck::Ramp::kHold;
  int flow_index_ = -1;  // into model.flows; -1 no flow (or no fluid)
  double flow_scale_ = 1.0;
  bool flow_once_ = false;
  const physics::UserModels* user_models_ = nullptr;
  std::unique_ptr<physics::UserModelEvaluator> user_;
  std::unique_ptr<physics::DragCoefficientModel> drag_model_;
  std::vector<std::array<int, 2>> body_axes_;  // per body location: cylinder axis elements
  Eigen::VectorXd cached_element_flow_;        // 3NE: flow at element midpoints (flow_once_)
  Eigen::VectorXd cached_node_flow_;           // 3NN: flow at nodes (flow_once_)
  double load_scale_ = 0.0;
  bool incremental_ = false;
  bool time_domain_ = false;
  double start_load_factor_ = 0.0;
  std::array<int, 3> set_tfun_{-1, -1, -1};  // DYN/TSSS: LVAR ILF TFUN indices
  int flow_tfun_ = -1;                       // DYN/TSSS: CURR NFLVRY TFUN index
  Eigen::VectorXd velocities_;               // 3NN: SetKinematics (empty: at rest)
  bool moving_ = false;
  double time_ = 0.0;
  std::function<Eigen::Vector3d(const Eigen::Vector3d&, double)> flow_override_;
  Eigen::VectorXd drag_damping_;  // 3NN
  /// The line drag of an element at the last Residual, for DragStiffnessProduct (which
  /// computes factor · ∂F/∂axis from it on demand: the residual itself does not need it).
  struct ElementDrag {
    bool valid = false;
    double factor = 0.0;
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // relative (fluid − element)
    physics::DragCoefficients coefficients;
  };
  std::vector<ElementDrag> element_drag_;  // NE

  // Elements.
  std::vector<ElementData> elements_;
  std::vector<double> dummy_tension_;  // NE: TangentOptions::dummy_tensions (F)
  std::vector<double> catenary_h_;     // warm starts of the catenary iteration
  std::vector<double> catenary_v_;

  // Constraints.
  std::vector<model::Constraint> fixity_;  // 3NN: FIX/FREE applied, limit changes
  std::vector<Prescribed> prescribed_;
  std::vector<int> prescribed_index_;  // 3NN: index into prescribed_, or -1
  std::vector<LimitPoint> limits_;
  struct SeabedContact {
    int node = 0;         // 0-based
    int limit_index = 0;  // into model.limits (an elastic() set)
    double area = 0.0;    // contact area a (L²), from the last Residual
  };
  std::vector<SeabedContact> seabed_;
  Eigen::VectorXd node_damping_;     // 3NN: the bodies' and the seabed's share of drag_damping_
  std::vector<int> seabed_of_node_;  // NN: index into seabed_, −1 none
  void SeabedAreas();
  // Adds a symmetric 3×3 `block` of element e to the matrix values `v` (the tangent's
  // pattern) at its free components: to both end nodes' diagonal blocks, and off_sign·block
  // to the off-diagonal node block.
  void ScatterElementBlock(int e, const Eigen::Matrix3d& block, double off_sign, double* v) const;
  void AddSeabed(const Eigen::VectorXd& x, Eigen::VectorXd* r);
  // The contact state of seabed_[i] at x: penetration p (L, > 0 below), and the normal
  // pressure per area KBOT·p + CBOT·dp/dt (before the clip at 0).
  void SeabedPressure(const SeabedContact& sc, const Eigen::VectorXd& x, double* p,
                      double* pressure) const;
  DofMap dofs_;
  std::vector<bool> free_scratch_;
  std::vector<model::Constraint> saved_fixity_;
  std::vector<bool> saved_imposed_;

  // Assembly.
  std::unique_ptr<SparseMatrix> pattern_;
  std::vector<int> diagonal_slot_;  // 3NN
  std::vector<ElementSlots> element_slots_;
  std::vector<double> element_tension_;  // NE: tensions of the last Residual
  Eigen::VectorXd node_force_scale_;     // NN: Σ|element end forces| of the last Residual
  Eigen::VectorXd damping_scratch_;      // 3NN
};

}  // namespace seadyn::solve
