#include "seadyn/common/user_expression.h"

#include <muParser.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <utility>

#include "seadyn/common/text.h"

namespace seadyn::common {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Upper-case Fortran-style aliases of muparser's functions (muparser names are case-sensitive
// and its own are lower case).
double Sqrt(double x) { return std::sqrt(x); }
double Abs(double x) { return std::fabs(x); }
double Exp(double x) { return std::exp(x); }
double Log(double x) { return std::log(x); }
double Log10(double x) { return std::log10(x); }
double Sin(double x) { return std::sin(x); }
double Cos(double x) { return std::cos(x); }
double Tan(double x) { return std::tan(x); }
double Asin(double x) { return std::asin(x); }
double Acos(double x) { return std::acos(x); }
double Atan(double x) { return std::atan(x); }
double Sinh(double x) { return std::sinh(x); }
double Cosh(double x) { return std::cosh(x); }
double Tanh(double x) { return std::tanh(x); }
double Min(double a, double b) { return std::min(a, b); }
double Max(double a, double b) { return std::max(a, b); }

void DefineAliases(mu::Parser* p) {
  p->DefineFun("SQRT", Sqrt);
  p->DefineFun("ABS", Abs);
  p->DefineFun("EXP", Exp);
  p->DefineFun("LOG", Log);
  p->DefineFun("LOG10", Log10);
  p->DefineFun("SIN", Sin);
  p->DefineFun("COS", Cos);
  p->DefineFun("TAN", Tan);
  p->DefineFun("ASIN", Asin);
  p->DefineFun("ACOS", Acos);
  p->DefineFun("ATAN", Atan);
  p->DefineFun("SINH", Sinh);
  p->DefineFun("COSH", Cosh);
  p->DefineFun("TANH", Tanh);
  p->DefineFun("MIN", Min);
  p->DefineFun("MAX", Max);
  p->DefineConst("PI", kPi);
}

std::vector<std::string> Parameters(const std::vector<std::string>& head, int count) {
  std::vector<std::string> v = head;
  for (int i = 1; i <= count; ++i) v.push_back("P" + std::to_string(i));
  return v;
}

/// "REN, RET, ITYPE, NUM, INDRAG" or "T, P1 ... P20" for messages.
std::string VariableList(UserModelKind kind, int expression) {
  switch (kind) {
    case UserModelKind::kDrag:
      return expression == 0 ? "REN, RET, ITYPE, NUM, INDRAG" : "REN, RET, ITYPE, NUM, INDRAG, CN";
    case UserModelKind::kTimeFunction:
      return "T, P1 ... P20";
    case UserModelKind::kFlow:
      return "X, Y, Z, T, P1 ... P10";
  }
  return {};
}

bool IsIdentifierChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

/// Position of a single `=` (assignment) in `text`, or -1. `==`, `<=`, `>=`, `!=` are
/// comparisons.
int FindAssignment(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '=') continue;
    if (i + 1 < text.size() && text[i + 1] == '=') {
      ++i;  // "=="
      continue;
    }
    if (i > 0 && (text[i - 1] == '<' || text[i - 1] == '>' || text[i - 1] == '!')) continue;
    return static_cast<int>(i);
  }
  return -1;
}

/// Position of the first comma outside parentheses, or -1.
int FindTopLevelComma(std::string_view text) {
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '(') ++depth;
    if (text[i] == ')') --depth;
    if (text[i] == ',' && depth <= 0) return static_cast<int>(i);
  }
  return -1;
}

/// muparser's message without its "at position N" tail, first letter in lower case.
std::string CleanMessage(std::string msg) {
  for (const char* tail : {" at expression position", " at position"}) {
    const std::size_t at = msg.rfind(tail);
    if (at != std::string::npos) msg.erase(at);
  }
  while (!msg.empty() && (msg.back() == '.' || msg.back() == ' ')) msg.pop_back();
  if (!msg.empty()) msg[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(msg[0])));
  return msg;
}

}  // namespace

std::string_view UserModelKeyword(UserModelKind kind) {
  static constexpr std::string_view kKeys[] = {"DRAG", "TFNU", "CURU"};
  return kKeys[static_cast<std::size_t>(kind)];
}

const std::vector<std::string_view>& UserExpressionNames(UserModelKind kind) {
  static const std::vector<std::string_view> kDrag = {"CN", "CT"};
  static const std::vector<std::string_view> kTime = {"F"};
  static const std::vector<std::string_view> kFlow = {"VX", "VY", "VZ"};
  switch (kind) {
    case UserModelKind::kDrag:
      return kDrag;
    case UserModelKind::kTimeFunction:
      return kTime;
    case UserModelKind::kFlow:
      break;
  }
  return kFlow;
}

const std::vector<std::string>& UserExpressionVariables(UserModelKind kind, int expression) {
  static const std::vector<std::string> kCn = {"REN", "RET", "ITYPE", "NUM", "INDRAG"};
  static const std::vector<std::string> kCt = {"REN", "RET", "ITYPE", "NUM", "INDRAG", "CN"};
  static const std::vector<std::string> kTime = Parameters({"T"}, 20);
  static const std::vector<std::string> kFlow = Parameters({"X", "Y", "Z", "T"}, 10);
  switch (kind) {
    case UserModelKind::kDrag:
      return expression == 0 ? kCn : kCt;
    case UserModelKind::kTimeFunction:
      return kTime;
    case UserModelKind::kFlow:
      break;
  }
  return kFlow;
}

