// Tests of the subanalysis option records (sao_records.h): word mapping and defaults of every
// record, the records each SAO type accepts, KEEP, the FREQ levels and HEAD/RAND/REGU/DONE
// nesting, CHEK requests, and exact message texts.

#include "seadyn/deck/sao_records.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace seadyn::deck {
namespace {

// A raw record from comma-separated words, as the tokenizer would give it: `a,,b` has an empty
// word 2, `W<n>` moves to word position n (`OUTP,W3,1` puts 1 at word 3), 'x' is a string
// word. Word columns are their 1-based offsets in `text`.
RawRecord Rec(std::string_view text, int line = 2) {
  RawRecord r;
  r.pos = {line, 1};
  int position = 1;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string_view::npos) end = text.size();
    std::string tok(text.substr(start, end - start));
    Word w;
    w.pos = {line, static_cast<int>(start) + 1};
    if (position > 1 && tok.size() > 1 && (tok[0] == 'W' || tok[0] == 'w') &&
        tok.find_first_not_of("0123456789", 1) == std::string::npos) {
      position = std::atoi(tok.c_str() + 1);
      start = end + 1;
      continue;
    }
    w.position = position++;
    if (tok.empty()) {
      w.kind = WordKind::kNumber;
    } else if (tok.front() == '\'') {
      w.kind = WordKind::kString;
      w.text = tok.substr(1, tok.size() - 2);
    } else {
      char* rest = nullptr;
      const double v = std::strtod(tok.c_str(), &rest);
      w.text = tok;
      if (rest != nullptr && *rest == '\0') {
        w.kind = WordKind::kNumber;
        w.number = v;
      } else {
        w.kind = WordKind::kAlpha;
      }
    }
    r.words.push_back(std::move(w));
    start = end + 1;
  }
  return r;
}

// Parses `lines` (line 2, 3, ...) as the records of an SAO whose flag is on line 1.
Sao ParseSao(SaoType type, const std::vector<std::string>& lines, Diagnostics* d,
             const Sao* previous = nullptr) {
  SaoParser p(type, {1, 1}, previous, d);
  int line = 2;
  for (const std::string& l : lines) p.Add(Rec(l, line++));
  return p.Finish();
}

// "error: ..." / "warning: ..." lines.
std::vector<std::string> Msgs(const Diagnostics& d) {
  std::vector<std::string> out;
  for (const Diagnostic& g : d.all()) {
    out.push_back(std::string(g.severity == Severity::kError ? "error: " : "warning: ") +
                  g.message);
  }
  return out;
}

using Lines = std::vector<std::string>;
using Expect = std::vector<std::string>;

// ---------------------------------------------------------------------------------------------

TEST(SaoRecordsFlags, MatchFirstFourCharactersAndExactThreeLetterFlags) {
  EXPECT_EQ(MatchSaoFlag("DEAD"), SaoFlag::kDead);
  EXPECT_EQ(MatchSaoFlag("deadload"), SaoFlag::kDead);
  EXPECT_EQ(MatchSaoFlag("LIVE"), SaoFlag::kLive);
  EXPECT_EQ(MatchSaoFlag("TSSS"), SaoFlag::kTsss);
  EXPECT_EQ(MatchSaoFlag("DYN"), SaoFlag::kDyn);
  EXPECT_EQ(MatchSaoFlag("DYNAMIC"), std::nullopt);
  EXPECT_EQ(MatchSaoFlag("FREQUENCY"), SaoFlag::kFreq);
  EXPECT_EQ(MatchSaoFlag("MODE"), SaoFlag::kMode);
  EXPECT_EQ(MatchSaoFlag("CHEK"), SaoFlag::kChek);
  EXPECT_EQ(MatchSaoFlag("END"), SaoFlag::kEnd);
  EXPECT_EQ(MatchSaoFlag("ENDS"), std::nullopt);
  EXPECT_EQ(MatchSaoFlag("new"), SaoFlag::kNew);
  EXPECT_EQ(MatchSaoFlag("SOLU"), std::nullopt);
  EXPECT_EQ(MatchSaoFlag("DEA"), std::nullopt);
  EXPECT_EQ(ToSaoType(SaoFlag::kFreq), SaoType::kFreq);
  EXPECT_EQ(ToSaoType(SaoFlag::kEnd), std::nullopt);
  EXPECT_EQ(ToSaoType(SaoFlag::kNew), std::nullopt);
  EXPECT_EQ(Keyword(SaoType::kDyn), "DYN");
  EXPECT_EQ(Keyword(SaoType::kChek), "CHEK");
  EXPECT_EQ(Keyword(SaoFlag::kNew), "NEW");
  EXPECT_EQ(Keyword(SolutionMethod::kVrr), "VRR");
  EXPECT_EQ(DefaultMethod(SaoType::kDyn), SolutionMethod::kDim);
  EXPECT_EQ(DefaultMethod(SaoType::kTsss), SolutionMethod::kMnr);
  EXPECT_TRUE(IsTimeDomain(SaoType::kTsss));
  EXPECT_FALSE(IsTimeDomain(SaoType::kLive));
  EXPECT_EQ(RampOf(-1), Ramp::kDown);
  EXPECT_EQ(RampOf(0), Ramp::kHold);
  EXPECT_EQ(RampOf(1), Ramp::kUp);
}

// ---------------------------------------------------------------------------------------------
// 7.1 records

TEST(SaoRecordsCurr, WordsAndDefaults) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kLive, {"CURR,1"}, &d);
  ASSERT_TRUE(s.curr);
  EXPECT_EQ(s.curr->flow_field, 1);
  EXPECT_FALSE(s.curr->evaluate_once);
  EXPECT_DOUBLE_EQ(s.curr->scale, 1.0);
  EXPECT_EQ(s.curr->variation, 0);
  EXPECT_EQ(s.curr->raw.pos.line, 2);

  s = ParseSao(SaoType::kLive, {"CURR,1,1,1"}, &d);
  EXPECT_EQ(s.curr->variation, 1);
  s = ParseSao(SaoType::kDyn, {"CURR,-2,.5,3", "TIME,,10"}, &d);
  EXPECT_EQ(s.curr->flow_field, 2);
  EXPECT_TRUE(s.curr->evaluate_once);
  EXPECT_DOUBLE_EQ(s.curr->scale, 0.5);
  EXPECT_EQ(s.curr->variation, 3);
  EXPECT_EQ(Msgs(d), Expect{});
}

TEST(SaoRecordsCurr, VariationCodesDependOnTheSaoType) {
  Diagnostics d;
  ParseSao(SaoType::kLive, {"CURR,1,1,2"}, &d);
  ParseSao(SaoType::kDyn, {"CURR,1,1,-1", "TIME,,10"}, &d);
  EXPECT_EQ(Msgs(d),
            (Expect{"error: LIVE subanalysis, CURR record 1, word 4 (NFLVRY): variation code 2 is "
                    "not allowed in a LIVE subanalysis (expected -1, 0 or 1, section 7.1.1)",
                    "error: DYN subanalysis, CURR record 1, word 4 (NFLVRY): variation code -1 is "
                    "not allowed in a DYN subanalysis (expected 0 or a TFUN function number n > "
                    "0, section 7.1.1)"}));
}

TEST(SaoRecordsCurr, Table81HasAFifthWord) {
  // Table 8-1 writes CURR,1,1,,1: CURR has four words (7.1.1), so word 5 is reported.
  Diagnostics d;
  ParseSao(SaoType::kLive, {"CURR,1,1,,1"}, &d);
  EXPECT_EQ(Msgs(d), Expect{"error: LIVE subanalysis, CURR record 1, word 5: unexpected '1' "
                            "(this record has 4 words)"});
  EXPECT_EQ(d.all()[0].pos.column, 11);
}

TEST(SaoRecordsFix, CodesAndLists) {
  Diagnostics d;
  Sao s =
      ParseSao(SaoType::kDyn, {"FIX,1,41", "FREE,101", "FREE,11,12", "FIX,,13,22", "TIME,,10"}, &d);
  EXPECT_EQ(Msgs(d), Expect{});
  ASSERT_EQ(s.fixity.size(), 4u);
  EXPECT_EQ(s.fixity[0].code, FixCode::kFixed);
  ASSERT_EQ(s.fixity[0].components.size(), 1u);
  EXPECT_EQ(s.fixity[0].components[0].node, 4);
  EXPECT_EQ(s.fixity[0].components[0].direction, 1);
  EXPECT_EQ(s.fixity[1].code, FixCode::kFree);
  EXPECT_EQ(s.fixity[1].components[0].node, 10);
  EXPECT_EQ(s.fixity[1].components[0].code(), 101);
  ASSERT_EQ(s.fixity[2].components.size(), 2u);
  EXPECT_EQ(s.fixity[2].components[1].node, 1);
  EXPECT_EQ(s.fixity[2].components[1].direction, 2);
  EXPECT_EQ(s.fixity[3].code, FixCode::kFixed);  // ICODE default 1
  EXPECT_EQ(s.fixity[3].components[1].code(), 22);

  s = ParseSao(SaoType::kLive, {"FIX,2,11", "FIX,3,11"}, &d);
  EXPECT_EQ(s.fixity[0].code, FixCode::kPayout);
  EXPECT_EQ(s.fixity[1].code, FixCode::kPermanent);
}

