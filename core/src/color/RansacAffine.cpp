#include "camctl/color/RansacAffine.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <Eigen/SVD>

#include "camctl/DeterministicRandom.h"
#include "camctl/Error.h"

namespace camctl {

namespace {

struct Score {
  std::size_t inliers = 0;
  double residualSum = std::numeric_limits<double>::infinity();

  bool betterThan(const Score& other) const {
    if (inliers != other.inliers) return inliers > other.inliers;
    return residualSum < other.residualSum;
  }
};

bool plausible(const AffineColorMap& model, const RansacAffineSettings& settings) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(model.matrix());
  const Eigen::Vector3d sigma = svd.singularValues();  // descending
  return sigma[2] >= settings.minScale && sigma[0] <= settings.maxScale;
}

std::optional<AffineColorMap> plausibleFit(std::span<const Eigen::Vector3d> sources,
                                           std::span<const Eigen::Vector3d> targets,
                                           const RansacAffineSettings& settings) {
  std::optional<AffineColorMap> model =
      AffineColorMap::tryFit(sources, targets, AffineColorMap::Space::Lab);
  if (model && !plausible(*model, settings)) model.reset();
  return model;
}

Score score(const AffineColorMap& model, std::span<const Eigen::Vector3d> references,
            std::span<const Eigen::Vector3d> frameColors, std::span<const std::size_t> valid,
            double threshold) {
  Score result{0, 0.0};
  for (std::size_t i : valid) {
    const double residual = (model.applyInSpace(references[i]) - frameColors[i]).norm();
    if (residual <= threshold) {
      ++result.inliers;
      result.residualSum += residual;
    }
  }
  return result;
}

// Fits the model to the inliers of `model` and keeps the refit while it does not lose
// inliers (at most a few rounds: the inlier set converges quickly).
void refine(AffineColorMap& model, Score& best, std::span<const Eigen::Vector3d> references,
            std::span<const Eigen::Vector3d> frameColors, std::span<const std::size_t> valid,
            const RansacAffineSettings& settings) {
  const double threshold = settings.threshold;
  for (int round = 0; round < 3; ++round) {
    std::vector<Eigen::Vector3d> sources, targets;
    for (std::size_t i : valid) {
      if ((model.applyInSpace(references[i]) - frameColors[i]).norm() <= threshold) {
        sources.push_back(references[i]);
        targets.push_back(frameColors[i]);
      }
    }
    const std::optional<AffineColorMap> refit = plausibleFit(sources, targets, settings);
    if (!refit) return;
    const Score refitScore = score(*refit, references, frameColors, valid, threshold);
    if (refitScore.inliers < best.inliers) return;
    const bool changed = refitScore.inliers != best.inliers ||
                         std::abs(refitScore.residualSum - best.residualSum) > 1e-12;
    model = *refit;
    best = refitScore;
    if (!changed) return;
  }
}

}  // namespace

void RansacAffineSettings::validate() const {
  std::ostringstream problem;
  if (!std::isfinite(threshold) || threshold <= 0.0) {
    problem << "RANSAC threshold must be a positive number of ΔE units, not " << threshold;
  } else if (!std::isfinite(confidence) || confidence <= 0.0 || confidence >= 1.0) {
    problem << "RANSAC confidence must lie in (0, 1), not " << confidence;
  } else if (!(minScale > 0.0 && minScale <= 1.0 && maxScale >= 1.0 && std::isfinite(maxScale))) {
    problem << "RANSAC scale bounds must satisfy 0 < minScale <= 1 <= maxScale, not [" << minScale
            << ", " << maxScale << "]";
  } else if (minIterations < 1 || maxIterations < minIterations) {
    problem << "RANSAC iteration bounds must satisfy 1 <= min <= max, not [" << minIterations
            << ", " << maxIterations << "]";
  } else {
    return;
  }
  throw Error(problem.str());
}

RansacAffine::RansacAffine(const RansacAffineSettings& settings) : _settings(settings) {
  _settings.validate();
}

