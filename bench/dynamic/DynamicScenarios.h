#pragma once
// The dynamic scenarios of thesis ch. 3 §4 (Fig. 16–19), shared by bench_dynamic and the
// scenario tests in tests/dynamic: real Bullet worlds, the real DynamicPlanner and
// FollowManipulator, frame by frame with a fixed simulation step and real time passing
// between frames (so the planning thread of §3.1 runs while the camera moves).
//  - BlockWorld: randomly moving blocks driven by Bullet dynamics (btDiscreteDynamicsWorld,
//    zero gravity, elastic contacts with the static level and each other), Fig. 16.
//  - runCrossing(): a DynamicPlanner transition through the blocks (or past a door that
//    closes mid-transition, Fig. 17) against the same transition planned once. The planner
//    gets the blocks as Bullet boxes (camctl::Occluder at the bodies' world transforms):
//    their bounding spheres for the roadmap side of §3.2, the exact boxes for the ray-cast
//    occlusion maps of its refinement ("Extended Path Smoothing"); CrossingSpec::maps
//    switches to bounding-sphere maps or no maps for comparison.
//  - runDash(): an avatar dashing along a route; the follow camera (§4.2, Fig. 18–19)
//    against the plain ray-cast camera (the same local model, teleporting) and the ray-cast
//    camera limited to the same maximum speed (no teleports, no planner).
// Every frame records line of sight to the focus (static level by Bullet ray cast, blocks
// by Bullet ray test) and the camera's clearance (exact distances to the triangles and to
// the block boxes).
#include <btBulletDynamicsCommon.h>
#include <osg/Geode>
#include <osg/MatrixTransform>
#include <osg/ShapeDrawable>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/DynamicOccluders.h"
#include "camctl/planning/DynamicPlanner.h"
#include "camctl/planning/Occluder.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
#include "camctl/planning/Roadmap.h"
#include "camctl/planning/TransitionPlanner.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/FollowManipulator.h"

namespace camctl::scenarios {

inline double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

inline btVector3 bt(const Eigen::Vector3f& v) {
  return btVector3(v.x(), v.y(), v.z());
}

inline Eigen::Isometry3f pose(const btTransform& t) {
  Eigen::Isometry3f p = Eigen::Isometry3f::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p.linear()(r, c) = t.getBasis()[r][c];
  p.translation() = Eigen::Vector3f(t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z());
  // Bullet's basis is orthonormal to float rounding; make it exactly so for Occluder.
  p.linear() = Eigen::Quaternionf(p.linear()).normalized().toRotationMatrix();
  return p;
}

// A box's half extents grown so that its bounding sphere grows by `margin`: by margin/√3
// per axis, which for a cube gives the bounding radius |h| + margin exactly (and at most
// that for other boxes).
inline Eigen::Vector3f grownHalfExtents(const Eigen::Vector3f& halfExtents, float margin) {
  return halfExtents + Eigen::Vector3f::Constant(margin / std::sqrt(3.0f));
}

// Boxes moving at constant speed in random directions inside `region`, bouncing off the
// static level, each other and the region's faces: Bullet rigid bodies in a dynamics world
// that also holds the level's triangles (thesis ch. 3 Fig. 16).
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

