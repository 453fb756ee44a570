#include "camctl/color/AffineColorMap.h"

#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/color/SrgbPixels.h"

namespace camctl {

namespace {

// Smallest eigenvalue of Σ c̃ c̃ᵀ relative to the largest below which the sources count as
// coplanar (or collinear, or all equal).
constexpr double kCoplanarTolerance = 1e-12;

struct FitResult {
  std::optional<AffineColorMap> map;
  std::string problem;  // why there is no map
};

FitResult solveAffine(std::span<const Eigen::Vector3d> sources,
                      std::span<const Eigen::Vector3d> targets, AffineColorMap::Space space) {
  std::ostringstream problem;
  if (sources.size() != targets.size()) {
    problem << "mismatched sizes: " << sources.size() << " source colors but " << targets.size()
            << " target colors";
    return {std::nullopt, problem.str()};
  }
  if (sources.size() < AffineColorMap::kMinimumPairs) {
    problem << "needs at least " << AffineColorMap::kMinimumPairs << " color pairs, got "
            << sources.size();
    return {std::nullopt, problem.str()};
  }
  const std::size_t n = sources.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!sources[i].allFinite() || !targets[i].allFinite()) {
      problem << "color pair " << i << " is not finite";
      return {std::nullopt, problem.str()};
    }
  }

  // Appendix A: means ĉ, d̂ and the centered colors c̃_i = c_i − ĉ, d̃_i = d_i − d̂
  // (eqs. 12–13), which remove t from eq. 11.
  Eigen::Vector3d sourceMean = Eigen::Vector3d::Zero();
  Eigen::Vector3d targetMean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    sourceMean += sources[i];
    targetMean += targets[i];
  }
  sourceMean /= static_cast<double>(n);
  targetMean /= static_cast<double>(n);
  Eigen::Matrix3d sourceScatter = Eigen::Matrix3d::Zero();  // Σ c̃ c̃ᵀ
  Eigen::Matrix3d crossScatter = Eigen::Matrix3d::Zero();   // Σ d̃ c̃ᵀ
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d c = sources[i] - sourceMean;
    const Eigen::Vector3d d = targets[i] - targetMean;
    sourceScatter += c * c.transpose();
    crossScatter += d * c.transpose();
  }

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(sourceScatter, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d lambda = eigen.eigenvalues();  // ascending
  if (!(lambda[2] > 0.0) || lambda[0] <= kCoplanarTolerance * lambda[2]) {
    problem << "the " << n
            << " source colors are coplanar (or collinear or equal), so the affine map is not "
               "determined; it needs four non-coplanar sources";
    return {std::nullopt, problem.str()};
  }

  // Eq. 15 as A Σ c̃ c̃ᵀ = Σ d̃ c̃ᵀ (eq. 14), solved with the symmetric factorization.
  const Eigen::Matrix3d matrix = sourceScatter.ldlt().solve(crossScatter.transpose()).transpose();
  // Eq. 7: t = d̂ − A ĉ.
  const Eigen::Vector3d translation = targetMean - matrix * sourceMean;
  return {AffineColorMap(matrix, translation, space), {}};
}

}  // namespace

AffineColorMap::AffineColorMap(const Eigen::Matrix3d& matrix, const Eigen::Vector3d& translation,
                               Space space)
    : _matrix(matrix), _translation(translation), _space(space) {}

AffineColorMap AffineColorMap::fit(std::span<const ColorCorrespondence> pairs, Space space) {
  validateCorrespondences(pairs, "affine color fit", kMinimumPairs);
  std::vector<Eigen::Vector3d> sources, targets;
  sources.reserve(pairs.size());
  targets.reserve(pairs.size());
  for (const ColorCorrespondence& pair : pairs) {
    sources.push_back(space == Space::Lab ? pair.source : labToLinearRgb(pair.source));
    targets.push_back(space == Space::Lab ? pair.target : labToLinearRgb(pair.target));
  }
  return fit(sources, targets, space);
}

AffineColorMap AffineColorMap::fit(std::span<const Eigen::Vector3d> sources,
                                   std::span<const Eigen::Vector3d> targets, Space space) {
  FitResult result = solveAffine(sources, targets, space);
  if (!result.map) throw Error("affine color fit: " + result.problem);
  return *result.map;
}

std::optional<AffineColorMap> AffineColorMap::tryFit(std::span<const Eigen::Vector3d> sources,
                                                     std::span<const Eigen::Vector3d> targets,
                                                     Space space) {
  return solveAffine(sources, targets, space).map;
}

Eigen::Vector3d AffineColorMap::apply(const Eigen::Vector3d& lab) const {
  if (_space == Space::Lab) return applyInSpace(lab);
  return linearRgbToLab(applyInSpace(labToLinearRgb(lab)));
}

void AffineColorMap::applyToSrgb(std::span<const float> in, std::span<float> out, int channels,
                                 unsigned threads) const {
  if (_space == Space::LinearRgb) {
    // Stay in linear RGB: no detour through Lab.
    validateSrgbPixels(in, out, channels, "affine color map");
    const std::size_t stride = static_cast<std::size_t>(channels);
    parallelFor(in.size() / stride, threads, [&](std::size_t p) {
      const float* source = in.data() + p * stride;
      float* destination = out.data() + p * stride;
      const Eigen::Vector3d linear = srgbToLinear(Eigen::Vector3d(source[0], source[1], source[2]));
      const Eigen::Vector3d result = clampToUnitCube(linearToSrgb(applyInSpace(linear)));
      for (std::size_t c = 3; c < stride; ++c) destination[c] = source[c];
      for (int c = 0; c < 3; ++c) destination[c] = static_cast<float>(result[c]);
    });
    return;
  }
  transformSrgbPixels(
      in, out, channels, threads,
      [&](const Eigen::Vector3d& lab) -> Eigen::Vector3d { return applyInSpace(lab); },
      "affine color map");
}

Eigen::Matrix<double, 3, 4> AffineColorMap::augmented() const {
  Eigen::Matrix<double, 3, 4> result;
  result << _matrix, _translation;
  return result;
}

double AffineColorMap::energy(std::span<const Eigen::Vector3d> sources,
                              std::span<const Eigen::Vector3d> targets) const {
  if (sources.size() != targets.size()) {
    std::ostringstream message;
    message << "affine color map energy: mismatched sizes: " << sources.size()
            << " source colors but " << targets.size() << " target colors";
    throw Error(message.str());
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    sum += (applyInSpace(sources[i]) - targets[i]).squaredNorm();
  }
  return 0.5 * sum;
}

}  // namespace camctl
