#include "osgCamCtl/levels/BspEntities.h"

#include <cctype>

#include "camctl/Error.h"

namespace osgCamCtl {

namespace {

[[noreturn]] void fail(std::string_view name, const char* why) {
  throw camctl::Error(std::string("cannot read the entities of '")
                          .append(name)
                          .append("': malformed entity lump (")
                          .append(why)
                          .append(")"));
}

}  // namespace

std::vector<BspEntities::Entity> BspEntities::parse(std::string_view text, std::string_view name) {
  std::vector<Entity> entities;
  std::size_t at = 0;
  const auto skipBlanks = [&] {
    while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
  };
  const auto quoted = [&] {
    skipBlanks();
    if (at >= text.size() || text[at] != '"') fail(name, "expected a quoted key or value");
    const std::size_t end = text.find('"', at + 1);
    if (end == std::string_view::npos) fail(name, "unterminated quote");
    std::string value(text.substr(at + 1, end - at - 1));
    at = end + 1;
    return value;
  };
  for (skipBlanks(); at < text.size() && text[at] != '\0'; skipBlanks()) {
    if (text[at] != '{') fail(name, "expected '{'");
    ++at;
    Entity entity;
    for (skipBlanks(); at < text.size() && text[at] != '}'; skipBlanks()) {
      std::string key = quoted();
      entity[std::move(key)] = quoted();
    }
    if (at >= text.size()) fail(name, "unterminated entity");
    ++at;
    entities.push_back(std::move(entity));
  }
  return entities;
}

}  // namespace osgCamCtl
