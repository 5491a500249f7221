// Golden results: every deck under config/decks/ and test/decks/good/ run through `seadyn run`
// (SEADYN_CLI) from the repository root gives the exit status, standard error and results.json
// recorded in test/golden/ by scripts/record_golden. Numbers must agree to 1e-12 of
// max(1, |value|) and everything else exactly; the test reports whether the file is equal bit for
// bit. A deliberate change of results is re-recorded with scripts/record_golden.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace seadyn {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const fs::path kSourceDir = SEADYN_SOURCE_DIR;
constexpr double kTolerance = 1e-12;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Standard output of `command` (run by the shell).
std::string Capture(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[65536];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  pclose(pipe);
  return out;
}

std::string ReplaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
  return s;
}

/// Compares two JSON values: structure and non-numbers exactly, numbers to kTolerance. The first
/// difference goes to `*where`; `*max_difference` is the largest relative number difference.
bool Agree(const Json& got, const Json& want, const std::string& path, std::string* where,
           double* max_difference) {
  if (got.is_number() && want.is_number()) {
    const double a = got.get<double>();
    const double b = want.get<double>();
    const double scale = std::max({1.0, std::abs(a), std::abs(b)});
    const double d = std::abs(a - b) / scale;
    *max_difference = std::max(*max_difference, d);
    if (!(d <= kTolerance)) {
      *where = path + ": " + got.dump() + " recorded " + want.dump();
      return false;
    }
    return true;
  }
  if (got.type() != want.type()) {
    *where = path + ": " + got.dump().substr(0, 80) + " recorded " + want.dump().substr(0, 80);
    return false;
  }
  if (got.is_object()) {
    if (got.size() != want.size()) {
      *where = path + ": " + std::to_string(got.size()) + " keys, recorded " +
               std::to_string(want.size());
      return false;
    }
    for (auto it = want.begin(); it != want.end(); ++it) {
      if (!got.contains(it.key())) {
        *where = path + ": no key '" + it.key() + "'";
        return false;
      }
      if (!Agree(got.at(it.key()), it.value(), path + "." + it.key(), where, max_difference)) {
        return false;
      }
    }
    return true;
  }
  if (got.is_array()) {
    if (got.size() != want.size()) {
      *where = path + ": " + std::to_string(got.size()) + " entries, recorded " +
               std::to_string(want.size());
      return false;
    }
    for (std::size_t i = 0; i < got.size(); ++i) {
      if (!Agree(got[i], want[i], path + "[" + std::to_string(i) + "]", where, max_difference)) {
        return false;
      }
    }
    return true;
  }
  if (got != want) {
    *where = path + ": " + got.dump() + " recorded " + want.dump();
    return false;
  }
  return true;
}

std::vector<fs::path> Decks() {
  std::vector<fs::path> decks;
  for (const char* dir : {"config/decks", "test/decks/good"}) {
    for (const auto& entry : fs::directory_iterator(kSourceDir / dir)) {
      if (entry.path().extension() == ".sdn")
        decks.push_back(fs::path(dir) / entry.path().filename());
    }
  }
  std::sort(decks.begin(), decks.end());
  return decks;
}

std::string GoldenName(const fs::path& deck) {
  return deck.parent_path().filename().string() + "_" + deck.stem().string();
}

class GoldenTest : public ::testing::TestWithParam<fs::path> {};

TEST_P(GoldenTest, RunAgreesWithTheRecordedResults) {
  const fs::path deck = GetParam();
  const std::string name = GoldenName(deck);
  const fs::path golden = kSourceDir / "test" / "golden";
  ASSERT_TRUE(fs::exists(golden / (name + ".status")))
      << deck << " has no recorded results: run scripts/record_golden";

  const fs::path out = fs::temp_directory_path() / ("seadyn_golden_" + name);
  fs::remove_all(out);
  const fs::path err = out.string() + ".stderr";
  const std::string cmd = "cd '" + kSourceDir.string() + "' && '" + std::string(SEADYN_CLI) +
                          "' run '" + deck.string() + "' --out '" + out.string() +
                          "' --quiet > /dev/null 2> '" + err.string() + "'";
  const int raw = std::system(cmd.c_str());
  const int status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;

  EXPECT_EQ(std::to_string(status) + "\n", Slurp(golden / (name + ".status")));
  EXPECT_EQ(ReplaceAll(Slurp(err), out.string(), "OUT"), Slurp(golden / (name + ".stderr")));

  const fs::path recorded = golden / (name + ".json.xz");
  const fs::path results = out / "results.json";
  ASSERT_EQ(fs::exists(recorded), fs::exists(results)) << "results.json written or not";
  if (fs::exists(recorded)) {
    const std::string want_text = Capture("xz -dc '" + recorded.string() + "'");
    ASSERT_FALSE(want_text.empty()) << "cannot decompress " << recorded << " (xz)";
    const std::string got_text = Slurp(results);
    std::string where;
    double max_difference = 0.0;
    EXPECT_TRUE(
        Agree(Json::parse(got_text), Json::parse(want_text), "results", &where, &max_difference))
        << where;
    std::printf("%s: %s (largest relative number difference %.3g)\n", name.c_str(),
                got_text == want_text ? "bit for bit" : "within 1e-12", max_difference);
  }
  fs::remove_all(out);
  fs::remove(err);
}

INSTANTIATE_TEST_SUITE_P(Decks, GoldenTest, ::testing::ValuesIn(Decks()),
                         [](const ::testing::TestParamInfo<fs::path>& param_info) {
                           return GoldenName(param_info.param);
                         });

}  // namespace
}  // namespace seadyn
