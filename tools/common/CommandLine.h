#pragma once
// The command-line conventions every camctl tool shares: "--opt value" and "--opt=value",
// a forgotten value ("--out --size 64x48") is an error rather than a value called
// "--size", "--" ends the options, numbers are parsed strictly (the whole text, no locale),
// and every problem is one camctl::Error naming the option. runTool() turns such errors
// into the one-line message and exit status 2 of all camctl CLIs.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace camctl::cli {

class CommandLine {
 public:
  CommandLine(int argc, const char* const* argv) : _argc(argc), _argv(argv) {}

  // Advances to the next argument; false at the end.
  bool next();
  // A positional argument (anything not starting with '-', a lone "-", or anything after
  // "--").
  bool positional() const { return _positional; }
  std::string_view argument() const { return _argument; }
  // The option name of the current argument ("--size" of "--size=64x48").
  std::string_view name() const { return _name; }
  bool is(std::string_view name) const { return !_positional && _name == name; }

  // The option's value: inline after '=' or the next argument. Throws if it is missing.
  std::string_view value();
  // A non-empty value, e.g. a file name.
  std::string text();
  // An option without a value; throws for "--flag=x".
  bool flag() const;
  // Throws "unknown option '--x' (see --help)".
  [[noreturn]] void unknown() const;

 private:
  int _argc;
  const char* const* _argv;
  int _index = 0;
  bool _optionsEnded = false;
  bool _positional = false;
  std::string_view _argument, _name;
  std::optional<std::string_view> _inlineValue;
};

// "option '--x': bad value 'y' (why)".
[[noreturn]] void badValue(std::string_view option, std::string_view text, std::string_view why);

// Strict parsers: the whole text is the number, else badValue(). Ranges are inclusive.
long long parseInteger(std::string_view option, std::string_view text, long long min,
                       long long max);
double parseNumber(std::string_view option, std::string_view text);  // finite
double parseNumber(std::string_view option, std::string_view text, double min, double max);
// N finite numbers separated by commas ("x,y,z").
template <std::size_t N>
std::array<double, N> parseNumbers(std::string_view option, std::string_view text);
// Any count ≥ 1 of comma-separated finite numbers.
std::vector<double> parseNumberList(std::string_view option, std::string_view text);
// One of `choices`, else badValue() listing them.
std::string_view parseChoice(std::string_view option, std::string_view text,
                             std::initializer_list<std::string_view> choices);

// Runs `body` (which returns the exit status); a camctl::Error or std::exception becomes
// "tool: message" on one line of stderr and exit status 2.
int runTool(std::string_view tool, const std::function<int()>& body);

}  // namespace camctl::cli

#include "common/CommandLine.inl"
