#include "camctl/geometry/CollisionScene.h"

#include <btBulletCollisionCommon.h>

#include <cassert>

#include "camctl/Error.h"
#include "camctl/geometry/ClosestPoint.h"
#include "camctl/geometry/ParallelFor.h"

namespace camctl {
namespace {

btVector3 toBt(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3f toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

// Records the closest hit and the triangle it came from.
struct ClosestCallback : btCollisionWorld::RayResultCallback {
  btVector3 normal;
  int triangle = -1;
  btScalar addSingleResult(btCollisionWorld::LocalRayResult& r, bool normalInWorldSpace) override {
    assert(normalInWorldSpace || r.m_collisionObject->getWorldTransform().getBasis() ==
                                     btMatrix3x3::getIdentity());
    (void)normalInWorldSpace;  // the scene object has the identity transform
    m_closestHitFraction = r.m_hitFraction;
    m_collisionObject = r.m_collisionObject;
    normal = r.m_hitNormalLocal;
    triangle = r.m_localShapeInfo ? r.m_localShapeInfo->m_triangleIndex : -1;
    return r.m_hitFraction;
  }
};

// Stops at the first hit: returning fraction 0 makes Bullet reject every later triangle.
struct AnyCallback : btCollisionWorld::RayResultCallback {
  btScalar addSingleResult(btCollisionWorld::LocalRayResult& r, bool) override {
    m_collisionObject = r.m_collisionObject;
    m_closestHitFraction = 0;
    return 0;
  }
};

// Exact minimum point-triangle distance over the triangles the BVH reports.
struct NearestCallback : btTriangleCallback {
  Eigen::Vector3d p;
  double best2;
  Eigen::Vector3d bestPoint = Eigen::Vector3d::Zero();
  int bestTriangle = -1;
  NearestCallback(const Eigen::Vector3f& point, double maxDistance)
      : p(point.cast<double>()), best2(maxDistance * maxDistance) {}
  void processTriangle(btVector3* t, int, int triangleIndex) override {
    auto d = [](const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); };
    const Eigen::Vector3d q = closestPointOnTriangle(p, d(t[0]), d(t[1]), d(t[2]));
    const double dist2 = (q - p).squaredNorm();
    if (dist2 <= best2) {
      best2 = dist2;
      bestPoint = q;
      bestTriangle = triangleIndex;
    }
  }
};

}  // namespace

struct CollisionScene::Impl {
  TriangleSoup soup;
  std::unique_ptr<btTriangleIndexVertexArray> mesh;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  std::unique_ptr<btCollisionObject> object;
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};

  explicit Impl(TriangleSoup s) : soup(std::move(s)) {
    if (soup.empty()) return;
    static_assert(sizeof(btScalar) == sizeof(float), "camctl expects Bullet's float build");
    auto* indices = const_cast<int*>(soup.indices().front().data());
    auto* vertices = const_cast<float*>(soup.vertices().front().data());
    mesh = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(soup.triangleCount()), indices, static_cast<int>(3 * sizeof(int)),
        static_cast<int>(soup.vertices().size()), vertices,
        static_cast<int>(sizeof(Eigen::Vector3f)));
    shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
    object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape.get());
    world.addCollisionObject(object.get());
    world.updateAabbs();
  }
  ~Impl() {
    if (object) world.removeCollisionObject(object.get());
  }

  // Bypasses the broadphase (its ray stack is shared state) so rays are thread-safe.
  void cast(const Eigen::Vector3f& from, const Eigen::Vector3f& to,
            btCollisionWorld::RayResultCallback& callback) const {
    if (!object || from == to || !from.allFinite() || !to.allFinite()) return;
    btTransform a, b;
    a.setIdentity();
    b.setIdentity();
    a.setOrigin(toBt(from));
    b.setOrigin(toBt(to));
    btCollisionWorld::rayTestSingle(a, b, object.get(), shape.get(), object->getWorldTransform(),
                                    callback);
  }
};

CollisionScene::CollisionScene(TriangleSoup triangles)
    : _impl(std::make_unique<Impl>(std::move(triangles))) {}
CollisionScene::~CollisionScene() = default;

const TriangleSoup& CollisionScene::triangles() const { return _impl->soup; }
btCollisionWorld* CollisionScene::world() const { return _impl->object ? &_impl->world : nullptr; }
const btCollisionObject* CollisionScene::sceneObject() const { return _impl->object.get(); }

RayHit CollisionScene::closestHit(const Eigen::Vector3f& from, const Eigen::Vector3f& to) const {
  ClosestCallback callback;
  _impl->cast(from, to, callback);
  RayHit hit;
  if (!callback.hasHit()) return hit;
  hit.hit = true;
  hit.fraction = callback.m_closestHitFraction;
  hit.point = from + hit.fraction * (to - from);
  hit.normal = toEigen(callback.normal).normalized();
  hit.triangle = callback.triangle;
  return hit;
}

bool CollisionScene::anyHit(const Eigen::Vector3f& from, const Eigen::Vector3f& to) const {
  AnyCallback callback;
  _impl->cast(from, to, callback);
  return callback.hasHit();
}

void CollisionScene::closestHits(std::span<const Ray> rays, std::span<RayHit> out,
                                 unsigned threads) const {
  if (out.size() != rays.size()) throw Error("closestHits: output size differs from ray count");
  parallelFor(rays.size(), threads, [&](std::size_t i) { out[i] = closestHit(rays[i].from, rays[i].to); });
}

void CollisionScene::anyHits(std::span<const Ray> rays, std::span<bool> out,
                             unsigned threads) const {
  if (out.size() != rays.size()) throw Error("anyHits: output size differs from ray count");
  parallelFor(rays.size(), threads, [&](std::size_t i) { out[i] = anyHit(rays[i].from, rays[i].to); });
}

NearestPoint CollisionScene::nearest(const Eigen::Vector3f& p, float maxDistance) const {
  NearestPoint result;
  if (!_impl->object || !p.allFinite() || !(maxDistance >= 0)) return result;
  // Grow a query box until it holds a triangle no farther than its half-size: every
  // triangle nearer than that overlaps the box, so the minimum found is exact.
  const Aabb& box = bounds();
  const float reach = std::min(maxDistance, box.farthestDistance(p));
  float half = std::max(box.distance(p), 1e-3f * std::max(box.diagonal(), 1e-6f));
  half = std::min(half, reach);
  for (;;) {
    NearestCallback callback(p, half);
    const btVector3 extent(half, half, half);
    _impl->shape->processAllTriangles(&callback, toBt(p) - extent, toBt(p) + extent);
    if (callback.bestTriangle >= 0) {
      result.distance = static_cast<float>(std::sqrt(callback.best2));
      result.point = callback.bestPoint.cast<float>();
      result.triangle = callback.bestTriangle;
      return result;
    }
    if (half >= reach) return result;
    half = std::min(2.0f * half, reach);
  }
}

bool CollisionScene::sphereOverlaps(const Eigen::Vector3f& center, float radius) const {
  return nearest(center, radius).triangle >= 0;
}

}  // namespace camctl
