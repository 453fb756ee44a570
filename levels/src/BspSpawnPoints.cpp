#include "osgCamCtl/levels/BspSpawnPoints.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "camctl/Error.h"

namespace osgCamCtl {

namespace {

constexpr int kVersion = 46;  // Quake 3 Arena / OpenArena
constexpr int kLumps = 17;    // the IBSP v46 directory
constexpr int kEntityLump = 0;
constexpr double kMetresPerUnit = 0.0254;  // as the bsp plugin and OpenArenaLevel scale

std::int32_t little(const unsigned char* p) {
  return static_cast<std::int32_t>(
      static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
      static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24);
}

[[noreturn]] void fail(std::string_view name, const std::string& why) {
  throw camctl::Error(
      std::string("cannot read spawn points of '").append(name).append("': ").append(why));
}

// The "key" "value" pairs of one { ... } entity; nullopt at the end of the text.
struct Entity {
  std::string classname, origin, angle;
};

std::optional<Entity> nextEntity(std::string_view text, std::size_t& at, std::string_view name) {
  const auto skipBlanks = [&] {
    while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
  };
  const auto quoted = [&]() -> std::string {
    skipBlanks();
    if (at >= text.size() || text[at] != '"')
      fail(name, "malformed entity lump (expected a quoted key or value)");
    const std::size_t end = text.find('"', at + 1);
    if (end == std::string_view::npos) fail(name, "malformed entity lump (unterminated quote)");
    std::string value(text.substr(at + 1, end - at - 1));
    at = end + 1;
    return value;
  };
  skipBlanks();
  if (at >= text.size() || text[at] == '\0') return std::nullopt;
  if (text[at] != '{') fail(name, "malformed entity lump (expected '{')");
  ++at;
  Entity entity;
  for (skipBlanks(); at < text.size() && text[at] != '}'; skipBlanks()) {
    const std::string key = quoted(), value = quoted();
    if (key == "classname") entity.classname = value;
    if (key == "origin") entity.origin = value;
    if (key == "angle") entity.angle = value;
  }
  if (at >= text.size()) fail(name, "malformed entity lump (unterminated entity)");
  ++at;
  return entity;
}

}  // namespace

osg::Vec3d BspSpawnPoint::lookDirection() const {
  const double yaw = osg::DegreesToRadians(yawDegrees);
  return {std::cos(yaw), -std::sin(yaw), 0.0};  // the plugin negates y
}

std::vector<BspSpawnPoint> BspSpawnPoints::parseEntities(std::string_view text,
                                                         std::string_view name) {
  std::vector<BspSpawnPoint> points;
  std::size_t at = 0;
  while (const std::optional<Entity> entity = nextEntity(text, at, name)) {
    if (entity->classname != "info_player_deathmatch" && entity->classname != "info_player_start")
      continue;
    std::istringstream origin(entity->origin);
    double x = 0, y = 0, z = 0;
    if (!(origin >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      fail(name, "a spawn point without a valid origin ('" + entity->origin + "')");
    BspSpawnPoint point;
    point.origin = osg::Vec3d(x, -y, z) * kMetresPerUnit;
    if (!entity->angle.empty()) {
      std::istringstream angle(entity->angle);
      if (!(angle >> point.yawDegrees) || !std::isfinite(point.yawDegrees))
        fail(name, "a spawn point with a bad angle ('" + entity->angle + "')");
    }
    points.push_back(point);
  }
  return points;
}

std::vector<BspSpawnPoint> BspSpawnPoints::read(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(name, "cannot open it");
  std::array<unsigned char, 8 + 8 * kLumps> header{};
  if (!in.read(reinterpret_cast<char*>(header.data()), header.size()))
    fail(name, "shorter than a .bsp header");
  if (std::memcmp(header.data(), "IBSP", 4) != 0) fail(name, "not a Quake 3 .bsp (no IBSP magic)");
  if (little(header.data() + 4) != kVersion)
    fail(name, "BSP version " + std::to_string(little(header.data() + 4)) + ", not 46");
  in.seekg(0, std::ios::end);
  const auto size = static_cast<long long>(in.tellg());
  const std::int32_t offset = little(header.data() + 8 + 8 * kEntityLump);
  const std::int32_t length = little(header.data() + 12 + 8 * kEntityLump);
  if (offset < 0 || length < 0 || static_cast<long long>(offset) + length > size)
    fail(name, "its entity lump lies outside the file");
  if (static_cast<std::size_t>(length) > kMaxEntityBytes)
    fail(name, "its entity lump is too large");
  std::string text(static_cast<std::size_t>(length), '\0');
  in.seekg(offset);
  if (!in.read(text.data(), length)) fail(name, "cannot read its entity lump");
  return parseEntities(text, name);
}

}  // namespace osgCamCtl
