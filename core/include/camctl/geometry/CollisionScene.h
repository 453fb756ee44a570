#pragma once
// A static scene as a Bullet collision world (one btBvhTriangleMeshShape) with the
// queries the planner needs: closest/any ray hit, batched rays on all cores, sphere
// overlap, and the distance from a point to the nearest geometry (roadmap sphere
// radii, thesis ch. 3 §2.1). All queries are const and safe to call concurrently.
#include <limits>
#include <memory>
#include <span>

#include <Eigen/Core>

#include "camctl/geometry/TriangleSoup.h"

class btCollisionWorld;
class btCollisionObject;

namespace camctl {

struct Ray {
  Eigen::Vector3f from;
  Eigen::Vector3f to;
};

struct RayHit {
  bool hit = false;
  float fraction = 1.0f;  // along from→to, in [0, 1]
  Eigen::Vector3f point = Eigen::Vector3f::Zero();
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // unit, facing the ray origin
  int triangle = -1;                                 // index into triangles()
};

struct NearestPoint {
  float distance = std::numeric_limits<float>::infinity();  // infinity: nothing in range
  Eigen::Vector3f point = Eigen::Vector3f::Zero();
  int triangle = -1;
};

class CollisionScene {
 public:
  explicit CollisionScene(TriangleSoup triangles);
  ~CollisionScene();
  CollisionScene(const CollisionScene&) = delete;
  CollisionScene& operator=(const CollisionScene&) = delete;

  const TriangleSoup& triangles() const;
  const Aabb& bounds() const { return triangles().bounds(); }

  RayHit closestHit(const Eigen::Vector3f& from, const Eigen::Vector3f& to) const;
  bool anyHit(const Eigen::Vector3f& from, const Eigen::Vector3f& to) const;

  // Batched rays over `threads` workers (0: all hardware threads). out.size() must
  // equal rays.size(); results do not depend on the thread count.
  void closestHits(std::span<const Ray> rays, std::span<RayHit> out, unsigned threads = 0) const;
  void anyHits(std::span<const Ray> rays, std::span<bool> out, unsigned threads = 0) const;

  // Exact nearest point on the geometry within maxDistance (BVH-pruned point-triangle tests).
  NearestPoint nearest(const Eigen::Vector3f& p,
                       float maxDistance = std::numeric_limits<float>::infinity()) const;
  float distance(const Eigen::Vector3f& p,
                 float maxDistance = std::numeric_limits<float>::infinity()) const {
    return nearest(p, maxDistance).distance;
  }
  // True if a closed ball of `radius` around `center` touches any triangle.
  bool sphereOverlaps(const Eigen::Vector3f& center, float radius) const;

  // The underlying Bullet world, e.g. to add dynamic occluders or compare with plain
  // btCollisionWorld::rayTest. Null for an empty scene.
  btCollisionWorld* world() const;
  const btCollisionObject* sceneObject() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> _impl;
};

}  // namespace camctl
