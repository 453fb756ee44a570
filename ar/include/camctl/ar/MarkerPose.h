#pragma once
// The pose of the marker (the printed card or a planar target) in a video frame.
#include <array>
#include <optional>

#include <Eigen/Core>

#include "common/CameraIntrinsics.h"

namespace cv {
class Mat;
}

namespace camctl::common {
class MarkerCard;
}

namespace camctl::ar {

// Card frame → camera frame (OpenCV: x right, y down, z forward): X_cam = R X_card + t.
struct MarkerPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double reprojectionError = 0.0;  // RMS over the tag (or target) corners, pixels
  int tags = 0;                    // card tags the pose was computed from (0: a target)

  // The pose of OpenCV's solvePnP result (a Rodrigues vector and a translation, CV_64F).
  static MarkerPose fromRodrigues(const cv::Mat& rvec, const cv::Mat& tvec);

  // Pixel position of a card-frame point; nullopt behind the camera.
  std::optional<Eigen::Vector2d> project(const common::CameraIntrinsics& k,
                                         const Eigen::Vector3d& p) const;
};

// The card's corners (top-left, top-right, bottom-right, bottom-left) in frame pixels; NaN
// for a corner behind the camera.
std::array<Eigen::Vector2d, 4> cardCorners(const common::MarkerCard& card, const MarkerPose& pose,
                                           const common::CameraIntrinsics& intrinsics);

}  // namespace camctl::ar
