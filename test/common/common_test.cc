// Tests of the shared helpers: number formatting and the invariant macro.

#include <gtest/gtest.h>

#include <limits>

#include "seadyn/common/demand.h"
#include "seadyn/common/format.h"
#include "seadyn/common/text.h"

namespace seadyn::common {
namespace {

TEST(Format, FormatGIsPrintfsG) {
  EXPECT_EQ(FormatG(0.001), "0.001");
  EXPECT_EQ(FormatG(1500000.0), "1.5e+06");
  EXPECT_EQ(FormatG(1.0 / 3.0), "0.333333");
  EXPECT_EQ(FormatG(1.0 / 3.0, 10), "0.3333333333");
  EXPECT_EQ(FormatG(2.0, 12), "2");
  EXPECT_EQ(FormatG(-0.0), "-0");
  EXPECT_EQ(FormatGNoNegativeZero(-0.0), "0");
  EXPECT_EQ(FormatGNoNegativeZero(-2.5), "-2.5");
  EXPECT_EQ(FormatG(std::numeric_limits<double>::infinity()), "inf");
}

TEST(Text, UpperAndTrim) {
  EXPECT_EQ(Upper("Elem12x"), "ELEM12X");
  EXPECT_EQ(Trim("  a b \t\n"), "a b");
  EXPECT_EQ(Trim(" \t "), "");
}

TEST(Demand, HoldsSilently) { SEADYN_DEMAND(1 + 1 == 2); }

TEST(DemandDeathTest, AbortsNamingTheCondition) {
  const int nodes = 3;
  EXPECT_DEATH(SEADYN_DEMAND(nodes > 4), "internal error: `nodes > 4` failed at .*common_test.cc");
}

}  // namespace
}  // namespace seadyn::common
