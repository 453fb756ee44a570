#include "camctl/ar/MarkerDetector.h"

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "camctl/Error.h"

namespace camctl::ar {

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

MarkerDetector::MarkerDetector(const common::MarkerCard& card,
                               const MarkerDetectorSettings& settings)
    : _card(card), _settings(settings) {
  if (!(settings.decimate >= 1.0f && settings.decimate <= 8.0f))
    throw Error("marker detector: decimation must lie in [1, 8]");
  _family = tag36h11_create();
  _detector = apriltag_detector_create();
  apriltag_detector_add_family(_detector, _family);
  _detector->quad_decimate = settings.decimate;
  _detector->nthreads = std::max(1, settings.threads);
  _detector->refine_edges = true;
}

MarkerDetector::~MarkerDetector() {
  apriltag_detector_destroy(_detector);
  tag36h11_destroy(_family);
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
  _lastUsedRoi = false;
  std::vector<TagDetection> detections;
  bool cardTagSeen = false;
  const auto seesCardTag = [&](const std::vector<TagDetection>& list) {
    return std::any_of(list.begin(), list.end(),
                       [&](const TagDetection& d) { return _card.findTag(d.id) != nullptr; });
  };
  if (_settings.regionOfInterest && _lastBox.area() > 0) {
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
  // The next ROI: the bounding box of this frame's card tags.
  _lastBox = cv::Rect();
  if (cardTagSeen) {
    double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
    for (const TagDetection& d : detections) {
      if (!_card.findTag(d.id)) continue;
      for (const Eigen::Vector2d& c : d.corners) {
        x0 = std::min(x0, c.x());
        y0 = std::min(y0, c.y());
        x1 = std::max(x1, c.x());
        y1 = std::max(y1, c.y());
      }
    }
    _lastBox = cv::Rect(cv::Point(int(std::floor(x0)), int(std::floor(y0))),
                        cv::Point(int(std::ceil(x1)) + 1, int(std::ceil(y1)) + 1)) &
               whole;
  }
  return detections;
}

std::optional<MarkerPose> MarkerDetector::estimatePose(
    const std::vector<TagDetection>& detections, const common::CameraIntrinsics& intrinsics) const {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  int tags = 0;
  for (const TagDetection& d : detections) {
    const common::MarkerTag* tag = _card.findTag(d.id);
    if (!tag) continue;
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

std::optional<MarkerPose> MarkerDetector::locate(const cv::Mat& gray,
                                                 const common::CameraIntrinsics& intrinsics) {
  const std::vector<TagDetection> detections = detect(gray);
  std::optional<MarkerPose> pose = estimatePose(detections, intrinsics);
  if (!pose) _lastBox = cv::Rect();
  _stats = PoseStats{static_cast<int>(detections.size()), pose ? pose->tags : 0, 0.0};
  if (pose)
    _stats.confidence =
        std::clamp(1.0 - pose->reprojectionError / _settings.maxReprojectionError, 0.0, 1.0);
  return pose;
}

}  // namespace camctl::ar
