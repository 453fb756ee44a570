#pragma once
// OSG geometry → core geometry: gathers every triangle of a subgraph in world
// coordinates (all primitive sets, all transforms applied) and builds the Bullet
// collision scene the planner queries (DESIGN.md "nodes").
#include <memory>

#include <osg/Node>
#include <osg/Referenced>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/geometry/TriangleSoup.h"

namespace osgCamCtl {

class SceneCollision : public osg::Referenced {
 public:
  // Nodes whose mask does not intersect `traversalMask` are left out (e.g. non-solid
  // decorations); Switch/LOD contribute their active/most detailed children only.
  explicit SceneCollision(const osg::Node& scene, osg::Node::NodeMask traversalMask = ~0u);

  // The triangles of `scene` in world coordinates (the gathering step on its own).
  static camctl::TriangleSoup triangles(const osg::Node& scene,
                                        osg::Node::NodeMask traversalMask = ~0u);

  const camctl::CollisionScene& scene() const { return *_scene; }
  const camctl::TriangleSoup& triangles() const { return _scene->triangles(); }

 protected:
  ~SceneCollision() override = default;

 private:
  std::unique_ptr<camctl::CollisionScene> _scene;
};

}  // namespace osgCamCtl
