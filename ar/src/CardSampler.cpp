#include "camctl/ar/CardSampler.h"

#include <cmath>
#include <limits>

#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"

namespace camctl::ar {

CardSampler::CardSampler(const common::MarkerCard& card) : _card(card) {}

std::vector<Eigen::Vector3d> CardSampler::sample(const cv::Mat& bgr, const MarkerPose& pose,
                                                 const common::CameraIntrinsics& intrinsics) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw Error("card sampler: needs an 8-bit BGR frame");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int half = _card.sampleWindow() / 2;
  const double count = double(_card.sampleWindow()) * _card.sampleWindow();
  std::vector<Eigen::Vector3d> lab(_card.samples().size(), Eigen::Vector3d::Constant(nan));
  _positions.assign(_card.samples().size(), Eigen::Vector2d::Constant(nan));
  for (std::size_t i = 0; i < _card.samples().size(); ++i) {
    const Eigen::Vector2d& p = _card.samples()[i].position;
    const auto pixel = pose.project(intrinsics, Eigen::Vector3d(p.x(), p.y(), 0.0));
    if (!pixel) continue;
    const int u = static_cast<int>(std::lround(pixel->x()));
    const int v = static_cast<int>(std::lround(pixel->y()));
    if (u - half < 0 || v - half < 0 || u + half >= bgr.cols || v + half >= bgr.rows) continue;
    _positions[i] = *pixel;
    // ch. 5 §5.2 step 1: neighbourhood average over the window.
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int y = v - half; y <= v + half; ++y) {
      const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(y);
      for (int x = u - half; x <= u + half; ++x) {
        sum += Eigen::Vector3d(row[x][2], row[x][1], row[x][0]);
      }
    }
    lab[i] = srgbToLab(sum / (count * 255.0));
  }
  return lab;
}

}  // namespace camctl::ar
