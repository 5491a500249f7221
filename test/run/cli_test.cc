// Tests of the `seadyn` program itself (SEADYN_CLI is the built binary): `seadyn run` exit
// statuses 0/1/2 on small decks with the real solver, the files it writes, its messages on
// stderr, SAVE/REST across two runs, table 8-6, and that `seadyn check` still works.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace seadyn {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const fs::path kSourceDir = SEADYN_SOURCE_DIR;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Outcome {
  int status = -1;
  std::string out;
  std::string err;
};

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("seadyn_cli_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path Write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

  /// Runs `seadyn ARGS` in the test directory.
  Outcome Seadyn(const std::string& args) const {
    const std::string cmd = "cd '" + dir_.string() + "' && '" + std::string(SEADYN_CLI) + "' " +
                            args + " > stdout.txt 2> stderr.txt";
    const int raw = std::system(cmd.c_str());
    Outcome o;
    o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    o.out = Slurp(dir_ / "stdout.txt");
    o.err = Slurp(dir_ / "stderr.txt");
    return o;
  }

  Json Results(const std::string& out) const {
    return Json::parse(Slurp(dir_ / out / "results.json"));
  }

  fs::path dir_;
};

// A vertical line of three elements (EA = 1000, G3 = 0.01 per unit length, 10 long each) with
// a 5-unit weight at its lower end; only the vertical components are free.
const char* kGood =
    "VERTICAL LINE WITH A WEIGHT;\n"
    "PROB;4,3,-2\n"
    "MATE;1,,.1,.01,W9,1000,1\n"
    "NODE\n"
    "1,,0,0,0,1,1,1\n"
    "2,,0,-10,0,1,0,1\n"
    "3,,0,-20,0,1,0,1\n"
    "4,,0,-30,0,1,0,1\n"
    "ELEM\n"
    "1,1,2,,1\n"
    "2,2,3,,1\n"
    "3,3,4,,1\n"
    "DEAD\n"
    "LOAD,1,,-5,,4\n"
    "SAVE,-1\n"
    "END\n";

TEST_F(CliTest, GoodDeckExitsZero) {
  Write("good.sdn", kGood);
  const Outcome o = Seadyn("run good.sdn --out out --quiet");
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.err, "");
  EXPECT_EQ(o.out, "");
  const Json j = Results("out");
  EXPECT_EQ(j["title"], "VERTICAL LINE WITH A WEIGHT");
  const Json& a = j["problems"][0]["analyses"][0];
  EXPECT_EQ(a["type"], "DEAD");
  EXPECT_EQ(a["status"], "converged");
  const Json& last = a["frames"].back();
  EXPECT_EQ(last["time"], 1.0);
  // The top reaction carries the weight and the line: 5 + 0.01 * 30; element 1's tension is
  // 5 + 0.01 * 25 (its half-weight lumping: the elements below and half of its own).
  EXPECT_NEAR(last["reactions"][0]["f"][1].get<double>(), 5.3, 1e-9);
  EXPECT_EQ(last["reactions"][0]["id"], 1);
  EXPECT_NEAR(last["elements"][0]["tension"].get<double>(), 5.25, 1e-9);
  EXPECT_NEAR(last["elements"][0]["length"].get<double>(), 10.0 * (1 + 5.25 / 1000), 1e-9);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "report.txt"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "restart01.sdr"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "problem1"));  // no --csv
}

TEST_F(CliTest, ProgressLinesAndCsv) {
  Write("good.sdn", kGood);
  const Outcome o = Seadyn("run good.sdn --out out --csv");
  EXPECT_EQ(o.status, 0) << o.err;
  const std::string first = o.err.substr(0, o.err.find('\n') + 1);
  EXPECT_EQ(first.rfind("problem 1, subanalysis 1: DEAD MNR (line 13): converged, ", 0), 0U)
      << o.err;
  EXPECT_NE(o.err.find("seadyn: wrote out/results.json and out/report.txt and the CSV tables\n"),
            std::string::npos)
      << o.err;
  const std::string nodes = Slurp(dir_ / "out" / "problem1" / "analysis1_DEAD" / "nodes.csv");
  EXPECT_EQ(nodes.substr(0, nodes.find('\n')), "frame,time,node,x,y,z,vx,vy,vz,dx,dy,dz");
  EXPECT_NE(nodes.find("\n1,0,4,0,-30,0,0,0,0,0,0,0\n"), std::string::npos) << nodes;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "problem1" / "analysis1_DEAD" / "elements.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "problem1" / "analysis1_DEAD" / "reactions.csv"));
}

