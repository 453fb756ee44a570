#include "osgCamCtl/TransitionManipulator.h"

#include <osg/ComputeBoundsVisitor>
#include <osg/Quat>
#include <osgGA/GUIActionAdapter>
#include <osgGA/GUIEventAdapter>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>
#include <osgViewer/View>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ManipulatorView.h"
#include "camctl/Error.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
#include "camctl/planning/ViewpointFinder.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/RoadmapNode.h"

namespace osgCamCtl {

using manipulator::finite;
using manipulator::worldCenter;

namespace {

std::string text(const osg::Vec3d& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

}  // namespace

TransitionManipulator::TransitionManipulator()
    : PlannedCameraManipulator("TransitionManipulator", kDefaultMaxSpeed, kDefaultTurnRate,
                               camctl::PlannerSettings{}.cameraRadius) {}

TransitionManipulator::TransitionManipulator(std::shared_ptr<const camctl::Roadmap> roadmap,
                                             camctl::OcclusionMapSource* maps)
    : TransitionManipulator() {
  _connections.roadmap = std::move(roadmap);
  setOcclusionMapSource(maps);
}

TransitionManipulator::TransitionManipulator(RoadmapNode* roadmap, camctl::OcclusionMapSource* maps)
    : TransitionManipulator() {
  _roadmapNode = roadmap;
  setOcclusionMapSource(maps);
}

TransitionManipulator::TransitionManipulator(const TransitionManipulator& other,
                                             const osg::CopyOp& copyop)
    : osg::Object(other, copyop),
      osg::Callback(other, copyop),
      PlannedCameraManipulator(other, copyop),
      _settings(other._settings),
      _connections(other._connections) {}

TransitionManipulator::~TransitionManipulator() = default;

// --- roadmap and maps ------------------------------------------------------------------

void TransitionManipulator::setRoadmap(std::shared_ptr<const camctl::Roadmap> roadmap) {
  _connections.roadmap = std::move(roadmap);
  _roadmapNode = nullptr;
  invalidatePlanner();
}

void TransitionManipulator::setRoadmapNode(RoadmapNode* node) {
  _roadmapNode = node;
  _connections.roadmap = nullptr;
  invalidatePlanner();
}

std::shared_ptr<const camctl::Roadmap> TransitionManipulator::getRoadmap() const {
  return _roadmapNode ? _roadmapNode->getRoadmap() : _connections.roadmap;
}

void TransitionManipulator::setOcclusionMapSource(camctl::OcclusionMapSource* maps) {
  _connections.maps = maps;
  _connections.mapsHolder = dynamic_cast<osg::Referenced*>(maps);
  invalidatePlanner();
}

camctl::OcclusionMapSource* TransitionManipulator::getOcclusionMapSource() const {
  return _connections.maps ? _connections.maps : _collisionMaps.get();
}

void TransitionManipulator::setCollisionScene(std::shared_ptr<const camctl::CollisionScene> scene) {
  _connections.collision = std::move(scene);
  invalidatePlanner();
}

std::shared_ptr<const camctl::CollisionScene> TransitionManipulator::getCollisionScene() const {
  if (_roadmapNode && _roadmapNode->getCollision()) return _roadmapNode->getCollision();
  return _connections.collision;
}

const camctl::CollisionScene* TransitionManipulator::getNavigationScene() const {
  return getCollisionScene().get();
}

bool TransitionManipulator::isRefining() const {
  return _settings.planner.refine && (_connections.maps || getCollisionScene());
}

void TransitionManipulator::invalidatePlanner() {
  _transitionPlanner.reset();
  if (_dynamicMode) _state = Idle;  // settings changed mid-flight: stop where the camera is
  _dynamicMode = false;
  _dynamic.reset();
}

void TransitionManipulator::setOccluders(std::vector<camctl::Occluder> occluders) {
  _occluders = std::move(occluders);
  if (_dynamicMode) _dynamic->setOccluders(_occluders);
}

void TransitionManipulator::setOccluders(const std::vector<camctl::Sphere>& occluders) {
  std::vector<camctl::Occluder> shapes;
  try {
    shapes = camctl::sphereOccluders(occluders);
  } catch (const camctl::Error& e) {
    throw camctl::Error(std::string("TransitionManipulator: ").append(e.what()));
  }
  setOccluders(std::move(shapes));
}

void TransitionManipulator::enterDynamic() {
  if (!_dynamic) {
    camctl::DynamicPlanner::Settings settings;
    settings.maxSpeed = static_cast<float>(getMaxSpeed());
    planner();  // resolves the roadmap and the map source
    _dynamic = std::make_unique<camctl::DynamicPlanner>(getRoadmap(), _settings.planner,
                                                        getOcclusionMapSource(), settings);
  }
  _dynamicSpeed = getSpeed();
  _dynamic->setOccluders(_occluders);
  _dynamic->follow(std::shared_ptr<const camctl::TransitionPath>(_plan, &_plan->path),
                   static_cast<float>(_distance), toEigen(osg::Vec3f(_end)),
                   toEigen(osg::Vec3f(getFocus())));
  _dynamicMode = true;
}

void TransitionManipulator::advanceDynamic(double dt) {
  // Ease in and out on what is left of the (changing) path: accelerate up to the maximum
  // speed, brake so that the camera stops at the end.
  _dynamic->setTargets(toEigen(osg::Vec3f(_end)), toEigen(osg::Vec3f(getFocus())));
  const double remaining = _dynamic->remaining();
  const double brake = std::sqrt(2.0 * _settings.maxAcceleration * remaining);
  _dynamicSpeed = std::min({getMaxSpeed(), _dynamicSpeed + _settings.maxAcceleration * dt, brake});
  // Never stall before the end: at least a crawl while anything is left.
  const double step = std::max(_dynamicSpeed * dt, std::min(remaining, 1e-3 * getMaxSpeed() * dt));
  const osg::Vec3d before = _eye;
  const std::size_t holdsBefore = _dynamic->status().holds;
  _eye = osg::Vec3d(toOsg(_dynamic->advance(static_cast<float>(step))));
  _distance += (_eye - before).length();
  const camctl::DynamicPlanner::Status status = _dynamic->status();
  // Held in front of an occluder in this very frame: start again from rest.
  if (status.holds > holdsBefore) _dynamicSpeed = 0.0;
  if (status.arrived) {
    _state = Idle;
    _dynamicMode = false;
    _dynamicSpeed = 0.0;
  }
}

const camctl::TransitionPlanner& TransitionManipulator::planner() {
  std::shared_ptr<const camctl::Roadmap> roadmap = getRoadmap();
  if (!roadmap)
    throw camctl::Error(
        "TransitionManipulator: no roadmap to plan on (setRoadmap or setRoadmapNode)");
  // Without a source of its own: CPU maps on the collision scene.
  const std::shared_ptr<const camctl::CollisionScene> scene = getCollisionScene();
  if (!_connections.maps && scene) {
    if (!_collisionMaps || _collisionScene != scene) {
      _collisionScene = scene;
      _collisionMaps = std::make_shared<camctl::RayCastOcclusionMapSource>(*scene);
    }
  } else {
    _collisionMaps = nullptr;
    _collisionScene = nullptr;
  }
  if (!isRefining() && _settings.planner.refine && !_warnedUnrefined) {
    OSG_WARN << "TransitionManipulator: no occlusion-map source and no collision scene; "
                "transitions are planned without refinement (isRefining() is false)"
             << std::endl;
    _warnedUnrefined = true;
  }
  camctl::OcclusionMapSource* maps = getOcclusionMapSource();
  if (!_transitionPlanner || _plannedRoadmap != roadmap || _plannedMaps != maps) {
    _transitionPlanner =
        std::make_unique<camctl::TransitionPlanner>(roadmap, _settings.planner, maps);
    _plannedRoadmap = roadmap;
    _plannedMaps = maps;
  }
  return *_transitionPlanner;
}

// --- settings --------------------------------------------------------------------------

void TransitionManipulator::setMaxAcceleration(double acceleration) {
  if (!(std::isfinite(acceleration) && acceleration > 0.0))
    badSetting("max acceleration", acceleration, "must be > 0");
  _settings.maxAcceleration = acceleration;
}

void TransitionManipulator::motionSettingChanged(MotionSetting setting, bool) {
  // The dynamic planner's switch points (eq. 6) follow the new speed; its path stays.
  if (setting == MaxSpeed && _dynamic) _dynamic->setMaxSpeed(static_cast<float>(getMaxSpeed()));
  if (setting != CameraRadius) return;
  _settings.planner.cameraRadius = getCameraRadius();
  invalidatePlanner();
}

void TransitionManipulator::setAlpha(float alpha) {
  if (!std::isfinite(alpha)) badSetting("alpha", alpha, "must be finite (negative: automatic)");
  _settings.planner.alpha = alpha;
  invalidatePlanner();
}

void TransitionManipulator::setRefine(bool refine) {
  _settings.planner.refine = refine;
  invalidatePlanner();
}

void TransitionManipulator::setOcclusionMapSize(int size) {
  if (size < 2 || size > 1024) badSetting("occlusion map size", size, "must be 2..1024");
  _settings.planner.occlusionMapSize = size;
  invalidatePlanner();
}

void TransitionManipulator::setPickDistance(double distance) {
  if (!(std::isfinite(distance) && distance > 0.0))
    badSetting("pick distance", distance, "must be > 0");
  _settings.pickDistance = distance;
}

void TransitionManipulator::setUpAxis(const osg::Vec3d& up) {
  if (!finite(up) || up.length2() == 0.0)
    throw camctl::Error("TransitionManipulator: up axis " + text(up) +
                        " must be finite and non-zero");
  _up = up / up.length();
}

void TransitionManipulator::setStations(const std::vector<Station>& stations) {
  for (std::size_t i = 0; i < stations.size(); ++i)
    if (!finite(stations[i].end) || !finite(stations[i].focus))
      throw camctl::Error(std::string("TransitionManipulator: station ")
                              .append(std::to_string(i))
                              .append(" (end ")
                              .append(text(stations[i].end))
                              .append(", focus ")
                              .append(text(stations[i].focus))
                              .append(") is not finite"));
  _settings.stations = stations;
  if (_stationIndex >= static_cast<int>(_settings.stations.size())) _stationIndex = -1;
}

void TransitionManipulator::addStation(const osg::Vec3d& end, const osg::Vec3d& focus) {
  std::vector<Station> stations = _settings.stations;
  stations.push_back({end, focus});
  setStations(stations);
}

// --- transitions -----------------------------------------------------------------------

void TransitionManipulator::transitionTo(const osg::Vec3d& end, const osg::Vec3d& focus) {
  startTransition(end, focus, nullptr);
}

void TransitionManipulator::transitionTo(const osg::Vec3d& end, osg::Node* focus) {
  if (!focus) throw camctl::Error("TransitionManipulator: the focus node is null");
  startTransition(end, worldCenter(*focus), focus);
}

void TransitionManipulator::inspect(const osg::Vec3d& point) {
  if (!finite(point))
    throw camctl::Error("TransitionManipulator: point " + text(point) + " is not finite");
  const camctl::ViewpointFinder finder(planner().coarsePlanner(), getCollisionScene().get());
  camctl::ViewpointSettings settings;
  settings.distance = static_cast<float>(_settings.pickDistance);
  const std::optional<camctl::Viewpoint> viewpoint =
      finder.find(toEigen(osg::Vec3f(point)), toEigen(osg::Vec3f(_eye)), settings);
  if (!viewpoint)
    throw camctl::Error("TransitionManipulator: no free roadmap viewpoint within " +
                        std::to_string(0.5 * _settings.pickDistance) + ".." +
                        std::to_string(2.0 * _settings.pickDistance) + " of " + text(point) +
                        " sees it (inside a solid, or no free space near it)");
  transitionTo(osg::Vec3d(toOsg(viewpoint->eye)), point);
  _inspected = point;
}

void TransitionManipulator::nextStation() {
  if (_settings.stations.empty())
    throw camctl::Error("TransitionManipulator: no stations to go to");
  const int next = (_stationIndex + 1) % static_cast<int>(_settings.stations.size());
  transitionTo(_settings.stations[next].end, _settings.stations[next].focus);
  _stationIndex = next;
}

void TransitionManipulator::startTransition(const osg::Vec3d& end, const osg::Vec3d& focus,
                                            osg::Node* focusNode) {
  if (!finite(end))
    throw camctl::Error("TransitionManipulator: end " + text(end) + " is not finite");
  if (!finite(focus))
    throw camctl::Error("TransitionManipulator: focus " + text(focus) + " is not finite");
  const bool wasDynamic = _dynamicMode;
  // The planner thread may still search with the same map source: stop it first (it
  // abandons its search at the next occlusion map).
  const double speed = getSpeed();
  _dynamicMode = false;
  _dynamic.reset();
  const camctl::TransitionPlanner& transitionPlanner = planner();
  // The maps of this plan see the occluders as they are now (ch. 3 §3.2 "Extended Path
  // Smoothing"), not as a stopped planner thread last handed them over.
  if (camctl::OcclusionMapSource* maps = getOcclusionMapSource()) maps->setOccluders(_occluders);
  // Replanning while moving: from where the camera is, at the speed it has (ch. 3 §3.1).
  const osg::Vec3f start(_eye);
  auto plan = std::make_shared<camctl::TransitionPlan>(transitionPlanner.plan(
      {toEigen(start), toEigen(osg::Vec3f(end)), toEigen(osg::Vec3f(focus))}));
  if (plan->path.empty())
    throw camctl::Error("TransitionManipulator: the planner returned no path to " + text(end));
  MotionProfile profile(plan->path.length(), getMaxSpeed(), _settings.maxAcceleration, speed);

  _plan = std::move(plan);
  _profile = profile;
  _dynamicMode = false;
  _end = end;
  _plannedFocus = focus;
  _distance = 0.0;
  _transitionStart = _time;
  _startPending = !_timeValid;
  _eye = toOsg(_plan->path.position(0.0f));  // a snapped start moves into the free space
  _state = _profile.duration() > 0.0 ? Moving : Idle;
  if (_state == Idle) _eye = toOsg(_plan->path.position(_plan->path.length()));
  _hasFocus = true;
  _focus = focus;
  _focusNode = focusNode;
  _inspected.reset();
  _advancedSincePlan = false;
  clearError();
  // Occluders are set: hand over to the dynamic planner, which replans with them at once.
  if (_state == Moving && (!_occluders.empty() || wasDynamic)) {
    _dynamicSpeed = speed;
    enterDynamic();
    _dynamicSpeed = speed;
  }
  if (_settings.highlightPath && _roadmapNode) {
    std::vector<osg::Vec3> points;
    const float spacing = std::max(_plan->path.length() / 200.0f, 0.05f);
    for (const camctl::PathSample& sample : _plan->path.samples(spacing))
      points.push_back(toOsg(sample.position));
    _roadmapNode->setHighlightedPath(std::move(points));
  }
}

void TransitionManipulator::stop() {
  _state = Idle;
  _dynamicMode = false;
  _dynamicSpeed = 0.0;
  _profile = MotionProfile();
}

// --- state -----------------------------------------------------------------------------

double TransitionManipulator::getProgress() const {
  if (!_plan) return 0.0;
  if (_dynamicMode) {
    const double total = _distance + _dynamic->remaining();
    return total > 0.0 ? std::clamp(_distance / total, 0.0, 1.0) : 1.0;
  }
  const double length = _plan->path.length();
  return length > 0.0 ? std::clamp(_distance / length, 0.0, 1.0) : 1.0;
}

double TransitionManipulator::getSpeed() const {
  if (_dynamicMode) return _state == Moving ? _dynamicSpeed : 0.0;
  if (_state != Moving || _startPending) return _state == Moving ? _profile.initialSpeed() : 0.0;
  return _profile.speed(_time - _transitionStart);
}

osg::Vec3d TransitionManipulator::getFocus() const {
  osg::ref_ptr<osg::Node> node;
  if (_focusNode.lock(node)) return worldCenter(*node);
  return _focus;
}

void TransitionManipulator::advance(double time) {
  const double dt = _timeValid ? std::max(0.0, time - _time) : 0.0;
  _time = time;
  _timeValid = true;
  if (_startPending) {
    _transitionStart = time;
    _startPending = false;
  }
  if (_state == Moving && _plan && !_dynamicMode) {
    // ch. 3 §3.1: the focus node moved (or occluders appeared): replan on the thread.
    const bool focusMoved = _focusNode.valid() && (getFocus() - _plannedFocus).length() > 1e-3;
    if (focusMoved || !_occluders.empty()) {
      _dynamicSpeed = getSpeed();
      enterDynamic();
    }
  }
  if (_state == Moving) _advancedSincePlan = true;
  if (_state == Moving && _dynamicMode) {
    advanceDynamic(dt);
  } else if (_state == Moving && _plan) {
    const double elapsed = time - _transitionStart;
    _distance = _profile.distance(elapsed);
    if (elapsed >= _profile.duration()) {
      _distance = _plan->path.length();
      _state = Idle;
    }
    _eye = toOsg(_plan->path.position(static_cast<float>(_distance)));
  }
  if (_hasFocus) turnToward(getFocus(), dt);
  if (_state == Idle) {
    _inspected.reset();
    if (_hasFocus) _center = getFocus();  // the mouse orbits what the camera looks at
  }
}

// --- osgGA::CameraManipulator ----------------------------------------------------------

void TransitionManipulator::placed(bool) {
  if (_state == Moving && !_advancedSincePlan && _plan) {
    // Requested before the camera was placed (e.g. before setCameraManipulator()): the
    // same transition, from here.
    osg::ref_ptr<osg::Node> node;
    _focusNode.lock(node);
    const std::optional<osg::Vec3d> inspected = _inspected;
    try {
      if (inspected)
        inspect(*inspected);
      else
        startTransition(_end, _plannedFocus, node.get());
      return;
    } catch (const camctl::Error& error) {
      reportError(error);
    }
  }
  stop();
  _hasFocus = false;
  _focusNode = nullptr;
  _inspected.reset();
}

void TransitionManipulator::navigated(bool panned) {
  if (!panned) return;
  _hasFocus = false;
  _focusNode = nullptr;
}

// --- events ----------------------------------------------------------------------------

void TransitionManipulator::pick(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) {
  auto* view = dynamic_cast<osgViewer::View*>(aa.asView());
  if (!view || !view->getSceneData())
    throw camctl::Error("TransitionManipulator: no scene to pick in");
  // The ray under the mouse, from the near to the far plane of the view's camera.
  const osg::Camera& camera = *view->getCamera();
  const osg::Matrixd toWorld =
      osg::Matrixd::inverse(camera.getViewMatrix() * camera.getProjectionMatrix());
  const double x = ea.getXnormalized(), y = ea.getYnormalized();
  osg::ref_ptr<osgUtil::LineSegmentIntersector> picker = new osgUtil::LineSegmentIntersector(
      osg::Vec3d(x, y, -1.0) * toWorld, osg::Vec3d(x, y, 1.0) * toWorld);
  osgUtil::IntersectionVisitor visitor(picker.get());
  view->getSceneData()->accept(visitor);
  for (const osgUtil::LineSegmentIntersector::Intersection& hit : picker->getIntersections()) {
    // The roadmap's own spheres and paths are not part of the scene.
    const bool roadmap = std::any_of(hit.nodePath.begin(), hit.nodePath.end(), [](osg::Node* n) {
      return dynamic_cast<RoadmapNode*>(n) != nullptr;
    });
    if (!roadmap) return inspect(hit.getWorldIntersectPoint());
  }
  throw camctl::Error("TransitionManipulator: the click hit nothing to look at");
}

bool TransitionManipulator::handleEvent(const osgGA::GUIEventAdapter& ea,
                                        osgGA::GUIActionAdapter& aa) {
  using Event = osgGA::GUIEventAdapter;
  try {
    switch (ea.getEventType()) {
      case Event::KEYDOWN:
        if (ea.getKey() != _settings.stationKey || _settings.stations.empty()) return false;
        nextStation();
        return true;
      case Event::PUSH:
        if (ea.getButton() != Event::LEFT_MOUSE_BUTTON ||
            !(ea.getModKeyMask() & Event::MODKEY_SHIFT))
          return false;
        pick(ea, aa);
        aa.requestRedraw();
        return true;
      case Event::SCROLL:
        if (_state != Moving || !_inspected) return false;
        if (ea.getScrollingMotion() != Event::SCROLL_UP &&
            ea.getScrollingMotion() != Event::SCROLL_DOWN)
          return false;
        // The end distance of the pick's flight, replanned from where the camera is.
        _settings.pickDistance *= ea.getScrollingMotion() == Event::SCROLL_UP ? 0.85 : 1.0 / 0.85;
        inspect(*_inspected);
        return true;
      case Event::USER: {
        const auto* target = dynamic_cast<const Target*>(ea.getUserData());
        if (!target) return false;
        osg::ref_ptr<osg::Node> node;
        if (target->focusNode.lock(node))
          transitionTo(target->end, node.get());
        else
          transitionTo(target->end, target->focus);
        return true;
      }
      default:
        return false;
    }
  } catch (const camctl::Error& error) {
    reportError(error);
    return true;
  }
}

void TransitionManipulator::addUsage(osg::ApplicationUsage& usage) const {
  usage.addKeyboardMouseBinding("TransitionManipulator: Shift + left click",
                                "Fly a planned transition to see the point clicked");
  usage.addKeyboardMouseBinding("TransitionManipulator: Wheel during that flight",
                                "Nearer / farther end point (replans without a jump)");
  if (!_settings.stations.empty())
    usage.addKeyboardMouseBinding(
        std::string("TransitionManipulator: ") + static_cast<char>(_settings.stationKey),
        "Fly to the next station");
}

}  // namespace osgCamCtl
