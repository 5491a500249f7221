// Tests of whole decks: the manual's example decks (config/decks, section 8) and the decks of
// test/decks/good read and build with the model the manual describes; every deck of
// test/decks/bad gives exactly the diagnostics of its .expected file.
//
// Expected values are computed here from the manual's rules and closed forms (straight-line
// generation, the catenary, the ISIGO rules of 6.6 note 2), never by calling the code under
// test.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/reader.h"
#include "seadyn/deck/record_reader.h"
#include "seadyn/model/builder.h"
#include "seadyn/model/subanalysis_builder.h"

namespace seadyn {
namespace {

namespace fs = std::filesystem;
using deck::Deck;
using deck::Diagnostics;
using model::BuildResult;
using model::Constraint;
using model::ElementId;
using model::Model;
using model::NodeId;

const fs::path kSourceDir = SEADYN_SOURCE_DIR;
const fs::path kExamples = kSourceDir / "config" / "decks";
const fs::path kGood = kSourceDir / "test" / "decks" / "good";
const fs::path kBad = kSourceDir / "test" / "decks" / "bad";

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> DeckNames(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".sdn") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// The first line of problem `i`: its first title record (or its flag when it has none).
int FirstLine(const deck::Problem& p) {
  return p.titles.empty() ? p.pos.line : p.titles.front().line;
}

/// A deck read and every PROB problem that read cleanly built, all into one Diagnostics.
struct Loaded {
  explicit Loaded(const std::string& label) : diags(label) {}
  Diagnostics diags;
  Deck deck;
  /// One per problem: the build of a PROB problem that read without errors, else nullopt.
  std::vector<std::optional<BuildResult>> builds;
  /// One per problem: BuildModel was called.
  std::vector<bool> built;
};

/// Reads `text`, then builds each PROB problem with no read error on its lines (the lines
/// from its first title record to the next problem's; an error without a line blocks all).
Loaded ReadAndBuild(const std::string& text, const std::string& label) {
  Loaded l(label);
  l.deck = deck::ReadDeck(text, &l.diags);
  const std::vector<deck::Diagnostic> read_diags = l.diags.all();
  const auto& problems = l.deck.problems;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const int first = i == 0 ? 1 : FirstLine(problems[i]);
    const int last =
        i + 1 < problems.size() ? FirstLine(problems[i + 1]) - 1 : std::numeric_limits<int>::max();
    bool clean = true;
    for (const deck::Diagnostic& d : read_diags) {
      if (d.severity != deck::Severity::kError) continue;
      if (d.pos.line == 0 || (d.pos.line >= first && d.pos.line <= last)) clean = false;
    }
    if (clean && !problems[i].is_restart()) {
      l.builds.push_back(
          model::BuildModel(problems[i].definition, &l.diags,
                            l.deck.ship_loads.empty() ? nullptr : &l.deck.ship_loads));
      l.built.push_back(true);
      // The SAO records the deck check looks at before anything runs (run::CheckDeck).
      if (l.builds.back()) {
        deck::SetupErrors errors(&l.diags, nullptr);
        for (const deck::Sao& sao : problems[i].saos) {
          model::CheckSurfaceRecords(l.builds.back()->model, sao,
                                     std::string(deck::Keyword(sao.type)) + " subanalysis",
                                     &errors);
        }
      }
    } else {
      l.builds.emplace_back();
      l.built.push_back(false);
    }
  }
  return l;
}

Loaded LoadExample(const std::string& name) {
  return ReadAndBuild(ReadFile(kExamples / (name + ".sdn")), name + ".sdn");
}
Loaded LoadGood(const std::string& name) {
  return ReadAndBuild(ReadFile(kGood / (name + ".sdn")), name + ".sdn");
}

/// True when problem `index` of `l` was built.
bool Built(const Loaded& l, std::size_t index = 0) {
  return index < l.builds.size() && l.builds[index].has_value();
}

/// Stops the test unless problem `index` of `l` was built (printing the diagnostics).
#define ASSERT_BUILT(l, index) \
  ASSERT_TRUE(Built(l, index)) << "problem " << (index) << ":\n" << (l).diags.FormatAll()

/// The model of problem `index` (check ASSERT_BUILT first).
const Model& ModelOf(const Loaded& l, std::size_t index = 0) { return l.builds[index]->model; }

constexpr double kPi = 3.14159265358979323846;

constexpr double kTight = 1e-9;

void ExpectPosition(const Model& m, int node, const Eigen::Vector3d& expected, double tol) {
  ASSERT_GE(node, 1);
  ASSERT_LE(node, m.node_count());
  const Eigen::Vector3d p = m.node(NodeId{node}).position;
  EXPECT_NEAR(p.x(), expected.x(), tol) << "node " << node << " X";
  EXPECT_NEAR(p.y(), expected.y(), tol) << "node " << node << " Y";
  EXPECT_NEAR(p.z(), expected.z(), tol) << "node " << node << " Z";
}

void ExpectConstraints(const Model& m, int node, Constraint x, Constraint y, Constraint z) {
  ASSERT_GE(node, 1);
  ASSERT_LE(node, m.node_count());
  const auto& c = m.node(NodeId{node}).constraints;
  EXPECT_EQ(c[0], x) << "node " << node << " X code";
  EXPECT_EQ(c[1], y) << "node " << node << " Y code";
  EXPECT_EQ(c[2], z) << "node " << node << " Z code";
}

void ExpectElement(const Model& m, int element, int n1, int n2, int material_number) {
  ASSERT_GE(element, 1);
  ASSERT_LE(element, m.element_count());
  const model::Element& e = m.element(ElementId{element});
  EXPECT_EQ(e.id.number, element);
  EXPECT_EQ(e.nodes[0].number, n1) << "element " << element;
  EXPECT_EQ(e.nodes[1].number, n2) << "element " << element;
  ASSERT_GE(e.material_index, 0);
  ASSERT_LT(e.material_index, static_cast<int>(m.materials.size()));
  EXPECT_EQ(m.materials[e.material_index].number, material_number) << "element " << element;
}

double Distance(const Model& m, int a, int b) {
  return (m.node(NodeId{a}).position - m.node(NodeId{b}).position).norm();
}

// ---------------------------------------------------------------------------------------------
// Every example deck and every good deck: no diagnostic at all, every PROB problem built.

const std::vector<std::string> kExampleDecks = {
    "anchor_last",           "buoy_relaxation",      "mooring_buoy_two_lines",
    "orcaflex_chain_seabed", "payout_dyn",           "payout_tsss",
    "spread_moored_ship",    "towed_body_approach1", "towed_body_approach2",
    "towed_body_approach3",  "towed_body_dynamic"};

TEST(DecksExamples, TheShippedExamplesAreTheExpectedOnes) {
  EXPECT_EQ(DeckNames(kExamples), kExampleDecks);
}

void ExpectReadsAndBuildsCleanly(const Loaded& l) {
  EXPECT_EQ(l.diags.FormatAll(), "");
  ASSERT_FALSE(l.deck.problems.empty());
  for (std::size_t i = 0; i < l.deck.problems.size(); ++i) {
    if (l.deck.problems[i].is_restart()) continue;
    EXPECT_TRUE(l.builds[i].has_value()) << "problem " << i;
  }
}

TEST(DecksExamples, EveryExampleReadsAndBuildsWithoutDiagnostics) {
  for (const std::string& name : DeckNames(kExamples)) {
    SCOPED_TRACE(name);
    ExpectReadsAndBuildsCleanly(LoadExample(name));
  }
}

TEST(DecksGood, EveryGoodDeckReadsAndBuildsWithoutDiagnostics) {
  const std::vector<std::string> names = DeckNames(kGood);
  EXPECT_GE(names.size(), 5u);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    ExpectReadsAndBuildsCleanly(LoadGood(name));
  }
}

