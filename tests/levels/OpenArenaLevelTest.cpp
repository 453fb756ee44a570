#include "osgCamCtl/levels/OpenArenaLevel.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <osg/ComputeBoundsVisitor>
#include <osg/Drawable>
#include <osg/NodeVisitor>
#include <osg/Texture>
#include <osgDB/ReadFile>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include "OpenArenaTestSupport.h"
#include "ToolProcess.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "osgCamCtl/SceneCollision.h"
#include "osgCamCtl/levels/BspLevelGeometry.h"
#include "osgCamCtl/levels/BspLevelShot.h"
#include "osgCamCtl/levels/BspSpawnPoints.h"

using camctl_test::ToolResult;
using namespace openarena_test;
using osgCamCtl::OpenArenaLevel;

namespace {

// Sets an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : _name(name) {
    if (const char* old = std::getenv(name)) _old = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (_old)
      setenv(_name, _old->c_str(), 1);
    else
      unsetenv(_name);
  }

 private:
  const char* _name;
  std::optional<std::string> _old;
};

template <typename F>
std::string errorMessage(F&& f) {
  try {
    f();
  } catch (const camctl::Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected camctl::Error";
  return {};
}

struct TextureCounter : osg::NodeVisitor {
  TextureCounter() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
  int drawables = 0, textured = 0;
  void apply(osg::Drawable& d) override {
    ++drawables;
    const osg::StateSet* s = d.getStateSet();
    const auto* t = s ? dynamic_cast<const osg::Texture*>(
                            s->getTextureAttribute(0, osg::StateAttribute::TEXTURE))
                      : nullptr;
    if (t && t->getImage(0) && t->getImage(0)->valid()) ++textured;
  }
};

struct FileId {
  ino_t inode = 0;
  std::int64_t changeNs = 0;
  bool operator==(const FileId&) const = default;
};
FileId fileId(const fs::path& p) {
  struct stat st {};
  if (stat(p.c_str(), &st) != 0) return {};
  return {st.st_ino, std::int64_t(st.st_ctim.tv_sec) * 1000000000 + st.st_ctim.tv_nsec};
}

bool hasTemporaries(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char byte : bytes) {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

struct ZipMember {
  std::string name, data;
  bool corrupt = false;  // store a wrong CRC: listing works, unpacking fails
};

// A minimal zip archive (stored members, no compression): a stand-in .pk3.
void writeZip(const fs::path& path, const std::vector<ZipMember>& members) {
  std::string out, directory;
  auto put = [](std::string& s, std::uint32_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
  };
  for (const ZipMember& m : members) {
    const std::uint32_t offset = static_cast<std::uint32_t>(out.size());
    const std::uint32_t crc = crc32(m.data) ^ (m.corrupt ? 1u : 0u);
    const auto size = static_cast<std::uint32_t>(m.data.size());
    const auto nameSize = static_cast<std::uint32_t>(m.name.size());
    // Local header: signature, version 2.0, flags, stored, time, date (1980-01-01).
    put(out, 0x04034b50, 4), put(out, 20, 2), put(out, 0, 2), put(out, 0, 2);
    put(out, 0, 2), put(out, 0x21, 2), put(out, crc, 4), put(out, size, 4), put(out, size, 4);
    put(out, nameSize, 2), put(out, 0, 2);
    out += m.name + m.data;
    put(directory, 0x02014b50, 4), put(directory, 20, 2), put(directory, 20, 2);
    put(directory, 0, 2), put(directory, 0, 2), put(directory, 0, 2), put(directory, 0x21, 2);
    put(directory, crc, 4), put(directory, size, 4), put(directory, size, 4);
    put(directory, nameSize, 2), put(directory, 0, 2), put(directory, 0, 2);
    put(directory, 0, 2), put(directory, 0, 2), put(directory, 0, 4), put(directory, offset, 4);
    directory += m.name;
  }
  const auto directoryOffset = static_cast<std::uint32_t>(out.size());
  out += directory;
  const auto count = static_cast<std::uint32_t>(members.size());
  put(out, 0x06054b50, 4), put(out, 0, 2), put(out, 0, 2), put(out, count, 2);
  put(out, count, 2), put(out, static_cast<std::uint32_t>(directory.size()), 4);
  put(out, directoryOffset, 4), put(out, 0, 2);
  std::ofstream(path, std::ios::binary) << out;
}

bool isEmptyOrMissing(const fs::path& dir) {
  return !fs::exists(dir) || fs::is_empty(dir);
}

}  // namespace

TEST(OpenArenaLevel, ListsThePackagesMaps) {
  REQUIRE_OPENARENA_DATA();
  TempFolder cache;
  const OpenArenaLevel arena(cache.path(), kPackageData);
  const std::vector<std::string> names = arena.mapNames();
  EXPECT_GE(names.size(), 50u);
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_TRUE(std::adjacent_find(names.begin(), names.end()) == names.end()) << "duplicates";
  for (const char* name : {"oa_dm1", "oa_ctf2", "q3dm6ish", "am_underworks" /* pak6-patch085 */})
    EXPECT_TRUE(arena.hasMap(name)) << name;
  EXPECT_TRUE(fs::is_empty(cache.path())) << "listing must not unpack anything";
}

TEST(OpenArenaLevel, DefaultsFollowTheEnvironment) {
  {
    ScopedEnv data("CAMCTL_OPENARENA_DIR", "/some/where");
    EXPECT_EQ(OpenArenaLevel::defaultDataDir(), fs::path("/some/where"));
  }
  {
    ScopedEnv data("CAMCTL_OPENARENA_DIR", "");
    EXPECT_EQ(OpenArenaLevel::defaultDataDir(), kPackageData);
  }
  {
    ScopedEnv cache("CAMCTL_CACHE_DIR", "/c");
    EXPECT_EQ(OpenArenaLevel::defaultCacheDir(), fs::path("/c"));
  }
  {
    ScopedEnv cache("CAMCTL_CACHE_DIR", ""), xdg("XDG_CACHE_HOME", "/x");
    EXPECT_EQ(OpenArenaLevel::defaultCacheDir(), fs::path("/x/camctl/openarena"));
  }
  {
    ScopedEnv cache("CAMCTL_CACHE_DIR", ""), xdg("XDG_CACHE_HOME", ""), home("HOME", "/h");
    EXPECT_EQ(OpenArenaLevel::defaultCacheDir(), fs::path("/h/.cache/camctl/openarena"));
  }
}

// oa_dm1 and two more of the smallest maps: metres, triangles, textures, ray hits.
TEST(OpenArenaLevel, SmallMapsLoadInMetres) {
  REQUIRE_OPENARENA_DATA();
  TempFolder cache;
  const OpenArenaLevel arena(cache.path(), kPackageData);
  for (const char* name : {"oa_dm1", "oa_ctf2", "q3dm6ish"}) {
    SCOPED_TRACE(name);
    osg::ref_ptr<osg::MatrixTransform> level =
        arena.load(name, OpenArenaLevel::Surfaces::AsPlugin);  // every face
    ASSERT_TRUE(level);
    EXPECT_EQ(level->getName(), name);

    const camctl::TriangleSoup soup = osgCamCtl::SceneCollision::triangles(*level);
    EXPECT_GT(soup.triangleCount(), 1000u);
    const camctl::Aabb& box = soup.bounds();
    const Eigen::Vector3f size = box.size();
    for (int axis : {0, 1}) {
      EXPECT_GT(size[axis], 10.0f) << "axis " << axis;
      EXPECT_LT(size[axis], 1000.0f) << "axis " << axis;
    }
    EXPECT_GT(size.z(), 2.0f);
    EXPECT_LT(size.z(), 1000.0f);

    // Quake coordinates times 0.0254, not mirrored: the loaded bounds equal the raw
    // vertex bounds of the .bsp in metres, and the triangles lie inside them.
    const RawBsp rawBsp = readRawBsp(arena.unpack(name).bsp);
    const osg::BoundingBox& raw = rawBsp.vertexBounds;
    ASSERT_TRUE(raw.valid());
    // Every face's triangles once (curved surfaces once: PatchStripRepair in OpenArenaLevel.cpp),
    // less the few degenerate ones the soup drops.
    EXPECT_LE(soup.triangleCount(), rawBsp.triangles);
    EXPECT_GE(soup.triangleCount(), rawBsp.triangles * 95 / 100);
    osg::ComputeBoundsVisitor boundsVisitor;
    level->accept(boundsVisitor);
    const osg::BoundingBox& loaded = boundsVisitor.getBoundingBox();
    const float tolerance = 1e-3f;  // metres
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(loaded._min[axis], raw._min[axis] * OpenArenaLevel::kMetresPerUnit, tolerance);
      EXPECT_NEAR(loaded._max[axis], raw._max[axis] * OpenArenaLevel::kMetresPerUnit, tolerance);
      EXPECT_GE(box.min[axis], loaded._min[axis] - tolerance);
      EXPECT_LE(box.max[axis], loaded._max[axis] + tolerance);
    }

    // The textures were found in the cache (most surfaces name an image file).
    TextureCounter textures;
    level->accept(textures);
    EXPECT_GT(textures.textured, textures.drawables / 2)
        << textures.textured << " of " << textures.drawables;

    camctl::CollisionScene scene(soup);
    const Eigen::Vector3f c = box.center();
    const Eigen::Vector3f above(c.x(), c.y(), box.max.z() + 1.0f);
    const Eigen::Vector3f below(c.x(), c.y(), box.min.z() - 1.0f);
    const camctl::RayHit hit = scene.closestHit(above, below);
    EXPECT_TRUE(hit.hit);
    EXPECT_GE(hit.point.z(), box.min.z());
  }
}

