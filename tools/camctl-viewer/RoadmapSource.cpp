#include "RoadmapSource.h"

#include <memory>

#include "common/MemoryBudget.h"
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
  // The box of the triangles alone (no Bullet scene: the build makes the one it needs).
  const camctl::Aabb bounds = osgCamCtl::SceneCollision::triangles(scene).bounds();
  settings.cellSize =
      cellSize ? *cellSize : camctl::RoadmapSettings::roughCellSize(bounds, kDefaultSpheres);
  // A --dx too fine for the memory budget is refused before the build allocates.
  if (!bounds.empty()) cli::MemoryBudget::requireRoadmap(bounds, settings);
  common::ProgressBar bar;
  return osgCamCtl::RoadmapNode::build(
      scene, settings,
      [&bar](std::string_view stage, float fraction) { bar.update(stage, fraction); });
}

}  // namespace camctl::viewer
