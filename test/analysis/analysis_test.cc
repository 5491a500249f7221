// Tests of the analyses' interface (include/seadyn/analysis/analysis.h) without a session: the
// registry, a DEAD from a model, an SAO built in code and a start State against the static
// solver, the "not supported yet" checks, a DYN's progress, MODE and CHEK details.

#include "seadyn/analysis/analysis.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "../deck_case.h"
#include "../sao_shims.h"

namespace seadyn::analysis {
namespace {

using Case = test_support::DeckCase;

/// A hanging chain of 4 elements (node 1 fixed, −Y gravity, in vacuum, Kelvin damping), its
/// end pulled sideways by load set 1 (ramped by TFUN 1) in the DYN.
const char* const kChain =
    "CHAIN;\nPROB\n5,4,-2,,,,9.81\n"
    "MATE\n1,,0.02,20,1,W8,0,1e4,1,5\n"
    "TFUN\n1,1,0,0,1,1\n"
    "NODE\n1,,0,0,0,1,1,1\n2,,0,-1,0,0,0,1\n5,1,0,-4,0,0,0,1\n"
    "ELEM\n1,1,2,,1,,,1\n4,4,5,,1,,1\n"
    "DEAD\nSOLU,,0.001,1e-10,1e-10\n"
    "DYN\nLOAD,1,5,0,0,5\nLVAR,1\nTIME,0.01,0.5\nOUTP,,0.25\n"
    "MODE\n"
    "CHEK\n    LINE,1,0,,500\n    DONE\n"
    "TSSS\nTIME,0.1,0.2\nSURF,2,45\n"
    "END\n";

AnalysisOutput RunSao(const Case& c, const deck::Sao& sao, const model::State& start,
                      const AnalysisContext& context = AnalysisContext{}) {
  const std::unique_ptr<Analysis> a = MakeAnalysis(sao.type);
  EXPECT_NE(a, nullptr);
  if (!a) return AnalysisOutput{};
  EXPECT_EQ(a->type(), sao.type);
  return a->Run(AnalysisInput{c.model(), sao, start, context});
}

TEST(AnalysisTest, RegistryHasOneAnalysisPerTypeButFreq) {
  for (deck::SaoType t : {deck::SaoType::kDead, deck::SaoType::kLive, deck::SaoType::kTsss,
                          deck::SaoType::kDyn, deck::SaoType::kMode, deck::SaoType::kChek}) {
    const std::unique_ptr<Analysis> a = MakeAnalysis(t);
    ASSERT_NE(a, nullptr) << deck::Keyword(t);
    EXPECT_EQ(a->type(), t);
  }
  EXPECT_EQ(MakeAnalysis(deck::SaoType::kFreq), nullptr);
  deck::Sao freq;
  freq.type = deck::SaoType::kFreq;
  freq.pos = {20, 1};
  EXPECT_EQ(NoAnalysisMessage(freq),
            "FREQ subanalysis (line 20): not supported yet: this version runs "
            "DEAD, LIVE, TSSS, DYN, MODE and CHEK");
}

TEST(AnalysisTest, DeadFromAnSaoBuiltInCodeIsTheStaticSolvers) {
  const auto c = test_support::LoadDeck(kChain, true);
  ASSERT_TRUE(c->built);
  deck::Sao dead;  // DEAD, MNR, default SOLU: the chain under its weight
  dead.type = deck::SaoType::kDead;
  const AnalysisOutput out = RunSao(*c, dead, c->state());
  ASSERT_FALSE(out.summary.failed()) << test_support::JoinLines(out.summary.messages);
  EXPECT_EQ(out.summary.type, deck::SaoType::kDead);
  EXPECT_EQ(out.summary.method, deck::SolutionMethod::kMnr);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(out.detail));
  const solve::StaticResult r = solve::SolveStatic(c->model(), dead, {}, c->state());
  EXPECT_EQ(out.summary.iterations, r.summary.iterations);
  EXPECT_EQ(out.summary.residual, r.summary.residual);
  ASSERT_EQ(out.frames.size(), r.frames.size());
  EXPECT_EQ(out.frames.back().state.time, 1.0);
  EXPECT_EQ(out.state.positions, r.state.positions);
  EXPECT_EQ(out.state.tensions, r.state.tensions);
}

TEST(AnalysisTest, UnsupportedRecordsFailBeforeSolving) {
  const auto c = test_support::LoadDeck(kChain, true);
  ASSERT_TRUE(c->built);
  const deck::Sao& live = c->sao(4);
  ASSERT_EQ(live.type, deck::SaoType::kTsss);
  const std::unique_ptr<Analysis> a = MakeAnalysis(live.type);
  AnalysisContext context;
  const AnalysisInput in{c->model(), live, c->state(), context};
  const std::vector<std::string> why = a->Unsupported(in);
  ASSERT_EQ(why, (std::vector<std::string>{"SURF record (line 28): surface currents in TSSS are "
                                           "not supported yet (LIVE runs them)"}));
  const AnalysisOutput out = a->Run(in);
  EXPECT_TRUE(out.summary.failed());
  EXPECT_EQ(out.summary.messages, why);
  EXPECT_TRUE(out.frames.empty());
}

/// Records what a time-domain analysis reports.
struct Recorder : ProgressObserver {
  std::vector<std::string> calls;
  void Begin(const std::string& label, double start, double end) override {
    calls.push_back("begin " + label + " " + std::to_string(start) + " " + std::to_string(end));
  }
  bool Update(double, double) override {
    ++updates;
    return true;
  }
  void End(double time) override { calls.push_back("end " + std::to_string(time)); }
  int updates = 0;
};

TEST(AnalysisTest, DynThenModeThenChekThroughTheInterface) {
  const auto c = test_support::LoadDeck(kChain, true);
  ASSERT_TRUE(c->built);
  const AnalysisOutput dead = RunSao(*c, c->sao(0), c->state());
  ASSERT_FALSE(dead.summary.failed());

  Recorder progress;
  AnalysisContext context;
  context.progress = &progress;
  const AnalysisOutput dyn = RunSao(*c, c->sao(1), dead.state, context);
  ASSERT_FALSE(dyn.summary.failed()) << test_support::JoinLines(dyn.summary.messages);
  const auto* td = std::get_if<TimeDomainDetail>(&dyn.detail);
  ASSERT_NE(td, nullptr);
  EXPECT_EQ(td->integrator, "DIM");
  EXPECT_EQ(td->steps, 50);
  EXPECT_EQ(dyn.frames.size(), 3U);  // 0, 0.25, 0.5
  EXPECT_EQ(progress.calls,
            (std::vector<std::string>{"begin DYN (line 17) 0.000000 0.500000", "end 0.500000"}));
  EXPECT_EQ(progress.updates, 50);

  const AnalysisOutput mode = RunSao(*c, c->sao(2), dyn.state);
  ASSERT_FALSE(mode.summary.failed()) << test_support::JoinLines(mode.summary.messages);
  EXPECT_FALSE(mode.summary.method.has_value());
  const auto* md = std::get_if<ModeDetail>(&mode.detail);
  ASSERT_NE(md, nullptr);
  EXPECT_FALSE(md->modes.empty());
  EXPECT_FALSE(md->report.empty());
  EXPECT_TRUE(md->file.empty());  // no mode_file callback
  EXPECT_TRUE(mode.frames.empty());

  AnalysisContext after_freq;
  after_freq.previous = deck::SaoType::kFreq;
  const AnalysisOutput chek = RunSao(*c, c->sao(3), mode.state, after_freq);
  ASSERT_FALSE(chek.summary.failed()) << test_support::JoinLines(chek.summary.messages);
  const auto* cd = std::get_if<CheckDetail>(&chek.detail);
  ASSERT_NE(cd, nullptr);
  ASSERT_EQ(cd->checks.size(), 1U);
  EXPECT_EQ(cd->checks[0].demand, dyn.state.tensions[0]);
  EXPECT_FALSE(cd->table.empty());
  ASSERT_FALSE(chek.summary.messages.empty());
  EXPECT_EQ(chek.summary.messages[0].rfind("FREQ IS NOT SUPPORTED YET", 0), 0U);
}

}  // namespace
}  // namespace seadyn::analysis
