#include "seadyn/deck/keywords.h"

#include <algorithm>
#include <cctype>

namespace seadyn::deck {

bool MatchesKeyword(std::string_view word, std::string_view key) {
  if (word.size() > 10) return false;
  const std::string w = Upper(word);
  if (key.size() <= 3) return w == key;
  return w.size() >= 4 && w.compare(0, 4, key) == 0;
}

int FindKeyword(std::string_view word, const std::vector<std::string_view>& keys) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (MatchesKeyword(word, keys[i])) return static_cast<int>(i);
  }
  return -1;
}

namespace {
int EditDistance(std::string_view a, std::string_view b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

std::string SuggestKeyword(std::string_view word, const std::vector<std::string_view>& keys) {
  std::string w = Upper(word.substr(0, std::min<std::size_t>(word.size(), 4)));
  int best = 3;
  std::string_view best_key;
  for (std::string_view k : keys) {
    const int d = EditDistance(w, k);
    if (d < best) {
      best = d;
      best_key = k;
    }
  }
  return std::string(best_key);
}

}  // namespace seadyn::deck
