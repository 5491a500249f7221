#pragma once
// Helpers shared by payout.cc and payout_reader.cc (not installed).

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "seadyn/common/format.h"
#include "seadyn/common/text.h"
#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/physics/user_models.h"
#include "seadyn/solve/payout.h"

namespace seadyn::solve::payout_internal {

inline std::string Num(int n) { return std::to_string(n); }

/// A length or time for messages: up to 6 significant digits, no trailing zeros.
inline std::string Fmt(double v) { return common::FormatG(v); }

inline const char* DirectionName(int j) {
  static const char* const kNames[] = {"X", "Y", "Z"};
  return kNames[j];
}

inline std::size_t U(int i) { return static_cast<std::size_t>(i); }

/// The end of element `e` (0-based) that is not node `n` (0-based), or −1 when `e` does not
/// end at `n`. (An element with both ends at `n` returns `n`.)
inline int OtherEnd(const model::Model& m, int e, int n) {
  const model::Element& el = m.elements[U(e)];
  const int a = el.nodes[0].index();
  const int b = el.nodes[1].index();
  if (a == n) return b;
  if (b == n) return a;
  return -1;
}

inline std::string ElementName(int e) { return "element " + Num(e + 1); }
inline std::string NodeName(int n) { return "node " + Num(n + 1); }

}  // namespace seadyn::solve::payout_internal

namespace seadyn::solve {

/// How an element of an end's chain got there.
enum class ChainEntry {
  kStart,     // the payout element or an element for reel-in at the start
  kReserved,  // a reserved element entered by mitosis (payout node changed)
  kLive,      // appended or reused by live growth (payout node unchanged)
};

struct Payout::End {
  struct Link {
    int element = 0;  // 0-based
    ChainEntry entry = ChainEntry::kStart;
    int node = -1;  // kLive: the node at the division point (the appended one)
  };
  struct SavedCodes {
    int node = 0;
    std::array<model::Constraint, 3> codes{};
  };

  std::string label;  // "DYN subanalysis, PAYO record 1" / "live payout end 1"
  bool live = false;
  int payout_node = 0;     // 0-based
  int payout_element = 0;  // 0-based
  double base_rate = 0.0;  // PAYV or the live rate
  int tfun = -1;           // into Payout::time_functions_
  bool has_override = false;
  double override_rate = 0.0;
  double amaxl = 0.0;
  int increment = 1;  // NELPOI
  int growth_available = 0;
  int grow_declared = 0;  // NGROW
  double start_l0 = 0.0;
  double entry_l0 = 0.0;  // l0 the payout element had when it became the payout element
  std::vector<Link> chain;
  std::vector<std::pair<int, int>> live_retired;  // (node, element) for reuse, 0-based
  std::vector<SavedCodes> interior_codes;         // nodes that became the payout node by reel-in
  std::vector<SavedCodes> retired_codes;          // payout nodes returned to the reserve
  double min_length = 0.0;
  double max_length = std::numeric_limits<double>::infinity();
  double line_length = 0.0;
  double paid_out = 0.0;
  double last_rate = 0.0;
  double last_rate_change = 0.0;  // (r1 - r0) / (t1 - t0) of the last Advance, 0 at a stop
  bool at_stop = false;
  bool exhausted_reported = false;
  int mitoses = 0;
  int reel_ins = 0;

  double LineLength(const model::State& s) const {
    double sum = 0.0;
    for (const Link& l : chain) sum += s.unstretched_lengths[l.element];
    return sum;
  }
  static bool Take(std::vector<SavedCodes>* saved, int node,
                   std::array<model::Constraint, 3>* codes) {
    for (auto it = saved->rbegin(); it != saved->rend(); ++it) {
      if (it->node == node) {
        *codes = it->codes;
        saved->erase(std::next(it).base());
        return true;
      }
    }
    return false;
  }
};

}  // namespace seadyn::solve