// ---------------------------------------------------------------------------------------------
// Towed body (section 8.1, tables 8-1 to 8-4). Units in, lb, s; IDIR = +2 (Y down).

/// What tables 8-1, 8-2 and 8-3 share: PROB 11,10,2,,1,1,386, FLUI, BODY, BLOC, MATE, FLOW.
void ExpectTowedBodyTables(const Model& m) {
  ASSERT_EQ(m.node_count(), 11);
  ASSERT_EQ(m.element_count(), 10);
  EXPECT_EQ(m.flags.gravity.axis, 1);
  EXPECT_EQ(m.flags.gravity.sign, 1);
  EXPECT_DOUBLE_EQ(m.flags.gravity.acceleration, 386.0);
  EXPECT_TRUE(m.flags.dynamics);
  EXPECT_EQ(m.flags.echo, model::InputEcho::kEchoWithSlopes);
  EXPECT_TRUE(m.flags.user_drag);
  EXPECT_EQ(m.slave_count, 0);

  ASSERT_EQ(m.fluids.size(), 1u);
  EXPECT_DOUBLE_EQ(m.fluids[0].surface, 0.0);
  EXPECT_DOUBLE_EQ(m.fluids[0].viscosity, 0.00252);
  EXPECT_DOUBLE_EQ(m.fluids[0].specific_weight, 0.037);

  ASSERT_EQ(m.bodies.size(), 1u);
  EXPECT_EQ(m.bodies[0].number, 1);
  EXPECT_EQ(m.bodies[0].drag_code, 0);
  EXPECT_DOUBLE_EQ(m.bodies[0].buoyancy, -580.9);
  EXPECT_DOUBLE_EQ(m.bodies[0].diameter, 12.0);
  EXPECT_FALSE(m.bodies[0].cylinder());
  EXPECT_DOUBLE_EQ(m.bodies[0].added_mass_coefficient, 0.5);
  ASSERT_EQ(m.body_locations.size(), 1u);
  EXPECT_EQ(m.body_locations[0].node.number, 1);
  EXPECT_EQ(m.body_locations[0].body_index, 0);
  EXPECT_FALSE(m.body_locations[0].mooring_buoy);

  ASSERT_EQ(m.materials.size(), 1u);
  const model::Material& mat = m.materials[0];
  EXPECT_EQ(mat.number, 1);
  EXPECT_EQ(mat.drag_code, 1);
  EXPECT_DOUBLE_EQ(mat.diameter, 0.35);
  EXPECT_DOUBLE_EQ(mat.weight, 0.014112);
  EXPECT_EQ(mat.fluid_index, 0);
  EXPECT_DOUBLE_EQ(mat.added_mass_coefficient, 1.0);
  EXPECT_EQ(mat.law.kind(), physics::MaterialLaw::Kind::kPowerLaw);
  EXPECT_DOUBLE_EQ(mat.law.a(), 1.92e5);
  EXPECT_DOUBLE_EQ(mat.law.b(), 1.0);
  EXPECT_NEAR(mat.law.Tension(0.01), 1920.0, 1e-9);  // EA = 1.92E5 lb

  ASSERT_EQ(m.flows.size(), 1u);
  EXPECT_EQ(m.flows[0].number, 1);
  EXPECT_EQ(m.flows[0].code, 1);
  EXPECT_DOUBLE_EQ(m.flows[0].parameters[0], 212.8);  // 10.5 knots in in/s
  EXPECT_DOUBLE_EQ(m.flows[0].parameters[1], 0.0);
  EXPECT_DOUBLE_EQ(m.flows[0].parameters[2], 0.0);

  // Node 11 (the tow point) is fixed; nodes 1 to 10 are free.
  ExpectConstraints(m, 11, Constraint::kFixed, Constraint::kFixed, Constraint::kFixed);
  for (int k = 1; k <= 10; ++k) {
    ExpectConstraints(m, k, Constraint::kFree, Constraint::kFree, Constraint::kFree);
  }
  // Elements 1 and 10 given, 2 to 9 generated with KSKP 1: element k on nodes k, k+1.
  for (int k = 1; k <= 10; ++k) ExpectElement(m, k, k, k + 1, 1);
  EXPECT_FALSE(m.element(ElementId{1}).source.generated);
  EXPECT_TRUE(m.element(ElementId{5}).source.generated);
  EXPECT_FALSE(m.element(ElementId{10}).source.generated);
  EXPECT_EQ(m.initial_state, model::InitialState::kUnstretched);  // ISIGO 1
}

TEST(DecksTowedBody, Approach1HangsTheNodeGeneratedLineStraightDown) {
  const Loaded l = LoadExample("towed_body_approach1");
  ASSERT_BUILT(l, 0);
  const Model& m = ModelOf(l);
  ASSERT_NO_FATAL_FAILURE(ExpectTowedBodyTables(m));
  // NODE 11,1 generates nodes 2..10 evenly between node 1 (0, 3360, 0) and node 11 (origin).
  for (int k = 1; k <= 11; ++k) {
    ExpectPosition(m, k, {0.0, 3360.0 * (11 - k) / 10.0, 0.0}, kTight);
  }
  EXPECT_EQ(m.node(NodeId{5}).source.origin, model::NodeOrigin::kNodeGeneration);
  EXPECT_EQ(m.node(NodeId{1}).source.origin, model::NodeOrigin::kNodeRecord);
  // ISIGO 1: unstretched lengths from the positions; no SIG given, so no initial tension.
  for (int k = 1; k <= 10; ++k) {
    EXPECT_NEAR(m.element(ElementId{k}).unstretched_length, 336.0, kTight) << k;
    EXPECT_NEAR(m.element(ElementId{k}).initial_length, 336.0, kTight) << k;
    EXPECT_DOUBLE_EQ(m.element(ElementId{k}).initial_tension, 0.0) << k;
  }
  const BuildResult& b = *l.builds[0];
  EXPECT_NEAR(b.state.unstretched_lengths[3], 336.0, kTight);
  EXPECT_DOUBLE_EQ(b.state.tensions[3], 0.0);
  EXPECT_NEAR(b.state.position(NodeId{4}).y(), 2352.0, kTight);
  EXPECT_EQ(b.state.constraint(NodeId{11}, 1), Constraint::kFixed);

  const deck::Problem& p = l.deck.problems.at(0);
  EXPECT_EQ(p.heading(), "APPROACH 1 --- START FROM VERTICAL");
  ASSERT_EQ(p.saos.size(), 3u);
  EXPECT_EQ(p.saos[0].type, deck::SaoType::kDead);
  ASSERT_TRUE(p.saos[0].solu.has_value());
  EXPECT_EQ(p.saos[0].method, deck::SolutionMethod::kMnr);
  ASSERT_TRUE(p.saos[0].solu->dmu.has_value());
  EXPECT_DOUBLE_EQ(*p.saos[0].solu->dmu, 0.001);
  EXPECT_EQ(p.saos[1].type, deck::SaoType::kLive);
  EXPECT_EQ(p.saos[1].method, deck::SolutionMethod::kRfb);
  ASSERT_TRUE(p.saos[1].curr.has_value());
  EXPECT_EQ(p.saos[1].curr->flow_field, 1);
  EXPECT_DOUBLE_EQ(p.saos[1].curr->scale, 1.0);
  EXPECT_EQ(p.saos[1].curr->variation, 1);  // the corrected CURR,1,1,1
  ASSERT_TRUE(p.saos[1].step.has_value());
  EXPECT_EQ(p.saos[1].step->steps, 10);
  EXPECT_EQ(p.saos[2].type, deck::SaoType::kLive);
  ASSERT_TRUE(p.saos[2].curr.has_value());
  EXPECT_EQ(p.saos[2].curr->variation, 0);
  EXPECT_FALSE(p.ends_with_new);
}

