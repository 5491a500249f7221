#pragma once
/// \file
/// Progress of the time-domain subanalyses (DYN, TSSS) of `seadyn run`: on a
/// terminal a bar refreshed in place (carriage return, no newline until the end), otherwise
/// plain lines, one at each tenth of the simulated interval; none with --quiet.
///
/// Bar (at most every 0.1 s of real time, and at the end):
///
///     DYN (line 45) [########............]  41.7%  t = 12.5 of 30  8.33x real time  4.9 s left
///
/// Line (when the simulated time passes 10 %, 20 %, ... 100 % of T .. TMAX):
///
///     DYN (line 45): t = 12.5 of 30 (41.7%), 8.33x real time, 1.5 s elapsed, 4.9 s left
///
/// The real-time factor is the simulated time advanced over the wall-clock time taken; the
/// time left is the simulated time still to go over that rate ("?" before any rate is known).
/// Times are printed with 4 significant digits (%.4g), percentages with one decimal.

#include <functional>
#include <ostream>
#include <string>

namespace seadyn::run {

enum class ProgressStyle {
  kNone,   ///< nothing (--quiet)
  kBar,    ///< a bar refreshed in place (stderr is a terminal)
  kLines,  ///< plain lines (a log file, a pipe)
};

/// One progress reading.
struct ProgressReading {
  std::string label;     ///< "DYN (line 45)"
  double start = 0.0;    ///< T (the simulated time at the start)
  double time = 0.0;     ///< t reached
  double end = 0.0;      ///< TMAX
  double elapsed = 0.0;  ///< wall-clock seconds since the start
};

/// "8.33x real time" or "real-time factor ?" (no time elapsed yet).
std::string RealTimeFactor(const ProgressReading& r);
/// "4.9 s left", "3 min 20 s left", "1 h 02 min left", or "? left" when the rate is unknown.
std::string TimeLeft(const ProgressReading& r);
/// The plain line (no newline), as in the file comment.
std::string ProgressLine(const ProgressReading& r);
/// The bar (no carriage return or newline) with a bar of `width` characters.
std::string ProgressBar(const ProgressReading& r, int width = 20);

/// Writes the progress of one run at a time. `clock` gives wall-clock seconds (empty: the
/// steady clock); tests pass their own.
class ProgressReporter {
 public:
  ProgressReporter(std::ostream* out, ProgressStyle style,
                   std::function<double()> clock = std::function<double()>());

  /// A new run from `start` to `end` simulated time.
  void Begin(const std::string& label, double start, double end);
  /// The run reached `time` (of `end`, which may differ from Begin's). Always true (the
  /// solvers' callbacks stop the run on false).
  bool Update(double time, double end);
  /// The run ended at `time`: the bar's final state and a newline; a line for the end when
  /// the last one printed was not at `time`.
  void End(double time);

  ProgressStyle style() const { return style_; }

 private:
  ProgressReading Reading(double time) const;

  std::ostream* out_;
  ProgressStyle style_;
  std::function<double()> clock_;
  ProgressReading reading_;
  double began_ = 0.0;         ///< clock at Begin
  double last_draw_ = -1e300;  ///< clock at the last bar drawn
  int last_tenth_ = 0;         ///< tenths of the interval reported as lines
  double last_time_ = 0.0;     ///< the time of the last line printed
  bool active_ = false;
  std::size_t bar_length_ = 0;  ///< length of the last bar drawn (to blank leftovers)
};

}  // namespace seadyn::run
