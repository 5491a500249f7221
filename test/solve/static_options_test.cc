// Tests of the SOLU, STEP, CURR and LVAR words of the static analyses (sections 7.1.1, 7.1.8,
// 7.1.14 and 7.1.15) that the solver tests do not reach: the two forms of each convergence norm
// (SOLU note 2), PARMT extrapolation (note 5), the SRCHFC 1-D search of alternating estimates
// (note 4), LIVE's flow-field variation code (7.1.1 note 1: it multiplies the fluid loads, not
// the velocity), LVAR's removal code −1 and JDLI.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../deck_case.h"
#include "../sao_shims.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/reader.h"
#include "seadyn/model/builder.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::solve {
namespace {

using Case = test_support::DeckCase;

std::unique_ptr<Case> Load(const std::string& text) { return test_support::LoadDeck(text); }

std::vector<StaticResult> RunAll(const Case& c) { return test_support::RunStaticSaos(c); }

std::string Join(const std::vector<std::string>& v) { return test_support::JoinLines(v); }

double MaxAbsDiff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// ---------------------------------------------------------------------------------------------
// SOLU note 2: the norms. Free components 0, 1, 3 of four (component 2 fixed).

DofMap ThreeOfFour() { return DofMap(std::vector<bool>{true, true, false, true}); }

TEST(StaticOptionsNorms, ResidualNormPositiveRerrIsTheRmsOfTheFreeResidualOverTmax) {
  // RERR > 0: RNORM = (Σ_free R_i² / N)^½ / T_max. (The OCR puts T_max under the root, which
  // would make RNORM a square root of a force; a relative norm, as the default RERR = 0.001
  // implies, is the root-mean-square residual over the largest tension.)
  const DofMap dofs = ThreeOfFour();
  Eigen::VectorXd r(4);
  r << 3.0, -4.0, 100.0, 12.0;  // the fixed component's reaction is left out
  const double rms = std::sqrt((9.0 + 16.0 + 144.0) / 3.0);
  EXPECT_DOUBLE_EQ(ResidualNorm(dofs, r, ResidualNormForm::kRelativeToMaxTension, 50.0, 7.0),
                   rms / 50.0);
  // Without a tension (every element slack) the largest load scales it instead.
  EXPECT_DOUBLE_EQ(ResidualNorm(dofs, r, ResidualNormForm::kRelativeToMaxTension, 0.0, 7.0),
                   rms / 7.0);
  EXPECT_DOUBLE_EQ(ResidualNorm(dofs, r, ResidualNormForm::kRelativeToMaxTension, 0.0, 0.0), rms);
}

TEST(StaticOptionsNorms, ResidualNormNegativeRerrDividesByEveryComponent) {
  // RERR < 0: RNORM = (Σ_free R_i² / M)^½, M every nodal component including the fixed ones;
  // absolute (force units), no T_max.
  const DofMap dofs = ThreeOfFour();
  Eigen::VectorXd r(4);
  r << 3.0, -4.0, 100.0, 12.0;
  EXPECT_DOUBLE_EQ(ResidualNorm(dofs, r, ResidualNormForm::kRmsAllComponents, 50.0, 7.0),
                   std::sqrt((9.0 + 16.0 + 144.0) / 4.0));
}

TEST(StaticOptionsNorms, DisplacementNormForms) {
  const DofMap dofs = ThreeOfFour();
  Eigen::VectorXd correction(4), increment(4);
  correction << 0.1, -0.2, 5.0, 0.2;
  increment << 1.0, 2.0, 9.0, -2.0;
  // DERR > 0: the root-mean-square correction Δ(Δq) of the free components (length units).
  // (The OCR's formula divides Σ Δ(Δq)²/N by the same quantity; its denominator is garbled.
  // The absolute RMS correction is the form that the negative, relative form is "opposite" to.)
  EXPECT_DOUBLE_EQ(DisplacementNorm(dofs, correction, increment, DisplacementNormForm::kRms),
                   std::sqrt((0.01 + 0.04 + 0.04) / 3.0));
  // DERR < 0: relative to the step's accumulated increment Δq.
  EXPECT_DOUBLE_EQ(
      DisplacementNorm(dofs, correction, increment, DisplacementNormForm::kRelativeToIncrement),
      std::sqrt((0.01 + 0.04 + 0.04) / (1.0 + 4.0 + 4.0)));
  // A zero correction converges whatever the increment; a correction with no increment is
  // infinitely large relative to it.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(4);
  EXPECT_EQ(DisplacementNorm(dofs, zero, zero, DisplacementNormForm::kRelativeToIncrement), 0.0);
  EXPECT_TRUE(std::isinf(
      DisplacementNorm(dofs, correction, zero, DisplacementNormForm::kRelativeToIncrement)));
}

// ---------------------------------------------------------------------------------------------
// A two-element V between fixed supports with a point load at the apex (no gravity): with
// STEP 4 and LVAR 1 the load grows in four steps.

std::string VDeck(const std::string& dead_tail, const std::string& loads = "LVAR,1\n") {
  return "V;\nPROB\n3,2,0\nMATE\n1,,0.1,0,1,W8,0,2000,1\n"
         "NODE\n1,,-3,0,0,1,1,1\n2,,0,-4,0,0,0,1\n3,,3,0,0,1,1,1\n"
         "ELEM\n1,1,2,,1,W8,1\n2,2,3,,1\n"
         "DEAD\nLOAD,1,0,-300,0,2\n" +
         loads + dead_tail + "END\n";
}

TEST(StaticOptionsParmt, ExtrapolationSavesIterationsAndKeepsTheAnswer) {
  // Note 5: each step after the first starts from the previous equilibrium plus PARMT times
  // the previous step's change. The load path of the V is smooth, so the extrapolated start
  // is closer and the incremental MNR needs fewer iterations; the answer is the same.
  // (Relative norms, RERR and DERR < 0: with tight absolute ones every step takes the same
  // five Newton iterations from either start.)
  const char* solu = "STEP,8\nSOLU,MNR,,-1e-6,-1e-6,W9,%s\n";
  char buf[128];
  std::vector<StaticResult> runs;
  for (const char* parmt : {"-1e-30", "0.5", "1.0"}) {  // (0 would mean the default 0.5)
    std::snprintf(buf, sizeof buf, solu, parmt);
    auto c = Load(VDeck(buf));
    ASSERT_TRUE(c->built);
    runs.push_back(RunAll(*c)[0]);
    ASSERT_EQ(runs.back().summary.status, SolveStatus::kConverged)
        << parmt << "\n"
        << Join(runs.back().summary.messages);
  }
  EXPECT_LT(MaxAbsDiff(runs[1].state.positions, runs[0].state.positions), 1e-8);
  EXPECT_LT(MaxAbsDiff(runs[2].state.positions, runs[0].state.positions), 1e-8);
  EXPECT_LT(runs[1].summary.iterations, runs[0].summary.iterations);
  EXPECT_LT(runs[2].summary.iterations, runs[1].summary.iterations);
}

TEST(StaticOptionsSearch, SearchAndAlternationChecksReachTheSameEquilibrium) {
  // Note 4: SRCHFC > 0 searches along an estimate that alternates in sign with the last one,
  // 0 only detects alternation (a new K_T after NRUP's hundreds digit of them), < 0 checks
  // nothing. From the unstressed V under its full load in one step (the alternating case of
  // the manual's discussion) all three converge to the same apex.
  std::vector<StaticResult> runs;
  for (const char* srchfc : {"-1", "0", "0.5"}) {
    auto c = Load(VDeck(std::string("SOLU,MNR,,1e-11,1e-11,W8,") + srchfc + "\n"));
    ASSERT_TRUE(c->built);
    runs.push_back(RunAll(*c)[0]);
    ASSERT_EQ(runs.back().summary.status, SolveStatus::kConverged)
        << srchfc << "\n"
        << Join(runs.back().summary.messages);
  }
  EXPECT_LT(MaxAbsDiff(runs[1].state.positions, runs[0].state.positions), 1e-9);
  EXPECT_LT(MaxAbsDiff(runs[2].state.positions, runs[0].state.positions), 1e-9);
  // The V's exact apex: 2 T sin θ = 300 with T = EA ε, ε = 5/(3 cos θ·... ) solved by the
  // solver tests; here only its symmetry: the apex stays on the axis.
  EXPECT_NEAR(runs[2].state.positions[3], 0.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// LIVE with a current on example 8.1's towed body (table 8-1, with constant drag coefficients
// so that the drag is exactly quadratic in the velocity).

std::string TowedBody(const std::string& live) {
  return "TOWED BODY;\nPROB\n11,10,2,,1,1,386\nFLUI\n0,0,.00252,.037\nBODY\n1,,-580.9,12\n"
         "MATE\n1,1,.35,.014112,1,W8,0,1.92E5,1\nNODE\n1,,,3360\n11,1,W6,1,1,1\n"
         "ELEM\n1,1,2,,1,W8,1\n10 10 11,,1\nBLOC;1,1\nDRAG\n1,'1.5','0.03'\n"
         "FLOW\n1,1, 212.8\nDEAD\nSOLU,,.001\n" +
         live + "END\n";
}

TEST(StaticOptionsCurrent, LiveVariationCodeScalesTheFluidLoadsNotTheVelocity) {
  // 7.1.1 note 1: "for LIVE subanalyses, the variation code multiplies the fluid loads instead
  // of the fluid velocity". At λ = 1/2 of CURR NFLVRY = −1 (and of +1) the drag is half the
  // full drag: the residual at any configuration equals that of the field held at
  // CURMUL = 1/√2 (drag ∝ U²), not at CURMUL = 1/2; at λ = 1 of −1 it has no drag at all.
  // (Compared at the force level, where the reading acts: a LIVE from the hanging DEAD state
  // straight into the full current is table 8-1's hard start, which MNR alone does not solve.)
  auto c =
      Load(TowedBody("LIVE\nCURR,1,1,-1\nLIVE\nCURR,1,0.70710678118654752\n"
                     "LIVE\nCURR,1,0.5\nLIVE\nCURR,1,1,1\nLIVE\n"));
  ASSERT_TRUE(c->built);
  StaticContext ctx;
  const StaticResult dead = SolveStatic(c->built->model, c->sao(0), ctx, c->built->state);
  ASSERT_EQ(dead.summary.status, SolveStatus::kConverged) << Join(dead.summary.messages);
  // A configuration at an angle to the flow: the hanging line turned 40° about the tow point
  // (node 11 at the origin) in the X-Y plane, its stretch unchanged.
  Eigen::VectorXd x = dead.state.positions;
  const double ca = std::cos(0.7), sa = std::sin(0.7);
  for (int i = 0; i < 10; ++i) {
    const double px = x[3 * i], py = x[3 * i + 1];
    x[3 * i] = ca * px + sa * py;
    x[3 * i + 1] = -sa * px + ca * py;
  }
  std::vector<Eigen::VectorXd> r(5, Eigen::VectorXd::Zero(x.size()));
  const double lambda[5] = {0.5, 1.0, 1.0, 0.5, 1.0};
  for (int i = 0; i < 5; ++i) {
    Summary failure;
    std::optional<ForceModel> p =
        CreateForceModel(c->built->model, c->sao(i + 1), ctx, dead.state, &failure);
    ASSERT_TRUE(p) << Join(failure.messages);
    std::string why;
    ASSERT_TRUE(p->Residual(p->FactorsAt(lambda[i]), x, &r[i], &why)) << why;
  }
  const double scale = r[1].cwiseAbs().maxCoeff();
  const Eigen::VectorXd drag_full = 2.0 * (r[1] - r[4]);     // the held 1/√2 field is half of it
  ASSERT_GT(drag_full.cwiseAbs().maxCoeff(), 0.05 * scale);  // the drag matters here
  EXPECT_LT((r[0] - r[1]).cwiseAbs().maxCoeff(), 1e-12 * scale);  // −1 at λ = 1/2
  EXPECT_LT((r[3] - r[1]).cwiseAbs().maxCoeff(), 1e-12 * scale);  // +1 at λ = 1/2
  // Half the velocity is a quarter of the drag (constant coefficients).
  EXPECT_LT((r[2] - r[4] - 0.25 * drag_full).cwiseAbs().maxCoeff(), 1e-12 * scale);
  // −1 at λ = 1: no drag (the LIVE without a CURR record).
  Summary failure;
  std::optional<ForceModel> removed =
      CreateForceModel(c->built->model, c->sao(1), ctx, dead.state, &failure);
  ASSERT_TRUE(removed);
  Eigen::VectorXd r_end(x.size());
  ASSERT_TRUE(removed->Residual(removed->FactorsAt(1.0), x, &r_end));
  EXPECT_LT((r_end - r[4]).cwiseAbs().maxCoeff(), 1e-12 * scale);
}

TEST(StaticOptionsLoads, LvarMinusOneRemovesALoadSetAndJdliRampsGravity) {
  // 7.1.8: code −1 takes a load set from 1 to 0 in a LIVE while set 2 (code 0) holds; the
  // V's apex goes to where the DEAD with set 2 alone puts it. (The V has no gravity; the held
  // set keeps both tension-only elements taut, so that the unloaded V is well posed.)
  auto c =
      Load(VDeck("SOLU,MNR,,1e-11,1e-11\nLIVE\nLOAD,1,0,-300,0,2\nLOAD,2,0,-100,0,2\n"
                 "LVAR,-1,0\nSTEP,3\nSOLU,MNR,,1e-11,1e-11\n",
                 "LOAD,2,0,-100,0,2\nLVAR,1,1\n"));
  auto unloaded = Load(
      "V;\nPROB\n3,2,0\nMATE\n1,,0.1,0,1,W8,0,2000,1\n"
      "NODE\n1,,-3,0,0,1,1,1\n2,,0,-4,0,0,0,1\n3,,3,0,0,1,1,1\n"
      "ELEM\n1,1,2,,1,W8,1\n2,2,3,,1\nDEAD\nLOAD,2,0,-100,0,2\nLVAR,0,1\n"
      "SOLU,MNR,,1e-11,1e-11\nEND\n");
  ASSERT_TRUE(c->built && unloaded->built);
  const std::vector<StaticResult> r = RunAll(*c);
  const StaticResult u = RunAll(*unloaded)[0];
  ASSERT_EQ(r[1].summary.status, SolveStatus::kConverged) << Join(r[1].summary.messages);
  ASSERT_EQ(u.summary.status, SolveStatus::kConverged) << Join(u.summary.messages);
  EXPECT_GT(MaxAbsDiff(r[0].state.positions, u.state.positions), 0.1);
  EXPECT_LT(MaxAbsDiff(r[1].state.positions, u.state.positions), 1e-9);

  // The factors themselves, at λ = 0.25: DEAD ramps gravity; LIVE holds it unless JDLI = 1;
  // load set codes 1, 0, −1 give λ, 1, 1 − λ; CURR NFLVRY the same for the fluid loads.
  auto f = Load(TowedBody("LIVE\nCURR,1,1,-1\nLVAR,1,0,-1\nLIVE\nCURR,1,1,1\nLVAR,,,,1\n"));
  ASSERT_TRUE(f->built);
  std::vector<double> gravity, fluid, set1, set3;
  for (int i = 0; i < 3; ++i) {
    StaticContext ctx;
    Summary failure;
    std::optional<ForceModel> p =
        CreateForceModel(f->built->model, f->sao(i), ctx, f->built->state, &failure);
    ASSERT_TRUE(p) << Join(failure.messages);
    const LoadFactors lf = p->FactorsAt(0.25);
    gravity.push_back(lf.gravity);
    fluid.push_back(lf.fluid);
    set1.push_back(lf.sets[0]);
    set3.push_back(lf.sets[2]);
  }
  EXPECT_EQ(gravity, (std::vector<double>{0.25, 1.0, 0.25}));
  EXPECT_EQ(fluid[1], 0.75);
  EXPECT_EQ(fluid[2], 0.25);
  EXPECT_EQ(set1[1], 0.25);
  EXPECT_EQ(set3[1], 0.75);
  EXPECT_EQ(set1[2], 1.0);
}

}  // namespace
}  // namespace seadyn::solve

namespace seadyn::solve {
namespace {

TEST(StaticOptionsDecoding, SignsOfRerrDerrAndJmpdtBecomeNamedForms) {
  deck::Sao sao;
  sao.type = deck::SaoType::kLive;
  deck::SoluRecord solu;
  solu.rerr = -0.01;
  solu.derr = -0.02;
  solu.jmpdt = -1;
  sao.solu = solu;
  StaticOptions o = StaticOptionsOf(sao);
  EXPECT_EQ(o.residual_tolerance, 0.01);
  EXPECT_EQ(o.residual_norm, ResidualNormForm::kRmsAllComponents);
  EXPECT_EQ(o.displacement_tolerance, 0.02);
  EXPECT_EQ(o.displacement_norm, DisplacementNormForm::kRelativeToIncrement);
  EXPECT_EQ(o.step_growth, StepGrowth::kForced);
  sao.solu->rerr = 0.001;
  sao.solu->derr = 0.003;
  sao.solu->jmpdt = 4;
  o = StaticOptionsOf(sao);
  EXPECT_EQ(o.residual_norm, ResidualNormForm::kRelativeToMaxTension);
  EXPECT_EQ(o.displacement_norm, DisplacementNormForm::kRms);
  EXPECT_EQ(o.step_growth, StepGrowth::kAfterGoodSteps);
  EXPECT_EQ(o.good_steps_before_growth, 4);
  sao.solu->jmpdt = 0;
  EXPECT_EQ(StaticOptionsOf(sao).step_growth, StepGrowth::kNone);
  // DALPHA and DBETA not given: 1 for the viscous relaxation methods, 0 for MNR; as written
  // otherwise.
  EXPECT_EQ(StaticOptionsOf(sao).dalpha, 0.0);
  sao.method = deck::SolutionMethod::kVrr;
  EXPECT_EQ(StaticOptionsOf(sao).dalpha, 1.0);
  EXPECT_EQ(StaticOptionsOf(sao).dbeta, 1.0);
  sao.solu->dalpha = 2.0;
  EXPECT_EQ(StaticOptionsOf(sao).dalpha, 2.0);
}

TEST(StaticOptionsDecoding, IsValidNamesTheWord) {
  StaticOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.iteration_limit = -3;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "LMITER must be at least 1, got -3");
  o.iteration_limit = 200;
  o.residual_tolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "RERR must be a finite number, got nan");
}

}  // namespace
}  // namespace seadyn::solve
