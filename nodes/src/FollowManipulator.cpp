#include "osgCamCtl/FollowManipulator.h"

#include <osg/Geode>
#include <osg/Math>
#include <osg/Quat>
#include <osg/ShapeDrawable>
#include <osgGA/GUIActionAdapter>
#include <osgGA/GUIEventAdapter>

#include <algorithm>
#include <cmath>

#include "ManipulatorView.h"
#include "camctl/Error.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/RoadmapNode.h"

namespace osgCamCtl {

using manipulator::finite;
using manipulator::worldCenter;

namespace {

const osg::Vec3d kUp(0.0, 0.0, 1.0);

Eigen::Vector3f eigen(const osg::Vec3d& v) {
  return toEigen(osg::Vec3f(v));
}
osg::Vec3d osgd(const Eigen::Vector3f& v) {
  return osg::Vec3d(toOsg(v));
}

// The avatar's keys, as bits of FollowManipulator::_avatarKeys.
enum AvatarKey : unsigned { Forward = 1, Back = 2, Left = 4, Right = 8, Up = 16, Down = 32 };

unsigned avatarKey(int key) {
  switch (key) {
    case 'w':
    case 'W':
      return Forward;
    case 's':
    case 'S':
      return Back;
    case 'a':
    case 'A':
      return Left;
    case 'd':
    case 'D':
      return Right;
    case ' ':
      return Up;
    case 'c':
    case 'C':
      return Down;
    default:
      return 0;
  }
}

osg::ref_ptr<osg::MatrixTransform> makeAvatar(float radius) {
  osg::ref_ptr<osg::Geode> ball = new osg::Geode;
  auto* shape = new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), radius));
  shape->setColor({0.95f, 0.55f, 0.1f, 1.0f});
  ball->addDrawable(shape);
  osg::ref_ptr<osg::MatrixTransform> avatar = new osg::MatrixTransform;
  avatar->setName("FollowManipulator avatar");
  avatar->addChild(ball);
  return avatar;
}

}  // namespace

FollowManipulator::FollowManipulator()
    : PlannedCameraManipulator("FollowManipulator", kDefaultMaxSpeed, kDefaultTurnRate,
                               kDefaultCameraRadius),
      _avatar(makeAvatar(kDefaultAvatarRadius)) {}

FollowManipulator::FollowManipulator(std::shared_ptr<const camctl::Roadmap> roadmap,
                                     std::shared_ptr<const camctl::CollisionScene> scene,
                                     camctl::OcclusionMapSource* maps)
    : FollowManipulator() {
  setRoadmap(std::move(roadmap), std::move(scene), maps);
}

FollowManipulator::FollowManipulator(RoadmapNode* roadmap, camctl::OcclusionMapSource* maps)
    : FollowManipulator() {
  if (!roadmap) throw camctl::Error("FollowManipulator: the roadmap node is null");
  _roadmapNode = roadmap;
  _maps = maps;
  _mapsHolder = dynamic_cast<osg::Referenced*>(maps);
}

FollowManipulator::FollowManipulator(const FollowManipulator& other, const osg::CopyOp& copyop)
    : osg::Object(other, copyop),
      osg::Callback(other, copyop),
      PlannedCameraManipulator(other, copyop),
      _distance(other._distance),
      _elevation(other._elevation),
      _jumpThreshold(other._jumpThreshold),
      _riskPrediction(other._riskPrediction),
      _riskLookahead(other._riskLookahead),
      _riskThreshold(other._riskThreshold),
      _roadmap(other._roadmap),
      _scene(other._scene),
      _maps(other._maps),
      _mapsHolder(other._mapsHolder),
      _tracked(other._tracked),
      _avatar(makeAvatar(kDefaultAvatarRadius)),
      _avatarSpeed(other._avatarSpeed),
      _heading(other._heading) {}

FollowManipulator::~FollowManipulator() = default;

// --- connections -----------------------------------------------------------------------

void FollowManipulator::setRoadmap(std::shared_ptr<const camctl::Roadmap> roadmap,
                                   std::shared_ptr<const camctl::CollisionScene> scene,
                                   camctl::OcclusionMapSource* maps) {
  if (!roadmap) throw camctl::Error("FollowManipulator: the roadmap is null");
  if (roadmap->sphereCount() == 0) throw camctl::Error("FollowManipulator: the roadmap is empty");
  if (!scene) throw camctl::Error("FollowManipulator: the collision scene is null");
  _planner.reset();
  _riskPredictor.reset();
  _roadmap = std::move(roadmap);
  _scene = std::move(scene);
  _maps = maps;
  _mapsHolder = dynamic_cast<osg::Referenced*>(maps);
  _mode = Direct;
  _initialized = false;
}

