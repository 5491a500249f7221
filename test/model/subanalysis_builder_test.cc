// The subanalysis builder (model/subanalysis_builder.h): what each record resolves to, the
// signs of SOLU decoded per subanalysis type, and the errors at the record's word.

#include "seadyn/model/subanalysis_builder.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../deck_case.h"
#include "seadyn/solve/stepper.h"

namespace seadyn::model {
namespace {

using test_support::DeckCase;
using test_support::JoinLines;

/// Three nodes in a V (no gravity), two elements, TFUN 1; `saos` appended.
std::unique_ptr<DeckCase> VCase(const std::string& saos) {
  return test_support::LoadDeck(
      "V;\nPROB\n3,2,0\nMATE\n1,,0.1,0,1,W8,0,2000,1\n"
      "NODE\n1,,-3,0,0,1,1,1\n2,,0,-4,0,0,0,1\n3,,3,0,0,1,1,1\n"
      "ELEM\n1,1,2,,1,W8,1,50\n2,2,3,,1\nTFUN\n1,1,0,0,1,1\n" +
          saos + "END\n",
      true);
}

bool Build(const DeckCase& c, int i, Subanalysis* sub, std::vector<std::string>* messages,
           deck::Diagnostics* diags = nullptr) {
  SubanalysisContext context;
  context.diags = diags;
  return BuildSubanalysis(c.model(), c.sao(i), c.state(), context, sub, messages);
}

TEST(SubanalysisBuilder, RecordsResolveToComponentsAndIndices) {
  auto c = VCase(
      "LIVE\nFIX,,21,32\nFREE,22\nMOVE,3,1,1,0.5\nLOAD,1,1,-2,0,2\nLOAD,1,4,0,0,2\n"
      "LOAD,2,0,7,0,1,3,2\nLVAR,1,-1,0,1\n");
  ASSERT_TRUE(c->built);
  Subanalysis sub;
  std::vector<std::string> messages;
  ASSERT_TRUE(Build(*c, 0, &sub, &messages)) << JoinLines(messages);
  EXPECT_EQ(sub.type, SaoType::kLive);
  EXPECT_EQ(sub.label, "LIVE subanalysis");
  // FIX,,21,32 then FREE,22: components 3 (node 2 X) and 7 (node 3 Y) fixed, 4 freed.
  ASSERT_EQ(sub.fixity.size(), 3U);
  EXPECT_EQ(sub.fixity[0].component, 3);
  EXPECT_EQ(sub.fixity[0].code, Constraint::kFixed);
  EXPECT_EQ(sub.fixity[1].component, 7);
  EXPECT_EQ(sub.fixity[2].component, 4);
  EXPECT_EQ(sub.fixity[2].code, Constraint::kFree);
  // MOVE,3,1,1,0.5: node 3 X, ramped over λ.
  ASSERT_EQ(sub.motions.size(), 1U);
  EXPECT_EQ(sub.motions[0].component, 6);
  EXPECT_EQ(sub.motions[0].ramp, Ramp::kUp);
  EXPECT_EQ(sub.motions[0].amplitude, 0.5);
  // LOAD set 1 at node 2: the second record replaces the first (X 4, Y 0 dropped); set 2 at
  // nodes 1 and 3 (NINC 2), Y only.
  ASSERT_EQ(sub.loads.size(), 3U);
  EXPECT_EQ(sub.loads[0].component, 3);
  EXPECT_EQ(sub.loads[0].value, 4.0);
  EXPECT_EQ(sub.loads[1].component, 1);
  EXPECT_EQ(sub.loads[1].set, 1);
  EXPECT_EQ(sub.loads[2].component, 7);
  // LVAR,1,-1,0,1: sets up, down, held; gravity up (JDLI 1).
  EXPECT_EQ(sub.variation.sets[0], Ramp::kUp);
  EXPECT_EQ(sub.variation.sets[1], Ramp::kDown);
  EXPECT_EQ(sub.variation.sets[2], Ramp::kHold);
  EXPECT_EQ(sub.variation.gravity, Ramp::kUp);
}

TEST(SubanalysisBuilder, TimeDomainVariationCodesAreTimeFunctions) {
  auto c = VCase("DYN\nTIME,0.01,1\nMOVE,3,1,1,0.5\nLOAD,1,1,0,0,2\nLVAR,1\nINIT,0,1,0,2\n");
  ASSERT_TRUE(c->built);
  Subanalysis sub;
  std::vector<std::string> messages;
  ASSERT_TRUE(Build(*c, 0, &sub, &messages)) << JoinLines(messages);
  ASSERT_EQ(sub.motions.size(), 1U);
  EXPECT_EQ(sub.motions[0].time_function, 0);  // TFUN 1 is the model's first
  EXPECT_EQ(sub.variation.set_time_functions[0], 0);
  EXPECT_EQ(sub.variation.gravity, Ramp::kHold);
  ASSERT_EQ(sub.initial_velocities.size(), 1U);
  EXPECT_FALSE(sub.initial_velocities[0].all_nodes);
  EXPECT_EQ(sub.initial_velocities[0].first, 1);
  EXPECT_EQ(sub.initial_velocities[0].last, 1);
  ASSERT_TRUE(sub.time);
  EXPECT_EQ(sub.time->tmax, 1.0);
  EXPECT_FALSE(sub.time->dt.estimate);
}

TEST(SubanalysisBuilder, DerrIsReadOppositelyInStaticsAndDyn) {
  // SOLU note 2: DERR > 0 is the RMS in the statics and relative to the increment in DYN.
  auto c =
      VCase("DEAD\nSOLU,,,-0.01,0.002,,,,,,,-1\nDYN\nTIME,0.01,1\nSOLU,RFB,,-1,0.002,,,,,,,3\n");
  ASSERT_TRUE(c->built);
  Subanalysis dead;
  Subanalysis dyn;
  std::vector<std::string> messages;
  ASSERT_TRUE(Build(*c, 0, &dead, &messages)) << JoinLines(messages);
  ASSERT_TRUE(Build(*c, 1, &dyn, &messages)) << JoinLines(messages);
  EXPECT_EQ(dead.solution.displacement_norm, DisplacementNormForm::kRms);
  EXPECT_EQ(dyn.solution.displacement_norm, DisplacementNormForm::kRelativeToIncrement);
  EXPECT_EQ(dead.solution.residual_norm, ResidualNormForm::kRmsAllComponents);
  EXPECT_EQ(dead.solution.residual_tolerance, 0.01);
  EXPECT_EQ(dead.solution.step_growth, StepGrowth::kForced);
  const solve::DynamicOptions o = solve::DynamicOptions::FromSubanalysis(dyn);
  EXPECT_EQ(o.method, solve::DynamicMethod::kNewmarkRfb);
  EXPECT_EQ(o.displacement_tolerance, 0.002);
  EXPECT_EQ(o.displacement_norm, DisplacementNormForm::kRelativeToIncrement);
  EXPECT_EQ(o.residual_norm, ResidualNormForm::kRmsAllComponents);
  EXPECT_EQ(o.residual_tolerance, 1.0);
  EXPECT_EQ(o.step_growth, StepGrowth::kAfterGoodSteps);
  EXPECT_EQ(o.good_steps_before_growth, 3);
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  solve::DynamicOptions zero = o;
  zero.displacement_tolerance = 0.0;
  EXPECT_FALSE(zero.IsValid(&why));
  EXPECT_EQ(why, "DERR must not be 0, got 0");
}

TEST(SubanalysisBuilder, ErrorsNameTheRecordAndWord) {
  auto c = VCase("DYN\nTIME,0.01,1\nMOVE,5,1\nLVAR,7\nSBUO,2,1\nIMPA,9,1\n");
  ASSERT_TRUE(c->built);
  Subanalysis sub;
  std::vector<std::string> messages;
  deck::Diagnostics diags("t.sdn");
  EXPECT_FALSE(Build(*c, 0, &sub, &messages, &diags));
  // IMPA is checked first (the stepper's order): the force model's records are not reached.
  EXPECT_EQ(JoinLines(messages),
            "DYN subanalysis, IMPA record 1, word 2 (IMPNOB): node 9 is not defined (PROB "
            "declares 3 nodes)\n");
  EXPECT_EQ(diags.FormatAll(),
            "t.sdn:20:6: error: DYN subanalysis, IMPA record 1, word 2 (IMPNOB): node 9 is not "
            "defined (PROB declares 3 nodes)\n");
  auto d = VCase("DYN\nTIME,0.01,1\nMOVE,5,1\nLVAR,7\n");
  ASSERT_TRUE(d->built);
  messages.clear();
  EXPECT_FALSE(Build(*d, 0, &sub, &messages));
  EXPECT_EQ(JoinLines(messages),
            "DYN subanalysis, MOVE record 1, word 2 (INOD): node 5 is not defined (PROB declares "
            "3 nodes)\n"
            "DYN subanalysis, LVAR record, word 2 (ILF(1)): time function 7 is not defined by a "
            "TFUN record\n");
}

TEST(SubanalysisBuilder, FixFreeAndMoveOfASlaveAreErrors) {
  // 7.1.2 and 7.1.3: "Do not FIX (FREE) any components of a slave node."
  auto c = test_support::LoadDeck(
      "BUOY;\nPROB;7,3,-2\nFLUI;0,1\nMATE;1,,.1,.5,W9,1.E4,1\nBODY;1,,500,4\nNODE\n"
      "1,,0,-100,0,1,1,1\n2,,100,-80\n3,,200,-60\n4,,300,-2\n5,,0,0,0\n6,,298,-4,0,4,4,4\n"
      "7,,302,-4,0,4,4,4\nELEM\n1,1,2,,1\n3,3,6,,1\nBLOC;1,4\n"
      "DEAD\nFIX,1,62\nFREE,71\nMOVE,6,1,1,0.5\nEND\n",
      true);
  ASSERT_TRUE(c->built);
  Subanalysis sub;
  std::vector<std::string> messages;
  deck::Diagnostics diags("t.sdn");
  EXPECT_FALSE(Build(*c, 0, &sub, &messages, &diags));
  EXPECT_EQ(diags.FormatAll(),
            "t.sdn:19:7: error: DEAD subanalysis, FIX record 1, word 3 (CODE): node 6 is a slave "
            "of node 4: its components follow its body, and cannot be fixed\n"
            "t.sdn:20:6: error: DEAD subanalysis, FREE record 1, word 2 (CODE): node 7 is a slave "
            "of node 4: its components follow its body, and cannot be freed\n"
            "t.sdn:21:6: error: DEAD subanalysis, MOVE record 1, word 2 (INOD): node 6 is a slave "
            "of node 4: its position follows its body; MOVE the body's nodes 4 and 5 instead\n");
}

TEST(SubanalysisBuilder, UnsupportedRecordsAreNamedOnce) {
  auto c = VCase("TSSS\nTIME,0.1,0.2\nSURF,2,45\nWIND,3,0\n");
  ASSERT_TRUE(c->built);
  Subanalysis sub;
  std::vector<std::string> messages;
  EXPECT_FALSE(Build(*c, 0, &sub, &messages));
  EXPECT_EQ(JoinLines(messages),
            "SURF record (line 17): surface currents in TSSS are not supported yet (LIVE runs "
            "them)\n"
            "WIND record (line 18): surface winds in TSSS are not supported yet (LIVE runs "
            "them)\n");
  EXPECT_EQ(JoinLines(UnsupportedRecords(c->model(), c->sao(0), nullptr)), JoinLines(messages));
}

TEST(SubanalysisBuilder, OptionsNeedNoModel) {
  auto c = VCase("MODE\nMSOL,1,-3\n");
  ASSERT_TRUE(c->built);
  const Subanalysis sub = SubanalysisOptions(c->sao(0), "run_mode");
  EXPECT_EQ(sub.type, SaoType::kMode);
  EXPECT_EQ(sub.label, "run_mode");
  EXPECT_EQ(sub.mode.order, ModeOrder::kAsCalculated);
  EXPECT_EQ(sub.mode.print_count, 3);
  EXPECT_TRUE(sub.mode.write_file);
  const Subanalysis empty = EmptySubanalysis(SaoType::kDyn);
  EXPECT_EQ(empty.method, SolutionMethod::kDim);
  EXPECT_EQ(empty.label, "DYN subanalysis");
  EXPECT_EQ(empty.variation.gravity, Ramp::kHold);
}

}  // namespace
}  // namespace seadyn::model
