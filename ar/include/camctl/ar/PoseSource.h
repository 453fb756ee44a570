#pragma once
// Where ArPipeline gets the marker pose of a frame (thesis ch. 5 §5.1, the "black box"
// position tracking): the printed card's AprilTags (MarkerDetector) or a planar
// natural-feature target (TargetTracker). Both give the same MarkerPose (card frame →
// camera), so the sampling, the color tracking and the render do not care which.
#include <optional>

#include <opencv2/core/mat.hpp>

#include "camctl/ar/MarkerPose.h"
#include "common/CameraIntrinsics.h"

namespace camctl::ar {

// What the last locate() saw: for the card, tag detections and card tags used; for a
// target, matched (or tracked) features and homography inliers.
struct PoseStats {
  int features = 0;
  int inliers = 0;
  double confidence = 0.0;  // [0, 1]; 0 when not located
};

class PoseSource {
 public:
  virtual ~PoseSource() = default;
  // The pose in an 8-bit gray frame, or nullopt when the marker is not there (or the pose
  // is implausible). Called once per frame, in order: sources may track between calls.
  virtual std::optional<MarkerPose> locate(const cv::Mat& gray,
                                           const common::CameraIntrinsics& intrinsics) = 0;
  virtual PoseStats lastStats() const = 0;
};

}  // namespace camctl::ar
