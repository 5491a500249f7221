#pragma once
/// \file
/// Typed records of the problem definition (User's Manual sections 6.2 to 6.18): the RESTART
/// and PROBLEM records and one struct per problem data set (BLOC ... TFUN).
///
/// Each typed record keeps the raw record it was parsed from (`raw`, moved in), so that later
/// stages can report about one of its words:
///   WordError(diags, rec.raw, RecordLabel("ELEM", rec.ordinal), 3, "IT2", "node 105 is not
///   defined");
///
/// Field names are readable snake_case; the manual's Fortran name, word number and units
/// (F force, L length, T time, in the deck's own units) are given in each field's comment.
/// Word access follows record_reader.h: a word that is absent or zero takes its default.
/// Where an explicit zero means something different from the default the parser says so.
///
/// Parsers never throw: every problem is reported into `diags` naming the record, the word
/// and the variable, and the field keeps its default. A record with an error is still
/// appended (so later records keep their ordinals and the builder sees every record), except
/// a third FLUI record, which is reported and dropped.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "seadyn/common/codes.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/record_reader.h"  // RecordLabel, WordError for later stages
#include "seadyn/deck/tokenizer.h"
#include "seadyn/deck/user_records.h"

namespace seadyn::deck {

using common::DataSet;

/// {"BLOC", "BODY", ..., "TFUN"}: the four-character flags in DataSet order (for
/// FindKeyword / SuggestKeyword).
const std::vector<std::string_view>& DataSetKeywords();

/// "ELEM" for DataSet::kElem.
std::string_view Keyword(DataSet set);

// ---------------------------------------------------------------------------------------------
// PROB and REST

using common::InputEcho;

/// The PROB data record (section 6.3), the record after the PROB flag.
struct ProbRecord {
  RawRecord raw;
  int nodes = 0;     ///< NN, word 1: number of nodes in the model (> 0)
  int elements = 0;  ///< NE, word 2: number of line elements (>= 0)
  /// IDIR, word 3: gravity direction code, 0 (no gravity) or +-1, +-2, +-3 for X, Y, Z; the
  /// sign is the direction gravity acts in (IDIR = -2: gravity acts in -Y, +Y is up).
  int gravity_direction = 0;
  /// JDYN, word 4: true (JDYN >= 0) when mass and acceleration storage is allocated; false
  /// for JDYN = -1 (DYN, MODE, FREQ not allowed).
  bool dynamics = true;
  InputEcho echo = InputEcho::kEcho;  ///< IPRO, word 5
  /// INDRAG, word 6: false (0) forces the built-in drag coefficients of appendix C for every
  /// component; true (nonzero) lets user drag models be called where components ask for them.
  bool user_drag = false;
  int user_drag_flag = 0;  ///< INDRAG as written (passed to DRAG expressions as INDRAG)
  /// GRAV, word 7: gravitational acceleration (L T^-2). Defaults to 32.17 (ft/s^2) when
  /// IDIR != 0 and GRAV is not given (or zero); stays 0 when IDIR = 0 and not given.
  double gravity = 0.0;
  /// NSFILE, word 8: 0 no ship load data; > 0 ship load data for NSFILE ships given as the
  /// fixed-format block of this run; < 0 a ship load data file with |NSFILE| ships exists.
  int ship_file = 0;

