#pragma once
/// \file
/// A subanalysis resolved against its model (User's Manual section 7): what the option records
/// of one SAO ask for, in the model's terms. Components are 0-based, c = 3·(node index) +
/// direction (0 X, 1 Y, 2 Z); nodes, elements, bodies, limits and time functions are 0-based
/// indices into the model's vectors; the manual's sign codes are enums and std::optional.
/// model/subanalysis_builder.h builds it from the deck's SAO and checks it once, against the
/// model and the start State; the solvers, the stepper, payout, MODE and CHEK read only this.
/// Units are the deck's: L length, T time, F force.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "seadyn/common/codes.h"
#include "seadyn/model/model.h"

namespace seadyn::model {

using common::AnchorType;
using common::BottomType;
using common::BuoyType;
using common::CheckKind;
using common::LineType;
using common::ModeOrder;
using common::MotionCode;
using common::Ramp;
using common::SaoType;
using common::SaveMode;
using common::SolutionMethod;

/// Where something came from in the deck, for messages at run time (1-based; 0: made in code).
struct SourcePoint {
  int line = 0;
  int column = 0;
};

/// FIX (7.1.2) or FREE (7.1.3): component `component` takes `code`. In deck order; a later
/// change of the same component wins.
struct FixityChange {
  int component = 0;
  Constraint code = Constraint::kFixed;
};

/// One MOVE component (7.1.9). DEAD, LIVE, MODE: a displacement ramped by `ramp` over λ
/// (MVC 1) or held (MVC 0). DYN, TSSS: a displacement, velocity or acceleration times the time
/// function `time_function` (MVC n > 0: TFUN n), or held at 1 (MVC 0, time_function −1).
struct PrescribedMotion {
  int component = 0;
  MotionCode motion = MotionCode::kDisplacement;  ///< MC
  double amplitude = 0.0;                         ///< AMP (L, L/T or L/T²)
  int variation = 0;                              ///< MVC as written
  Ramp ramp = Ramp::kHold;                        ///< DEAD, LIVE, MODE
  int time_function = -1;                         ///< DYN, TSSS: into Model::time_functions
};

/// A LOAD point load at full factor (7.1.7): within a set a later record for a component
/// replaces the earlier value; the three sets add. Zero loads are left out.
struct PointLoad {
  int component = 0;
  int set = 0;  ///< LSET − 1
  double value = 0.0;
};

/// How the load groups vary (LVAR, 7.1.8): DEAD and LIVE by ramps of the load factor λ, DYN and
/// TSSS by time functions.
struct LoadVariation {
  /// Weights and buoyancy: DEAD always up (note 2); LIVE by JDLI; held elsewhere.
  Ramp gravity = Ramp::kUp;
  std::array<Ramp, 3> sets{Ramp::kHold, Ramp::kHold, Ramp::kHold};  ///< ILF, DEAD and LIVE
  std::array<int, 3> set_time_functions{-1, -1, -1};  ///< ILF n > 0, DYN and TSSS (or −1)
};

/// CURR (7.1.1): the flow field of the SAO.
struct FlowRequest {
  /// Into Model::flows (NFLUID); −1 when the model has no fluid (then there is no drag, 6.8).
  int flow_index = -1;
  double scale = 1.0;          ///< CURMUL
  bool evaluate_once = false;  ///< NFLUID < 0 (note 2)
  Ramp ramp = Ramp::kHold;     ///< DEAD, LIVE: NFLVRY, multiplying the drag forces
  int time_function = -1;      ///< DYN, TSSS: NFLVRY n > 0, multiplying the flow velocity
};

/// SURF (7.1.16) or WIND (7.1.18): a surface current or wind of one speed and heading.
struct SurfaceFlow {
  double speed = 0.0;       ///< CURNT / WIND (L/T)
  double heading = 0.0;     ///< CAD / WAD (degrees, global; doc/readings.md): where it flows to
  Ramp ramp = Ramp::kHold;  ///< KODEC(1) / KODEW(1): the load over the load steps
  bool turns = false;       ///< KODEC(2) / KODEW(2) = 1: turns with a heading sweep
};

/// IMPA (7.1.4): a body that strikes node `node` with velocity `velocity` (L/T).
struct Impact {
  int node = 0;
  int body = 0;            ///< into Model::bodies (IMPBOB)
  bool adds_body = false;  ///< IOPT 1: a new lumped body with its weight; 0: only its inertia
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

/// INIT (7.1.5): initial velocities (L/T), applied in deck order.
struct InitialVelocity {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  bool all_nodes = true;  ///< NBEG not given: every node
  int first = 0;          ///< nodes first, first + increment, ... up to last
  int last = 0;
  int increment = 1;
};

/// SBUO (7.1.13): the vertical motion of a body held at its surface limit.
struct SurfaceBodyMotion {
  int node = 0;
  int limit = 0;  ///< into Model::limits: the limit set holding the node
  MotionCode motion = MotionCode::kDisplacement;  ///< NMOTN
  int time_function = -1;                         ///< IBS, into Model::time_functions (−1: none)
  double amplitude = 0.0;                         ///< SBAMP
};

/// PAYO (7.1.11): one payout or reel-in end, its elements checked against the start State.
struct PayoutEnd {
  std::string label;            ///< "DYN subanalysis, PAYO record 1": names the end in messages
  int node = 0;                 ///< JOP, the payout node
  int element = 0;              ///< JPELT, the payout element
  double rate = 0.0;            ///< PAYV (L/T): + payout, − reel-in
  double mitosis_length = 0.0;  ///< AMAXL (L); 0: no mitosis check
  int growth_elements = 0;      ///< NGROW
  int element_increment = 1;    ///< NELPOI
  int time_function = -1;       ///< NPOVRY, into Model::time_functions (−1: constant rate)
  /// The line from its inner end to the payout point: the elements for reel-in
  /// (JPELT − k·NELPOI, innermost first), then the payout element.
  std::vector<int> chain;
};

/// OUTP (7.1.10).
struct OutputRequest {
  int print_steps = 0;       ///< NIPR: solution steps between prints (0: not given)
  double interval = 0.0;     ///< DTOUT (T; DYN, TSSS), precedence over NIPR; 0: not given
  int debug = 0;             ///< IBG (appendix I)
  bool list_fixity = false;  ///< IFXOUT
};

/// SAVE (7.1.12).
struct SaveRequest {
  SaveMode mode = SaveMode::kNone;     ///< sign of IRST
  int every = 0;                       ///< |IRST|: every n-th output record
  double interval = 0.0;               ///< DTRSRT (T), DYN and TSSS
  bool suppress_extra_output = false;  ///< NIXPRN
};

/// The form of RNORM (SOLU note 2), from the sign of RERR.
enum class ResidualNormForm {
  kRelativeToMaxTension,  ///< RERR > 0: RMS of the free components' residuals over T_max
  kRmsAllComponents,      ///< RERR ≤ 0: RMS over all 3·NN components (F)
};
/// The form of DNORM (SOLU note 2), from the sign of DERR, which the statics and DYN read
/// oppositely (7.1.14 words 5).
enum class DisplacementNormForm {
  kRms,                  ///< statics DERR > 0, DYN DERR < 0: RMS of the correction (L)
  kRelativeToIncrement,  ///< statics DERR ≤ 0, DYN DERR > 0: |correction| / |step increment|
};
/// The step control of JMPDT (SOLU word 12).
enum class StepGrowth {
  kForced,          ///< JMPDT < 0: the step is forced (DYN); in DEAD, LIVE and TSSS as kNone
  kNone,            ///< JMPDT = 0: a reduced step is not grown again
  kAfterGoodSteps,  ///< JMPDT = n > 0: a reduced step doubles after n good steps
};

/// SOLU (7.1.14), decoded for the SAO's type; the defaults when no SOLU record was given.
struct SolutionControl {
  bool given = false;                       ///< a SOLU record was written
  std::optional<double> numerical_damping;  ///< DMU (word 3); nullopt: not given
  double residual_tolerance = 0.001;        ///< |RERR| (word 4)
  ResidualNormForm residual_norm = ResidualNormForm::kRelativeToMaxTension;
  double displacement_tolerance = 0.001;  ///< |DERR| (word 5)
  DisplacementNormForm displacement_norm = DisplacementNormForm::kRms;
  std::optional<double> dalpha;  ///< DALPHA (word 6) as written (the method picks a default)
  std::optional<double> dbeta;   ///< DBETA (word 7) as written
  double search_factor = 0.0;    ///< SRCHFC (word 8)
  double parmt = 0.5;            ///< PARMT (word 9)
  double ceps = 0.0001;          ///< CEPS (word 10)
  int nup = 0;                   ///< NUP (word 11)
  StepGrowth step_growth = StepGrowth::kAfterGoodSteps;  ///< sign of JMPDT (word 12)
  int good_steps_before_growth = 2;                      ///< JMPDT when > 0
  int iteration_limit = 200;                             ///< LMITER (word 13)
  bool iteration_limit_given = false;  ///< word 13 was written (DYN RFB: iterated Newmark)
  int divergence_trials = 3;           ///< KONVRT (word 14)
  int kt_update_steps = 5;             ///< NRUP units and tens (word 15)
  int kt_alternating_trials = 2;       ///< NRUP hundreds
};

/// STEP (7.1.15): the load steps of a static solution.
struct LoadStepping {
  int steps = 1;             ///< JSTEPR
  int startup_substeps = 0;  ///< NSTUP
  /// HEDINC (degrees, LIVE): the heading sweep's increment after the load steps; 0: none.
  double heading_increment = 0.0;
  double heading_total = 0.0;  ///< HEDEND (degrees): the sweep's total change
};

/// TIME words 2 and 5: a step, or the internal estimate times a factor (7.1.17 note 1).
struct TimeStep {
  bool estimate = true;  ///< true: estimated internally and multiplied by `value`
  double value = 1.0;    ///< the step (T) when !estimate, else the estimate's multiplier
};
/// TIME (7.1.17).
struct TimeControl {
  TimeStep dt;                  ///< DT
  double tmax = 0.0;            ///< TMAX (T)
  double t0 = 0.0;              ///< T, the start time
  std::optional<TimeStep> dtu;  ///< DTU; nullopt: DT
  double alpha = 0.0;           ///< ALPNEW
  double beta = 1.0 / 12.0;     ///< BETNEW
  bool beta_given = false;      ///< word 7 was written (else the integrator's default)
  double gamma = 0.5;           ///< GAMNEW
};

/// MSOL (7.2.1).
struct ModeRequest {
  ModeOrder order = ModeOrder::kIncreasingFrequency;  ///< MODEI1
  int print_count = 0;                                ///< |MODEI2|: mode shapes printed, 0 all
  bool write_file = false;                            ///< MODEI2 < 0: the mode-shape file
};

/// An ANCH, BUOY or LINE request of CHEK (7.4.2); checked against the model when it runs.
struct ComponentCheckRequest {
  CheckKind kind = CheckKind::kAnchor;  ///< CTYPE
  int id = 0;  ///< NELD as written: node (ANCH, BUOY) or element (LINE) number
  std::variant<AnchorType, BuoyType, LineType> component = AnchorType::kNavyStockless;  ///< ICODE
  bool vertical_load = false;        ///< ANCH with ICODE < 0
  std::optional<BottomType> bottom;  ///< JCODE
  std::optional<double> capacity;    ///< CAPY; nullopt: the inventory's with SAFAC
  double component_id = 0.0;         ///< CMPID (inventory units)
  double safety_factor = 1.0;        ///< SAFAC
  SourcePoint source;
};
/// A BFAC record (our extension, doc/extensions.md): an anchor bottom factor.
struct BottomFactorRequest {
  BottomType bottom = BottomType::kCompactedSand;  ///< JCODE
  double factor = 1.0;                             ///< FACTOR
  std::optional<AnchorType> anchor;                ///< ICODE; nullopt: inventory types 1 to 3
  int ordinal = 0;                                 ///< "BFAC record n"
  SourcePoint source;
};
/// CHEK (7.4): CONF, the requests and the bottom factors.
struct ComponentChecks {
  std::optional<int> conf_heading_set;  ///< CONF word 2 (nullopt: no CONF record)
  SourcePoint conf_source;
  std::vector<ComponentCheckRequest> requests;
  std::vector<BottomFactorRequest> bottom_factors;
};

/// One subanalysis, resolved.
struct Subanalysis {
  SaoType type = SaoType::kDead;
  SolutionMethod method = SolutionMethod::kMnr;  ///< SOPTN or the type's default
  std::string label;  ///< names it in messages: "DEAD subanalysis" (or the caller's name)

