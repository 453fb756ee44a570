// common/CliApp: CLI11 with the camctl conventions — the forms a value may take, the
// camctl wording of every parse problem, -h/--help as a flag, and subcommands.
#include "common/CliApp.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "camctl/Error.h"

namespace {

using camctl::cli::CliApp;

struct Parsed {
  std::string value, text;
  bool flag = false;
  std::vector<std::string> positionals;
  bool help = false;
};

// A tool with --value, -o/--out (non-empty), --flag and positionals.
Parsed parse(std::vector<const char*> args) {
  args.insert(args.begin(), "tool");
  Parsed parsed;
  CliApp app("tool", "a test tool");
  app.add_option("--value", parsed.value);
  CliApp::addText(app, "-o,--out", parsed.text, "a file");
  app.add_flag("--flag", parsed.flag);
  app.add_option("ARGS", parsed.positionals);
  app.parseArguments(static_cast<int>(args.size()), args.data());
  parsed.help = app.helpRequested();
  return parsed;
}

std::string errorOf(std::vector<const char*> args) {
  try {
    parse(std::move(args));
  } catch (const camctl::Error& e) {
    return e.what();
  }
  return "<accepted>";
}

}  // namespace

TEST(CliApp, ValuesInlineOrNextAndTheLastOneWins) {
  EXPECT_EQ(parse({"--value", "a"}).value, "a");
  EXPECT_EQ(parse({"--value=a=b"}).value, "a=b");
  EXPECT_EQ(parse({"--value", "-5,0,0"}).value, "-5,0,0");  // one dash and a digit: a value
  EXPECT_EQ(parse({"--value", "a", "--value", "b"}).value, "b");
  EXPECT_EQ(parse({"-o", "x.png"}).text, "x.png");
  EXPECT_TRUE(parse({"--flag"}).flag);
  const Parsed mixed = parse({"p1", "--flag", "p2", "--", "--p3", "-o"});
  EXPECT_EQ(mixed.positionals, (std::vector<std::string>{"p1", "p2", "--p3", "-o"}));
}

TEST(CliApp, ProblemsAreOneCamctlErrorNamingTheOption) {
  EXPECT_EQ(errorOf({"--bogus"}), "unknown option '--bogus' (see --help)");
  EXPECT_EQ(errorOf({"--bogus=3"}), "unknown option '--bogus' (see --help)");
  EXPECT_EQ(errorOf({"--value"}), "option '--value' needs a value");
  // A forgotten value is not a value called "--flag" or "-o".
  EXPECT_EQ(errorOf({"--value", "--flag"}), "option '--value' needs a value");
  EXPECT_EQ(errorOf({"--out", "--value", "x"}), "option '--out' needs a value");
  EXPECT_EQ(errorOf({"--value", "-o", "x"}), "option '--value' needs a value");
  EXPECT_EQ(errorOf({"--flag=yes"}), "option '--flag' takes no value");
  EXPECT_EQ(errorOf({"--out", ""}), "option '--out' needs a non-empty value");
}

TEST(CliApp, HelpIsAFlagThatSkipsTheChecks) {
  EXPECT_TRUE(parse({"--help"}).help);
  EXPECT_TRUE(parse({"-h", "--bogus"}).help);
  EXPECT_FALSE(parse({}).help);
  CliApp app("tool", "a test tool");
  EXPECT_NE(app.help().find("-h,--help"), std::string::npos);
}

TEST(CliApp, SubcommandsKeepTheConventions) {
  CliApp app("tool", "a test tool");
  CLI::App* run = app.add_subcommand("run", "runs");
  CliApp::applyConventions(*run);
  run->fallthrough();
  std::string value;
  bool flag = false;
  run->add_option("--value", value);
  run->add_flag("--flag", flag);
  const std::vector<const char*> good = {"tool", "run", "--value", "3", "--flag"};
  app.parseArguments(static_cast<int>(good.size()), good.data());
  EXPECT_EQ(value, "3");
  EXPECT_TRUE(flag);
  EXPECT_EQ(app.get_subcommands().front(), run);

  CliApp other("tool", "a test tool");
  CLI::App* sub = other.add_subcommand("run", "runs");
  CliApp::applyConventions(*sub);
  sub->fallthrough();
  bool subFlag = false;
  sub->add_flag("--flag", subFlag);
  const std::vector<const char*> bad = {"tool", "run", "--flag=1"};
  try {
    other.parseArguments(static_cast<int>(bad.size()), bad.data());
    FAIL() << "accepted";
  } catch (const camctl::Error& e) {
    EXPECT_STREQ(e.what(), "option '--flag' takes no value");
  }
}

// A converted value (addValue) is checked while CLI11 parses: an option given as its
// value is a missing value, not a bad number; a bad number names the option and the text.
TEST(CliApp, ConvertedValuesNameTheOptionAndTellAMissingValueFromABadOne) {
  auto errorOfNumber = [](std::vector<const char*> args) -> std::string {
    args.insert(args.begin(), "tool");
    float fov = 0.0f;
    std::string card;
    CliApp app("tool", "a test tool");
    CliApp::addValue(app, "--fov", CliApp::number(fov, 1.0, 179.0), "field of view");
    app.add_option("--card", card);
    try {
      app.parseArguments(static_cast<int>(args.size()), args.data());
    } catch (const camctl::Error& e) {
      return e.what();
    }
    return "<accepted " + std::to_string(fov) + ">";
  };
  EXPECT_EQ(errorOfNumber({"--fov", "--card", "x"}), "option '--fov' needs a value");
  EXPECT_EQ(errorOfNumber({"--fov", "-h"}), "option '--fov' needs a value");
  EXPECT_EQ(errorOfNumber({"--fov", "45"}), "<accepted 45.000000>");
  EXPECT_NE(errorOfNumber({"--fov", "wide"}).find("'--fov'"), std::string::npos);
  EXPECT_NE(errorOfNumber({"--fov", "wide"}).find("wide"), std::string::npos);
  EXPECT_NE(errorOfNumber({"--fov", "200"}).find("'--fov'"), std::string::npos);
}
