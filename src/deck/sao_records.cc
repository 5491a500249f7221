#include "seadyn/deck/sao_records.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "sao_internal.h"
#include "seadyn/common/format.h"
#include "seadyn/deck/keywords.h"
#include "seadyn/deck/record_reader.h"

namespace seadyn::deck {

using namespace sao_internal;  // NOLINT(build/namespaces): this file's own helpers

// ---------------------------------------------------------------------------------------------
// Flags and codes

namespace {

const std::vector<std::string_view>& FlagKeys() {
  // The subanalysis types in SaoFlag's order, then END and NEW.
  static const std::vector<std::string_view> kKeys = {Keyword(SaoType::kDead),
                                                      Keyword(SaoType::kLive),
                                                      Keyword(SaoType::kTsss),
                                                      Keyword(SaoType::kDyn),
                                                      Keyword(SaoType::kFreq),
                                                      Keyword(SaoType::kMode),
                                                      Keyword(SaoType::kChek),
                                                      "END",
                                                      "NEW"};
  return kKeys;
}

}  // namespace

namespace sao_internal {

const std::vector<std::string_view>& MethodKeys() {
  static const std::vector<std::string_view> kKeys = {
      Keyword(SolutionMethod::kMnr), Keyword(SolutionMethod::kSli), Keyword(SolutionMethod::kRfb),
      Keyword(SolutionMethod::kVrs), Keyword(SolutionMethod::kVrr), Keyword(SolutionMethod::kDim)};
  return kKeys;
}

std::string Int(int v) { return std::to_string(v); }

}  // namespace sao_internal

std::optional<SaoFlag> MatchSaoFlag(std::string_view word) {
  const int i = FindKeyword(word, FlagKeys());
  if (i < 0) return std::nullopt;
  return static_cast<SaoFlag>(i);
}

std::optional<SaoType> ToSaoType(SaoFlag flag) {
  if (flag == SaoFlag::kEnd || flag == SaoFlag::kNew) return std::nullopt;
  return static_cast<SaoType>(static_cast<int>(flag));
}

std::string_view Keyword(SaoFlag flag) { return FlagKeys()[static_cast<int>(flag)]; }

Ramp RampOf(int code) { return code > 0 ? Ramp::kUp : (code < 0 ? Ramp::kDown : Ramp::kHold); }

// ---------------------------------------------------------------------------------------------
// The record table

namespace sao_internal {

const std::vector<std::string_view>& OptionKeys() {
  static const std::vector<std::string_view> kKeys = {
      "CURR", "FIX",  "FREE", "IMPA", "INIT", "KEEP", "LOAD", "LVAR", "MOVE", "OUTP", "PAYO",
      "SAVE", "SBUO", "SOLU", "STEP", "SURF", "TIME", "WIND", "MSOL", "FSOL", "SPEC", "EXTE",
      "RESU", "HEAD", "RAND", "REGU", "DONE", "CONF", "ANCH", "BUOY", "LINE", "BFAC"};
  return kKeys;
}

std::string_view Name(int key) { return OptionKeys()[key]; }

bool AllowedMethod(SaoType type, SolutionMethod m) {
  // SOLU word 2 (7.1.14): MNR, SLI, RFB, VRS, VRR static only, DIM dynamic only. RFB is also
  // accepted in DYN, where it selects the implicit Newmark integration.
  if (type == SaoType::kDyn) return m == SolutionMethod::kDim || m == SolutionMethod::kRfb;
  return m != SolutionMethod::kDim;
}

std::string ExpectedMethods(SaoType type) {
  return type == SaoType::kDyn ? "DIM or RFB" : "MNR, SLI, RFB, VRS or VRR";
}

void WordWarning(Diagnostics* d, const RawRecord& raw, const std::string& label, int word,
                 std::string_view name, const std::string& what) {
  std::string p = label + ", word " + std::to_string(word);
  if (!name.empty()) p += " (" + std::string(name) + ")";
  d->Warning(WordPos(raw, word), p + ": " + what);
}

void RecordWarning(Diagnostics* d, SourcePos pos, const std::string& label,
                   const std::string& what) {
  d->Warning(pos, label + ": " + what);
}

}  // namespace sao_internal

namespace {

// Problem definition keywords (section 6.0). LINE is also a CHEK request; NODE, SHIP and TENS
// are also RAND line types: the context decides first.
const std::vector<std::string_view>& ProblemKeys() {
  static const std::vector<std::string_view> kKeys = {
      "REST", "PROB", "BLOC", "BODY", "ELEM", "FLOW", "FLUI", "INVE", "LIMI",
      "LINE", "LLOC", "MATE", "NODE", "SHIP", "STRU", "TENS", "TFUN"};
  return kKeys;
}

// Which records each SAO type accepts, with the reason a record is refused ("" = accepted).
// Readings of the manual:
//  - Section 7.1 lists the same 18 records for DEAD, LIVE, TSSS and DYN, but its record
//    descriptions restrict several:
//    PAYO (7.1.11), TIME (7.1.17), INIT (7.1.5), IMPA (7.1.4) and SBUO (7.1.13) are time-domain
//    data: DYN and TSSS only (payout rates, time steps, initial velocities, impact and surface
//    motion all need a time axis).
//    STEP (7.1.15) is "solution step-size data (static solutions)": DEAD, LIVE, TSSS (each TSSS
//    time step is a static solution) and FREQ's implied LIVE; not DYN, which steps by TIME.
//    CURR, SURF and WIND are refused in DEAD: "the only loads used in a DEAD SAO are the
//    internally calculated gravity loads and point loads defined in LOAD" (7.1.8 note 2), so
//    SEADYN would have ignored them silently.
//    KEEP (7.1.6) belongs to the 7.1 set only.
//  - MODE takes only MSOL, FIX, FREE and MOVE (7.2).
//  - FREQ takes OUTP, SAVE, SOLU and STEP (level 1), FSOL, SPEC, EXTE, RESU (level 2) and the
//    HEAD sets with RAND, REGU and DONE (7.3). Section 7.2 mentions FIX, FREE and MOVE being
//    "the same as for DEAD, LIVE, TSSS, FREQ and DYN", but 7.3 enumerates FREQ's records
//    without them: we follow 7.3 and refuse them in FREQ.
//  - CHEK takes CONF, ANCH, BUOY, LINE and DONE (7.4), and our extension BFAC.
std::string Refusal(SaoType type, int key) {
  // Records of another data set first: the same reason wherever they appear.
  const bool set71 = type == SaoType::kDead || type == SaoType::kLive || type == SaoType::kTsss ||
                     type == SaoType::kDyn;
  if (key == kMsol && type != SaoType::kMode) return "MSOL is a MODE record, section 7.2.1";
  if (key >= kFsol && key <= kRegu && type != SaoType::kFreq) {
    static const char* const kSections[] = {"7.3.1", "7.3.2", "7.3.3", "7.3.4",
                                            "7.3.5", "7.3.6", "7.3.7"};
    return std::string(Name(key)) + " is a FREQ record, section " + kSections[key - kFsol];
  }
  if (key == kDone && type != SaoType::kFreq && type != SaoType::kChek) {
    return "DONE ends FREQ and CHEK record strings, sections 7.3.8 and 7.4.2";
  }
  if (key == kConf && type != SaoType::kChek) return "CONF is a CHEK record, section 7.4.1";
  if (key == kBfac && type != SaoType::kChek) {
    return "BFAC is a CHEK record, this version's extension for the anchor bottom factors";
  }
  if ((key == kAnch || key == kBuoy) && type != SaoType::kChek) {
    return std::string(Name(key)) + " is a CHEK request, section 7.4.2";
  }
  if (key == kLine && type != SaoType::kChek) {
    return "LINE is a problem data keyword, section 6.11, or a CHEK request, section 7.4.2";
  }
  if (set71) {
    const bool time_domain = IsTimeDomain(type);
    switch (key) {
      case kPayo:
        return time_domain ? "" : "payout is for DYN and TSSS, section 7.1.11";
      case kTime:
        return time_domain ? "" : "time step data are for DYN and TSSS, section 7.1.17";
      case kInit:
        return time_domain ? "" : "initial velocities are for DYN and TSSS, section 7.1.5";
      case kImpa:
        return time_domain ? "" : "impact is for DYN and TSSS, section 7.1.4";
      case kSbuo:
        return time_domain ? "" : "surface body motion is for DYN and TSSS, section 7.1.13";
      case kStep:
        return type != SaoType::kDyn
                   ? ""
                   : "step-size data are for static solutions, section 7.1.15; DYN steps by TIME";
      case kCurr:
      case kSurf:
      case kWind:
        return type != SaoType::kDead
                   ? ""
                   : "DEAD applies only gravity and LOAD point loads, section 7.1.8 note 2";
      default:
        return "";
    }
  }
  if (type == SaoType::kMode) {
    if (key == kMsol || key == kFix || key == kFree || key == kMove) return "";
    return "a MODE subanalysis takes only MSOL, FIX, FREE and MOVE, section 7.2";
  }
  if (type == SaoType::kFreq) {
    if (key == kOutp || key == kSave || key == kSolu || key == kStep) return "";
    if (key >= kFsol && key <= kDone) return "";
    return "FREQ takes only OUTP, SAVE, SOLU and STEP of the section 7.1 records, section 7.3";
  }
  // CHEK
  if (key >= kConf || key == kDone) return "";
  return "a CHEK subanalysis takes only CONF, ANCH, BUOY, LINE and DONE, section 7.4, and "
         "this version's BFAC";
}

std::vector<std::string_view> AllowedKeys(SaoType type) {
  std::vector<std::string_view> keys;
  for (int k = 0; k < kKeyCount; ++k) {
    if (Refusal(type, k).empty()) keys.push_back(Name(k));
  }
  return keys;
}

// "A, B, C or D"
std::string JoinOr(const std::vector<std::string_view>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += (i + 1 == items.size()) ? " or " : ", ";
    out += items[i];
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Type-dependent checks, shared by the records of this SAO and the records kept from the
// previous one (these report through WordError on the record's raw words).

// Static SAOs read variation codes as ramps, DYN and TSSS as TFUN numbers.
enum class VariationUse {
  kLoad,    // LVAR ILF, CURR NFLVRY: static -1, 0, 1; time domain 0 or TFUN n
  kMotion,  // MOVE MVC: static 0, 1; time domain 0 or TFUN n
};

void CheckVariation(Diagnostics* d, const RawRecord& raw, const std::string& label, int word,
                    std::string_view name, int code, SaoType type, VariationUse use,
                    const char* section) {
  const std::string where = std::string(" in a ") + std::string(Keyword(type)) + " subanalysis";
  if (IsTimeDomain(type)) {
    if (code < 0) {
      WordError(d, raw, label, word, name,
                "variation code " + Int(code) + " is not allowed" + where +
                    " (expected 0 or a TFUN function number n > 0, section " + section + ")");
    }
    return;
  }
  const int low = use == VariationUse::kLoad ? -1 : 0;
  if (code < low || code > 1) {
    WordError(d, raw, label, word, name,
              "variation code " + Int(code) + " is not allowed" + where + " (expected " +
                  (use == VariationUse::kLoad ? "-1, 0 or 1" : "0 or 1") + ", section " + section +
                  ")");
  }
}

}  // namespace

namespace sao_internal {

void CheckCurr(Diagnostics* d, const CurrRecord& c, SaoType type, const std::string& label) {
  CheckVariation(d, c.raw, label, 4, "NFLVRY", c.variation, type, VariationUse::kLoad, "7.1.1");
}

void CheckLvar(Diagnostics* d, const LvarRecord& l, SaoType type, const std::string& label) {
  static const char* const kNames[] = {"ILF(1)", "ILF(2)", "ILF(3)"};
  for (int i = 0; i < 3; ++i) {
    CheckVariation(d, l.raw, label, 2 + i, kNames[i], l.load_set[i], type, VariationUse::kLoad,
                   "7.1.8");
  }
}

void CheckMove(Diagnostics* d, const MoveRecord& m, SaoType type, const std::string& label) {
  static const char* const kMc[] = {"MC(1)", "MC(2)", "MC(3)"};
  static const char* const kMvc[] = {"MVC(1)", "MVC(2)", "MVC(3)"};
  for (int i = 0; i < 3; ++i) {
    const MoveComponent& c = m.components[i];
    if (!IsTimeDomain(type) &&
        (c.motion == MotionCode::kVelocity || c.motion == MotionCode::kAcceleration)) {
      WordError(d, m.raw, label, 3 + 3 * i, kMc[i],
                std::string("motion code ") + Int(static_cast<int>(c.motion)) + " (" +
                    (c.motion == MotionCode::kVelocity ? "velocity" : "acceleration") +
                    ") is not allowed in a " + std::string(Keyword(type)) +
                    " subanalysis (expected 0 or 1; velocity and acceleration are for DYN and "
                    "TSSS, section 7.1.9)");
    }
    CheckVariation(d, m.raw, label, 4 + 3 * i, kMvc[i], c.variation, type, VariationUse::kMotion,
                   "7.1.9");
  }
}

// ---------------------------------------------------------------------------------------------
// Word helpers

// A code word that must be one of `allowed`; absent or zero reads as `def` (the reader's
// default rule). Returns the code, or `fallback` with an error naming the value and the
// allowed values.
int Code(RecordReader& r, int word, std::string_view name, std::string_view what,
         const std::vector<int>& allowed, const std::string& expected, int def, int fallback) {
  const int v = r.Int(word, name, def);
  for (int a : allowed) {
    if (v == a) return v;
  }
  r.Error(word, name,
          "invalid " + std::string(what) + " " + Int(v) + " (expected " + expected + ")");
  return fallback;
}

// A required positive node (or element, body) number.
int Required(RecordReader& r, int word, std::string_view name, const std::string& what) {
  const int v = r.IntOr(word, name, 0);
  if (v == 0) {
    r.Error(word, name, what + " must be given");
  } else if (v < 0) {
    r.Error(word, name, "expected a positive number, found " + Int(v));
    return 0;
  }
  return v;
}

int NonNegative(RecordReader& r, int word, std::string_view name, int def) {
  const int v = r.Int(word, name, def);
  if (v < 0) {
    r.Error(word, name, "expected a number >= 0, found " + Int(v));
    return def;
  }
  return v;
}

// NBEG (word w) / NEND / NINC: NEND defaults to NBEG, NINC to 1.
void NodeRange(RecordReader& r, int w, int first, int* last, int* inc) {
  *last = r.Int(w + 1, "NEND", first);
  *inc = r.Int(w + 2, "NINC", 1);
  if (*last < first) {
    r.Error(w + 1, "NEND",
            "the end node " + Int(*last) + " is less than the begin node NBEG " + Int(first));
    *last = first;
  }
  if (*inc < 0) {
    r.Error(w + 2, "NINC", "expected a positive node increment, found " + Int(*inc));
    *inc = 1;
  }
}

// FIX / FREE lists: CODE = NODE*10+I, words `from` to the last one written.
std::vector<NodeComponent> ComponentList(RecordReader& r, int from) {
  std::vector<NodeComponent> out;
  const int n = r.record().size();
  for (int w = from; w <= n; ++w) {
    const Word* word = r.record().Find(w);
    if (word == nullptr || word->empty()) {
      r.Error(w, "CODE", "expected a node component code NODE*10+I, found nothing");
      continue;
    }
    constexpr int kBad = std::numeric_limits<int>::min();
    const int code = r.IntOr(w, "CODE", kBad);
    if (code == kBad) continue;  // not an integer: reported by IntOr
    if (code <= 0) {
      r.Error(w, "CODE",
              "invalid node component code " + Int(code) +
                  " (expected NODE*10+I with NODE >= 1 and I = 1, 2 or 3)");
      continue;
    }
    const int dir = code % 10;
    if (dir < 1 || dir > 3) {
      r.Error(w, "CODE",
              "invalid node component code " + Int(code) + ": component " + Int(dir) +
                  " is not 1 (X), 2 (Y) or 3 (Z)");
      continue;
    }
    if (code / 10 < 1) {
      r.Error(w, "CODE", "invalid node component code " + Int(code) + ": node 0");
      continue;
    }
    out.push_back({code / 10, dir});
  }
  if (out.empty() && n < from) r.Warning(from, "CODE", "no node component codes given");
  return out;
}

}  // namespace sao_internal

// ---------------------------------------------------------------------------------------------
// SaoParser

SaoParser::SaoParser(SaoType type, SourcePos flag_pos, const Sao* previous, Diagnostics* diags)
    : previous_(previous), diags_(diags) {
  sao_.type = type;
  sao_.pos = flag_pos;
  sao_.method = DefaultMethod(type);
}

std::string SaoParser::Where() const {
  return " in a " + std::string(Keyword(sao_.type)) + " subanalysis";
}

std::string SaoParser::Label(std::string_view key) {
  int n = 1;
  bool found = false;
  for (auto& [k, count] : counts_) {
    if (k == key) {
      n = ++count;
      found = true;
      break;
    }
  }
  if (!found) counts_.emplace_back(std::string(key), 1);
  return std::string(Keyword(sao_.type)) + " subanalysis, " + RecordLabel(key, n);
}

void SaoParser::Add(RawRecord&& record) {
  ++records_;
  const Word* first = record.Find(1);
  const bool keyword = first != nullptr && first->kind == WordKind::kAlpha && !first->empty();

  // Inside a FREQ RAND or REGU string the lines have their own form.
  if (sao_.type == SaoType::kFreq && string_ != FreqString::kNone) {
    if (keyword) {
      const std::string w = Upper(first->text);
      if (MatchesKeyword(w, "DONE")) {
        string_ = FreqString::kNone;
        return;
      }
      if (MatchesKeyword(w, "RAND") || MatchesKeyword(w, "REGU") || MatchesKeyword(w, "HEAD")) {
        string_ = FreqString::kNone;  // and fall through: the record starts something new
      } else {
        AddFreqLine(std::move(record));
        return;
      }
    } else {
      AddFreqLine(std::move(record));
      return;
    }
  }

  if (!keyword) {
    // A numeric record after a refused or unknown keyword is taken as its data.
    if (skipping_data_ && (first == nullptr || first->kind == WordKind::kNumber)) return;
    diags_->Error(record.pos, std::string(Keyword(sao_.type)) +
                                  " subanalysis: record without a keyword (word 1 is " +
                                  DescribeWord(first) +
                                  "; SAO records start with their keyword, section 7.0)");
    return;
  }
  skipping_data_ = false;

  const std::string word = Upper(first->text);
  const int key = FindKeyword(word, OptionKeys());
  if (key < 0) {
    if (sao_.type == SaoType::kFreq && freq_level_ >= 2 &&
        (MatchesKeyword(word, "NODE") || MatchesKeyword(word, "SHIP") ||
         MatchesKeyword(word, "TENS"))) {
      diags_->Error(first->pos, "FREQ subanalysis: INVALID CALCULATION OPTION '" + word + "' (a " +
                                    word.substr(0, 4) +
                                    " request must follow a RAND record; expected RAND, REGU, "
                                    "DONE or HEAD, section 7.3)");
      return;
    }
    const int problem = FindKeyword(word, ProblemKeys());
    if (problem >= 0) {
      const std::string k(ProblemKeys()[problem]);
      diags_->Error(first->pos, k + " is not allowed" + Where() + " (" + k +
                                    " is a problem data keyword, section 6; problem data come "
                                    "before the first subanalysis flag)");
      skipping_data_ = true;
      return;
    }
    std::vector<std::string_view> candidates = AllowedKeys(sao_.type);
    std::string suggestion = SuggestKeyword(word, candidates);
    if (suggestion.empty()) suggestion = SuggestKeyword(word, FlagKeys());
    std::string hint =
        suggestion.empty() ? "expected " + JoinOr(candidates) : "did you mean " + suggestion + "?";
    diags_->Error(first->pos,
                  "unknown keyword '" + first->text + "'" + Where() + " (" + hint + ")");
    skipping_data_ = true;
    return;
  }

  const std::string refusal = Refusal(sao_.type, key);
  if (!refusal.empty()) {
    diags_->Error(first->pos,
                  std::string(Name(key)) + " is not allowed" + Where() + " (" + refusal + ")");
    skipping_data_ = true;
    return;
  }

  if (key == kKeep) {
    Keep(record);
    return;
  }
  if (sao_.type == SaoType::kChek) {
    AddCheck(std::move(record), key);
    return;
  }
  AddOption(std::move(record), key);
}

void SaoParser::Keep(const RawRecord& record) {
  const std::string label = Label("KEEP");
  RecordReader r(record, label, 1, diags_);
  if (records_ != 1) {
    r.RecordError("KEEP must be the first record of the subanalysis (section 7.1.6 note 2)");
    return;
  }
  if (previous_ == nullptr) {
    r.RecordError("there is no preceding subanalysis in this problem to keep data from");
    return;
  }
  sao_.keep = true;
  const Sao& p = *previous_;
  const SaoType t = sao_.type;
  // Copies one kind of record when this SAO accepts it; otherwise warns that it is not kept.
  auto keep = [&](int key, bool present, auto copy) {
    if (!present) return;
    const std::string refusal = Refusal(t, key);
    if (refusal.empty()) {
      copy();
      kept_.push_back(key);
      return;
    }
    RecordWarning(diags_, record.pos, label,
                  "the " + std::string(Name(key)) + " data of the preceding " +
                      std::string(Keyword(p.type)) + " subanalysis are not kept (" +
                      std::string(Name(key)) + " is not allowed" + Where() + ": " + refusal + ")");
  };
  keep(kCurr, p.curr.has_value(), [&] { sao_.curr = p.curr; });
  keep(kFix, !p.fixity.empty(), [&] { sao_.fixity = p.fixity; });
  keep(kImpa, !p.impa.empty(), [&] { sao_.impa = p.impa; });
  keep(kInit, !p.init.empty(), [&] { sao_.init = p.init; });
  keep(kLoad, !p.load.empty(), [&] { sao_.load = p.load; });
  keep(kLvar, p.lvar.has_value(), [&] { sao_.lvar = p.lvar; });
  keep(kMove, !p.move.empty(), [&] { sao_.move = p.move; });
  keep(kOutp, p.outp.has_value(), [&] { sao_.outp = p.outp; });
  keep(kPayo, !p.payo.empty(), [&] { sao_.payo = p.payo; });
  keep(kSave, p.save.has_value(), [&] { sao_.save = p.save; });
  keep(kSbuo, !p.sbuo.empty(), [&] { sao_.sbuo = p.sbuo; });
  keep(kSolu, p.solu.has_value(), [&] { sao_.solu = p.solu; });
  keep(kStep, p.step.has_value(), [&] { sao_.step = p.step; });
  keep(kSurf, p.surf.has_value(), [&] { sao_.surf = p.surf; });
  keep(kTime, p.time.has_value(), [&] { sao_.time = p.time; });
  keep(kWind, p.wind.has_value(), [&] { sao_.wind = p.wind; });
  keep(kMsol, p.msol.has_value(), [] {});
  keep(kFsol, p.fsol.has_value(), [] {});
  keep(kSpec, p.spec.has_value(), [] {});
  keep(kExte, p.exte.has_value(), [] {});
  keep(kResu, p.resu.has_value(), [] {});
  keep(kHead, !p.headings.empty(), [] {});
  keep(kConf, p.conf.has_value(), [] {});
  if (!p.checks.empty() || !p.bottom_factors.empty()) {
    RecordWarning(diags_, record.pos, label,
                  "the CHEK requests of the preceding CHEK subanalysis are not kept");
  }
  kept_moves_ = sao_.move.size();
}

std::string SaoParser::LastLabel(int key) const {
  const std::string prefix = std::string(Keyword(sao_.type)) + " subanalysis, ";
  if (Kept(key)) return prefix + "kept " + std::string(Name(key)) + " record";
  int n = 0;
  for (const auto& [k, count] : counts_) {
    if (k == Name(key)) n = count;
  }
  return prefix + RecordLabel(Name(key), n);
}

bool SaoParser::Kept(int key) const {
  for (int k : kept_) {
    if (k == key) return true;
  }
  return false;
}

void SaoParser::Replace(int key, bool present, const std::string& label, SourcePos pos) {
  if (!present) return;
  if (Kept(key)) {
    for (std::size_t i = 0; i < kept_.size(); ++i) {
      if (kept_[i] == key) {
        kept_.erase(kept_.begin() + static_cast<std::ptrdiff_t>(i));
        break;
      }
    }
    return;
  }
  // A second single-valued record in the same SAO: SEADYN overwrote its variables.
  int n = 0;
  for (const auto& [k, count] : counts_) {
    if (k == Name(key)) n = count;
  }
  diags_->Warning(pos, label + ": replaces " + RecordLabel(Name(key), n - 1) + " (the last " +
                           std::string(Name(key)) + " record is used)");
}
Sao SaoParser::Finish() {
  const SaoType t = sao_.type;
  const std::string prefix = std::string(Keyword(t)) + " subanalysis";
  Diagnostics* d = diags_;

  // Records kept from the previous SAO meet this SAO's type rules too.
  const std::string kept = prefix + ", kept ";
  if (sao_.curr && Kept(kCurr)) CheckCurr(d, *sao_.curr, t, kept + "CURR record");
  if (sao_.lvar && Kept(kLvar)) CheckLvar(d, *sao_.lvar, t, kept + "LVAR record");
  for (std::size_t i = 0; i < kept_moves_ && i < sao_.move.size(); ++i) {
    CheckMove(d, sao_.move[i], t, kept + "MOVE record");
  }

  // The solution method.
  sao_.method = DefaultMethod(t);
  if (sao_.solu && sao_.solu->method) {
    const SolutionMethod m = *sao_.solu->method;
    if (AllowedMethod(t, m)) {
      sao_.method = m;
    } else {
      // Only a kept SOLU can get here: this SAO's own SOLU was checked when read.
      WordError(d, sao_.solu->raw, kept + "SOLU record", 2, "SOPTN",
                "solution method " + std::string(Keyword(m)) + " is not allowed in a " +
                    std::string(Keyword(t)) + " subanalysis (expected " + ExpectedMethods(t) + ")");
    }
  }

  if (sao_.time && sao_.time->dtu && sao_.method == SolutionMethod::kDim) {
    WordWarning(d, sao_.time->raw, LastLabel(kTime), 5, "DTU",
                "the update time should be left to default for DIM solutions (section 7.1.17)");
  }
  if (IsTimeDomain(t) && !sao_.time) {
    d->Error(sao_.pos, prefix +
                           ": a TIME record giving the final time TMAX is required "
                           "(section 7.1.17)");
  }
  if (t == SaoType::kFreq) {
    if (!sao_.spec) {
      d->Error(sao_.pos, prefix + ": a SPEC record is required (section 7.3)");
    }
    if (sao_.headings.empty()) {
      d->Warning(sao_.pos, prefix +
                               ": no HEAD record, so no responses are calculated (section "
                               "7.3.5)");
    }
    for (std::size_t i = 0; i < sao_.headings.size(); ++i) {
      const Heading& h = sao_.headings[i];
      if (h.random.empty() && h.regular.empty()) {
        d->Warning(h.raw.pos, prefix + ", " + RecordLabel("HEAD", static_cast<int>(i) + 1) +
                                  ": no RAND or REGU requests");
      }
    }
  }
  return std::move(sao_);
}

}  // namespace seadyn::deck
