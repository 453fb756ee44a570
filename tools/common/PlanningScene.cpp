#include "common/PlanningScene.h"

#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>

#include "osgCamCtl/SceneCollision.h"
#include "osgCamCtl/levels/BspLevelGeometry.h"

namespace camctl::common {

PlanningScene PlanningScene::of(const std::vector<std::string>& models, const osg::Node& scene) {
  if (models.size() == 1 && osgDB::getLowerCaseFileExtension(models.front()) == "bsp")
    return ofLevel(osgDB::findDataFile(models.front()));
  PlanningScene planning;
  planning.collision =
      std::make_shared<const CollisionScene>(osgCamCtl::SceneCollision::triangles(scene));
  return planning;
}

PlanningScene PlanningScene::ofLevel(const std::string& bsp) {
  return ofLevel(osgCamCtl::BspLevelGeometry::read(bsp));
}

PlanningScene PlanningScene::ofLevel(const osgCamCtl::BspLevelGeometry& level) {
  PlanningScene planning;
  planning.collision = std::make_shared<const CollisionScene>(level.collision());
  planning.occluders = std::make_shared<const CollisionScene>(level.occluders());
  planning.seeds = level.seeds();
  planning.spawnSeeds = level.spawnSeeds();
  return planning;
}

}  // namespace camctl::common
