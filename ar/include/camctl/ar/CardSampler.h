#pragma once
// Step 1 of the color tracking (thesis ch. 5 §5.2): the frame colors d_i at the card's
// sampling positions, projected with the marker pose, each the mean of a window × window
// neighbourhood (7 × 7 in the thesis) to reduce per-pixel noise, converted to CIE Lab.
// Positions whose window leaves the frame (or lies behind the camera) are NaN: not
// observed this frame.
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "camctl/ar/MarkerDetector.h"
#include "common/CameraIntrinsics.h"
#include "common/MarkerCard.h"

namespace camctl::ar {

class CardSampler {
 public:
  explicit CardSampler(const common::MarkerCard& card);

  // `bgr`: an 8-bit BGR frame. Lab colors, one per card sample, NaN where not observed.
  std::vector<Eigen::Vector3d> sample(const cv::Mat& bgr, const MarkerPose& pose,
                                      const common::CameraIntrinsics& intrinsics);
  // The pixel positions used by the last sample() (NaN where not observed).
  const std::vector<Eigen::Vector2d>& positions() const { return _positions; }

 private:
  const common::MarkerCard& _card;
  std::vector<Eigen::Vector2d> _positions;
};

}  // namespace camctl::ar