  std::vector<FixityChange> fixity;       ///< FIX and FREE, deck order
  std::vector<PrescribedMotion> motions;  ///< MOVE, deck order (a later one of a component wins)
  std::vector<PointLoad> loads;           ///< LOAD
  LoadVariation variation;                ///< LVAR
  std::optional<FlowRequest> flow;        ///< CURR with a flow field
  std::optional<SurfaceFlow> surface_current;       ///< SURF (LIVE)
  std::optional<SurfaceFlow> wind;                  ///< WIND (LIVE)
  std::vector<Impact> impacts;                      ///< IMPA (DYN)
  std::vector<InitialVelocity> initial_velocities;  ///< INIT (DYN)
  std::vector<SurfaceBodyMotion> surface_motions;   ///< SBUO (DYN)
  std::vector<PayoutEnd> payout_ends;               ///< PAYO (DYN, TSSS)

  OutputRequest output;
  SaveRequest save;
  SolutionControl solution;
  LoadStepping steps;
  std::optional<TimeControl> time;  ///< DYN, TSSS (required there)
  ModeRequest mode;                 ///< MODE
  ComponentChecks checks;           ///< CHEK

  /// DYN and TSSS: variation codes are time functions.
  bool time_domain() const { return common::IsTimeDomain(type); }
};

/// An empty subanalysis of `type`: nothing but the type, its default method and its label
/// ("DYN subanalysis"), for solvers driven from code.
Subanalysis EmptySubanalysis(SaoType type);

}  // namespace seadyn::model
