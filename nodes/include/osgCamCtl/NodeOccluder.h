#pragma once
// Moving OSG nodes as dynamic occluders (thesis ch. 3 §3.2): a node's triangles (gathered
// like SceneCollision, in the node's own frame) as a camctl::Occluder mesh at the node's
// world pose. The triangles are gathered once; each frame the application moves the
// occluder with the node:
//
//   camctl::Occluder crate = osgCamCtl::makeOccluder(*crateTransform);
//   ...every frame:
//   crate.setPose(osgCamCtl::worldPose(*crateTransform));
//   camera->setOccluders({crate});
#include <Eigen/Geometry>
#include <osg/Node>

#include "camctl/planning/Occluder.h"

namespace osgCamCtl {

// The triangles below `node` in its own frame (the node's own transform, if it is one, is
// the pose, not part of the mesh) as a mesh occluder at worldPose(node). Nodes whose mask
// does not intersect `traversalMask` are left out. Throws camctl::Error naming the node if
// it has no triangles or its world transform is not rigid.
camctl::Occluder makeOccluder(const osg::Node& node, osg::Node::NodeMask traversalMask = ~0u);

// The node's local-to-world transform along its first parental path, its own transform
// included. Throws camctl::Error naming the node if it scales or shears (occluders move
// rigidly: bake scales into the geometry).
Eigen::Isometry3f worldPose(const osg::Node& node);

}  // namespace osgCamCtl
