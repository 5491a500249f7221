// User-defined models (DRAG, TFNU, CURU expressions) and their evaluator.

#include "seadyn/physics/user_models.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <sstream>
#include <utility>

#include "seadyn/common/format.h"
#include "seadyn/common/user_expression.h"

namespace seadyn::physics {
namespace {

template <typename T>
int FindByNumber(const std::vector<T>& v, int number) {
  const auto it =
      std::lower_bound(v.begin(), v.end(), number, [](const T& a, int n) { return a.number < n; });
  return it != v.end() && it->number == number ? static_cast<int>(it - v.begin()) : -1;
}

template <typename T>
void InsertSorted(std::vector<T>* v, T item) {
  const auto it = std::lower_bound(v->begin(), v->end(), item.number,
                                   [](const T& a, int n) { return a.number < n; });
  if (it != v->end() && it->number == item.number) return;  // the first definition wins
  v->insert(it, std::move(item));
}

/// True when `text` may depend on REN or RET: it names something other than the drag
/// variables without the Reynolds numbers (ITYPE, NUM, INDRAG, CN), PI, muparser's constants
/// and pure functions, and the upper-case aliases of common/user_expression.cc. Conservative: an
/// unknown name counts as a dependence.
bool MayDependOnReynolds(const std::string& text) {
  static const char* const kPure[] = {
      "ITYPE", "NUM",   "INDRAG", "CN",    "PI",    "_pi",  "_e",    "SQRT", "ABS",  "EXP",
      "LOG",   "LOG10", "SIN",    "COS",   "TAN",   "ASIN", "ACOS",  "ATAN", "SINH", "COSH",
      "TANH",  "MIN",   "MAX",    "sin",   "cos",   "tan",  "asin",  "acos", "atan", "sinh",
      "cosh",  "tanh",  "asinh",  "acosh", "atanh", "log2", "log10", "log",  "ln",   "exp",
      "sqrt",  "sign",  "rint",   "abs",   "min",   "max",  "sum",   "avg"};
  const auto ident_start = [](char c) {
    return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_';
  };
  const auto ident_char = [&](char c) {
    return ident_start(c) || std::isdigit(static_cast<unsigned char>(c)) != 0;
  };
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '.') {
      // A number, with its exponent (1e-5: the "e" is no name).
      while (i < text.size() &&
             (std::isdigit(static_cast<unsigned char>(text[i])) != 0 || text[i] == '.')) {
        ++i;
      }
      if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
        if (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])) != 0) {
          i = j;
          while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) != 0) ++i;
        }
      }
      continue;
    }
    if (!ident_start(c)) {
      ++i;
      continue;
    }
    const std::size_t b = i;
    while (i < text.size() && ident_char(text[i])) ++i;
    const std::string name = text.substr(b, i - b);
    if (std::find(std::begin(kPure), std::end(kPure), name) == std::end(kPure)) return true;
  }
  return false;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// UserModels

int UserModels::FindDrag(int number) const { return FindByNumber(drag_, number); }
int UserModels::FindTimeFunction(int number) const { return FindByNumber(time_functions_, number); }
int UserModels::FindFlow(int number) const { return FindByNumber(flows_, number); }

void UserModels::AddDrag(UserDragModel m) { InsertSorted(&drag_, std::move(m)); }
void UserModels::AddTimeFunction(UserTimeFunction f) {
  InsertSorted(&time_functions_, std::move(f));
}
void UserModels::AddFlow(UserFlowField f) { InsertSorted(&flows_, std::move(f)); }

// ---------------------------------------------------------------------------------------------
// UserModelEvaluator

using common::UserExpressionProgram;
using common::UserModelKind;

struct UserModelEvaluator::Impl {
  // Variable slots, in the order of common::UserExpressionVariables.
  std::array<double, 6> drag{};   // REN RET ITYPE NUM INDRAG CN
  std::array<double, 21> time{};  // T P1..P20
  std::array<double, 14> flow{};  // X Y Z T P1..P10

  struct Drag {
    int number = 0;
    std::unique_ptr<UserExpressionProgram> cn, ct;
    bool reynolds = true;  // MayDependOnReynolds of either expression
  };
  struct Time {
    int number = 0;
    std::unique_ptr<UserExpressionProgram> f;
  };
  struct Flow {
    int number = 0;
    std::array<std::unique_ptr<UserExpressionProgram>, 3> v;
  };
  std::vector<Drag> drags;  // sorted by number (as UserModels)
  std::vector<Time> times;
  std::vector<Flow> flows;
};

