#include "camctl/color/CubeFile.h"

#include <array>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <system_error>
#include <thread>
#include <vector>

#include "camctl/AtomicOutput.h"
#include "camctl/Error.h"

namespace camctl {

namespace {

// Shortest fixed-point text that reads back to the same value (no exponent: some .cube
// readers do not accept one).
template <typename Real>
void appendNumber(std::string& text, Real value) {
  std::array<char, 400> buffer;
  const auto [end, error] =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::fixed);
  if (error != std::errc()) throw Error("writing a .cube file: cannot format a table value");
  text.append(buffer.data(), end);
}

// Table entries are floats; the domain is kept in double so that it round-trips exactly.
template <typename Vector>
void appendTriple(std::string& text, const Vector& values) {
  for (int c = 0; c < 3; ++c) {
    if (c > 0) text.push_back(' ');
    appendNumber(text, values[c]);
  }
  text.push_back('\n');
}

// 'text' (built by appending: GCC 12 warns falsely on "'" + std::string).
std::string singleQuoted(std::string_view text) {
  std::string result;
  result.reserve(text.size() + 2);
  result.push_back('\'');
  result.append(text);
  result.push_back('\'');
  return result;
}

std::string_view trim(std::string_view text) {
  const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f'; };
  while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
  return text;
}

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t position = 0;
  while (position < line.size()) {
    while (position < line.size() && (line[position] == ' ' || line[position] == '\t')) ++position;
    const std::size_t start = position;
    while (position < line.size() && line[position] != ' ' && line[position] != '\t') ++position;
    if (position > start) words.push_back(line.substr(start, position - start));
  }
  return words;
}

// Reports "name:line: message".
class CubeParser {
 public:
  CubeParser(std::string_view text, std::string_view sourceName)
      : _text(text), _sourceName(sourceName) {}

  ColorLut3d parse() {
    std::optional<int> size;
    Eigen::Vector3d domainMin = Eigen::Vector3d::Zero();
    Eigen::Vector3d domainMax = Eigen::Vector3d::Ones();
    bool haveDomainMin = false, haveDomainMax = false, haveInputRange = false;
    std::optional<ColorLut3d> lut;
    std::size_t rows = 0;

    std::size_t position = 0;
    while (position <= _text.size()) {
      const std::size_t newline = _text.find('\n', position);
      const std::size_t end = newline == std::string_view::npos ? _text.size() : newline;
      const std::string_view line = trim(_text.substr(position, end - position));
      position = end + 1;
      ++_lineNumber;
      if (line.empty() || line.front() == '#') continue;

      const std::vector<std::string_view> words = splitWords(line);
      const std::string_view keyword = words.front();
      if (startsNumber(keyword)) {
        if (!size) fail("table data before LUT_3D_SIZE");
        if (!lut) lut.emplace(makeLut(*size, domainMin, domainMax));
        if (words.size() != 3) {
          fail("a table line needs exactly 3 numbers, got " + std::to_string(words.size()) +
               " fields");
        }
        if (rows >= lut->nodeCount()) {
          fail("more table lines than LUT_3D_SIZE " + std::to_string(*size) + " allows (" +
               std::to_string(lut->nodeCount()) + ")");
        }
        Eigen::Vector3f value;
        for (int c = 0; c < 3; ++c) value[c] = parseNumber(words[c]);
        const int n = *size;
        const int r = static_cast<int>(rows % n);
        const int g = static_cast<int>((rows / n) % n);
        const int b = static_cast<int>(rows / (static_cast<std::size_t>(n) * n));
        lut->setNode(r, g, b, value);
        ++rows;
        continue;
      }

      if (lut) fail("keyword " + singleQuoted(keyword) + " after the table data");
      if (keyword == "TITLE") {
        continue;  // free text, not needed for the table
      } else if (keyword == "LUT_3D_SIZE") {
        if (size) fail("LUT_3D_SIZE given twice");
        expectArguments(words, 1);
        const double value = parseNumber(words[1]);
        if (value != std::floor(value) || value < ColorLut3d::kMinimumSize ||
            value > ColorLut3d::kMaximumSize) {
          fail("LUT_3D_SIZE must be an integer in [" + std::to_string(ColorLut3d::kMinimumSize) +
               ", " + std::to_string(ColorLut3d::kMaximumSize) + "], got '" +
               std::string(words[1]) + "'");
        }
        size = static_cast<int>(value);
      } else if (keyword == "LUT_1D_SIZE") {
        fail("1D LUTs (LUT_1D_SIZE) are not supported, only 3D LUTs");
      } else if (keyword == "DOMAIN_MIN" || keyword == "DOMAIN_MAX") {
        const bool isMin = keyword == "DOMAIN_MIN";
        if ((isMin ? haveDomainMin : haveDomainMax) || haveInputRange) {
          fail(std::string(keyword) + " given twice");
        }
        expectArguments(words, 3);
        Eigen::Vector3d& domain = isMin ? domainMin : domainMax;
        for (int c = 0; c < 3; ++c) domain[c] = parseNumber<double>(words[c + 1]);
        (isMin ? haveDomainMin : haveDomainMax) = true;
      } else if (keyword == "LUT_3D_INPUT_RANGE") {
        if (haveInputRange || haveDomainMin || haveDomainMax) fail("the domain is given twice");
        expectArguments(words, 2);
        domainMin.setConstant(parseNumber<double>(words[1]));
        domainMax.setConstant(parseNumber<double>(words[2]));
        haveInputRange = true;
      } else {
        fail("unknown keyword " + singleQuoted(keyword));
      }
    }

    if (!size) fail("no LUT_3D_SIZE: not a 3D .cube LUT", /*withLine=*/false);
    if (!lut) lut.emplace(makeLut(*size, domainMin, domainMax));
    if (rows != lut->nodeCount()) {
      fail("truncated: the table has " + std::to_string(rows) + " lines, LUT_3D_SIZE " +
               std::to_string(*size) + " needs " + std::to_string(lut->nodeCount()),
           /*withLine=*/false);
    }
    return std::move(*lut);
  }

