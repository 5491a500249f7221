// Tests of the writers: results.json (the results contract: field names, order, values,
// no NaN), the CSV tables and report.txt, on hand-made results.

#include "seadyn/run/results.h"

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "seadyn/run/report.h"

namespace seadyn::run {
namespace {

using Json = nlohmann::ordered_json;

const char* kDeck =
    "WRITER TEST;\n"
    "PROB;3,2,-2\n"
    "MATE;1,,.1,.01,W9,1000,1\n"
    "NODE\n"
    "1,,0,0,0,1,1,1\n"
    "2,,0,-10,0,1,0,1\n"
    "3,,0,-20,0,1,0,1\n"
    "ELEM\n"
    "1,1,2,,1\n"
    "2,2,3,,1\n"
    "DEAD\n"
    "MODE\n"
    "END\n";

std::vector<std::string> Keys(const Json& j) {
  std::vector<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.push_back(it.key());
  return k;
}

/// The deck, built, and a result with a DEAD of two frames and a skipped MODE.
struct Fixture {
  std::unique_ptr<CheckedDeck> checked;
  RunResult result;

  Fixture() {
    deck::Diagnostics diags("t.sdn");
    checked = std::make_unique<CheckedDeck>(CheckDeck(kDeck, &diags));
    EXPECT_FALSE(diags.has_errors()) << diags.FormatAll();
    ProblemResult p;
    p.index = 0;
    p.title = "WRITER TEST";
    p.model = std::make_shared<const model::Model>(checked->builds[0]->model);
    AnalysisResult a;
    a.type = deck::SaoType::kDead;
    a.method = deck::SolutionMethod::kMnr;
    a.pos = {11, 1};
    a.status = solve::SolveStatus::kConverged;
    a.iterations = 4;
    a.residual = 2.5e-7;
    a.start = checked->builds[0]->state;
    Frame f0;
    f0.state = a.start;
    a.frames.push_back(f0);
    Frame f1;
    f1.state = a.start;
    f1.state.time = 1.0;
    f1.state.positions[4] = -10.25;  // node 2 Y
    f1.state.positions[7] = -20.5;   // node 3 Y
    f1.state.tensions << 5.125, 2.5;
    f1.state.active[1] = false;
    f1.reactions.push_back({model::NodeId{1}, Eigen::Vector3d(0.0, 5.3, -0.0)});
    a.frames.push_back(f1);
    a.saved_file = 1;
    a.saved_records = {1};
    p.analyses.push_back(a);
    AnalysisResult mode;
    mode.type = deck::SaoType::kMode;
    mode.pos = {12, 1};
    mode.skipped = true;
    mode.status = solve::SolveStatus::kFailed;
    mode.messages = {"not run", "second message"};
    p.analyses.push_back(mode);
    result.title = "WRITER TEST";
    result.problems.push_back(std::move(p));
  }
};

TEST(ResultsTest, JsonFollowsTheContract) {
  Fixture fx;
  const Json j = Json::parse(ResultsJson(fx.result));
  EXPECT_EQ(Keys(j), (std::vector<std::string>{"title", "problems"}));
  EXPECT_EQ(j["title"], "WRITER TEST");
  ASSERT_EQ(j["problems"].size(), 1U);
  const Json& p = j["problems"][0];
  EXPECT_EQ(Keys(p),
            (std::vector<std::string>{"title", "nodes", "elements", "gravity", "analyses"}));
  EXPECT_EQ(p["nodes"], 3);
  EXPECT_EQ(p["gravity"], Json::parse("[0.0, -1.0, 0.0]"));  // PROB IDIR = -2
  EXPECT_EQ(p["elements"], 2);
  ASSERT_EQ(p["analyses"].size(), 2U);
  const Json& a = p["analyses"][0];
  EXPECT_EQ(Keys(a), (std::vector<std::string>{"type", "method", "status", "messages", "iterations",
                                               "residual", "line", "saved", "frames"}));
  EXPECT_EQ(a["type"], "DEAD");
  EXPECT_EQ(a["method"], "MNR");
  EXPECT_EQ(a["status"], "converged");
  EXPECT_EQ(a["messages"], Json::array());
  EXPECT_EQ(a["iterations"], 4);
  EXPECT_EQ(a["residual"], 2.5e-7);
  EXPECT_EQ(a["line"], 11);
  EXPECT_EQ(a["saved"], Json::parse(R"({"file": 1, "records": [1]})"));
  ASSERT_EQ(a["frames"].size(), 2U);
  const Json& f = a["frames"][1];
  EXPECT_EQ(Keys(f), (std::vector<std::string>{"time", "nodes", "elements", "reactions"}));
  EXPECT_EQ(f["time"], 1.0);
  ASSERT_EQ(f["nodes"].size(), 3U);
  EXPECT_EQ(Keys(f["nodes"][1]), (std::vector<std::string>{"id", "x", "v"}));
  EXPECT_EQ(f["nodes"][1], Json::parse(R"({"id": 2, "x": [0, -10.25, 0], "v": [0, 0, 0]})"));
  ASSERT_EQ(f["elements"].size(), 2U);
  EXPECT_EQ(Keys(f["elements"][0]), (std::vector<std::string>{"id", "n1", "n2", "tension", "length",
                                                              "unstretched", "active"}));
  EXPECT_EQ(f["elements"][0], Json::parse(R"({"id": 1, "n1": 1, "n2": 2, "tension": 5.125,
                                               "length": 10.25, "unstretched": 10.0,
                                               "active": true})"));
  EXPECT_EQ(f["elements"][1]["active"], false);
  EXPECT_EQ(f["elements"][1]["length"], 10.25);
  EXPECT_EQ(f["reactions"], Json::parse(R"([{"id": 1, "f": [0, 5.3, 0]}])"));
  // MODE: no method, skipped flagged.
  const Json& m = p["analyses"][1];
  EXPECT_EQ(Keys(m), (std::vector<std::string>{"type", "status", "messages", "iterations",
                                               "residual", "line", "skipped", "frames"}));
  EXPECT_EQ(m["status"], "failed");
  EXPECT_EQ(m["skipped"], true);
}

TEST(ResultsTest, JsonTextLayout) {
  Fixture fx;
  const std::string text = ResultsJson(fx.result);
  // One line per node, element and reaction; -0 written as 0; messages one per line.
  EXPECT_NE(text.find("\n                {\"id\": 2, \"x\": [0.0, -10.25, 0.0], "
                      "\"v\": [0.0, 0.0, 0.0]},\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("{\"id\": 2, \"n1\": 2, \"n2\": 3, \"tension\": 2.5, \"length\": 10.25, "
                      "\"unstretched\": 10.0, \"active\": false}\n"),
            std::string::npos);
  EXPECT_NE(text.find("{\"id\": 1, \"f\": [0.0, 5.3, 0.0]}"), std::string::npos);
  EXPECT_NE(text.find("\"messages\": [\n            \"not run\",\n            \"second "
                      "message\"\n          ]"),
            std::string::npos);
  EXPECT_EQ(text.substr(0, 44), "{\n  \"title\": \"WRITER TEST\",\n  \"problems\": [\n");
  EXPECT_EQ(text.back(), '\n');
}

TEST(ResultsTest, ProblemLevelAdditions) {
  Fixture fx;
  fx.result.problems[0].restart = true;
  fx.result.problems[0].restart_from = "restart file 01 record 1 (out/restart01.sdr)";
  fx.result.problems[0].messages = {"restarted"};
  fx.result.problems[0].analyses[0].restarted = true;
  const Json j = Json::parse(ResultsJson(fx.result));
  const Json& p = j["problems"][0];
  EXPECT_EQ(Keys(p), (std::vector<std::string>{"title", "nodes", "elements", "gravity", "restart",
                                               "messages", "analyses"}));
  EXPECT_EQ(p["restart"], "restart file 01 record 1 (out/restart01.sdr)");
  EXPECT_EQ(p["analyses"][0]["restarted"], true);
  // A problem without a model (not run) still has its counts, as zero.
  ProblemResult q;
  q.index = 1;
  q.run = false;
  q.failed = true;
  q.messages = {"not run"};
  fx.result.problems.push_back(q);
  const Json k = Json::parse(ResultsJson(fx.result));
  EXPECT_EQ(k["problems"][1]["nodes"], 0);
  EXPECT_EQ(k["problems"][1]["analyses"], Json::array());
}

TEST(ResultsTest, NonFiniteValuesAreNeverWritten) {
  Fixture fx;
  Frame& f = fx.result.problems[0].analyses[0].frames[1];
  f.state.positions[4] = std::numeric_limits<double>::quiet_NaN();
  f.state.tensions[0] = std::numeric_limits<double>::infinity();
  f.reactions[0].force[1] = -std::numeric_limits<double>::infinity();
  fx.result.problems[0].analyses[0].residual = std::numeric_limits<double>::quiet_NaN();
  const std::string text = ResultsJson(fx.result);
  for (const char* bad : {"nan", "NaN", "inf", "Infinity"}) {
    EXPECT_EQ(text.find(bad), std::string::npos) << bad;
  }
  const Json j = Json::parse(text);
  const Json& jf = j["problems"][0]["analyses"][0]["frames"][1];
  EXPECT_TRUE(jf["nodes"][1]["x"][1].is_null());
  EXPECT_TRUE(jf["elements"][0]["tension"].is_null());
  EXPECT_TRUE(jf["elements"][0]["length"].is_null());  // computed from the NaN position
  EXPECT_TRUE(jf["reactions"][0]["f"][1].is_null());
  EXPECT_TRUE(j["problems"][0]["analyses"][0]["residual"].is_null());
  // The CSV leaves such a value empty.
  const std::vector<CsvFile> csv = CsvTables(fx.result);
  ASSERT_EQ(csv.size(), 3U);
  EXPECT_NE(csv[0].text.find("\n2,1,2,0,,0,0,0,0,0,,0\n"), std::string::npos) << csv[0].text;
}

TEST(ResultsTest, InvalidUtf8InATitleIsReplaced) {
  Fixture fx;
  fx.result.title = "BAD \xff TITLE";
  const Json j = Json::parse(ResultsJson(fx.result));
  EXPECT_EQ(j["title"], "BAD \xEF\xBF\xBD TITLE");
}

TEST(ResultsTest, CsvTables) {
  Fixture fx;
  const std::vector<CsvFile> csv = CsvTables(fx.result);
  ASSERT_EQ(csv.size(), 3U);  // the skipped MODE has no frames
  EXPECT_EQ(csv[0].path, "problem1/analysis1_DEAD/nodes.csv");
  EXPECT_EQ(csv[0].text,
            "frame,time,node,x,y,z,vx,vy,vz,dx,dy,dz\n"
            "1,0,1,0,0,0,0,0,0,0,0,0\n"
            "1,0,2,0,-10,0,0,0,0,0,0,0\n"
            "1,0,3,0,-20,0,0,0,0,0,0,0\n"
            "2,1,1,0,0,0,0,0,0,0,0,0\n"
            "2,1,2,0,-10.25,0,0,0,0,0,-0.25,0\n"
            "2,1,3,0,-20.5,0,0,0,0,0,-0.5,0\n");
  EXPECT_EQ(csv[1].path, "problem1/analysis1_DEAD/elements.csv");
  EXPECT_EQ(csv[1].text,
            "frame,time,element,n1,n2,tension,strain,length,unstretched,active\n"
            "1,0,1,1,2,0,0,10,10,1\n"
            "1,0,2,2,3,0,0,10,10,1\n"
            "2,1,1,1,2,5.125,0.025,10.25,10,1\n"
            "2,1,2,2,3,2.5,0.025,10.25,10,0\n");
  EXPECT_EQ(csv[2].path, "problem1/analysis1_DEAD/reactions.csv");
  EXPECT_EQ(csv[2].text, "frame,time,node,fx,fy,fz\n2,1,1,0,5.3,0\n");
}

TEST(ResultsTest, FormatNumberIsShortestRoundTrip) {
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(336.0), "336");
  EXPECT_EQ(FormatNumber(1e-7), "1e-07");
  EXPECT_EQ(FormatNumber(-0.0), "0");
  EXPECT_EQ(FormatNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::quiet_NaN()), "");
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::infinity()), "");
}

