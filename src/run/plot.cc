#include "seadyn/run/plot.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <utility>

#include "plot_svg.h"

namespace seadyn::run {

namespace {

using plot_internal::DrawAxes;
using plot_internal::DrawLegend;
using plot_internal::Escape;
using plot_internal::kBottom;
using plot_internal::kGap;
using plot_internal::kLeft;
using plot_internal::kRight;
using plot_internal::kTitleH;
using plot_internal::LegendEntry;
using plot_internal::Panel;
using plot_internal::RampColor;
using plot_internal::SeriesColor;
using plot_internal::Svg;

using Json = nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kAxisName[] = {"X", "Y", "Z"};

// ---- the results, as far as the figures need them --------------------------------------------

struct PNode {
  int id = 0;
  std::array<double, 3> x{};
  int body = 0;  ///< a slave: its body's position node (results.json "slave_of"); else 0
};

struct PElement {
  int id = 0, n1 = 0, n2 = 0;
  double tension = kNaN, length = kNaN;
  bool active = true;
};

struct PFrame {
  double time = kNaN;
  double current = kNaN, wind = kNaN;  ///< a heading sweep's headings (degrees)
  std::vector<PNode> nodes;
  std::vector<PElement> elements;
  std::map<int, std::size_t> node_at;  ///< node id → index into nodes
};

struct PAnalysis {
  int number = 0;  ///< 1-based, as listed
  std::string type, method, status;
  std::vector<PFrame> frames;
  bool time_domain() const { return type == "DYN" || type == "TSSS"; }
};

struct PProblem {
  int number = 0;
  std::string title;
  int gravity_axis = -1;  ///< 0-2, −1 without gravity
  int gravity_sign = 0;   ///< +1: gravity acts along +axis
  std::vector<PAnalysis> analyses;
};

double Num(const Json& j) { return j.is_number() ? j.get<double>() : kNaN; }

/// Reads what the figures need; throws nlohmann exceptions on a file of another shape.
std::vector<PProblem> ReadProblems(const Json& root) {
  std::vector<PProblem> problems;
  const Json& ps = root.at("problems");
  for (std::size_t pi = 0; pi < ps.size(); ++pi) {
    const Json& p = ps[pi];
    PProblem pp;
    pp.number = static_cast<int>(pi) + 1;
    pp.title = p.value("title", std::string());
    if (p.contains("gravity") && p["gravity"].is_array() && p["gravity"].size() == 3) {
      for (int k = 0; k < 3; ++k) {
        const double g = Num(p["gravity"][static_cast<std::size_t>(k)]);
        if (g > 0.5 || g < -0.5) {
          pp.gravity_axis = k;
          pp.gravity_sign = g > 0 ? 1 : -1;
        }
      }
    }
    const Json& as = p.at("analyses");
    for (std::size_t ai = 0; ai < as.size(); ++ai) {
      const Json& a = as[ai];
      PAnalysis pa;
      pa.number = static_cast<int>(ai) + 1;
      pa.type = a.value("type", std::string());
      pa.method = a.value("method", std::string());
      pa.status = a.value("status", std::string());
      if (a.contains("frames")) {
        for (const Json& f : a["frames"]) {
          PFrame pf;
          pf.time = Num(f.at("time"));
          if (f.contains("heading")) {
            pf.current = Num(f["heading"].at("current"));
            pf.wind = Num(f["heading"].at("wind"));
          }
          for (const Json& n : f.at("nodes")) {
            if (n.value("angles", false)) continue;  // a rigid body's angles: not a point
            PNode pn;
            pn.id = n.at("id").get<int>();
            for (std::size_t k = 0; k < 3; ++k) pn.x[k] = Num(n.at("x").at(k));
            pn.body = n.value("slave_of", 0);
            pf.node_at[pn.id] = pf.nodes.size();
            pf.nodes.push_back(pn);
          }
          for (const Json& e : f.at("elements")) {
            PElement pe;
            pe.id = e.at("id").get<int>();
            pe.n1 = e.at("n1").get<int>();
            pe.n2 = e.at("n2").get<int>();
            pe.tension = Num(e.at("tension"));
            pe.length = Num(e.at("length"));
            pe.active = e.value("active", true);
            pf.elements.push_back(pe);
          }
          pa.frames.push_back(std::move(pf));
        }
      }
      pp.analyses.push_back(std::move(pa));
    }
    problems.push_back(std::move(pp));
  }
  return problems;
}

/// The frames drawn: all when there are at most `max`, else `max` evenly spread ones with the
/// first and the last.
std::vector<std::size_t> PickFrames(std::size_t n, int max) {
  std::vector<std::size_t> out;
  const auto m = static_cast<std::size_t>(max);
  if (n <= m) {
    for (std::size_t i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  for (std::size_t k = 0; k < m; ++k) {
    const auto i = static_cast<std::size_t>(
        std::lround(static_cast<double>(k) * static_cast<double>(n - 1) / (m - 1)));
    if (out.empty() || out.back() != i) out.push_back(i);
  }
  return out;
}

std::string Short(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v == 0.0 ? 0.0 : v);
  return buf;
}

/// A legend entry under the heading "time" or "load factor": "t = 12.5" or "0.5".
std::string TimeLabel(const PAnalysis& a, double t) {
  return (a.time_domain() ? "t = " : "") + Short(t);
}

/// The node that moves most over the analysis (largest distance from its first-frame
/// position in any frame; the last node when none moves).
int MostMovingNode(const PAnalysis& a) {
  const PFrame& first = a.frames.front();
  int best = a.frames.back().nodes.empty() ? 0 : a.frames.back().nodes.back().id;
  double most = 0.0;
  for (const PFrame& f : a.frames) {
    for (const PNode& n : f.nodes) {
      auto it = first.node_at.find(n.id);
      if (it == first.node_at.end()) continue;
      double d2 = 0.0;
      for (std::size_t k = 0; k < 3; ++k) {
        const double d = n.x[k] - first.nodes[it->second].x[k];
        d2 += d * d;
      }
      if (std::isfinite(d2) && d2 > most) {
        most = d2;
        best = n.id;
      }
    }
  }
  return best;
}

/// The element with the largest tension in any frame (the first element when none is finite).
int MostLoadedElement(const PAnalysis& a) {
  int best = a.frames.back().elements.empty() ? 0 : a.frames.back().elements.front().id;
  double most = -std::numeric_limits<double>::infinity();
  for (const PFrame& f : a.frames) {
    for (const PElement& e : f.elements) {
      if (std::isfinite(e.tension) && e.tension > most) {
        most = e.tension;
        best = e.id;
      }
    }
  }
  return best;
}

/// A range [lo, hi] of the finite values with a margin; a degenerate one widened.
void Range(const std::vector<double>& values, double* lo, double* hi) {
  double a = std::numeric_limits<double>::infinity(), b = -a;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    a = std::min(a, v);
    b = std::max(b, v);
  }
  if (!(a <= b)) {
    a = 0;
    b = 1;
  }
  double span = b - a;
  if (span <= 1e-12 * std::max(std::abs(a), std::abs(b))) {
    span = std::max(std::abs(a) * 0.1, 1.0);
    a -= span / 2;
    b += span / 2;
    span = b - a;
  }
  *lo = a - 0.04 * span;
  *hi = b + 0.04 * span;
}

std::string Heading(const PProblem& p, const PAnalysis& a, const std::string& kind) {
  std::string s = "problem " + std::to_string(p.number) + ", analysis " + std::to_string(a.number) +
                  ": " + a.type;
  if (!a.method.empty()) s += " " + a.method;
  if (!a.status.empty()) s += " (" + a.status + ")";
  return s + " \u2014 " + kind;
}

void DrawTitle(Svg* svg, double width, const PProblem& p, const std::string& heading) {
  svg->Text(width / 2, 26, p.title.empty() ? std::string("(untitled)") : p.title, 17, "middle",
            " font-weight=\"bold\" class=\"title\"");
  svg->Text(width / 2, 47, heading, 13, "middle", " class=\"subtitle\"");
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string FigureName(const PProblem& p, const PAnalysis& a, const char* kind) {
  return "p" + std::to_string(p.number) + "_a" + std::to_string(a.number) + "_" + Lower(a.type) +
         "_" + kind;
}

// ---- configuration ----------------------------------------------------------------------------

/// The element chains of a frame as node-id polylines: consecutive active elements sharing a
/// node (n2 of one is n1 of the next) make one polyline.
std::vector<std::vector<int>> Chains(const PFrame& f) {
  std::vector<std::vector<int>> chains;
  for (const PElement& e : f.elements) {
    if (!e.active) continue;
    if (!chains.empty() && chains.back().back() == e.n1) {
      chains.back().push_back(e.n2);
    } else {
      chains.push_back({e.n1, e.n2});
    }
  }
  return chains;
}

/// The bounding box of the drawn nodes: per axis its low and high values and its extent
/// (0 for an axis without finite values).
struct Box {
  std::array<double, 3> lo, hi, ext;
  double E(int k) const { return ext[static_cast<std::size_t>(k)]; }
  double C(int k) const {
    return 0.5 * (lo[static_cast<std::size_t>(k)] + hi[static_cast<std::size_t>(k)]);
  }
};

Box NodeBox(const PAnalysis& a, const std::vector<std::size_t>& picked) {
  Box b;
  b.lo.fill(std::numeric_limits<double>::infinity());
  b.hi.fill(-std::numeric_limits<double>::infinity());
  for (std::size_t fi : picked) {
    for (const PNode& n : a.frames[fi].nodes) {
      for (std::size_t k = 0; k < 3; ++k) {
        if (!std::isfinite(n.x[k])) continue;
        b.lo[k] = std::min(b.lo[k], n.x[k]);
        b.hi[k] = std::max(b.hi[k], n.x[k]);
      }
    }
  }
  for (std::size_t k = 0; k < 3; ++k) {
    if (!(b.lo[k] <= b.hi[k])) b.lo[k] = b.hi[k] = 0;
    b.ext[k] = b.hi[k] - b.lo[k];
  }
  return b;
}

/// The axes of the configuration panels: (h, v) upper, (h, w) lower.
struct ConfigAxes {
  int h = 0, v = 1, w = 2;
};

ConfigAxes ChooseConfigAxes(const PProblem& p, const Box& box) {
  ConfigAxes ax;
  if (p.gravity_axis >= 0) {
    ax.v = p.gravity_axis;
    const int a1 = (ax.v + 1) % 3, a2 = (ax.v + 2) % 3;
    const int first = std::min(a1, a2), second = std::max(a1, a2);
    ax.h = box.E(second) > box.E(first) ? second : first;
    ax.w = ax.h == first ? second : first;
  } else {
    std::array<int, 3> order = {0, 1, 2};
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return box.E(x) > box.E(y); });
    ax.h = order[0];
    ax.v = order[1];
    ax.w = order[2];
  }
  return ax;
}

/// The elevation (`up`) and plan panels, at the same scale in both panels and both
/// directions. Returns the figure's height.
double LayoutConfigPanels(const PProblem& p, const Box& box, const ConfigAxes& ax, double width,
                          Panel* up, Panel* plan) {
  const int h = ax.h, v = ax.v, w = ax.w;
  const double pw = width - kLeft - kRight;
  constexpr double kMaxPanelH = 440, kMinPanelH = 150;
  double span = std::max({box.E(h), box.E(v), box.E(w)});
  if (span <= 0) span = 1;
  // The scale (pixels per unit), the same in both panels and both directions.
  double s = pw / (1.08 * std::max(box.E(h), 1e-9 * span));
  if (box.E(v) > 0) s = std::min(s, kMaxPanelH / (1.08 * box.E(v)));
  if (box.E(w) > 0) s = std::min(s, kMaxPanelH / (1.08 * box.E(w)));
  if (!(s > 0) || !std::isfinite(s)) s = pw / (1.08 * span);
  const double ph1 = std::clamp(1.08 * box.E(v) * s, kMinPanelH, kMaxPanelH);
  const double ph2 = std::clamp(1.08 * box.E(w) * s, kMinPanelH, kMaxPanelH);

  up->px = plan->px = kLeft;
  up->pw = plan->pw = pw;
  up->py = kTitleH;
  up->ph = ph1;
  plan->py = kTitleH + ph1 + kGap;
  plan->ph = ph2;
  up->x0 = plan->x0 = box.C(h) - pw / s / 2;
  up->x1 = plan->x1 = box.C(h) + pw / s / 2;
  up->y0 = box.C(v) - ph1 / s / 2;
  up->y1 = box.C(v) + ph1 / s / 2;
  plan->y0 = box.C(w) - ph2 / s / 2;
  plan->y1 = box.C(w) + ph2 / s / 2;
  // Up the page against gravity: with gravity along +v the values increase downwards.
  up->y_down = p.gravity_axis >= 0 && p.gravity_sign > 0;
  return kTitleH + ph1 + kGap + ph2 + kBottom;
}

/// The axes of both panels and their captions.
void DrawConfigAxes(Svg* svg, const PProblem& p, const ConfigAxes& ax, const Panel& up,
                    const Panel& plan) {
  const int h = ax.h, v = ax.v, w = ax.w;
  std::string vlabel = kAxisName[v];
  if (p.gravity_axis >= 0) {
    vlabel += p.gravity_sign > 0 ? " (gravity along +" + std::string(kAxisName[v]) + ")"
                                 : std::string(" (up)");
  }
  const std::string hname = kAxisName[h], wname = kAxisName[w];
  DrawAxes(svg, up, hname, vlabel);
  DrawAxes(svg, plan, hname, wname);
  svg->Text(up.px + 8, up.py + 18,
            p.gravity_axis >= 0 ? "elevation (" + hname + "-" + kAxisName[v] + ")"
                                : hname + "-" + kAxisName[v] + " plane",
            13, "start", " font-style=\"italic\"");
  svg->Text(
      plan.px + 8, plan.py + 18,
      p.gravity_axis >= 0 ? "plan (" + hname + "-" + wname + ")" : hname + "-" + wname + " plane",
      13, "start", " font-style=\"italic\"");
}

/// The element chains of frame `f` in `panel` (horizontal axis `h`, vertical axis `yc`), broken
/// where a node is missing or not finite.
void DrawChains(Svg* svg, const PFrame& f, const Panel& panel, int h, int yc,
                const std::string& color, const std::string& attr) {
  for (const std::vector<int>& chain : Chains(f)) {
    std::vector<std::pair<double, double>> pts;
    auto flush = [&]() {
      if (pts.size() > 1) svg->Polyline(pts, color, 1.8, attr);
      pts.clear();
    };
    for (int id : chain) {
      auto it = f.node_at.find(id);
      if (it == f.node_at.end()) {
        flush();
        continue;
      }
      const PNode& n = f.nodes[it->second];
      const double x = n.x[static_cast<std::size_t>(h)];
      const double y = n.x[static_cast<std::size_t>(yc)];
      if (!std::isfinite(x) || !std::isfinite(y)) {
        flush();
        continue;
      }
      pts.emplace_back(panel.X(x), panel.Y(y));
    }
    flush();
  }
}

Figure ConfigFigure(const PProblem& p, const PAnalysis& a, const PlotOptions& o) {
  const std::vector<std::size_t> picked = PickFrames(a.frames.size(), o.max_frames);
  const Box box = NodeBox(a, picked);
  const ConfigAxes ax = ChooseConfigAxes(p, box);
  const double width = o.width;
  Panel up, plan;
  const double height = LayoutConfigPanels(p, box, ax, width, &up, &plan);

  Figure fig;
  fig.name = FigureName(p, a, "config");
  fig.title = p.title + ": " + Heading(p, a, "configuration");
  Svg svg(width, height);
  DrawTitle(&svg, width, p, Heading(p, a, "configuration"));
  DrawConfigAxes(&svg, p, ax, up, plan);

  std::vector<LegendEntry> legend;
  for (std::size_t k = 0; k < picked.size(); ++k) {
    const PFrame& f = a.frames[picked[k]];
    const std::string color =
        RampColor(picked.size() > 1 ? static_cast<double>(k) / (picked.size() - 1) : 1.0);
    legend.push_back({TimeLabel(a, f.time), color});
    const std::string attr =
        "class=\"config\" data-frame=\"" + std::to_string(picked[k] + 1) + "\"";
    DrawChains(&svg, f, up, ax.h, ax.v, color, attr);
    DrawChains(&svg, f, plan, ax.h, ax.w, color, attr);
  }
  // The nodes of the last frame drawn, as dots (where the lumped masses are).
  const PFrame& last = a.frames[picked.back()];
  for (const Panel* panel : {&up, &plan}) {
    const int yc = panel == &up ? ax.v : ax.w;
    for (const PNode& n : last.nodes) {
      const double x = n.x[static_cast<std::size_t>(ax.h)];
      const double y = n.x[static_cast<std::size_t>(yc)];
      if (std::isfinite(x) && std::isfinite(y)) {
        svg.Circle(panel->X(x), panel->Y(y), 2.6, legend.back().color,
                   "class=\"node\" data-node=\"" + std::to_string(n.id) + "\"");
      }
    }
  }
  const double legend_end = DrawLegend(&svg, up, a.time_domain() ? "time" : "load factor", legend);
  // The note goes beside the plan, below the legend when the legend reaches that far.
  const double note_y = std::max(plan.py, legend_end + 8.0);
  svg.Text(plan.px + plan.pw + 16, note_y + 14, "same scale on", 12, "start");
  svg.Text(plan.px + plan.pw + 16, note_y + 30, "both axes", 12, "start");
  fig.svg = svg.Finish(fig.title);
  return fig;
}

// ---- tension ------------------------------------------------------------------------------------

Figure TensionFigure(const PProblem& p, const PAnalysis& a, const PlotOptions& o) {
  const std::vector<std::size_t> picked = PickFrames(a.frames.size(), o.max_frames);
  const bool arc = o.tension_abscissa == TensionAbscissa::kArcLength;
  // Series: per frame, (x, tension) polylines, broken at inactive elements.
  struct Series {
    std::vector<std::vector<std::pair<double, double>>> parts;
  };
  std::vector<Series> series(picked.size());
  std::vector<double> xs, ys;
  std::vector<std::string> element_labels;
  for (std::size_t k = 0; k < picked.size(); ++k) {
    const PFrame& f = a.frames[picked[k]];
    double s = 0;
    std::vector<std::pair<double, double>> cur;
    for (std::size_t e = 0; e < f.elements.size(); ++e) {
      const PElement& el = f.elements[e];
      if (k == 0) element_labels.push_back(std::to_string(el.id));
      const double len = std::isfinite(el.length) ? el.length : 0.0;
      const bool ok = el.active && std::isfinite(el.tension);
      if (ok) {
        if (arc) {
          cur.emplace_back(s, el.tension);
          cur.emplace_back(s + len, el.tension);
          xs.push_back(s);
          xs.push_back(s + len);
        } else {
          cur.emplace_back(static_cast<double>(e + 1), el.tension);
          xs.push_back(static_cast<double>(e + 1));
        }
        ys.push_back(el.tension);
      } else if (!cur.empty()) {
        series[k].parts.push_back(std::move(cur));
        cur.clear();
      }
      s += len;
    }
    if (!cur.empty()) series[k].parts.push_back(std::move(cur));
  }
  if (!arc && xs.empty()) xs = {1.0};
  const double width = o.width;
  Panel panel;
  panel.px = kLeft;
  panel.pw = width - kLeft - kRight;
  panel.py = kTitleH;
  panel.ph = 420;
  Range(xs, &panel.x0, &panel.x1);
  if (arc && !xs.empty()) {
    // The arc length starts at 0: no margin on the left of it.
    panel.x0 = std::min(0.0, *std::min_element(xs.begin(), xs.end()));
    panel.x1 = std::max(panel.x0 + 1e-9, *std::max_element(xs.begin(), xs.end()));
  }
  ys.push_back(0.0);  // tension from zero: slack shows as zero
  Range(ys, &panel.y0, &panel.y1);
  const double height = kTitleH + panel.ph + kBottom + 8;

  Figure fig;
  fig.name = FigureName(p, a, "tension");
  fig.title = p.title + ": " + Heading(p, a, "tension along the cable");
  Svg svg(width, height);
  DrawTitle(&svg, width, p, Heading(p, a, "tension along the cable"));
  DrawAxes(&svg, panel, arc ? "arc length (stretched, in element order)" : "element", "tension",
           arc ? nullptr : &element_labels);
  std::vector<LegendEntry> legend;
  for (std::size_t k = 0; k < picked.size(); ++k) {
    const std::string color =
        RampColor(picked.size() > 1 ? static_cast<double>(k) / (picked.size() - 1) : 1.0);
    legend.push_back({TimeLabel(a, a.frames[picked[k]].time), color});
    const std::string attr =
        "class=\"tension\" data-frame=\"" + std::to_string(picked[k] + 1) + "\"";
    for (const auto& part : series[k].parts) {
      std::vector<std::pair<double, double>> pts;
      for (const auto& [x, y] : part) pts.emplace_back(panel.X(x), panel.Y(y));
      svg.Polyline(pts, color, 1.8, attr);
      if (!arc) {
        for (const auto& [x, y] : pts) svg.Circle(x, y, 2.5, color, "class=\"point\"");
      }
    }
  }
  DrawLegend(&svg, panel, a.time_domain() ? "time" : "load factor", legend);
  fig.svg = svg.Finish(fig.title);
  return fig;
}

// ---- series against x (history, sweep) ----------------------------------------------------------

struct Series {
  std::string label;
  std::vector<double> y;
};

/// Stacked panels, each a set of series against `x` (a polyline each, broken where a value is
/// not finite; `css` its class), with axes and a legend.
std::string DrawPanels(
    const PProblem& p, const std::string& heading, double width, const std::vector<double>& x,
    const std::string& xlabel,
    const std::vector<std::pair<const std::vector<Series>*, std::string>>& panels,
    const std::string& title, const char* css) {
  constexpr double kPanelH = 300;
  const double height = kTitleH + panels.size() * kPanelH + (panels.size() - 1) * kGap + kBottom;
  Svg svg(width, height);
  DrawTitle(&svg, width, p, heading);
  std::size_t color = 0;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    Panel panel;
    panel.px = kLeft;
    panel.pw = width - kLeft - kRight;
    panel.py = kTitleH + static_cast<double>(k) * (kPanelH + kGap);
    panel.ph = kPanelH;
    Range(x, &panel.x0, &panel.x1);
    std::vector<double> all;
    for (const Series& s : *panels[k].first) all.insert(all.end(), s.y.begin(), s.y.end());
    Range(all, &panel.y0, &panel.y1);
    DrawAxes(&svg, panel, xlabel, panels[k].second);
    std::vector<LegendEntry> legend;
    for (const Series& s : *panels[k].first) {
      const std::string c = SeriesColor(color++);
      legend.push_back({s.label, c});
      std::vector<std::pair<double, double>> pts;
      const std::string attr =
          std::string("class=\"") + css + "\" data-series=\"" + Escape(s.label) + "\"";
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(s.y[i])) {
          svg.Polyline(pts, c, 1.8, attr);
          pts.clear();
          continue;
        }
        pts.emplace_back(panel.X(x[i]), panel.Y(s.y[i]));
      }
      if (pts.size() == 1) svg.Circle(pts[0].first, pts[0].second, 2.5, c, "class=\"point\"");
      svg.Polyline(pts, c, 1.8, attr);
    }
    DrawLegend(&svg, panel, "", legend);
  }
  return svg.Finish(title);
}

