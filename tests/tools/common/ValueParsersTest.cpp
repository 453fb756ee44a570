#include "common/ValueParsers.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "camctl/Error.h"
#include "common/RunTool.h"

namespace {

TEST(ValueParsers, ParseNumbersStrictly) {
  using namespace camctl::cli;
  EXPECT_EQ(parseInteger("--n", "12", 1, 20), 12);
  EXPECT_THROW(parseInteger("--n", "12abc", 1, 20), camctl::Error);
  EXPECT_THROW(parseInteger("--n", "1.5", 1, 20), camctl::Error);
  EXPECT_THROW(parseInteger("--n", "21", 1, 20), camctl::Error);
  EXPECT_THROW(parseInteger("--n", " 3", 1, 20), camctl::Error);
  EXPECT_DOUBLE_EQ(parseNumber("--x", "-2.5e1"), -25.0);
  EXPECT_THROW(parseNumber("--x", "nan"), camctl::Error);
  EXPECT_THROW(parseNumber("--x", "inf"), camctl::Error);
  EXPECT_THROW(parseNumber("--x", "0.5", 1.0, 2.0), camctl::Error);
  const auto v = parseNumbers<3>("--eye", "1,-2,3.5");
  EXPECT_EQ(v[0], 1.0);
  EXPECT_EQ(v[1], -2.0);
  EXPECT_EQ(v[2], 3.5);
  EXPECT_THROW(parseNumbers<3>("--eye", "1,2"), camctl::Error);
  EXPECT_THROW(parseNumbers<3>("--eye", "1,2,3,4"), camctl::Error);
  EXPECT_THROW(parseNumbers<3>("--eye", "1,,3"), camctl::Error);
  EXPECT_EQ(parseChoice("--mode", "b", {"a", "b"}), "b");
  try {
    parseChoice("--mode", "c", {"a", "b"});
    FAIL();
  } catch (const camctl::Error& e) {
    EXPECT_STREQ(e.what(), "option '--mode': bad value 'c' (expected one of a b)");
  }
}

TEST(RunTool, TurnsErrorsIntoExitStatusTwo) {
  EXPECT_EQ(camctl::cli::runTool("t", [] { return 0; }), 0);
  EXPECT_EQ(camctl::cli::runTool("t", []() -> int { throw camctl::Error("bad\ninput"); }), 2);
}

}  // namespace
