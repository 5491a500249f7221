#pragma once
/// \file
/// The manual's codes shared by the deck, the model and the solvers, as enums: the data sets, the
/// input echo (IPRO), element kinds (KOMP), initial state (ISIGO), fluid properties (FLUI code),
/// limit kinds (JANCR), the subanalysis types and solution methods, constraint codes (FIX ICODE),
/// motion codes (MOVE MC) and static variation codes. `deck/` reads them, `model/` and the
/// solvers use them; the deck's names (deck::ElementKind, ...) are these types.

#include <string_view>

namespace seadyn::common {

// Problem definition (section 6)

/// The problem data sets, in the alphabetical order of their flag records (section 6.0).
enum class DataSet {
  kBloc,
  kBody,
  kElem,
  kFlow,
  kFlui,
  kInve,
  kLimi,
  kLine,
  kLloc,
  kMate,
  kNode,
  kShip,
  kStru,
  kTens,
  kTfun
};

/// PROB record input echo option (IPRO, section 6.3 word 5).
enum class InputEcho {
  kEcho = 0,            ///< echo all input data with interpretation
  kSuppress = -1,       ///< suppress input echo
  kEchoWithSlopes = 1,  ///< echo plus slopes and approximate transit times per element
};

/// ELEM KOMP (section 6.6 word 6).
enum class ElementKind {
  kTensionOnly = 0,  ///< cannot support compression
  kCompression = 1,  ///< can support compression
  kCatenary = -1,    ///< catenary element (note 4); DSO required
};

/// ELEM ISIGO (section 6.6 word 8, note 2).
enum class InitialState {
  kEquilibrium = 0,      ///< preloads are an equilibrium state; DSO not used
  kUnstretched = 1,      ///< node positions are the unstretched state; SIG are estimates
  kGuessedDeformed = 2,  ///< node positions a deformed estimate; DSO gives unstretched lengths
};

/// FLUI property code (section 6.8 word 2).
enum class FluidProperties {
  kGiven = 0,     ///< viscosity and specific weight from words 3 and 4
  kSeawater = 1,  ///< 1.30e-5 ft^2/s, 64.0 lb/ft^3
  kAir = 2,       ///< 1.68e-4 ft^2/s, 0.0765 lb/ft^3
};

/// LIMI JANCR (section 6.10 word 5).
enum class LimitKind {
  kSurface = 0,              ///< buoyant (surface-bound) limit on the vertical component
  kBottom = 1,               ///< weight (bottom-bound) limit on the vertical component
  kBottomAllComponents = 3,  ///< weight limit holding all three components when imposed
};

/// One data record in input order: `index` into the vector of `set` in ProblemDefinition.
struct RecordRef {
  DataSet set = DataSet::kNode;
  int index = 0;
};

// Subanalyses (section 7)

/// The kind of a subanalysis (section 7.0).
enum class SaoType { kDead, kLive, kTsss, kDyn, kFreq, kMode, kChek };

/// SOLU word 2 (SOPTN), section 7.1.14.
enum class SolutionMethod {
  kMnr,  ///< modified Newton-Raphson (static; default for DEAD, LIVE, TSSS, FREQ)
  kSli,  ///< static
  kRfb,  ///< static; also accepted in DYN (implicit Newmark)
  kVrs,  ///< viscous relaxation, static
  kVrr,  ///< viscous relaxation with residual check, static
  kDim,  ///< direct iteration method, dynamic only (default for DYN)
};

/// "DEAD", "LIVE", "TSSS", "DYN", "FREQ", "MODE", "CHEK".
std::string_view Keyword(SaoType type);
/// "MNR", "SLI", "RFB", "VRS", "VRR", "DIM".
std::string_view Keyword(SolutionMethod method);
/// MNR, or DIM for DYN.
SolutionMethod DefaultMethod(SaoType type);
/// True for DYN and TSSS (the time-domain subanalyses, driven by TIME).
bool IsTimeDomain(SaoType type);

/// FIX word 2 (ICODE), section 7.1.2 note 2; kFree is what a FREE record places (7.1.3).
enum class FixCode {
  kFree = 0,       ///< FREE: component free
  kFixed = 1,      ///< fixed unless a limit condition overrides
  kPayout = 2,     ///< fixed and reserved for payout; freed by a payout mitosis
  kPermanent = 3,  ///< fixed and not released by a limit condition
};

/// MOVE motion codes MC (7.1.9 note 1) and SBUO NMOTN (7.1.13).
enum class MotionCode {
  kNone = 0,          ///< no motion specified
  kDisplacement = 1,  ///< displacement (angular for rigid-body angle nodes)
  kVelocity = 2,      ///< velocity (DYN and TSSS only)
  kAcceleration = 3,  ///< acceleration (DYN and TSSS only)
};

/// What a variation code means in a static SAO (DEAD, LIVE, MODE, FREQ's implied LIVE):
/// +1 increment from 0 to 1, 0 hold at 1, -1 decrement from 1 to 0 (LVAR 7.1.8, CURR 7.1.1,
/// MOVE 7.1.9, SURF 7.1.16, WIND 7.1.18). In DYN and TSSS a variation code n > 0 is instead
/// the number of a TFUN time function and 0 holds the factor at 1.
enum class Ramp { kDown = -1, kHold = 0, kUp = 1 };

/// SAVE word 2 (IRST) decoded (7.1.12).
enum class SaveMode {
  kNone,    ///< 0: do not save
  kRewind,  ///< -n: rewind the file and save every n-th output record
  kExtend,  ///< n: extend the present file and save every n-th output record
};

/// MSOL word 2 (MODEI1), section 7.2.1.
enum class ModeOrder { kIncreasingFrequency = 0, kAsCalculated = 1 };

// Component checks (section 7.4)

/// Component codes (7.4.2 note 6) and bottom codes (note 7).
enum class AnchorType {
  kNavyStockless = 1,  ///< Navy standard stockless with stabilizers
  kNavshipsLightweight = 2,
  kNavfacStato = 3,
  kImbedment = 4,  ///< no inventory
  kStock = 5,      ///< Stock (Admiralty), no inventory
  kMushroom = 6,   ///< no inventory
};
enum class BuoyType { kBarRiserChain = 1, kSpherical = 2 /* or other, no inventory */ };
enum class LineType {
  kChain = 0,
  kNylon2in1 = 1,    ///< Samson 2-in-1 braided nylon
  kPowerBraid = 2,   ///< Samson 2-in-1 power braid
  kStableBraid = 3,  ///< Samson 2-in-1 stable braid
  kBlueStreak = 4,   ///< Samson Blue Streak
  kOther = 5,        ///< no inventory
};
enum class BottomType {
  kCompactedSand = 1,
  kStiffDenseClay = 2,
  kStickyClay = 3,  ///< sticky clay of medium density (cohesive)
  kSoftMud = 4,     ///< soft mud, loose coarse sand, gravel
  kHardBottom = 5,  ///< rock, shale, boulders
};
/// CTYPE, word 1 of a CHEK request.
enum class CheckKind { kAnchor, kBuoy, kLine };

}  // namespace seadyn::common