TEST(DecksTowedBody, Approach2LaysTheLineGeneratedNodesHorizontallyWithDummyTensions) {
  const Loaded l = LoadExample("towed_body_approach2");
  ASSERT_BUILT(l, 0);
  const Model& m = ModelOf(l);
  ASSERT_NO_FATAL_FAILURE(ExpectTowedBodyTables(m));
  // LINE;9,1,11: nine nodes 2..10 evenly between node 1 (3360, 0, 0) and node 11 (origin).
  for (int k = 1; k <= 11; ++k) {
    ExpectPosition(m, k, {3360.0 * (11 - k) / 10.0, 0.0, 0.0}, kTight);
  }
  EXPECT_EQ(m.node(NodeId{2}).source.origin, model::NodeOrigin::kLineGeneration);
  EXPECT_EQ(m.node(NodeId{10}).source.origin, model::NodeOrigin::kLineGeneration);
  EXPECT_TRUE(m.catenaries.empty());
  // ISIGO 1 with TENS;1,10,1,,500: unstretched lengths from the positions, dummy tension 500.
  for (int k = 1; k <= 10; ++k) {
    EXPECT_NEAR(m.element(ElementId{k}).unstretched_length, 336.0, kTight) << k;
    EXPECT_DOUBLE_EQ(m.element(ElementId{k}).initial_tension, 500.0) << k;
  }
  EXPECT_DOUBLE_EQ(l.builds[0]->state.tensions[9], 500.0);

  const deck::Problem& p = l.deck.problems.at(0);
  ASSERT_EQ(p.saos.size(), 2u);
  ASSERT_TRUE(p.saos[0].curr.has_value());
  EXPECT_EQ(p.saos[0].curr->variation, 1);  // the corrected CURR,1,,1
  ASSERT_TRUE(p.saos[0].step.has_value());
  EXPECT_EQ(p.saos[0].step->steps, 100);
  EXPECT_EQ(p.saos[0].step->startup_substeps, 10);
  ASSERT_TRUE(p.saos[0].lvar.has_value());
  EXPECT_EQ(p.saos[0].lvar->gravity, 1);  // LVAR,W5,1
  EXPECT_EQ(p.saos[0].lvar->load_set[0], 0);
  EXPECT_EQ(p.saos[1].method, deck::SolutionMethod::kVrr);
}

TEST(DecksTowedBody, Approach3SlopesTheUnstretchedLine) {
  const Loaded l = LoadExample("towed_body_approach3");
  ASSERT_BUILT(l, 0);
  const Model& m = ModelOf(l);
  ASSERT_NO_FATAL_FAILURE(ExpectTowedBodyTables(m));
  const Eigen::Vector3d p1(3195.55, 1038.297, 0.0);
  for (int k = 1; k <= 11; ++k) ExpectPosition(m, k, p1 * (11 - k) / 10.0, 1e-9);
  // About 18 degrees below the horizontal and 3360 in. long.
  EXPECT_NEAR(std::atan2(p1.y(), p1.x()) * 180.0 / kPi, 18.0, 1e-3);
  EXPECT_NEAR(p1.norm(), 3360.0, 1e-3);
  for (int k = 1; k <= 10; ++k) {
    EXPECT_NEAR(m.element(ElementId{k}).unstretched_length, p1.norm() / 10.0, 1e-9) << k;
    EXPECT_DOUBLE_EQ(m.element(ElementId{k}).initial_tension, 0.0) << k;
  }
  EXPECT_DOUBLE_EQ(m.materials.at(0).weight, 0.014112);  // the corrected .014112
}

TEST(DecksTowedBody, DynamicAddsTheTimeFunctionsAndTheDynSao) {
  const Loaded l = LoadExample("towed_body_dynamic");
  ASSERT_BUILT(l, 0);
  const Model& m = ModelOf(l);
  ASSERT_NO_FATAL_FAILURE(ExpectTowedBodyTables(m));
  for (int k = 1; k <= 11; ++k) {
    ExpectPosition(m, k, {0.0, 3360.0 * (11 - k) / 10.0, 0.0}, kTight);
  }
  ASSERT_EQ(m.time_functions.size(), 2u);
  const model::TimeFunction& f1 = m.time_functions[0];
  EXPECT_EQ(f1.number, 1);
  EXPECT_EQ(f1.code, 3);
  const std::array<double, 7> p1 = {1, 1, 1, 1, .866, 90, .866};
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(f1.parameters[i], p1[i]) << i;
  for (int i = 7; i < 20; ++i) EXPECT_DOUBLE_EQ(f1.parameters[i], 0.0) << i;
  const model::TimeFunction& f2 = m.time_functions[1];
  EXPECT_EQ(f2.number, 2);
  EXPECT_EQ(f2.code, 3);
  const std::array<double, 7> p2 = {0, 1, 0, 1, .5, 90, .5};
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(f2.parameters[i], p2[i]) << i;

  const deck::Problem& p = l.deck.problems.at(0);
  ASSERT_EQ(p.saos.size(), 4u);
  const deck::Sao& dyn = p.saos[3];
  EXPECT_EQ(dyn.type, deck::SaoType::kDyn);
  EXPECT_EQ(dyn.method, deck::SolutionMethod::kDim);
  EXPECT_FALSE(dyn.curr.has_value());  // flow field zero in the DYN
  ASSERT_EQ(dyn.init.size(), 1u);
  EXPECT_TRUE(dyn.init[0].all_nodes);
  EXPECT_DOUBLE_EQ(dyn.init[0].velocity[0], -212.8);
  EXPECT_DOUBLE_EQ(dyn.init[0].velocity[1], 0.0);
  ASSERT_EQ(dyn.move.size(), 1u);
  const deck::MoveRecord& mv = dyn.move[0];
  EXPECT_EQ(mv.node, 11);
  EXPECT_EQ(mv.components[0].motion, deck::MotionCode::kVelocity);
  EXPECT_EQ(mv.components[0].variation, 1);
  EXPECT_DOUBLE_EQ(mv.components[0].amplitude, -212.8);
  EXPECT_EQ(mv.components[1].motion, deck::MotionCode::kNone);  // words 6-8 skipped by W9
  EXPECT_EQ(mv.components[2].motion, deck::MotionCode::kVelocity);
  EXPECT_EQ(mv.components[2].variation, 2);
  EXPECT_DOUBLE_EQ(mv.components[2].amplitude, 212.8);
  ASSERT_TRUE(dyn.time.has_value());
  EXPECT_TRUE(dyn.time->dt.estimate);
  EXPECT_DOUBLE_EQ(dyn.time->tmax, 30.0);
  ASSERT_TRUE(dyn.outp.has_value());
  EXPECT_DOUBLE_EQ(dyn.outp->interval, 1.0);
  EXPECT_EQ(dyn.outp->print_steps, 0);
}

