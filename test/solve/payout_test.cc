// Tests of payout and reel-in (include/seadyn/solve/payout.h): the PAYO checks and their
// messages, the unstretched-length update at the payout rate (constant and TFUN-varied), the
// topology events on example 8.4 (mitosis, reel-in, mitosis again), the fixity codes 1, 2, 3
// of reserved nodes, the reference-length rule of 7.1.11 note 1, several ends at once, live
// growth without reserved elements with its length stops, and the conservation of length,
// mass and momentum across the events.

#include "seadyn/solve/payout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../deck_case.h"
#include "../sao_shims.h"
#include "seadyn/solve/mass.h"
#include "seadyn/solve/static_solver.h"
#include "seadyn/solve/stepper.h"

namespace seadyn::solve {
namespace {

using model::Constraint;
using model::ElementId;
using model::NodeId;

constexpr Constraint k0 = Constraint::kFree;
constexpr Constraint k1 = Constraint::kFixed;
constexpr Constraint k2 = Constraint::kPayoutReserved;
constexpr Constraint k3 = Constraint::kFixedNoRelease;

using test_support::DeckCase;
using test_support::JoinLines;
using test_support::LoadDeck;

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Fmt(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::array<Constraint, 3> Codes(const model::State& s, int node) {
  return {s.constraint(NodeId{node}, 0), s.constraint(NodeId{node}, 1),
          s.constraint(NodeId{node}, 2)};
}

std::optional<Payout> Make(DeckCase& c, int sao, Summary* failure,
                           const PayoutOptions& options = PayoutOptions{}) {
  StaticContext ctx;
  model::SubanalysisContext resolve;
  resolve.diags = &c.diags;
  return CreatePayout(c.model(), c.sao(sao), ctx, c.state(), options, failure, resolve);
}

double Strain(const model::Model& m, const model::State& s, int element) {
  const model::Element& e = m.elements[static_cast<std::size_t>(element - 1)];
  const double l = (s.position(e.nodes[1]) - s.position(e.nodes[0])).norm();
  const double l0 = s.unstretched_lengths[element - 1];
  return (l - l0) / l0;
}

// ---------------------------------------------------------------------------------------------
// Example 8.4 (config/decks/payout_dyn.sdn): PAYO,5,4,2,5000,1,1.

std::unique_ptr<DeckCase> Example84() {
  return LoadDeck(
      ReadFile(std::filesystem::path(SEADYN_SOURCE_DIR) / "config/decks/payout_dyn.sdn"), true);
}

TEST(PayoutTest, Example84EndFromThePayoRecord) {
  auto c = Example84();
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<Payout> p = Make(*c, 1, &failure);
  ASSERT_TRUE(p) << JoinLines(failure.messages);
  ASSERT_EQ(p->end_count(), 1);
  const PayoutEndStatus s = p->status(0);
  EXPECT_EQ(s.payout_node.number, 5);
  EXPECT_EQ(s.payout_element.number, 4);
  EXPECT_EQ(s.growth_available, 1);
  EXPECT_EQ(s.reel_in_available, 1);  // element 3 behind element 4 (NSHRINK 1)
  EXPECT_FALSE(s.live);
  EXPECT_DOUBLE_EQ(s.line_length,
                   c->state().unstretched_lengths[2] + c->state().unstretched_lengths[3]);
  EXPECT_EQ(p->end_label(0), "DYN subanalysis, PAYO record 1");
  // Element 5 and node 6 are the reserve: inactive, node 6 fixed (1, 1, 1).
  EXPECT_FALSE(c->state().active[4]);
  EXPECT_EQ(Codes(c->state(), 6), (std::array<Constraint, 3>{k1, k1, k1}));
  EXPECT_EQ(Codes(c->state(), 5), (std::array<Constraint, 3>{k2, k2, k2}));
}

// TSSS performs a step's events before its Newton iteration and undoes them when the step
// fails (solve/tsss.cc): Payout::Save / Restore, and PreviewLength's line length change.
TEST(PayoutTest, SnapshotRestoreUndoesAnAdvanceWithItsMitosis) {
  auto c = Example84();
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<Payout> p = Make(*c, 1, &failure);
  ASSERT_TRUE(p) << JoinLines(failure.messages);
  model::Model& m = c->built->model;
  model::State& s = c->built->state;
  PayoutReport report;
  std::string why;
  // 2 ft/s in steps of 100 s (table 8-9's TSSS): element 4 (11004.7 ft) reaches AMAXL + its
  // start length exactly at 2500 s and splits on the step to 2600 s.
  for (int step = 1; step <= 25; ++step) {
    ASSERT_TRUE(p->Advance((step - 1) * 100.0, step * 100.0, &m, &s, &report, &why)) << why;
    ASSERT_TRUE(report.events.empty()) << report.events[0].message;
  }
  const model::Model m0 = m;
  const model::State s0 = s;
  const PayoutEndStatus before = p->status(0);
  const Payout::Snapshot snapshot = p->Save();
  double l0 = 0.0;
  double change = 0.0;
  ASSERT_TRUE(p->PreviewLength(0, 2500.0, 2600.0, s, &l0, &why, &change)) << why;
  EXPECT_DOUBLE_EQ(change, 200.0);
  EXPECT_DOUBLE_EQ(l0, s.unstretched_lengths[3] + 200.0);
  ASSERT_TRUE(p->Advance(2500.0, 2600.0, &m, &s, &report, &why)) << why;
  ASSERT_EQ(report.events.size(), 1u);
  EXPECT_EQ(report.events[0].kind, PayoutEventKind::kMitosis);
  const std::string message = report.events[0].message;
  EXPECT_EQ(p->status(0).mitoses, 1);
  EXPECT_EQ(p->status(0).payout_node.number, 6);
  EXPECT_EQ(p->status(0).payout_element.number, 5);

  ASSERT_TRUE(p->Restore(snapshot));
  const PayoutEndStatus after = p->status(0);
  EXPECT_EQ(after.payout_node, before.payout_node);
  EXPECT_EQ(after.payout_element, before.payout_element);
  EXPECT_EQ(after.line_length, before.line_length);
  EXPECT_EQ(after.paid_out, before.paid_out);
  EXPECT_EQ(after.growth_available, before.growth_available);
  EXPECT_EQ(after.reel_in_available, before.reel_in_available);
  EXPECT_EQ(after.mitoses, 0);
  // The same step again from the same model and state: the same mitosis.
  m = m0;
  s = s0;
  ASSERT_TRUE(p->Advance(2500.0, 2600.0, &m, &s, &report, &why)) << why;
  ASSERT_EQ(report.events.size(), 1u);
  EXPECT_EQ(report.events[0].message, message);
  EXPECT_EQ(p->status(0).mitoses, 1);

  // Reel-in: the line length change can exceed the payout element's own length (a merge
  // follows in Advance), which the previewed l0 cannot show (held at the minimum length,
  // 1e-3 AMAXL).
  ASSERT_TRUE(p->Restore(snapshot));
  m = m0;
  s = s0;
  ASSERT_TRUE(p->SetRate(0, -200.0));
  ASSERT_GT(p->status(0).line_length, 20000.0);
  ASSERT_LT(s.unstretched_lengths[3], 20000.0);
  ASSERT_TRUE(p->PreviewLength(0, 2500.0, 2600.0, s, &l0, &why, &change)) << why;
  EXPECT_DOUBLE_EQ(change, -20000.0);
  EXPECT_DOUBLE_EQ(l0, 5.0);
}

// Drives node 5 as the ship does (1 ft/s in +X) and node 4 with some velocity, then pays out
// at 2 ft/s in steps of 0.7 s: the mitosis comes on the step that takes element 4's l0 above
// AMAXL + its start length (rule A: first mitosis), at T = 3572 × 0.7 = 2500.4.
TEST(PayoutTest, Example84MitosisIsConsistent) {
  auto c = Example84();
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<Payout> p = Make(*c, 1, &failure);
  ASSERT_TRUE(p) << JoinLines(failure.messages);
  model::Model& m = c->built->model;
  model::State& s = c->built->state;
  const double l0_start = s.unstretched_lengths[3];
  const double l0_3 = s.unstretched_lengths[2];
  const MassOptions mass_options;
  const NodalMass mass_start = ComputeNodalMass(m, s, mass_options);
  const double dt = 0.7;
  s.velocities.segment<3>(3 * 3) = Eigen::Vector3d(0.25, -0.5, 0.0);  // node 4
  s.velocities.segment<3>(3 * 4) = Eigen::Vector3d(1.0, 0.0, 0.0);    // node 5 (the ship)
  s.tensions[3] = 1234.5;
  PayoutReport report;
  std::string why;
  int step = 0;
  Eigen::Vector3d x4, x5, v4, v5;
  double l0_before = 0.0;
  for (step = 1; step <= 4000; ++step) {
    // Where the nodes were before this step's Advance (the event uses them).
    s.positions.segment<3>(3 * 4) += dt * Eigen::Vector3d(1.0, 0.0, 0.0);
    x4 = s.position(NodeId{4});
    x5 = s.position(NodeId{5});
    v4 = s.velocity(NodeId{4});
    v5 = s.velocity(NodeId{5});
    l0_before = s.unstretched_lengths[3] + 2.0 * dt;
    ASSERT_TRUE(p->Advance((step - 1) * dt, step * dt, &m, &s, &report, &why)) << why;
    if (!report.events.empty()) break;
  }
  ASSERT_EQ(step, 3572);
  ASSERT_EQ(report.events.size(), 1u);
  const PayoutEvent& ev = report.events[0];
  EXPECT_EQ(ev.kind, PayoutEventKind::kMitosis);
  EXPECT_EQ(ev.old_payout_element.number, 4);
  EXPECT_EQ(ev.new_payout_element.number, 5);
  EXPECT_EQ(ev.old_payout_node.number, 5);
  EXPECT_EQ(ev.new_payout_node.number, 6);
  EXPECT_EQ(ev.node.number, 5);
  EXPECT_EQ(ev.element.number, 5);
  EXPECT_FALSE(ev.counts_changed);
  EXPECT_TRUE(ev.topology_changed());
  EXPECT_TRUE(report.topology_changed());
  EXPECT_DOUBLE_EQ(ev.time, 3572 * dt);
  const double kept = l0_before - 5000.0;
  EXPECT_NEAR(l0_before, l0_start + 5000.8, 1e-6);
  EXPECT_EQ(ev.message, "DYN subanalysis, PAYO record 1: MITOSIS at T = " + Fmt(3572 * dt) +
                            ": element 5 enters with unstretched length 5000, element 4 keeps " +
                            Fmt(kept) +
                            "; node 5 at the division point, node 6 is the payout node");

  // Lengths: element 4 keeps l0 - AMAXL, element 5 enters with AMAXL; the total is the start
  // plus what was paid out.
  EXPECT_NEAR(s.unstretched_lengths[3], kept, 1e-9);
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[4], 5000.0);
  EXPECT_TRUE(s.active[4]);
  EXPECT_NEAR(s.unstretched_lengths[2] + s.unstretched_lengths[3] + s.unstretched_lengths[4],
              l0_3 + l0_start + 2.0 * 3572 * dt, 1e-8);
  // Positions: node 6 at the payout point, node 5 on the chord at kept / l0 from node 4.
  const double frac = kept / l0_before;
  EXPECT_EQ(s.position(NodeId{6}), x5);
  EXPECT_NEAR((s.position(NodeId{5}) - (x4 + frac * (x5 - x4))).norm(), 0.0, 1e-9);
  EXPECT_EQ(s.velocity(NodeId{6}), v5);
  // The velocity of the material point: interpolated, minus the drift of the line paid out
  // at 2 ft/s (frac (l0'/l0) (x5 - x4)).
  const Eigen::Vector3d drift = frac * (2.0 / l0_before) * (x5 - x4);
  EXPECT_GT(drift.norm(), 1.0);
  EXPECT_NEAR((s.velocity(NodeId{5}) - (v4 + frac * (v5 - v4) - drift)).norm(), 0.0, 1e-12);
  // Same strain in both parts, so the same tension.
  EXPECT_NEAR(Strain(m, s, 4), Strain(m, s, 5), 1e-12);
  EXPECT_DOUBLE_EQ(s.tensions[4], 1234.5);
  EXPECT_DOUBLE_EQ(s.tensions[3], 1234.5);
  // Fixity: node 5 (2, 2, 2) is freed at the division point, node 6 keeps (1, 1, 1).
  EXPECT_EQ(Codes(s, 5), (std::array<Constraint, 3>{k0, k0, k0}));
  EXPECT_EQ(Codes(s, 6), (std::array<Constraint, 3>{k1, k1, k1}));
  // Mass: the structural mass grew by m_s times the length paid out; node 6 has half of
  // element 5, node 5 half of elements 4 and 5.
  const NodalMass mass = ComputeNodalMass(m, s, mass_options);
  const double ms = ElementStructuralMass(m, s, 4) / s.unstretched_lengths[4];
  EXPECT_GT(ms, 0.0);
  EXPECT_NEAR(mass.TotalStructural() - mass_start.TotalStructural(), ms * 2.0 * 3572 * dt,
              1e-9 * mass.TotalStructural());
  EXPECT_NEAR(mass.structural[5], ms * 2500.0, 1e-9 * ms * 2500.0);
  EXPECT_NEAR(mass.structural[4], ms * (kept + 5000.0) / 2.0, 1e-9 * ms * kept);
  // Momentum of the line's lumped masses (element 4 before, 4 + 5 after): changed by exactly
  // the flow term -m_s kept (l0'/l0) (x5 - x4) / 2.
  const Eigen::Vector3d before = ms * l0_before / 2.0 * (v4 + v5);
  const Eigen::Vector3d after = ms * kept / 2.0 * (v4 + s.velocity(NodeId{5})) +
                                ms * 5000.0 / 2.0 * (s.velocity(NodeId{5}) + v5);
  const Eigen::Vector3d flow = -ms * kept * (2.0 / l0_before) * (x5 - x4) / 2.0;
  EXPECT_NEAR((after - before - flow).norm(), 0.0, 1e-9 * before.norm());

  const PayoutEndStatus st = p->status(0);
  EXPECT_EQ(st.payout_node.number, 6);
  EXPECT_EQ(st.payout_element.number, 5);
  EXPECT_EQ(st.growth_available, 0);
  EXPECT_EQ(st.reel_in_available, 2);
  EXPECT_EQ(st.mitoses, 1);
  EXPECT_NEAR(st.paid_out, 2.0 * 3572 * dt, 1e-8);

  // Payout goes on: element 5 grows past 2 x AMAXL (rule B) and the reserve is used up.
  double t = 3572 * dt;
  report.events.clear();
  for (int k = 0; k < 4000 && report.events.empty(); ++k, t += dt) {
    ASSERT_TRUE(p->Advance(t, t + dt, &m, &s, &report, &why)) << why;
  }
  ASSERT_EQ(report.events.size(), 1u);
  EXPECT_EQ(report.events[0].kind, PayoutEventKind::kReserveExhausted);
  EXPECT_FALSE(report.topology_changed());
  EXPECT_EQ(report.events[0].message,
            "DYN subanalysis, PAYO record 1, word 6 (NGROW): RESERVE EXHAUSTED at T = " + Fmt(t) +
                ": no element is left for growth (NGROW 1): element 5 grows on past the mitosis "
                "length (" +
                Fmt(s.unstretched_lengths[4]) + " > 5000 + 5000)");
  EXPECT_GT(s.unstretched_lengths[4], 10000.0);
  EXPECT_LT(s.unstretched_lengths[4], 10000.0 + 2.0 * dt + 1e-9);
  // Reported once: element 5 keeps growing without further events.
  ASSERT_TRUE(p->Advance(t, t + dt, &m, &s, &report, &why)) << why;
  EXPECT_TRUE(report.events.empty());
}

// Payout, then reel-in (the reverse: element 5 merges back into element 4, node 5 takes the
// payout node's place and codes, node 6 returns to the reserve), then payout again (the same
// mitosis at once).
TEST(PayoutTest, Example84ReelInReversesTheMitosis) {
  auto c = Example84();
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<Payout> p = Make(*c, 1, &failure);
  ASSERT_TRUE(p) << JoinLines(failure.messages);
  model::Model& m = c->built->model;
  model::State& s = c->built->state;
  const double l0_start = s.unstretched_lengths[3];
  PayoutReport report;
  std::string why;
  // One big step of 2600 s: l0 = start + 5200 > start + 5000.
  ASSERT_TRUE(p->Advance(0.0, 2600.0, &m, &s, &report, &why)) << why;
  ASSERT_EQ(report.events.size(), 1u);
  ASSERT_EQ(report.events[0].kind, PayoutEventKind::kMitosis);
  EXPECT_NEAR(s.unstretched_lengths[3], l0_start + 200.0, 1e-9);
  const Eigen::Vector3d ship = s.position(NodeId{6});

  ASSERT_TRUE(p->SetRate(0, -2.0));
  EXPECT_FALSE(p->SetRate(0, std::nan("")));
  ASSERT_TRUE(p->Advance(2600.0, 2601.0, &m, &s, &report, &why)) << why;
  ASSERT_EQ(report.events.size(), 1u);
  const PayoutEvent& ev = report.events[0];
  EXPECT_EQ(ev.kind, PayoutEventKind::kReelIn);
  EXPECT_EQ(ev.old_payout_element.number, 5);
  EXPECT_EQ(ev.new_payout_element.number, 4);
  EXPECT_EQ(ev.old_payout_node.number, 6);
  EXPECT_EQ(ev.new_payout_node.number, 5);
  EXPECT_EQ(ev.node.number, 6);
  EXPECT_EQ(ev.element.number, 5);
  EXPECT_EQ(ev.message,
            "DYN subanalysis, PAYO record 1: REEL-IN at T = 2601: element 5 (4998) "
            "merges into element 4 (now " +
                Fmt(l0_start + 200.0 + 4998.0) +
                "); node 6 returns to the reserve, node 5 is the payout node");
  EXPECT_FALSE(s.active[4]);
  EXPECT_NEAR(s.unstretched_lengths[3], l0_start + 200.0 + 4998.0, 1e-9);
  EXPECT_EQ(s.position(NodeId{5}), ship);
  EXPECT_EQ(Codes(s, 5), (std::array<Constraint, 3>{k1, k1, k1}));  // node 6's (note 3)
  EXPECT_EQ(Codes(s, 6), (std::array<Constraint, 3>{k3, k3, k3}));  // held in reserve
  PayoutEndStatus st = p->status(0);
  EXPECT_EQ(st.payout_node.number, 5);
  EXPECT_EQ(st.payout_element.number, 4);
  EXPECT_EQ(st.growth_available, 1);
  EXPECT_EQ(st.reel_in_available, 1);
  EXPECT_EQ(st.reel_ins, 1);
  EXPECT_NEAR(st.paid_out, 5200.0 - 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(st.rate, -2.0);

  // Payout again: l0 = start + 5198 + 2 > 2 x AMAXL (not the first mitosis: rule B) splits at
  // once, back to the same elements, nodes and codes.
  p->ClearRate(0);
  ASSERT_TRUE(p->Advance(2601.0, 2602.0, &m, &s, &report, &why)) << why;
  ASSERT_EQ(report.events.size(), 1u);
  EXPECT_EQ(report.events[0].kind, PayoutEventKind::kMitosis);
  EXPECT_NEAR(s.unstretched_lengths[3], l0_start + 200.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[4], 5000.0);
  EXPECT_EQ(Codes(s, 5), (std::array<Constraint, 3>{k0, k0, k0}));
  EXPECT_EQ(Codes(s, 6), (std::array<Constraint, 3>{k1, k1, k1}));
  EXPECT_EQ(s.position(NodeId{6}), ship);
  st = p->status(0);
  EXPECT_EQ(st.payout_node.number, 6);
  EXPECT_EQ(st.mitoses, 2);
}

// Reel-in from the start: element 4 shrinks below AMAXL and merges into element 3 (NSHRINK 1),
// then element 3 shrinks to its floor and reel-in stops with a message naming NSHRINK.
TEST(PayoutTest, Example84ReelInToTheEndOfTheChain) {
  auto c = Example84();
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<Payout> p = Make(*c, 1, &failure);
  ASSERT_TRUE(p) << JoinLines(failure.messages);
  model::Model& m = c->built->model;
  model::State& s = c->built->state;
  const double l3 = s.unstretched_lengths[2];
  const double l4 = s.unstretched_lengths[3];
  const Eigen::Vector3d ship = s.position(NodeId{5});
  ASSERT_TRUE(p->SetRate(0, -100.0));
  PayoutReport report;
  std::string why;
  std::vector<PayoutEvent> events;
  double t = 0.0;
  for (int k = 0; k < 400; ++k, t += 1.0) {
    ASSERT_TRUE(p->Advance(t, t + 1.0, &m, &s, &report, &why)) << why;
    for (const PayoutEvent& e : report.events) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, PayoutEventKind::kReelIn);
  EXPECT_EQ(events[0].new_payout_element.number, 3);
  EXPECT_EQ(events[0].new_payout_node.number, 4);
  EXPECT_EQ(events[1].kind, PayoutEventKind::kStop);
  const double floor = 1e-3 * 5000.0;
  EXPECT_EQ(events[1].message,
            "DYN subanalysis, PAYO record 1, word 7 (NSHRINK): STOP at T = " + Fmt(events[1].time) +
                ": element 3 reached its minimum unstretched length " + Fmt(floor) +
                " and no element is left for reel-in: reel-in held");
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[2], floor);
  EXPECT_FALSE(s.active[3]);
  EXPECT_EQ(s.position(NodeId{4}), ship);
  EXPECT_EQ(Codes(s, 4), (std::array<Constraint, 3>{k2, k2, k2}));  // node 5's codes
  EXPECT_EQ(Codes(s, 5), (std::array<Constraint, 3>{k3, k3, k3}));
  const PayoutEndStatus st = p->status(0);
  EXPECT_TRUE(st.at_stop);
  EXPECT_DOUBLE_EQ(st.rate, 0.0);
  EXPECT_NEAR(st.paid_out, floor - l3 - l4, 1e-9);
  EXPECT_NEAR(st.line_length, floor, 1e-12);
  EXPECT_EQ(st.growth_available, 2);
}

// Table 8-9 (TSSS, DT 100): 2 ft/s x 100 s steps reach AMAXL + the start length exactly at
// T = 2500; the mitosis comes when it is exceeded, at T = 2600 (one mitosis up to TMAX 4000).
TEST(PayoutTest, Table89TsssStepsSplitOnceAfterTheThreshold) {
  auto c = LoadDeck(
      ReadFile(std::filesystem::path(SEADYN_SOURCE_DIR) / "config/decks/payout_tsss.sdn"), true);
  ASSERT_TRUE(c->built);
  ASSERT_EQ(c->sao(1).type, deck::SaoType::kTsss);
  Summary failure;
  std::optional<Payout> p = Make(*c, 1, &failure);
  ASSERT_TRUE(p) << JoinLines(failure.messages);
  EXPECT_EQ(p->end_label(0), "TSSS subanalysis, PAYO record 1");
  model::Model& m = c->built->model;
  model::State& s = c->built->state;
  const double l0_start = s.unstretched_lengths[3];
  PayoutReport report;
  std::string why;
  std::vector<double> times;
  for (int k = 0; k < 40; ++k) {
    ASSERT_TRUE(p->Advance(100.0 * k, 100.0 * (k + 1), &m, &s, &report, &why)) << why;
    for (const PayoutEvent& e : report.events) {
      EXPECT_EQ(e.kind, PayoutEventKind::kMitosis);
      times.push_back(e.time);
    }
  }
  ASSERT_EQ(times.size(), 1u);
  EXPECT_DOUBLE_EQ(times[0], 2600.0);
  EXPECT_NEAR(s.unstretched_lengths[3], l0_start + 200.0, 1e-9);
  EXPECT_NEAR(s.unstretched_lengths[4], 5000.0 + 2800.0, 1e-9);
}

// ---------------------------------------------------------------------------------------------
// A vertical line (gravity -Y) from an anchor (node 1) to a payout node 2 with three reserved
// elements and nodes of codes (1, 2, 3), (2, 2, 2), (3, 3, 3).

const char* const kChain =
    "CHAIN;\nPROB\n5,4,-2\n"
    "MATE\n1,,0.1,0.5,W9,1e6,1\n2,,0.2,0.9,W9,2e6,1\n"
    "NODE\n1,,0,-100,0,1,1,1\n2,,0,0,0,2,2,2\n3,,0,0,0,1,2,3\n4,,0,0,0,2,2,2\n"
    "5,,0,0,0,3,3,3\n"
    "ELEM\n1,1,2,,1\n2,2,3,,1\n3,3,4,,2\n4,4,5,,1\n"
    "DYN\nTIME,0.25,10\nPAYO,2,1,10,30,3\n"
    "DYN\nTIME,0.25,10\nPAYO,2,1,10,30,3,,,7\n"
    "END\n";

TEST(PayoutTest, ReservedNodesTakeTheirCodesAndElementsEnterInOrder) {
  auto c = LoadDeck(kChain, true);
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<Payout> p = Make(*c, 0, &failure);
  ASSERT_TRUE(p) << JoinLines(failure.messages);
  model::Model& m = c->built->model;
  model::State& s = c->built->state;
  ASSERT_DOUBLE_EQ(s.unstretched_lengths[0], 100.0);
  PayoutReport report;
  std::string why;
  std::vector<PayoutEvent> events;
  std::vector<double> times;
  double t = 0.0;
  for (int k = 0; k < 60; ++k, t += 0.25) {
    ASSERT_TRUE(p->Advance(t, t + 0.25, &m, &s, &report, &why)) << why;
    for (const PayoutEvent& e : report.events) {
      events.push_back(e);
      if (e.kind == PayoutEventKind::kMitosis) {
        // Element numbering and node roles.
        EXPECT_EQ(e.new_payout_element.number, e.old_payout_element.number + 1);
        EXPECT_EQ(e.new_payout_node.number, e.old_payout_node.number + 1);
      }
    }
    if (k == 12) {
      // First mitosis at T = 3.25 (rule A: l0 = 132.5 > 30 + 100): element 1 keeps 102.5.
      ASSERT_EQ(events.size(), 1u);
      EXPECT_DOUBLE_EQ(events[0].time, 3.25);
      EXPECT_DOUBLE_EQ(s.unstretched_lengths[0], 102.5);
      EXPECT_DOUBLE_EQ(s.unstretched_lengths[1], 30.0);
      EXPECT_EQ(Codes(s, 2), (std::array<Constraint, 3>{k0, k0, k0}));
      EXPECT_EQ(Codes(s, 3), (std::array<Constraint, 3>{k1, k2, k3}));
      // Node 2 on the vertical chord at 102.5 / 132.5 of the way up from node 1.
      EXPECT_NEAR(s.position(NodeId{2}).y(), -100.0 + 100.0 * 102.5 / 132.5, 1e-12);
      EXPECT_EQ(s.position(NodeId{3}), Eigen::Vector3d::Zero());
    }
  }
  ASSERT_EQ(events.size(), 4u);
  // Second mitosis at 2 x AMAXL (rule B; element 3's material differs from element 2's: rule A
  // with element 2's entry length 30, the same threshold): l0 = 62.5 at T = 6.5.
  EXPECT_EQ(events[1].kind, PayoutEventKind::kMitosis);
  EXPECT_DOUBLE_EQ(events[1].time, 6.5);
  EXPECT_EQ(events[2].kind, PayoutEventKind::kMitosis);
  EXPECT_DOUBLE_EQ(events[2].time, 9.75);
  EXPECT_EQ(events[3].kind, PayoutEventKind::kReserveExhausted);
  EXPECT_DOUBLE_EQ(events[3].time, 13.0);
  EXPECT_EQ(events[3].message,
            "DYN subanalysis, PAYO record 1, word 6 (NGROW): RESERVE EXHAUSTED at T = 13: no "
            "element is left for growth (NGROW 3): element 4 grows on past the mitosis length "
            "(62.5 > 30 + 30)");
  // Node 3 (1, 2, 3) left the payout point: its code 2 is freed, codes 1 and 3 stay (7.1.11
  // note 2: "remain fixed after mitosis"); node 4 (2, 2, 2) is free; node 5 (3, 3, 3) is the
  // payout node.
  EXPECT_EQ(Codes(s, 3), (std::array<Constraint, 3>{k1, k0, k3}));
  EXPECT_EQ(Codes(s, 4), (std::array<Constraint, 3>{k0, k0, k0}));
  EXPECT_EQ(Codes(s, 5), (std::array<Constraint, 3>{k3, k3, k3}));
  for (int e = 0; e < 4; ++e) EXPECT_TRUE(s.active[static_cast<std::size_t>(e)]);
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[0], 102.5);
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[1], 32.5);
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[2], 32.5);
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[3], 82.5);
  EXPECT_DOUBLE_EQ(s.unstretched_lengths.sum(), 100.0 + 10.0 * 15.0);
  const PayoutEndStatus st = p->status(0);
  EXPECT_EQ(st.payout_node.number, 5);
  EXPECT_EQ(st.payout_element.number, 4);
  EXPECT_EQ(st.growth_available, 0);
  EXPECT_EQ(st.reel_in_available, 3);
  EXPECT_DOUBLE_EQ(st.line_length, 250.0);
}

