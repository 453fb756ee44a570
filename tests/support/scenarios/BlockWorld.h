#pragma once
// Boxes moving at constant speed in random directions inside a region, bouncing off the
// static level, each other and the region's faces: Bullet rigid bodies in a dynamics world
// (btDiscreteDynamicsWorld, zero gravity, elastic contacts) that also holds the level's
// triangles (thesis ch. 3 Fig. 16).
#include <btBulletDynamicsCommon.h>

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/Occluder.h"

namespace camctl::scenarios {

class BlockWorld {
 public:
  struct Settings {
    int count = 0;
    Eigen::Vector3f halfExtents = Eigen::Vector3f(0.4f, 0.4f, 0.4f);
    float speed = 1.0f;  // scene units per second
    Aabb region;         // where the blocks move
    std::uint32_t seed = 1;
    // Spheres the blocks must not start in (e.g. the camera's start and end).
    std::vector<Sphere> keepClear;
  };

  // Throws camctl::Error for bad settings or a region with no free place for a block.
  BlockWorld(const CollisionScene& level, Settings settings);
  ~BlockWorld();
  BlockWorld(const BlockWorld&) = delete;
  BlockWorld& operator=(const BlockWorld&) = delete;

  // One simulation step; speeds are restored afterwards (elastic, but Bullet loses a little)
  // and blocks leaving the region are turned back.
  void step(double dt);

  std::size_t count() const { return _bodies.size(); }
  // The blocks as boxes at their bodies' world transforms, grown so that their bounding
  // spheres grow by `margin` (what the planner is told, §3.2).
  std::vector<Occluder> occluders(float margin = 0.0f) const;
  // The blocks' bounding spheres grown by `margin`.
  std::vector<Sphere> boundingSpheres(float margin = 0.0f) const;
  // Exact distance from p to the nearest block (0 inside one).
  float distance(const Eigen::Vector3f& p) const;
  // A Bullet ray test against the blocks only.
  bool blocksRay(const Eigen::Vector3f& from, const Eigen::Vector3f& to) const;

 private:
  void addLevel(const CollisionScene& level);
  void addBlocks(const CollisionScene& level);
  static constexpr int kBlockGroup = 64;

  Settings _settings;
  btDefaultCollisionConfiguration _configuration;
  btCollisionDispatcher _dispatcher;
  btDbvtBroadphase _broadphase;
  btSequentialImpulseConstraintSolver _solver;
  mutable btDiscreteDynamicsWorld _world;
  btTriangleMesh _mesh;
  std::unique_ptr<btBvhTriangleMeshShape> _levelShape;
  std::unique_ptr<btRigidBody> _level;
  std::unique_ptr<btBoxShape> _boxShape;
  std::vector<std::unique_ptr<btDefaultMotionState>> _states;
  std::vector<std::unique_ptr<btRigidBody>> _bodies;
};

}  // namespace camctl::scenarios
