#include "osgCamCtl/levels/BspFile.h"

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "camctl/Error.h"

namespace osgCamCtl {

namespace {

// The IBSP v46 lumps and their record sizes (1: text or bytes).
enum Lump : int {
  Entities,
  Shaders,
  Planes,
  Nodes,
  Leafs,
  LeafFaces,
  LeafBrushes,
  Models,
  Brushes,
  BrushSides,
  Vertexes,
  MeshVerts,
  Effects,
  Faces,
  Lightmaps,
  LightVols,
  VisData
};
constexpr std::array<std::int64_t, BspFile::kLumps> kRecordBytes = {
    1, 72, 16, 36, 48, 4, 4, 40, 12, 8, 44, 4, 72, 104, 128 * 128 * 3, 8, 1};
constexpr const char* kLumpNames[BspFile::kLumps] = {
    "entities",     "shaders", "planes",    "nodes",         "leafs",          "leaf faces",
    "leaf brushes", "models",  "brushes",   "brush sides",   "vertices",       "mesh vertices",
    "effects",      "faces",   "lightmaps", "light volumes", "visibility data"};

std::int32_t little(const unsigned char* p) {
  return static_cast<std::int32_t>(
      static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
      static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24);
}

float littleFloat(const unsigned char* p) {
  const std::uint32_t bits = static_cast<std::uint32_t>(little(p));
  float value;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

// What is wrong with the file; the public calls word it for their callers.
struct Problem {
  std::string why;
};

struct Checker {
  std::istream& in;
  std::int64_t size = 0;
  std::array<std::int64_t, BspFile::kLumps> offset{}, length{}, count{};

  [[noreturn]] void fail(const std::string& why) const { throw Problem{why}; }

  std::vector<unsigned char> read(int lump) {
    std::vector<unsigned char> bytes(static_cast<std::size_t>(length[lump]));
    in.seekg(offset[lump]);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), length[lump]))
      fail(std::string("cannot read its ") + kLumpNames[lump]);
    return bytes;
  }

  void header() {
    if (!in) fail("cannot open it");
    in.seekg(0, std::ios::end);
    size = static_cast<std::int64_t>(in.tellg());
    in.seekg(0);
    std::array<unsigned char, BspFile::kHeaderBytes> bytes{};
    if (size < static_cast<std::int64_t>(bytes.size()) ||
        !in.read(reinterpret_cast<char*>(bytes.data()), bytes.size()))
      fail("shorter than a .bsp header");
    if (std::memcmp(bytes.data(), "IBSP", 4) != 0) fail("not a Quake 3 .bsp (no IBSP magic)");
    if (little(bytes.data() + 4) != BspFile::kVersion)
      fail("BSP version " + std::to_string(little(bytes.data() + 4)) + ", not 46");
    for (int lump = 0; lump < BspFile::kLumps; ++lump) {
      offset[lump] = little(bytes.data() + 8 + 8 * lump);
      length[lump] = little(bytes.data() + 12 + 8 * lump);
      const std::string what = std::string("its ") + kLumpNames[lump] + " lump";
      if (offset[lump] < 0 || length[lump] < 0 || offset[lump] + length[lump] > size)
        fail(what + " lies outside the file");
      if (length[lump] % kRecordBytes[lump] != 0) fail(what + " is not a whole number of records");
      count[lump] = length[lump] / kRecordBytes[lump];
      if (kRecordBytes[lump] > 1 && count[lump] > BspFile::kMaxRecords)
        fail(what + " holds too many records");
    }
  }

  void faces() {
    const std::vector<unsigned char> faces = read(Faces), meshVerts = read(MeshVerts);
    for (std::int64_t i = 0; i < count[Faces]; ++i) {
      const unsigned char* f = faces.data() + i * kRecordBytes[Faces];
      const std::int32_t shader = little(f), type = little(f + 8), vertex = little(f + 12),
                         vertices = little(f + 16), meshVert = little(f + 20),
                         meshVertCount = little(f + 24), lightmap = little(f + 28);
      const std::string what = "face " + std::to_string(i);
      if (shader < 0 || shader >= count[Shaders]) fail(what + " names a missing shader");
      if (type < 1 || type > 4) fail(what + " has an unknown type " + std::to_string(type));
      // -1..-3: none, white, by vertex; beyond the lump: q3map2's external lightmaps (the
      // plugin draws those faces without one).
      if (lightmap < -3) fail(what + " has a bad lightmap index " + std::to_string(lightmap));
      if (vertex < 0 || vertices < 0 || std::int64_t{vertex} + vertices > count[Vertexes])
        fail(what + " uses vertices outside the vertex lump");
      if (meshVert < 0 || meshVertCount < 0 ||
          std::int64_t{meshVert} + meshVertCount > count[MeshVerts])
        fail(what + " uses mesh vertices outside their lump");
      for (std::int32_t k = 0; k < meshVertCount; ++k) {
        const std::int32_t index = little(meshVerts.data() + 4 * (std::int64_t{meshVert} + k));
        if (index < 0 || index >= vertices) fail(what + " indexes past its vertices");
      }
      if (type == 2) {  // a Bezier patch of size[0] × size[1] control points, odd sides
        const std::int32_t width = little(f + 96), height = little(f + 100);
        if (width < 3 || height < 3 || width % 2 == 0 || height % 2 == 0 ||
            std::int64_t{width} * height > vertices)
          fail(what + " is a patch of a bad size");
      }
    }
  }

