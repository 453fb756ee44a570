#pragma once
// A minimal JSON (RFC 8259) document tree, enough to read configuration and data files
// such as darktable's wb_presets.json without a library dependency. Every value remembers
// the line it starts on, so that readers built on it can report "file:line: what is
// wrong". Parse errors throw camctl::Error naming the source and the line.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace camctl {

class JsonValue {
 public:
  enum class Type { Null, Boolean, Number, String, Array, Object };
  using Member = std::pair<std::string, JsonValue>;

  // Parses a complete document (one value, white space around it). Nesting deeper than
  // 512 levels is rejected.
  static JsonValue parse(std::string_view text, const std::string& sourceName);
  static JsonValue read(const std::string& path);

  JsonValue() = default;

  Type type() const { return _type; }
  bool isNull() const { return _type == Type::Null; }
  bool isBoolean() const { return _type == Type::Boolean; }
  bool isNumber() const { return _type == Type::Number; }
  bool isString() const { return _type == Type::String; }
  bool isArray() const { return _type == Type::Array; }
  bool isObject() const { return _type == Type::Object; }
  // The line (1-based) on which the value starts.
  std::size_t line() const { return _line; }

  // The accessors return a neutral value (false, 0, "", empty) for the wrong type; check
  // the type first where it matters.
  bool boolean() const { return _boolean; }
  double number() const { return _number; }
  const std::string& string() const { return _string; }
  std::span<const JsonValue> items() const { return _items; }
  std::span<const Member> members() const { return _members; }
  // The member called `key` of an object (the first, for duplicate keys), or null.
  const JsonValue* find(std::string_view key) const;

  static std::string_view typeName(Type type);

 private:
  friend class JsonParser;
  Type _type = Type::Null;
  std::size_t _line = 1;
  bool _boolean = false;
  double _number = 0.0;
  std::string _string;
  std::vector<JsonValue> _items;
  std::vector<Member> _members;
};

}  // namespace camctl
