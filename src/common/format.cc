#include "seadyn/common/format.h"

#include <cstdio>

namespace seadyn::common {

std::string FormatG(double value, int significant_digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant_digits, value);
  return buffer;
}

std::string FormatGNoNegativeZero(double value, int significant_digits) {
  return FormatG(value == 0.0 ? 0.0 : value, significant_digits);
}

}  // namespace seadyn::common
