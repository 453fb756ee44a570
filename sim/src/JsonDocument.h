#pragma once
// A JSON file parsed by nlohmann-json, kept with its text so that readers built on it can
// report "file:line: what is wrong". nlohmann-json 3.11 records no positions in its
// values, so line() parses the text a second time, following the parser's callbacks to
// the value asked for; readers only ask when they report an error.
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace camctl {

class JsonDocument {
 public:
  // Syntax errors throw camctl::Error "source:line: …" ("truncated" at the end of input).
  JsonDocument(std::string text, std::string sourceName);
  static JsonDocument read(const std::string& path);

  const nlohmann::json& root() const { return _root; }
  const std::string& sourceName() const { return _source; }

  // The line (1-based) on which the value at `at` starts.
  std::size_t line(const nlohmann::json::json_pointer& at) const;
  // Throws camctl::Error "source:line: what", the line of the value at `at`.
  [[noreturn]] void fail(const nlohmann::json::json_pointer& at, const std::string& what) const;

 private:
  std::size_t lineOfOffset(std::size_t offset) const;

  std::string _text;
  std::string _source;
  nlohmann::json _root;
};

}  // namespace camctl
