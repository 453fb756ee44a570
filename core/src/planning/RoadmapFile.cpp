#include "camctl/planning/RoadmapFile.h"

#include <array>
#include <atomic>
#include <bit>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>
#include <variant>

#include "camctl/AtomicOutput.h"
#include "camctl/Error.h"

namespace camctl {
namespace {

constexpr std::size_t kHeaderBytes = 8 + 4 + 8;  // magic, version, file size
constexpr std::size_t kChecksumBytes = 4;

std::array<std::uint32_t, 256> makeCrcTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}

class Writer {
 public:
  void u8(std::uint8_t v) { bytes.push_back(v); }
  void u32(std::uint32_t v) {
    for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
  }
  void u64(std::uint64_t v) {
    for (int k = 0; k < 8; ++k) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void vec3(const Eigen::Vector3f& v) {
    for (int k = 0; k < 3; ++k) f32(v[k]);
  }
  std::vector<std::uint8_t> bytes;
};

// Bounds-checked reading: every read and every count is checked against the bytes left.
class Reader {
 public:
  Reader(std::span<const std::uint8_t> bytes, const std::string& name)
      : _bytes(bytes), _name(name) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw Error("roadmap file '" + _name + "': " + what);
  }
  std::size_t left() const { return _bytes.size() - _at; }
  void need(std::uint64_t count, std::uint64_t size, const char* what) const {
    if (count > left() / size)
      fail(std::string("corrupted: ") + what + " count " + std::to_string(count) +
           " exceeds the remaining " + std::to_string(left()) + " bytes");
  }
  std::uint8_t u8() {
    need(1, 1, "byte");
    return _bytes[_at++];
  }
  std::uint32_t u32() {
    need(1, 4, "u32");
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(_bytes[_at++]) << (8 * k);
    return v;
  }
  std::uint64_t u64() {
    need(1, 8, "u64");
    std::uint64_t v = 0;
    for (int k = 0; k < 8; ++k) v |= static_cast<std::uint64_t>(_bytes[_at++]) << (8 * k);
    return v;
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  float f32() { return std::bit_cast<float>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
  Eigen::Vector3f vec3() {
    Eigen::Vector3f v;
    for (int k = 0; k < 3; ++k) v[k] = f32();
    return v;
  }
  void skip(std::size_t n) {
    need(n, 1, "byte");
    _at += n;
  }

 private:
  std::span<const std::uint8_t> _bytes;
  std::size_t _at = 0;
  const std::string& _name;
};

void writeSettings(Writer& w, const RoadmapSettings& s) {
  w.f32(s.cellSize);
  w.f32(s.minRadius);
  w.f32(s.maxRadius);
  w.u8(s.bounds ? 1 : 0);
  const Aabb bounds = s.bounds.value_or(Aabb{});
  w.vec3(bounds.min);
  w.vec3(bounds.max);
  w.u32(static_cast<std::uint32_t>(s.fineRegions.size()));
  for (const FineRegion& f : s.fineRegions) {
    w.vec3(f.box.min);
    w.vec3(f.box.max);
    w.f32(f.cellSize);
  }
  w.u32(s.visibilityRays);
  w.u32(s.earlyOutRays);
  w.f32(s.visibilityDistance);
  w.u8(static_cast<std::uint8_t>(s.rayCaster));
  w.u64(s.seed);
  w.u32(s.threads);
  w.u32(static_cast<std::uint32_t>(s.seeds.size()));
  for (const Eigen::Vector3f& p : s.seeds) w.vec3(p);
  w.u8(static_cast<std::uint8_t>(s.visibilityStorage));
  w.u32(s.clusteredFrom);
  w.f32(s.clusterCells);
}

RoadmapSettings readSettings(Reader& r, std::uint32_t version) {
  RoadmapSettings s;
  s.cellSize = r.f32();
  s.minRadius = r.f32();
  s.maxRadius = r.f32();
  const std::uint8_t hasBounds = r.u8();
  if (hasBounds > 1) r.fail("corrupted: bad bounds flag");
  Aabb bounds;
  bounds.min = r.vec3();
  bounds.max = r.vec3();
  if (hasBounds) s.bounds = bounds;
  const std::uint32_t fine = r.u32();
  r.need(fine, 7 * 4, "fine region");
  for (std::uint32_t i = 0; i < fine; ++i) {
    FineRegion f;
    f.box.min = r.vec3();
    f.box.max = r.vec3();
    f.cellSize = r.f32();
    s.fineRegions.push_back(f);
  }
  s.visibilityRays = r.u32();
  s.earlyOutRays = r.u32();
  s.visibilityDistance = r.f32();
  s.rayCaster = static_cast<VisibilityRayCaster>(r.u8());
  s.seed = r.u64();
  s.threads = r.u32();
  if (version >= 2) {
    const std::uint32_t seeds = r.u32();
    r.need(seeds, 3 * 4, "seed point");
    for (std::uint32_t i = 0; i < seeds; ++i) s.seeds.push_back(r.vec3());
  }
  if (version >= 3) {
    s.visibilityStorage = static_cast<VisibilityStorage>(r.u8());
    s.clusteredFrom = r.u32();
    s.clusterCells = r.f32();
  } else {
    s.visibilityStorage = VisibilityStorage::PerPair;  // all a version 1 or 2 file holds
  }
  try {
    s.validate();
  } catch (const Error& e) {
    r.fail(std::string("corrupted: invalid build settings (") + e.what() + ")");
  }
  return s;
}

void readSeedFill(Reader& r, RoadmapBuildInfo& info) {
  info.droppedSpheres = r.u64();
  info.droppedVolumeShare = r.f64();
  if (!(info.droppedVolumeShare >= 0.0 && info.droppedVolumeShare <= 1.0))
    r.fail("corrupted: dropped volume share outside [0, 1]");
  const std::uint32_t unreached = r.u32();
  r.need(unreached, 4, "unreached seed");
  for (std::uint32_t i = 0; i < unreached; ++i) {
    const std::uint32_t k = r.u32();
    if (k >= info.settings.seeds.size())
      r.fail("corrupted: unreached seed " + std::to_string(k) + " of " +
             std::to_string(info.settings.seeds.size()) + " seeds");
    info.unreachedSeeds.push_back(k);
  }
  info.occluderFingerprint = r.u64();
}

void writeU32s(Writer& w, const std::vector<std::uint32_t>& v) {
  w.u64(v.size());
  for (const std::uint32_t x : v) w.u32(x);
}

void writeBytes(Writer& w, const std::vector<std::uint8_t>& v) {
  w.u64(v.size());
  w.bytes.insert(w.bytes.end(), v.begin(), v.end());
}

// A u64 count, checked against the bytes left before allocating, then the entries.
std::vector<std::uint32_t> readU32s(Reader& r, const char* what) {
  const std::uint64_t count = r.u64();
  r.need(count, 4, what);
  std::vector<std::uint32_t> v(count);
  for (std::uint32_t& x : v) x = r.u32();
  return v;
}

std::vector<std::uint8_t> readBytes(Reader& r, const char* what) {
  const std::uint64_t count = r.u64();
  r.need(count, 1, what);
  std::vector<std::uint8_t> v(count);
  for (std::uint8_t& x : v) x = r.u8();
  return v;
}

void writePerPair(Writer& w, const VisibilityTable::Data& v) {
  w.u32(v.spheres);
  w.f32(v.maxDistance);
  w.u8(static_cast<std::uint8_t>(v.layout));
  writeU32s(w, v.rowStart);
  writeU32s(w, v.columns);
  writeBytes(w, v.values);
}

VisibilityTable::Data readPerPair(Reader& r) {
  VisibilityTable::Data v;
  v.spheres = r.u32();
  v.maxDistance = r.f32();
  v.layout = static_cast<VisibilityTable::Layout>(r.u8());
  v.rowStart = readU32s(r, "row start");
  v.columns = readU32s(r, "column");
  v.values = readBytes(r, "value");
  return v;
}

// Version 3: the clustered table (ClusteredVisibilityTable::Data, in its field order).
void writeClustered(Writer& w, const ClusteredVisibilityTable::Data& v) {
  w.f32(v.maxDistance);
  w.f32(v.clusterSize);
  writeU32s(w, v.clusterOf);
  w.u64(v.cells.size());
  for (const Eigen::Vector3i& c : v.cells)
    for (int k = 0; k < 3; ++k) w.i32(c[k]);
  writeU32s(w, v.rowStart);
  writeU32s(w, v.columns);
  writeBytes(w, v.values);
  writeBytes(w, v.clusterValues);
}

ClusteredVisibilityTable::Data readClustered(Reader& r) {
  ClusteredVisibilityTable::Data v;
  v.maxDistance = r.f32();
  v.clusterSize = r.f32();
  v.clusterOf = readU32s(r, "sphere cluster");
  const std::uint64_t cells = r.u64();
  r.need(cells, 12, "cluster cell");
  v.cells.resize(cells);
  for (Eigen::Vector3i& c : v.cells)
    for (int k = 0; k < 3; ++k) c[k] = r.i32();
  v.rowStart = readU32s(r, "row start");
  v.columns = readU32s(r, "column");
  v.values = readBytes(r, "value");
  const std::uint64_t pairs = r.u64();
  if (pairs != cells * (cells > 0 ? cells - 1 : 0) / 2)
    r.fail("corrupted: " + std::to_string(pairs) + " cluster pair values for " +
           std::to_string(cells) + " clusters");
  r.need(pairs, 1, "cluster pair value");
  v.clusterValues.resize(pairs);
  for (std::uint8_t& x : v.clusterValues) x = r.u8();
  return v;
}

// The table of the file's visibility section (v3: its kind tag first), not yet validated.
std::variant<VisibilityTable::Data, ClusteredVisibilityTable::Data> readVisibility(
    Reader& r, std::uint32_t version) {
  const std::uint8_t kind =
      version >= 3 ? r.u8() : static_cast<std::uint8_t>(RoadmapVisibility::Kind::PerPair);
  if (kind == static_cast<std::uint8_t>(RoadmapVisibility::Kind::PerPair)) return readPerPair(r);
  if (kind != static_cast<std::uint8_t>(RoadmapVisibility::Kind::Clustered))
    r.fail("corrupted: unknown visibility table kind " + std::to_string(kind));
  return readClustered(r);
}

// fromData validates either table.
RoadmapVisibility toVisibility(
    std::variant<VisibilityTable::Data, ClusteredVisibilityTable::Data> data) {
  if (auto* v = std::get_if<VisibilityTable::Data>(&data))
    return VisibilityTable::fromData(std::move(*v));
  return ClusteredVisibilityTable::fromData(
      std::move(std::get<ClusteredVisibilityTable::Data>(data)));
}

std::string hex(std::uint64_t v) {
  std::ostringstream out;
  out << std::hex << v;
  return out.str();
}

}  // namespace

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  static const std::array<std::uint32_t, 256> table = makeCrcTable();
  crc = ~crc;
  for (const std::uint8_t b : bytes) crc = table[(crc ^ b) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

std::vector<std::uint8_t> RoadmapFile::encode(const Roadmap& roadmap) {
  Writer w;
  for (const char c : kMagic) w.u8(static_cast<std::uint8_t>(c));
  w.u32(kFormatVersion);
  w.u64(0);  // total size, patched below

  const RoadmapBuildInfo& info = roadmap.info();
  writeSettings(w, info.settings);
  w.u64(info.sceneFingerprint);
  w.u64(info.sceneTriangles);
  for (int k = 0; k < 3; ++k) w.i32(info.gridResolution[k]);
  w.u64(info.occupiedCells);
  w.f32(info.visibilityDistance);
  w.f64(info.sphereSeconds);
  w.f64(info.visibilitySeconds);
  w.u64(info.visibilityPairs);
  w.u64(info.earlyOutPairs);
  w.u64(info.rays);
  w.u64(info.raysWithoutBullet);
  w.u64(info.bulletQueries);
  w.u64(info.droppedSpheres);
  w.f64(info.droppedVolumeShare);
  w.u32(static_cast<std::uint32_t>(info.unreachedSeeds.size()));
  for (const std::uint32_t k : info.unreachedSeeds) w.u32(k);
  w.u64(info.occluderFingerprint);

  w.u32(static_cast<std::uint32_t>(roadmap.sphereCount()));
  for (const Sphere& s : roadmap.spheres()) {
    w.vec3(s.center);
    w.f32(s.radius);
  }

  const RoadmapVisibility& visibility = roadmap.visibility();
  w.u8(static_cast<std::uint8_t>(visibility.kind()));
  if (const VisibilityTable* table = visibility.perPair())
    writePerPair(w, table->data());
  else
    writeClustered(w, visibility.clustered()->data());

  const std::uint64_t total = w.bytes.size() + kChecksumBytes;
  for (int k = 0; k < 8; ++k) w.bytes[12 + k] = static_cast<std::uint8_t>(total >> (8 * k));
  w.u32(crc32(w.bytes));
  return std::move(w.bytes);
}

Roadmap RoadmapFile::decode(std::span<const std::uint8_t> bytes, const std::string& name,
                            const TriangleSoup* scene) {
  Reader header(bytes, name);
  if (bytes.empty()) header.fail("truncated: the file is empty");
  const std::size_t magicBytes = std::min(bytes.size(), sizeof(kMagic));
  if (std::memcmp(bytes.data(), kMagic, magicBytes) != 0)
    header.fail("not a camctl roadmap file (wrong magic)");
  if (bytes.size() < kHeaderBytes + kChecksumBytes)
    header.fail("truncated: " + std::to_string(bytes.size()) + " bytes, not even a header");
  header.skip(sizeof(kMagic));
  const std::uint32_t version = header.u32();
  if (version < kOldestReadableVersion || version > kFormatVersion)
    header.fail("format version " + std::to_string(version) +
                " is not supported (this build reads versions " +
                std::to_string(kOldestReadableVersion) + " to " + std::to_string(kFormatVersion) +
                ")");
  const std::uint64_t declared = header.u64();
  if (bytes.size() < declared)
    header.fail("truncated: " + std::to_string(bytes.size()) + " of " + std::to_string(declared) +
                " bytes");
  if (bytes.size() > declared)
    header.fail("corrupted: " + std::to_string(bytes.size()) + " bytes where the header says " +
                std::to_string(declared));
  const std::size_t body = bytes.size() - kChecksumBytes;
  std::uint32_t stored = 0;
  for (int k = 0; k < 4; ++k) stored |= static_cast<std::uint32_t>(bytes[body + k]) << (8 * k);
  if (crc32(bytes.first(body)) != stored) header.fail("corrupted: checksum mismatch");

  Reader r(bytes.first(body), name);
  r.skip(kHeaderBytes);
  RoadmapBuildInfo info;
  info.settings = readSettings(r, version);
  info.sceneFingerprint = r.u64();
  info.sceneTriangles = r.u64();
  for (int k = 0; k < 3; ++k) info.gridResolution[k] = r.i32();
  info.occupiedCells = r.u64();
  info.visibilityDistance = r.f32();
  info.sphereSeconds = r.f64();
  info.visibilitySeconds = r.f64();
  info.visibilityPairs = r.u64();
  info.earlyOutPairs = r.u64();
  info.rays = r.u64();
  info.raysWithoutBullet = r.u64();
  info.bulletQueries = r.u64();
  if (version >= 2) readSeedFill(r, info);

  const std::uint32_t sphereCount = r.u32();
  r.need(sphereCount, 16, "sphere");
  std::vector<Sphere> spheres(sphereCount);
  for (Sphere& s : spheres) {
    s.center = r.vec3();
    s.radius = r.f32();
  }

  auto visibility = readVisibility(r, version);
  if (r.left() != 0) r.fail("corrupted: " + std::to_string(r.left()) + " unread bytes");

  if (scene && (scene->fingerprint() != info.sceneFingerprint ||
                scene->triangleCount() != info.sceneTriangles))
    r.fail("built for a different scene (fingerprint " + hex(info.sceneFingerprint) + ", " +
           std::to_string(info.sceneTriangles) + " triangles; the given scene has " +
           hex(scene->fingerprint()) + ", " + std::to_string(scene->triangleCount()) +
           " triangles)");
  try {
    return Roadmap(std::move(spheres), toVisibility(std::move(visibility)), std::move(info));
  } catch (const Error& e) {
    r.fail(std::string("corrupted: ") + e.what());
  }
}

void RoadmapFile::write(const std::filesystem::path& path, const Roadmap& roadmap) {
  const std::vector<std::uint8_t> bytes = encode(roadmap);
  AtomicOutput output(path, "roadmap file");
  output.write({reinterpret_cast<const char*>(bytes.data()), bytes.size()});
  output.commit();
}

namespace {

std::vector<std::uint8_t> readAll(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error("cannot open roadmap file '" + path.string() +
                "': " + (ec ? ec.message() : std::string("no such file")));
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw Error("cannot read roadmap file '" + path.string() + "': " + ec.message());
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open roadmap file '" + path.string() + "': " + std::strerror(errno));
  std::vector<std::uint8_t> bytes(size);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size)
    throw Error("cannot read roadmap file '" + path.string() + "': read error");
  return bytes;
}

}  // namespace

std::uint32_t RoadmapFile::versionOf(const std::filesystem::path& path) {
  const std::vector<std::uint8_t> bytes = readAll(path);
  const std::string name = path.string();
  Reader r(bytes, name);
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    r.fail("not a camctl roadmap file (wrong magic or truncated header)");
  r.skip(sizeof(kMagic));
  return r.u32();
}

Roadmap RoadmapFile::read(const std::filesystem::path& path) {
  return decode(readAll(path), path.string());
}

Roadmap RoadmapFile::read(const std::filesystem::path& path, const TriangleSoup& scene) {
  return decode(readAll(path), path.string(), &scene);
}

}  // namespace camctl