  /// The gravity axis, 0 (X), 1 (Y) or 2 (Z); -1 when there is no gravity.
  int gravity_axis() const {
    return gravity_direction == 0
               ? -1
               : (gravity_direction > 0 ? gravity_direction : -gravity_direction) - 1;
  }
  /// +1 or -1: the sign of the direction gravity acts in along its axis (0 without gravity).
  int gravity_sign() const { return gravity_direction > 0 ? 1 : (gravity_direction < 0 ? -1 : 0); }
};

/// REST record word 1 (TYPE): what the restart continues (section 6.2).
enum class RestartType {
  kNew,   ///< NEW: the file holds the starting point of a new SAO; an SAO flag follows
  kDead,  ///< DEAD: continue the DEAD SAO on the file
  kLive,  ///< LIVE: continue the LIVE (or TSSS) SAO on the file
  kDyn,   ///< DYN: continue the DYN SAO on the file
};

/// The REST data record (section 6.2). For the "new value" words (6-14), zero or absent
/// means "keep the value on the restart file" (the manual's defaults are "the old values").
struct RestartRecord {
  RawRecord raw;
  RestartType type = RestartType::kNew;  ///< TYPE, word 1 (alpha: NEW, DEAD, LIVE, DYN)
  int tape = 0;           ///< NTAPE, word 2: file code number of the data file (1, 2, 3 or 4)
  int file_record = 0;    ///< NFILE, word 3: restart record to read; 0 = the last one written
  int save_flag = 0;      ///< IRST, word 4: restart file flag (as on the SAVE record, 7.1.12)
  bool check_id = false;  ///< IDCHK, word 5: 1 = compare the title with CHKWRD (word 15)
  // Words 6-14 are not used when TYPE is NEW (a warning is given when they are written).
  int print_steps = 0;            ///< NIPR, word 6: new number of steps between printing (0 = old)
  int debug = 0;                  ///< IBG, word 7: new debug output flag (0 = old)
  double time_step = 0.0;         ///< DTT, word 8: new step size (T) (0 = old)
  double max_time = 0.0;          ///< TMAX, word 9: new maximum time (T) (0 = old)
  double gamma = 0.0;             ///< GAMNEW, word 10: new integrator parameter (0 = old)
  double beta = 0.0;              ///< BETNEW, word 11: new integrator parameter (0 = old)
  double alpha = 0.0;             ///< ALPNEW, word 12: new integrator parameter (0 = old)
  double output_interval = 0.0;   ///< DTOUT, word 13: new output time interval (T) (0 = old)
  double restart_interval = 0.0;  ///< DTRSRT, word 14: new restart save interval (T) (0 = old)
  std::string check_word;         ///< CHKWRD, word 15: label check word (at most 10 characters)
};

// ---------------------------------------------------------------------------------------------
// Problem data sets. Every struct holds `raw` and `ordinal` (1-based within its data set:
// the "3" of "ELEM record 3").

/// BLOC: lumped/rigid body locations (section 6.4).
struct BlocRecord {
  RawRecord raw;
  int ordinal = 0;
  int body = 0;        ///< LBODN, word 1: body table number (BODY word 1)
  int first_node = 0;  ///< LBEG, word 2: first node of the body location(s)
  int last_node = 0;   ///< LEND, word 3: last node (default LBEG: one location, note 3)
  int increment = 1;   ///< LINC, word 4: node number increment (default 1)
  int limit_set = 0;   ///< LIMSET, word 5: limit set number at these nodes (0 = none)
};

/// BODY: lumped body table entry (section 6.5).
struct BodyRecord {
  RawRecord raw;
  int ordinal = 0;
  int number = 0;         ///< I, word 1: body table number
  int drag_code = 0;      ///< IDRB, word 2: 0 built-in drag (appendix C), else DRAGCO
  double buoyancy = 0.0;  ///< ADM, word 3: net buoyancy (F); negative is weight
  double diameter = 0.0;  ///< DBU, word 4: body diameter (L)
  double length = 0.0;    ///< BLEN, word 5: 0 sphere or lump, > 0 in-line cylinder (L)
  /// BAMC, word 6: added mass coefficient (default 0.5 for a sphere, 1.0 for a cylinder).
  double added_mass_coefficient = 0.5;
  double wind_drag = 0.0;          ///< BWND, word 7: wind drag C_D*A of a surface buoy (L^2)
  double current_drag = 0.0;       ///< BSCD, word 8: surface current drag C_D*A (L^2)
  double moment_of_inertia = 0.0;  ///< BMOM, word 9: mass moment of inertia (F L T^2)
  int medium = 1;                  ///< MEDMB, word 10: fluid in which ADM is defined (default 1)