// NPOVRY: the rate PAYV x F(T), F a ramp from 0 at T = 0 to 1 at T = 10 (TFUN code 1):
// paid out ∫ = 10 x 10 / 2 = 50 by T = 10 (the trapezoidal rule is exact on a line), then
// 10 per unit time.
TEST(PayoutTest, RateVariedByATimeFunction) {
  const std::string deck =
      std::string(kChain).replace(std::string(kChain).find("NODE"), 0, "TFUN\n7,1,0,0,10,1\n");
  auto c = LoadDeck(deck, true);
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<Payout> p = Make(*c, 1, &failure);
  ASSERT_TRUE(p) << JoinLines(failure.messages);
  model::Model& m = c->built->model;
  model::State& s = c->built->state;
  PayoutReport report;
  std::string why;
  double rate = 0.0;
  ASSERT_TRUE(p->RateAt(0, 2.5, &rate, &why));
  EXPECT_DOUBLE_EQ(rate, 2.5);
  double preview = 0.0;
  ASSERT_TRUE(p->PreviewLength(0, 0.0, 2.0, s, &preview, &why));
  EXPECT_DOUBLE_EQ(preview, 102.0);
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[0], 100.0);  // the preview changes nothing
  ASSERT_TRUE(p->Advance(0.0, 2.0, &m, &s, &report, &why)) << why;
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[0], 102.0);
  ASSERT_TRUE(p->Advance(2.0, 10.0, &m, &s, &report, &why)) << why;
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[0], 150.0 - 30.0);  // the mitosis at 150 > 130
  ASSERT_EQ(report.events.size(), 1u);
  ASSERT_TRUE(p->Advance(10.0, 11.0, &m, &s, &report, &why)) << why;
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[1], 40.0);
  EXPECT_DOUBLE_EQ(p->status(0).rate, 10.0);
}

