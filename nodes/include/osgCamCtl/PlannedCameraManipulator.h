#pragma once
// PlannedCameraManipulator: what camctl's planned cameras share — TransitionManipulator
// (thesis ch. 3 §2.2–2.3) and FollowManipulator / SpectatorManipulator (§4.2–4.3) — as
// osgGA::StandardManipulator does for OSG's own manipulators:
//   - the motion settings with their checks: the maximum speed along the path, the turn
//     rate of the look direction and the camera radius, the clearance the planner keeps
//     from the geometry (ch. 3 §2.1: roadmap spheres shrunk by it);
//   - the view: the eye, a unit look direction turned toward the focus at no more than the
//     turn rate, a fixed up axis (+z unless the camera changes it), and the
//     osgGA::CameraManipulator calls that only read or place it.
// Abstract: a derived camera moves the eye (advance) and handles the events. Setters throw
// camctl::Error naming the camera and the bad value; a derived camera reacts to an accepted
// value in motionSettingChanged() (e.g. rebuilds its planner). Each camera's own object
// wrapper serializes these settings (plugin/serializers: CAMCTL_PLANNED_CAMERA_PROPERTIES).
#include <osg/Matrixd>
#include <osg/Node>
#include <osg/Vec3d>
#include <osgGA/CameraManipulator>

namespace osgCamCtl {

class PlannedCameraManipulator : public osgGA::CameraManipulator {
 public:
  // No META_Object: this class is abstract (as osgGA::StandardManipulator).
  const char* className() const override { return "PlannedCameraManipulator"; }

  enum MotionSetting { MaxSpeed, TurnRate, CameraRadius };

  // --- motion settings (serialized by each camera's wrapper) --------------------------
  void setMaxSpeed(double speed);  // > 0, scene units / s
  double getMaxSpeed() const { return _maxSpeed; }
  // The look direction turns toward the focus at most this fast (> 0, rad/s).
  void setTurnRate(double radiansPerSecond);
  double getTurnRate() const { return _turnRate; }
  // The planner's clearance from the geometry (>= 0, scene units).
  void setCameraRadius(float radius);
  float getCameraRadius() const { return _cameraRadius; }

  // --- view ---------------------------------------------------------------------------
  const osg::Vec3d& getEye() const { return _eye; }
  const osg::Vec3d& getLookDirection() const { return _look; }

  // --- osgGA::CameraManipulator ------------------------------------------------------
  // Places the eye and the look direction; a derived camera also ends its motion.
  void setByMatrix(const osg::Matrixd& matrix) override;
  void setByInverseMatrix(const osg::Matrixd& matrix) override;
  osg::Matrixd getMatrix() const override;
  osg::Matrixd getInverseMatrix() const override;
  void setNode(osg::Node* node) override { _node = node; }
  const osg::Node* getNode() const override { return _node.get(); }
  osg::Node* getNode() override { return _node.get(); }
  // home(ea.getTime()), then a redraw.
  void home(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) override;
  using osgGA::CameraManipulator::home;
  void init(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) override;

 protected:
  // `name` (a literal: the camera's class) starts the setters' error messages; the
  // settings start at the given defaults.
  PlannedCameraManipulator(const char* name, double maxSpeed, double turnRate, float cameraRadius);
  PlannedCameraManipulator(const PlannedCameraManipulator& other, const osg::CopyOp& copyop);
  ~PlannedCameraManipulator() override;

  // Called after a setter accepted a value; `changed`: it differs from the previous one.
  virtual void motionSettingChanged(MotionSetting setting, bool changed);

  // Throws camctl::Error "<camera>: <setting> <value> <rule>".
  [[noreturn]] void badSetting(const char* setting, double value, const char* rule) const;

  // The viewer's simulation time of a FRAME event (its time without a view's frame stamp).
  static double simulationTime(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa);

  // look = the unit `direction` (ignored if zero or not finite), keeping the up axis.
  void setLook(const osg::Vec3d& direction);
  // Turns the look direction toward `target` by at most turn rate · dt.
  void turnToward(const osg::Vec3d& target, double dt);

  // The view.
  osg::Vec3d _eye{0.0, 0.0, 0.0};
  osg::Vec3d _look{0.0, 1.0, 0.0};  // unit
  osg::Vec3d _side{1.0, 0.0, 0.0};  // unit, last well-defined look × up
  osg::Vec3d _up{0.0, 0.0, 1.0};    // unit
  osg::ref_ptr<osg::Node> _node;

 private:
  const char* _name;
  double _maxSpeed;
  double _turnRate;
  float _cameraRadius;
};

}  // namespace osgCamCtl
