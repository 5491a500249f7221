#include "seadyn/ros/services.h"

#include <gtest/gtest.h>

#include <limits>

#include "seadyn/run/check.h"

namespace seadyn::rosnode {
namespace {

std::string HangingDeck() {
  std::string text, why;
  EXPECT_TRUE(
      run::ReadFile(std::string(SEADYN_SOURCE_DIR) + "/test/ros/decks/hanging.sdn", &text, &why))
      << why;
  return text;
}

TEST(RosServices, JoinAndAppend) {
  EXPECT_EQ(Join({}), "");
  EXPECT_EQ(Join({"a"}), "a");
  EXPECT_EQ(Join({"a", "b", "c"}), "a; b; c");
  std::string m;
  AppendMessage(&m, "x");
  AppendMessage(&m, "y");
  EXPECT_EQ(m, "x; y");
}

TEST(RosServices, RunStaticRequests) {
  seadyn::RunStatic::Request req;
  StaticRequest r;
  seadyn::RunStatic::Response res;
  EXPECT_TRUE(ParseRunStatic(req, &r, &res));
  EXPECT_EQ(r.type, deck::SaoType::kLive);
  EXPECT_FALSE(r.method);

  req.analysis = "DEAD";
  req.method = "VRS";
  req.steps = 3;
  r = StaticRequest();
  EXPECT_TRUE(ParseRunStatic(req, &r, &res));
  EXPECT_EQ(r.type, deck::SaoType::kDead);
  EXPECT_EQ(r.method, deck::SolutionMethod::kVrs);
  EXPECT_EQ(r.steps, 3);

  req.analysis = "MODE";
  EXPECT_FALSE(ParseRunStatic(req, &r, &res));
  EXPECT_FALSE(res.success);
  EXPECT_EQ(res.status, "failed");
  EXPECT_EQ(res.message, "analysis must be DEAD or LIVE, got 'MODE'");

  req.analysis = "LIVE";
  req.method = "NEWTON";
  EXPECT_FALSE(ParseRunStatic(req, &r, &res));
  EXPECT_EQ(res.message, "method must be MNR, RFB, SLI, VRR or VRS, got 'NEWTON'");

  req.method = "";
  req.load_nodes = {11};
  EXPECT_FALSE(ParseRunStatic(req, &r, &res));
  EXPECT_EQ(res.message, "load_nodes and load_forces must have the same length");
}

TEST(RosServices, RunStaticLoadsInDeckUnits) {
  seadyn::RunStatic::Request req;
  req.load_nodes = {11};
  req.load_forces.resize(1);
  req.load_forces[0].z = -444.8222;
  StaticRequest r;
  seadyn::RunStatic::Response res;
  Units pounds;
  pounds.force = 4.448222;
  ASSERT_TRUE(AddRunStaticLoads(req, FrameMap(pounds, Eigen::Matrix3d::Identity()), &r, &res));
  ASSERT_EQ(r.loads.size(), 1u);
  EXPECT_EQ(r.loads[0].first, 11);
  EXPECT_NEAR(r.loads[0].second.z(), -100.0, 1e-9);

  req.load_forces[0].x = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(AddRunStaticLoads(req, FrameMap(), &r, &res));
  EXPECT_EQ(res.message, "load_forces has a non-finite value");
}

TEST(RosServices, RunStaticSolvesOnASnapshot) {
  NodeOptions options;
  StartupReport report;
  std::optional<LiveModel> live = StartLiveModel(options, HangingDeck(), "hanging.sdn", &report);
  ASSERT_TRUE(live);
  ModelSnapshot snapshot;
  StaticRequest r;
  snapshot.model = live->model();
  snapshot.state = live->StaticStart(r);
  seadyn::RunStatic::Response res;
  const analysis::AnalysisOutput result = SolveRunStatic(snapshot, r, &res);
  EXPECT_TRUE(res.success) << res.message;
  EXPECT_EQ(res.status, std::string(solve::ToString(result.summary.status)));
  ASSERT_EQ(res.node_ids.size(), 11u);
  ASSERT_EQ(res.positions.size(), 11u);
  ASSERT_EQ(res.tensions.size(), 10u);
  EXPECT_EQ(res.node_ids.back(), 11);
  EXPECT_EQ(res.positions[10].z, result.state.position(model::NodeId{11}).z());
  for (double t : res.tensions) EXPECT_GT(t, 0.0);  // hanging: every element taut
}

TEST(RosServices, AttachmentNodeMustBeInTheDeck) {
  NodeOptions options;
  AttachmentSpec a;
  a.node = 12;
  options.attachments.push_back(a);
  StartupReport report;
  EXPECT_FALSE(StartLiveModel(options, HangingDeck(), "hanging.sdn", &report));
  ASSERT_EQ(report.errors.size(), 1u);
  EXPECT_EQ(report.errors[0].text, "~attachments: node 12 is not in the deck (11 nodes)");
}

TEST(RosServices, LoadDeckErrors) {
  seadyn::LoadDeck::Request req;
  req.path = "/nonexistent/deck.sdn";
  std::string text, name;
  seadyn::LoadDeck::Response res;
  EXPECT_FALSE(ReadLoadDeck(req, &text, &name, &res));
  EXPECT_EQ(name, "/nonexistent/deck.sdn");
  ASSERT_EQ(res.errors.size(), 1u);
  EXPECT_EQ(res.errors[0], "/nonexistent/deck.sdn: error: " + res.message);

  req.path = "";
  req.text = "TITLE\n";
  res = seadyn::LoadDeck::Response();
  EXPECT_TRUE(ReadLoadDeck(req, &text, &name, &res));
  EXPECT_EQ(text, "TITLE\n");
  EXPECT_EQ(name, "<load_deck text>");

  StartupReport report;
  report.errors.push_back({"d.sdn:3:4: error: x", 3, 4});
  FailLoadDeck(report, &res);
  EXPECT_FALSE(res.success);
  EXPECT_EQ(res.message, "d.sdn:3:4: error: x (the old model keeps running)");
  EXPECT_EQ(res.lines, std::vector<int>{3});
  EXPECT_EQ(res.columns, std::vector<int>{4});
  res = seadyn::LoadDeck::Response();
  FailLoadDeck(StartupReport(), &res);
  EXPECT_EQ(res.message, "the deck could not be started (the old model keeps running)");
}

TEST(RosServices, RunModeRequestChecks) {
  seadyn::RunMode::Request req;
  seadyn::RunMode::Response res;
  EXPECT_TRUE(CheckRunMode(req, &res));
  req.modes = -1;
  EXPECT_FALSE(CheckRunMode(req, &res));
  EXPECT_EQ(res.message, "modes must be >= 0 (0 = 10), got -1");
  req.modes = 3;
  req.amplitude = -1.0;
  EXPECT_FALSE(CheckRunMode(req, &res));
  EXPECT_EQ(res.message,
            "amplitude must be a finite number >= 0 (m; 0 = 10 % of the cable's extent)");
}

TEST(RosServices, RunCheckRequestErrorsAreJoined) {
  seadyn::RunCheck::Request req;
  deck::Sao sao;
  seadyn::RunCheck::Response res;
  EXPECT_TRUE(ParseRunCheck(req, &sao, &res));  // none: the deck's CHEK
  req.requests = {"ANCH,X"};
  EXPECT_FALSE(ParseRunCheck(req, &sao, &res));
  EXPECT_FALSE(res.success);
  EXPECT_EQ(res.message.rfind("requests[0]: ", 0), 0u) << res.message;
}

}  // namespace
}  // namespace seadyn::rosnode
