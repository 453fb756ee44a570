#include "camctl/planning/RoadmapFile.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "PlanningScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/geometry/Shapes.h"
#include "camctl/planning/RoadmapBuilder.h"

namespace fs = std::filesystem;
using camctl::Roadmap;
using camctl::RoadmapFile;

namespace {

void putU32(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) bytes[at + k] = static_cast<std::uint8_t>(v >> (8 * k));
}

// A small real roadmap (a few hundred bytes to a few KB), built once.
const Roadmap& smallRoadmap() {
  static const Roadmap roadmap = [] {
    const camctl::CollisionScene scene(camctl::test::furnishedRoom());
    camctl::RoadmapSettings settings;
    settings.cellSize = 1.5f;
    settings.maxRadius = 2.0f;
    settings.visibilityRays = 16;
    camctl::FineRegion fine;
    fine.box.extend(Eigen::Vector3f(8, 3, 1));
    fine.box.extend(Eigen::Vector3f(11, 6, 3));
    fine.cellSize = 0.75f;
    settings.fineRegions.push_back(fine);
    settings.bounds = scene.bounds();
    return camctl::RoadmapBuilder(scene, settings).build();
  }();
  return roadmap;
}

fs::path tempDir() {
  const fs::path dir =
      fs::temp_directory_path() /
      ("camctl-roadmapfile-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       "-" + std::to_string(std::random_device{}()));
  fs::create_directories(dir);
  return dir;
}

std::string errorOf(std::span<const std::uint8_t> bytes) {
  try {
    RoadmapFile::decode(bytes, "x.camroadmap");
  } catch (const camctl::Error& e) {
    return e.what();
  }
  return {};
}

void patchChecksum(std::vector<std::uint8_t>& bytes) {
  const std::uint32_t crc = camctl::crc32(std::span(bytes).first(bytes.size() - 4));
  for (int k = 0; k < 4; ++k)
    bytes[bytes.size() - 4 + k] = static_cast<std::uint8_t>(crc >> (8 * k));
}

// Where the sphere count lies in an encoded (version 3) roadmap: after the 20-byte header,
// the settings (79 bytes, 28 per fine region and 12 per seed) and the 124 bytes of
// fingerprint and statistics (4 more per unreached seed).
std::size_t sphereCountOffset(const Roadmap& roadmap) {
  const camctl::RoadmapBuildInfo& info = roadmap.info();
  return 20 + 79 + 28 * info.settings.fineRegions.size() + 12 * info.settings.seeds.size() + 124 +
         4 * info.unreachedSeeds.size();
}

// Where the visibility section (its kind byte) begins: after the spheres.
std::size_t visibilityOffset(const Roadmap& roadmap) {
  return sphereCountOffset(roadmap) + 4 + 16 * roadmap.sphereCount();
}

// The roadmap of smallRoadmap() with the clustered table (clusters of 2·Δx, so it has near
// and far cluster pairs).
const Roadmap& clusteredRoadmap() {
  static const Roadmap roadmap = [] {
    const camctl::CollisionScene scene(camctl::test::furnishedRoom());
    camctl::RoadmapSettings settings = smallRoadmap().info().settings;
    settings.visibilityStorage = camctl::VisibilityStorage::Clustered;
    settings.clusterCells = 2.0f;
    return camctl::RoadmapBuilder(scene, settings).build();
  }();
  return roadmap;
}

void putU64(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) bytes[at + k] = static_cast<std::uint8_t>(v >> (8 * k));
}

}  // namespace

TEST(RoadmapFile, Crc32MatchesTheStandardCheckValue) {
  const std::string text = "123456789";
  EXPECT_EQ(
      camctl::crc32(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size())),
      0xCBF43926u);
}

