// Tests of the model builder (include/seadyn/model/builder.h): decks are read with
// deck::ReadDeck from small texts, then built. Expected values come from the manual's rules
// and closed forms (straight lines, the catenary, the ISIGO rules of 6.6 note 2), computed
// here; messages are compared exactly.

#include "seadyn/model/builder.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/reader.h"

namespace seadyn::model {
namespace {

using deck::Severity;

constexpr double kPi = 3.14159265358979323846;

/// A deck read and its first problem built.
struct Built {
  deck::Diagnostics diags{"t.sdn"};
  std::optional<BuildResult> result;

  bool ok() const { return result.has_value(); }
  const Model& model() const { return result->model; }
  const State& state() const { return result->state; }
  std::vector<std::string> Messages(Severity s) const {
    std::vector<std::string> out;
    for (const deck::Diagnostic& d : diags.all()) {
      if (d.severity == s) out.push_back(d.message);
    }
    return out;
  }
  std::vector<std::string> errors() const { return Messages(Severity::kError); }
  std::vector<std::string> warnings() const { return Messages(Severity::kWarning); }
};

/// Reads "T;" + `body` + "END" (so the first line of `body` is line 2) and builds problem 1.
/// `file` is the deck's name (its directory holds the files the deck names).
Built Build(const std::string& body, const std::string& file = "t.sdn") {
  Built b;
  b.diags = deck::Diagnostics(file);
  const std::string text = "T;\n" + body + "END\n";
  deck::Deck d = deck::ReadDeck(text, &b.diags);
  if (d.problems.empty()) {
    ADD_FAILURE() << "no problem read:\n" << b.diags.FormatAll();
    return b;
  }
  b.result = BuildModel(d.problems[0].definition, &b.diags);
  return b;
}

/// Builds and requires success without any diagnostic.
#define ASSERT_CLEAN(b)                           \
  ASSERT_TRUE((b).ok()) << (b).diags.FormatAll(); \
  ASSERT_EQ((b).diags.FormatAll(), "")

void ExpectPosition(const Model& m, int node, const Eigen::Vector3d& p, double tol) {
  const Eigen::Vector3d q = m.node(NodeId{node}).position;
  EXPECT_NEAR(q.x(), p.x(), tol) << "node " << node;
  EXPECT_NEAR(q.y(), p.y(), tol) << "node " << node;
  EXPECT_NEAR(q.z(), p.z(), tol) << "node " << node;
}

using Errors = std::vector<std::string>;

// The towed-body tables (8-1, 8-2) share these data sets (typos of the printed tables fixed).
const char* const kTowedTables =
    "FLUI\n0,0,.00252,.037\n"
    "BODY\n1,,-580.9,12\n"
    "MATE\n1,1,.35,.014112,1,W8,0,1.92E5,1\n"
    // Table 8-5's DRAGCO as a DRAG data set (IDRG = 1 with INDRAG = 1 needs model 1).
    "DRAG\n1,'REN < 100 ? 0 : (ITYPE == 1 ? 0.47 : 1.5 + 4/sqrt(REN))','0.02*CN'\n";

// A two-node, one-element problem with a linear material EA = 1000 (IDIR = -2).
std::string OneElement(const std::string& mate, const std::string& elem) {
  return "PROB;2,1,-2\nMATE;" + mate + "\nNODE\n1,,0,0,0,1,1,1\n2,,10\nELEM;" + elem + "\n";
}

// ---------------------------------------------------------------------------------------------
// Nodes: NODE records and KSKP generation (section 6.14)

TEST(BuilderNodes, Table81KskpGeneratesTheLineBetweenTheBodyAndTheTowPoint) {
  const Built b = Build(std::string("PROB\n11,10,2,,1,1,386\n") + kTowedTables +
                        "NODE\n1,,,3360\n11,1,W6,1,1,1\n"
                        "ELEM\n1,1,2,,1,W8,1\n10,10,11,,1\n"
                        "BLOC;1,1\nFLOW\n1,1,212.8\n");
  ASSERT_CLEAN(b);
  const Model& m = b.model();
  for (int k = 1; k <= 11; ++k) {
    ExpectPosition(m, k, {0.0, 3360.0 * (11 - k) / 10.0, 0.0}, 1e-12);
    const auto expected = k == 11 ? Constraint::kFixed : Constraint::kFree;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(m.node(NodeId{k}).constraints[c], expected) << k;
    EXPECT_EQ(m.node(NodeId{k}).role, NodeRole::kPoint);
  }
  EXPECT_EQ(m.node(NodeId{1}).source.origin, NodeOrigin::kNodeRecord);
  EXPECT_EQ(m.node(NodeId{6}).source.origin, NodeOrigin::kNodeGeneration);
  EXPECT_EQ(m.node(NodeId{6}).source.record.set, deck::DataSet::kNode);
  EXPECT_EQ(m.node(NodeId{6}).source.record.index, 1);  // the NODE record with KSKP
  EXPECT_EQ(m.node(NodeId{11}).source.origin, NodeOrigin::kNodeRecord);
  EXPECT_EQ(m.flags.gravity.axis, 1);
  EXPECT_EQ(m.flags.gravity.sign, 1);
  EXPECT_DOUBLE_EQ(m.flags.gravity.acceleration, 386.0);
  EXPECT_EQ(m.flags.gravity.direction(), Eigen::Vector3d(0, 1, 0));
  EXPECT_DOUBLE_EQ(m.flags.gravity.Height({0, 3360, 0}), -3360.0);
  ASSERT_EQ(m.flows.size(), 1u);
  EXPECT_EQ(m.FindFlow(1), 0);
  EXPECT_EQ(m.FindFlow(2), -1);
  EXPECT_EQ(m.FindMaterial(1), 0);
  EXPECT_EQ(m.FindBody(1), 0);
  ASSERT_EQ(m.body_locations.size(), 1u);
  EXPECT_EQ(m.body_locations[0].node, NodeId{1});
  // ISIGO 1 without SIG: l0 = l = 336, no tension.
  for (int e = 1; e <= 10; ++e) {
    const Element& el = m.element(ElementId{e});
    EXPECT_EQ(el.nodes[0], NodeId{e});
    EXPECT_EQ(el.nodes[1], NodeId{e + 1});
    EXPECT_NEAR(el.unstretched_length, 336.0, 1e-12);
    EXPECT_DOUBLE_EQ(el.initial_tension, 0.0);
    EXPECT_EQ(el.source.generated, e != 1 && e != 10) << e;
    EXPECT_EQ(el.source.record_index, e == 10 ? 1 : 0) << e;
  }
}

TEST(BuilderNodes, KskpChainsFromTheRecordBeforeAndTheLastEntryWins) {
  // Node 1 fixed; 7 with KSKP 2 generates 3 and 5 with node 1's codes; 2 then 8 with KSKP 2
  // generates 4 and 6 (free, as node 2); then node 3 is redefined (the last entry wins).
  const Built b = Build(
      "PROB;8,1,-2\nMATE;1,,,,,,,,1000,1\nNODE\n"
      "1,,0,0,0,1,1,1\n7,2,60,0,0\n2,,10,0,0\n8,2,70,0,0\n3,,20,5,0\n"
      "ELEM;1,1,2,,1\n");
  ASSERT_CLEAN(b);
  const Model& m = b.model();
  ExpectPosition(m, 3, {20, 5, 0}, 0);
  ExpectPosition(m, 4, {30, 0, 0}, 1e-12);
  ExpectPosition(m, 5, {40, 0, 0}, 1e-12);
  ExpectPosition(m, 6, {50, 0, 0}, 1e-12);
  EXPECT_EQ(m.node(NodeId{5}).constraints[0], Constraint::kFixed);
  EXPECT_EQ(m.node(NodeId{5}).source.record.index, 1);
  EXPECT_EQ(m.node(NodeId{4}).constraints[0], Constraint::kFree);
  EXPECT_EQ(m.node(NodeId{4}).source.record.index, 3);
  EXPECT_EQ(m.node(NodeId{3}).constraints[1], Constraint::kFree);
  EXPECT_EQ(m.node(NodeId{3}).source.origin, NodeOrigin::kNodeRecord);
  EXPECT_EQ(m.node(NodeId{3}).source.record.index, 4);
}

TEST(BuilderNodes, OmittedNodesAreListedCompactly) {
  const Built b = Build(
      "PROB;11,1,-2\nMATE;1,,,,,,,,1000,1\nNODE\n"
      "1,,0\n2,,1\n3,,2\n5,,4\n6,,5\n10,,9\n11,,10\nELEM;1,1,2,,1\n");
  EXPECT_FALSE(b.ok());
  EXPECT_EQ(b.errors(),
            Errors{"PROB record, word 1 (NN): NODES OMITTED IN GENERATION: nodes 4, 7-9 (4 of 11) "
                   "are not defined by NODE or LINE records (section 6.14 note 6)"});
  // At the PROB record's word 1.
  EXPECT_EQ(b.diags.Format(b.diags.all()[0]).substr(0, 11), "t.sdn:2:6: ");
}

TEST(BuilderNodes, CompactNumberListFormatting) {
  EXPECT_EQ(CompactNumberList({4}, "node", "nodes"), "node 4");
  EXPECT_EQ(CompactNumberList({4, 7, 8, 9}, "node", "nodes"), "nodes 4, 7-9");
  EXPECT_EQ(CompactNumberList({1, 2, 5, 9, 10}, "node", "nodes"), "nodes 1-2, 5, 9-10");
  EXPECT_EQ(CompactNumberList({1, 3, 5, 7}, "node", "nodes", 2), "nodes 1, 3, ...");
}

TEST(BuilderNodes, KskpErrors) {
  const Built b = Build(
      "PROB;9,1,-2\nMATE;1,,,,,,,,1000,1\nNODE\n"
      "4,3,0\n1,,0,0,0\n4,2,30\n9,1,80\n5,1,40\n"
      "ELEM;1,1,2,,1\n");
  EXPECT_FALSE(b.ok());
  EXPECT_EQ(b.errors(),
            (Errors{"NODE record 1, word 2 (KSKP): no NODE record comes before this one to start "
                    "the line of generated nodes (section 6.14 note 5)",
                    "NODE record 3, word 2 (KSKP): the node numbers of the line ends 1 and 4 "
                    "differ by 3, not a multiple of KSKP = 2 (section 6.14 note 5)",
                    "NODE record 5, word 2 (KSKP): the generated line runs from node 9 (the NODE "
                    "record before) to node 5, which must have the higher number (section 6.14 "
                    "note 5)"}));
}

TEST(BuilderNodes, NodeBeyondNnAndSlaveCodes) {
  const Built b = Build(
      "PROB;6,1,-2\nMATE;1,,,,,,,,1000,1\nNODE\n"
      "1,,0\n2,,1\n3,,2\n4,,3\n5,,4,W6,4,0,4\n6,,5,W6,9,9,9\n7,,6\n"
      "ELEM;1,1,2,,1\n");
  EXPECT_FALSE(b.ok());
  EXPECT_EQ(b.errors(),
            (Errors{"NODE record 5, word 6 (NODFIX X): a slave node names its master in all three "
                    "constraint codes (section 6.14 note 2), found 4, 0, 4",
                    "NODE record 6, word 6 (NODFIX X): master node 9 is not defined (PROB "
                    "declares 6 nodes)",
                    "NODE record 7, word 1 (I): node 7 is not defined (PROB declares 6 nodes)"}));
}

// ---------------------------------------------------------------------------------------------
// LINE (section 6.11)

TEST(BuilderLines, Table82StraightLineAndTensDummyTensions) {
  const Built b = Build(std::string("PROB;11,10,2,,1,1,386\n") + kTowedTables +
                        "BLOC;1,1\nNODE\n1,,3360\n11,W6,1,1,1\nLINE;9,1,11\n"
                        "ELEM\n1,1,2,,1,W8,1\n10,10,11,,1\nTENS;1,10,1,,500\nFLOW;1,1,212.8\n");
  ASSERT_CLEAN(b);
  const Model& m = b.model();
  for (int k = 1; k <= 11; ++k) ExpectPosition(m, k, {3360.0 * (11 - k) / 10.0, 0, 0}, 1e-12);
  for (int k = 2; k <= 10; ++k) {
    EXPECT_EQ(m.node(NodeId{k}).source.origin, NodeOrigin::kLineGeneration);
    EXPECT_EQ(m.node(NodeId{k}).constraints[0], Constraint::kFree);  // NBC 0
  }
  EXPECT_TRUE(m.catenaries.empty());
  for (int e = 1; e <= 10; ++e) {
    EXPECT_NEAR(m.element(ElementId{e}).unstretched_length, 336.0, 1e-12);
    EXPECT_DOUBLE_EQ(m.element(ElementId{e}).initial_tension, 500.0);
    EXPECT_DOUBLE_EQ(b.state().tensions[e - 1], 500.0);
  }
}

TEST(BuilderLines, NegativeKskpNfirstAndConstraintCopy) {
  // Nodes 6, 5, 4 between node 1 (NBC 1 copies its codes) and node 7; then 3, 2 between 4
  // and 7 copying node 7's.
  const Built b = Build(
      "PROB;7,1,-2\nMATE;1,,,,,,,,1000,1\nNODE\n1,,0,0,0,3,1,0\n7,,40,0,0,0,2,0\n"
      "LINE;3,1,7,-1,1,6\nLINE;2,4,7,-1,2\nELEM;1,1,2,,1\n");
  ASSERT_CLEAN(b);
  const Model& m = b.model();
  ExpectPosition(m, 6, {10, 0, 0}, 1e-12);
  ExpectPosition(m, 5, {20, 0, 0}, 1e-12);
  ExpectPosition(m, 4, {30, 0, 0}, 1e-12);
  EXPECT_EQ(m.node(NodeId{5}).constraints,
            (std::array<Constraint, 3>{Constraint::kFixedNoRelease, Constraint::kFixed,
                                       Constraint::kFree}));
  // NFIRST defaults to NOLD + KSKP = 3, then 2.
  ExpectPosition(m, 3, {30 + 10.0 / 3.0, 0, 0}, 1e-12);
  ExpectPosition(m, 2, {30 + 20.0 / 3.0, 0, 0}, 1e-12);
  EXPECT_EQ(m.node(NodeId{2}).constraints[1], Constraint::kPayoutReserved);
}

TEST(BuilderLines, Table87CatenaryAtUniformAngleChange) {
  const Built b = Build(
      "PROB;10,9,1,1,1\nFLUI;0,1\nLIMI\n1,,1\n2,5000,1,,1\n"
      "BLOC\n1,1,W5,1\n2,4,W5,1\n3,10,W5,2\n"
      "NODE\n1,W6,3,3,3\n4,,,1200,,3\n10,,,2400,,3,,1\n"
      "LINE;5,4,10,W7,2,.5,1000\n2,1,4\n"
      "ELEM\n1,1,2,,1,W8,1,1000\n4,4,5,,2\n9,9,10,,2\n"
      "MATE\n1,,.3,W9,1.E4,1\n2,,.2,.5,W9,1.E4,1\n"
      "BODY\n1,,2000,8,W8,20\n2,,1000,6,W8,15\n3,,-5000,5\n"
      "TENS;4,9,1,1\n");
  ASSERT_CLEAN(b);
  const Model& m = b.model();
  // Gravity +X: up is -X. Plane x from node 4 (Y = 1200) to node 10 (Y = 2400); h = 1200,
  // v = 0, a = H/w = 2000, vertex at x0 = 600.
  const double a = 2000.0, x0 = 600.0, w = 0.5, H = 1000.0;
  const double t0 = std::atan(std::sinh(-x0 / a));
  std::vector<double> theta(7), x(7);
  for (int k = 0; k <= 6; ++k) {
    theta[k] = t0 - 2.0 * t0 * k / 6.0;
    x[k] = x0 + a * std::asinh(std::tan(theta[k]));
    const double y = a * (std::cosh((x[k] - x0) / a) - std::cosh(x0 / a));
    ExpectPosition(m, 4 + k, {-y, 1200.0 + x[k], 0.0}, 1e-9);
  }
  EXPECT_NEAR(m.node(NodeId{7}).position.x(), 2000.0 * (std::cosh(0.3) - 1.0), 1e-9);
  ExpectPosition(m, 2, {0, 400, 0}, 1e-12);
  ExpectPosition(m, 3, {0, 800, 0}, 1e-12);
  ASSERT_EQ(m.catenaries.size(), 1u);
  const LineCatenary& c = m.catenaries[0];
  EXPECT_EQ(c.number, 1);
  EXPECT_EQ(c.low_node, NodeId{4});
  EXPECT_EQ(c.high_node, NodeId{10});
  EXPECT_EQ(c.up, Eigen::Vector3d(-1, 0, 0));
  EXPECT_EQ(c.horizontal, Eigen::Vector3d(0, 1, 0));
  // Elements 1-3 (given 1, generated 2, 3) with SIG 1000; 4-9 TENS from the catenary at the
  // arc midpoint: s = a tan(theta) from the vertex, T = sqrt(H^2 + (w s_mid)^2). ISIGO 1.
  for (int e = 1; e <= 3; ++e) {
    EXPECT_DOUBLE_EQ(m.element(ElementId{e}).initial_tension, 1000.0);
    EXPECT_NEAR(m.element(ElementId{e}).unstretched_length, 400.0, 1e-12);
    EXPECT_EQ(m.materials[static_cast<std::size_t>(m.element(ElementId{e}).material_index)].number,
              1);
  }
  for (int e = 4; e <= 9; ++e) {
    const double sm = a * (std::tan(theta[e - 4]) + std::tan(theta[e - 3])) / 2.0;
    EXPECT_NEAR(m.element(ElementId{e}).initial_tension, std::sqrt(H * H + w * w * sm * sm), 1e-9)
        << e;
    EXPECT_EQ(m.material_of(m.element(ElementId{e})).number, 2);
  }
  // Limits through BLOC word 5.
  ASSERT_EQ(m.limit_locations.size(), 3u);
  EXPECT_EQ(m.limit_locations[2].node, NodeId{10});
  EXPECT_EQ(m.limits[static_cast<std::size_t>(m.limit_locations[2].limit_index)].number, 2);
  EXPECT_EQ(m.limit_locations[2].source, LimitSource::kBloc);
  EXPECT_EQ(m.node(NodeId{10}).constraints,
            (std::array<Constraint, 3>{Constraint::kFixedNoRelease, Constraint::kFree,
                                       Constraint::kFixed}));
}

TEST(BuilderLines, LaidOnTheBottomWithLimcat) {
  // NOLD (0, 0) on the bottom, I at (1000, 100), w = 0.5, H = 1000 (a = 2000): the free
  // catenary would sag below NOLD, so the line lies on the bottom up to the tangent point
  // d = h - a acosh(1 + v/a). Total length L = d + a sinh((h - d)/a); NUMN = 4 gives the
  // spacing L/5 < d/1.5, so NFIRST (node 2) goes half-way and node 3 at the tangent, both
  // on the bottom with limit set LIMCAT.
  const Built b = Build(
      "PROB;6,5,-2\nLIMI;7,0,1,,1\nMATE;1,,.1,.5,W9,1.E4,1\nNODE\n1,,0,0,0,1,1,1\n"
      "6,,1000,100,0,1,1,1\nLINE;4,1,6,W7,1,.5,1000,7\nELEM\n1,1,2,,1\n5,5,6,,1\n");
  ASSERT_CLEAN(b);
  const Model& m = b.model();
  const double a = 2000.0, h = 1000.0, v = 100.0;
  const double d = h - a * std::acosh(1.0 + v / a);
  ExpectPosition(m, 2, {d / 2.0, 0, 0}, 1e-9);
  ExpectPosition(m, 3, {d, 0, 0}, 1e-9);
  EXPECT_GT(m.node(NodeId{4}).position.y(), 0.0);
  EXPECT_GT(m.node(NodeId{5}).position.y(), m.node(NodeId{4}).position.y());
  ASSERT_EQ(m.limit_locations.size(), 2u);
  EXPECT_EQ(m.limit_locations[0].node, NodeId{2});
  EXPECT_EQ(m.limit_locations[1].node, NodeId{3});
  EXPECT_EQ(m.limit_locations[0].source, LimitSource::kLimcat);
  EXPECT_EQ(m.limits[static_cast<std::size_t>(m.limit_locations[0].limit_index)].number, 7);
  EXPECT_EQ(m.catenaries.at(0).limit_index, 0);
  // Nodes 4 and 5 hang at uniform angle change from the tangent (vertex) to I.
  const double t_end = std::atan(std::sinh((h - d) / a));
  for (int k = 1; k <= 2; ++k) {
    const double xk = d + a * std::asinh(std::tan(t_end * k / 3.0));
    ExpectPosition(m, 3 + k, {xk, a * (std::cosh((xk - d) / a) - 1.0), 0}, 1e-9);
  }
}

TEST(BuilderLines, LimcatAtAnotherLevelWarns) {
  const Built b = Build(
      "PROB;6,5,-2\nLIMI;7,-5,1,,1\nMATE;1,,.1,.5,W9,1.E4,1\nNODE\n1,,0,0,0,1,1,1\n"
      "6,,1000,100,0,1,1,1\nLINE;4,1,6,W7,1,.5,1000,7\nELEM\n1,1,2,,1\n5,5,6,,1\n");
  ASSERT_TRUE(b.ok()) << b.diags.FormatAll();
  EXPECT_EQ(b.warnings(), Errors{"LINE record 1, word 10 (LIMCAT): the line is laid on the level "
                                 "of NOLD (node 1 at coordinate 0), not at the coordinate -5 of "
                                 "limit set 7"});
}

TEST(BuilderLines, CatenaryElementLengthFromTheLinePassThrough) {
  // 6.11 note 4 / 6.6 note 4: NCAT 3, NUMN 0 passes the catenary on to a single catenary
  // element with DSO = -1. The free catenary through (0, 0) and (1000, 300) does not reach
  // below NOLD, so l0 = integral of ds / (1 + T/EA) with T = H cosh((x - x0)/a).
  const Built b = Build(
      "PROB;2,1,-2\nMATE;1,,.1,.5,W9,1.E4,1\nNODE\n1,,0,0,0,1,1,1\n2,,1000,300,0,1,1,1\n"
      "LINE;0,1,2,W7,3,.5,1000\nELEM;1,1,2,,1,-1,W10,-1\n");
  ASSERT_CLEAN(b);
  const Model& m = b.model();
  const double a = 2000.0, h = 1000.0, v = 300.0, H = 1000.0, ea = 1e4;
  const double x0 = h / 2.0 - a * std::asinh(v / (2.0 * a * std::sinh(h / (2.0 * a))));
  ASSERT_LT(x0, 0.0);
  // Simpson's rule, 2000 panels.
  const int n = 2000;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double xi = h * i / n;
    const double c = std::cosh((xi - x0) / a);
    const double f = c / (1.0 + H * c / ea);
    sum += f * (i == 0 || i == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0));
  }
  const double l0 = sum * h / n / 3.0;
  const Element& e = m.element(ElementId{1});
  EXPECT_EQ(e.kind, ElementKind::kCatenary);
  EXPECT_EQ(e.catenary_line, 1);
  EXPECT_NEAR(e.unstretched_length, l0, 1e-7);
  EXPECT_NEAR(e.initial_length, std::hypot(1000.0, 300.0), 1e-12);
}

