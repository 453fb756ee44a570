#include "camctl/planning/Occluder.h"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "camctl/Error.h"
#include "camctl/geometry/ClosestPoint.h"

namespace camctl {

namespace {

btVector3 toBt(const Eigen::Vector3f& v) {
  return {v.x(), v.y(), v.z()};
}
Eigen::Vector3f toEigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}

btTransform toBt(const Eigen::Isometry3f& pose) {
  const Eigen::Matrix3f r = pose.linear();
  return btTransform(
      btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
      toBt(pose.translation()));
}

std::string text(const Eigen::Vector3f& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

[[noreturn]] void fail(const std::string& message) {
  throw Error(std::string("occluder ").append(message));
}

void checkPose(const char* what, const Eigen::Isometry3f& pose) {
  if (!pose.matrix().allFinite()) fail(std::string(what).append(": the pose is not finite"));
  const Eigen::Matrix3f r = pose.linear();
  if (!(r.transpose() * r).isIdentity(1e-3f) || !(r.determinant() > 0.0f))
    fail(std::string(what).append(
        ": the pose is not a rigid motion (its rotation part is not orthonormal with "
        "determinant 1)"));
}

// Whether the segment a→b comes within `radius` of `center` (a segment starting inside
// counts).
bool segmentMeetsBall(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                      const Eigen::Vector3f& center, float radius) {
  return (closestPointOnSegment(center, a, b) - center).squaredNorm() <= radius * radius;
}

// Slab test of a→b against the box [-h, h] (a segment starting inside counts).
bool segmentMeetsBox(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& h) {
  float t0 = 0.0f, t1 = 1.0f;
  for (int k = 0; k < 3; ++k) {
    const float d = b[k] - a[k];
    if (std::abs(d) < 1e-12f) {
      if (a[k] < -h[k] || a[k] > h[k]) return false;
      continue;
    }
    float u0 = (-h[k] - a[k]) / d, u1 = (h[k] - a[k]) / d;
    if (u0 > u1) std::swap(u0, u1);
    t0 = std::max(t0, u0);
    t1 = std::min(t1, u1);
    if (t0 > t1) return false;
  }
  return true;
}

// Any Bullet shape, through btCollisionWorld::rayTestSingle in the shape's frame; a point
// inside a convex shape (signed GJK/EPA distance ≤ 0) blocks.
bool segmentMeetsBulletShape(const btCollisionShape& shape, const Eigen::Vector3f& a,
                             const Eigen::Vector3f& b) {
  const btTransform identity = btTransform::getIdentity();
  if (shape.isConvex()) {
    btGjkEpaSolver2::sResults results;
    if (btGjkEpaSolver2::SignedDistance(toBt(a), 0.0f, static_cast<const btConvexShape*>(&shape),
                                        identity, results) <= 0.0f)
      return true;
  }
  if ((b - a).squaredNorm() <= 1e-16f) return false;
  btCollisionObject object;  // names the hit in the callback only
  btCollisionWorld::ClosestRayResultCallback hit(toBt(a), toBt(b));
  btCollisionWorld::rayTestSingle(btTransform(btMatrix3x3::getIdentity(), toBt(a)),
                                  btTransform(btMatrix3x3::getIdentity(), toBt(b)), &object, &shape,
                                  identity, hit);
  return hit.hasHit();
}

// The sphere around a set of spheres: centred in their bounding box.
Sphere enclosing(std::span<const Sphere> spheres) {
  Aabb box;
  for (const Sphere& s : spheres) {
    box.extend(s.center - Eigen::Vector3f::Constant(s.radius));
    box.extend(s.center + Eigen::Vector3f::Constant(s.radius));
  }
  Sphere out{box.center(), 0.0f};
  for (const Sphere& s : spheres)
    out.radius = std::max(out.radius, (s.center - out.center).norm() + s.radius);
  return out;
}

}  // namespace

struct Occluder::Geometry {
  struct Child {
    std::shared_ptr<const Geometry> geometry;
    Eigen::Isometry3f pose, inverse;  // child → compound frame, and back
    Sphere bound;                     // in the compound's frame
  };
  Kind kind = Kind::Sphere;
  float radius = 0.0f;                                        // Sphere
  Eigen::Vector3f halfExtents = Eigen::Vector3f::Zero();      // Box
  std::vector<Child> children;                                // Compound
  TriangleSoup triangles;                                     // Mesh
  std::unique_ptr<btTriangleIndexVertexArray> meshInterface;  // into `triangles`
  std::unique_ptr<btCollisionShape> owned;                    // the Bullet shape built here
  std::shared_ptr<const btCollisionShape> external;           // Shape: the user's
  Sphere bound;                                               // in the local frame

