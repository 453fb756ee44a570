#pragma once
// Artist control (thesis ch. 4 §6.2, Fig. 18): the vertigo shot (dolly zoom). The focal
// length changes over the shot (here: the vertical field of view, its equivalent for a
// fixed sensor) while the camera moves along its line of sight so that the subject keeps
// its size on screen: distance(t) tan(fovy(t) / 2) = distance(0) tan(fovy(0) / 2). The
// background's perceived depth would drift out of control with fixed stereo; a
// StereoRig under the camera holds the perceived range (or follows a TargetRangeTrack).
#include <osg/Camera>
#include <osg/Matrixd>
#include <osg/Vec3d>

namespace osgCamCtl {

struct VertigoShot {
  osg::Vec3d subject;                    // the point that keeps its screen size
  osg::Vec3d direction{0.0, -1.0, 0.0};  // from the subject toward the camera
  osg::Vec3d up{0.0, 0.0, 1.0};
  double startDistance = 10.0;  // camera to subject at t = 0
  double startFovy = 60.0;      // degrees, vertical
  double endFovy = 20.0;        // degrees
  double duration = 1.0;        // seconds
  double aspect = 4.0 / 3.0;
  double zNear = 0.1;
  double zFar = 1000.0;

  // Throws camctl::Error naming the first bad field.
  void validate() const;
  // Linear in time, clamped to [0, duration].
  double fovy(double time) const;
  double distance(double time) const;
  osg::Matrixd viewMatrix(double time) const;
  osg::Matrixd projectionMatrix(double time) const;
  // Sets `camera`'s view and projection for `time` (use with no manipulator).
  void apply(osg::Camera& camera, double time) const;
};

}  // namespace osgCamCtl
