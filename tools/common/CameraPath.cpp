#include "common/CameraPath.h"

#include <osg/Quat>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <numbers>
#include <string_view>
#include <system_error>
#include <vector>

#include "camctl/Error.h"

namespace camctl::view {

namespace {

constexpr double kDegrees = std::numbers::pi / 180.0;

double homeDistance(const osg::BoundingSphere& bound, double fovy, double aspect) {
  // Half of the smaller field of view, as computeHomePosition takes it from the frustum.
  const double halfVertical = 0.5 * fovy * kDegrees;
  const double halfHorizontal = std::atan(std::tan(halfVertical) * aspect);
  const double half = std::min(halfVertical, halfHorizontal);
  return bound.radius() / std::sin(half);
}

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> result;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    std::size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    if (j > i) result.push_back(line.substr(i, j - i));
    i = j;
  }
  return result;
}

}  // namespace

LookAt CameraPath::home(const osg::BoundingSphere& bound, double fovy, double aspect) {
  const osg::Vec3d center = bound.center();
  return {center - osg::Vec3d(0.0, homeDistance(bound, fovy, aspect), 0.0), center,
          osg::Vec3d(0.0, 0.0, 1.0)};
}

CameraPath CameraPath::fixed(const LookAt& lookAt) {
  osg::Vec3d forward = lookAt.center - lookAt.eye;
  if (forward.length() <= 1e-12 * std::max(1.0, lookAt.eye.length()))
    throw camctl::Error("the camera's eye and center are the same point");
  osg::Vec3d up = lookAt.up;
  if (up.length() == 0.0) throw camctl::Error("option '--up': the up vector is zero");
  forward.normalize();
  up.normalize();
  if ((forward ^ up).length() < 1e-6)
    throw camctl::Error("option '--up': the up vector is parallel to the view direction");
  CameraPath path;
  path._kind = Kind::Fixed;
  path._lookAt = lookAt;
  return path;
}

CameraPath CameraPath::orbit(const osg::BoundingSphere& bound, double fovy, double aspect) {
  CameraPath path;
  path._kind = Kind::Orbit;
  path._lookAt = home(bound, fovy, aspect);
  const double distance = homeDistance(bound, fovy, aspect);
  const double elevation = kOrbitElevation * kDegrees;
  path._lookAt.eye = bound.center() + osg::Vec3d(0.0, -distance * std::cos(elevation),
                                                 distance * std::sin(elevation));
  return path;
}

CameraPath CameraPath::animation(osg::ref_ptr<osg::AnimationPath> animationPath) {
  CameraPath path;
  path._kind = Kind::Animation;
  // Sampling at the last time must give the last control point, not wrap to the first.
  animationPath->setLoopMode(osg::AnimationPath::NO_LOOPING);
  path._path = animationPath;
  return path;
}

osg::ref_ptr<osg::AnimationPath> CameraPath::readAnimationPath(const std::string& file) {
  auto fail = [&](const std::string& why) {
    return camctl::Error("cannot read camera path '" + file + "': " + why);
  };
  std::error_code error;
  if (!std::filesystem::exists(file, error)) throw fail("file not found");
  if (std::filesystem::is_directory(file, error)) throw fail("is a directory");
  std::ifstream in(file);
  if (!in) throw fail(std::strerror(errno));
  return parseAnimationPath(in, file);
}

osg::ref_ptr<osg::AnimationPath> CameraPath::parseAnimationPath(std::istream& in,
                                                                const std::string& name) {
  auto fail = [&](const std::string& why) {
    return camctl::Error("cannot read camera path '" + name + "': " + why);
  };
  osg::ref_ptr<osg::AnimationPath> path = new osg::AnimationPath;
  std::string line;
  double previousTime = 0.0;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::vector<std::string_view> fields = words(line);
    if (fields.empty() || fields.front().front() == '#') continue;
    const std::string where = "line " + std::to_string(number) + ": ";
    double v[8];
    bool ok = fields.size() == 8;
    for (std::size_t i = 0; ok && i < 8; ++i) {
      const auto [end, status] =
          std::from_chars(fields[i].data(), fields[i].data() + fields[i].size(), v[i]);
      ok = status == std::errc() && end == fields[i].data() + fields[i].size() &&
           std::isfinite(v[i]);
    }
    if (!ok) throw fail(where + "expected 8 numbers 'time x y z qx qy qz qw'");
    if (!path->empty() && v[0] <= previousTime)
      throw fail(where + "time " + std::string(fields[0]) + " does not increase");
    osg::Quat rotation(v[4], v[5], v[6], v[7]);
    const double length = rotation.length();
    if (length < 1e-9) throw fail(where + "the rotation quaternion is zero");
    // Components near DBL_MAX overflow the length (normalizing would give NaN).
    if (!std::isfinite(length)) throw fail(where + "the rotation quaternion is too large");
    rotation /= length;
    path->insert(v[0], osg::AnimationPath::ControlPoint(osg::Vec3d(v[1], v[2], v[3]), rotation));
    previousTime = v[0];
  }
  if (in.bad()) throw fail("read error");
  if (path->empty()) throw fail("no control points");
  return path;
}

osg::Matrixd CameraPath::viewMatrix(int frame, int frameCount) const {
  switch (_kind) {
    case Kind::Fixed:
      break;
    case Kind::Orbit: {
      // frameCount steps make one full turn: the frame after the last would be frame 0.
      const double angle = 2.0 * std::numbers::pi * frame / frameCount;
      const osg::Matrixd turn = osg::Matrixd::rotate(angle, _lookAt.up);
      const osg::Vec3d offset = (_lookAt.eye - _lookAt.center) * turn;
      return osg::Matrixd::lookAt(_lookAt.center + offset, _lookAt.center, _lookAt.up);
    }
    case Kind::Animation: {
      // Evenly over [first, last], both ends included.
      const double first = _path->getFirstTime(), last = _path->getLastTime();
      const double time =
          frameCount > 1 ? first + (last - first) * frame / (frameCount - 1) : first;
      osg::AnimationPath::ControlPoint point;
      _path->getInterpolatedControlPoint(time, point);
      // A control point is the camera's pose in the world; the view matrix is its inverse
      // (as in osgGA::AnimationPathManipulator).
      osg::Matrixd view;
      point.getInverse(view);
      return view;
    }
  }
  return osg::Matrixd::lookAt(_lookAt.eye, _lookAt.center, _lookAt.up);
}

}  // namespace camctl::view
