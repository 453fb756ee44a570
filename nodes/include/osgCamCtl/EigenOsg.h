#pragma once
// The one place where osg vectors and matrices meet Eigen (DESIGN.md "Conventions").
#include <Eigen/Core>
#include <osg/Matrixd>
#include <osg/Vec3d>
#include <osg/Vec3f>

namespace osgCamCtl {

inline Eigen::Vector3f toEigen(const osg::Vec3f& v) {
  return {v.x(), v.y(), v.z()};
}
inline Eigen::Vector3d toEigen(const osg::Vec3d& v) {
  return {v.x(), v.y(), v.z()};
}
inline osg::Vec3f toOsg(const Eigen::Vector3f& v) {
  return {v.x(), v.y(), v.z()};
}
inline osg::Vec3d toOsg(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

// osg::Matrixd is row-vector convention (v' = v * M); Eigen is column-vector.
inline Eigen::Matrix4d toEigen(const osg::Matrixd& m) {
  Eigen::Matrix4d e;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) e(r, c) = m(c, r);
  return e;
}

}  // namespace osgCamCtl
