#include "camctl/ar/TargetTracker.h"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "camctl/Error.h"

namespace camctl::ar {

namespace {

cv::Ptr<cv::Feature2D> makeDetector(FeatureType type, int maxFeatures) {
  if (type == FeatureType::Akaze) {
    // A lower response threshold than the default (0.001): video frames are softer than
    // the digital target.
    return cv::AKAZE::create(cv::AKAZE::DESCRIPTOR_MLDB, 0, 3, 0.0005f);
  }
  return cv::ORB::create(maxFeatures, 1.2f, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 12);
}

// The target image's corners (pixel edges): top-left, top-right, bottom-right, bottom-left.
std::vector<cv::Point2f> imageCorners(const cv::Size& size) {
  const float w = static_cast<float>(size.width) - 0.5f, h = static_cast<float>(size.height) - 0.5f;
  return {{-0.5f, -0.5f}, {w, -0.5f}, {w, h}, {-0.5f, h}};
}

double cross(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& c) {
  return (b - a).cross(c - b);
}

}  // namespace

const char* featureName(FeatureType type) {
  return type == FeatureType::Akaze ? "akaze" : "orb";
}

TargetTracker::TargetTracker(const common::MarkerCard& target,
                             const TargetTrackerSettings& settings)
    : _target(target), _settings(settings) {
  const cv::Mat gray = cv::imread(target.imagePath(), cv::IMREAD_GRAYSCALE);
  if (gray.empty()) throw Error("target image '" + target.imagePath() + "': cannot read it");
  _targetSize = gray.size();
  _targetGray = gray;
  _detector = makeDetector(settings.features, settings.maxTargetFeatures);
  std::vector<cv::KeyPoint> keypoints;
  _detector->detect(gray, keypoints);
  cv::KeyPointsFilter::retainBest(keypoints, settings.maxTargetFeatures);
  _detector->compute(gray, keypoints, _targetDescriptors);
  if (static_cast<int>(keypoints.size()) < settings.minTargetFeatures) {
    throw Error("target image '" + target.imagePath() + "': only " +
                std::to_string(keypoints.size()) + " " + featureName(settings.features) +
                " features (needs at least " + std::to_string(settings.minTargetFeatures) +
                "): too small or without texture");
  }
  for (const cv::KeyPoint& k : keypoints) _targetPoints.push_back(k.pt);
  if (settings.features == FeatureType::Orb)
    _detector = makeDetector(settings.features, settings.maxFrameFeatures);
  _matcher = cv::BFMatcher::create(cv::NORM_HAMMING);
}

TargetTracker::~TargetTracker() = default;

void TargetTracker::reset() {
  _previous.release();
  _trackTarget.clear();
  _trackFrame.clear();
  _homography.reset();
}

cv::Rect TargetTracker::searchRegion(const cv::Size& frame) const {
  const cv::Rect whole(cv::Point(0, 0), frame);
  if (!_homography) return whole;
  std::vector<cv::Point2f> corners;
  cv::perspectiveTransform(imageCorners(_targetSize), corners, *_homography);
  const cv::Rect box = cv::boundingRect(corners);
  const int grow = static_cast<int>(_settings.roiMargin * std::max(box.width, box.height));
  const cv::Rect roi =
      cv::Rect(box.x - grow, box.y - grow, box.width + 2 * grow, box.height + 2 * grow) & whole;
  return roi.width >= 32 && roi.height >= 32 ? roi : whole;
}

std::optional<MarkerPose> TargetTracker::plausiblePose(const cv::Matx33d& h,
                                                       const common::CameraIntrinsics& k) const {
  // The corners must be in front (positive homogeneous w), convex, in the target's
  // orientation (not mirrored) and of a plausible area.
  std::vector<cv::Point2d> corners;
  for (const cv::Point2f& c : imageCorners(_targetSize)) {
    const cv::Vec3d p = h * cv::Vec3d(c.x, c.y, 1.0);
    if (!(p[2] > 1e-9) || !std::isfinite(p[0] / p[2]) || !std::isfinite(p[1] / p[2]))
      return std::nullopt;
    corners.emplace_back(p[0] / p[2], p[1] / p[2]);
  }
  for (int i = 0; i < 4; ++i)
    if (!(cross(corners[i], corners[(i + 1) % 4], corners[(i + 2) % 4]) > 0.0))
      return std::nullopt;  // image y down: top-left → top-right → bottom-right turns right
  double area = 0.0;        // shoelace
  for (int i = 0; i < 4; ++i) area += 0.5 * corners[i].cross(corners[(i + 1) % 4]);
  area = std::abs(area);
  const double frameArea = double(k.width) * k.height;
  if (area < 0.002 * frameArea || area < 100.0 || area > 40.0 * frameArea) return std::nullopt;

  std::vector<cv::Point3d> object;
  const Eigen::Vector2d half = 0.5 * _target.size();
  object = {{-half.x(), half.y(), 0.0},
            {half.x(), half.y(), 0.0},
            {half.x(), -half.y(), 0.0},
            {-half.x(), -half.y(), 0.0}};
  const cv::Matx33d km(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  cv::Mat rvec, tvec;
  try {
    if (!cv::solvePnP(object, corners, km, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE))
      return std::nullopt;
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  MarkerPose pose = MarkerPose::fromRodrigues(rvec, tvec);
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    const auto p = pose.project(k, Eigen::Vector3d(object[i].x, object[i].y, 0.0));
    if (!p) return std::nullopt;
    sum += (*p - Eigen::Vector2d(corners[i].x, corners[i].y)).squaredNorm();
  }
  pose.reprojectionError = std::sqrt(sum / 4.0);
  const double diagonal = cv::norm(corners[2] - corners[0]);
  if (pose.reprojectionError > std::max(_settings.maxReprojectionError, 0.01 * diagonal))
    return std::nullopt;
  // The target faces the camera.
  if (pose.rotation.col(2).dot(pose.translation) > 0.0) return std::nullopt;
  return pose;
}

std::optional<TargetTracker::Fit> TargetTracker::fit(const std::vector<cv::Point2f>& target,
                                                     const std::vector<cv::Point2f>& frame,
                                                     int features, double share,
                                                     const common::CameraIntrinsics& k) const {
  if (static_cast<int>(target.size()) < std::max(4, _settings.minInliers)) return std::nullopt;
  std::vector<unsigned char> mask;
  cv::Mat h;
  try {
    h = cv::findHomography(target, frame, cv::USAC_DEFAULT, _settings.ransacPixels, mask, 2000,
                           0.995);
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  if (h.empty()) return std::nullopt;
  Fit result;
  result.h = cv::Matx33d(h);
  result.features = features;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    result.target.push_back(target[i]);
    result.frame.push_back(frame[i]);
  }
  const int inliers = static_cast<int>(result.target.size());
  if (inliers < _settings.minInliers) return std::nullopt;
  // Enough points for the homography, few enough for a cheap KLT: evenly thinned.
  if (inliers > _settings.maxTrackedPoints) {
    std::vector<cv::Point2f> target, frame;
    for (int i = 0; i < _settings.maxTrackedPoints; ++i) {
      const std::size_t at = static_cast<std::size_t>(i) * inliers / _settings.maxTrackedPoints;
      target.push_back(result.target[at]);
      frame.push_back(result.frame[at]);
    }
    result.target.swap(target);
    result.frame.swap(frame);
  }
  // Inlier share times a saturating count term: 3 × minInliers inliers count fully.
  result.confidence =
      std::clamp(share * inliers / double(std::max<std::size_t>(1, target.size())), 0.0, 1.0) *
      std::min(1.0, inliers / (3.0 * _settings.minInliers));
  std::optional<MarkerPose> pose = plausiblePose(result.h, k);
  if (!pose) return std::nullopt;
  result.pose = *pose;
  return result;
}

TargetTracker::Fit TargetTracker::refined(const cv::Mat& gray, Fit fit,
                                          const common::CameraIntrinsics& k) const {
  std::vector<cv::Point2f> corners;
  cv::perspectiveTransform(imageCorners(_targetSize), corners, fit.h);
  const cv::Rect roi = cv::boundingRect(corners) & cv::Rect(cv::Point(0, 0), gray.size());
  if (roi.width < 16 || roi.height < 16) return fit;
  // The target image as the frame would show it, over the region it covers.
  const cv::Matx33d shift(1, 0, -roi.x, 0, 1, -roi.y, 0, 0, 1);
  cv::Mat warped, mask(roi.size(), CV_8UC1, cv::Scalar(0));
  cv::warpPerspective(_targetGray, warped, shift * fit.h, roi.size(), cv::INTER_LINEAR,
                      cv::BORDER_CONSTANT);
  std::vector<cv::Point> polygon;
  for (const cv::Point2f& c : corners)
    polygon.emplace_back(cvRound(c.x) - roi.x, cvRound(c.y) - roi.y);
  cv::fillConvexPoly(mask, polygon, cv::Scalar(255));
  const cv::Mat frame = gray(roi);
  // The camera's gain and offset (exposure, tone) to first order, so that KLT compares like
  // with like.
  cv::Scalar targetMean, targetStd, frameMean, frameStd;
  cv::meanStdDev(warped, targetMean, targetStd, mask);
  cv::meanStdDev(frame, frameMean, frameStd, mask);
  if (!(targetStd[0] > 1.0 && frameStd[0] > 1.0)) return fit;
  const double gain = frameStd[0] / targetStd[0];
  warped.convertTo(warped, CV_8U, gain, frameMean[0] - gain * targetMean[0]);
  std::vector<cv::Point2f> from, to;
  const cv::Point2f offset(static_cast<float>(roi.x), static_cast<float>(roi.y));
  std::vector<cv::Point2f> target;
  for (const cv::Point2f& p : fit.target) {
    const cv::Vec3d q = fit.h * cv::Vec3d(p.x, p.y, 1.0);
    const cv::Point2f at(static_cast<float>(q[0] / q[2]) - offset.x,
                         static_cast<float>(q[1] / q[2]) - offset.y);
    if (at.x < 8 || at.y < 8 || at.x > roi.width - 9 || at.y > roi.height - 9) continue;
    target.push_back(p);
    from.push_back(at);
  }
  if (static_cast<int>(from.size()) < _settings.minInliers) return fit;
  to = from;
  std::vector<unsigned char> status;
  std::vector<float> error;
  cv::calcOpticalFlowPyrLK(
      warped, frame, from, to, status, error, cv::Size(15, 15), 1,
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 0.01),
      cv::OPTFLOW_USE_INITIAL_FLOW);
  std::vector<cv::Point2f> keptTarget, keptFrame;
  for (std::size_t i = 0; i < status.size(); ++i) {
    if (!status[i] || cv::norm(to[i] - from[i]) > 4.0 * _settings.ransacPixels) continue;
    keptTarget.push_back(target[i]);
    keptFrame.push_back(to[i] + offset);
  }
  const double share = fit.confidence;  // the confidence stays the matching's
  std::optional<Fit> better = this->fit(keptTarget, keptFrame, fit.features, 1.0, k);
  if (!better) return fit;
  better->confidence = share;
  return *better;
}

std::optional<TargetTracker::Fit> TargetTracker::detect(const cv::Mat& gray, const cv::Rect& region,
                                                        const common::CameraIntrinsics& k) {
  const double scale = std::min(1.0, double(_settings.detectWidth) / region.width);
  cv::Mat view = gray(region);
  if (scale < 1.0) cv::resize(view, view, cv::Size(), scale, scale, cv::INTER_AREA);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  _detector->detectAndCompute(view, cv::noArray(), keypoints, descriptors);
  if (keypoints.size() < 4 || descriptors.empty()) return std::nullopt;
  std::vector<std::vector<cv::DMatch>> matches;
  _matcher->knnMatch(descriptors, _targetDescriptors, matches, 2);
  std::vector<cv::Point2f> target, frame;
  for (const auto& m : matches) {
    if (m.size() < 2 || m[0].distance >= _settings.ratio * m[1].distance) continue;
    target.push_back(_targetPoints[m[0].trainIdx]);
    const cv::Point2f p = keypoints[m[0].queryIdx].pt;
    // Keypoint coordinates of the scaled view → frame pixels (pixel centres at integers).
    frame.emplace_back(static_cast<float>((p.x + 0.5) / scale - 0.5 + region.x),
                       static_cast<float>((p.y + 0.5) / scale - 0.5 + region.y));
  }
  return fit(target, frame, static_cast<int>(keypoints.size()), 1.0, k);
}

std::optional<TargetTracker::Fit> TargetTracker::track(const cv::Mat& gray,
                                                       const common::CameraIntrinsics& k) {
  if (_previous.empty() || _trackFrame.size() < 4 || _previous.size() != gray.size())
    return std::nullopt;
  // KLT inside the region around the points (both frames cropped alike: cheaper pyramids).
  cv::Rect box = cv::boundingRect(_trackFrame);
  const int grow = std::max(40, static_cast<int>(0.25 * std::max(box.width, box.height)));
  box = cv::Rect(box.x - grow, box.y - grow, box.width + 2 * grow, box.height + 2 * grow) &
        cv::Rect(cv::Point(0, 0), gray.size());
  if (box.area() <= 0) return std::nullopt;
  const cv::Point2f offset(static_cast<float>(box.x), static_cast<float>(box.y));
  std::vector<cv::Point2f> from, to;
  for (const cv::Point2f& p : _trackFrame) from.push_back(p - offset);
  std::vector<unsigned char> status;
  std::vector<float> error;
  cv::calcOpticalFlowPyrLK(
      _previous(box), gray(box), from, to, status, error, cv::Size(21, 21), 3,
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 0.03));
  std::vector<cv::Point2f> target, frame;
  for (std::size_t i = 0; i < status.size(); ++i) {
    if (!status[i]) continue;
    target.push_back(_trackTarget[i]);
    frame.push_back(to[i] + offset);
  }
  const double share = double(target.size()) / std::max<std::size_t>(1, _seeded);
  return fit(target, frame, static_cast<int>(_trackFrame.size()), share, k);
}

