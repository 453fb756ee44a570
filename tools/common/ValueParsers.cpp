#include "common/ValueParsers.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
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

}  // namespace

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

std::pair<std::string, std::string> parseMakerModel(std::string_view option,
                                                    std::string_view text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos || slash == 0 || slash + 1 == text.size())
    badValue(option, text, "expected MAKER/MODEL");
  return {std::string(text.substr(0, slash)), std::string(text.substr(slash + 1))};
}

double parseByteSize(std::string_view option, std::string_view text) {
  std::size_t unitStart = text.size();
  while (unitStart > 0 && std::isalpha(static_cast<unsigned char>(text[unitStart - 1])))
    --unitStart;
  std::string unit(text.substr(unitStart));
  std::transform(unit.begin(), unit.end(), unit.begin(),
                 [](unsigned char c) { return std::toupper(c); });
  static constexpr std::pair<std::string_view, double> kUnits[] = {
      {"", 1.0},       {"B", 1.0},     {"K", 0x1p10},   {"KB", 0x1p10}, {"KIB", 0x1p10},
      {"M", 0x1p20},   {"MB", 0x1p20}, {"MIB", 0x1p20}, {"G", 0x1p30},  {"GB", 0x1p30},
      {"GIB", 0x1p30}, {"T", 0x1p40},  {"TB", 0x1p40},  {"TIB", 0x1p40}};
  const auto found = std::find_if(std::begin(kUnits), std::end(kUnits),
                                  [&](const auto& u) { return u.first == unit; });
  if (found == std::end(kUnits) || unitStart == 0)
    badValue(option, text, "expected a size such as 512M or 8G");
  const double bytes =
      parseNumber(option, text.substr(0, unitStart), 0.0, std::numeric_limits<double>::max()) *
      found->second;
  if (!(bytes >= 1.0) || !std::isfinite(bytes))
    badValue(option, text, "expected a size such as 512M or 8G");
  return bytes;
}

}  // namespace camctl::cli
