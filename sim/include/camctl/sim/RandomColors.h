#pragma once
// Reproducible random colors for benches and tests: uniform random sRGB colors in [0, 1]³
// (std::mt19937 seeded with `seed`, std::uniform_real_distribution), converted to CIE Lab.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace camctl {

std::vector<Eigen::Vector3d> randomLabColors(std::size_t count, unsigned seed);

}  // namespace camctl
