#pragma once
/// \file
/// Typed records of the subanalysis option (SAO) data sets (User's Manual section 7) and their
/// parser.
///
/// An SAO starts at its flag record (DEAD, LIVE, TSSS, DYN, FREQ, MODE, CHEK; END and NEW end
/// the sequence) and holds every record up to the next flag. In SAO data every option record
/// has its keyword as word 1 ("OPTION") and its data from word 2; word numbers in messages
/// follow the manual's tables (word 2 = the second word of the record).
///
/// Each typed record keeps the raw record it was parsed from (`raw`, moved in), so that later
/// stages can report about one of its words:
///   WordError(diags, rec.raw, "DYN subanalysis, MOVE record 2", 2, "INOD", "node 12 is not
///   defined");
///
/// Messages name the SAO and the record as "<SAO> subanalysis, <KEY> record <n>", n counting
/// that keyword's records within the SAO (1-based, records kept by KEEP not counted), e.g.
///   `DEAD subanalysis, SOLU record 1, word 2 (SOPTN): unknown solution method 'MNX' (expected
///   MNR, SLI, RFB, VRS or VRR)`.
/// The lines following RAND and REGU are "<SAO> subanalysis, RAND record <n> line <m>".
///
/// Field names are readable snake_case; the manual's Fortran name, word number and units
/// (F force, L length, T time, in the deck's own units) are in each field's comment. Word
/// access follows record_reader.h: a word that is absent or zero takes its default; where an
/// explicit zero means something other than the default the field comment says so.
///
/// The parser never throws: every problem is reported into `diags` and the field keeps its
/// default. A record with a word error is still kept; a record that is not allowed in the SAO
/// (or has an unknown keyword) is reported and dropped.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "seadyn/common/codes.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/tokenizer.h"