  bool cylinder() const { return length > 0.0; }
};

using common::ElementKind;

using common::InitialState;

/// ELEM: line or cable element (section 6.6). Omitted element numbers between two records
/// are generated by the builder from the record before them, with node numbers incremented
/// by the KSKP of the record after them (note 1).
struct ElemRecord {
  RawRecord raw;
  int ordinal = 0;
  int number = 0;       ///< I, word 1: element number
  int first_node = 0;   ///< IT(1,I), word 2: node at the first end
  int second_node = 0;  ///< IT(2,I), word 3: node at the second end
  // Word 4 is not used (its position must be accounted for).
  int material = 0;                              ///< MAT, word 5: material number (MATE word 1)
  ElementKind kind = ElementKind::kTensionOnly;  ///< KOMP, word 6
  /// KSKP, word 7: node number increment for elements generated before this one (default 1;
  /// may be negative).
  int node_increment = 1;
  /// ISIGO, word 8: initial state flag. The manual gives it on the first element record
  /// only; it is parsed on every record, and `initial_state_given` says whether this record
  /// wrote it (the builder takes the first record's value and may warn about the others).
  InitialState initial_state = InitialState::kEquilibrium;
  bool initial_state_given = false;
  double tension = 0.0;  ///< SIG, word 9: initial tension (F) (not given when TENS is used)
  /// DSO, word 10: unstretched length (L); required for a catenary element. A negative
  /// integer -N means "from the N-th catenary of the LINE records" (note 4 of 6.6): then
  /// `catenary_line` is N and unstretched_length is 0.
  double unstretched_length = 0.0;
  int catenary_line = 0;
  int medium = 1;  ///< MEDIUM, word 11: fluid medium of the element (default 1)
};

/// FLOW: flow-field library entry (section 6.7): 12 words.
struct FlowRecord {
  RawRecord raw;
  int ordinal = 0;
  int number = 0;  ///< I, word 1: flow-field number
  /// IFLCOD, word 2: flow-field code, kept with its sign: 1 = uniform velocity field
  /// (parameters 1-3 are the X, Y, Z velocity components, L T^-1); negative = user function
  /// number |code|. 0 and undefined built-in codes are errors.
  int code = 0;
  std::array<double, 10> parameters{};  ///< FLPAR(1..10), words 3-12