TEST(RoadmapFile, RoundTripIsExact) {
  const Roadmap& roadmap = smallRoadmap();
  ASSERT_GT(roadmap.sphereCount(), 5u);
  const fs::path dir = tempDir();
  const fs::path file = dir / "room.camroadmap";
  RoadmapFile::write(file, roadmap);
  const Roadmap back = RoadmapFile::read(file, camctl::test::furnishedRoom());
  EXPECT_EQ(back, roadmap);
  EXPECT_EQ(back.nodeCount(), roadmap.nodeCount());
  EXPECT_EQ(back.info().settings, roadmap.info().settings);
  EXPECT_EQ(back.info().settings.fineRegions.size(), 1u);
  EXPECT_EQ(RoadmapFile::encode(back), RoadmapFile::encode(roadmap));
  // Nothing but the file is left in the folder.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  fs::remove_all(dir);
}

TEST(RoadmapFile, EveryTruncationIsRejected) {
  const std::vector<std::uint8_t> bytes = RoadmapFile::encode(smallRoadmap());
  for (std::size_t length = 0; length < bytes.size(); ++length)
    EXPECT_FALSE(errorOf(std::span(bytes).first(length)).empty()) << length;
  EXPECT_NE(errorOf(std::span(bytes).first(bytes.size() / 2)).find("truncated"), std::string::npos);
  std::vector<std::uint8_t> longer = bytes;
  longer.push_back(0);
  EXPECT_FALSE(errorOf(longer).empty());
}

TEST(RoadmapFile, EveryCorruptedByteIsRejected) {
  const std::vector<std::uint8_t> bytes = RoadmapFile::encode(smallRoadmap());
  std::mt19937 random(1);
  for (std::size_t at = 0; at < bytes.size(); ++at) {
    std::vector<std::uint8_t> bad = bytes;
    bad[at] ^= static_cast<std::uint8_t>(1 + random() % 255);
    EXPECT_FALSE(errorOf(bad).empty()) << "byte " << at;
  }
  std::vector<std::uint8_t> bad = bytes;
  bad[bytes.size() / 2] ^= 0x10;
  EXPECT_NE(errorOf(bad).find("checksum"), std::string::npos) << errorOf(bad);
}

// Garbage behind a valid checksum (as a buggy or hostile writer would produce) must be
// caught by the parser itself: random bytes rewritten, the checksum recomputed.
TEST(RoadmapFile, ParserSurvivesGarbageWithAValidChecksum) {
  const std::vector<std::uint8_t> bytes = RoadmapFile::encode(smallRoadmap());
  std::mt19937 random(2);
  int rejected = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<std::uint8_t> bad = bytes;
    const int flips = 1 + static_cast<int>(random() % 4);
    for (int f = 0; f < flips; ++f)
      bad[20 + random() % (bad.size() - 24)] = static_cast<std::uint8_t>(random());
    patchChecksum(bad);
    try {
      const Roadmap r = RoadmapFile::decode(bad, "garbage");
      EXPECT_EQ(r.sphereCount(), smallRoadmap().sphereCount());  // only values changed
    } catch (const camctl::Error&) {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 100);
  // A huge sphere count is refused before allocating.
  std::vector<std::uint8_t> huge = bytes;
  const std::size_t spheresAt = bytes.size() - 4;  // locate the count: search for it
  (void)spheresAt;
  const std::uint32_t count = static_cast<std::uint32_t>(smallRoadmap().sphereCount());
  for (std::size_t at = 20; at + 4 < huge.size(); ++at) {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(huge[at + k]) << (8 * k);
    if (v != count) continue;
    std::vector<std::uint8_t> candidate = huge;
    for (int k = 0; k < 4; ++k) candidate[at + k] = 0xFF;
    patchChecksum(candidate);
    EXPECT_THROW(RoadmapFile::decode(candidate, "huge"), camctl::Error);
  }
}