namespace seadyn::deck {

using common::SaoType;

/// The SAO flag records: the seven subanalysis types plus END and NEW (section 7.0, 7.5).
enum class SaoFlag { kDead, kLive, kTsss, kDyn, kFreq, kMode, kChek, kEnd, kNew };

/// The flag `word` names (first-four-character match; DYN, END and NEW exactly), or nullopt.
std::optional<SaoFlag> MatchSaoFlag(std::string_view word);

/// The subanalysis type a flag starts, or nullopt for END and NEW.
std::optional<SaoType> ToSaoType(SaoFlag flag);

using common::Keyword;  // "DEAD", ... for a SaoType; "MNR", ... for a SolutionMethod
/// As Keyword(SaoType), plus "END" and "NEW".
std::string_view Keyword(SaoFlag flag);

using common::IsTimeDomain;

// ---------------------------------------------------------------------------------------------
// Codes

using common::DefaultMethod;
using common::SolutionMethod;

using common::FixCode;

using common::MotionCode;

using common::Ramp;
/// The ramp of a (validated) static variation code: -1, 0 or +1.
Ramp RampOf(int code);

/// A node component, FIX/FREE list entry CODE = NODE*10 + I (I = 1, 2, 3 for X, Y, Z).
struct NodeComponent {
  int node = 0;       ///< NODE (deck node number)
  int direction = 1;  ///< I: 1 X, 2 Y, 3 Z
  int code() const { return node * 10 + direction; }
};

// ---------------------------------------------------------------------------------------------
// DEAD, LIVE, TSSS, DYN records (section 7.1); FIX, FREE, MOVE also in MODE; OUTP, SAVE, SOLU,
// STEP also in FREQ.

/// CURR (7.1.1): flow-field specification.
struct CurrRecord {
  RawRecord raw;
  int flow_field = 0;          ///< |NFLUID|, word 2: FLOW library flow-field number (0 = none)
  bool evaluate_once = false;  ///< NFLUID < 0: evaluate the flow field once per SAO (note 2)
  double scale = 1.0;          ///< CURMUL, word 3: multiplier of the flow velocity
  /// NFLVRY, word 4: LIVE: +1 increase incrementally, 0 hold at full amplitude, -1 decrease
  /// (RampOf); DYN, TSSS: 0 constant (or CURUSR's time variation), n > 0 TFUN n.
  int variation = 0;
};

/// FIX (7.1.2) or FREE (7.1.3): places `code` in the constraint array (NODFIX) of every listed
/// component. FREE records are FixRecords with code kFree. Sao::fixity keeps FIX and FREE
/// records together in deck order (a later record overrides an earlier one).
struct FixRecord {
  RawRecord raw;
  FixCode code = FixCode::kFixed;  ///< ICODE, FIX word 2 (default 1); kFree for FREE
  /// FIX words 3..., FREE words 2...: CODE = NODE*10+I. No length limit (the manual's 98 and
  /// 99 are FORTRAN array limits).
  std::vector<NodeComponent> components;
};
using FreeRecord = FixRecord;

/// IMPA (7.1.4): impacting body. IOPT word 7.
enum class ImpactWeight {
  kFloating = 0,  ///< floating body: no weight added, only inertia (iceberg, snagged vessel)
  kNewBody = 1,   ///< a new lumped body is added to the system
};
struct ImpaRecord {
  RawRecord raw;
  int node = 0;                                   ///< IMPNOB, word 2: node where impact occurs
  int body = 0;                                   ///< IMPBOB, word 3: BODY table number
  std::array<double, 3> velocity{0, 0, 0};        ///< VIB(1..3), words 4-6: body velocity (L T^-1)
  ImpactWeight weight = ImpactWeight::kFloating;  ///< IOPT, word 7
};

/// INIT (7.1.5): initial nodal velocities.
struct InitRecord {
  RawRecord raw;
  std::array<double, 3> velocity{0, 0, 0};  ///< VI(1..3), words 2-4 (L T^-1)
  /// Word 5 (NBEG) zero or not given: the velocity applies to every node; the last such INIT
  /// record is the one used (note 1).
  bool all_nodes = true;
  int first = 0;      ///< NBEG, word 5
  int last = 0;       ///< NEND, word 6 (default NBEG)
  int increment = 1;  ///< NINC, word 7 (default 1)
};

/// LOAD (7.1.7): point loads (moments on rigid-body angle nodes).
struct LoadRecord {
  RawRecord raw;
  int load_set = 1;                      ///< LSET, word 2: 1, 2 or 3 (default 1)
  std::array<double, 3> force{0, 0, 0};  ///< FP(LSET, 1..3), words 3-5 (F, or FL for moments)
  int first = 0;                         ///< NBEG, word 6 (required)
  int last = 0;                          ///< NEND, word 7 (default NBEG)
  int increment = 1;                     ///< NINC, word 8 (default 1)
};

/// LVAR (7.1.8): load variation codes.
struct LvarRecord {
  RawRecord raw;
  /// ILF(1..3), words 2-4: DEAD, LIVE: +1 apply, 0 steady, -1 remove (RampOf); DYN, TSSS:
  /// 0 steady, n > 0 TFUN n.
  std::array<int, 3> load_set{0, 0, 0};
  /// JDLI, word 5: gravity load variation code for LIVE (-1, 0, +1; LIVE assumes 0, DEAD
  /// always +1). Only LIVE uses it.
  int gravity = 0;
};

/// One component of a MOVE record.
struct MoveComponent {
  MotionCode motion = MotionCode::kNone;  ///< MC(i)
  /// MVC(i): DEAD, LIVE, MODE: 1 increment the motion factor from 0 to 1, 0 hold at 1;
  /// DYN, TSSS: 0 hold at 1, n > 0 TFUN n.
  int variation = 0;
  double amplitude = 0.0;  ///< AMP(i) (L, L T^-1 or L T^-2; angular on rigid-body angle nodes)
};
/// MOVE (7.1.9): node motion. Words 3-5 X, 6-8 Y, 9-11 Z (MC, MVC, AMP each).
struct MoveRecord {
  RawRecord raw;
  int node = 0;  ///< INOD, word 2 (required)
  std::array<MoveComponent, 3> components;
};

/// OUTP (7.1.10): output requests.
struct OutpRecord {
  RawRecord raw;
  int print_steps = 0;       ///< NIPR, word 2: solution steps between prints (0 = not given)
  double interval = 0.0;     ///< DTOUT, word 3: output interval (T; degrees for LIVE heading
                             ///< changes); 0 = not given. DYN/TSSS: has precedence over NIPR
  int debug = 0;             ///< IBG, word 4: debug output parameters (appendix I)
  bool list_fixity = false;  ///< IFXOUT, word 5: nonzero = list the fixity codes
};

/// PAYO (7.1.11): payout / reel-in.
struct PayoRecord {
  RawRecord raw;
  int node = 0;                 ///< JOP, word 2: payout node (required)
  int element = 0;              ///< JPELT, word 3: payout element (required)
  double rate = 0.0;            ///< PAYV, word 4: L T^-1, + payout, - reel-in
  double mitosis_length = 0.0;  ///< AMAXL, word 5 (L); 0 = no mitosis check
  int grow = 0;                 ///< NGROW, word 6: elements available for growth
  int shrink = 0;               ///< NSHRINK, word 7: elements available for reel-in
  int element_increment = 1;    ///< NELPOI, word 8 (default 1)
  int time_function = 0;        ///< NPOVRY, word 9: 0 constant rate, n > 0 TFUN n
};

using common::SaveMode;
/// SAVE (7.1.12): restart file save intervals.
struct SaveRecord {
  RawRecord raw;
  SaveMode mode = SaveMode::kNone;     ///< sign of IRST, word 2
  int every = 0;                       ///< |IRST|: save every n-th output record
  double interval = 0.0;               ///< DTRSRT, word 3: save time interval (T), DYN/TSSS
  bool suppress_extra_output = false;  ///< NIXPRN, word 4: nonzero = no extra output record
};

/// SBUO (7.1.13): vertical motion of a body held at the surface limit.
struct SbuoRecord {
  RawRecord raw;
  int node = 0;                                   ///< NODSUR, word 2 (required)
  MotionCode motion = MotionCode::kDisplacement;  ///< NMOTN, word 3: 1, 2 or 3 (required)
  int time_function = 0;                          ///< IBS, word 4: TFUN number
  double amplitude = 0.0;                         ///< SBAMP, word 5
};

/// SOLU (7.1.14): solution option characteristics.
struct SoluRecord {
  RawRecord raw;
  /// SOPTN, word 2, as written; nullopt = the SAO's default (Sao::method holds the result).
  std::optional<SolutionMethod> method;
  /// DMU, word 3: numerical damping factor; nullopt when not given (an explicit 0 stays 0).
  /// The solver picks the default: none for MNR (table 8-1 sets `SOLU,,.001` to damp it);
  /// section 9 gives 0.001 as the VRR default.
  std::optional<double> dmu;
  double rerr = 0.001;  ///< RERR, word 4: residual norm bound; the sign selects the norm
  double derr = 0.001;  ///< DERR, word 5: displacement norm bound; the sign selects the norm
  /// DALPHA, word 6: DYN mass-proportional damping (default 0); VR alpha integration parameter
  /// (default 1.0); MNR ship angle damping (default 0). nullopt = not given (the solver takes the
  /// default).
  std::optional<double> dalpha;
  /// DBETA, word 7: DYN stiffness-proportional damping (default 0); VR initial pseudo-time step
  /// (default 1.0); MNR buoy angle damping (default 0). nullopt = not given (the solver takes the
  /// default).
  std::optional<double> dbeta;
  double search_factor = 0.0;  ///< SRCHFC, word 8: MNR 1D search; 0 none, < 0 no checks
  double parmt = 0.5;          ///< PARMT, word 9: MNR extrapolation parameter (default 0.5)
  /// CEPS, word 10: strum update parameter (default 0.0001). An explicit 0 means no drag
  /// amplification in this SAO; < 0 once per SAO; > 0 on relative velocity change > CEPS.
  double ceps = 0.0001;
  int nup = 0;       ///< NUP, word 11: update option flag
  int jmpdt = 2;     ///< JMPDT, word 12: step-size control number (default 2)
  int lmiter = 200;  ///< LMITER, word 13: iteration limit (default 200)
  int konvrt = 3;    ///< KONVRT, word 14: trials before divergence abort (default 3)
  /// NRUP, word 15 (default 205), decoded: units and tens digits = steps before a new K_T,
  /// hundreds and above = alternating-sign trials on a step before a new K_T.
  int kt_update_steps = 5;
  int kt_alternating_trials = 2;
};

/// STEP (7.1.15): load incrementing of static solutions.
struct StepRecord {
  RawRecord raw;
  int steps = 1;                   ///< JSTEPR, word 2 (default 1)
  int startup_substeps = 0;        ///< NSTUP, word 3: n > 1 divides the first step into n
  double heading_increment = 0.0;  ///< HEDINC, word 4: surface load heading increment (deg)
  double heading_total = 0.0;      ///< HEDEND, word 5: total heading change (deg)
};

/// SURF (7.1.16) and WIND (7.1.18): surface current or wind.
struct SurfaceLoadRecord {
  RawRecord raw;
  double speed = 0.0;           ///< CURNT / WIND, word 2 (L T^-1)
  double heading = 0.0;         ///< CAD / WAD, word 3: initial heading (deg)
  int magnitude_variation = 0;  ///< KODEC(1) / KODEW(1), word 4: fixed heading, -1, 0, +1
  int heading_variation = 0;    ///< KODEC(2) / KODEW(2), word 5: variable heading, 0 or +1
};
using SurfRecord = SurfaceLoadRecord;
using WindRecord = SurfaceLoadRecord;

/// TIME words 2 (DT) and 5 (DTU): a step or a scaled internal estimate (7.1.17 note 1).
struct TimeStepSpec {
  bool estimate = true;  ///< true: estimated internally and multiplied by `value`
  double value = 1.0;    ///< the step (T) when !estimate, else the estimate's multiplier
};
/// TIME (7.1.17): time step data.
struct TimeRecord {
  RawRecord raw;
  /// DT, word 2: > 0 the step; <= 0 or not given: estimated; -A: estimate times A.
  TimeStepSpec dt;
  double tmax = 0.0;  ///< TMAX, word 3: final time (T) (required, > T)
  double t0 = 0.0;    ///< T, word 4: initial time (default 0)
  /// DTU, word 5: update time; nullopt = DT (default); -B: B times the DT estimate.
  std::optional<TimeStepSpec> dtu;
  double alpha = 0.0;        ///< ALPNEW, word 6: Newmark alpha (default 0)
  double beta = 1.0 / 12.0;  ///< BETNEW, word 7: Newmark beta (default 1/12)
  double gamma = 0.5;        ///< GAMNEW, word 8: Newmark gamma (default 1/2)
};

// ---------------------------------------------------------------------------------------------
// MODE (section 7.2)

using common::ModeOrder;
/// MSOL (7.2.1): mode solution format.
struct MsolRecord {
  RawRecord raw;
  ModeOrder order = ModeOrder::kIncreasingFrequency;  ///< MODEI1, word 2
  int print_count = 0;      ///< |MODEI2|, word 3: mode shapes printed, 0 = all
  bool write_file = false;  ///< MODEI2 < 0: also write them on logical unit 20
};

// ---------------------------------------------------------------------------------------------
// FREQ (section 7.3)

/// FSOL word 2 (IDRITR).
enum class DriftIteration {
  kNone,          ///< 0: no drift force iterations
  kIterate,       ///< 1 (2: surge only): iterate to convergence
  kSingleUpdate,  ///< -1 (-2: surge only): one drift force update, no repeat of the solution
};
/// FSOL word 3 (IFRQUP).
enum class DriftStart { kOriginalReference = 0, kLastConfiguration = 1 };
/// FSOL word 5 (ICONMS).
enum class MassFormat { kLumped = 0, kConsistent = 1 };
/// FSOL (7.3.1): frequency domain options.
struct FsolRecord {
  RawRecord raw;
  DriftIteration drift = DriftIteration::kNone;  ///< IDRITR, word 2 (-2..2)
  bool surge_only = false;                       ///< |IDRITR| = 2: use only the surge drift force
  DriftStart drift_start = DriftStart::kOriginalReference;  ///< IFRQUP, word 3
  bool save_check_file = false;  ///< ICMCHF, word 4: nonzero = save response file 04 for CHEK
  MassFormat mass = MassFormat::kLumped;  ///< ICONMS, word 5
  int roll_iterations = 0;  ///< IROLIT, word 6: at most n roll damping iterations (0 none)
  double alpha = 0.0;       ///< ALPHA, word 7: mass-proportional damping
  double beta = 0.0;        ///< BETA, word 8: stiffness-proportional damping
};

/// SPEC (7.3.2): wave spectrum S(w) = A / w^5 exp(-B / w^4).
struct SpecRecord {
  RawRecord raw;
  double a = 0.0;                 ///< SPECA, word 2 (L^2 T^-4)
  double b = 0.0;                 ///< SPECB, word 3 (T^-4)
  double domega = 0.0;            ///< DOMG, word 4: frequency increment (T^-1), > 0
  double omega_min = 0.0;         ///< OMGMN, word 5 (T^-1), > 0
  double omega_max = 0.0;         ///< OMGMX, word 6 (T^-1), > OMGMN
  double min_amplitude = 0.0001;  ///< AMPMN, word 7: cut-off wave amplitude (L)
};

/// EXTE word 5 (NFILEF).
enum class ShipFileFormat { kNcel = 0, kNsrdc = 1 };
/// EXTE (7.3.3): ship motion file conversion factors.
struct ExteRecord {
  RawRecord raw;
  double force_factor = 1.0;                      ///< FRCFAC, word 2 (default 1)
  double length_factor = 1.0;                     ///< FACLEN, word 3 (default 1)
  double time_factor = 1.0;                       ///< TIMFAC, word 4 (default 1)
  ShipFileFormat format = ShipFileFormat::kNcel;  ///< NFILEF, word 5 (default 0)
};

/// RESU (7.3.4): optional output.
struct ResuRecord {
  RawRecord raw;
  bool unrestrained_motions = false;  ///< IUNRES, word 2
  int debug = 0;                      ///< IBGF, word 3 (appendix I)
};

/// A RAND line's VTYPE (word 1), section 7.3.6.
enum class RandomKind { kNode, kShip, kTens };
/// One line of a RAND string.
struct RandomRequest {
  RawRecord raw;
  RandomKind kind = RandomKind::kNode;  ///< VTYPE, word 1
  int id = 0;                           ///< NUMC, word 2: node (NODE) or element (TENS); 0 for SHIP
  int direction = 0;                    ///< NDRT, word 3: 1 X, 2 Y, 3 Z (NODE only)
  double sf_static = 0.0;               ///< SFSTAT, word 4: static load factor (TENS only)
  double sf3 = 0.0;                     ///< SF3, word 5: 1/3 load factor (TENS only)
  double sf10 = 0.0;                    ///< SF10, word 6: 1/10 load factor (TENS only)
  double sf100 = 0.0;                   ///< SF100, word 7: 1/100 load factor (TENS only)
};
/// A RAND record and the lines that followed it.
struct RandRecord {
  RawRecord raw;
  std::vector<RandomRequest> requests;
};

/// One line of a REGU string (7.3.7).
struct RegularRequest {
  RawRecord raw;
  int node = 0;             ///< NODE, word 1
  bool ship_local = false;  ///< LOCAL, word 2: 1 = output in the ship's local system
  double omega = 0.0;       ///< WRFQ, word 3: circular frequency (T^-1), > 0
  double amplitude = 1.0;   ///< WAMP, word 4: wave amplitude (L) (default 1)
  bool position = false;    ///< IICODE, word 5: 0 displacements, 1 positions
  int divisions = 30;       ///< NUM, word 6: divisions per cycle (default 30)
};
/// A REGU record and the lines that followed it.
struct ReguRecord {
  RawRecord raw;
  std::vector<RegularRequest> requests;
};

/// A HEAD record (7.3.5) and its RAND and REGU record sets.
struct Heading {
  RawRecord raw;
  double heading = 0.0;  ///< GHED, word 2: wave heading, global system (deg)
  std::vector<RandRecord> random;
  std::vector<ReguRecord> regular;
};

// ---------------------------------------------------------------------------------------------
// CHEK (section 7.4)

/// CONF (7.4.1).
struct ConfRecord {
  RawRecord raw;
  int heading_set = 1;  ///< word 2: wave heading set number of the previous FREQ (default 1)
};

using common::AnchorType;
using common::BottomType;
using common::BuoyType;
using common::CheckKind;
using common::LineType;
/// An ANCH, BUOY or LINE request (7.4.2).
struct CheckRequest {
  RawRecord raw;
  CheckKind kind = CheckKind::kAnchor;  ///< CTYPE, word 1
  int id = 0;  ///< NELD, word 2: node (ANCH, BUOY) or element (LINE), required
  /// ICODE, word 3 (|ICODE| for anchors): the alternative matching `kind`.
  std::variant<AnchorType, BuoyType, LineType> component = AnchorType::kNavyStockless;
  bool vertical_load = false;        ///< ICODE < 0 with ANCH: use the vertical load in the check
  std::optional<BottomType> bottom;  ///< JCODE, word 4 (anchors)
  std::optional<double> capacity;    ///< CAPY, word 5; nullopt = use the inventory with SAFAC
  double component_id = 0.0;         ///< CMPID, word 6: inventory identifier (inventory units)
  double safety_factor = 1.0;        ///< SAFAC, word 7 (default 1)
};

/// BFAC (this version's extension, not in the manual; doc/extensions.md): the
/// anchor bottom factor of one bottom code for the inventory anchors of this CHEK subanalysis,
///   BFAC, JCODE, FACTOR, ICODE
/// word 2 JCODE the bottom factor code 1-5 (required), word 3 FACTOR the multiplier of the
/// inventory's firm-sand holding power (required, >= 0; 0 is a bottom that holds nothing),
/// word 4 ICODE the anchor type 1-3 (0 or blank: all three inventory types). BFAC records come
/// before the ANCH, BUOY and LINE requests; a record for one anchor type takes precedence over
/// one for all types, and a repeated (JCODE, ICODE) pair replaces the earlier one (warning).
struct BottomFactorRecord {
  RawRecord raw;
  BottomType bottom = BottomType::kCompactedSand;  ///< JCODE, word 2
  double factor = 1.0;                             ///< FACTOR, word 3
  std::optional<AnchorType> anchor;                ///< ICODE, word 4; nullopt: types 1 to 3
  int ordinal = 0;                                 ///< the record's number ("BFAC record n")
};

// ---------------------------------------------------------------------------------------------

/// One subanalysis: its flag and typed option records. Single-valued records are optional:
/// the last one given wins (SEADYN overwrote its variables; a second one in the same SAO gets
/// a warning). Repeatable records are vectors in deck order.
struct Sao {
  SaoType type = SaoType::kDead;
  SourcePos pos;      ///< the flag record
  bool keep = false;  ///< KEEP given: the records of the preceding SAO were copied in first
  /// The solution method: SOLU's SOPTN, or DefaultMethod(type). Meaningful for DEAD, LIVE,
  /// TSSS, DYN and FREQ.
  SolutionMethod method = SolutionMethod::kMnr;