  bool user_defined() const { return code < 0; }
};

using common::FluidProperties;

/// Seawater and air properties of FLUI codes 1 and 2, in ft-lb-s units (the manual's).
inline constexpr double kSeawaterViscosity = 1.30e-5;    ///< ft^2/s
inline constexpr double kSeawaterSpecificWeight = 64.0;  ///< lb/ft^3
inline constexpr double kAirViscosity = 1.68e-4;         ///< ft^2/s
inline constexpr double kAirSpecificWeight = 0.0765;     ///< lb/ft^3

/// FLUI: fluid medium (section 6.8); at most two records (appendix J, a program-logic limit).
/// Property codes 1 and 2 are resolved here: viscosity and specific_weight hold the ft-lb-s
/// values of the table (the deck must then be in ft-lb-s units; that is the manual's rule).
struct FluiRecord {
  RawRecord raw;
  int ordinal = 0;
  /// FDEPTH, word 1: coordinate of the fluid's surface along the gravity axis (L). Zero is a
  /// valid coordinate; `surface_given` is false when word 1 was not written (allowed for the
  /// highest fluid, note 2).
  double surface = 0.0;
  bool surface_given = false;
  FluidProperties properties = FluidProperties::kGiven;  ///< word 2
  double viscosity = 0.0;        ///< FVISC, word 3: kinematic viscosity (L^2 T^-1)
  double specific_weight = 0.0;  ///< FGAM, word 4: specific weight (F L^-3)
};

/// INVE: unit conversion factors for the component inventory (section 6.9).
struct InveRecord {
  RawRecord raw;
  int ordinal = 0;
  double force_factor = 1.0;          ///< FRCVY, word 1: weights and strengths (default 1.0)
  double buoy_length_factor = 1.0;    ///< FLNVY, word 2: buoy diameters and lengths (1.0)
  double line_diameter_factor = 1.0;  ///< FDIVY, word 3: line diameters (default 1.0)
  bool print_inventory = false;       ///< INVENT, word 4: 1 = print all inventory entries
};

using common::LimitKind;

/// LIMI: limit set definition (section 6.10).
struct LimiRecord {
  RawRecord raw;
  int ordinal = 0;
  int number = 0;  ///< LIMIT, word 1: limit set number
  /// CORDLM, word 2: vertical coordinate of the limit (L); zero is a valid coordinate.
  double coordinate = 0.0;
  double tolerance = 0.0;                ///< TOLIM, word 3: limit tolerance (L)
  double release_factor = 1.001;         ///< RELFAC, word 4: release factor in DYN (default 1.001)
  LimitKind kind = LimitKind::kSurface;  ///< JANCR, word 5
  /// Our extension (words 6 to 9, bottom limits only; doc/extensions.md): KBOT > 0 makes
  /// the limit an elastic, frictional seabed instead of the manual's rigid limit. A node below
  /// it by p is pushed up by N = max(0, KBOT·p + CBOT·dp/dt)·a, a the node's contact area (Σ
  /// over its elements of diameter·l0/2), and its sliding velocity u along the seabed is
  /// resisted by μ·KBOT·p·a·min(|u|/VFRIC, 1) (the saturated-damping friction of MoorDyn's
  /// seabed, on the spring's bearing force).
  double seabed_stiffness = 0.0;   ///< KBOT, word 6: F/L³ (pressure per penetration)
  double seabed_damping = 0.0;     ///< CBOT, word 7: F·T/L³
  double friction = 0.0;           ///< FRIC, word 8: friction coefficient μ
  double friction_velocity = 0.0;  ///< VFRIC, word 9: L/T, full friction above it
};

/// LINE NBC (section 6.11 word 5): constraint codes of the generated nodes.
enum class BoundaryCopy {
  kNone = 0,       ///< all constraint codes zero
  kFromStart = 1,  ///< copy from node NOLD
  kFromEnd = 2,    ///< copy from node I (the ending reference node)
};

/// LINE NCAT (section 6.11 word 7).
enum class LineShape {
  kStraight = 0,               ///< straight line, evenly spaced
  kCatenaryOnBottom = 1,       ///< catenary, sag laid flat at the limit (bottom)
  kCatenaryFree = 2,           ///< catenary with unconstrained sag
  kCatenaryNoBottomNodes = 3,  ///< as 1, but no nodes placed on the bottom
};

/// LINE: generates a line of nodes (section 6.11). Every record with NCAT != 0 defines the
/// next catenary (1, 2, ...), referred to by ELEM DSO = -N and TENS LCODE = N.
struct LineRecord {
  RawRecord raw;
  int ordinal = 0;
  int count = 0;       ///< NUMN, word 1: number of nodes to generate (0 allowed, note 4)
  int start_node = 0;  ///< NOLD, word 2: beginning reference node (lowest on a catenary)
  int end_node = 0;    ///< I, word 3: ending reference node (highest on a catenary)
  int increment = 1;   ///< KSKP, word 4: node numbering increment (default 1; may be < 0)
  BoundaryCopy copy = BoundaryCopy::kNone;  ///< NBC, word 5
  /// NFIRST, word 6: number of the first generated node; 0 = not given, which means
  /// NOLD + KSKP (resolved by the builder).
  int first_node = 0;
  LineShape shape = LineShape::kStraight;  ///< NCAT, word 7
  double catenary_weight = 0.0;            ///< GCATW, word 8: catenary weight per length (F L^-1)
  double catenary_tension = 0.0;           ///< GCATH, word 9: horizontal tension component (F)
  int catenary_limit_set = 0;  ///< LIMCAT, word 10: limit set for bottom nodes (0 = none)