TEST(BuilderLines, Errors) {
  const Built b = Build(
      "PROB;9,1,-2\nMATE;1,,,,,,,,1000,1\nNODE\n1,,0\n"
      "LINE;2,1,9\n"  // node 9 not yet defined
      "NODE;9,,100,50\n"
      "LINE;3,1,9,,,8\n"             // 8, 9, 10: beyond NN
      "LINE;2,9,1,W6,2,2,.5,1000\n"  // NOLD above I
      "LINE;2,1,9,W7,2,,1000\n"      // no weight
      "LINE;2,1,9,W7,1,.5,-3\n"      // negative H
      "LINE;7,1,9\n"
      "ELEM;1,1,2,,1\n");
  EXPECT_FALSE(b.ok());
  EXPECT_EQ(b.errors(),
            (Errors{"LINE record 1, word 3 (I): node 9 must be defined by a NODE or LINE record "
                    "before this LINE record (section 6.11 note 1)",
                    "LINE record 2, word 6 (NFIRST): the generated node numbers run from 8 to 10 "
                    "(NFIRST = 8, KSKP = 1, NUMN = 3), outside 1..9 (PROB declares 9 nodes)",
                    "LINE record 3, word 2 (NOLD): NOLD must be the lowest node of a catenary "
                    "(section 6.11 word 2), but node 9 is 50 above node 1",
                    "LINE record 4, word 8 (GCATW): a catenary needs its weight per unit length "
                    "(a weightless line is straight: NCAT = 0)",
                    "LINE record 5, word 9 (GCATH): a catenary needs a positive horizontal "
                    "tension component, found '-3'"}));
}

