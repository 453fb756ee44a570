#include "osgCamCtl/NodeOccluder.h"

#include <osg/Group>
#include <osg/Transform>

#include <string>

#include "camctl/Error.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/SceneCollision.h"

namespace osgCamCtl {

namespace {

std::string nodeName(const osg::Node& node) {
  return std::string("node '").append(node.getName()).append("'");
}

}  // namespace

camctl::Occluder makeOccluder(const osg::Node& node, osg::Node::NodeMask traversalMask) {
  camctl::TriangleSoup triangles;
  if (const osg::Transform* transform = node.asTransform()) {
    // Its children in its frame: the transform itself is the occluder's pose.
    for (unsigned i = 0; i < transform->getNumChildren(); ++i)
      triangles.append(SceneCollision::triangles(*transform->getChild(i), traversalMask));
  } else {
    triangles = SceneCollision::triangles(node, traversalMask);
  }
  if (triangles.empty())
    throw camctl::Error(nodeName(node).append(": no triangles to make an occluder of"));
  return camctl::Occluder::mesh(std::move(triangles), worldPose(node));
}

Eigen::Isometry3f worldPose(const osg::Node& node) {
  const osg::NodePathList paths = node.getParentalNodePaths();
  const osg::Matrixd world =
      paths.empty() ? osg::Matrixd::identity() : osg::computeLocalToWorld(paths.front());
  const Eigen::Matrix4d m = toEigen(world);
  if (!m.allFinite())
    throw camctl::Error(nodeName(node).append(": its world transform is not finite"));
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  if (!(r.transpose() * r).isIdentity(1e-4) || !(r.determinant() > 0.0))
    throw camctl::Error(nodeName(node).append(
        ": its world transform scales, shears or mirrors; occluders move rigidly (bake the "
        "scale into the geometry)"));
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.linear() = Eigen::Quaterniond(r).normalized().toRotationMatrix().cast<float>();
  pose.translation() = m.topRightCorner<3, 1>().cast<float>();
  return pose;
}

}  // namespace osgCamCtl
