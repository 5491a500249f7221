// The user-model data sets DRAG, TFNU and CURU (our extension replacing the manual's Fortran
// user subroutines, appendix H) and the muparser expression language they use.

#include "seadyn/deck/user_records.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "seadyn/common/text.h"
#include "seadyn/deck/keywords.h"
#include "seadyn/deck/record_reader.h"

namespace seadyn::deck {

using common::Trim;

const std::vector<std::string_view>& UserModelKeywords() {
  static const std::vector<std::string_view> kKeys = {"DRAG", "TFNU", "CURU"};
  return kKeys;
}

std::optional<UserModelKind> FindUserModelKeyword(std::string_view word) {
  const int k = FindKeyword(word, UserModelKeywords());
  if (k < 0) return std::nullopt;
  return static_cast<UserModelKind>(k);
}

std::string_view Keyword(UserModelKind kind) { return common::UserModelKeyword(kind); }

// ---------------------------------------------------------------------------------------------
// Records

namespace {

/// Reports an expression error at `base` + `offset` columns.
void ExpressionError(Diagnostics* diags, const std::string& prefix, SourcePos base, int offset,
                     const std::string& what) {
  diags->Error({base.line, base.column + offset}, prefix + ": " + what);
}

/// Reads `path` into `*text`; false when it cannot be opened.
bool ReadFile(const std::filesystem::path& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  *text = s.str();
  return true;
}

/// The expressions of a side file (`NAME = expression` per line).
void ParseSideFile(UserModelKind kind, const std::string& path_text, const Word& path_word,
                   const std::string& prefix, UserModelRecord* rec, Diagnostics* diags) {
  namespace fs = std::filesystem;
  fs::path path(path_text);
  if (path.is_relative()) path = fs::path(diags->file()).parent_path() / path;
  rec->side_file = path.lexically_normal().string();
  std::string text;
  if (!ReadFile(path, &text)) {
    diags->Error(path_word.pos,
                 prefix + ": cannot read the file '" + path_text + "' (" + rec->side_file + ")");
    return;
  }
  const std::vector<std::string_view>& names = UserExpressionNames(kind);
  const std::string file_prefix = prefix + ": " + rec->side_file;
  int line_number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + start, end - start);
    ++line_number;
    start = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') {
      if (end == text.size()) break;
      continue;
    }
    const auto at = [&](std::size_t column) {
      return file_prefix + ":" + std::to_string(line_number) + ":" + std::to_string(column + 1);
    };
    const std::size_t first = line.find_first_not_of(" \t");
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) {
      diags->Error(path_word.pos,
                   at(first) + ": expected NAME = expression, found '" + trimmed + "'");
    } else {
      const std::string name = Upper(Trim(line.substr(0, eq)));
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end()) {
        std::string list;
        for (std::string_view n : names) list += (list.empty() ? "" : ", ") + std::string(n);
        diags->Error(path_word.pos, at(first) + ": unknown name '" + name + "' (a " +
                                        std::string(Keyword(kind)) + " file defines " + list + ")");
      } else {
        const int index = static_cast<int>(it - names.begin());
        UserExpression& ex = rec->expressions[static_cast<std::size_t>(index)];
        std::size_t ex_start = eq + 1;
        while (ex_start < line.size() && (line[ex_start] == ' ' || line[ex_start] == '\t')) {
          ++ex_start;
        }
        std::string_view expr = line.substr(ex_start);
        while (!expr.empty() && (expr.back() == ' ' || expr.back() == '\t')) expr.remove_suffix(1);
        if (ex.given) {
          diags->Error(path_word.pos, at(first) + ": " + name +
                                          " is defined twice (first on line " +
                                          std::to_string(ex.pos.line) + ")");
        } else {
          std::string why;
          int pos = 0;
          if (!CheckUserExpression(kind, index, expr, &why, &pos)) {
            diags->Error(path_word.pos,
                         at(ex_start + static_cast<std::size_t>(pos)) + ": " + name + ": " + why);
          }
          ex.text = std::string(expr);
          ex.given = true;
          ex.pos = {line_number, static_cast<int>(ex_start) + 1};
          ex.file = rec->side_file;
        }
      }
    }
    if (end == text.size()) break;
  }
  if (!rec->expressions[0].given) {
    diags->Error(path_word.pos, file_prefix + ": the file defines no " + std::string(names[0]) +
                                    " expression (" + std::string(names[0]) +
                                    " = ... is required)");
  }
}

constexpr int kNoWordLimit = 1 << 20;