TEST(SaoRecordsFix, LongListsAreAccepted) {
  // The manual's 98 (FIX) and 99 (FREE) entries are FORTRAN array limits.
  std::string fix = "FIX,1", free = "FREE";
  for (int n = 1; n <= 150; ++n) {
    fix += "," + std::to_string(n * 10 + 3);
    free += "," + std::to_string(n * 10 + 1);
  }
  Diagnostics d;
  Sao s = ParseSao(SaoType::kLive, {fix, free}, &d);
  EXPECT_EQ(Msgs(d), Expect{});
  EXPECT_EQ(s.fixity[0].components.size(), 150u);
  EXPECT_EQ(s.fixity[1].components.size(), 150u);
  EXPECT_EQ(s.fixity[1].components[149].node, 150);
}

TEST(SaoRecordsFix, BadCodes) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kLive, {"FIX,4,11", "FIX,1,40,14,3,-12,1.5", "FREE,,21", "FREE"}, &d);
  EXPECT_EQ(Msgs(d),
            (Expect{"error: LIVE subanalysis, FIX record 1, word 2 (ICODE): invalid constraint "
                    "code 4 (expected 1, 2 or 3)",
                    "error: LIVE subanalysis, FIX record 2, word 3 (CODE): invalid node component "
                    "code 40: component 0 is not 1 (X), 2 (Y) or 3 (Z)",
                    "error: LIVE subanalysis, FIX record 2, word 4 (CODE): invalid node component "
                    "code 14: component 4 is not 1 (X), 2 (Y) or 3 (Z)",
                    "error: LIVE subanalysis, FIX record 2, word 5 (CODE): invalid node component "
                    "code 3: node 0",
                    "error: LIVE subanalysis, FIX record 2, word 6 (CODE): invalid node component "
                    "code -12 (expected NODE*10+I with NODE >= 1 and I = 1, 2 or 3)",
                    "error: LIVE subanalysis, FIX record 2, word 7 (CODE): expected an integer, "
                    "found '1.5'",
                    "error: LIVE subanalysis, FREE record 1, word 2 (CODE): expected a node "
                    "component code NODE*10+I, found nothing",
                    "warning: LIVE subanalysis, FREE record 2, word 2 (CODE): no node component "
                    "codes given"}));
  EXPECT_EQ(s.fixity.size(), 4u);  // kept, with their good entries
  EXPECT_EQ(s.fixity[2].components.size(), 1u);
}

TEST(SaoRecordsLoad, WordsAndDefaults) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kLive,
                   {"LOAD,1,.115,-.0265,,1", "LOAD,,,1000,,10", "LOAD,3,1,2,3,5,9,2"}, &d);
  EXPECT_EQ(Msgs(d), Expect{});
  ASSERT_EQ(s.load.size(), 3u);
  EXPECT_EQ(s.load[0].load_set, 1);
  EXPECT_DOUBLE_EQ(s.load[0].force[0], 0.115);
  EXPECT_DOUBLE_EQ(s.load[0].force[1], -0.0265);
  EXPECT_DOUBLE_EQ(s.load[0].force[2], 0.0);
  EXPECT_EQ(s.load[0].first, 1);
  EXPECT_EQ(s.load[0].last, 1);
  EXPECT_EQ(s.load[0].increment, 1);
  EXPECT_EQ(s.load[1].load_set, 1);  // LSET default
  EXPECT_DOUBLE_EQ(s.load[1].force[1], 1000.0);
  EXPECT_EQ(s.load[1].first, 10);
  EXPECT_EQ(s.load[2].load_set, 3);
  EXPECT_EQ(s.load[2].first, 5);
  EXPECT_EQ(s.load[2].last, 9);
  EXPECT_EQ(s.load[2].increment, 2);
}

TEST(SaoRecordsLoad, Errors) {
  Diagnostics d;
  ParseSao(SaoType::kDead, {"LOAD,4,1,,,3", "LOAD,1,1", "LOAD,1,1,,,5,3", "LOAD,1,1,,,5,9,-1"}, &d);
  EXPECT_EQ(Msgs(d),
            (Expect{"error: DEAD subanalysis, LOAD record 1, word 2 (LSET): invalid load set 4 "
                    "(expected 1, 2 or 3)",
                    "error: DEAD subanalysis, LOAD record 2, word 6 (NBEG): the begin node must "
                    "be given (section 7.1.7 note 2)",
                    "error: DEAD subanalysis, LOAD record 3, word 7 (NEND): the end node 3 is "
                    "less than the begin node NBEG 5",
                    "error: DEAD subanalysis, LOAD record 4, word 8 (NINC): expected a positive "
                    "node increment, found -1"}));
}

TEST(SaoRecordsLvar, WordsAndTypeDependentCodes) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kLive, {"LVAR,W5,1"}, &d);
  ASSERT_TRUE(s.lvar);
  EXPECT_EQ(s.lvar->gravity, 1);
  EXPECT_EQ(s.lvar->load_set, (std::array<int, 3>{0, 0, 0}));
  s = ParseSao(SaoType::kLive, {"LVAR,1,0,-1"}, &d);
  EXPECT_EQ(s.lvar->load_set, (std::array<int, 3>{1, 0, -1}));
  s = ParseSao(SaoType::kDyn, {"LVAR,2,,1", "TIME,,1"}, &d);
  EXPECT_EQ(s.lvar->load_set, (std::array<int, 3>{2, 0, 1}));
  EXPECT_EQ(Msgs(d), Expect{});

  ParseSao(SaoType::kDead, {"LVAR,2"}, &d);
  ParseSao(SaoType::kTsss, {"LVAR,,-1,,1", "TIME,,1"}, &d);
  ParseSao(SaoType::kLive, {"LVAR,W5,2"}, &d);
  EXPECT_EQ(Msgs(d),
            (Expect{"error: DEAD subanalysis, LVAR record 1, word 2 (ILF(1)): variation code 2 "
                    "is not allowed in a DEAD subanalysis (expected -1, 0 or 1, section 7.1.8)",
                    "error: TSSS subanalysis, LVAR record 1, word 3 (ILF(2)): variation code -1 "
                    "is not allowed in a TSSS subanalysis (expected 0 or a TFUN function number "
                    "n > 0, section 7.1.8)",
                    "warning: TSSS subanalysis, LVAR record 1, word 5 (JDLI): ignored: the "
                    "gravity variation code is used by LIVE subanalyses only (section 7.1.8 note "
                    "2)",
                    "error: LIVE subanalysis, LVAR record 1, word 5 (JDLI): invalid gravity "
                    "variation code 2 (expected -1, 0 or 1)"}));
}

TEST(SaoRecordsMove, Table84AndTable88) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kDyn,
                   {"MOVE,11,2,1,-212.8,W9,2,2,212.8", "MOVE,5,2,,1,1,W9,1", "TIME,,30"}, &d);
  EXPECT_EQ(Msgs(d), Expect{});
  ASSERT_EQ(s.move.size(), 2u);
  const MoveRecord& a = s.move[0];
  EXPECT_EQ(a.node, 11);
  EXPECT_EQ(a.components[0].motion, MotionCode::kVelocity);
  EXPECT_EQ(a.components[0].variation, 1);
  EXPECT_DOUBLE_EQ(a.components[0].amplitude, -212.8);
  EXPECT_EQ(a.components[1].motion, MotionCode::kNone);
  EXPECT_EQ(a.components[2].motion, MotionCode::kVelocity);
  EXPECT_EQ(a.components[2].variation, 2);
  EXPECT_DOUBLE_EQ(a.components[2].amplitude, 212.8);
  const MoveRecord& b = s.move[1];
  EXPECT_EQ(b.node, 5);
  EXPECT_EQ(b.components[0].motion, MotionCode::kVelocity);
  EXPECT_EQ(b.components[0].variation, 0);
  EXPECT_DOUBLE_EQ(b.components[0].amplitude, 1.0);
  EXPECT_EQ(b.components[1].motion, MotionCode::kDisplacement);
  EXPECT_EQ(b.components[2].motion, MotionCode::kDisplacement);
  EXPECT_DOUBLE_EQ(b.components[2].amplitude, 0.0);
}

TEST(SaoRecordsMove, Table86Live) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kLive, {"SOLU,VRR", "MOVE,1,1,1,4,1,1,-2"}, &d);
  EXPECT_EQ(Msgs(d), Expect{});
  EXPECT_EQ(s.move[0].components[0].motion, MotionCode::kDisplacement);
  EXPECT_EQ(s.move[0].components[0].variation, 1);
  EXPECT_DOUBLE_EQ(s.move[0].components[0].amplitude, 4.0);
  EXPECT_DOUBLE_EQ(s.move[0].components[1].amplitude, -2.0);
}

TEST(SaoRecordsMove, Errors) {
  Diagnostics d;
  ParseSao(SaoType::kLive, {"MOVE,1,2", "MOVE,1,4", "MOVE,,1", "MOVE,1,1,2"}, &d);
  ParseSao(SaoType::kMode, {"MOVE,3,3"}, &d);
  ParseSao(SaoType::kDyn, {"MOVE,1,1,-1", "TIME,,1"}, &d);
  EXPECT_EQ(
      Msgs(d),
      (Expect{"error: LIVE subanalysis, MOVE record 1, word 3 (MC(1)): motion code 2 (velocity) "
              "is not allowed in a LIVE subanalysis (expected 0 or 1; velocity and acceleration "
              "are for DYN and TSSS, section 7.1.9)",
              "error: LIVE subanalysis, MOVE record 2, word 3 (MC(1)): invalid motion code 4 "
              "(expected 0, 1, 2 or 3)",
              "error: LIVE subanalysis, MOVE record 3, word 2 (INOD): the node to be moved must "
              "be given",
              "error: LIVE subanalysis, MOVE record 4, word 4 (MVC(1)): variation code 2 is not "
              "allowed in a LIVE subanalysis (expected 0 or 1, section 7.1.9)",
              "error: MODE subanalysis, MOVE record 1, word 3 (MC(1)): motion code 3 "
              "(acceleration) is not allowed in a MODE subanalysis (expected 0 or 1; velocity "
              "and acceleration are for DYN and TSSS, section 7.1.9)",
              "error: DYN subanalysis, MOVE record 1, word 4 (MVC(1)): variation code -1 is not "
              "allowed in a DYN subanalysis (expected 0 or a TFUN function number n > 0, section "
              "7.1.9)"}));
}

