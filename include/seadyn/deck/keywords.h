#pragma once
/// \file
/// Keyword matching on the first four characters (manual sections 4 and 5): `ELEMENTS`, `ELEM`
/// and `elem` all match ELEM; a three-character flag (FIX, DYN, END, NEW) must be exactly
/// those three characters. Keywords are at most 10 characters.

#include <string>
#include <string_view>
#include <vector>

#include "seadyn/common/text.h"

namespace seadyn::deck {

/// True when `word` is the keyword `key` (the key's canonical 3- or 4-character form).
bool MatchesKeyword(std::string_view word, std::string_view key);

/// Index of the first key in `keys` that `word` matches, or -1.
int FindKeyword(std::string_view word, const std::vector<std::string_view>& keys);

/// The closest key to `word` (by edit distance on the first four characters, at most 2), or ""
/// when nothing is close. Used for "unknown keyword 'ELMN' (did you mean ELEM?)".
std::string SuggestKeyword(std::string_view word, const std::vector<std::string_view>& keys);

using common::Upper;

}  // namespace seadyn::deck
