#include "osgCamCtl/levels/BspLumps.h"

#include <cstring>
#include <fstream>

#include "camctl/Error.h"
#include "osgCamCtl/levels/BspFile.h"
#include "osgCamCtl/levels/BspSpawnPoints.h"

namespace osgCamCtl {

namespace {

enum Lump : int {
  Shaders = 1,
  Planes = 2,
  Models = 7,
  Brushes = 8,
  BrushSides = 9,
  Vertexes = 10,
  MeshVerts = 11,
  Faces = 13
};

std::int32_t integer(const char* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(p[i]);
  return static_cast<std::int32_t>(v);
}

float real(const char* p) {
  const std::uint32_t bits = static_cast<std::uint32_t>(integer(p));
  float v;
  std::memcpy(&v, &bits, sizeof(v));
  return v;
}

Eigen::Vector3f vector(const char* p) {
  return {real(p), real(p + 4), real(p + 8)};
}

// Reads one lump's records with `parse(record)`; the file was validated, so the directory
// is trusted here and a failed read only means the file changed underneath.
class LumpReader {
 public:
  explicit LumpReader(const std::filesystem::path& file)
      : _file(file), _in(file, std::ios::binary) {
    _header.resize(BspFile::kHeaderBytes);
    if (!_in.read(_header.data(), static_cast<std::streamsize>(_header.size()))) fail();
  }

  template <typename Record, typename Parse>
  std::vector<Record> records(int lump, std::size_t bytes, Parse parse) {
    const std::int32_t offset = integer(_header.data() + 8 + 8 * lump),
                       length = integer(_header.data() + 12 + 8 * lump);
    std::vector<char> data(static_cast<std::size_t>(length));
    _in.seekg(offset);
    if (!_in.read(data.data(), length)) fail();
    std::vector<Record> out;
    out.reserve(data.size() / bytes);
    for (std::size_t at = 0; at + bytes <= data.size(); at += bytes)
      out.push_back(parse(data.data() + at));
    return out;
  }

 private:
  [[noreturn]] void fail() const {
    throw camctl::Error("cannot read level '" + _file.string() + "': it changed while read");
  }
  std::filesystem::path _file;
  std::ifstream _in;
  std::vector<char> _header;
};

}  // namespace

BspLumps BspLumps::read(const std::filesystem::path& file) {
  BspFile::validate(file);
  BspLumps lumps;
  lumps.entities = BspFile::entities(file, BspSpawnPoints::kMaxEntityBytes);
  LumpReader reader(file);
  lumps.shaders = reader.records<Shader>(Shaders, 72, [](const char* p) {
    return Shader{std::string(p, strnlen(p, 64)), static_cast<std::uint32_t>(integer(p + 64)),
                  static_cast<std::uint32_t>(integer(p + 68))};
  });
  lumps.planes = reader.records<Plane>(Planes, 16, [](const char* p) {
    return Plane{vector(p), real(p + 12)};
  });
  lumps.brushes = reader.records<Brush>(Brushes, 12, [](const char* p) {
    return Brush{integer(p), integer(p + 4), integer(p + 8)};
  });
  lumps.brushSides = reader.records<BrushSide>(BrushSides, 8, [](const char* p) {
    return BrushSide{integer(p), integer(p + 4)};
  });
  lumps.models = reader.records<Model>(Models, 40, [](const char* p) {
    return Model{vector(p),       vector(p + 12),  integer(p + 24),
                 integer(p + 28), integer(p + 32), integer(p + 36)};
  });
  lumps.vertices = reader.records<Eigen::Vector3f>(Vertexes, 44, vector);
  lumps.meshVerts = reader.records<int>(MeshVerts, 4, integer);
  lumps.faces = reader.records<Face>(Faces, 104, [](const char* p) {
    return Face{integer(p),      integer(p + 8),  integer(p + 12), integer(p + 16), integer(p + 20),
                integer(p + 24), integer(p + 28), integer(p + 96), integer(p + 100)};
  });
  return lumps;
}

}  // namespace osgCamCtl
