#include "camctl/color/JsonValue.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "camctl/Error.h"

namespace camctl {

// Recursive descent over the RFC 8259 grammar.
class JsonParser {
 public:
  JsonParser(std::string_view text, const std::string& source) : _text(text), _source(source) {}

  JsonValue document() {
    skipSpace();
    JsonValue value = parseValue(0);
    skipSpace();
    if (_position != _text.size()) fail("unexpected text after the JSON value");
    return value;
  }

 private:
  static constexpr int kMaxDepth = 512;

  [[noreturn]] void fail(const std::string& what) const {
    std::ostringstream message;
    message << _source << ":" << _line << ": " << what;
    throw Error(message.str());
  }

  bool atEnd() const { return _position >= _text.size(); }
  char peek() const { return atEnd() ? '\0' : _text[_position]; }

  void skipSpace() {
    while (!atEnd()) {
      const char c = _text[_position];
      if (c == '\n') {
        ++_line;
      } else if (c != ' ' && c != '\t' && c != '\r') {
        return;
      }
      ++_position;
    }
  }

  void expect(char c, const char* context) {
    if (peek() != c) {
      std::string what = "expected '";
      what += c;
      what += "' ";
      what += context;
      if (atEnd()) {
        what += " (file truncated?)";
      }
      fail(what);
    }
    ++_position;
  }

  void literal(std::string_view word) {
    if (_text.substr(_position, word.size()) != word) fail("invalid literal");
    _position += word.size();
  }

  JsonValue parseValue(int depth) {
    if (depth > kMaxDepth) fail("JSON nested too deeply");
    JsonValue value;
    value._line = _line;
    if (atEnd()) fail("unexpected end of input (file truncated?)");
    const char c = peek();
    if (c == '{') {
      value._type = JsonValue::Type::Object;
      ++_position;
      skipSpace();
      if (peek() == '}') {
        ++_position;
        return value;
      }
      while (true) {
        skipSpace();
        if (peek() != '"')
          fail(atEnd() ? "unexpected end of input in an object (file truncated?)"
                       : "expected a string key in an object");
        std::string key = parseString();
        skipSpace();
        expect(':', "after an object key");
        skipSpace();
        JsonValue member = parseValue(depth + 1);
        value._members.emplace_back(std::move(key), std::move(member));
        skipSpace();
        if (peek() == ',') {
          ++_position;
          continue;
        }
        expect('}', "or ',' in an object");
        return value;
      }
    }
    if (c == '[') {
      value._type = JsonValue::Type::Array;
      ++_position;
      skipSpace();
      if (peek() == ']') {
        ++_position;
        return value;
      }
      while (true) {
        skipSpace();
        value._items.push_back(parseValue(depth + 1));
        skipSpace();
        if (peek() == ',') {
          ++_position;
          continue;
        }
        expect(']', "or ',' in an array");
        return value;
      }
    }
    if (c == '"') {
      value._type = JsonValue::Type::String;
      value._string = parseString();
      return value;
    }
    if (c == 't') {
      literal("true");
      value._type = JsonValue::Type::Boolean;
      value._boolean = true;
      return value;
    }
    if (c == 'f') {
      literal("false");
      value._type = JsonValue::Type::Boolean;
      return value;
    }
    if (c == 'n') {
      literal("null");
      return value;
    }
    value._type = JsonValue::Type::Number;
    value._number = parseNumber();
    return value;
  }

  double parseNumber() {
    // number = [ "-" ] int [ frac ] [ exp ], checked here, converted by from_chars.
    const std::size_t start = _position;
    auto digits = [&] {
      const std::size_t first = _position;
      while (!atEnd() && peek() >= '0' && peek() <= '9') ++_position;
      return _position - first;
    };
    if (peek() == '-') ++_position;
    if (peek() == '0') {
      ++_position;
    } else if (digits() == 0) {
      fail("invalid number or value");
    }
    if (peek() == '.') {
      ++_position;
      if (digits() == 0) fail("invalid number: no digits after the decimal point");
    }
    if (peek() == 'e' || peek() == 'E') {
      ++_position;
      if (peek() == '+' || peek() == '-') ++_position;
      if (digits() == 0) fail("invalid number: no digits in the exponent");
    }
    double result = 0.0;
    const char* first = _text.data() + start;
    const char* last = _text.data() + _position;
    const auto [end, error] = std::from_chars(first, last, result);
    if (error != std::errc() || end != last || !std::isfinite(result)) {
      fail("number out of range");
    }
    return result;
  }