TEST(OpenArenaLevel, SecondLoadUsesTheCache) {
  REQUIRE_OPENARENA_DATA();
  TempFolder cache;
  const OpenArenaLevel::Unpacked first =
      OpenArenaLevel(cache.path(), kPackageData).unpack("oa_dm1");
  EXPECT_TRUE(first.extracted);
  ASSERT_TRUE(fs::is_regular_file(first.bsp));
  EXPECT_EQ(first.bsp, first.root / "maps" / "oa_dm1.bsp");
  EXPECT_TRUE(fs::is_directory(first.root / "textures"));
  EXPECT_FALSE(hasTemporaries(cache.path()));
  const FileId bspBefore = fileId(first.bsp), rootBefore = fileId(first.root);

  // A new object (as in a new process) finds everything in place and writes nothing.
  const OpenArenaLevel again(cache.path(), kPackageData);
  const OpenArenaLevel::Unpacked second = again.unpack("oa_dm1");
  EXPECT_FALSE(second.extracted);
  EXPECT_EQ(second.bsp, first.bsp);
  EXPECT_EQ(fileId(second.bsp), bspBefore);
  EXPECT_EQ(fileId(second.root), rootBefore);
  ASSERT_TRUE(again.load("oa_dm1"));
  EXPECT_EQ(fileId(first.bsp), bspBefore);

  // Another map of the same archives reuses the images and only adds its .bsp.
  const OpenArenaLevel::Unpacked other = again.unpack("q3dm6ish");
  EXPECT_TRUE(other.extracted);
  EXPECT_EQ(other.root, first.root);
  EXPECT_EQ(fileId(other.root / "textures"), fileId(first.root / "textures"));
  EXPECT_FALSE(hasTemporaries(cache.path()));
}