  const btCollisionShape& bullet() const { return external ? *external : *owned; }

  // Whether the local segment a→b meets the shape (recursive for compounds).
  bool meets(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const {
    switch (kind) {
      case Kind::Sphere:
        return segmentMeetsBall(a, b, Eigen::Vector3f::Zero(), radius);
      case Kind::Box:
        return segmentMeetsBox(a, b, halfExtents);
      case Kind::Compound:
        for (const Child& c : children)
          if (segmentMeetsBall(a, b, c.bound.center, c.bound.radius) &&
              c.geometry->meets(c.inverse * a, c.inverse * b))
            return true;
        return false;
      case Kind::Mesh:
      case Kind::Shape:
        return segmentMeetsBulletShape(bullet(), a, b);
    }
    return false;
  }
};

Occluder::Occluder(std::shared_ptr<const Geometry> geometry, const Eigen::Isometry3f& pose)
    : _geometry(std::move(geometry)) {
  setPose(pose);
}

Occluder Occluder::sphere(const Eigen::Vector3f& center, float radius) {
  if (!center.allFinite()) fail("sphere: the centre " + text(center) + " is not finite");
  if (!std::isfinite(radius) || !(radius > 0.0f))
    fail("sphere: the radius " + std::to_string(radius) + " must be finite and > 0");
  auto g = std::make_shared<Geometry>();
  g->kind = Kind::Sphere;
  g->radius = radius;
  g->owned = std::make_unique<btSphereShape>(radius);
  g->bound = {Eigen::Vector3f::Zero(), radius};
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.translation() = center;
  return Occluder(std::move(g), pose);
}

Occluder Occluder::box(const Eigen::Vector3f& halfExtents, const Eigen::Isometry3f& pose) {
  if (!halfExtents.allFinite() || !(halfExtents.minCoeff() > 0.0f))
    fail("box: the half extents " + text(halfExtents) + " must be finite and > 0");
  checkPose("box", pose);
  auto g = std::make_shared<Geometry>();
  g->kind = Kind::Box;
  g->halfExtents = halfExtents;
  auto box = std::make_unique<btBoxShape>(toBt(halfExtents));
  // Bullet keeps its margin inside the box: never more than half the thinnest side.
  box->setMargin(std::min(box->getMargin(), 0.5f * halfExtents.minCoeff()));
  g->owned = std::move(box);
  g->bound = {Eigen::Vector3f::Zero(), halfExtents.norm()};
  return Occluder(std::move(g), pose);
}

Occluder Occluder::compound(std::span<const Occluder> children, const Eigen::Isometry3f& pose) {
  if (children.empty()) fail("compound: no children");
  checkPose("compound", pose);
  auto g = std::make_shared<Geometry>();
  g->kind = Kind::Compound;
  auto shape = std::make_unique<btCompoundShape>(true, static_cast<int>(children.size()));
  std::vector<Sphere> bounds;
  for (std::size_t i = 0; i < children.size(); ++i) {
    const Occluder& child = children[i];
    if (!child._geometry) fail("compound: child " + std::to_string(i) + " has no shape");
    g->children.push_back({child._geometry, child._pose, child._inverse, child._bound});
    bounds.push_back(child._bound);
    // The compound never changes its children (no scaling): sharing them is safe.
    shape->addChildShape(toBt(child._pose),
                         const_cast<btCollisionShape*>(&child._geometry->bullet()));
  }
  g->owned = std::move(shape);
  g->bound = enclosing(bounds);
  return Occluder(std::move(g), pose);
}

Occluder Occluder::mesh(TriangleSoup triangles, const Eigen::Isometry3f& pose) {
  if (triangles.empty()) fail("mesh: no triangles (none given, or all degenerate or non-finite)");
  checkPose("mesh", pose);
  static_assert(sizeof(btScalar) == sizeof(float), "camctl expects Bullet's float build");
  auto g = std::make_shared<Geometry>();
  g->kind = Kind::Mesh;
  g->triangles = std::move(triangles);
  const TriangleSoup& soup = g->triangles;
  g->meshInterface = std::make_unique<btTriangleIndexVertexArray>(
      static_cast<int>(soup.triangleCount()), const_cast<int*>(soup.indices().front().data()),
      static_cast<int>(3 * sizeof(int)), static_cast<int>(soup.vertices().size()),
      const_cast<float*>(soup.vertices().front().data()),
      static_cast<int>(sizeof(Eigen::Vector3f)));
  g->owned = std::make_unique<btBvhTriangleMeshShape>(g->meshInterface.get(), true);
  Sphere bound{soup.bounds().center(), 0.0f};
  for (const Eigen::Vector3f& v : soup.vertices())
    bound.radius = std::max(bound.radius, (v - bound.center).norm());
  g->bound = bound;
  return Occluder(std::move(g), pose);
}

Occluder Occluder::shape(std::shared_ptr<const btCollisionShape> shape,
                         const Eigen::Isometry3f& pose) {
  if (!shape) fail("shape: the collision shape is null");
  checkPose("shape", pose);
  btVector3 center;
  btScalar radius = 0.0f;
  shape->getBoundingSphere(center, radius);
  if (!toEigen(center).allFinite() || !std::isfinite(radius) || !(radius > 0.0f))
    fail("shape: the collision shape has no finite, non-empty bounds");
  auto g = std::make_shared<Geometry>();
  g->kind = Kind::Shape;
  g->external = std::move(shape);
  g->bound = {toEigen(center), radius};
  return Occluder(std::move(g), pose);
}

Occluder::Kind Occluder::kind() const {
  return _geometry->kind;
}

std::shared_ptr<const btCollisionShape> Occluder::collisionShape() const {
  return std::shared_ptr<const btCollisionShape>(_geometry, &_geometry->bullet());
}

std::vector<Occluder> Occluder::children() const {
  std::vector<Occluder> out;
  for (const Geometry::Child& c : _geometry->children) out.push_back(Occluder(c.geometry, c.pose));
  return out;
}

void Occluder::setPose(const Eigen::Isometry3f& pose) {
  checkPose("pose", pose);
  _pose = pose;
  _inverse = pose.inverse(Eigen::Isometry);
  _bound = {pose * _geometry->bound.center, _geometry->bound.radius};
}

void Occluder::setPosition(const Eigen::Vector3f& position) {
  if (!position.allFinite()) fail("position " + text(position) + " is not finite");
  Eigen::Isometry3f pose = _pose;
  pose.translation() = position;
  setPose(pose);
}

bool Occluder::blocks(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const {
  if (!segmentMeetsBall(a, b, _bound.center, _bound.radius)) return false;
  return _geometry->meets(_inverse * a, _inverse * b);
}

std::vector<Sphere> boundingSpheres(std::span<const Occluder> occluders) {
  std::vector<Sphere> spheres;
  spheres.reserve(occluders.size());
  for (const Occluder& o : occluders) spheres.push_back(o.boundingSphere());
  return spheres;
}

std::vector<Occluder> sphereOccluders(std::span<const Sphere> spheres) {
  std::vector<Occluder> occluders;
  occluders.reserve(spheres.size());
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    try {
      occluders.push_back(Occluder::sphere(spheres[i]));
    } catch (const Error& e) {
      throw Error(std::string("occluder ").append(std::to_string(i)).append(": ").append(e.what()));
    }
  }
  return occluders;
}

}  // namespace camctl
