#pragma once
/// \file
/// User expressions: the muparser expression language of the user models (our extension
/// replacing the manual's Fortran user subroutines DRAGCO, TFNUSR, CURUSR of appendix H). The
/// deck checks each expression as it reads it; the physics evaluates the compiled programs.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace seadyn::common {

/// The three user-model data sets.
enum class UserModelKind {
  kDrag,          ///< DRAG (DRAGCO): drag coefficients CN, CT
  kTimeFunction,  ///< TFNU (TFNUSR): time function F(T)
  kFlow,          ///< CURU (CURUSR): flow velocity VX, VY, VZ at (X, Y, Z, T)
};

/// "DRAG", "TFNU" or "CURU".
std::string_view UserModelKeyword(UserModelKind kind);

/// Names of the expressions of a record of `kind`, in record order (word 2, 3, ...):
/// {"CN", "CT"}, {"F"} or {"VX", "VY", "VZ"}.
const std::vector<std::string_view>& UserExpressionNames(UserModelKind kind);

/// The variables expression `expression` (index into UserExpressionNames) of `kind` may use,
/// e.g. {"REN", "RET", "ITYPE", "NUM", "INDRAG", "CN"} for the CT expression of DRAG.
const std::vector<std::string>& UserExpressionVariables(UserModelKind kind, int expression);

/// A compiled user expression (muparser byte code) bound to variable slots its owner keeps:
/// slot i holds variable UserExpressionVariables(kind, expression)[i]. Non-copyable and
/// non-movable (muparser keeps the slots' addresses); the slots must outlive the program and
/// not move. Evaluate() is allocation-free; one program must not be evaluated by two threads
/// at once. physics::UserModelEvaluator owns these.
class UserExpressionProgram {
 public:
  /// Compiles `text`; null with `*why` and `*position` as for CheckUserExpression.
  static std::unique_ptr<UserExpressionProgram> Compile(UserModelKind kind, int expression,
                                                        std::string_view text, double* slots,
                                                        std::string* why, int* position);
  ~UserExpressionProgram();
  UserExpressionProgram(const UserExpressionProgram&) = delete;
  UserExpressionProgram& operator=(const UserExpressionProgram&) = delete;

  /// The value at the slots' current values (may be NaN or infinite: callers check).
  double Evaluate();

 private:
  struct Impl;
  explicit UserExpressionProgram(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Compiles `text` as an expression of `kind`/`expression` with muparser. Returns true when it
/// compiles to one value using only the allowed variables. Otherwise sets `*why` (the message,
/// e.g. "undefined variable 'RE' (the DRAG variables are REN, RET, ITYPE, NUM, INDRAG)") and
/// `*position` (0-based character index in `text` of the offending character; text.size()
/// for "unexpected end"). Used by the deck reader; exposed for tests and tools.
bool CheckUserExpression(UserModelKind kind, int expression, std::string_view text,
                         std::string* why, int* position);

}  // namespace seadyn::common
