#pragma once
// A CLI::App (CLI11) with the camctl command-line conventions: "--opt value" and
// "--opt=value", "--" ends the options, a flag takes no value, a repeated option keeps its
// last value, -h/--help is a plain flag (so a tool validates nothing else when it is
// given and prints help() itself, exit 0), and every parse problem — unknown option,
// missing value, extra argument — is one camctl::Error in the camctl wording, which
// runTool() turns into one line on stderr and exit status 2. Values are taken as text and
// converted by the strict parsers of common/ValueParsers.h, so their
// messages name the option and the value.
#include <functional>
#include <limits>
#include <string>
#include <tuple>

#include <CLI/CLI.hpp>

#include "common/ValueParsers.h"

namespace camctl::cli {

class CliApp : public CLI::App {
 public:
  CliApp(const std::string& name, const std::string& description);

  // Parses argv; throws camctl::Error for anything CLI11 or the conventions reject.
  void parseArguments(int argc, const char* const* argv);
  // The same in two steps, for a tool that words some leftovers itself (misplaced options,
  // surplus arguments of a subcommand) before the rest are rejected.
  void parseOnly(int argc, const char* const* argv);
  void rejectExtras() const;
  bool helpRequested() const { return _help; }
  // parseArguments(), then the help on stdout when it was asked for: false means "exit 0".
  bool parseOrPrintHelp(int argc, const char* const* argv);

  // A file name or other text that must not be empty.
  static CLI::Option* addText(CLI::App& app, const std::string& name, std::string& target,
                              const std::string& description);

  // An option whose text `set` converts (with the strict parsers of common/ValueParsers.h)
  // and stores while parsing; `set` gets the option's long name for its messages. A value
  // that is itself an option ("--fov --card x") is reported as a missing value, before
  // `set` would call it a bad one.
  static CLI::Option* addValue(
      CLI::App& app, const std::string& names,
      std::function<void(const std::string& option, const std::string& text)> set,
      const std::string& description);

  // Setters for addValue: a whole number (into any integer type) or a finite number (into
  // float or double) in [min, max], through the strict parsers, so the messages name the
  // option and the value.
  template <class Integer>
  static std::function<void(const std::string&, const std::string&)> integer(Integer& target,
                                                                             long long min,
                                                                             long long max) {
    return [&target, min, max](const std::string& option, const std::string& text) {
      target = static_cast<Integer>(parseInteger(option, text, min, max));
    };
  }
  template <class Real>
  static std::function<void(const std::string&, const std::string&)> number(
      Real& target, double min = -std::numeric_limits<double>::infinity(),
      double max = std::numeric_limits<double>::infinity()) {
    return [&target, min, max](const std::string& option, const std::string& text) {
      target = static_cast<Real>(parseNumber(option, text, min, max));
    };
  }

  // A camera of darktable's white-balance presets, "MAKER/MODEL" (parseMakerModel).
  static std::function<void(const std::string&, const std::string&)> makerModel(
      std::string& maker, std::string& model) {
    return [&maker, &model](const std::string& option, const std::string& text) {
      std::tie(maker, model) = parseMakerModel(option, text);
    };
  }

  // The conventions, also for subcommands (add_subcommand copies only some settings).
  static void applyConventions(CLI::App& app);

 private:
  bool _help = false;
};

}  // namespace camctl::cli
