#include "camctl/sim/KernelEvaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include <Eigen/QR>

#include "camctl/DeterministicRandom.h"
#include "camctl/Error.h"
#include "camctl/color/AffineColorMap.h"
#include "camctl/color/ColorCorrespondence.h"
#include "camctl/color/ColorField.h"
#include "camctl/color/DeltaE.h"
#include "camctl/color/ReferenceClusters.h"

namespace camctl {

namespace {

// Normalized RBF interpolation (ch. 5 eqs. 6–8) for an arbitrary φ, mirroring ColorField:
// clustering, Φ normalized per row, one rank-revealing solve for L, a and b, eq. 8 with
// the nearest-reference limit where every φ underflows.
class RadialField {
 public:
  RadialField(std::span<const ColorCorrespondence> pairs, double clusterRadius,
              const KernelEvaluation::RadialFunction& phi)
      : _phi(phi) {
    std::vector<ColorCorrespondence> references;
    if (clusterRadius > 0.0) {
      references = clusterReferences(pairs, clusterRadius).references;
    } else {
      references.assign(pairs.begin(), pairs.end());
    }
    const Eigen::Index n = static_cast<Eigen::Index>(references.size());
    Eigen::MatrixXd matrix(n, n);
    Eigen::MatrixX3d vectors(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) {
      _centers.push_back(references[i].source);
      vectors.row(i) = references[i].vector().transpose();
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) matrix(i, j) = _phi((_centers[i] - _centers[j]).norm());
    }
    const Eigen::VectorXd rowSums = matrix.rowwise().sum();
    matrix = rowSums.cwiseInverse().asDiagonal() * matrix;
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> solver;
    solver.setThreshold(1e-7);
    solver.compute(matrix);
    const Eigen::MatrixX3d weights = solver.solve(vectors);
    for (Eigen::Index i = 0; i < n; ++i) _weights.emplace_back(weights.row(i).transpose());
  }

  Eigen::Vector3d apply(const Eigen::Vector3d& lab) const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double support = 0.0;
    std::size_t nearest = 0;
    double nearestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < _centers.size(); ++i) {
      const double distance = (_centers[i] - lab).norm();
      const double value = _phi(distance);
      sum += value * _weights[i];
      support += value;
      if (distance < nearestDistance) {
        nearestDistance = distance;
        nearest = i;
      }
    }
    return lab + (support > 0.0 ? Eigen::Vector3d(sum / support) : _weights[nearest]);
  }

 private:
  const KernelEvaluation::RadialFunction& _phi;
  std::vector<Eigen::Vector3d> _centers;
  std::vector<Eigen::Vector3d> _weights;
};

}  // namespace

KernelEvaluation::KernelEvaluation(std::vector<EvaluationFrame> frames, double referenceFraction,
                                   std::uint32_t seed, double clusterRadius)
    : _frames(std::move(frames)), _clusterRadius(clusterRadius) {
  if (_frames.empty()) throw Error("kernel evaluation: no frames");
  const std::size_t n = _frames.front().referenceLab.size();
  for (std::size_t f = 0; f < _frames.size(); ++f) {
    const EvaluationFrame& frame = _frames[f];
    if (frame.referenceLab.size() != n || frame.cameraLab.size() != n) {
      std::ostringstream message;
      message << "kernel evaluation: frame " << f << " holds " << frame.referenceLab.size()
              << " reference and " << frame.cameraLab.size() << " camera colors, frame 0 " << n;
      throw Error(message.str());
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!frame.referenceLab[i].allFinite() || !frame.cameraLab[i].allFinite()) {
        std::ostringstream message;
        message << "kernel evaluation: frame " << f << " patch " << i << " is not finite";
        throw Error(message.str());
      }
    }
  }
  const auto count =
      static_cast<std::size_t>(std::lround(referenceFraction * static_cast<double>(n)));
  if (!(referenceFraction > 0.0 && referenceFraction < 1.0) ||
      count < AffineColorMap::kMinimumPairs || count >= n) {
    std::ostringstream message;
    message << "kernel evaluation: a reference fraction of " << referenceFraction << " of " << n
            << " patches leaves " << count << " references (need >= 4 and a held-out patch)";
    throw Error(message.str());
  }
  if (!(clusterRadius >= 0.0)) throw Error("kernel evaluation: negative cluster radius");
  // One random split per frame, fixed by the seed.
  DeterministicRandom random(seed);
  for (std::size_t f = 0; f < _frames.size(); ++f) {
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    random.shuffle(order);
    std::vector<std::size_t> references(order.begin(), order.begin() + static_cast<long>(count));
    std::vector<std::size_t> heldOut(order.begin() + static_cast<long>(count), order.end());
    std::sort(references.begin(), references.end());
    std::sort(heldOut.begin(), heldOut.end());
    _references.push_back(std::move(references));
    _heldOut.push_back(std::move(heldOut));
  }
}

EvaluationScore KernelEvaluation::score(
    std::size_t frame,
    const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& predict) const {
  const EvaluationFrame& data = _frames.at(frame);
  EvaluationScore result;
  for (std::size_t i : _heldOut[frame]) {
    const Eigen::Vector3d predicted = predict(data.referenceLab[i]);
    result.deltaE2000 += deltaE2000(predicted, data.cameraLab[i]);
    result.deltaE76 += deltaE76(predicted, data.cameraLab[i]);
  }
  const double count = static_cast<double>(_heldOut[frame].size());
  result.deltaE2000 /= count;
  result.deltaE76 /= count;
  return result;
}

namespace {

std::vector<ColorCorrespondence> pairsOf(const EvaluationFrame& data,
                                         std::span<const std::size_t> indices) {
  std::vector<ColorCorrespondence> pairs;
  pairs.reserve(indices.size());
  for (std::size_t i : indices) pairs.push_back({data.referenceLab[i], data.cameraLab[i]});
  return pairs;
}

}  // namespace

EvaluationScore KernelEvaluation::scoreKernel(std::size_t frame, const RbfKernel& kernel) const {
  ColorFieldSettings settings;
  settings.kernel = kernel;
  settings.clusterRadius = _clusterRadius;
  settings.conditionLimit = _conditionLimit;
  const ColorField field(pairsOf(_frames.at(frame), _references.at(frame)), settings);
  return score(frame, [&](const Eigen::Vector3d& lab) { return field.apply(lab); });
}

EvaluationScore KernelEvaluation::scoreRadial(std::size_t frame, const RadialFunction& phi) const {
  const RadialField field(pairsOf(_frames.at(frame), _references.at(frame)), _clusterRadius, phi);
  return score(frame, [&](const Eigen::Vector3d& lab) { return field.apply(lab); });
}

EvaluationScore KernelEvaluation::scoreAffine(std::size_t frame) const {
  const AffineColorMap map = AffineColorMap::fit(pairsOf(_frames.at(frame), _references.at(frame)));
  return score(frame, [&](const Eigen::Vector3d& lab) { return map.apply(lab); });
}

EvaluationScore KernelEvaluation::scoreIdentity(std::size_t frame) const {
  return score(frame, [](const Eigen::Vector3d& lab) { return lab; });
}

EvaluationScore KernelEvaluation::mean(
    const std::function<EvaluationScore(std::size_t)>& perFrame) const {
  EvaluationScore total;
  for (std::size_t f = 0; f < _frames.size(); ++f) total += perFrame(f);
  total.deltaE2000 /= static_cast<double>(_frames.size());
  total.deltaE76 /= static_cast<double>(_frames.size());
  return total;
}

}  // namespace camctl