TEST(BuilderLines, CatenaryNeedsGravity) {
  const Built b = Build(
      "PROB;3,1\nMATE;1,,,,,,,,1000,1\nNODE\n1,,0\n3,,100,50\nLINE;1,1,3,W7,2,.5,1000\n"
      "ELEM;1,1,2,,1\n");
  EXPECT_EQ(b.errors(), Errors{"LINE record 1, word 7 (NCAT): catenary generation needs gravity "
                               "(IDIR != 0 on the PROB record)"});
}

// ---------------------------------------------------------------------------------------------
// Elements (section 6.6)

TEST(BuilderElements, Note1ExampleGeneration) {
  // Element 1 on nodes 6 and 12, then element 5 with KSKP 4: element 2 on 10 and 16, 3 on
  // 14 and 20, 4 on 18 and 24, with element 1's properties.
  const Built b = Build(
      "PROB;30,5,-2\nFLUI;0,1\nMATE\n1,,,,,,,,1000,1\n2,,,,,,,,2000,1\nNODE\n1,,0\n30,1,290\n"
      "ELEM\n1,6,12,,1,1,W9,7\n5,22,28,,2,,4\n");
  ASSERT_CLEAN(b);
  const Model& m = b.model();
  const int expected[5][2] = {{6, 12}, {10, 16}, {14, 20}, {18, 24}, {22, 28}};
  for (int e = 1; e <= 5; ++e) {
    const Element& el = m.element(ElementId{e});
    EXPECT_EQ(el.nodes[0].number, expected[e - 1][0]) << e;
    EXPECT_EQ(el.nodes[1].number, expected[e - 1][1]) << e;
    EXPECT_EQ(m.material_of(el).number, e == 5 ? 2 : 1) << e;
    EXPECT_EQ(el.kind, e == 5 ? ElementKind::kTensionOnly : ElementKind::kCompression) << e;
    EXPECT_DOUBLE_EQ(el.initial_tension, e == 5 ? 0.0 : 7.0) << e;
    EXPECT_EQ(el.source.generated, e >= 2 && e <= 4) << e;
  }
}