  bool catenary() const { return shape != LineShape::kStraight; }
};

/// LLOC: limit locations (section 6.12).
struct LlocRecord {
  RawRecord raw;
  int ordinal = 0;
  int limit_set = 0;   ///< LIMSET, word 1: limit set number (LIMI word 1)
  int first_node = 0;  ///< LBEG, word 2
  int last_node = 0;   ///< LEND, word 3 (default LBEG)
  int increment = 1;   ///< LINC, word 4 (default 1)
};

/// MATE tension-strain law (section 6.13 word 8).
enum class MaterialLaw {
  kPowerLaw,  ///< IE = 0: T = a * strain^b
  kTable,     ///< IE = n (1..20): n (tension, strain) points
};

/// One point of a MATE tension-strain table.
struct TablePoint {
  double tension = 0.0;  ///< TT (F)
  double strain = 0.0;   ///< STR (engineering strain)
};

/// Maximum number of points in a MATE table (section 6.13 word 8; appendix J).
inline constexpr int kMaxTablePoints = 20;

/// MATE: material table entry (section 6.13). Word layout (doc/readings.md): words 9-10 are
/// a and b (IE = 0) or the first table point; words 11-12 the damping parameters CA1 and EA1;
/// a table continues in pairs at words 13-14, 15-16, ... Word count: 12 when IE is 0 or 1,
/// else 14 + 2*(IE-2).
struct MateRecord {
  RawRecord raw;
  int ordinal = 0;
  int number = 0;         ///< I, word 1: material number
  int drag_code = 0;      ///< IDRG, word 2: 0 built-in drag (appendix C), else DRAGCO
  double diameter = 0.0;  ///< DIAM, word 3: line diameter for fluid loads (L)
  double weight = 0.0;    ///< G3, word 4: weight per unit length (F L^-1); negative buoyant
  int medium = 1;         ///< MED, word 5: reference medium of G3 (default fluid 1)
  double added_mass_coefficient = 1.0;  ///< CAMC, word 6 (default 1.0)
  double ultimate_tension = 0.0;        ///< TENULT, word 7 (F); used by FREQ only
  int table_size = 0;                   ///< IE, word 8: 0 power law, n = table points (1..20)
  MaterialLaw law = MaterialLaw::kPowerLaw;
  double power_a = 0.0;  ///< TT(1), word 9 when IE = 0: a (F)
  /// STR(1), word 10 when IE = 0: b. Not given (or 0) reads as 1 (linear, a = EA): the
  /// manual gives no default and b = 0 would be a constant tension.
  double power_b = 1.0;
  double damping_ca = 0.0;  ///< TTD = CA1, word 11: Kelvin dashpot coefficient (F T)
  double damping_ea = 0.0;  ///< TTK = EA1, word 12: NOAA-Reid additional stiffness (F)
  /// IE = n: the n points, words 9-10, 13-14, 15-16, ... (tension order, note 2).
  std::vector<TablePoint> table;
};

/// The meaning of one NODE constraint code (section 6.14 note 2).
enum class ConstraintKind {
  kFree,            ///< 0: no constraint
  kFixed,           ///< 1: fixed, may be released by a limit condition
  kPayout,          ///< 2: reserved for payout, free when activated
  kFixedPermanent,  ///< 3: fixed, cannot be freed by a limit condition
  kSlave,           ///< N > 3: slaved to node N
};

/// Kind of a raw NODFIX code (code must be >= 0; NodeRecord parsing rejects negatives).
ConstraintKind ConstraintKindOf(int code);

/// NODE: node point definition (section 6.14).
struct NodeRecord {
  RawRecord raw;
  int ordinal = 0;
  int number = 0;  ///< I, word 1: node number
  /// KSKP, word 2: 0 = a single node; > 0 = this node ends a straight line of generated nodes
  /// from the previous NODE record, numbers incremented by KSKP (note 5). Negative: error.
  int generation_increment = 0;
  /// XO(3I-2..3I), words 3-5: coordinates (L; angles of angle nodes in radians, or degrees
  /// when `degrees`; the builder converts).
  std::array<double, 3> position{};
  /// NODFIX(3I-2..3I), words 6-8: raw constraint codes per component (0 free, 1 fixed,
  /// 2 payout-reserved, 3 fixed with no release, N > 3 slaved to node N).
  std::array<int, 3> constraints{};
  bool degrees = false;  ///< DFLAG, word 9: "DEGREE" = angle coordinates in degrees

