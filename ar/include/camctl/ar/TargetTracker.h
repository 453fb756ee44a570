#pragma once
// Finds and follows a planar natural-feature target (common/PlanarTarget.h; thesis ch. 5
// Fig. 19, "a known surface like the cover of a book") in video frames, as MarkerDetector
// does the card's AprilTags:
//   detection  ORB or AKAZE features of the frame (decimated to detectWidth, or the region
//              around the last pose first) matched to the target image's (Hamming,
//              Lowe's ratio test), a RANSAC homography (cv::findHomography, USAC) with at
//              least minInliers inliers;
//   tracking   pyramidal KLT (cv::calcOpticalFlowPyrLK) of the inliers from frame to frame
//              and a RANSAC homography on them; re-detection when the tracked inlier share
//              or the confidence drops, and every redetectInterval frames (KLT drifts);
//   refinement each frame's inliers are aligned once more against the target image itself,
//              warped into the frame by the homography (gain and offset matched, KLT at
//              one pyramid level), and the homography refitted: feature positions from a
//              decimated frame and KLT's frame-to-frame drift do not reach the pose;
//   pose       the target's four corners through the homography, cv::solvePnP IPPE.
// A homography is rejected unless its corners form a convex quadrilateral of the target's
// orientation, of a plausible area, in front of the camera, facing it, and consistent with
// the intrinsics (the IPPE pose reprojects the corners within maxReprojectionError): the
// target is never reported where it is not.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "camctl/ar/PoseSource.h"
#include "common/CameraIntrinsics.h"
#include "common/MarkerCard.h"

namespace cv {
class Feature2D;
class DescriptorMatcher;
}  // namespace cv

namespace camctl::ar {

enum class FeatureType { Orb, Akaze };
const char* featureName(FeatureType type);

struct TargetTrackerSettings {
  FeatureType features = FeatureType::Orb;
  int minTargetFeatures = 40;  // fewer in the target image: not trackable (camctl::Error)
  int maxTargetFeatures = 3000;
  int maxFrameFeatures = 2000;  // ORB's cap per detection
  int detectWidth = 640;        // detection works on a region decimated to this width
  double ratio = 0.8;           // Lowe's ratio test
  double ransacPixels = 3.0;    // homography inlier threshold, frame pixels
  int minInliers = 15;
  int maxTrackedPoints = 250;         // inliers kept for KLT and the refinement (evenly thinned)
  double minConfidence = 0.35;        // tracking below it: re-detect
  double minTrackedShare = 0.5;       // tracked inliers / points seeded at the last detection
  int redetectInterval = 10;          // frames between re-detections while tracking
  double roiMargin = 0.3;             // ROI = last corners' bounding box grown by this × its size
  double maxReprojectionError = 4.0;  // pixels (at least; 1 % of the target's diagonal)
  bool refine = true;                 // align to the warped target image (see above)
};

class TargetTracker : public PoseSource {
 public:
  // `target`: a tag-less MarkerCard (common/PlanarTarget.h); its image is read again here.
  // Throws camctl::Error naming the image when it has fewer than minTargetFeatures.
  explicit TargetTracker(const common::MarkerCard& target,
                         const TargetTrackerSettings& settings = {});
  ~TargetTracker() override;
  TargetTracker(const TargetTracker&) = delete;
  TargetTracker& operator=(const TargetTracker&) = delete;

  std::optional<MarkerPose> locate(const cv::Mat& gray,
                                   const common::CameraIntrinsics& intrinsics) override;
  PoseStats lastStats() const override { return _stats; }

  int targetFeatures() const { return static_cast<int>(_targetPoints.size()); }
  // Whether the last locate() detected (matched features) rather than tracked (KLT).
  bool lastDetected() const { return _lastDetected; }
  // The homography target-image pixel → frame pixel of the last located frame.
  const std::optional<cv::Matx33d>& homography() const { return _homography; }
  void reset();

 private:
  struct Fit {
    cv::Matx33d h;
    std::vector<cv::Point2f> target, frame;  // the inliers
    int features = 0;
    double confidence = 0.0;
    MarkerPose pose;
  };
  std::optional<Fit> detect(const cv::Mat& gray, const cv::Rect& region,
                            const common::CameraIntrinsics& k);
  std::optional<Fit> track(const cv::Mat& gray, const common::CameraIntrinsics& k);
  std::optional<Fit> fit(const std::vector<cv::Point2f>& target,
                         const std::vector<cv::Point2f>& frame, int features, double share,
                         const common::CameraIntrinsics& k) const;
  // The fit aligned against the warped target image; `fit` itself when that fails.
  Fit refined(const cv::Mat& gray, Fit fit, const common::CameraIntrinsics& k) const;
  std::optional<MarkerPose> plausiblePose(const cv::Matx33d& h,
                                          const common::CameraIntrinsics& k) const;
  cv::Rect searchRegion(const cv::Size& frame) const;

  const common::MarkerCard& _target;
  TargetTrackerSettings _settings;
  cv::Ptr<cv::Feature2D> _detector;
  cv::Ptr<cv::DescriptorMatcher> _matcher;
  std::vector<cv::Point2f> _targetPoints;  // target-image pixels
  cv::Mat _targetDescriptors;
  cv::Mat _targetGray;
  cv::Size _targetSize;
  // Tracking state: the last frame, the tracked points and their target positions.
  cv::Mat _previous;
  std::vector<cv::Point2f> _trackTarget, _trackFrame;
  std::size_t _seeded = 0;
  int _framesSinceDetection = 0;
  std::optional<cv::Matx33d> _homography;
  PoseStats _stats;
  bool _lastDetected = false;
};

}  // namespace camctl::ar
