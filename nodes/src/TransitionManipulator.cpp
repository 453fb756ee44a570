#include "osgCamCtl/TransitionManipulator.h"

#include <osg/ComputeBoundsVisitor>
#include <osg/Quat>
#include <osgGA/GUIActionAdapter>
#include <osgGA/GUIEventAdapter>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ManipulatorView.h"
#include "camctl/Error.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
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
  _roadmap = std::move(roadmap);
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
      _maxAcceleration(other._maxAcceleration),
      _planner(other._planner),
      _stationKey(other._stationKey),
      _highlightPath(other._highlightPath),
      _stations(other._stations),
      _roadmap(other._roadmap),
      _roadmapNode(other._roadmapNode),
      _maps(other._maps),
      _mapsHolder(other._mapsHolder) {}

TransitionManipulator::~TransitionManipulator() = default;

// --- roadmap and maps ------------------------------------------------------------------

void TransitionManipulator::setRoadmap(std::shared_ptr<const camctl::Roadmap> roadmap) {
  _roadmap = std::move(roadmap);
  _roadmapNode = nullptr;
  invalidatePlanner();
}

void TransitionManipulator::setRoadmapNode(RoadmapNode* node) {
  _roadmapNode = node;
  _roadmap = nullptr;
  invalidatePlanner();
}

std::shared_ptr<const camctl::Roadmap> TransitionManipulator::getRoadmap() const {
  return _roadmapNode ? _roadmapNode->getRoadmap() : _roadmap;
}

void TransitionManipulator::setOcclusionMapSource(camctl::OcclusionMapSource* maps) {
  _maps = maps;
  _mapsHolder = dynamic_cast<osg::Referenced*>(maps);
  invalidatePlanner();
}

camctl::OcclusionMapSource* TransitionManipulator::getOcclusionMapSource() const {
  return _maps ? _maps : _collisionMaps.get();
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
    _dynamic = std::make_unique<camctl::DynamicPlanner>(getRoadmap(), _planner,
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
  const double brake = std::sqrt(2.0 * _maxAcceleration * remaining);
  _dynamicSpeed = std::min({getMaxSpeed(), _dynamicSpeed + _maxAcceleration * dt, brake});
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
  // Without a source of its own: CPU maps on the roadmap node's collision scene.
  if (!_maps && _roadmapNode && _roadmapNode->getCollision()) {
    const std::shared_ptr<const camctl::CollisionScene>& scene = _roadmapNode->getCollision();
    if (!_collisionMaps || _collisionScene != scene) {
      _collisionScene = scene;
      _collisionMaps = std::make_shared<camctl::RayCastOcclusionMapSource>(*scene);
    }
  } else if (_maps) {
    _collisionMaps = nullptr;
    _collisionScene = nullptr;
  }
  camctl::OcclusionMapSource* maps = getOcclusionMapSource();
  if (!_transitionPlanner || _plannedRoadmap != roadmap || _plannedMaps != maps) {
    _transitionPlanner = std::make_unique<camctl::TransitionPlanner>(roadmap, _planner, maps);
    _plannedRoadmap = roadmap;
    _plannedMaps = maps;
  }
  return *_transitionPlanner;
}

// --- settings --------------------------------------------------------------------------

void TransitionManipulator::setMaxAcceleration(double acceleration) {
  if (!(std::isfinite(acceleration) && acceleration > 0.0))
    badSetting("max acceleration", acceleration, "must be > 0");
  _maxAcceleration = acceleration;
}

void TransitionManipulator::motionSettingChanged(MotionSetting setting, bool) {
  // The dynamic planner's switch points (eq. 6) follow the new speed; its path stays.
  if (setting == MaxSpeed && _dynamic) _dynamic->setMaxSpeed(static_cast<float>(getMaxSpeed()));
  if (setting != CameraRadius) return;
  _planner.cameraRadius = getCameraRadius();
  invalidatePlanner();
}

void TransitionManipulator::setAlpha(float alpha) {
  if (!std::isfinite(alpha)) badSetting("alpha", alpha, "must be finite (negative: automatic)");
  _planner.alpha = alpha;
  invalidatePlanner();
}

void TransitionManipulator::setRefine(bool refine) {
  _planner.refine = refine;
  invalidatePlanner();
}

void TransitionManipulator::setOcclusionMapSize(int size) {
  if (size < 2 || size > 1024) badSetting("occlusion map size", size, "must be 2..1024");
  _planner.occlusionMapSize = size;
  invalidatePlanner();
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
  _stations = stations;
  if (_stationIndex >= static_cast<int>(_stations.size())) _stationIndex = -1;
}

void TransitionManipulator::addStation(const osg::Vec3d& end, const osg::Vec3d& focus) {
  std::vector<Station> stations = _stations;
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

void TransitionManipulator::nextStation() {
  if (_stations.empty()) throw camctl::Error("TransitionManipulator: no stations to go to");
  const int next = (_stationIndex + 1) % static_cast<int>(_stations.size());
  transitionTo(_stations[next].end, _stations[next].focus);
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
  MotionProfile profile(plan->path.length(), getMaxSpeed(), _maxAcceleration, speed);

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
  _lastError.clear();
  // Occluders are set: hand over to the dynamic planner, which replans with them at once.
  if (_state == Moving && (!_occluders.empty() || wasDynamic)) {
    _dynamicSpeed = speed;
    enterDynamic();
    _dynamicSpeed = speed;
  }
  if (_highlightPath && _roadmapNode) {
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
}

// --- osgGA::CameraManipulator ----------------------------------------------------------

void TransitionManipulator::setByMatrix(const osg::Matrixd& matrix) {
  PlannedCameraManipulator::setByMatrix(matrix);
  _state = Idle;
  _hasFocus = false;
  _focusNode = nullptr;
}

void TransitionManipulator::home(double) {
  if (getAutoComputeHomePosition()) computeHomePosition(nullptr, false);
  _eye = _homeEye;
  setLook(_homeCenter - _homeEye);
  _state = Idle;
  _hasFocus = false;
  _focusNode = nullptr;
}

bool TransitionManipulator::handle(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) {
  auto reject = [this](const std::exception& error) {
    _lastError = error.what();
    OSG_WARN << _lastError << std::endl;
  };
  switch (ea.getEventType()) {
    case osgGA::GUIEventAdapter::FRAME:
      advance(simulationTime(ea, aa));
      if (isMoving()) aa.requestRedraw();
      return false;
    case osgGA::GUIEventAdapter::KEYDOWN:
      if (ea.getKey() != _stationKey || _stations.empty()) return false;
      try {
        nextStation();
      } catch (const camctl::Error& error) {
        reject(error);
      }
      return true;
    case osgGA::GUIEventAdapter::USER: {
      const auto* target = dynamic_cast<const Target*>(ea.getUserData());
      if (!target) return false;
      try {
        osg::ref_ptr<osg::Node> node;
        if (target->focusNode.lock(node))
          transitionTo(target->end, node.get());
        else
          transitionTo(target->end, target->focus);
      } catch (const camctl::Error& error) {
        reject(error);
      }
      return true;
    }
    default:
      return false;
  }
}

}  // namespace osgCamCtl
