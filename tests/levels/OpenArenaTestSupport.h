#pragma once
// What the OpenArena suites share: a temporary cache folder, the package data they require,
// and what a .bsp says about itself read straight from its lumps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <osg/BoundingBox>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "RequiredTestData.h"
#include "TestFiles.h"

namespace openarena_test {

namespace fs = std::filesystem;

inline const fs::path kPackageData = "/usr/share/games/openarena/baseoa";

using camctl_test::TempFolder;

// The package data is a declared dependency (RequiredTestData.h): without it these tests
// fail, or skip in an optional-data build.
#define REQUIRE_OPENARENA_DATA()                                             \
  CAMCTL_REQUIRE_TEST_DATA(fs::is_directory(kPackageData),                   \
                           "the OpenArena data folder " << kPackageData,     \
                           "install the Debian packages openarena-data and " \
                           "openarena-081-maps (scripts/install-deps.sh)")

// Where tests that only read maps unpack them: $CAMCTL_CACHE_DIR when set (shared between
// runs), else one temporary folder for the whole test process.
inline fs::path sharedLevelCache() {
  static const std::unique_ptr<TempFolder> temporary =
      std::getenv("CAMCTL_CACHE_DIR") ? nullptr : std::make_unique<TempFolder>("levels");
  return temporary ? temporary->path() : fs::path(std::getenv("CAMCTL_CACHE_DIR"));
}

// What a Quake 3 .bsp says about itself, read straight from its lumps (header: "IBSP",
// version 46, 17 (offset, length) pairs).
struct RawBsp {
  osg::BoundingBox vertexBounds;             // lump 10, 44-byte vertices: Quake units
  std::size_t triangles = 0;                 // lump 13, 104-byte faces: what the drawn faces make
  std::vector<std::uint32_t> brushContents;  // lump 8's brushes: their shader's content flags
};

inline RawBsp readRawBsp(const fs::path& bsp) {
  std::ifstream in(bsp, std::ios::binary);
  std::vector<char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto readInt = [&](std::size_t at) {
    std::int32_t v;
    std::memcpy(&v, data.data() + at, 4);
    return v;
  };
  RawBsp raw;
  if (data.size() < 8 + 17 * 8 || std::memcmp(data.data(), "IBSP", 4) != 0 || readInt(4) != 46)
    return raw;
  auto lump = [&](int i) { return std::pair(readInt(8 + 8 * i), readInt(12 + 8 * i)); };
  const auto [vertices, verticesSize] = lump(10);
  for (std::int32_t at = vertices; at + 44 <= vertices + verticesSize; at += 44) {
    float p[3];
    std::memcpy(p, data.data() + at, sizeof(p));
    raw.vertexBounds.expandBy(p[0], p[1], p[2]);
  }
  // Brush: first side, side count, shader; shader: name[64], surface and content flags.
  const auto [shaders, shadersSize] = lump(1);
  const auto [brushes, brushesSize] = lump(8);
  for (std::int32_t at = brushes; at + 12 <= brushes + brushesSize; at += 12) {
    const std::int32_t shader = readInt(at + 8);
    if (shader >= 0 && shader < shadersSize / 72)
      raw.brushContents.push_back(static_cast<std::uint32_t>(readInt(shaders + 72 * shader + 68)));
  }
  // Face: ..., type at +8, vertex count at +16, mesh index count at +24, patch size at +96.
  // Polygons are fans, meshes triangle lists, patches 3x3 pieces of 8x8x2 triangles each
  // (the plugin's tessellation); billboards make none.
  const auto [faces, facesSize] = lump(13);
  for (std::int32_t at = faces; at + 104 <= faces + facesSize; at += 104) {
    const int type = readInt(at + 8);
    if (type == 1) raw.triangles += std::max(0, readInt(at + 16) - 2);
    if (type == 3) raw.triangles += readInt(at + 24) / 3;
    if (type == 2)
      raw.triangles += ((readInt(at + 96) - 1) / 2) * ((readInt(at + 100) - 1) / 2) * 128;
  }
  return raw;
}

}  // namespace openarena_test
