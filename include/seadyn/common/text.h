#pragma once
/// \file
/// Small text helpers shared by the deck reader, the user expressions and the messages.

#include <string>
#include <string_view>

namespace seadyn::common {

/// `word` in upper case (ASCII).
std::string Upper(std::string_view word);

/// `s` without leading and trailing white space.
std::string Trim(std::string_view s);

/// "`what` is not defined (PROB declares `count` `noun`s)": NotDeclared("node 12", 10, "node")
/// is "node 12 is not defined (PROB declares 10 nodes)" (singular for a count of 1).
std::string NotDeclared(const std::string& what, int count, std::string_view noun);

}  // namespace seadyn::common