void FollowManipulator::setTrackedNode(osg::Node* node) {
  if (!node) throw camctl::Error("FollowManipulator: the tracked node is null");
  osg::ref_ptr<osg::Node> current;
  if (_tracked.lock(current) && current.get() == node) return;
  _tracked = node;
  _targetValid = false;
  _velocity = osg::Vec3d();
  if (_initialized) requestTransition();
}

camctl::DynamicPlanner& FollowManipulator::planner() {
  if (!_planner) {
    camctl::PlannerSettings planning;
    planning.cameraRadius = getCameraRadius();
    camctl::DynamicPlanner::Settings dynamic;
    dynamic.maxSpeed = static_cast<float>(getMaxSpeed());
    auto planner = std::make_unique<camctl::DynamicPlanner>(_roadmap, planning, _maps, dynamic);
    // The straight-move test samples a quarter of the mean free sphere radius apart.
    const camctl::CoarsePlanner& coarse = planner->transitionPlanner().coarsePlanner();
    double sum = 0.0;
    std::size_t count = 0;
    const auto spheres = coarse.freeRoadmap().spheres();
    for (std::size_t i = 0; i < spheres.size(); ++i)
      if (coarse.usable(static_cast<std::uint32_t>(i))) {
        sum += spheres[i].radius;
        ++count;
      }
    if (count == 0)
      throw camctl::Error("FollowManipulator: no roadmap sphere is larger than the camera radius");
    _sampleSpacing = std::max(1e-3f, static_cast<float>(0.25 * sum / count));
    _riskPredictor = std::make_unique<camctl::RiskPredictor>(_roadmap);
    _planner = std::move(planner);
    _mode = Direct;
  }
  return *_planner;
}

// --- settings --------------------------------------------------------------------------

void FollowManipulator::setFollowDistance(double distance) {
  if (!(std::isfinite(distance) && distance > 0.0)) badSetting("distance", distance, "must be > 0");
  _distance = distance;
}

void FollowManipulator::setElevation(double radians) {
  if (!(std::isfinite(radians) && std::abs(radians) < osg::PI_2))
    badSetting("elevation", radians, "must be in (-pi/2, pi/2) radians");
  _elevation = radians;
}

void FollowManipulator::motionSettingChanged(MotionSetting setting, bool changed) {
  if (!changed || !_planner) return;
  // A new speed reaches the planner's next switch point (eq. 6) without losing its path;
  // a new camera radius changes the free roadmap, so the planner is rebuilt.
  if (setting == MaxSpeed) _planner->setMaxSpeed(static_cast<float>(getMaxSpeed()));
  if (setting == CameraRadius) _planner.reset();
}

void FollowManipulator::setAvatarSpeed(double speed) {
  if (!(std::isfinite(speed) && speed > 0.0)) badSetting("avatar speed", speed, "must be > 0");
  _avatarSpeed = speed;
}

void FollowManipulator::setJumpThreshold(double threshold) {
  if (!(std::isfinite(threshold) && threshold > 0.0))
    badSetting("jump threshold", threshold, "must be > 0");
  _jumpThreshold = threshold;
}

void FollowManipulator::setRiskLookahead(float seconds) {
  if (!(std::isfinite(seconds) && seconds >= 0.0f))
    badSetting("risk c", seconds, "must be >= 0 (seconds)");
  _riskLookahead = seconds;
}

void FollowManipulator::setRiskThreshold(float p) {
  if (!(std::isfinite(p) && p > 0.0f && p <= 1.0f))
    badSetting("risk threshold p_p", p, "must be in (0, 1]");
  _riskThreshold = p;
}

// --- the local model and the motion ----------------------------------------------------

osg::Vec3d FollowManipulator::desiredEye(const osg::Vec3d& target, const osg::Vec3d& heading,
                                         bool* occluded) const {
  // ch. 3 §4.2: the ray-cast camera, at a fixed distance and angle behind the avatar.
  const osg::Vec3d back =
      -heading * (std::cos(_elevation) * _distance) + kUp * (std::sin(_elevation) * _distance);
  osg::Vec3d eye = target + back;
  bool blocked = false;
  if (_scene) {
    const camctl::RayHit hit = _scene->closestHit(eigen(target), eigen(eye));
    if (hit.hit) {
      // Teleported in front of the nearest occluder, the camera radius away from its plane
      // (pulled back along the ray by radius / cos of the incidence angle, at most 5 radii).
      const osg::Vec3d direction = back / _distance;
      const double cosine = std::max(
          0.2, std::abs(direction * osg::Vec3d(hit.normal.x(), hit.normal.y(), hit.normal.z())));
      const double length = std::max(
          0.0, _distance * hit.fraction - static_cast<double>(getCameraRadius()) / cosine - 1e-3);
      eye = target + back * (length / _distance);
      blocked = true;
    }
  }
  if (occluded) *occluded = blocked;
  return eye;
}