TEST(RoadmapFile, WrongMagicVersionAndSceneAreNamed) {
  std::vector<std::uint8_t> bytes = RoadmapFile::encode(smallRoadmap());
  std::vector<std::uint8_t> magic = bytes;
  magic[0] = 'X';
  EXPECT_NE(errorOf(magic).find("magic"), std::string::npos);
  for (const std::uint8_t unknown : {0, 4}) {
    std::vector<std::uint8_t> version = bytes;
    version[8] = unknown;
    patchChecksum(version);
    EXPECT_NE(errorOf(version).find("version " + std::to_string(unknown) + " is not supported"),
              std::string::npos)
        << errorOf(version);
    EXPECT_NE(errorOf(version).find("x.camroadmap"), std::string::npos);
  }

  camctl::TriangleSoup other = camctl::test::furnishedRoom();
  other.addTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  try {
    RoadmapFile::decode(bytes, "room.camroadmap", &other);
    FAIL();
  } catch (const camctl::Error& e) {
    EXPECT_NE(std::string(e.what()).find("different scene"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("room.camroadmap"), std::string::npos) << e.what();
  }
  const camctl::TriangleSoup same = camctl::test::furnishedRoom();
  EXPECT_NO_THROW(RoadmapFile::decode(bytes, "room.camroadmap", &same));
}

TEST(RoadmapFile, MissingOrUnwritablePathsThrow) {
  const fs::path dir = tempDir();
  EXPECT_THROW(RoadmapFile::read(dir / "missing.camroadmap"), camctl::Error);
  EXPECT_THROW(RoadmapFile::read(dir), camctl::Error);
  EXPECT_THROW(RoadmapFile::write(dir / "no" / "such" / "dir.camroadmap", smallRoadmap()),
               camctl::Error);
  // A file in the way of the rename: a directory with the target's name.
  fs::create_directories(dir / "taken.camroadmap" / "x");
  EXPECT_THROW(RoadmapFile::write(dir / "taken.camroadmap", smallRoadmap()), camctl::Error);
  // No temporary files are left behind.
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir))
    entries += e.path().filename() != "taken.camroadmap";
  EXPECT_EQ(entries, 0u);
  fs::remove_all(dir);
}

// One case per corruption class, each with its exact message.
TEST(RoadmapFile, EachCorruptionClassIsNamed) {
  const std::string file = "roadmap file 'x.camroadmap': ";
  const std::vector<std::uint8_t> bytes = RoadmapFile::encode(smallRoadmap());
  EXPECT_EQ(errorOf({}), file + "truncated: the file is empty");
  EXPECT_EQ(errorOf(std::span(bytes).first(12)), file + "truncated: 12 bytes, not even a header");
  std::vector<std::uint8_t> magic = bytes;
  magic[7] = 'X';
  EXPECT_EQ(errorOf(magic), file + "not a camctl roadmap file (wrong magic)");
  // A declared size beyond the file, or short of it.
  std::vector<std::uint8_t> huge = bytes;
  putU32(huge, 12, 0xFFFFFFFFu);
  putU32(huge, 16, 0xFFFFFFFFu);
  EXPECT_EQ(errorOf(huge),
            file + "truncated: " + std::to_string(bytes.size()) + " of 18446744073709551615 bytes");
  std::vector<std::uint8_t> shorter = bytes;
  putU32(shorter, 12, static_cast<std::uint32_t>(bytes.size() - 1));
  EXPECT_EQ(errorOf(shorter), file + "corrupted: " + std::to_string(bytes.size()) +
                                  " bytes where the header says " +
                                  std::to_string(bytes.size() - 1));
}