// ---------------------------------------------------------------------------------------------
// Errors: each names the SAO, the PAYO record and the word.

struct ErrorCase {
  const char* payo;
  std::string message;
};

TEST(PayoutTest, BadPayoRecordsNameTheRecordAndWord) {
  const std::vector<ErrorCase> cases = {
      {"PAYO,9,1,10,30,1",
       "DYN subanalysis, PAYO record 1, word 2 (JOP): node 9 is not defined (PROB declares 5 "
       "nodes)"},
      {"PAYO,2,8,10,30,1",
       "DYN subanalysis, PAYO record 1, word 3 (JPELT): element 8 is not defined (PROB "
       "declares 4 elements)"},
      {"PAYO,2,2,10,30",
       "DYN subanalysis, PAYO record 1, word 3 (JPELT): element 2 is inactive (zero length): "
       "the payout element must be active"},
      {"PAYO,3,1,10,30",
       "DYN subanalysis, PAYO record 1, word 3 (JPELT): element 1 does not end at payout node "
       "3 (it joins nodes 1 and 2)"},
      {"PAYO,2,1,10,30,4",
       "DYN subanalysis, PAYO record 1, word 6 (NGROW): element 5 (JPELT 1 + 4 x NELPOI 1, "
       "reserved for growth) is not defined (PROB declares 4 elements)"},
      {"PAYO,2,1,10,30,2,,2",
       "DYN subanalysis, PAYO record 1, word 6 (NGROW): element 3 (JPELT 1 + 1 x NELPOI 2, "
       "reserved for growth) does not join node 2 (the payout node when it enters; it joins "
       "nodes 3 and 4)"},
      {"PAYO,2,1,10,30,,1",
       "DYN subanalysis, PAYO record 1, word 7 (NSHRINK): element 0 (JPELT 1 - 1 x NELPOI 1, "
       "for reel-in) is not defined (PROB declares 4 elements)"},
      {"PAYO,2,1,10,30,,,,3",
       "DYN subanalysis, PAYO record 1, word 9 (NPOVRY): time function 3 is not defined by a "
       "TFUN record"},
  };
  for (const ErrorCase& ec : cases) {
    SCOPED_TRACE(ec.payo);
    std::string deck = kChain;
    const std::size_t at = deck.find("PAYO,2,1,10,30,3\n");
    deck.replace(at, std::string("PAYO,2,1,10,30,3").size(), ec.payo);
    auto c = LoadDeck(deck, true);
    ASSERT_TRUE(c->built);
    Summary failure;
    std::optional<Payout> p = Make(*c, 0, &failure);
    EXPECT_FALSE(p);
    EXPECT_EQ(failure.status, SolveStatus::kFailed);
    ASSERT_EQ(failure.messages.size(), 1u) << JoinLines(failure.messages);
    EXPECT_EQ(failure.messages[0], ec.message);
    ASSERT_TRUE(c->diags.has_errors());
    EXPECT_NE(c->diags.FormatAll().find(ec.message), std::string::npos);
  }
}

