#include "seadyn/deck/record_reader.h"

#include <cctype>
#include <cmath>
#include <limits>
#include <utility>

namespace seadyn::deck {

std::string DescribeWord(const Word* word) {
  if (word == nullptr || word->empty()) return "nothing";
  if (word->kind == WordKind::kString) return "the string '" + word->text + "'";
  return "'" + word->text + "'";
}

std::string RecordLabel(std::string_view keyword, int ordinal) {
  return std::string(keyword) + " record " + std::to_string(ordinal);
}

SourcePos WordPos(const RawRecord& record, int word) {
  const Word* w = record.Find(word);
  return w != nullptr ? w->pos : record.pos;
}

void WordError(Diagnostics* diags, const RawRecord& record, std::string_view label, int word,
               std::string_view name, const std::string& what) {
  std::string p = std::string(label) + ", word " + std::to_string(word);
  if (!name.empty()) p += " (" + std::string(name) + ")";
  diags->Error(WordPos(record, word), p + ": " + what);
}

RecordReader::RecordReader(const RawRecord& record, std::string label, int max_words,
                           Diagnostics* diags)
    : record_(record), label_(std::move(label)), diags_(diags) {
  CheckWordCount(max_words);
}

RecordReader::RecordReader(const RawRecord& record, std::string_view keyword, int ordinal,
                           int max_words, Diagnostics* diags)
    : record_(record), keyword_(keyword), ordinal_(ordinal), diags_(diags) {
  CheckWordCount(max_words);
}

const std::string& RecordReader::label() const {
  if (label_.empty() && !keyword_.empty()) label_ = RecordLabel(keyword_, ordinal_);
  return label_;
}

void RecordReader::CheckWordCount(int max_words) {
  for (const Word& w : record_.words) {
    if (w.position > max_words && !w.empty()) {
      // "unexpected '7'", or "unexpected string 'abc'" (not "unexpected the string").
      const std::string what =
          w.kind == WordKind::kString ? "string '" + w.text + "'" : DescribeWord(&w);
      diags_->Error(w.pos, label() + ", word " + std::to_string(w.position) + ": unexpected " +
                               what + " (this record has " + std::to_string(max_words) +
                               (max_words == 1 ? " word)" : " words)"));
    }
  }
}

bool RecordReader::Given(int word) const {
  const Word* w = record_.Find(word);
  return w != nullptr && !w->empty();
}

bool RecordReader::Nonzero(int word) const {
  const Word* w = record_.Find(word);
  if (w == nullptr || w->empty()) return false;
  if (w->kind == WordKind::kNumber) return w->number != 0.0;
  return !w->text.empty();
}

std::string RecordReader::Prefix(int word, std::string_view name) const {
  std::string p = label() + ", word " + std::to_string(word);
  if (!name.empty()) {
    p += " (";
    p += name;
    p += ')';
  }
  return p;
}

SourcePos RecordReader::PosOf(int word) const {
  const Word* w = record_.Find(word);
  return w != nullptr ? w->pos : record_.pos;
}

void RecordReader::Error(int word, std::string_view name, const std::string& what) {
  diags_->Error(PosOf(word), Prefix(word, name) + ": " + what);
}

void RecordReader::Warning(int word, std::string_view name, const std::string& what) {
  diags_->Warning(PosOf(word), Prefix(word, name) + ": " + what);
}

void RecordReader::RecordError(const std::string& what) {
  diags_->Error(record_.pos, label() + ": " + what);
}

double RecordReader::RealOr(int word, std::string_view name, double when_absent) {
  const Word* w = record_.Find(word);
  if (w == nullptr || w->empty()) return when_absent;
  if (w->kind != WordKind::kNumber) {
    Error(word, name, "expected a number, found " + DescribeWord(w));
    return when_absent;
  }
  return w->number;
}

double RecordReader::Real(int word, std::string_view name, double def) {
  const double v = RealOr(word, name, def);
  return v == 0.0 ? def : v;
}

int RecordReader::IntOr(int word, std::string_view name, int when_absent) {
  const Word* w = record_.Find(word);
  if (w == nullptr || w->empty()) return when_absent;
  if (w->kind != WordKind::kNumber) {
    Error(word, name, "expected an integer, found " + DescribeWord(w));
    return when_absent;
  }
  const double v = w->number;
  if (v != std::floor(v) || std::fabs(v) > static_cast<double>(std::numeric_limits<int>::max())) {
    Error(word, name, "expected an integer, found " + DescribeWord(w));
    return when_absent;
  }
  return static_cast<int>(v);
}

int RecordReader::Int(int word, std::string_view name, int def) {
  const int v = IntOr(word, name, def);
  return v == 0 ? def : v;
}

std::string RecordReader::Alpha(int word, std::string_view /*name*/) {
  const Word* w = record_.Find(word);
  if (w == nullptr || w->empty()) return {};
  if (w->kind == WordKind::kString) return w->text;
  std::string s = w->text;
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

void SetupErrors::Word(const RawRecord& raw, const std::string& label, int word, const char* name,
                       const std::string& what) {
  std::string text = label + ", word " + std::to_string(word);
  if (name != nullptr && name[0] != '\0') text += std::string(" (") + name + ")";
  text += ": " + what;
  if (diags_ != nullptr) diags_->Error(WordPos(raw, word), text);
  Add(text);
}

void SetupErrors::Record(const RawRecord& raw, const std::string& label, const std::string& what) {
  const std::string text = label + ": " + what;
  if (diags_ != nullptr) diags_->Error(raw.pos, text);
  Add(text);
}

void SetupErrors::General(const std::string& text) {
  if (diags_ != nullptr) diags_->Error(SourcePos{}, text);
  Add(text);
}

void SetupErrors::Add(const std::string& text) {
  if (messages_ != nullptr) messages_->push_back(text);
  ++count_;
}

}  // namespace seadyn::deck
