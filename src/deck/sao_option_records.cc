// The option records of the DEAD, LIVE, TSSS, DYN, MODE and FREQ subanalyses (sections 7.1 to
// 7.3): their word parsers and SaoParser::AddOption, AddFreqLine.

#include <cmath>
#include <utility>

#include "sao_internal.h"
#include "seadyn/common/format.h"
#include "seadyn/deck/keywords.h"
#include "seadyn/deck/record_reader.h"
#include "seadyn/deck/sao_records.h"

namespace seadyn::deck {

using namespace sao_internal;  // NOLINT(build/namespaces): the shared SAO parsing helpers

namespace {

// ---------------------------------------------------------------------------------------------
// Record parsers (word numbers follow the tables of section 7; word 1 is the keyword).

void FillCurr(RecordReader& r, CurrRecord& c) {
  const int nfluid = r.IntOr(2, "NFLUID", 0);
  c.flow_field = std::abs(nfluid);
  c.evaluate_once = nfluid < 0;
  c.scale = r.Real(3, "CURMUL", 1.0);
  c.variation = r.IntOr(4, "NFLVRY", 0);
}

void FillImpa(RecordReader& r, ImpaRecord& m) {
  m.node = Required(r, 2, "IMPNOB", "the impact node");
  m.body = Required(r, 3, "IMPBOB", "the body number");
  m.velocity = {r.RealOr(4, "VIB(1)", 0.0), r.RealOr(5, "VIB(2)", 0.0), r.RealOr(6, "VIB(3)", 0.0)};
  m.weight = static_cast<ImpactWeight>(
      Code(r, 7, "IOPT", "weight option", {0, 1}, "0 floating body or 1 new lumped body", 0, 0));
}

void FillInit(RecordReader& r, InitRecord& v) {
  v.velocity = {r.RealOr(2, "VI(1)", 0.0), r.RealOr(3, "VI(2)", 0.0), r.RealOr(4, "VI(3)", 0.0)};
  const int first = r.Int(5, "NBEG", 0);
  if (first < 0) {
    r.Error(5, "NBEG", "expected a positive node number, found " + Int(first));
    return;
  }
  if (first == 0) {
    // Note 1: word 5 zero or not given: every node. NEND and NINC have no meaning then.
    v.all_nodes = true;
    if (r.Nonzero(6) || r.Nonzero(7)) {
      r.Warning(r.Nonzero(6) ? 6 : 7, r.Nonzero(6) ? "NEND" : "NINC",
                "ignored: without NBEG the velocity applies to every node (section 7.1.5 "
                "note 1)");
    }
    return;
  }
  v.all_nodes = false;
  v.first = first;
  NodeRange(r, 5, first, &v.last, &v.increment);
}

void FillLoad(RecordReader& r, LoadRecord& l) {
  // LSET: "3 max" (7.1.7 note 1): three load sets, each with its LVAR code.
  l.load_set = Code(r, 2, "LSET", "load set", {1, 2, 3}, "1, 2 or 3", 1, 1);
  l.force = {r.RealOr(3, "FP(LSET,1)", 0.0), r.RealOr(4, "FP(LSET,2)", 0.0),
             r.RealOr(5, "FP(LSET,3)", 0.0)};
  const int first = r.IntOr(6, "NBEG", 0);
  if (first == 0) {
    r.Error(6, "NBEG", "the begin node must be given (section 7.1.7 note 2)");
    return;
  }
  if (first < 0) {
    r.Error(6, "NBEG", "expected a positive node number, found " + Int(first));
    return;
  }
  l.first = first;
  NodeRange(r, 6, first, &l.last, &l.increment);
}

void FillLvar(RecordReader& r, LvarRecord& l) {
  l.load_set = {r.IntOr(2, "ILF(1)", 0), r.IntOr(3, "ILF(2)", 0), r.IntOr(4, "ILF(3)", 0)};
  l.gravity = Code(r, 5, "JDLI", "gravity variation code", {-1, 0, 1}, "-1, 0 or 1", 0, 0);
}

void FillMove(RecordReader& r, MoveRecord& m) {
  static const char* const kMc[] = {"MC(1)", "MC(2)", "MC(3)"};
  static const char* const kMvc[] = {"MVC(1)", "MVC(2)", "MVC(3)"};
  static const char* const kAmp[] = {"AMP(1)", "AMP(2)", "AMP(3)"};
  m.node = Required(r, 2, "INOD", "the node to be moved");
  for (int i = 0; i < 3; ++i) {
    MoveComponent& c = m.components[i];
    c.motion = static_cast<MotionCode>(
        Code(r, 3 + 3 * i, kMc[i], "motion code", {0, 1, 2, 3}, "0, 1, 2 or 3", 0, 0));
    c.variation = r.IntOr(4 + 3 * i, kMvc[i], 0);
    c.amplitude = r.RealOr(5 + 3 * i, kAmp[i], 0.0);
  }
}

void FillOutp(RecordReader& r, OutpRecord& o) {
  o.print_steps = NonNegative(r, 2, "NIPR");
  o.interval = r.RealOr(3, "DTOUT", 0.0);
  if (o.interval < 0.0) {
    r.Error(3, "DTOUT",
            "expected an output interval >= 0, found " + common::FormatG(o.interval, 12));
    o.interval = 0.0;
  }
  o.debug = r.IntOr(4, "IBG", 0);
  o.list_fixity = r.IntOr(5, "IFXOUT", 0) != 0;
}

void FillPayo(RecordReader& r, PayoRecord& p) {
  p.node = Required(r, 2, "JOP", "the payout node");
  p.element = Required(r, 3, "JPELT", "the payout element");
  p.rate = r.RealOr(4, "PAYV", 0.0);
  p.mitosis_length = r.RealOr(5, "AMAXL", 0.0);
  if (p.mitosis_length < 0.0) {
    r.Error(5, "AMAXL",
            "expected a mitosis length >= 0, found " + common::FormatG(p.mitosis_length, 12));
    p.mitosis_length = 0.0;
  }
  p.grow = NonNegative(r, 6, "NGROW");
  p.shrink = NonNegative(r, 7, "NSHRINK");
  p.element_increment = r.Int(8, "NELPOI", 1);
  p.time_function = NonNegative(r, 9, "NPOVRY");
}

void FillSave(RecordReader& r, SaveRecord& s) {
  const int irst = r.IntOr(2, "IRST", 0);
  s.mode = irst == 0 ? SaveMode::kNone : (irst < 0 ? SaveMode::kRewind : SaveMode::kExtend);
  s.every = std::abs(irst);
  s.interval = r.RealOr(3, "DTRSRT", 0.0);
  if (s.interval < 0.0) {
    r.Error(3, "DTRSRT", "expected a save interval >= 0, found " + common::FormatG(s.interval, 12));
    s.interval = 0.0;
  }
  s.suppress_extra_output = r.IntOr(4, "NIXPRN", 0) != 0;
}

void FillSbuo(RecordReader& r, SbuoRecord& s) {
  s.node = Required(r, 2, "NODSUR", "the body node");
  s.motion = static_cast<MotionCode>(Code(r, 3, "NMOTN", "motion code", {1, 2, 3},
                                          "1 displacement, 2 velocity or 3 acceleration", 0, 1));
  s.time_function = NonNegative(r, 4, "IBS");
  s.amplitude = r.RealOr(5, "SBAMP", 0.0);
}

void FillSolu(RecordReader& r, SoluRecord& s, SaoType type) {
  if (r.Given(2)) {
    const std::string word = r.Alpha(2, "SOPTN");
    const int i = FindKeyword(word, MethodKeys());
    if (i < 0) {
      r.Error(2, "SOPTN",
              "unknown solution method '" + word + "' (expected " + ExpectedMethods(type) + ")");
    } else {
      const auto m = static_cast<SolutionMethod>(i);
      if (AllowedMethod(type, m)) {
        s.method = m;
      } else {
        r.Error(2, "SOPTN",
                "solution method " + std::string(Keyword(m)) + " is not allowed in a " +
                    std::string(Keyword(type)) + " subanalysis (" +
                    (m == SolutionMethod::kDim ? "dynamic" : "static") +
                    " only, section 7.1.14; expected " + ExpectedMethods(type) + ")");
      }
    }
  }
  if (r.Given(3)) s.dmu = r.RealOr(3, "DMU", 0.0);
  s.rerr = r.Real(4, "RERR", 0.001);
  s.derr = r.Real(5, "DERR", 0.001);
  if (r.Given(6)) s.dalpha = r.RealOr(6, "DALPHA", 0.0);
  if (r.Given(7)) s.dbeta = r.RealOr(7, "DBETA", 0.0);
  s.search_factor = r.RealOr(8, "SRCHFC", 0.0);
  s.parmt = r.Real(9, "PARMT", 0.5);
  // CEPS: an explicit 0.0 means "no drag amplification" (note 6), so only a word that is not
  // written takes the default.
  s.ceps = r.RealOr(10, "CEPS", 0.0001);
  s.nup = r.IntOr(11, "NUP", 0);
  s.jmpdt = r.Int(12, "JMPDT", 2);
  s.lmiter = r.Int(13, "LMITER", 200);
  if (s.lmiter < 0) {
    r.Error(13, "LMITER", "expected a positive iteration limit, found " + Int(s.lmiter));
    s.lmiter = 200;
  }
  s.konvrt = r.Int(14, "KONVRT", 3);
  if (s.konvrt < 0) {
    r.Error(14, "KONVRT", "expected a positive number of trials, found " + Int(s.konvrt));
    s.konvrt = 3;
  }
  int nrup = r.Int(15, "NRUP", 205);
  if (nrup < 0) {
    r.Error(15, "NRUP", "expected a packed update interval >= 0, found " + Int(nrup));
    nrup = 205;
  }
  // Packed word: units and tens = steps before a new K_T; hundreds up = alternating trials.
  s.kt_update_steps = nrup % 100;
  s.kt_alternating_trials = nrup / 100;
}

void FillStep(RecordReader& r, StepRecord& s, SaoType type) {
  s.steps = r.Int(2, "JSTEPR", 1);
  if (s.steps < 0) {
    r.Error(2, "JSTEPR", "expected a positive number of steps, found " + Int(s.steps));
    s.steps = 1;
  }
  s.startup_substeps = NonNegative(r, 3, "NSTUP");
  s.heading_increment = r.RealOr(4, "HEDINC", 0.0);
  s.heading_total = r.RealOr(5, "HEDEND", 0.0);
  if (s.heading_increment != 0.0) {
    if (type != SaoType::kLive) {
      // Heading changes move the surface wind and current of a LIVE solution (7.1.15 note 1,
      // 7.1.10 note 4).
      r.Warning(4, "HEDINC",
                "ignored: heading changes are made by LIVE subanalyses only (section 7.1.15)");
    } else if (s.heading_total == 0.0) {
      r.Error(5, "HEDEND", "the total heading change must be given with HEDINC (section 7.1.15)");
    }
  }
}

void FillSurface(RecordReader& r, SurfaceLoadRecord& s, bool wind) {
  s.speed = r.RealOr(2, wind ? "WIND" : "CURNT", 0.0);
  s.heading = r.RealOr(3, wind ? "WAD" : "CAD", 0.0);
  const char* section = wind ? "section 7.1.18" : "section 7.1.16";
  s.magnitude_variation = Code(r, 4, wind ? "KODEW(1)" : "KODEC(1)", "variation code", {-1, 0, 1},
                               std::string("-1, 0 or 1, ") + section, 0, 0);
  s.heading_variation = Code(r, 5, wind ? "KODEW(2)" : "KODEC(2)", "heading variation code", {0, 1},
                             std::string("0 or 1, ") + section, 0, 0);
}

TimeStepSpec StepSpec(double v) {
  // 7.1.17 note 1: DT <= 0 estimated; DT = -A: the estimate times A.
  if (v > 0.0) return {false, v};
  if (v < 0.0) return {true, -v};
  return {true, 1.0};
}

void FillTime(RecordReader& r, TimeRecord& t) {
  t.dt = StepSpec(r.RealOr(2, "DT", 0.0));
  t.tmax = r.RealOr(3, "TMAX", 0.0);
  t.t0 = r.RealOr(4, "T", 0.0);
  if (!r.Nonzero(3)) {
    r.Error(3, "TMAX", "the final time must be given");
  } else if (t.tmax <= t.t0) {
    r.Error(3, "TMAX",
            "the final time " + common::FormatG(t.tmax, 12) +
                " must be greater than the initial time T " + common::FormatG(t.t0, 12));
  }
  const double dtu = r.RealOr(5, "DTU", 0.0);
  if (dtu != 0.0) t.dtu = StepSpec(dtu);
  t.alpha = r.Real(6, "ALPNEW", 0.0);
  t.beta = r.Real(7, "BETNEW", 1.0 / 12.0);
  t.gamma = r.Real(8, "GAMNEW", 0.5);
}

void FillMsol(RecordReader& r, MsolRecord& m) {
  m.order = static_cast<ModeOrder>(Code(r, 2, "MODEI1", "mode order flag", {0, 1},
                                        "0 increasing frequency or 1 as calculated", 0, 0));
  const int n = r.IntOr(3, "MODEI2", 0);
  m.print_count = std::abs(n);
  m.write_file = n < 0;
}

void FillFsol(RecordReader& r, FsolRecord& f) {
  const int idritr = Code(r, 2, "IDRITR", "drift force iteration flag", {-2, -1, 0, 1, 2},
                          "-2, -1, 0, 1 or 2", 0, 0);
  f.drift = idritr == 0 ? DriftIteration::kNone
                        : (idritr > 0 ? DriftIteration::kIterate : DriftIteration::kSingleUpdate);
  f.surge_only = std::abs(idritr) == 2;
  f.drift_start = static_cast<DriftStart>(
      Code(r, 3, "IFRQUP", "iteration option flag", {0, 1}, "0 or 1", 0, 0));
  // ICMCHF: the table's "0 - save response file 04" lost a line in the OCR; section 10's
  // "dynamic response file was not saved ... (see FSOL record)" shows saving is requested, so
  // a nonzero ICMCHF saves the file.
  f.save_check_file = r.IntOr(4, "ICMCHF", 0) != 0;
  f.mass = static_cast<MassFormat>(
      Code(r, 5, "ICONMS", "mass matrix format", {0, 1}, "0 lumped or 1 consistent", 0, 0));
  f.roll_iterations = NonNegative(r, 6, "IROLIT");
  f.alpha = r.RealOr(7, "ALPHA", 0.0);
  f.beta = r.RealOr(8, "BETA", 0.0);
}

void FillSpec(RecordReader& r, SpecRecord& s) {
  s.a = r.RealOr(2, "SPECA", 0.0);
  s.b = r.RealOr(3, "SPECB", 0.0);
  s.domega = r.RealOr(4, "DOMG", 0.0);
  s.omega_min = r.RealOr(5, "OMGMN", 0.0);
  s.omega_max = r.RealOr(6, "OMGMX", 0.0);
  s.min_amplitude = r.Real(7, "AMPMN", 0.0001);
  if (s.a < 0.0)
    r.Error(2, "SPECA", "expected a coefficient >= 0, found " + common::FormatG(s.a, 12));
  if (s.b < 0.0)
    r.Error(3, "SPECB", "expected a coefficient >= 0, found " + common::FormatG(s.b, 12));
  if (s.domega <= 0.0) {
    r.Error(
        4, "DOMG",
        "the frequency increment must be greater than 0, found " + common::FormatG(s.domega, 12));
  }
  if (s.omega_min <= 0.0) {
    r.Error(5, "OMGMN",
            "the lower frequency bound must be greater than 0, found " +
                common::FormatG(s.omega_min, 12));
  } else if (s.omega_max <= s.omega_min) {
    r.Error(6, "OMGMX",
            "the upper frequency bound " + common::FormatG(s.omega_max, 12) +
                " must be greater than OMGMN " + common::FormatG(s.omega_min, 12));
  }
  if (s.min_amplitude < 0.0) {
    r.Error(7, "AMPMN",
            "expected a cut-off amplitude >= 0, found " + common::FormatG(s.min_amplitude, 12));
    s.min_amplitude = 0.0001;
  }
}

void FillExte(RecordReader& r, ExteRecord& e) {
  e.force_factor = r.Real(2, "FRCFAC", 1.0);
  e.length_factor = r.Real(3, "FACLEN", 1.0);
  e.time_factor = r.Real(4, "TIMFAC", 1.0);
  e.format = static_cast<ShipFileFormat>(
      Code(r, 5, "NFILEF", "file format code", {0, 1}, "0 NCEL or 1 NSRDC", 0, 0));
}

void FillResu(RecordReader& r, ResuRecord& s) {
  s.unrestrained_motions = Code(r, 2, "IUNRES", "output flag", {0, 1}, "0 or 1", 0, 0) == 1;
  s.debug = r.IntOr(3, "IBGF", 0);
}

void FillRandom(RecordReader& r, RandomRequest& q) {
  switch (q.kind) {
    case RandomKind::kShip:
      // Note 2: SHIP requires no other entries.
      for (int w = 2; w <= 7; ++w) {
        if (r.Given(w)) {
          r.Warning(w, "", "ignored: a SHIP request takes no other entries (section 7.3.6)");
          break;
        }
      }
      return;
    case RandomKind::kNode:
      q.id = Required(r, 2, "NUMC", "the node number");
      q.direction = Code(r, 3, "NDRT", "component direction", {1, 2, 3}, "1 X, 2 Y or 3 Z", 0, 1);
      for (int w = 4; w <= 7; ++w) {
        if (r.Given(w)) {
          r.Warning(w, "", "ignored: load factors apply to TENS requests only (section 7.3.6)");
          break;
        }
      }
      return;
    case RandomKind::kTens:
      q.id = Required(r, 2, "NUMC", "the element number");
      if (r.Nonzero(3)) {
        r.Warning(3, "NDRT", "ignored: the direction applies to NODE requests only");
      }
      q.sf_static = r.RealOr(4, "SFSTAT", 0.0);
      q.sf3 = r.RealOr(5, "SF3", 0.0);
      q.sf10 = r.RealOr(6, "SF10", 0.0);
      q.sf100 = r.RealOr(7, "SF100", 0.0);
      return;
  }
}

void FillRegular(RecordReader& r, RegularRequest& q) {
  q.node = Required(r, 1, "NODE", "the node number");
  q.ship_local =
      Code(r, 2, "LOCAL", "output system flag", {0, 1}, "0 global or 1 ship local", 0, 0) == 1;
  q.omega = r.RealOr(3, "WRFQ", 0.0);
  if (q.omega <= 0.0) {
    r.Error(3, "WRFQ",
            "the response frequency must be greater than 0, found " + common::FormatG(q.omega, 12));
  }
  q.amplitude = r.Real(4, "WAMP", 1.0);
  q.position =
      Code(r, 5, "IICODE", "output code", {0, 1}, "0 displacements or 1 positions", 0, 0) == 1;
  q.divisions = r.Int(6, "NUM", 30);
  if (q.divisions < 0) {
    r.Error(6, "NUM", "expected a positive number of divisions, found " + Int(q.divisions));
    q.divisions = 30;
  }
  if (q.ship_local && q.position) {
    r.Warning(2, "LOCAL",
              "ignored: the local system is not used for position output (section 7.3.7 note 2)");
  }
}

// FREQ levels (7.3): OUTP SAVE SOLU STEP before the setup records FSOL SPEC EXTE RESU, which
// come before the first HEAD; the HEAD sets hold RAND and REGU strings. A record out of order
// is reported and still read.
void CheckFreqLevel(Diagnostics* d, SourcePos pos, const std::string& label, int key,
                    int* freq_level) {
  const bool level1 = key == kOutp || key == kSave || key == kSolu || key == kStep;
  const bool level2 = key == kFsol || key == kSpec || key == kExte || key == kResu;
  if (level1 && *freq_level > 0) {
    d->Error(pos, label + ": " + std::string(Name(key)) +
                      " must come before the FREQ setup records FSOL, SPEC, EXTE and RESU and "
                      "the HEAD sets (section 7.3)");
  } else if (level2 && *freq_level >= 2) {
    d->Error(pos, label + ": " + std::string(Name(key)) +
                      " must come before the first HEAD record (section 7.3)");
  } else if (level2) {
    *freq_level = 1;
  }
}

// Stores a section 7.1 record (CURR ... WIND) in `sao`. `replace(key, present)` is called
// before a single-valued record is stored.
template <typename Replace>
void StoreLevelOneOption(RawRecord&& record, int key, const std::string& label, Diagnostics* d,
                         const Replace& replace, Sao* sao) {
  const SaoType t = sao->type;
  switch (key) {
    case kCurr: {
      replace(kCurr, sao->curr.has_value());
      sao->curr = Parse<CurrRecord>(std::move(record), label, 4, d, FillCurr);
      CheckCurr(d, *sao->curr, t, label);
      return;
    }
    case kFix:
    case kFree: {
      const bool fix = key == kFix;
      sao->fixity.push_back(Parse<FixRecord>(
          std::move(record), label, kUnlimited, d, [fix](RecordReader& r, FixRecord& f) {
            if (fix) {
              f.code = static_cast<FixCode>(
                  Code(r, 2, "ICODE", "constraint code", {1, 2, 3}, "1, 2 or 3", 1, 1));
            } else {
              f.code = FixCode::kFree;
            }
            f.components = ComponentList(r, fix ? 3 : 2);
          }));
      return;
    }
    case kImpa:
      sao->impa.push_back(Parse<ImpaRecord>(std::move(record), label, 7, d, FillImpa));
      return;
    case kInit:
      sao->init.push_back(Parse<InitRecord>(std::move(record), label, 7, d, FillInit));
      return;
    case kLoad:
      sao->load.push_back(Parse<LoadRecord>(std::move(record), label, 8, d, FillLoad));
      return;
    case kLvar: {
      replace(kLvar, sao->lvar.has_value());
      sao->lvar = Parse<LvarRecord>(std::move(record), label, 5, d, FillLvar);
      CheckLvar(d, *sao->lvar, t, label);
      if (sao->lvar->gravity != 0 && t != SaoType::kLive) {
        WordWarning(d, sao->lvar->raw, label, 5, "JDLI",
                    "ignored: the gravity variation code is used by LIVE subanalyses only "
                    "(section 7.1.8 note 2)");
      }
      return;
    }
    case kMove:
      sao->move.push_back(Parse<MoveRecord>(std::move(record), label, 11, d, FillMove));
      CheckMove(d, sao->move.back(), t, label);
      return;
    case kOutp:
      replace(kOutp, sao->outp.has_value());
      sao->outp = Parse<OutpRecord>(std::move(record), label, 5, d, FillOutp);
      return;
    case kPayo:
      sao->payo.push_back(Parse<PayoRecord>(std::move(record), label, 9, d, FillPayo));
      return;
    case kSave:
      replace(kSave, sao->save.has_value());
      sao->save = Parse<SaveRecord>(std::move(record), label, 4, d, FillSave);
      if (sao->save->interval != 0.0 && !IsTimeDomain(t)) {
        WordWarning(d, sao->save->raw, label, 3, "DTRSRT",
                    "ignored: the save time interval is used by DYN and TSSS only (section "
                    "7.1.12)");
      }
      return;
    case kSbuo:
      sao->sbuo.push_back(Parse<SbuoRecord>(std::move(record), label, 5, d, FillSbuo));
      return;
    case kSolu:
      replace(kSolu, sao->solu.has_value());
      sao->solu = Parse<SoluRecord>(std::move(record), label, 15, d,
                                    [t](RecordReader& r, SoluRecord& s) { FillSolu(r, s, t); });
      return;
    case kStep:
      replace(kStep, sao->step.has_value());
      sao->step = Parse<StepRecord>(std::move(record), label, 5, d,
                                    [t](RecordReader& r, StepRecord& s) { FillStep(r, s, t); });
      return;
    case kSurf:
    case kWind: {
      const bool wind = key == kWind;
      std::optional<SurfaceLoadRecord>& slot = wind ? sao->wind : sao->surf;
      replace(key, slot.has_value());
      slot = Parse<SurfaceLoadRecord>(
          std::move(record), label, 5, d,
          [wind](RecordReader& r, SurfaceLoadRecord& s) { FillSurface(r, s, wind); });
      return;
    }
    case kTime:
      replace(kTime, sao->time.has_value());
      sao->time = Parse<TimeRecord>(std::move(record), label, 8, d, FillTime);
      return;
    default:
      return;
  }
}

// Stores MODE's MSOL or a FREQ setup record (FSOL, SPEC, EXTE, RESU) in `sao`, as
// StoreLevelOneOption.
template <typename Replace>
void StoreSetupOption(RawRecord&& record, int key, const std::string& label, Diagnostics* d,
                      const Replace& replace, Sao* sao) {
  switch (key) {
    case kMsol:
      replace(kMsol, sao->msol.has_value());
      sao->msol = Parse<MsolRecord>(std::move(record), label, 3, d, FillMsol);
      return;
    case kFsol:
      replace(kFsol, sao->fsol.has_value());
      sao->fsol = Parse<FsolRecord>(std::move(record), label, 8, d, FillFsol);
      return;
    case kSpec:
      replace(kSpec, sao->spec.has_value());
      sao->spec = Parse<SpecRecord>(std::move(record), label, 7, d, FillSpec);
      return;
    case kExte:
      replace(kExte, sao->exte.has_value());
      sao->exte = Parse<ExteRecord>(std::move(record), label, 5, d, FillExte);
      return;
    case kResu:
      replace(kResu, sao->resu.has_value());
      sao->resu = Parse<ResuRecord>(std::move(record), label, 3, d, FillResu);
      return;
    default:
      return;
  }
}

}  // namespace

void SaoParser::AddOption(RawRecord&& record, int key) {
  Diagnostics* d = diags_;
  const SourcePos pos = record.pos;
  const std::string label = Label(Name(key));
  if (sao_.type == SaoType::kFreq) CheckFreqLevel(d, pos, label, key, &freq_level_);
  const auto replace = [&](int k, bool present) { Replace(k, present, label, pos); };

  switch (key) {
    case kMsol:
    case kFsol:
    case kSpec:
    case kExte:
    case kResu:
      StoreSetupOption(std::move(record), key, label, d, replace, &sao_);
      return;
    case kHead: {
      freq_level_ = 2;
      Heading h = Parse<Heading>(std::move(record), label, 2, d, [](RecordReader& r, Heading& x) {
        x.heading = r.RealOr(2, "GHED", 0.0);
      });
      sao_.headings.push_back(std::move(h));
      return;
    }
    case kRand:
    case kRegu: {
      const bool rand = key == kRand;
      {
        RecordReader r(record, label, 1, d);
        if (freq_level_ < 2) {
          r.RecordError(std::string(Name(key)) + " must follow a HEAD record (section 7.3.5)");
        } else if (freq_level_ == 3) {
          r.RecordError(std::string(Name(key)) +
                        " must follow a HEAD record (the HEAD set was ended by DONE)");
        }
      }
      string_ = rand ? FreqString::kRand : FreqString::kRegu;
      string_lines_ = 0;
      string_label_ = label;
      discard_string_ = freq_level_ != 2;
      if (discard_string_) {
        scratch_rand_ = RandRecord{};
        scratch_regu_ = ReguRecord{};
        return;
      }
      Heading& h = sao_.headings.back();
      if (rand) {
        h.random.push_back(RandRecord{std::move(record), {}});
      } else {
        h.regular.push_back(ReguRecord{std::move(record), {}});
      }
      return;
    }
    case kDone:
      // DONE outside a string (strings are handled in Add): ends the HEAD set.
      if (freq_level_ == 2) {
        freq_level_ = 3;
      } else {
        RecordWarning(d, record.pos, label, "ignored: no HEAD set, RAND or REGU string to end");
      }
      return;
    default:
      StoreLevelOneOption(std::move(record), key, label, d, replace, &sao_);
      return;
  }
}

void SaoParser::AddFreqLine(RawRecord&& record) {
  ++string_lines_;
  const std::string label = string_label_ + " line " + std::to_string(string_lines_);
  Diagnostics* d = diags_;
  if (string_ == FreqString::kRand) {
    const Word* first = record.Find(1);
    std::optional<RandomKind> kind;
    if (first != nullptr && first->kind == WordKind::kAlpha) {
      if (MatchesKeyword(first->text, "NODE")) kind = RandomKind::kNode;
      if (MatchesKeyword(first->text, "SHIP")) kind = RandomKind::kShip;
      if (MatchesKeyword(first->text, "TENS")) kind = RandomKind::kTens;
    }
    if (!kind) {
      // Section 10.2: "INVALID COMPONENT TYPE XXXX".
      const std::string text = first == nullptr || first->empty() ? "" : first->text;
      WordError(d, record, label, 1, "VTYPE",
                "INVALID COMPONENT TYPE '" + text +
                    "' (expected NODE, SHIP, TENS or DONE; RAND, REGU, HEAD or an SAO flag also "
                    "end the string, section 7.3.6)");
      return;
    }
    RandomRequest q = Parse<RandomRequest>(std::move(record), label, 7, d,
                                           [&kind](RecordReader& r, RandomRequest& x) {
                                             x.kind = *kind;
                                             FillRandom(r, x);
                                           });
    RandRecord& target = discard_string_ ? scratch_rand_ : sao_.headings.back().random.back();
    target.requests.push_back(std::move(q));
    return;
  }
  // REGU line
  const Word* first = record.Find(1);
  if (first != nullptr && first->kind != WordKind::kNumber) {
    WordError(d, record, label, 1, "NODE",
              "expected a node number, found " + DescribeWord(first) +
                  " (a REGU string ends at DONE, RAND, REGU, HEAD or an SAO flag, section "
                  "7.3.7)");
    return;
  }
  RegularRequest q = Parse<RegularRequest>(std::move(record), label, 6, d, FillRegular);
  ReguRecord& target = discard_string_ ? scratch_regu_ : sao_.headings.back().regular.back();
  target.requests.push_back(std::move(q));
}

}  // namespace seadyn::deck