 private:
  [[noreturn]] void fail(const std::string& message, bool withLine = true) const {
    std::ostringstream text;
    text << "malformed .cube file " << _sourceName;
    if (withLine) text << ":" << _lineNumber;
    text << ": " << message;
    throw Error(text.str());
  }

  // Data lines start with a number; "nan" and "inf" count too, to be rejected as such.
  static bool startsNumber(std::string_view word) {
    const char c = word.front();
    if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.') return true;
    std::string lower;
    for (char letter : word.substr(0, 3)) lower.push_back(static_cast<char>(std::tolower(letter)));
    return lower == "nan" || lower == "inf";
  }

  void expectArguments(const std::vector<std::string_view>& words, std::size_t count) const {
    if (words.size() != count + 1) {
      fail(std::string(words.front()) + " needs " + std::to_string(count) + " value(s), got " +
           std::to_string(words.size() - 1));
    }
  }

  template <typename Real = float>
  Real parseNumber(std::string_view word) const {
    std::string_view digits = word;
    if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);
    Real value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value)) {
      fail(singleQuoted(word) + " is not a finite number");
    }
    return value;
  }

  ColorLut3d makeLut(int size, const Eigen::Vector3d& domainMin,
                     const Eigen::Vector3d& domainMax) const {
    if (!(domainMin.array() < domainMax.array()).all()) {
      std::ostringstream message;
      message << "DOMAIN_MIN (" << domainMin.transpose() << ") must lie below DOMAIN_MAX ("
              << domainMax.transpose() << ") in every channel";
      fail(message.str());
    }
    // Fail before allocating: a 20-byte file may declare a 256³ table (200 MB).
    const std::size_t nodes = static_cast<std::size_t>(size) * size * size;
    if (nodes > (_text.size() + 1) / kShortestLine) {
      fail("truncated: LUT_3D_SIZE " + std::to_string(size) + " needs " + std::to_string(nodes) +
               " table lines, more than the " + std::to_string(_text.size()) +
               " bytes of the text hold",
           /*withLine=*/false);
    }
    return ColorLut3d(size, domainMin, domainMax);
  }

  static constexpr std::size_t kShortestLine = 6;  // "0 0 0\n"

  std::string_view _text;
  std::string_view _sourceName;
  std::size_t _lineNumber = 0;
};

}  // namespace

std::string formatCube(const ColorLut3d& lut, std::string_view title) {
  std::string text;
  text.reserve(lut.nodeCount() * 30 + 256);
  text += "# 3D LUT written by camctl\n";
  if (!title.empty()) {
    text += "TITLE \"";
    for (char c : title) {
      if (c != '"' && c != '\n' && c != '\r') text.push_back(c);
    }
    text += "\"\n";
  }
  text += "LUT_3D_SIZE " + std::to_string(lut.size()) + "\n";
  text += "DOMAIN_MIN ";
  appendTriple(text, lut.domainMin());
  text += "DOMAIN_MAX ";
  appendTriple(text, lut.domainMax());
  for (std::size_t i = 0; i < lut.nodeCount(); ++i) appendTriple(text, lut.node(i));
  return text;
}

ColorLut3d parseCube(std::string_view text, std::string_view sourceName) {
  return CubeParser(text, sourceName).parse();
}

void writeCubeFile(const std::filesystem::path& path, const ColorLut3d& lut,
                   std::string_view title) {
  const std::string text = formatCube(lut, title);
  AtomicOutput output(path, ".cube file");
  output.write(text);
  output.commit();
}

ColorLut3d readCubeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read .cube file '" + path.string() + "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw Error("cannot read .cube file '" + path.string() + "': read error");
  return parseCube(buffer.str(), singleQuoted(path.string()));
}

}  // namespace camctl