// ---------------------------------------------------------------------------------------------
// UserExpressionProgram

struct UserExpressionProgram::Impl {
  mu::Parser parser;
};

UserExpressionProgram::UserExpressionProgram(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
UserExpressionProgram::~UserExpressionProgram() = default;

std::unique_ptr<UserExpressionProgram> UserExpressionProgram::Compile(
    UserModelKind kind, int expression, std::string_view text, double* slots, std::string* why,
    int* position) {
  std::string message;
  int pos = 0;
  const auto fail = [&](std::string m, int p) -> std::unique_ptr<UserExpressionProgram> {
    if (why != nullptr) *why = std::move(m);
    if (position != nullptr) *position = p;
    return nullptr;
  };
  const int size = static_cast<int>(text.size());
  const std::string name(UserExpressionNames(kind)[static_cast<std::size_t>(expression)]);
  const int assignment = FindAssignment(text);
  if (assignment >= 0) {
    return fail("'=' is not allowed in an expression (use == to compare)", assignment);
  }
  const std::vector<std::string>& variables = UserExpressionVariables(kind, expression);
  auto impl = std::make_unique<Impl>();
  try {
    DefineAliases(&impl->parser);
    for (std::size_t i = 0; i < variables.size(); ++i) {
      impl->parser.DefineVar(variables[i], &slots[i]);
    }
    impl->parser.SetExpr(std::string(text));
    int results = 0;
    impl->parser.Eval(results);  // compiles the byte code now, not at the first real call
    if (results != 1) {
      const int comma = FindTopLevelComma(text);
      return fail("the expression gives " + std::to_string(results) +
                      " values (a comma separates function arguments only)",
                  comma >= 0 ? comma : 0);
    }
  } catch (const mu::Parser::exception_type& e) {
    pos = std::clamp(e.GetPos(), 0, size);
    const std::string& token = e.GetToken();
    switch (e.GetCode()) {
      case mu::ecUNASSIGNABLE_TOKEN: {
        std::string tok = token;
        while (!tok.empty() && !IsIdentifierChar(tok.back())) tok.pop_back();
        const bool identifier =
            !tok.empty() &&
            (std::isalpha(static_cast<unsigned char>(tok[0])) != 0 || tok[0] == '_');
        if (!identifier) {
          message = "unexpected character" + std::string(tok.empty() ? "" : "s") + " '" +
                    (tok.empty() ? Trim(token) : tok) + "'";
          break;
        }
        const std::size_t after = static_cast<std::size_t>(pos) + tok.size();
        if (after < text.size() && text[after] == '(') {
          message = "unknown function '" + tok + "'";
          break;
        }
        if (pos > 0 && pos <= size && (tok[0] == 'D' || tok[0] == 'd') &&
            std::isdigit(static_cast<unsigned char>(text[static_cast<std::size_t>(pos) - 1])) !=
                0) {
          message = "a Fortran D exponent is not understood here (write " +
                    std::string(text.substr(0, static_cast<std::size_t>(pos))) + "E" +
                    tok.substr(1) + ")";
          break;
        }
        message = "undefined variable '" + tok + "' (" + name + " may use " +
                  VariableList(kind, expression) + ")";
        const std::string upper = Upper(tok);
        if (upper != tok &&
            std::find(variables.begin(), variables.end(), upper) != variables.end()) {
          message =
              "undefined variable '" + tok + "' (variable names are upper case: " + upper + ")";
        }
        break;
      }
      case mu::ecEMPTY_EXPRESSION:
        message = "the expression is empty";
        pos = 0;
        break;
      case mu::ecUNEXPECTED_EOF:
        message = "the expression ends unexpectedly";
        pos = size;
        break;
      case mu::ecUNEXPECTED_OPERATOR:
        message = CleanMessage(e.GetMsg());
        if (token == "*" && pos > 0 && text[static_cast<std::size_t>(pos) - 1] == '*') {
          message += " (use ^ for a power)";
        }
        break;
      case mu::ecMISSING_PARENS:
        message = "missing closing parenthesis";
        pos = size;
        break;
      default:
        message = CleanMessage(e.GetMsg());
        break;
    }
    return fail(message, pos);
  }
  return std::unique_ptr<UserExpressionProgram>(new UserExpressionProgram(std::move(impl)));
}

double UserExpressionProgram::Evaluate() {
  try {
    return impl_->parser.Eval();
  } catch (const mu::Parser::exception_type&) {
    return std::nan("");  // not expected after a successful compile; callers check isfinite
  }
}

bool CheckUserExpression(UserModelKind kind, int expression, std::string_view text,
                         std::string* why, int* position) {
  std::array<double, 24> slots{};
  for (double& s : slots) s = 1.0;
  return UserExpressionProgram::Compile(kind, expression, text, slots.data(), why, position) !=
         nullptr;
}

}  // namespace seadyn::common
