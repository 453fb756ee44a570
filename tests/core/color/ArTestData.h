#pragma once
// Synthetic color-tracking data for the AR tests: random marker colors in Lab, a known
// affine camera transfer per frame and injected outliers (occluder and highlight colors).
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "camctl/DeterministicRandom.h"

namespace camctl_test {

inline std::vector<Eigen::Vector3d> randomLabColors(std::size_t count, std::uint32_t seed) {
  camctl::DeterministicRandom random(seed);
  std::vector<Eigen::Vector3d> colors;
  for (std::size_t i = 0; i < count; ++i) {
    colors.emplace_back(random.uniform(20.0, 90.0), random.uniform(-60.0, 60.0),
                        random.uniform(-60.0, 60.0));
  }
  return colors;
}

// A mild camera change: exposure-like gain and offset on L, a white-balance-like tilt of
// a and b, growing with `amount`.
inline Eigen::Matrix3d transferMatrix(double amount) {
  Eigen::Matrix3d a;
  a << 1.0 + 0.10 * amount, 0.02 * amount, -0.01 * amount,  //
      0.01 * amount, 1.0 - 0.05 * amount, 0.03 * amount,    //
      -0.02 * amount, 0.04 * amount, 1.0 + 0.08 * amount;
  return a;
}
inline Eigen::Vector3d transferOffset(double amount) {
  return Eigen::Vector3d(-4.0 * amount, 3.0 * amount, -5.0 * amount);
}

}  // namespace camctl_test