// ---------------------------------------------------------------------------------------------
// Buoy relaxation (section 8.2, table 8-6). Units ft, lb, s; IDIR = -2 (+Y up).

TEST(DecksBuoyRelaxation, TwoProblemsProbAndRestart) {
  const Loaded l = LoadExample("buoy_relaxation");
  ASSERT_EQ(l.deck.problems.size(), 2u);
  const deck::Problem& first = l.deck.problems[0];
  const deck::Problem& second = l.deck.problems[1];
  EXPECT_FALSE(first.is_restart());
  EXPECT_EQ(first.heading(), "BUOY RELAXATION DEMONSTRATION PROBLEM -- INITIAL POSITION GIVEN");
  EXPECT_TRUE(first.ends_with_new);
  ASSERT_EQ(first.saos.size(), 3u);
  EXPECT_EQ(first.saos[0].type, deck::SaoType::kDead);
  ASSERT_TRUE(first.saos[0].save.has_value());
  EXPECT_EQ(first.saos[0].save->mode, deck::SaveMode::kRewind);
  EXPECT_EQ(first.saos[0].save->every, 1);
  EXPECT_EQ(first.saos[1].type, deck::SaoType::kLive);
  ASSERT_EQ(first.saos[1].move.size(), 1u);
  const deck::MoveRecord& mv = first.saos[1].move[0];
  EXPECT_EQ(mv.node, 1);
  EXPECT_EQ(mv.components[0].motion, deck::MotionCode::kDisplacement);
  EXPECT_EQ(mv.components[0].variation, 1);
  EXPECT_DOUBLE_EQ(mv.components[0].amplitude, 4.0);
  EXPECT_EQ(mv.components[1].motion, deck::MotionCode::kDisplacement);
  EXPECT_DOUBLE_EQ(mv.components[1].amplitude, -2.0);
  EXPECT_EQ(mv.components[2].motion, deck::MotionCode::kNone);
  EXPECT_EQ(first.saos[2].type, deck::SaoType::kDyn);

  EXPECT_TRUE(second.is_restart());
  EXPECT_EQ(second.heading(), "BUOY RELAXATION DEMONSTRATION PROBLEM -- FORCES SPECIFIED");
  ASSERT_EQ(second.titles.size(), 1u);
  EXPECT_EQ(second.restart->type, deck::RestartType::kNew);
  EXPECT_EQ(second.restart->tape, 1);
  EXPECT_EQ(second.restart->file_record, 0);
  EXPECT_FALSE(second.ends_with_new);
  ASSERT_EQ(second.saos.size(), 2u);
  ASSERT_EQ(second.saos[0].load.size(), 1u);
  const deck::LoadRecord& load = second.saos[0].load[0];
  EXPECT_EQ(load.load_set, 1);
  EXPECT_DOUBLE_EQ(load.force[0], 0.115);
  EXPECT_DOUBLE_EQ(load.force[1], -0.0265);
  EXPECT_DOUBLE_EQ(load.force[2], 0.0);
  EXPECT_EQ(load.first, 1);
  EXPECT_EQ(second.saos[1].type, deck::SaoType::kDyn);

  ASSERT_BUILT(l, 0);
  const Model& m = ModelOf(l, 0);
  ASSERT_EQ(m.node_count(), 11);
  ASSERT_EQ(m.element_count(), 10);
  EXPECT_EQ(m.flags.gravity.axis, 1);
  EXPECT_EQ(m.flags.gravity.sign, -1);
  EXPECT_DOUBLE_EQ(m.flags.gravity.acceleration, 32.17);  // the default with IDIR != 0
  EXPECT_FALSE(m.flags.user_drag);
  ASSERT_EQ(m.fluids.size(), 1u);
  EXPECT_EQ(m.fluids[0].properties, deck::FluidProperties::kSeawater);
  EXPECT_DOUBLE_EQ(m.fluids[0].viscosity, 1.30e-5);
  EXPECT_DOUBLE_EQ(m.fluids[0].specific_weight, 64.0);
  ASSERT_EQ(m.bodies.size(), 1u);
  EXPECT_DOUBLE_EQ(m.bodies[0].buoyancy, 0.129);
  EXPECT_DOUBLE_EQ(m.bodies[0].diameter, 2.0);
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_DOUBLE_EQ(m.materials[0].diameter, 0.15);
  EXPECT_DOUBLE_EQ(m.materials[0].weight, 0.00055);
  EXPECT_DOUBLE_EQ(m.materials[0].law.a(), 2.36);
  EXPECT_DOUBLE_EQ(m.materials[0].law.b(), 1.0);
  // NODE 11,1 generates nodes 2..10 between the buoy (0, 5.551) and the anchor (0, .104).
  const Eigen::Vector3d top(0, 5.551, 0), anchor(0, 0.104, 0);
  for (int k = 1; k <= 11; ++k) ExpectPosition(m, k, top + (anchor - top) * (k - 1) / 10.0, 1e-12);
  ExpectConstraints(m, 11, Constraint::kFixed, Constraint::kFixed, Constraint::kFixed);
  ExpectConstraints(m, 6, Constraint::kFree, Constraint::kFree, Constraint::kFree);
  // ISIGO 0 with no tension: the unstretched lengths are the lengths (the comment of 8-6).
  EXPECT_EQ(m.initial_state, model::InitialState::kEquilibrium);
  for (int k = 1; k <= 10; ++k) {
    ExpectElement(m, k, k, k + 1, 1);
    EXPECT_NEAR(m.element(ElementId{k}).unstretched_length, (5.551 - 0.104) / 10.0, 1e-12) << k;
    EXPECT_DOUBLE_EQ(m.element(ElementId{k}).initial_tension, 0.0) << k;
  }
  EXPECT_FALSE(l.built[1]);  // REST: nothing to build from the deck
}

// ---------------------------------------------------------------------------------------------
// Anchor last (section 8.3, table 8-7). Units ft, lb, s; IDIR = +1 (X down).

