#include "camctl/sim/RandomColors.h"

#include <random>

#include "camctl/color/ColorSpace.h"

namespace camctl {

std::vector<Eigen::Vector3d> randomLabColors(std::size_t count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> colors;
  colors.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
    colors.push_back(srgbToLab({unit(random), unit(random), unit(random)}));
  return colors;
}

}  // namespace camctl