TEST_F(CliTest, InputErrorExitsTwoAndRunsNothing) {
  Write("bad.sdn", "BAD DECK;\nPROB;3,2.5\nEND\n");
  const Outcome o = Seadyn("run bad.sdn --out out");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err,
            "bad.sdn:2:8: error: PROB record, word 2 (NE): expected an integer, found '2.5'\n"
            "bad.sdn: 1 error(s); nothing run\n");
  EXPECT_FALSE(fs::exists(dir_ / "out" / "results.json"));
}

TEST_F(CliTest, FailedSolveExitsOneWithTheFailureInTheResults) {
  // Node 3 is attached to nothing and loaded: a free rigid-body motion.
  Write("fails.sdn",
        "FREE RIGID BODY;\nPROB;3,1\nMATE;1,,.1,.01,W9,1000,1\nNODE\n1,,0,0,0,1,1,1\n"
        "2,,10,0,0,0,1,1\n3,,20,0,0\nELEM\n1,1,2,,1\nDEAD\nLOAD,1,1,,,2\nLOAD,1,1,,,3\nLIVE\n"
        "END\n");
  const Outcome o = Seadyn("run fails.sdn --out out --quiet");
  EXPECT_EQ(o.status, 1) << o.err;
  EXPECT_EQ(o.err, "fails.sdn: 1 failure(s): see out/results.json\n");
  const Json j = Results("out");
  const Json& a = j["problems"][0]["analyses"];
  EXPECT_EQ(a[0]["status"], "failed");
  EXPECT_EQ(a[0]["messages"][0], "EQUATION DECOMPOSITION FAILED ON ROW 7 (node 3, direction X)");
  EXPECT_EQ(a[1]["status"], "failed");
  EXPECT_EQ(a[1]["skipped"], true);
  // Never a NaN: the JSON parsed, and every written position is a number.
  for (const Json& f : a[0]["frames"]) {
    for (const Json& n : f["nodes"]) {
      for (const Json& x : n["x"]) EXPECT_TRUE(x.is_number());
    }
  }
}

TEST_F(CliTest, NotSupportedYetExitsOne) {
  Write("freq.sdn", std::string(kGood).replace(std::string(kGood).find("END\n"), 4,
                                               "FREQ\nSPEC,1,1,.1,.1,2\nEND\n"));
  const Outcome o = Seadyn("run freq.sdn --out out");
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(
      o.err.find("(line 16): failed, 0 iterations, "
                 "residual 0\n    FREQ subanalysis (line 16): not supported yet: this version runs "
                 "DEAD, LIVE, TSSS, DYN, MODE and CHEK\n"),
      std::string::npos)
      << o.err;
  const Json j = Results("out");
  EXPECT_EQ(j["problems"][0]["analyses"][0]["status"], "converged");
  EXPECT_EQ(j["problems"][0]["analyses"][1]["status"], "failed");
}