TEST(PayoutTest, ReservedNodesNeedCodesAndElementsStartInactive) {
  {
    std::string deck = kChain;
    deck.replace(deck.find("4,,0,0,0,2,2,2"), 14, "4,,0,0,0,2,0,2");
    auto c = LoadDeck(deck, true);
    ASSERT_TRUE(c->built);
    Summary failure;
    EXPECT_FALSE(Make(*c, 0, &failure));
    ASSERT_EQ(failure.messages.size(), 1u) << JoinLines(failure.messages);
    EXPECT_EQ(failure.messages[0],
              "DYN subanalysis, PAYO record 1, word 6 (NGROW): node 4 of reserved element 3 has "
              "no constraint code in Y: nodes reserved for payout need code 1, 2 or 3 in every "
              "component (7.1.11 note 2)");
  }
  {
    std::string deck = kChain;
    deck.replace(deck.find("5,,0,0,0,3,3,3"), 14, "5,,0,5,0,3,3,3");
    auto c = LoadDeck(deck, true);
    ASSERT_TRUE(c->built);
    Summary failure;
    EXPECT_FALSE(Make(*c, 0, &failure));
    ASSERT_EQ(failure.messages.size(), 1u) << JoinLines(failure.messages);
    EXPECT_EQ(failure.messages[0],
              "DYN subanalysis, PAYO record 1, word 6 (NGROW): element 4 (JPELT 1 + 3 x NELPOI "
              "1, reserved for growth) is active: elements reserved for payout start inactive, "
              "their nodes at the payout node's position (7.1.11 note 2)");
  }
  {
    // A free payout node without MOVE (note 4).
    std::string deck = kChain;
    deck.replace(deck.find("2,,0,0,0,2,2,2"), 14, "2,,0,0,0,2,0,2");
    auto c = LoadDeck(deck, true);
    ASSERT_TRUE(c->built);
    Summary failure;
    EXPECT_FALSE(Make(*c, 0, &failure));
    ASSERT_EQ(failure.messages.size(), 1u) << JoinLines(failure.messages);
    EXPECT_EQ(failure.messages[0],
              "DYN subanalysis, PAYO record 1, word 2 (JOP): node 2 is free in Y and not moved "
              "by a MOVE record: payout can occur only at fixed or moved nodes (7.1.11 note 4)");
  }
}