TEST(OpenArenaLevel, ConcurrentUnpacksAgree) {
  REQUIRE_OPENARENA_DATA();
  TempFolder cache;
  const OpenArenaLevel arena(cache.path(), kPackageData);
  OpenArenaLevel::Unpacked a, b;
  std::thread other([&] { b = arena.unpack("oa_dm1"); });
  a = arena.unpack("oa_dm1");
  other.join();
  EXPECT_EQ(a.bsp, b.bsp);
  EXPECT_TRUE(fs::is_regular_file(a.bsp));
  EXPECT_GT(fs::file_size(a.bsp), 100000u);
  EXPECT_FALSE(hasTemporaries(cache.path()));
  EXPECT_EQ(std::distance(fs::directory_iterator(cache.path()), fs::directory_iterator()), 1);
}

TEST(OpenArenaLevel, UnknownMapIsNamed) {
  REQUIRE_OPENARENA_DATA();
  TempFolder cache;
  const OpenArenaLevel arena(cache.path(), kPackageData);
  const std::string message = errorMessage([&] { arena.load("no_such_map"); });
  EXPECT_NE(message.find("'no_such_map'"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown OpenArena map"), std::string::npos) << message;
  EXPECT_TRUE(fs::is_empty(cache.path()));
}

TEST(OpenArenaLevel, MissingDataFolderIsNamed) {
  TempFolder empty, cache;
  {
    ScopedEnv data("CAMCTL_OPENARENA_DIR", empty.path().string());
    const std::string message = errorMessage([&] { OpenArenaLevel arena(cache.path()); });
    EXPECT_NE(message.find(empty.path().string()), std::string::npos) << message;
    EXPECT_NE(message.find("no .pk3"), std::string::npos) << message;
  }
  const fs::path missing = empty.path() / "baseoa";
  const std::string message = errorMessage([&] { OpenArenaLevel arena(cache.path(), missing); });
  EXPECT_NE(message.find(missing.string()), std::string::npos) << message;
  EXPECT_NE(message.find("not found"), std::string::npos) << message;
}

TEST(OpenArenaLevel, BrokenArchiveIsNamed) {
  TempFolder data, cache;
  std::ofstream(data.path() / "pak0.pk3") << "not a zip archive";
  const std::string message =
      errorMessage([&] { OpenArenaLevel arena(cache.path(), data.path()); });
  EXPECT_NE(message.find((data.path() / "pak0.pk3").string()), std::string::npos) << message;
  EXPECT_NE(message.find("Not a zip archive"), std::string::npos) << message;
}

// Archives that list fine but fail to unpack leave neither a cache nor staging folders.
TEST(OpenArenaLevel, FailedUnpackLeavesNothing) {
  TempFolder data, cache;
  writeZip(data.path() / "pak0.pk3", {{"textures/base/wall.tga", "not an image", true},
                                      {"maps/tiny.bsp", "IBSP and then nothing"}});
  const OpenArenaLevel arena(cache.path(), data.path());
  EXPECT_EQ(arena.mapNames(), std::vector<std::string>{"tiny"});
  const std::string message = errorMessage([&] { arena.unpack("tiny"); });
  EXPECT_NE(message.find((data.path() / "pak0.pk3").string()), std::string::npos) << message;
  EXPECT_NE(message.find("textures/base/wall.tga"), std::string::npos) << message;
  EXPECT_NE(message.find("CRC error"), std::string::npos) << message;
  EXPECT_TRUE(isEmptyOrMissing(cache.path())) << "partial cache left behind";
}

// A later archive overrides an earlier one's map (Quake's search order); a .bsp that the
// bsp plugin cannot read gives an error naming the map and the file.
TEST(OpenArenaLevel, LaterArchivesOverrideAndBadMapsAreNamed) {
  TempFolder data, cache;
  writeZip(data.path() / "pak0.pk3",
           {{"textures/base/wall.tga", "old"}, {"maps/tiny.bsp", "first version"}});
  writeZip(data.path() / "pak1-patch.pk3",
           {{"textures/base/wall.tga", "new"}, {"maps/tiny.bsp", "second version"}});
  const OpenArenaLevel arena(cache.path(), data.path());
  const OpenArenaLevel::Unpacked unpacked = arena.unpack("tiny");
  std::ifstream bsp(unpacked.bsp), image(unpacked.root / "textures/base/wall.tga");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(bsp), {}), "second version");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(image), {}), "new");
  const std::string message = errorMessage([&] { arena.load("tiny"); });
  EXPECT_NE(message.find("'tiny'"), std::string::npos) << message;
  EXPECT_NE(message.find(unpacked.bsp.string()), std::string::npos) << message;
}