// ---- history ------------------------------------------------------------------------------------

Figure HistoryFigure(const PProblem& p, const PAnalysis& a, const std::vector<int>& nodes,
                     const std::vector<int>& elements, const std::vector<int>& components,
                     const PlotOptions& o) {
  std::vector<double> t;
  for (const PFrame& f : a.frames) t.push_back(f.time);
  std::vector<Series> coords, tensions;
  for (int id : nodes) {
    for (int c : components) {
      Series s;
      s.label = "node " + std::to_string(id) + " " + kAxisName[c];
      for (const PFrame& f : a.frames) {
        auto it = f.node_at.find(id);
        s.y.push_back(it == f.node_at.end() ? kNaN
                                            : f.nodes[it->second].x[static_cast<std::size_t>(c)]);
      }
      coords.push_back(std::move(s));
    }
  }
  for (int id : elements) {
    Series s;
    s.label = "element " + std::to_string(id);
    for (const PFrame& f : a.frames) {
      double v = kNaN;
      for (const PElement& e : f.elements) {
        if (e.id == id) v = e.tension;
      }
      s.y.push_back(v);
    }
    tensions.push_back(std::move(s));
  }
  std::vector<std::pair<const std::vector<Series>*, std::string>> panels;
  if (!coords.empty()) panels.push_back({&coords, "node coordinate"});
  if (!tensions.empty()) panels.push_back({&tensions, "element tension"});
  Figure fig;
  fig.name = FigureName(p, a, "history");
  fig.title = p.title + ": " + Heading(p, a, "time histories");
  fig.svg = DrawPanels(
      p, Heading(p, a, a.time_domain() ? "time histories" : "histories over the load factor"),
      o.width, t, a.time_domain() ? "time" : "load factor", panels, fig.title, "history");
  return fig;
}