// Two lines paid out at once, with their own rates; a second PAYO claiming the first one's
// element is refused.
const char* const kTwoLines =
    "TWO;\nPROB\n6,4,-2\n"
    "MATE\n1,,0.1,0.5,W9,1e6,1\n"
    "NODE\n1,,0,-100,0,1,1,1\n2,,0,0,0,2,2,2\n3,,0,0,0,1,1,1\n"
    "4,,50,-100,0,1,1,1\n5,,50,0,0,2,2,2\n6,,50,0,0,1,1,1\n"
    "ELEM\n1,1,2,,1\n2,2,3,,1\n3,4,5,,1\n4,5,6,,1\n"
    "DYN\nTIME,1,10\nPAYO,2,1,10,30,1\nPAYO,5,3,-5,30,1\n"
    "DYN\nTIME,1,10\nPAYO,2,1,10,30,1\nPAYO,3,2,10,30\n"
    "END\n";

TEST(PayoutTest, SeveralEndsAtOnce) {
  auto c = LoadDeck(kTwoLines, true);
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<Payout> p = Make(*c, 0, &failure);
  ASSERT_TRUE(p) << JoinLines(failure.messages);
  ASSERT_EQ(p->end_count(), 2);
  EXPECT_EQ(p->end_label(1), "DYN subanalysis, PAYO record 2");
  model::Model& m = c->built->model;
  model::State& s = c->built->state;
  PayoutReport report;
  std::string why;
  ASSERT_TRUE(p->Advance(0.0, 4.0, &m, &s, &report, &why)) << why;
  ASSERT_EQ(report.events.size(), 1u);
  EXPECT_EQ(report.events[0].end, 0);
  EXPECT_EQ(report.events[0].kind, PayoutEventKind::kMitosis);
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[0], 110.0);
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[1], 30.0);
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[2], 80.0);  // reeled in, no merge (NSHRINK 0)
  EXPECT_FALSE(s.active[3]);
  // The second end's status is its own.
  EXPECT_EQ(p->status(1).payout_node.number, 5);
  EXPECT_DOUBLE_EQ(p->status(1).paid_out, -20.0);

  auto fresh = LoadDeck(kTwoLines, true);
  ASSERT_TRUE(fresh->built);
  Summary failure2;
  EXPECT_FALSE(Make(*fresh, 1, &failure2));
  ASSERT_GE(failure2.messages.size(), 1u);
  EXPECT_EQ(failure2.messages[0],
            "DYN subanalysis, PAYO record 2, word 2 (JOP): node 3 belongs to PAYO record 1 as "
            "well")
      << JoinLines(failure2.messages);
}

