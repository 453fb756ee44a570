#pragma once
// Shared by the scene tests: where the committed scenes are, loading them, and the ray
// queries the tests phrase their facts with.
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <osg/Node>
#include <osgDB/ReadFile>

#include "osgCamCtl/SceneCollision.h"

namespace scene_test {

inline const char* const kSceneNames[] = {"town", "arena", "house", "woodland", "valley"};

inline std::filesystem::path committedScene(const std::string& name) {
  return std::filesystem::path(CAMCTL_SOURCE_DIR) / "media" / "scenes" / (name + ".osgt");
}

inline osg::ref_ptr<osg::Node> loadScene(const std::string& name) {
  return osgDB::readNodeFile(committedScene(name).string());
}

// The collision scene of a committed scene, built once per test binary (queries are const).
inline const camctl::CollisionScene& collision(const std::string& name) {
  static std::map<std::string, osg::ref_ptr<osgCamCtl::SceneCollision>> cache;
  auto& entry = cache[name];
  if (!entry) {
    const osg::ref_ptr<osg::Node> node = loadScene(name);
    if (!node) throw std::runtime_error("cannot load " + committedScene(name).string());
    entry = new osgCamCtl::SceneCollision(*node);
  }
  return entry->scene();
}

inline bool blocked(const camctl::CollisionScene& scene, const Eigen::Vector3f& from,
                    const Eigen::Vector3f& to) {
  return scene.anyHit(from, to);
}

// Height of the first surface below (x, y) seen from `top`; NaN if nothing is there.
inline float heightAt(const camctl::CollisionScene& scene, float x, float y, float top = 200.0f) {
  const camctl::RayHit hit = scene.closestHit({x, y, top}, {x, y, -50.0f});
  return hit.hit ? hit.point.z() : std::numeric_limits<float>::quiet_NaN();
}

}  // namespace scene_test
