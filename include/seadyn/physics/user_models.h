#pragma once
/// \file
/// User-defined models (the manual's DRAGCO, TFNUSR and CURUSR, appendix H) as muparser
/// expressions from the DRAG, TFNU and CURU data sets (deck/user_records.h, built by
/// model/user_model_builder.h).
///
/// Two objects:
///  - UserModels: the definitions of one problem (expression texts, checked at read time),
///    immutable. The Model holds it as `std::shared_ptr<const UserModels>` (null or empty when
///    the deck defines none). Copyable, cheap to share, safe to read from any thread.
///  - UserModelEvaluator: compiled muparser parsers bound to the evaluator's own variable
///    slots. Non-copyable and non-movable (muparser keeps pointers to the variables): create
///    one per solver (per thread) with UserModelEvaluator::Create. It is thread-compatible:
///    one evaluator must not be used by two threads at once; two evaluators of the same
///    UserModels are independent. Every evaluation call is allocation-free (the parsers are
///    compiled in Create; a lookup by model number is a binary search).
///
/// Evaluation never throws and never returns a non-finite value silently: a NaN or infinite
/// result is reported (false, with a message naming the model and the arguments).

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace seadyn::physics {

/// A user drag model (DRAG record): CN and CT as expressions of REN, RET, ITYPE, NUM, INDRAG
/// (CT may use CN).
struct UserDragModel {
  int number = 0;  ///< NUM: the drag code IDRG / IDRB that selects it
  std::string cn;  ///< CN expression
  std::string ct;  ///< CT expression ("0" when not given)
};

/// A user time function (TFNU record N): F as an expression of T and P1..P20.
struct UserTimeFunction {
  int number = 0;  ///< N: serves TFUN entries with code -N
  std::string f;
};

/// A user flow field (CURU record N): VX, VY, VZ of X, Y, Z, T and P1..P10.
struct UserFlowField {
  int number = 0;                ///< N: serves FLOW fields with code -N
  std::array<std::string, 3> v;  ///< VX, VY, VZ ("0" when not given)
};

/// The user models of one problem, sorted by number within each kind.
class UserModels {
 public:
  UserModels() = default;

  bool empty() const { return drag_.empty() && time_functions_.empty() && flows_.empty(); }
  /// Index into drag_models() of model `number`, or -1.
  int FindDrag(int number) const;
  int FindTimeFunction(int number) const;
  int FindFlow(int number) const;

  const std::vector<UserDragModel>& drag_models() const { return drag_; }
  const std::vector<UserTimeFunction>& time_functions() const { return time_functions_; }
  const std::vector<UserFlowField>& flows() const { return flows_; }

  /// For building UserModels in tests or tools. Keeps each vector sorted by number.
  void AddDrag(UserDragModel m);
  void AddTimeFunction(UserTimeFunction f);
  void AddFlow(UserFlowField f);

 private:
  std::vector<UserDragModel> drag_;
  std::vector<UserTimeFunction> time_functions_;
  std::vector<UserFlowField> flows_;
};

/// Compiled parsers of a UserModels, with their variables. See the file comment.
class UserModelEvaluator {
 public:
  /// Compiles every expression of `models`. Returns null and sets `*why` when one fails to
  /// compile (cannot happen for records the reader accepted; a hand-built UserModels may).
  static std::unique_ptr<UserModelEvaluator> Create(const UserModels& models,
                                                    std::string* why = nullptr);
  ~UserModelEvaluator();
  UserModelEvaluator(const UserModelEvaluator&) = delete;
  UserModelEvaluator& operator=(const UserModelEvaluator&) = delete;
  UserModelEvaluator(UserModelEvaluator&&) = delete;
  UserModelEvaluator& operator=(UserModelEvaluator&&) = delete;

  bool HasDrag(int number) const;
  bool HasTimeFunction(int number) const;
  bool HasFlow(int number) const;

  /// The DRAGCO call: CN and CT of drag model `number` (NUM) for component type `itype`
  /// (1 sphere, 2 cylindrical buoy, 3 cable) at Reynolds numbers `ren`, `ret`, with the PROB
  /// INDRAG value `indrag`. False (with `*why`) when model `number` is not defined or a result
  /// is not finite.
  bool Drag(int indrag, int itype, int number, double ren, double ret, double* cn, double* ct,
            std::string* why = nullptr);
  /// False when neither expression of drag model `number` can depend on REN or RET: every
  /// name in them is ITYPE, NUM, INDRAG, CN, PI or a pure function of muparser or the
  /// aliases (a conservative scan of the texts, made in Create). Its coefficients are then a
  /// function of (INDRAG, ITYPE, NUM) alone and their Reynolds-number slopes are exactly zero
  /// (DragCoefficientModel skips the differences and caches the values). True for an
  /// undefined model.
  bool DragDependsOnReynolds(int number) const;

  /// The TFNUSR call: F of user time function `number` at time `t` with TPARM `parameters`.
  bool TimeFunction(int number, double t, const std::array<double, 20>& parameters, double* f,
                    std::string* why = nullptr);

  /// The CURUSR call at one point: the flow velocity (L/T) of user field `number` at `x`,
  /// time `t`, with FLPAR `parameters`.
  bool Flow(int number, const Eigen::Vector3d& x, double t,
            const std::array<double, 10>& parameters, Eigen::Vector3d* v,
            std::string* why = nullptr);

 private:
  struct Impl;
  explicit UserModelEvaluator(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace seadyn::physics
