#pragma once
/// \file
/// The user-model data sets: our extension of the problem definition (section 6) that
/// replaces the manual's Fortran user subroutines (appendix H: DRAGCO, TFNUSR, CURUSR) by
/// expressions written in the deck and evaluated with muparser.
///
///   DRAGCO                       flag (matches on DRAG, like every flag, section 5)
///   NUM, 'CN expression', 'CT expression'
///   TFNUSR                       flag (TFNU)
///   N, 'F expression'
///   CURUSR                       flag (CURU)
///   N, 'VX expression', 'VY expression', 'VZ expression'
///
/// A record may instead name a side file holding the expressions (the path is relative to
/// the deck's directory, taken from Diagnostics::file()):
///   NUM, FILE, 'path'
/// The file holds one `NAME = expression` per line (CN = ..., CT = ... for DRAG; F = ... for
/// TFNU; VX = ..., VY = ..., VZ = ... for CURU); blank lines and lines starting with `#` are
/// ignored.
///
/// Variables (upper case; muparser names are case-sensitive):
///  - DRAG: REN, RET (normal and tangential Reynolds numbers), ITYPE (1 sphere, 2 cylindrical
///    buoy, 3 cable: table 8-5), NUM (the component's drag code IDRG/IDRB), INDRAG (PROB word
///    6); the CT expression may also use CN (evaluated first).
///  - TFNU: T (time), P1 ... P20 (TPARM(1..20) of the TFUN entry with code -N).
///  - CURU: X, Y, Z (the point), T (time), P1 ... P10 (FLPAR(1..10) of the FLOW field with
///    code -N). The result is the flow velocity there (L/T).
/// Functions and operators: muparser's (sqrt, abs, exp, ln/log, log10, sin, ..., min, max,
/// `^` power, `< <= > >= == !=`, `&& ||`, `cond ? a : b`), plus upper-case Fortran-style
/// aliases SQRT ABS EXP LOG (natural) LOG10 SIN COS TAN ASIN ACOS ATAN SINH COSH TANH MIN MAX
/// and the constant PI. A number word is a constant expression (`1, 1.2, 0.024`).
///
/// Defaults: the first expression of a record is required; a later one that is not given
/// is 0 (as the Fortran DRAGCO starts with CN = CT = 0; a missing VY, VZ is a zero component).
///
/// Every expression is compiled when the record is read: a syntax error, an undefined
/// variable, an assignment (`=`), or a list (`a, b`) is a deck error at the line and column of
/// the offending character inside the string (the string's opening apostrophe column + 1 +
/// muparser's 0-based position). A string continued over several lines has its blanks
/// collapsed by the tokenizer: the column is then counted as if it were on one line.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "seadyn/common/user_expression.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/tokenizer.h"

namespace seadyn::deck {

using common::CheckUserExpression;
using common::UserExpressionNames;
using common::UserExpressionProgram;
using common::UserExpressionVariables;
using common::UserModelKind;

/// {"DRAG", "TFNU", "CURU"} in UserModelKind order (for FindKeyword / SuggestKeyword).
const std::vector<std::string_view>& UserModelKeywords();

/// The user-model data set whose flag `word` is (four-character match: DRAGCO, DRAG, drag),
/// or nullopt.
std::optional<UserModelKind> FindUserModelKeyword(std::string_view word);

/// "DRAG", "TFNU" or "CURU".
std::string_view Keyword(UserModelKind kind);

/// One compiled-checked expression of a user-model record.
struct UserExpression {
  std::string text;    ///< the expression ("0" when not given)
  bool given = false;  ///< written in the deck or the side file
  /// Where the expression's first character is (in the deck, or in `file` for a side file).
  SourcePos pos;
  std::string file;  ///< the side file (resolved path) it came from; empty when in the deck
};

/// A DRAG, TFNU or CURU data record.
struct UserModelRecord {
  RawRecord raw;
  int ordinal = 0;  ///< 1-based within its data set: "DRAG record 2"
  UserModelKind kind = UserModelKind::kDrag;
  /// NUM / N, word 1: the model number (> 0). DRAG NUM is the drag code IDRG (MATE word 2)
  /// or IDRB (BODY word 2) that calls it; TFNU N serves TFUN code -N; CURU N FLOW code -N.
  int number = 0;
  /// One per UserExpressionNames(kind), in that order.
  std::vector<UserExpression> expressions;
  std::string side_file;  ///< the resolved path of `NUM, FILE, 'path'`; empty otherwise
  bool valid = false;     ///< parsed and every expression compiled without error
};

/// Parses data record number `ordinal` of the user-model data set `kind` and appends it to
/// `out` (also when it has errors: then `valid` is false). Errors go to `diags`, naming the
/// record, the word and the expression:
///   `deck.sdn:41:14: error: DRAG record 1, word 2 (CN): undefined variable 'RE' (the DRAG
///   variables are REN, RET, ITYPE, NUM, INDRAG)`
/// A number already defined by an earlier record of the same set in `out` is an error.
/// Never throws.
void ParseUserModelRecord(UserModelKind kind, RawRecord&& rec, int ordinal,
                          std::vector<UserModelRecord>* out, Diagnostics* diags);

}  // namespace seadyn::deck
