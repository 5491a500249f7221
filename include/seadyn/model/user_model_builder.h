#pragma once
/// \file
/// The user models (DRAG, TFNU, CURU records: our extension) of a problem definition, and the
/// check that every drag code, FLOW code and TFUN code calling a user model has one.

#include <memory>
#include <vector>

#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/problem_records.h"
#include "seadyn/deck/user_records.h"
#include "seadyn/physics/user_models.h"

namespace seadyn::model {

/// The valid records' expressions (invalid records are skipped: the reader reported them).
/// Never null.
std::shared_ptr<const physics::UserModels> UserModelsFromRecords(
    const std::vector<deck::UserModelRecord>& records);

/// Reports every reference to a user model that `models` (may be null) does not define: a MATE
/// IDRG or BODY IDRB drag code with PROB INDRAG != 0, a FLOW IFLCOD < 0, a TFUN ITFCOD < 0, each
/// at its word. False when one is missing.
bool CheckUserModelReferences(const deck::ProblemDefinition& def, const physics::UserModels* models,
                              deck::Diagnostics* diags);

}  // namespace seadyn::model