  ConstraintKind constraint_kind(int component) const {
    return ConstraintKindOf(constraints[component]);
  }
  /// The master node of a slaved component, or 0 when that component is not slaved.
  int master_node(int component) const {
    return constraints[component] > 3 ? constraints[component] : 0;
  }
  bool slave() const { return master_node(0) != 0 || master_node(1) != 0 || master_node(2) != 0; }
};

/// SHIP: ship data (section 6.15): 23 words.
struct ShipRecord {
  RawRecord raw;
  int ordinal = 0;
  int node = 0;  ///< ISHIP, word 1: node where the ship is located
  /// LSHP, word 2: -1 search the load file for an equivalent ship, 0 analytical load
  /// functions, n > 0 the n-th ship of the load file. Less than -1 is an error.
  int load_source = 0;
  double propeller_coefficient = 1.0;  ///< CPROP, word 3 (default 1.00)
  /// CR, word 4: longitudinal resistance coefficient (analytical functions only); 0 = the
  /// program computes one (note 5).
  double resistance_coefficient = 0.0;
  double wetted_surface_coefficient = 2.70;  ///< CS, word 5 (default 2.70)
  double midship_coefficient = 0.98;         ///< CMS, word 6 (default 0.98)
  double length = 0.0;                       ///< SLT, word 7: total length (L)
  double end_wind_area = 0.0;                ///< SAE, word 8: end projected wind area (L^2)
  double side_wind_area = 0.0;               ///< SAS, word 9: side projected wind area (L^2)
  double waterline_length = 0.0;             ///< SLWL, word 10 (L)
  double beam = 0.0;                         ///< SBEAM, word 11: beam at midships (L)
  double draft = 0.0;                        ///< SDRFT, word 12: draft at midships (L)
  double displacement = 0.0;                 ///< SDSP, word 13: volume displacement (L^3)
  double propeller_area = 0.0;               ///< APROP, word 14: propeller projected area (L^2)
  double wind_force_factor = 1.0;            ///< FSFRW, word 15 (default 1.0)
  double current_force_factor = 1.0;         ///< FSFRC, word 16 (default 1.0)
  double length_factor = 1.0;                ///< FSLEN, word 17 (default 1.0)
  double velocity_factor = 1.0;              ///< FSVEL, word 18 (default 1.0)
  /// SHIPK(1..4,1), words 19-22: heave, roll, pitch restoring coefficients (default 1e22)
  /// and heave/pitch coupling (default 0).
  std::array<double, 4> restoring{1e22, 1e22, 1e22, 0.0};
  /// WDEPTH, word 23: water depth at the ship (L). `water_depth_given` is true when word 23
  /// was written (nonzero). Otherwise the default 10 * draft is resolved here from word 12
  /// (0 when the draft is not given either: then the builder takes 10 * the load file's
  /// draft TSD, note 2).
  double water_depth = 0.0;
  bool water_depth_given = false;
  /// Word 24 (our extension, doc/extensions.md): L̄90 of appendix G-12, the beam-flow centre
  /// of pressure forward of midships over L (the manual interpolates it from tables it does
  /// not reproduce).
  double beam_flow_centre = 0.0;
  bool beam_flow_centre_given = false;
  /// Word 25 (our extension): f_h of appendix F-10 to F-12, the depth correction of the
  /// current loads from a load table (DM-26's Graph 124 is not reproduced).
  double depth_factor = 1.0;
  bool depth_factor_given = false;
  /// Words 26-28 (our extension): the moments of inertia about the ship's local axes 1, 2, 3
  /// (roll, pitch, yaw; F L T²) for MODE; 0 when not given.
  std::array<double, 3> inertia{0.0, 0.0, 0.0};
};

/// STRU: strum string (section 6.16): ISTRNG then the element list, at most 31 words.
/// (The 20-element limit of appendix J is a FORTRAN dimension, not kept; the record's own
/// 30 element words are.)
struct StruRecord {
  RawRecord raw;
  int ordinal = 0;
  int count = 0;              ///< ISTRNG, word 1: number of elements in the string
  std::vector<int> elements;  ///< KSTRNG(1..n), words 2..n+1, in sequence along the string
};

/// Maximum number of elements in a STRU record (31 words).
inline constexpr int kMaxStrumElements = 30;

/// TENS: initial tensions (section 6.17).
struct TensRecord {
  RawRecord raw;
  int ordinal = 0;
  int first_element = 0;  ///< LBEG, word 1
  int last_element = 0;   ///< LEND, word 2 (default LBEG)
  int increment = 1;      ///< LINC, word 3 (default 1)
  /// LCODE, word 4: 0 = assign `tension`; N > 0 = tension from the N-th catenary of the LINE
  /// records at each element's midpoint. Negative is an error.
  int catenary_line = 0;
  double tension = 0.0;  ///< SIG, word 5 (F), used when LCODE = 0