  BlockWorld(const CollisionScene& level, Settings settings)
      : _settings(std::move(settings)),
        _dispatcher(&_configuration),
        _world(&_dispatcher, &_broadphase, &_solver, &_configuration) {
    if (_settings.count < 0 || !(_settings.speed >= 0.0f) || !_settings.halfExtents.allFinite() ||
        _settings.halfExtents.minCoeff() <= 0.0f)
      throw Error("block world: need count ≥ 0, speed ≥ 0 and positive half extents");
    _world.setGravity(btVector3(0, 0, 0));
    const TriangleSoup& soup = level.triangles();
    for (std::size_t i = 0; i < soup.triangleCount(); ++i) {
      const auto t = soup.triangle(i);
      _mesh.addTriangle(bt(t[0]), bt(t[1]), bt(t[2]));
    }
    if (soup.triangleCount() > 0) {
      _levelShape = std::make_unique<btBvhTriangleMeshShape>(&_mesh, true);
      btRigidBody::btRigidBodyConstructionInfo info(0.0f, nullptr, _levelShape.get());
      info.m_restitution = 1.0f;
      info.m_friction = 0.0f;
      _level = std::make_unique<btRigidBody>(info);
      _world.addRigidBody(_level.get(), btBroadphaseProxy::StaticFilter,
                          btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    }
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
      body->setAngularVelocity(
          btVector3(signedUnit(random), signedUnit(random), signedUnit(random)));
      _world.addRigidBody(body.get(), kBlockGroup, btBroadphaseProxy::AllFilter);
      _bodies.push_back(std::move(body));
    }
  }
  ~BlockWorld() {
    for (auto& body : _bodies) _world.removeRigidBody(body.get());
    if (_level) _world.removeRigidBody(_level.get());
  }
  BlockWorld(const BlockWorld&) = delete;
  BlockWorld& operator=(const BlockWorld&) = delete;

