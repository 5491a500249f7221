// libFuzzer target: the deck reader, the model builder and the subanalysis builder.
//
// The bytes are a deck. They go through run::CheckDeck (deck::ReadDeck, then model::BuildModel
// of every PROB problem when the deck read cleanly) and the listing (run::EchoDeck) as
// `seadyn check` runs them; every SAO of a built problem is then resolved by
// model::BuildSubanalysis from the model's initial state. When the deck has read errors, every
// PROB problem with no read error on its own lines is then built, as the bad-deck tests do
// (test/decks/decks_test.cc), and its SAOs resolved. Besides the sanitizers' checks it stops on
// a built model or initial state that holds a NaN or an infinity (bad input must give an error,
// never a NaN), on an error whose message is empty and on a subanalysis refused without a
// message.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/reader.h"
#include "seadyn/model/builder.h"
#include "seadyn/model/subanalysis_builder.h"
#include "seadyn/run/check.h"
#include "seadyn/run/echo.h"

namespace {

using seadyn::deck::Diagnostic;
using seadyn::deck::Diagnostics;
using seadyn::deck::Problem;
using seadyn::model::BuildResult;

[[noreturn]] void Fail(const char* what, int index) {
  std::fprintf(stderr, "deck_fuzz: %s (index %d)\n", what, index);
  std::abort();
}

bool Finite(double v) { return std::isfinite(v); }

/// Stops when the model or its initial state holds a non-finite number.
void CheckFinite(const BuildResult& b) {
  for (const seadyn::model::Node& n : b.model.nodes) {
    if (!n.position.allFinite()) Fail("a node position is not finite", n.id.number);
  }
  for (const seadyn::model::Element& e : b.model.elements) {
    if (!Finite(e.initial_tension) || !Finite(e.dummy_tension) || !Finite(e.unstretched_length) ||
        !Finite(e.initial_length)) {
      Fail("an element's length or tension is not finite", e.id.number);
    }
  }
  const seadyn::model::State& s = b.state;
  if (!s.positions.allFinite() || !s.velocities.allFinite() || !s.unstretched_lengths.allFinite() ||
      !s.tensions.allFinite()) {
    Fail("the initial state is not finite", 0);
  }
}

/// Stops on an error without a message; formats every diagnostic.
void CheckDiagnostics(const Diagnostics& diags) {
  int i = 0;
  for (const Diagnostic& d : diags.all()) {
    if (d.message.empty()) Fail("a diagnostic has no message", i);
    if (diags.Format(d).empty()) Fail("a diagnostic formats as nothing", i);
    ++i;
  }
}

/// Resolves every SAO of `problem` against its built model, starting each from the initial
/// state (the solver would start a later SAO from the one before's end); stops on a refusal
/// without a message.
void BuildSubanalyses(const Problem& problem, const BuildResult& built) {
  Diagnostics diags("fuzz.sdn");
  seadyn::model::SubanalysisContext context;
  context.diags = &diags;
  context.definition = &problem.definition;
  int index = 0;
  for (const seadyn::deck::Sao& sao : problem.saos) {
    seadyn::model::Subanalysis resolved;
    std::vector<std::string> messages;
    if (!seadyn::model::BuildSubanalysis(built.model, sao, built.state, context, &resolved,
                                         &messages) &&
        messages.empty()) {
      Fail("a subanalysis was refused without a message", index);
    }
    for (const std::string& m : messages) {
      if (m.empty()) Fail("a subanalysis message is empty", index);
    }
    ++index;
  }
  CheckDiagnostics(diags);
}

/// The first line of a problem: its first title record (or its flag when it has none).
int FirstLine(const Problem& p) { return p.titles.empty() ? p.pos.line : p.titles.front().line; }

/// test/decks/decks_test.cc's ReadAndBuild on a deck already read: builds each PROB problem
/// with no error of `read` on its lines (from its first title record to the next problem's; an
/// error without a line blocks every problem).
void BuildCleanProblems(const seadyn::deck::Deck& deck, const std::vector<Diagnostic>& read) {
  Diagnostics diags("fuzz.sdn");
  const std::vector<Problem>& problems = deck.problems;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const int first = i == 0 ? 1 : FirstLine(problems[i]);
    const int last =
        i + 1 < problems.size() ? FirstLine(problems[i + 1]) - 1 : std::numeric_limits<int>::max();
    bool clean = !problems[i].is_restart();
    for (const Diagnostic& d : read) {
      if (d.severity != seadyn::deck::Severity::kError) continue;
      if (d.pos.line == 0 || (d.pos.line >= first && d.pos.line <= last)) clean = false;
    }
    if (!clean) continue;
    const auto built = seadyn::model::BuildModel(problems[i].definition, &diags);
    if (!built) continue;
    CheckFinite(*built);
    BuildSubanalyses(problems[i], *built);
  }
  CheckDiagnostics(diags);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // `seadyn check`: read, build, list.
  Diagnostics diags("fuzz.sdn");
  const seadyn::run::CheckedDeck checked = seadyn::run::CheckDeck(text, &diags);
  bool built_any = false;
  for (std::size_t i = 0; i < checked.builds.size(); ++i) {
    const auto& built = checked.builds[i];
    if (!built) continue;
    CheckFinite(*built);
    BuildSubanalyses(checked.deck.problems[i], *built);
    built_any = true;
  }
  CheckDiagnostics(diags);
  if (seadyn::run::EchoDeck(checked, "fuzz.sdn").empty()) Fail("the listing is empty", 0);
  // CheckDeck builds every PROB problem of a deck that read without errors and none of any
  // other. When none was built, its errors are the reader's (or each problem has a build error
  // on its own lines, and nothing is built again): build as the bad-deck tests do.
  if (!built_any && diags.has_errors()) BuildCleanProblems(checked.deck, diags.all());
  return 0;
}
