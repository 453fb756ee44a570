#pragma once
// Scene handling shared by the planning benchmarks: scene files (or folders of them, or
// OpenArena maps by name) to what the planner sees of them (the Δx for about N spheres is
// camctl::RoadmapBudget's), roadmaps cached on disk, and the largest connected free part of a
// roadmap. A Quake 3 level (.bsp) is planned on its own geometry as the tools plan it
// (common/PlanningScene: brushes for collision, opaque faces for visibility, spawn and item
// origins as seeds), any other scene on its render triangles.
#include <osgDB/FileNameUtils>
#include <osgDB/ReadFile>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/CoarsePlanner.h"
#include "camctl/planning/RoadmapBuilder.h"
#include "camctl/planning/RoadmapFile.h"
#include "common/PlanningScene.h"
#include "osgCamCtl/SceneCollision.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

namespace camctl::bench {

using camctl::common::PlanningScene;

// "openarena:NAME" names a map of the OpenArena data (osgCamCtl::OpenArenaLevel, unpacked
// into its cache), "openarena:all" every map; an empty result for anything else.
inline std::vector<std::string> openArenaScenes(const std::string& arg) {
  const std::string prefix = "openarena:";
  if (arg.rfind(prefix, 0) != 0) return {};
  const osgCamCtl::OpenArenaLevel arena;
  const std::string name = arg.substr(prefix.size());
  std::vector<std::string> names = name == "all" ? arena.mapNames() : std::vector{name};
  if (!arena.hasMap(names.front()))
    throw camctl::Error("no OpenArena map '" + names.front() + "' in " + arena.dataDir().string());
  std::vector<std::string> scenes;
  for (const std::string& map : names) scenes.push_back(arena.unpack(map).bsp.string());
  return scenes;
}

// Folders expand to the .osgt/.osgb files in them, sorted; "openarena:…" to maps
// (openArenaScenes); files stay as given.
inline std::vector<std::string> expandScenes(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  std::vector<std::string> scenes;
  for (const std::string& a : args) {
    if (std::vector<std::string> maps = openArenaScenes(a); !maps.empty()) {
      scenes.insert(scenes.end(), maps.begin(), maps.end());
      continue;
    }
    if (!fs::is_directory(a)) {
      scenes.push_back(a);
      continue;
    }
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(a))
      if (e.path().extension() == ".osgt" || e.path().extension() == ".osgb")
        found.push_back(e.path().string());
    std::sort(found.begin(), found.end());
    if (found.empty()) throw camctl::Error("no .osgt/.osgb scenes in folder '" + a + "'");
    scenes.insert(scenes.end(), found.begin(), found.end());
  }
  return scenes;
}

// The render triangles of a scene file (anything osgDB reads), optionally scaled.
inline camctl::TriangleSoup loadSceneTriangles(const std::string& path, float scale = 1.0f) {
  if (!std::filesystem::exists(path)) throw camctl::Error("scene '" + path + "' does not exist");
  const osg::ref_ptr<osg::Node> node = osgDB::readNodeFile(path);
  if (!node) throw camctl::Error("osgDB cannot read scene '" + path + "'");
  camctl::TriangleSoup soup = osgCamCtl::SceneCollision::triangles(*node);
  if (scale != 1.0f) {
    camctl::TriangleSoup scaled;
    for (std::size_t i = 0; i < soup.triangleCount(); ++i) {
      const auto t = soup.triangle(i);
      scaled.addTriangle(scale * t[0], scale * t[1], scale * t[2]);
    }
    soup = std::move(scaled);
  }
  if (soup.empty()) throw camctl::Error("scene '" + path + "' has no triangles");
  return soup;
}

// What the planner sees of a scene file: a .bsp level's brushes, opaque faces and seeds
// (PlanningScene::ofLevel; in metres, so `scale` must be 1), else the scaled render triangles.
inline PlanningScene loadPlanningScene(const std::string& path, float scale = 1.0f) {
  if (osgDB::getLowerCaseFileExtension(path) == "bsp") {
    if (!std::filesystem::exists(path)) throw camctl::Error("level '" + path + "' does not exist");
    if (scale != 1.0f)
      throw camctl::Error("a .bsp level is read in metres; --scale applies to other scenes only");
    return PlanningScene::ofLevel(path);
  }
  PlanningScene scene;
  scene.collision = std::make_shared<const camctl::CollisionScene>(loadSceneTriangles(path, scale));
  return scene;
}

