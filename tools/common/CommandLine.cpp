#include "common/CommandLine.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "camctl/Error.h"

namespace camctl::cli {

namespace {

std::string quoted(std::string_view text) {
  std::string result("'");
  result += text;
  result += '\'';
  return result;
}

[[noreturn]] void failOption(std::string_view option, std::string_view what) {
  std::string message("option ");
  message += quoted(option);
  message += ' ';
  message += what;
  throw camctl::Error(message);
}

}  // namespace

bool CommandLine::next() {
  if (++_index >= _argc) return false;
  _argument = _argv[_index];
  _inlineValue.reset();
  if (!_optionsEnded && _argument == "--") {
    _optionsEnded = true;
    return next();
  }
  _positional = _optionsEnded || _argument.size() < 2 || _argument[0] != '-';
  _name = _positional ? std::string_view() : _argument;
  if (!_positional)
    if (const auto equals = _argument.find('='); equals != std::string_view::npos) {
      _name = _argument.substr(0, equals);
      _inlineValue = _argument.substr(equals + 1);
    }
  return true;
}

std::string_view CommandLine::value() {
  if (_inlineValue) return *_inlineValue;
  // A following option is a forgotten value; values with one dash ("--eye -5,0,0") are
  // fine, except the short options every tool has.
  const std::string_view following = _index + 1 < _argc ? _argv[_index + 1] : "";
  if (_index + 1 >= _argc || following.starts_with("--") || following == "-o" || following == "-h")
    failOption(_name, "needs a value");
  return _argv[++_index];
}

std::string CommandLine::text() {
  const std::string_view v = value();
  if (v.empty()) failOption(_name, "needs a non-empty value");
  return std::string(v);
}

bool CommandLine::flag() const {
  if (_inlineValue) failOption(_name, "takes no value");
  return true;
}

void CommandLine::unknown() const {
  std::string message("unknown option ");
  message += quoted(_argument);
  message += " (see --help)";
  throw camctl::Error(message);
}

void badValue(std::string_view option, std::string_view text, std::string_view why) {
  std::string message("option ");
  message += quoted(option);
  message += ": bad value ";
  message += quoted(text);
  message += " (";
  message += why;
  message += ')';
  throw camctl::Error(message);
}

long long parseInteger(std::string_view option, std::string_view text, long long min,
                       long long max) {
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty() || value < min ||
      value > max)
    badValue(option, text,
             "expected a whole number " + std::to_string(min) + ".." + std::to_string(max));
  return value;
}

double parseNumber(std::string_view option, std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty() ||
      !std::isfinite(value))
    badValue(option, text, "expected a finite number");
  return value;
}

double parseNumber(std::string_view option, std::string_view text, double min, double max) {
  const double value = parseNumber(option, text);
  if (value < min || value > max) {
    char range[96];
    std::snprintf(range, sizeof range, "expected a number in [%g, %g]", min, max);
    badValue(option, text, range);
  }
  return value;
}

std::vector<double> parseNumberList(std::string_view option, std::string_view text) {
  std::vector<double> values;
  std::string_view rest = text;
  while (true) {
    const auto comma = rest.find(',');
    double value = 0.0;
    const std::string_view item = rest.substr(0, comma);
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (error != std::errc() || end != item.data() + item.size() || item.empty() ||
        !std::isfinite(value))
      badValue(option, text, "expected comma-separated finite numbers");
    values.push_back(value);
    if (comma == std::string_view::npos) return values;
    rest = rest.substr(comma + 1);
  }
}

std::string_view parseChoice(std::string_view option, std::string_view text,
                             std::initializer_list<std::string_view> choices) {
  if (std::find(choices.begin(), choices.end(), text) != choices.end()) return text;
  std::string expected("expected one of");
  for (const std::string_view choice : choices) {
    expected += ' ';
    expected += choice;
  }
  badValue(option, text, expected);
}

int runTool(std::string_view tool, const std::function<int()>& body) {
  auto fail = [&](std::string message) {
    std::replace(message.begin(), message.end(), '\n', ' ');  // always exactly one line
    std::fprintf(stderr, "%.*s: %s\n", static_cast<int>(tool.size()), tool.data(), message.c_str());
    return 2;
  };
  try {
    return body();
  } catch (const camctl::Error& error) {
    return fail(error.what());
  } catch (const std::exception& error) {
    return fail(error.what());
  }
}

}  // namespace camctl::cli