TEST(DecksAnchorLast, CatenaryAndStraightLineGenerationAndDummyTensions) {
  const Loaded l = LoadExample("anchor_last");
  ASSERT_BUILT(l, 0);
  const Model& m = ModelOf(l);
  ASSERT_EQ(m.node_count(), 10);
  ASSERT_EQ(m.element_count(), 9);
  EXPECT_EQ(m.flags.gravity.axis, 0);
  EXPECT_EQ(m.flags.gravity.sign, 1);
  EXPECT_DOUBLE_EQ(m.flags.gravity.acceleration, 32.17);

  // Given nodes and their codes.
  ExpectPosition(m, 1, {0, 0, 0}, 0.0);
  ExpectPosition(m, 4, {0, 1200, 0}, 0.0);
  ExpectPosition(m, 10, {0, 2400, 0}, 0.0);
  using C = Constraint;
  ExpectConstraints(m, 1, C::kFixedNoRelease, C::kFixedNoRelease, C::kFixedNoRelease);
  ExpectConstraints(m, 4, C::kFixedNoRelease, C::kFree, C::kFree);
  ExpectConstraints(m, 10, C::kFixedNoRelease, C::kFree, C::kFixed);
  // LINE;2,1,4 (second LINE record): nodes 2, 3 evenly between nodes 1 and 4, codes zero.
  ExpectPosition(m, 2, {0, 400, 0}, 1e-9);
  ExpectPosition(m, 3, {0, 800, 0}, 1e-9);
  ExpectConstraints(m, 2, C::kFree, C::kFree, C::kFree);
  ExpectConstraints(m, 3, C::kFree, C::kFree, C::kFree);

  // LINE;5,4,10,W7,2,.5,1000: nodes 5..9 on the free catenary w = .5, H = 1000 between nodes
  // 4 and 10, at uniform angle change. The ends are level (X = 0) and 1200 apart in Y, so the
  // vertex is half-way (Y = 1800) and a = H/w = 2000. Along the span u = Y - 1800 the line
  // hangs below the ends (in +X, the direction of gravity) by a (cosh(600/a) - cosh(u/a)); the
  // tangent angle is atan(sinh(u/a)).
  const double a = 1000.0 / 0.5;
  const double theta_end = std::atan(std::sinh(600.0 / a));
  for (int k = 5; k <= 9; ++k) {
    const double theta = -theta_end + 2.0 * theta_end * (k - 4) / 6.0;
    const double u = a * std::asinh(std::tan(theta));
    const double sag = a * (std::cosh(600.0 / a) - std::cosh(u / a));
    ExpectPosition(m, k, {sag, 1800.0 + u, 0.0}, 1e-6);
    ExpectConstraints(m, k, C::kFree, C::kFree, C::kFree);
    EXPECT_EQ(m.node(NodeId{k}).source.origin, model::NodeOrigin::kLineGeneration) << k;
  }
  ExpectPosition(m, 7, {a * (std::cosh(0.3) - 1.0), 1800.0, 0.0}, 1e-6);  // the vertex
  EXPECT_NEAR(m.node(NodeId{7}).position.x(), 90.6769, 1e-3);
  ASSERT_EQ(m.catenaries.size(), 1u);
  EXPECT_EQ(m.catenaries[0].number, 1);
  EXPECT_EQ(m.catenaries[0].low_node.number, 4);
  EXPECT_EQ(m.catenaries[0].high_node.number, 10);

  // ELEM: 1 given, 2-3 generated from it; 4 given, 5-8 generated from it; 9 given.
  ExpectElement(m, 1, 1, 2, 1);
  ExpectElement(m, 2, 2, 3, 1);
  ExpectElement(m, 3, 3, 4, 1);
  for (int k = 4; k <= 9; ++k) ExpectElement(m, k, k, k + 1, 2);
  EXPECT_TRUE(m.element(ElementId{2}).source.generated);
  EXPECT_TRUE(m.element(ElementId{6}).source.generated);
  EXPECT_FALSE(m.element(ElementId{9}).source.generated);
  // ISIGO 1 (word 8 of the first record) with dummy tension 1000 (word 9): unstretched
  // lengths are the chord lengths; the generated elements 2 and 3 copy element 1 (6.6 note
  // 1), elements 4 to 9 have no SIG.
  EXPECT_EQ(m.initial_state, model::InitialState::kUnstretched);
  for (int k = 1; k <= 9; ++k) {
    const double chord = Distance(m, k, k + 1);
    EXPECT_NEAR(m.element(ElementId{k}).unstretched_length, chord, 1e-9) << k;
    EXPECT_DOUBLE_EQ(m.element(ElementId{k}).initial_tension, k <= 3 ? 1000.0 : 0.0) << k;
  }
  EXPECT_NEAR(m.element(ElementId{1}).unstretched_length, 400.0, 1e-9);

  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_DOUBLE_EQ(m.materials[0].weight, 0.0);  // neutrally buoyant line
  EXPECT_DOUBLE_EQ(m.materials[0].diameter, 0.3);
  EXPECT_DOUBLE_EQ(m.materials[1].weight, 0.5);
  EXPECT_DOUBLE_EQ(m.materials[1].diameter, 0.2);
  EXPECT_DOUBLE_EQ(m.materials[1].law.a(), 1.0e4);

  ASSERT_EQ(m.bodies.size(), 3u);
  EXPECT_DOUBLE_EQ(m.bodies[0].buoyancy, 2000.0);
  EXPECT_DOUBLE_EQ(m.bodies[0].diameter, 8.0);
  EXPECT_DOUBLE_EQ(m.bodies[0].wind_drag, 0.0);
  EXPECT_DOUBLE_EQ(m.bodies[0].current_drag, 20.0);  // W8: BSCD
  EXPECT_DOUBLE_EQ(m.bodies[1].current_drag, 15.0);
  EXPECT_DOUBLE_EQ(m.bodies[2].buoyancy, -5000.0);

  ASSERT_EQ(m.limits.size(), 2u);
  EXPECT_EQ(m.limits[0].number, 1);
  EXPECT_DOUBLE_EQ(m.limits[0].coordinate, 0.0);
  EXPECT_DOUBLE_EQ(m.limits[0].tolerance, 1.0);
  EXPECT_DOUBLE_EQ(m.limits[0].release_factor, 1.001);
  EXPECT_EQ(m.limits[0].kind, model::LimitKind::kSurface);
  EXPECT_EQ(m.limits[1].number, 2);
  EXPECT_DOUBLE_EQ(m.limits[1].coordinate, 5000.0);
  EXPECT_EQ(m.limits[1].kind, model::LimitKind::kBottom);
  ASSERT_EQ(m.body_locations.size(), 3u);
  const int body_nodes[3] = {1, 4, 10};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m.body_locations[i].node.number, body_nodes[i]);
    EXPECT_EQ(m.body_locations[i].body_index, i);
  }
  ASSERT_EQ(m.limit_locations.size(), 3u);
  const int limit_numbers[3] = {1, 1, 2};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m.limit_locations[i].node.number, body_nodes[i]);
    EXPECT_EQ(m.limits[m.limit_locations[i].limit_index].number, limit_numbers[i]);
    EXPECT_EQ(m.limit_locations[i].source, model::LimitSource::kBloc);
  }

  const deck::Problem& p = l.deck.problems.at(0);
  ASSERT_EQ(p.saos.size(), 3u);
  ASSERT_EQ(p.saos[0].load.size(), 1u);
  EXPECT_DOUBLE_EQ(p.saos[0].load[0].force[1], 1000.0);
  EXPECT_EQ(p.saos[0].load[0].first, 10);
  ASSERT_EQ(p.saos[1].fixity.size(), 2u);
  EXPECT_EQ(p.saos[1].fixity[0].code, deck::FixCode::kFixed);
  ASSERT_EQ(p.saos[1].fixity[0].components.size(), 1u);
  EXPECT_EQ(p.saos[1].fixity[0].components[0].node, 4);
  EXPECT_EQ(p.saos[1].fixity[0].components[0].direction, 1);
  EXPECT_EQ(p.saos[1].fixity[1].code, deck::FixCode::kFree);
  EXPECT_EQ(p.saos[1].fixity[1].components.at(0).node, 10);
  ASSERT_EQ(p.saos[2].fixity.size(), 1u);
  ASSERT_EQ(p.saos[2].fixity[0].components.size(), 2u);
  EXPECT_EQ(p.saos[2].fixity[0].components[1].code(), 12);
}

