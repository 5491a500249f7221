#pragma once
/// \file
/// The SVG writer of the result figures (plot.cc): the document, the plot panels, their axes
/// and legends, and the colours. Not installed.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace seadyn::run::plot_internal {

/// `s` with the XML special characters escaped and control characters dropped.
std::string Escape(const std::string& s);
/// A pixel coordinate: two decimals are far below what a screen shows.
std::string Px(double v);

/// An SVG document of `width` × `height` pixels, its elements appended in drawing order.
class Svg {
 public:
  Svg(double width, double height) : width_(width), height_(height) {}

  void Line(double x1, double y1, double x2, double y2, const std::string& color, double width,
            const std::string& extra = "") {
    body_ += "<line x1=\"" + Px(x1) + "\" y1=\"" + Px(y1) + "\" x2=\"" + Px(x2) + "\" y2=\"" +
             Px(y2) + "\" stroke=\"" + color + "\" stroke-width=\"" + Px(width) + "\"" + extra +
             "/>\n";
  }
  void Rect(double x, double y, double w, double h, const std::string& stroke,
            const std::string& fill) {
    body_ += "<rect x=\"" + Px(x) + "\" y=\"" + Px(y) + "\" width=\"" + Px(w) + "\" height=\"" +
             Px(h) + "\" stroke=\"" + stroke + "\" fill=\"" + fill + "\"/>\n";
  }
  void Polyline(const std::vector<std::pair<double, double>>& points, const std::string& color,
                double width, const std::string& attributes) {
    if (points.empty()) return;
    std::string pts;
    for (const auto& [x, y] : points) {
      if (!pts.empty()) pts += ' ';
      pts += Px(x) + "," + Px(y);
    }
    body_ += "<polyline " + attributes + " points=\"" + pts + "\" fill=\"none\" stroke=\"" + color +
             "\" stroke-width=\"" + Px(width) +
             "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
  }
  void Circle(double x, double y, double r, const std::string& color,
              const std::string& attributes) {
    body_ += "<circle " + attributes + " cx=\"" + Px(x) + "\" cy=\"" + Px(y) + "\" r=\"" + Px(r) +
             "\" fill=\"" + color + "\"/>\n";
  }
  /// anchor: start, middle, end.
  void Text(double x, double y, const std::string& text, double size, const std::string& anchor,
            const std::string& extra = "") {
    body_ += "<text x=\"" + Px(x) + "\" y=\"" + Px(y) + "\" font-size=\"" + Px(size) +
             "\" text-anchor=\"" + anchor + "\"" + extra + ">" + Escape(text) + "</text>\n";
  }
  void Raw(const std::string& s) { body_ += s; }

  std::string Finish(const std::string& title) const {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
           Px(width_) + "\" height=\"" + Px(height_) + "\" viewBox=\"0 0 " + Px(width_) + " " +
           Px(height_) + "\" font-family=\"DejaVu Sans, Arial, Helvetica, sans-serif\">\n<title>" +
           Escape(title) + "</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n" +
           body_ + "</svg>\n";
  }

 private:
  double width_, height_;
  std::string body_;
};

/// A plot area: pixels (top-left corner and size) and the data range it shows.
struct Panel {
  double px = 0, py = 0, pw = 1, ph = 1;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  bool y_down = false;  ///< y values increase down the page
  double X(double x) const { return px + (x - x0) / (x1 - x0) * pw; }
  double Y(double y) const {
    const double f = (y - y0) / (y1 - y0);
    return y_down ? py + f * ph : py + ph - f * ph;
  }
};

constexpr double kLeft = 90, kRight = 190, kTitleH = 64, kGap = 64, kBottom = 56;

/// Frame, grid, ticks, tick labels and axis labels of `p`. `x_labels`, when set, names the
/// tick at integer position k (element order).
void DrawAxes(Svg* svg, const Panel& p, const std::string& xlabel, const std::string& ylabel,
              const std::vector<std::string>* x_labels = nullptr);

struct LegendEntry {
  std::string label;
  std::string color;
};

/// Draws the legend right of panel `p`; returns the y coordinate below its last entry.
double DrawLegend(Svg* svg, const Panel& p, const std::string& heading,
                  const std::vector<LegendEntry>& entries);

/// Colours along the output times: a perceptually ordered ramp (viridis, its yellow end
/// darkened so that it shows on white).
std::string RampColor(double f);

/// Distinct colours for history series (Tableau 10).
std::string SeriesColor(std::size_t i);

}  // namespace seadyn::run::plot_internal
