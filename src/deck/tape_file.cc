// The tape file of a TFUN code 4 function (see tape_file.h for the format).

#include "seadyn/deck/tape_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "seadyn/deck/tokenizer.h"

namespace seadyn::deck {
namespace {

bool IsBlank(char c) { return c == ' ' || c == '\t'; }

/// A field of a line: its text and its 0-based column.
struct Field {
  std::string_view text;
  std::size_t column = 0;
};

/// Splits `line` (no comment, no newline) into fields; empty when the line is blank.
void SplitFields(std::string_view line, std::vector<Field>* fields) {
  fields->clear();
  const std::size_t n = line.size();
  std::size_t i = 0;
  while (i < n && IsBlank(line[i])) ++i;
  if (i == n) return;
  while (true) {
    const std::size_t start = i;
    while (i < n && !IsBlank(line[i]) && line[i] != ',') ++i;
    fields->push_back({line.substr(start, i - start), start});
    while (i < n && IsBlank(line[i])) ++i;
    if (i == n) break;
    if (line[i] == ',') {
      ++i;
      while (i < n && IsBlank(line[i])) ++i;
    }
  }
}

std::string Plural(int n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

/// "3 numbers (a time and 2 tape values)".
std::string ExpectedFields(int tapes) {
  return Plural(1 + tapes, "number", "numbers") + " (a time and " +
         Plural(tapes, "tape value", "tape values") + ")";
}

std::string FieldName(std::size_t index) {
  return index == 0 ? "the time" : "tape " + std::to_string(index);
}

}  // namespace

bool ParseTapeFile(std::string_view text, const std::string& path, int tapes, TapeFile* out,
                   std::vector<std::string>* errors) {
  out->path = path;
  out->times.clear();
  out->values.assign(static_cast<std::size_t>(tapes), {});
  int error_count = 0;
  const auto error = [&](int line, std::size_t column, const std::string& what) {
    ++error_count;
    if (error_count > kMaxTapeFileErrors) return;
    errors->push_back(path + ":" + std::to_string(line) + ":" + std::to_string(column + 1) + ": " +
                      what);
  };
  const std::size_t expected = 1 + static_cast<std::size_t>(tapes);
  std::vector<Field> fields;
  std::vector<double> row(expected);
  std::string_view previous_time;  // the text of the last sample's time
  int previous_line = 0, first_line = 0;
  std::size_t first_column = 0;
  int line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    SplitFields(line, &fields);
    if (fields.empty()) continue;

    bool good = true;
    for (std::size_t k = 0; k < fields.size() && k < expected; ++k) {
      const Field& f = fields[k];
      if (f.text.empty()) {
        error(line_number, f.column,
              "expected a number (" + FieldName(k) + "), found an empty field");
        good = false;
        break;
      }
      if (!ParseFortranNumber(f.text, &row[k])) {
        error(line_number, f.column,
              "expected a number (" + FieldName(k) + "), found '" + std::string(f.text) + "'");
        good = false;
        break;
      }
    }
    if (!good) continue;
    if (fields.size() < expected) {
      const Field& last = fields.back();
      error(line_number, last.column + last.text.size(),
            "expected " + ExpectedFields(tapes) + ", found " + std::to_string(fields.size()));
      continue;
    }
    if (fields.size() > expected) {
      error(line_number, fields[expected].column,
            "expected " + ExpectedFields(tapes) + ", found " + std::to_string(fields.size()));
      continue;
    }
    if (!out->times.empty() && !(row[0] > out->times.back())) {
      error(line_number, fields[0].column,
            "the times must increase: '" + std::string(fields[0].text) + "' follows '" +
                std::string(previous_time) + "' (line " + std::to_string(previous_line) + ")");
      continue;
    }
    if (out->times.empty()) {
      first_line = line_number;
      first_column = fields[0].column;
    }
    out->times.push_back(row[0]);
    for (std::size_t k = 0; k < static_cast<std::size_t>(tapes); ++k) {
      out->values[k].push_back(row[k + 1]);
    }
    previous_time = fields[0].text;
    previous_line = line_number;
  }
  if (error_count > kMaxTapeFileErrors) {
    errors->push_back(path + ": " +
                      Plural(error_count - kMaxTapeFileErrors, "more error", "more errors") +
                      " not reported");
  }
  if (error_count > 0) return false;
  if (out->times.empty()) {
    errors->push_back(path + ": the file holds no samples (expected lines of a time and " +
                      Plural(tapes, "tape value", "tape values") + ")");
    return false;
  }
  if (out->times.size() == 1) {
    errors->push_back(path + ":" + std::to_string(first_line) + ":" +
                      std::to_string(first_column + 1) +
                      ": the file holds only one sample (at least two are needed)");
    return false;
  }
  return true;
}

bool ReadTapeFile(const std::string& name, const std::string& deck_file, int tapes, TapeFile* out,
                  std::vector<std::string>* errors) {
  namespace fs = std::filesystem;
  fs::path path(name);
  if (path.is_relative()) path = fs::path(deck_file).parent_path() / path;
  const std::string resolved = path.lexically_normal().string();
  out->path = resolved;
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    errors->push_back("the tape file '" + name + "' (" + resolved + ") does not exist");
    return false;
  }
  std::ifstream in;
  if (fs::is_regular_file(path, ec)) in.open(path, std::ios::binary);
  std::ostringstream text;
  if (in.is_open()) text << in.rdbuf();
  if (!in.is_open() || in.bad()) {
    errors->push_back("cannot read the tape file '" + name + "' (" + resolved + ")");
    return false;
  }
  return ParseTapeFile(text.str(), resolved, tapes, out, errors);
}

}  // namespace seadyn::deck