// ---------------------------------------------------------------------------------------------
// Payout from a moving ship (section 8.4, tables 8-8 and 8-9). Units ft, lb, s; IDIR = -2.

void ExpectPayoutModel(const Model& m) {
  ASSERT_EQ(m.node_count(), 6);
  ASSERT_EQ(m.element_count(), 5);
  EXPECT_EQ(m.flags.gravity.axis, 1);
  EXPECT_EQ(m.flags.gravity.sign, -1);  // the corrected IDIR = -2
  ASSERT_EQ(m.fluids.size(), 1u);
  EXPECT_DOUBLE_EQ(m.fluids[0].surface, 14400.0);
  const double xy[6][2] = {{0, 0},        {7500, 13300},  {10400, 14200},
                           {23000, 5700}, {29739, 14400}, {29739, 14400}};
  for (int k = 1; k <= 6; ++k) ExpectPosition(m, k, {xy[k - 1][0], xy[k - 1][1], 0.0}, 0.0);
  using C = Constraint;
  ExpectConstraints(m, 1, C::kFixed, C::kFixed, C::kFixed);
  for (int k = 2; k <= 4; ++k) ExpectConstraints(m, k, C::kFree, C::kFree, C::kFree);
  ExpectConstraints(m, 5, C::kPayoutReserved, C::kPayoutReserved, C::kPayoutReserved);
  ExpectConstraints(m, 6, C::kFixed, C::kFixed, C::kFixed);
  // Elements 2-4 generated between 1 and 5; ISIGO 0 with no tension: l0 = chord length.
  for (int k = 1; k <= 5; ++k) {
    ExpectElement(m, k, k, k + 1, 1);
    const double dx = xy[k][0] - xy[k - 1][0], dy = xy[k][1] - xy[k - 1][1];
    EXPECT_NEAR(m.element(ElementId{k}).unstretched_length, std::hypot(dx, dy), 1e-9) << k;
    EXPECT_DOUBLE_EQ(m.element(ElementId{k}).initial_tension, 0.0) << k;
  }
  EXPECT_NEAR(m.element(ElementId{4}).unstretched_length, 11004.7, 0.05);
  EXPECT_DOUBLE_EQ(m.element(ElementId{5}).unstretched_length, 0.0);  // reserved for mitosis
  ASSERT_EQ(m.bodies.size(), 3u);
  EXPECT_DOUBLE_EQ(m.bodies[0].buoyancy, 3280.0);
  EXPECT_DOUBLE_EQ(m.bodies[1].buoyancy, 2160.0);
  EXPECT_DOUBLE_EQ(m.bodies[2].buoyancy, -5120.0);  // the corrected anchor weight
  ASSERT_EQ(m.body_locations.size(), 3u);
  EXPECT_EQ(m.body_locations[0].node.number, 2);
  EXPECT_EQ(m.body_locations[1].node.number, 3);
  EXPECT_EQ(m.body_locations[2].node.number, 4);
  ASSERT_EQ(m.limits.size(), 1u);
  EXPECT_DOUBLE_EQ(m.limits[0].coordinate, 0.0);
  EXPECT_DOUBLE_EQ(m.limits[0].tolerance, 5.0);
  EXPECT_EQ(m.limits[0].kind, model::LimitKind::kBottom);
  ASSERT_EQ(m.limit_locations.size(), 1u);
  EXPECT_EQ(m.limit_locations[0].node.number, 4);
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_DOUBLE_EQ(m.materials[0].diameter, 0.1667);
  EXPECT_DOUBLE_EQ(m.materials[0].weight, 0.0);
  EXPECT_DOUBLE_EQ(m.materials[0].law.a(), 1.0e6);
}

void ExpectPayoutMoveAndPayo(const deck::Sao& s) {
  ASSERT_EQ(s.move.size(), 1u);
  const deck::MoveRecord& mv = s.move[0];
  EXPECT_EQ(mv.node, 5);
  EXPECT_EQ(mv.components[0].motion, deck::MotionCode::kVelocity);
  EXPECT_EQ(mv.components[0].variation, 0);
  EXPECT_DOUBLE_EQ(mv.components[0].amplitude, 1.0);
  EXPECT_EQ(mv.components[1].motion, deck::MotionCode::kDisplacement);
  EXPECT_DOUBLE_EQ(mv.components[1].amplitude, 0.0);
  EXPECT_EQ(mv.components[2].motion, deck::MotionCode::kDisplacement);
  ASSERT_EQ(s.payo.size(), 1u);
  const deck::PayoRecord& po = s.payo[0];
  EXPECT_EQ(po.node, 5);
  EXPECT_EQ(po.element, 4);
  EXPECT_DOUBLE_EQ(po.rate, 2.0);
  EXPECT_DOUBLE_EQ(po.mitosis_length, 5000.0);
  EXPECT_EQ(po.grow, 1);
  EXPECT_EQ(po.shrink, 1);
  EXPECT_EQ(po.element_increment, 1);
  EXPECT_EQ(po.time_function, 0);
}

TEST(DecksPayout, DynDeck) {
  const Loaded l = LoadExample("payout_dyn");
  ASSERT_BUILT(l, 0);
  ASSERT_NO_FATAL_FAILURE(ExpectPayoutModel(ModelOf(l)));
  const deck::Problem& p = l.deck.problems.at(0);
  ASSERT_EQ(p.saos.size(), 2u);
  EXPECT_EQ(p.saos[0].type, deck::SaoType::kDead);
  EXPECT_EQ(p.saos[0].method, deck::SolutionMethod::kVrr);
  const deck::Sao& dyn = p.saos[1];
  EXPECT_EQ(dyn.type, deck::SaoType::kDyn);
  EXPECT_EQ(dyn.method, deck::SolutionMethod::kDim);
  ExpectPayoutMoveAndPayo(dyn);
  ASSERT_TRUE(dyn.solu.has_value());
  EXPECT_EQ(dyn.solu->jmpdt, -1);  // SOLU,W12,-1
  ASSERT_TRUE(dyn.time.has_value());
  EXPECT_FALSE(dyn.time->dt.estimate);
  EXPECT_DOUBLE_EQ(dyn.time->dt.value, 0.5);
  EXPECT_DOUBLE_EQ(dyn.time->tmax, 3600.0);
  ASSERT_TRUE(dyn.outp.has_value());
  EXPECT_DOUBLE_EQ(dyn.outp->interval, 100.0);
}

