#pragma once
/// \file
/// Small text helpers shared by the deck reader and the user expressions.

#include <string>
#include <string_view>

namespace seadyn::common {

/// `word` in upper case (ASCII).
std::string Upper(std::string_view word);

/// `s` without leading and trailing white space.
std::string Trim(std::string_view s);

}  // namespace seadyn::common
