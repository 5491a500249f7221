// Tests of `seadyn plot`'s figures (plot.h) on a small hand-written results.json: the
// polylines drawn, their pixel coordinates (equal scale on both axes of the configuration,
// up at the top of the page), the labels, legends and titles, the tick rule, and the errors.

#include "seadyn/run/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>
#include <utility>
#include <vector>

namespace seadyn::run {
namespace {

using Points = std::vector<std::pair<double, double>>;

/// Three nodes, two elements, gravity in -Y; a DYN with three frames.
std::string Results(const std::string& gravity = "[0.0, -1.0, 0.0]") {
  auto frame = [](double t, double x3, double t1, double t2, bool active2) {
    const std::string x3s = std::to_string(x3);
    return "{\"time\": " + std::to_string(t) +
           ", \"nodes\": [{\"id\": 1, \"x\": [0, 0, 0], \"v\": [0, 0, 0]},"
           " {\"id\": 2, \"x\": [30, -40, 0], \"v\": [0, 0, 0]},"
           " {\"id\": 7, \"x\": [" +
           x3s +
           ", -80, 10], \"v\": [0, 0, 0]}],"
           " \"elements\": [{\"id\": 1, \"n1\": 1, \"n2\": 2, \"tension\": " +
           std::to_string(t1) +
           ", \"length\": 50, \"unstretched\": 49, \"active\": true},"
           " {\"id\": 4, \"n1\": 2, \"n2\": 7, \"tension\": " +
           std::to_string(t2) +
           ", \"length\": 40, \"unstretched\": 39, \"active\": " + (active2 ? "true" : "false") +
           "}], \"reactions\": []}";
  };
  return "{\"title\": \"PLOT TEST\", \"problems\": [{\"title\": \"PLOT <TEST> & CO\", "
         "\"nodes\": 3, \"elements\": 2, \"gravity\": " +
         gravity +
         ", \"analyses\": ["
         "{\"type\": \"MODE\", \"status\": \"failed\", \"messages\": [], \"frames\": []},"
         "{\"type\": \"DYN\", \"method\": \"DIM\", \"status\": \"completed\", \"messages\": [],"
         " \"frames\": [" +
         frame(0, 60, 100, 50, true) + ", " + frame(0.5, 62, 110, 55, true) + ", " +
         frame(1, 64, 120, 0, false) + "]}]}]}";
}

/// The points of every `<polyline CLASS data-frame="F" ...>` (or data-series) in `svg`.
std::vector<Points> Polylines(const std::string& svg, const std::string& attributes) {
  std::vector<Points> out;
  const std::regex re("<polyline " + attributes + " points=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator();
       ++it) {
    Points pts;
    const std::string list = (*it)[1];
    const std::regex pr("(-?[0-9.]+),(-?[0-9.]+)");
    for (auto p = std::sregex_iterator(list.begin(), list.end(), pr); p != std::sregex_iterator();
         ++p) {
      pts.emplace_back(std::stod((*p)[1]), std::stod((*p)[2]));
    }
    out.push_back(pts);
  }
  return out;
}

int Count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

/// The x (text-anchor middle) of the tick label with this text in a panel's x axis.
std::vector<double> TickX(const std::string& svg, const std::string& label) {
  std::vector<double> out;
  const std::regex re(
      "<text x=\"([-0-9.]+)\" y=\"[-0-9.]+\" font-size=\"12\" "
      "text-anchor=\"middle\" class=\"xtick\">" +
      label + "</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator();
       ++it) {
    out.push_back(std::stod((*it)[1]));
  }
  return out;
}

TEST(PlotTest, NiceTicks) {
  EXPECT_EQ(NiceTicks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const std::vector<double> t = NiceTicks(-0.3, 0.7, 5);
  ASSERT_EQ(t.size(), 5U);
  EXPECT_DOUBLE_EQ(t[0], -0.2);
  EXPECT_EQ(t[1], 0.0);  // exactly zero, not 1e-17
  EXPECT_DOUBLE_EQ(t[4], 0.6);
  EXPECT_EQ(NiceTicks(3360, 3360, 5), (std::vector<double>{3360}));
  EXPECT_EQ(NiceTicks(-1234, 5678, 6),
            (std::vector<double>{-1000, 0, 1000, 2000, 3000, 4000, 5000}));
  EXPECT_EQ(TickLabel(0.25, 0.25), "0.25");
  EXPECT_EQ(TickLabel(0.4, 0.2), "0.4");
  EXPECT_EQ(TickLabel(-40, 20), "-40");
  EXPECT_EQ(TickLabel(1e-17, 0.1), "0");
  EXPECT_EQ(TickLabel(2e6, 1e6), "2e+06");
}

TEST(PlotTest, ConfigurationIsDrawnAtOneScaleWithUpAtTheTop) {
  std::string why;
  PlotOptions o;
  o.kinds = {PlotKind::kConfig};
  const auto figs = PlotResults(Results(), o, &why);
  ASSERT_TRUE(figs) << why;
  ASSERT_EQ(figs->size(), 1U);  // the MODE has no frames
  const Figure& f = figs->front();
  EXPECT_EQ(f.name, "p1_a2_dyn_config");
  const std::string& svg = f.svg;
  EXPECT_EQ(svg.rfind("<?xml", 0), 0U);
  EXPECT_NE(svg.find("PLOT &lt;TEST&gt; &amp; CO</text>"), std::string::npos);
  EXPECT_NE(svg.find("problem 1, analysis 2: DYN DIM (completed) \u2014 configuration</text>"),
            std::string::npos);
  // Frames 1 and 2: both elements, one polyline of 3 points per panel; frame 3 has element 4
  // inactive: one element, 2 points.
  for (int frame : {1, 2}) {
    const auto lines =
        Polylines(svg, "class=\"config\" data-frame=\"" + std::to_string(frame) + "\"");
    ASSERT_EQ(lines.size(), 2U) << frame;
    EXPECT_EQ(lines[0].size(), 3U);
    EXPECT_EQ(lines[1].size(), 3U);
  }
  const auto last = Polylines(svg, "class=\"config\" data-frame=\"3\"");
  ASSERT_EQ(last.size(), 2U);
  EXPECT_EQ(last[0].size(), 2U);
  // The elevation is X-Y (X has the larger horizontal extent, 64 against Z's 10).
  EXPECT_NE(svg.find("elevation (X-Y)"), std::string::npos);
  EXPECT_NE(svg.find("plan (X-Z)"), std::string::npos);
  EXPECT_NE(svg.find(">Y (up)</text>"), std::string::npos);
  const Points e = Polylines(svg, "class=\"config\" data-frame=\"1\"")[0];
  // Node 1 (0, 0) to node 2 (30, -40): one scale in both directions; Y down the page as it
  // falls (up is +Y).
  const double sx = (e[1].first - e[0].first) / 30.0;
  const double sy = (e[1].second - e[0].second) / 40.0;
  EXPECT_GT(sx, 0.5);
  EXPECT_NEAR(sx, sy, 0.01);
  EXPECT_NEAR((e[2].first - e[1].first) / 30.0, sx, 0.01);
  // The plan: X the same pixels as the elevation; Z (0 to 10) up the page at the same scale.
  const Points plan = Polylines(svg, "class=\"config\" data-frame=\"1\"")[1];
  EXPECT_NEAR(plan[2].first, e[2].first, 0.01);
  EXPECT_NEAR(plan[1].second - plan[2].second, 10 * sx, 0.02);
  // A tick labelled 0 on X sits where X = 0 is drawn (node 1), in both panels.
  const std::vector<double> zero = TickX(svg, "0");
  ASSERT_EQ(zero.size(), 2U);
  EXPECT_NEAR(zero[0], e[0].first, 0.01);
  // The legend names the frames' times.
  EXPECT_NE(svg.find(">t = 0</text>"), std::string::npos);
  EXPECT_NE(svg.find(">t = 0.5</text>"), std::string::npos);
  EXPECT_NE(svg.find(">t = 1</text>"), std::string::npos);
  EXPECT_EQ(Count(svg, "class=\"legend-entry\""), 3);
  // The last frame's nodes as dots.
  EXPECT_EQ(Count(svg, "class=\"node\""), 6);
}

TEST(PlotTest, ARigidBodysAnglesAreNoPoint) {
  // Node 9 marked "angles" (a rigid body's rotation vector): not drawn, not in the box.
  std::string results = Results();
  const std::string node7 = "{\"id\": 7, \"x\": [";
  for (std::size_t p = results.find(node7); p != std::string::npos;
       p = results.find(node7, p + 1)) {
    const std::string angles =
        "{\"id\": 9, \"x\": [0.1, -0.2, 3000], \"v\": [0, 0, 0], \"angles\": true}, ";
    results.insert(p, angles);
    p += angles.size();
  }
  std::string why;
  PlotOptions o;
  o.kinds = {PlotKind::kConfig};
  const auto figs = PlotResults(results, o, &why);
  ASSERT_TRUE(figs) << why;
  const std::string& svg = figs->front().svg;
  EXPECT_EQ(Count(svg, "class=\"node\""), 6);
  EXPECT_EQ(svg.find("data-node=\"9\""), std::string::npos);
  EXPECT_NE(svg.find("elevation (X-Y)"), std::string::npos);  // Z's extent still 10
}

TEST(PlotTest, AHeadingSweepIsDrawnAgainstTheHeading) {
  // A LIVE whose frames carry headings: the tension of the element at the body's slave (node 2,
  // "slave_of": 1) and the body's horizontal offsets against the current's heading.
  std::string frames;
  const double tension[] = {100.0, 200.0, 150.0};
  for (int k = 0; k < 3; ++k) {
    const std::string h = std::to_string(90 * k);
    frames += std::string(k ? ", " : "") + "{\"time\": 1, \"heading\": {\"current\": " + h +
              ", \"wind\": 0}, \"nodes\": [{\"id\": 1, \"x\": [" + std::to_string(0.5 * k) +
              ", 0, 0], \"v\": [0, 0, 0]}, {\"id\": 2, \"x\": [10, 0, 0], \"v\": [0, 0, 0], "
              "\"slave_of\": 1}, {\"id\": 3, \"x\": [50, 0, -20], \"v\": [0, 0, 0]}], "
              "\"elements\": [{\"id\": 1, \"n1\": 3, \"n2\": 2, \"tension\": " +
              std::to_string(tension[k]) + ", \"length\": 44, \"active\": true}]}";
  }
  const std::string results =
      "{\"title\": \"SWEEP\", \"problems\": [{\"title\": \"SWEEP\", \"gravity\": [0, 0, -1], "
      "\"analyses\": [{\"type\": \"LIVE\", \"method\": \"MNR\", \"status\": \"converged\", "
      "\"frames\": [" +
      frames + "]}]}]}";
  std::string why;
  PlotOptions o;
  o.kinds = {PlotKind::kSweep};
  const auto figs = PlotResults(results, o, &why);
  ASSERT_TRUE(figs) << why;
  ASSERT_EQ(figs->size(), 1u);
  const std::string& svg = figs->front().svg;
  EXPECT_NE(svg.find("current heading (degrees)"), std::string::npos);
  EXPECT_EQ(Count(svg, "class=\"sweep\""), 3);  // element 1, body 1 X and Y
  EXPECT_NE(svg.find("data-series=\"element 1\""), std::string::npos);
  EXPECT_NE(svg.find("data-series=\"body 1 X\""), std::string::npos);
}

TEST(PlotTest, GravityAlongPlusYPutsLargerYLower) {
  std::string why;
  PlotOptions o;
  o.kinds = {PlotKind::kConfig};
  const auto figs = PlotResults(Results("[0.0, 1.0, 0.0]"), o, &why);
  ASSERT_TRUE(figs) << why;
  const std::string& svg = figs->front().svg;
  EXPECT_NE(svg.find(">Y (gravity along +Y)</text>"), std::string::npos);
  const Points e = Polylines(svg, "class=\"config\" data-frame=\"1\"")[0];
  // Node 2 has Y = -40 < 0: above node 1 on the page (smaller pixel y).
  EXPECT_LT(e[1].second, e[0].second);
}

TEST(PlotTest, TensionAlongTheArcLengthIsAStepPerElement) {
  std::string why;
  PlotOptions o;
  o.kinds = {PlotKind::kTension};
  const auto figs = PlotResults(Results(), o, &why);
  ASSERT_TRUE(figs) << why;
  const std::string& svg = figs->front().svg;
  EXPECT_EQ(figs->front().name, "p1_a2_dyn_tension");
  EXPECT_NE(svg.find(">arc length (stretched, in element order)</text>"), std::string::npos);
  const auto first = Polylines(svg, "class=\"tension\" data-frame=\"1\"");
  ASSERT_EQ(first.size(), 1U);
  ASSERT_EQ(first[0].size(), 4U);
  // Element 1 over s = 0..50 at 100, element 4 over 50..90 at 50.
  EXPECT_EQ(first[0][0].second, first[0][1].second);
  EXPECT_EQ(first[0][2].second, first[0][3].second);
  EXPECT_EQ(first[0][1].first, first[0][2].first);
  const double px_per_length = (first[0][1].first - first[0][0].first) / 50.0;
  EXPECT_NEAR((first[0][3].first - first[0][2].first) / 40.0, px_per_length, 0.01);
  // Tension 50 is half-way between 0 and 100 on the page.
  const auto zero_y = [&]() {
    const std::regex re(
        "<text x=\"[-0-9.]+\" y=\"([-0-9.]+)\" font-size=\"12\" "
        "text-anchor=\"end\" class=\"ytick\">0</text>");
    std::smatch m;
    EXPECT_TRUE(std::regex_search(svg, m, re));
    return std::stod(m[1]) - 4;  // the label's baseline is 4 px below its tick
  }();
  EXPECT_NEAR(first[0][2].second, 0.5 * (first[0][0].second + zero_y), 0.02);
  // Frame 3: element 4 inactive: only element 1 drawn.
  const auto last = Polylines(svg, "class=\"tension\" data-frame=\"3\"");
  ASSERT_EQ(last.size(), 1U);
  EXPECT_EQ(last[0].size(), 2U);

  o.tension_abscissa = TensionAbscissa::kElementOrder;
  const auto by_element = PlotResults(Results(), o, &why);
  ASSERT_TRUE(by_element) << why;
  const std::string& s2 = by_element->front().svg;
  EXPECT_NE(s2.find(">element</text>"), std::string::npos);
  // Element positions 1 and 2 are labelled by their numbers 1 and 4.
  EXPECT_EQ(TickX(s2, "4").size(), 1U);
  EXPECT_EQ(Polylines(s2, "class=\"tension\" data-frame=\"1\"")[0].size(), 2U);
}

TEST(PlotTest, HistoriesOfChosenNodesAndElements) {
  std::string why;
  PlotOptions o;
  o.kinds = {PlotKind::kHistory};
  o.nodes = {7};
  o.components = {0, 2};
  o.elements = {1, 4};
  const auto figs = PlotResults(Results(), o, &why);
  ASSERT_TRUE(figs) << why;
  const std::string& svg = figs->front().svg;
  EXPECT_EQ(figs->front().name, "p1_a2_dyn_history");
  EXPECT_NE(svg.find("time histories</text>"), std::string::npos);
  EXPECT_NE(svg.find(">node 7 X</text>"), std::string::npos);
  EXPECT_NE(svg.find(">node 7 Z</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">node 7 Y</text>"), std::string::npos);
  EXPECT_NE(svg.find(">element 4</text>"), std::string::npos);
  EXPECT_NE(svg.find(">node coordinate</text>"), std::string::npos);
  EXPECT_NE(svg.find(">element tension</text>"), std::string::npos);
  const auto x = Polylines(svg, "class=\"history\" data-series=\"node 7 X\"");
  ASSERT_EQ(x.size(), 1U);
  ASSERT_EQ(x[0].size(), 3U);
  // Times 0, 0.5, 1 evenly spaced; X 60, 62, 64 rising evenly (up the page).
  EXPECT_NEAR(x[0][1].first - x[0][0].first, x[0][2].first - x[0][1].first, 0.02);
  EXPECT_NEAR(x[0][0].second - x[0][1].second, x[0][1].second - x[0][2].second, 0.02);
  EXPECT_GT(x[0][0].second, x[0][1].second);
  EXPECT_EQ(Polylines(svg, "class=\"history\" data-series=\"element 4\"").size(), 1U);

  // Defaults: the three coordinates of the node that moves most (7) and the most loaded
  // element (1, at 120).
  PlotOptions d;
  d.kinds = {PlotKind::kHistory};
  const auto def = PlotResults(Results(), d, &why);
  ASSERT_TRUE(def) << why;
  EXPECT_NE(def->front().svg.find(">node 7 Y</text>"), std::string::npos);
  EXPECT_NE(def->front().svg.find(">element 1</text>"), std::string::npos);
  EXPECT_EQ(def->front().svg.find(">element 4</text>"), std::string::npos);
}

TEST(PlotTest, AllKindsAndFrameSelection) {
  std::string why;
  PlotOptions o;
  const auto figs = PlotResults(Results(), o, &why);
  ASSERT_TRUE(figs) << why;
  ASSERT_EQ(figs->size(), 3U);
  EXPECT_EQ((*figs)[2].name, "p1_a2_dyn_history");
  o.kinds = {PlotKind::kConfig};
  o.max_frames = 2;  // the first and the last
  const auto two = PlotResults(Results(), o, &why);
  ASSERT_TRUE(two) << why;
  EXPECT_EQ(Polylines(two->front().svg, "class=\"config\" data-frame=\"2\"").size(), 0U);
  EXPECT_EQ(Polylines(two->front().svg, "class=\"config\" data-frame=\"3\"").size(), 2U);
}

TEST(PlotTest, Errors) {
  std::string why;
  PlotOptions o;
  o.nodes = {99};
  EXPECT_FALSE(PlotResults(Results(), o, &why));
  EXPECT_EQ(why, "node 99 is not in the results of problem 1");
  o = PlotOptions{};
  o.elements = {2};
  EXPECT_FALSE(PlotResults(Results(), o, &why));
  EXPECT_EQ(why, "element 2 is not in the results of problem 1");
  o = PlotOptions{};
  o.problem = 2;
  EXPECT_FALSE(PlotResults(Results(), o, &why));
  EXPECT_EQ(why, "problem 2 is not in results.json (it has 1)");
  o = PlotOptions{};
  o.analysis = 3;
  EXPECT_FALSE(PlotResults(Results(), o, &why));
  EXPECT_EQ(why, "analysis 3 of problem 1 is not in results.json (it has 2)");
  o = PlotOptions{};
  o.analysis = 1;  // the MODE without frames
  EXPECT_FALSE(PlotResults(Results(), o, &why));
  EXPECT_EQ(why, "no analysis with frames to plot");
  o = PlotOptions{};
  o.components = {3};
  EXPECT_FALSE(PlotResults(Results(), o, &why));
  EXPECT_EQ(why, "component 3 is not 0 (X), 1 (Y) or 2 (Z)");
  EXPECT_FALSE(PlotResults("{\"title\": ", PlotOptions{}, &why));
  EXPECT_EQ(why.rfind("results.json is not valid JSON: ", 0), 0U);
  EXPECT_FALSE(PlotResults("{\"title\": \"x\"}", PlotOptions{}, &why));
  EXPECT_EQ(why.rfind("results.json is not as seadyn run writes it: ", 0), 0U);
}

}  // namespace
}  // namespace seadyn::run