TEST(ResultsTest, ReportListsTheEchoTheRecordsAndTheMessages) {
  Fixture fx;
  const std::string r = Report(*fx.checked, fx.result, "t.sdn");
  EXPECT_EQ(r.substr(0, 17), "SEADYN run: t.sdn");
  EXPECT_NE(r.find("==== PROBLEM 1: WRITER TEST\n"), std::string::npos);
  EXPECT_NE(r.find("  PROB             line    2:  NN=3  NE=2  IDIR=-2\n"), std::string::npos);
  EXPECT_NE(r.find(" ---- SUBANALYSIS 1: DEAD (line 11), method MNR: converged, 4 iterations, "
                   "residual 2.5e-07\n"),
            std::string::npos);
  EXPECT_NE(r.find(" OUTPUT RECORD 2 OF 2: LOAD FACTOR 1 (final state)\n"), std::string::npos);
  EXPECT_NE(r.find("        2            0       -10.25            0            0        -0.25"
                   "            0\n"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("        1      1      2        5.125        0.025        10.25           10\n"),
            std::string::npos);
  EXPECT_NE(r.find("        2      2      3          2.5        0.025        10.25           10"
                   "  inactive\n"),
            std::string::npos);
  EXPECT_NE(r.find("        1            0          5.3            0\n"), std::string::npos);
  EXPECT_NE(r.find("   SAVED on restart file 01, record 1\n"), std::string::npos);
  EXPECT_NE(r.find(" ---- SUBANALYSIS 2: MODE (line 12): not run\n\n   MESSAGES\n     not run\n"
                   "     second message\n"),
            std::string::npos);
  EXPECT_EQ(r.substr(r.size() - 25), "\nRUN ENDED WITH FAILURES\n");
}

}  // namespace
}  // namespace seadyn::run