// Behind a valid checksum: counts larger than the file fail before anything is allocated;
// bad flags, NaN settings and trailing bytes are named.
TEST(RoadmapFile, HostileContentBehindAValidChecksumIsNamed) {
  const std::string file = "roadmap file 'x.camroadmap': ";
  const Roadmap& roadmap = smallRoadmap();
  const std::vector<std::uint8_t> bytes = RoadmapFile::encode(roadmap);
  const std::size_t spheresAt = sphereCountOffset(roadmap);
  ASSERT_EQ(bytes[spheresAt], roadmap.sphereCount() & 0xFF) << "layout changed";
  const std::size_t left = bytes.size() - 4 - spheresAt - 4;  // after the count
  std::vector<std::uint8_t> spheres = bytes;
  putU32(spheres, spheresAt, 0xFFFFFFFFu);
  patchChecksum(spheres);
  EXPECT_EQ(errorOf(spheres), file + "corrupted: sphere count 4294967295 exceeds the remaining " +
                                  std::to_string(left) + " bytes");
  std::vector<std::uint8_t> fine = bytes;
  putU32(fine, 20 + 37, 0x10000000u);  // the fine region count, after cell sizes and bounds
  patchChecksum(fine);
  EXPECT_NE(errorOf(fine).find(file + "corrupted: fine region count 268435456 exceeds"),
            std::string::npos)
      << errorOf(fine);
  std::vector<std::uint8_t> flag = bytes;
  flag[20 + 12] = 7;  // the bounds flag
  patchChecksum(flag);
  EXPECT_EQ(errorOf(flag), file + "corrupted: bad bounds flag");
  std::vector<std::uint8_t> nan = bytes;
  putU32(nan, 20, 0x7FC00000u);  // cellSize = NaN
  patchChecksum(nan);
  EXPECT_EQ(errorOf(nan).rfind(file + "corrupted: invalid build settings (", 0), 0u)
      << errorOf(nan);
  // Bytes after the last table, with size and checksum made consistent.
  std::vector<std::uint8_t> longer = bytes;
  longer.insert(longer.end() - 4, {1, 2, 3});
  putU32(longer, 12, static_cast<std::uint32_t>(longer.size()));
  patchChecksum(longer);
  EXPECT_EQ(errorOf(longer), file + "corrupted: 3 unread bytes");
}

// Seeds, the seed fill's figures and the occluder fingerprint survive the file (version 2).
TEST(RoadmapFile, RoundTripKeepsSeedsAndDroppedSpheres) {
  const camctl::CollisionScene scene(camctl::test::twoSealedRooms());
  camctl::TriangleSoup shell;
  camctl::addBox(shell, {0, 0, 0}, {6, 6, 3});
  const camctl::CollisionScene occluders(std::move(shell));
  camctl::RoadmapSettings settings = camctl::test::coarseSettings();
  settings.cellSize = 0.75f;
  settings.visibilityRays = 4;
  settings.earlyOutRays = 4;
  settings.bounds = camctl::Aabb{Eigen::Vector3f(-2, -2, -2), Eigen::Vector3f(16, 8, 5)};
  settings.seeds = {Eigen::Vector3f(3, 3, 1.5f), Eigen::Vector3f(50, 50, 50)};
  const Roadmap roadmap = camctl::RoadmapBuilder(scene, settings, &occluders).build();
  ASSERT_GT(roadmap.info().droppedSpheres, 0u);
  ASSERT_EQ(roadmap.info().unreachedSeeds.size(), 1u);
  const std::vector<std::uint8_t> bytes = RoadmapFile::encode(roadmap);
  EXPECT_EQ(bytes[8], RoadmapFile::kFormatVersion);
  const Roadmap back = RoadmapFile::decode(bytes, "seeded.camroadmap", &scene.triangles());
  EXPECT_EQ(back, roadmap);
  EXPECT_EQ(back.info().settings.seeds, settings.seeds);
  EXPECT_EQ(back.info().droppedSpheres, roadmap.info().droppedSpheres);
  EXPECT_EQ(back.info().droppedVolumeShare, roadmap.info().droppedVolumeShare);
  EXPECT_EQ(back.info().unreachedSeeds, std::vector<std::uint32_t>{1});
  EXPECT_EQ(back.info().occluderFingerprint, occluders.triangles().fingerprint());
  // The sphere count sits where the layout says.
  std::uint32_t count = 0;
  for (int k = 0; k < 4; ++k)
    count |= static_cast<std::uint32_t>(bytes[sphereCountOffset(roadmap) + k]) << (8 * k);
  EXPECT_EQ(count, roadmap.sphereCount());
  // An unreached seed index beyond the seeds is corruption.
  std::vector<std::uint8_t> bad = bytes;
  putU32(bad, sphereCountOffset(roadmap) - 12, 7);
  patchChecksum(bad);
  EXPECT_NE(errorOf(bad).find("unreached seed 7"), std::string::npos) << errorOf(bad);
}