// Roadmap settings for `scene`: the defaults with its seeds (the budget counts what the seed
// fill keeps).
inline camctl::RoadmapSettings sceneSettings(const PlanningScene& scene) {
  camctl::RoadmapSettings settings;
  settings.seeds = scene.seeds;
  return settings;
}

// The roadmap of `scene` read from `cacheDir`/<scene stem>-<key>.camroadmap when that file is
// valid for the scene (otherwise rebuilt, with a note from `who` on stderr), else built with
// `settings()` and cached: written under a temporary name and renamed, so an interrupted run
// leaves no half file. An empty `cacheDir` never caches.
inline std::shared_ptr<const camctl::Roadmap> cachedRoadmap(
    const std::string& scenePath, const PlanningScene& planning, const std::string& cacheDir,
    const std::string& key, const std::function<camctl::RoadmapSettings()>& settings,
    const char* who) {
  const camctl::CollisionScene& scene = *planning.collision;
  namespace fs = std::filesystem;
  fs::path cached;
  if (!cacheDir.empty()) {
    fs::create_directories(cacheDir);
    cached = fs::path(cacheDir) /
             (fs::path(scenePath).stem().string() + "-" + key + camctl::RoadmapFile::kExtension);
    if (fs::exists(cached)) {
      try {
        return std::make_shared<const camctl::Roadmap>(
            camctl::RoadmapFile::read(cached, scene.triangles()));
      } catch (const camctl::Error& e) {
        std::cerr << who << ": rebuilding (" << e.what() << ")\n";
      }
    }
  }
  auto roadmap = std::make_shared<const camctl::Roadmap>(
      camctl::RoadmapBuilder(scene, settings(), planning.occluders.get()).build());
  if (!cached.empty()) {
    const fs::path temporary = cached.string() + ".tmp";
    camctl::RoadmapFile::write(temporary, *roadmap);
    fs::rename(temporary, cached);
  }
  return roadmap;
}

// The usable free spheres connected (through portals between usable spheres) to the most
// others: closed solids and the void round a level get spheres too, which no camera reaches.
inline std::vector<std::uint32_t> largestComponent(const camctl::CoarsePlanner& planner) {
  const camctl::Roadmap& free = planner.freeRoadmap();
  std::vector<int> component(free.sphereCount(), -1);
  std::vector<std::uint32_t> best;
  for (std::uint32_t seed = 0; seed < free.sphereCount(); ++seed) {
    if (component[seed] >= 0 || !planner.usable(seed)) continue;
    std::vector<std::uint32_t> members{seed};
    component[seed] = static_cast<int>(seed);
    for (std::size_t k = 0; k < members.size(); ++k)
      for (const std::uint32_t node : free.portalsOf(members[k])) {
        const camctl::Portal& p = free.portals()[node];
        const std::uint32_t next = p.spheres[0] == members[k] ? p.spheres[1] : p.spheres[0];
        if (component[next] >= 0 || !planner.usable(next)) continue;
        component[next] = static_cast<int>(seed);
        members.push_back(next);
      }
    if (members.size() > best.size()) best = std::move(members);
  }
  return best;
}

// Random free points, uniformly over the given spheres of the planner's free roadmap (e.g.
// largestComponent's) and inside each sphere's inner half, so a point is free with margin.
class FreePoints {
 public:
  FreePoints(const camctl::CoarsePlanner& planner, std::vector<std::uint32_t> spheres,
             std::uint64_t seed)
      : _free(planner.freeRoadmap()), _spheres(std::move(spheres)), _random(seed) {
    if (_spheres.empty()) throw camctl::Error("no usable free sphere to draw points in");
  }
  Eigen::Vector3f operator()() {
    std::uniform_int_distribution<std::size_t> pick(0, _spheres.size() - 1);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    while (true) {
      const camctl::Sphere& s = _free.spheres()[_spheres[pick(_random)]];
      const Eigen::Vector3f d(unit(_random), unit(_random), unit(_random));
      if (d.squaredNorm() <= 1.0f) return s.center + 0.5f * s.radius * d;
    }
  }
  std::size_t sphereCount() const { return _spheres.size(); }

 private:
  const camctl::Roadmap& _free;
  std::vector<std::uint32_t> _spheres;
  std::mt19937_64 _random;
};

}  // namespace camctl::bench
