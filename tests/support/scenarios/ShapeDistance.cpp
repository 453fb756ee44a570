#include "scenarios/ShapeDistance.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <limits>

#include <Eigen/Geometry>

namespace camctl::scenarios {

float shapeDistance(const Occluder& o, const Eigen::Vector3f& p) {
  const Eigen::Vector3f local = o.pose().inverse(Eigen::Isometry) * p;
  switch (o.kind()) {
    case Occluder::Kind::Sphere:
      return std::max(0.0f, (p - o.boundingSphere().center).norm() - o.boundingSphere().radius);
    case Occluder::Kind::Box: {
      const btVector3 h =
          static_cast<const btBoxShape*>(o.collisionShape().get())->getHalfExtentsWithMargin();
      return (local.cwiseAbs() - Eigen::Vector3f(h.x(), h.y(), h.z())).cwiseMax(0.0f).norm();
    }
    case Occluder::Kind::Compound: {
      float best = std::numeric_limits<float>::infinity();
      for (const Occluder& child : o.children()) best = std::min(best, shapeDistance(child, local));
      return best;
    }
    default:
      return std::max(0.0f, (p - o.boundingSphere().center).norm() - o.boundingSphere().radius);
  }
}

}  // namespace camctl::scenarios