void setVersion(std::vector<std::uint8_t>& bytes, std::uint32_t version) {
  putU32(bytes, 8, version);
  for (int k = 0; k < 8; ++k) bytes[12 + k] = static_cast<std::uint8_t>(bytes.size() >> (8 * k));
  patchChecksum(bytes);
}

void erase(std::vector<std::uint8_t>& bytes, std::size_t at, std::size_t count) {
  bytes.erase(bytes.begin() + static_cast<std::ptrdiff_t>(at),
              bytes.begin() + static_cast<std::ptrdiff_t>(at + count));
}

// The version 2 layout of a per-pair roadmap (the layout the version 2 writer of git
// history wrote): no visibility storage settings (9 bytes after the seeds), no kind byte
// before the visibility table.
std::vector<std::uint8_t> versionTwo(const Roadmap& roadmap) {
  EXPECT_NE(roadmap.visibility().perPair(), nullptr);
  std::vector<std::uint8_t> bytes = RoadmapFile::encode(roadmap);
  erase(bytes, visibilityOffset(roadmap), 1);
  const camctl::RoadmapSettings& s = roadmap.info().settings;
  erase(bytes, 20 + 70 + 28 * s.fineRegions.size() + 12 * s.seeds.size(), 9);
  setVersion(bytes, 2);
  return bytes;
}

// The version 1 layout of a roadmap without seeds (the layout the version 1 writer of
// git history wrote): version 2 without the seed count after the settings and without the
// seed fill and occluder fields after the statistics.
std::vector<std::uint8_t> versionOne(const Roadmap& roadmap) {
  EXPECT_TRUE(roadmap.info().settings.seeds.empty());
  std::vector<std::uint8_t> bytes = versionTwo(roadmap);
  erase(bytes, sphereCountOffset(roadmap) - 9 - 28, 28);
  erase(bytes, 20 + 66 + 28 * roadmap.info().settings.fineRegions.size(), 4);
  setVersion(bytes, 1);
  return bytes;
}

// Version 1 files (before seeds) still read: no seeds, nothing dropped; rewritten, they
// are version 3. The fuzz corpus' room.camroadmap is the version 1 writer's own output (of
// an empty roadmap); versionOne() gives one with spheres, fine regions and visibility.
TEST(RoadmapFile, VersionOneFilesStillRead) {
  const fs::path file =
      fs::path(CAMCTL_SOURCE_DIR) / "tests/core/planning/data/room-format-v1.camroadmap";
  EXPECT_EQ(RoadmapFile::versionOf(file), 1u);
  const Roadmap empty = RoadmapFile::read(file);
  EXPECT_EQ(empty.sphereCount(), 0u);
  EXPECT_TRUE(empty.info().settings.seeds.empty());
  EXPECT_EQ(empty.info().droppedSpheres, 0u);

  const Roadmap& roadmap = smallRoadmap();
  const std::vector<std::uint8_t> bytes = versionOne(roadmap);
  EXPECT_EQ(bytes.size() + 42, RoadmapFile::encode(roadmap).size());
  const camctl::TriangleSoup room = camctl::test::furnishedRoom();
  const Roadmap old = RoadmapFile::decode(bytes, "old.camroadmap", &room);
  EXPECT_EQ(old.spheres().size(), roadmap.spheres().size());
  EXPECT_EQ(old.visibility(), roadmap.visibility());
  // An old file's table is per-pair, and its settings say so (the default is auto).
  EXPECT_EQ(old.info().settings.visibilityStorage, camctl::VisibilityStorage::PerPair);
  camctl::RoadmapBuildInfo info = old.info();
  info.settings.visibilityStorage = roadmap.info().settings.visibilityStorage;
  EXPECT_EQ(info, roadmap.info());
  EXPECT_EQ(old.info().droppedSpheres, 0u);
  EXPECT_EQ(old.info().occluderFingerprint, 0u);
  const std::vector<std::uint8_t> again = RoadmapFile::encode(old);
  EXPECT_EQ(again[8], 3u);
  EXPECT_EQ(RoadmapFile::decode(again, "again.camroadmap"), old);
}