TEST(OpenArenaLevel, UnwritableCacheIsNamed) {
  REQUIRE_OPENARENA_DATA();
  TempFolder scratch;
  // Below a regular file: no folder can be made there, not even by root.
  std::ofstream(scratch.path() / "file") << "x";
  const fs::path underFile = scratch.path() / "file" / "cache";
  {
    const OpenArenaLevel arena(underFile, kPackageData);
    const std::string message = errorMessage([&] { arena.unpack("oa_dm1"); });
    EXPECT_NE(message.find(underFile.string()), std::string::npos) << message;
    EXPECT_NE(message.find("cannot write"), std::string::npos) << message;
  }
  if (geteuid() != 0) {  // permissions do not stop root
    const fs::path readOnly = scratch.path() / "read-only";
    fs::create_directory(readOnly);
    fs::permissions(readOnly, fs::perms::owner_read | fs::perms::owner_exec);
    const OpenArenaLevel arena(readOnly, kPackageData);
    const std::string message = errorMessage([&] { arena.unpack("oa_dm1"); });
    EXPECT_NE(message.find(readOnly.string()), std::string::npos) << message;
    fs::permissions(readOnly, fs::perms::owner_all);
    EXPECT_TRUE(fs::is_empty(readOnly));
  }
}

// --- the command-line tool -------------------------------------------------------------