  bool from_catenary() const { return catenary_line > 0; }
};

/// TFUN code 4 (random file input): at most 5 tapes (NOTAPES, TPARM 1).
inline constexpr int kMaxTapes = 5;
/// TFUN code 4: the word holding the tape file's name (TPARM 13, after SHIPVEL(5)).
inline constexpr int kTapeFileWord = 15;

/// TFUN: time-function library entry (section 6.18): 22 words.
///
/// Code 4 (random file input) reads words 3-14 under the manual's names: NOTAPES (an integer
/// 1-5), TTZERO, SCAFACT(1..5), SHIPVEL(1..5), which must be 0 (a nonzero SHIPVEL(k) for
/// k <= NOTAPES is an error; see physics/time_function.h). Word 15 (FILE) is ours: the tape
/// file's name as a string, e.g. `TFUN; 3, 4, 2, 100., 1., .5, W15 'heave.tape'`. Words 16-22
/// are errors with code 4. A zero SCAFACT(k) for k <= NOTAPES (the tape adds nothing) and a
/// nonzero SCAFACT or SHIPVEL beyond NOTAPES (ignored) are warnings.
struct TfunRecord {
  RawRecord raw;
  int ordinal = 0;
  int number = 0;  ///< I, word 1: time-function number
  /// ITFCOD, word 2, kept with its sign: 1 ramp (T1 F1 T2 F2), 2 sine A sin(w(T-Ts)) + B
  /// (A To Ts B TR TE: ramped when TR > 0, decayed when TE > 0), 3 tabular (F0, T1, F1, ...,
  /// T9, F9, FB), 4 random-file input; negative = user function |code|. 0 and codes > 4 are
  /// errors.
  int code = 0;
  std::array<double, 20> parameters{};  ///< TPARM(1..20), words 3-22 (code 4: 1-12)
  /// Code 4: word 15, the tape file's name as written (relative to the deck's directory);
  /// empty otherwise or when the record has errors.
  std::string tape_file;

  bool user_defined() const { return code < 0; }
};

using common::RecordRef;

/// A PROB data set: the PROB record and every problem data record after it.
struct ProblemDefinition {
  SourcePos pos;  ///< of the PROB flag record
  ProbRecord prob;
  std::vector<BlocRecord> bloc;
  std::vector<BodyRecord> body;
  std::vector<ElemRecord> elem;
  std::vector<FlowRecord> flow;
  std::vector<FluiRecord> flui;
  std::vector<InveRecord> inve;
  std::vector<LimiRecord> limi;
  std::vector<LineRecord> line;
  std::vector<LlocRecord> lloc;
  std::vector<MateRecord> mate;
  std::vector<NodeRecord> node;
  std::vector<ShipRecord> ship;
  std::vector<StruRecord> stru;
  std::vector<TensRecord> tens;
  std::vector<TfunRecord> tfun;
  /// Every data record in input order (NODE, LINE and TENS order matters to the builder).
  std::vector<RecordRef> order;
  /// The user-model data sets DRAG, TFNU and CURU (our extension replacing the subroutines
  /// DRAGCO, TFNUSR and CURUSR; user_records.h), all kinds in input order.
  std::vector<UserModelRecord> user_models;
};

/// Parses the PROB data record. Errors (NN < 1, NE < 0, IDIR outside -3..3, JDYN < -1, IPRO
/// outside -1..1, words beyond 8, non-numbers) go to `diags`; fields keep their defaults.
ProbRecord ParseProbRecord(RawRecord&& rec, Diagnostics* diags);

/// Parses the REST data record (15 words). A missing or unknown TYPE is an error (TYPE
/// stays NEW).
RestartRecord ParseRestartRecord(RawRecord&& rec, Diagnostics* diags);

/// Parses data record number `ordinal` (1-based within its data set, for "ELEM record 3") of
/// `set`, appends it to the matching vector of `def` and to `def->order`. Errors go to
/// `diags`; the record is appended anyway, except a third FLUI record (an error).
void ParseProblemRecord(DataSet set, RawRecord&& rec, int ordinal, ProblemDefinition* def,
                        Diagnostics* diags);

}  // namespace seadyn::deck