TEST(BuilderElements, GenerationErrors) {
  const std::string head = "PROB;10,6,-2\nMATE;1,,,,,,,,1000,1\nNODE\n1,,0\n10,1,90\nELEM\n";
  EXPECT_EQ(Build(head + "2,1,2,,1\n6,6,7,,1\n").errors(),
            Errors{"ELEM record 1, word 1 (I): ELEMENT GENERATION ERROR: the first element was "
                   "not input (the first ELEM record gives element 2, section 6.6 note 1)"});
  EXPECT_EQ(Build(head + "1,1,2,,1\n4,4,5,,1\n3,3,4,,1\n6,6,7,,1\n").errors(),
            Errors{"ELEM record 3, word 1 (I): ELEMENT GENERATION ERROR: element cards are not in "
                   "increasing element number order (element 3 follows element 4, section 6.6 "
                   "note 1)"});
  EXPECT_EQ(Build(head + "1,1,2,,1\n5,5,6,,1\n").errors(),
            Errors{"ELEM record 2, word 1 (I): ELEMENT GENERATION ERROR: the last element was not "
                   "input (the last ELEM record gives element 5, PROB declares 6 elements, "
                   "section 6.6 note 1)"});
  EXPECT_EQ(Build(head + "1,1,2,,1\n7,6,7,,1\n").errors(),
            (Errors{"ELEM record 2, word 1 (I): ELEMENT GENERATION ERROR: element 7 is beyond "
                    "the 6 elements PROB declares",
                    "ELEM record 2, word 1 (I): ELEMENT GENERATION ERROR: the last element was "
                    "not input (the last ELEM record gives element 1, PROB declares 6 elements, "
                    "section 6.6 note 1)"}));
}

TEST(BuilderElements, GeneratedNodesBeyondNn) {
  const Built b = Build(
      "PROB;10,6,-2\nMATE;1,,,,,,,,1000,1\nNODE\n1,,0\n10,1,90\nELEM\n1,1,2,,1\n6,9,10,,1,,3\n");
  EXPECT_EQ(b.errors(),
            Errors{"ELEM record 2, word 7 (KSKP): ELEMENT GENERATION ERROR: generated element 4 "
                   "would join nodes 10 and 11, outside 1..10 (PROB declares 10 nodes)"});
  const Built none = Build("PROB;3,2,-2\nMATE;1,,,,,,,,1000,1\nNODE\n1,,0\n3,1,9\n");
  EXPECT_EQ(none.errors(), Errors{"PROB record, word 2 (NE): ELEMENT GENERATION ERROR: no ELEM "
                                  "record was input (PROB declares 2 elements)"});
}

TEST(BuilderElements, ReferenceErrors) {
  const Built b = Build(
      "PROB;3,4,-2\nFLUI;0,1\nMATE;1,,,,,,,,1000,1\nNODE\n1,,0\n3,1,9\n"
      "ELEM\n1,1,5,,1\n2,2,2,,1\n3,2,3,,4\n4,1,3,,1,W11,2\n");
  EXPECT_FALSE(b.ok());
  EXPECT_EQ(b.errors(),
            (Errors{"ELEM record 1, word 3 (IT2): node 5 is not defined (PROB declares 3 nodes)",
                    "ELEM record 2, word 3 (IT2): both ends of the element are node 2",
                    "ELEM record 3, word 5 (MAT): material 4 is not defined by a MATE record",
                    "ELEM record 4, word 11 (MEDIUM): fluid medium 2 is not defined (FLUI "
                    "defines 1 fluid)"}));
}

TEST(BuilderElements, Isigo0EquilibriumLengthsFromTheLaw) {
  // Linear EA = 1000: l0 = l / (1 + T/EA).
  const Built lin = Build(OneElement("1,,,,,,,,1000,1", "1,1,2,,1,W9,100"));
  ASSERT_CLEAN(lin);
  EXPECT_EQ(lin.model().initial_state, InitialState::kEquilibrium);
  EXPECT_NEAR(lin.model().element(ElementId{1}).unstretched_length, 10.0 / 1.1, 1e-12);
  EXPECT_DOUBLE_EQ(lin.model().element(ElementId{1}).initial_tension, 100.0);
  EXPECT_NEAR(lin.state().unstretched_lengths[0], 10.0 / 1.1, 1e-12);
  // Power law T = 1000 eps^2: T = 10 at eps = 0.1.
  const Built pw = Build(OneElement("1,,,,,,,,1000,2", "1,1,2,,1,W9,10"));
  ASSERT_CLEAN(pw);
  EXPECT_NEAR(pw.model().element(ElementId{1}).unstretched_length, 10.0 / 1.1, 1e-12);
  // Table (0, 0), (0.1, 1000): T = 500 at eps = 0.05.
  const Built tab = Build(OneElement("1,,,,,,,2,0,0,W13,1000,.1", "1,1,2,,1,W9,500"));
  ASSERT_CLEAN(tab);
  EXPECT_NEAR(tab.model().element(ElementId{1}).unstretched_length, 10.0 / 1.05, 1e-12);
  // No tension: l0 = l.
  const Built zero = Build(OneElement("1,,,,,,,,1000,1", "1,1,2,,1"));
  ASSERT_CLEAN(zero);
  EXPECT_DOUBLE_EQ(zero.model().element(ElementId{1}).unstretched_length, 10.0);
}

TEST(BuilderElements, Isigo1UnstretchedCompatibleState) {
  const Built b = Build(OneElement("1,,,,,,,,1000,1", "1,1,2,,1,W8,1,100"));
  ASSERT_CLEAN(b);
  EXPECT_EQ(b.model().initial_state, InitialState::kUnstretched);
  EXPECT_DOUBLE_EQ(b.model().element(ElementId{1}).unstretched_length, 10.0);
  EXPECT_DOUBLE_EQ(b.model().element(ElementId{1}).initial_tension, 100.0);
}