  // DEAD, LIVE, TSSS, DYN (section 7.1); MODE: fixity, move; FREQ: outp, save, solu, step.
  std::optional<CurrRecord> curr;
  std::vector<FixRecord> fixity;  ///< FIX and FREE records in deck order
  std::vector<ImpaRecord> impa;
  std::vector<InitRecord> init;
  std::vector<LoadRecord> load;
  std::optional<LvarRecord> lvar;
  std::vector<MoveRecord> move;
  std::optional<OutpRecord> outp;
  std::vector<PayoRecord> payo;
  std::optional<SaveRecord> save;
  std::vector<SbuoRecord> sbuo;
  std::optional<SoluRecord> solu;
  std::optional<StepRecord> step;
  std::optional<SurfRecord> surf;
  std::optional<TimeRecord> time;
  std::optional<WindRecord> wind;
  // MODE (7.2)
  std::optional<MsolRecord> msol;
  // FREQ (7.3)
  std::optional<FsolRecord> fsol;
  std::optional<SpecRecord> spec;
  std::optional<ExteRecord> exte;
  std::optional<ResuRecord> resu;
  std::vector<Heading> headings;
  // CHEK (7.4)
  std::optional<ConfRecord> conf;
  std::vector<CheckRequest> checks;
  std::vector<BottomFactorRecord> bottom_factors;  ///< BFAC records (extension), deck order
};

/// Parses the records of one SAO. The top-level reader creates one at each SAO flag, feeds it
/// every following record up to the next flag, then calls Finish() once.
class SaoParser {
 public:
  /// `previous` is the preceding SAO of the same problem (for KEEP), or nullptr; it must stay
  /// valid until Finish(). Diagnostics go to `diags` (not owned, must outlive the parser).
  SaoParser(SaoType type, SourcePos flag_pos, const Sao* previous, Diagnostics* diags);

