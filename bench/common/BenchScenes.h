#pragma once
// Scene handling shared by the planning benchmarks: scene files (or folders of them) to
// triangles (the Δx for about N spheres is camctl::RoadmapBudget's), roadmaps cached on disk, and
// the largest connected free part of a roadmap.
#include <osgDB/ReadFile>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/CoarsePlanner.h"
#include "camctl/planning/RoadmapBuilder.h"
#include "camctl/planning/RoadmapFile.h"
#include "osgCamCtl/SceneCollision.h"
#include "osgCamCtl/levels/BspRepair.h"

namespace camctl::bench {

// Folders expand to the .osgt/.osgb files in them, sorted; files stay as given.
inline std::vector<std::string> expandScenes(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  std::vector<std::string> scenes;
  for (const std::string& a : args) {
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

// The triangles of a scene file (anything osgDB reads), optionally scaled.
inline camctl::TriangleSoup loadSceneTriangles(const std::string& path, float scale = 1.0f) {
  if (!std::filesystem::exists(path)) throw camctl::Error("scene '" + path + "' does not exist");
  const osg::ref_ptr<osg::Node> node = osgDB::readNodeFile(path);
  if (!node) throw camctl::Error("osgDB cannot read scene '" + path + "'");
  osgCamCtl::BspRepair::applyIfBsp(path, *node);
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

// The roadmap of `scene` read from `cacheDir`/<scene stem>-<key>.camroadmap when that file is
// valid for the scene (otherwise rebuilt, with a note from `who` on stderr), else built with
// `settings()` and cached: written under a temporary name and renamed, so an interrupted run
// leaves no half file. An empty `cacheDir` never caches.
inline std::shared_ptr<const camctl::Roadmap> cachedRoadmap(
    const std::string& scenePath, const camctl::CollisionScene& scene, const std::string& cacheDir,
    const std::string& key, const std::function<camctl::RoadmapSettings()>& settings,
    const char* who) {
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
  auto roadmap =
      std::make_shared<const camctl::Roadmap>(camctl::RoadmapBuilder(scene, settings()).build());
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

}  // namespace camctl::bench