#ifdef CAMCTL_OPENARENA_TOOL
namespace {

// camctl-openarena with `args`, its output captured in `scratch` (ToolProcess: no shell).
camctl_test::ToolResult runTool(const std::vector<std::string>& args, const fs::path& scratch) {
  return camctl_test::runTool(CAMCTL_OPENARENA_TOOL, args, scratch);
}

int lineCount(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace

TEST(OpenArenaTool, ListsAndUnpacks) {
  REQUIRE_OPENARENA_DATA();
  TempFolder scratch;
  const fs::path cache = scratch.path() / "cache";
  ScopedEnv data("CAMCTL_OPENARENA_DIR", kPackageData.string());
  ScopedEnv cacheEnv("CAMCTL_CACHE_DIR", cache.string());

  const ToolResult list = runTool({"list"}, scratch.path());
  EXPECT_EQ(list.status, 0) << list.err;
  EXPECT_NE(list.out.find("\noa_dm1\n"), std::string::npos);
  EXPECT_GE(lineCount(list.out), 50);

  const ToolResult unpack = runTool({"unpack", "oa_dm1"}, scratch.path());
  ASSERT_EQ(unpack.status, 0) << unpack.err;
  ASSERT_EQ(lineCount(unpack.out), 1);
  const fs::path bsp = unpack.out.substr(0, unpack.out.size() - 1);
  EXPECT_EQ(bsp.filename(), "oa_dm1.bsp");
  EXPECT_TRUE(fs::is_regular_file(bsp));
  EXPECT_EQ(bsp.lexically_relative(cache).begin()->string().size(), 16u) << bsp;

  // export (cache now warm): a self-contained .osgb in metres, textures embedded.
  const fs::path osgb = scratch.path() / "level.osgb";
  const ToolResult exported = runTool({"export", "oa_dm1", osgb.string()}, scratch.path());
  ASSERT_EQ(exported.status, 0) << exported.err;
  EXPECT_TRUE(exported.out.empty());
  EXPECT_FALSE(hasTemporaries(scratch.path()));
  osg::ref_ptr<osg::Node> reread = osgDB::readRefNodeFile(osgb.string());
  ASSERT_TRUE(reread);
  osg::ref_ptr<osg::Node> loaded = OpenArenaLevel(cache, kPackageData).load("oa_dm1");
  osg::ComputeBoundsVisitor rereadBounds, loadedBounds;
  reread->accept(rereadBounds);
  loaded->accept(loadedBounds);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(rereadBounds.getBoundingBox()._min[axis], loadedBounds.getBoundingBox()._min[axis],
                1e-4);
    EXPECT_NEAR(rereadBounds.getBoundingBox()._max[axis], loadedBounds.getBoundingBox()._max[axis],
                1e-4);
  }
  TextureCounter textures;
  reread->accept(textures);
  EXPECT_GT(textures.textured, textures.drawables / 2);

  // --cache wins over the environment (shown without a second unpack: a folder below a
  // regular file cannot be made, and the error names it).
  std::ofstream(scratch.path() / "file") << "x";
  const fs::path blocked = scratch.path() / "file" / "cache";
  const ToolResult unpackBlocked =
      runTool({"unpack", "oa_dm1", "--cache", blocked.string()}, scratch.path());
  EXPECT_EQ(unpackBlocked.status, 2);
  EXPECT_NE(unpackBlocked.err.find(blocked.string()), std::string::npos) << unpackBlocked.err;
}

// The demo's level shot: between two spawn points, ending with its focus in view.
TEST(OpenArenaTool, ShotEndsWithItsFocusInView) {
  REQUIRE_OPENARENA_DATA();
  TempFolder scratch;
  ScopedEnv data("CAMCTL_OPENARENA_DIR", kPackageData.string());
  const ToolResult shot =
      runTool({"shot", "oa_dm1", "--cache", (scratch.path() / "cache").string()}, scratch.path());
  ASSERT_EQ(shot.status, 0) << shot.err;
  std::istringstream words(shot.out);
  std::vector<Eigen::Vector3f> points;
  for (std::string word; words >> word;) {
    Eigen::Vector3f p;
    ASSERT_EQ(std::sscanf(word.c_str(), "%f,%f,%f", &p.x(), &p.y(), &p.z()), 3) << word;
    points.push_back(p);
  }
  ASSERT_EQ(points.size(), 3u) << shot.out;
  const Eigen::Vector3f start = points[0], end = points[1], focus = points[2];
  // In the frame camctl-view loads the .bsp in: the spawn points' eyes, the focus seen
  // from the end through the level's opaque surfaces, both in free space.
  const fs::path bsp = OpenArenaLevel(scratch.path() / "cache", kPackageData).unpack("oa_dm1").bsp;
  const osgCamCtl::BspLevelGeometry level = osgCamCtl::BspLevelGeometry::read(bsp);
  const std::vector<osgCamCtl::BspSpawnPoint> spawns = osgCamCtl::BspSpawnPoints::read(bsp);
  auto isSpawnEye = [&](const Eigen::Vector3f& p) {
    return std::any_of(spawns.begin(), spawns.end(), [&](const osgCamCtl::BspSpawnPoint& s) {
      const osg::Vec3d eye = s.eye();
      return (p - Eigen::Vector3d(eye.x(), eye.y(), eye.z()).cast<float>()).norm() < 0.01f;
    });
  };
  EXPECT_TRUE(isSpawnEye(start));
  EXPECT_TRUE(isSpawnEye(end));
  EXPECT_GE((end - start).norm(), osgCamCtl::BspLevelShot::kMinFlight);
  const camctl::CollisionScene occluders(level.occluders()), collision(level.collision());
  EXPECT_FALSE(occluders.anyHit(end, focus));
  EXPECT_GE((focus - end).norm(), osgCamCtl::BspLevelShot::kMinFocus);
  for (const Eigen::Vector3f& p : points) EXPECT_GT(collision.distance(p), 0.05f);
}

TEST(OpenArenaTool, ErrorsAreOneLineAndExitTwo) {
  TempFolder scratch, empty;
  {
    ScopedEnv data("CAMCTL_OPENARENA_DIR", empty.path().string());
    const ToolResult r = runTool({"list"}, scratch.path());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(empty.path().string()), std::string::npos) << r.err;
  }
  const std::vector<std::vector<std::string>> bad = {
      {}, {"frobnicate"}, {"unpack"}, {"export", "oa_dm1"}, {"list", "--bogus"}};
  for (const std::vector<std::string>& arguments : bad) {
    const ToolResult r = runTool(arguments, scratch.path());
    EXPECT_EQ(r.status, 2) << testing::PrintToString(arguments);
    EXPECT_EQ(lineCount(r.err), 1) << testing::PrintToString(arguments) << ": " << r.err;
  }
  if (!fs::is_directory(kPackageData)) return;
  ScopedEnv data("CAMCTL_OPENARENA_DIR", kPackageData.string());
  const fs::path cache = scratch.path() / "cache";
  const std::vector<std::vector<std::string>> unknown = {
      {"unpack", "no_such_map", "--cache", cache.string()},
      {"export", "no_such_map", (scratch.path() / "x.osgb").string(), "--cache", cache.string()}};
  for (const std::vector<std::string>& arguments : unknown) {
    const ToolResult r = runTool(arguments, scratch.path());
    EXPECT_EQ(r.status, 2) << testing::PrintToString(arguments);
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("'no_such_map'"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(scratch.path() / "x.osgb"));
}
#endif