std::optional<MarkerPose> TargetTracker::locate(const cv::Mat& gray,
                                                const common::CameraIntrinsics& k) {
  if (gray.empty() || gray.type() != CV_8UC1)
    throw Error("target tracker: needs an 8-bit gray image");
  const cv::Rect whole(cv::Point(0, 0), gray.size());
  std::optional<Fit> found = track(gray, k);
  _lastDetected = false;
  const bool weak = !found || found->confidence < _settings.minConfidence ||
                    double(found->target.size()) < _settings.minTrackedShare * double(_seeded);
  if (weak || ++_framesSinceDetection >= _settings.redetectInterval) {
    // The region around the last pose first, then the whole frame.
    const cv::Rect roi = searchRegion(gray.size());
    std::optional<Fit> detected = detect(gray, roi, k);
    if (!detected && roi != whole) detected = detect(gray, whole, k);
    if (detected && (weak || detected->target.size() >= found->target.size() / 2)) {
      found = std::move(detected);
      _lastDetected = true;
      _seeded = found->target.size();
      _framesSinceDetection = 0;
    }  // else: keep a weak but plausible track (a hand over half the target)
  }
  gray.copyTo(_previous);
  if (found && _settings.refine) found = refined(gray, std::move(*found), k);
  if (!found) {
    reset();
    _stats = PoseStats{};
    return std::nullopt;
  }
  _homography = found->h;
  _trackTarget = std::move(found->target);
  _trackFrame = std::move(found->frame);
  _stats = PoseStats{found->features, static_cast<int>(_trackTarget.size()), found->confidence};
  return found->pose;
}

}  // namespace camctl::ar
