#include "RoadmapSource.h"

#include <memory>

#include "camctl/Error.h"
#include "camctl/planning/RoadmapBudget.h"
#include "common/MemoryBudget.h"
#include "common/ProgressBar.h"

namespace camctl::viewer {

osg::ref_ptr<osgCamCtl::RoadmapNode> RoadmapSource::load(const common::PlanningScene& scene,
                                                         const std::string& file) {
  osg::ref_ptr<osgCamCtl::RoadmapNode> node = new osgCamCtl::RoadmapNode;
  // With the collision set first, loadRoadmap() checks the file's fingerprint against it.
  node->setCollision(scene.collision);
  if (scene.occluders) node->setOccluders(scene.occluders);
  node->loadRoadmap(file);
  return node;
}

osg::ref_ptr<osgCamCtl::RoadmapNode> RoadmapSource::build(const common::PlanningScene& scene,
                                                          std::optional<float> cellSize) {
  const CollisionScene& collision = *scene.collision;
  if (collision.triangles().empty())
    throw camctl::Error("the scene has no triangles to build a roadmap of");
  RoadmapSettings settings;
  settings.seeds = scene.seeds;
  // A --dx too fine for the memory budget is refused before the build allocates.
  const auto check = [&](const RoadmapSettings& s) {
    cli::MemoryBudget::requireRoadmap(s.bounds.value_or(collision.bounds()), s);
  };
  settings.cellSize = cellSize ? *cellSize
                               : RoadmapBudget::choose(collision, settings, kDefaultSpheres,
                                                       RoadmapBudget::kDefaultPasses, check)
                                     .cellSize;
  check(settings);
  common::ProgressBar bar;
  return osgCamCtl::RoadmapNode::build(
      scene.collision, settings,
      [&bar](std::string_view stage, float fraction) { bar.update(stage, fraction); },
      scene.occluders);
}

}  // namespace camctl::viewer
