#pragma once
// CLI11 (CLI::App) with the conventions of the camctl CLIs: --help/-h prints CLI11's
// generated help on stdout (exit status 0), and every parse error — an unknown option, a
// missing value, an unexpected argument — becomes one camctl::Error, which runTool()
// (common/CommandLine.h) reports as one line with exit status 2. Values that need more
// than CLI11's conversions go through the strict parsers of common/CommandLine.h.
#include <functional>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "camctl/Error.h"

namespace camctl::cli {

// An option whose text `set` parses (and stores), e.g. with parseInteger(option, text, …);
// `option` is its long name, for the error message.
inline CLI::Option* addValue(
    CLI::App& app, const std::string& names,
    std::function<void(const std::string& option, const std::string& text)> set,
    const std::string& description) {
  const std::string option = names.substr(names.rfind(',') + 1);
  return app.add_option_function<std::string>(
      names, [option, set](const std::string& text) { set(option, text); }, description);
}

// CLI11 takes the next argument as an option's value whatever it is; a following option
// ("--out --size 64x48") is a forgotten value instead. Values with one dash ("-5,0,0") are
// fine, except the short options every tool has.
inline void rejectOptionsAsValues(CLI::App& app) {
  const CLI::Validator notAnOption(
      [](std::string& value) {
        const bool option = value.rfind("--", 0) == 0 || value == "-o" || value == "-h";
        return option ? "needs a value (got the option '" + value + "')" : std::string();
      },
      "", "not an option");
  for (CLI::Option* option : app.get_options()) {
    if (option->nonpositional() && option->get_items_expected_min() > 0) option->check(notAnOption);
  }
}

// Parses argv into `app`'s options; false when the help was asked for (and printed).
// Throws camctl::Error for bad command lines.
inline bool parse(CLI::App& app, int argc, const char* const* argv) {
  app.allow_extras();  // reported below in camctl's words
  rejectOptionsAsValues(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return false;
  } catch (const CLI::ParseError& error) {
    throw Error(error.what());
  }
  for (const std::string& extra : app.remaining()) {
    if (extra.size() > 1 && extra[0] == '-')
      throw Error("unknown option '" + extra + "' (see --help)");
    throw Error("unexpected argument '" + extra + "' (see --help)");
  }
  return true;
}

}  // namespace camctl::cli
