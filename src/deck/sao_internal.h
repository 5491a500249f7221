#pragma once
/// \file
/// Shared pieces of the SAO record parsers (sao_records.cc, sao_option_records.cc,
/// sao_check_records.cc): the option keyword table, the type-dependent checks and the word
/// helpers. Not installed.

#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "seadyn/deck/record_reader.h"
#include "seadyn/deck/sao_records.h"

namespace seadyn::deck::sao_internal {

std::string Int(int v);

/// The SOLU methods, in SolutionMethod order.
const std::vector<std::string_view>& MethodKeys();

// Every SAO option keyword, in this order (Key indexes OptionKeys()).
enum Key {
  kCurr,
  kFix,
  kFree,
  kImpa,
  kInit,
  kKeep,
  kLoad,
  kLvar,
  kMove,
  kOutp,
  kPayo,
  kSave,
  kSbuo,
  kSolu,
  kStep,
  kSurf,
  kTime,
  kWind,  // section 7.1
  kMsol,  // 7.2
  kFsol,
  kSpec,
  kExte,
  kResu,
  kHead,
  kRand,
  kRegu,
  kDone,  // 7.3
  kConf,
  kAnch,
  kBuoy,
  kLine,  // 7.4
  kBfac,  // CHEK bottom factors: this version's extension (doc/extensions.md)
  kKeyCount
};

/// The SAO option keywords, indexed by Key.
const std::vector<std::string_view>& OptionKeys();
std::string_view Name(int key);

/// Whether solution method `m` may be used in a `type` subanalysis, and the methods that may.
bool AllowedMethod(SaoType type, SolutionMethod m);
std::string ExpectedMethods(SaoType type);

void WordWarning(Diagnostics* d, const RawRecord& raw, const std::string& label, int word,
                 std::string_view name, const std::string& what);
void RecordWarning(Diagnostics* d, SourcePos pos, const std::string& label,
                   const std::string& what);

constexpr int kUnlimited = std::numeric_limits<int>::max();

// Type-dependent checks, shared by the records of this SAO and the records kept from the
// previous one (these report through WordError on the record's raw words).
void CheckCurr(Diagnostics* d, const CurrRecord& c, SaoType type, const std::string& label);
void CheckLvar(Diagnostics* d, const LvarRecord& l, SaoType type, const std::string& label);
void CheckMove(Diagnostics* d, const MoveRecord& m, SaoType type, const std::string& label);

// A code word that must be one of `allowed`; absent or zero reads as `def` (the reader's
// default rule). Returns the code, or `fallback` with an error naming the value and the
// allowed values.
int Code(RecordReader& r, int word, std::string_view name, std::string_view what,
         const std::vector<int>& allowed, const std::string& expected, int def, int fallback);
// A required positive node (or element, body) number.
int Required(RecordReader& r, int word, std::string_view name, const std::string& what);
int NonNegative(RecordReader& r, int word, std::string_view name, int def = 0);
// NBEG (word w) / NEND / NINC: NEND defaults to NBEG, NINC to 1.
void NodeRange(RecordReader& r, int w, int first, int* last, int* inc);
// FIX / FREE lists: CODE = NODE*10+I, words `from` to the last one written.
std::vector<NodeComponent> ComponentList(RecordReader& r, int from);

// Parses `rec` with a RecordReader, then moves it into the result's `raw`.
template <typename T, typename F>
T Parse(RawRecord&& rec, const std::string& label, int max_words, Diagnostics* d, F fill) {
  T out;
  {
    RecordReader r(rec, label, max_words, d);
    fill(r, out);
  }
  out.raw = std::move(rec);
  return out;
}

}  // namespace seadyn::deck::sao_internal
