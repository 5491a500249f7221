#include "seadyn/common/text.h"

#include <cctype>

namespace seadyn::common {

std::string Upper(std::string_view word) {
  std::string s(word);
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string Trim(std::string_view s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b])) != 0) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])) != 0) --e;
  return std::string(s.substr(b, e - b));
}

std::string NotDeclared(const std::string& what, int count, std::string_view noun) {
  return what + " is not defined (PROB declares " + std::to_string(count) + " " +
         std::string(noun) + (count == 1 ? "" : "s") + ")";
}

}  // namespace seadyn::common
