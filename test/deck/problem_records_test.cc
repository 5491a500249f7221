// Tests of the problem-definition records (manual sections 6.2 to 6.18).

#include "seadyn/deck/problem_records.h"

#include <gtest/gtest.h>

#include <charconv>
#include <string>
#include <utility>
#include <vector>

#include "seadyn/deck/keywords.h"

namespace seadyn::deck {
namespace {

constexpr int kLine = 7;

// Builds a record on line 7 from (word position, text) pairs, without the tokenizer. A text
// that is a plain number becomes a numeric word; '...' a string word; anything else an
// alphanumeric word. Word k starts at column 10*(k-1)+1 (word 3 is at 7:21).
RawRecord Rec(const std::vector<std::pair<int, std::string>>& words) {
  RawRecord r;
  r.pos = {kLine, 1};
  for (const auto& [position, text] : words) {
    Word w;
    w.position = position;
    w.pos = {kLine, 10 * (position - 1) + 1};
    if (text.size() >= 2 && text.front() == '\'' && text.back() == '\'') {
      w.kind = WordKind::kString;
      w.text = text.substr(1, text.size() - 2);
    } else {
      w.text = text;
      double v = 0.0;
      const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
      if (!text.empty() && res.ec == std::errc() && res.ptr == text.data() + text.size()) {
        w.kind = WordKind::kNumber;
        w.number = v;
      } else {
        w.kind = WordKind::kAlpha;
      }
    }
    r.words.push_back(std::move(w));
  }
  return r;
}

// Words 1, 2, 3, ... in order.
RawRecord Seq(const std::vector<std::string>& texts) {
  std::vector<std::pair<int, std::string>> words;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    if (!texts[i].empty()) words.emplace_back(static_cast<int>(i) + 1, texts[i]);
  }
  return Rec(words);
}

class ProblemRecordsTest : public ::testing::Test {
 protected:
  // Parses one record as record `ordinal` of `set` into def_.
  void Parse(DataSet set, RawRecord rec, int ordinal = 1) {
    ParseProblemRecord(set, std::move(rec), ordinal, &def_, &diags_);
  }
  std::string Messages() const { return diags_.FormatAll(); }

