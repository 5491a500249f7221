#pragma once
/// \file
/// Time functions of the TFUN library (section 6.18) and the static variation ramp.
///
/// Readings (doc/readings.md; the manual's figures for the built-ins are missing from the OCR):
///  - Code 1, ramp build-up/decay, TPARM T1 F1 T2 F2: F = F1 for T <= T1, linear from (T1, F1)
///    to (T2, F2), F = F2 for T >= T2 (held, not extrapolated). T2 <= T1 is a step at T1
///    (F1 before, F2 from T1 on).
///  - Code 2, sine, TPARM A To Ts B TR TE: F = e(T) A sin(w (T - Ts)) + B, w = 2 pi / To
///    (To > 0 required). The envelope e is 1 for the shifted sine (TR = TE = 0), for all T.
///    TR > 0 ("ramped sine"): the amplitude ramps linearly, e = 0 before Ts, (T - Ts)/TR up to
///    Ts + TR, then 1. TE > 0 ("decayed sine"): after Ts + TR the amplitude decays
///    exponentially with time constant TE, e = exp(-(T - Ts - TR)/TE) (e = 1 before that
///    without a ramp).
///  - Code 3, tabular, TPARM F0, T1, F1, ..., T9, F9, FB: F0 for T < T1, straight lines
///    through (T1, F1) ... (Tn, Fn), FB for T > Tn. The table's points are those whose times do
///    not decrease: it ends at the first Tk+1 < Tk, or at a (Tk, Fk) = (0, 0) pair after the
///    first point (blank words), at most 9 points. FB is TPARM(20) as given (0 when blank, as
///    SEADYN's zeroed TPARM). Equal times make a step: at T = Tk = Tk+1 the value is Fk+1
///    (the later point), and at T = Tn it is Fn. Table 8-4's `1,3,1,1,1,1,.866,90,.866` is
///    1 until T = 1, then 0.866 (to T = 90): the tow turns by 30 degrees at T = 1 together
///    with `2,3,0,1,0,1,.5,90,.5` (0, then 0.5).
///  - Code 4, random file input, TPARM NOTAPES TTZERO SCAFACT(1..5) SHIPVEL(1..5): the
///    NOTAPES (1-5) recorded excitations ("tapes") of one tape file (deck/tape_file.h), read
///    when the model is built, combined into one function of time:
///      F(T) = sum over k <= NOTAPES of SCAFACT(k) g_k(T + TTZERO),
///    g_k tape k interpolated linearly between its samples. TTZERO ("starting time on
///    excitation tapes") is the tape time at T = 0, so a DYN starting at T0 reads the tape from
///    TTZERO + T0 and a following DYN goes on where it stopped. Outside the tape's span F holds
///    the first or last sample's value (rate 0), as codes 1 and 3 hold their end values.
///    SHIPVEL ("velocities of excitation points") must be 0: a velocity alone, with no
///    distance or wave speed, gives no time shift of a single function (the deck reader
///    reports a nonzero SHIPVEL).
///  - Code -N: user time function TFNU N of T and P1..P20 = TPARM(1..20).
///  - Derivatives (for prescribed velocities and accelerations): analytic for codes 1-4
///    (piecewise: at a breakpoint the slope of the segment that starts there; jumps carry no
///    impulse), central differences for user functions (step 1e-4 max(|T|, 1)).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "seadyn/common/codes.h"
#include "seadyn/physics/user_models.h"

namespace seadyn::physics {

/// The samples of a code 4 function: its tapes combined with their multipliers.
struct TapeRecord {
  std::string file;            ///< the tape file they were read from (messages, the echo)
  int tapes = 0;               ///< NOTAPES, the tapes combined
  std::vector<double> times;   ///< tape times, strictly increasing, at least two
  std::vector<double> values;  ///< sum over k of SCAFACT(k) times tape k, at `times`
};

/// A TFUN entry (section 6.18) as the model keeps it.
struct TimeFunction {
  int number = 0;
  int code = 0;  ///< 1 ramp, 2 sine, 3 tabular, 4 random file; < 0 user |code|
  std::array<double, 20> parameters{};
  int record_index = 0;  ///< 0-based index of its TFUN record in the problem definition
  /// Code 4: the samples, read once by the model builder and shared by copies; null otherwise.
  std::shared_ptr<const TapeRecord> tape;
};

/// A time function's value and its first two time derivatives.
struct TimeFunctionValue {
  double value = 0.0;         ///< F
  double rate = 0.0;          ///< dF/dT
  double acceleration = 0.0;  ///< d2F/dT2
};

/// The TFUN parameters TPARM(1..20).
using TimeFunctionParameters = std::array<double, 20>;

/// Code 1 (ramp), code 2 (sine) and code 3 (tabular) on their parameters.
TimeFunctionValue RampFunction(const TimeFunctionParameters& p, double t);
/// Requires p[1] = To > 0 (CheckTimeFunction).
TimeFunctionValue SineFunction(const TimeFunctionParameters& p, double t);
TimeFunctionValue TabularFunction(const TimeFunctionParameters& p, double t);
/// The number of points (0..9) of a code 3 table (see the file comment).
int TabularPointCount(const TimeFunctionParameters& p);

/// The record of a code 4 function with TPARM `p` (NOTAPES = p[0], SCAFACT(k) = p[1 + k]):
/// `times` strictly increasing with at least two samples, `tapes[k]` tape k + 1's values at
/// those times, one vector per tape (NOTAPES of them). Demands these invariants (the tape file
/// reader checks them).
TapeRecord CombineTapes(std::string file, std::vector<double> times,
                        const std::vector<std::vector<double>>& tapes,
                        const TimeFunctionParameters& p);
/// Code 4 on its record at time `t`, the tape read at `t + ttzero` (TPARM 2). Binary search
/// over the samples: O(log n), no allocation.
TimeFunctionValue RandomFileFunction(const TapeRecord& record, double ttzero, double t);

/// Whether `function` can be evaluated: codes 1-3 (code 2 needs To > 0), code 4 with its
/// tape record (else "TFUN 3: code 4 (random file input): no tape file was read"), user
/// codes -N need TFNU N in `user` (may be null). False with `*why` otherwise.
bool CheckTimeFunction(const TimeFunction& function, const UserModels* user, std::string* why);

/// Value and derivatives of `function` at time `t`. `user` is needed for user codes (may be
/// null otherwise). False (with `*why`, `*out` zero) when CheckTimeFunction fails or the user
/// expression gives a non-finite value.
bool EvaluateTimeFunction(const TimeFunction& function, double t, UserModelEvaluator* user,
                          TimeFunctionValue* out, std::string* why = nullptr);

/// The factor of a static variation code at load factor `lambda` in [0, 1] (LVAR, CURR,
/// MOVE ... in DEAD and LIVE): kUp -> lambda, kHold -> 1, kDown -> 1 - lambda.
double RampFactor(common::Ramp ramp, double lambda);

}  // namespace seadyn::physics