TEST(SaoRecordsOutp, Words) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kDyn, {"OUTP,W3,1", "TIME,,1"}, &d);
  EXPECT_EQ(s.outp->print_steps, 0);
  EXPECT_DOUBLE_EQ(s.outp->interval, 1.0);
  s = ParseSao(SaoType::kLive, {"OUTP,5,,3,1"}, &d);
  EXPECT_EQ(s.outp->print_steps, 5);
  EXPECT_DOUBLE_EQ(s.outp->interval, 0.0);
  EXPECT_EQ(s.outp->debug, 3);
  EXPECT_TRUE(s.outp->list_fixity);
  EXPECT_EQ(Msgs(d), Expect{});
  ParseSao(SaoType::kLive, {"OUTP,-1,-2"}, &d);
  EXPECT_EQ(Msgs(d), (Expect{"error: LIVE subanalysis, OUTP record 1, word 2 (NIPR): expected a "
                             "number >= 0, found -1",
                             "error: LIVE subanalysis, OUTP record 1, word 3 (DTOUT): expected "
                             "an output interval >= 0, found -2"}));
}

TEST(SaoRecordsPayo, Table88) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kDyn, {"PAYO,5,4,2,5000,1,1", "TIME,.5,3600"}, &d);
  EXPECT_EQ(Msgs(d), Expect{});
  ASSERT_EQ(s.payo.size(), 1u);
  const PayoRecord& p = s.payo[0];
  EXPECT_EQ(p.node, 5);
  EXPECT_EQ(p.element, 4);
  EXPECT_DOUBLE_EQ(p.rate, 2.0);
  EXPECT_DOUBLE_EQ(p.mitosis_length, 5000.0);
  EXPECT_EQ(p.grow, 1);
  EXPECT_EQ(p.shrink, 1);
  EXPECT_EQ(p.element_increment, 1);
  EXPECT_EQ(p.time_function, 0);
  s = ParseSao(SaoType::kTsss, {"PAYO,5,4,-2,,,3,-1,2", "TIME,100,4000"}, &d);
  EXPECT_DOUBLE_EQ(s.payo[0].rate, -2.0);
  EXPECT_EQ(s.payo[0].shrink, 3);
  EXPECT_EQ(s.payo[0].element_increment, -1);
  EXPECT_EQ(s.payo[0].time_function, 2);
  EXPECT_EQ(Msgs(d), Expect{});
  ParseSao(SaoType::kDyn, {"PAYO,5,,1,-3", "TIME,,1"}, &d);
  EXPECT_EQ(Msgs(d),
            (Expect{"error: DYN subanalysis, PAYO record 1, word 3 (JPELT): the payout element "
                    "must be given",
                    "error: DYN subanalysis, PAYO record 1, word 5 (AMAXL): expected a mitosis "
                    "length >= 0, found -3"}));
}

TEST(SaoRecordsSave, Words) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kDead, {"SOLU,,.01", "SAVE,-1"}, &d);
  EXPECT_EQ(s.save->mode, SaveMode::kRewind);
  EXPECT_EQ(s.save->every, 1);
  s = ParseSao(SaoType::kDyn, {"SAVE,3,10,1", "TIME,,100"}, &d);
  EXPECT_EQ(s.save->mode, SaveMode::kExtend);
  EXPECT_EQ(s.save->every, 3);
  EXPECT_DOUBLE_EQ(s.save->interval, 10.0);
  EXPECT_TRUE(s.save->suppress_extra_output);
  s = ParseSao(SaoType::kLive, {"SAVE"}, &d);
  EXPECT_EQ(s.save->mode, SaveMode::kNone);
  EXPECT_EQ(Msgs(d), Expect{});
  ParseSao(SaoType::kLive, {"SAVE,1,5"}, &d);
  EXPECT_EQ(Msgs(d), Expect{"warning: LIVE subanalysis, SAVE record 1, word 3 (DTRSRT): "
                            "ignored: the save time interval is used by DYN and TSSS only "
                            "(section 7.1.12)"});
}

TEST(SaoRecordsSolu, DefaultsAndExamples) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kDead, {"SOLU,,.001"}, &d);
  ASSERT_TRUE(s.solu);
  EXPECT_EQ(s.solu->method, std::nullopt);
  EXPECT_EQ(s.method, SolutionMethod::kMnr);
  EXPECT_EQ(s.solu->dmu, 0.001);
  EXPECT_DOUBLE_EQ(s.solu->rerr, 0.001);
  EXPECT_DOUBLE_EQ(s.solu->derr, 0.001);
  EXPECT_EQ(s.solu->dalpha, std::nullopt);
  EXPECT_EQ(s.solu->dbeta, std::nullopt);
  EXPECT_DOUBLE_EQ(s.solu->search_factor, 0.0);
  EXPECT_DOUBLE_EQ(s.solu->parmt, 0.5);
  EXPECT_DOUBLE_EQ(s.solu->ceps, 0.0001);
  EXPECT_EQ(s.solu->nup, 0);
  EXPECT_EQ(s.solu->jmpdt, 2);
  EXPECT_EQ(s.solu->lmiter, 200);
  EXPECT_EQ(s.solu->konvrt, 3);
  EXPECT_EQ(s.solu->kt_update_steps, 5);
  EXPECT_EQ(s.solu->kt_alternating_trials, 2);

  s = ParseSao(SaoType::kLive, {"SOLU,RFB"}, &d);
  EXPECT_EQ(s.solu->method, SolutionMethod::kRfb);
  EXPECT_EQ(s.method, SolutionMethod::kRfb);
  s = ParseSao(SaoType::kLive, {"SOLU,vrr"}, &d);
  EXPECT_EQ(s.method, SolutionMethod::kVrr);
  s = ParseSao(SaoType::kDyn, {"SOLU,W12,-1", "TIME,.5,3600"}, &d);
  EXPECT_EQ(s.method, SolutionMethod::kDim);
  EXPECT_EQ(s.solu->jmpdt, -1);
  s = ParseSao(SaoType::kDyn, {"SOLU,RFB", "TIME,.5,3600"}, &d);  // implicit Newmark
  EXPECT_EQ(s.method, SolutionMethod::kRfb);
  s = ParseSao(SaoType::kTsss, {"SOLU,VRR", "TIME,100,4000"}, &d);
  EXPECT_EQ(s.method, SolutionMethod::kVrr);
  s = ParseSao(SaoType::kLive, {}, &d);
  EXPECT_EQ(s.method, SolutionMethod::kMnr);
  s = ParseSao(SaoType::kDyn, {"TIME,,1"}, &d);
  EXPECT_EQ(s.method, SolutionMethod::kDim);
  EXPECT_EQ(Msgs(d), Expect{});
}

TEST(SaoRecordsSolu, AllWords) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kLive, {"SOLU,SLI,0,-.01,-.02,2,3,-1,.7,0,1,4,50,6,310"}, &d);
  EXPECT_EQ(Msgs(d), Expect{});
  const SoluRecord& u = *s.solu;
  EXPECT_EQ(u.method, SolutionMethod::kSli);
  EXPECT_EQ(u.dmu, 0.0);  // an explicit zero is kept
  EXPECT_DOUBLE_EQ(u.rerr, -0.01);
  EXPECT_DOUBLE_EQ(u.derr, -0.02);
  EXPECT_EQ(u.dalpha, 2.0);
  EXPECT_EQ(u.dbeta, 3.0);
  EXPECT_DOUBLE_EQ(u.search_factor, -1.0);
  EXPECT_DOUBLE_EQ(u.parmt, 0.7);
  EXPECT_DOUBLE_EQ(u.ceps, 0.0);  // explicit 0: no drag amplification
  EXPECT_EQ(u.nup, 1);
  EXPECT_EQ(u.jmpdt, 4);
  EXPECT_EQ(u.lmiter, 50);
  EXPECT_EQ(u.konvrt, 6);
  EXPECT_EQ(u.kt_update_steps, 10);
  EXPECT_EQ(u.kt_alternating_trials, 3);
  s = ParseSao(SaoType::kLive, {"SOLU,W10,-.5"}, &d);
  EXPECT_DOUBLE_EQ(s.solu->ceps, -0.5);
  s = ParseSao(SaoType::kLive, {"SOLU,W15,1207"}, &d);
  EXPECT_EQ(s.solu->kt_update_steps, 7);
  EXPECT_EQ(s.solu->kt_alternating_trials, 12);
}