// ---- heading sweep ------------------------------------------------------------------------------

/// A LIVE with a heading sweep: the tension of every element at a body (the lines at their
/// fairleads) and each body's horizontal offset from the first frame, against the heading (the
/// current's when it turns, else the wind's), over the frames at load factor 1.
std::optional<Figure> SweepFigure(const PProblem& p, const PAnalysis& a, const PlotOptions& o) {
  std::vector<const PFrame*> frames;
  for (const PFrame& f : a.frames) {
    if (std::isfinite(f.current) && f.time == 1.0) frames.push_back(&f);
  }
  if (frames.size() < 2 || p.gravity_axis < 0) return std::nullopt;
  const bool current_turns = frames.front()->current != frames.back()->current;
  std::vector<double> h;
  for (const PFrame* f : frames) h.push_back(current_turns ? f->current : f->wind);
  const PFrame& first = a.frames.front();
  std::vector<int> bodies, lines;
  for (const PNode& n : first.nodes) {
    if (n.body != 0 && std::find(bodies.begin(), bodies.end(), n.body) == bodies.end()) {
      bodies.push_back(n.body);
    }
  }
  for (const PElement& e : first.elements) {
    const auto at_body = [&](int id) {
      auto it = first.node_at.find(id);
      return it != first.node_at.end() && first.nodes[it->second].body != 0;
    };
    if (at_body(e.n1) || at_body(e.n2)) lines.push_back(e.id);
  }
  if (bodies.empty()) return std::nullopt;
  std::vector<Series> tensions, offsets;
  for (int id : lines) {
    Series s{"element " + std::to_string(id), {}};
    for (const PFrame* f : frames) {
      double v = kNaN;
      for (const PElement& e : f->elements) {
        if (e.id == id) v = e.tension;
      }
      s.y.push_back(v);
    }
    tensions.push_back(std::move(s));
  }
  const int h0 = p.gravity_axis == 0 ? 1 : 0;
  const int h1 = 3 - p.gravity_axis - h0;
  for (int body : bodies) {
    for (int c : {h0, h1}) {
      Series s{"body " + std::to_string(body) + " " + kAxisName[c], {}};
      const auto at = [&](const PFrame& f) {
        auto it = f.node_at.find(body);
        return it == f.node_at.end() ? kNaN : f.nodes[it->second].x[static_cast<std::size_t>(c)];
      };
      for (const PFrame* f : frames) s.y.push_back(at(*f) - at(first));
      offsets.push_back(std::move(s));
    }
  }
  std::vector<std::pair<const std::vector<Series>*, std::string>> panels;
  if (!tensions.empty()) panels.push_back({&tensions, "line tension at the body"});
  panels.push_back({&offsets, "body offset from the start"});
  Figure fig;
  fig.name = FigureName(p, a, "sweep");
  fig.title = p.title + ": " + Heading(p, a, "heading sweep");
  fig.svg = DrawPanels(p, Heading(p, a, "heading sweep"), o.width, h,
                       current_turns ? "current heading (degrees)" : "wind heading (degrees)",
                       panels, fig.title, "sweep");
  return fig;
}

