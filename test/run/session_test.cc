// Tests of the session (session.h): the SAO sequence, what flows between SAOs, the failure
// rules of section 10.0, the "not supported yet" failures (FREQ), SAVE and REST (table 8-6's
// structure, the label check, the inconsistent-type check, files across runs). The static
// solver is a stub here (deterministic, recording its calls); the real one is exercised by
// the CLI tests.

#include "seadyn/run/session.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "seadyn/run/check.h"
#include "seadyn/run/echo.h"
#include "seadyn/run/restart_file.h"

namespace seadyn::run {
namespace {

namespace fs = std::filesystem;
using deck::SaoType;

/// What the stub saw at one call.
struct Call {
  SaoType type;
  model::State start;
  model::Subanalysis sao;          ///< the resolved SAO
  double start_load_factor = 0.0;  ///< StaticContext::start_load_factor
};

/// A stub static solver: the end state moves every free component by +0.5 (so flows between
/// SAOs are visible), sets each tension to 10 × (call number), and gives NIPR intermediate
/// frames: start, (0.5 when OUTP NIPR is given), end. `fail_on` = the 1-based call that fails.
struct Stub {
  std::vector<Call> calls;
  int fail_on = 0;
  bool nan_on_end = false;

  StaticSolver Solver() {
    return [this](const model::Model& m, const model::Subanalysis& sao,
                  const solve::StaticContext& context, model::State s) {
      calls.push_back({sao.type, s, sao, context.start_load_factor});
      solve::StaticResult r;
      solve::Frame f0;
      f0.load_factor = 0.0;
      f0.state = s;
      r.frames.push_back(f0);
      model::State end = s;
      for (Eigen::Index c = 0; c < end.positions.size(); ++c) {
        if (end.fixity[static_cast<std::size_t>(c)] == model::Constraint::kFree) {
          end.positions[c] += 0.5;
        }
      }
      end.tensions.setConstant(10.0 * static_cast<double>(calls.size()));
      if (sao.output.print_steps > 0) {
        solve::Frame mid;
        mid.load_factor = 0.5;
        mid.state = end;
        mid.state.time = 0.5;
        r.frames.push_back(mid);
      }
      end.time = 1.0;
      if (nan_on_end) end.positions[4] = std::numeric_limits<double>::quiet_NaN();
      solve::Frame f1;
      f1.load_factor = 1.0;
      f1.state = end;
      f1.reactions.push_back({model::NodeId{1}, Eigen::Vector3d(0, 1.5, 0)});
      r.frames.push_back(f1);
      r.state = end;
      r.summary.iterations = 3;
      r.summary.residual = 1e-7;
      if (static_cast<int>(calls.size()) == fail_on) {
        r.summary.status = solve::SolveStatus::kFailed;
        r.summary.messages.push_back("DIVERGENCE ON STEP 1 AT 1");
        r.state = s;
      } else {
        r.summary.status = solve::SolveStatus::kConverged;
      }
      (void)m;
      return r;
    };
  }
};

const char* kModel =
    "PROB;3,2,-2\n"
    "MATE;1,,.1,.01,W9,1000,1\n"
    "NODE\n"
    "1,,0,0,0,1,1,1\n"
    "2,,0,-10,0,1,0,1\n"
    "3,,0,-20,0,1,0,1\n"
    "ELEM\n"
    "1,1,2,,1\n"
    "2,2,3,,1\n";

struct Ran {
  CheckedDeck checked;
  RunResult result;
  std::string diagnostics;
};

/// Reads and runs `text`. (A unique_ptr: a Ran is never move-assigned; see the report about
/// Deck's move assignment.)
std::unique_ptr<Ran> RunDeck(const std::string& text, Stub* stub, const std::string& out_dir = "",
                             const std::string& restart_dir = "") {
  auto owner = std::make_unique<Ran>();
  Ran& r = *owner;
  deck::Diagnostics diags("t.sdn");
  r.checked = CheckDeck(text, &diags);
  EXPECT_FALSE(diags.has_errors()) << diags.FormatAll();
  SessionOptions o;
  o.deck_file = "t.sdn";
  o.deck_text = text;
  o.output_dir = out_dir;
  o.restart_dir = restart_dir;
  o.solve_static = stub->Solver();
  o.diags = &diags;
  r.result = RunSession(r.checked, o);
  r.diagnostics = diags.FormatAll();
  return owner;
}

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("seadyn_session_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(SessionTest, StateFlowsFromOneSaoToTheNext) {
  Stub stub;
  const auto r = RunDeck(
      std::string("FLOW TEST;\n") + kModel + "DEAD\nFIX,1,22\nLIVE\nOUTP,1\nLOAD,1,,-1,,3\nEND\n",
      &stub);
  ASSERT_EQ(stub.calls.size(), 2U);
  EXPECT_EQ(stub.calls[0].type, SaoType::kDead);
  EXPECT_EQ(stub.calls[1].type, SaoType::kLive);
  // Node 3 Y (component 7) is free in both: +0.5 per SAO.
  EXPECT_DOUBLE_EQ(stub.calls[0].start.positions[7], -20.0);
  EXPECT_DOUBLE_EQ(stub.calls[1].start.positions[7], -19.5);
  EXPECT_DOUBLE_EQ(stub.calls[1].start.tensions[0], 10.0);
  ASSERT_EQ(stub.calls[1].sao.loads.size(), 1U);  // LOAD,1,,-1,,3: its one nonzero component
  EXPECT_EQ(stub.calls[1].sao.loads[0].component, 7);

  ASSERT_EQ(r->result.problems.size(), 1U);
  const ProblemResult& p = r->result.problems[0];
  EXPECT_EQ(p.title, "FLOW TEST");
  EXPECT_EQ(r->result.title, "FLOW TEST");
  ASSERT_EQ(p.analyses.size(), 2U);
  EXPECT_FALSE(r->result.failed());
  const AnalysisResult& live = p.analyses[1];
  EXPECT_EQ(live.status, solve::SolveStatus::kConverged);
  EXPECT_EQ(live.method, deck::SolutionMethod::kMnr);
  EXPECT_EQ(live.iterations, 3);
  EXPECT_EQ(live.pos.line, 13);
  ASSERT_EQ(live.frames.size(), 3U);  // start, NIPR frame, end
  EXPECT_DOUBLE_EQ(live.frames[1].state.time, 0.5);
  EXPECT_DOUBLE_EQ(live.frames[2].state.time, 1.0);
  EXPECT_DOUBLE_EQ(live.start.positions[7], -19.5);
  EXPECT_DOUBLE_EQ(live.frames[2].state.positions[7], -19.0);
  ASSERT_EQ(live.frames[2].reactions.size(), 1U);
  EXPECT_DOUBLE_EQ(live.frames[2].reactions[0].force[1], 1.5);
}

TEST(SessionTest, UnsupportedSubanalysisFailsAndTheRestOfTheProblemIsSkipped) {
  Stub stub;
  const auto r = RunDeck(
      std::string("UNSUPPORTED;\n") + kModel + "DEAD\nFREQ\nSPEC,1,1,.1,.1,2\nLIVE\nMODE\nEND\n",
      &stub);
  ASSERT_EQ(stub.calls.size(), 1U);
  const ProblemResult& p = r->result.problems[0];
  ASSERT_EQ(p.analyses.size(), 4U);
  EXPECT_EQ(p.analyses[0].status, solve::SolveStatus::kConverged);
  const AnalysisResult& freq = p.analyses[1];
  EXPECT_EQ(freq.type, SaoType::kFreq);
  EXPECT_TRUE(freq.failed());
  EXPECT_FALSE(freq.skipped);
  EXPECT_EQ(freq.messages, std::vector<std::string>{
                               "FREQ subanalysis (line 12): not supported yet: this version runs "
                               "DEAD, LIVE, TSSS, DYN, MODE and CHEK"});
  EXPECT_TRUE(freq.frames.empty());
  for (int k = 2; k < 4; ++k) {
    EXPECT_TRUE(p.analyses[k].skipped);
    EXPECT_TRUE(p.analyses[k].failed());
    EXPECT_EQ(p.analyses[k].messages,
              std::vector<std::string>{
                  "not run: subanalysis 2 (FREQ, line 12) of this problem failed (section 10.0, "
                  "code N: the rest of the problem is skipped; the run goes on with the next "
                  "problem)"});
  }
  EXPECT_FALSE(p.analyses[3].method.has_value());  // MODE has no solution method
  EXPECT_TRUE(r->result.failed());
  EXPECT_FALSE(r->result.fatal);
}

TEST(SessionTest, FreqIsNotSupportedYet) {
  Stub stub;
  const auto r = RunDeck(std::string("LATER;\n") + kModel + "FREQ\nSPEC,1,1,.1,.1,2\nEND\n", &stub);
  EXPECT_TRUE(stub.calls.empty());
  const AnalysisResult& a = r->result.problems[0].analyses.at(0);
  ASSERT_EQ(a.messages.size(), 1U);
  EXPECT_EQ(a.messages[0],
            "FREQ subanalysis (line 11): not supported yet: this version runs "
            "DEAD, LIVE, TSSS, DYN, MODE and CHEK");
}

TEST(SessionTest, FailedSolveSkipsTheProblemButTheNextProblemRuns) {
  Stub stub;
  stub.fail_on = 1;
  const auto r = RunDeck(std::string("FIRST;\n") + kModel + "DEAD\nSAVE,-1\nLIVE\nNEW\n'SECOND'\n" +
                             kModel + "DEAD\nEND\n",
                         &stub);
  ASSERT_EQ(stub.calls.size(), 2U);
  ASSERT_EQ(r->result.problems.size(), 2U);
  const ProblemResult& p1 = r->result.problems[0];
  EXPECT_TRUE(p1.failed);
  EXPECT_EQ(p1.analyses[0].messages,
            (std::vector<std::string>{"DIVERGENCE ON STEP 1 AT 1",
                                      "SAVE record (line 12): nothing saved: the subanalysis "
                                      "failed"}));
  EXPECT_EQ(p1.analyses[0].saved_file, 0);
  EXPECT_TRUE(p1.analyses[1].skipped);
  const ProblemResult& p2 = r->result.problems[1];
  EXPECT_EQ(p2.title, "SECOND");
  EXPECT_FALSE(p2.failed);
  EXPECT_EQ(p2.analyses.at(0).status, solve::SolveStatus::kConverged);
  // The second problem starts from its own model's initial state.
  EXPECT_DOUBLE_EQ(stub.calls[1].start.positions[7], -20.0);
  EXPECT_TRUE(r->result.failed());
}

TEST(SessionTest, SurfaceLoadsInTsssAndStrummingAreNotSupportedYet) {
  Stub stub;
  const auto r = RunDeck(std::string("LATER RECORDS;\n") + kModel +
                             "TSSS\nTIME,1,2\nSURF,2,45\nWIND,10,90\nSTEP,1\n"
                             "NEW\n'STRUM'\n" +
                             kModel +
                             "STRU;2,1,2\n"
                             "DEAD\nLIVE\nSOLU,,,,,,,,,0\nLIVE\nEND\n",
                         &stub);
  const AnalysisResult& live = r->result.problems[0].analyses.at(0);
  EXPECT_EQ(live.messages,
            (std::vector<std::string>{
                "SURF record (line 13): surface currents in TSSS are not supported yet (LIVE runs "
                "them)",
                "WIND record (line 14): surface winds in TSSS are not supported yet (LIVE runs "
                "them)"}));
  // DEAD has no flow to amplify; a LIVE with CEPS = 0 runs; the default CEPS does not.
  const ProblemResult& p2 = r->result.problems[1];
  ASSERT_EQ(p2.analyses.size(), 3U);
  EXPECT_EQ(p2.analyses[0].status, solve::SolveStatus::kConverged);
  EXPECT_EQ(p2.analyses[1].status, solve::SolveStatus::kConverged);
  EXPECT_EQ(
      p2.analyses[2].messages,
      std::vector<std::string>{
          "STRU record 1 (line 27): strumming (drag amplification) is not supported yet: this "
          "LIVE has CEPS (SOLU word 10) = 0.0001 (the default); give CEPS = 0 to run it "
          "without"});
  EXPECT_EQ(stub.calls.size(), 2U);
}

TEST(SessionTest, AShipsDeckRunsItsStatics) {
  Stub stub;
  const auto r = RunDeck(
      "SHIP;\nPROB;5,1,-2\nFLUI;0,1\nMATE;1,,.1,.5,W9,1.E4,1\nNODE\n1,,0,-100,0,1,1,1\n"
      "2,,100,-50\n3,,300,0\n4,,0,0,0\n5,,298,-4,0,3,3,3\nELEM;1,1,2,,1\n"
      "SHIP;3,0,W4,.002,W7,500,,,480,60,20,12000,W24,0\nDEAD\nEND\n",
      &stub);
  EXPECT_EQ(stub.calls.size(), 1U);
  EXPECT_TRUE(r->result.problems[0].analyses.at(0).messages.empty());
}

TEST(SessionTest, NonFiniteResultFailsTheSubanalysis) {
  Stub stub;
  stub.nan_on_end = true;
  const auto r = RunDeck(std::string("NAN;\n") + kModel + "DEAD\nLIVE\nEND\n", &stub);
  const AnalysisResult& dead = r->result.problems[0].analyses.at(0);
  EXPECT_TRUE(dead.failed());
  EXPECT_EQ(dead.messages,
            std::vector<std::string>{
                "NON-FINITE RESULT: node 2 position Y is nan in output record 2 (load factor 1); "
                "that record and the later ones are not written"});
  EXPECT_EQ(dead.frames.size(), 1U);
  EXPECT_TRUE(r->result.problems[0].analyses.at(1).skipped);
}

TEST(SessionTest, FailOnNonFiniteNamesTheFirstBadValue) {
  AnalysisResult a;
  a.type = SaoType::kLive;
  a.status = solve::SolveStatus::kConverged;
  Frame f;
  f.state.time = 0.0;
  f.state.positions = Eigen::VectorXd::Zero(6);
  f.state.velocities = Eigen::VectorXd::Zero(6);
  f.state.tensions = Eigen::VectorXd::Zero(1);
  f.state.unstretched_lengths = Eigen::VectorXd::Ones(1);
  a.frames.push_back(f);
  EXPECT_FALSE(FailOnNonFinite(&a));
  EXPECT_EQ(a.status, solve::SolveStatus::kConverged);
  f.state.time = 0.25;
  f.state.tensions[0] = std::numeric_limits<double>::infinity();
  a.frames.push_back(f);
  f.reactions.push_back({model::NodeId{2}, Eigen::Vector3d(0, 0, std::nan(""))});
  a.frames.push_back(f);
  EXPECT_TRUE(FailOnNonFinite(&a));
  EXPECT_EQ(a.status, solve::SolveStatus::kFailed);
  EXPECT_EQ(a.frames.size(), 1U);
  EXPECT_EQ(a.messages, std::vector<std::string>{
                            "NON-FINITE RESULT: element 1 tension is inf in output record 2 "
                            "(load factor 0.25); that record and the later ones are not written"});
}

// Table 8-6's structure: problem 1 saves its DEAD (SAVE,-1); problem 2 is REST;NEW,1 and
// starts its LIVE from that state.
const std::string kTable86 = std::string("BUOY RELAXATION -- INITIAL POSITION GIVEN;\n") + kModel +
                             "DEAD\nSOLU,,.01\nSAVE,-1\n"
                             "LIVE\nSOLU,VRR\nMOVE,3,1,1,4\n"
                             "DYN\nTIME,,10\nOUTP,,1\n"
                             "NEW\n'BUOY RELAXATION -- FORCES SPECIFIED'\n"
                             "REST;NEW,1\n"
                             "LIVE\nSOLU,VRR\nLOAD,1,.115,-.0265,,3\n"
                             "DYN\nTIME,,10\nOUTP,,1\nEND\n";

TEST(SessionTest, RestartNewInTheSameRun) {
  Stub stub;
  const fs::path dir = TempDir("table86");
  const auto r = RunDeck(kTable86, &stub, dir.string());
  ASSERT_EQ(r->result.problems.size(), 2U);
  const ProblemResult& p1 = r->result.problems[0];
  ASSERT_EQ(p1.analyses.size(), 3U);
  EXPECT_EQ(p1.analyses[0].saved_file, 1);
  EXPECT_EQ(p1.analyses[0].saved_records, std::vector<int>{1});
  EXPECT_EQ(p1.analyses[2].type, SaoType::kDyn);  // the real DYN, from the stub's LIVE state
  EXPECT_TRUE(fs::exists(dir / "restart01.sdr"));

  const ProblemResult& p2 = r->result.problems[1];
  EXPECT_TRUE(p2.restart);
  EXPECT_EQ(p2.title, "BUOY RELAXATION -- FORCES SPECIFIED");
  ASSERT_TRUE(p2.model);
  EXPECT_EQ(p2.model->node_count(), 3);
  EXPECT_EQ(p2.restart_from,
            "restart file 01 record 1 (written by problem 1 of this run), saved by a DEAD "
            "subanalysis at load factor 1");
  ASSERT_EQ(p2.analyses.size(), 2U);
  EXPECT_EQ(p2.analyses[0].type, SaoType::kLive);
  EXPECT_FALSE(p2.analyses[0].restarted);
  EXPECT_EQ(p2.analyses[0].status, solve::SolveStatus::kConverged);
  EXPECT_EQ(p2.analyses[1].type, SaoType::kDyn);
  // Calls: DEAD, LIVE (problem 1), LIVE (problem 2) from the DEAD's end state, not from the
  // LIVE's.
  ASSERT_EQ(stub.calls.size(), 3U);
  EXPECT_DOUBLE_EQ(stub.calls[2].start.positions[7], -19.5);
  EXPECT_DOUBLE_EQ(stub.calls[2].start.tensions[0], 10.0);
  EXPECT_DOUBLE_EQ(stub.calls[2].start.time, 1.0);

  // The file holds the label, this deck and the DEAD's end state, bit-exact.
  std::string why;
  const auto file = ReadRestartFile((dir / "restart01.sdr").string(), &why);
  ASSERT_TRUE(file) << why;
  EXPECT_EQ(file->label, "BUOY RELAXATION -- INITIAL POSITION GIVEN");
  ASSERT_EQ(file->records.size(), 1U);
  EXPECT_EQ(file->records[0].type, SaoType::kDead);
  EXPECT_EQ(file->decks.at(0).text, kTable86);
  EXPECT_EQ(file->records[0].state.positions, p1.analyses[0].frames.back().state.positions);
  EXPECT_EQ(file->records[0].state.fixity, p1.analyses[0].frames.back().state.fixity);
  fs::remove_all(dir);
}

TEST(SessionTest, RestartAcrossRunsRebuildsTheModelFromTheStoredDeck) {
  Stub stub;
  const fs::path old_dir = TempDir("across_old");
  const fs::path new_dir = TempDir("across_new");
  RunDeck(std::string("SAVED RUN;\n") + kModel + "DEAD\nOUTP,1\nSAVE,-1\nEND\n", &stub,
          old_dir.string());
  ASSERT_TRUE(fs::exists(old_dir / "restart01.sdr"));

  // A second run: REST;DEAD continues the saved DEAD with NIPR changed, then a LIVE follows;
  // the first record (load factor 0.5) is chosen with NFILE = 1.
  Stub stub2;
  const auto r = RunDeck("CONTINUED;\nREST;DEAD,1,1,,1,2,W15,'saved run'\nLIVE\nEND\n", &stub2,
                         new_dir.string(), old_dir.string());
  const ProblemResult& p = r->result.problems.at(0);
  EXPECT_TRUE(p.messages.size() >= 1U);
  EXPECT_EQ(p.restart_from, "restart file 01 record 1 (" + (old_dir / "restart01.sdr").string() +
                                "), saved by a DEAD subanalysis at load factor 0.5");
  ASSERT_TRUE(p.model);
  EXPECT_EQ(p.model->element_count(), 2);
  ASSERT_EQ(p.analyses.size(), 2U);
  EXPECT_TRUE(p.analyses[0].restarted);
  EXPECT_EQ(p.analyses[0].type, SaoType::kDead);
  EXPECT_EQ(p.analyses[0].sao_index, -1);
  EXPECT_EQ(p.analyses[1].type, SaoType::kLive);
  ASSERT_EQ(stub2.calls.size(), 2U);
  // The continued DEAD starts from the saved record and carries the REST record's NIPR.
  EXPECT_DOUBLE_EQ(stub2.calls[0].start.time, 0.5);
  // It resumes at the record's load factor; the LIVE after it starts afresh.
  EXPECT_EQ(stub2.calls[0].start_load_factor, 0.5);
  EXPECT_EQ(stub2.calls[1].start_load_factor, 0.0);
  EXPECT_DOUBLE_EQ(stub2.calls[0].start.positions[7], -19.5);
  EXPECT_EQ(stub2.calls[0].sao.output.print_steps, 2);
  EXPECT_FALSE(r->result.failed());
  fs::remove_all(old_dir);
  fs::remove_all(new_dir);
}

TEST(SessionTest, ContinuedSubanalysisTakesTheRestRecordsNewValues) {
  Stub stub;
  const fs::path dir = TempDir("continued");
  // Problem 2 continues problem 1's DEAD with IRST = -1 (rewind and save) and DTT given.
  const auto r = RunDeck(std::string("FIRST;\n") + kModel +
                             "DEAD\nSAVE,-1\nNEW\n'SECOND'\nREST;DEAD,1,,-1,,,,.5\nEND\n",
                         &stub, dir.string());
  const ProblemResult& p = r->result.problems.at(1);
  ASSERT_EQ(p.analyses.size(), 1U);
  const AnalysisResult& a = p.analyses[0];
  EXPECT_TRUE(a.restarted);
  EXPECT_EQ(a.pos.line, 15);
  EXPECT_EQ(a.saved_file, 1);
  EXPECT_EQ(a.saved_records, std::vector<int>{1});
  EXPECT_EQ(p.messages,
            (std::vector<std::string>{
                "restarted from restart file 01 record 1 (written by problem 1 of this run), "
                "saved by a DEAD subanalysis at load factor 1",
                "REST record (line 15): word 8 (DTT) is ignored: the continued DEAD subanalysis "
                "has no time stepping"}));
  ASSERT_EQ(stub.calls.size(), 2U);
  EXPECT_EQ(stub.calls[1].sao.save.mode, deck::SaveMode::kRewind);
  // The file was rewound by problem 2: its label and its one record.
  std::string why;
  const auto file = ReadRestartFile((dir / "restart01.sdr").string(), &why);
  ASSERT_TRUE(file) << why;
  EXPECT_EQ(file->label, "SECOND");
  ASSERT_EQ(file->records.size(), 1U);
  EXPECT_EQ(file->records[0].model_problem, 0);
  EXPECT_EQ(file->records[0].sao_problem, 0);  // the SAO continued is problem 1's DEAD
  EXPECT_EQ(file->records[0].sao_index, 0);
  EXPECT_DOUBLE_EQ(file->records[0].state.positions[7], -19.0);  // two SAOs of +0.5
  fs::remove_all(dir);
}

TEST(SessionTest, RestartNewIgnoresIrst) {
  Stub stub;
  const auto r = RunDeck(
      std::string("FIRST;\n") + kModel + "DEAD\nSAVE,-1\nNEW\n'SECOND'\nREST;NEW,1,,2\nLIVE\nEND\n",
      &stub);
  EXPECT_EQ(r->result.problems.at(1).messages.at(1),
            "REST record (line 15): word 4 (IRST) is ignored with TYPE NEW: give a SAVE record "
            "in the subanalysis that should save");
  EXPECT_FALSE(r->result.failed());
}

TEST(SessionTest, SaveEveryNthOutputRecordRewindAndExtend) {
  Stub stub;
  const fs::path dir = TempDir("every");
  // DEAD: frames start, 0.5, end: records 1 (0.5) and 2 (end) with SAVE,-1; the second DEAD
  // extends with SAVE,2: output records 1 (0.5) and 2 (end): only record 2 -> file record 3.
  // The third rewinds: one record again.
  const auto r = RunDeck(
      std::string("SAVES;\n") + kModel + "DEAD\nOUTP,1\nSAVE,-1\nDEAD\nOUTP,1\nSAVE,2\nEND\n",
      &stub, dir.string());
  const ProblemResult& p = r->result.problems.at(0);
  EXPECT_EQ(p.analyses.at(0).saved_records, (std::vector<int>{1, 2}));
  EXPECT_EQ(p.analyses.at(1).saved_records, (std::vector<int>{3}));
  std::string why;
  auto file = ReadRestartFile((dir / "restart01.sdr").string(), &why);
  ASSERT_TRUE(file) << why;
  ASSERT_EQ(file->records.size(), 3U);
  EXPECT_DOUBLE_EQ(file->records[0].state.time, 0.5);
  EXPECT_DOUBLE_EQ(file->records[1].state.time, 1.0);
  EXPECT_EQ(file->records[2].sao_index, 1);

  // A later run that extends (SAVE,1) appends to the file of the earlier run.
  Stub stub2;
  const auto r2 =
      RunDeck(std::string("SAVES AGAIN;\n") + kModel + "DEAD\nSAVE,1\nEND\n", &stub2, dir.string());
  EXPECT_EQ(r2->result.problems.at(0).analyses.at(0).saved_records, (std::vector<int>{4}));
  file = ReadRestartFile((dir / "restart01.sdr").string(), &why);
  ASSERT_TRUE(file) << why;
  EXPECT_EQ(file->records.size(), 4U);
  EXPECT_EQ(file->label, "SAVES");  // the label of the rewind
  EXPECT_EQ(file->decks.size(), 2U);

  // And one that rewinds starts over.
  Stub stub3;
  RunDeck(std::string("REWOUND;\n") + kModel + "DEAD\nSAVE,-1\nEND\n", &stub3, dir.string());
  file = ReadRestartFile((dir / "restart01.sdr").string(), &why);
  ASSERT_TRUE(file) << why;
  EXPECT_EQ(file->records.size(), 1U);
  EXPECT_EQ(file->label, "REWOUND");
  fs::remove_all(dir);
}

TEST(SessionTest, LabelCheck) {
  Stub stub;
  const fs::path dir = TempDir("label");
  const std::string deck = std::string("BUOY RELAXATION;\n") + kModel + "DEAD\nSAVE,-1\nNEW\n";
  // Matches: the first 10 characters, case ignored (CHKWRD unquoted is upper-cased anyway).
  auto r =
      RunDeck(deck + "'T2'\nREST;NEW,1,,,1,W15,'Buoy relax'\nLIVE\nEND\n", &stub, dir.string());
  EXPECT_FALSE(r->result.failed());
  ASSERT_EQ(r->result.problems.at(1).analyses.size(), 1U);
  // A short check word is blank-padded: 'BUOY' is not 'BUOY RELAX'.
  r = RunDeck(deck + "'T2'\nREST;NEW,1,,,1,W15,BUOY\nLIVE\nNEW\n'T3'\n" + kModel + "DEAD\nEND\n",
              &stub, dir.string());
  const ProblemResult& p = r->result.problems.at(1);
  EXPECT_TRUE(r->result.fatal);
  EXPECT_FALSE(p.run);
  EXPECT_TRUE(p.analyses.empty());
  EXPECT_EQ(p.messages,
            (std::vector<std::string>{
                "TAPE LABEL 'BUOY RELAX' DOES NOT AGREE WITH 'BUOY' (REST record (line 15): words "
                "5 and 15, IDCHK and CHKWRD, compare the first 10 characters of the title saved "
                "on restart file 01)",
                "the run stops here (section 10.0, code F: fatal)"}));
  // (F): the third problem is not run.
  const ProblemResult& p3 = r->result.problems.at(2);
  EXPECT_FALSE(p3.run);
  EXPECT_EQ(p3.messages, std::vector<std::string>{
                             "not run: the run was stopped by a fatal error (section 10.0, code "
                             "F) in an earlier problem"});
  fs::remove_all(dir);
}

TEST(SessionTest, InconsistentAnalysisRequestOnRestart) {
  Stub stub;
  const auto r = RunDeck(
      std::string("SAVE DEAD;\n") + kModel + "DEAD\nSAVE,-1\nNEW\n'T2'\nREST;LIVE,1\nEND\n", &stub);
  const ProblemResult& p = r->result.problems.at(1);
  EXPECT_TRUE(r->result.fatal);
  EXPECT_EQ(p.messages.at(0),
            "INCONSISTENT ANALYSIS REQUEST ON RESTART: REST record (line 15): TYPE LIVE continues "
            "a LIVE or TSSS subanalysis, but record 1 of restart file 01 was saved by a DEAD "
            "subanalysis");
}

TEST(SessionTest, RestartRecordNumberAndMissingFiles) {
  Stub stub;
  auto r = RunDeck(
      std::string("ONE RECORD;\n") + kModel + "DEAD\nSAVE,-1\nNEW\n'T2'\nREST;NEW,1,3\nLIVE\nEND\n",
      &stub);
  EXPECT_EQ(r->result.problems.at(1).messages.at(0),
            "REST record (line 15): word 3 (NFILE): restart file 01 holds 1 restart record; "
            "record 3 was requested");

  // Problem 1 saves file 01 but fails first: the REST must not pick up any other file.
  stub = Stub();
  stub.fail_on = 1;
  r = RunDeck(
      std::string("FAILS;\n") + kModel + "DEAD\nSAVE,-1\nNEW\n'T2'\nREST;NEW,1\nLIVE\nEND\n",
      &stub);
  EXPECT_EQ(r->result.problems.at(1).messages.at(0),
            "REST record (line 15): restart file 01 was not written in this run: problem 1, "
            "which saves it, did not reach its SAVE");

  // No earlier problem saves file 02: it must come from the restart directory.
  const fs::path dir = TempDir("missing");
  stub = Stub();
  r = RunDeck("FROM DISK;\nREST;NEW,2\nLIVE\nEND\n", &stub, dir.string());
  EXPECT_EQ(r->result.problems.at(0).messages.at(0), "REST record (line 2): restart file '" +
                                                         (dir / "restart02.sdr").string() +
                                                         "' cannot be opened");
  r = RunDeck("NO DIR;\nREST;NEW,2\nLIVE\nEND\n", &stub);
  EXPECT_EQ(r->result.problems.at(0).messages.at(0),
            "REST record (line 2): restart file 02 is not written in this run and no restart "
            "directory is given");

  // A corrupted file is refused with its reason.
  {
    RestartFile f;
    f.code = 2;
    std::string bytes = EncodeRestartFile(f);
    bytes.back() ^= 1;
    std::ofstream((dir / "restart02.sdr").string(), std::ios::binary) << bytes;
  }
  r = RunDeck("CORRUPT;\nREST;NEW,2\nLIVE\nEND\n", &stub, dir.string());
  const std::string& m = r->result.problems.at(0).messages.at(0);
  EXPECT_EQ(m.rfind("REST record (line 2): restart file '" + (dir / "restart02.sdr").string() +
                        "' is corrupted: payload checksum 0x",
                    0),
            0U)
      << m;
  EXPECT_TRUE(stub.calls.empty());
  fs::remove_all(dir);
}

TEST(CheckDeckTest, ATapeFileBesideTheDeckIsReadAndEchoed) {
  // `seadyn check` names the deck by its path: TFUN code 4 reads its tape file beside it. The
  // TFUN records and the file are doc/extensions.md's example.
  const fs::path dir = fs::temp_directory_path() / "seadyn_check_tape_test";
  fs::create_directories(dir / "tapes");
  std::ofstream(dir / "tapes" / "heave.tape")
      << "# tapes/heave.tape: the tape time, then one value per tape (NOTAPES of them)\n"
         "0.0    0.12   -0.40\n"
         "0.5    0.31,  -0.22      # blanks, tabs or a comma between fields\n"
         "1.0    1.2D-1  0.05\n";
  const std::string deck_path = (dir / "deck.sdn").string();
  const std::string text =
      "TAPE;\nPROB;2,1,-2\nMATE;1,,,,,,,,1000,1\nNODE\n1,,0,0,0,1,1,1\n2,,10\n"
      "ELEM;1,1,2,,1\n"
      "TFUN\n"
      "* I, ITFCOD, NOTAPES, TTZERO, SCAFACT(1), SCAFACT(2), then word 15\n"
      "  3, 4,      2,       .5,     1.,         -.5,        W15 'tapes/heave.tape'\n"
      "END\n";
  deck::Diagnostics diags(deck_path);
  const CheckedDeck checked = CheckDeck(text, &diags);
  EXPECT_EQ(diags.FormatAll(), "");
  ASSERT_TRUE(checked.builds.at(0).has_value());
  const physics::TapeRecord& tape = *checked.builds[0]->model.time_functions.at(0).tape;
  EXPECT_EQ(tape.values, (std::vector<double>{0.12 + 0.2, 0.31 + 0.11, 0.12 - 0.025}));
  const std::string echo = EchoDeck(checked, deck_path);
  EXPECT_NE(echo.find("     function 3: code 4, parameters 2 0.5 1 -0.5\n"
                      "       tape file " +
                      (dir / "tapes" / "heave.tape").lexically_normal().string() +
                      ": 2 tapes, 3 samples, tape time 0 to 1\n"),
            std::string::npos)
      << echo;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace seadyn::run
