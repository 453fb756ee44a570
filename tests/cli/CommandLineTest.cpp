#include "common/CommandLine.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "camctl/Error.h"

namespace {

using camctl::cli::CommandLine;

// Parses argv into "name=value" / "@positional" strings; --flag and --value NAME known.
std::vector<std::string> tokens(std::vector<const char*> args) {
  args.insert(args.begin(), "tool");
  CommandLine line(static_cast<int>(args.size()), args.data());
  std::vector<std::string> out;
  while (line.next()) {
    if (line.positional()) {
      out.push_back(std::string("@").append(line.argument()));
    } else if (line.is("--flag")) {
      line.flag();
      out.push_back("flag");
    } else if (line.is("--value") || line.is("-o")) {
      out.push_back(std::string(line.name()).append("=").append(line.text()));
    } else {
      line.unknown();
    }
  }
  return out;
}

std::string errorOf(std::vector<const char*> args) {
  try {
    tokens(std::move(args));
  } catch (const camctl::Error& e) {
    return e.what();
  }
  return "";
}

TEST(CommandLine, SplitsOptionsValuesAndPositionals) {
  EXPECT_EQ(tokens({"a", "--value", "x", "--value=y", "--flag", "-", "-o", "-5,0", "--", "--flag"}),
            (std::vector<std::string>{"@a", "--value=x", "--value=y", "flag", "@-", "-o=-5,0",
                                      "@--flag"}));
}

TEST(CommandLine, ReportsMissingValuesUnknownOptionsAndValuedFlags) {
  EXPECT_EQ(errorOf({"--value"}), "option '--value' needs a value");
  EXPECT_EQ(errorOf({"--value", "--flag"}), "option '--value' needs a value");
  EXPECT_EQ(errorOf({"--value", "-o"}), "option '--value' needs a value");
  EXPECT_EQ(errorOf({"--value="}), "option '--value' needs a non-empty value");
  EXPECT_EQ(errorOf({"--flag=1"}), "option '--flag' takes no value");
  EXPECT_EQ(errorOf({"--nope"}), "unknown option '--nope' (see --help)");
}

TEST(CommandLine, ParsesNumbersStrictly) {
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

TEST(CommandLine, RunToolTurnsErrorsIntoExitStatusTwo) {
  EXPECT_EQ(camctl::cli::runTool("t", [] { return 0; }), 0);
  EXPECT_EQ(camctl::cli::runTool("t", []() -> int { throw camctl::Error("bad\ninput"); }), 2);
}

}  // namespace
