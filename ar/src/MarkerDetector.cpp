#include "camctl/ar/MarkerDetector.h"

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "camctl/Error.h"

namespace camctl::ar {

namespace {

// The pixels covering `points`, clipped to `whole`.
cv::Rect pixelBox(const std::vector<Eigen::Vector2d>& points, const cv::Rect& whole) {
  double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
  for (const Eigen::Vector2d& p : points) {
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  if (points.empty()) return {};
  const auto clamp = [](double v, int hi) {
    return static_cast<int>(std::clamp(v, -1.0, hi + 1.0));
  };
  return cv::Rect(
             cv::Point(clamp(std::floor(x0), whole.width), clamp(std::floor(y0), whole.height)),
             cv::Point(clamp(std::ceil(x1), whole.width) + 1,
                       clamp(std::ceil(y1), whole.height) + 1)) &
         whole;
}

}  // namespace

std::optional<Eigen::Vector2d> MarkerPose::project(const common::CameraIntrinsics& k,
                                                   const Eigen::Vector3d& p) const {
  const Eigen::Vector3d c = rotation * p + translation;
  if (c.z() <= 1e-6) return std::nullopt;
  return k.project(c);
}

MarkerPose MarkerPose::fromRodrigues(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  MarkerPose pose;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) pose.rotation(i, j) = r(i, j);
    pose.translation[i] = tvec.at<double>(i);
  }
  return pose;
}

std::array<Eigen::Vector2d, 4> cardCorners(const common::MarkerCard& card, const MarkerPose& pose,
                                           const common::CameraIntrinsics& intrinsics) {
  const double x = 0.5 * card.size().x(), y = 0.5 * card.size().y();
  const Eigen::Vector3d corners[4] = {{-x, y, 0}, {x, y, 0}, {x, -y, 0}, {-x, -y, 0}};
  std::array<Eigen::Vector2d, 4> pixels;
  for (int i = 0; i < 4; ++i)
    pixels[i] = pose.project(intrinsics, corners[i])
                    .value_or(Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
  return pixels;
}

MarkerDetector::MarkerDetector(const common::MarkerCard& card,
                               const MarkerDetectorSettings& settings)
    : _card(card), _settings(settings) {
  if (!(settings.decimate == 0.0f || (settings.decimate >= 1.0f && settings.decimate <= 8.0f)))
    throw Error("marker detector: decimation must lie in [1, 8] (or 0: from the frame width)");
  if (settings.detectWidth < 64)
    throw Error("marker detector: the detection width must be at least 64 pixels");
  if (settings.fullFrameInterval < 1)
    throw Error("marker detector: the full-frame interval must be at least 1 frame");
  _family = tag36h11_create();
  _detector = apriltag_detector_create();
  apriltag_detector_add_family(_detector, _family);
  _detector->nthreads = std::max(1, settings.threads);
  _detector->refine_edges = true;
}

MarkerDetector::~MarkerDetector() {
  apriltag_detector_destroy(_detector);
  tag36h11_destroy(_family);
}

float MarkerDetector::decimationFor(int width) const {
  if (_settings.decimate > 0.0f) return _settings.decimate;
  // libapriltag decimates by whole factors (1.5 aside), so round down.
  return static_cast<float>(std::clamp(width / _settings.detectWidth, 1, 8));
}

std::vector<TagDetection> MarkerDetector::detectIn(const cv::Mat& gray, const cv::Rect& region) {
  const cv::Mat roi = gray(region);
  // libapriltag reads rows with a stride; a ROI of a continuous Mat is such a view.
  image_u8_t image{roi.cols, roi.rows, static_cast<int32_t>(roi.step[0]), roi.data};
  zarray_t* found = apriltag_detector_detect(_detector, &image);
  std::vector<TagDetection> detections;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(found, i, &det);
    TagDetection d;
    d.id = det->id;
    d.hamming = det->hamming;
    d.decisionMargin = det->decision_margin;
    // libapriltag's pixel i spans [i, i + 1] (centre i + ½); OpenCV's is centred on i.
    for (int c = 0; c < 4; ++c) {
      d.corners[c] = Eigen::Vector2d(det->p[c][0] - kApriltagPixelOffset + region.x,
                                     det->p[c][1] - kApriltagPixelOffset + region.y);
    }
    detections.push_back(d);
  }
  apriltag_detections_destroy(found);
  return detections;
}

std::vector<TagDetection> MarkerDetector::detect(const cv::Mat& gray) {
  if (gray.empty() || gray.type() != CV_8UC1)
    throw Error("marker detector: needs an 8-bit gray image");
  const cv::Rect whole(0, 0, gray.cols, gray.rows);
  _detector->quad_decimate = decimationFor(gray.cols);
  _lastUsedRoi = false;
  std::vector<TagDetection> detections;
  bool cardTagSeen = false;
  const auto seesCardTag = [&](const std::vector<TagDetection>& list) {
    return std::any_of(list.begin(), list.end(),
                       [&](const TagDetection& d) { return _card.findTag(d.id) != nullptr; });
  };
  if (_settings.regionOfInterest && _lastBox.area() > 0 &&
      _roiSearches < _settings.fullFrameInterval) {
    const int grow =
        static_cast<int>(_settings.roiMargin * std::max(_lastBox.width, _lastBox.height));
    const cv::Rect roi = cv::Rect(_lastBox.x - grow, _lastBox.y - grow, _lastBox.width + 2 * grow,
                                  _lastBox.height + 2 * grow) &
                         whole;
    if (roi.area() > 0 && roi.area() < whole.area()) {
      detections = detectIn(gray, roi);
      cardTagSeen = seesCardTag(detections);
      _lastUsedRoi = cardTagSeen;
    }
  }
  if (!cardTagSeen) {
    detections = detectIn(gray, whole);
    cardTagSeen = seesCardTag(detections);
  }
  _roiSearches = _lastUsedRoi ? _roiSearches + 1 : 0;
  // The next ROI: the bounding box of this frame's card tags.
  _lastBox = cv::Rect();
  if (cardTagSeen) {
    std::vector<Eigen::Vector2d> corners;
    for (const TagDetection& d : detections)
      if (_card.findTag(d.id)) corners.insert(corners.end(), d.corners.begin(), d.corners.end());
    _lastBox = pixelBox(corners, whole);
  }
  return detections;
}

