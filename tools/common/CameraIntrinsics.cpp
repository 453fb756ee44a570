#include "common/CameraIntrinsics.h"

#include <cmath>
#include <filesystem>
#include <numbers>

#include <opencv2/core.hpp>

#include "camctl/Error.h"

namespace camctl::common {

CameraIntrinsics CameraIntrinsics::fromVerticalFov(double degrees, int width, int height) {
  if (!(degrees > 0.0 && degrees < 180.0))
    throw Error("field of view must lie in (0, 180) degrees, not " + std::to_string(degrees));
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fy = 0.5 * height / std::tan(0.5 * degrees * std::numbers::pi / 180.0);
  k.fx = k.fy;
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

CameraIntrinsics CameraIntrinsics::readOpenCv(const std::string& path, int width, int height) {
  const std::string what = "intrinsics '" + path + "': ";
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw Error(what + "no such file");
  cv::Mat matrix;
  int fileWidth = 0, fileHeight = 0;
  try {
    cv::FileStorage storage(path, cv::FileStorage::READ);
    if (!storage.isOpened()) throw Error(what + "not an OpenCV YAML/XML/JSON file");
    for (const char* key : {"camera_matrix", "cameraMatrix", "K"}) {
      if (!storage[key].empty()) {
        storage[key] >> matrix;
        break;
      }
    }
    if (!storage["image_width"].empty()) storage["image_width"] >> fileWidth;
    if (!storage["image_height"].empty()) storage["image_height"] >> fileHeight;
  } catch (const cv::Exception& e) {
    throw Error(what + "cannot parse it (" + e.err + ")");
  }
  if (matrix.empty()) throw Error(what + "no camera_matrix in it");
  if (matrix.rows != 3 || matrix.cols != 3) throw Error(what + "camera_matrix must be 3x3");
  matrix.convertTo(matrix, CV_64F);
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = matrix.at<double>(0, 0);
  k.fy = matrix.at<double>(1, 1);
  k.cx = matrix.at<double>(0, 2);
  k.cy = matrix.at<double>(1, 2);
  if (!(std::isfinite(k.fx) && std::isfinite(k.fy) && std::isfinite(k.cx) && std::isfinite(k.cy)) ||
      k.fx <= 0.0 || k.fy <= 0.0)
    throw Error(what + "camera_matrix needs positive, finite focal lengths");
  if (fileWidth > 0 && fileHeight > 0 && (fileWidth != width || fileHeight != height)) {
    // Calibrated at another resolution: scale about the pixel-centre convention.
    const double sx = double(width) / fileWidth, sy = double(height) / fileHeight;
    k.fx *= sx;
    k.fy *= sy;
    k.cx = (k.cx + 0.5) * sx - 0.5;
    k.cy = (k.cy + 0.5) * sy - 0.5;
  }
  return k;
}

Eigen::Matrix3d CameraIntrinsics::matrix() const {
  Eigen::Matrix3d m;
  m << fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0;
  return m;
}

double CameraIntrinsics::verticalFovDegrees() const {
  return 2.0 * std::atan(0.5 * height / fy) * 180.0 / std::numbers::pi;
}

}  // namespace camctl::common