  /// One record that followed the flag. Never called with an SAO flag record (DEAD ... NEW):
  /// the top-level reader ends the SAO there.
  void Add(RawRecord&& record);

  /// End-of-SAO checks (FREQ without SPEC, DYN/TSSS without TIME, ...) and the result.
  Sao Finish();

 private:
  enum class FreqString { kNone, kRand, kRegu };

  void AddOption(RawRecord&& record, int key);
  void AddFreqLine(RawRecord&& record);
  void AddCheck(RawRecord&& record, int key);
  void AddBottomFactor(RawRecord&& record, const std::string& label);
  void Keep(const RawRecord& record);
  /// "<SAO> subanalysis, <KEY> record <n>", counting `key`'s records.
  std::string Label(std::string_view key);
  /// " in a <SAO> subanalysis"
  std::string Where() const;
  bool Kept(int key) const;
  /// The label of the (last) single-valued `key` record: "... TIME record 2" or "... kept TIME
  /// record".
  std::string LastLabel(int key) const;
  /// Before a single-valued record is stored: forgets a kept one, or warns about a second one.
  void Replace(int key, bool present, const std::string& label, SourcePos pos);

  Sao sao_;
  const Sao* previous_;
  Diagnostics* diags_;
  int records_ = 0;                                  ///< records added (KEEP must be first)
  std::vector<std::pair<std::string, int>> counts_;  ///< keyword -> records seen
  std::vector<int> kept_;       ///< single-valued records still holding KEEP's copy
  std::size_t kept_moves_ = 0;  ///< the first kept_moves_ MOVE records came from KEEP
  bool skipping_data_ = false;  ///< after a refused or unknown keyword: skip its data records
  // FREQ nesting: 0 level 1 (OUTP SAVE SOLU STEP), 1 level 2 (FSOL SPEC EXTE RESU),
  // 2 inside a HEAD set, 3 after a DONE that ended the HEAD set.
  int freq_level_ = 0;
  FreqString string_ = FreqString::kNone;  ///< the open RAND or REGU string
  int string_lines_ = 0;
  std::string string_label_;
  bool discard_string_ = false;  ///< a misplaced RAND/REGU: its lines are checked, then dropped
  RandRecord scratch_rand_;
  ReguRecord scratch_regu_;
  bool chek_done_ = false;
};

}  // namespace seadyn::deck
