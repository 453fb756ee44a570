#pragma once
// Finds the card's AprilTags (libapriltag, tag36h11) in video frames and the card's pose
// from their corners (OpenCV solvePnP, IPPE for planar targets). This is the "black box"
// position tracking of ch. 5 §5.1; it is kept fast by decimation (quad_decimate, scaled to
// the frame width so that the quad search sees about detectWidth pixels at any video size;
// libapriltag's refine_edges then fits the corners on the full-resolution frame) and by
// searching a region of interest around the card's last pose first, falling back to the
// whole frame when no card tag is found there and every fullFrameInterval frames (so that a
// tag that was outside the region, e.g. of a card entering the frame, is found).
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
  // libapriltag quad_decimate (1: full resolution); 0: the frame width / detectWidth,
  // rounded down, at least 1 (2 at 1280 × 720, 3 at 1920 × 1080).
  float decimate = 0.0f;
  int detectWidth = 640;
  int threads = 2;               // libapriltag worker threads
  bool regionOfInterest = true;  // search around the last detection first
  double roiMargin = 1.0;        // ROI = the card's last bounding box grown by this × its size
  int fullFrameInterval = 10;    // at most this many ROI searches in a row, then the whole frame
  double maxReprojectionError = 4.0;  // pixels; worse poses are rejected
  // Pixels: tags whose joint pose reprojects worse than this are in disagreement; the pose
  // then leaves out the tag that fits worst (when the rest agree within it).
  double maxTagDisagreement = 1.0;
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

  // Pose from detections of the card's tags (all corners together, IPPE); a tag that
  // disagrees with the others (maxTagDisagreement) is left out.
  std::optional<MarkerPose> estimatePose(const std::vector<TagDetection>& detections,
                                         const common::CameraIntrinsics& intrinsics) const;

  bool lastSearchUsedRoi() const { return _lastUsedRoi; }
  // The quad_decimate used on frames `width` pixels wide.
  float decimationFor(int width) const;

 private:
  std::vector<TagDetection> detectIn(const cv::Mat& gray, const cv::Rect& region);
  // The pose from the card tags among `detections` except detections[leftOut] (-1: none).
  std::optional<MarkerPose> poseFromTags(const std::vector<TagDetection>& detections,
                                         const common::CameraIntrinsics& intrinsics,
                                         int leftOut) const;
  // The bounding box of the card's outline at `pose`, clipped to the frame (empty when a
  // corner lies behind the camera).
  cv::Rect cardBox(const MarkerPose& pose, const common::CameraIntrinsics& intrinsics,
                   const cv::Size& frame) const;

  const common::MarkerCard& _card;
  MarkerDetectorSettings _settings;
  apriltag_detector* _detector = nullptr;
  apriltag_family* _family = nullptr;
  cv::Rect _lastBox;
  bool _lastUsedRoi = false;
  int _roiSearches = 0;  // ROI searches since the last full-frame search
  PoseStats _stats;
};

}  // namespace camctl::ar