UserModelEvaluator::UserModelEvaluator(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
UserModelEvaluator::~UserModelEvaluator() = default;

std::unique_ptr<UserModelEvaluator> UserModelEvaluator::Create(const UserModels& models,
                                                               std::string* why) {
  auto impl = std::make_unique<Impl>();
  bool ok = true;
  const auto compile = [&](UserModelKind kind, int expression, const std::string& text,
                           double* slots, int number) {
    std::string message;
    int pos = 0;
    auto program = UserExpressionProgram::Compile(kind, expression, text, slots, &message, &pos);
    if (program == nullptr && ok) {
      ok = false;
      if (why != nullptr) {
        *why =
            std::string(common::UserModelKeyword(kind)) + " model " + std::to_string(number) +
            ", " +
            std::string(common::UserExpressionNames(kind)[static_cast<std::size_t>(expression)]) +
            " '" + text + "', character " + std::to_string(pos + 1) + ": " + message;
      }
    }
    return program;
  };
  for (const UserDragModel& m : models.drag_models()) {
    Impl::Drag& d = impl->drags.emplace_back();
    d.number = m.number;
    d.cn = compile(UserModelKind::kDrag, 0, m.cn, impl->drag.data(), m.number);
    d.ct = compile(UserModelKind::kDrag, 1, m.ct, impl->drag.data(), m.number);
    d.reynolds = MayDependOnReynolds(m.cn) || MayDependOnReynolds(m.ct);
  }
  for (const UserTimeFunction& f : models.time_functions()) {
    Impl::Time& t = impl->times.emplace_back();
    t.number = f.number;
    t.f = compile(UserModelKind::kTimeFunction, 0, f.f, impl->time.data(), f.number);
  }
  for (const UserFlowField& f : models.flows()) {
    Impl::Flow& v = impl->flows.emplace_back();
    v.number = f.number;
    for (int i = 0; i < 3; ++i) {
      v.v[static_cast<std::size_t>(i)] = compile(
          UserModelKind::kFlow, i, f.v[static_cast<std::size_t>(i)], impl->flow.data(), f.number);
    }
  }
  if (!ok) return nullptr;
  return std::unique_ptr<UserModelEvaluator>(new UserModelEvaluator(std::move(impl)));
}

bool UserModelEvaluator::HasDrag(int number) const {
  return FindByNumber(impl_->drags, number) >= 0;
}
bool UserModelEvaluator::DragDependsOnReynolds(int number) const {
  const int k = FindByNumber(impl_->drags, number);
  return k < 0 || impl_->drags[static_cast<std::size_t>(k)].reynolds;
}
bool UserModelEvaluator::HasTimeFunction(int number) const {
  return FindByNumber(impl_->times, number) >= 0;
}
bool UserModelEvaluator::HasFlow(int number) const {
  return FindByNumber(impl_->flows, number) >= 0;
}

bool UserModelEvaluator::Drag(int indrag, int itype, int number, double ren, double ret, double* cn,
                              double* ct, std::string* why) {
  *cn = 0.0;
  *ct = 0.0;
  const int k = FindByNumber(impl_->drags, number);
  if (k < 0) {
    if (why != nullptr) *why = "drag model " + std::to_string(number) + " (DRAG) is not defined";
    return false;
  }
  Impl::Drag& d = impl_->drags[static_cast<std::size_t>(k)];
  std::array<double, 6>& s = impl_->drag;
  s[0] = ren;
  s[1] = ret;
  s[2] = itype;
  s[3] = number;
  s[4] = indrag;
  s[5] = 0.0;
  const double n = d.cn->Evaluate();
  s[5] = n;
  const double t = d.ct->Evaluate();
  if (!std::isfinite(n) || !std::isfinite(t)) {
    if (why != nullptr) {
      *why =
          "DRAG model " + std::to_string(number) + " gives " +
          (std::isfinite(n) ? "CT = " + common::FormatG(t, 10) : "CN = " + common::FormatG(n, 10)) +
          " at REN = " + common::FormatG(ren, 10) + ", RET = " + common::FormatG(ret, 10) +
          ", ITYPE = " + std::to_string(itype);
    }
    return false;
  }
  *cn = n;
  *ct = t;
  return true;
}

bool UserModelEvaluator::TimeFunction(int number, double t,
                                      const std::array<double, 20>& parameters, double* f,
                                      std::string* why) {
  *f = 0.0;
  const int k = FindByNumber(impl_->times, number);
  if (k < 0) {
    if (why != nullptr) {
      *why = "user time function " + std::to_string(number) + " (TFNU) is not defined";
    }
    return false;
  }
  std::array<double, 21>& s = impl_->time;
  s[0] = t;
  std::copy(parameters.begin(), parameters.end(), s.begin() + 1);
  const double v = impl_->times[static_cast<std::size_t>(k)].f->Evaluate();
  if (!std::isfinite(v)) {
    if (why != nullptr) {
      *why = "TFNU model " + std::to_string(number) + " gives F = " + common::FormatG(v, 10) +
             " at T = " + common::FormatG(t, 10);
    }
    return false;
  }
  *f = v;
  return true;
}

bool UserModelEvaluator::Flow(int number, const Eigen::Vector3d& x, double t,
                              const std::array<double, 10>& parameters, Eigen::Vector3d* v,
                              std::string* why) {
  v->setZero();
  const int k = FindByNumber(impl_->flows, number);
  if (k < 0) {
    if (why != nullptr) {
      *why = "user flow field " + std::to_string(number) + " (CURU) is not defined";
    }
    return false;
  }
  std::array<double, 14>& s = impl_->flow;
  s[0] = x[0];
  s[1] = x[1];
  s[2] = x[2];
  s[3] = t;
  std::copy(parameters.begin(), parameters.end(), s.begin() + 4);
  Impl::Flow& f = impl_->flows[static_cast<std::size_t>(k)];
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    out[i] = f.v[static_cast<std::size_t>(i)]->Evaluate();
    if (!std::isfinite(out[i])) {
      if (why != nullptr) {
        static constexpr const char* kNames[] = {"VX", "VY", "VZ"};
        *why = "CURU model " + std::to_string(number) + " gives " + kNames[i] + " = " +
               common::FormatG(out[i], 10) + " at X = " + common::FormatG(x[0], 10) +
               ", Y = " + common::FormatG(x[1], 10) + ", Z = " + common::FormatG(x[2], 10) +
               ", T = " + common::FormatG(t, 10);
      }
      return false;
    }
  }
  *v = out;
  return true;
}

}  // namespace seadyn::physics
