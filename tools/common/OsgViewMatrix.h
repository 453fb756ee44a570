#pragma once
// The OSG view matrix of an OpenCV camera pose (thesis ch. 5 §5: the object is rendered
// with the video camera's pose of the marker card), used by camctl-ar's ObjectRenderer
// and camctl-make-sample-video's CardScene.
#include <Eigen/Core>
#include <osg/Matrixd>

namespace camctl::common {

// OpenCV camera (x right, y down, z forward) → OSG eye (x right, y up, −z forward):
// X_eye = F (R X + t), F = diag(1, −1, −1), for the pose (R, t) that maps card (or world)
// coordinates X into the OpenCV camera. osg::Matrixd multiplies row vectors, so it holds
// the transpose.
inline osg::Matrixd osgViewMatrix(const Eigen::Matrix3d& rotation,
                                  const Eigen::Vector3d& translation) {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.topLeftCorner<3, 3>() = rotation;
  view.topRightCorner<3, 1>() = translation;
  view.row(1) *= -1.0;
  view.row(2) *= -1.0;
  osg::Matrixd matrix;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) matrix(c, r) = view(r, c);
  return matrix;
}

}  // namespace camctl::common
