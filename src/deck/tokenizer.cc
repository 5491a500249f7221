// The free-field tokenizer (User's Manual section 5, title records section 6.1).
//
// Readings of the manual taken here (doc/readings.md, section 5):
//  - Records. `$`/`;` end a record; two adjacent ones end it and make the rest of the line a
//    comment tail. After a terminator, a line rest that is blank or a `*` comment belongs to
//    the record just ended (`BLOC;  *comment` gives BLOC the comment). A record without words
//    produces nothing (its comment, if any, is listed in comments()).
//  - Delimiters. A comma that follows a word (with or without blanks between) is that word's
//    delimiter; a comma that follows another comma, or starts a record, produces an empty
//    word (number 0, empty text, positioned at the comma). A comma followed by a terminator or
//    `*` produces no word.
//  - Continuation. A record whose last delimiter on a line is a comma (only blanks after it)
//    continues on the next line; word numbering continues. Blank lines and column-1 comment
//    lines in between are skipped (comment lines are still listed). A `(` line there is an
//    error (the manual requires the previous record to be terminated); the record ends and the
//    block is read. The deck ending after such a comma is a warning. `1,2, *note` is not a
//    continuation: `*` ends the record ("anywhere on a record will terminate it"); a warning
//    says so.
//  - W flags. Word 1 of a record is never checked. After it, a token is split at its first W
//    (or w, for lower-case decks) when the part before it is empty or a valid number and the
//    part after it is all digits: `W6`, `1.5W6` (1.5 is a word, then the jump). `W`, `1.5W`
//    (no number), `W0` and numbers above kMaxWordPosition are errors; the flag is ignored. Any
//    other token holding a W is an ordinary (alphanumeric) word: `SLOW`, `WAVE`, `W6X`,
//    `SLOW6`. A flag takes the place of a word for the delimiter rules (`W6,1`: 1 is word 6).
//  - Strings. `'` starts a string anywhere (it also ends an unquoted word before it); the text
//    runs to the next `'`, taken as written. A string running past the end of a line continues
//    on the next line, whatever that line holds; the line break, with the blanks at the end of
//    one line and the start of the next, reads as one blank. The deck ending inside a string
//    is an error at the opening apostrophe; the record keeps the text read.
//  - Title set. Title lines are read raw (`(`, `*` and `'` are text) up to the first line
//    holding `$` or `;`; text before it is the heading. Blank lines are skipped and column-1
//    `$ ; *` lines are comment lines (so a deck may start with comments). The text after the
//    terminator starts the next record; after a double terminator it is a comment.
//  - Fixed block. `(` in column 1 of a line at a record boundary starts it, `)` in column 1
//    ends it; other text on those lines is ignored with a warning. Lines between are kept
//    verbatim (only a CR before the newline is dropped). A second block is an error and its
//    lines are skipped; an unclosed block is an error (its lines are kept); a `)` line outside a
//    block is an error.
//  - Long lines. A line whose text (trailing blanks ignored) passes column 80 is read whole
//    with a warning at column 81; columns count bytes, a tab is one column. Comment lines get
//    no warning.
//  - Numbers. Syntax checked first (ParseFortranNumber), then std::from_chars on a copy with D
//    exponents turned into E. A number too large for a double is not a number (the word is
//    alphanumeric, so whoever needs a number reports it); one too small reads as zero.
//  - Stored text. Titles and comment tails are trimmed of blanks; comment lines are listed from
//    the comment flag to the end of the line, trailing blanks dropped. Case is kept as written.

#include "seadyn/deck/tokenizer.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cstring>
#include <string>
#include <system_error>

