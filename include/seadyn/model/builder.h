#pragma once
/// \file
/// The model builder: typed problem-definition records (deck/problem_records.h) -> a const
/// Model plus its initial State (User's Manual section 6, messages of section 10.1).
///
/// What it does, in order: the PROB flags; the tables (FLUI, MATE, BODY, LIMI, FLOW, TFUN,
/// INVE); the nodes, from the NODE and LINE records in input order (NODE KSKP generation,
/// straight and catenary LINE generation; the last definition of a node wins); the completeness
/// check (NODES OMITTED IN GENERATION); the master/slave structure, angle nodes and rigid
/// bodies (SHIP, mooring buoys); body and limit locations (BLOC, LLOC, LINE LIMCAT); the
/// elements (ELEM generation, TENS, the ISIGO initial state); the strum strings.
///
/// Every error is reported (never only the first), positioned at the record and word it is
/// about, e.g.
///   `deck.sdn:42:9: error: ELEM record 12, word 3 (IT2): node 105 is not defined (PROB
///   declares 100 nodes)`
/// with the manual's own words in capitals where section 10.1 has a message for it:
///   `... PROB record, word 1 (NN): NODES OMITTED IN GENERATION: 4 of the 11 nodes are not
///   defined by NODE or LINE records: nodes 4, 7-9`.
/// TFUN code 4 reads its tape file (deck/tape_file.h) here, once: a relative name is relative
/// to the directory of diags->file(), the deck's path; the file's errors are the TFUN record's
/// word 15 (`TFUN record 1, word 15 (FILE): /data/heave.tape:7:12: expected a number ...`).
/// The builder never throws or aborts on user input. It runs in time linear in the size of
/// the problem (and of its tape files).

#include <optional>
#include <vector>

#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/problem_records.h"
#include "seadyn/deck/ship_loads.h"
#include "seadyn/model/model.h"
#include "seadyn/model/state.h"

namespace seadyn::model {

struct BuildResult {
  Model model;
  State state;
};

/// Builds the model of one PROB problem. Reports every error to `diags` (never stops at the
/// first; warnings too); returns nullopt when there was any error in this problem.
/// `ship_loads`, when given, is the appendix B block of the run (NSFILE > 0): it lets the
/// builder check LSHP against the ships on it and default WDEPTH from the file ship's draft.
std::optional<BuildResult> BuildModel(const deck::ProblemDefinition& def, deck::Diagnostics* diags,
                                      const std::vector<deck::ShipLoadData>* ship_loads = nullptr);

/// "nodes 4, 7-9" / "node 4": a compact list of the numbers (ascending, each once) for
/// messages. At most `max_ranges` ranges are written, then ", ..." follows.
std::string CompactNumberList(const std::vector<int>& numbers, const char* singular,
                              const char* plural, int max_ranges = 20);

}  // namespace seadyn::model