TEST(SaoRecordsSolu, Errors) {
  Diagnostics d;
  ParseSao(SaoType::kDead, {"SOLU,MNX"}, &d);
  ParseSao(SaoType::kDead, {"SOLU,DIM"}, &d);
  ParseSao(SaoType::kFreq, {"SOLU,DIM", "SPEC,1,1,.1,.2,2"}, &d);
  ParseSao(SaoType::kDyn, {"SOLU,VRR", "TIME,,1"}, &d);
  ParseSao(SaoType::kDyn, {"SOLU,NEWT", "TIME,,1"}, &d);
  ParseSao(SaoType::kLive, {"SOLU,1"}, &d);
  ParseSao(SaoType::kLive, {"SOLU,W13,-5,-1,-7"}, &d);
  ParseSao(SaoType::kLive, {"SOLU,W16,1"}, &d);
  EXPECT_EQ(
      Msgs(d),
      (Expect{"error: DEAD subanalysis, SOLU record 1, word 2 (SOPTN): unknown solution method "
              "'MNX' (expected MNR, SLI, RFB, VRS or VRR)",
              "error: DEAD subanalysis, SOLU record 1, word 2 (SOPTN): solution method DIM is "
              "not allowed in a DEAD subanalysis (dynamic only, section 7.1.14; expected MNR, "
              "SLI, RFB, VRS or VRR)",
              "error: FREQ subanalysis, SOLU record 1, word 2 (SOPTN): solution method DIM is "
              "not allowed in a FREQ subanalysis (dynamic only, section 7.1.14; expected MNR, "
              "SLI, RFB, VRS or VRR)",
              "warning: FREQ subanalysis: no HEAD record, so no responses are calculated "
              "(section 7.3.5)",
              "error: DYN subanalysis, SOLU record 1, word 2 (SOPTN): solution method VRR is not "
              "allowed in a DYN subanalysis (static only, section 7.1.14; expected DIM or RFB)",
              "error: DYN subanalysis, SOLU record 1, word 2 (SOPTN): unknown solution method "
              "'NEWT' (expected DIM or RFB)",
              "error: LIVE subanalysis, SOLU record 1, word 2 (SOPTN): unknown solution method "
              "'1' (expected MNR, SLI, RFB, VRS or VRR)",
              "error: LIVE subanalysis, SOLU record 1, word 13 (LMITER): expected a positive "
              "iteration limit, found -5",
              "error: LIVE subanalysis, SOLU record 1, word 14 (KONVRT): expected a positive "
              "number of trials, found -1",
              "error: LIVE subanalysis, SOLU record 1, word 15 (NRUP): expected a packed update "
              "interval >= 0, found -7",
              "error: LIVE subanalysis, SOLU record 1, word 16: unexpected '1' (this record has "
              "15 words)"}));
}

TEST(SaoRecordsStep, WordsAndHeadingChanges) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kLive, {"STEP,100,10"}, &d);
  EXPECT_EQ(s.step->steps, 100);
  EXPECT_EQ(s.step->startup_substeps, 10);
  s = ParseSao(SaoType::kLive, {"STEP,10"}, &d);
  EXPECT_EQ(s.step->steps, 10);
  EXPECT_EQ(s.step->startup_substeps, 0);
  s = ParseSao(SaoType::kDead, {"STEP"}, &d);
  EXPECT_EQ(s.step->steps, 1);
  s = ParseSao(SaoType::kLive, {"STEP,1,,10,90"}, &d);
  EXPECT_DOUBLE_EQ(s.step->heading_increment, 10.0);
  EXPECT_DOUBLE_EQ(s.step->heading_total, 90.0);
  s = ParseSao(SaoType::kTsss, {"STEP,4", "TIME,1,10"}, &d);
  EXPECT_EQ(s.step->steps, 4);
  EXPECT_EQ(Msgs(d), Expect{});
  ParseSao(SaoType::kLive, {"STEP,1,,10"}, &d);
  ParseSao(SaoType::kDead, {"STEP,-2,,5,5"}, &d);
  EXPECT_EQ(Msgs(d),
            (Expect{"error: LIVE subanalysis, STEP record 1, word 5 (HEDEND): the total heading "
                    "change must be given with HEDINC (section 7.1.15)",
                    "error: DEAD subanalysis, STEP record 1, word 2 (JSTEPR): expected a positive "
                    "number of steps, found -2",
                    "warning: DEAD subanalysis, STEP record 1, word 4 (HEDINC): ignored: heading "
                    "changes are made by LIVE subanalyses only (section 7.1.15)"}));
}

TEST(SaoRecordsSurfWind, Words) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kLive, {"SURF,2.5,45,1", "WIND,30,90,-1,1"}, &d);
  EXPECT_EQ(Msgs(d), Expect{});
  EXPECT_DOUBLE_EQ(s.surf->speed, 2.5);
  EXPECT_DOUBLE_EQ(s.surf->heading, 45.0);
  EXPECT_EQ(s.surf->magnitude_variation, 1);
  EXPECT_EQ(s.surf->heading_variation, 0);
  EXPECT_DOUBLE_EQ(s.wind->speed, 30.0);
  EXPECT_DOUBLE_EQ(s.wind->heading, 90.0);
  EXPECT_EQ(s.wind->magnitude_variation, -1);
  EXPECT_EQ(s.wind->heading_variation, 1);
  ParseSao(SaoType::kLive, {"SURF,1,,2,-1", "WIND,1,,,2"}, &d);
  EXPECT_EQ(Msgs(d),
            (Expect{"error: LIVE subanalysis, SURF record 1, word 4 (KODEC(1)): invalid variation "
                    "code 2 (expected -1, 0 or 1, section 7.1.16)",
                    "error: LIVE subanalysis, SURF record 1, word 5 (KODEC(2)): invalid heading "
                    "variation code -1 (expected 0 or 1, section 7.1.16)",
                    "error: LIVE subanalysis, WIND record 1, word 5 (KODEW(2)): invalid heading "
                    "variation code 2 (expected 0 or 1, section 7.1.18)"}));
}

TEST(SaoRecordsTime, WordsAndEstimates) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kDyn, {"TIME,,30"}, &d);  // table 8-4: find own time step
  ASSERT_TRUE(s.time);
  EXPECT_TRUE(s.time->dt.estimate);
  EXPECT_DOUBLE_EQ(s.time->dt.value, 1.0);
  EXPECT_DOUBLE_EQ(s.time->tmax, 30.0);
  EXPECT_DOUBLE_EQ(s.time->t0, 0.0);
  EXPECT_EQ(s.time->dtu.has_value(), false);
  EXPECT_DOUBLE_EQ(s.time->alpha, 0.0);
  EXPECT_DOUBLE_EQ(s.time->beta, 1.0 / 12.0);
  EXPECT_DOUBLE_EQ(s.time->gamma, 0.5);
  s = ParseSao(SaoType::kDyn, {"TIME,.5,3600"}, &d);
  EXPECT_FALSE(s.time->dt.estimate);
  EXPECT_DOUBLE_EQ(s.time->dt.value, 0.5);
  s = ParseSao(SaoType::kTsss, {"TIME,-.25,100,10,-3,.1,.2,.6"}, &d);
  EXPECT_TRUE(s.time->dt.estimate);
  EXPECT_DOUBLE_EQ(s.time->dt.value, 0.25);
  EXPECT_DOUBLE_EQ(s.time->t0, 10.0);
  ASSERT_TRUE(s.time->dtu);
  EXPECT_TRUE(s.time->dtu->estimate);
  EXPECT_DOUBLE_EQ(s.time->dtu->value, 3.0);
  EXPECT_DOUBLE_EQ(s.time->alpha, 0.1);
  EXPECT_DOUBLE_EQ(s.time->beta, 0.2);
  EXPECT_DOUBLE_EQ(s.time->gamma, 0.6);
  s = ParseSao(SaoType::kTsss, {"TIME,1,10,,2"}, &d);
  EXPECT_FALSE(s.time->dtu->estimate);
  EXPECT_DOUBLE_EQ(s.time->dtu->value, 2.0);
  EXPECT_EQ(Msgs(d), Expect{});
}

TEST(SaoRecordsTime, Errors) {
  Diagnostics d;
  ParseSao(SaoType::kDyn, {"TIME,1"}, &d);
  ParseSao(SaoType::kDyn, {"TIME,1,5,10"}, &d);
  ParseSao(SaoType::kDyn, {"TIME,1,5,,.5"}, &d);
  ParseSao(SaoType::kDyn, {}, &d);
  ParseSao(SaoType::kTsss, {"SOLU,VRR"}, &d);
  EXPECT_EQ(Msgs(d),
            (Expect{"error: DYN subanalysis, TIME record 1, word 3 (TMAX): the final time must be "
                    "given",
                    "error: DYN subanalysis, TIME record 1, word 3 (TMAX): the final time 5 must "
                    "be greater than the initial time T 10",
                    "warning: DYN subanalysis, TIME record 1, word 5 (DTU): the update time "
                    "should be left to default for DIM solutions (section 7.1.17)",
                    "error: DYN subanalysis: a TIME record giving the final time TMAX is required "
                    "(section 7.1.17)",
                    "error: TSSS subanalysis: a TIME record giving the final time TMAX is "
                    "required (section 7.1.17)"}));
}

