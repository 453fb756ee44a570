// Writes the generated seeds of fuzz/corpus/ with our own writers: a tiny roadmap
// (RoadmapFile::encode), 2³ LUTs (formatCube) and a hand-assembled .bsp, each with a few
// damaged copies. Usage: make_fuzz_seeds CORPUS_DIR (the committed seeds were made so).
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "camctl/color/CubeFile.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/geometry/Shapes.h"
#include "camctl/planning/RoadmapBuilder.h"
#include "camctl/planning/RoadmapFile.h"

namespace fs = std::filesystem;

namespace {

void save(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
}

std::string text(const std::vector<std::uint8_t>& bytes) {
  return {bytes.begin(), bytes.end()};
}

// A 6 × 4 × 3 room with a pillar: a handful of spheres, a few hundred bytes.
camctl::Roadmap tinyRoadmap() {
  camctl::TriangleSoup soup;
  camctl::addBox(soup, {0, 0, 0}, {6, 4, 3});
  camctl::addBox(soup, {2.5f, 1.5f, 0}, {3.5f, 2.5f, 3});
  const camctl::CollisionScene scene(soup);
  camctl::RoadmapSettings settings;
  settings.cellSize = 1.5f;
  settings.maxRadius = 1.5f;
  settings.visibilityRays = 8;
  settings.threads = 1;
  settings.bounds = scene.bounds();
  return camctl::RoadmapBuilder(scene, settings).build();
}

// A 12 × 6 × 3 hall with the clustered visibility table (format version 3): a few dozen
// spheres in clusters of 2·Δx, so it has near pairs and far cluster pairs; a few KB.
camctl::Roadmap clusteredRoadmap() {
  camctl::TriangleSoup soup;
  camctl::addBox(soup, {0, 0, 0}, {12, 6, 3});
  camctl::addBox(soup, {5.5f, 0, 0}, {6.5f, 4, 3});
  const camctl::CollisionScene scene(soup);
  camctl::RoadmapSettings settings;
  settings.cellSize = 0.75f;
  settings.maxRadius = 1.5f;
  settings.visibilityRays = 4;
  settings.earlyOutRays = 4;
  settings.threads = 1;
  settings.visibilityStorage = camctl::VisibilityStorage::Clustered;
  settings.clusterCells = 2.0f;
  return camctl::RoadmapBuilder(scene, settings).build();
}

void roadmapSeeds(const fs::path& dir) {
  const std::string file = text(camctl::RoadmapFile::encode(tinyRoadmap()));
  save(dir / "room.camroadmap", file);
  save(dir / "truncated.camroadmap", file.substr(0, file.size() / 2));
  std::string flipped = file;
  flipped[flipped.size() / 2] ^= 0x40;  // checksum mismatch
  save(dir / "flipped-byte.camroadmap", flipped);
  std::string version = file;
  version[8] = 99;  // versions 1 and 2 read
  save(dir / "version-99.camroadmap", version);
  // Version 3's clustered table, whole and cut inside its section.
  const std::string clustered = text(camctl::RoadmapFile::encode(clusteredRoadmap()));
  save(dir / "room-clustered.camroadmap", clustered);
  save(dir / "clustered-truncated.camroadmap", clustered.substr(0, clustered.size() - 40));
}

void cubeSeeds(const fs::path& dir) {
  const camctl::ColorLut3d identity(2);
  save(dir / "identity-2.cube", camctl::formatCube(identity, "identity"));
  const camctl::ColorLut3d wide(2, Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(2));
  const std::string cube = camctl::formatCube(wide);
  save(dir / "domain-2.cube", cube);
  save(dir / "truncated.cube", cube.substr(0, cube.size() - 12));
}

void put(std::string& bytes, std::int32_t v) {
  for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

// IBSP 46 with one shader, nine vertices, six mesh vertices, a polygon and a 3 × 3 patch
// face, and one visibility cluster: every lump the validator checks is present.
std::string tinyBsp() {
  std::array<std::string, 17> lumps;
  lumps[0] =
      "{\n\"classname\" \"worldspawn\"\n}\n{\n\"classname\" \"info_player_deathmatch\"\n"
      "\"origin\" \"0 0 24\"\n}\n";
  lumps[1] = std::string(72, '\0');
  lumps[10] = std::string(9 * 44, '\0');
  for (std::int32_t index : {0, 1, 2, 0, 2, 3}) put(lumps[11], index);
  for (std::int32_t type : {1, 2}) {
    std::string face;
    for (std::int32_t v : {0, -1, type, 0, 9, 0, type == 1 ? 6 : 0, -1}) put(face, v);
    face += std::string(96 - face.size(), '\0');
    put(face, 3);
    put(face, 3);
    lumps[13] += face;
  }
  put(lumps[16], 1);
  put(lumps[16], 1);
  lumps[16].push_back('\x01');
  std::string header = "IBSP", body;
  put(header, 46);
  std::int32_t offset = 8 + 8 * 17;
  for (const std::string& lump : lumps) {
    put(header, offset);
    put(header, static_cast<std::int32_t>(lump.size()));
    offset += static_cast<std::int32_t>(lump.size());
    body += lump;
  }
  return header + body;
}

void bspSeeds(const fs::path& dir) {
  const std::string bsp = tinyBsp();
  save(dir / "tiny.bsp", bsp);
  save(dir / "header-only.bsp", bsp.substr(0, 8 + 8 * 17));
  std::string outside = bsp;
  outside[8 + 8 * 13 + 5] = 0x7f;  // the faces lump's length: far past the end
  save(dir / "faces-outside.bsp", outside);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_fuzz_seeds CORPUS_DIR\n";
    return 2;
  }
  const fs::path corpus = argv[1];
  roadmapSeeds(corpus / "roadmap_file_fuzzer");
  cubeSeeds(corpus / "cube_file_fuzzer");
  bspSeeds(corpus / "bsp_file_fuzzer");
  return 0;
}