TEST(BuilderElements, Isigo2TensionsFromTheLaw) {
  const Built taut = Build(OneElement("1,,,,,,,,1000,1", "1,1,2,,1,W8,2,,8"));
  ASSERT_CLEAN(taut);
  EXPECT_EQ(taut.model().initial_state, InitialState::kGuessedDeformed);
  EXPECT_DOUBLE_EQ(taut.model().element(ElementId{1}).unstretched_length, 8.0);
  EXPECT_NEAR(taut.model().element(ElementId{1}).initial_tension, 250.0, 1e-12);
  EXPECT_NEAR(taut.state().tensions[0], 250.0, 1e-12);
  // Slack and tension-only: no tension. Slack with compression: T = EA (l - l0)/l0.
  const Built slack = Build(OneElement("1,,,,,,,,1000,1", "1,1,2,,1,W8,2,,12"));
  ASSERT_CLEAN(slack);
  EXPECT_DOUBLE_EQ(slack.model().element(ElementId{1}).initial_tension, 0.0);
  const Built comp = Build(OneElement("1,,,,,,,,1000,1", "1,1,2,,1,1,W8,2,,12"));
  ASSERT_CLEAN(comp);
  EXPECT_NEAR(comp.model().element(ElementId{1}).initial_tension, -1000.0 / 6.0, 1e-9);
  // DSO missing.
  EXPECT_EQ(Build(OneElement("1,,,,,,,,1000,1", "1,1,2,,1,W8,2,50")).errors(),
            Errors{"ELEM record 1, word 10 (DSO): ISIGO = 2 needs the unstretched length DSO "
                   "(section 6.6 note 2), found nothing"});
}

TEST(BuilderElements, IsigoOnLaterRecordsAndUnusedDsoWarn) {
  const Built b = Build(
      "PROB;3,2,-2\nMATE;1,,,,,,,,1000,1\nNODE\n1,,0\n3,1,20\n"
      "ELEM\n1,1,2,,1,W8,1,,5\n2,2,3,,1,W8,2\n");
  ASSERT_TRUE(b.ok()) << b.diags.FormatAll();
  EXPECT_EQ(b.warnings(),
            (Errors{"ELEM record 1, word 10 (DSO): ignored: DSO is used only with ISIGO = 2 and "
                    "by catenary elements (KOMP = -1)",
                    "ELEM record 2, word 8 (ISIGO): ignored: ISIGO is taken from the first ELEM "
                    "record (section 6.6 word 8), which gives 1"}));
  EXPECT_DOUBLE_EQ(b.model().element(ElementId{2}).unstretched_length, 10.0);
}

TEST(BuilderElements, NegativeTensionOnATensionOnlyElement) {
  EXPECT_EQ(Build(OneElement("1,,,,,,,,1000,1", "1,1,2,,1,W9,-5")).errors(),
            Errors{"ELEM record 1, word 9 (SIG): an element that cannot support compression (KOMP "
                   "= 0) cannot have the initial tension -5"});
  const Built comp = Build(OneElement("1,,,,,,,,1000,1", "1,1,2,,1,1,W9,-100"));
  ASSERT_CLEAN(comp);
  EXPECT_NEAR(comp.model().element(ElementId{1}).unstretched_length, 10.0 / 0.9, 1e-12);
}

TEST(BuilderElements, UndefinedCatenaryForDso) {
  const Built b = Build(OneElement("1,,,,,,,,1000,1", "1,1,2,,1,-1,W10,-2"));
  EXPECT_EQ(b.errors(), Errors{"ELEM record 1, word 10 (DSO): catenary 2 is not defined (the "
                               "LINE records define 0 catenaries)"});
}

TEST(BuilderElements, ZeroLengthElementStartsInactive) {
  // Example 8.4: the payout element 5 has both nodes at one position until mitosis.
  const Built b = Build(
      "PROB;3,2,-2\nMATE;1,,,,,,,,1000,1\nNODE\n1,,0,0,0,1,1,1\n2,,10,0,0,2,2,2\n"
      "3,,10,0,0,1,1,1\nELEM\n1,1,2,,1\n2,2,3,,1\n");
  ASSERT_CLEAN(b);
  EXPECT_DOUBLE_EQ(b.model().element(ElementId{2}).unstretched_length, 0.0);
  EXPECT_EQ(b.state().active, (std::vector<bool>{true, false}));
}

// ---------------------------------------------------------------------------------------------
// TENS (section 6.17)

TEST(BuilderTens, AssignedTensionsAndIsigo0) {
  const Built b = Build(
      "PROB;4,3,-2\nMATE;1,,,,,,,,1000,1\nNODE\n1,,0\n4,1,30\nELEM\n1,1,2,,1,W9,7\n3,3,4,,1\n"
      "TENS;1,3,2,,100\n");
  ASSERT_CLEAN(b);
  const Model& m = b.model();
  EXPECT_DOUBLE_EQ(m.element(ElementId{1}).initial_tension, 100.0);
  EXPECT_DOUBLE_EQ(m.element(ElementId{2}).initial_tension, 7.0);  // LINC 2 skips it
  EXPECT_DOUBLE_EQ(m.element(ElementId{3}).initial_tension, 100.0);
  EXPECT_NEAR(m.element(ElementId{3}).unstretched_length, 10.0 / 1.1, 1e-12);
  EXPECT_NEAR(m.element(ElementId{2}).unstretched_length, 10.0 / 1.007, 1e-12);
}

TEST(BuilderTens, Errors) {
  const Built b = Build(
      "PROB;5,4,-2\nMATE;1,,,,,,,,1000,1\nTENS;1,4,1,1\nNODE\n1,,0,0\n5,,400,100\n"
      "LINE;3,1,5,W7,2,.5,1000\nELEM\n1,1,2,,1\n4,4,5,,1\n"
      "TENS;1,6\nTENS;1,2,1,2\nTENS;1,2,,,-3\nTENS;3,1\n");
  EXPECT_FALSE(b.ok());
  EXPECT_EQ(b.errors(),
            (Errors{"TENS record 1, word 4 (LCODE): the TENS record must not precede the LINE "
                    "record that generates catenary 1 (section 6.17 note 2), but LINE record 1 "
                    "comes after it",
                    "TENS record 2, word 2 (LEND): element 6 is not defined (PROB declares 4 "
                    "elements)",
                    "TENS record 3, word 4 (LCODE): catenary 2 is not defined (the LINE records "
                    "define 1 catenary)",
                    "TENS record 4, word 5 (SIG): element 1 cannot support compression (KOMP = 0) "
                    "and cannot have the initial tension -3",
                    "TENS record 5, word 3 (LINC): LINC = 1 does not lead from LBEG = 3 to LEND = "
                    "1"}));
}

// ---------------------------------------------------------------------------------------------
// Slaves, rigid bodies, ships (sections 6.4, 6.5, 6.14, 6.15)

const char* const kBuoyHead =
    "FLUI;0,1\nMATE;1,,.1,.5,W9,1.E4,1\nBODY\n1,,500,4\n2,,500,4,10\n"
    "NODE\n1,,0,-100,0,1,1,1\n2,,100,-80\n3,,200,-60\n4,,300,-2\n";

TEST(BuilderSlaves, MooringBuoyWithDegreeAngles) {
  const Built b = Build(std::string("PROB;7,3,-2\n") + kBuoyHead +
                        "5,,0,90,180,W9,DEGREE\n6,,298,-4,0,4,4,4\n7,,302,-4,0,4,4,4\n"
                        "ELEM\n1,1,2,,1\n3,3,6,,1\nBLOC;1,4\n");
  ASSERT_CLEAN(b);
  const Model& m = b.model();
  EXPECT_EQ(m.slave_count, 2);
  EXPECT_EQ(m.active_node_count(), 5);
  EXPECT_EQ(m.node(NodeId{4}).role, NodeRole::kBodyPosition);
  EXPECT_EQ(m.node(NodeId{5}).role, NodeRole::kBodyAngle);
  ExpectPosition(m, 5, {0, kPi / 2, kPi}, 1e-15);
  for (int k : {6, 7}) {
    EXPECT_EQ(m.node(NodeId{k}).role, NodeRole::kSlave);
    EXPECT_EQ(m.node(NodeId{k}).master, NodeId{4});
    EXPECT_EQ(m.node(NodeId{k}).constraints[2], Constraint::kSlave);
    EXPECT_EQ(b.state().constraint(NodeId{k}, 0), Constraint::kSlave);
  }
  ASSERT_EQ(m.rigid_bodies.size(), 1u);
  EXPECT_EQ(m.rigid_bodies[0].kind, RigidBodyKind::kMooringBuoy);
  EXPECT_EQ(m.rigid_bodies[0].angle_node, NodeId{5});
  EXPECT_EQ(m.rigid_bodies[0].slaves, (std::vector<NodeId>{NodeId{6}, NodeId{7}}));
  EXPECT_EQ(m.rigid_bodies[0].body_location_index, 0);
  EXPECT_EQ(m.FindRigidBody(NodeId{4}), 0);
  EXPECT_EQ(m.FindRigidBody(NodeId{5}), -1);
  EXPECT_TRUE(m.body_locations[0].mooring_buoy);
  EXPECT_NEAR(b.state().position(NodeId{5}).z(), kPi, 1e-15);
}

