#pragma once
// The general case of thesis ch. 4 §3.2: several (scene depth -> perceived depth)
// constraints, e.g. a labelled object and its environment (Fig. 8, Fig. 15), that no
// single (b, c_cvg) meets exactly; solved in the weighted least-squares sense by
// Gauss–Newton.
//
// Eq. 23 (f b c_i - f b c_cvg - c_i d_i c_cvg = 0) is c_i c_cvg times the disparity
// residual f b (1/c_cvg - 1/c_i) - d_i, and its plain algebraic least squares is
// minimised by the trivial b = c_cvg = 0. We therefore minimise the residual in what
// the viewer sees, the perceived depth (eq. 11) minus the wanted z_i; each residual
// vanishes exactly when its row of eq. 23 holds, so a consistent system (one range:
// eq. 29) is solved exactly. The unknowns are (2h, f b), in which eq. 10 is linear.
#include <span>
#include <vector>

#include "camctl/stereo/DepthRange.h"
#include "camctl/stereo/SolveStereo.h"
#include "camctl/stereo/StereoGeometry.h"
#include "camctl/stereo/StereoParameters.h"

namespace camctl {

// Scene depth c_i that should appear at perceived depth z_i, weighted in the sum of
// squared perceived-depth errors.
struct DepthConstraint {
  double sceneDepth = 0.0, perceivedDepth = 0.0, weight = 1.0;
};

struct StereoConstraintResult {
  StereoValidity validity = StereoValidity::Valid;
  StereoParameters parameters;  // meaningful only when valid()
  double cost = 0.0;            // Σ weight (z(c_i) - z_i)², display units squared
  int iterations = 0;           // Gauss–Newton steps taken
  bool converged = false;       // the step or the gradient fell below the tolerance

  bool valid() const { return validity == StereoValidity::Valid; }
};

class StereoConstraintSolver {
 public:
  struct Options {
    int maxIterations = 50;
    double tolerance = 1e-12;  // relative step size that counts as converged
  };

  explicit StereoConstraintSolver(const StereoGeometry& geometry);
  StereoConstraintSolver(const StereoGeometry& geometry, const Options& options);

  // Both ends of `sceneRange` should appear at the ends of `targetRange`. Throws
  // camctl::Error for invalid ranges or a weight that is not positive and finite.
  void addRange(const DepthRange& sceneRange, const DepthRange& targetRange, double weight = 1.0);
  // One point, e.g. the frontmost point of a road (Fig. 8). Same checks.
  void addPoint(double sceneDepth, double perceivedDepth, double weight = 1.0);
  void clear() { _constraints.clear(); }
  std::span<const DepthConstraint> constraints() const { return _constraints; }

  // Starts from the weighted linear least-squares fit in disparity space (exact for a
  // consistent system). InvalidSceneRange when fewer than two distinct scene depths
  // are constrained; Unmappable when no valid (b, c_cvg) is found.
  StereoConstraintResult solve() const;
  // Warm start, e.g. from the previous frame's parameters.
  StereoConstraintResult solve(const StereoParameters& start) const;

  double cost(const StereoParameters& stereo) const;

 private:
  StereoGeometry _geometry;
  Options _options;
  std::vector<DepthConstraint> _constraints;
};

}  // namespace camctl
