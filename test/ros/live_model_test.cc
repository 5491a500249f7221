#include "seadyn/ros/live_model.h"

#include <gtest/gtest.h>

#include "../sao_shims.h"
#include "seadyn/analysis/mode.h"
#include "seadyn/run/check.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::rosnode {
namespace {

std::string Deck(const char* name) {
  std::string text, why;
  EXPECT_TRUE(run::ReadFile(std::string(SEADYN_SOURCE_DIR) + "/config/decks/" + name, &text, &why))
      << why;
  return text;
}

TEST(RosLiveModel, BadDeckGivesPositions) {
  LiveOptions o;
  o.deck_text = "TITLE\nPROB\n2,1,2\nNODE\n1,,0,0\n2,,0,,X\nELEM\n1,1,2\nDEAD\nEND\n";
  o.deck_name = "bad.sdn";
  StartupReport r;
  EXPECT_FALSE(LiveModel::Create(o, &r));
  ASSERT_FALSE(r.errors.empty());
  EXPECT_EQ(r.errors[0].text.rfind("bad.sdn:", 0), 0u) << r.errors[0].text;
  EXPECT_GT(r.errors[0].line, 0);
  EXPECT_GT(r.errors[0].column, 0);
}

TEST(RosLiveModel, TowedBodyStartsUpAtTheStaticState) {
  LiveOptions o;
  o.deck_text = Deck("towed_body_dynamic.sdn");
  o.attached_nodes = {11};
  StartupReport r;
  std::optional<LiveModel> live = LiveModel::Create(o, &r);
  ASSERT_TRUE(live) << (r.errors.empty() ? "" : r.errors[0].text);
  ASSERT_EQ(r.messages.size(), 3u);
  EXPECT_EQ(r.messages[0].rfind("DEAD (line", 0), 0u) << r.messages[0];
  EXPECT_EQ(live->model().node_count(), 11);
  EXPECT_TRUE(live->moved_nodes().empty());  // node 11's MOVE dropped: it is attached
  // The static state is the deck's last LIVE result (the CLI's sequence).
  deck::Diagnostics diags;
  run::CheckedDeck checked = run::CheckDeck(o.deck_text, &diags);
  ASSERT_FALSE(diags.has_errors());
  const model::Model& m = checked.builds[0]->model;
  model::State s = checked.builds[0]->state;
  for (int i = 0; i < 3; ++i) {
    solve::StaticResult sr = solve::SolveStatic(m, checked.deck.problems[0].saos[i], {}, s);
    ASSERT_FALSE(sr.summary.failed());
    s = sr.state;
  }
  for (int e = 0; e < m.element_count(); ++e) {
    EXPECT_DOUBLE_EQ(live->static_state().tensions[e], s.tensions[e]) << e;
  }
  // The force at the tow point balances the cable: positive tension pulls it down the line.
  const Eigen::Vector3d f = live->ForceAtNode(11, std::nullopt, {});
  EXPECT_TRUE(f.allFinite());
  EXPECT_GT(f.norm(), 0.5 * s.tensions[9]);
  EXPECT_EQ(live->ForceAtNode(99, std::nullopt, {}), Eigen::Vector3d::Zero());
}

/// The built-in towed-body deck with its tow point (node 11) attached and held where it starts
/// (no INIT), and the inputs that hold it there.
std::optional<LiveModel> HeldTowedBody(solve::StepInputs* in) {
  LiveOptions o;
  o.deck_text = Deck("towed_body_dynamic.sdn");
  o.attached_nodes = {11};
  o.apply_init = false;
  StartupReport r;
  std::optional<LiveModel> live = LiveModel::Create(o, &r);
  if (!live) return live;
  solve::StepInputs::Motion mo;
  mo.node = 11;
  mo.position = live->state().position(model::NodeId{11});
  in->moved.push_back(mo);
  return live;
}

TEST(RosLiveModel, HeldAttachmentStepsAndResets) {
  solve::StepInputs in;
  std::optional<LiveModel> live = HeldTowedBody(&in);
  ASSERT_TRUE(live);
  const solve::StepInputs::Motion& mo = in.moved.front();
  const solve::StepReport rep = live->AdvanceTo(0.2, in);
  EXPECT_FALSE(rep.failed()) << (rep.messages.empty() ? "" : rep.messages.back());
  EXPECT_NEAR(live->time(), 0.2, 1e-12);
  EXPECT_TRUE(live->state().positions.allFinite());
  EXPECT_LT((live->state().position(model::NodeId{11}) - mo.position).norm(), 1e-9);
  live->Reset();
  EXPECT_EQ(live->time(), live->startup_state().time);
  EXPECT_EQ(live->state().positions, live->startup_state().positions);
}

TEST(RosLiveModel, TheTowPointIsTheFirstMovedNodeOfTheDyn) {
  EXPECT_EQ(DeckTowNode(Deck("towed_body_dynamic.sdn")), 11);
  EXPECT_EQ(DeckTowNode(Deck("towed_body_approach1.sdn")), 0);  // no DYN
  EXPECT_EQ(DeckTowNode("not a deck"), 0);
}

TEST(RosLiveModel, TheTowPointForceSurvivesAPayoutGrowth) {
  solve::StepInputs in;
  std::optional<LiveModel> live = HeldTowedBody(&in);
  ASSERT_TRUE(live);
  in.payout_rate = {400.0};  // in/s: element 10 grows past AMAXL = 336 within 1 s
  for (int k = 1; k <= 50 && live->model().element_count() == 10; ++k) {
    const solve::StepReport rep = live->AdvanceTo(0.02 * k, in);
    ASSERT_FALSE(rep.failed()) << (rep.messages.empty() ? "" : rep.messages.back());
  }
  ASSERT_EQ(live->model().element_count(), 11);
  const Eigen::Vector3d f = live->ForceAtNode(11, std::nullopt, {});
  EXPECT_TRUE(f.allFinite());
  EXPECT_GT(f.norm(), 0.0);
}

TEST(RosLiveModel, RunStaticAgreesWithSolveStatic) {
  LiveOptions o;
  o.deck_text = Deck("towed_body_dynamic.sdn");
  StartupReport r;
  std::optional<LiveModel> live = LiveModel::Create(o, &r);
  ASSERT_TRUE(live);
  // A DEAD from the deck's initial state: the deck's own DEAD (table 8-1: MNR with DMU .001)
  // converges to the same hanging equilibrium within the error bounds.
  deck::Diagnostics diags;
  run::CheckedDeck checked = run::CheckDeck(o.deck_text, &diags);
  const solve::StaticResult dead = solve::SolveStatic(
      checked.builds[0]->model, checked.deck.problems[0].saos[0], {}, checked.builds[0]->state);
  ASSERT_FALSE(dead.summary.failed());
  StaticRequest req;
  req.type = deck::SaoType::kDead;
  req.rerr = 1e-9;
  req.derr = 1e-9;
  const analysis::AnalysisOutput a = live->RunStatic(req, false);
  ASSERT_FALSE(a.summary.failed()) << (a.summary.messages.empty() ? "" : a.summary.messages[0]);
  for (int e = 0; e < live->model().element_count(); ++e) {
    EXPECT_NEAR(a.state.tensions[e], dead.state.tensions[e], 1e-3 * dead.state.tensions[e]) << e;
  }
  // Not adopted: the live state is still the start-up one.
  EXPECT_EQ(live->state().positions, live->startup_state().positions);
  EXPECT_TRUE(ParseSolverChoice("newmark", &o.solver));
  EXPECT_EQ(o.solver, SolverChoice::kNewmark);
  EXPECT_TRUE(ParseSolverChoice("DIM", &o.solver));
  EXPECT_EQ(o.solver, SolverChoice::kDim);
  EXPECT_FALSE(ParseSolverChoice("RK4", &o.solver));
}

std::string HangingServicesDeck() {
  std::string text, why;
  EXPECT_TRUE(run::ReadFile(std::string(SEADYN_SOURCE_DIR) + "/test/ros/decks/hanging_services.sdn",
                            &text, &why))
      << why;
  return text;
}

TEST(RosLiveModel, ModesOfTheLiveStateEqualSolveModes) {
  LiveOptions o;
  o.deck_text = HangingServicesDeck();
  StartupReport r;
  std::optional<LiveModel> live = LiveModel::Create(o, &r);
  ASSERT_TRUE(live) << (r.errors.empty() ? "" : r.errors[0].text);
  EXPECT_EQ(r.messages[3], "MODE skipped at start-up (line 44)");
  EXPECT_EQ(r.messages[4], "CHEK skipped at start-up (line 45)");
  ASSERT_TRUE(live->deck_check());
  EXPECT_EQ(live->deck_check()->checks.size(), 3u);
  // The deck's own MODE SAO about the same state.
  deck::Diagnostics diags;
  run::CheckedDeck checked = run::CheckDeck(o.deck_text, &diags);
  const deck::Sao& mode_sao = checked.deck.problems[0].saos[1];
  ASSERT_EQ(mode_sao.type, deck::SaoType::kMode);
  analysis::ModeContext context;
  context.mode_count = 4;
  const analysis::ModeResult core =
      analysis::SolveModes(live->model(), mode_sao, context, live->state());
  ASSERT_FALSE(core.summary.failed());
  const analysis::AnalysisOutput ours_run = SolveModesRequest(live->model(), live->state(), 4, {});
  ASSERT_FALSE(ours_run.summary.failed());
  const auto& ours = std::get<analysis::ModeDetail>(ours_run.detail);
  ASSERT_EQ(ours.modes.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(ours.modes[k].omega, core.modes[k].omega) << k;
  EXPECT_EQ(ours.free_count, 30);
  EXPECT_EQ(ours.report, analysis::FormatModeReport(live->model(), core));
  // 0 modes: 10. Holding node 11 too (an attachment): fewer free components, stiffer modes.
  EXPECT_EQ(
      std::get<analysis::ModeDetail>(SolveModesRequest(live->model(), live->state(), 0, {}).detail)
          .modes.size(),
      10u);
  const analysis::AnalysisOutput held_run =
      SolveModesRequest(live->model(), live->state(), 4, {1, 11});
  ASSERT_FALSE(held_run.summary.failed());
  const auto& held = std::get<analysis::ModeDetail>(held_run.detail);
  EXPECT_EQ(held.free_count, 27);
  EXPECT_GT(held.modes[0].omega, ours.modes[0].omega);
  EXPECT_EQ(live->held_nodes(), std::vector<int>{});
}

TEST(RosLiveModel, CheckRequestsParseWithTheDeckParser) {
  deck::Sao sao;
  std::vector<std::string> errors;
  ASSERT_TRUE(
      ParseCheckRequests({"ANCH,1,-1,1,,3000,1.5", "LINE,10,5,,600,,2", "DONE"}, &sao, &errors));
  ASSERT_EQ(sao.checks.size(), 2u);
  EXPECT_EQ(sao.type, deck::SaoType::kChek);
  EXPECT_EQ(sao.checks[0].kind, deck::CheckKind::kAnchor);
  EXPECT_TRUE(sao.checks[0].vertical_load);
  EXPECT_EQ(sao.checks[0].component_id, 3000.0);
  EXPECT_EQ(sao.checks[0].safety_factor, 1.5);
  EXPECT_EQ(sao.checks[1].kind, deck::CheckKind::kLine);
  EXPECT_EQ(sao.checks[1].capacity, 600.0);
  EXPECT_FALSE(ParseCheckRequests({}, &sao, &errors));
  EXPECT_EQ(errors, std::vector<std::string>{"no CHEK request given"});
  EXPECT_FALSE(ParseCheckRequests({"DONE"}, &sao, &errors));
  EXPECT_EQ(errors, std::vector<std::string>{"no ANCH, BUOY or LINE request"});
  EXPECT_FALSE(ParseCheckRequests({"LINE,1,0,,,0.75", "LIVE"}, &sao, &errors));
  EXPECT_EQ(errors, std::vector<std::string>{"requests[1]: 'LIVE' is an SAO flag, not a CHEK "
                                             "request (ANCH, BUOY, LINE, CONF, DONE)"});
  EXPECT_FALSE(ParseCheckRequests({"LINE,1,0\nLINE,2"}, &sao, &errors));
  EXPECT_EQ(errors,
            std::vector<std::string>{"requests[0]: one record per request (no line breaks)"});
  EXPECT_FALSE(ParseCheckRequests({"LINE,1,0,,,0.75", "ANCH,X,1,1,,3000"}, &sao, &errors));
  EXPECT_EQ(errors, (std::vector<std::string>{
                        "requests[1]: CHEK subanalysis, ANCH record 1, word 2 (NELD): expected an "
                        "integer, found 'X'",
                        "requests[1]: CHEK subanalysis, ANCH record 1, word 2 (NELD): the node "
                        "number must be given"}));
}

// A failed live step (test/ros/decks/hanging_fail.sdn: two Newton iterations allowed, the step
// forced) keeps the last good state bit for bit and says why in the manual's words.
TEST(RosLiveModel, FailedStepKeepsTheLastGoodState) {
  LiveOptions o;
  std::string why;
  ASSERT_TRUE(run::ReadFile(std::string(SEADYN_SOURCE_DIR) + "/test/ros/decks/hanging_fail.sdn",
                            &o.deck_text, &why))
      << why;
  o.attached_nodes = {1};
  StartupReport r;
  std::optional<LiveModel> live = LiveModel::Create(o, &r);
  ASSERT_TRUE(live);
  solve::StepInputs in;
  solve::StepInputs::Motion mo;
  mo.node = 1;
  mo.position = live->state().position(model::NodeId{1});
  in.moved.push_back(mo);
  for (int k = 1; k <= 5; ++k) ASSERT_FALSE(live->AdvanceTo(0.02 * k, in).failed()) << k;
  const model::State good = live->state();
  in.moved[0].position.x() += 3.0;  // 3 m within one period
  const solve::StepReport rep = live->AdvanceTo(0.12, in);
  ASSERT_TRUE(rep.failed());
  ASSERT_FALSE(rep.messages.empty());
  EXPECT_EQ(rep.messages.back().rfind("DYNAMIC SOLUTION DOES NOT CONVERGE AT TIME 0.11 WITH A TIME "
                                      "INCREMENT OF 0.01 LAST TWO NORMS ",
                                      0),
            0u)
      << rep.messages.back();
  EXPECT_EQ(live->time(), good.time);
  EXPECT_EQ(live->state().positions, good.positions);
  EXPECT_EQ(live->state().velocities, good.velocities);
  EXPECT_EQ(live->state().tensions, good.tensions);
}

}  // namespace
}  // namespace seadyn::rosnode
