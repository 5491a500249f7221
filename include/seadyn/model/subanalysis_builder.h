#pragma once
/// \file
/// Builds the resolved subanalysis (model/subanalysis.h) from the deck's SAO records, checked
/// against the model and the start State: the only code after the reader that names record
/// words. Every error is reported at the record's word, as the deck reader's are, e.g.
///   "DEAD subanalysis, LOAD record 2, word 6 (NBEG): node 105 is not defined (PROB declares
///   100 nodes)".

#include <optional>
#include <string>
#include <vector>

#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/problem_records.h"
#include "seadyn/deck/sao_records.h"
#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/model/subanalysis.h"

namespace seadyn::physics {
class UserModels;
}  // namespace seadyn::physics

namespace seadyn::model {

/// What the builder checks against and where it reports, besides the model and the start.
struct SubanalysisContext {
  /// Where the errors go as deck errors at the record's word; may be null (they are in the
  /// messages as well).
  deck::Diagnostics* diags = nullptr;
  /// Names the SAO in the messages; empty: "<TYPE> subanalysis" ("DYN subanalysis").
  std::string label;
  /// The user models a time function or a flow field calls (null: the model's own).
  const physics::UserModels* user_models = nullptr;
  /// The problem definition the model was built from: its SHIP and STRU records are named in
  /// the "not supported yet" messages (null: the model's ships and strumming strings are).
  const deck::ProblemDefinition* definition = nullptr;
};

/// What this version cannot run of `sao` yet, one message each ("SURF record (line 31):
/// surface currents are not supported yet"): ships, SURF, WIND, STEP heading sweeps, and
/// strumming in a LIVE with CEPS ≠ 0. Empty when the SAO can go (always for MODE and CHEK).
std::vector<std::string> UnsupportedRecords(const Model& model, const deck::Sao& sao,
                                            const deck::ProblemDefinition* definition);

/// The options of `sao`, which need no model: its type, method and label (`label`, or
/// "<TYPE> subanalysis"), and what its OUTP, SAVE, SOLU, STEP, TIME, MSOL and CHEK records
/// ask for. The rest of the Subanalysis is empty.
/// The SURF and WIND records against the problem's gravity and fluids, and a heading sweep
/// (STEP words 4-5) against the SAO's SURF, WIND and method: errors at their words. The deck
/// check runs it on every SAO before anything runs; BuildSubanalysis runs it too.
void CheckSurfaceRecords(const Model& model, const deck::Sao& sao, const std::string& label,
                         deck::SetupErrors* errors);

Subanalysis SubanalysisOptions(const deck::Sao& sao, const std::string& label = {});

/// Resolves `sao` for `model` starting from `start` (the State the subanalysis starts from:
/// payout, SBUO and MOVE checks read its constraint codes, active flags and lengths) into
/// `*out`. Returns false with every message in `*messages` (and the record errors in
/// context.diags) when it cannot run: what UnsupportedRecords names (messages only), a record
/// that refers to something the model does not have (a node, element, body, limit, flow field
/// or TFUN), a TFUN that cannot be evaluated, a MOVE motion code a static SAO cannot impose,
/// payout ends that do not fit the structure (7.1.11 notes 2-4), or strumming in DYN or TSSS.
/// `*out` then holds what was resolved (the type, label and options always).
bool BuildSubanalysis(const Model& model, const deck::Sao& sao, const State& start,
                      const SubanalysisContext& context, Subanalysis* out,
                      std::vector<std::string>* messages);

}  // namespace seadyn::model
