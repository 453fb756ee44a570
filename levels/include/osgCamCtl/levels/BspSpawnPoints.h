#pragma once
// Where a player starts in a Quake 3 level: the info_player_deathmatch (and
// info_player_start) entities of a .bsp's entity lump, for opening a level in a viewer at a
// spawn point instead of its bounding sphere's home position. The file is checked before
// it is trusted (BspFile::entities: the IBSP magic, version 46, every lump inside the file,
// the entity text bounded), so a damaged or hostile file gives a camctl::Error naming it,
// not a huge allocation.
//
// Coordinates are those of OSG's bsp plugin, as camctl-view and camctl-viewer load a .bsp:
// Quake units in metres (1 unit = 0.0254 m, OpenArenaLevel::kMetresPerUnit) with y negated;
// the eye is the player's view height above the origin.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <osg/Math>
#include <osg/Vec3d>

#include "osgCamCtl/levels/OpenArenaLevel.h"

namespace osgCamCtl {

struct BspSpawnPoint {
  osg::Vec3d origin;      // the entity's "origin", plugin coordinates (metres)
  double yawDegrees = 0;  // its "angle": 0 looks along +x, counter-clockwise seen from above
  // Quake 3's default view height above the origin (DEFAULT_VIEWHEIGHT, 26 units), metres.
  static constexpr double kViewHeight = 26.0 * OpenArenaLevel::kMetresPerUnit;
  osg::Vec3d eye() const { return origin + osg::Vec3d(0.0, 0.0, kViewHeight); }
  // Unit, horizontal, in the plugin's frame (y negated).
  osg::Vec3d lookDirection() const;
};

class BspSpawnPoints {
 public:
  static constexpr std::size_t kMaxEntityBytes = 16u << 20;  // far above any shipped level

  // The spawn points of a .bsp file, in the order of its entity lump (none: empty).
  // Throws camctl::Error naming the file for an unreadable or malformed one.
  static std::vector<BspSpawnPoint> read(const std::filesystem::path& file);
  // The first spawn point of the first .bsp among `models` (names as osgDB's data file
  // path finds them), where a viewer opens a level; none without a .bsp or a spawn point.
  static std::optional<BspSpawnPoint> firstOf(const std::vector<std::string>& models);
  // The same from the entity lump's text; `name` names it in errors.
  static std::vector<BspSpawnPoint> parseEntities(std::string_view text, std::string_view name);
};

}  // namespace osgCamCtl