TEST(BuilderSlaves, MooringBuoyErrors) {
  // One slave; a cylindrical body; an element on the angle node.
  const Built b = Build(std::string("PROB;6,4,-2\n") + kBuoyHead +
                        "5,,0,0,0\n6,,298,-4,0,4,4,4\n"
                        "ELEM\n1,1,2,,1\n3,3,6,,1\n4,3,5,,1\nBLOC;2,4\n");
  EXPECT_FALSE(b.ok());
  EXPECT_EQ(b.errors(),
            (Errors{"BLOC record 1, word 2 (LBEG): IMPROPERLY DEFINED MOORING BUOY AT NODE 4: NO. "
                    "OF SLAVES FOUND = 1 (moorings require at least two slaves, section 6.4 note "
                    "2)",
                    "BLOC record 1, word 1 (LBODN): body 2 is cylindrical (BLEN = 10) and cannot "
                    "be the mooring buoy at node 4 (section 6.5 note 2)",
                    "ELEM record 3, word 3 (IT2): node 5 is the angle node of the rigid body at "
                    "node 4 (its coordinates are angles): elements cannot be attached to it"}));
}

TEST(BuilderSlaves, SlavesNumberedLastAndMastersAreBodies) {
  const Built b = Build(std::string("PROB;8,3,-2\n") + kBuoyHead +
                        "5,,0,0,0\n6,,298,-4,0,4,4,4\n7,,302,-4,0,4,4,4\n8,,310,-4\n"
                        "ELEM\n1,1,2,,1\n3,7,8,,1\n");
  EXPECT_FALSE(b.ok());
  EXPECT_EQ(b.errors(),
            (Errors{"NODE record 6, word 6 (NODFIX X): slave node 6 is numbered before node 8, "
                    "which is not a slave: slave nodes must be numbered last (section 6.14 note "
                    "3)",
                    "NODE record 6, word 6 (NODFIX X): node 6 is slaved to node 4, which is "
                    "neither a ship (SHIP) nor a mooring buoy (BLOC): a master is the position "
                    "node of a rigid body (section 6.14 notes 1, 8)"}));
}

TEST(BuilderSlaves, MoreStructureErrors) {
  // Node 7 slaved to slave 6; a BLOC and an LLOC on the angle node 5; an element on the
  // buoy's position node 4; DEGREE on a node that is not an angle node.
  const Built b = Build(std::string("PROB;7,3,-2\nLIMI;1,0\n") + kBuoyHead +
                        "5,,0,0,0\n6,,298,-4,0,4,4,4\n7,,302,-4,0,6,6,6\n"
                        "ELEM\n1,1,2,,1\n2,2,4,,1\n3,3,6,,1\nBLOC;1,4\nBLOC;1,5\nLLOC;1,5\n"
                        "NODE;3,,200,-60,W9,DEGREE\n");
  EXPECT_FALSE(b.ok());
  EXPECT_EQ(b.errors(),
            (Errors{"NODE record 7, word 6 (NODFIX X): node 7 is slaved to node 6, which is itself "
                    "a slave (of node 4)",
                    "BLOC record 1, word 2 (LBEG): IMPROPERLY DEFINED MOORING BUOY AT NODE 4: NO. "
                    "OF SLAVES FOUND = 1 (moorings require at least two slaves, section 6.4 note "
                    "2)",
                    "BLOC record 2, word 2 (LBEG): node 5 is the angle node of the rigid body at "
                    "node 4: a body cannot be located there",
                    "LLOC record 1, word 2 (LBEG): node 5 is the angle node of the rigid body at "
                    "node 4: limits cannot be applied to it",
                    "ELEM record 2, word 3 (IT2): node 4 is the position node of a rigid body: "
                    "lines attach to ships and mooring buoys through slave nodes (section 6.14 "
                    "note 8)"}));
  EXPECT_EQ(b.warnings(), Errors{"NODE record 8, word 9 (DFLAG): ignored: DEGREE applies to angle "
                                 "nodes, and node 3 is not the angle node of a ship or mooring "
                                 "buoy (section 6.14 note 1)"});
}

TEST(BuilderShips, ShipIsARigidBodyWithDefaultWaterDepth) {
  const Built b = Build(
      "PROB;5,1,-2\nFLUI;0,1\nMATE;1,,.1,.5,W9,1.E4,1\nNODE\n1,,0,-100,0,1,1,1\n2,,100,-50\n"
      "3,,300,0\n4,,0,0,0\n5,,298,-4,0,3,3,3\nELEM;1,1,2,,1\n"
      "SHIP;3,0,W4,.002,W7,500,,,480,60,20,12000,W24,0\n");
  ASSERT_CLEAN(b);
  const Model& m = b.model();
  ASSERT_EQ(m.ships.size(), 1u);
  EXPECT_DOUBLE_EQ(m.ships[0].water_depth, 200.0);  // 10 x draft
  EXPECT_DOUBLE_EQ(m.ships[0].propeller_coefficient, 1.0);
  EXPECT_FALSE(m.ships[0].scaled);
  EXPECT_EQ(m.FindShip(NodeId{3}), 0);
  ASSERT_EQ(m.rigid_bodies.size(), 1u);
  EXPECT_EQ(m.rigid_bodies[0].kind, RigidBodyKind::kShip);
  EXPECT_TRUE(m.rigid_bodies[0].slaves.empty());
  EXPECT_EQ(m.node(NodeId{4}).role, NodeRole::kBodyAngle);
}

TEST(BuilderShips, ShipDataAndDepthErrors) {
  const std::string head =
      "MATE;1,,.1,.5,W9,1.E4,1\nNODE\n1,,0,-100,0,1,1,1\n2,,100,-50\n"
      "3,,300,0\n4,,0,0,0\nELEM;1,1,2,,1\n";
  EXPECT_EQ(Build("PROB;4,1,-2\n" + head + "SHIP;3,2\n").errors(),
            Errors{"SHIP record 1, word 2 (LSHP): SHIP DATA INPUT ERROR ON 1: NO. OF SHIPS ON FILE "
                   "= 0, LOAD FUNCTION OPTION = 2 (the loads are to come from a ship load file, "
                   "but NSFILE = 0 on the PROB record gives none)"});
  EXPECT_EQ(Build("PROB;4,1,-2,,,,,-1\n" + head + "SHIP;3,2\n").errors(),
            Errors{"SHIP record 1, word 2 (LSHP): SHIP DATA INPUT ERROR ON 1: NO. OF SHIPS ON FILE "
                   "= 1, LOAD FUNCTION OPTION = 2 (the ship load file has no ship 2)"});
  EXPECT_EQ(Build("PROB;4,1,-2,,,,,-1\n" + head + "SHIP;3,1,W12,30,W23,25\n").errors(),
            Errors{"SHIP record 1, word 23 (WDEPTH): DEPTH CORRECTION ERROR -- SHIP DRAFT EXCEEDS "
                   "WATER DEPTH: the draft 30 is not less than the water depth 25"});
  EXPECT_EQ(
      Build("PROB;4,1,-2\n" + head + "SHIP;3,0,W4,.002,W7,500,,,480,60,,12000,W24,0\n").errors(),
      Errors{"SHIP record 1, word 12 (SDRFT): analytical load functions (LSHP = 0, appendix "
             "G) need the ship's draft"});
  EXPECT_EQ(Build("PROB;4,1,-2\n" + head + "SHIP;4\n").errors(),
            (Errors{"SHIP record 1, word 1 (ISHIP): the ship at node 4 needs node 5 for its angles "
                    "(a rigid body is a node pair, section 6.14 note 1), but PROB declares 4 "
                    "nodes",
                    "SHIP record 1, word 7 (SLT): analytical load functions (LSHP = 0, appendix G) "
                    "need the ship's total length",
                    "SHIP record 1, word 10 (SLWL): analytical load functions (LSHP = 0, appendix "
                    "G) need the ship's waterline length",
                    "SHIP record 1, word 11 (SBEAM): analytical load functions (LSHP = 0, appendix "
                    "G) need the ship's beam",
                    "SHIP record 1, word 12 (SDRFT): analytical load functions (LSHP = 0, appendix "
                    "G) need the ship's draft",
                    "SHIP record 1, word 13 (SDSP): analytical load functions (LSHP = 0, appendix "
                    "G) need the ship's volume displacement",
                    "SHIP record 1, word 4 (CR): analytical load functions (LSHP = 0) need CR = "
                    "C_r + dC_f (note 5): the residuary coefficient comes from Altman's Figure 38 "
                    "(appendix G), which the manual does not reproduce",
                    "SHIP record 1, word 24 (L90): analytical load functions (LSHP = 0) need L90, "
                    "the beam-flow centre of pressure forward of midships over the length (G-12; "
                    "0.056 for the DD-692, -0.138 for the EC-2): the manual interpolates it by "
                    "block coefficients it does not give"}));
}