TEST(SaoRecordsInit, Words) {
  Diagnostics d;
  Sao s =
      ParseSao(SaoType::kDyn, {"INIT,-212.8", "INIT,1,2,3,5,9,2", "INIT,,,1,4", "TIME,,30"}, &d);
  EXPECT_EQ(Msgs(d), Expect{});
  ASSERT_EQ(s.init.size(), 3u);
  EXPECT_TRUE(s.init[0].all_nodes);
  EXPECT_DOUBLE_EQ(s.init[0].velocity[0], -212.8);
  EXPECT_DOUBLE_EQ(s.init[0].velocity[1], 0.0);
  EXPECT_FALSE(s.init[1].all_nodes);
  EXPECT_EQ(s.init[1].velocity, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(s.init[1].first, 5);
  EXPECT_EQ(s.init[1].last, 9);
  EXPECT_EQ(s.init[1].increment, 2);
  EXPECT_EQ(s.init[2].first, 4);
  EXPECT_EQ(s.init[2].last, 4);
  EXPECT_EQ(s.init[2].increment, 1);
  ParseSao(SaoType::kDyn, {"INIT,1,W6,5", "TIME,,1"}, &d);
  EXPECT_EQ(Msgs(d), Expect{"warning: DYN subanalysis, INIT record 1, word 6 (NEND): ignored: "
                            "without NBEG the velocity applies to every node (section 7.1.5 "
                            "note 1)"});
}

TEST(SaoRecordsImpaSbuo, Words) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kDyn, {"IMPA,7,2,1,-2,3,1", "SBUO,4,2,3,1.5", "TIME,,1"}, &d);
  EXPECT_EQ(Msgs(d), Expect{});
  ASSERT_EQ(s.impa.size(), 1u);
  EXPECT_EQ(s.impa[0].node, 7);
  EXPECT_EQ(s.impa[0].body, 2);
  EXPECT_EQ(s.impa[0].velocity, (std::array<double, 3>{1, -2, 3}));
  EXPECT_EQ(s.impa[0].weight, ImpactWeight::kNewBody);
  ASSERT_EQ(s.sbuo.size(), 1u);
  EXPECT_EQ(s.sbuo[0].node, 4);
  EXPECT_EQ(s.sbuo[0].motion, MotionCode::kVelocity);
  EXPECT_EQ(s.sbuo[0].time_function, 3);
  EXPECT_DOUBLE_EQ(s.sbuo[0].amplitude, 1.5);
  s = ParseSao(SaoType::kDyn, {"IMPA,7,2", "TIME,,1"}, &d);
  EXPECT_EQ(s.impa[0].weight, ImpactWeight::kFloating);
  EXPECT_EQ(Msgs(d), Expect{});
  ParseSao(SaoType::kDyn, {"IMPA,7,,,,,2", "SBUO,4", "TIME,,1"}, &d);
  EXPECT_EQ(Msgs(d),
            (Expect{"error: DYN subanalysis, IMPA record 1, word 3 (IMPBOB): the body number must "
                    "be given",
                    "error: DYN subanalysis, IMPA record 1, word 7 (IOPT): invalid weight option "
                    "2 (expected 0 floating body or 1 new lumped body)",
                    "error: DYN subanalysis, SBUO record 1, word 3 (NMOTN): invalid motion code 0 "
                    "(expected 1 displacement, 2 velocity or 3 acceleration)"}));
}

// ---------------------------------------------------------------------------------------------
// The allowed-record table

TEST(SaoRecordsAllowed, EveryKeywordInEveryType) {
  // A minimal valid-looking record for each keyword; the test only looks for "is not allowed".
  const std::vector<std::string> keys = {
      "CURR", "FIX",  "FREE", "IMPA", "INIT", "KEEP", "LOAD", "LVAR", "MOVE", "OUTP", "PAYO",
      "SAVE", "SBUO", "SOLU", "STEP", "SURF", "TIME", "WIND", "MSOL", "FSOL", "SPEC", "EXTE",
      "RESU", "HEAD", "RAND", "REGU", "DONE", "CONF", "ANCH", "BUOY", "LINE", "BFAC"};
  const std::vector<std::pair<SaoType, std::string>> allowed = {
      {SaoType::kDead, "FIX FREE KEEP LOAD LVAR MOVE OUTP SAVE SOLU STEP"},
      {SaoType::kLive, "CURR FIX FREE KEEP LOAD LVAR MOVE OUTP SAVE SOLU STEP SURF WIND"},
      {SaoType::kTsss,
       "CURR FIX FREE IMPA INIT KEEP LOAD LVAR MOVE OUTP PAYO SAVE SBUO SOLU STEP SURF TIME "
       "WIND"},
      {SaoType::kDyn,
       "CURR FIX FREE IMPA INIT KEEP LOAD LVAR MOVE OUTP PAYO SAVE SBUO SOLU SURF TIME WIND"},
      {SaoType::kMode, "FIX FREE MOVE MSOL"},
      {SaoType::kFreq, "OUTP SAVE SOLU STEP FSOL SPEC EXTE RESU HEAD RAND REGU DONE"},
      {SaoType::kChek, "DONE CONF ANCH BUOY LINE BFAC"},
  };
  for (const auto& [type, expected] : allowed) {
    std::string got;
    for (const std::string& key : keys) {
      Diagnostics d;
      SaoParser p(type, {1, 1}, nullptr, &d);
      p.Add(Rec(key));
      bool refused = false;
      for (const Diagnostic& g : d.all()) {
        if (g.message.rfind(key + " is not allowed in a ", 0) == 0) refused = true;
      }
      if (!refused) got += (got.empty() ? "" : " ") + key;
    }
    EXPECT_EQ(got, expected) << Keyword(type);
  }
}

TEST(SaoRecordsAllowed, ReasonsNameTheRecordTheSaoAndTheSection) {
  Diagnostics d;
  ParseSao(SaoType::kDead,
           {"PAYO,5,4,2,5000,1,1", "TIME,,10", "INIT,1", "IMPA,1,1", "SBUO,1,1", "CURR,1", "SURF,1",
            "WIND,1", "MSOL", "SPEC", "CONF", "ANCH,1", "DONE", "LINE", "HEAD"},
           &d);
  ParseSao(SaoType::kDyn, {"STEP,10", "TIME,,1"}, &d);
  ParseSao(SaoType::kMode, {"SOLU,VRR", "KEEP"}, &d);
  ParseSao(SaoType::kFreq, {"FIX,1,11", "SPEC,1,1,.1,.2,2", "HEAD"}, &d);
  ParseSao(SaoType::kChek, {"SOLU"}, &d);
  ParseSao(SaoType::kLive, {"BFAC,2,.5", "REGU"}, &d);
  EXPECT_EQ(
      Msgs(d),
      (Expect{
          "error: PAYO is not allowed in a DEAD subanalysis (payout is for DYN and TSSS, section "
          "7.1.11)",
          "error: TIME is not allowed in a DEAD subanalysis (time step data are for DYN and "
          "TSSS, section 7.1.17)",
          "error: INIT is not allowed in a DEAD subanalysis (initial velocities are for DYN and "
          "TSSS, section 7.1.5)",
          "error: IMPA is not allowed in a DEAD subanalysis (impact is for DYN and TSSS, section "
          "7.1.4)",
          "error: SBUO is not allowed in a DEAD subanalysis (surface body motion is for DYN and "
          "TSSS, section 7.1.13)",
          "error: CURR is not allowed in a DEAD subanalysis (DEAD applies only gravity and LOAD "
          "point loads, section 7.1.8 note 2)",
          "error: SURF is not allowed in a DEAD subanalysis (DEAD applies only gravity and LOAD "
          "point loads, section 7.1.8 note 2)",
          "error: WIND is not allowed in a DEAD subanalysis (DEAD applies only gravity and LOAD "
          "point loads, section 7.1.8 note 2)",
          "error: MSOL is not allowed in a DEAD subanalysis (MSOL is a MODE record, section "
          "7.2.1)",
          "error: SPEC is not allowed in a DEAD subanalysis (SPEC is a FREQ record, section "
          "7.3.2)",
          "error: CONF is not allowed in a DEAD subanalysis (CONF is a CHEK record, section "
          "7.4.1)",
          "error: ANCH is not allowed in a DEAD subanalysis (ANCH is a CHEK request, section "
          "7.4.2)",
          "error: DONE is not allowed in a DEAD subanalysis (DONE ends FREQ and CHEK record "
          "strings, sections 7.3.8 and 7.4.2)",
          "error: LINE is not allowed in a DEAD subanalysis (LINE is a problem data keyword, "
          "section 6.11, or a CHEK request, section 7.4.2)",
          "error: HEAD is not allowed in a DEAD subanalysis (HEAD is a FREQ record, section "
          "7.3.5)",
          "error: STEP is not allowed in a DYN subanalysis (step-size data are for static "
          "solutions, section 7.1.15; DYN steps by TIME)",
          "error: SOLU is not allowed in a MODE subanalysis (a MODE subanalysis takes only MSOL, "
          "FIX, FREE and MOVE, section 7.2)",
          "error: KEEP is not allowed in a MODE subanalysis (a MODE subanalysis takes only MSOL, "
          "FIX, FREE and MOVE, section 7.2)",
          "error: FIX is not allowed in a FREQ subanalysis (FREQ takes only OUTP, SAVE, SOLU and "
          "STEP of the section 7.1 records, section 7.3)",
          "warning: FREQ subanalysis, HEAD record 1: no RAND or REGU requests",
          "error: SOLU is not allowed in a CHEK subanalysis (a CHEK subanalysis takes only CONF, "
          "ANCH, BUOY, LINE and DONE, section 7.4, and this version's BFAC)",
          "error: BFAC is not allowed in a LIVE subanalysis (BFAC is a CHEK record, this "
          "version's extension for the anchor bottom factors)",
          "error: REGU is not allowed in a LIVE subanalysis (REGU is a FREQ record, section "
          "7.3.7)"}));
}

TEST(SaoRecordsAllowed, UnknownKeywordsAndRecordsWithoutKeyword) {
  Diagnostics d;
  ParseSao(SaoType::kDead, {"SOLV,MNR", "1,2,3", "XQZW", "'SOLU'", "SOLU", ",1"}, &d);
  ParseSao(SaoType::kLive, {"DYNAMIC"}, &d);
  ParseSao(SaoType::kMode, {"MSOLVE,1", "MOVEMENT,1,1"}, &d);  // first four characters count
  EXPECT_EQ(
      Msgs(d),
      (Expect{
          "error: unknown keyword 'SOLV' in a DEAD subanalysis (did you mean SOLU?)",
          "error: unknown keyword 'XQZW' in a DEAD subanalysis (expected FIX, FREE, KEEP, LOAD, "
          "LVAR, MOVE, OUTP, SAVE, SOLU or STEP)",
          "error: DEAD subanalysis: record without a keyword (word 1 is the string 'SOLU'; SAO "
          "records start with their keyword, section 7.0)",
          "error: DEAD subanalysis: record without a keyword (word 1 is nothing; SAO records "
          "start with their keyword, section 7.0)",
          "error: unknown keyword 'DYNAMIC' in a LIVE subanalysis (did you mean DYN?)"}));
  // "1,2,3" followed an unknown keyword: taken as its data and skipped.
  EXPECT_EQ(d.all()[0].pos.line, 2);
  EXPECT_EQ(d.all()[0].pos.column, 1);

  Diagnostics d2;
  ParseSao(SaoType::kLive, {"12,3"}, &d2);
  EXPECT_EQ(Msgs(d2), Expect{"error: LIVE subanalysis: record without a keyword (word 1 is '12'; "
                             "SAO records start with their keyword, section 7.0)"});
}

