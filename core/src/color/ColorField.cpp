#include "camctl/color/ColorField.h"

#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/LU>
#include <Eigen/QR>

#include "camctl/Error.h"
#include "camctl/color/ReferenceClusters.h"
#include "camctl/color/SrgbPixels.h"
#include "camctl/geometry/ParallelFor.h"

namespace camctl {

namespace {

// LU is trusted below a condition number of 1e6 (estimated by LU's rcond()): its
// solution is then accurate to ~1e-10 relative. Regular reference sets are far below
// (condition 1 … 1e5 for up to 1000 references 1 DE apart with the Table 1 kernels).
constexpr double kLuReciprocalConditionLimit = 1e-6;

void validateBlend(double blend) {
  if (!(blend >= 0.0 && blend <= 1.0)) {
    std::ostringstream message;
    message << "color field: the blend factor must lie in [0, 1], got " << blend;
    throw Error(message.str());
  }
}

}  // namespace

ColorField::ColorField(std::span<const ColorCorrespondence> correspondences,
                       const ColorFieldSettings& settings)
    : _kernel(settings.kernel) {
  if (!(settings.rankTolerance > 0.0 && settings.rankTolerance < 1.0)) {
    std::ostringstream message;
    message << "color field: the rank tolerance must lie in (0, 1), got " << settings.rankTolerance;
    throw Error(message.str());
  }
  if (!(settings.conditionLimit == 0.0 || settings.conditionLimit >= 1.0) ||
      !std::isfinite(settings.conditionLimit)) {
    std::ostringstream message;
    message << "color field: the condition limit must be 0 (off) or a finite value >= 1, got "
            << settings.conditionLimit;
    throw Error(message.str());
  }
  validateCorrespondences(correspondences, "color field");
  if (settings.maxReferences == 0) throw Error("color field: maxReferences must be at least 1");
  _clusterRadius = settings.clusterRadius;
  if (_clusterRadius == 0.0 && correspondences.size() <= settings.maxReferences) {
    _references.assign(correspondences.begin(), correspondences.end());
    for (std::size_t i = 0; i < correspondences.size(); ++i) _clusterOf.push_back(i);
  } else {
    if (_clusterRadius == 0.0) _clusterRadius = 0.5;
    ReferenceClusters clusters = clusterReferences(correspondences, _clusterRadius);
    while (clusters.references.size() > settings.maxReferences) {
      _clusterRadius *= 2.0;  // a coarser sampling of the same colours
      clusters = clusterReferences(correspondences, _clusterRadius);
    }
    _references = std::move(clusters.references);
    _clusterOf = std::move(clusters.clusterOf);
  }

  const Eigen::Index n = static_cast<Eigen::Index>(_references.size());
  _centers.reserve(_references.size());
  Eigen::MatrixX3d vectors(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    _centers.push_back(_references[i].source);
    vectors.row(i) = _references[i].vector().transpose();  // ch. 5 eq. 1: v_i = d_i − c_i
  }

  // ch. 5 eq. 6: Φ(i, j) = φ_j(c_i) / Σ_k φ_k(c_i). φ_j(c_i) = φ_i(c_j), so the kernel is
  // evaluated once per pair; the diagonal is φ(0) = 1, so every row sum is ≥ 1.
  Eigen::MatrixXd phi(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    phi(j, j) = 1.0;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      phi(i, j) = phi(j, i) = _kernel.atSquaredDistance((_centers[i] - _centers[j]).squaredNorm());
    }
  }
  const Eigen::VectorXd rowSums = phi.rowwise().sum();
  phi = rowSums.cwiseInverse().asDiagonal() * phi;