  Diagnostics diags_{"t.sdn"};
  ProblemDefinition def_;
};

// ---------------------------------------------------------------------------------------------

TEST(ProblemRecordsKeywords, EnumOrderAndLookup) {
  const auto& keys = DataSetKeywords();
  ASSERT_EQ(keys.size(), 15u);
  EXPECT_EQ(keys.front(), "BLOC");
  EXPECT_EQ(keys.back(), "TFUN");
  EXPECT_EQ(Keyword(DataSet::kElem), "ELEM");
  EXPECT_EQ(Keyword(DataSet::kFlui), "FLUI");
  EXPECT_EQ(Keyword(DataSet::kStru), "STRU");
  EXPECT_EQ(FindKeyword("ELEMENTS", keys), static_cast<int>(DataSet::kElem));
  EXPECT_EQ(FindKeyword("tfunction", keys), static_cast<int>(DataSet::kTfun));
  EXPECT_EQ(FindKeyword("LIMIT", keys), static_cast<int>(DataSet::kLimi));
}

TEST(ProblemRecordsConstraint, Kinds) {
  EXPECT_EQ(ConstraintKindOf(0), ConstraintKind::kFree);
  EXPECT_EQ(ConstraintKindOf(1), ConstraintKind::kFixed);
  EXPECT_EQ(ConstraintKindOf(2), ConstraintKind::kPayout);
  EXPECT_EQ(ConstraintKindOf(3), ConstraintKind::kFixedPermanent);
  EXPECT_EQ(ConstraintKindOf(4), ConstraintKind::kSlave);
  EXPECT_EQ(ConstraintKindOf(120), ConstraintKind::kSlave);
}

// ---------------------------------------------------------------------------------------------
// PROB

TEST_F(ProblemRecordsTest, ProbTable81) {
  // PROB data record of table 8-1: 11,10,2,,1,1,386
  const ProbRecord p = ParseProbRecord(Seq({"11", "10", "2", "", "1", "1", "386"}), &diags_);
  EXPECT_EQ(Messages(), "");
  EXPECT_EQ(p.nodes, 11);
  EXPECT_EQ(p.elements, 10);
  EXPECT_EQ(p.gravity_direction, 2);
  EXPECT_EQ(p.gravity_axis(), 1);
  EXPECT_EQ(p.gravity_sign(), 1);
  EXPECT_TRUE(p.dynamics);
  EXPECT_EQ(p.echo, InputEcho::kEchoWithSlopes);
  EXPECT_TRUE(p.user_drag);
  EXPECT_DOUBLE_EQ(p.gravity, 386.0);
  EXPECT_EQ(p.ship_file, 0);
  EXPECT_EQ(p.raw.words.size(), 6u);  // the raw record is kept
}

TEST_F(ProblemRecordsTest, ProbDefaults) {
  const ProbRecord p = ParseProbRecord(Seq({"11", "10", "-2"}), &diags_);
  EXPECT_EQ(Messages(), "");
  EXPECT_EQ(p.gravity_axis(), 1);
  EXPECT_EQ(p.gravity_sign(), -1);
  EXPECT_DOUBLE_EQ(p.gravity, 32.17);  // IDIR != 0 and GRAV not given
  EXPECT_EQ(p.echo, InputEcho::kEcho);
  EXPECT_FALSE(p.user_drag);
  EXPECT_TRUE(p.dynamics);

  const ProbRecord q = ParseProbRecord(Seq({"3", "2", "", "-1", "-1", "", "", "-2"}), &diags_);
  EXPECT_EQ(Messages(), "");
  EXPECT_EQ(q.gravity_axis(), -1);
  EXPECT_EQ(q.gravity_sign(), 0);
  EXPECT_DOUBLE_EQ(q.gravity, 0.0);  // no gravity: no default
  EXPECT_FALSE(q.dynamics);
  EXPECT_EQ(q.echo, InputEcho::kSuppress);
  EXPECT_EQ(q.ship_file, -2);
}

TEST_F(ProblemRecordsTest, ProbGravityWithoutDirectionWarns) {
  const ProbRecord p = ParseProbRecord(Seq({"3", "2", "0", "", "", "", "9.81"}), &diags_);
  EXPECT_EQ(Messages(),
            "t.sdn:7:61: warning: PROB record, word 7 (GRAV): IDIR is 0, so no weight acts; "
            "GRAV only turns the weights into masses (mass = weight / GRAV)\n");
  EXPECT_FALSE(diags_.has_errors());
  EXPECT_DOUBLE_EQ(p.gravity, 9.81);
}

TEST_F(ProblemRecordsTest, ProbErrors) {
  // Table 8-2 as OCR'd: "PROB;11,10.2,,1,1,386".
  ParseProbRecord(Seq({"11", "10.2", "", "1", "1", "386"}), &diags_);
  EXPECT_EQ(Messages(),
            "t.sdn:7:11: error: PROB record, word 2 (NE): expected an integer, found '10.2'\n");
}

TEST_F(ProblemRecordsTest, ProbInvalidCodes) {
  ParseProbRecord(Seq({"0", "-1", "4", "-2", "2", "", "", "", "7"}), &diags_);
  EXPECT_EQ(Messages(),
            "t.sdn:7:81: error: PROB record, word 9: unexpected '7' (this record has 8 words)\n"
            "t.sdn:7:1: error: PROB record, word 1 (NN): expected a positive number of nodes, "
            "found '0'\n"
            "t.sdn:7:11: error: PROB record, word 2 (NE): the number of elements must not be "
            "negative, found '-1'\n"
            "t.sdn:7:21: error: PROB record, word 3 (IDIR): invalid value 4 (allowed: 0 no "
            "gravity, +-1 X, +-2 Y, +-3 Z direction)\n"
            "t.sdn:7:31: error: PROB record, word 4 (JDYN): invalid value -2 (allowed: 0 or "
            "more with dynamics storage, -1 without)\n"
            "t.sdn:7:41: error: PROB record, word 5 (IPRO): invalid value 2 (allowed: 0 echo "
            "input, -1 suppress echo, 1 echo with slopes and transit times)\n");
}

TEST_F(ProblemRecordsTest, ProbMissingNodes) {
  ParseProbRecord(Rec({}), &diags_);
  EXPECT_EQ(Messages(),
            "t.sdn:7:1: error: PROB record, word 1 (NN): expected a positive "
            "number of nodes, found nothing\n");
}

// ---------------------------------------------------------------------------------------------
// REST

TEST_F(ProblemRecordsTest, RestTable86) {
  // REST;NEW,1 of table 8-6.
  const RestartRecord r = ParseRestartRecord(Seq({"NEW", "1"}), &diags_);
  EXPECT_EQ(Messages(), "");
  EXPECT_EQ(r.type, RestartType::kNew);
  EXPECT_EQ(r.tape, 1);
  EXPECT_EQ(r.file_record, 0);
  EXPECT_FALSE(r.check_id);
  EXPECT_EQ(r.check_word, "");
}

TEST_F(ProblemRecordsTest, RestAllWords) {
  const RestartRecord r =
      ParseRestartRecord(Seq({"dyn", "3", "4", "-1", "1", "10", "2", "0.05", "300", "0.6", "0.3",
                              "0.1", "1.5", "50", "'TOWED BODY'"}),
                         &diags_);
  EXPECT_EQ(Messages(), "");
  EXPECT_EQ(r.type, RestartType::kDyn);
  EXPECT_EQ(r.tape, 3);
  EXPECT_EQ(r.file_record, 4);
  EXPECT_EQ(r.save_flag, -1);
  EXPECT_TRUE(r.check_id);
  EXPECT_EQ(r.print_steps, 10);
  EXPECT_EQ(r.debug, 2);
  EXPECT_DOUBLE_EQ(r.time_step, 0.05);
  EXPECT_DOUBLE_EQ(r.max_time, 300.0);
  EXPECT_DOUBLE_EQ(r.gamma, 0.6);
  EXPECT_DOUBLE_EQ(r.beta, 0.3);
  EXPECT_DOUBLE_EQ(r.alpha, 0.1);
  EXPECT_DOUBLE_EQ(r.output_interval, 1.5);
  EXPECT_DOUBLE_EQ(r.restart_interval, 50.0);
  EXPECT_EQ(r.check_word, "TOWED BODY");

  EXPECT_EQ(ParseRestartRecord(Seq({"DEAD", "1"}), &diags_).type, RestartType::kDead);
  EXPECT_EQ(ParseRestartRecord(Seq({"LIVE", "2"}), &diags_).type, RestartType::kLive);
  EXPECT_EQ(Messages(), "");
}

TEST_F(ProblemRecordsTest, RestErrors) {
  ParseRestartRecord(Seq({"FOO", "5", "", "", "1"}), &diags_);
  ParseRestartRecord(Seq({"", "1"}), &diags_);
  EXPECT_EQ(Messages(),
            "t.sdn:7:1: error: REST record, word 1 (TYPE): expected NEW, DEAD, LIVE or DYN, "
            "found 'FOO'\n"
            "t.sdn:7:11: error: REST record, word 2 (NTAPE): expected a file code 1, 2, 3 or 4, "
            "found '5'\n"
            "t.sdn:7:1: error: REST record, word 15 (CHKWRD): IDCHK is 1 but no label check "
            "word is given\n"
            "t.sdn:7:1: error: REST record, word 1 (TYPE): expected NEW, DEAD, LIVE or DYN, "
            "found nothing\n");
}

TEST_F(ProblemRecordsTest, RestNewIgnoresContinuationWords) {
  const RestartRecord r =
      ParseRestartRecord(Rec({{1, "NEW"}, {2, "1"}, {8, "0.5"}, {15, "ABCDEFGHIJKL"}}), &diags_);
  EXPECT_EQ(Messages(),
            "t.sdn:7:71: warning: REST record, word 8 (DTT): ignored when TYPE is NEW\n"
            "t.sdn:7:141: warning: REST record, word 15 (CHKWRD): only the first 10 characters "
            "are compared\n");
  EXPECT_EQ(r.check_word, "ABCDEFGHIJ");
}

// ---------------------------------------------------------------------------------------------
// BLOC

TEST_F(ProblemRecordsTest, BlocMappingAndDefaults) {
  Parse(DataSet::kBloc, Rec({{1, "3"}, {2, "10"}, {5, "2"}}));  // table 8-7: 3,10,W5,2
  Parse(DataSet::kBloc, Seq({"1", "2", "8", "3", "1"}), 2);
  EXPECT_EQ(Messages(), "");
  ASSERT_EQ(def_.bloc.size(), 2u);
  const BlocRecord& a = def_.bloc[0];
  EXPECT_EQ(a.ordinal, 1);
  EXPECT_EQ(a.body, 3);
  EXPECT_EQ(a.first_node, 10);
  EXPECT_EQ(a.last_node, 10);  // note 3: one location
  EXPECT_EQ(a.increment, 1);
  EXPECT_EQ(a.limit_set, 2);
  const BlocRecord& b = def_.bloc[1];
  EXPECT_EQ(b.ordinal, 2);
  EXPECT_EQ(b.body, 1);
  EXPECT_EQ(b.first_node, 2);
  EXPECT_EQ(b.last_node, 8);
  EXPECT_EQ(b.increment, 3);
  EXPECT_EQ(b.limit_set, 1);
}

TEST_F(ProblemRecordsTest, BlocErrors) {
  Parse(DataSet::kBloc, Seq({"", "4", "", "", "-1", "9"}), 4);
  EXPECT_EQ(Messages(),
            "t.sdn:7:51: error: BLOC record 4, word 6: unexpected '9' (this record has 5 "
            "words)\n"
            "t.sdn:7:1: error: BLOC record 4, word 1 (LBODN): expected a positive body number, "
            "found nothing\n"
            "t.sdn:7:41: error: BLOC record 4, word 5 (LIMSET): expected a positive limit set "
            "number, found '-1'\n");
  EXPECT_EQ(def_.bloc.size(), 1u);  // appended anyway
}

// ---------------------------------------------------------------------------------------------
// BODY

TEST_F(ProblemRecordsTest, BodySphereDefaults) {
  Parse(DataSet::kBody, Seq({"1", "", "-580.9", "12"}));  // table 8-1
  EXPECT_EQ(Messages(), "");
  const BodyRecord& b = def_.body.at(0);
  EXPECT_EQ(b.number, 1);
  EXPECT_EQ(b.drag_code, 0);
  EXPECT_DOUBLE_EQ(b.buoyancy, -580.9);
  EXPECT_DOUBLE_EQ(b.diameter, 12.0);
  EXPECT_DOUBLE_EQ(b.length, 0.0);
  EXPECT_FALSE(b.cylinder());
  EXPECT_DOUBLE_EQ(b.added_mass_coefficient, 0.5);
  EXPECT_EQ(b.medium, 1);
}

TEST_F(ProblemRecordsTest, BodyCylinderAllWords) {
  Parse(DataSet::kBody, Seq({"2", "3", "2000", "8", "20", "", "15", "20", "1e4", "2"}));
  EXPECT_EQ(Messages(), "");
  const BodyRecord& b = def_.body.at(0);
  EXPECT_EQ(b.drag_code, 3);
  EXPECT_TRUE(b.cylinder());
  EXPECT_DOUBLE_EQ(b.length, 20.0);
  EXPECT_DOUBLE_EQ(b.added_mass_coefficient, 1.0);  // cylinder default
  EXPECT_DOUBLE_EQ(b.wind_drag, 15.0);
  EXPECT_DOUBLE_EQ(b.current_drag, 20.0);
  EXPECT_DOUBLE_EQ(b.moment_of_inertia, 1e4);
  EXPECT_EQ(b.medium, 2);
  Parse(DataSet::kBody, Seq({"3", "", "1", "1", "", "0.7"}), 2);
  EXPECT_DOUBLE_EQ(def_.body.at(1).added_mass_coefficient, 0.7);
}

TEST_F(ProblemRecordsTest, BodyErrors) {
  Parse(DataSet::kBody, Seq({"1", "", "10", "-2", "", "", "", "", "", "3"}));
  EXPECT_EQ(Messages(),
            "t.sdn:7:31: error: BODY record 1, word 4 (DBU): must not be negative, found '-2'\n"
            "t.sdn:7:91: error: BODY record 1, word 10 (MEDMB): invalid value 3 (allowed: 1, 2; "
            "SEADYN allows two fluids)\n");
}

// ---------------------------------------------------------------------------------------------
// ELEM

TEST_F(ProblemRecordsTest, ElemTable87) {
  // 1,1,2,,1,W8,1,1000 and 4,4,5,,2 of table 8-7.
  Parse(DataSet::kElem, Rec({{1, "1"}, {2, "1"}, {3, "2"}, {5, "1"}, {8, "1"}, {9, "1000"}}));
  Parse(DataSet::kElem, Seq({"4", "4", "5", "", "2"}), 2);
  EXPECT_EQ(Messages(), "");
  ASSERT_EQ(def_.elem.size(), 2u);
  const ElemRecord& e = def_.elem[0];
  EXPECT_EQ(e.number, 1);
  EXPECT_EQ(e.first_node, 1);
  EXPECT_EQ(e.second_node, 2);
  EXPECT_EQ(e.material, 1);
  EXPECT_EQ(e.kind, ElementKind::kTensionOnly);
  EXPECT_EQ(e.node_increment, 1);
  EXPECT_EQ(e.initial_state, InitialState::kUnstretched);
  EXPECT_TRUE(e.initial_state_given);
  EXPECT_DOUBLE_EQ(e.tension, 1000.0);
  EXPECT_DOUBLE_EQ(e.unstretched_length, 0.0);
  EXPECT_EQ(e.catenary_line, 0);
  EXPECT_EQ(e.medium, 1);
  const ElemRecord& f = def_.elem[1];
  EXPECT_EQ(f.ordinal, 2);
  EXPECT_EQ(f.material, 2);
  EXPECT_FALSE(f.initial_state_given);
  EXPECT_EQ(f.initial_state, InitialState::kEquilibrium);
}

TEST_F(ProblemRecordsTest, ElemAllWords) {
  Parse(DataSet::kElem, Seq({"7", "3", "9", "99", "2", "1", "-2", "2", "50", "120.5", "2"}));
  EXPECT_EQ(Messages(), "");
  const ElemRecord& e = def_.elem.at(0);
  EXPECT_EQ(e.kind, ElementKind::kCompression);
  EXPECT_EQ(e.node_increment, -2);
  EXPECT_EQ(e.initial_state, InitialState::kGuessedDeformed);
  EXPECT_DOUBLE_EQ(e.unstretched_length, 120.5);
  EXPECT_EQ(e.medium, 2);
}

TEST_F(ProblemRecordsTest, ElemExplicitZeroIsigoIsGiven) {
  Parse(DataSet::kElem, Seq({"1", "1", "2", "", "1", "", "", "0"}));
  EXPECT_EQ(Messages(), "");
  EXPECT_TRUE(def_.elem.at(0).initial_state_given);
  EXPECT_EQ(def_.elem.at(0).initial_state, InitialState::kEquilibrium);
}

TEST_F(ProblemRecordsTest, ElemCatenaryFromLine) {
  Parse(DataSet::kElem, Seq({"1", "1", "2", "", "1", "-1", "", "", "", "-2"}));
  EXPECT_EQ(Messages(), "");
  const ElemRecord& e = def_.elem.at(0);
  EXPECT_EQ(e.kind, ElementKind::kCatenary);
  EXPECT_EQ(e.catenary_line, 2);
  EXPECT_DOUBLE_EQ(e.unstretched_length, 0.0);
}

TEST_F(ProblemRecordsTest, ElemInvalidCodes) {
  Parse(DataSet::kElem, Seq({"3", "10.2", "", "", "1", "2", "", "3", "", "-1.5", "3"}), 3);
  EXPECT_EQ(Messages(),
            "t.sdn:7:11: error: ELEM record 3, word 2 (IT1): expected an integer, found '10.2'\n"
            "t.sdn:7:1: error: ELEM record 3, word 3 (IT2): expected a positive node number, "
            "found nothing\n"
            "t.sdn:7:51: error: ELEM record 3, word 6 (KOMP): invalid value 2 (allowed: 0 "
            "tension only, 1 compression, -1 catenary)\n"
            "t.sdn:7:71: error: ELEM record 3, word 8 (ISIGO): invalid value 3 (allowed: 0 "
            "equilibrium, 1 unstretched, 2 guessed deformed state)\n"
            "t.sdn:7:91: error: ELEM record 3, word 10 (DSO): expected an unstretched length or "
            "minus a LINE catenary number, found '-1.5'\n"
            "t.sdn:7:101: error: ELEM record 3, word 11 (MEDIUM): invalid value 3 (allowed: 1, "
            "2; SEADYN allows two fluids)\n");
  ASSERT_EQ(def_.elem.size(), 1u);
  EXPECT_EQ(def_.elem[0].ordinal, 3);
}

TEST_F(ProblemRecordsTest, ElemCatenaryNeedsLength) {
  Parse(DataSet::kElem, Seq({"1", "1", "2", "", "1", "-1"}));
  EXPECT_EQ(Messages(),
            "t.sdn:7:1: error: ELEM record 1, word 10 (DSO): a catenary element "
            "(KOMP = -1) needs its unstretched length, found nothing\n");
}

TEST_F(ProblemRecordsTest, ElemTooManyWords) {
  Parse(DataSet::kElem, Seq({"1", "1", "2", "", "1", "", "", "", "", "", "", "5"}));
  EXPECT_EQ(Messages(),
            "t.sdn:7:111: error: ELEM record 1, word 12: unexpected '5' (this "
            "record has 11 words)\n");
}

// ---------------------------------------------------------------------------------------------
// FLOW

TEST_F(ProblemRecordsTest, FlowUniform) {
  Parse(DataSet::kFlow, Seq({"1", "1", "212.8"}));  // table 8-1
  Parse(DataSet::kFlow, Seq({"2", "-3", "1", "2", "3", "4", "5", "6", "7", "8", "9", "10"}), 2);
  EXPECT_EQ(Messages(), "");
  const FlowRecord& f = def_.flow.at(0);
  EXPECT_EQ(f.number, 1);
  EXPECT_EQ(f.code, 1);
  EXPECT_FALSE(f.user_defined());
  EXPECT_DOUBLE_EQ(f.parameters[0], 212.8);
  EXPECT_DOUBLE_EQ(f.parameters[1], 0.0);
  const FlowRecord& g = def_.flow.at(1);
  EXPECT_EQ(g.code, -3);
  EXPECT_TRUE(g.user_defined());
  EXPECT_DOUBLE_EQ(g.parameters[9], 10.0);
}

TEST_F(ProblemRecordsTest, FlowInvalidCodes) {
  Parse(DataSet::kFlow, Seq({"1", "2"}));
  Parse(DataSet::kFlow, Seq({"2", "", "", "", "", "", "", "", "", "", "", "", "1"}), 2);
  EXPECT_EQ(Messages(),
            "t.sdn:7:11: error: FLOW record 1, word 2 (IFLCOD): invalid value 2 (allowed: 1 "
            "uniform velocity field, or a negative user flow-field number)\n"
            "t.sdn:7:121: error: FLOW record 2, word 13: unexpected '1' (this record has 12 "
            "words)\n"
            "t.sdn:7:1: error: FLOW record 2, word 2 (IFLCOD): invalid value 0 (allowed: 1 "
            "uniform velocity field, or a negative user flow-field number)\n");
}

// ---------------------------------------------------------------------------------------------
// FLUI

TEST_F(ProblemRecordsTest, FluiGivenProperties) {
  Parse(DataSet::kFlui, Seq({"0", "0", ".00252", ".037"}));  // table 8-1 (inch units)
  EXPECT_EQ(Messages(), "");
  const FluiRecord& f = def_.flui.at(0);
  EXPECT_DOUBLE_EQ(f.surface, 0.0);
  EXPECT_TRUE(f.surface_given);
  EXPECT_EQ(f.properties, FluidProperties::kGiven);
  EXPECT_DOUBLE_EQ(f.viscosity, 0.00252);
  EXPECT_DOUBLE_EQ(f.specific_weight, 0.037);
}

TEST_F(ProblemRecordsTest, FluiSeawaterAndAirResolved) {
  Parse(DataSet::kFlui, Seq({"14400", "1"}));  // table 8-8
  Parse(DataSet::kFlui, Seq({"", "2"}), 2);
  EXPECT_EQ(Messages(), "");
  ASSERT_EQ(def_.flui.size(), 2u);
  EXPECT_DOUBLE_EQ(def_.flui[0].surface, 14400.0);
  EXPECT_EQ(def_.flui[0].properties, FluidProperties::kSeawater);
  EXPECT_DOUBLE_EQ(def_.flui[0].viscosity, 1.30e-5);
  EXPECT_DOUBLE_EQ(def_.flui[0].specific_weight, 64.0);
  EXPECT_FALSE(def_.flui[1].surface_given);
  EXPECT_EQ(def_.flui[1].properties, FluidProperties::kAir);
  EXPECT_DOUBLE_EQ(def_.flui[1].viscosity, 1.68e-4);
  EXPECT_DOUBLE_EQ(def_.flui[1].specific_weight, 0.0765);
}

TEST_F(ProblemRecordsTest, FluiErrors) {
  Parse(DataSet::kFlui, Seq({"0", "3"}));
  Parse(DataSet::kFlui, Seq({"0", "1", "2.0"}), 2);
  Parse(DataSet::kFlui, Seq({"100", "2"}), 3);
  EXPECT_EQ(Messages(),
            "t.sdn:7:11: error: FLUI record 1, word 2 (property code): invalid value 3 "
            "(allowed: 0 given in words 3 and 4, 1 seawater, 2 air)\n"
            "t.sdn:7:21: warning: FLUI record 2, word 3 (FVISC): ignored: property code 1 "
            "gives the seawater value\n"
            "t.sdn:7:1: error: FLUI record 3: SEADYN allows two fluids (appendix J)\n");
  EXPECT_EQ(def_.flui.size(), 2u);  // the third is dropped
  EXPECT_EQ(def_.order.size(), 2u);
}

// ---------------------------------------------------------------------------------------------
// INVE

TEST_F(ProblemRecordsTest, InveDefaultsAndWords) {
  Parse(DataSet::kInve, Rec({}));
  Parse(DataSet::kInve, Seq({"2.2", "12", "0.083", "1"}), 2);
  EXPECT_EQ(Messages(), "");
  const InveRecord& a = def_.inve.at(0);
  EXPECT_DOUBLE_EQ(a.force_factor, 1.0);
  EXPECT_DOUBLE_EQ(a.buoy_length_factor, 1.0);
  EXPECT_DOUBLE_EQ(a.line_diameter_factor, 1.0);
  EXPECT_FALSE(a.print_inventory);
  const InveRecord& b = def_.inve.at(1);
  EXPECT_DOUBLE_EQ(b.force_factor, 2.2);
  EXPECT_DOUBLE_EQ(b.buoy_length_factor, 12.0);
  EXPECT_DOUBLE_EQ(b.line_diameter_factor, 0.083);
  EXPECT_TRUE(b.print_inventory);
}

TEST_F(ProblemRecordsTest, InveInvalidFlag) {
  Parse(DataSet::kInve, Seq({"", "", "", "2"}));
  EXPECT_EQ(Messages(),
            "t.sdn:7:31: error: INVE record 1, word 4 (INVENT): invalid value 2 "
            "(allowed: 0 do not print, 1 print all inventory entries)\n");
}

// ---------------------------------------------------------------------------------------------
// LIMI

TEST_F(ProblemRecordsTest, LimiTable87) {
  Parse(DataSet::kLimi, Seq({"1", "", "1"}));                  // surface
  Parse(DataSet::kLimi, Seq({"2", "5000", "1", "", "1"}), 2);  // bottom
  Parse(DataSet::kLimi, Seq({"3", "-20", "0.5", "1.2", "3"}), 3);
  EXPECT_EQ(Messages(), "");
  ASSERT_EQ(def_.limi.size(), 3u);
  EXPECT_EQ(def_.limi[0].number, 1);
  EXPECT_DOUBLE_EQ(def_.limi[0].coordinate, 0.0);
  EXPECT_DOUBLE_EQ(def_.limi[0].tolerance, 1.0);
  EXPECT_DOUBLE_EQ(def_.limi[0].release_factor, 1.001);
  EXPECT_EQ(def_.limi[0].kind, LimitKind::kSurface);
  EXPECT_DOUBLE_EQ(def_.limi[1].coordinate, 5000.0);
  EXPECT_EQ(def_.limi[1].kind, LimitKind::kBottom);
  EXPECT_DOUBLE_EQ(def_.limi[2].coordinate, -20.0);
  EXPECT_DOUBLE_EQ(def_.limi[2].release_factor, 1.2);
  EXPECT_EQ(def_.limi[2].kind, LimitKind::kBottomAllComponents);
}

TEST_F(ProblemRecordsTest, LimiInvalidJancr) {
  Parse(DataSet::kLimi, Seq({"1", "0", "5", "", "2"}));
  EXPECT_EQ(Messages(),
            "t.sdn:7:41: error: LIMI record 1, word 5 (JANCR): invalid value 2 "
            "(allowed: 0 surface limit, 1 bottom limit, 3 bottom limit holding all "
            "components)\n");
}

// ---------------------------------------------------------------------------------------------
// LINE

TEST_F(ProblemRecordsTest, LineTable87) {
  // LINE;5,4,10,W7,2,.5,1000 then 2,1,4.
  Parse(DataSet::kLine, Rec({{1, "5"}, {2, "4"}, {3, "10"}, {7, "2"}, {8, ".5"}, {9, "1000"}}));
  Parse(DataSet::kLine, Seq({"2", "1", "4"}), 2);
  EXPECT_EQ(Messages(), "");
  const LineRecord& a = def_.line.at(0);
  EXPECT_EQ(a.count, 5);
  EXPECT_EQ(a.start_node, 4);
  EXPECT_EQ(a.end_node, 10);
  EXPECT_EQ(a.increment, 1);
  EXPECT_EQ(a.copy, BoundaryCopy::kNone);
  EXPECT_EQ(a.first_node, 0);  // NOLD + KSKP, resolved by the builder
  EXPECT_EQ(a.shape, LineShape::kCatenaryFree);
  EXPECT_TRUE(a.catenary());
  EXPECT_DOUBLE_EQ(a.catenary_weight, 0.5);
  EXPECT_DOUBLE_EQ(a.catenary_tension, 1000.0);
  EXPECT_EQ(a.catenary_limit_set, 0);
  const LineRecord& b = def_.line.at(1);
  EXPECT_EQ(b.shape, LineShape::kStraight);
  EXPECT_FALSE(b.catenary());
}

TEST_F(ProblemRecordsTest, LineAllWords) {
  Parse(DataSet::kLine, Seq({"0", "3", "9", "-2", "2", "20", "3", "1.5", "700", "4"}));
  EXPECT_EQ(Messages(), "");
  const LineRecord& a = def_.line.at(0);
  EXPECT_EQ(a.count, 0);
  EXPECT_EQ(a.increment, -2);
  EXPECT_EQ(a.copy, BoundaryCopy::kFromEnd);
  EXPECT_EQ(a.first_node, 20);
  EXPECT_EQ(a.shape, LineShape::kCatenaryNoBottomNodes);
  EXPECT_EQ(a.catenary_limit_set, 4);
  Parse(DataSet::kLine, Seq({"1", "1", "2", "", "1", "", "1"}), 2);
  EXPECT_EQ(def_.line.at(1).copy, BoundaryCopy::kFromStart);
  EXPECT_EQ(def_.line.at(1).shape, LineShape::kCatenaryOnBottom);
}

TEST_F(ProblemRecordsTest, LineInvalidCodes) {
  Parse(DataSet::kLine, Seq({"-1", "4", "10", "", "3", "", "5"}), 2);
  EXPECT_EQ(Messages(),
            "t.sdn:7:1: error: LINE record 2, word 1 (NUMN): the number of nodes must not be "
            "negative, found '-1'\n"
            "t.sdn:7:41: error: LINE record 2, word 5 (NBC): invalid value 3 (allowed: 0 no "
            "constraints, 1 copy from node NOLD, 2 copy from node I)\n"
            "t.sdn:7:61: error: LINE record 2, word 7 (NCAT): invalid value 5 (allowed: 0 "
            "straight line, 1 catenary laid flat on the bottom, 2 catenary with free sag, 3 "
            "catenary with no nodes on the bottom)\n");
}

// ---------------------------------------------------------------------------------------------
// LLOC

TEST_F(ProblemRecordsTest, LlocMappingAndDefaults) {
  Parse(DataSet::kLloc, Seq({"1", "5"}));
  Parse(DataSet::kLloc, Seq({"2", "3", "9", "2"}), 2);
  EXPECT_EQ(Messages(), "");
  EXPECT_EQ(def_.lloc.at(0).limit_set, 1);
  EXPECT_EQ(def_.lloc.at(0).first_node, 5);
  EXPECT_EQ(def_.lloc.at(0).last_node, 5);
  EXPECT_EQ(def_.lloc.at(0).increment, 1);
  EXPECT_EQ(def_.lloc.at(1).last_node, 9);
  EXPECT_EQ(def_.lloc.at(1).increment, 2);
}

TEST_F(ProblemRecordsTest, LlocMissingNode) {
  Parse(DataSet::kLloc, Seq({"1"}));
  EXPECT_EQ(Messages(),
            "t.sdn:7:1: error: LLOC record 1, word 2 (LBEG): expected a positive "
            "node number, found nothing\n");
}

// ---------------------------------------------------------------------------------------------
// MATE

TEST_F(ProblemRecordsTest, MatePowerLawTable81) {
  // 1,1,.35,.014112,1,W8,0,1.92E5,1
  Parse(DataSet::kMate, Rec({{1, "1"},
                             {2, "1"},
                             {3, ".35"},
                             {4, ".014112"},
                             {5, "1"},
                             {8, "0"},
                             {9, "1.92E5"},
                             {10, "1"}}));
  EXPECT_EQ(Messages(), "");
  const MateRecord& m = def_.mate.at(0);
  EXPECT_EQ(m.number, 1);
  EXPECT_EQ(m.drag_code, 1);
  EXPECT_DOUBLE_EQ(m.diameter, 0.35);
  EXPECT_DOUBLE_EQ(m.weight, 0.014112);
  EXPECT_EQ(m.medium, 1);
  EXPECT_DOUBLE_EQ(m.added_mass_coefficient, 1.0);
  EXPECT_DOUBLE_EQ(m.ultimate_tension, 0.0);
  EXPECT_EQ(m.table_size, 0);
  EXPECT_EQ(m.law, MaterialLaw::kPowerLaw);
  EXPECT_DOUBLE_EQ(m.power_a, 1.92e5);
  EXPECT_DOUBLE_EQ(m.power_b, 1.0);
  EXPECT_TRUE(m.table.empty());
}

TEST_F(ProblemRecordsTest, MatePowerLawDampingAndDefaultExponent) {
  Parse(DataSet::kMate, Seq({"2", "", ".2", ".5", "2", "1.5", "9000", "", "1e4", "", "30", "400"}));
  EXPECT_EQ(Messages(), "");
  const MateRecord& m = def_.mate.at(0);
  EXPECT_EQ(m.medium, 2);
  EXPECT_DOUBLE_EQ(m.added_mass_coefficient, 1.5);
  EXPECT_DOUBLE_EQ(m.ultimate_tension, 9000.0);
  EXPECT_DOUBLE_EQ(m.power_a, 1e4);
  EXPECT_DOUBLE_EQ(m.power_b, 1.0);  // not given: linear
  EXPECT_DOUBLE_EQ(m.damping_ca, 30.0);
  EXPECT_DOUBLE_EQ(m.damping_ea, 400.0);
}

TEST_F(ProblemRecordsTest, MateTable) {
  // IE = 3: pairs at words 9-10, 13-14, 15-16; damping at 11-12.
  Parse(DataSet::kMate, Seq({"1", "", ".1", ".02", "", "", "", "3", "-100", "-0.01", "5", "6", "0",
                             "0", "1000", "0.02"}));
  EXPECT_EQ(Messages(), "");
  const MateRecord& m = def_.mate.at(0);
  EXPECT_EQ(m.law, MaterialLaw::kTable);
  EXPECT_EQ(m.table_size, 3);
  ASSERT_EQ(m.table.size(), 3u);
  EXPECT_DOUBLE_EQ(m.table[0].tension, -100.0);
  EXPECT_DOUBLE_EQ(m.table[0].strain, -0.01);
  EXPECT_DOUBLE_EQ(m.table[1].tension, 0.0);
  EXPECT_DOUBLE_EQ(m.table[1].strain, 0.0);
  EXPECT_DOUBLE_EQ(m.table[2].tension, 1000.0);
  EXPECT_DOUBLE_EQ(m.table[2].strain, 0.02);
  EXPECT_DOUBLE_EQ(m.damping_ca, 5.0);
  EXPECT_DOUBLE_EQ(m.damping_ea, 6.0);
}

TEST_F(ProblemRecordsTest, MateWordCountFollowsIe) {
  // IE = 1: 12 words; word 13 is an error. IE = 3: 16 words; word 17 is an error.
  Parse(DataSet::kMate, Rec({{1, "1"}, {8, "1"}, {9, "10"}, {10, ".1"}, {13, "20"}}));
  Parse(DataSet::kMate, Rec({{1, "2"}, {8, "3"}, {9, "1"}, {13, "2"}, {15, "3"}, {17, "4"}}), 2);
  EXPECT_EQ(Messages(),
            "t.sdn:7:121: error: MATE record 1, word 13: unexpected '20' (this record has 12 "
            "words)\n"
            "t.sdn:7:161: error: MATE record 2, word 17: unexpected '4' (this record has 16 "
            "words)\n");
  EXPECT_EQ(def_.mate.at(0).table.size(), 1u);
}

TEST_F(ProblemRecordsTest, MateTableLimitAndOrder) {
  Parse(DataSet::kMate, Rec({{1, "1"}, {8, "21"}}));
  Parse(DataSet::kMate,
        Rec({{1, "2"}, {8, "2"}, {9, "600"}, {10, ".01"}, {13, "500"}, {14, ".02"}}), 2);
  Parse(DataSet::kMate, Rec({{1, "3"}, {8, "-1"}}), 3);
  EXPECT_EQ(Messages(),
            "t.sdn:7:71: error: MATE record 1, word 8 (IE): invalid value 21 (allowed: 0 for "
            "the power law T = a*strain^b, 1 to 20 table points)\n"
            "t.sdn:7:1: error: MATE record 1, word 9 (a): the power law T = a*strain^b needs a "
            "positive a, found nothing\n"
            "t.sdn:7:121: error: MATE record 2, word 13 (TT2): table tensions must increase "
            "(note 2): point 2 tension '500' does not exceed point 1's\n"
            "t.sdn:7:71: error: MATE record 3, word 8 (IE): invalid value -1 (allowed: 0 for "
            "the power law T = a*strain^b, 1 to 20 table points)\n"
            "t.sdn:7:1: error: MATE record 3, word 9 (a): the power law T = a*strain^b needs a "
            "positive a, found nothing\n");
}

TEST_F(ProblemRecordsTest, MateTwentyPointTable) {
  std::vector<std::pair<int, std::string>> w = {{1, "1"}, {8, "20"}};
  for (int k = 0; k < 20; ++k) {
    const int tw = k == 0 ? 9 : 11 + 2 * k;
    w.emplace_back(tw, std::to_string(100 * (k + 1)));
    w.emplace_back(tw + 1, std::to_string(0.001 * (k + 1)));
  }
  Parse(DataSet::kMate, Rec(w));
  EXPECT_EQ(Messages(), "");
  const MateRecord& m = def_.mate.at(0);
  ASSERT_EQ(m.table.size(), 20u);
  EXPECT_DOUBLE_EQ(m.table[19].tension, 2000.0);
  EXPECT_DOUBLE_EQ(m.table[19].strain, 0.02);
  EXPECT_EQ(m.raw.size(), 50);  // 14 + 2*(20-2) words
}

// ---------------------------------------------------------------------------------------------
// NODE

TEST_F(ProblemRecordsTest, NodeGenerationAndFixity) {
  // Table 8-1: 1,,,3360 and 11,1,W6,1,1,1.
  Parse(DataSet::kNode, Rec({{1, "1"}, {4, "3360"}}));
  Parse(DataSet::kNode, Rec({{1, "11"}, {2, "1"}, {6, "1"}, {7, "1"}, {8, "1"}}), 2);
  EXPECT_EQ(Messages(), "");
  const NodeRecord& a = def_.node.at(0);
  EXPECT_EQ(a.number, 1);
  EXPECT_EQ(a.generation_increment, 0);
  EXPECT_DOUBLE_EQ(a.position[0], 0.0);
  EXPECT_DOUBLE_EQ(a.position[1], 3360.0);
  EXPECT_DOUBLE_EQ(a.position[2], 0.0);
  EXPECT_EQ(a.constraint_kind(0), ConstraintKind::kFree);
  EXPECT_FALSE(a.degrees);
  const NodeRecord& b = def_.node.at(1);
  EXPECT_EQ(b.generation_increment, 1);
  EXPECT_EQ(b.constraints, (std::array<int, 3>{1, 1, 1}));
  EXPECT_EQ(b.constraint_kind(2), ConstraintKind::kFixed);
  EXPECT_FALSE(b.slave());
}

TEST_F(ProblemRecordsTest, NodePayoutSlaveAndDegrees) {
  Parse(DataSet::kNode, Rec({{1, "5"}, {3, "29739"}, {4, "14400"}, {6, "2"}, {7, "2"}, {8, "3"}}));
  Parse(DataSet::kNode, Seq({"12", "", "1.5", "-2", "3.25", "10", "10", "0", "DEGREE"}), 2);
  Parse(DataSet::kNode, Seq({"13", "", "", "", "", "", "", "", "radians"}), 3);
  EXPECT_EQ(Messages(), "");
  const NodeRecord& a = def_.node.at(0);
  EXPECT_EQ(a.constraint_kind(0), ConstraintKind::kPayout);
  EXPECT_EQ(a.constraint_kind(2), ConstraintKind::kFixedPermanent);
  EXPECT_EQ(a.master_node(0), 0);
  const NodeRecord& b = def_.node.at(1);
  EXPECT_DOUBLE_EQ(b.position[2], 3.25);
  EXPECT_EQ(b.constraint_kind(0), ConstraintKind::kSlave);
  EXPECT_EQ(b.master_node(0), 10);
  EXPECT_EQ(b.master_node(1), 10);
  EXPECT_EQ(b.master_node(2), 0);
  EXPECT_TRUE(b.slave());
  EXPECT_TRUE(b.degrees);
  EXPECT_FALSE(def_.node.at(2).degrees);
}

TEST_F(ProblemRecordsTest, NodeErrors) {
  Parse(DataSet::kNode, Seq({"4", "-2", "A", "", "", "-1", "", "", "GRAD"}), 6);
  Parse(DataSet::kNode, Seq({"5", "", "", "", "", "", "", "", "1"}), 7);
  EXPECT_EQ(Messages(),
            "t.sdn:7:11: error: NODE record 6, word 2 (KSKP): the node generation increment "
            "cannot be negative (note 5), found '-2'\n"
            "t.sdn:7:21: error: NODE record 6, word 3 (X): expected a number, found 'A'\n"
            "t.sdn:7:51: error: NODE record 6, word 6 (NODFIX X): invalid value -1 (allowed: 0 "
            "free, 1 fixed, 2 payout, 3 fixed without release, N > 3 slaved to node N)\n"
            "t.sdn:7:81: error: NODE record 6, word 9 (DFLAG): expected DEGREE (or RADIAN), "
            "found 'GRAD'\n"
            "t.sdn:7:81: error: NODE record 7, word 9 (DFLAG): expected DEGREE, found '1'\n");
}

// ---------------------------------------------------------------------------------------------
// SHIP

TEST_F(ProblemRecordsTest, ShipDefaults) {
  Parse(DataSet::kShip, Seq({"20", "1"}));
  EXPECT_EQ(Messages(), "");
  const ShipRecord& s = def_.ship.at(0);
  EXPECT_EQ(s.node, 20);
  EXPECT_EQ(s.load_source, 1);
  EXPECT_DOUBLE_EQ(s.propeller_coefficient, 1.0);
  EXPECT_DOUBLE_EQ(s.resistance_coefficient, 0.0);
  EXPECT_DOUBLE_EQ(s.wetted_surface_coefficient, 2.70);
  EXPECT_DOUBLE_EQ(s.midship_coefficient, 0.98);
  EXPECT_DOUBLE_EQ(s.wind_force_factor, 1.0);
  EXPECT_DOUBLE_EQ(s.current_force_factor, 1.0);
  EXPECT_DOUBLE_EQ(s.length_factor, 1.0);
  EXPECT_DOUBLE_EQ(s.velocity_factor, 1.0);
  EXPECT_EQ(s.restoring, (std::array<double, 4>{1e22, 1e22, 1e22, 0.0}));
  EXPECT_DOUBLE_EQ(s.water_depth, 0.0);  // no draft: the builder uses the file's
  EXPECT_FALSE(s.water_depth_given);
}

TEST_F(ProblemRecordsTest, ShipAllWords) {
  Parse(DataSet::kShip, Seq({"20",     "-1",     "1.1", "0.004", "2.6",   "0.97", "500",  "3000",
                             "12000",  "480",    "70",  "25",    "2.5e5", "60",   "2240", "2.1",
                             "0.3048", "1.6878", "1e5", "2e8",   "3e9",   "4e3",  "300"}));
  EXPECT_EQ(Messages(), "");
  const ShipRecord& s = def_.ship.at(0);
  EXPECT_EQ(s.load_source, -1);
  EXPECT_DOUBLE_EQ(s.propeller_coefficient, 1.1);
  EXPECT_DOUBLE_EQ(s.resistance_coefficient, 0.004);
  EXPECT_DOUBLE_EQ(s.wetted_surface_coefficient, 2.6);
  EXPECT_DOUBLE_EQ(s.midship_coefficient, 0.97);
  EXPECT_DOUBLE_EQ(s.length, 500.0);
  EXPECT_DOUBLE_EQ(s.end_wind_area, 3000.0);
  EXPECT_DOUBLE_EQ(s.side_wind_area, 12000.0);
  EXPECT_DOUBLE_EQ(s.waterline_length, 480.0);
  EXPECT_DOUBLE_EQ(s.beam, 70.0);
  EXPECT_DOUBLE_EQ(s.draft, 25.0);
  EXPECT_DOUBLE_EQ(s.displacement, 2.5e5);
  EXPECT_DOUBLE_EQ(s.propeller_area, 60.0);
  EXPECT_DOUBLE_EQ(s.wind_force_factor, 2240.0);
  EXPECT_DOUBLE_EQ(s.current_force_factor, 2.1);
  EXPECT_DOUBLE_EQ(s.length_factor, 0.3048);
  EXPECT_DOUBLE_EQ(s.velocity_factor, 1.6878);
  EXPECT_EQ(s.restoring, (std::array<double, 4>{1e5, 2e8, 3e9, 4e3}));
  EXPECT_DOUBLE_EQ(s.water_depth, 300.0);
  EXPECT_TRUE(s.water_depth_given);
}

TEST_F(ProblemRecordsTest, ShipWaterDepthDefaultsToTenDrafts) {
  Parse(DataSet::kShip, Rec({{1, "20"}, {12, "25"}}));
  EXPECT_DOUBLE_EQ(def_.ship.at(0).water_depth, 250.0);
  EXPECT_FALSE(def_.ship.at(0).water_depth_given);
}

TEST_F(ProblemRecordsTest, ShipErrors) {
  Parse(DataSet::kShip, Rec({{1, "20"}, {2, "-2"}, {29, "1"}}));
  EXPECT_EQ(Messages(),
            "t.sdn:7:281: error: SHIP record 1, word 29: unexpected '1' (this record has 28 "
            "words)\n"
            "t.sdn:7:11: error: SHIP record 1, word 2 (LSHP): invalid value -2 (allowed: -1 "
            "search the load file, 0 analytical functions, n > 0 the n-th ship of the load "
            "file)\n");
}

// ---------------------------------------------------------------------------------------------
// STRU

TEST_F(ProblemRecordsTest, StruElements) {
  Parse(DataSet::kStru, Seq({"3", "4", "5", "6"}));
  EXPECT_EQ(Messages(), "");
  EXPECT_EQ(def_.stru.at(0).count, 3);
  EXPECT_EQ(def_.stru.at(0).elements, (std::vector<int>{4, 5, 6}));
}

TEST_F(ProblemRecordsTest, StruThirtyElements) {
  std::vector<std::string> w = {"30"};
  for (int k = 1; k <= 30; ++k) w.push_back(std::to_string(k));
  Parse(DataSet::kStru, Seq(w));
  EXPECT_EQ(Messages(), "");
  ASSERT_EQ(def_.stru.at(0).elements.size(), 30u);
  EXPECT_EQ(def_.stru.at(0).elements.back(), 30);
}

TEST_F(ProblemRecordsTest, StruErrors) {
  Parse(DataSet::kStru, Seq({"2", "4", "5", "6"}));
  Parse(DataSet::kStru, Seq({"3", "4"}), 2);
  Parse(DataSet::kStru, Seq({"31"}), 3);
  EXPECT_EQ(Messages(),
            "t.sdn:7:31: error: STRU record 1, word 4: unexpected '6' (this record has 3 "
            "words)\n"
            "t.sdn:7:1: error: STRU record 2, word 3 (KSTRNG2): expected a positive element "
            "number, found nothing\n"
            "t.sdn:7:1: error: STRU record 2, word 4 (KSTRNG3): expected a positive element "
            "number, found nothing\n"
            "t.sdn:7:1: error: STRU record 3, word 1 (ISTRNG): expected a number of elements "
            "from 1 to 30, found '31'\n");
}

// ---------------------------------------------------------------------------------------------
// TENS

TEST_F(ProblemRecordsTest, TensTable82) {
  Parse(DataSet::kTens, Seq({"1", "10", "1", "", "500"}));  // TENS;1,10,1,,500
  Parse(DataSet::kTens, Seq({"2", "", "", "3"}), 2);
  EXPECT_EQ(Messages(), "");
  const TensRecord& a = def_.tens.at(0);
  EXPECT_EQ(a.first_element, 1);
  EXPECT_EQ(a.last_element, 10);
  EXPECT_EQ(a.increment, 1);
  EXPECT_EQ(a.catenary_line, 0);
  EXPECT_FALSE(a.from_catenary());
  EXPECT_DOUBLE_EQ(a.tension, 500.0);
  const TensRecord& b = def_.tens.at(1);
  EXPECT_EQ(b.last_element, 2);
  EXPECT_TRUE(b.from_catenary());
  EXPECT_EQ(b.catenary_line, 3);
}

TEST_F(ProblemRecordsTest, TensErrors) {
  Parse(DataSet::kTens, Seq({"1", "10", "1", "-1", "500"}));
  Parse(DataSet::kTens, Seq({"1", "10", "1", "2", "500"}), 2);
  EXPECT_EQ(Messages(),
            "t.sdn:7:31: error: TENS record 1, word 4 (LCODE): invalid value -1 (allowed: 0 "
            "assigned tension (word 5), N > 0 the N-th catenary of the LINE records)\n"
            "t.sdn:7:41: warning: TENS record 2, word 5 (SIG): ignored: LCODE takes the "
            "tension from catenary 2\n");
}

// ---------------------------------------------------------------------------------------------
// TFUN

TEST_F(ProblemRecordsTest, TfunTable84) {
  Parse(DataSet::kTfun, Seq({"1", "3", "1", "1", "1", "1", ".866", "90", ".866"}));
  Parse(DataSet::kTfun, Seq({"2", "-4", "7"}), 2);
  EXPECT_EQ(Messages(), "");
  const TfunRecord& t = def_.tfun.at(0);
  EXPECT_EQ(t.number, 1);
  EXPECT_EQ(t.code, 3);
  EXPECT_FALSE(t.user_defined());
  EXPECT_DOUBLE_EQ(t.parameters[0], 1.0);
  EXPECT_DOUBLE_EQ(t.parameters[4], 0.866);
  EXPECT_DOUBLE_EQ(t.parameters[5], 90.0);
  EXPECT_DOUBLE_EQ(t.parameters[6], 0.866);
  EXPECT_DOUBLE_EQ(t.parameters[19], 0.0);
  EXPECT_EQ(def_.tfun.at(1).code, -4);
  EXPECT_TRUE(def_.tfun.at(1).user_defined());
}

TEST_F(ProblemRecordsTest, TfunErrors) {
  Parse(DataSet::kTfun, Seq({"1", "5"}));
  Parse(DataSet::kTfun, Rec({{1, "2"}, {2, "1"}, {22, "4"}, {23, "5"}}), 2);
  EXPECT_EQ(Messages(),
            "t.sdn:7:11: error: TFUN record 1, word 2 (ITFCOD): invalid value 5 (allowed: 1 "
            "ramp, 2 sine, 3 tabular, 4 random file, or a negative user function number)\n"
            "t.sdn:7:221: error: TFUN record 2, word 23: unexpected '5' (this record has 22 "
            "words)\n");
  EXPECT_DOUBLE_EQ(def_.tfun.at(1).parameters[19], 4.0);
}

TEST_F(ProblemRecordsTest, TfunRandomFile) {
  Parse(DataSet::kTfun, Rec({{1, "3"},
                             {2, "4"},
                             {3, "2"},
                             {4, "100."},
                             {5, "1"},
                             {6, "-.5"},
                             {15, "'tapes/heave.tape'"}}));
  EXPECT_EQ(Messages(), "");
  const TfunRecord& t = def_.tfun.at(0);
  EXPECT_EQ(t.code, 4);
  EXPECT_EQ(t.parameters[0], 2.0);    // NOTAPES
  EXPECT_EQ(t.parameters[1], 100.0);  // TTZERO
  EXPECT_EQ(t.parameters[2], 1.0);    // SCAFACT(1)
  EXPECT_EQ(t.parameters[3], -0.5);   // SCAFACT(2)
  EXPECT_EQ(t.parameters[12], 0.0);   // word 15 is the file, not a number
  EXPECT_EQ(t.tape_file, "tapes/heave.tape");
}

TEST_F(ProblemRecordsTest, TfunRandomFileErrors) {
  Parse(DataSet::kTfun, Seq({"1", "4"}));
  Parse(DataSet::kTfun, Rec({{1, "2"}, {2, "4"}, {3, "6"}, {15, "7"}}), 2);
  Parse(DataSet::kTfun, Rec({{1, "3"}, {2, "4"}, {3, "1.5"}, {15, "'w.tape'"}}), 3);
  Parse(DataSet::kTfun,
        Rec({{1, "4"}, {2, "4"}, {3, "2"}, {5, "1"}, {6, "1"}, {11, "2.5"}, {15, "w.tape"}}), 4);
  Parse(DataSet::kTfun, Rec({{1, "5"}, {2, "4"}, {3, "1"}, {5, "1"}, {15, "''"}}), 5);
  Parse(DataSet::kTfun,
        Rec({{1, "6"}, {2, "4"}, {3, "1"}, {5, "x"}, {15, "'a.tape'"}, {16, "'b.tape'"}}), 6);
  EXPECT_EQ(Messages(),
            "t.sdn:7:1: error: TFUN record 1, word 3 (NOTAPES): the number of tapes must be 1 "
            "to 5, found nothing\n"
            "t.sdn:7:1: error: TFUN record 1, word 15 (FILE): expected the tape file's name as a "
            "string ('path'), found nothing\n"
            "t.sdn:7:21: error: TFUN record 2, word 3 (NOTAPES): the number of tapes must be 1 "
            "to 5, found '6'\n"
            "t.sdn:7:141: error: TFUN record 2, word 15 (FILE): expected the tape file's name as "
            "a string ('path'), found '7'\n"
            "t.sdn:7:21: error: TFUN record 3, word 3 (NOTAPES): expected an integer, found "
            "'1.5'\n"
            "t.sdn:7:101: error: TFUN record 4, word 11 (SHIPVEL(2)): must be 0 (blank), found "
            "'2.5': a velocity gives no time shift of one function of time without a distance "
            "or a wave speed, which the manual does not give\n"
            "t.sdn:7:141: error: TFUN record 4, word 15 (FILE): expected the tape file's name as "
            "a string ('path'), found 'w.tape'\n"
            "t.sdn:7:141: error: TFUN record 5, word 15 (FILE): the tape file's name is empty\n"
            "t.sdn:7:41: error: TFUN record 6, word 5 (SCAFACT(1)): expected a number, found "
            "'x'\n"
            "t.sdn:7:151: error: TFUN record 6, word 16 (TPARM14): code 4 has no word 16 (the "
            "one tape file, word 15, holds all NOTAPES tapes), found the string 'b.tape'\n");
  for (const TfunRecord& t : def_.tfun) EXPECT_EQ(t.tape_file, "") << t.number;
}

TEST_F(ProblemRecordsTest, TfunRandomFileWarnings) {
  // NOTAPES 2: SCAFACT(2) blank adds nothing; SCAFACT(4) and SHIPVEL(3) are beyond NOTAPES.
  Parse(DataSet::kTfun, Rec({{1, "7"},
                             {2, "4"},
                             {3, "2"},
                             {5, "1"},
                             {8, "3"},
                             {12, "0.5"},
                             {15, "'w.tape'"},
                             {16, "0"}}));
  EXPECT_EQ(Messages(),
            "t.sdn:7:1: warning: TFUN record 1, word 6 (SCAFACT(2)): tape 2 adds nothing: its "
            "multiplier is 0\n"
            "t.sdn:7:71: warning: TFUN record 1, word 8 (SCAFACT(4)): ignored: NOTAPES is 2\n"
            "t.sdn:7:111: warning: TFUN record 1, word 12 (SHIPVEL(3)): ignored: NOTAPES is 2\n");
  EXPECT_EQ(def_.tfun.at(0).tape_file, "w.tape");
}

// ---------------------------------------------------------------------------------------------

TEST_F(ProblemRecordsTest, OrderFollowsInput) {
  Parse(DataSet::kNode, Seq({"1"}));
  Parse(DataSet::kLine, Seq({"2", "1", "4"}));
  Parse(DataSet::kNode, Seq({"4"}), 2);
  Parse(DataSet::kTens, Seq({"1", "", "", "1"}));
  ASSERT_EQ(def_.order.size(), 4u);
  EXPECT_EQ(def_.order[0].set, DataSet::kNode);
  EXPECT_EQ(def_.order[0].index, 0);
  EXPECT_EQ(def_.order[1].set, DataSet::kLine);
  EXPECT_EQ(def_.order[1].index, 0);
  EXPECT_EQ(def_.order[2].set, DataSet::kNode);
  EXPECT_EQ(def_.order[2].index, 1);
  EXPECT_EQ(def_.order[3].set, DataSet::kTens);
  EXPECT_EQ(def_.order[3].index, 0);
  EXPECT_EQ(def_.node[1].number, 4);
}

TEST_F(ProblemRecordsTest, RawRecordKeptForLaterMessages) {
  Parse(DataSet::kElem, Seq({"12", "3", "105", "", "1"}), 12);
  const ElemRecord& e = def_.elem.at(0);
  WordError(&diags_, e.raw, RecordLabel("ELEM", e.ordinal), 3, "IT2", "node 105 is not defined");
  EXPECT_EQ(Messages(),
            "t.sdn:7:21: error: ELEM record 12, word 3 (IT2): node 105 is not defined\n");
}

}  // namespace
}  // namespace seadyn::deck