// ---------------------------------------------------------------------------------------------
// Tables and their references

TEST(BuilderTables, DuplicatesAndOrder) {
  const Built b = Build(
      "PROB;2,1,-2\nMATE\n3,,,,,,,,1000,1\n3,,,,,,,,2000,1\nFLUI;0,1\nBODY\n1,,5\n1,,6\n"
      "LIMI\n1,0\n1,5\nFLOW\n1,1\n1,1\nTFUN\n2,1\n2,2\n"
      "NODE\n1,,0\n2,,10\nELEM;1,1,2,,3\n");
  EXPECT_FALSE(b.ok());
  EXPECT_EQ(b.errors(),
            (Errors{"FLUI record 1: FLUI records must precede the MATE and BODY records (section "
                    "6.8), but MATE record 1 comes before it",
                    "MATE record 2, word 1 (I): material 3 is already defined by MATE record 1",
                    "BODY record 2, word 1 (I): body 1 is already defined by BODY record 1",
                    "LIMI record 2, word 1 (LIMIT): limit set 1 is already defined by LIMI "
                    "record 1",
                    "FLOW record 2, word 1 (I): flow field 1 is already defined by FLOW record 1",
                    "TFUN record 2, word 1 (I): time function 2 is already defined by TFUN "
                    "record 1"}));
}

TEST(BuilderTables, LimitsNeedGravityAndFluidsAreIgnoredWithout) {
  const Built b = Build(
      "PROB;2,1\nFLUI;0,1\nMATE;1,,,,,,,,1000,1\nLIMI;1,0\nLLOC;1,1\nBODY;1,,5\nBLOC;1,2,,,1\n"
      "NODE\n1,,0\n2,,10\nELEM;1,1,2,,1\n");
  EXPECT_FALSE(b.ok());
  EXPECT_EQ(b.warnings(), Errors{"FLUI record 1: ignored: fluids are used only when IDIR != 0 "
                                 "(section 6.8), and PROB word 3 (IDIR) is 0"});
  EXPECT_EQ(b.errors(),
            (Errors{"LIMI record 1: limits need gravity (IDIR != 0 on the PROB record, section "
                    "6.10)",
                    "LLOC record 1: limits need gravity (IDIR != 0 on the PROB record, section "
                    "6.10)",
                    "BLOC record 1, word 5 (LIMSET): limits need gravity (IDIR != 0 on the PROB "
                    "record, section 6.10)"}));
}

TEST(BuilderTables, UndefinedReferences) {
  const Built b = Build(
      "PROB;4,3,-2\nFLUI;0,1\nMATE;1,,,,,,,,1000,1,W5,2\nBODY;1,,5,W10,2\nLIMI;1,0\n"
      "NODE\n1,,0\n4,1,30,10\nLINE;0,1,4,W7,1,.5,100,3\n"
      "LLOC;2,1,4\nLLOC;1,5\nBLOC;3,2\nBLOC;1,2,W5,4\nELEM\n1,1,2,,1\n3,3,4,,1\n"
      "STRU;2,1,5\nSTRU;2,1,3\n");
  EXPECT_FALSE(b.ok());
  EXPECT_EQ(b.errors(),
            (Errors{"MATE record 1, word 5 (MED): fluid medium 2 is not defined (FLUI defines 1 "
                    "fluid)",
                    "BODY record 1, word 10 (MEDMB): fluid medium 2 is not defined (FLUI defines "
                    "1 fluid)",
                    "LINE record 1, word 10 (LIMCAT): limit set 3 is not defined by a LIMI record",
                    "BLOC record 1, word 1 (LBODN): body 3 is not defined by a BODY record",
                    "BLOC record 2, word 5 (LIMSET): limit set 4 is not defined by a LIMI record",
                    "LLOC record 1, word 1 (LIMSET): limit set 2 is not defined by a LIMI record",
                    "LLOC record 2, word 2 (LBEG): node 5 is not defined (PROB declares 4 nodes)",
                    "STRU record 1, word 3 (KSTRNG2): element 5 is not defined (PROB declares 3 "
                    "elements)",
                    "STRU record 2, word 3 (KSTRNG2): element 3 does not share a node with "
                    "element 1 listed before it: a strum string lists contiguous elements in "
                    "sequence (section 6.16)"}));
}

TEST(BuilderTables, MaterialLawErrorsAndGoodTables) {
  const Built b = Build(OneElement("1,,,,,,,2,0,.1,W13,1000,.05", "1,1,2,,1"));
  EXPECT_FALSE(b.ok());
  ASSERT_EQ(b.errors().size(), 1u);
  EXPECT_EQ(b.errors()[0].substr(0, 15), "MATE record 1, ");
  EXPECT_EQ(b.errors()[0].find("MATE record 1, word"), 0u);
}

TEST(BuilderTables, NegativeMaterialDampingIsAnError) {
  // MATE words 11 (CA1) and 12 (EA1), 6.13 note 4: zero or positive, else the record's word.
  const Built ca = Build(OneElement("1,,,,,,,0,1000,1,-5", "1,1,2,,1"));
  EXPECT_FALSE(ca.ok());
  EXPECT_EQ(ca.errors(),
            (Errors{"MATE record 1, word 11 (CA1): the dashpot coefficient must be zero or "
                    "positive (F T), found -5"}));
  const Built ea = Build(OneElement("1,,,,,,,0,1000,1,10,-2e5", "1,1,2,,1"));
  EXPECT_FALSE(ea.ok());
  EXPECT_EQ(ea.errors(),
            (Errors{"MATE record 1, word 12 (EA1): the Reid-NOAA stiffness must be zero or "
                    "positive (F), found -200000"}));
  EXPECT_TRUE(Build(OneElement("1,,,,,,,0,1000,1,10,2e5", "1,1,2,,1")).ok());
}

TEST(BuilderTables, LibrariesInventoryAndStrum) {
  const Built b = Build(
      "PROB;4,3,-2\nFLUI\n0,1\n,2\nMATE;1,,,,,,,,1000,1\nINVE;2,3,4,1\n"
      "FLOW\n5,1,1,2,3\n2,-3\nCURU\n3,'0','0','-1'\nTFUN\n4,3,1,2,3\n"
      "NODE\n1,,0\n4,1,30\nELEM\n1,1,2,,1\n3,3,4,,1\nSTRU;3,3,2,1\n");
  ASSERT_CLEAN(b);
  const Model& m = b.model();
  ASSERT_EQ(m.fluids.size(), 2u);
  EXPECT_EQ(m.fluids[1].properties, deck::FluidProperties::kAir);
  EXPECT_DOUBLE_EQ(m.fluids[1].specific_weight, 0.0765);
  EXPECT_FALSE(m.fluids[1].surface_given);
  ASSERT_TRUE(m.inventory.has_value());
  EXPECT_DOUBLE_EQ(m.inventory->line_diameter_factor, 4.0);
  EXPECT_TRUE(m.inventory->print_inventory);
  ASSERT_EQ(m.flows.size(), 2u);
  EXPECT_EQ(m.flows[0].number, 2);  // sorted by number
  EXPECT_EQ(m.flows[0].code, -3);
  EXPECT_EQ(m.FindFlow(5), 1);
  EXPECT_DOUBLE_EQ(m.flows[1].parameters[2], 3.0);
  EXPECT_EQ(m.FindTimeFunction(4), 0);
  ASSERT_EQ(m.strum_strings.size(), 1u);
  EXPECT_EQ(m.strum_strings[0].elements,
            (std::vector<ElementId>{ElementId{3}, ElementId{2}, ElementId{1}}));
}

