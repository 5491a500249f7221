#pragma once
/// \file
/// The tape file of a TFUN code 4 function (random file input, section 6.18): the recorded
/// excitations ("tapes") as a text table, read once when the model is built.
///
/// Format (doc/extensions.md):
///  - One sample per line: the tape time, then one value per tape (NOTAPES values):
///    `T  V1  V2 ...`. Fields are separated by blanks, tabs or a comma (blanks around a comma
///    belong to it, so CSV works); two commas in a row leave an empty field, an error.
///  - `#` starts a comment up to the end of the line; blank and comment-only lines are skipped.
///    A CR before the newline is ignored.
///  - Numbers as in the deck (Fortran list input: `1`, `-2.5`, `.35`, `1.E4`, `1.92D5`);
///    anything else (`inf`, `nan`, `1,5e`) is an error.
///  - The times strictly increase; at least two samples.
///
/// Errors are `path:line:column: what` (1-based; the column of the field concerned), e.g.
///   `/data/heave.tape:7:12: expected a number (tape 2), found 'abc'`.
/// At most kMaxTapeFileErrors lines are reported, then one line saying more were left out.

#include <string>
#include <string_view>
#include <vector>

namespace seadyn::deck {

/// The most errors reported for one tape file before the rest are summarised.
inline constexpr int kMaxTapeFileErrors = 10;

/// The samples of a tape file.
struct TapeFile {
  std::string path;                         ///< the file read (resolved, normalised)
  std::vector<double> times;                ///< strictly increasing, at least two
  std::vector<std::vector<double>> values;  ///< values[k][i]: tape k + 1 at times[i]
};

/// Parses the text of a tape file with `tapes` value columns (1 or more). `path` names the
/// file in messages. Returns false with every error (as above) appended to `errors` when the
/// text is not a valid tape file; `out` then holds the samples that did read.
bool ParseTapeFile(std::string_view text, const std::string& path, int tapes, TapeFile* out,
                   std::vector<std::string>* errors);

/// Reads the tape file `name` (as written in the deck; a relative name is relative to the
/// directory of `deck_file`, the deck's path as Diagnostics::file() gives it) and parses it.
/// A file that does not exist or cannot be read is one error:
///   `the tape file 'heave.tape' (/data/heave.tape) does not exist`
///   `cannot read the tape file 'heave.tape' (/data/heave.tape)`.
bool ReadTapeFile(const std::string& name, const std::string& deck_file, int tapes, TapeFile* out,
                  std::vector<std::string>* errors);

}  // namespace seadyn::deck