  // [first, first + count) inside a lump of `records` records.
  static bool inRange(std::int32_t first, std::int32_t count, std::int64_t records) {
    return first >= 0 && count >= 0 && std::int64_t{first} + count <= records;
  }

  // Planes: finite, with a normal that is not zero (brush clipping divides by it).
  void planes() {
    const std::vector<unsigned char> planes = read(Planes);
    for (std::int64_t i = 0; i < count[Planes]; ++i) {
      const unsigned char* p = planes.data() + i * kRecordBytes[Planes];
      double squared = 0;
      for (int k = 0; k < 4; ++k) {
        const float v = littleFloat(p + 4 * k);
        if (!std::isfinite(v) || std::abs(v) > BspFile::kMaxCoordinate)
          fail("plane " + std::to_string(i) + " is not finite");
        if (k < 3) squared += double{v} * v;
      }
      if (squared < 0.25 || squared > 4.0)
        fail("plane " + std::to_string(i) + " has no unit normal");
    }
  }

  // Brushes, their sides, the leaves' brush lists, the nodes' planes and the models: every
  // index in range, and no brush with more sides than a compiler writes (a brush's polygons
  // cost sides² clips, so this bounds the work a crafted file can ask for).
  void brushes() {
    const std::vector<unsigned char> brushes = read(Brushes), sides = read(BrushSides);
    for (std::int64_t i = 0; i < count[Brushes]; ++i) {
      const unsigned char* b = brushes.data() + i * kRecordBytes[Brushes];
      const std::int32_t first = little(b), n = little(b + 4), shader = little(b + 8);
      const std::string what = "brush " + std::to_string(i);
      if (!inRange(first, n, count[BrushSides])) fail(what + " uses sides outside their lump");
      if (n > BspFile::kMaxBrushSides) fail(what + " has too many sides");
      if (shader < 0 || shader >= count[Shaders]) fail(what + " names a missing shader");
    }
    for (std::int64_t i = 0; i < count[BrushSides]; ++i) {
      const unsigned char* s = sides.data() + i * kRecordBytes[BrushSides];
      const std::int32_t plane = little(s), shader = little(s + 4);
      const std::string what = "brush side " + std::to_string(i);
      if (plane < 0 || plane >= count[Planes]) fail(what + " names a missing plane");
      if (shader < 0 || shader >= count[Shaders]) fail(what + " names a missing shader");
    }
    const std::vector<unsigned char> leafBrushes = read(LeafBrushes);
    for (std::int64_t i = 0; i < count[LeafBrushes]; ++i) {
      const std::int32_t brush = little(leafBrushes.data() + 4 * i);
      if (brush < 0 || brush >= count[Brushes])
        fail("leaf brush " + std::to_string(i) + " names a missing brush");
    }
    const std::vector<unsigned char> nodes = read(Nodes);
    for (std::int64_t i = 0; i < count[Nodes]; ++i) {
      const std::int32_t plane = little(nodes.data() + i * kRecordBytes[Nodes]);
      if (plane < 0 || plane >= count[Planes])
        fail("node " + std::to_string(i) + " names a missing plane");
    }
  }

  void models() {
    const std::vector<unsigned char> models = read(Models);
    for (std::int64_t i = 0; i < count[Models]; ++i) {
      const unsigned char* m = models.data() + i * kRecordBytes[Models];
      const std::string what = "model " + std::to_string(i);
      if (!inRange(little(m + 24), little(m + 28), count[Faces]))
        fail(what + " uses faces outside their lump");
      if (!inRange(little(m + 32), little(m + 36), count[Brushes]))
        fail(what + " uses brushes outside their lump");
    }
  }

  void visibility() {
    if (length[VisData] == 0) return;
    if (length[VisData] < 8) fail("its visibility data is shorter than its header");
    std::array<unsigned char, 8> bytes{};
    in.seekg(offset[VisData]);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), bytes.size()))
      fail("cannot read its visibility data");
    const std::int64_t vectors = little(bytes.data()), vectorBytes = little(bytes.data() + 4);
    if (vectors < 0 || vectorBytes < 0 || vectors * vectorBytes + 8 > length[VisData])
      fail("its visibility data runs past its lump");
  }
};

[[noreturn]] void cannotRead(const std::filesystem::path& file, const std::string& why) {
  throw camctl::Error("cannot read level '" + file.string() + "': " + why);
}

}  // namespace

std::optional<std::string> BspFile::problem(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return problem(in);
}

std::optional<std::string> BspFile::problem(std::istream& in) {
  try {
    Checker checker{in};
    checker.header();
    checker.faces();
    checker.planes();
    checker.brushes();
    checker.models();
    checker.visibility();
  } catch (const Problem& problem) {
    return problem.why;
  }
  return std::nullopt;
}

void BspFile::validate(const std::filesystem::path& file) {
  if (const std::optional<std::string> why = problem(file)) cannotRead(file, *why);
}

std::string BspFile::entities(const std::filesystem::path& file, std::size_t maxBytes) {
  try {
    std::ifstream in(file, std::ios::binary);
    Checker checker{in};
    checker.header();
    if (static_cast<std::uint64_t>(checker.length[Entities]) > maxBytes)
      checker.fail("its entities lump is too large");
    const std::vector<unsigned char> bytes = checker.read(Entities);
    return {bytes.begin(), bytes.end()};
  } catch (const Problem& problem) {
    cannotRead(file, problem.why);
  }
}

}  // namespace osgCamCtl
