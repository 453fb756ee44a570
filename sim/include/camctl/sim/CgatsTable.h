#pragma once
// A minimal reader for CGATS.17 text files (the ".cie", ".ti2", ".ti3" files of ArgyllCMS,
// e.g. Debian's argyll-ref /usr/share/color/argyll/ref/ColorChecker.cie): a file
// identifier line, keyword lines (`DESCRIPTOR "..."`, `KEYWORD "SAMPLE_LOC"`), one
// BEGIN_DATA_FORMAT … END_DATA_FORMAT block naming the fields and one BEGIN_DATA …
// END_DATA block of rows, one sample per line, tokens separated by white space, strings
// optionally "quoted". `#` starts a comment. Only the first table of a multi-table file is
// read. Malformed input (no data format, a truncated data block, a row with the wrong
// number of values, a NUMBER_OF_SETS that disagrees with the rows) throws camctl::Error
// naming the file and the line.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace camctl {

class CgatsTable {
 public:
  // Throws camctl::Error for an unreadable or malformed file.
  static CgatsTable read(const std::string& path);
  // `sourceName` names the input in error messages (a path, "<memory>").
  static CgatsTable parse(std::string_view text, const std::string& sourceName);

  const std::string& source() const { return _source; }
  // The identifier of the first line ("CTI3", "IT8.7/2", …).
  const std::string& fileType() const { return _fileType; }
  // The value of a header keyword (quotes removed), if present.
  std::optional<std::string> keyword(std::string_view name) const;

  std::span<const std::string> fields() const { return _fields; }
  std::optional<std::size_t> fieldIndex(std::string_view name) const;
  bool hasField(std::string_view name) const { return fieldIndex(name).has_value(); }

  std::size_t rowCount() const { return _rows.size(); }
  // The line of the file that holds row `row` (1-based), for error messages.
  std::size_t lineOf(std::size_t row) const { return _rowLines.at(row); }
  // The raw value of `field` in `row`; throws camctl::Error for an unknown field.
  const std::string& text(std::size_t row, std::string_view field) const;
  // The value parsed as a finite decimal number; throws camctl::Error naming the file,
  // the line and the field when it is not one.
  double number(std::size_t row, std::string_view field) const;

 private:
  std::string _source;
  std::string _fileType;
  std::vector<std::pair<std::string, std::string>> _keywords;
  std::vector<std::string> _fields;
  std::vector<std::vector<std::string>> _rows;
  std::vector<std::size_t> _rowLines;
};

}  // namespace camctl