bool FollowManipulator::straightClear(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const {
  if (_scene->anyHit(a, b)) return false;
  const camctl::TransitionPlanner& free = _planner->transitionPlanner();
  const int steps = static_cast<int>(std::ceil((b - a).norm() / _sampleSpacing));
  for (int i = 1; i <= steps; ++i)
    if (!free.inside(a + (b - a) * (static_cast<float>(i) / static_cast<float>(steps))))
      return false;
  return free.inside(b);
}

void FollowManipulator::enterPlanned(const Eigen::Vector3f& end, const Eigen::Vector3f& focus) {
  // ch. 3 §3.4 / §4.2: the global planner bridges the local model's discontinuity, from
  // the camera to the desired position, looking at the avatar.
  _planner->start(eigen(_eye), end, focus);
  _mode = Planned;
  ++_plannedTransitions;
}

void FollowManipulator::advance(double time) {
  const double dt = _timeValid ? std::max(0.0, time - _time) : 0.0;
  _time = time;
  _timeValid = true;
  if (!connected()) return;
  if (_parked) {
    if (_tracked.valid() || _avatarKeys) {
      _parked = false;
      requestTransition();  // from the view it was switched in with, no jump
    } else {
      followed(0.0);  // placed, not moved
      return;
    }
  }
  const osg::ref_ptr<osg::Node> node = followed(dt);
  const osg::Vec3d target = worldCenter(*node);
  if (!finite(target)) return;  // a node without bounds
  camctl::DynamicPlanner& dynamic = planner();
  const camctl::TransitionPlanner& free = dynamic.transitionPlanner();

  // The avatar's velocity by finite differences; the heading is its horizontal direction
  // (kept while the avatar stands still).
  if (_targetValid && dt > 0.0) _velocity = (target - _target) / dt;
  if (!_targetValid) _velocity = osg::Vec3d();
  _target = target;
  _targetValid = true;
  osg::Vec3d horizontal(_velocity.x(), _velocity.y(), 0.0);
  if (horizontal.length() > 1e-3) _heading = horizontal / horizontal.length();
  // The avatar turns on the spot too: the camera swings round behind it.
  if (node == _avatar) _heading = {-std::sin(_avatarHeading), std::cos(_avatarHeading), 0.0};

  // ch. 3 §3.4, Fig. 14: align the heading with the projected risk direction.
  _risk.reset();
  if (_riskPrediction && _initialized && _velocity.length() > 1e-3) {
    camctl::RiskSettings settings;
    settings.c = _riskLookahead;
    settings.threshold = _riskThreshold;
    _risk = _riskPredictor->predict(eigen(target), eigen(_velocity), eigen(_eye), settings);
    if (_risk) {
      const osg::Vec3d risk(_risk->direction.x(), _risk->direction.y(), 0.0);
      if (risk.length() > 1e-3) _heading = risk / risk.length();
    }
  }

  const osg::Vec3d previousDesired = _desired;
  _desired = desiredEye(target, _heading, &_desiredOccluded);
  const Eigen::Vector3f end =
      free.coarsePlanner().locate(eigen(_desired), "desired camera").position;
  const Eigen::Vector3f focus = eigen(target);

  if (!_initialized) {
    // The first frame places the camera at the local model's position (in the free space).
    _eye = osgd(end);
    setLook(target - _eye);
    _initialized = true;
    _transitionRequested = false;
    _mode = Direct;
    return;
  }

  const Eigen::Vector3f eye = eigen(_eye);
  const float step = static_cast<float>(getMaxSpeed() * dt);
  const bool jumped = (_desired - previousDesired).length() > _jumpThreshold;
  if (_transitionRequested) {
    _transitionRequested = false;
    enterPlanned(end, focus);
  } else if (_mode == Direct && (jumped || !straightClear(eye, end))) {
    enterPlanned(end, focus);
  } else if (_mode == Planned && (end - eye).norm() <= 0.5 * _jumpThreshold &&
             straightClear(eye, end)) {
    _mode = Direct;  // caught up: the local model takes over again
  }

  if (_mode == Direct) {
    // Chase the desired position in a straight line at no more than the maximum speed.
    Eigen::Vector3f delta = end - eye;
    if (delta.norm() > step) delta *= step / delta.norm();
    const Eigen::Vector3f next = eye + delta;
    if (free.inside(next) && !_scene->anyHit(eye, next))
      _eye = osgd(next);
    else
      enterPlanned(end, focus);
  }
  if (_mode == Planned) {
    dynamic.setTargets(end, focus);
    _eye = osgd(dynamic.advance(step));
  }
  turnToward(target, dt);
  clearError();
}

// --- osgGA::CameraManipulator ----------------------------------------------------------

void FollowManipulator::placed(bool home) {
  _mode = Direct;
  if (home) {
    _initialized = false;
    _parked = false;
    return;
  }
  // Placed from outside: the eye is where it was put, and it stays there while the camera
  // follows its own avatar and nothing drives it.
  _initialized = true;
  _parked = !_tracked.valid();
  const osg::Vec3d horizontal(_look.x(), _look.y(), 0.0);
  if (horizontal.length() > 1e-6) _heading = horizontal / horizontal.length();
}

bool FollowManipulator::connected() {
  if (_roadmap && _scene) return true;
  if (!_roadmapNode) return false;
  if (!_roadmapNode->getRoadmap() || !_roadmapNode->getCollision())
    throw camctl::Error("FollowManipulator: the roadmap node has no " +
                        std::string(_roadmapNode->getRoadmap()
                                        ? "collision scene (not the scene it was built "
                                          "from, or not given to the viewer yet)"
                                        : "roadmap"));
  setRoadmap(_roadmapNode->getRoadmap(), _roadmapNode->getCollision(), _maps);
  return true;
}

// --- the keyboard avatar ---------------------------------------------------------------

osg::ref_ptr<osg::Node> FollowManipulator::followed(double dt) {
  osg::ref_ptr<osg::Node> tracked;
  if (_tracked.lock(tracked)) return tracked;
  if (!_avatarPlaced) {
    // In the free roadmap, nearest to what the switched-in camera looks at, else to the
    // centre of the scene (or of the roadmap).
    const osg::Vec3d centre = _parked         ? _eye + _look * _distance
                              : _node.valid() ? osg::Vec3d(_node->getBound().center())
                                              : osgd(_roadmap->bounds().center());
    const Eigen::Vector3f start =
        planner().transitionPlanner().coarsePlanner().locate(eigen(centre), "avatar").position;
    _avatar->setMatrix(osg::Matrixd::translate(osgd(start)));
    _avatarPlaced = true;
  }
  moveAvatar(dt);
  return _avatar;
}

void FollowManipulator::moveAvatar(double dt) {
  const auto held = [this](unsigned key) { return (_avatarKeys & key) ? 1.0 : 0.0; };
  _avatarHeading += (held(Left) - held(Right)) * kDefaultAvatarTurnRate * dt;
  const osg::Vec3d forward(-std::sin(_avatarHeading), std::cos(_avatarHeading), 0.0);
  const osg::Vec3d step = (forward * (held(Forward) - held(Back)) + kUp * (held(Up) - held(Down))) *
                          (_avatarSpeed * dt);
  osg::Vec3d position = _avatar->getMatrix().getTrans();
  const auto free = [&](const osg::Vec3d& to) {
    return !_scene->anyHit(eigen(position), eigen(to)) &&
           !_scene->sphereOverlaps(eigen(to), kDefaultAvatarRadius);
  };
  if (step.length2() == 0.0) return;
  if (free(position + step)) {
    position += step;
  } else {
    // Blocked: slide along the wall, one axis at a time.
    for (int axis = 0; axis < 3; ++axis) {
      osg::Vec3d part;
      part[axis] = step[axis];
      if (part.length2() > 0.0 && free(position + part)) position += part;
    }
  }
  _avatar->setMatrix(osg::Matrixd::translate(position));
}

bool FollowManipulator::handleEvent(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter&) {
  using Event = osgGA::GUIEventAdapter;
  const bool down = ea.getEventType() == Event::KEYDOWN;
  if ((!down && ea.getEventType() != Event::KEYUP) || _tracked.valid()) return false;
  const unsigned key = avatarKey(ea.getKey());
  if (!key) return false;
  _avatarKeys = down ? (_avatarKeys | key) : (_avatarKeys & ~key);
  return true;
}

void FollowManipulator::addUsage(osg::ApplicationUsage& usage) const {
  const std::string name(className());
  usage.addKeyboardMouseBinding(name + ": W / S", "Avatar forward / back (no tracked node)");
  usage.addKeyboardMouseBinding(name + ": A / D", "Avatar turns left / right");
  usage.addKeyboardMouseBinding(name + ": Space / C", "Avatar up / down");
}

}  // namespace osgCamCtl
