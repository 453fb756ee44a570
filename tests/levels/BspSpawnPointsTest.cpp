// BspSpawnPoints: the player starts of a real level (oa_dm1 from Debian's OpenArena
// packages) lie in the level's free space, inside its bounds, in the coordinates OSG's bsp
// plugin loads it in; the entity text parser's forms and errors; damaged files (wrong
// magic, version, a lump directory pointing outside the file) give one error naming them.
#include "osgCamCtl/levels/BspSpawnPoints.h"

#include <gtest/gtest.h>

#include <osgDB/ReadFile>

#include <fstream>
#include <string>

#include "OpenArenaTestSupport.h"
#include "camctl/Error.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/SceneCollision.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

using namespace openarena_test;
using osgCamCtl::BspSpawnPoint;
using osgCamCtl::BspSpawnPoints;

namespace {

std::string errorOf(const fs::path& file) {
  try {
    BspSpawnPoints::read(file);
  } catch (const camctl::Error& e) {
    return e.what();
  }
  return "<accepted>";
}

void write(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

// An IBSP v46 header whose entity lump is (offset, length), then `tail`.
std::string bsp(std::int32_t offset, std::int32_t length, const std::string& tail,
                std::int32_t version = 46) {
  std::string bytes = "IBSP";
  const auto put = [&](std::int32_t v) {
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  put(version);
  put(offset);
  put(length);
  for (int lump = 1; lump < 17; ++lump) put(0), put(0);
  return bytes + tail;
}

}  // namespace

TEST(BspSpawnPoints, TheStartsOfARealLevelAreInItsFreeSpace) {
  REQUIRE_OPENARENA_DATA();
  TempFolder cache;
  const auto unpacked = osgCamCtl::OpenArenaLevel(cache.path(), kPackageData).unpack("oa_dm1");
  const std::vector<BspSpawnPoint> spawns = BspSpawnPoints::read(unpacked.bsp);
  ASSERT_GE(spawns.size(), 4u);
  osg::ref_ptr<osg::Node> level = osgDB::readRefNodeFile(unpacked.bsp.string());
  ASSERT_TRUE(level);
  const osg::ref_ptr<osgCamCtl::SceneCollision> collision = new osgCamCtl::SceneCollision(*level);
  const osg::BoundingBox bounds = [&] {
    osg::BoundingBox box;
    box.expandBy(level->getBound());
    return box;
  }();
  std::size_t onFloor = 0;
  for (const BspSpawnPoint& spawn : spawns) {
    const osg::Vec3d eye = spawn.eye();
    EXPECT_TRUE(bounds.contains(osg::Vec3f(eye))) << eye.x() << ' ' << eye.y() << ' ' << eye.z();
    // Standing in the open, the view direction horizontal and unit.
    EXPECT_GT(collision->scene().distance(osgCamCtl::toEigen(osg::Vec3f(eye))), 0.3f);
    EXPECT_NEAR(spawn.lookDirection().length(), 1.0, 1e-12);
    EXPECT_EQ(spawn.lookDirection().z(), 0.0);
    // The floor right below the eye: a spawn's origin is 24 units (0.61 m) above it, the
    // eye 26 more. (oa_dm1 has one start on a lift, a brush model the plugin leaves out.)
    const camctl::RayHit floor =
        collision->scene().closestHit(osgCamCtl::toEigen(osg::Vec3f(eye)),
                                      osgCamCtl::toEigen(osg::Vec3f(eye - osg::Vec3d(0, 0, 5))));
    onFloor += floor.hit && std::abs(floor.fraction * 5.0f - 1.27f) < 0.05f;
  }
  EXPECT_GE(onFloor, spawns.size() - 1);
}

TEST(BspSpawnPoints, ParsesEntitiesAndTheirForms) {
  const std::string text =
      "{\n\"classname\" \"worldspawn\"\n\"message\" \"a { tricky } name\"\n}\n"
      "{ \"origin\" \"10 20 30\" \"classname\" \"info_player_deathmatch\" \"angle\" \"90\" }\n"
      "{\"classname\" \"info_player_start\"\n\"origin\" \"-1.5 0 8\"}\n"
      "{ \"classname\" \"weapon_rocketlauncher\" \"origin\" \"0 0 0\" }\n";
  const std::vector<BspSpawnPoint> spawns = BspSpawnPoints::parseEntities(text, "test");
  ASSERT_EQ(spawns.size(), 2u);
  // The plugin's frame: metres, y negated.
  EXPECT_LT((spawns[0].origin - osg::Vec3d(0.254, -0.508, 0.762)).length(), 1e-12);
  EXPECT_NEAR((spawns[0].lookDirection() - osg::Vec3d(0, -1, 0)).length(), 0.0, 1e-12);
  EXPECT_LT((spawns[1].origin - osg::Vec3d(-1.5, 0, 8) * 0.0254).length(), 1e-12);
  EXPECT_EQ(spawns[1].yawDegrees, 0.0);
  EXPECT_EQ(spawns[1].eye(), spawns[1].origin + osg::Vec3d(0, 0, BspSpawnPoint::kViewHeight));
  EXPECT_TRUE(BspSpawnPoints::parseEntities("", "empty").empty());
  EXPECT_TRUE(BspSpawnPoints::parseEntities(std::string("\0", 1), "nul").empty());
  for (const char* bad :
       {"{ \"classname\" \"info_player_deathmatch\" \"origin\" \"1 2\" }",
        "{ \"classname\" \"info_player_deathmatch\" \"origin\" \"1 2 3\" \"angle\" \"x\" }",
        "{ \"classname\" \"info_player_deathmatch\"", "{ \"classname ", "x", "{ classname }"})
    EXPECT_THROW(BspSpawnPoints::parseEntities(bad, "bad"), camctl::Error) << bad;
}

TEST(BspSpawnPoints, DamagedFilesGiveOneErrorNamingThem) {
  TempFolder folder;
  const fs::path file = folder.path() / "level.bsp";
  EXPECT_NE(errorOf(folder.path() / "missing.bsp").find("cannot open"), std::string::npos);
  write(file, "IBSP");
  EXPECT_NE(errorOf(file).find("shorter than a .bsp header"), std::string::npos);
  write(file, "RBSP" + bsp(0, 0, "").substr(4));
  EXPECT_NE(errorOf(file).find("no IBSP magic"), std::string::npos);
  write(file, bsp(144, 2, "{}", 47));
  EXPECT_NE(errorOf(file).find("version 47"), std::string::npos);
  write(file, bsp(144, 100000000, "{}"));  // a huge length: refused, not allocated
  EXPECT_NE(errorOf(file).find("outside the file"), std::string::npos);
  write(file, bsp(-5, 2, "{}"));
  EXPECT_NE(errorOf(file).find("outside the file"), std::string::npos);
  write(file, bsp(144, 2, "{"));
  EXPECT_NE(errorOf(file).find("outside the file"), std::string::npos);
  write(file, bsp(144, 2, "{}"));
  EXPECT_TRUE(BspSpawnPoints::read(file).empty());
  write(file, bsp(144, 3, "{x}"));
  const std::string error = errorOf(file);
  EXPECT_NE(error.find(file.string()), std::string::npos) << error;
  EXPECT_NE(error.find("malformed entity lump"), std::string::npos) << error;
}
