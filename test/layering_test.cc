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

// The solvers that still take the deck's SAO records (deck::Sao) instead of a resolved
// subanalysis (doc/known-issues.md). The list only shrinks: a file here that no longer reads the
// deck fails the test until it is taken off.
const std::vector<std::string> kStillReadingTheDeck = {
    "include/seadyn/solve/dynamics.h",
    "include/seadyn/solve/force_model.h",
    "include/seadyn/solve/integrator_context.h",
    "include/seadyn/solve/payout.h",
    "include/seadyn/solve/static_solver.h",
    "include/seadyn/solve/stepper.h",
    "include/seadyn/solve/tsss.h",
    "src/solve/force_model_setup.cc",
    "src/solve/integrator_context.cc",
    "src/solve/payout.cc",
    "src/solve/payout_internal.h",
    "src/solve/payout_reader.cc",
    "src/solve/stepper.cc",
};

bool StillReadingTheDeck(const std::string& violation) {
  for (const std::string& file : kStillReadingTheDeck) {
    if (violation.rfind(file + ":", 0) == 0 &&
        violation.find("read the deck") != std::string::npos) {
      return true;
    }
  }
  return false;
}

TEST(Layering, EveryIncludeFollowsTheModuleOrder) {
  const std::vector<std::string> violations = layering::Violations(kSourceDir);
  for (const std::string& v : violations) {
    if (!StillReadingTheDeck(v)) ADD_FAILURE() << v;
  }
  for (const std::string& file : kStillReadingTheDeck) {
    const bool reads = std::any_of(violations.begin(), violations.end(), [&](const std::string& v) {
      return v.rfind(file + ":", 0) == 0;
    });
    EXPECT_TRUE(reads) << file << " no longer reads the deck: take it off kStillReadingTheDeck";
  }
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
