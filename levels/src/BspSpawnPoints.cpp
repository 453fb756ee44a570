#include "osgCamCtl/levels/BspSpawnPoints.h"

#include <cctype>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>

#include "camctl/Error.h"
#include "osgCamCtl/levels/BspFile.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

namespace osgCamCtl {

namespace {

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
    point.origin = osg::Vec3d(x, -y, z) * OpenArenaLevel::kMetresPerUnit;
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
  return parseEntities(BspFile::entities(file, kMaxEntityBytes), file.string());
}

std::optional<BspSpawnPoint> BspSpawnPoints::firstOf(const std::vector<std::string>& models) {
  for (const std::string& model : models) {
    if (osgDB::getLowerCaseFileExtension(model) != "bsp") continue;
    const std::vector<BspSpawnPoint> spawns = read(osgDB::findDataFile(model));
    if (!spawns.empty()) return spawns.front();
  }
  return std::nullopt;
}

}  // namespace osgCamCtl