TEST(SaoRecordsAllowed, ProblemKeywordsAndTheirDataAreRefused) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kDead, {"ELEM", "1,1,2,,1", "10,10,11,,1", "SOLU,VRR", "5,5"}, &d);
  EXPECT_EQ(Msgs(d),
            (Expect{"error: ELEM is not allowed in a DEAD subanalysis (ELEM is a problem data "
                    "keyword, section 6; problem data come before the first subanalysis flag)",
                    "error: DEAD subanalysis: record without a keyword (word 1 is '5'; SAO "
                    "records start with their keyword, section 7.0)"}));
  EXPECT_EQ(s.method, SolutionMethod::kVrr);
  Diagnostics d2;
  ParseSao(SaoType::kLive, {"NODE,1,,,5", "TFUN", "1,3,1"}, &d2);
  EXPECT_EQ(Msgs(d2),
            (Expect{"error: NODE is not allowed in a LIVE subanalysis (NODE is a problem data "
                    "keyword, section 6; problem data come before the first subanalysis flag)",
                    "error: TFUN is not allowed in a LIVE subanalysis (TFUN is a problem data "
                    "keyword, section 6; problem data come before the first subanalysis flag)"}));
}

TEST(SaoRecordsLabels, OrdinalsCountEachKeywordAndSecondSingleRecordsWarn) {
  Diagnostics d;
  Sao s =
      ParseSao(SaoType::kLive, {"MOVE,1,1", "SOLU,VRR", "MOVE,2,1,5", "SOLU,RFB", "MOVE,,1"}, &d);
  EXPECT_EQ(Msgs(d),
            (Expect{"error: LIVE subanalysis, MOVE record 2, word 4 (MVC(1)): variation code 5 "
                    "is not allowed in a LIVE subanalysis (expected 0 or 1, section 7.1.9)",
                    "warning: LIVE subanalysis, SOLU record 2: replaces SOLU record 1 (the last "
                    "SOLU record is used)",
                    "error: LIVE subanalysis, MOVE record 3, word 2 (INOD): the node to be moved "
                    "must be given"}));
  EXPECT_EQ(s.method, SolutionMethod::kRfb);
  EXPECT_EQ(s.move.size(), 3u);
  // Message positions are those of the word.
  EXPECT_EQ(d.all()[0].pos.line, 4);
  EXPECT_EQ(d.all()[0].pos.column, 10);
  EXPECT_EQ(d.all()[1].pos.line, 5);
  EXPECT_EQ(d.all()[2].pos.column, 6);
}

// ---------------------------------------------------------------------------------------------
// KEEP

TEST(SaoRecordsKeep, CopiesThePreviousSaoData) {
  Diagnostics d;
  const Sao live =
      ParseSao(SaoType::kLive,
               {"SOLU,VRR", "CURR,1,1,1", "LOAD,1,,5,,3", "FIX,1,11", "STEP,10", "LVAR,1"}, &d);
  Sao next = ParseSao(SaoType::kLive, {"KEEP", "STEP,20", "LOAD,2,1,,,4"}, &d, &live);
  EXPECT_EQ(Msgs(d), Expect{});
  EXPECT_TRUE(next.keep);
  EXPECT_EQ(next.type, SaoType::kLive);
  EXPECT_EQ(next.method, SolutionMethod::kVrr);
  ASSERT_TRUE(next.curr);
  EXPECT_EQ(next.curr->variation, 1);
  EXPECT_EQ(next.step->steps, 20);  // replaced, without a warning
  ASSERT_EQ(next.load.size(), 2u);
  EXPECT_EQ(next.load[0].first, 3);
  EXPECT_EQ(next.load[1].load_set, 2);
  EXPECT_EQ(next.fixity.size(), 1u);
  EXPECT_EQ(next.lvar->load_set[0], 1);

  const Sao plain = ParseSao(SaoType::kLive, {"STEP,20"}, &d, &live);
  EXPECT_FALSE(plain.keep);
  EXPECT_FALSE(plain.solu);
  EXPECT_TRUE(plain.load.empty());
}

TEST(SaoRecordsKeep, ChainsThroughKeptSaos) {
  Diagnostics d;
  const Sao a = ParseSao(SaoType::kLive, {"LOAD,1,1,,,2"}, &d);
  const Sao b = ParseSao(SaoType::kLive, {"KEEP", "LOAD,1,2,,,3"}, &d, &a);
  const Sao c = ParseSao(SaoType::kLive, {"KEEP"}, &d, &b);
  EXPECT_EQ(Msgs(d), Expect{});
  ASSERT_EQ(c.load.size(), 2u);
  EXPECT_EQ(c.load[1].first, 3);
}

TEST(SaoRecordsKeep, Errors) {
  Diagnostics d;
  const Sao live = ParseSao(SaoType::kLive, {"SOLU,VRR"}, &d);
  Sao s = ParseSao(SaoType::kLive, {"SOLU,RFB", "KEEP"}, &d, &live);
  EXPECT_FALSE(s.keep);
  EXPECT_EQ(s.method, SolutionMethod::kRfb);
  s = ParseSao(SaoType::kDead, {"KEEP"}, &d, nullptr);
  EXPECT_FALSE(s.keep);
  ParseSao(SaoType::kDead, {"KEEP,1"}, &d, &live);
  EXPECT_EQ(Msgs(d),
            (Expect{"error: LIVE subanalysis, KEEP record 1: KEEP must be the first record of "
                    "the subanalysis (section 7.1.6 note 2)",
                    "error: DEAD subanalysis, KEEP record 1: there is no preceding subanalysis in "
                    "this problem to keep data from",
                    "error: DEAD subanalysis, KEEP record 1, word 2: unexpected '1' (this record "
                    "has 1 word)"}));
}

TEST(SaoRecordsKeep, RecordsTheNewTypeRefusesAreNotKept) {
  Diagnostics d;
  const Sao dyn = ParseSao(SaoType::kDyn, {"PAYO,5,4,2", "TIME,,10", "CURR,1", "MOVE,5,1,,1"}, &d);
  const Sao dead = ParseSao(SaoType::kDead, {"KEEP"}, &d, &dyn);
  EXPECT_TRUE(dead.payo.empty());
  EXPECT_FALSE(dead.time);
  EXPECT_FALSE(dead.curr);
  EXPECT_EQ(dead.move.size(), 1u);
  EXPECT_EQ(Msgs(d),
            (Expect{"warning: DEAD subanalysis, KEEP record 1: the CURR data of the preceding DYN "
                    "subanalysis are not kept (CURR is not allowed in a DEAD subanalysis: DEAD "
                    "applies only gravity and LOAD point loads, section 7.1.8 note 2)",
                    "warning: DEAD subanalysis, KEEP record 1: the PAYO data of the preceding DYN "
                    "subanalysis are not kept (PAYO is not allowed in a DEAD subanalysis: payout "
                    "is for DYN and TSSS, section 7.1.11)",
                    "warning: DEAD subanalysis, KEEP record 1: the TIME data of the preceding DYN "
                    "subanalysis are not kept (TIME is not allowed in a DEAD subanalysis: time "
                    "step data are for DYN and TSSS, section 7.1.17)"}));
}

TEST(SaoRecordsKeep, KeptRecordsMeetTheNewTypeRules) {
  Diagnostics d;
  const Sao live = ParseSao(SaoType::kLive, {"SOLU,VRR", "LVAR,-1", "MOVE,3,1,1,2"}, &d);
  // A later SOLU replaces the kept one: no complaint about VRR.
  Sao ok = ParseSao(SaoType::kDyn, {"KEEP", "SOLU,DIM", "LVAR", "TIME,,5"}, &d, &live);
  EXPECT_EQ(ok.method, SolutionMethod::kDim);
  EXPECT_EQ(Msgs(d), Expect{});
  const Sao dyn = ParseSao(SaoType::kDyn, {"MOVE,3,2,,1", "TIME,,1"}, &d);
  ParseSao(SaoType::kDyn, {"KEEP", "TIME,,5"}, &d, &live);
  ParseSao(SaoType::kLive, {"KEEP"}, &d, &dyn);
  EXPECT_EQ(
      Msgs(d),
      (Expect{"error: DYN subanalysis, kept LVAR record, word 2 (ILF(1)): variation code -1 is "
              "not allowed in a DYN subanalysis (expected 0 or a TFUN function number n > 0, "
              "section 7.1.8)",
              "error: DYN subanalysis, kept SOLU record, word 2 (SOPTN): solution method VRR is "
              "not allowed in a DYN subanalysis (expected DIM or RFB)",
              "warning: LIVE subanalysis, KEEP record 1: the TIME data of the preceding DYN "
              "subanalysis are not kept (TIME is not allowed in a LIVE subanalysis: time step "
              "data are for DYN and TSSS, section 7.1.17)",
              "error: LIVE subanalysis, kept MOVE record, word 3 (MC(1)): motion code 2 "
              "(velocity) is not allowed in a LIVE subanalysis (expected 0 or 1; velocity and "
              "acceleration are for DYN and TSSS, section 7.1.9)"}));
}

