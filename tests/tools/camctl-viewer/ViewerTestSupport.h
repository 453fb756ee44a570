#pragma once
// What the camctl-viewer suites share: the town scene with a small roadmap built once per
// test process, picture comparisons, and checks on a recorded camera path (--camera-path).
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <osg/AnimationPath>

#include <cmath>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "TestFiles.h"
#include "camctl/geometry/CollisionScene.h"
#include "common/SceneLayout.h"
#include "common/SceneLoader.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/RoadmapNode.h"
#include "osgCamCtl/SceneCollision.h"

namespace camctl_test {

inline std::string townModel() {
  return std::string(CAMCTL_SOURCE_DIR) + "/media/scenes/town.osgt";
}

// The town's collision scene, loaded as camctl-viewer loads it.
inline const camctl::CollisionScene& townCollision() {
  static const camctl::CollisionScene scene(
      osgCamCtl::SceneCollision::triangles(*camctl::view::SceneLoader::load({townModel()})));
  return scene;
}

// A coarse roadmap of the town (Δx 4: under a second to build), written once per process.
inline std::string townRoadmap() {
  static TempFolder folder("viewer-roadmap");
  static const std::string file = [] {
    const std::string path = (folder.path() / "town.camroadmap").string();
    osg::ref_ptr<osg::Group> town = camctl::view::SceneLoader::load({townModel()});
    camctl::RoadmapSettings settings;
    settings.cellSize = 4.0f;
    osgCamCtl::RoadmapNode::build(*town, settings)->saveRoadmap(path);
    return path;
  }();
  return file;
}

// The top of the well in the middle of the town's square (tools/make-scenes TownBuilder).
inline osg::Vec3d wellTop() {
  return {camctl::scenes::townBlockCenter(2), camctl::scenes::townBlockCenter(2),
          camctl::scenes::kTownPavement + camctl::scenes::kWellHeight};
}

// Mean absolute difference per channel of two BGR pictures of the same size (0..255).
inline double difference(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return 255.0;
  return cv::norm(a, b, cv::NORM_L1) / (static_cast<double>(a.total()) * a.channels());
}

// Share of pixels in `region` that differ by more than 24 in some channel.
inline double changedShare(const cv::Mat& a, const cv::Mat& b, const cv::Rect& region) {
  cv::Mat diff;
  cv::absdiff(a(region), b(region), diff);
  int changed = 0;
  for (auto it = diff.begin<cv::Vec3b>(); it != diff.end<cv::Vec3b>(); ++it)
    changed += std::max({(*it)[0], (*it)[1], (*it)[2]}) > 24;
  return double(changed) / region.area();
}

struct Eye {
  osg::Vec3d position;
  osg::Vec3d forward;  // unit look direction
};

// The eyes of a --camera-path file, one per frame.
inline std::vector<Eye> readEyes(const std::filesystem::path& file) {
  osg::ref_ptr<osg::AnimationPath> path = new osg::AnimationPath;
  std::ifstream in(file);
  path->read(in);
  std::vector<Eye> eyes;
  for (const auto& [time, point] : path->getTimeControlPointMap())
    eyes.push_back({point.getPosition(), point.getRotation() * osg::Vec3d(0, 0, -1)});
  return eyes;
}

inline Eigen::Vector3f toEigen(const osg::Vec3d& v) {
  return osgCamCtl::toEigen(v).cast<float>();
}

// The eye never crosses a triangle from one frame to the next (so, starting outside,
// it never enters a building) and never touches one.
inline void expectOutsideGeometry(const std::vector<Eye>& eyes) {
  const camctl::CollisionScene& scene = townCollision();
  for (std::size_t i = 1; i < eyes.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    EXPECT_FALSE(scene.anyHit(toEigen(eyes[i - 1].position), toEigen(eyes[i].position)));
    EXPECT_GT(scene.distance(toEigen(eyes[i].position)), 0.01f);
  }
}

// `point` is in front of the eye within `halfAngle` degrees of the look direction and
// nothing is in between.
inline bool sees(const Eye& eye, const osg::Vec3d& point, double halfAngle = 14.0) {
  osg::Vec3d to = point - eye.position;
  const double distance = to.normalize();
  const double angle = std::acos(std::clamp(to * eye.forward, -1.0, 1.0)) * 180.0 / M_PI;
  const osg::Vec3d near = eye.position + to * std::max(0.0, distance - 0.05);
  return angle < halfAngle && !townCollision().anyHit(toEigen(eye.position), toEigen(near));
}

}  // namespace camctl_test