namespace seadyn::deck {
namespace {

constexpr std::size_t kNpos = std::string_view::npos;
/// Last column of a SEADYN card image.
constexpr std::size_t kCardColumns = 80;
/// Largest word number a W flag may name (records have at most a few dozen words).
constexpr int kMaxWordPosition = 9999;
/// Text of the W-flag range in messages.
constexpr const char* kFlagRange = "(expected W<n> with n from 1 to 9999)";

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool IsTerminator(char c) { return c == '$' || c == ';'; }
bool IsCommentFlag(char c) { return c == '$' || c == ';' || c == '*'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsW(char c) { return c == 'W' || c == 'w'; }
/// Characters that end an unquoted word.
bool EndsWord(char c) { return IsBlank(c) || c == ',' || IsTerminator(c) || c == '*' || c == '\''; }

std::string_view TrimLeft(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && IsBlank(s[i])) ++i;
  return s.substr(i);
}

std::string_view TrimRight(std::string_view s) {
  std::size_t n = s.size();
  while (n > 0 && IsBlank(s[n - 1])) --n;
  return s.substr(0, n);
}

std::string_view Trim(std::string_view s) { return TrimRight(TrimLeft(s)); }

bool IsBlankText(std::string_view s) { return TrimLeft(s).empty(); }

bool AllDigits(std::string_view s) {
  for (char c : s) {
    if (!IsDigit(c)) return false;
  }
  return true;
}

/// 1-based column of a 0-based index (saturating; lines are never that long in practice).
int Column(std::size_t index) {
  return index >= static_cast<std::size_t>(INT_MAX) ? INT_MAX : static_cast<int>(index) + 1;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Numbers.

bool ParseFortranNumber(std::string_view text, double* value) {
  const std::size_t n = text.size();
  std::size_t i = 0;
  bool negative = false;
  if (i < n && (text[i] == '+' || text[i] == '-')) {
    negative = text[i] == '-';
    ++i;
  }
  const std::size_t mantissa_begin = i;
  std::size_t digits = 0;
  bool point = false;
  bool significant = false;      // a nonzero digit was seen
  long long integer_sig = 0;     // significant digits before the point (capped)
  long long fraction_zeros = 0;  // zeros after the point before the first nonzero digit (capped)
  unsigned long long integer_value = 0;  // exact value for short integers
  for (; i < n; ++i) {
    const char c = text[i];
    if (IsDigit(c)) {
      ++digits;
      if (!point) {
        if (significant || c != '0') {
          significant = true;
          if (integer_sig < 1000000) ++integer_sig;
        }
        if (digits <= 15) integer_value = integer_value * 10 + static_cast<unsigned>(c - '0');
      } else if (!significant) {
        if (c == '0') {
          if (fraction_zeros < 1000000) ++fraction_zeros;
        } else {
          significant = true;
        }
      }
    } else if (c == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (digits == 0) return false;
  long long exponent = 0;
  bool has_exponent = false;
  if (i < n && (text[i] == 'E' || text[i] == 'e' || text[i] == 'D' || text[i] == 'd')) {
    has_exponent = true;
    ++i;
    bool exponent_negative = false;
    if (i < n && (text[i] == '+' || text[i] == '-')) {
      exponent_negative = text[i] == '-';
      ++i;
    }
    const std::size_t exponent_begin = i;
    while (i < n && IsDigit(text[i])) {
      if (exponent < 1000000) exponent = exponent * 10 + (text[i] - '0');
      ++i;
    }
    if (i == exponent_begin) return false;
    if (exponent_negative) exponent = -exponent;
  }
  if (i != n) return false;

  // Fast path: a plain integer of at most 15 digits is exact in a double.
  if (!point && !has_exponent && digits <= 15) {
    const double v = static_cast<double>(integer_value);
    *value = negative ? -v : v;
    return true;
  }

  // std::from_chars takes no '+' and no D exponent: parse a copy.
  const std::size_t copy_begin = negative ? mantissa_begin - 1 : mantissa_begin;
  const std::size_t length = n - copy_begin;
  char small[64];
  std::string large;
  char* buffer = small;
  if (length > sizeof(small)) {
    large.resize(length);
    buffer = large.data();
  }
  std::memcpy(buffer, text.data() + copy_begin, length);
  for (std::size_t k = 0; k < length; ++k) {
    if (buffer[k] == 'D' || buffer[k] == 'd') buffer[k] = 'E';
  }
  double v = 0.0;
  const std::from_chars_result r =
      std::from_chars(buffer, buffer + length, v, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range) {
    // Decimal exponent of the first significant digit decides overflow or underflow.
    const long long magnitude =
        (integer_sig > 0 ? integer_sig - 1 : -(fraction_zeros + 1)) + exponent;
    if (magnitude > 0) return false;  // too large for a double
    *value = negative ? -0.0 : 0.0;
    return true;
  }
  if (r.ec != std::errc() || r.ptr != buffer + length) return false;
  *value = v;
  return true;
}

// ---------------------------------------------------------------------------------------------
// Records.

const Word* RawRecord::Find(int position) const {
  for (auto it = words.rbegin(); it != words.rend(); ++it) {
    if (it->position == position) return &*it;
  }
  return nullptr;
}

int RawRecord::size() const {
  int highest = 0;
  for (const Word& w : words) highest = std::max(highest, w.position);
  return highest;
}

// ---------------------------------------------------------------------------------------------
// The scanner: the tokenizer's algorithms over references to its state (the public header
// stays free of implementation details).

namespace {

class Scanner {
 public:
  Scanner(std::string_view text, Diagnostics* diags, std::vector<ListedLine>& comments,
          FixedBlock& fixed_block, std::size_t& offset, int& line_number, std::string_view& line,
          std::size_t& column, bool& in_line, bool& truncated)
      : text_(text),
        diags_(diags),
        comments_(comments),
        fixed_block_(fixed_block),
        offset_(offset),
        line_number_(line_number),
        line_(line),
        column_(column),
        in_line_(in_line),
        truncated_(truncated) {}

  bool ReadTitleSet(std::vector<ListedLine>* titles);
  bool Next(RawRecord* record);

 private:
  bool has_fixed_block() const { return fixed_block_.pos.line > 0; }
  /// Loads the next line (CR before the newline dropped); false at the end of the text.
  bool LoadLine();
  /// Puts the current line back, so that the next LoadLine() reads it again.
  void UnreadLine();
  /// Marks the current line as used up.
  void EndLine();
  /// Warns when the current line's text passes column 80.
  void WarnIfLong();
  /// Scans one record from the cursor; the record ends with no words when there was none.
  void ScanRecord(RawRecord* record);
  /// Loads the line a record continues on; false when the record ends instead.
  bool ContinueRecord(SourcePos comma);
  void ScanString(RawRecord* record, int position);
  void AddToken(RawRecord* record, std::string_view token, std::size_t column, int* position,
                bool flags_checked);
  void AddWord(RawRecord* record, std::string_view token, std::size_t column, int position);
  /// The rest of the line after `flag_column` is the record's comment.
  void TakeComment(RawRecord* record, std::size_t flag_column);
  /// Reads the block whose `(` line is the current line.
  void ReadFixedBlock();

  std::string_view text_;
  Diagnostics* diags_;
  std::vector<ListedLine>& comments_;
  FixedBlock& fixed_block_;
  std::size_t& offset_;
  int& line_number_;
  std::string_view& line_;
  std::size_t& column_;
  bool& in_line_;
  bool& truncated_;
};

// Line handling.

bool Scanner::LoadLine() {
  if (offset_ >= text_.size()) return false;
  const std::size_t newline = text_.find('\n', offset_);
  const std::size_t end = newline == kNpos ? text_.size() : newline;
  line_ = text_.substr(offset_, end - offset_);
  if (!line_.empty() && line_.back() == '\r') line_.remove_suffix(1);
  offset_ = newline == kNpos ? text_.size() : newline + 1;
  if (line_number_ < INT_MAX) ++line_number_;
  column_ = 0;
  in_line_ = true;
  return true;
}

void Scanner::UnreadLine() {
  offset_ = static_cast<std::size_t>(line_.data() - text_.data());
  --line_number_;
  EndLine();
}

void Scanner::EndLine() {
  column_ = kNpos;
  in_line_ = false;
}

void Scanner::WarnIfLong() {
  const std::size_t length = TrimRight(line_).size();
  if (length <= kCardColumns) return;
  diags_->Warning({line_number_, Column(kCardColumns)},
                  "line is " + std::to_string(length) +
                      " columns long; SEADYN cards end at column 80, reading the whole line");
}

// ---------------------------------------------------------------------------------------------
// Title record set.

bool Scanner::ReadTitleSet(std::vector<ListedLine>* titles) {
  SourcePos first;
  while (true) {
    std::size_t from = 0;
    if (in_line_ && column_ < line_.size()) {
      from = column_;  // called in the middle of a line: its rest is the first candidate
    } else {
      if (!LoadLine()) break;
      if (!line_.empty() && IsCommentFlag(line_[0])) {
        comments_.push_back({line_number_, std::string(TrimRight(line_))});
        EndLine();
        continue;
      }
      if (!IsBlankText(line_)) WarnIfLong();
    }
    const std::string_view rest = line_.substr(from);
    if (IsBlankText(rest)) {
      EndLine();
      continue;
    }
    if (first.line == 0) {
      first = {line_number_, Column(from + (rest.size() - TrimLeft(rest).size()))};
    }
    std::size_t terminator = 0;
    while (terminator < rest.size() && !IsTerminator(rest[terminator])) ++terminator;
    titles->push_back({line_number_, std::string(Trim(rest.substr(0, terminator)))});
    if (terminator == rest.size()) {
      EndLine();
      continue;
    }
    column_ = from + terminator + 1;
    if (column_ < line_.size() && IsTerminator(line_[column_])) {
      const std::string_view tail = TrimRight(line_.substr(column_));
      comments_.push_back({line_number_, std::string(tail)});
      EndLine();
    } else if (IsBlankText(line_.substr(column_))) {
      EndLine();
    }
    return true;
  }
  EndLine();
  if (first.line == 0) {
    diags_->Error({},
                  "deck has no title record: it must start with a title record set whose "
                  "last record ends with $ or ;");
  } else {
    diags_->Error(first,
                  "deck ends inside the title record set: the last title record must "
                  "end with $ or ;");
  }
  return false;
}

// ---------------------------------------------------------------------------------------------
// Data records.

bool Scanner::Next(RawRecord* record) {
  record->words.clear();
  record->comment.clear();
  record->pos = {};
  while (true) {
    if (!in_line_) {
      if (!LoadLine()) return false;
      if (IsBlankText(line_)) {
        EndLine();
        continue;
      }
      const char first = line_[0];
      if (IsCommentFlag(first)) {
        comments_.push_back({line_number_, std::string(TrimRight(line_))});
        EndLine();
        continue;
      }
      if (first == '(') {
        ReadFixedBlock();
        continue;
      }
      if (first == ')') {
        diags_->Error({line_number_, 1},
                      "')' in column 1 ends a fixed-format block, but no block is open (a block "
                      "starts with a line holding '(' in column 1)");
        EndLine();
        continue;
      }
      WarnIfLong();
    }
    ScanRecord(record);
    if (!record->words.empty()) return true;
    record->comment.clear();
    record->pos = {};
  }
}

void Scanner::ScanRecord(RawRecord* record) {
  // Where the scan stands with respect to delimiters: a comma at kStart or kAfterComma makes
  // an empty word; after a word (kAfterWord) it is that word's delimiter.
  enum class Delim { kStart, kAfterWord, kAfterComma };
  Delim delim = Delim::kStart;
  int position = 1;            // word number of the next word
  bool flags_checked = false;  // word 1 of a record is not checked for W flags
  SourcePos last_comma;
  while (true) {
    if (!in_line_ || column_ >= line_.size()) {
      if (in_line_ && delim == Delim::kAfterComma) {
        if (ContinueRecord(last_comma)) continue;
        return;
      }
      EndLine();
      return;
    }
    const char c = line_[column_];
    if (IsBlank(c)) {
      ++column_;
      continue;
    }
    if (record->words.empty() && record->pos.line == 0) {
      if (!IsTerminator(c) && c != '*') record->pos = {line_number_, Column(column_)};
    }
    if (c == ',') {
      last_comma = {line_number_, Column(column_)};
      if (delim != Delim::kAfterWord) {
        Word& w = record->words.emplace_back();
        w.position = position++;
        w.pos = last_comma;
      }
      delim = Delim::kAfterComma;
      flags_checked = true;
      ++column_;
      continue;
    }
    if (IsTerminator(c)) {
      ++column_;
      if (column_ < line_.size() && IsTerminator(line_[column_])) {
        TakeComment(record, column_);
        return;
      }
      std::size_t k = column_;
      while (k < line_.size() && IsBlank(line_[k])) ++k;
      if (k >= line_.size()) {
        EndLine();
      } else if (line_[k] == '*') {
        TakeComment(record, k);
      }
      return;
    }
    if (c == '*') {
      if (delim == Delim::kAfterComma) {
        diags_->Warning({line_number_, Column(column_)},
                        "'*' ends the record here: the comma before it does not continue the "
                        "record onto the next line");
      }
      TakeComment(record, column_);
      return;
    }
    if (c == '\'') {
      ScanString(record, position++);
    } else {
      std::size_t end = column_;
      while (end < line_.size() && !EndsWord(line_[end])) ++end;
      AddToken(record, line_.substr(column_, end - column_), column_, &position, flags_checked);
      column_ = end;
    }
    delim = Delim::kAfterWord;
    flags_checked = true;
  }
}

bool Scanner::ContinueRecord(SourcePos comma) {
  while (LoadLine()) {
    if (IsBlankText(line_)) continue;
    const char first = line_[0];
    if (IsCommentFlag(first)) {
      comments_.push_back({line_number_, std::string(TrimRight(line_))});
      continue;
    }
    if (first == '(' || first == ')') {
      if (first == '(') {
        diags_->Error({line_number_, 1},
                      "a fixed-format block cannot start inside a continued record (the "
                      "previous data line ends with a comma)");
      }
      UnreadLine();  // Next() reads the block (or reports the stray ')')
      return false;
    }
    WarnIfLong();
    return true;
  }
  diags_->Warning(comma,
                  "the deck ends after this comma, which continues the record onto the next line");
  EndLine();
  return false;
}

void Scanner::ScanString(RawRecord* record, int position) {
  const SourcePos start{line_number_, Column(column_)};
  const std::size_t from = column_ + 1;
  std::string text;
  std::size_t close = line_.find('\'', from);
  bool closed = close != kNpos;
  if (closed) {
    text.assign(line_.substr(from, close - from));
    column_ = close + 1;
  } else {
    text.assign(TrimRight(line_.substr(from)));
    while (LoadLine()) {
      WarnIfLong();
      close = line_.find('\'');
      const std::string_view piece =
          close == kNpos ? Trim(line_) : TrimLeft(line_.substr(0, close));
      if (!piece.empty()) {
        if (!text.empty()) text += ' ';
        text.append(piece);
      }
      if (close != kNpos) {
        column_ = close + 1;
        closed = true;
        break;
      }
    }
    if (!closed) {
      diags_->Error(start,
                    "string not closed: the deck ends before its closing apostrophe (the "
                    "string starts at line " +
                        std::to_string(start.line) + ", column " + std::to_string(start.column) +
                        ")");
      truncated_ = true;
      EndLine();
    }
  }
  Word& w = record->words.emplace_back();
  w.position = position;
  w.kind = WordKind::kString;
  w.text = std::move(text);
  w.pos = start;
}

void Scanner::AddToken(RawRecord* record, std::string_view token, std::size_t column, int* position,
                       bool flags_checked) {
  if (flags_checked) {
    std::size_t w = 0;
    while (w < token.size() && !IsW(token[w])) ++w;
    if (w < token.size()) {
      const std::string_view prefix = token.substr(0, w);
      const std::string_view digits = token.substr(w + 1);
      double unused = 0.0;
      if (AllDigits(digits) && (prefix.empty() || ParseFortranNumber(prefix, &unused))) {
        if (!prefix.empty()) AddWord(record, prefix, column, (*position)++);
        const SourcePos flag_pos{line_number_, Column(column + w)};
        const std::string flag(token.substr(w));
        if (digits.empty()) {
          diags_->Error(flag_pos,
                        "word position flag '" + flag + "' has no word number " + kFlagRange);
          return;
        }
        long long n = 0;
        for (char c : digits) {
          n = n * 10 + (c - '0');
          if (n > kMaxWordPosition) break;
        }
        if (n < 1 || n > kMaxWordPosition) {
          diags_->Error(flag_pos,
                        "word position flag '" + flag + "' is out of range " + kFlagRange);
          return;
        }
        *position = static_cast<int>(n);
        return;
      }
    }
  }
  AddWord(record, token, column, (*position)++);
}

void Scanner::AddWord(RawRecord* record, std::string_view token, std::size_t column, int position) {
  Word& w = record->words.emplace_back();
  w.position = position;
  w.text.assign(token);
  w.pos = {line_number_, Column(column)};
  double v = 0.0;
  if (ParseFortranNumber(token, &v)) {
    w.kind = WordKind::kNumber;
    w.number = v;
  } else {
    w.kind = WordKind::kAlpha;
  }
}

void Scanner::TakeComment(RawRecord* record, std::size_t flag_column) {
  record->comment.assign(Trim(line_.substr(flag_column + 1)));
  if (record->words.empty()) {
    comments_.push_back({line_number_, std::string(TrimRight(line_.substr(flag_column)))});
  }
  EndLine();
}

// ---------------------------------------------------------------------------------------------
// Fixed-format block.

void Scanner::ReadFixedBlock() {
  const SourcePos open{line_number_, 1};
  const std::string_view after_open = line_.substr(1);
  if (!IsBlankText(after_open)) {
    diags_->Warning({line_number_, Column(1 + after_open.size() - TrimLeft(after_open).size())},
                    "text after '(' on the line that starts a fixed-format block is ignored");
  }
  const bool keep = !has_fixed_block();
  if (keep) {
    fixed_block_.pos = open;
  } else {
    diags_->Error(open,
                  "only one fixed-format block is allowed in a deck (the first one starts "
                  "at line " +
                      std::to_string(fixed_block_.pos.line) + "); this block is skipped");
  }
  EndLine();
  while (LoadLine()) {
    if (!line_.empty() && line_[0] == ')') {
      const std::string_view after_close = line_.substr(1);
      if (!IsBlankText(after_close)) {
        diags_->Warning(
            {line_number_, Column(1 + after_close.size() - TrimLeft(after_close).size())},
            "text after ')' on the line that ends a fixed-format block is ignored");
      }
      EndLine();
      return;
    }
    WarnIfLong();
    if (keep) fixed_block_.lines.push_back({line_number_, std::string(line_)});
  }
  diags_->Error(open,
                "fixed-format block is not closed: the deck ends before a line with ')' "
                "in column 1");
  truncated_ = true;
  EndLine();
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Tokenizer.

Tokenizer::Tokenizer(std::string_view text, Diagnostics* diags) : text_(text), diags_(diags) {}

bool Tokenizer::ReadTitleSet(std::vector<ListedLine>* titles) {
  Scanner scanner(text_, diags_, comments_, fixed_block_, offset_, line_number_, line_, column_,
                  in_line_, truncated_);
  return scanner.ReadTitleSet(titles);
}

bool Tokenizer::Next(RawRecord* record) {
  Scanner scanner(text_, diags_, comments_, fixed_block_, offset_, line_number_, line_, column_,
                  in_line_, truncated_);
  // A record holding an unclosed string swallowed the rest of the deck: drop it, so that no
  // follow-on error quotes the swallowed text.
  return scanner.Next(record) && !truncated_;
}

}  // namespace seadyn::deck
