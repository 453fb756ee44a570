#include "scenarios/BlockWorld.h"

#include <algorithm>
#include <limits>
#include <random>
#include <utility>

#include <Eigen/Geometry>

#include "camctl/Error.h"
#include "scenarios/GrownHalfExtents.h"

namespace camctl::scenarios {
namespace {

btVector3 bt(const Eigen::Vector3f& v) {
  return btVector3(v.x(), v.y(), v.z());
}

Eigen::Vector3f toEigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}

Eigen::Isometry3f pose(const btTransform& t) {
  Eigen::Isometry3f p = Eigen::Isometry3f::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p.linear()(r, c) = t.getBasis()[r][c];
  p.translation() = Eigen::Vector3f(t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z());
  // Bullet's basis is orthonormal to float rounding; make it exactly so for Occluder.
  p.linear() = Eigen::Quaternionf(p.linear()).normalized().toRotationMatrix();
  return p;
}

}  // namespace

BlockWorld::BlockWorld(const CollisionScene& level, Settings settings)
    : _settings(std::move(settings)),
      _dispatcher(&_configuration),
      _world(&_dispatcher, &_broadphase, &_solver, &_configuration) {
  if (_settings.count < 0 || !(_settings.speed >= 0.0f) || !_settings.halfExtents.allFinite() ||
      _settings.halfExtents.minCoeff() <= 0.0f)
    throw Error("block world: need count ≥ 0, speed ≥ 0 and positive half extents");
  _world.setGravity(btVector3(0, 0, 0));
  addLevel(level);
  addBlocks(level);
}

BlockWorld::~BlockWorld() {
  for (auto& body : _bodies) _world.removeRigidBody(body.get());
  if (_level) _world.removeRigidBody(_level.get());
}

// The level's triangles as one static, elastic, frictionless body.
void BlockWorld::addLevel(const CollisionScene& level) {
  const TriangleSoup& soup = level.triangles();
  for (std::size_t i = 0; i < soup.triangleCount(); ++i) {
    const auto t = soup.triangle(i);
    _mesh.addTriangle(bt(t[0]), bt(t[1]), bt(t[2]));
  }
  if (soup.triangleCount() == 0) return;
  _levelShape = std::make_unique<btBvhTriangleMeshShape>(&_mesh, true);
  btRigidBody::btRigidBodyConstructionInfo info(0.0f, nullptr, _levelShape.get());
  info.m_restitution = 1.0f;
  info.m_friction = 0.0f;
  _level = std::make_unique<btRigidBody>(info);
  _world.addRigidBody(_level.get(), btBroadphaseProxy::StaticFilter,
                      btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
}

// The blocks at random free places (clear of the level, the keep-clear spheres and each
// other), each with a random direction at the set speed and a random spin.
void BlockWorld::addBlocks(const CollisionScene& level) {
  _boxShape = std::make_unique<btBoxShape>(bt(_settings.halfExtents));
  std::mt19937 random(_settings.seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), signedUnit(-1.0f, 1.0f);
  const float bound = _settings.halfExtents.norm();
  const Eigen::Vector3f lo = _settings.region.min + Eigen::Vector3f::Constant(bound);
  const Eigen::Vector3f hi = _settings.region.max - Eigen::Vector3f::Constant(bound);
  if (_settings.count > 0 && (hi - lo).minCoeff() < 0.0f)
    throw Error("block world: the region is smaller than a block");
  for (int b = 0; b < _settings.count; ++b) {
    Eigen::Vector3f at;
    for (int attempt = 0;; ++attempt) {
      if (attempt > 10000) throw Error("block world: no free place for a block in the region");
      at = lo + Eigen::Vector3f(unit(random), unit(random), unit(random)).cwiseProduct(hi - lo);
      if (level.sphereOverlaps(at, bound)) continue;
      bool ok = true;
      for (const Sphere& s : _settings.keepClear)
        ok = ok && (s.center - at).norm() > s.radius + bound;
      for (const auto& other : _bodies)
        ok = ok && (toEigen(other->getWorldTransform().getOrigin()) - at).norm() > 2.0f * bound;
      if (ok) break;
    }
    btVector3 inertia(0, 0, 0);
    _boxShape->calculateLocalInertia(1.0f, inertia);
    btTransform transform;
    transform.setIdentity();
    transform.setOrigin(bt(at));
    _states.push_back(std::make_unique<btDefaultMotionState>(transform));
    btRigidBody::btRigidBodyConstructionInfo info(1.0f, _states.back().get(), _boxShape.get(),
                                                  inertia);
    info.m_restitution = 1.0f;
    info.m_friction = 0.0f;
    info.m_linearDamping = 0.0f;
    info.m_angularDamping = 0.0f;
    auto body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);
    Eigen::Vector3f direction;
    do direction = Eigen::Vector3f(signedUnit(random), signedUnit(random), signedUnit(random));
    while (direction.norm() < 0.1f || direction.norm() > 1.0f);
    body->setLinearVelocity(bt(direction.normalized() * _settings.speed));
    body->setAngularVelocity(btVector3(signedUnit(random), signedUnit(random), signedUnit(random)));
    _world.addRigidBody(body.get(), kBlockGroup, btBroadphaseProxy::AllFilter);
    _bodies.push_back(std::move(body));
  }
}

void BlockWorld::step(double dt) {
  _world.stepSimulation(static_cast<btScalar>(dt), 4, static_cast<btScalar>(1.0 / 120.0));
  for (auto& body : _bodies) {
    Eigen::Vector3f v = toEigen(body->getLinearVelocity());
    const Eigen::Vector3f p = toEigen(body->getWorldTransform().getOrigin());
    for (int k = 0; k < 3; ++k) {
      if (p[k] < _settings.region.min[k] && v[k] < 0.0f) v[k] = -v[k];
      if (p[k] > _settings.region.max[k] && v[k] > 0.0f) v[k] = -v[k];
    }
    if (v.norm() > 1e-4f) v *= _settings.speed / v.norm();
    body->setLinearVelocity(bt(v));
  }
}

std::vector<Occluder> BlockWorld::occluders(float margin) const {
  std::vector<Occluder> boxes;
  for (const auto& body : _bodies)
    boxes.push_back(Occluder::box(grownHalfExtents(_settings.halfExtents, margin),
                                  pose(body->getWorldTransform())));
  return boxes;
}

std::vector<Sphere> BlockWorld::boundingSpheres(float margin) const {
  std::vector<Sphere> spheres;
  for (const auto& body : _bodies)
    spheres.push_back(
        {toEigen(body->getWorldTransform().getOrigin()), _settings.halfExtents.norm() + margin});
  return spheres;
}

float BlockWorld::distance(const Eigen::Vector3f& p) const {
  float best = std::numeric_limits<float>::infinity();
  for (const auto& body : _bodies) {
    const btVector3 local = body->getWorldTransform().invXform(bt(p));
    const Eigen::Vector3f outside =
        (toEigen(local).cwiseAbs() - _settings.halfExtents).cwiseMax(0.0f);
    best = std::min(best, outside.norm());
  }
  return best;
}

bool BlockWorld::blocksRay(const Eigen::Vector3f& from, const Eigen::Vector3f& to) const {
  if (_bodies.empty() || (to - from).norm() < 1e-6f) return false;
  btCollisionWorld::ClosestRayResultCallback hit(bt(from), bt(to));
  hit.m_collisionFilterGroup = btBroadphaseProxy::AllFilter;
  hit.m_collisionFilterMask = kBlockGroup;
  _world.rayTest(bt(from), bt(to), hit);
  return hit.hasHit();
}

}  // namespace camctl::scenarios
