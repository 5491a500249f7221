// Tests of the user models (DRAG, TFNU, CURU expressions) and their evaluator.

#include "seadyn/physics/user_models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "seadyn/deck/problem_records.h"
#include "seadyn/model/user_model_builder.h"

namespace seadyn::physics {
namespace {

// Table 8-5's DRAGCO, transcribed from the Fortran: CN = CT = 0; below REN 100 nothing;
// ITYPE 1 (sphere) CN = .47; ITYPE 2 goes to the cable branch; ITYPE 3 CN = 1.5 + 4/sqrt(REN),
// CT = 0.02 CN.
void Dragco(int itype, double ren, double* cn, double* ct) {
  *cn = 0.0;
  *ct = 0.0;
  if (ren < 100.0) return;
  if (itype == 1) {
    *cn = 0.47;
    return;
  }
  *cn = 1.5 + 4.0 / std::sqrt(ren);
  *ct = 0.02 * *cn;
}

constexpr const char* kTable85Cn = "REN < 100 ? 0 : (ITYPE == 1 ? 0.47 : 1.5 + 4/sqrt(REN))";
constexpr const char* kTable85Ct = "ITYPE == 1 ? 0 : 0.02*CN";

// Parses records (line by line, as the reader would) into deck records.
std::vector<deck::UserModelRecord> Records(deck::UserModelKind kind, const std::string& lines,
                                           deck::Diagnostics* diags) {
  const std::string text = "TITLE;\n" + lines;
  deck::Tokenizer tok(text, diags);
  std::vector<deck::ListedLine> titles;
  tok.ReadTitleSet(&titles);
  std::vector<deck::UserModelRecord> out;
  deck::RawRecord rec;
  int ordinal = 0;
  while (tok.Next(&rec)) deck::ParseUserModelRecord(kind, std::move(rec), ++ordinal, &out, diags);
  return out;
}

TEST(UserModelsDrag, Table85ReproducesTheFortranExactly) {
  deck::Diagnostics diags;
  const auto records =
      Records(deck::UserModelKind::kDrag,
              std::string("1, '") + kTable85Cn + "',\n   '" + kTable85Ct + "'\n", &diags);
  ASSERT_EQ(diags.FormatAll(), "");
  const std::shared_ptr<const UserModels> models = model::UserModelsFromRecords(records);
  ASSERT_EQ(models->drag_models().size(), 1u);
  EXPECT_EQ(models->FindDrag(1), 0);
  EXPECT_EQ(models->FindDrag(2), -1);
  std::string why;
  auto eval = UserModelEvaluator::Create(*models, &why);
  ASSERT_NE(eval, nullptr) << why;
  const std::vector<double> res = {0.0,   1e-3,  50.0, 99.999999, 100.0, 100.000001, 150.0,
                                   400.0, 999.0, 1e4,  1e5,       3.7e6, 1e9};
  for (int itype = 1; itype <= 3; ++itype) {
    for (double ren : res) {
      for (double ret : {0.0, 12.5}) {
        double cn = -1.0, ct = -1.0, want_cn = 0.0, want_ct = 0.0;
        ASSERT_TRUE(eval->Drag(1, itype, 1, ren, ret, &cn, &ct, &why)) << why;
        Dragco(itype, ren, &want_cn, &want_ct);
        EXPECT_EQ(cn, want_cn) << "ITYPE " << itype << " REN " << ren;
        EXPECT_EQ(ct, want_ct) << "ITYPE " << itype << " REN " << ren;
      }
    }
  }
  // A value to look at: the cable at REN 400: CN = 1.5 + 4/20 = 1.7, CT = 0.034.
  double cn = 0.0, ct = 0.0;
  ASSERT_TRUE(eval->Drag(1, 3, 1, 400.0, 0.0, &cn, &ct));
  EXPECT_DOUBLE_EQ(cn, 1.7);
  EXPECT_DOUBLE_EQ(ct, 0.034);
}

TEST(UserModelsDrag, VariablesIndragNumAndErrors) {
  UserModels models;
  models.AddDrag({7, "INDRAG*100 + NUM + RET/1000", "CN*2"});
  models.AddDrag({2, "1/REN", "0"});
  auto eval = UserModelEvaluator::Create(models);
  ASSERT_NE(eval, nullptr);
  EXPECT_TRUE(eval->HasDrag(7));
  EXPECT_TRUE(eval->HasDrag(2));
  EXPECT_FALSE(eval->HasDrag(3));
  double cn = 0.0, ct = 0.0;
  ASSERT_TRUE(eval->Drag(4, 3, 7, 10.0, 500.0, &cn, &ct));
  EXPECT_DOUBLE_EQ(cn, 407.5);
  EXPECT_DOUBLE_EQ(ct, 815.0);
  std::string why;
  EXPECT_FALSE(eval->Drag(1, 3, 3, 10.0, 0.0, &cn, &ct, &why));
  EXPECT_EQ(why, "drag model 3 (DRAG) is not defined");
  EXPECT_FALSE(eval->Drag(1, 3, 2, 0.0, 0.0, &cn, &ct, &why));
  EXPECT_EQ(why, "DRAG model 2 gives CN = inf at REN = 0, RET = 0, ITYPE = 3");
  EXPECT_EQ(cn, 0.0);
  EXPECT_EQ(ct, 0.0);
}

TEST(UserModelsEvaluator, TimeFunctionAndFlow) {
  UserModels models;
  models.AddTimeFunction({3, "P1*sin(T) + P20"});
  models.AddFlow({1, {"P1*(1 - Y/P2)", "T", "X*Z + P10"}});
  models.AddFlow({4, {"1/X", "0", "0"}});
  auto eval = UserModelEvaluator::Create(models);
  ASSERT_NE(eval, nullptr);
  std::array<double, 20> tp{};
  tp[0] = 2.0;
  tp[19] = 0.25;
  double f = 0.0;
  ASSERT_TRUE(eval->TimeFunction(3, 0.5, tp, &f));
  EXPECT_DOUBLE_EQ(f, 2.0 * std::sin(0.5) + 0.25);
  std::string why;
  EXPECT_FALSE(eval->TimeFunction(1, 0.5, tp, &f, &why));
  EXPECT_EQ(why, "user time function 1 (TFNU) is not defined");

  std::array<double, 10> fp{};
  fp[0] = 3.0;
  fp[1] = 100.0;
  fp[9] = -1.0;
  Eigen::Vector3d v;
  ASSERT_TRUE(eval->Flow(1, Eigen::Vector3d(2.0, 25.0, 4.0), 7.0, fp, &v));
  EXPECT_DOUBLE_EQ(v[0], 2.25);
  EXPECT_DOUBLE_EQ(v[1], 7.0);
  EXPECT_DOUBLE_EQ(v[2], 7.0);
  EXPECT_FALSE(eval->Flow(4, Eigen::Vector3d(0.0, 1.0, 2.0), 0.0, fp, &v, &why));
  EXPECT_EQ(why, "CURU model 4 gives VX = inf at X = 0, Y = 1, Z = 2, T = 0");
  EXPECT_EQ(v, Eigen::Vector3d::Zero());
  EXPECT_FALSE(eval->Flow(2, Eigen::Vector3d::Zero(), 0.0, fp, &v, &why));
  EXPECT_EQ(why, "user flow field 2 (CURU) is not defined");
}

TEST(UserModelsEvaluator, BadHandBuiltExpressionFailsToCreate) {
  UserModels models;
  models.AddTimeFunction({2, "T +"});
  std::string why;
  EXPECT_EQ(UserModelEvaluator::Create(models, &why), nullptr);
  EXPECT_EQ(why, "TFNU model 2, F 'T +', character 4: the expression ends unexpectedly");
}

TEST(UserModelsEvaluator, FirstDefinitionOfANumberWins) {
  UserModels models;
  models.AddTimeFunction({2, "1"});
  models.AddTimeFunction({2, "2"});
  models.AddTimeFunction({1, "3"});
  ASSERT_EQ(models.time_functions().size(), 2u);
  EXPECT_EQ(models.time_functions()[0].number, 1);
  EXPECT_EQ(models.time_functions()[1].f, "1");
}

TEST(UserModelsEvaluator, InvalidRecordsAreSkipped) {
  deck::Diagnostics diags;
  const auto records = Records(deck::UserModelKind::kTimeFunction, "1, 'T'\n2, 'Q'\n", &diags);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_TRUE(diags.has_errors());
  const auto models = model::UserModelsFromRecords(records);
  EXPECT_EQ(models->FindTimeFunction(1), 0);
  EXPECT_EQ(models->FindTimeFunction(2), -1);
  EXPECT_FALSE(models->empty());
  EXPECT_TRUE(UserModels().empty());
}

// Two evaluators of one UserModels are independent: evaluate both at once from two threads.
TEST(UserModelsEvaluator, EvaluatorsPerThreadAreIndependent) {
  UserModels models;
  models.AddDrag({1, kTable85Cn, kTable85Ct});
  const auto worker = [&models](double offset, int* mismatches) {
    auto eval = UserModelEvaluator::Create(models);
    for (int i = 0; i < 20000; ++i) {
      const double ren = offset + i;
      double cn = 0.0, ct = 0.0, want_cn = 0.0, want_ct = 0.0;
      eval->Drag(1, 3, 1, ren, 0.0, &cn, &ct);
      Dragco(3, ren, &want_cn, &want_ct);
      if (cn != want_cn || ct != want_ct) ++*mismatches;
    }
  };
  int m1 = 0, m2 = 0;
  std::thread a(worker, 0.5, &m1);
  std::thread b(worker, 77.25, &m2);
  a.join();
  b.join();
  EXPECT_EQ(m1, 0);
  EXPECT_EQ(m2, 0);
}

// ---------------------------------------------------------------------------------------------

deck::RawRecord RecordWithWord2(int line) {
  deck::RawRecord r;
  r.pos = {line, 1};
  deck::Word w1;
  w1.position = 1;
  w1.text = "1";
  w1.number = 1;
  w1.pos = {line, 1};
  deck::Word w2;
  w2.position = 2;
  w2.text = "5";
  w2.number = 5;
  w2.pos = {line, 3};
  r.words = {w1, w2};
  return r;
}

TEST(UserModelsReferences, UndefinedModelsAreErrors) {
  deck::ProblemDefinition def;
  def.prob.user_drag = true;
  deck::MateRecord mate;
  mate.raw = RecordWithWord2(10);
  mate.ordinal = 2;
  mate.drag_code = 5;
  def.mate.push_back(mate);
  deck::MateRecord builtin;
  builtin.ordinal = 3;
  def.mate.push_back(builtin);
  deck::BodyRecord body;
  body.raw = RecordWithWord2(12);
  body.ordinal = 1;
  body.drag_code = 1;  // defined below
  def.body.push_back(body);
  deck::FlowRecord flow;
  flow.raw = RecordWithWord2(14);
  flow.ordinal = 1;
  flow.code = -2;
  def.flow.push_back(flow);
  deck::TfunRecord tfun;
  tfun.raw = RecordWithWord2(16);
  tfun.ordinal = 4;
  tfun.code = -3;
  def.tfun.push_back(tfun);

  UserModels models;
  models.AddDrag({1, "1", "0"});
  deck::Diagnostics diags("d.sdn");
  EXPECT_FALSE(model::CheckUserModelReferences(def, &models, &diags));
  EXPECT_EQ(diags.FormatAll(),
            "d.sdn:10:3: error: MATE record 2, word 2 (IDRG): drag model 5 is not defined "
            "(INDRAG != 0 calls the user drag model of a nonzero drag code: give DRAG record 5, "
            "or use drag code 0 for the built-in coefficients)\n"
            "d.sdn:14:3: error: FLOW record 1, word 2 (IFLCOD): user flow field 2 is not "
            "defined (code -2 calls CURU model 2)\n"
            "d.sdn:16:3: error: TFUN record 4, word 2 (ITFCOD): user time function 3 is not "
            "defined (code -3 calls TFNU model 3)\n");

  // INDRAG = 0: the drag codes are not used; with the models defined nothing is missing.
  def.prob.user_drag = false;
  models.AddFlow({2, {"1", "0", "0"}});
  models.AddTimeFunction({3, "T"});
  deck::Diagnostics clean;
  EXPECT_TRUE(model::CheckUserModelReferences(def, &models, &clean));
  EXPECT_EQ(clean.FormatAll(), "");
  // No user models at all.
  deck::Diagnostics none("d.sdn");
  EXPECT_FALSE(model::CheckUserModelReferences(def, nullptr, &none));
  EXPECT_EQ(none.all().size(), 2u);
}

}  // namespace
}  // namespace seadyn::physics