// ---------------------------------------------------------------------------------------------
// MODE

TEST(SaoRecordsMode, Msol) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kMode, {"MSOL,1,-3", "FIX,1,11", "MOVE,2,1"}, &d);
  EXPECT_EQ(Msgs(d), Expect{});
  ASSERT_TRUE(s.msol);
  EXPECT_EQ(s.msol->order, ModeOrder::kAsCalculated);
  EXPECT_EQ(s.msol->print_count, 3);
  EXPECT_TRUE(s.msol->write_file);
  s = ParseSao(SaoType::kMode, {"MSOL"}, &d);
  EXPECT_EQ(s.msol->order, ModeOrder::kIncreasingFrequency);
  EXPECT_EQ(s.msol->print_count, 0);
  EXPECT_FALSE(s.msol->write_file);
  ParseSao(SaoType::kMode, {"MSOL,2"}, &d);
  EXPECT_EQ(Msgs(d), Expect{"error: MODE subanalysis, MSOL record 1, word 2 (MODEI1): invalid "
                            "mode order flag 2 (expected 0 increasing frequency or 1 as "
                            "calculated)"});
}

// ---------------------------------------------------------------------------------------------
// FREQ

TEST(SaoRecordsFreq, LevelsAndHeadingSets) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kFreq,
                   {"SOLU,VRR",
                    "STEP,5",
                    "FSOL,-2,1,1,1,3,.1,.2",
                    "SPEC,4200,1050,.05,.2,2",
                    "EXTE,,2,,1",
                    "RESU,1,3",
                    "HEAD,0",
                    "RAND",
                    "TENS,3,,1,1.5,2,2.5",
                    "NODE,5,2",
                    "SHIP",
                    "DONE",
                    "REGU",
                    "5,1,.8",
                    "6,0,1.1,,1",
                    "HEAD,90",
                    "REGU",
                    "7,0,1.2,2,0,40",
                    "RAND",
                    "TENS,4",
                    "DONE",
                    "DONE",
                    "HEAD,180",
                    "RAND",
                    "NODES,1,3"},
                   &d);
  EXPECT_EQ(Msgs(d), Expect{});
  EXPECT_EQ(s.method, SolutionMethod::kVrr);
  EXPECT_EQ(s.step->steps, 5);
  ASSERT_TRUE(s.fsol);
  EXPECT_EQ(s.fsol->drift, DriftIteration::kSingleUpdate);
  EXPECT_TRUE(s.fsol->surge_only);
  EXPECT_EQ(s.fsol->drift_start, DriftStart::kLastConfiguration);
  EXPECT_TRUE(s.fsol->save_check_file);
  EXPECT_EQ(s.fsol->mass, MassFormat::kConsistent);
  EXPECT_EQ(s.fsol->roll_iterations, 3);
  EXPECT_DOUBLE_EQ(s.fsol->alpha, 0.1);
  EXPECT_DOUBLE_EQ(s.fsol->beta, 0.2);
  ASSERT_TRUE(s.spec);
  EXPECT_DOUBLE_EQ(s.spec->a, 4200.0);
  EXPECT_DOUBLE_EQ(s.spec->b, 1050.0);
  EXPECT_DOUBLE_EQ(s.spec->domega, 0.05);
  EXPECT_DOUBLE_EQ(s.spec->omega_min, 0.2);
  EXPECT_DOUBLE_EQ(s.spec->omega_max, 2.0);
  EXPECT_DOUBLE_EQ(s.spec->min_amplitude, 0.0001);
  ASSERT_TRUE(s.exte);
  EXPECT_DOUBLE_EQ(s.exte->force_factor, 1.0);
  EXPECT_DOUBLE_EQ(s.exte->length_factor, 2.0);
  EXPECT_DOUBLE_EQ(s.exte->time_factor, 1.0);
  EXPECT_EQ(s.exte->format, ShipFileFormat::kNsrdc);
  ASSERT_TRUE(s.resu);
  EXPECT_TRUE(s.resu->unrestrained_motions);
  EXPECT_EQ(s.resu->debug, 3);

  ASSERT_EQ(s.headings.size(), 3u);
  const Heading& h0 = s.headings[0];
  EXPECT_DOUBLE_EQ(h0.heading, 0.0);
  ASSERT_EQ(h0.random.size(), 1u);
  ASSERT_EQ(h0.random[0].requests.size(), 3u);
  const RandomRequest& t = h0.random[0].requests[0];
  EXPECT_EQ(t.kind, RandomKind::kTens);
  EXPECT_EQ(t.id, 3);
  EXPECT_DOUBLE_EQ(t.sf_static, 1.0);
  EXPECT_DOUBLE_EQ(t.sf3, 1.5);
  EXPECT_DOUBLE_EQ(t.sf10, 2.0);
  EXPECT_DOUBLE_EQ(t.sf100, 2.5);
  EXPECT_EQ(h0.random[0].requests[1].kind, RandomKind::kNode);
  EXPECT_EQ(h0.random[0].requests[1].id, 5);
  EXPECT_EQ(h0.random[0].requests[1].direction, 2);
  EXPECT_EQ(h0.random[0].requests[2].kind, RandomKind::kShip);
  ASSERT_EQ(h0.regular.size(), 1u);
  ASSERT_EQ(h0.regular[0].requests.size(), 2u);
  const RegularRequest& r = h0.regular[0].requests[0];
  EXPECT_EQ(r.node, 5);
  EXPECT_TRUE(r.ship_local);
  EXPECT_DOUBLE_EQ(r.omega, 0.8);
  EXPECT_DOUBLE_EQ(r.amplitude, 1.0);
  EXPECT_FALSE(r.position);
  EXPECT_EQ(r.divisions, 30);
  EXPECT_EQ(h0.regular[0].requests[1].node, 6);
  EXPECT_FALSE(h0.regular[0].requests[1].ship_local);
  EXPECT_TRUE(h0.regular[0].requests[1].position);
  const Heading& h1 = s.headings[1];
  EXPECT_DOUBLE_EQ(h1.heading, 90.0);
  ASSERT_EQ(h1.regular.size(), 1u);
  EXPECT_DOUBLE_EQ(h1.regular[0].requests[0].amplitude, 2.0);
  EXPECT_EQ(h1.regular[0].requests[0].divisions, 40);
  ASSERT_EQ(h1.random.size(), 1u);  // REGU ended by RAND
  EXPECT_EQ(h1.random[0].requests[0].id, 4);
  EXPECT_EQ(s.headings[2].random[0].requests[0].direction, 3);  // ended by the SAO's end
}

TEST(SaoRecordsFreq, OrderingErrors) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kFreq,
                   {"SPEC,1,1,.1,.2,2", "SOLU,VRR", "RAND", "TENS,1", "HEAD,0", "FSOL,1", "REGU",
                    "3,0,1", "DONE", "DONE", "RAND", "DONE", "DONE"},
                   &d);
  EXPECT_EQ(
      Msgs(d),
      (Expect{"error: FREQ subanalysis, SOLU record 1: SOLU must come before the FREQ setup "
              "records FSOL, SPEC, EXTE and RESU and the HEAD sets (section 7.3)",
              "error: FREQ subanalysis, RAND record 1: RAND must follow a HEAD record (section "
              "7.3.5)",
              "error: FREQ subanalysis, FSOL record 1: FSOL must come before the first HEAD "
              "record (section 7.3)",
              "error: FREQ subanalysis, RAND record 2: RAND must follow a HEAD record (the HEAD "
              "set was ended by DONE)",
              "warning: FREQ subanalysis, DONE record 2: ignored: no HEAD set, RAND or REGU "
              "string to end"}));
  // Misplaced records are still read; the misplaced RAND string is dropped.
  EXPECT_EQ(s.method, SolutionMethod::kVrr);
  EXPECT_TRUE(s.fsol);
  ASSERT_EQ(s.headings.size(), 1u);
  EXPECT_TRUE(s.headings[0].random.empty());
  EXPECT_EQ(s.headings[0].regular[0].requests.size(), 1u);
}

