// Tests of the session with the real solvers of the later SAOs (session.h): DYN frames and
// progress, MODE modes and CHEK checks in results.json and report.txt, and SAVE/REST of a DYN:
// a run stopped at a restart record and continued in a second run reproduces the
// uninterrupted run bit for bit.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "seadyn/run/report.h"
#include "seadyn/run/restart_file.h"
#include "seadyn/run/results.h"
#include "seadyn/run/session.h"

namespace seadyn::run {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

/// A hanging chain of 4 elements (node 1 fixed, −Y gravity, in vacuum, Kelvin damping), pulled
/// sideways at its end by load set 1 ramped by TFUN 1 (as the DYN solver's own tests).
std::string ChainDeck(const std::string& saos) {
  return "CHAIN;\nPROB\n5,4,-2,,,,9.81\n"
         "MATE\n1,,0.02,20,1,W8,0,1e4,1,5\n"
         "TFUN\n1,1,0,0,1,1\n"
         "NODE\n1,,0,0,0,1,1,1\n2,,0,-1,0,0,0,1\n5,1,0,-4,0,0,0,1\n"
         "ELEM\n1,1,2,,1,,,1\n4,4,5,,1,,1\n"
         "DEAD\nSOLU,,0.001,1e-10,1e-10\n" +
         saos + "END\n";
}

const char* const kDyn = "DYN\nLOAD,1,5,0,0,5\nLVAR,1\nTIME,0.01,2\nOUTP,,0.25\nSAVE,-1,0.5\n";

struct Ran {
  CheckedDeck checked;
  RunResult result;
  std::string diagnostics;
  std::string progress;
};

std::unique_ptr<Ran> RunChain(const std::string& text, const std::string& out_dir = "",
                              const std::string& restart_dir = "") {
  auto owner = std::make_unique<Ran>();
  Ran& r = *owner;
  deck::Diagnostics diags("t.sdn");
  r.checked = CheckDeck(text, &diags);
  EXPECT_FALSE(diags.has_errors()) << diags.FormatAll();
  std::ostringstream progress;
  double now = 0.0;
  SessionOptions o;
  o.deck_file = "t.sdn";
  o.deck_text = text;
  o.output_dir = out_dir;
  o.restart_dir = restart_dir;
  o.diags = &diags;
  o.progress = &progress;
  o.progress_style = ProgressStyle::kLines;
  o.clock = [&now] { return now += 0.001; };  // 1 ms per reading
  r.result = RunSession(r.checked, o);
  r.diagnostics = diags.FormatAll();
  r.progress = progress.str();
  return owner;
}

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("seadyn_session_dyn_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectBitwiseEqual(const model::State& a, const model::State& b, const std::string& what) {
  ASSERT_TRUE(SameBits(a.time, b.time)) << what << ": " << a.time << " vs " << b.time;
  ASSERT_EQ(a.positions.size(), b.positions.size()) << what;
  for (Eigen::Index i = 0; i < a.positions.size(); ++i) {
    EXPECT_TRUE(SameBits(a.positions[i], b.positions[i])) << what << " position " << i;
    EXPECT_TRUE(SameBits(a.velocities[i], b.velocities[i])) << what << " velocity " << i;
  }
  ASSERT_EQ(a.tensions.size(), b.tensions.size());
  for (Eigen::Index e = 0; e < a.tensions.size(); ++e) {
    EXPECT_TRUE(SameBits(a.tensions[e], b.tensions[e])) << what << " tension " << e;
  }
}

TEST(SessionDynamicTest, DynFramesProgressAndResults) {
  const auto r = RunChain(ChainDeck(kDyn));
  ASSERT_EQ(r->result.problems.size(), 1U);
  const ProblemResult& p = r->result.problems[0];
  ASSERT_EQ(p.analyses.size(), 2U);
  const AnalysisResult& dyn = p.analyses[1];
  ASSERT_EQ(dyn.status, solve::SolveStatus::kCompleted)
      << (dyn.messages.empty() ? "" : dyn.messages[0]);
  ASSERT_NE(dyn.time_domain(), nullptr);
  EXPECT_EQ(dyn.time_domain()->integrator, "DIM");
  EXPECT_EQ(dyn.time_domain()->steps, 200);
  ASSERT_EQ(dyn.frames.size(), 9U);  // 0, 0.25, ..., 2
  for (std::size_t i = 0; i < dyn.frames.size(); ++i) {
    EXPECT_NEAR(dyn.frames[i].state.time, 0.25 * static_cast<double>(i), 1e-9);
  }
  EXPECT_GT(dyn.frames.back().state.positions[12], 0.01);  // the end moved sideways
  // The DYN starts from the DEAD's final state.
  ExpectBitwiseEqual(dyn.start, p.analyses[0].frames.back().state, "start");
  // Progress: a line at each tenth of 0..2, then the SAO line.
  std::istringstream lines(r->progress);
  std::string line;
  std::vector<std::string> all;
  while (std::getline(lines, line)) all.push_back(line);
  ASSERT_EQ(all.size(), 12U) << r->progress;
  EXPECT_EQ(all[0].rfind("problem 1, subanalysis 1: DEAD MNR (line ", 0), 0U) << all[0];
  EXPECT_EQ(all[1].rfind("DYN (line 17): t = 0.2 of 2 (10.0%), ", 0), 0U) << all[1];
  EXPECT_EQ(all[10].rfind("DYN (line 17): t = 2 of 2 (100.0%), ", 0), 0U) << all[10];
  EXPECT_EQ(all[11].rfind("problem 1, subanalysis 2: DYN DIM (line 17): completed, ", 0), 0U)
      << all[11];
  // results.json: the DYN's frames at t and its integrator.
  const Json j = Json::parse(ResultsJson(r->result));
  const Json& a = j["problems"][0]["analyses"][1];
  EXPECT_EQ(a["type"], "DYN");
  EXPECT_EQ(a["method"], "DIM");
  EXPECT_EQ(a["status"], "completed");
  EXPECT_EQ(a["integrator"], "DIM");
  EXPECT_EQ(a["steps"], 200);
  EXPECT_EQ(a["frames"].size(), 9U);
  EXPECT_NEAR(a["frames"][4]["time"].get<double>(), 1.0, 1e-9);
  const std::string report = Report(r->checked, r->result, "t.sdn");
  EXPECT_NE(report.find("integrator DIM: 200 time steps, step from 0.01 to 0.01"),
            std::string::npos);
  EXPECT_NE(report.find(" OUTPUT RECORD 5 OF 9: TIME 1\n"), std::string::npos);
}

TEST(SessionDynamicTest, DynStoppedAndContinuedReproducesTheUninterruptedRunBitForBit) {
  const fs::path first = TempDir("first");
  const fs::path second = TempDir("second");
  const auto whole = RunChain(ChainDeck(kDyn), first.string());
  const AnalysisResult& dyn = whole->result.problems.at(0).analyses.at(1);
  ASSERT_FALSE(dyn.failed());
  // Restart points at 0.5, 1, 1.5, 2: records 1-4 of file 03.
  EXPECT_EQ(dyn.saved_file, 3);
  EXPECT_EQ(dyn.saved_records, (std::vector<int>{1, 2, 3, 4}));
  ASSERT_TRUE(fs::exists(first / "restart03.sdr"));
  std::string why;
  const auto file = ReadRestartFile((first / "restart03.sdr").string(), &why);
  ASSERT_TRUE(file) << why;
  ASSERT_EQ(file->records.size(), 4U);
  EXPECT_EQ(file->records[1].type, deck::SaoType::kDyn);
  EXPECT_NEAR(file->records[1].state.time, 1.0, 1e-9);
  EXPECT_EQ(file->records[1].state.accelerations.size(), 15);
  EXPECT_GT(file->records[1].state.step_control.steps, 0);
  EXPECT_FALSE(file->records[1].growth);

  // A second run continues record 2 (t = 1) to the saved TMAX.
  const auto cont = RunChain("CONTINUED;\nREST;DYN,3,2\nEND\n", second.string(), first.string());
  const ProblemResult& p = cont->result.problems.at(0);
  ASSERT_FALSE(cont->result.failed()) << (p.messages.empty() ? "" : p.messages.back());
  ASSERT_EQ(p.analyses.size(), 1U);
  const AnalysisResult& c = p.analyses[0];
  EXPECT_TRUE(c.restarted);
  EXPECT_EQ(c.type, deck::SaoType::kDyn);
  ASSERT_EQ(c.status, solve::SolveStatus::kCompleted) << (c.messages.empty() ? "" : c.messages[0]);
  // Frames 1, 1.25, ..., 2 equal the uninterrupted run's frames 5..9, bit for bit. (The
  // start frame's tensions are recomputed by the continued DYN without the Kelvin damping
  // term; its positions and velocities are the saved ones: see the report.)
  ASSERT_EQ(c.frames.size(), 5U);
  const model::State& s0 = c.frames[0].state;
  const model::State& w0 = dyn.frames[4].state;
  ASSERT_TRUE(SameBits(s0.time, w0.time));
  for (Eigen::Index i = 0; i < s0.positions.size(); ++i) {
    EXPECT_TRUE(SameBits(s0.positions[i], w0.positions[i])) << "start position " << i;
    EXPECT_TRUE(SameBits(s0.velocities[i], w0.velocities[i])) << "start velocity " << i;
  }
  for (std::size_t k = 1; k < c.frames.size(); ++k) {
    ExpectBitwiseEqual(c.frames[k].state, dyn.frames[4 + k].state,
                       "frame at t = " + std::to_string(c.frames[k].state.time));
  }
  ExpectBitwiseEqual(c.frames.back().state, dyn.frames.back().state, "final state");
  // It saved its own restart points (the saved SAO's SAVE,-1,0.5) in the second directory.
  EXPECT_TRUE(fs::exists(second / "restart03.sdr"));
  fs::remove_all(first);
  fs::remove_all(second);
}

TEST(SessionDynamicTest, RestWordsOverrideTheContinuedDyn) {
  const fs::path first = TempDir("override_first");
  const fs::path second = TempDir("override_second");
  RunChain(ChainDeck(kDyn), first.string());
  // NIPR 0, IBG 0, DTT 0, TMAX 1.5, GAMNEW 0, BETNEW 0, ALPNEW 0, DTOUT 0.1, DTRSRT 0.
  const auto cont =
      RunChain("CONTINUED;\nREST;DYN,3,2,,,,,,1.5,,,,0.1\nEND\n", second.string(), first.string());
  const ProblemResult& p = cont->result.problems.at(0);
  ASSERT_EQ(p.analyses.size(), 1U);
  const AnalysisResult& c = p.analyses[0];
  ASSERT_EQ(c.status, solve::SolveStatus::kCompleted) << (c.messages.empty() ? "" : c.messages[0]);
  ASSERT_EQ(c.frames.size(), 6U);  // 1, 1.1, ..., 1.5 (steps of 0.01)
  EXPECT_NEAR(c.frames[1].state.time, 1.1, 1e-9);
  EXPECT_NEAR(c.frames.back().state.time, 1.5, 1e-9);
  fs::remove_all(first);
  fs::remove_all(second);
}

TEST(SessionDynamicTest, TsssFramesAtTimesAndRestart) {
  const fs::path first = TempDir("tsss_first");
  const fs::path second = TempDir("tsss_second");
  const auto r =
      RunChain(ChainDeck("TSSS\nLOAD,1,5,0,0,5\nLVAR,1\nTIME,0.25,1\nSAVE,-1\n"), first.string());
  const ProblemResult& p = r->result.problems.at(0);
  ASSERT_EQ(p.analyses.size(), 2U);
  const AnalysisResult& t = p.analyses[1];
  EXPECT_EQ(t.type, deck::SaoType::kTsss);
  ASSERT_EQ(t.status, solve::SolveStatus::kCompleted) << (t.messages.empty() ? "" : t.messages[0]);
  ASSERT_GE(t.frames.size(), 2U);
  EXPECT_EQ(t.frames.front().state.time, 0.0);
  EXPECT_NEAR(t.frames.back().state.time, 1.0, 1e-12);
  EXPECT_GT(t.frames.back().state.positions[12], 0.01);  // the load pulled the end sideways
  EXPECT_EQ(t.saved_file, 2);                            // TSSS saves on file 02 (7.1.12 note 1)
  // Its progress: the start and the end are reported (SolveTsss has no callback).
  EXPECT_NE(r->progress.find("TSSS (line 17): t = 1 of 1 (100.0%), "), std::string::npos)
      << r->progress;
  // REST TYPE LIVE of the TSSS's last record continues it: at TMAX already, so it ends there.
  const auto cont = RunChain("CONTINUED;\nREST;LIVE,2\nEND\n", second.string(), first.string());
  const ProblemResult& q = cont->result.problems.at(0);
  ASSERT_EQ(q.analyses.size(), 1U) << (q.messages.empty() ? "" : q.messages.back());
  EXPECT_EQ(q.analyses[0].type, deck::SaoType::kTsss);
  EXPECT_TRUE(q.analyses[0].restarted);
  fs::remove_all(first);
  fs::remove_all(second);
}

TEST(SessionDynamicTest, ModeAndChekResults) {
  const auto r = RunChain(ChainDeck("MODE\nCHEK\n    LINE,1,0,,500\n    DONE\n"));
  const ProblemResult& p = r->result.problems.at(0);
  ASSERT_EQ(p.analyses.size(), 3U);
  const AnalysisResult& mode = p.analyses[1];
  ASSERT_FALSE(mode.failed()) << (mode.messages.empty() ? "" : mode.messages[0]);
  ASSERT_NE(mode.mode(), nullptr);
  ASSERT_FALSE(mode.mode()->modes.empty());
  EXPECT_TRUE(mode.frames.empty());
  EXPECT_FALSE(mode.mode()->report.empty());
  const AnalysisResult& chek = p.analyses[2];
  ASSERT_FALSE(chek.failed()) << (chek.messages.empty() ? "" : chek.messages[0]);
  ASSERT_NE(chek.check(), nullptr);
  const std::vector<analysis::ComponentCheck>& checks = chek.check()->checks;
  ASSERT_EQ(checks.size(), 1U);
  EXPECT_FALSE(checks[0].skipped) << checks[0].message;
  const Json j = Json::parse(ResultsJson(r->result));
  const Json& m = j["problems"][0]["analyses"][1];
  EXPECT_EQ(m["type"], "MODE");
  EXPECT_EQ(m.count("method"), 0U);
  ASSERT_EQ(m["modes"].size(), mode.mode()->modes.size());
  EXPECT_EQ(m["modes"][0]["omega"].get<double>(), mode.mode()->modes[0].omega);
  EXPECT_EQ(m["modes"][0]["period"].get<double>(), mode.mode()->modes[0].period);
  ASSERT_EQ(m["modes"][0]["shape"].size(), 5U);                          // one [x, y, z] per node
  EXPECT_EQ(m["modes"][0]["shape"][0], Json::parse("[0.0, 0.0, 0.0]"));  // node 1 fixed
  const Json& c = j["problems"][0]["analyses"][2];
  EXPECT_EQ(c["type"], "CHEK");
  ASSERT_EQ(c["checks"].size(), 1U);
  EXPECT_EQ(c["checks"][0]["kind"], "LINE");
  EXPECT_EQ(c["checks"][0]["id"], 1);
  EXPECT_EQ(c["checks"][0]["demand"].get<double>(), checks[0].demand);
  EXPECT_EQ(c["checks"][0]["adequate"], checks[0].adequate);
  // The demand of a LINE request is the element's tension in the state MODE left (DEAD's).
  EXPECT_EQ(checks[0].demand, p.analyses[0].frames.back().state.tensions[0]);
  const std::string report = Report(r->checked, r->result, "t.sdn");
  EXPECT_NE(report.find("COMPONENT ADEQUACY CHECK"), std::string::npos);
}

}  // namespace
}  // namespace seadyn::run
