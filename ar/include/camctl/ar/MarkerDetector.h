#pragma once
// Finds the card's AprilTags (libapriltag, tag36h11) in video frames and the card's pose
// from their corners (OpenCV solvePnP, IPPE for planar targets). This is the "black box"
// position tracking of ch. 5 §5.1; it is kept fast by decimation (quad_decimate) and by
// searching a region of interest around the last detection first, falling back to the
// whole frame when the tag is not found there.
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "camctl/ar/MarkerPose.h"
#include "camctl/ar/PoseSource.h"
#include "common/CameraIntrinsics.h"
#include "common/MarkerCard.h"

struct apriltag_detector;
struct apriltag_family;

namespace camctl::ar {

// libapriltag's corner coordinates minus this are OpenCV pixel coordinates.
inline constexpr double kApriltagPixelOffset = 0.5;

struct TagDetection {
  int id = 0;
  // Pixels, OpenCV convention (centres at integers), in det->p order.
  std::array<Eigen::Vector2d, 4> corners;
  double decisionMargin = 0.0;
  int hamming = 0;
};

struct MarkerDetectorSettings {
  float decimate = 2.0f;              // libapriltag quad_decimate (1: full resolution)
  int threads = 2;                    // libapriltag worker threads
  bool regionOfInterest = true;       // search around the last detection first
  double roiMargin = 1.0;             // ROI = tags' bounding box grown by this × its size
  double maxReprojectionError = 4.0;  // pixels; worse poses are rejected
};

class MarkerDetector : public PoseSource {
 public:
  explicit MarkerDetector(const common::MarkerCard& card,
                          const MarkerDetectorSettings& settings = {});
  ~MarkerDetector() override;
  MarkerDetector(const MarkerDetector&) = delete;
  MarkerDetector& operator=(const MarkerDetector&) = delete;

  // All tag36h11 detections in an 8-bit gray image (ROI first when enabled and a previous
  // detection exists). Corner coordinates are in the full image.
  std::vector<TagDetection> detect(const cv::Mat& gray);
  // detect() restricted to the card's tags, then the pose; nullopt when no card tag is
  // seen or the pose is implausible.
  // PoseStats: features = tag detections, inliers = card tags in the pose, confidence =
  // 1 − reprojection error / maxReprojectionError.
  std::optional<MarkerPose> locate(const cv::Mat& gray,
                                   const common::CameraIntrinsics& intrinsics) override;
  PoseStats lastStats() const override { return _stats; }
  // Forget the last detection (the next search covers the whole frame).
  void reset() { _lastBox = cv::Rect(); }

  // Pose from detections of the card's tags (all corners together, IPPE).
  std::optional<MarkerPose> estimatePose(const std::vector<TagDetection>& detections,
                                         const common::CameraIntrinsics& intrinsics) const;

  bool lastSearchUsedRoi() const { return _lastUsedRoi; }

 private:
  std::vector<TagDetection> detectIn(const cv::Mat& gray, const cv::Rect& region);

  const common::MarkerCard& _card;
  MarkerDetectorSettings _settings;
  apriltag_detector* _detector = nullptr;
  apriltag_family* _family = nullptr;
  cv::Rect _lastBox;
  bool _lastUsedRoi = false;
  PoseStats _stats;
};

}  // namespace camctl::ar
