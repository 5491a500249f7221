// The layering of the modules, checked from the #include lines of every header and source under
// include/seadyn/ and src/ (doc/architecture.md):
//
//   common → deck → physics → model → solve → analysis → run → {cli, ros}
//
// A module includes its own headers and those of modules before it, never after it; cli and ros
// do not include each other. deck/ is the exception: after the reader, only the builders in
// model/ (the files named *builder*) and the modules above solve/ (analysis, run, cli, ros)
// include it. Nothing outside ros/ includes ROS headers or the package's generated messages.

#include "layering.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

namespace seadyn {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = SEADYN_SOURCE_DIR;

TEST(Layering, EveryIncludeFollowsTheModuleOrder) {
  for (const std::string& v : layering::Violations(kSourceDir)) ADD_FAILURE() << v;
}

TEST(Layering, TheCheckSeesEveryModule) {
  // A check that reads no files passes vacuously: it must have seen every module's files.
  const std::map<std::string, int> counts = layering::FileCounts(kSourceDir);
  for (const char* module :
       {"common", "deck", "physics", "model", "solve", "analysis", "run", "cli", "ros"}) {
    const auto it = counts.find(module);
    EXPECT_TRUE(it != counts.end() && it->second > 0) << module;
  }
}

TEST(Layering, AWrongIncludeIsReported) {
  using layering::Check;
  EXPECT_EQ(Check("src/solve/force_model.cc", "seadyn/run/session.h"),
            "src/solve/force_model.cc: solve/ includes run/ (seadyn/run/session.h): run/ comes "
            "after solve/ (common → deck → physics → model → solve → analysis → run → {cli, ros})");
  EXPECT_EQ(
      Check("include/seadyn/physics/drag.h", "seadyn/model/model.h"),
      "include/seadyn/physics/drag.h: physics/ includes model/ (seadyn/model/model.h): model/ "
      "comes after physics/ (common → deck → physics → model → solve → analysis → run → "
      "{cli, ros})");
  EXPECT_EQ(Check("src/solve/stepper.cc", "seadyn/deck/sao_records.h"),
            "src/solve/stepper.cc: solve/ includes deck/ (seadyn/deck/sao_records.h): only the "
            "builders in model/ and the modules above solve/ read the deck");
  EXPECT_EQ(Check("src/ros/node.cc", "seadyn/cli/main.h"),
            "src/ros/node.cc: ros/ includes cli/ (seadyn/cli/main.h): cli/ and ros/ do not include "
            "each other");
  EXPECT_EQ(Check("src/model/model.cc", "ros/ros.h"),
            "src/model/model.cc: model/ includes a ROS header (ros/ros.h): only ros/ does");
  EXPECT_EQ(Check("src/model/builder.cc", "seadyn/deck/reader.h"), "");
  EXPECT_EQ(Check("src/run/session.cc", "seadyn/deck/reader.h"), "");
  EXPECT_EQ(Check("src/ros/node.cc", "seadyn/RunMode.h"), "");
  EXPECT_EQ(Check("src/solve/stepper.cc", "Eigen/Core"), "");
}

}  // namespace
}  // namespace seadyn