bool HasNode(const PAnalysis& a, int id) {
  for (const PFrame& f : a.frames) {
    if (f.node_at.count(id)) return true;
  }
  return false;
}

bool HasElement(const PAnalysis& a, int id) {
  for (const PFrame& f : a.frames) {
    for (const PElement& e : f.elements) {
      if (e.id == id) return true;
    }
  }
  return false;
}

}  // namespace

bool PlotOptions::IsValid(std::string* why) const {
  for (int c : components) {
    if (c < 0 || c > 2) {
      *why = "component " + std::to_string(c) + " is not 0 (X), 1 (Y) or 2 (Z)";
      return false;
    }
  }
  for (int n : nodes) {
    if (n < 1) {
      *why = "node number " + std::to_string(n) + " is not positive";
      return false;
    }
  }
  for (int e : elements) {
    if (e < 1) {
      *why = "element number " + std::to_string(e) + " is not positive";
      return false;
    }
  }
  if (max_frames < 2) {
    *why = "max_frames " + std::to_string(max_frames) + " is below 2";
    return false;
  }
  if (width < 400) {
    *why = "width " + std::to_string(width) + " is below 400 pixels";
    return false;
  }
  if (problem < 0 || analysis < 0) {
    *why = "problem and analysis numbers are 1-based (0: all)";
    return false;
  }
  return true;
}

