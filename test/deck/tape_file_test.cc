// Tests of the TFUN code 4 tape files (deck/tape_file.h): the format and every message.

#include "seadyn/deck/tape_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace seadyn::deck {
namespace {

using Errors = std::vector<std::string>;

/// Parses `text` as a tape file "w.tape" with `tapes` columns; the errors it gives.
Errors ParseErrors(const std::string& text, int tapes) {
  TapeFile f;
  Errors errors;
  EXPECT_FALSE(ParseTapeFile(text, "w.tape", tapes, &f, &errors));
  return errors;
}

TEST(TapeFile, BlanksCommasCommentsAndFortranNumbers) {
  const std::string text =
      "# time  heave  surge\n"
      "\n"
      "0      1.5    -2\n"
      "  0.5, .25,   1.E1   # a comment\r\n"
      "1.0\t,\t2.5D-1 , +3\n"
      "   # only a comment\n"
      "2,4,5";  // no newline at the end
  TapeFile f;
  Errors errors;
  ASSERT_TRUE(ParseTapeFile(text, "w.tape", 2, &f, &errors));
  EXPECT_EQ(errors, Errors{});
  EXPECT_EQ(f.path, "w.tape");
  EXPECT_EQ(f.times, (std::vector<double>{0.0, 0.5, 1.0, 2.0}));
  ASSERT_EQ(f.values.size(), 2u);
  EXPECT_EQ(f.values[0], (std::vector<double>{1.5, 0.25, 0.25, 4.0}));
  EXPECT_EQ(f.values[1], (std::vector<double>{-2.0, 10.0, 3.0, 5.0}));
}

TEST(TapeFile, NonNumericAndEmptyFields) {
  EXPECT_EQ(ParseErrors("0 1 2\n1 abc 3\n2 4 inf\n3,,4\n,4 5\n4 5 6,\n", 2),
            (Errors{"w.tape:2:3: expected a number (tape 1), found 'abc'",
                    "w.tape:3:5: expected a number (tape 2), found 'inf'",
                    "w.tape:4:3: expected a number (tape 1), found an empty field",
                    "w.tape:5:1: expected a number (the time), found an empty field",
                    "w.tape:6:7: expected 3 numbers (a time and 2 tape values), found 4"}));
  EXPECT_EQ(ParseErrors("0 1\nt 1\n", 1),
            (Errors{"w.tape:2:1: expected a number (the time), found 't'"}));
}

TEST(TapeFile, TooFewAndTooManyColumns) {
  EXPECT_EQ(ParseErrors("0 1 2\n1   3\n2 4 5 6\n3 1\n", 2),
            (Errors{"w.tape:2:6: expected 3 numbers (a time and 2 tape values), found 2",
                    "w.tape:3:7: expected 3 numbers (a time and 2 tape values), found 4",
                    "w.tape:4:4: expected 3 numbers (a time and 2 tape values), found 2"}));
  EXPECT_EQ(ParseErrors("0\n1 2\n", 1),
            (Errors{"w.tape:1:2: expected 2 numbers (a time and 1 tape value), found 1"}));
}

TEST(TapeFile, TimesMustIncrease) {
  EXPECT_EQ(ParseErrors("0 1\n3 2\n2.5 3\n3.0 4\n# c\n3.5 5\n3.5 6\n", 1),
            (Errors{"w.tape:3:1: the times must increase: '2.5' follows '3' (line 2)",
                    "w.tape:4:1: the times must increase: '3.0' follows '3' (line 2)",
                    "w.tape:7:1: the times must increase: '3.5' follows '3.5' (line 6)"}));
}

TEST(TapeFile, EmptyFileAndOneSample) {
  EXPECT_EQ(ParseErrors("", 2),
            (Errors{"w.tape: the file holds no samples (expected lines of a time and 2 tape "
                    "values)"}));
  EXPECT_EQ(ParseErrors("# nothing\n\n   \n", 1),
            (Errors{"w.tape: the file holds no samples (expected lines of a time and 1 tape "
                    "value)"}));
  EXPECT_EQ(ParseErrors("# one\n  4 1\n", 1),
            (Errors{"w.tape:2:3: the file holds only one sample (at least two are needed)"}));
}

TEST(TapeFile, ManyErrorsAreCut) {
  std::string text;
  for (int i = 0; i < kMaxTapeFileErrors + 3; ++i) text += "x 1\n";
  const Errors errors = ParseErrors(text, 1);
  ASSERT_EQ(errors.size(), static_cast<std::size_t>(kMaxTapeFileErrors + 1));
  EXPECT_EQ(errors.front(), "w.tape:1:1: expected a number (the time), found 'x'");
  EXPECT_EQ(errors[kMaxTapeFileErrors - 1], "w.tape:10:1: expected a number (the time), found 'x'");
  EXPECT_EQ(errors.back(), "w.tape: 3 more errors not reported");
}

class TapeFileReadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        (std::filesystem::path(::testing::TempDir()) / "seadyn_tape_file_test").lexically_normal();
    std::filesystem::create_directories(dir_ / "sub");
    deck_ = (dir_ / "deck.sdn").string();
  }
  std::filesystem::path dir_;
  std::string deck_;
};

TEST_F(TapeFileReadTest, RelativeToTheDeckOrAbsolute) {
  std::ofstream(dir_ / "sub" / "w.tape") << "0 1\n1 3\n";
  TapeFile f;
  Errors errors;
  ASSERT_TRUE(ReadTapeFile("sub/w.tape", deck_, 1, &f, &errors));
  EXPECT_EQ(f.path, (dir_ / "sub" / "w.tape").string());
  EXPECT_EQ(f.values[0], (std::vector<double>{1.0, 3.0}));
  ASSERT_TRUE(ReadTapeFile((dir_ / "sub" / "w.tape").string(), "elsewhere/d.sdn", 1, &f, &errors));
  EXPECT_EQ(f.times, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(errors, Errors{});

  std::ofstream(dir_ / "bad.tape") << "0 1\n1 x\n";
  EXPECT_FALSE(ReadTapeFile("sub/../bad.tape", deck_, 1, &f, &errors));
  EXPECT_EQ(errors,
            (Errors{(dir_ / "bad.tape").string() + ":2:3: expected a number (tape 1), found 'x'"}));
}

TEST_F(TapeFileReadTest, MissingAndUnreadableFiles) {
  TapeFile f;
  Errors errors;
  EXPECT_FALSE(ReadTapeFile("none.tape", deck_, 1, &f, &errors));
  EXPECT_FALSE(ReadTapeFile("sub", deck_, 1, &f, &errors));
  EXPECT_EQ(errors, (Errors{"the tape file 'none.tape' (" + (dir_ / "none.tape").string() +
                                ") does not exist",
                            "cannot read the tape file 'sub' (" + (dir_ / "sub").string() + ")"}));
}

}  // namespace
}  // namespace seadyn::deck