/// Reports every word beyond `limit` as the RecordReader would, naming the record's form.
void ExtraWords(const RawRecord& raw, int limit, const std::string& form, RecordReader* r) {
  for (const Word& w : raw.words) {
    if (w.position > limit && !w.empty()) {
      const std::string what =
          w.kind == WordKind::kString ? "string '" + w.text + "'" : DescribeWord(&w);
      r->Error(w.position, "",
               "unexpected " + what + " (this record has " + std::to_string(limit) +
                   " words: " + form + ")");
    }
  }
}

}  // namespace

void ParseUserModelRecord(UserModelKind kind, RawRecord&& raw, int ordinal,
                          std::vector<UserModelRecord>* out, Diagnostics* diags) {
  const int errors_before = diags->error_count();
  UserModelRecord& rec = out->emplace_back();
  rec.raw = std::move(raw);
  rec.ordinal = ordinal;
  rec.kind = kind;
  const std::vector<std::string_view>& names = UserExpressionNames(kind);
  const int expression_count = static_cast<int>(names.size());
  rec.expressions.resize(names.size());
  for (UserExpression& ex : rec.expressions) ex.text = "0";

  const std::string label = RecordLabel(Keyword(kind), ordinal);
  const std::string_view number_name = kind == UserModelKind::kDrag ? "NUM" : "N";
  // The FILE form has 3 words, the expression form 1 + expression_count: words beyond are
  // reported by ExtraWords once the form is known (the reader is given no limit).
  RecordReader r(rec.raw, label, kNoWordLimit, diags);
  rec.number = r.Int(1, number_name);
  if (rec.number <= 0 && r.Given(1)) {
    r.Error(1, number_name,
            "the model number must be positive, found " + DescribeWord(rec.raw.Find(1)));
  } else if (!r.Given(1)) {
    r.Error(1, number_name, "the model number is required");
  }
  if (rec.number > 0) {
    for (std::size_t i = 0; i + 1 < out->size(); ++i) {
      const UserModelRecord& other = (*out)[i];
      if (other.kind == kind && other.number == rec.number) {
        r.Error(1, number_name,
                std::string(Keyword(kind)) + " model " + std::to_string(rec.number) +
                    " is already defined by " + RecordLabel(Keyword(kind), other.ordinal));
        break;
      }
    }
  }

  const Word* w2 = rec.raw.Find(2);
  if (w2 != nullptr && w2->kind == WordKind::kAlpha && MatchesKeyword(w2->text, "FILE")) {
    ExtraWords(rec.raw, 3, std::string(number_name) + ", FILE, 'path'", &r);
    const Word* w3 = rec.raw.Find(3);
    if (w3 == nullptr || w3->empty() || w3->kind != WordKind::kString) {
      r.Error(3, "FILE", "expected the file name as a string ('path'), found " + DescribeWord(w3));
    } else {
      ParseSideFile(kind, w3->text, *w3, label + ", word 3 (FILE)", &rec, diags);
    }
    rec.valid = diags->error_count() == errors_before;
    return;
  }

  {
    std::string list(number_name);
    for (std::string_view n : names) list += ", '" + std::string(n) + "'";
    ExtraWords(rec.raw, 1 + expression_count, list, &r);
  }
  for (int i = 0; i < expression_count; ++i) {
    const int word = i + 2;
    const std::string name(names[static_cast<std::size_t>(i)]);
    UserExpression& ex = rec.expressions[static_cast<std::size_t>(i)];
    const Word* w = rec.raw.Find(word);
    if (w == nullptr || w->empty()) {
      if (i == 0) r.Error(word, name, "the " + name + " expression is required");
      continue;
    }
    ex.pos = w->pos;
    ex.given = true;
    if (w->kind == WordKind::kNumber) {
      std::ostringstream s;
      s.precision(17);
      s << w->number;
      ex.text = s.str();
      continue;
    }
    if (w->kind == WordKind::kAlpha) {
      r.Error(word, name,
              "expected an expression in apostrophes ('...')" +
                  std::string(i == 0 ? " or FILE" : "") + ", found " + DescribeWord(w));
      continue;
    }
    ex.text = w->text;
    ex.pos = {w->pos.line, w->pos.column + 1};  // the first character inside the apostrophes
    std::string why;
    int pos = 0;
    if (!CheckUserExpression(kind, i, w->text, &why, &pos)) {
      ExpressionError(diags, label + ", word " + std::to_string(word) + " (" + name + ")", ex.pos,
                      pos, why);
    }
  }
  rec.valid = diags->error_count() == errors_before;
}

}  // namespace seadyn::deck