// TFUN code 4 (random file input): the tape file beside the deck, read at build.
class BuilderTapes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        (std::filesystem::path(::testing::TempDir()) / "seadyn_builder_tapes").lexically_normal();
    std::filesystem::create_directories(dir_);
  }
  void Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  /// One element and the TFUN records `tfun` (the first on line 9), in `dir_/deck.sdn`.
  Built BuildTfun(const std::string& tfun) const {
    return Build(OneElement("1,,,,,,,,1000,1", "1,1,2,,1") + "TFUN\n" + tfun, Path("deck.sdn"));
  }
  std::filesystem::path dir_;
};

TEST_F(BuilderTapes, TheTapesAreReadCombinedAndEvaluated) {
  Write("sea.tape", "# T   heave  surge\n0    0      1\n1    2      1\n2    2      3\n");
  // NOTAPES 2, TTZERO 0.5, SCAFACT 1.5 and -0.5; the file beside the deck.
  const Built b = BuildTfun("5,4,2,0.5,1.5,-0.5,W15 'sea.tape'\n");
  ASSERT_CLEAN(b);
  const Model& m = b.model();
  ASSERT_EQ(m.time_functions.size(), 1u);
  const TimeFunction& f = m.time_functions[0];
  EXPECT_EQ(f.code, 4);
  ASSERT_NE(f.tape, nullptr);
  EXPECT_EQ(f.tape->file, Path("sea.tape"));
  EXPECT_EQ(f.tape->tapes, 2);
  EXPECT_EQ(f.tape->times, (std::vector<double>{0.0, 1.0, 2.0}));
  EXPECT_EQ(f.tape->values, (std::vector<double>{-0.5, 2.5, 1.5}));  // 1.5 heave - 0.5 surge
  physics::TimeFunctionValue v;
  std::string why;
  ASSERT_TRUE(physics::EvaluateTimeFunction(f, 1.0, nullptr, &v, &why)) << why;
  EXPECT_EQ(v.value, 2.0);  // tape time 1.5: halfway from 2.5 to 1.5
  EXPECT_EQ(v.rate, -1.0);
  EXPECT_EQ(v.acceleration, 0.0);
  // A copy of the model shares the samples (read once).
  const Model copy = m;
  EXPECT_EQ(copy.time_functions[0].tape, f.tape);
}

TEST_F(BuilderTapes, TtzeroOutsideTheTapeIsAWarning) {
  Write("short.tape", "0 1\n2 3\n");
  const Built b = BuildTfun(
      "1,4,1,2,1,W15 'short.tape'\n"
      "2,4,1,-0.5,1,W15 'short.tape'\n"
      "3,4,1,1.999,1,W15 'short.tape'\n");
  ASSERT_TRUE(b.ok()) << b.diags.FormatAll();
  EXPECT_EQ(b.warnings(),
            (Errors{"TFUN record 1, word 4 (TTZERO): tape time 2 at T = 0 is outside the tape (0 "
                    "to 2): the function holds the value of the nearest end there",
                    "TFUN record 2, word 4 (TTZERO): tape time -0.5 at T = 0 is outside the tape "
                    "(0 to 2): the function holds the value of the nearest end there"}));
  EXPECT_EQ(b.model().time_functions.size(), 3u);
}

TEST_F(BuilderTapes, TapeFileErrorsAreTheRecordsWord15) {
  Write("empty.tape", "# nothing yet\n");
  Write("bad.tape", "0 1\n1 x\n2\n3 1\n2.5 3\n");
  const Built b = BuildTfun(
      "1,4,1,,1,W15 'none.tape'\n"
      "2,4,1,,1,W15 'empty.tape'\n"
      "3,4,1,,1,W15 'bad.tape'\n");
  EXPECT_FALSE(b.ok());
  const std::string deck = Path("deck.sdn"), bad = Path("bad.tape");
  EXPECT_EQ(b.diags.FormatAll(),
            deck + ":9:14: error: TFUN record 1, word 15 (FILE): the tape file 'none.tape' (" +
                Path("none.tape") + ") does not exist\n" + deck +
                ":10:14: error: TFUN record 2, word 15 (FILE): " + Path("empty.tape") +
                ": the file holds no samples (expected lines of a time and 1 tape value)\n" + deck +
                ":11:14: error: TFUN record 3, word 15 (FILE): " + bad +
                ":2:3: expected a number (tape 1), found 'x'\n" + deck +
                ":11:14: error: TFUN record 3, word 15 (FILE): " + bad +
                ":3:2: expected 2 numbers (a time and 1 tape value), found 1\n" + deck +
                ":11:14: error: TFUN record 3, word 15 (FILE): " + bad +
                ":5:1: the times must increase: '2.5' follows '3' (line 4)\n");
}

// ---------------------------------------------------------------------------------------------
// State and size

TEST(BuilderState, InitialStateMirrorsTheModel) {
  const Built b = Build(
      "PROB;3,2,-2\nMATE;1,,,,,,,,1000,1\nNODE\n1,,0,0,0,1,2,3\n3,1,20,4,6\n"
      "ELEM\n1,1,2,,1,W9,100\n2,2,3,,1\n");
  ASSERT_CLEAN(b);
  const State& s = b.state();
  EXPECT_DOUBLE_EQ(s.time, 0.0);
  ASSERT_EQ(s.positions.size(), 9);
  EXPECT_EQ(s.position(NodeId{2}), Eigen::Vector3d(10, 2, 3));
  EXPECT_EQ(s.velocities, Eigen::VectorXd::Zero(9));
  EXPECT_EQ(s.fixity[0], Constraint::kFixed);
  EXPECT_EQ(s.fixity[1], Constraint::kPayoutReserved);
  EXPECT_EQ(s.fixity[2], Constraint::kFixedNoRelease);
  EXPECT_EQ(s.fixity[3], Constraint::kFixed);  // node 2 generated from node 1
  ASSERT_EQ(s.tensions.size(), 2);
  EXPECT_DOUBLE_EQ(s.tensions[0], 100.0);
  EXPECT_NEAR(s.unstretched_lengths[0], Eigen::Vector3d(10, 2, 3).norm() / 1.1, 1e-12);
  EXPECT_EQ(s.active, (std::vector<bool>{true, true}));
}

TEST(BuilderPerformance, HundredThousandElementsAreBuiltLinearly) {
  const int n = 100000;
  std::string text = "PROB\n" + std::to_string(n + 1) + "," + std::to_string(n) +
                     ",-2,,-1,,386\nFLUI;0,1\nMATE\n1,,.35,.014112,1,W8,0,1.92E5,1\nNODE\n";
  char buf[96];
  for (int i = 1; i <= n + 1; ++i) {
    std::snprintf(buf, sizeof buf, "%d,,%.4f,%.4f,0%s\n", i, 0.25 * (i - 1), -0.5 * (i - 1),
                  i == 1 ? ",1,1,1" : "");
    text += buf;
  }
  text += "ELEM\n";
  for (int i = 1; i <= n; ++i) {
    std::snprintf(buf, sizeof buf, "%d,%d,%d,,1%s\n", i, i, i + 1, i == 1 ? ",W8,1,10" : "");
    text += buf;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Built b = Build(text);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_CLEAN(b);
  EXPECT_EQ(b.model().element_count(), n);
  EXPECT_NEAR(b.model().element(ElementId{n}).unstretched_length, std::hypot(0.25, 0.5), 1e-9);
  std::printf("read + build of %d elements: %.3f s (this build type)\n", n, seconds);
}

}  // namespace
}  // namespace seadyn::model
