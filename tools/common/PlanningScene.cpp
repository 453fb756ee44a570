#include "common/PlanningScene.h"

#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>

#include "osgCamCtl/SceneCollision.h"
#include "osgCamCtl/levels/BspLevelGeometry.h"

namespace camctl::common {

PlanningScene PlanningScene::of(const std::vector<std::string>& models, const osg::Node& scene) {
  PlanningScene planning;
  if (models.size() == 1 && osgDB::getLowerCaseFileExtension(models.front()) == "bsp") {
    const osgCamCtl::BspLevelGeometry level =
        osgCamCtl::BspLevelGeometry::read(osgDB::findDataFile(models.front()));
    planning.collision = std::make_shared<const CollisionScene>(level.collision());
    planning.occluders = std::make_shared<const CollisionScene>(level.occluders());
    planning.seeds = level.seeds();
    return planning;
  }
  planning.collision =
      std::make_shared<const CollisionScene>(osgCamCtl::SceneCollision::triangles(scene));
  return planning;
}

}  // namespace camctl::common
