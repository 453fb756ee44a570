#include "SyntheticColors.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "camctl/color/ColorSpace.h"
#include "camctl/sim/RandomColors.h"

namespace camctl::bench {

Eigen::Vector3d cameraChange(const Eigen::Vector3d& lab) {
  const double l = std::clamp(lab.x(), 0.0, 100.0);
  return {100.0 * std::pow(l / 100.0, 0.8) + 2.0, 1.1 * lab.y() - 0.15 * lab.z() + 3.0,
          0.15 * lab.y() + 0.9 * lab.z() - 4.0 + 0.002 * lab.y() * lab.y()};
}

std::vector<ColorCorrespondence> references(std::size_t count, unsigned seed) {
  std::vector<ColorCorrespondence> pairs;
  for (const Eigen::Vector3d& source : randomLabColors(count, seed))
    pairs.push_back({source, cameraChange(source)});
  return pairs;
}

std::vector<float> testFrame(std::size_t width, std::size_t height, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  std::vector<float> rgb(3 * width * height);
  for (std::size_t y = 0; y < height; ++y) {
    for (std::size_t x = 0; x < width; ++x) {
      const float u = static_cast<float>(x) / static_cast<float>(width);
      const float v = static_cast<float>(y) / static_cast<float>(height);
      const float value[3] = {u, v, 0.5f + 0.5f * std::sin(6.2831853f * (u + 2.0f * v))};
      for (int c = 0; c < 3; ++c) {
        rgb[3 * (y * width + x) + c] = std::clamp(value[c] + noise(random), 0.0f, 1.0f);
      }
    }
  }
  return rgb;
}

}  // namespace camctl::bench