  // ch. 5 eq. 7: one factorization of Φ serves the L, a and b systems of eq. 5. A
  // well-conditioned Φ (the usual case after clustering) is solved by LU with partial
  // pivoting, the fastest exact solve.
  Eigen::MatrixX3d weights;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(phi);
  // (rcond() can come out NaN or even spuriously large for an exactly singular Φ, so the
  // LU solution must also be finite.)
  const bool ridge = settings.conditionLimit > 0.0;
  if (lu.rcond() >= (ridge ? 1.0 / settings.conditionLimit : kLuReciprocalConditionLimit)) {
    weights = lu.solve(vectors);
  }
  if (weights.size() != 0 && weights.allFinite()) {
    _rank = _references.size();
  } else if (ridge) {
    // Tikhonov (ridge) regularization in the symmetric form of eq. 7: Φ = D⁻¹K with K the
    // kernel matrix and D its row sums, so Φ w = v is K w = D v, solved as
    // (K + λI) w = D v with λ = max(D) / conditionLimit ≥ λ_max(K) / conditionLimit; the
    // condition number of K + λI is then at most ≈ conditionLimit. The field at the
    // references becomes v − λ D⁻¹ w: they are no longer reproduced exactly (see
    // maxReferenceError()), in exchange the noise of the targets is no longer amplified
    // by the near-singular directions of Φ.
    _regularization = rowSums.maxCoeff() / settings.conditionLimit;
    Eigen::MatrixXd regularized = rowSums.asDiagonal() * phi;
    regularized.diagonal().array() += _regularization;
    weights =
        Eigen::PartialPivLU<Eigen::MatrixXd>(regularized).solve(rowSums.asDiagonal() * vectors);
    _rank = _references.size();
  }
  if (weights.size() == 0 || !weights.allFinite()) {
    // Otherwise a complete orthogonal decomposition (column-pivoted QR, then a QR of the
    // numerically non-zero rows) takes over: it is rank-revealing, solves what is regular
    // exactly and gives the minimum-norm least-squares weights in the directions where Φ
    // is (nearly) singular.
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> solver;
    solver.setThreshold(settings.rankTolerance);
    solver.compute(phi);
    _rank = static_cast<std::size_t>(solver.rank());
    _regularization = 0.0;
    weights = solver.solve(vectors);
  }
  if (!weights.allFinite()) {
    throw Error("color field: solving the RBF system (ch. 5 eq. 7) gave non-finite weights");
  }
  _weights.reserve(_references.size());
  for (Eigen::Index i = 0; i < n; ++i) _weights.emplace_back(weights.row(i).transpose());

  // At a reference, eq. 8 is row i of Φ times the weights (eqs. 3 and 6), so the
  // residual of the solve is how far the field misses the targets.
  _maxReferenceError = (phi * weights - vectors).rowwise().norm().maxCoeff();
}

Eigen::Vector3d ColorField::vectorAt(const Eigen::Vector3d& lab) const {
  if (_centers.empty()) return Eigen::Vector3d::Zero();
  // ch. 5 eq. 8: v(e) = Σ_i φ_i(e) w_i / Σ_i φ_i(e) (Algorithm 2, lines 3–11).
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double support = 0.0;
  const std::size_t n = _centers.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double value = _kernel.atSquaredDistance((_centers[i] - lab).squaredNorm());
    sum += value * _weights[i];
    support += value;
  }
  if (support > 0.0) return sum / support;
  if (!lab.allFinite()) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  // All φ_i(e) underflowed: the normalized sum tends to the nearest reference's weight.
  std::size_t nearest = 0;
  double nearestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double distance = (_centers[i] - lab).squaredNorm();
    if (distance < nearestDistance) {
      nearestDistance = distance;
      nearest = i;
    }
  }
  return _weights[nearest];
}

Eigen::Vector3d ColorField::apply(const Eigen::Vector3d& lab, double blend) const {
  validateBlend(blend);
  return lab + blend * vectorAt(lab);
}

void ColorField::applyToLab(std::span<const float> in, std::span<float> out, double blend,
                            unsigned threads) const {
  validateBlend(blend);
  if (in.size() != out.size() || in.size() % 3 != 0) {
    std::ostringstream message;
    message << "color field: mismatched sizes: the Lab input holds " << in.size()
            << " floats, the output " << out.size() << " (both must be equal multiples of 3)";
    throw Error(message.str());
  }
  parallelFor(
      in.size() / 3, threads,
      [&](std::size_t p) {
        const Eigen::Vector3d lab(in[3 * p], in[3 * p + 1], in[3 * p + 2]);
        const Eigen::Vector3d result = lab + blend * vectorAt(lab);
        for (int c = 0; c < 3; ++c) out[3 * p + c] = static_cast<float>(result[c]);
      },
      64);
}

void ColorField::applyToSrgb(std::span<const float> in, std::span<float> out, int channels,
                             double blend, unsigned threads) const {
  validateBlend(blend);
  transformSrgbPixels(
      in, out, channels, threads,
      [&](const Eigen::Vector3d& lab) -> Eigen::Vector3d { return lab + blend * vectorAt(lab); },
      "color field");
}

}  // namespace camctl