std::optional<MarkerPose> MarkerDetector::estimatePose(
    const std::vector<TagDetection>& detections, const common::CameraIntrinsics& intrinsics) const {
  std::optional<MarkerPose> pose = poseFromTags(detections, intrinsics, -1);
  const int tags = pose ? pose->tags : 0;
  if (tags < 2 || pose->reprojectionError <= _settings.maxTagDisagreement) return pose;
  // The tags disagree (one partly covered, by a hand say, still decodes with a corner off):
  // the pose without the tag that fits worst, when the others agree.
  std::optional<MarkerPose> best;
  for (int left = 0; left < static_cast<int>(detections.size()); ++left) {
    if (!_card.findTag(detections[left].id)) continue;
    std::optional<MarkerPose> without = poseFromTags(detections, intrinsics, left);
    if (without && (!best || without->reprojectionError < best->reprojectionError)) best = without;
  }
  return best && best->reprojectionError <= _settings.maxTagDisagreement ? best : pose;
}

std::optional<MarkerPose> MarkerDetector::poseFromTags(const std::vector<TagDetection>& detections,
                                                       const common::CameraIntrinsics& intrinsics,
                                                       int leftOut) const {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  int tags = 0;
  for (int i = 0; i < static_cast<int>(detections.size()); ++i) {
    const TagDetection& d = detections[i];
    const common::MarkerTag* tag = _card.findTag(d.id);
    if (!tag || i == leftOut) continue;
    ++tags;
    for (int c = 0; c < 4; ++c) {
      object.emplace_back(tag->corners[c].x(), tag->corners[c].y(), 0.0);
      image.emplace_back(d.corners[c].x(), d.corners[c].y());
    }
  }
  if (tags == 0) return std::nullopt;
  const cv::Matx33d k(intrinsics.fx, 0, intrinsics.cx, 0, intrinsics.fy, intrinsics.cy, 0, 0, 1);
  cv::Mat rvec, tvec;
  bool solved = false;
  try {
    solved = cv::solvePnP(object, image, k, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE);
    if (solved && tags > 1) {
      cv::solvePnPRefineLM(object, image, k, cv::noArray(), rvec, tvec);
    }
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  if (!solved) return std::nullopt;
  MarkerPose pose = MarkerPose::fromRodrigues(rvec, tvec);
  pose.tags = tags;
  double sum = 0.0;
  for (std::size_t i = 0; i < object.size(); ++i) {
    const auto p = pose.project(intrinsics, Eigen::Vector3d(object[i].x, object[i].y, 0.0));
    if (!p) return std::nullopt;
    sum += (*p - Eigen::Vector2d(image[i].x, image[i].y)).squaredNorm();
  }
  pose.reprojectionError = std::sqrt(sum / static_cast<double>(object.size()));
  // The card faces the camera (+z of the card toward the viewer): its normal points back.
  const Eigen::Vector3d normal = pose.rotation.col(2);
  if (normal.dot(pose.translation) > 0.0) return std::nullopt;
  if (pose.reprojectionError > _settings.maxReprojectionError) return std::nullopt;
  return pose;
}

cv::Rect MarkerDetector::cardBox(const MarkerPose& pose, const common::CameraIntrinsics& intrinsics,
                                 const cv::Size& frame) const {
  // The whole card, not only the tags seen: a tag outside the view so far lies inside it.
  const std::array<Eigen::Vector2d, 4> corners = cardCorners(_card, pose, intrinsics);
  for (const Eigen::Vector2d& c : corners)
    if (!c.allFinite()) return {};
  return pixelBox({corners.begin(), corners.end()}, cv::Rect(cv::Point(0, 0), frame));
}

std::optional<MarkerPose> MarkerDetector::locate(const cv::Mat& gray,
                                                 const common::CameraIntrinsics& intrinsics) {
  const std::vector<TagDetection> detections = detect(gray);
  std::optional<MarkerPose> pose = estimatePose(detections, intrinsics);
  if (!pose) _lastBox = cv::Rect();
  if (pose) _lastBox |= cardBox(*pose, intrinsics, gray.size());
  _stats = PoseStats{static_cast<int>(detections.size()), pose ? pose->tags : 0, 0.0};
  if (pose)
    _stats.confidence =
        std::clamp(1.0 - pose->reprojectionError / _settings.maxReprojectionError, 0.0, 1.0);
  return pose;
}

}  // namespace camctl::ar
