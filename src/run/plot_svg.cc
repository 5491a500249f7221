#include "plot_svg.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "seadyn/run/plot.h"

namespace seadyn::run {

namespace plot_internal {

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        // Control characters are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t') out += c;
    }
  }
  return out;
}

/// A pixel coordinate: two decimals are far below what a screen shows.
std::string Px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

/// Frame, grid, ticks, tick labels and axis labels of `p`. `x_labels`, when set, names the
/// tick at integer position k (element order).
void DrawAxes(Svg* svg, const Panel& p, const std::string& xlabel, const std::string& ylabel,
              const std::vector<std::string>* x_labels) {
  std::vector<double> xt = NiceTicks(p.x0, p.x1, std::max(3, static_cast<int>(p.pw / 90)));
  if (x_labels != nullptr) {
    // Element order: ticks at whole positions only, a step of at least 1.
    const double step = xt.size() > 1 ? std::max(1.0, std::round(xt[1] - xt[0])) : 1.0;
    xt.clear();
    for (double t = std::ceil(p.x0); t <= p.x1 + 1e-9; t += step) xt.push_back(t);
  }
  const std::vector<double> yt = NiceTicks(p.y0, p.y1, std::max(3, static_cast<int>(p.ph / 60)));
  const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
  const double ys = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  svg->Raw("<g class=\"axes\">\n");
  for (double t : xt) {
    const double x = p.X(t);
    svg->Line(x, p.py, x, p.py + p.ph, "#e4e4e4", 1);
    svg->Line(x, p.py + p.ph, x, p.py + p.ph + 5, "#000", 1);
    std::string label = TickLabel(t, xs);
    if (x_labels != nullptr) {
      const long k = std::lround(t);
      label = (k >= 1 && static_cast<std::size_t>(k) <= x_labels->size())
                  ? (*x_labels)[static_cast<std::size_t>(k - 1)]
                  : std::string();
    }
    svg->Text(x, p.py + p.ph + 19, label, 12, "middle", " class=\"xtick\"");
  }
  for (double t : yt) {
    const double y = p.Y(t);
    svg->Line(p.px, y, p.px + p.pw, y, "#e4e4e4", 1);
    svg->Line(p.px - 5, y, p.px, y, "#000", 1);
    svg->Text(p.px - 8, y + 4, TickLabel(t, ys), 12, "end", " class=\"ytick\"");
  }
  svg->Rect(p.px, p.py, p.pw, p.ph, "#000", "none");
  svg->Text(p.px + p.pw / 2, p.py + p.ph + 40, xlabel, 14, "middle", " class=\"xlabel\"");
  const double ly = p.py + p.ph / 2;
  svg->Text(p.px - 64, ly, ylabel, 14, "middle",
            " class=\"ylabel\" transform=\"rotate(-90 " + Px(p.px - 64) + " " + Px(ly) + ")\"");
  svg->Raw("</g>\n");
}

/// Draws the legend right of panel `p`; returns the y coordinate below its last entry.
double DrawLegend(Svg* svg, const Panel& p, const std::string& heading,
                  const std::vector<LegendEntry>& entries) {
  const double x = p.px + p.pw + 16;
  double y = p.py + 4;
  svg->Raw("<g class=\"legend\">\n");
  if (!heading.empty()) {
    svg->Text(x, y + 12, heading, 13, "start", " font-weight=\"bold\"");
    y += 20;
  }
  for (const LegendEntry& e : entries) {
    svg->Line(x, y + 8, x + 24, y + 8, e.color, 2.5);
    svg->Text(x + 30, y + 12, e.label, 12, "start", " class=\"legend-entry\"");
    y += 18;
  }
  svg->Raw("</g>\n");
  return y;
}

/// Colours along the output times: a perceptually ordered ramp (viridis, its yellow end
/// darkened so that it shows on white).
std::string RampColor(double f) {
  static constexpr std::array<std::array<double, 3>, 5> kStops = {
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {190, 170, 0}}};
  f = std::clamp(f, 0.0, 1.0) * (kStops.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(f), kStops.size() - 2);
  const double t = f - static_cast<double>(i);
  char buf[16];
  int c[3];
  for (int k = 0; k < 3; ++k) {
    c[k] = static_cast<int>(std::lround(kStops[i][static_cast<std::size_t>(k)] * (1 - t) +
                                        kStops[i + 1][static_cast<std::size_t>(k)] * t));
  }
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

/// Distinct colours for history series (Tableau 10).
std::string SeriesColor(std::size_t i) {
  static constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                            "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  return kColors[i % 10];
}

}  // namespace plot_internal

std::vector<double> NiceTicks(double lo, double hi, int target) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
  target = std::max(target, 2);
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  // The step of 1, 2, 5 or 10 × 10^k nearest to the raw one (on a log scale).
  double step = mag;
  for (double m : {2.0, 5.0, 10.0}) {
    if (std::abs(std::log(m * mag / raw)) < std::abs(std::log(step / raw))) step = m * mag;
  }
  std::vector<double> ticks;
  // Enough ticks, at least two (a range that fits less than two steps takes a smaller step).
  for (int pass = 0; pass < 4; ++pass) {
    ticks.clear();
    const double first = std::ceil(lo / step - 1e-9) * step;
    for (int i = 0;; ++i) {
      const double t = first + i * step;
      if (t > hi + 1e-9 * step) break;
      ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
      if (i > 1000) break;
    }
    if (ticks.size() >= 2) break;
    step /= 2;
  }
  return ticks;
}

std::string TickLabel(double value, double step) {
  if (std::abs(value) < std::abs(step) * 1e-6) return "0";
  char buf[48];
  const double mag = std::max(std::abs(value), std::abs(step));
  if (mag >= 1e6 || (mag < 1e-4 && mag > 0)) {
    std::snprintf(buf, sizeof buf, "%.3g", value);
    return buf;
  }
  int decimals = 0;
  if (step > 0 && step < 1) {
    decimals = static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    // Steps of 2.5 × 10^k need one more (e.g. 0.25).
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) > 1e-6) ++decimals;
  }
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

}  // namespace seadyn::run