TEST_F(CliTest, RigidBodyAnglesAndMomentsAreMarked) {
  // test/decks/good/mooring_buoy.sdn: node 5 holds the buoy's angles, its X angle is held.
  const Outcome o = Seadyn("run " + (kSourceDir / "test/decks/good/mooring_buoy.sdn").string() +
                           " --out out --quiet");
  EXPECT_EQ(o.status, 0) << o.err;
  const Json j = Results("out");
  const Json& f = j["problems"][0]["analyses"][0]["frames"].back();
  for (const Json& n : f["nodes"]) {
    EXPECT_EQ(n.value("angles", false), n["id"] == 5) << n["id"];
  }
  bool moment = false;
  for (const Json& r : f["reactions"]) {
    EXPECT_EQ(r.value("moment", false), r["id"] == 5) << r["id"];
    moment = moment || r["id"] == 5;
    EXPECT_NE(r["id"], 6);  // a slave has no reaction of its own
  }
  EXPECT_TRUE(moment);
  const std::string report = Slurp(dir_ / "out" / "report.txt");
  EXPECT_NE(report.find("  angles (radians)\n"), std::string::npos);
  EXPECT_NE(report.find("  moment (F*L) about the body's reference point\n"), std::string::npos);
}

TEST_F(CliTest, PlotWritesTheFiguresOfARun) {
  Write("good.sdn", kGood);
  ASSERT_EQ(Seadyn("run good.sdn --out out --quiet").status, 0);
  Outcome o = Seadyn("plot out");
  EXPECT_EQ(o.status, 0) << o.err;
  // One figure of each kind per analysis with frames, listed on stdout.
  EXPECT_NE(o.out.find("out/plots/p1_a1_dead_config.svg\n"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("out/plots/p1_a1_dead_tension.svg\n"), std::string::npos);
  EXPECT_NE(o.out.find("out/plots/p1_a1_dead_history.svg\n"), std::string::npos);
  const std::string svg = Slurp(dir_ / "out" / "plots" / "p1_a1_dead_config.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0U);
  EXPECT_NE(svg.find("<polyline class=\"config\""), std::string::npos);
  // One named file for one figure.
  o = Seadyn("plot out --what tension --analysis 1 --by-element --out fig.svg");
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_NE(Slurp(dir_ / "fig.svg").find(">element</text>"), std::string::npos);
  // Errors: a file name for several figures, a bad list, no results.
  o = Seadyn("plot out --out fig.svg");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err.substr(0, o.err.find('\n')),
            "seadyn plot: --out fig.svg names one file, but there are 3 figures: give a "
            "directory, or select one with --what, --problem, --analysis");
  o = Seadyn("plot out --nodes 1,x");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err.substr(0, o.err.find('\n')),
            "seadyn plot: --nodes: '1,x' is not a comma-separated list of numbers");
  o = Seadyn("plot out --nodes 99");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err, "seadyn plot: out/results.json: node 99 is not in the results of problem 1\n");
  o = Seadyn("plot nowhere");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("nowhere/results.json"), std::string::npos) << o.err;
}

TEST_F(CliTest, UsageErrorsExitTwo) {
  Write("good.sdn", kGood);
  Outcome o = Seadyn("run good.sdn");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err.substr(0, o.err.find('\n')), "seadyn run: no output directory given (--out DIR)");
  o = Seadyn("run good.sdn --out");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err.substr(0, o.err.find('\n')), "seadyn run: --out needs a directory");
  o = Seadyn("run good.sdn --out out --bogus");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err.substr(0, o.err.find('\n')), "seadyn run: unknown option '--bogus'");
  o = Seadyn("run missing.sdn --out out");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err, "seadyn: error: cannot open 'missing.sdn'\n");
  o = Seadyn("help");
  EXPECT_EQ(o.status, 0);
  EXPECT_NE(o.out.find("  run DECK --out DIR [--restart-dir OLD] [--csv] [--quiet]\n"),
            std::string::npos);
}

TEST_F(CliTest, CheckStillWorks) {
  Write("good.sdn", kGood);
  const Outcome o = Seadyn("check good.sdn");
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.out.rfind("SEADYN input check: good.sdn\n", 0), 0U);
}