// ---------------------------------------------------------------------------------------------
// Live growth: no reserved elements; the model grows by a node and an element at
// each mitosis; the payout node stays; length stops; reel-in reverses and the retired pair is
// reused.

const char* const kLive =
    "LIVE LINE;\nPROB\n2,1,-2\n"
    "MATE\n1,,0.1,0.5,W9,1e6,1\n"
    "NODE\n1,,0,-100,0,1,1,1\n2,,0,0,0,1,1,1\n"
    "ELEM\n1,1,2,,1\n"
    "DYN\nTIME,0.25,10\n"
    "END\n";

TEST(PayoutTest, LiveGrowthAppendsNodesAndElements) {
  auto c = LoadDeck(kLive, true);
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<Payout> p = Make(*c, 0, &failure);
  ASSERT_TRUE(p) << JoinLines(failure.messages);
  EXPECT_EQ(p->end_count(), 0);
  model::Model& m = c->built->model;
  model::State& s = c->built->state;
  LivePayoutEnd spec;
  spec.node = NodeId{2};
  spec.element = ElementId{1};
  spec.rate = 10.0;
  spec.element_length = 30.0;
  spec.max_length = 200.0;
  int index = -1;
  std::string why;
  ASSERT_TRUE(p->AddLiveEnd(m, s, spec, &index, &why)) << why;
  EXPECT_EQ(index, 0);
  EXPECT_EQ(p->end_label(0), "live payout end 1");
  s.tensions[0] = 77.0;
  const NodalMass mass_start = ComputeNodalMass(m, s, MassOptions{});

  PayoutReport report;
  std::vector<PayoutEvent> events;
  double t = 0.0;
  for (int k = 0; k < 13; ++k, t += 0.25) {
    ASSERT_TRUE(p->Advance(t, t + 0.25, &m, &s, &report, &why)) << why;
    for (const PayoutEvent& e : report.events) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 1u);
  const PayoutEvent& ev = events[0];
  EXPECT_EQ(ev.kind, PayoutEventKind::kGrowth);
  EXPECT_TRUE(ev.counts_changed);
  EXPECT_EQ(ev.old_payout_node.number, 2);
  EXPECT_EQ(ev.new_payout_node.number, 2);
  EXPECT_EQ(ev.node.number, 3);
  EXPECT_EQ(ev.element.number, 2);
  EXPECT_EQ(ev.message,
            "live payout end 1: GROWTH at T = 3.25: element 2 enters with unstretched length 30, "
            "element 1 keeps 102.5; node 3 at the division point, node 2 is the payout node");
  ASSERT_EQ(m.node_count(), 3);
  ASSERT_EQ(m.element_count(), 2);
  EXPECT_EQ(m.flags.node_count, 3);
  EXPECT_EQ(m.flags.element_count, 2);
  EXPECT_EQ(m.elements[0].nodes[1].number, 3);  // re-wired to the new node
  EXPECT_EQ(m.elements[1].nodes[0].number, 3);
  EXPECT_EQ(m.elements[1].nodes[1].number, 2);
  EXPECT_EQ(m.elements[1].material_index, m.elements[0].material_index);
  EXPECT_EQ(m.nodes[2].id.number, 3);
  ASSERT_EQ(s.positions.size(), 9);
  EXPECT_NEAR(s.position(NodeId{3}).y(), -100.0 + 100.0 * 102.5 / 132.5, 1e-12);
  EXPECT_EQ(s.position(NodeId{2}), Eigen::Vector3d::Zero());
  EXPECT_EQ(Codes(s, 3), (std::array<Constraint, 3>{k0, k0, k0}));
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[0], 102.5);
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[1], 30.0);
  EXPECT_TRUE(s.active[1]);
  EXPECT_DOUBLE_EQ(s.tensions[1], 77.0);
  EXPECT_NEAR(Strain(m, s, 1), Strain(m, s, 2), 1e-12);
  const NodalMass mass = ComputeNodalMass(m, s, MassOptions{});
  EXPECT_NEAR(mass.TotalStructural(), mass_start.TotalStructural() * 132.5 / 100.0,
              1e-12 * mass.TotalStructural());

  // Grow on to the maximum length 200: one more growth at 2 x 30, then the stop.
  events.clear();
  for (int k = 0; k < 40; ++k, t += 0.25) {
    ASSERT_TRUE(p->Advance(t, t + 0.25, &m, &s, &report, &why)) << why;
    for (const PayoutEvent& e : report.events) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].kind, PayoutEventKind::kGrowth);
  EXPECT_DOUBLE_EQ(events[0].time, 6.5);
  EXPECT_EQ(events[1].kind, PayoutEventKind::kGrowth);
  EXPECT_DOUBLE_EQ(events[1].time, 9.75);
  EXPECT_EQ(events[2].kind, PayoutEventKind::kStop);
  EXPECT_DOUBLE_EQ(events[2].time, 10.25);
  EXPECT_EQ(events[2].message,
            "live payout end 1: STOP at T = 10.25: the line length reached its maximum 200: payout "
            "held");
  EXPECT_EQ(m.node_count(), 5);
  EXPECT_DOUBLE_EQ(s.unstretched_lengths.sum(), 200.0);
  PayoutEndStatus st = p->status(0);
  EXPECT_TRUE(st.at_stop);
  EXPECT_DOUBLE_EQ(st.rate, 0.0);
  EXPECT_DOUBLE_EQ(st.line_length, 200.0);
  EXPECT_DOUBLE_EQ(st.paid_out, 100.0);
  EXPECT_EQ(st.payout_node.number, 2);
  EXPECT_EQ(st.payout_element.number, 4);

  // Reel in: element 4 (32.5 - 2.5 ...) merges back into element 3, node 5 retires; payout
  // again reuses node 5 and element 4 without growing the model.
  ASSERT_TRUE(p->SetRate(0, -10.0));
  events.clear();
  for (int k = 0; k < 2; ++k, t += 0.25) {
    ASSERT_TRUE(p->Advance(t, t + 0.25, &m, &s, &report, &why)) << why;
    for (const PayoutEvent& e : report.events) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, PayoutEventKind::kReelIn);
  EXPECT_EQ(events[0].node.number, 5);
  EXPECT_EQ(events[0].element.number, 4);
  EXPECT_EQ(events[0].new_payout_node.number, 2);
  EXPECT_FALSE(s.active[3]);
  EXPECT_EQ(m.elements[2].nodes[1].number, 2);  // element 3 re-wired to the payout node
  EXPECT_EQ(Codes(s, 5), (std::array<Constraint, 3>{k3, k3, k3}));
  EXPECT_EQ(s.position(NodeId{5}), Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(s.unstretched_lengths.sum(), 195.0);
  ASSERT_TRUE(p->SetRate(0, 10.0));
  ASSERT_TRUE(p->Advance(t, t + 0.25, &m, &s, &report, &why)) << why;
  ASSERT_EQ(report.events.size(), 1u);
  EXPECT_EQ(report.events[0].kind, PayoutEventKind::kReuse);
  EXPECT_FALSE(report.events[0].counts_changed);
  EXPECT_EQ(report.events[0].node.number, 5);
  EXPECT_EQ(m.node_count(), 5);
  EXPECT_EQ(m.elements[2].nodes[1].number, 5);
  EXPECT_EQ(Codes(s, 5), (std::array<Constraint, 3>{k0, k0, k0}));
}

