#include "osgCamCtl/VertigoShot.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "camctl/Error.h"

namespace osgCamCtl {

namespace {
void require(bool ok, const char* what, double value) {
  if (ok) return;
  std::ostringstream message;
  message << "VertigoShot: " << what << " (got " << value << ")";
  throw camctl::Error(message.str());
}
}  // namespace

void VertigoShot::validate() const {
  require(std::isfinite(startDistance) && startDistance > 0.0,
          "start distance must be positive and finite", startDistance);
  require(startFovy > 0.0 && startFovy < 180.0, "start fovy must lie in (0, 180) degrees",
          startFovy);
  require(endFovy > 0.0 && endFovy < 180.0, "end fovy must lie in (0, 180) degrees", endFovy);
  require(std::isfinite(duration) && duration > 0.0, "duration must be positive", duration);
  require(std::isfinite(aspect) && aspect > 0.0, "aspect must be positive", aspect);
  require(zNear > 0.0 && zNear < zFar && std::isfinite(zFar),
          "near plane must satisfy 0 < near < far", zNear);
  require(direction.length2() > 0.0, "direction must not be zero", direction.length());
}

double VertigoShot::fovy(double time) const {
  const double t = std::clamp(time / duration, 0.0, 1.0);
  return startFovy + t * (endFovy - startFovy);
}

double VertigoShot::distance(double time) const {
  const double halfStart = osg::DegreesToRadians(startFovy) * 0.5;
  const double half = osg::DegreesToRadians(fovy(time)) * 0.5;
  return startDistance * std::tan(halfStart) / std::tan(half);
}

osg::Matrixd VertigoShot::viewMatrix(double time) const {
  osg::Vec3d toCamera = direction;
  toCamera.normalize();
  return osg::Matrixd::lookAt(subject + toCamera * distance(time), subject, up);
}

osg::Matrixd VertigoShot::projectionMatrix(double time) const {
  return osg::Matrixd::perspective(fovy(time), aspect, zNear, zFar);
}

void VertigoShot::apply(osg::Camera& camera, double time) const {
  camera.setViewMatrix(viewMatrix(time));
  camera.setProjectionMatrix(projectionMatrix(time));
}

}  // namespace osgCamCtl
