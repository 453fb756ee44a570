#include "common/CliApp.h"

#include <algorithm>
#include <iostream>
#include <string_view>
#include <vector>

#include "camctl/Error.h"

namespace camctl::cli {

namespace {

std::string inQuotes(std::string_view text) {
  return std::string("'").append(text).append("'");
}

// CLI11 2.1's messages name the option first ("--size: 1 required TEXT missing", "stats
// was given a disallowed flag override"); they become the camctl wording.
std::string translate(const CLI::ArgumentMismatch& error) {
  const std::string message = error.what();
  if (const auto colon = message.find(": "); colon != std::string::npos &&
                                             message.find(" required ") != std::string::npos &&
                                             message.ends_with(" missing"))
    return "option " + inQuotes(message.substr(0, colon)) + " needs a value";
  static constexpr std::string_view kOverride = " was given a disallowed flag override";
  if (message.ends_with(kOverride)) {
    const std::string name = message.substr(0, message.size() - kOverride.size());
    return "option " + inQuotes((name.size() == 1 ? "-" : "--") + name) + " takes no value";
  }
  return message;
}

// With extras allowed, what CLI11 did not take is ours to report: the first unknown
// option, else the first surplus argument.
void rejectRemaining(const CLI::App& app) {
  std::vector<std::string> rest = app.remaining(true);
  // CLI11 keeps the "--" that ended the options among the extras.
  if (const auto mark = std::find(rest.begin(), rest.end(), "--"); mark != rest.end())
    rest.erase(mark);
  for (const std::string& argument : rest)
    if (argument.size() > 1 && argument[0] == '-')
      throw camctl::Error("unknown option " + inQuotes(argument.substr(0, argument.find('='))) +
                          " (see --help)");
  if (!rest.empty())
    throw camctl::Error("unexpected argument " + inQuotes(rest.front()) + " (see --help)");
}

// CLI11 gives an option its minimum number of values whatever they look like, so a
// forgotten value ("--out --size 64x48") would become a file called "--size"; as before,
// a value that is an option ("--x", "-o", "-h") means the value is missing.
bool isOption(std::string_view value) {
  return (value.size() > 2 && value.starts_with("--")) || value == "-o" || value == "-h";
}

camctl::Error missingValue(const std::string& option) {
  return camctl::Error("option " + inQuotes(option) + " needs a value");
}

void rejectOptionsAsValues(const CLI::App& app) {
  for (const CLI::Option* option : app.get_options()) {
    if (option->get_positional() || option->get_expected_max() == 0) continue;
    for (const std::string& value : option->results())
      if (isOption(value)) throw missingValue(option->get_name());
  }
  for (const CLI::App* sub : app.get_subcommands()) rejectOptionsAsValues(*sub);
}

}  // namespace

CliApp::CliApp(const std::string& name, const std::string& description)
    : CLI::App(description, name) {
  applyConventions(*this);
  get_formatter()->label("Usage", "usage");  // "usage: tool ...", as the camctl tools print it
  add_flag("-h,--help", _help, "print this help and exit");
}

void CliApp::applyConventions(CLI::App& app) {
  app.set_help_flag();
  app.allow_extras();
  app.option_defaults()->disable_flag_override()->multi_option_policy(
      CLI::MultiOptionPolicy::TakeLast);
}

void CliApp::parseArguments(int argc, const char* const* argv) {
  parseOnly(argc, argv);
  if (!_help) rejectExtras();
}

void CliApp::rejectExtras() const {
  rejectRemaining(*this);
}

void CliApp::parseOnly(int argc, const char* const* argv) {
  try {
    parse(argc, argv);
  } catch (const CLI::ArgumentMismatch& error) {
    throw camctl::Error(translate(error));
  } catch (const CLI::ValidationError& error) {
    // "NAME: message"; our validators' messages already name the option.
    const std::string message = error.what();
    throw camctl::Error(message.substr(message.find(": ") + 2));
  } catch (const CLI::ParseError& error) {
    throw camctl::Error(error.what());
  }
  if (!_help) rejectOptionsAsValues(*this);
}

bool CliApp::parseOrPrintHelp(int argc, const char* const* argv) {
  parseArguments(argc, argv);
  if (_help) std::cout << help();
  return !_help;
}

CLI::Option* CliApp::addValue(
    CLI::App& app, const std::string& names,
    std::function<void(const std::string& option, const std::string& text)> set,
    const std::string& description) {
  const std::string option = names.substr(names.rfind(',') + 1);
  return app.add_option_function<std::string>(
      names,
      [option, set](const std::string& text) {
        if (isOption(text)) throw missingValue(option);
        set(option, text);
      },
      description);
}

CLI::Option* CliApp::addText(CLI::App& app, const std::string& name, std::string& target,
                             const std::string& description) {
  CLI::Option* option = app.add_option(name, target, description);
  option->check([option](const std::string& value) {
    return value.empty() ? "option " + inQuotes(option->get_name()) + " needs a non-empty value"
                         : std::string();
  });
  return option;
}

}  // namespace camctl::cli
