#pragma once
// Scene handling shared by the planning benchmarks: scene files (or folders of them) to
// triangles, and the Δx that gives a roadmap of about N spheres.
#include <osgDB/ReadFile>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/RoadmapBuilder.h"
#include "osgCamCtl/SceneCollision.h"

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

// Δx for about `target` spheres with `settings` otherwise: N grows like Δx^-3, so a few
// secant steps in log space (sphere placements only, no visibility).
inline float cellSizeForSpheres(const camctl::CollisionScene& scene,
                                camctl::RoadmapSettings settings, std::size_t target) {
  const camctl::Aabb box = scene.bounds();
  const double volume = std::max(1e-9, static_cast<double>(box.size().prod()));
  float dx = static_cast<float>(std::cbrt(volume / (20.0 * static_cast<double>(target))));
  float best = dx;
  double bestError = 1e30;
  for (int step = 0; step < 6; ++step) {
    settings.cellSize = dx;
    const std::size_t n = camctl::RoadmapBuilder(scene, settings).placeSpheres().size();
    const double ratio = static_cast<double>(std::max<std::size_t>(n, 1)) / target;
    const double error = std::abs(std::log(ratio));
    if (error < bestError) bestError = error, best = dx;
    if (error < 0.03) break;
    dx *= static_cast<float>(std::cbrt(ratio));
  }
  return best;
}

}  // namespace camctl::bench
