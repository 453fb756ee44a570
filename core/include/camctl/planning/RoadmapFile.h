#pragma once
// The roadmap file (.camroadmap): a precomputed roadmap on disk, so a level's roadmap is
// built once (thesis ch. 3 §5.1: precomputation is part of the level-design loop).
//
// Layout (all little-endian):
//   magic "CAMCTLRM" (8 bytes) · format version u32 · total file size u64 ·
//   build settings (v2: then the seed points, u32 count, 3 × f32 each) · scene fingerprint
//   u64 and triangle count u64 · build statistics (v2: then the seed fill's dropped spheres
//   u64, dropped volume share f64, unreached seeds u32 count + u32 each, and the occluder
//   fingerprint u64) ·
//   (v3: then the visibility storage u8, clustered-from u32, cluster cells f32) ·
//   spheres (u32 count, 4 × f32 each) · (v3: the visibility table's kind u8, 1 per-pair,
//   2 clustered) · per-pair table (sphere count, distance, layout, then u64-counted row
//   starts, columns and 8-bit values) or clustered table (distance f32, cluster size f32,
//   then u64-counted: cluster per sphere u32, cluster cells 3 × i32, near-pair row starts
//   u32, columns u32, values u8, cluster pair values u8) ·
//   CRC-32 (IEEE) of all preceding bytes.
// Portals, graph and point lookup are derived from the spheres when a file is read.
//
// Writing goes to a temporary file in the same folder that is renamed onto the target, so
// a failed or interrupted write leaves no partial file. Reading checks everything: a
// truncated, corrupted (checksum), foreign (magic), newer (version) or inconsistent
// file, or one built for another scene, throws camctl::Error naming the file and the
// problem; counts are checked against the bytes present before anything is allocated.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "camctl/geometry/TriangleSoup.h"
#include "camctl/planning/Roadmap.h"

namespace camctl {

class RoadmapFile {
 public:
  // Written: version 3 (the clustered visibility table, issue #18 part 5). Read: 1 to 3; a
  // version 1 file reads as a roadmap without seeds (nothing dropped, visibility against
  // the collision scene), versions 1 and 2 as per-pair tables.
  static constexpr std::uint32_t kFormatVersion = 3;
  static constexpr std::uint32_t kOldestReadableVersion = 1;
  static constexpr char kMagic[8] = {'C', 'A', 'M', 'C', 'T', 'L', 'R', 'M'};
  static constexpr const char* kExtension = ".camroadmap";

  static void write(const std::filesystem::path& path, const Roadmap& roadmap);
  static Roadmap read(const std::filesystem::path& path);
  // Also checks that the roadmap was built for `scene` (same triangle fingerprint).
  static Roadmap read(const std::filesystem::path& path, const TriangleSoup& scene);

  // The same format in memory (e.g. for osgDB streams). `name` names the input in errors.
  static std::vector<std::uint8_t> encode(const Roadmap& roadmap);
  static Roadmap decode(std::span<const std::uint8_t> bytes, const std::string& name,
                        const TriangleSoup* scene = nullptr);
  // The format version a file declares (after checking the magic), for reports.
  static std::uint32_t versionOf(const std::filesystem::path& path);
};

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), the file checksum.
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

}  // namespace camctl
