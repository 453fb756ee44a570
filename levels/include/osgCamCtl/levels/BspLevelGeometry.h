#pragma once
// A Quake 3 level's geometry for the planner, read from the .bsp's own semantics instead of
// OSG's render triangles: the visibility-aware roadmap (thesis ch. 3 §2.1) marks the grid
// cells that intersect scene geometry as occupied and sizes its spheres by the distance to
// it — that is collision(); it estimates each pair's visibility probability by the share of
// rays that reach the other sphere before hitting an obstacle — that is occluders(); and it
// fills the free space from a seed — seeds(). OSG's bsp plugin still provides the textured,
// lightmapped geometry to draw (BspRenderFilter hides what Quake 3 does not draw); this
// class replaces it for collision and visibility:
//
//   BspLevelGeometry geometry = BspLevelGeometry::read(bsp, {.frame = Frame::Plugin});
//   camctl::CollisionScene collision(geometry.collision());
//   geometry.occluders();  geometry.seeds();
//
//  - collision(): the solid brushes (CONTENTS_SOLID; with cameraClip also PLAYERCLIP) as
//    exact convex polygons (BrushPolygons), every side of them whether drawn or not; plus
//    curved patches (BezierPatch) and mesh faces whose shader is solid. Water, slime, lava,
//    fog, triggers, hint and other non-solid brushes stay out. Brush models (doors, lifts:
//    func_* entities) are taken at rest with brushModels; trigger_* models never.
//  - occluders(): the drawn, opaque faces (polygons, patches, meshes): not nodraw/hint/skip,
//    not translucent (trans, a blended first stage, alpha-tested). Sky faces are kept: they
//    are opaque and bound the level, nothing is visible behind them.
//  - seeds(): spawn points (BspSpawnPoints) first, then the origins of items, weapons, ammo,
//    holdables and CTF flags — places inside the level's free space, for flood fills.
//
// Shader semantics: the .bsp's shader lump (what q3map2 compiled), refined by the shader
// scripts (ShaderScripts::forLevel): a script may take solidity away (nonsolid, liquids,
// clip, trigger) and add surface flags and translucency, never make a surface more solid.
// Frames: Plugin is OSG's bsp plugin's (Quake units × 0.0254, y negated; SceneLoader,
// BspSpawnPoints), Level is OpenArenaLevel::load's (Quake units × 0.0254). Errors throw
// camctl::Error naming the file (BspFile::validate first).
#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "camctl/geometry/TriangleSoup.h"
#include "osgCamCtl/levels/BspLumps.h"
#include "osgCamCtl/levels/ShaderScripts.h"

namespace osgCamCtl {

class BspLevelGeometry {
 public:
  enum class Frame { Plugin, Level };
  struct Options {
    Frame frame = Frame::Plugin;
    bool cameraClip = true;   // PLAYERCLIP brushes (and patches) block the camera
    bool brushModels = true;  // func_* brush models at their rest position
    int patchSteps = 8;       // per biquadratic piece, as OSG's plugin
    // Where the .pk3 archives with the shader scripts are; empty: the level's own scripts/
    // folder only. Default: OpenArenaLevel::defaultDataDir().
    std::filesystem::path dataDir = defaultDataDir();
  };
  // What a brush is, by its contents (and a trigger_* entity owning it).
  enum class Volume { Solid, PlayerClip, Liquid, Fog, Trigger, Other };
  static constexpr std::size_t kVolumes = 6;
  // Where a triangle came from: a brush (index into lumps().brushes) or a face.
  struct Source {
    enum Kind : std::uint8_t { Brush, Face } kind = Brush;
    int index = 0;
  };
  // One shader's semantics after the scripts.
  struct Shader {
    std::uint32_t contents = 0, surface = 0;
    bool scripted = false;  // a shader script defines it
    bool opaque = true;
    bool drawn() const;  // not nodraw, hint or skip
    bool solid(bool cameraClip) const;
  };

  static BspLevelGeometry read(const std::filesystem::path& bsp, const Options& options);
  static BspLevelGeometry read(const std::filesystem::path& bsp);  // default Options
  static std::filesystem::path defaultDataDir();

  const camctl::TriangleSoup& collision() const { return _collision; }
  const camctl::TriangleSoup& occluders() const { return _occluders; }
  // Every face OSG's plugin draws (types 1–3), whatever its shader: its render triangles.
  const camctl::TriangleSoup& drawnFaces() const { return _drawnFaces; }
  std::span<const Source> collisionSources() const { return _collisionSources; }
  std::span<const int> occluderFaces() const { return _occluderFaces; }  // face per triangle
  std::span<const int> drawnFaceIndices() const { return _drawnFaceIndices; }
  const std::vector<Eigen::Vector3f>& seeds() const { return _seeds; }
  std::size_t spawnSeeds() const { return _spawnSeeds; }  // seeds()[0, spawnSeeds()) spawns

  const std::filesystem::path& file() const { return _file; }
  const BspLumps& lumps() const { return _lumps; }
  const Options& options() const { return _options; }
  const Shader& shader(int index) const { return _shaders[static_cast<std::size_t>(index)]; }
  const ShaderScripts& scripts() const { return _scripts; }
  Volume volume(int brush) const { return _volumes[static_cast<std::size_t>(brush)]; }
  std::size_t brushCount(Volume v) const { return _volumeCounts[static_cast<std::size_t>(v)]; }
  // Whether face `index` belongs to the world or a brush model taken in (Options).
  bool inCollisionModel(int face) const { return _faceTaken[static_cast<std::size_t>(face)]; }
  // A point in Quake units, in the chosen frame.
  Eigen::Vector3f toFrame(const Eigen::Vector3f& quake) const;

 private:
  void classify();
  void addBrushes();
  void addFaces();
  void addSeeds(const std::filesystem::path& bsp);
  void addTriangle(camctl::TriangleSoup& soup, const std::array<Eigen::Vector3f, 3>& quake);

  Options _options;
  std::filesystem::path _file;
  BspLumps _lumps;
  ShaderScripts _scripts;
  std::vector<Shader> _shaders;
  std::vector<Volume> _volumes;
  std::array<std::size_t, kVolumes> _volumeCounts{};
  std::vector<bool> _brushTaken, _faceTaken;
  camctl::TriangleSoup _collision, _occluders, _drawnFaces;
  std::vector<Source> _collisionSources;
  std::vector<int> _occluderFaces, _drawnFaceIndices;
  std::vector<Eigen::Vector3f> _seeds;
  std::size_t _spawnSeeds = 0;
};

}  // namespace osgCamCtl
