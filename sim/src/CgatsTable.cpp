#include "camctl/sim/CgatsTable.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "camctl/Error.h"

namespace camctl {

namespace {

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& what) {
  std::ostringstream message;
  message << source << ":" << line << ": " << what;
  throw Error(message.str());
}

// Splits one line into tokens: white-space separated, "double quoted" strings kept whole
// (quotes removed), everything from an unquoted # on ignored.
std::vector<std::string> tokenize(std::string_view line, const std::string& source,
                                  std::size_t lineNumber) {
  std::vector<std::string> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
    } else if (c == '#') {
      break;
    } else if (c == '"') {
      const std::size_t end = line.find('"', i + 1);
      if (end == std::string_view::npos) fail(source, lineNumber, "unterminated quoted string");
      tokens.emplace_back(line.substr(i + 1, end - i - 1));
      i = end + 1;
    } else {
      std::size_t end = i;
      while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != '\r' &&
             line[end] != '"') {
        ++end;
      }
      tokens.emplace_back(line.substr(i, end - i));
      i = end;
    }
  }
  return tokens;
}

std::optional<std::size_t> parseCount(const std::string& token) {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return value;
}

}  // namespace

CgatsTable CgatsTable::read(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error(path + ": cannot open the CGATS file");
  std::ostringstream contents;
  contents << file.rdbuf();
  if (file.bad()) throw Error(path + ": reading the CGATS file failed");
  return parse(contents.str(), path);
}

CgatsTable CgatsTable::parse(std::string_view text, const std::string& sourceName) {
  CgatsTable table;
  table._source = sourceName;
  enum class State { Header, Format, Data, Done } state = State::Header;
  std::optional<std::size_t> declaredFields;
  std::optional<std::size_t> declaredSets;
  std::size_t declaredSetsLine = 0;
  std::size_t lineNumber = 0;
  std::size_t formatLine = 0;
  std::size_t dataLine = 0;
  std::size_t position = 0;
  while (position <= text.size() && state != State::Done) {
    std::size_t end = text.find('\n', position);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(position, end - position);
    position = end + 1;
    ++lineNumber;
    const std::vector<std::string> tokens = tokenize(line, sourceName, lineNumber);
    if (tokens.empty()) {
      if (end == text.size()) break;
      continue;
    }
    const std::string& head = tokens.front();
    switch (state) {
      case State::Header:
        if (table._fileType.empty()) {
          table._fileType = head;
        } else if (head == "BEGIN_DATA_FORMAT") {
          state = State::Format;
          formatLine = lineNumber;
          table._fields.assign(tokens.begin() + 1, tokens.end());
        } else if (head == "BEGIN_DATA") {
          if (table._fields.empty()) {
            fail(sourceName, lineNumber, "BEGIN_DATA before any BEGIN_DATA_FORMAT");
          }
          state = State::Data;
          dataLine = lineNumber;
        } else if (head == "NUMBER_OF_FIELDS" || head == "NUMBER_OF_SETS") {
          const std::optional<std::size_t> count =
              tokens.size() == 2 ? parseCount(tokens[1]) : std::nullopt;
          if (!count) fail(sourceName, lineNumber, head + " needs one non-negative integer");
          if (head == "NUMBER_OF_FIELDS") {
            declaredFields = count;
          } else {
            declaredSets = count;
            declaredSetsLine = lineNumber;
          }
        } else {
          std::string value;
          for (std::size_t t = 1; t < tokens.size(); ++t) {
            if (t > 1) value += ' ';
            value += tokens[t];
          }
          table._keywords.emplace_back(head, std::move(value));
        }
        break;
      case State::Format:
        if (head == "END_DATA_FORMAT") {
          state = State::Header;
          if (table._fields.empty()) fail(sourceName, formatLine, "empty data format");
          if (declaredFields && *declaredFields != table._fields.size()) {
            std::ostringstream what;
            what << "NUMBER_OF_FIELDS is " << *declaredFields << " but the data format names "
                 << table._fields.size() << " fields";
            fail(sourceName, lineNumber, what.str());
          }
        } else {
          table._fields.insert(table._fields.end(), tokens.begin(), tokens.end());
        }
        break;
      case State::Data:
        if (head == "END_DATA") {
          state = State::Done;
        } else {
          if (tokens.size() != table._fields.size()) {
            std::ostringstream what;
            what << "a data row holds " << tokens.size() << " values, the format names "
                 << table._fields.size() << " fields";
            fail(sourceName, lineNumber, what.str());
          }
          table._rows.push_back(tokens);
          table._rowLines.push_back(lineNumber);
        }
        break;
      case State::Done:
        break;
    }
  }
  if (table._fileType.empty()) fail(sourceName, lineNumber, "empty file: not a CGATS file");
  if (state == State::Format) {
    fail(sourceName, formatLine, "BEGIN_DATA_FORMAT without END_DATA_FORMAT (file truncated?)");
  }
  if (state == State::Data) {
    fail(sourceName, dataLine, "BEGIN_DATA without END_DATA (file truncated?)");
  }
  if (state != State::Done) fail(sourceName, lineNumber, "no BEGIN_DATA … END_DATA block");
  if (declaredSets && *declaredSets != table._rows.size()) {
    std::ostringstream what;
    what << "NUMBER_OF_SETS is " << *declaredSets << " but the data block holds "
         << table._rows.size() << " rows";
    fail(sourceName, declaredSetsLine, what.str());
  }
  return table;
}

std::optional<std::string> CgatsTable::keyword(std::string_view name) const {
  for (const auto& [key, value] : _keywords) {
    if (key == name) return value;
  }
  return std::nullopt;
}

std::optional<std::size_t> CgatsTable::fieldIndex(std::string_view name) const {
  for (std::size_t i = 0; i < _fields.size(); ++i) {
    if (_fields[i] == name) return i;
  }
  return std::nullopt;
}

const std::string& CgatsTable::text(std::size_t row, std::string_view field) const {
  const std::optional<std::size_t> index = fieldIndex(field);
  if (!index) {
    std::string what = _source;
    what += ": the data format has no field ";
    what += field;
    throw Error(what);
  }
  return _rows.at(row)[*index];
}

double CgatsTable::number(std::size_t row, std::string_view field) const {
  const std::string& value = text(row, field);
  double result = 0.0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), result);
  if (error != std::errc() || end != value.data() + value.size() || !std::isfinite(result)) {
    std::ostringstream what;
    what << field << " is \"" << value << "\", not a finite number";
    fail(_source, _rowLines.at(row), what.str());
  }
  return result;
}

}  // namespace camctl