TEST(SaoRecordsFreq, LineErrors) {
  Diagnostics d;
  ParseSao(SaoType::kFreq,
           {"SPEC,1,1,.1,.2,2", "HEAD,0", "RAND", "NODE,5", "NODE,5,4", "TENS", "SOLU", "7",
            "SHIP,1", "TENS,2,1", "NODE,1,1,2", "REGU", "5", "BUOY,1", "5,2,1,,3,-1", "5,1,1,,1",
            "DONE", "NODE,1,1"},
           &d);
  EXPECT_EQ(
      Msgs(d),
      (Expect{"error: FREQ subanalysis, RAND record 1 line 1, word 3 (NDRT): invalid component "
              "direction 0 (expected 1 X, 2 Y or 3 Z)",
              "error: FREQ subanalysis, RAND record 1 line 2, word 3 (NDRT): invalid component "
              "direction 4 (expected 1 X, 2 Y or 3 Z)",
              "error: FREQ subanalysis, RAND record 1 line 3, word 2 (NUMC): the element number "
              "must be given",
              "error: FREQ subanalysis, RAND record 1 line 4, word 1 (VTYPE): INVALID COMPONENT "
              "TYPE 'SOLU' (expected NODE, SHIP, TENS or DONE; RAND, REGU, HEAD or an SAO flag "
              "also end the string, section 7.3.6)",
              "error: FREQ subanalysis, RAND record 1 line 5, word 1 (VTYPE): INVALID COMPONENT "
              "TYPE '7' (expected NODE, SHIP, TENS or DONE; RAND, REGU, HEAD or an SAO flag also "
              "end the string, section 7.3.6)",
              "warning: FREQ subanalysis, RAND record 1 line 6, word 2: ignored: a SHIP request "
              "takes no other entries (section 7.3.6)",
              "warning: FREQ subanalysis, RAND record 1 line 7, word 3 (NDRT): ignored: the "
              "direction applies to NODE requests only",
              "warning: FREQ subanalysis, RAND record 1 line 8, word 4: ignored: load factors "
              "apply to TENS requests only (section 7.3.6)",
              "error: FREQ subanalysis, REGU record 1 line 1, word 3 (WRFQ): the response "
              "frequency must be greater than 0, found 0",
              "error: FREQ subanalysis, REGU record 1 line 2, word 1 (NODE): expected a node "
              "number, found 'BUOY' (a REGU string ends at DONE, RAND, REGU, HEAD or an SAO "
              "flag, section 7.3.7)",
              "error: FREQ subanalysis, REGU record 1 line 3, word 2 (LOCAL): invalid output "
              "system flag 2 (expected 0 global or 1 ship local)",
              "error: FREQ subanalysis, REGU record 1 line 3, word 5 (IICODE): invalid output "
              "code 3 (expected 0 displacements or 1 positions)",
              "error: FREQ subanalysis, REGU record 1 line 3, word 6 (NUM): expected a positive "
              "number of divisions, found -1",
              "warning: FREQ subanalysis, REGU record 1 line 4, word 2 (LOCAL): ignored: the "
              "local system is not used for position output (section 7.3.7 note 2)",
              "error: FREQ subanalysis: INVALID CALCULATION OPTION 'NODE' (a NODE request must "
              "follow a RAND record; expected RAND, REGU, DONE or HEAD, section 7.3)"}));
}

TEST(SaoRecordsFreq, SpecRequiredAndChecked) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kFreq, {"HEAD,0", "REGU", "1,0,1"}, &d);
  EXPECT_FALSE(s.spec);
  ParseSao(SaoType::kFreq, {"SPEC,-1,-2,0,0,1,-1", "HEAD"}, &d);
  ParseSao(SaoType::kFreq, {"SPEC,1,1,.1,.5,.5", "SPEC,1,1,.1,.2,2", "HEAD"}, &d);
  EXPECT_EQ(
      Msgs(d),
      (Expect{"error: FREQ subanalysis: a SPEC record is required (section 7.3)",
              "error: FREQ subanalysis, SPEC record 1, word 2 (SPECA): expected a coefficient >= "
              "0, found -1",
              "error: FREQ subanalysis, SPEC record 1, word 3 (SPECB): expected a coefficient >= "
              "0, found -2",
              "error: FREQ subanalysis, SPEC record 1, word 4 (DOMG): the frequency increment "
              "must be greater than 0, found 0",
              "error: FREQ subanalysis, SPEC record 1, word 5 (OMGMN): the lower frequency bound "
              "must be greater than 0, found 0",
              "error: FREQ subanalysis, SPEC record 1, word 7 (AMPMN): expected a cut-off "
              "amplitude >= 0, found -1",
              "warning: FREQ subanalysis, HEAD record 1: no RAND or REGU requests",
              "error: FREQ subanalysis, SPEC record 1, word 6 (OMGMX): the upper frequency bound "
              "0.5 must be greater than OMGMN 0.5",
              "warning: FREQ subanalysis, SPEC record 2: replaces SPEC record 1 (the last SPEC "
              "record is used)",
              "warning: FREQ subanalysis, HEAD record 1: no RAND or REGU requests"}));
}

TEST(SaoRecordsFreq, FsolCodes) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kFreq, {"FSOL,1", "SPEC,1,1,.1,.2,2", "HEAD", "RAND", "SHIP"}, &d);
  EXPECT_EQ(s.fsol->drift, DriftIteration::kIterate);
  EXPECT_FALSE(s.fsol->surge_only);
  EXPECT_FALSE(s.fsol->save_check_file);
  EXPECT_EQ(s.fsol->mass, MassFormat::kLumped);
  EXPECT_EQ(Msgs(d), Expect{});
  ParseSao(SaoType::kFreq, {"FSOL,3,2", "SPEC,1,1,.1,.2,2", "HEAD", "RAND", "SHIP"}, &d);
  EXPECT_EQ(Msgs(d),
            (Expect{"error: FREQ subanalysis, FSOL record 1, word 2 (IDRITR): invalid drift force "
                    "iteration flag 3 (expected -2, -1, 0, 1 or 2)",
                    "error: FREQ subanalysis, FSOL record 1, word 3 (IFRQUP): invalid iteration "
                    "option flag 2 (expected 0 or 1)"}));
}

// ---------------------------------------------------------------------------------------------
// CHEK

TEST(SaoRecordsChek, Requests) {
  Diagnostics d;
  Sao s = ParseSao(SaoType::kChek,
                   {"CONF,2", "ANCH,10,-1,3,,500,1.5", "BUOY,1,2,,20000", "LINE,3,0,,,1.5",
                    "ANCHOR,11,4,,9000", "DONE"},
                   &d);
  EXPECT_EQ(Msgs(d), Expect{});
  ASSERT_TRUE(s.conf);
  EXPECT_EQ(s.conf->heading_set, 2);
  ASSERT_EQ(s.checks.size(), 4u);
  const CheckRequest& a = s.checks[0];
  EXPECT_EQ(a.kind, CheckKind::kAnchor);
  EXPECT_EQ(a.id, 10);
  EXPECT_EQ(std::get<AnchorType>(a.component), AnchorType::kNavyStockless);
  EXPECT_TRUE(a.vertical_load);
  EXPECT_EQ(a.bottom, BottomType::kStickyClay);
  EXPECT_EQ(a.capacity, std::nullopt);
  EXPECT_DOUBLE_EQ(a.component_id, 500.0);
  EXPECT_DOUBLE_EQ(a.safety_factor, 1.5);
  const CheckRequest& b = s.checks[1];
  EXPECT_EQ(b.kind, CheckKind::kBuoy);
  EXPECT_EQ(std::get<BuoyType>(b.component), BuoyType::kSpherical);
  EXPECT_EQ(b.capacity, 20000.0);
  EXPECT_DOUBLE_EQ(b.safety_factor, 1.0);
  const CheckRequest& l = s.checks[2];
  EXPECT_EQ(l.kind, CheckKind::kLine);
  EXPECT_EQ(l.id, 3);
  EXPECT_EQ(std::get<LineType>(l.component), LineType::kChain);
  EXPECT_FALSE(l.vertical_load);
  EXPECT_EQ(l.bottom, std::nullopt);
  EXPECT_DOUBLE_EQ(l.component_id, 1.5);
  EXPECT_EQ(std::get<AnchorType>(s.checks[3].component), AnchorType::kImbedment);
  s = ParseSao(SaoType::kChek, {"CONF"}, &d);
  EXPECT_EQ(s.conf->heading_set, 1);
  EXPECT_EQ(Msgs(d), Expect{});
}

TEST(SaoRecordsChek, Errors) {
  Diagnostics d;
  ParseSao(SaoType::kChek,
           {"ANCH,10,7,1,,5", "BUOY,1,3,,100", "LINE,3,6,,100", "ANCH,10,4", "LINE,2,1",
            "ANCH,10,1,,,700", "ANCH,10,1,6,,700", "BUOY,1,1,2,,3", "ANCH,,2,1,,1,-1", "CONF",
            "DONE", "LINE,1,0,,,1", "DONE"},
           &d);
  EXPECT_EQ(
      Msgs(d),
      (Expect{"error: CHEK subanalysis, ANCH record 1, word 3 (ICODE): invalid anchor component "
              "code 7 (expected 1 to 6, negative for the vertical load)",
              "error: CHEK subanalysis, BUOY record 1, word 3 (ICODE): invalid buoy component "
              "code 3 (expected 1 or 2)",
              "error: CHEK subanalysis, LINE record 1, word 3 (ICODE): invalid line component "
              "code 6 (expected 0 to 5)",
              "error: CHEK subanalysis, ANCH record 2, word 5 (CAPY): component code 4 has no "
              "inventory: the capacity must be given (section 7.4.2)",
              "error: CHEK subanalysis, LINE record 2: CAPACITY AND COMPONENT ID BOTH ZERO (give "
              "CAPY, word 5, or CMPID, word 6)",
              "error: CHEK subanalysis, ANCH record 3, word 4 (JCODE): the bottom factor code (1 "
              "to 5) must be given for an inventory anchor check",
              "error: CHEK subanalysis, ANCH record 4, word 4 (JCODE): invalid bottom factor code "
              "6 (expected 1 to 5)",
              "error: CHEK subanalysis, ANCH record 4, word 4 (JCODE): the bottom factor code (1 "
              "to 5) must be given for an inventory anchor check",
              "warning: CHEK subanalysis, BUOY record 2, word 4 (JCODE): ignored: bottom factor "
              "codes apply to anchors only (section 7.4.2)",
              "error: CHEK subanalysis, ANCH record 5, word 2 (NELD): the node number must be "
              "given",
              "error: CHEK subanalysis, ANCH record 5, word 7 (SAFAC): expected a safety factor > "
              "0, found -1",
              "error: CHEK subanalysis, CONF record 1: CONF must come before the ANCH, BUOY and "
              "LINE requests (section 7.4)",
              "error: CHEK subanalysis, LINE record 3: the CHEK requests were ended by DONE "
              "(section 7.4.2)",
              "warning: CHEK subanalysis, DONE record 2: ignored: the CHEK requests were already "
              "ended by DONE"}));
}

}  // namespace
}  // namespace seadyn::deck