int RansacAffine::requiredIterations(double inlierRatio) const {
  // Ch. 5 §5.2: enough draws that a minimal set of four is outlier-free with probability
  // p: 1 − (1 − w⁴)^N ≥ p.
  const double w = std::clamp(inlierRatio, 0.0, 1.0);
  const double allInliers = std::pow(w, static_cast<double>(kMinimalSet));
  double n = static_cast<double>(_settings.maxIterations);
  if (allInliers >= 1.0) {
    n = 1.0;
  } else if (allInliers > 0.0) {
    n = std::ceil(std::log(1.0 - _settings.confidence) / std::log1p(-allInliers));
  }
  n = std::clamp(n, static_cast<double>(_settings.minIterations),
                 static_cast<double>(_settings.maxIterations));
  return static_cast<int>(n);
}

RansacAffineResult RansacAffine::fit(std::span<const Eigen::Vector3d> references,
                                     std::span<const Eigen::Vector3d> frameColors) const {
  if (references.size() != frameColors.size()) {
    std::ostringstream message;
    message << "RANSAC affine fit: mismatched sizes: " << references.size()
            << " reference colors but " << frameColors.size() << " frame colors";
    throw Error(message.str());
  }
  RansacAffineResult result;
  const std::size_t n = references.size();
  result.inliers.assign(n, false);
  result.residuals.assign(n, std::numeric_limits<double>::quiet_NaN());
  std::vector<std::size_t> valid;
  valid.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (references[i].allFinite() && frameColors[i].allFinite()) valid.push_back(i);
  }
  result.validCount = valid.size();
  if (valid.size() < kMinimalSet) return result;

  DeterministicRandom random(_settings.seed);
  const double threshold = _settings.threshold;
  std::optional<AffineColorMap> bestModel;
  Score best;
  int required = _settings.maxIterations;
  std::array<Eigen::Vector3d, kMinimalSet> sources, targets;
  for (int iteration = 0; iteration < required; ++iteration) {
    // Four distinct valid pairs (partial Fisher–Yates over the valid indices).
    for (std::size_t k = 0; k < kMinimalSet; ++k) {
      const std::size_t j = k + random.index(valid.size() - k);
      std::swap(valid[k], valid[j]);
      sources[k] = references[valid[k]];
      targets[k] = frameColors[valid[k]];
    }
    ++result.iterations;
    // Ch. 5 eqs. 12–13 on the minimal set; coplanar draws determine no model.
    const std::optional<AffineColorMap> candidate = plausibleFit(sources, targets, _settings);
    if (!candidate) continue;
    const Score candidateScore = score(*candidate, references, frameColors, valid, threshold);
    if (!bestModel || candidateScore.betterThan(best)) {
      bestModel = candidate;
      best = candidateScore;
      required =
          requiredIterations(static_cast<double>(best.inliers) / static_cast<double>(valid.size()));
      required = std::max(required, iteration + 1);
    }
  }
  std::sort(valid.begin(), valid.end());
  if (!bestModel) {
    // Every minimal set was degenerate; the whole set may still determine the model.
    std::vector<Eigen::Vector3d> allSources, allTargets;
    for (std::size_t i : valid) {
      allSources.push_back(references[i]);
      allTargets.push_back(frameColors[i]);
    }
    bestModel = plausibleFit(allSources, allTargets, _settings);
    if (!bestModel) return result;
    best = score(*bestModel, references, frameColors, valid, threshold);
  }
  // Refit on the inliers (least squares over all of them, Appendix A).
  refine(*bestModel, best, references, frameColors, valid, _settings);

  result.found = true;
  result.model = *bestModel;
  double sum = 0.0;
  for (std::size_t i : valid) {
    const double residual = (bestModel->applyInSpace(references[i]) - frameColors[i]).norm();
    result.residuals[i] = residual;
    if (residual <= threshold) {
      result.inliers[i] = true;
      ++result.inlierCount;
      sum += residual;
    }
  }
  result.meanInlierResidual =
      result.inlierCount ? sum / static_cast<double>(result.inlierCount) : 0.0;
  return result;
}

}  // namespace camctl
