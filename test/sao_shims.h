#pragma once
// The solvers called with deck SAOs, as the tests write them: each resolves the SAO with
// model::BuildSubanalysis (against the model and the start State) and runs the solver on the
// resolved form, or returns the failure the solver itself returns when its setup fails (the
// builder's messages, the start State). `resolve` gives the builder's label and diagnostics.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "seadyn/analysis/check.h"
#include "seadyn/analysis/mode.h"
#include "seadyn/deck/sao_records.h"
#include "seadyn/model/subanalysis_builder.h"
#include "seadyn/solve/dynamics.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/payout.h"
#include "seadyn/solve/static_solver.h"
#include "seadyn/solve/stepper.h"
#include "seadyn/solve/tsss.h"

namespace seadyn::solve {

/// The SAO resolved; false with the messages in `*failure` (status failed).
inline bool ResolveForTest(const model::Model& model, const deck::Sao& sao,
                           const model::State& start, const model::SubanalysisContext& resolve,
                           model::Subanalysis* sub, Summary* failure) {
  std::vector<std::string> messages;
  if (model::BuildSubanalysis(model, sao, start, resolve, sub, &messages)) return true;
  failure->status = SolveStatus::kFailed;
  failure->messages = std::move(messages);
  return false;
}

inline StaticOptions StaticOptionsOf(const deck::Sao& sao) {
  return StaticOptions::FromSubanalysis(model::SubanalysisOptions(sao));
}
inline DynamicOptions DynamicOptionsOf(const deck::Sao& sao) {
  return DynamicOptions::FromSubanalysis(model::SubanalysisOptions(sao));
}

inline std::optional<ForceModel> CreateForceModel(const model::Model& model, const deck::Sao& sao,
                                                  const StaticContext& context,
                                                  const model::State& start, Summary* failure,
                                                  const model::SubanalysisContext& resolve = {}) {
  Summary local;
  if (failure == nullptr) failure = &local;
  model::Subanalysis sub;
  if (!ResolveForTest(model, sao, start, resolve, &sub, failure)) return std::nullopt;
  return ForceModel::Create(model, sub, context, start, failure);
}

inline std::optional<Payout> CreatePayout(const model::Model& model, const deck::Sao& sao,
                                          const StaticContext& context, const model::State& start,
                                          const PayoutOptions& options, Summary* failure,
                                          const model::SubanalysisContext& resolve = {}) {
  Summary local;
  if (failure == nullptr) failure = &local;
  model::Subanalysis sub;
  if (!ResolveForTest(model, sao, start, resolve, &sub, failure)) return std::nullopt;
  return Payout::Create(model, sub, context, start, options, failure);
}

/// `sao` null: an empty DYN.
inline std::optional<Stepper> CreateStepper(const model::Model& model, const deck::Sao* sao,
                                            const DynamicOptions& options,
                                            const DynamicContext& context, model::State* start,
                                            Summary* failure,
                                            const model::SubanalysisContext& resolve = {}) {
  Summary local;
  if (failure == nullptr) failure = &local;
  model::Subanalysis sub = model::EmptySubanalysis(model::SaoType::kDyn);
  if (!resolve.label.empty()) sub.label = resolve.label;
  if (sao != nullptr) {
    deck::Sao dyn = *sao;
    dyn.type = model::SaoType::kDyn;
    if (!ResolveForTest(model, dyn, *start, resolve, &sub, failure)) return std::nullopt;
  }
  return Stepper::Create(model, sub, options, context, start, failure);
}

inline StaticResult SolveStatic(const model::Model& model, const deck::Sao& sao,
                                const StaticContext& context, model::State state,
                                const model::SubanalysisContext& resolve = {}) {
  model::Subanalysis sub;
  StaticResult r;
  if (!ResolveForTest(model, sao, state, resolve, &sub, &r.summary)) {
    r.state = std::move(state);
    Frame f;
    f.state = r.state;
    r.frames.push_back(std::move(f));
    return r;
  }
  return SolveStatic(model, sub, context, std::move(state));
}

inline DynamicResult SolveDynamic(const model::Model& model, const deck::Sao& sao,
                                  const DynamicOptions& options, const DynamicContext& context,
                                  model::State start,
                                  const model::SubanalysisContext& resolve = {}) {
  model::Subanalysis sub;
  DynamicResult r;
  r.method = options.method;
  if (!ResolveForTest(model, sao, start, resolve, &sub, &r.summary)) {
    r.state = std::move(start);
    return r;
  }
  return SolveDynamic(model, sub, options, context, std::move(start));
}

inline DynamicResult SolveDynamic(const model::Model& model, const deck::Sao& sao,
                                  const DynamicContext& context, model::State start,
                                  const model::SubanalysisContext& resolve = {}) {
  return SolveDynamic(model, sao, DynamicOptionsOf(sao), context, std::move(start), resolve);
}

inline TsssResult SolveTsss(const model::Model& model, const deck::Sao& sao,
                            const StaticContext& context, model::State start,
                            const model::SubanalysisContext& resolve = {}) {
  model::Subanalysis sub;
  TsssResult r;
  if (!ResolveForTest(model, sao, start, resolve, &sub, &r.summary)) {
    r.state = start;
    Frame f;
    f.load_factor = start.time;
    f.state = std::move(start);
    r.frames.push_back(std::move(f));
    return r;
  }
  return SolveTsss(model, sub, context, std::move(start));
}

}  // namespace seadyn::solve

namespace seadyn::analysis {

inline ModeResult SolveModes(const model::Model& model, const deck::Sao& sao,
                             const ModeContext& context, const model::State& state,
                             const model::SubanalysisContext& resolve = {}) {
  model::Subanalysis sub;
  ModeResult r;
  r.state = state;
  if (!solve::ResolveForTest(model, sao, state, resolve, &sub, &r.summary)) return r;
  return SolveModes(model, sub, context, state);
}

inline CheckResult RunChecks(const model::Model& model, const deck::Sao& sao,
                             const CheckContext& context, const model::State& state,
                             const model::SubanalysisContext& resolve = {}) {
  model::Subanalysis sub;
  CheckResult r;
  if (!solve::ResolveForTest(model, sao, state, resolve, &sub, &r.summary)) return r;
  return RunChecks(model, sub, context, state);
}

}  // namespace seadyn::analysis