TEST(PayoutTest, LiveEndChecks) {
  auto c = LoadDeck(kLive, true);
  ASSERT_TRUE(c->built);
  Summary failure;
  std::optional<Payout> p = Make(*c, 0, &failure);
  ASSERT_TRUE(p);
  LivePayoutEnd spec;
  spec.node = NodeId{2};
  spec.element = ElementId{3};
  spec.element_length = 30.0;
  std::string why;
  int index = -1;
  EXPECT_FALSE(p->AddLiveEnd(c->model(), c->state(), spec, &index, &why));
  EXPECT_EQ(why, "live payout end 1: element 3 is not defined (PROB declares 1 element)");
  spec.element = ElementId{1};
  spec.element_length = 0.0;
  EXPECT_FALSE(p->AddLiveEnd(c->model(), c->state(), spec, &index, &why));
  EXPECT_EQ(why, "live payout end 1: the element length must be positive and finite, found 0");
  spec.element_length = 30.0;
  spec.min_length = 50.0;
  spec.max_length = 40.0;
  EXPECT_FALSE(p->AddLiveEnd(c->model(), c->state(), spec, &index, &why));
  EXPECT_EQ(why, "live payout end 1: the length stops are not ordered (50 > 40)");
  spec.min_length = 0.0;
  spec.max_length = 400.0;
  ASSERT_TRUE(p->AddLiveEnd(c->model(), c->state(), spec, &index, &why)) << why;
  EXPECT_FALSE(p->AddLiveEnd(c->model(), c->state(), spec, &index, &why));
  EXPECT_EQ(why, "live payout end 2: element 1 belongs to live payout end 1");
  // A minimum length stop on reel-in.
  ASSERT_TRUE(p->SetStops(0, 90.0, 400.0));
  EXPECT_FALSE(p->SetStops(0, 90.0, 80.0));
  ASSERT_TRUE(p->SetRate(0, -4.0));
  PayoutReport report;
  model::Model& m = c->built->model;
  model::State& s = c->built->state;
  ASSERT_TRUE(p->Advance(0.0, 2.0, &m, &s, &report, &why));
  EXPECT_TRUE(report.events.empty());
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[0], 92.0);
  double preview = 0.0;
  ASSERT_TRUE(p->PreviewLength(0, 2.0, 4.0, s, &preview, &why));
  EXPECT_DOUBLE_EQ(preview, 90.0);  // the stop applied
  ASSERT_TRUE(p->Advance(2.0, 4.0, &m, &s, &report, &why));
  ASSERT_EQ(report.events.size(), 1u);
  EXPECT_EQ(report.events[0].message,
            "live payout end 1: STOP at T = 4: the line length reached its minimum 90: reel-in "
            "held");
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[0], 90.0);
}

TEST(PayoutTest, SplitAndMergeAreExactInverses) {
  auto c = LoadDeck(kChain, true);
  ASSERT_TRUE(c->built);
  model::Model& m = c->built->model;
  model::State s = c->state();
  s.positions.segment<3>(3) = Eigen::Vector3d(3.0, 4.0, -2.0);  // node 2 off the vertical
  s.positions.segment<3>(6) = s.positions.segment<3>(3);        // node 3 with it
  s.velocities.segment<3>(3) = Eigen::Vector3d(1.0, 2.0, 3.0);
  s.unstretched_lengths[0] = 90.0;
  s.accelerations = Eigen::VectorXd::Zero(s.positions.size());
  s.accelerations.segment<3>(3) = Eigen::Vector3d(-3.0, 0.0, 6.0);  // node 2
  s.viscous_tensions = Eigen::VectorXd::Constant(4, 2.0);
  s.viscous_tensions[0] = 8.0;
  std::string why;
  EXPECT_FALSE(SplitElement(m, ElementId{1}, NodeId{2}, ElementId{3}, NodeId{3}, 10.0, &s, &why));
  EXPECT_EQ(why, "element 3 does not join node 2 and node 3");
  EXPECT_FALSE(SplitElement(m, ElementId{1}, NodeId{2}, ElementId{2}, NodeId{3}, 95.0, &s, &why));
  EXPECT_EQ(why, "cannot split element 1 of unstretched length 90 into -5 and 95");
  const model::State before = s;
  ASSERT_TRUE(SplitElement(m, ElementId{1}, NodeId{2}, ElementId{2}, NodeId{3}, 30.0, &s, &why))
      << why;
  EXPECT_NEAR(Strain(m, s, 1), Strain(m, s, 2), 1e-12);
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[0] + s.unstretched_lengths[1], 90.0);
  EXPECT_NEAR((s.position(NodeId{2}) -
               (before.position(NodeId{1}) +
                (60.0 / 90.0) * (before.position(NodeId{2}) - before.position(NodeId{1}))))
                  .norm(),
              0.0, 1e-12);
  EXPECT_NEAR((s.velocity(NodeId{2}) - (60.0 / 90.0) * Eigen::Vector3d(1.0, 2.0, 3.0)).norm(), 0.0,
              1e-12);
  EXPECT_NEAR(
      (s.accelerations.segment<3>(3) - (60.0 / 90.0) * Eigen::Vector3d(-3.0, 0.0, 6.0)).norm(), 0.0,
      1e-12);
  EXPECT_EQ(Eigen::Vector3d(s.accelerations.segment<3>(6)), Eigen::Vector3d(-3.0, 0.0, 6.0));
  EXPECT_DOUBLE_EQ(s.viscous_tensions[1], 8.0);
  ASSERT_TRUE(MergeElement(m, ElementId{2}, NodeId{3}, ElementId{1}, NodeId{2}, &s, &why)) << why;
  EXPECT_DOUBLE_EQ(s.unstretched_lengths[0], 90.0);
  EXPECT_FALSE(s.active[1]);
  EXPECT_EQ(s.position(NodeId{2}), before.position(NodeId{2}));
  EXPECT_EQ(s.velocity(NodeId{2}), before.velocity(NodeId{2}));
  EXPECT_EQ(Eigen::Vector3d(s.accelerations.segment<3>(3)), Eigen::Vector3d(-3.0, 0.0, 6.0));
  EXPECT_DOUBLE_EQ(s.viscous_tensions[1], 0.0);
  EXPECT_FALSE(MergeElement(m, ElementId{2}, NodeId{3}, ElementId{1}, NodeId{2}, &s, &why));
  EXPECT_EQ(why, "element 2 is inactive");
}

TEST(PayoutTest, OptionsAreChecked) {
  PayoutOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.reel_in_length_fraction = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "reel_in_length_fraction must be in (0, 1], found 0");
  o.reel_in_length_fraction = 0.5;
  o.min_element_length = 0.5;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "min_element_length must be in (0, reel_in_length_fraction), found 0.5");
}

// ---------------------------------------------------------------------------------------------
// Through the integrator (solve/stepper.h): a vertical line in water hanging from a heaving
// payout node (MOVE code 1, 1.5 ft sine of period 3 s), with an end weight, paid out at
// 0.5 ft/s (ramped in from T = 5 s to 7 s), two mitoses (AMAXL 10 ft) at T = 26 s and 46.01 s.
// Implicit Newmark at DT 0.01 s. The tension at the bottom of the line (element 1) and at the
// winch (the payout element) are recorded every step: across each mitosis the bottom
// tension's step change stays within 1.5 x the largest step change of the 2 s before
// (measured: 0.76 and 1.19 of it; with the new node's velocity interpolated without the
// payout drift it is 1.89 and 1.58, and with a gentler heave the winch tension swung by ±7 lb
// as the new 10 ft element went slack). The winch tension (the payout element) jumps by 1.57
// and 1.03 lb (3.16 and 1.71 times the step change before; bound 4): each step is solved with
// the payout length at its end (before Payout::PreviewLength was used, the jump carried the
// explicit-l0 lag, 4.1 and 2.3 lb at DT 0.01).