TEST(DecksPayout, TsssDeck) {
  const Loaded l = LoadExample("payout_tsss");
  ASSERT_BUILT(l, 0);
  ASSERT_NO_FATAL_FAILURE(ExpectPayoutModel(ModelOf(l)));
  const deck::Problem& p = l.deck.problems.at(0);
  ASSERT_EQ(p.saos.size(), 2u);
  const deck::Sao& tsss = p.saos[1];
  EXPECT_EQ(tsss.type, deck::SaoType::kTsss);
  EXPECT_EQ(tsss.method, deck::SolutionMethod::kVrr);
  ExpectPayoutMoveAndPayo(tsss);
  ASSERT_TRUE(tsss.time.has_value());
  EXPECT_DOUBLE_EQ(tsss.time->dt.value, 100.0);
  EXPECT_DOUBLE_EQ(tsss.time->tmax, 4000.0);
}

// ---------------------------------------------------------------------------------------------
// test/decks/good

TEST(DecksGood, FreeFieldFormsGiveTheSameModelAsTable82) {
  const Loaded ref = LoadExample("towed_body_approach2");
  const Loaded alt = LoadGood("towed_body_approach2_free_field");
  ASSERT_BUILT(ref, 0);
  ASSERT_BUILT(alt, 0);
  const Model& a = ModelOf(ref);
  const Model& b = ModelOf(alt);
  ASSERT_EQ(b.node_count(), a.node_count());
  ASSERT_EQ(b.element_count(), a.element_count());
  ASSERT_NO_FATAL_FAILURE(ExpectTowedBodyTables(b));
  for (int k = 1; k <= a.node_count(); ++k) {
    ExpectPosition(b, k, a.node(NodeId{k}).position, 0.0);
    EXPECT_EQ(b.node(NodeId{k}).constraints, a.node(NodeId{k}).constraints) << k;
  }
  for (int k = 1; k <= a.element_count(); ++k) {
    const model::Element& ea = a.element(ElementId{k});
    const model::Element& eb = b.element(ElementId{k});
    EXPECT_EQ(eb.nodes, ea.nodes) << k;
    EXPECT_DOUBLE_EQ(eb.unstretched_length, ea.unstretched_length) << k;
    EXPECT_DOUBLE_EQ(eb.initial_tension, ea.initial_tension) << k;
  }
  EXPECT_EQ(alt.deck.problems.at(0).heading(), "TABLE 8-2 WRITTEN WITH OTHER FREE-FIELD FORMS");
  ASSERT_EQ(alt.deck.problems[0].titles.size(), 2u);
  EXPECT_EQ(alt.deck.problems[0].titles[0].text, "TOWED BODY DEMONSTRATION PROBLEM");
}

TEST(DecksGood, MooringBuoyIsARigidBodyWithItsSlaves) {
  const Loaded l = LoadGood("mooring_buoy");
  ASSERT_BUILT(l, 0);
  const Model& m = ModelOf(l);
  ASSERT_EQ(m.node_count(), 7);
  EXPECT_EQ(m.slave_count, 2);
  EXPECT_EQ(m.active_node_count(), 5);
  EXPECT_EQ(m.node(NodeId{4}).role, model::NodeRole::kBodyPosition);
  EXPECT_EQ(m.node(NodeId{5}).role, model::NodeRole::kBodyAngle);
  for (int k : {6, 7}) {
    EXPECT_EQ(m.node(NodeId{k}).role, model::NodeRole::kSlave) << k;
    EXPECT_EQ(m.node(NodeId{k}).master.number, 4) << k;
  }
  for (int k : {1, 2, 3}) EXPECT_EQ(m.node(NodeId{k}).role, model::NodeRole::kPoint) << k;
  ASSERT_EQ(m.rigid_bodies.size(), 1u);
  const model::RigidBody& rb = m.rigid_bodies[0];
  EXPECT_EQ(rb.kind, model::RigidBodyKind::kMooringBuoy);
  EXPECT_EQ(rb.position_node.number, 4);
  EXPECT_EQ(rb.angle_node.number, 5);
  ASSERT_EQ(rb.slaves.size(), 2u);
  EXPECT_EQ(rb.slaves[0].number, 6);
  EXPECT_EQ(rb.slaves[1].number, 7);
  ASSERT_EQ(m.body_locations.size(), 1u);
  EXPECT_TRUE(m.body_locations[0].mooring_buoy);
  ExpectElement(m, 2, 2, 3, 1);
  ExpectElement(m, 3, 3, 6, 1);
}

TEST(DecksGood, NodeAndElementGeneration) {
  const Loaded l = LoadGood("node_and_element_generation");
  ASSERT_BUILT(l, 0);
  const Model& m = ModelOf(l);
  ASSERT_EQ(m.node_count(), 20);
  ASSERT_EQ(m.element_count(), 3);
  // Every node ends on the straight line X = 100 (k-1), Y = -10 (k-1).
  for (int k = 1; k <= 20; ++k) ExpectPosition(m, k, {100.0 * (k - 1), -10.0 * (k - 1), 0}, 1e-9);
  using C = Constraint;
  // Node 1 fixed; nodes 5, 7, ..., 17 generated from it keep its codes; node 3 was redefined
  // free; the nodes generated from node 2 and the given nodes 19, 20 are free.
  ExpectConstraints(m, 1, C::kFixed, C::kFixed, C::kFixed);
  for (int k = 5; k <= 17; k += 2) ExpectConstraints(m, k, C::kFixed, C::kFixed, C::kFixed);
  for (int k : {2, 3, 4, 6, 18, 19, 20}) ExpectConstraints(m, k, C::kFree, C::kFree, C::kFree);
  EXPECT_EQ(m.node(NodeId{3}).source.origin, model::NodeOrigin::kNodeRecord);
  EXPECT_EQ(m.node(NodeId{5}).source.origin, model::NodeOrigin::kNodeGeneration);
  EXPECT_EQ(m.node(NodeId{18}).source.origin, model::NodeOrigin::kNodeGeneration);

  // 6.6 note 1's example: element 1 on 6, 12 then KSKP 4 gives element 2 on 10, 16.
  ExpectElement(m, 1, 6, 12, 1);
  ExpectElement(m, 2, 10, 16, 1);
  ExpectElement(m, 3, 14, 20, 1);
  EXPECT_TRUE(m.element(ElementId{2}).source.generated);
  // ISIGO 2: DSO given (element 2 copies element 1's), T = EA (l - l0) / l0 with EA = 1E4.
  EXPECT_EQ(m.initial_state, model::InitialState::kGuessedDeformed);
  const double length = std::hypot(600.0, 60.0);
  const double l0[3] = {590.0, 590.0, 595.0};
  for (int k = 1; k <= 3; ++k) {
    const model::Element& e = m.element(ElementId{k});
    EXPECT_NEAR(e.initial_length, length, 1e-9) << k;
    EXPECT_DOUBLE_EQ(e.unstretched_length, l0[k - 1]) << k;
    EXPECT_NEAR(e.initial_tension, 1e4 * (length - l0[k - 1]) / l0[k - 1], 1e-6) << k;
  }
}

