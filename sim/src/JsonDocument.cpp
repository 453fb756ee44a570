#include "JsonDocument.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "camctl/Error.h"

namespace camctl {

namespace {

using Json = nlohmann::json;

// An iterator over the text that stores in *read the offset of each character the parser
// takes, so that a parser callback knows where in the text the parser is.
class TrackingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  TrackingIterator(const std::string& text, std::size_t at, std::size_t* read)
      : _text(&text), _at(at), _read(read) {}
  reference operator*() const {
    *_read = _at;
    return (*_text)[_at];
  }
  TrackingIterator& operator++() {
    ++_at;
    return *this;
  }
  TrackingIterator operator++(int) {
    TrackingIterator before = *this;
    ++_at;
    return before;
  }
  bool operator==(const TrackingIterator& other) const { return _at == other._at; }

 private:
  const std::string* _text;
  std::size_t _at;
  std::size_t* _read;
};

std::vector<std::string> tokensOf(Json::json_pointer at) {
  std::vector<std::string> tokens;
  for (; !at.empty(); at.pop_back()) tokens.insert(tokens.begin(), at.back());
  return tokens;
}

}  // namespace

JsonDocument::JsonDocument(std::string text, std::string sourceName)
    : _text(std::move(text)), _source(std::move(sourceName)) {
  try {
    _root = Json::parse(_text);
  } catch (const Json::parse_error& error) {
    // what(): "[json.exception.parse_error.101] parse error at line 1, column 9: detail".
    std::string detail = error.what();
    if (const std::size_t colon = detail.find(": "); colon != std::string::npos)
      detail.erase(0, colon + 2);
    const bool truncated = error.byte > _text.size();
    std::ostringstream message;
    message << _source << ":" << lineOfOffset(error.byte > 0 ? error.byte - 1 : 0) << ": "
            << (truncated ? "truncated JSON: " : "invalid JSON: ") << detail;
    throw Error(message.str());
  } catch (const Json::out_of_range& error) {
    // A number beyond the double range ("1e999", error 406): what() quotes it, which is
    // how its line is found.
    const std::string detail = error.what();
    const std::size_t open = detail.find('\''), close = detail.rfind('\'');
    const std::size_t at =
        open < close ? _text.find(detail.substr(open + 1, close - open - 1)) : std::string::npos;
    std::ostringstream message;
    message << _source << ":" << lineOfOffset(at == std::string::npos ? 0 : at)
            << ": invalid JSON: " << detail.substr(detail.find("] ") + 2);
    throw Error(message.str());
  }
}

JsonDocument JsonDocument::read(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error(path + ": cannot open the JSON file");
  std::ostringstream contents;
  contents << file.rdbuf();
  if (file.bad()) throw Error(path + ": reading the JSON file failed");
  return JsonDocument(contents.str(), path);
}

std::size_t JsonDocument::line(const Json::json_pointer& at) const {
  const std::vector<std::string> target = tokensOf(at);
  std::size_t read = 0;  // offset of the character the parser took last
  std::optional<std::size_t> found;
  struct Container {
    bool array;
    std::size_t items;
    std::string key;
  };
  std::vector<Container> open;
  std::vector<std::string> path;  // of the value being parsed
  auto begins = [&] {
    if (!open.empty()) {
      Container& parent = open.back();
      path.push_back(parent.array ? std::to_string(parent.items++) : parent.key);
    }
    if (!found && path == target) found = lineOfOffset(read);
  };
  auto callback = [&](int, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::key:
        open.back().key = parsed.get<std::string>();
        break;
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        begins();
        open.push_back({event == Json::parse_event_t::array_start, 0, {}});
        break;
      case Json::parse_event_t::value:
        begins();
        if (!open.empty()) path.pop_back();
        break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        open.pop_back();
        if (!open.empty()) path.pop_back();
        break;
    }
    return true;
  };
  [[maybe_unused]] const Json reparsed = Json::parse(
      TrackingIterator(_text, 0, &read), TrackingIterator(_text, _text.size(), &read), callback);
  return found.value_or(1);
}

void JsonDocument::fail(const Json::json_pointer& at, const std::string& what) const {
  std::ostringstream message;
  message << _source << ":" << line(at) << ": " << what;
  throw Error(message.str());
}

// The line of the character at `offset`, or of the last one before it that is not white
// space: a number ends where the parser has read the character after it.
std::size_t JsonDocument::lineOfOffset(std::size_t offset) const {
  constexpr std::string_view kSpace = " \t\r\n";
  std::size_t at = std::min(offset, _text.size());
  while (at > 0 && (at == _text.size() || kSpace.find(_text[at]) != std::string_view::npos)) --at;
  return 1 + static_cast<std::size_t>(std::count(_text.begin(), _text.begin() + at, '\n'));
}

}  // namespace camctl
