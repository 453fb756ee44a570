#include "SamplePlacement.h"

#include <cmath>

#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/color/DeltaE.h"

namespace camctl::card {

namespace {

// Mean sRGB (0-255) of the size × size block centred on pixel (u, v).
Eigen::Vector3d blockMean(const cv::Mat& rgb, int u, int v, int size) {
  const int half = size / 2;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int y = v - half; y <= v + half; ++y) {
    const cv::Vec3b* row = rgb.ptr<cv::Vec3b>(y);
    for (int x = u - half; x <= u + half; ++x) {
      for (int k = 0; k < 3; ++k) sum[k] += row[x][k];
    }
  }
  return sum / static_cast<double>(size * size);
}

Eigen::Vector3d labOf(const Eigen::Vector3d& srgb255) {
  return srgbToLab(srgb255 / 255.0);
}

}  // namespace

SamplePlacement::SamplePlacement(SamplePlacementSettings settings) : _settings(settings) {
  if (_settings.pitch < 1 || _settings.window < 1 || _settings.window % 2 == 0 ||
      _settings.shift < 0 || _settings.edgeMargin < _settings.window / 2 ||
      !(_settings.maxDeltaE > 0.0)) {
    throw Error("sample placement: bad settings");
  }
}

std::vector<common::CardSample> SamplePlacement::place(const cv::Mat& rgb,
                                                       const std::vector<Region>& regions) const {
  if (rgb.type() != CV_8UC3) throw Error("sample placement: the card image is not 8-bit RGB");
  const SamplePlacementSettings& s = _settings;
  const int reach = s.window / 2 + s.shift;
  const int step = std::max(1, s.shift / 2);
  std::vector<common::CardSample> samples;
  for (int v = s.origin; v < rgb.rows; v += s.pitch) {
    for (int u = s.origin; u < rgb.cols; u += s.pitch) {
      const Region* region = nullptr;
      for (const Region& r : regions) {
        if (r.rect.contains(u, v, s.edgeMargin)) region = &r;
      }
      if (region == nullptr) continue;
      if (u < reach || v < reach || u + reach >= rgb.cols || v + reach >= rgb.rows) continue;
      const Eigen::Vector3d centre = blockMean(rgb, u, v, s.window);
      const Eigen::Vector3d centreLab = labOf(centre);
      bool flat = true;
      for (int dy = -s.shift; dy <= s.shift && flat; dy += step) {
        for (int dx = -s.shift; dx <= s.shift && flat; dx += step) {
          flat =
              deltaE76(labOf(blockMean(rgb, u + dx, v + dy, s.window)), centreLab) <= s.maxDeltaE;
        }
      }
      if (!flat) continue;
      common::CardSample sample;
      sample.id = static_cast<int>(samples.size());
      sample.position = CardArtwork::pixelCentreToCard(u, v);
      sample.srgb = blockMean(rgb, u, v, CardArtwork::kSampleWindow);
      sample.region = region->kind == SampleRegion::Patch ? "patch" : "photo";
      samples.push_back(sample);
    }
  }
  return samples;
}

}  // namespace camctl::card