TEST_F(CliTest, RestartFromAnEarlierRun) {
  Write("good.sdn", kGood);
  ASSERT_EQ(Seadyn("run good.sdn --out first --quiet").status, 0);
  // REST;NEW,1 from the first run's directory; a LIVE adds a load at node 4.
  Write("rest.sdn", "ADD A LOAD;\nREST;NEW,1,,,1,W15,VERTICAL\nLIVE\nLOAD,1,,-1,,4\nEND\n");
  Outcome o = Seadyn("run rest.sdn --out second --restart-dir first --quiet");
  EXPECT_EQ(o.status, 1) << o.err;  // the label check fails: 'VERTICAL' is not 'VERTICAL L'
  Json j = Results("second");
  EXPECT_EQ(j["problems"][0]["messages"][0],
            "TAPE LABEL 'VERTICAL L' DOES NOT AGREE WITH 'VERTICAL' (REST record (line 2): words "
            "5 and 15, IDCHK and CHKWRD, compare the first 10 characters of the title saved on "
            "restart file 01)");

  Write("rest.sdn", "ADD A LOAD;\nREST;NEW,1,,,1,W15,'VERTICAL L'\nLIVE\nLOAD,1,,-1,,4\nEND\n");
  o = Seadyn("run rest.sdn --out second --restart-dir first --quiet");
  EXPECT_EQ(o.status, 0) << o.err;
  j = Results("second");
  const Json& p = j["problems"][0];
  EXPECT_EQ(p["restart"],
            "restart file 01 record 1 (first/restart01.sdr), saved by a DEAD subanalysis at load "
            "factor 1");
  EXPECT_EQ(p["nodes"], 4);
  const Json& live = p["analyses"][0];
  EXPECT_EQ(live["status"], "converged");
  // It started from the saved DEAD state; its loads are its own (SAO data is initialised per
  // SAO unless KEEP, 7.1.6): the line's weight and the LIVE's load, 0.3 + 1 at the top.
  EXPECT_NEAR(live["frames"][0]["nodes"][3]["x"][1].get<double>(), -30.1545, 1e-9);
  EXPECT_NEAR(live["frames"].back()["reactions"][0]["f"][1].get<double>(), 1.3, 1e-9);
}

TEST_F(CliTest, Table86RunsThroughTheRestart) {
  const Outcome o =
      Seadyn("run '" + (kSourceDir / "config" / "decks" / "buoy_relaxation.sdn").string() +
             "' --out out --quiet");
  EXPECT_EQ(o.status, 0) << o.err;
  const Json j = Results("out");
  ASSERT_EQ(j["problems"].size(), 2U);
  const Json& p1 = j["problems"][0]["analyses"];
  EXPECT_EQ(p1[0]["type"], "DEAD");
  EXPECT_EQ(p1[0]["status"], "converged");
  EXPECT_EQ(p1[0]["saved"]["file"], 1);
  EXPECT_EQ(p1[1]["type"], "LIVE");
  EXPECT_EQ(p1[1]["method"], "VRR");
  EXPECT_EQ(p1[1]["status"], "converged");
  EXPECT_EQ(p1[2]["type"], "DYN");
  EXPECT_EQ(p1[2]["status"], "completed");
  EXPECT_EQ(p1[2]["integrator"], "DIM");
  // The DYN starts from the LIVE's final state (the buoy held at its snagged position).
  EXPECT_EQ(p1[2]["frames"][0]["nodes"], p1[1]["frames"].back()["nodes"]);
  const Json& p2 = j["problems"][1];
  EXPECT_EQ(p2["title"], "BUOY RELAXATION DEMONSTRATION PROBLEM -- FORCES SPECIFIED");
  EXPECT_EQ(p2["restart"].get<std::string>().rfind(
                "restart file 01 record 1 (written by problem 1 of this run), saved by a DEAD "
                "subanalysis at load factor 1",
                0),
            0U);
  EXPECT_EQ(p2["analyses"][0]["type"], "LIVE");
  EXPECT_EQ(p2["analyses"][0]["status"], "converged");
  // The REST's LIVE starts from the DEAD's final state, not from the first LIVE's.
  EXPECT_EQ(p2["analyses"][0]["frames"][0]["nodes"], p1[0]["frames"].back()["nodes"]);
  EXPECT_EQ(p2["analyses"][1]["type"], "DYN");
  EXPECT_EQ(p2["analyses"][1]["status"], "completed");
}

}  // namespace
}  // namespace seadyn