  void appendUtf8(std::string& out, unsigned codePoint) {
    if (codePoint < 0x80) {
      out += static_cast<char>(codePoint);
    } else if (codePoint < 0x800) {
      out += static_cast<char>(0xC0 | (codePoint >> 6));
      out += static_cast<char>(0x80 | (codePoint & 0x3F));
    } else if (codePoint < 0x10000) {
      out += static_cast<char>(0xE0 | (codePoint >> 12));
      out += static_cast<char>(0x80 | ((codePoint >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (codePoint & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (codePoint >> 18));
      out += static_cast<char>(0x80 | ((codePoint >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((codePoint >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (codePoint & 0x3F));
    }
  }

  unsigned hex4() {
    if (_position + 4 > _text.size()) fail("truncated \\u escape");
    unsigned value = 0;
    for (int i = 0; i < 4; ++i) {
      const char h = _text[_position++];
      value <<= 4;
      if (h >= '0' && h <= '9') {
        value |= static_cast<unsigned>(h - '0');
      } else if (h >= 'a' && h <= 'f') {
        value |= static_cast<unsigned>(h - 'a' + 10);
      } else if (h >= 'A' && h <= 'F') {
        value |= static_cast<unsigned>(h - 'A' + 10);
      } else {
        fail("invalid \\u escape");
      }
    }
    return value;
  }

  std::string parseString() {
    ++_position;  // the opening quote
    std::string out;
    while (true) {
      if (atEnd()) fail("unterminated string (file truncated?)");
      const char c = _text[_position++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (atEnd()) fail("unterminated string (file truncated?)");
      const char e = _text[_position++];
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned codePoint = hex4();
          if (codePoint >= 0xD800 && codePoint < 0xDC00) {
            if (_text.substr(_position, 2) != "\\u") fail("unpaired surrogate in \\u escape");
            _position += 2;
            const unsigned low = hex4();
            if (low < 0xDC00 || low >= 0xE000) fail("unpaired surrogate in \\u escape");
            codePoint = 0x10000 + ((codePoint - 0xD800) << 10) + (low - 0xDC00);
          } else if (codePoint >= 0xDC00 && codePoint < 0xE000) {
            fail("unpaired surrogate in \\u escape");
          }
          appendUtf8(out, codePoint);
          break;
        }
        default:
          fail("invalid escape in a string");
      }
    }
  }

  std::string_view _text;
  const std::string& _source;
  std::size_t _position = 0;
  std::size_t _line = 1;
};

JsonValue JsonValue::parse(std::string_view text, const std::string& sourceName) {
  return JsonParser(text, sourceName).document();
}

JsonValue JsonValue::read(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error(path + ": cannot open the JSON file");
  std::ostringstream contents;
  contents << file.rdbuf();
  if (file.bad()) throw Error(path + ": reading the JSON file failed");
  return parse(contents.str(), path);
}

const JsonValue* JsonValue::find(std::string_view key) const {
  for (const Member& member : _members) {
    if (member.first == key) return &member.second;
  }
  return nullptr;
}

std::string_view JsonValue::typeName(Type type) {
  switch (type) {
    case Type::Null:
      return "null";
    case Type::Boolean:
      return "a boolean";
    case Type::Number:
      return "a number";
    case Type::String:
      return "a string";
    case Type::Array:
      return "an array";
    case Type::Object:
      return "an object";
  }
  return "?";
}

}  // namespace camctl
