#pragma once
/// \file
/// Reference solution (test only, independent of the code under test): a vertical line hung
/// from a fixed top with a weight at its lower end, discretised into N equal elements with the
/// weight of each element lumped half to each of its end nodes, for a power-law or a tabular
/// tension–strain law (User's Manual 6.13; the readings of doc/readings.md: T = a·ε^b; a table is
/// piecewise linear with its end segments' slopes continued).
///
/// Counting elements from the bottom, k = 1..N, element k carries exactly
///   T_k = W_end + (k − ½)·w·l0        (l0 = S/N, w weight per unit unstretched length),
/// whatever the law, and stretches by l0·ε(T_k), ε the inverse of the law. So
///   top reaction = W_end + w·S (exactly),   stretch = Σ_k l0·ε(T_k).
/// For a linear law (b = 1, or a table segment containing every T_k) the midpoint sum equals
/// the continuous stretch (W_end·S + w·S²/2)/EA for any N; for a weightless line every element
/// carries W_end and the stretch is S·ε(W_end) for any N.

#include <cmath>
#include <utility>
#include <vector>

namespace seadyn::reference {

/// The inverse of a tension–strain law: ε(T).
class StrainOfTension {
 public:
  /// T = a·ε^b.
  static StrainOfTension PowerLaw(double a, double b) {
    StrainOfTension s;
    s.a_ = a;
    s.b_ = b;
    return s;
  }
  /// Piecewise linear through (ε_i, T_i), strictly increasing, at least two points; outside
  /// the table the first/last segment continues.
  static StrainOfTension Table(std::vector<std::pair<double, double>> strain_tension) {
    StrainOfTension s;
    s.table_ = std::move(strain_tension);
    return s;
  }

  double operator()(double t) const {
    if (table_.empty()) return std::pow(t / a_, 1.0 / b_);
    const std::size_t n = table_.size();
    std::size_t seg = 0;  // segment [seg, seg + 1]
    while (seg + 2 < n && t > table_[seg + 1].second) ++seg;
    const auto& p = table_[seg];
    const auto& q = table_[seg + 1];
    return p.first + (t - p.second) * (q.first - p.first) / (q.second - p.second);
  }

 private:
  double a_ = 1.0, b_ = 1.0;
  std::vector<std::pair<double, double>> table_;
};

struct VerticalLineSolution {
  double top_reaction = 0.0;        ///< upward force of the top support on the line (F)
  double stretch = 0.0;             ///< total elongation (L)
  std::vector<double> tensions;     ///< element tensions, bottom element first (F)
  std::vector<double> node_depths;  ///< depth of node j below the top, j = 0 top .. N bottom (L)
};

/// The exact discrete solution (see the file comment). `length` S, `w` per unit unstretched
/// length, `end_weight` W_end at the bottom node, `n` elements.
inline VerticalLineSolution SolveVerticalLine(double length, double w, double end_weight, int n,
                                              const StrainOfTension& strain) {
  VerticalLineSolution s;
  const double l0 = length / n;
  s.top_reaction = end_weight + w * length;
  s.tensions.resize(static_cast<std::size_t>(n));
  for (int k = 1; k <= n; ++k)
    s.tensions[static_cast<std::size_t>(k - 1)] = end_weight + (k - 0.5) * w * l0;
  // Depths from the top: element N is the top one.
  s.node_depths.assign(static_cast<std::size_t>(n + 1), 0.0);
  double depth = 0.0;
  for (int k = n; k >= 1; --k) {
    const double de = l0 * strain(s.tensions[static_cast<std::size_t>(k - 1)]);
    s.stretch += de;  // summed on its own: no cancellation against the length
    depth += l0 + de;
    s.node_depths[static_cast<std::size_t>(n - k + 1)] = depth;
  }
  return s;
}

}  // namespace seadyn::reference
