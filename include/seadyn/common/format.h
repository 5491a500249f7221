#pragma once
/// \file
/// Numbers in messages, echoes and reports: printf's %g with a given number of significant
/// digits (the same text as an iostream's default formatting at that precision).

#include <string>

namespace seadyn::common {

/// `value` as printf("%.*g", significant_digits, value): "0.001", "1.5e+06", "-0", "inf", "nan".
std::string FormatG(double value, int significant_digits = 6);

/// As FormatG, with -0 written as 0.
std::string FormatGNoNegativeZero(double value, int significant_digits = 6);

}  // namespace seadyn::common
