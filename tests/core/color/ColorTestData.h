#pragma once
// Shared fixtures of the color tests: reproducible random colors and reference sets.
#include <random>
#include <vector>

#include <Eigen/Core>

#include "camctl/color/ColorCorrespondence.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/sim/RandomColors.h"

namespace camctl::test {

// Uniform random sRGB colors in [0, 1]³, converted to Lab (camctl/sim/RandomColors.h).
using camctl::randomLabColors;

// `count` references whose sources are pairwise at least `minimumSpacing` DE76 apart,
// moved by a smooth non-linear "camera" change (gain, a hue twist and a lightness curve)
// plus a little per-reference jitter, so the set is consistent but not affine.
inline std::vector<ColorCorrespondence> cameraLikeReferences(std::size_t count, unsigned seed,
                                                             double minimumSpacing = 3.0) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> jitter(0.0, 0.5);
  std::vector<ColorCorrespondence> references;
  while (references.size() < count) {
    const Eigen::Vector3d source = srgbToLab({unit(random), unit(random), unit(random)});
    bool farEnough = true;
    for (const ColorCorrespondence& other : references) {
      farEnough = farEnough && (other.source - source).norm() >= minimumSpacing;
    }
    if (!farEnough) continue;
    const double l = source.x();
    Eigen::Vector3d target(100.0 * std::pow(l / 100.0, 0.8) + 2.0,
                           1.1 * source.y() - 0.15 * source.z() + 3.0,
                           0.15 * source.y() + 0.9 * source.z() - 4.0);
    target += Eigen::Vector3d(jitter(random), jitter(random), jitter(random));
    references.push_back({source, target});
  }
  return references;
}

}  // namespace camctl::test
