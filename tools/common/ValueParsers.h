#pragma once
// The strict value parsers of the camctl CLIs: the whole text is the value or it is an
// error — no locale, no trailing characters, inclusive ranges — and every problem is one
// camctl::Error naming the option ("option '--size': bad value 'x' (why)"). CLI11
// (common/CliApp.h) splits the command line; these convert the values.
#include <array>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace camctl::cli {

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
// "MAKER/MODEL", a camera of darktable's white-balance presets: split at the first '/',
// both parts non-empty.
std::pair<std::string, std::string> parseMakerModel(std::string_view option, std::string_view text);
// A size in bytes: a number ≥ 1 with an optional binary unit K, M, G or T (also KB, KiB,
// ...; any case), "8G" = 8 GiB. Returns bytes.
double parseByteSize(std::string_view option, std::string_view text);

}  // namespace camctl::cli

#include "common/ValueParsers.inl"
