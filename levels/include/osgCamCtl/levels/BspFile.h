#pragma once
// A Quake 3 level (.bsp, IBSP version 46) checked before anything trusts it: OSG's bsp
// plugin believes the lump directory, so a crafted or damaged file makes it allocate
// gigabytes or read out of bounds. validate() reads only the header and the lumps it
// checks, in bounded memory, and throws camctl::Error naming the file and the first
// problem:
//  - the IBSP magic and version 46, a header of 17 lumps;
//  - every lump inside the file (no negative offset or length), its length a whole number of
//    its records, record counts bounded;
//  - the faces' references in range: shader, vertices and mesh vertices
//    (and the mesh vertices' offsets into the face's vertices), face types 1–4, patch sizes;
//  - the planes finite with unit normals; the brushes' sides, the brush sides' planes and
//    shaders, the leaves' brushes, the nodes' planes and the models' faces and brushes in
//    range, no brush with more than kMaxBrushSides sides;
//  - the visibility data inside its lump.
// BspSpawnPoints reads the entities through it; SceneLoader checks every .bsp first.
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace osgCamCtl {

class BspFile {
 public:
  static constexpr int kVersion = 46;
  static constexpr int kLumps = 17;
  static constexpr std::size_t kHeaderBytes = 8 + 8 * kLumps;
  // Far above any shipped level; a count beyond it is taken as damage.
  static constexpr std::int64_t kMaxRecords = 1 << 24;
  // q3map2 writes at most 1024 sides a brush (MAX_BUILD_SIDES); more is damage.
  static constexpr std::int32_t kMaxBrushSides = 1024;
  // Quake 3's world is ±65536 units (MAX_WORLD_COORD); plane distances beyond it are damage.
  static constexpr float kMaxCoordinate = 1 << 20;

  // What is wrong with `file` ("its faces lump lies outside the file"), or nothing.
  static std::optional<std::string> problem(const std::filesystem::path& file);
  // The same checks on a whole .bsp in a stream (read from memory or an archive).
  static std::optional<std::string> problem(std::istream& in);
  // problem() as camctl::Error("cannot read level 'FILE': WHY").
  static void validate(const std::filesystem::path& file);
  // The entity lump's text, after the header and every lump's bounds checked out; throws
  // like validate(), also for an entity lump longer than `maxBytes`.
  static std::string entities(const std::filesystem::path& file, std::size_t maxBytes);
};

}  // namespace osgCamCtl
