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
//   - the events, as osgGA::StandardManipulator handles them: FRAME advances the camera;
//     while it is at rest the mouse moves it as osgGA::OrbitManipulator does (orbit, pan,
//     zoom about a navigation centre), kept the camera radius away from the geometry;
//     getUsage() lists the bindings.
// Abstract: a derived camera moves the eye (advance), says when the mouse may move it
// (isNavigable) and sees every other event first (handleEvent). Setters throw
// camctl::Error naming the camera and the bad value; a derived camera reacts to an accepted
// value in motionSettingChanged() (e.g. rebuilds its planner). Each camera's own object
// wrapper serializes these settings (plugin/serializers: CAMCTL_PLANNED_CAMERA_PROPERTIES).
#include <string>

#include <osg/ApplicationUsage>
#include <osg/Matrixd>
#include <osg/Node>
#include <osg/Vec3d>
#include <osgGA/CameraManipulator>

#include "camctl/geometry/CollisionScene.h"

namespace osgCamCtl {

class RoadmapNode;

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

  // The roadmap node the camera plans on (null: given a plain roadmap).
  RoadmapNode* getRoadmapNode() const { return _roadmapNode.get(); }

  // --- view ---------------------------------------------------------------------------
  const osg::Vec3d& getEye() const { return _eye; }
  const osg::Vec3d& getLookDirection() const { return _look; }
  // The point the mouse orbits and zooms about: the focus after a planned motion, the
  // home centre after home(); panning moves it with the eye. Throws for non-finite points.
  const osg::Vec3d& getNavigationCenter() const { return _center; }
  void setNavigationCenter(const osg::Vec3d& center);

  // --- events ---------------------------------------------------------------------------
  // FRAME: advance() to the viewer's simulation time; Space: home(). While isNavigable(): left drag
  // orbits about the navigation centre (about the up axis and the side axis), middle drag
  // or Ctrl + left drag pans, right drag and the wheel zoom (wheel up: closer); every move
  // stops the camera radius short of the geometry of getNavigationScene(), so the eye
  // never enters it and zoom stops at a wall. A derived camera sees each event first
  // (handleEvent). Failures of event-triggered actions are not thrown: getLastError()
  // says why (and OSG_WARN, once per message).
  bool handle(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) final;
  using osgGA::CameraManipulator::handle;
  // Every binding: the mouse's, then the derived camera's (addUsage).
  void getUsage(osg::ApplicationUsage& usage) const override;
  // Moves the camera to `time` (seconds; FRAME events call it with the simulation time).
  // Exposed for loops without an osgViewer.
  virtual void advance(double time) = 0;
  // Why the last event-triggered action (or frame) failed ("" if it did not).
  const std::string& getLastError() const { return _lastError; }

  // The mouse gestures, also callable directly; they return whether the eye moved.
  // dx, dy: normalized window units (ea.getXnormalized(), -1..1), as a drag's motion.
  bool orbit(double dx, double dy);
  bool pan(double dx, double dy);
  // The distance to the navigation centre times `factor` (< 1: closer), stopped at a wall
  // and at the camera radius from the centre.
  bool zoom(double factor);

  // --- osgGA::CameraManipulator ------------------------------------------------------
  // Places the eye and the look direction (the navigation centre keeps its distance in
  // front of the eye), then placed(false): a derived camera decides what becomes of its
  // motion.
  void setByMatrix(const osg::Matrixd& matrix) final;
  void setByInverseMatrix(const osg::Matrixd& matrix) override;
  osg::Matrixd getMatrix() const override;
  osg::Matrixd getInverseMatrix() const override;
  // The scene (osgViewer passes it); a roadmap node without collision (read from a
  // .camroadmap file) gets the collision of its part of it (RoadmapNode::attachCollision).
  void setNode(osg::Node* node) override;
  const osg::Node* getNode() const override { return _node.get(); }
  osg::Node* getNode() override { return _node.get(); }
  // The home position (computed from the node while getAutoComputeHomePosition(), as
  // osgGA does) with the navigation centre at its centre, then placed(true).
  void home(double currentTime) final;
  // home(ea.getTime()), then a redraw.
  void home(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) final;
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

  // A derived camera's keys, clicks and USER events; true: handled (the mouse
  // navigation does not see it).
  virtual bool handleEvent(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa);
  // The mouse may move the camera (it is at rest, or has nothing to follow).
  virtual bool isNavigable() const = 0;
  // The geometry the mouse moves are kept out of (null: unguarded).
  virtual const camctl::CollisionScene* getNavigationScene() const = 0;
  // The derived camera's bindings, after the mouse's.
  virtual void addUsage(osg::ApplicationUsage& usage) const;
  // The mouse navigation exists for this camera (getUsage lists it).
  virtual bool usesMouse() const { return true; }
  // After a mouse move of the camera; `panned`: the centre moved too.
  virtual void navigated(bool panned);
  // After setNode() gave the roadmap node its collision scene.
  virtual void collisionAttached();
  // After setByMatrix() (`home` false) or home() placed the camera.
  virtual void placed(bool home);

  // getLastError() = error.what(); OSG_WARN when the message is new.
  void reportError(const std::exception& error);
  void clearError() { _lastError.clear(); }

  // The farthest point of the segment from → to that stays the camera radius away from
  // the geometry (to itself when unguarded); `from` when even the first step is blocked.
  osg::Vec3d guardedMove(const osg::Vec3d& from, const osg::Vec3d& to) const;

  // look = the unit `direction` (ignored if zero or not finite), keeping the up axis.
  void setLook(const osg::Vec3d& direction);
  // Turns the look direction toward `target` by at most turn rate · dt.
  void turnToward(const osg::Vec3d& target, double dt);

  // The view.
  osg::Vec3d _eye{0.0, 0.0, 0.0};
  osg::Vec3d _look{0.0, 1.0, 0.0};    // unit
  osg::Vec3d _side{1.0, 0.0, 0.0};    // unit, last well-defined look × up
  osg::Vec3d _up{0.0, 0.0, 1.0};      // unit
  osg::Vec3d _center{0.0, 1.0, 0.0};  // of the mouse navigation
  osg::ref_ptr<osg::Node> _node;
  osg::ref_ptr<RoadmapNode> _roadmapNode;

 private:
  void drag(const osgGA::GUIEventAdapter& ea);

  const char* _name;
  double _maxSpeed;
  double _turnRate;
  float _cameraRadius;
  std::string _lastError;
  float _mouseX = 0.0f, _mouseY = 0.0f;  // normalized, of the last PUSH or DRAG
};

}  // namespace osgCamCtl
