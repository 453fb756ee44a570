#pragma once
// Pinhole intrinsics of a video camera (OpenCV convention: pixel centres at integer
// coordinates, x right, y down, z forward): the camera that filmed camctl-ar's input, and
// the simulated one of camctl-make-sample-video. camctl-ar's renderer builds its
// projection from the same numbers, so the object lines up with the marker (ch. 5 §5: the
// rendering is embedded into the video).
#include <string>

#include <Eigen/Core>

namespace camctl::common {

struct CameraIntrinsics {
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  int width = 0, height = 0;

  // Square pixels, principal point at the image centre, vertical field of view in degrees
  // (0, 180). Throws camctl::Error outside that range.
  static CameraIntrinsics fromVerticalFov(double degrees, int width, int height);
  // An OpenCV FileStorage file (YAML/XML/JSON) with a 3×3 "camera_matrix" (also accepted:
  // "cameraMatrix", "K") and optionally "image_width"/"image_height"; a matrix for another
  // image size is scaled to (width, height). Throws camctl::Error naming the file.
  static CameraIntrinsics readOpenCv(const std::string& path, int width, int height);
  // The same from the file's text; `name` names it in errors.
  static CameraIntrinsics parseOpenCv(const std::string& text, const std::string& name, int width,
                                      int height);

  // The pixel of a point in camera coordinates (z > 0; the caller checks).
  Eigen::Vector2d project(const Eigen::Vector3d& camera) const {
    return {fx * camera.x() / camera.z() + cx, fy * camera.y() / camera.z() + cy};
  }
  Eigen::Matrix3d matrix() const;
  double verticalFovDegrees() const;
};

}  // namespace camctl::common
