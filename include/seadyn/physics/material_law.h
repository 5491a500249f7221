#pragma once
/// \file
/// The tension–strain law of a MATE record (User's Manual 6.13).
///
/// Strain is engineering strain ε = (l − l0)/l0 (l stretched, l0 unstretched length); an
/// element carries one uniform tension T(ε). Units: tension in the deck's force unit F,
/// strain dimensionless; the damping parameters CA1 (F·T) and EA1 (F) are carried, not used here.
///
/// Readings of the manual taken here (doc/readings.md):
///  - IE = 0, power law: T = a·ε^b for ε > 0 (a = word 9, b = word 10; b = 1 makes a = EA).
///    For ε ≤ 0 a tension-only element (KOMP = 0) is slack, T = 0. An element that supports
///    compression (KOMP = 1) uses the odd extension T = −a·|ε|^b.
///  - IE = n ≥ 2, table: the n points (ε_k, T_k) as given, joined by straight lines; nothing is
///    implied (no (0, 0) point is added). Outside the table (note 1) the last segment's slope
///    continues above the last point and the first segment's slope below the first point.
///  - IE = 1, one point: the line through the origin and that point ("first if only one").
///  - Note 2: points in increasing tension order. We require strictly increasing strains and
///    non-decreasing tensions; an interior flat segment is allowed, but the first and last
///    segments must rise (their slopes are continued, and a flat continuation has no inverse).
///  - Tension-only elements with a table: T = 0 for ε ≤ 0, and a table value below zero at a
///    positive strain is also taken as slack (T = max(0, table(ε))).
///  - Stiffness at a table point is that of the segment above it (the loading direction).
///  - StrainAt (the inverse, for ISIGO = 0: l0 = l/(1 + ε(T))) returns the smallest strain
///    reaching the tension (the start of a flat segment); tension-only: 0 for T ≤ 0, and never
///    a negative strain (a table with T > 0 at ε ≤ 0 gives 0 for the tensions it reaches there).

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace seadyn::physics {

/// The largest table a MATE record may give (IE ≤ 20).
inline constexpr int kMaxMaterialTablePoints = 20;

/// Whether the element using the law can carry compression (ELEM word 6, KOMP = 1) or not
/// (KOMP = 0, the default). Catenary elements (KOMP < 0) use kTensionOnly.
enum class Compression { kTensionOnly, kSupported };

/// One point of a tension–strain table.
struct TablePoint {
  double strain = 0.0;   ///< ε (dimensionless), STR(k)
  double tension = 0.0;  ///< T (F), TT(k)
};

/// Material damping parameters of note 4 (words 11 and 12), carried for the solvers:
/// Kelvin uses the dashpot coefficient CA1; Reid-NOAA adds the stiffness EA1.
struct MaterialDamping {
  double ca1 = 0.0;  ///< TTD, dashpot coefficient CA1 (F·T)
  double ea1 = 0.0;  ///< TTK, additional stiffness EA1 (F)
};

/// Checks the damping words of a MATE record: CA1 (word 11) and EA1 (word 12) finite and not
/// negative (0 = none; CA1 > 0 with EA1 = 0 is Kelvin, with EA1 > 0 Reid-NOAA; EA1 without
/// CA1 damps nothing). False with `*why` naming the word, ready to follow the record label,
/// e.g. "word 11 (CA1): the dashpot coefficient must not be negative, found -5", and
/// `*why_word` (when non-null) that word number. The laws' factories do not call it (a
/// stand-in law is built with the record's damping after an error), the builder does.
bool CheckMaterialDamping(const MaterialDamping& damping, std::string* why,
                          int* why_word = nullptr);

/// A tension–strain law: power law or piecewise-linear table. A small value type (no heap);
/// Tension, Stiffness and StrainAt never allocate.
class MaterialLaw {
 public:
  enum class Kind { kPowerLaw, kTable };

  /// From the words of a MATE record: `ie` = word 8; `tt`/`str` = TT(k)/STR(k), i.e. words
  /// 9/10 for k = 1 and 2k+9/2k+10 for k ≥ 2 (for IE = 0, tt[0] = a and str[0] = b).
  /// Requires tt.size() == str.size() == max(ie, 1).
  /// On failure returns nullopt and sets `*why` (when non-null) to a message naming the word,
  /// ready to follow the record label, e.g. "word 9 (TT1): power-law coefficient a must be
  /// positive, found -5"; `*why_word` (when non-null) gets that word number (8 for IE or a
  /// count mismatch).
  static std::optional<MaterialLaw> Create(int ie, const std::vector<double>& tt,
                                           const std::vector<double>& str, MaterialDamping damping,
                                           std::string* why, int* why_word = nullptr);
  /// T = a·ε^b: a > 0 (F), b > 0, both finite. Messages as for Create (words 9 and 10).
  static std::optional<MaterialLaw> PowerLaw(double a, double b, MaterialDamping damping,
                                             std::string* why, int* why_word = nullptr);
  /// A table of 1 to 20 points (see the file comment for the rules). Messages as for Create.
  static std::optional<MaterialLaw> Table(const std::vector<TablePoint>& points,
                                          MaterialDamping damping, std::string* why,
                                          int* why_word = nullptr);

  /// Tension (F) at engineering strain `strain`.
  double Tension(double strain, Compression compression = Compression::kTensionOnly) const;
  /// dT/dε (F) at `strain`; 0 where a tension-only element is slack. Power law at ε = 0 with
  /// compression: a for b = 1, 0 for b > 1, +infinity for b < 1.
  double Stiffness(double strain, Compression compression = Compression::kTensionOnly) const;
  /// The strain at which the law reaches `tension` (the inverse of Tension on its rising
  /// part; see the file comment for flat segments and slack).
  double StrainAt(double tension, Compression compression = Compression::kTensionOnly) const;

  Kind kind() const { return kind_; }
  /// Power law only: a (F) and b.
  double a() const { return a_; }
  double b() const { return b_; }
  /// Table only: number of points (1..20) and point k (0-based).
  int point_count() const { return count_; }
  const TablePoint& point(int k) const { return points_[k]; }
  const MaterialDamping& damping() const { return damping_; }

 private:
  MaterialLaw() = default;
  /// The law without the tension-only rules (odd power law, extrapolated table).
  double RawTension(double strain) const;
  double RawStiffness(double strain) const;
  /// Smallest ε with RawTension(ε) = tension.
  double RawStrainAt(double tension) const;

  Kind kind_ = Kind::kPowerLaw;
  double a_ = 0.0;
  double b_ = 0.0;
  int count_ = 0;
  std::array<TablePoint, kMaxMaterialTablePoints> points_{};
  MaterialDamping damping_;
};

}  // namespace seadyn::physics
