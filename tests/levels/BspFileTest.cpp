// BspFile::validate: every level of Debian's OpenArena packages passes; crafted and damaged
// files — random bytes after a valid header, lumps outside the file or of a negative or
// huge length, lumps that are not whole records, faces whose references leave their lumps,
// unknown face types, bad patch sizes, visibility data past its lump — are refused with one
// error naming the file and the problem, in bounded memory, before OSG's plugin sees them.
#include "osgCamCtl/levels/BspFile.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "OpenArenaTestSupport.h"
#include "camctl/Error.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

using namespace openarena_test;
using osgCamCtl::BspFile;

namespace {

void put(std::string& bytes, std::int32_t v) {
  for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

// A level built lump by lump: the directory says where each one is.
struct Level {
  std::array<std::string, BspFile::kLumps> lumps;
  std::int32_t version = 46;

  std::string bytes() const {
    std::string header = "IBSP", body;
    put(header, version);
    std::int32_t offset = static_cast<std::int32_t>(BspFile::kHeaderBytes);
    for (const std::string& lump : lumps) {
      put(header, offset);
      put(header, static_cast<std::int32_t>(lump.size()));
      offset += static_cast<std::int32_t>(lump.size());
      body += lump;
    }
    return header + body;
  }
};

// One shader, nine vertices, six mesh vertices and one face of `type` over them.
Level validLevel(std::int32_t type = 1, std::int32_t meshIndex = 2, std::int32_t shader = 0,
                 std::int32_t patchWidth = 3) {
  Level level;
  level.lumps[1] = std::string(72, '\0');  // a shader
  level.lumps[10] = std::string(9 * 44, '\0');
  for (std::int32_t index : {0, 1, 2, 0, meshIndex, 3}) put(level.lumps[11], index);
  std::string face;
  for (std::int32_t v : {shader, -1, type, 0, 9, 0, 6, -1}) put(face, v);
  face += std::string(96 - face.size(), '\0');
  put(face, patchWidth);
  put(face, 3);
  level.lumps[13] = face;
  return level;
}

std::string errorOf(const std::string& bytes) {
  TempFolder folder;
  const fs::path file = folder.path() / "level.bsp";
  std::ofstream(file, std::ios::binary) << bytes;
  try {
    BspFile::validate(file);
  } catch (const camctl::Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    return message;
  }
  return "<accepted>";
}

std::string withLump(int lump, std::int32_t offset, std::int32_t length) {
  std::string bytes = validLevel().bytes();
  std::string field;
  put(field, offset);
  put(field, length);
  bytes.replace(8 + 8 * lump, 8, field);
  return bytes;
}

}  // namespace

TEST(BspFile, EveryOpenArenaLevelPasses) {
  REQUIRE_OPENARENA_DATA();
  TempFolder cache;
  const osgCamCtl::OpenArenaLevel levels(cache.path(), kPackageData);
  const std::vector<std::string> names = levels.mapNames();
  ASSERT_GE(names.size(), 20u);
  for (const std::string& name : names)
    EXPECT_NO_THROW(BspFile::validate(levels.unpack(name).bsp)) << name;
}

TEST(BspFile, AMinimalLevelPassesAndEachDamageIsNamed) {
  EXPECT_EQ(errorOf(validLevel().bytes()), "<accepted>");
  EXPECT_EQ(errorOf(validLevel(2).bytes()), "<accepted>");  // a 3 x 3 patch needs 9 vertices
  EXPECT_NE(errorOf("IBSP").find("shorter than a .bsp header"), std::string::npos);
  EXPECT_NE(errorOf("RBSP" + validLevel().bytes().substr(4)).find("no IBSP magic"),
            std::string::npos);
  Level v47 = validLevel();
  v47.version = 47;
  EXPECT_NE(errorOf(v47.bytes()).find("version 47"), std::string::npos);
  EXPECT_NE(errorOf(withLump(13, 144, 1 << 30)).find("faces lump lies outside the file"),
            std::string::npos);
  EXPECT_NE(errorOf(withLump(10, -8, 44)).find("vertices lump lies outside"), std::string::npos);
  EXPECT_NE(errorOf(withLump(10, 144, -44)).find("vertices lump lies outside"), std::string::npos);
  Level ragged = validLevel();
  ragged.lumps[10] += "x";
  EXPECT_NE(errorOf(ragged.bytes()).find("not a whole number of records"), std::string::npos);
  EXPECT_NE(errorOf(validLevel(1, 2, 5).bytes()).find("missing shader"), std::string::npos);
  EXPECT_NE(errorOf(validLevel(9).bytes()).find("unknown type 9"), std::string::npos);
  EXPECT_NE(errorOf(validLevel(3, 9).bytes()).find("indexes past its vertices"), std::string::npos);
  EXPECT_NE(errorOf(validLevel(2, 2, 0, 4).bytes()).find("patch of a bad size"), std::string::npos);
  Level beyond = validLevel();
  std::string face = beyond.lumps[13];
  std::string count;
  put(count, 400);  // n_vertexes
  face.replace(16, 4, count);
  beyond.lumps[13] = face;
  EXPECT_NE(errorOf(beyond.bytes()).find("vertices outside the vertex lump"), std::string::npos);
  Level vis = validLevel();
  put(vis.lumps[16], 1000);
  put(vis.lumps[16], 1000);
  EXPECT_NE(errorOf(vis.bytes()).find("visibility data runs past its lump"), std::string::npos);
}

TEST(BspFile, RandomBytesAfterAValidHeaderAreRefused) {
  // The crafted file of the field report: an IBSP v46 header, then 200 random bytes.
  std::mt19937 random(46);
  for (int trial = 0; trial < 50; ++trial) {
    std::string bytes = "IBSP";
    put(bytes, 46);
    for (int i = 0; i < 200; ++i) bytes.push_back(static_cast<char>(random()));
    EXPECT_NE(errorOf(bytes), "<accepted>") << "trial " << trial;
  }
}

namespace {

// What problem() says of `bytes` read from memory ("" when it passes).
std::string streamProblem(const std::string& bytes) {
  std::istringstream in(bytes);
  return BspFile::problem(in).value_or("");
}

}  // namespace

// The in-memory check says what the file check says, one damage class at a time.
TEST(BspFile, StreamsNameEachDamageClass) {
  EXPECT_EQ(streamProblem(validLevel().bytes()), "");
  EXPECT_EQ(streamProblem(validLevel(2).bytes()), "");
  EXPECT_EQ(streamProblem(""), "shorter than a .bsp header");
  EXPECT_EQ(streamProblem(validLevel().bytes().substr(0, BspFile::kHeaderBytes - 1)),
            "shorter than a .bsp header");
  // Truncated after the header: every lump the directory names now lies outside.
  EXPECT_EQ(streamProblem(validLevel().bytes().substr(0, BspFile::kHeaderBytes + 10)),
            "its shaders lump lies outside the file");
  EXPECT_EQ(streamProblem("IBSP" + std::string(BspFile::kHeaderBytes, '\0')),
            "BSP version 0, not 46");
  // Offsets and lengths: negative, past the end, or overflowing int32 when added.
  EXPECT_EQ(streamProblem(withLump(13, -1, 104)), "its faces lump lies outside the file");
  EXPECT_EQ(streamProblem(withLump(13, 0x7FFFFFFF, 0x7FFFFFFF)),
            "its faces lump lies outside the file");
  // Out-of-range indices and sizes in a face.
  EXPECT_EQ(streamProblem(validLevel(1, 2, -1).bytes()), "face 0 names a missing shader");
  EXPECT_EQ(streamProblem(validLevel(1, -1).bytes()), "face 0 indexes past its vertices");
  EXPECT_EQ(streamProblem(validLevel(2, 2, 0, 1).bytes()), "face 0 is a patch of a bad size");
  Level lightmap = validLevel();
  std::string index;
  put(index, -4);
  lightmap.lumps[13].replace(28, 4, index);
  EXPECT_EQ(streamProblem(lightmap.bytes()), "face 0 has a bad lightmap index -4");
  Level meshVerts = validLevel();
  std::string count;
  put(count, 0x7FFFFFFF);  // n_meshverts far beyond the lump
  meshVerts.lumps[13].replace(24, 4, count);
  EXPECT_EQ(streamProblem(meshVerts.bytes()), "face 0 uses mesh vertices outside their lump");
  // Visibility data: a header cut short, or vectors larger than the lump (no allocation).
  Level shortVis = validLevel();
  shortVis.lumps[16] = "1234";
  EXPECT_EQ(streamProblem(shortVis.bytes()), "its visibility data is shorter than its header");
  Level hugeVis = validLevel();
  put(hugeVis.lumps[16], 0x7FFFFFFF);
  put(hugeVis.lumps[16], 0x7FFFFFFF);
  EXPECT_EQ(streamProblem(hugeVis.bytes()), "its visibility data runs past its lump");
}

namespace {

// validLevel() with a plane, a brush of one side, a model, a node and a leaf brush: each
// argument is the index the record holds.
Level brushLevel(std::int32_t sidePlane = 0, std::int32_t brushFirstSide = 0,
                 std::int32_t brushSides = 1, std::int32_t modelFirstBrush = 0,
                 std::int32_t modelFaces = 1, float planeX = 1.0f) {
  Level level = validLevel();
  auto putFloat = [](std::string& bytes, float v) {
    std::int32_t bits;
    std::memcpy(&bits, &v, sizeof(bits));
    put(bytes, bits);
  };
  for (float v : {planeX, 0.0f, 0.0f, 64.0f}) putFloat(level.lumps[2], v);
  for (std::int32_t v : {brushFirstSide, brushSides, 0}) put(level.lumps[8], v);
  for (std::int32_t v : {sidePlane, 0}) put(level.lumps[9], v);
  level.lumps[7] = std::string(24, '\0');
  for (std::int32_t v : {0, modelFaces, modelFirstBrush, 1}) put(level.lumps[7], v);
  put(level.lumps[6], 0);  // a leaf brush
  std::string node;        // plane, children, mins, maxs
  for (std::int32_t v : {0, -1, -1, 0, 0, 0, 0, 0, 0}) put(node, v);
  level.lumps[3] = node;
  return level;
}

}  // namespace

// The brush lumps (#18): every index a brush, brush side, leaf brush, node or model holds
// is in range, planes are finite, brushes have a bounded number of sides.
TEST(BspFile, BrushLumpsAreCheckedIndexByIndex) {
  EXPECT_EQ(streamProblem(brushLevel().bytes()), "");
  EXPECT_EQ(streamProblem(brushLevel(1).bytes()), "brush side 0 names a missing plane");
  EXPECT_EQ(streamProblem(brushLevel(-1).bytes()), "brush side 0 names a missing plane");
  EXPECT_EQ(streamProblem(brushLevel(0, 1).bytes()), "brush 0 uses sides outside their lump");
  EXPECT_EQ(streamProblem(brushLevel(0, 0, -1).bytes()), "brush 0 uses sides outside their lump");
  EXPECT_EQ(streamProblem(brushLevel(0, 0x7FFFFFFF, 0x7FFFFFFF).bytes()),
            "brush 0 uses sides outside their lump");
  EXPECT_EQ(streamProblem(brushLevel(0, 0, 1, 1).bytes()),
            "model 0 uses brushes outside their lump");
  EXPECT_EQ(streamProblem(brushLevel(0, 0, 1, 0, 2).bytes()),
            "model 0 uses faces outside their lump");
  EXPECT_EQ(streamProblem(brushLevel(0, 0, 1, 0, 1, std::nanf("")).bytes()),
            "plane 0 is not finite");
  EXPECT_EQ(streamProblem(brushLevel(0, 0, 1, 0, 1, 1e30f).bytes()), "plane 0 is not finite");
  EXPECT_EQ(streamProblem(brushLevel(0, 0, 1, 0, 1, 0.0f).bytes()), "plane 0 has no unit normal");
  Level shader = brushLevel();
  std::string bad;
  put(bad, 7);
  shader.lumps[8].replace(8, 4, bad);
  EXPECT_EQ(streamProblem(shader.bytes()), "brush 0 names a missing shader");
  Level sideShader = brushLevel();
  sideShader.lumps[9].replace(4, 4, bad);
  EXPECT_EQ(streamProblem(sideShader.bytes()), "brush side 0 names a missing shader");
  Level leaf = brushLevel();
  leaf.lumps[6] = bad;
  EXPECT_EQ(streamProblem(leaf.bytes()), "leaf brush 0 names a missing brush");
  Level node = brushLevel();
  node.lumps[3].replace(0, 4, bad);
  EXPECT_EQ(streamProblem(node.bytes()), "node 0 names a missing plane");
  // More sides than any compiler writes: bounded work for the polygons, refused.
  Level many = brushLevel(0, 0, BspFile::kMaxBrushSides + 1);
  for (int i = 0; i < BspFile::kMaxBrushSides; ++i) many.lumps[9] += many.lumps[9].substr(0, 8);
  EXPECT_EQ(streamProblem(many.bytes()), "brush 0 has too many sides");
  // Through the file: camctl::Error naming it.
  EXPECT_NE(errorOf(brushLevel(5).bytes()).find("names a missing plane"), std::string::npos);
}