// Version 2 files (before the clustered table) still read as per-pair roadmaps; versionTwo()
// gives one with spheres, fine regions and visibility.
TEST(RoadmapFile, VersionTwoFilesStillRead) {
  const Roadmap& roadmap = smallRoadmap();
  const Roadmap old = RoadmapFile::decode(versionTwo(roadmap), "old.camroadmap");
  EXPECT_EQ(old.visibility(), roadmap.visibility());
  EXPECT_EQ(old.info().settings.visibilityStorage, camctl::VisibilityStorage::PerPair);
  EXPECT_EQ(old.info().settings.fineRegions.size(), 1u);
}

// The clustered table (version 3) survives the file exactly, through disk too.
TEST(RoadmapFile, ClusteredRoundTripIsExact) {
  const Roadmap& roadmap = clusteredRoadmap();
  ASSERT_EQ(roadmap.visibility().kind(), camctl::RoadmapVisibility::Kind::Clustered);
  const camctl::ClusteredVisibilityTable& table = *roadmap.visibility().clustered();
  ASSERT_GT(table.clusterCount(), 4u);
  ASSERT_GT(table.nearPairs(), 0u);
  const std::vector<std::uint8_t> bytes = RoadmapFile::encode(roadmap);
  EXPECT_EQ(bytes[visibilityOffset(roadmap)], 2u) << "the clustered kind";
  EXPECT_EQ(RoadmapFile::decode(bytes, "c.camroadmap"), roadmap);
  const fs::path dir = tempDir();
  RoadmapFile::write(dir / "c.camroadmap", roadmap);
  const Roadmap back = RoadmapFile::read(dir / "c.camroadmap");
  EXPECT_EQ(back, roadmap);
  EXPECT_EQ(back.info().settings.visibilityStorage, camctl::VisibilityStorage::Clustered);
  EXPECT_EQ(back.visibility().row(3), roadmap.visibility().row(3));
  fs::remove_all(dir);
}

TEST(RoadmapFile, EveryTruncationOfAClusteredFileIsRejected) {
  const std::vector<std::uint8_t> bytes = RoadmapFile::encode(clusteredRoadmap());
  for (std::size_t size = 0; size < bytes.size(); ++size)
    EXPECT_FALSE(errorOf(std::span(bytes).first(size)).empty()) << size;
}