TEST(DecksGood, Isigo0UnstretchedLengthsFromTensTensions) {
  const Loaded l = LoadGood("initial_tensions");
  ASSERT_BUILT(l, 0);
  const Model& m = ModelOf(l);
  ASSERT_EQ(m.element_count(), 3);
  // LINE;2,1,4: nodes 2 and 3 at thirds of the 500-long line from node 1 to node 4.
  ExpectPosition(m, 2, {100, -400.0 / 3.0, 0}, 1e-9);
  ExpectPosition(m, 3, {200, -800.0 / 3.0, 0}, 1e-9);
  const double length = 500.0 / 3.0;
  const double tension[3] = {500.0, 250.0, 500.0};
  for (int k = 1; k <= 3; ++k) {
    const model::Element& e = m.element(ElementId{k});
    EXPECT_DOUBLE_EQ(e.initial_tension, tension[k - 1]) << k;
    EXPECT_NEAR(e.initial_length, length, 1e-9) << k;
    EXPECT_NEAR(e.unstretched_length, length / (1.0 + tension[k - 1] / 1e4), 1e-9) << k;
  }
}

TEST(DecksGood, CatenaryNodesAtUniformAngleChangeAndMidpointTensions) {
  const Loaded l = LoadGood("catenary_tensions");
  ASSERT_BUILT(l, 0);
  const Model& m = ModelOf(l);
  ASSERT_EQ(m.node_count(), 7);
  ASSERT_EQ(m.element_count(), 6);
  // In the vertical plane through the ends: x from node 1 towards node 7 (+X), y up (+Y).
  // The catenary y = y0 + a (cosh((x - x0)/a) - 1) through (0, 0) and (h, v) = (400, 100),
  // a = H/w = 2000: v = 2a sinh(h/2a) sinh((h - 2 x0)/2a).
  const double w = 0.5, H = 1000.0, a = H / w, h = 400.0, v = 100.0;
  const double x0 = h / 2.0 - a * std::asinh(v / (2.0 * a * std::sinh(h / (2.0 * a))));
  auto y_of = [&](double x) { return a * (std::cosh((x - x0) / a) - std::cosh(x0 / a)); };
  ASSERT_NEAR(y_of(h), v, 1e-9);
  const double t1 = std::atan(std::sinh((0.0 - x0) / a));
  const double t7 = std::atan(std::sinh((h - x0) / a));
  std::vector<double> xs(8), thetas(8);
  for (int k = 1; k <= 7; ++k) {
    thetas[k] = t1 + (t7 - t1) * (k - 1) / 6.0;
    xs[k] = x0 + a * std::asinh(std::tan(thetas[k]));
    ExpectPosition(m, k, {xs[k], -100.0 + y_of(xs[k]), 0.0}, 1e-6);
  }
  ASSERT_EQ(m.catenaries.size(), 1u);
  // Half-way between the nodes by arc length: s = a tan(theta) from the vertex, so the midpoint
  // is at s_m = a (tan t_k + tan t_k+1) / 2 and T = sqrt(H^2 + (w s_m)^2). ISIGO 0.
  for (int k = 1; k <= 6; ++k) {
    const double sm = a * (std::tan(thetas[k]) + std::tan(thetas[k + 1])) / 2.0;
    const double t = std::sqrt(H * H + (w * sm) * (w * sm));
    const model::Element& e = m.element(ElementId{k});
    EXPECT_NEAR(e.initial_tension, t, 1e-6) << k;
    const double chord = std::hypot(xs[k + 1] - xs[k], y_of(xs[k + 1]) - y_of(xs[k]));
    EXPECT_NEAR(e.unstretched_length, chord / (1.0 + t / 1e4), 1e-6) << k;
  }
}

// ---------------------------------------------------------------------------------------------
// test/decks/bad: each NAME.sdn gives exactly the diagnostics of NAME.expected.

/// The names listed in test/decks/bad/pending.txt (`NAME: reason` lines; # comments): bad
/// decks whose diagnostics are known to be wrong, reported to their owners, with no .expected.
std::vector<std::string> PendingBadDecks() {
  std::vector<std::string> names;
  std::istringstream in(ReadFile(kBad / "pending.txt"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    names.push_back(line.substr(0, line.find(':')));
  }
  return names;
}

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(DecksBad, AtLeastFortyBadDecksEachWithItsExpectedDiagnostics) {
  const std::vector<std::string> names = DeckNames(kBad);
  const std::vector<std::string> pending = PendingBadDecks();
  int with_expected = 0;
  for (const std::string& name : names) {
    const bool has_expected = fs::exists(kBad / (name + ".expected"));
    if (has_expected) ++with_expected;
    EXPECT_NE(has_expected, Contains(pending, name))
        << name << ": needs a .expected file or a line in pending.txt (not both)";
  }
  for (const std::string& name : pending) {
    EXPECT_TRUE(Contains(names, name)) << "pending.txt names a deck that does not exist: " << name;
  }
  EXPECT_GE(with_expected, 40);
}

TEST(DecksBad, EveryBadDeckGivesExactlyItsExpectedDiagnostics) {
  for (const std::string& name : DeckNames(kBad)) {
    SCOPED_TRACE(name);
    const fs::path expected_path = kBad / (name + ".expected");
    if (!fs::exists(expected_path)) continue;  // pending: checked by the test above
    const std::string expected = ReadFile(expected_path);
    const Loaded l = ReadAndBuild(ReadFile(kBad / (name + ".sdn")), name + ".sdn");
    EXPECT_TRUE(l.diags.has_errors()) << "a bad deck must give at least one error";
    EXPECT_FALSE(expected.empty());
    EXPECT_EQ(l.diags.FormatAll(), expected);
  }
}

TEST(DecksBad, ADeckWithErrorsInTwoProblemsReportsReadAndBuildErrors) {
  // The second problem of several_errors.sdn reads cleanly, so it is built and its build
  // errors follow the read errors of the first.
  const Loaded l = ReadAndBuild(ReadFile(kBad / "several_errors.sdn"), "several_errors.sdn");
  ASSERT_EQ(l.deck.problems.size(), 2u);
  EXPECT_FALSE(l.built[0]);
  EXPECT_TRUE(l.built[1]);
  EXPECT_FALSE(l.builds[1].has_value());
  EXPECT_GE(l.diags.error_count(), 11);
}

}  // namespace
}  // namespace seadyn
