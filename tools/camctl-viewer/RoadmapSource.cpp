#include "RoadmapSource.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/ProgressBar.h"
#include "osgCamCtl/SceneCollision.h"

namespace camctl::viewer {

osg::ref_ptr<osgCamCtl::RoadmapNode> RoadmapSource::load(osg::Node& scene,
                                                         const std::string& file) {
  osg::ref_ptr<osgCamCtl::RoadmapNode> node = new osgCamCtl::RoadmapNode;
  // With the collision set first, loadRoadmap() checks the file's fingerprint against it.
  node->setCollision(
      std::make_shared<const camctl::CollisionScene>(osgCamCtl::SceneCollision::triangles(scene)));
  node->loadRoadmap(file);
  return node;
}

osg::ref_ptr<osgCamCtl::RoadmapNode> RoadmapSource::build(osg::Node& scene,
                                                          std::optional<float> cellSize) {
  camctl::RoadmapSettings settings;
  settings.cellSize =
      cellSize
          ? *cellSize
          : defaultCellSize(camctl::CollisionScene(osgCamCtl::SceneCollision::triangles(scene)));
  common::ProgressBar bar;
  return osgCamCtl::RoadmapNode::build(
      scene, settings,
      [&bar](std::string_view stage, float fraction) { bar.update(stage, fraction); });
}

float RoadmapSource::defaultCellSize(const camctl::CollisionScene& scene) {
  const double volume = std::max(1e-9, static_cast<double>(scene.bounds().size().prod()));
  return static_cast<float>(std::cbrt(volume / (20.0 * kDefaultSpheres)));
}

}  // namespace camctl::viewer
