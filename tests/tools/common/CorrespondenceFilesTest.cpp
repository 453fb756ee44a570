// The correspondence CSV readers (COLORS.csv, PAIRS.csv) on hostile text: one test per
// corruption class, each naming the line and the problem.
#include "common/CorrespondenceFiles.h"

#include <gtest/gtest.h>

#include <string>

#include "camctl/Error.h"

namespace {

using camctl::common::parseColors;
using camctl::common::parsePixelPairs;

template <typename Parse>
std::string errorOf(Parse parse, const std::string& text) {
  try {
    parse(text, "x.csv");
  } catch (const camctl::Error& e) {
    return e.what();
  }
  return "<accepted>";
}

std::string colorsError(const std::string& text) {
  return errorOf([](auto t, auto n) { parseColors(t, n); }, text);
}
std::string pairsError(const std::string& text) {
  return errorOf([](auto t, auto n) { parsePixelPairs(t, n); }, text);
}

}  // namespace

TEST(CorrespondenceFiles, ValidFilesParse) {
  EXPECT_EQ(parseColors("sr,sg,sb,tr,tg,tb\n1,2,3,4,5,6\n# c\n\n7, 8, 9, 10, 11, 12", "c").size(),
            2u);
  EXPECT_EQ(parseColors("sL,sa,sb,tL,ta,tb\n50,0,0,52,-128,128\n", "c").size(), 1u);
  const auto pairs = parsePixelPairs("sx,sy,tx,ty\n1,2,3,4\n", "p");
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].targetY, 4);
  EXPECT_EQ(pairs[0].line, 2);
}

TEST(CorrespondenceFiles, EmptyOrCommentOnlyTextIsNamed) {
  EXPECT_EQ(colorsError(""),
            "x.csv: no correspondences (expected lines sr,sg,sb,tr,tg,tb or, after the header "
            "sL,sa,sb,tL,ta,tb, Lab values)");
  EXPECT_EQ(colorsError("sr,sg,sb,tr,tg,tb\n# nothing\n\n").find("x.csv: no correspondences"), 0u);
  EXPECT_EQ(pairsError(""), "x.csv: no pixel pairs (expected lines sx,sy,tx,ty)");
}

TEST(CorrespondenceFiles, TruncatedLinesNameTheFieldCount) {
  EXPECT_EQ(colorsError("1,2,3,4,5,6\n1,2,3,4,5"),
            "x.csv:2: expected 6 comma-separated values sr,sg,sb,tr,tg,tb, found 5");
  EXPECT_EQ(pairsError("1,2,3,4\n1,2,"),
            "x.csv:2: expected 4 comma-separated values sx,sy,tx,ty, found 3");
  EXPECT_EQ(pairsError("1,2,3,4,5\n"),
            "x.csv:1: expected 4 comma-separated values sx,sy,tx,ty, found 5");
}

TEST(CorrespondenceFiles, WrongHeaderIsNamed) {
  EXPECT_EQ(colorsError("r,g,b,r,g,b\n1,2,3,4,5,6\n").find("x.csv:1: unknown header 'r,g,b,r,g,b'"),
            0u);
}

TEST(CorrespondenceFiles, NanInfAndGarbageNumbersAreRejected) {
  EXPECT_EQ(colorsError("nan,1,1,1,1,1\n"), "x.csv:1: value 1 'nan' is not a finite number");
  EXPECT_EQ(colorsError("1,1,1,1,1,inf\n"), "x.csv:1: value 6 'inf' is not a finite number");
  EXPECT_EQ(colorsError("1,1,1,1,1,1e999\n"), "x.csv:1: value 6 '1e999' is not a finite number");
  EXPECT_EQ(colorsError("1,1,1,1,0x1,1\n"), "x.csv:1: value 5 '0x1' is not a finite number");
  EXPECT_EQ(pairsError("1,2,3,nan\n"), "x.csv:1: value 4 'nan' is not a finite number");
}

TEST(CorrespondenceFiles, NegativeAndOutOfRangeValuesAreRejected) {
  EXPECT_EQ(colorsError("-1,0,0,0,0,0\n"),
            "x.csv:1: value 1 '-1' is outside the sRGB range 0..255");
  EXPECT_EQ(colorsError("0,0,0,0,0,256\n"),
            "x.csv:1: value 6 '256' is outside the sRGB range 0..255");
  EXPECT_EQ(colorsError("sL,sa,sb,tL,ta,tb\n101,0,0,0,0,0\n"),
            "x.csv:2: value 1 '101' is outside the Lab lightness range 0..100");
  EXPECT_EQ(colorsError("sL,sa,sb,tL,ta,tb\n50,0,0,50,0,-129\n"),
            "x.csv:2: value 6 '-129' is outside the Lab a/b range -128..128");
  EXPECT_EQ(pairsError("-1,2,3,4\n"),
            "x.csv:1: value 1 '-1' is not a pixel position (a whole number >= 0)");
  EXPECT_EQ(pairsError("1.5,2,3,4\n"),
            "x.csv:1: value 1 '1.5' is not a pixel position (a whole number >= 0)");
  // Beyond int: rejected, not wrapped to a negative position.
  EXPECT_EQ(pairsError("1,2,3,1e10\n"),
            "x.csv:1: value 4 '1e10' is not a pixel position (a whole number >= 0)");
}

TEST(CorrespondenceFiles, DuplicatesAndConflictsNameTheEarlierLine) {
  EXPECT_EQ(colorsError("1,2,3,4,5,6\n1,2,3,4,5,6\n"), "x.csv:2: duplicates line 1");
  EXPECT_EQ(colorsError("1,2,3,4,5,6\n1,2,3,7,8,9\n"),
            "x.csv:2: conflicts with line 1: the same source color with a different target");
  EXPECT_EQ(pairsError("1,2,3,4\n1,2,5,6\n"),
            "x.csv:2: conflicts with line 1: the same source position with a different target");
}