std::optional<std::vector<Figure>> PlotResults(const std::string& results_json,
                                               const PlotOptions& options, std::string* why) {
  if (!options.IsValid(why)) return std::nullopt;
  std::vector<PProblem> problems;
  try {
    const Json root = Json::parse(results_json);
    problems = ReadProblems(root);
  } catch (const Json::parse_error& e) {
    *why = std::string("results.json is not valid JSON: ") + e.what();
    return std::nullopt;
  } catch (const Json::exception& e) {
    *why = std::string("results.json is not as seadyn run writes it: ") + e.what();
    return std::nullopt;
  }
  if (problems.empty()) {
    *why = "results.json has no problems";
    return std::nullopt;
  }
  if (options.problem > static_cast<int>(problems.size())) {
    *why = "problem " + std::to_string(options.problem) + " is not in results.json (it has " +
           std::to_string(problems.size()) + ")";
    return std::nullopt;
  }
  std::vector<PlotKind> kinds = options.kinds;
  if (kinds.empty()) {
    kinds = {PlotKind::kConfig, PlotKind::kTension, PlotKind::kHistory, PlotKind::kSweep};
  }
  std::vector<int> nodes = options.nodes, elements = options.elements,
                   components = options.components;
  if (components.empty()) components = {0, 1, 2};
  const bool default_series = nodes.empty() && elements.empty();

  std::vector<Figure> figures;
  for (const PProblem& p : problems) {
    if (options.problem != 0 && p.number != options.problem) continue;
    if (options.analysis > static_cast<int>(p.analyses.size())) {
      *why = "analysis " + std::to_string(options.analysis) + " of problem " +
             std::to_string(p.number) + " is not in results.json (it has " +
             std::to_string(p.analyses.size()) + ")";
      return std::nullopt;
    }
    for (const PAnalysis& a : p.analyses) {
      if (options.analysis != 0 && a.number != options.analysis) continue;
      if (a.frames.empty()) continue;
      std::vector<int> hn = nodes, he = elements;
      if (default_series) {
        // The node that moves most (a towed body, a released buoy) and the most loaded
        // element.
        if (!a.frames.back().nodes.empty()) hn = {MostMovingNode(a)};
        if (!a.frames.back().elements.empty()) he = {MostLoadedElement(a)};
      }
      for (int id : hn) {
        if (!HasNode(a, id)) {
          *why = "node " + std::to_string(id) + " is not in the results of problem " +
                 std::to_string(p.number);
          return std::nullopt;
        }
      }
      for (int id : he) {
        if (!HasElement(a, id)) {
          *why = "element " + std::to_string(id) + " is not in the results of problem " +
                 std::to_string(p.number);
          return std::nullopt;
        }
      }
      for (PlotKind k : kinds) {
        switch (k) {
          case PlotKind::kConfig:
            figures.push_back(ConfigFigure(p, a, options));
            break;
          case PlotKind::kTension:
            figures.push_back(TensionFigure(p, a, options));
            break;
          case PlotKind::kHistory:
            if (a.frames.size() >= 2 && (!hn.empty() || !he.empty())) {
              figures.push_back(HistoryFigure(p, a, hn, he, components, options));
            }
            break;
          case PlotKind::kSweep:
            if (std::optional<Figure> f = SweepFigure(p, a, options)) {
              figures.push_back(std::move(*f));
            }
            break;
        }
      }
    }
  }
  if (figures.empty()) {
    *why = "no analysis with frames to plot";
    return std::nullopt;
  }
  return figures;
}

}  // namespace seadyn::run
