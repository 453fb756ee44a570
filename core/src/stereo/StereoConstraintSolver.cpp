#include "camctl/stereo/StereoConstraintSolver.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <Eigen/LU>

#include "StereoChecks.h"

namespace camctl {

using stereo_checks::error;
using stereo_checks::positiveFinite;
using stereo_checks::Range;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The unknowns in which eq. 10 is linear: d(c) = twiceShift - fb / c.
struct Unknowns {
  double twiceShift;  // 2h = f b / c_cvg (eq. 16)
  double fb;          // f b
};

// Adds one weighted row to the 2×2 normal equations of a fit in (2h, f b).
struct NormalEquations {
  Eigen::Matrix2d lhs = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();

  void add(const Eigen::Vector2d& row, double weight, double value) {
    lhs += weight * row * row.transpose();
    rhs += weight * value * row;
  }
  // False when the constraints do not pin both unknowns (one distinct scene depth).
  bool solve(Eigen::Vector2d& x) const {
    const double det = lhs.determinant();
    if (!(std::abs(det) > 1e-14 * lhs.squaredNorm())) return false;
    x = lhs.inverse() * rhs;
    return x.allFinite();
  }
};

Eigen::Vector2d disparityRow(double sceneDepth) {
  return {1.0, -1.0 / sceneDepth};
}

}  // namespace

StereoConstraintSolver::StereoConstraintSolver(const StereoGeometry& geometry)
    : StereoConstraintSolver(geometry, Options{}) {}

StereoConstraintSolver::StereoConstraintSolver(const StereoGeometry& geometry,
                                               const Options& options)
    : _geometry(geometry), _options(options) {}

void StereoConstraintSolver::addRange(const DepthRange& sceneRange, const DepthRange& targetRange,
                                      double weight) {
  if (!(sceneRange.ordered() && sceneRange.near > 0.0))
    throw error("StereoConstraintSolver: scene range ", Range{sceneRange},
                " must satisfy 0 < near < far < infinity");
  if (!targetRange.ordered())
    throw error("StereoConstraintSolver: target range ", Range{targetRange},
                " must satisfy near < far, both finite");
  addPoint(sceneRange.near, targetRange.near, weight);
  addPoint(sceneRange.far, targetRange.far, weight);
}

void StereoConstraintSolver::addPoint(double sceneDepth, double perceivedDepth, double weight) {
  stereo_checks::requirePositive("StereoConstraintSolver", "scene depth", sceneDepth);
  stereo_checks::requirePositive("StereoConstraintSolver", "weight", weight);
  const double viewerDistance = _geometry.display().viewerDistance;
  if (!(std::isfinite(perceivedDepth) && perceivedDepth > -viewerDistance))
    throw error("StereoConstraintSolver: perceived depth ", perceivedDepth,
                " must be finite and > -d_v = ", -viewerDistance);
  _constraints.push_back({sceneDepth, perceivedDepth, weight});
}

namespace {

// Σ weight (z(c_i) - z_i)² for the unknowns (2h, f b); infinity where the
// configuration is invalid (c_cvg ≤ 0, b ≤ 0, or a constrained point diverges).
double costOf(const StereoGeometry& geometry, std::span<const DepthConstraint> constraints,
              const Unknowns& x) {
  if (!(x.twiceShift > 0.0 && x.fb > 0.0)) return kInfinity;
  double sum = 0.0;
  for (const DepthConstraint& k : constraints) {
    const double z = geometry.depthForDisparity(x.twiceShift - x.fb / k.sceneDepth);
    if (!std::isfinite(z)) return kInfinity;
    sum += k.weight * (z - k.perceivedDepth) * (z - k.perceivedDepth);
  }
  return sum;
}

StereoParameters toParameters(const StereoGeometry& geometry, const Unknowns& x) {
  return geometry.parameters(x.fb / geometry.camera().focalLength, x.fb / x.twiceShift);
}

Unknowns toUnknowns(const StereoGeometry& geometry, const StereoParameters& stereo) {
  const double fb = geometry.camera().focalLength * stereo.interaxial;
  return {fb / stereo.convergence, fb};
}

// Weighted linear fit of eq. 10 to the wanted disparities, each row weighted by
// (dz/dd)² so that it approximates the perceived-depth cost to first order. Exact when
// the system is consistent (then it equals eq. 22 and eq. 29).
bool linearFit(const StereoGeometry& geometry, std::span<const DepthConstraint> constraints,
               Unknowns& x) {
  const double divergence = geometry.divergenceDisparity();
  const double viewerDistance = geometry.display().viewerDistance;
  NormalEquations normal;
  for (const DepthConstraint& k : constraints) {
    const double d = geometry.disparityForDepth(k.perceivedDepth);
    const double slope = viewerDistance * divergence / ((divergence - d) * (divergence - d));
    normal.add(disparityRow(k.sceneDepth), k.weight * slope * slope, d);
  }
  Eigen::Vector2d solution;
  if (!normal.solve(solution)) return false;
  x = {solution[0], solution[1]};
  return true;
}

StereoConstraintResult failure(StereoValidity validity) {
  StereoConstraintResult result;
  result.validity = validity;
  return result;
}

bool distinctSceneDepths(std::span<const DepthConstraint> constraints) {
  if (constraints.empty()) return false;
  const double first = constraints.front().sceneDepth;
  return std::any_of(constraints.begin(), constraints.end(),
                     [first](const DepthConstraint& k) { return k.sceneDepth != first; });
}

}  // namespace

