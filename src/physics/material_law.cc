#include "seadyn/physics/material_law.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "seadyn/common/format.h"

namespace seadyn::physics {
namespace {

// MATE word of TT(k) and STR(k), k 1-based: words 9/10, then 13/14, 15/16, ... (words 11 and
// 12 are the damping parameters).
int TensionWord(int k) { return k == 1 ? 9 : 2 * k + 9; }
int StrainWord(int k) { return TensionWord(k) + 1; }

std::string TensionName(int k) { return "TT" + std::to_string(k); }
std::string StrainName(int k) { return "STR" + std::to_string(k); }

std::nullopt_t Fail(int word, const std::string& name, const std::string& what, std::string* why,
                    int* why_word) {
  if (why != nullptr) *why = "word " + std::to_string(word) + " (" + name + "): " + what;
  if (why_word != nullptr) *why_word = word;
  return std::nullopt;
}

}  // namespace

bool CheckMaterialDamping(const MaterialDamping& damping, std::string* why, int* why_word) {
  // `!(x >= 0)` also rejects NaN.
  if (!(damping.ca1 >= 0.0) || !std::isfinite(damping.ca1)) {
    Fail(11, "CA1",
         "the dashpot coefficient must be zero or positive (F T), found " +
             common::FormatG(damping.ca1),
         why, why_word);
    return false;
  }
  if (!(damping.ea1 >= 0.0) || !std::isfinite(damping.ea1)) {
    Fail(12, "EA1",
         "the Reid-NOAA stiffness must be zero or positive (F), found " +
             common::FormatG(damping.ea1),
         why, why_word);
    return false;
  }
  return true;
}

std::optional<MaterialLaw> MaterialLaw::Create(int ie, const std::vector<double>& tt,
                                               const std::vector<double>& str,
                                               MaterialDamping damping, std::string* why,
                                               int* why_word) {
  if (ie < 0) {
    return Fail(8, "IE",
                "the tension/strain option must be 0 (power law) or the number of table "
                "points (1 to 20), found " +
                    std::to_string(ie),
                why, why_word);
  }
  if (ie > kMaxMaterialTablePoints) {
    return Fail(8, "IE", "a table has at most 20 points, found " + std::to_string(ie), why,
                why_word);
  }
  const std::size_t pairs = static_cast<std::size_t>(std::max(ie, 1));
  if (tt.size() != pairs || str.size() != pairs) {
    return Fail(8, "IE",
                "IE = " + std::to_string(ie) + " calls for " + std::to_string(pairs) +
                    " tension/strain pair" + (pairs == 1 ? "" : "s") + ", found " +
                    std::to_string(std::min(tt.size(), str.size())),
                why, why_word);
  }
  if (ie == 0) return PowerLaw(tt[0], str[0], damping, why, why_word);
  std::vector<TablePoint> points(pairs);
  for (std::size_t k = 0; k < pairs; ++k) points[k] = TablePoint{str[k], tt[k]};
  return Table(points, damping, why, why_word);
}

std::optional<MaterialLaw> MaterialLaw::PowerLaw(double a, double b, MaterialDamping damping,
                                                 std::string* why, int* why_word) {
  // `!(x > 0)` also rejects NaN.
  if (!(a > 0.0) || !std::isfinite(a)) {
    return Fail(9, "TT1", "power-law coefficient a must be positive, found " + common::FormatG(a),
                why, why_word);
  }
  if (!(b > 0.0) || !std::isfinite(b)) {
    return Fail(10, "STR1", "power-law exponent b must be positive, found " + common::FormatG(b),
                why, why_word);
  }
  MaterialLaw law;
  law.kind_ = Kind::kPowerLaw;
  law.a_ = a;
  law.b_ = b;
  law.damping_ = damping;
  return law;
}

std::optional<MaterialLaw> MaterialLaw::Table(const std::vector<TablePoint>& points,
                                              MaterialDamping damping, std::string* why,
                                              int* why_word) {
  const int n = static_cast<int>(points.size());
  if (n < 1) {
    return Fail(8, "IE", "a table needs at least 1 point, found 0", why, why_word);
  }
  if (n > kMaxMaterialTablePoints) {
    return Fail(8, "IE", "a table has at most 20 points, found " + std::to_string(n), why,
                why_word);
  }
  for (int k = 1; k <= n; ++k) {
    const TablePoint& p = points[k - 1];
    if (!std::isfinite(p.tension)) {
      return Fail(TensionWord(k), TensionName(k),
                  "table tension " + std::to_string(k) + " must be a finite number, found " +
                      common::FormatG(p.tension),
                  why, why_word);
    }
    if (!std::isfinite(p.strain)) {
      return Fail(StrainWord(k), StrainName(k),
                  "table strain " + std::to_string(k) + " must be a finite number, found " +
                      common::FormatG(p.strain),
                  why, why_word);
    }
  }
  if (n == 1) {
    // Note 1, "first if only one": the line through the origin and the point. Its slope must be
    // positive for the law to rise (and be invertible).
    const TablePoint& p = points[0];
    if (p.strain == 0.0 || !(p.tension / p.strain > 0.0)) {
      return Fail(9, "TT1",
                  "a one-point table is the line through the origin and its point, which "
                  "must rise; found tension " +
                      common::FormatG(p.tension) + " at strain " + common::FormatG(p.strain),
                  why, why_word);
    }
  }
  for (int k = 2; k <= n; ++k) {
    const TablePoint& lo = points[k - 2];
    const TablePoint& hi = points[k - 1];
    if (!(hi.strain > lo.strain)) {
      return Fail(StrainWord(k), StrainName(k),
                  "table strains must increase; point " + std::to_string(k) + " has strain " +
                      common::FormatG(hi.strain) + ", point " + std::to_string(k - 1) + " has " +
                      common::FormatG(lo.strain),
                  why, why_word);
    }
    if (hi.tension < lo.tension) {
      return Fail(TensionWord(k), TensionName(k),
                  "table tensions must not decrease (note 2: increasing tension order); point " +
                      std::to_string(k) + " has tension " + common::FormatG(hi.tension) +
                      ", point " + std::to_string(k - 1) + " has " + common::FormatG(lo.tension),
                  why, why_word);
    }
  }
  if (n >= 2) {
    // The end segments' slopes are continued outside the table (note 1): they must rise, or the
    // law would stop at a finite tension and have no inverse beyond it.
    if (points[1].tension == points[0].tension) {
      return Fail(TensionWord(2), TensionName(2),
                  "the first table segment is flat (tensions 1 and 2 are both " +
                      common::FormatG(points[0].tension) +
                      "); its slope is continued below the table (note 1) and must be positive",
                  why, why_word);
    }
    if (points[n - 1].tension == points[n - 2].tension) {
      return Fail(TensionWord(n), TensionName(n),
                  "the last table segment is flat (tensions " + std::to_string(n - 1) + " and " +
                      std::to_string(n) + " are both " + common::FormatG(points[n - 1].tension) +
                      "); its slope is continued above the table (note 1) and must be positive",
                  why, why_word);
    }
  }
  MaterialLaw law;
  law.kind_ = Kind::kTable;
  law.count_ = n;
  std::copy(points.begin(), points.end(), law.points_.begin());
  law.damping_ = damping;
  return law;
}

double MaterialLaw::RawTension(double strain) const {
  if (kind_ == Kind::kPowerLaw) {
    // b = 1 (linear, the common case): pow(x, 1) is x exactly, so this is the same number.
    if (b_ == 1.0) return a_ * strain;
    return strain >= 0.0 ? a_ * std::pow(strain, b_) : -a_ * std::pow(-strain, b_);
  }
  if (count_ == 1) return strain * (points_[0].tension / points_[0].strain);
  // Segment k joins points k and k+1; below the table segment 0, above it segment n-2.
  int k = 0;
  while (k < count_ - 2 && strain >= points_[k + 1].strain) ++k;
  const TablePoint& lo = points_[k];
  const TablePoint& hi = points_[k + 1];
  if (strain == hi.strain) return hi.tension;  // exact at the points
  return lo.tension + (strain - lo.strain) * ((hi.tension - lo.tension) / (hi.strain - lo.strain));
}

double MaterialLaw::RawStiffness(double strain) const {
  if (kind_ == Kind::kPowerLaw) {
    if (strain == 0.0) {
      if (b_ == 1.0) return a_;
      return b_ > 1.0 ? 0.0 : std::numeric_limits<double>::infinity();
    }
    if (b_ == 1.0) return a_;  // a·1·|ε|⁰ exactly
    return a_ * b_ * std::pow(std::abs(strain), b_ - 1.0);
  }
  if (count_ == 1) return points_[0].tension / points_[0].strain;
  // The segment above a table point (the same choice as RawTension's loop).
  int k = 0;
  while (k < count_ - 2 && strain >= points_[k + 1].strain) ++k;
  const TablePoint& lo = points_[k];
  const TablePoint& hi = points_[k + 1];
  return (hi.tension - lo.tension) / (hi.strain - lo.strain);
}

double MaterialLaw::RawStrainAt(double tension) const {
  if (kind_ == Kind::kPowerLaw) {
    return tension >= 0.0 ? std::pow(tension / a_, 1.0 / b_) : -std::pow(-tension / a_, 1.0 / b_);
  }
  if (count_ == 1) return tension * (points_[0].strain / points_[0].tension);
  // First segment whose upper tension reaches `tension` (the end segments extend to infinity);
  // the smallest strain on a flat segment is its lower end.
  int k = 0;
  while (k < count_ - 2 && tension > points_[k + 1].tension) ++k;
  const TablePoint& lo = points_[k];
  const TablePoint& hi = points_[k + 1];
  if (tension == lo.tension) return lo.strain;
  if (tension == hi.tension) return hi.strain;
  return lo.strain + (tension - lo.tension) * ((hi.strain - lo.strain) / (hi.tension - lo.tension));
}

double MaterialLaw::Tension(double strain, Compression compression) const {
  if (compression == Compression::kSupported) return RawTension(strain);
  if (!(strain > 0.0)) return 0.0;  // slack
  return std::max(0.0, RawTension(strain));
}

double MaterialLaw::Stiffness(double strain, Compression compression) const {
  if (compression == Compression::kSupported) return RawStiffness(strain);
  if (!(strain > 0.0) || RawTension(strain) < 0.0) return 0.0;  // slack
  return RawStiffness(strain);
}

double MaterialLaw::StrainAt(double tension, Compression compression) const {
  if (compression == Compression::kSupported) return RawStrainAt(tension);
  if (!(tension > 0.0)) return 0.0;
  return std::max(0.0, RawStrainAt(tension));
}

}  // namespace seadyn::physics