// One case per corruption class of the clustered section, behind a valid checksum.
TEST(RoadmapFile, ClusteredCorruptionClassesAreNamed) {
  const std::string file = "roadmap file 'x.camroadmap': corrupted: ";
  const Roadmap& roadmap = clusteredRoadmap();
  const camctl::ClusteredVisibilityTable::Data& d = roadmap.visibility().clustered()->data();
  const std::vector<std::uint8_t> bytes = RoadmapFile::encode(roadmap);
  const std::size_t kindAt = visibilityOffset(roadmap);
  const std::size_t clusterOfAt = kindAt + 1 + 8;  // after the distance and cluster size
  const std::size_t cellsAt = clusterOfAt + 8 + 4 * d.clusterOf.size();
  const std::size_t rowsAt = cellsAt + 8 + 12 * d.cells.size();
  const std::size_t columnsAt = rowsAt + 8 + 4 * d.rowStart.size();
  const std::size_t pairsAt = columnsAt + 8 + 5 * d.columns.size() + 8;
  const auto c = static_cast<std::uint32_t>(d.cells.size());
  auto patched = [&](auto&& change) {
    std::vector<std::uint8_t> b = bytes;
    change(b);
    patchChecksum(b);
    return errorOf(b);
  };
  EXPECT_EQ(patched([&](auto& b) { b[kindAt] = 7; }), file + "unknown visibility table kind 7");
  // Counts: beyond the bytes left (before allocating), or inconsistent with each other.
  EXPECT_EQ(patched([&](auto& b) {
              putU64(b, clusterOfAt, 1ull << 40);
            }).rfind(file + "sphere cluster count 1099511627776 exceeds the remaining", 0),
            0u);
  EXPECT_EQ(patched([&](auto& b) { putU64(b, pairsAt, 3); }),
            file + "3 cluster pair values for " + std::to_string(c) + " clusters");
  EXPECT_EQ(patched([&](auto& b) {
              putU64(b, cellsAt, 1ull << 61);
            }).rfind(file + "cluster cell count 2305843009213693952 exceeds", 0),
            0u);
  // A cluster index out of range.
  EXPECT_EQ(patched([&](auto& b) { putU32(b, clusterOfAt + 8, c); }),
            file + "clustered visibility table: sphere 0 in cluster " + std::to_string(c) + " of " +
                std::to_string(c));
  // Cells out of order (the first two swapped) or outside the grid.
  EXPECT_EQ(patched([&](auto& b) {
              std::swap_ranges(b.begin() + static_cast<std::ptrdiff_t>(cellsAt + 8),
                               b.begin() + static_cast<std::ptrdiff_t>(cellsAt + 20),
                               b.begin() + static_cast<std::ptrdiff_t>(cellsAt + 20));
            }),
            file + "clustered visibility table: clusters out of order at cluster 1");
  EXPECT_EQ(patched([&](auto& b) { putU32(b, cellsAt + 8, 0xFFFFFFFFu); }),
            file + "clustered visibility table: cluster 0 has a cell outside the grid");
  // Row starts that do not match the entries; a column out of range.
  EXPECT_EQ(patched([&](auto& b) { putU32(b, rowsAt + 8, 1); }),
            file + "clustered visibility table: near pairs whose rows do not match their entries");
  EXPECT_EQ(patched([&](auto& b) {
              putU32(b, columnsAt + 8, static_cast<std::uint32_t>(d.clusterOf.size()));
            }).rfind(file + "clustered visibility table: near pair with a column out of order", 0),
            0u);
  // Bad distance and cluster size.
  EXPECT_EQ(patched([&](auto& b) { putU32(b, kindAt + 5, 0x7FC00000u); }),
            file + "clustered visibility table: the cluster size is not a number > 0");
  EXPECT_EQ(patched([&](auto& b) { putU32(b, kindAt + 1, 0xBF800000u); }),
            file + "clustered visibility table: the visibility distance is not a number ≥ 0");
  // A table for another sphere count than the roadmap's (one sphere fewer in the table).
  EXPECT_NE(patched([&](auto& b) { putU64(b, clusterOfAt, d.clusterOf.size() - 1); }), "");
  // A bad visibility storage in the settings.
  const camctl::RoadmapSettings& s = roadmap.info().settings;
  EXPECT_EQ(
      patched([&](auto& b) {
        b[20 + 70 + 28 * s.fineRegions.size()] = 5;
      }).rfind(file + "invalid build settings (roadmap settings: unknown visibility storage", 0),
      0u);
}
