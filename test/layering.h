#pragma once
// The module layering rule of doc/architecture.md as a function of a file's path and one of its
// #include lines (test/layering_test.cc).

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace seadyn::layering {

inline constexpr std::array<const char*, 9> kModules = {
    "common", "deck", "physics", "model", "solve", "analysis", "run", "cli", "ros"};
inline constexpr const char* kOrder =
    "common → deck → physics → model → solve → analysis → run → {cli, ros}";

/// The rank of a module in kModules (cli and ros share the last), or -1.
inline int Rank(const std::string& module) {
  for (std::size_t i = 0; i < kModules.size(); ++i) {
    if (module == kModules[i]) return std::min<int>(static_cast<int>(i), 7);
  }
  return -1;
}

/// The module of a repository path (src/<m>/... or include/seadyn/<m>/...), or "".
inline std::string ModuleOf(const std::string& path) {
  static const std::regex kPath(R"(^(?:src|include/seadyn)/([a-z]+)/)");
  std::smatch m;
  return std::regex_search(path, m, kPath) ? m[1].str() : std::string();
}

/// "" when `file` (a repository path) may include `include` (the text between the quotes or
/// angle brackets), else the violation.
inline std::string Check(const std::string& file, const std::string& include) {
  const std::string from = ModuleOf(file);
  static const std::regex kRos(R"(^(ros|tf2|tf2_ros|nodelet|diagnostic_updater|urdf|urdf_model|)"
                               R"(geometry_msgs|nav_msgs|sensor_msgs|std_msgs|std_srvs|)"
                               R"(visualization_msgs|rosgraph_msgs|diagnostic_msgs|tf2_msgs)/)");
  static const std::regex kGenerated(R"(^seadyn/[A-Z][A-Za-z]*\.h$)");
  if (std::regex_search(include, kRos) || std::regex_search(include, kGenerated)) {
    return from == "ros"
               ? ""
               : file + ": " + from + "/ includes a ROS header (" + include + "): only ros/ does";
  }
  static const std::regex kOwn(R"(^seadyn/([a-z]+)/)");
  std::smatch m;
  if (!std::regex_search(include, m, kOwn)) return "";
  const std::string to = m[1].str();
  if (to == from) return "";
  const std::string what = file + ": " + from + "/ includes " + to + "/ (" + include + "): ";
  const int rf = Rank(from);
  const int rt = Rank(to);
  if (rf < 0 || rt < 0) return what + "not a module of " + kOrder;
  if (rf == rt) return what + "cli/ and ros/ do not include each other";
  if (rt > rf) return what + to + "/ comes after " + from + "/ (" + kOrder + ")";
  if (to == "deck") {
    const bool builder = from == "model" && std::filesystem::path(file).filename().string().find(
                                                "builder") != std::string::npos;
    if (!builder && rf <= Rank("solve")) {
      return what + "only the builders in model/ and the modules above solve/ read the deck";
    }
  }
  return "";
}

/// The repository paths of the C++ files under include/seadyn/ and src/, sorted.
inline std::vector<std::string> Files(const std::filesystem::path& root) {
  std::vector<std::string> files;
  for (const char* dir : {"include/seadyn", "src"}) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(root / dir)) {
      const std::string ext = e.path().extension().string();
      if (ext == ".h" || ext == ".cc") {
        files.push_back(std::filesystem::relative(e.path(), root).generic_string());
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Every violation in the tree, as "path:line: ...".
inline std::vector<std::string> Violations(const std::filesystem::path& root) {
  static const std::regex kInclude(R"(^\s*#\s*include\s*[<"]([^">]+)[">])");
  std::vector<std::string> out;
  for (const std::string& file : Files(root)) {
    std::ifstream in(root / file);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      std::smatch m;
      if (!std::regex_search(line, m, kInclude)) continue;
      const std::string v = Check(file, m[1].str());
      if (!v.empty()) out.push_back(file + ":" + std::to_string(n) + v.substr(file.size()));
    }
  }
  return out;
}

/// The number of files of each module.
inline std::map<std::string, int> FileCounts(const std::filesystem::path& root) {
  std::map<std::string, int> counts;
  for (const std::string& file : Files(root)) ++counts[ModuleOf(file)];
  return counts;
}

}  // namespace seadyn::layering
