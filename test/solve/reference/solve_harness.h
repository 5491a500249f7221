#pragma once
/// \file
/// Test harness for the static validation tests: reads a deck text, builds its first problem
/// and runs its DEAD/LIVE subanalyses one after the other through solve::SolveStatic, the
/// State of each feeding the next (as the session does).
///
/// This is the one header of test/solve/reference that calls the code under test; none of the
/// reference solutions (discrete_chain.h, elastic_catenary.h, towed_cable.h, vertical_line.h)
/// includes it or anything of seadyn_core.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "../../sao_shims.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/reader.h"
#include "seadyn/model/builder.h"
#include "seadyn/run/check.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::validation {

/// "converged", "completed", "failed".
inline const char* StatusName(solve::SolveStatus s) {
  switch (s) {
    case solve::SolveStatus::kConverged:
      return "converged";
    case solve::SolveStatus::kCompleted:
      return "completed";
    case solve::SolveStatus::kFailed:
      return "failed";
  }
  return "?";
}

/// A deck read and built, and its static SAOs run.
struct StaticRun {
  explicit StaticRun(const std::string& label) : diags(label) {}
  deck::Diagnostics diags;
  run::CheckedDeck checked;
  bool built = false;
  std::vector<solve::StaticResult> results;  ///< one per SAO run (stops after a failure)
  double seconds = 0.0;                      ///< wall time of the SolveStatic calls

  const model::Model& model() const { return checked.builds.at(0)->model; }
  const model::State& initial() const { return checked.builds.at(0)->state; }
  const solve::StaticResult& last() const { return results.back(); }
  bool ok() const {
    if (!built || results.empty()) return false;
    for (const solve::StaticResult& r : results) {
      if (r.summary.failed()) return false;
    }
    return true;
  }
  /// Every message of every SAO, one per line (for failure output).
  std::string Messages() const {
    std::string s = diags.FormatAll();
    for (std::size_t i = 0; i < results.size(); ++i) {
      s += "SAO " + std::to_string(i + 1) + ": " + StatusName(results[i].summary.status) + ", " +
           std::to_string(results[i].summary.iterations) + " iterations, residual " +
           std::to_string(results[i].summary.residual) + "\n";
      for (const std::string& m : results[i].summary.messages) s += "  " + m + "\n";
    }
    return s;
  }
};

/// Reads and builds `text`; runs every SAO of its first problem (or only the first
/// `max_saos`), stopping after a failed one.
inline StaticRun RunStaticDeck(const std::string& text, const std::string& label = "test.sdn",
                               int max_saos = 1000) {
  StaticRun r(label);
  r.checked = run::CheckDeck(text, &r.diags);
  if (r.diags.has_errors() || r.checked.builds.empty() || !r.checked.builds[0]) return r;
  r.built = true;
  const deck::Problem& problem = r.checked.deck.problems.at(0);
  model::State state = r.checked.builds[0]->state;
  const auto t0 = std::chrono::steady_clock::now();
  int run = 0;
  for (const deck::Sao& sao : problem.saos) {
    if (run++ >= max_saos) break;
    solve::StaticContext context;
    model::SubanalysisContext resolve;
    resolve.diags = &r.diags;
    r.results.push_back(
        solve::SolveStatic(r.checked.builds[0]->model, sao, context, state, resolve));
    state = r.results.back().state;
    if (r.results.back().summary.failed()) break;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/// Position of deck node `number` in `state`.
inline Eigen::Vector3d Node(const model::State& state, int number) {
  return state.positions.segment<3>(3 * (number - 1));
}

/// The reaction at deck node `number` in `result` (zero when the node has none).
inline Eigen::Vector3d ReactionAt(const solve::StaticResult& result, int number) {
  for (const solve::Reaction& r : result.reactions) {
    if (r.node.number == number) return r.force;
  }
  return Eigen::Vector3d::Zero();
}

/// True when every number of the result (positions, velocities, tensions, unstretched
/// lengths, reactions, frames) is finite.
inline bool AllFinite(const solve::StaticResult& result) {
  const auto state_ok = [](const model::State& s) {
    return s.positions.allFinite() && s.velocities.allFinite() && s.tensions.allFinite() &&
           s.unstretched_lengths.allFinite() && std::isfinite(s.time);
  };
  if (!state_ok(result.state) || !std::isfinite(result.summary.residual)) return false;
  for (const solve::Reaction& r : result.reactions) {
    if (!r.force.allFinite()) return false;
  }
  for (const solve::Frame& f : result.frames) {
    if (!state_ok(f.state) || !std::isfinite(f.load_factor)) return false;
    for (const solve::Reaction& r : f.reactions) {
      if (!r.force.allFinite()) return false;
    }
  }
  return true;
}

}  // namespace seadyn::validation
