#pragma once
// Where the camera is in each frame: a fixed look-at, a recorded osg::AnimationPath
// sampled evenly over its duration, or an orbit around the scene's bounding sphere.
// Frames are addressed by index so that the same path gives the same pictures however
// fast they are rendered.
#include <iosfwd>
#include <string>

#include <osg/AnimationPath>
#include <osg/BoundingSphere>
#include <osg/Matrixd>
#include <osg/Vec3d>
#include <osg/ref_ptr>

namespace camctl::view {

struct LookAt {
  osg::Vec3d eye, center, up;
};

class CameraPath {
 public:
  // osgviewer's home position (osgGA::CameraManipulator::computeHomePosition): from -y
  // toward the sphere's center, z up, just far enough that the sphere fills the smaller
  // field of view of a perspective with vertical angle `fovy` (degrees) and `aspect`.
  static LookAt home(const osg::BoundingSphere& bound, double fovy, double aspect);

  // Throws camctl::Error if eye == center or up is parallel to the view direction.
  static CameraPath fixed(const LookAt& lookAt);
  // One turn around the up (z) axis through the sphere's center at the home distance,
  // starting in the home direction and raised by kOrbitElevation so that flat scenes
  // (terrain, towns) are not seen edge-on.
  static CameraPath orbit(const osg::BoundingSphere& bound, double fovy, double aspect);
  static CameraPath animation(osg::ref_ptr<osg::AnimationPath> path);

  // Reads the text format osgviewer records ('z' key) and osg::AnimationPath::write
  // writes: one control point per line, "time x y z qx qy qz qw". Parsed here rather
  // than with osg::AnimationPath::read, which loops forever on malformed text and
  // silently drops a last line without a newline. Blank lines and '#' comments are
  // skipped; times must increase. Throws camctl::Error("cannot read camera path ...").
  static osg::ref_ptr<osg::AnimationPath> readAnimationPath(const std::string& file);
  // The same from a stream; `name` names it in errors.
  static osg::ref_ptr<osg::AnimationPath> parseAnimationPath(std::istream& in,
                                                             const std::string& name);

  static constexpr double kOrbitElevation = 20.0;  // degrees above the center

  // View matrix of frame `frame` of `frameCount` (0 <= frame < frameCount).
  osg::Matrixd viewMatrix(int frame, int frameCount) const;

 private:
  enum class Kind { Fixed, Orbit, Animation };
  Kind _kind = Kind::Fixed;
  LookAt _lookAt;  // Fixed: the camera; Orbit: center, start eye and up axis
  osg::ref_ptr<osg::AnimationPath> _path;
};

}  // namespace camctl::view
