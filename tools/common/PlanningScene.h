#pragma once
// What the planner sees of the models a tool was given (thesis ch. 3 §2.1: the roadmap's
// free space and the surfaces that hide the focus): collision triangles, occluder
// triangles and the points a flood fill keeps the free space connected to.
//  - A Quake 3 level alone (one .bsp): its brushes and opaque faces (BspLevelGeometry, in
//    the bsp plugin's frame, as SceneLoader loads it) and its spawn and item origins, so
//    invisible clip brushes stay solid, water and triggers do not, and the void outside
//    the sealed level is dropped.
//  - Anything else: the scene's render triangles (SceneCollision) for both, no seeds.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <osg/Node>

#include "camctl/geometry/CollisionScene.h"

namespace osgCamCtl {
class BspLevelGeometry;
}

namespace camctl::common {

struct PlanningScene {
  std::shared_ptr<const camctl::CollisionScene> collision;
  // What blocks the view; null: the collision scene (everything but a level).
  std::shared_ptr<const camctl::CollisionScene> occluders;
  std::vector<Eigen::Vector3f> seeds;
  std::size_t spawnSeeds = 0;  // seeds[0, spawnSeeds): a level's spawn points (then items)

  const camctl::CollisionScene& occluderScene() const {
    return occluders ? *occluders : *collision;
  }

  // `scene`: the models as SceneLoader::load returned them.
  static PlanningScene of(const std::vector<std::string>& models, const osg::Node& scene);
  // A Quake 3 level's brushes, opaque faces and seeds (BspLevelGeometry in the plugin's
  // frame, metres; the default data folder's shader scripts). Throws camctl::Error.
  static PlanningScene ofLevel(const std::string& bsp);
  static PlanningScene ofLevel(const osgCamCtl::BspLevelGeometry& level);  // read already
};

}  // namespace camctl::common