const char* const kHeavePayout =
    "HEAVE PAYOUT;\nPROB\n7,6,-2\nFLUI\n100,1\n"
    "MATE\n1,,0.1,0.05,W9,1e4,1\nBODY\n1,,-20,0.5\n"
    "TFUN\n1,2,1.5,3\n2,1,5,0,7,1\n"
    "NODE\n1,,0,-60,0\n2,,0,-30,0\n3,,0,0,0,2,2,2\n4,,0,0,0,2,2,2\n5,,0,0,0,2,2,2\n"
    "6,,0,0,0,2,2,2\n7,,0,0,0,2,2,2\n"
    "ELEM\n1,1,2,,1\n2,2,3,,1\n3,3,4,,1\n4,4,5,,1\n5,5,6,,1\n6,6,7,,1\n"
    "BLOC\n1,1\n"
    "DEAD\n"
    "DYN\nTIME,0.01,60\nMOVE,3,1,,0,1,1,1,1,,0\nPAYO,3,2,0.5,10,4,,,2\n"
    "END\n";

TEST(PayoutDynamicsTest, TensionIsSmoothAcrossTheMitoses) {
  auto c = LoadDeck(kHeavePayout, true);
  ASSERT_TRUE(c->built);
  StaticContext sctx;
  StaticResult dead = SolveStatic(c->model(), c->sao(0), sctx, c->state());
  ASSERT_FALSE(dead.summary.failed()) << JoinLines(dead.summary.messages);
  model::State state = dead.state;
  DynamicOptions options = DynamicOptionsOf(c->sao(1)).WithMethod(DynamicMethod::kNewmarkIterated);
  options.mass_damping = 0.2;  // light mass-proportional damping of the start transient
  if (std::getenv("PAYOUT_DT") != nullptr) options.dt = std::atof(std::getenv("PAYOUT_DT"));
  DynamicContext dctx;
  Summary failure;
  std::optional<Stepper> stepper =
      CreateStepper(c->model(), &c->sao(1), options, dctx, &state, &failure);
  ASSERT_TRUE(stepper) << JoinLines(failure.messages);
  const double dt = 0.01;
  std::vector<double> bottom;  // element 1
  std::vector<double> winch;   // the payout element
  std::vector<int> event_steps;
  int payout_element = 2;
  const StepInputs inputs;
  for (int k = 1; k <= 6000; ++k) {
    const StepReport r = stepper->AdvanceTo(k * dt, inputs, &state);
    ASSERT_FALSE(r.failed()) << JoinLines(r.messages);
    // A mitosis activates the next reserved element (and its message is in the report).
    if (state.active[static_cast<std::size_t>(payout_element)]) {
      event_steps.push_back(static_cast<int>(bottom.size()));
      ++payout_element;
      ASSERT_FALSE(r.messages.empty());
      EXPECT_NE(r.messages.back().find("MITOSIS"), std::string::npos) << r.messages.back();
    }
    bottom.push_back(state.tensions[0]);
    winch.push_back(state.tensions[payout_element - 1]);
  }
  ASSERT_EQ(event_steps.size(), 2u);
  EXPECT_EQ(stepper->model().element_count(), 6);
  EXPECT_TRUE(state.active[3]);
  EXPECT_FALSE(state.active[4]);
  if (std::getenv("PAYOUT_DUMP") != nullptr) {
    for (int k = event_steps[0] - 5; k < event_steps[0] + 60; ++k) {
      std::printf("%d %.5f %.5f\n", k, bottom[k], winch[k]);
    }
  }
  // The largest step change in the 2 s before each event, and in the 1 s from it.
  for (int e : event_steps) {
    SCOPED_TRACE("event at step " + std::to_string(e));
    for (const std::vector<double>* series : {&bottom, &winch}) {
      double before = 0.0;
      double across = 0.0;
      for (int k = e - 200; k < e - 1; ++k) {
        before = std::max(before, std::abs((*series)[k + 1] - (*series)[k]));
      }
      for (int k = e - 1; k < e + 100; ++k) {
        across = std::max(across, std::abs((*series)[k + 1] - (*series)[k]));
      }
      EXPECT_GT(before, 0.0);
      // The winch tension is that of the payout element: the stepper solves each step with
      // the payout length at the step's end (Payout::PreviewLength), so no rate·DT lag (which
      // was EA·rate·DT·(1/10 − 1/40 or 1/20) = 3.75 and 2.5 lb here). What remains is the
      // payout element becoming 4× (2×) stiffer at the split, which scales the tension noise
      // of the Newton tolerance: measured 3.16 and 1.71 times the step change before.
      const double bound = series == &winch ? 4.0 : 1.5;
      EXPECT_LT(across, bound * before) << "before " << before << ", across " << across;
      std::printf("step change %s: before %.6g, across %.6g (ratio %.3f)\n",
                  series == &winch ? "winch" : "bottom", before, across, across / before);
    }
  }
}

}  // namespace
}  // namespace seadyn::solve

namespace seadyn::solve {
namespace {

// The paid-out length inside DYN: the heaving payout line above, paid out at 0.5 ft/s times
// TFUN 2 (0 until T = 5 s, a linear ramp to 1 at T = 7 s): after T the total unstretched
// length of the active elements grew by 0.5·(T − 6) ft (the trapezoidal rule of the payout is
// exact for this piecewise-linear rate on steps that land on 5 and 7 s), with DIM and with the
// iterated Newmark, a mitosis (T = 26 s) included.
TEST(PayoutDynamicsTest, PaidOutLengthIsRateTimesTime) {
  auto c = LoadDeck(kHeavePayout, true);
  ASSERT_TRUE(c->built);
  StaticContext sctx;
  StaticResult dead = SolveStatic(c->model(), c->sao(0), sctx, c->state());
  ASSERT_FALSE(dead.summary.failed()) << JoinLines(dead.summary.messages);
  auto active_length = [](const model::State& s) {
    double l = 0.0;
    for (int e = 0; e < s.unstretched_lengths.size(); ++e) {
      if (s.active[static_cast<std::size_t>(e)]) l += s.unstretched_lengths[e];
    }
    return l;
  };
  const double start = active_length(dead.state);
  for (DynamicMethod method : {DynamicMethod::kDim, DynamicMethod::kNewmarkIterated}) {
    SCOPED_TRACE(std::string(ToString(method)));
    model::State state = dead.state;
    DynamicOptions options = DynamicOptionsOf(c->sao(1)).WithMethod(method);
    options.mass_damping = 0.2;
    options.step_growth = model::StepGrowth::kNone;  // the steps stay on the 0.01 s grid
    DynamicContext dctx;
    Summary failure;
    std::optional<Stepper> stepper =
        CreateStepper(c->model(), &c->sao(1), options, dctx, &state, &failure);
    ASSERT_TRUE(stepper) << JoinLines(failure.messages);
    for (double t : {4.0, 6.5, 20.0, 30.0}) {
      const StepReport r = stepper->AdvanceTo(t, StepInputs{}, &state);
      ASSERT_FALSE(r.failed()) << JoinLines(r.messages);
      const double expected = t <= 5.0   ? 0.0
                              : t <= 7.0 ? 0.5 * 0.5 * (t - 5.0) * (t - 5.0) / 2.0
                                         : 0.5 * (t - 6.0);
      EXPECT_NEAR(active_length(state) - start, expected, 1e-9) << "t = " << t;
    }
    EXPECT_TRUE(state.active[2]);  // the first mitosis (T = 26 s) activated element 3
  }
}

}  // namespace
}  // namespace seadyn::solve
