#include "osgCamCtl/PlannedCameraManipulator.h"

#include <osg/FrameStamp>
#include <osg/View>
#include <osgGA/GUIActionAdapter>
#include <osgGA/GUIEventAdapter>

#include <osg/Notify>
#include <osg/Quat>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ManipulatorView.h"
#include "camctl/Error.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/RoadmapNode.h"

namespace osgCamCtl {

namespace {

using Event = osgGA::GUIEventAdapter;

constexpr double kWheelZoom = 0.85;    // distance factor of one wheel step up
constexpr double kPanScale = 0.5;      // scene distance per normalized unit and unit distance
constexpr double kMaxElevation = 1.5;  // rad: the orbit stays off the poles (about 86°)
constexpr double kMinimumGap = 1e-4;   // the eye stops this short of a surface at radius 0
constexpr int kBackoffSteps = 8;       // halvings of a move grazing the geometry

Eigen::Vector3f eigen(const osg::Vec3d& v) {
  return toEigen(osg::Vec3f(v));
}

}  // namespace

PlannedCameraManipulator::PlannedCameraManipulator(const char* name, double maxSpeed,
                                                   double turnRate, float cameraRadius)
    : _name(name), _maxSpeed(maxSpeed), _turnRate(turnRate), _cameraRadius(cameraRadius) {}

PlannedCameraManipulator::PlannedCameraManipulator(const PlannedCameraManipulator& other,
                                                   const osg::CopyOp& copyop)
    : osg::Object(other, copyop),
      osg::Callback(other, copyop),
      osgGA::CameraManipulator(other, copyop),
      _eye(other._eye),
      _look(other._look),
      _side(other._side),
      _up(other._up),
      _center(other._center),
      _node(other._node),
      _roadmapNode(other._roadmapNode),
      _name(other._name),
      _maxSpeed(other._maxSpeed),
      _turnRate(other._turnRate),
      _cameraRadius(other._cameraRadius) {}

PlannedCameraManipulator::~PlannedCameraManipulator() = default;

// --- motion settings -------------------------------------------------------------------

void PlannedCameraManipulator::badSetting(const char* setting, double value,
                                          const char* rule) const {
  std::ostringstream message;
  message << _name << ": " << setting << " " << value << " " << rule;
  throw camctl::Error(message.str());
}

void PlannedCameraManipulator::motionSettingChanged(MotionSetting, bool) {}

void PlannedCameraManipulator::setMaxSpeed(double speed) {
  if (!(std::isfinite(speed) && speed > 0.0)) badSetting("max speed", speed, "must be > 0");
  const bool changed = speed != _maxSpeed;
  _maxSpeed = speed;
  motionSettingChanged(MaxSpeed, changed);
}

void PlannedCameraManipulator::setTurnRate(double radiansPerSecond) {
  if (!(std::isfinite(radiansPerSecond) && radiansPerSecond > 0.0))
    badSetting("turn rate", radiansPerSecond, "must be > 0 (radians per second)");
  const bool changed = radiansPerSecond != _turnRate;
  _turnRate = radiansPerSecond;
  motionSettingChanged(TurnRate, changed);
}

void PlannedCameraManipulator::setCameraRadius(float radius) {
  if (!(std::isfinite(radius) && radius >= 0.0f))
    badSetting("camera radius", radius, "must be >= 0");
  const bool changed = radius != _cameraRadius;
  _cameraRadius = radius;
  motionSettingChanged(CameraRadius, changed);
}

// --- view ------------------------------------------------------------------------------

void PlannedCameraManipulator::setNavigationCenter(const osg::Vec3d& center) {
  if (!manipulator::finite(center))
    throw camctl::Error(std::string(_name).append(": the navigation centre is not finite"));
  _center = center;
}

void PlannedCameraManipulator::setLook(const osg::Vec3d& direction) {
  manipulator::setLook(_look, _side, direction, _up);
}

void PlannedCameraManipulator::turnToward(const osg::Vec3d& target, double dt) {
  manipulator::turnToward(_look, _side, _eye, target, _turnRate * dt, _up);
}

// --- osgGA::CameraManipulator ----------------------------------------------------------

void PlannedCameraManipulator::setByMatrix(const osg::Matrixd& matrix) {
  const double centerDistance = std::max((_center - _eye).length(), 1.0);
  _eye = matrix.getTrans();
  setLook(osg::Vec3d(-matrix(2, 0), -matrix(2, 1), -matrix(2, 2)));
  _center = _eye + _look * centerDistance;
  placed(false);
}

void PlannedCameraManipulator::home(double) {
  if (getAutoComputeHomePosition()) computeHomePosition(nullptr, false);
  _eye = _homeEye;
  setLook(_homeCenter - _homeEye);
  _center = _homeCenter;
  placed(true);
}

void PlannedCameraManipulator::setByInverseMatrix(const osg::Matrixd& matrix) {
  setByMatrix(osg::Matrixd::inverse(matrix));
}

osg::Matrixd PlannedCameraManipulator::getMatrix() const {
  return osg::Matrixd::inverse(getInverseMatrix());
}

osg::Matrixd PlannedCameraManipulator::getInverseMatrix() const {
  return manipulator::viewMatrix(_eye, _look, _side, _up);
}

void PlannedCameraManipulator::home(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) {
  home(ea.getTime());
  aa.requestRedraw();
}

double PlannedCameraManipulator::simulationTime(const osgGA::GUIEventAdapter& ea,
                                                osgGA::GUIActionAdapter& aa) {
  if (osg::View* view = aa.asView())
    if (const osg::FrameStamp* stamp = view->getFrameStamp()) return stamp->getSimulationTime();
  return ea.getTime();
}

void PlannedCameraManipulator::init(const osgGA::GUIEventAdapter&, osgGA::GUIActionAdapter&) {}

// --- events ----------------------------------------------------------------------------

bool PlannedCameraManipulator::handle(const osgGA::GUIEventAdapter& ea,
                                      osgGA::GUIActionAdapter& aa) {
  if (ea.getEventType() == Event::FRAME) {
    const osg::Matrixd before = getInverseMatrix();
    try {
      advance(simulationTime(ea, aa));
    } catch (const camctl::Error& error) {
      reportError(error);
    }
    if (getInverseMatrix() != before) aa.requestRedraw();
    return false;
  }
  if (handleEvent(ea, aa)) return true;
  switch (ea.getEventType()) {
    case Event::KEYDOWN:
      if (ea.getKey() != ' ') return false;
      home(ea, aa);
      return true;
    case Event::PUSH:
      _mouseX = ea.getXnormalized();
      _mouseY = ea.getYnormalized();
      return false;
    case Event::DRAG:
      if (!isNavigable()) return false;
      drag(ea);
      aa.requestRedraw();
      return true;
    case Event::SCROLL: {
      const Event::ScrollingMotion motion = ea.getScrollingMotion();
      if (!isNavigable() || (motion != Event::SCROLL_UP && motion != Event::SCROLL_DOWN))
        return false;
      zoom(motion == Event::SCROLL_UP ? kWheelZoom : 1.0 / kWheelZoom);
      aa.requestRedraw();
      return true;
    }
    default:
      return false;
  }
}

void PlannedCameraManipulator::drag(const osgGA::GUIEventAdapter& ea) {
  const double dx = ea.getXnormalized() - _mouseX, dy = ea.getYnormalized() - _mouseY;
  _mouseX = ea.getXnormalized();
  _mouseY = ea.getYnormalized();
  const unsigned buttons = ea.getButtonMask();
  const bool ctrl = (ea.getModKeyMask() & Event::MODKEY_CTRL) != 0;
  if ((buttons & Event::LEFT_MOUSE_BUTTON) && !ctrl)
    orbit(dx, dy);
  else if (buttons & (Event::MIDDLE_MOUSE_BUTTON | Event::LEFT_MOUSE_BUTTON))
    pan(dx, dy);
  else if (buttons & Event::RIGHT_MOUSE_BUTTON)
    zoom(std::exp(-dy));  // drag up: closer
}

bool PlannedCameraManipulator::handleEvent(const osgGA::GUIEventAdapter&,
                                           osgGA::GUIActionAdapter&) {
  return false;
}

void PlannedCameraManipulator::addUsage(osg::ApplicationUsage&) const {}

void PlannedCameraManipulator::navigated(bool) {}

void PlannedCameraManipulator::collisionAttached() {}

void PlannedCameraManipulator::placed(bool) {}

void PlannedCameraManipulator::setNode(osg::Node* node) {
  _node = node;
  if (node && _roadmapNode && _roadmapNode->getRoadmap() && !_roadmapNode->getCollision() &&
      _roadmapNode->attachCollision(*node))
    collisionAttached();
}

void PlannedCameraManipulator::getUsage(osg::ApplicationUsage& usage) const {
  const std::string name(_name);
  if (usesMouse()) {
    usage.addKeyboardMouseBinding(name + ": Left drag", "Orbit about the focus (at rest)");
    usage.addKeyboardMouseBinding(name + ": Middle drag or Ctrl + left drag", "Pan (at rest)");
    usage.addKeyboardMouseBinding(name + ": Right drag or wheel", "Zoom to the focus (at rest)");
  }
  usage.addKeyboardMouseBinding(name + ": Space", "Home position");
  addUsage(usage);
}

void PlannedCameraManipulator::reportError(const std::exception& error) {
  if (_lastError != error.what()) OSG_WARN << error.what() << std::endl;
  _lastError = error.what();
}

// --- mouse navigation (as osgGA::OrbitManipulator, kept out of the geometry) -----------

bool PlannedCameraManipulator::orbit(double dx, double dy) {
  const osg::Vec3d offset = _eye - _center;
  const double distance = offset.length();
  if (!(distance > 1e-9) || !std::isfinite(dx) || !std::isfinite(dy)) return false;
  // A turntable about the up axis through the centre, the elevation kept off the poles.
  osg::Vec3d horizontal = offset - _up * (offset * _up);
  if (horizontal.length2() < 1e-18) horizontal = _up ^ _side;
  horizontal.normalize();
  horizontal = osg::Quat(-dx * osg::PI, _up) * horizontal;
  const double elevation = std::asin(std::clamp(offset * _up / distance, -1.0, 1.0));
  const double wanted = std::clamp(elevation - dy * osg::PI_2, -kMaxElevation, kMaxElevation);
  const osg::Vec3d target =
      _center + (horizontal * std::cos(wanted) + _up * std::sin(wanted)) * distance;
  const osg::Vec3d before = _eye;
  _eye = guardedMove(_eye, target);
  setLook(_center - _eye);
  navigated(false);
  return _eye != before;
}

bool PlannedCameraManipulator::pan(double dx, double dy) {
  const double distance = (_eye - _center).length();
  if (!std::isfinite(dx) || !std::isfinite(dy)) return false;
  osg::Vec3d screenUp = _side ^ _look;
  screenUp.normalize();
  const osg::Vec3d wanted = (_side * -dx + screenUp * -dy) * (std::max(distance, 1e-3) * kPanScale);
  const osg::Vec3d moved = guardedMove(_eye, _eye + wanted) - _eye;
  _eye += moved;
  _center += moved;
  navigated(true);
  return moved.length2() > 0.0;
}

bool PlannedCameraManipulator::zoom(double factor) {
  const osg::Vec3d offset = _eye - _center;
  const double distance = offset.length();
  if (!(distance > 1e-9) || !(std::isfinite(factor) && factor > 0.0)) return false;
  const double closest = std::max(2.0 * _cameraRadius, 1e-2);
  const double wanted = std::max(distance * factor, std::min(closest, distance));
  const osg::Vec3d before = _eye;
  _eye = guardedMove(_eye, _center + offset * (wanted / distance));
  navigated(false);
  return _eye != before;
}

osg::Vec3d PlannedCameraManipulator::guardedMove(const osg::Vec3d& from,
                                                 const osg::Vec3d& to) const {
  const camctl::CollisionScene* scene = getNavigationScene();
  if (!scene) return to;
  const osg::Vec3d step = to - from;
  const double length = step.length();
  if (!(length > 0.0)) return from;
  const osg::Vec3d direction = step / length;
  const double radius = std::max(static_cast<double>(_cameraRadius), kMinimumGap);
  // The eye is a ball of the camera radius: it stops where its front touches a surface.
  const camctl::RayHit hit = scene->closestHit(eigen(from), eigen(to + direction * radius));
  double allowed = hit.hit ? std::max(0.0, hit.fraction * (length + radius) - radius) : length;
  const auto clear = [&](const osg::Vec3d& p) {
    return _cameraRadius <= 0.0f || !scene->sphereOverlaps(eigen(p), _cameraRadius);
  };
  // Grazing a wall sideways, the ray misses what the ball touches: back off.
  osg::Vec3d end = from + direction * allowed;
  for (int i = 0; i < kBackoffSteps && !clear(end); ++i) {
    allowed *= 0.5;
    end = from + direction * allowed;
  }
  if (clear(end)) return end;
  // Already too close (placed there from outside): any move that gains clearance.
  const double before = scene->distance(eigen(from)), after = scene->distance(eigen(to));
  return after > before && !scene->anyHit(eigen(from), eigen(to)) ? to : from;
}

}  // namespace osgCamCtl
