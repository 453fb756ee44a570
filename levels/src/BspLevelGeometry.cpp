#include "osgCamCtl/levels/BspLevelGeometry.h"

#include <cmath>
#include <sstream>
#include <string>

#include "camctl/Error.h"
#include "osgCamCtl/levels/BezierPatch.h"
#include "osgCamCtl/levels/BrushPolygons.h"
#include "osgCamCtl/levels/BspEntities.h"
#include "osgCamCtl/levels/BspSpawnPoints.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"
#include "osgCamCtl/levels/Q3Flags.h"

namespace osgCamCtl {

namespace {

using C = Q3Contents;
using S = Q3Surface;

// The entities whose origins lie in the free space players move through (besides spawns).
bool isSeedEntity(const std::string& classname) {
  for (const char* prefix : {"item_", "weapon_", "ammo_", "holdable_", "team_CTF_"})
    if (classname.starts_with(prefix)) return true;
  return false;
}

BspLevelGeometry::Shader semantics(const BspLumps::Shader& lump, const ShaderScript* script) {
  BspLevelGeometry::Shader shader{lump.contentFlags, lump.surfaceFlags, script != nullptr, true};
  if (script) {
    shader.surface |= script->surfaceFlags;
    if (!(script->contentFlags & C::Solid)) shader.contents &= ~C::Solid;
    shader.contents |= script->contentFlags & ~C::Solid;
    shader.opaque = script->opaque();
  }
  if (shader.contents & C::Translucent) shader.opaque = false;
  return shader;
}

}  // namespace

bool BspLevelGeometry::Shader::drawn() const {
  return !(surface & (S::NoDraw | S::Hint | S::Skip));
}

bool BspLevelGeometry::Shader::solid(bool cameraClip) const {
  if (surface & S::NonSolid && !(contents & C::PlayerClip)) return false;
  return (contents & C::Solid) || (cameraClip && (contents & C::PlayerClip));
}

std::filesystem::path BspLevelGeometry::defaultDataDir() {
  return OpenArenaLevel::defaultDataDir();
}

BspLevelGeometry BspLevelGeometry::read(const std::filesystem::path& bsp, const Options& options) {
  BspLevelGeometry geometry;
  geometry._options = options;
  geometry._file = bsp;
  geometry._lumps = BspLumps::read(bsp);
  geometry._scripts = ShaderScripts::forLevel(bsp, options.dataDir);
  for (const BspLumps::Shader& shader : geometry._lumps.shaders)
    geometry._shaders.push_back(semantics(shader, geometry._scripts.find(shader.name)));
  geometry.classify();
  geometry.addBrushes();
  geometry.addFaces();
  geometry.addSeeds(bsp);
  return geometry;
}

BspLevelGeometry BspLevelGeometry::read(const std::filesystem::path& bsp) {
  return read(bsp, Options{});
}

Eigen::Vector3f BspLevelGeometry::toFrame(const Eigen::Vector3f& quake) const {
  const float scale = static_cast<float>(OpenArenaLevel::kMetresPerUnit);
  return {quake.x() * scale, (_options.frame == Frame::Plugin ? -scale : scale) * quake.y(),
          quake.z() * scale};
}

// Which brushes and faces belong to a model taken in, and what each brush is.
void BspLevelGeometry::classify() {
  const std::vector<BspEntities::Entity> entities =
      BspEntities::parse(_lumps.entities, "the level's entity lump");
  std::vector<std::string> owner(_lumps.models.size());  // classname per brush model
  for (const BspEntities::Entity& entity : entities) {
    const auto model = entity.find("model"), classname = entity.find("classname");
    if (model == entity.end() || classname == entity.end() || !model->second.starts_with("*"))
      continue;
    std::istringstream number(model->second.substr(1));
    std::size_t index = 0;
    if (number >> index && index > 0 && index < owner.size()) owner[index] = classname->second;
  }
  _brushTaken.assign(_lumps.brushes.size(), false);
  _faceTaken.assign(_lumps.faces.size(), false);
  std::vector<bool> triggerBrush(_lumps.brushes.size(), false);
  for (std::size_t m = 0; m < _lumps.models.size(); ++m) {
    const BspLumps::Model& model = _lumps.models[m];
    const bool taken = m == 0 || (_options.brushModels && owner[m].starts_with("func_"));
    for (int b = model.firstBrush; b < model.firstBrush + model.brushCount; ++b) {
      _brushTaken[static_cast<std::size_t>(b)] = taken;
      triggerBrush[static_cast<std::size_t>(b)] = owner[m].starts_with("trigger_");
    }
    for (int f = model.firstFace; f < model.firstFace + model.faceCount; ++f)
      _faceTaken[static_cast<std::size_t>(f)] = taken;
  }
  for (std::size_t b = 0; b < _lumps.brushes.size(); ++b) {
    const std::uint32_t contents = shader(_lumps.brushes[b].shader).contents;
    Volume volume = Volume::Other;
    if (triggerBrush[b] || contents & C::Trigger)
      volume = Volume::Trigger;
    else if (contents & C::Solid)
      volume = Volume::Solid;
    else if (contents & C::PlayerClip)
      volume = Volume::PlayerClip;
    else if (contents & C::Liquid)
      volume = Volume::Liquid;
    else if (contents & C::Fog)
      volume = Volume::Fog;
    _volumes.push_back(volume);
    ++_volumeCounts[static_cast<std::size_t>(volume)];
  }
}

void BspLevelGeometry::addTriangle(camctl::TriangleSoup& soup,
                                   const std::array<Eigen::Vector3f, 3>& quake) {
  soup.addTriangle(toFrame(quake[0]), toFrame(quake[1]), toFrame(quake[2]));
}

void BspLevelGeometry::addBrushes() {
  std::vector<BrushPolygons::Plane> planes;
  for (std::size_t b = 0; b < _lumps.brushes.size(); ++b) {
    const Volume volume = _volumes[b];
    const bool blocks =
        volume == Volume::Solid || (_options.cameraClip && volume == Volume::PlayerClip);
    if (!_brushTaken[b] || !blocks) continue;
    const BspLumps::Brush& brush = _lumps.brushes[b];
    planes.clear();
    for (int s = brush.firstSide; s < brush.firstSide + brush.sideCount; ++s) {
      const BspLumps::Plane& plane = _lumps.planes[static_cast<std::size_t>(
          _lumps.brushSides[static_cast<std::size_t>(s)].plane)];
      const Eigen::Vector3d normal = plane.normal.cast<double>();
      planes.push_back({normal.normalized(), plane.distance / normal.norm()});
    }
    for (const BrushPolygons::Polygon& polygon : BrushPolygons::of(planes))
      for (std::size_t k = 2; k < polygon.size(); ++k) {
        const std::size_t before = _collision.triangleCount();
        addTriangle(_collision, {polygon[0].cast<float>(), polygon[k - 1].cast<float>(),
                                 polygon[k].cast<float>()});
        if (_collision.triangleCount() > before)
          _collisionSources.push_back({Source::Brush, static_cast<int>(b)});
      }
  }
}

void BspLevelGeometry::addFaces() {
  for (std::size_t f = 0; f < _lumps.faces.size(); ++f) {
    const BspLumps::Face& face = _lumps.faces[f];
    if (face.type == BspLumps::Billboard) continue;
    const Shader& info = shader(face.shader);
    const bool collides =
        _faceTaken[f] && face.type != BspLumps::Polygon && info.solid(_options.cameraClip);
    const bool occludes = _faceTaken[f] && info.drawn() && info.opaque;
    const auto emit = [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                          const Eigen::Vector3f& c) {
      const auto add = [&](camctl::TriangleSoup& soup, auto& sources, auto source) {
        const std::size_t before = soup.triangleCount();
        addTriangle(soup, {a, b, c});
        if (soup.triangleCount() > before) sources.push_back(source);
      };
      add(_drawnFaces, _drawnFaceIndices, static_cast<int>(f));
      if (collides) add(_collision, _collisionSources, Source{Source::Face, static_cast<int>(f)});
      if (occludes) add(_occluders, _occluderFaces, static_cast<int>(f));
    };
    const auto vertex = [&](int i) -> const Eigen::Vector3f& {
      return _lumps.vertices[static_cast<std::size_t>(face.firstVertex + i)];
    };
    if (face.type == BspLumps::Patch) {
      BezierPatch::tessellate(std::span(_lumps.vertices)
                                  .subspan(static_cast<std::size_t>(face.firstVertex),
                                           static_cast<std::size_t>(face.vertexCount)),
                              face.patchWidth, face.patchHeight, _options.patchSteps, emit);
    } else if (face.meshVertCount >= 3) {  // polygons and meshes: triangle lists
      for (int k = 0; k + 2 < face.meshVertCount; k += 3) {
        const int* index = &_lumps.meshVerts[static_cast<std::size_t>(face.firstMeshVert + k)];
        emit(vertex(index[0]), vertex(index[1]), vertex(index[2]));
      }
    } else {  // a polygon without mesh vertices: a fan, as the plugin draws it
      for (int k = 2; k < face.vertexCount; ++k) emit(vertex(0), vertex(k - 1), vertex(k));
    }
  }
}

void BspLevelGeometry::addSeeds(const std::filesystem::path& bsp) {
  for (const BspSpawnPoint& spawn : BspSpawnPoints::parseEntities(_lumps.entities, bsp.string())) {
    const osg::Vec3d quake = spawn.origin / OpenArenaLevel::kMetresPerUnit;
    _seeds.push_back(toFrame({static_cast<float>(quake.x()), static_cast<float>(-quake.y()),
                              static_cast<float>(quake.z())}));
  }
  _spawnSeeds = _seeds.size();
  for (const BspEntities::Entity& entity : BspEntities::parse(_lumps.entities, bsp.string())) {
    const auto classname = entity.find("classname"), origin = entity.find("origin");
    if (classname == entity.end() || origin == entity.end() || !isSeedEntity(classname->second))
      continue;
    std::istringstream text(origin->second);
    float x = 0, y = 0, z = 0;
    if (text >> x >> y >> z && std::isfinite(x) && std::isfinite(y) && std::isfinite(z))
      _seeds.push_back(toFrame({x, y, z}));
  }
}

}  // namespace osgCamCtl
