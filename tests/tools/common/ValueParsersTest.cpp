#include "common/ValueParsers.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "camctl/Error.h"
#include "common/MemoryBudget.h"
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

TEST(ValueParsers, ParseByteSizesWithBinaryUnits) {
  using camctl::cli::parseByteSize;
  EXPECT_EQ(parseByteSize("--max-memory", "4096"), 4096.0);
  EXPECT_EQ(parseByteSize("--max-memory", "512M"), 512.0 * 1024 * 1024);
  EXPECT_EQ(parseByteSize("--max-memory", "1.5g"), 1.5 * 1024 * 1024 * 1024);
  EXPECT_EQ(parseByteSize("--max-memory", "2GiB"), 2.0 * 1024 * 1024 * 1024);
  EXPECT_EQ(parseByteSize("--max-memory", "3kb"), 3.0 * 1024);
  for (const char* bad : {"", "G", "-1G", "0", "0.1", "8Q", "8 G", "nanG", "1e400"})
    EXPECT_THROW(parseByteSize("--max-memory", bad), camctl::Error) << bad;
  try {
    parseByteSize("--max-memory", "lots");
    FAIL();
  } catch (const camctl::Error& e) {
    EXPECT_STREQ(e.what(),
                 "option '--max-memory': bad value 'lots' (expected a size such as 512M or 8G)");
  }
}

TEST(MemoryBudget, RefusesEstimatesAboveTheLimitWithTheAdvice) {
  using camctl::cli::MemoryBudget;
  EXPECT_GT(MemoryBudget::machineDefault(), 0.0);
  EXPECT_EQ(MemoryBudget::limit(), MemoryBudget::machineDefault());
  EXPECT_EQ(MemoryBudget::format(1.5 * 1024 * 1024 * 1024), "1.5 GiB");
  EXPECT_EQ(MemoryBudget::format(310.0 * 1024 * 1024), "310 MiB");
  EXPECT_EQ(MemoryBudget::format(100.0), "100 bytes");
  const double saved = MemoryBudget::limit();
  MemoryBudget::setLimit(1024.0 * 1024.0);
  EXPECT_NO_THROW(MemoryBudget::require(1024.0 * 1024.0, "a frame", "choose a smaller --size"));
  try {
    MemoryBudget::require(3.0 * 1024 * 1024, "a frame", "choose a smaller --size");
    FAIL();
  } catch (const camctl::Error& e) {
    EXPECT_STREQ(e.what(),
                 "a frame would need about 3.0 MiB, more than the memory limit of 1.0 MiB; "
                 "choose a smaller --size or raise the limit with --max-memory");
  }
  MemoryBudget::setLimit(saved);
}

TEST(RunTool, TurnsErrorsIntoExitStatusTwo) {
  EXPECT_EQ(camctl::cli::runTool("t", [] { return 0; }), 0);
  EXPECT_EQ(camctl::cli::runTool("t", []() -> int { throw camctl::Error("bad\ninput"); }), 2);
}

}  // namespace
