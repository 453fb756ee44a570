#pragma once
// Outlier detection with the affine color model (thesis ch. 5 §5.2 step 2): RANSAC
// [Fischler and Bolles 1981] over pairs (r_i, d_i) of reference and frame colors in CIE
// Lab. Each iteration fits d = A r + t (Appendix A eqs. 7 and 15, camctl::AffineColorMap)
// to a minimal set of four pairs and counts the pairs whose residual ‖A r_i + t − d_i‖
// (ΔE76) is within the threshold; the model with the most inliers wins (ties: the smaller
// sum of inlier residuals). The iteration count adapts to the best inlier ratio w so far,
// N = log(1 − p) / log(1 − w⁴), for a confidence p (99 % in the thesis) that one minimal set
// was outlier-free. The winner is refitted on all its inliers (and its inliers recounted)
// while that does not lose inliers.
//
// Deterministic: every fit() draws from a DeterministicRandom seeded with settings.seed,
// so the same input gives the same result on every run and platform.
//
//   camctl::RansacAffine ransac;                         // 10 ΔE, 99 %, 4-pair sets
//   camctl::RansacAffineResult r = ransac.fit(references, frameColors);
//   if (r.found && r.inliers[i]) ...                      // pair i follows the global model
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "camctl/color/AffineColorMap.h"

namespace camctl {

struct RansacAffineSettings {
  // Inlier threshold on ‖A r + t − d‖ in Lab (ΔE76). Ch. 5 §5.1, Figs. 23–24: the affine
  // model brings most camera-parameter changes below 10 units.
  double threshold = 10.0;
  // Probability that at least one minimal set is outlier-free (ch. 5 §5.2: 99 %).
  double confidence = 0.99;
  // Hard bounds on the adaptive iteration count.
  int minIterations = 8;
  int maxIterations = 1000;
  std::uint32_t seed = 0x5eed1234u;
  // A camera-parameter change neither collapses nor explodes the color space: candidate
  // models whose matrix A has a singular value outside [minScale, maxScale] are rejected
  // like degenerate draws. This keeps a card covered entirely by one occluder color (every
  // d_i equal, fitted exactly by A = 0) from passing as a global change.
  double minScale = 0.2, maxScale = 5.0;

  // Throws camctl::Error naming the bad setting.
  void validate() const;
};

struct RansacAffineResult {
  // False when no affine model could be determined: fewer than four finite pairs, or
  // every minimal set (and the whole set) degenerate, e.g. all reference colors equal or
  // coplanar, or only implausible models (see minScale). Then `inliers` is all false and
  // `model` the identity.
  bool found = false;
  AffineColorMap model;
  std::vector<bool> inliers;  // index-aligned with the input; non-finite pairs: false
  std::size_t inlierCount = 0;
  std::size_t validCount = 0;  // pairs with finite colors
  int iterations = 0;          // minimal sets drawn
  double meanInlierResidual = 0.0;
  std::vector<double> residuals;  // ‖A r_i + t − d_i‖ of the final model; NaN: non-finite
};

class RansacAffine {
 public:
  static constexpr std::size_t kMinimalSet = AffineColorMap::kMinimumPairs;

  explicit RansacAffine(const RansacAffineSettings& settings = {});

  const RansacAffineSettings& settings() const { return _settings; }

  // References r_i and frame colors d_i, index-aligned, Lab. Pairs with a non-finite color
  // take no part (they are neither inliers nor drawn). Throws camctl::Error for
  // mismatched sizes.
  RansacAffineResult fit(std::span<const Eigen::Vector3d> references,
                         std::span<const Eigen::Vector3d> frameColors) const;

  // The adaptive bound N = ⌈log(1 − p) / log(1 − w⁴)⌉ for inlier ratio w, clamped to the
  // settings' [minIterations, maxIterations].
  int requiredIterations(double inlierRatio) const;

 private:
  RansacAffineSettings _settings;
};

}  // namespace camctl