double StereoConstraintSolver::cost(const StereoParameters& stereo) const {
  if (!stereo.valid()) return kInfinity;
  return costOf(_geometry, _constraints, toUnknowns(_geometry, stereo));
}

StereoConstraintResult StereoConstraintSolver::solve() const {
  if (!distinctSceneDepths(_constraints)) return failure(StereoValidity::InvalidSceneRange);
  Unknowns start{};
  if (linearFit(_geometry, _constraints, start) &&
      std::isfinite(costOf(_geometry, _constraints, start)))
    return solve(toParameters(_geometry, start));
  // The linear fit left the valid region: start from an exact map instead, of the
  // outermost constrained scene depths to their wishes, or else to the wishes' hull.
  const auto bySceneDepth = [](const DepthConstraint& a, const DepthConstraint& b) {
    return a.sceneDepth < b.sceneDepth;
  };
  const auto byPerceivedDepth = [](const DepthConstraint& a, const DepthConstraint& b) {
    return a.perceivedDepth < b.perceivedDepth;
  };
  const auto [nearest, farthest] =
      std::minmax_element(_constraints.begin(), _constraints.end(), bySceneDepth);
  const auto [front, back] =
      std::minmax_element(_constraints.begin(), _constraints.end(), byPerceivedDepth);
  const DepthRange sceneSpan{nearest->sceneDepth, farthest->sceneDepth};
  for (const DepthRange& wish : {DepthRange{nearest->perceivedDepth, farthest->perceivedDepth},
                                 DepthRange{front->perceivedDepth, back->perceivedDepth}}) {
    const StereoSolution exact = trySolveStereo(_geometry, sceneSpan, wish);
    if (exact.valid()) return solve(exact.parameters);
  }
  return failure(StereoValidity::Unmappable);
}

StereoConstraintResult StereoConstraintSolver::solve(const StereoParameters& start) const {
  if (!distinctSceneDepths(_constraints)) return failure(StereoValidity::InvalidSceneRange);
  Unknowns x = toUnknowns(_geometry, start);
  double current = costOf(_geometry, _constraints, x);
  if (!std::isfinite(current)) return solve();  // an invalid start: use the default one

  const double divergence = _geometry.divergenceDisparity();
  const double viewerDistance = _geometry.display().viewerDistance;
  StereoConstraintResult result;
  while (result.iterations < _options.maxIterations && !result.converged) {
    ++result.iterations;
    // Gauss–Newton: linearise z(c_i) = d_v d_i / (D - d_i) around x, d_i = 2h - fb / c_i.
    NormalEquations normal;
    for (const DepthConstraint& k : _constraints) {
      const double d = x.twiceShift - x.fb / k.sceneDepth;
      const double residual = viewerDistance * d / (divergence - d) - k.perceivedDepth;
      const double slope = viewerDistance * divergence / ((divergence - d) * (divergence - d));
      normal.add(slope * disparityRow(k.sceneDepth), k.weight, -residual);
    }
    Eigen::Vector2d step;
    if (!normal.solve(step)) break;
    // Halve the step until it stays valid and does not increase the cost.
    bool accepted = false;
    for (double scale = 1.0; scale > 1e-12 && !accepted; scale *= 0.5) {
      const Unknowns candidate{x.twiceShift + scale * step[0], x.fb + scale * step[1]};
      const double candidateCost = costOf(_geometry, _constraints, candidate);
      if (candidateCost > current) continue;
      accepted = true;
      result.converged = std::abs(scale * step[0]) <= _options.tolerance * x.twiceShift &&
                         std::abs(scale * step[1]) <= _options.tolerance * x.fb;
      x = candidate;
      current = candidateCost;
    }
    if (!accepted) result.converged = true;  // no descent left along the Gauss–Newton step
  }
  result.parameters = toParameters(_geometry, x);
  result.cost = current;
  result.validity = result.parameters.valid() ? StereoValidity::Valid : StereoValidity::Unmappable;
  return result;
}

}  // namespace camctl
