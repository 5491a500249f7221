#pragma once
/// \file
/// `seadyn plot`: SVG figures from a results.json (results.h), the role SEAPLOT had.
///
/// Three kinds of figure, one per selected analysis that has frames:
///  - configuration (`config`): the cable at its output times, projected on two planes, one
///    above the other with the same scale on both axes (equal aspect: a length on the page is
///    the same length in every direction of both panels). With gravity (results.json's problem
///    "gravity") the upper panel is the elevation: the horizontal axis with the larger extent
///    against the vertical axis, drawn with up (against gravity) at the top of the page, so
///    that for IDIR = +n (gravity along +axis) that axis's values increase downwards; the
///    lower panel is the plan view, the two horizontal axes. Without gravity: the two axes of
///    largest extent, then the first of them against the third. The elements are drawn as
///    polylines (consecutive elements sharing a node are one polyline, in element order);
///    inactive elements are not drawn.
///  - tension along the cable (`tension`): element tension per output time against the arc
///    length (the stretched lengths summed in element order; the tension is uniform in an
///    element, so each element is a horizontal step over its length) or against the element
///    order (one point per element, at its position 1, 2, ... in the element list, labelled by
///    element number).
///  - time histories (`history`): chosen node coordinates (upper panel) and element tensions
///    (lower panel) against the time (DYN, TSSS) or the load factor (DEAD, LIVE), one point per
///    frame. Only for analyses with at least two frames.
/// Configuration and tension figures draw at most `max_frames` of the frames, evenly spread,
/// always the first and the last; the legend gives each one's time ("t = 12.5") or load factor.
///
/// Every figure has a title (the problem's title, the analysis's number, type and method, and
/// the kind of figure), axes with ticks at 1, 2 or 5 × 10^k, tick labels, axis labels and a
/// legend. Values are in the deck's units; numbers are the deck's.

#include <optional>
#include <string>
#include <vector>

namespace seadyn::run {

enum class PlotKind { kConfig, kTension, kHistory, kSweep };

/// The abscissa of the tension figure.
enum class TensionAbscissa { kArcLength, kElementOrder };

struct PlotOptions {
  /// The figures to draw; empty: all three kinds.
  std::vector<PlotKind> kinds;
  /// History: deck node numbers whose coordinates are drawn (empty: the node that moves most
  /// over the analysis, unless `elements` is given and `nodes` is not).
  std::vector<int> nodes;
  /// History: deck element numbers whose tensions are drawn (empty: the element with the
  /// largest tension in any frame, unless `nodes` is given and `elements` is not).
  std::vector<int> elements;
  /// History: coordinate components, 0 X, 1 Y, 2 Z (empty: all three).
  std::vector<int> components;
  TensionAbscissa tension_abscissa = TensionAbscissa::kArcLength;
  /// 1-based problem and analysis (as listed in results.json); 0: all.
  int problem = 0;
  int analysis = 0;
  /// Configuration and tension figures: at most this many frames (≥ 2).
  int max_frames = 12;
  /// The figure's width in pixels (the height follows from the panels).
  int width = 960;

  /// False with `*why` when a value is out of range (a component not 0-2, max_frames < 2,
  /// width < 400, a negative problem or analysis, a node or element number < 1).
  bool IsValid(std::string* why) const;
};

/// One figure.
struct Figure {
  /// A file name without extension: "p1_a2_live_config" (problem, analysis, type, kind).
  std::string name;
  std::string title;
  std::string svg;  ///< the whole SVG document
};

/// The figures of `results_json` (the text of a results.json). On failure returns nullopt with
/// `*why`: "results.json is not valid JSON: ...", "results.json has no problems",
/// "problem N is not in results.json (it has M)", "analysis A of problem N is not in
/// results.json (it has M)", "no analysis with frames to plot", "node N is not in the results
/// of problem P", "element N is not in the results of problem P", or the options' IsValid
/// reason. Analyses without frames (failed, skipped, MODE, CHEK) are passed over.
std::optional<std::vector<Figure>> PlotResults(const std::string& results_json,
                                               const PlotOptions& options, std::string* why);

/// Tick positions for an axis over [lo, hi]: the multiples of a step of 1, 2 or 5 × 10^k
/// inside it, about `target` of them (at least 2 when hi > lo). lo == hi gives {lo}.
std::vector<double> NiceTicks(double lo, double hi, int target);

/// A tick label: the value with as many decimals as `step` needs ("0.25", "-40", "1e+06"
/// for large magnitudes), "0" for a value within step/1e6 of zero.
std::string TickLabel(double value, double step);

}  // namespace seadyn::run
