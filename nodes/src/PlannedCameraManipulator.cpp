#include "osgCamCtl/PlannedCameraManipulator.h"

#include <osg/FrameStamp>
#include <osg/View>
#include <osgGA/GUIActionAdapter>
#include <osgGA/GUIEventAdapter>

#include <cmath>
#include <sstream>

#include "ManipulatorView.h"
#include "camctl/Error.h"

namespace osgCamCtl {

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
      _node(other._node),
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

void PlannedCameraManipulator::setLook(const osg::Vec3d& direction) {
  manipulator::setLook(_look, _side, direction, _up);
}

void PlannedCameraManipulator::turnToward(const osg::Vec3d& target, double dt) {
  manipulator::turnToward(_look, _side, _eye, target, _turnRate * dt, _up);
}

// --- osgGA::CameraManipulator ----------------------------------------------------------

void PlannedCameraManipulator::setByMatrix(const osg::Matrixd& matrix) {
  _eye = matrix.getTrans();
  setLook(osg::Vec3d(-matrix(2, 0), -matrix(2, 1), -matrix(2, 2)));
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

}  // namespace osgCamCtl
