#pragma once
// A synthetic camera view of the real marker card (media/marker/card.png): the card image
// warped into a frame by the exact homography K [r1 r2 t] of a known pose, so detection,
// pose and color sampling can be checked against the truth. (The sample video of
// tools/make-sample-video renders the card with OSG and a camera model; this is the
// independent, exactly known reference.)
#include <cmath>
#include <string>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "camctl/ar/MarkerDetector.h"
#include "common/CameraIntrinsics.h"
#include "common/MarkerCard.h"

namespace camctl_test {

inline std::string cardJson() {
  return std::string(CAMCTL_SOURCE_DIR).append("/media/marker/card.json");
}

// A pose looking at the card from `distance` metres, tilted by `tiltDegrees` about the
// card's x axis and turned by `turnDegrees` about its normal, centred on (cx, cy) of the card.
inline camctl::ar::MarkerPose viewPose(double distance, double tiltDegrees, double turnDegrees,
                                       const Eigen::Vector2d& centre = Eigen::Vector2d::Zero()) {
  const double d2r = 3.14159265358979323846 / 180.0;
  // Camera looking along −z of the card (card +z toward the viewer): flip y and z.
  Eigen::Matrix3d flip;
  flip << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(tiltDegrees * d2r, Eigen::Vector3d::UnitX()).toRotationMatrix() * flip *
      Eigen::AngleAxisd(turnDegrees * d2r, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  camctl::ar::MarkerPose pose;
  pose.rotation = r;
  pose.translation =
      Eigen::Vector3d(0, 0, distance) - r * Eigen::Vector3d(centre.x(), centre.y(), 0.0);
  return pose;
}

// The card image seen through `pose`: background gray, bilinear warp of the card image
// pre-reduced to about the frame's resolution (no aliasing).
inline cv::Mat renderCardView(const camctl::common::MarkerCard& card,
                              const camctl::common::CameraIntrinsics& k,
                              const camctl::ar::MarkerPose& pose,
                              const cv::Scalar& background = cv::Scalar(90, 100, 110)) {
  cv::Mat image = cv::imread(card.imagePath(), cv::IMREAD_COLOR);
  if (image.empty()) return {};
  // Reduce the card image to ≈ 1.5 px per frame pixel at the card's distance.
  const double framePpm = k.fx / pose.translation.norm();
  double ppm = card.pixelsPerMetre();
  const double reduce = std::max(1.0, ppm / (1.5 * framePpm));
  if (reduce > 1.0) {
    cv::resize(image, image, cv::Size(), 1.0 / reduce, 1.0 / reduce, cv::INTER_AREA);
    ppm = image.cols / card.size().x();
  }
  // card-image pixel (u, v) → card metres (x, y, 1).
  Eigen::Matrix3d toMetres;
  toMetres << 1.0 / ppm, 0, 0.5 / ppm - 0.5 * card.size().x(),  //
      0, -1.0 / ppm, 0.5 * card.size().y() - 0.5 / ppm,         //
      0, 0, 1;
  Eigen::Matrix3d rt;
  rt.col(0) = pose.rotation.col(0);
  rt.col(1) = pose.rotation.col(1);
  rt.col(2) = pose.translation;
  const Eigen::Matrix3d h = k.matrix() * rt * toMetres;
  cv::Matx33d hm;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) hm(r, c) = h(r, c);
  cv::Mat frame(k.height, k.width, CV_8UC3, background);
  cv::warpPerspective(image, frame, hm, frame.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  return frame;
}

}  // namespace camctl_test