  // One simulation step; speeds are restored afterwards (elastic, but Bullet loses a little)
  // and blocks leaving the region are turned back.
  void step(double dt) {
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

  std::size_t count() const { return _bodies.size(); }
  // The blocks as boxes at their bodies' world transforms, grown so that their bounding
  // spheres grow by `margin` (what the planner is told, §3.2).
  std::vector<Occluder> occluders(float margin = 0.0f) const {
    std::vector<Occluder> boxes;
    for (const auto& body : _bodies)
      boxes.push_back(Occluder::box(grownHalfExtents(_settings.halfExtents, margin),
                                    pose(body->getWorldTransform())));
    return boxes;
  }
  // The blocks' bounding spheres grown by `margin`.
  std::vector<Sphere> boundingSpheres(float margin = 0.0f) const {
    std::vector<Sphere> spheres;
    for (const auto& body : _bodies)
      spheres.push_back(
          {toEigen(body->getWorldTransform().getOrigin()), _settings.halfExtents.norm() + margin});
    return spheres;
  }
  // Exact distance from p to the nearest block (0 inside one).
  float distance(const Eigen::Vector3f& p) const {
    float best = std::numeric_limits<float>::infinity();
    for (const auto& body : _bodies) {
      const btVector3 local = body->getWorldTransform().invXform(bt(p));
      const Eigen::Vector3f outside =
          (toEigen(local).cwiseAbs() - _settings.halfExtents).cwiseMax(0.0f);
      best = std::min(best, outside.norm());
    }
    return best;
  }
  // A Bullet ray test against the blocks only.
  bool blocksRay(const Eigen::Vector3f& from, const Eigen::Vector3f& to) const {
    if (_bodies.empty() || (to - from).norm() < 1e-6f) return false;
    btCollisionWorld::ClosestRayResultCallback hit(bt(from), bt(to));
    hit.m_collisionFilterGroup = btBroadphaseProxy::AllFilter;
    hit.m_collisionFilterMask = kBlockGroup;
    _world.rayTest(bt(from), bt(to), hit);
    return hit.hasHit();
  }

 private:
  static Eigen::Vector3f toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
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

// A box that slides from `open` to `closed` between two times (Fig. 17's door).
struct Door {
  Eigen::Vector3f open = Eigen::Vector3f::Zero(), closed = Eigen::Vector3f::Zero();
  Eigen::Vector3f halfExtents = Eigen::Vector3f::Constant(0.5f);
  double closeFrom = 0.0, closeTo = 1.0;  // seconds
  Eigen::Vector3f center(double time) const {
    const double k = std::clamp((time - closeFrom) / std::max(1e-9, closeTo - closeFrom), 0.0, 1.0);
    return open + static_cast<float>(k) * (closed - open);
  }
  Sphere bound(double time, float margin = 0.0f) const {
    return {center(time), halfExtents.norm() + margin};
  }
  // The door as a box grown like BlockWorld::occluders().
  Occluder occluder(double time, float margin = 0.0f) const {
    Eigen::Isometry3f p = Eigen::Isometry3f::Identity();
    p.translation() = center(time);
    return Occluder::box(grownHalfExtents(halfExtents, margin), p);
  }
  float distance(const Eigen::Vector3f& p, double time) const {
    return ((p - center(time)).cwiseAbs() - halfExtents).cwiseMax(0.0f).norm();
  }
  bool blocksRay(const Eigen::Vector3f& a, const Eigen::Vector3f& b, double time) const {
    // Slab test against the axis-aligned box.
    const Eigen::Vector3f lo = center(time) - halfExtents, hi = center(time) + halfExtents;
    float t0 = 0.0f, t1 = 1.0f;
    for (int k = 0; k < 3; ++k) {
      const float d = b[k] - a[k];
      if (std::abs(d) < 1e-9f) {
        if (a[k] < lo[k] || a[k] > hi[k]) return false;
        continue;
      }
      float u0 = (lo[k] - a[k]) / d, u1 = (hi[k] - a[k]) / d;
      if (u0 > u1) std::swap(u0, u1);
      t0 = std::max(t0, u0);
      t1 = std::min(t1, u1);
      if (t0 > t1) return false;
    }
    return true;
  }
};

// What one camera did in a scenario.
struct CameraRecord {
  std::string name;
  int frames = 0;
  int occluded = 0;    // frames the focus was hidden (level or moving occluders)
  int collisions = 0;  // frames the camera was closer than its radius to anything
  int jumps = 0;       // frames the camera moved more than maxSpeed·dt
  double maxStep = 0.0;
  float minClearance = std::numeric_limits<float>::infinity();
  double occludedShare() const { return frames ? static_cast<double>(occluded) / frames : 0.0; }
};

struct ScenarioResult {
  std::vector<CameraRecord> cameras;
  std::vector<DynamicPlanner::PlanTiming> plans;  // the planner's searches
  double followCpuMsPerFrame = 0.0;      // runDash: local model + planner thread CPU per frame
  double followMainCpuMsPerFrame = 0.0;  // runDash: the main thread's share of it
  double occluderUpdateMs = 0.0;         // per occluder per frame (DynamicOccluders::update)
  std::size_t occluders = 0;
  std::size_t holds = 0;  // steps refused because an occluder moved onto the path
  bool arrived = false;   // the transition reached its end
  bool blocked = false;   // the last search found no route past the occluders
  PlanStatus status = PlanStatus::Complete;
  std::size_t plannedTransitions = 0;  // runDash: planner takeovers of the follow camera
  Eigen::Vector3f finalCamera = Eigen::Vector3f::Zero();
  std::vector<Eigen::Vector3f> trail;  // the planner camera's positions
  std::string error;
};

// A scene as the scenarios need it.
struct Level {
  std::shared_ptr<const CollisionScene> scene;
  std::shared_ptr<const Roadmap> roadmap;
};

inline void recordFrame(CameraRecord& r, const Eigen::Vector3f& eye,
                        const Eigen::Vector3f& previous, bool first, bool occluded, float clearance,
                        float cameraRadius, double maxStep) {
  ++r.frames;
  if (occluded) ++r.occluded;
  r.minClearance = std::min(r.minClearance, clearance);
  if (clearance < cameraRadius - 1e-3f) ++r.collisions;
  if (!first) {
    const double step = (eye - previous).norm();
    r.maxStep = std::max(r.maxStep, step);
    if (step > maxStep * (1.0 + 1e-3) + 1e-6) ++r.jumps;
  }
}

struct CrossingSpec {
  Eigen::Vector3f start = Eigen::Vector3f::Zero(), end = Eigen::Vector3f::Zero(),
                  focus = Eigen::Vector3f::Zero();
  float speed = 4.0f;  // camera max speed
  float cameraRadius = 0.2f;
  float alpha = -1.0f;  // eq. 1 (negative: automatic)
  // Moving blocks (count 0: none) and/or a door.
  BlockWorld::Settings blocks;
  std::optional<Door> door;
  // Standing occluders of any shape (e.g. the U-shaped block of Fig. 12), given exactly;
  // line of sight and clearance are exact (see shapeDistance()).
  std::vector<Occluder> shapes;
  float occluderMargin = 0.3f;  // added to the bounding spheres the planner gets
  // What the planner's ray-cast occlusion maps see of the occluders: the exact (grown)
  // boxes, their bounding spheres (the boxes' bounding spheres are then the occluders), or
  // no maps at all (no refinement).
  enum class Maps { ExactShapes, BoundingSpheres, None };
  Maps maps = Maps::ExactShapes;
  double frame = 1.0 / 30.0;
  double maxSeconds = 30.0;  // simulation time limit
  double pace = 0.003;       // wall seconds slept per frame (the planner thread runs)
  bool baseline = true;      // also fly the path planned once, blind to the occluders
};

// Distance from p to an occluder's shape (0 inside): exact for spheres, boxes and compounds
// of them; the distance to the bounding sphere (a lower bound) for other shapes.
inline float shapeDistance(const Occluder& o, const Eigen::Vector3f& p) {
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

// A DynamicPlanner transition past moving occluders (Fig. 16, 17). Cameras: "dynamic
// planner" and "planned once" (the initial path without occluders, flown at the same speed).
inline ScenarioResult runCrossing(const Level& level, const CrossingSpec& spec) {
  ScenarioResult result;
  CrossingSpec s = spec;
  if (s.blocks.count > 0) {
    s.blocks.keepClear.push_back({s.start, 1.0f + s.blocks.halfExtents.norm()});
    s.blocks.keepClear.push_back({s.end, 1.0f + s.blocks.halfExtents.norm()});
  }
  BlockWorld blocks(*level.scene, s.blocks);
  PlannerSettings planning;
  planning.cameraRadius = s.cameraRadius;
  planning.alpha = s.alpha;
  DynamicPlanner::Settings dynamic;
  dynamic.maxSpeed = s.speed;
  // The planner's occlusion maps, ray cast on the level (Bullet for each ray).
  RayCastOcclusionMapSource maps(*level.scene);
  DynamicPlanner planner(level.roadmap, planning,
                         s.maps == CrossingSpec::Maps::None ? nullptr : &maps, dynamic);
  // The same incremental update the planning thread makes, timed on the main thread.
  DynamicOccluders measured(planner.transitionPlanner().coarsePlanner().freeRoadmap(),
                            s.cameraRadius);

  auto occluders = [&](double time) {
    std::vector<Occluder> o = blocks.occluders(s.occluderMargin);
    if (s.door) o.push_back(s.door->occluder(time, s.occluderMargin));
    o.insert(o.end(), s.shapes.begin(), s.shapes.end());
    if (s.maps == CrossingSpec::Maps::BoundingSpheres)
      for (Occluder& shape : o) shape = Occluder::sphere(shape.boundingSphere());
    return o;
  };
  auto clearance = [&](const Eigen::Vector3f& p, double time) {
    float c = std::min(level.scene->distance(p), blocks.distance(p));
    if (s.door) c = std::min(c, s.door->distance(p, time));
    for (const Occluder& shape : s.shapes) c = std::min(c, shapeDistance(shape, p));
    return c;
  };
  auto hidden = [&](const Eigen::Vector3f& p, double time) {
    if (level.scene->anyHit(p, s.focus) || blocks.blocksRay(p, s.focus) ||
        (s.door && s.door->blocksRay(p, s.focus, time)))
      return true;
    for (const Occluder& shape : s.shapes)
      if (shape.blocks(p, s.focus)) return true;
    return false;
  };

  TransitionPath once;
  if (s.baseline) once = planner.transitionPlanner().plan({s.start, s.end, s.focus}).path;
  planner.setOccluders(occluders(0.0));
  planner.start(s.start, s.end, s.focus);
  if (!planner.waitForPlans(1, std::chrono::seconds(60))) {
    result.error = "no initial path within 60 s";
    return result;
  }
  CameraRecord dyn{"dynamic planner"}, blind{"planned once (blind)"};
  Eigen::Vector3f previous = planner.advance(0.0f), previousBlind = s.start;
  double updateMs = 0.0;
  std::size_t updates = 0;
  const double maxStep = s.speed * s.frame;
  int frames = 0;
  for (double time = 0.0; time <= s.maxSeconds; time += s.frame, ++frames) {
    if (frames > 0) blocks.step(s.frame);
    const std::vector<Occluder> o = occluders(time);
    const std::vector<Sphere> spheres = boundingSpheres(o);
    const double t0 = threadCpuMs();
    measured.update(spheres);
    updateMs += threadCpuMs() - t0;
    updates += o.size();
    planner.setOccluders(o);
    const Eigen::Vector3f p = frames == 0 ? previous : planner.advance(static_cast<float>(maxStep));
    recordFrame(dyn, p, previous, frames == 0, hidden(p, time), clearance(p, time), s.cameraRadius,
                maxStep);
    result.trail.push_back(p);
    previous = p;
    if (s.baseline) {
      const Eigen::Vector3f q = once.position(static_cast<float>(frames * maxStep));
      recordFrame(blind, q, previousBlind, frames == 0, hidden(q, time), clearance(q, time),
                  s.cameraRadius, maxStep);
      previousBlind = q;
    }
    const DynamicPlanner::Status status = planner.status();
    if (status.arrived && (!s.baseline || frames * maxStep >= once.length())) break;
    if (s.pace > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(s.pace));
  }
  const DynamicPlanner::Status status = planner.status();
  result.cameras.push_back(dyn);
  if (s.baseline) result.cameras.push_back(blind);
  result.plans = planner.timings();
  result.occluders = blocks.count() + (s.door ? 1 : 0) + s.shapes.size();
  result.occluderUpdateMs = updates ? updateMs / static_cast<double>(updates) : 0.0;
  result.holds = status.holds;
  result.arrived = status.arrived;
  result.blocked = status.blocked;
  result.status = status.plan;
  result.error = status.error;
  result.finalCamera = previous;
  return result;
}

// An avatar (a small box under a MatrixTransform) moving along a polyline at constant speed.
class RouteAvatar {
 public:
  RouteAvatar(std::vector<Eigen::Vector3f> route, double speed)
      : _route(std::move(route)), _speed(speed), _transform(new osg::MatrixTransform) {
    if (_route.size() < 2 || !(speed > 0.0))
      throw Error("avatar: need two route points, speed > 0");
    osg::ref_ptr<osg::Geode> body = new osg::Geode;
    body->addDrawable(new osg::ShapeDrawable(new osg::Box({0, 0, 0}, 0.3f)));
    _transform->addChild(body.get());
    moveTo(0.0);
  }
  osg::MatrixTransform* node() const { return _transform.get(); }
  double duration() const {
    double sum = 0.0;
    for (std::size_t i = 1; i < _route.size(); ++i) sum += (_route[i] - _route[i - 1]).norm();
    return sum / _speed;
  }
  Eigen::Vector3f at(double time) const {
    double s = std::max(0.0, time) * _speed;
    for (std::size_t i = 1; i < _route.size(); ++i) {
      const double piece = (_route[i] - _route[i - 1]).norm();
      if (s <= piece)
        return _route[i - 1] + (_route[i] - _route[i - 1]) * static_cast<float>(s / piece);
      s -= piece;
    }
    return _route.back();
  }
  void moveTo(double time) {
    const Eigen::Vector3f p = at(time);
    _transform->setMatrix(osg::Matrixd::translate(p.x(), p.y(), p.z()));
  }

 private:
  std::vector<Eigen::Vector3f> _route;
  double _speed;
  osg::ref_ptr<osg::MatrixTransform> _transform;
};

struct DashSpec {
  std::vector<Eigen::Vector3f> route;
  double avatarSpeed = 5.0;
  double cameraSpeed = 8.0;
  float cameraRadius = 0.2f;
  double followDistance = 3.0, elevation = 0.3, jumpThreshold = 0.8;
  bool riskPrediction = false;
  double frame = 1.0 / 30.0;
  double settle = 1.5;  // seconds after the avatar stopped
  double pace = 0.003;
};

// The follow camera (§4.2) against the plain ray-cast camera it is built on, and the
// ray-cast camera limited to the follow camera's speed (Fig. 18–19).
inline ScenarioResult runDash(const Level& level, const DashSpec& spec) {
  ScenarioResult result;
  RouteAvatar avatar(spec.route, spec.avatarSpeed);
  osg::ref_ptr<osgCamCtl::FollowManipulator> follow =
      new osgCamCtl::FollowManipulator(level.roadmap, level.scene);
  follow->setMaxSpeed(spec.cameraSpeed);
  follow->setCameraRadius(spec.cameraRadius);
  follow->setFollowDistance(spec.followDistance);
  follow->setElevation(spec.elevation);
  follow->setJumpThreshold(spec.jumpThreshold);
  follow->setRiskPrediction(spec.riskPrediction);
  follow->setTrackedNode(avatar.node());

  CameraRecord ours{spec.riskPrediction ? "follow camera (risk prediction)" : "follow camera"},
      rayCast{"ray-cast camera"}, limited{"ray-cast camera, speed-limited"};
  Eigen::Vector3f previous = Eigen::Vector3f::Zero(), previousRay = previous,
                  previousLimited = previous;
  const double maxStep = spec.cameraSpeed * spec.frame;
  double mainCpu = 0.0;
  const int frames = static_cast<int>((avatar.duration() + spec.settle) / spec.frame);
  for (int i = 0; i <= frames; ++i) {
    const double time = i * spec.frame;
    avatar.moveTo(time);
    const double t0 = threadCpuMs();
    follow->advance(time);
    mainCpu += threadCpuMs() - t0;
    if (!follow->getLastError().empty()) {
      result.error = follow->getLastError();
      break;
    }
    const Eigen::Vector3f target = avatar.at(time);
    const Eigen::Vector3f eye = osgCamCtl::toEigen(osg::Vec3f(follow->getEye()));
    // The plain ray-cast camera: the local model's desired eye, every frame (it teleports).
    const Eigen::Vector3f ray = osgCamCtl::toEigen(osg::Vec3f(follow->getDesiredEye()));
    // The same, chasing the desired eye in a straight line at the follow camera's speed.
    Eigen::Vector3f chase = ray;
    if (i > 0) {
      Eigen::Vector3f delta = ray - previousLimited;
      if (delta.norm() > maxStep) delta *= static_cast<float>(maxStep / delta.norm());
      chase = previousLimited + delta;
    }
    const auto hidden = [&](const Eigen::Vector3f& p) { return level.scene->anyHit(p, target); };
    recordFrame(ours, eye, previous, i == 0, hidden(eye), level.scene->distance(eye),
                spec.cameraRadius, maxStep);
    recordFrame(rayCast, ray, previousRay, i == 0, hidden(ray), level.scene->distance(ray),
                spec.cameraRadius, maxStep);
    recordFrame(limited, chase, previousLimited, i == 0, hidden(chase),
                level.scene->distance(chase), spec.cameraRadius, maxStep);
    previous = eye, previousRay = ray, previousLimited = chase;
    if (spec.pace > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(spec.pace));
  }
  result.cameras = {ours, rayCast, limited};
  result.plannedTransitions = follow->getPlannedTransitions();
  if (const DynamicPlanner* planner = follow->getDynamicPlanner()) {
    result.plans = planner->timings();
    const DynamicPlanner::Status status = planner->status();
    if (result.error.empty()) result.error = status.error;
    const double n = std::max(1, ours.frames);
    result.followMainCpuMsPerFrame = mainCpu / n;
    result.followCpuMsPerFrame = (mainCpu + status.totalPlanCpuMs) / n;
  }
  return result;
}

// Median and 99th percentile (nearest rank) of the searches' wall-clock latency.
inline std::pair<double, double> latency(const std::vector<DynamicPlanner::PlanTiming>& plans,
                                         bool cpu = false) {
  if (plans.empty()) return {0.0, 0.0};
  std::vector<double> ms;
  for (const auto& p : plans) ms.push_back(cpu ? p.cpuMs : p.wallMs);
  std::sort(ms.begin(), ms.end());
  const auto rank = [&](double q) {
    return ms[std::min(
        ms.size() - 1,
        static_cast<std::size_t>(std::ceil(q * static_cast<double>(ms.size()))) - 1)];
  };
  return {rank(0.5), rank(0.99)};
}

}  // namespace camctl::scenarios
