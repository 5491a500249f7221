#pragma once
// Test helper shared by the core tests: a deck read and its first problem built, ready to run
// its SAOs, with the reader's and builder's messages failing the test that loads it.

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sao_shims.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/reader.h"
#include "seadyn/model/builder.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::test_support {

/// A deck read and built (problem 1).
struct DeckCase {
  deck::Diagnostics diags{"t.sdn"};
  deck::Deck deck;
  std::optional<model::BuildResult> built;

  const model::Model& model() const { return built->model; }
  const model::State& state() const { return built->state; }
  const deck::Sao& sao(int i) const { return deck.problems[0].saos[static_cast<std::size_t>(i)]; }
  int sao_count() const { return static_cast<int>(deck.problems[0].saos.size()); }
};

/// Reads `text` and builds its first problem. A deck with no problem, or a model that does not
/// build, adds a test failure with the messages (`built` is then empty); with
/// `fail_on_deck_errors` any deck error does too.
inline std::unique_ptr<DeckCase> LoadDeck(const std::string& text,
                                          bool fail_on_deck_errors = false) {
  auto c = std::make_unique<DeckCase>();
  c->deck = deck::ReadDeck(text, &c->diags);
  if (c->deck.problems.empty() || (fail_on_deck_errors && c->diags.has_errors())) {
    ADD_FAILURE() << "deck errors:\n" << c->diags.FormatAll();
    return c;
  }
  c->built = model::BuildModel(c->deck.problems[0].definition, &c->diags,
                               c->deck.ship_loads.empty() ? nullptr : &c->deck.ship_loads);
  if (!c->built) ADD_FAILURE() << "build failed:\n" << c->diags.FormatAll();
  return c;
}

/// Runs every SAO of the case's first problem in order with SolveStatic (each from the last
/// one's final state, from the built state first); returns the results.
inline std::vector<solve::StaticResult> RunStaticSaos(const DeckCase& c) {
  std::vector<solve::StaticResult> out;
  model::State state = c.built->state;
  for (int i = 0; i < c.sao_count(); ++i) {
    solve::StaticContext ctx;
    out.push_back(solve::SolveStatic(c.model(), c.sao(i), ctx, state));
    state = out.back().state;
  }
  return out;
}

/// The messages one per line (for failure output and exact comparisons).
inline std::string JoinLines(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& m : v) s += m + "\n";
  return s;
}

}  // namespace seadyn::test_support
