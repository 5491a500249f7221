#pragma once
/// \file
/// Typed access to the words of one raw record, with the manual's defaults and exact
/// diagnostics naming the record, the word number and the variable:
///   `deck.sdn:12:7: error: ELEM record 3, word 2 (IT1): expected an integer, found '10.2'`
///
/// Default rule (SEADYN's free-field reader cannot tell a blank word from a zero one, since
/// repeated delimiters produce zeros): a word's default applies when the word is not given or
/// is zero. Every typed record parser uses this class, so the rule holds everywhere.

#include <string>
#include <string_view>
#include <vector>

#include "seadyn/common/text.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/tokenizer.h"

namespace seadyn::deck {

class RecordReader {
 public:
  /// `label` names the record in messages, e.g. "ELEM record 3" or "SOLU record".
  /// `max_words` is the number of words the record's table defines: a word written beyond it
  /// is an error (for SAO option records, word 1 is the keyword and counts as a word).
  RecordReader(const RawRecord& record, std::string label, int max_words, Diagnostics* diags);
  /// The same with the label "<keyword> record <ordinal>" built only when a message needs it
  /// (the reader's hot path: no allocation per record).
  RecordReader(const RawRecord& record, std::string_view keyword, int ordinal, int max_words,
               Diagnostics* diags);

  /// True when word `word` was written (even as an explicit zero) and is not an empty word.
  bool Given(int word) const;
  /// True when word `word` is given and nonzero (numbers) or non-empty (alpha/strings).
  bool Nonzero(int word) const;

  /// A real number; absent or zero gives `def`. An alphanumeric word is an error (returns def).
  double Real(int word, std::string_view name, double def = 0.0);
  /// An integer; absent or zero gives `def`. A non-integral number (`10.2`) or an
  /// alphanumeric word is an error (returns def).
  int Int(int word, std::string_view name, int def = 0);
  /// Like Int, but an explicit zero stays zero (for codes where 0 differs from the default).
  int IntOr(int word, std::string_view name, int when_absent);
  /// Like Real, but an explicit zero stays zero.
  double RealOr(int word, std::string_view name, double when_absent);
  /// An alphanumeric or string word, upper-cased when unquoted; empty when absent. A number
  /// gives its text (so a label like 123 is kept).
  std::string Alpha(int word, std::string_view name);

  /// Reports an error about word `word` (or the record when the word is absent).
  void Error(int word, std::string_view name, const std::string& what);
  /// Reports an error about the record as a whole.
  void RecordError(const std::string& what);
  void Warning(int word, std::string_view name, const std::string& what);

  /// Source position of word `word`, or of the record when it was not written.
  SourcePos PosOf(int word) const;
  const RawRecord& record() const { return record_; }
  const std::string& label() const;
  Diagnostics* diags() const { return diags_; }

 private:
  std::string Prefix(int word, std::string_view name) const;

  void CheckWordCount(int max_words);

  const RawRecord& record_;
  std::string_view keyword_;  ///< with ordinal_: the lazily built label
  int ordinal_ = 0;
  mutable std::string label_;
  Diagnostics* diags_;
};

/// A record's word `position` text for messages: `'10.2'`, or "nothing" when absent.
std::string DescribeWord(const Word* word);

/// "ELEM record 12": the label of data record `ordinal` (1-based within its data set).
std::string RecordLabel(std::string_view keyword, int ordinal);

/// Position of word `word` of `record`, or of the record when that word was not written.
SourcePos WordPos(const RawRecord& record, int word);

/// Reports `label, word N (NAME): what` at the word's position (used after parsing, e.g. by
/// the model builder: "ELEM record 12, word 3 (IT2): node 105 is not defined").
void WordError(Diagnostics* diags, const RawRecord& record, std::string_view label, int word,
               std::string_view name, const std::string& what);

using common::NotDeclared;

/// The errors found when a subanalysis is set up against its model (a LOAD node that does not
/// exist, a TFUN that is not defined, ...): each goes to the Diagnostics (may be null) at the
/// record's word and to `messages` (may be null; a failed Summary's).
class SetupErrors {
 public:
  SetupErrors(Diagnostics* diags, std::vector<std::string>* messages)
      : diags_(diags), messages_(messages) {}

  /// "<label>, word N (NAME): what" at the word (no " (NAME)" when `name` is null or empty).
  void Word(const RawRecord& raw, const std::string& label, int word, const char* name,
            const std::string& what);
  /// "<label>: what" at the record.
  void Record(const RawRecord& raw, const std::string& label, const std::string& what);
  /// `text`, not tied to a record.
  void General(const std::string& text);
  bool any() const { return count_ > 0; }

 private:
  void Add(const std::string& text);

  Diagnostics* diags_;
  std::vector<std::string>* messages_;
  int count_ = 0;
};

}  // namespace seadyn::deck
