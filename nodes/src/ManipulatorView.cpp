#include "ManipulatorView.h"

#include <osg/Quat>
#include <osg/Transform>

#include <algorithm>
#include <cmath>

namespace osgCamCtl::manipulator {

bool finite(const osg::Vec3d& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

osg::Vec3d worldCenter(osg::Node& node) {
  const osg::BoundingSphere& bound = node.getBound();
  osg::NodePathList paths = node.getParentalNodePaths();
  if (paths.empty()) return bound.center();
  osg::NodePath& path = paths.front();
  if (!path.empty() && path.back() == &node) path.pop_back();
  return osg::Vec3d(bound.center()) * osg::computeLocalToWorld(path);
}

void setLook(osg::Vec3d& look, osg::Vec3d& side, const osg::Vec3d& direction,
             const osg::Vec3d& up) {
  const double length = direction.length();
  if (!(length > 0.0) || !finite(direction)) return;
  look = direction / length;
  const osg::Vec3d s = look ^ up;
  if (s.length2() > 1e-12) side = s / s.length();
}

void turnToward(osg::Vec3d& look, osg::Vec3d& side, const osg::Vec3d& eye, const osg::Vec3d& target,
                double maxAngle, const osg::Vec3d& up) {
  osg::Vec3d desired = target - eye;
  const double length = desired.length();
  if (!(length > 1e-9)) return;
  desired /= length;
  const double angle = std::acos(std::clamp(look * desired, -1.0, 1.0));
  if (angle <= maxAngle) {
    setLook(look, side, desired, up);
    return;
  }
  if (maxAngle <= 0.0) return;
  // Rotate by at most maxAngle about look × desired.
  osg::Vec3d axis = look ^ desired;
  if (axis.length2() < 1e-18) axis = side ^ look;  // opposite: turn sideways about up
  if (axis.length2() < 1e-18) axis = up;
  axis.normalize();
  setLook(look, side, osg::Quat(maxAngle, axis) * look, up);
}

osg::Matrixd viewMatrix(const osg::Vec3d& eye, const osg::Vec3d& look, const osg::Vec3d& side,
                        const osg::Vec3d& up) {
  const osg::Vec3d& f = look;
  osg::Vec3d s = f ^ up;
  s = s.length2() > 1e-12 ? s / s.length() : side;
  osg::Vec3d u = s ^ f;
  u.normalize();
  osg::Matrixd view(s[0], u[0], -f[0], 0.0, s[1], u[1], -f[1], 0.0, s[2], u[2], -f[2], 0.0, 0.0,
                    0.0, 0.0, 1.0);
  view.preMultTranslate(-eye);
  return view;
}

}  // namespace osgCamCtl::manipulator
