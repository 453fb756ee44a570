#pragma once
// A dynamic occluder (thesis ch. 3 §3.2): a Bullet collision shape — sphere, box, compound
// or triangle mesh — at a world pose the application changes every frame, with its
// bounding sphere.
//  - The bounding sphere is what the roadmap side of §3.2 works with: invalid connections
//    (Fig. 8, the 5-step portal test) and the shadow cones of eq. 7 (Fig. 10b), see
//    DynamicOccluders.
//  - The exact shape is what the occlusion maps see ("Extended Path Smoothing", Fig. 12:
//    through the opening of a U-shaped block the refined path still sees the focus, which
//    the block's bounding sphere would hide), see RayCastOcclusionMapSource.
// A value type: copies share the immutable shape (and, for meshes, its triangles) and carry
// their own pose, so the copy handed to the planning thread is independent of the
// application's next setPose(). Concurrent const calls on copies sharing a shape are safe.
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "camctl/geometry/TriangleSoup.h"
#include "camctl/planning/Sphere.h"

class btCollisionShape;

namespace camctl {

class Occluder {
 public:
  enum class Kind { Sphere, Box, Compound, Mesh, Shape };

  // Every factory throws camctl::Error naming the bad input: non-finite or non-rigid poses,
  // non-finite or non-positive sizes, an empty compound or mesh, a null shape.
  static Occluder sphere(const Eigen::Vector3f& center, float radius);
  static Occluder sphere(const Sphere& s) { return sphere(s.center, s.radius); }
  // A box of half extents `halfExtents` centred at the pose's origin, along its axes.
  static Occluder box(const Eigen::Vector3f& halfExtents,
                      const Eigen::Isometry3f& pose = Eigen::Isometry3f::Identity());
  // The union of `children`; their poses are local to the compound's `pose`.
  static Occluder compound(std::span<const Occluder> children,
                           const Eigen::Isometry3f& pose = Eigen::Isometry3f::Identity());
  // A triangle mesh (local coordinates; degenerate triangles were dropped by the soup). The
  // occluder owns the triangles: the Bullet shape (a btBvhTriangleMeshShape) points into them.
  static Occluder mesh(TriangleSoup triangles,
                       const Eigen::Isometry3f& pose = Eigen::Isometry3f::Identity());
  // Any other Bullet shape (e.g. a btConvexHullShape or btCapsuleShape), shared: it must
  // not be changed (scaling, margin, children) while occluders use it.
  static Occluder shape(std::shared_ptr<const btCollisionShape> shape,
                        const Eigen::Isometry3f& pose = Eigen::Isometry3f::Identity());

  Kind kind() const;
  // The Bullet shape in the occluder's local frame, e.g. to put it into a Bullet world.
  std::shared_ptr<const btCollisionShape> collisionShape() const;
  // For compounds: the children with their local poses, in the order given.
  std::vector<Occluder> children() const;

  const Eigen::Isometry3f& pose() const { return _pose; }
  // Moves the occluder (every frame). Throws camctl::Error for a non-finite pose or one
  // that is not a rigid motion (rotation and translation only).
  void setPose(const Eigen::Isometry3f& pose);
  void setPosition(const Eigen::Vector3f& position);

  // In world coordinates: contains the whole shape.
  const Sphere& boundingSphere() const { return _bound; }

  // Exact: whether the shape meets the segment a→b (world coordinates). A segment that
  // starts inside a convex shape (sphere, box, a convex part of a compound, a convex
  // Bullet shape) is blocked; meshes block where the segment crosses a triangle. The
  // bounding sphere rejects most segments first.
  bool blocks(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const;

 private:
  struct Geometry;  // the shared shape (Occluder.cpp)
  Occluder(std::shared_ptr<const Geometry> geometry, const Eigen::Isometry3f& pose);

  std::shared_ptr<const Geometry> _geometry;
  Eigen::Isometry3f _pose = Eigen::Isometry3f::Identity();
  Eigen::Isometry3f _inverse = Eigen::Isometry3f::Identity();
  Sphere _bound;
};

// The occluders' bounding spheres, in order (what DynamicOccluders takes, §3.2).
std::vector<Sphere> boundingSpheres(std::span<const Occluder> occluders);
// Sphere occluders for `spheres`, in order; a bad sphere throws camctl::Error naming its
// index ("occluder i: …").
std::vector<Occluder> sphereOccluders(std::span<const Sphere> spheres);

}  // namespace camctl
