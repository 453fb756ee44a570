#include "camctl/stereo/StereoConstraintSolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "OfficeMonitor.h"
#include "camctl/Error.h"

using camctl::DepthRange;
using camctl::StereoConstraintResult;
using camctl::StereoConstraintSolver;
using camctl::StereoGeometry;
using camctl::StereoParameters;
using camctl::StereoValidity;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

StereoGeometry pcGeometry() {
  return StereoGeometry(camctl::Display::pc(), camctl::VirtualCamera::vertical(0.8, 16.0 / 9.0));
}

// Fig. 15: a car that should appear in [-7.5, 0] cm, its environment in [-8, 14] cm.
// The scene depths are a made-up close-up: the car spans [4, 7], the street [2, 300].
const DepthRange kCarScene{4, 7}, kCarTarget{-7.5, 0.0};
const DepthRange kEnvironmentScene{2, 300}, kEnvironmentTarget{-8.0, 14.0};

double rangeError(const StereoGeometry& geometry, const StereoParameters& stereo,
                  const DepthRange& scene, const DepthRange& target) {
  return geometry.perceivedRange(stereo, scene).boundaryDistance(target);
}
}  // namespace

TEST(StereoConstraintSolver, OneRangeReproducesTheClosedForm) {
  const StereoGeometry geometry = camctl_test::officeGeometry();
  const DepthRange scene{50, 1000}, target{-8, 14};
  const StereoParameters exact = camctl::solveStereo(geometry, scene, target);
  StereoConstraintSolver solver(geometry);
  solver.addRange(scene, target, 3.0);
  const StereoConstraintResult fit = solver.solve();
  ASSERT_TRUE(fit.valid());
  EXPECT_TRUE(fit.converged);
  EXPECT_NEAR(fit.parameters.interaxial, exact.interaxial, 1e-10 * exact.interaxial);
  EXPECT_NEAR(fit.parameters.convergence, exact.convergence, 1e-10 * exact.convergence);
  EXPECT_LT(fit.cost, 1e-18);
}

TEST(StereoConstraintSolver, GaussNewtonConvergesToTheClosedFormFromAFarStart) {
  const StereoGeometry geometry = camctl_test::officeGeometry();
  const DepthRange scene{50, 1000}, target{-8, 14};
  const StereoParameters exact = camctl::solveStereo(geometry, scene, target);
  StereoConstraintSolver solver(geometry);
  solver.addRange(scene, target);
  for (const StereoParameters& start :
       {camctl_test::officeParameters(), geometry.parameters(0.01, 3000.0),
        geometry.parameters(8.0, 60.0)}) {
    const StereoConstraintResult fit = solver.solve(start);
    ASSERT_TRUE(fit.valid());
    EXPECT_TRUE(fit.converged);
    EXPECT_LT(fit.iterations, 30);
    EXPECT_NEAR(fit.parameters.interaxial, exact.interaxial, 1e-8 * exact.interaxial);
    EXPECT_NEAR(fit.parameters.convergence, exact.convergence, 1e-8 * exact.convergence);
  }
}

TEST(StereoConstraintSolver, ConsistentPointsAreRecoveredExactly) {
  // Points taken from one rig satisfy eq. 23 exactly; the solver finds that rig.
  const StereoGeometry geometry = pcGeometry();
  const StereoParameters truth = geometry.parameters(0.4, 25.0);
  StereoConstraintSolver solver(geometry);
  for (double c : {3.0, 10.0, 25.0, 70.0, 400.0})
    solver.addPoint(c, geometry.perceivedDepth(truth, c), c);
  const StereoConstraintResult fit = solver.solve(geometry.parameters(1.0, 100.0));
  ASSERT_TRUE(fit.valid());
  EXPECT_NEAR(fit.parameters.interaxial, 0.4, 1e-9);
  EXPECT_NEAR(fit.parameters.convergence, 25.0, 1e-8);
  // Equation 23 holds for every point.
  const double f = geometry.camera().focalLength, b = fit.parameters.interaxial,
               cvg = fit.parameters.convergence;
  for (const camctl::DepthConstraint& k : solver.constraints()) {
    const double d = geometry.disparityForDepth(k.perceivedDepth);
    EXPECT_NEAR(f * b * k.sceneDepth - f * b * cvg - k.sceneDepth * d * cvg, 0.0, 1e-9);
  }
}

TEST(StereoConstraintSolver, Figure15CarAndEnvironmentLeastSquares) {
  const StereoGeometry geometry = pcGeometry();
  StereoConstraintSolver solver(geometry);
  solver.addRange(kEnvironmentScene, kEnvironmentTarget);
  solver.addRange(kCarScene, kCarTarget);
  const StereoConstraintResult fit = solver.solve();
  ASSERT_TRUE(fit.valid());
  EXPECT_TRUE(fit.converged);
  EXPECT_GT(fit.cost, 0.0);  // the two wishes conflict
  // A minimum: every small move of (b, c_cvg) costs more.
  for (double db : {-1e-4, 1e-4}) {
    for (double dc : {-1e-4, 1e-4}) {
      const StereoParameters moved = geometry.parameters(fit.parameters.interaxial * (1 + db),
                                                         fit.parameters.convergence * (1 + dc));
      EXPECT_GE(solver.cost(moved), fit.cost);
    }
  }
  // Better overall than satisfying either wish exactly.
  const StereoParameters carOnly = camctl::solveStereo(geometry, kCarScene, kCarTarget);
  const StereoParameters environmentOnly =
      camctl::solveStereo(geometry, kEnvironmentScene, kEnvironmentTarget);
  EXPECT_LT(fit.cost, solver.cost(carOnly));
  EXPECT_LT(fit.cost, solver.cost(environmentOnly));
  // Same minimum from a different start.
  const StereoConstraintResult warm = solver.solve(environmentOnly);
  EXPECT_NEAR(warm.parameters.interaxial, fit.parameters.interaxial,
              1e-7 * fit.parameters.interaxial);
  EXPECT_NEAR(warm.parameters.convergence, fit.parameters.convergence,
              1e-7 * fit.parameters.convergence);
}

TEST(StereoConstraintSolver, WeightsTradeTheConstraintsOff) {
  const StereoGeometry geometry = pcGeometry();
  double previousCarError = std::numeric_limits<double>::infinity();
  double previousEnvironmentError = 0.0;
  for (double carWeight : {0.01, 0.1, 1.0, 10.0, 100.0}) {
    StereoConstraintSolver solver(geometry);
    solver.addRange(kEnvironmentScene, kEnvironmentTarget);
    solver.addRange(kCarScene, kCarTarget, carWeight);
    const StereoConstraintResult fit = solver.solve();
    ASSERT_TRUE(fit.valid()) << carWeight;
    const double carError = rangeError(geometry, fit.parameters, kCarScene, kCarTarget);
    const double environmentError =
        rangeError(geometry, fit.parameters, kEnvironmentScene, kEnvironmentTarget);
    EXPECT_LT(carError, previousCarError) << carWeight;
    EXPECT_GT(environmentError, previousEnvironmentError) << carWeight;
    previousCarError = carError;
    previousEnvironmentError = environmentError;
  }
}

TEST(StereoConstraintSolver, RejectsBadConstraints) {
  StereoConstraintSolver solver(pcGeometry());
  EXPECT_THROW(solver.addRange({0, 10}, {-8, 14}), camctl::Error);
  EXPECT_THROW(solver.addRange({10, 5}, {-8, 14}), camctl::Error);
  EXPECT_THROW(solver.addRange({5, 10}, {14, -8}), camctl::Error);
  EXPECT_THROW(solver.addRange({5, kNaN}, {-8, 14}), camctl::Error);
  EXPECT_THROW(solver.addRange({5, 10}, {-8, 14}, 0.0), camctl::Error);
  EXPECT_THROW(solver.addRange({5, 10}, {-8, 14}, -1.0), camctl::Error);
  EXPECT_THROW(solver.addRange({5, 10}, {-8, 14}, kNaN), camctl::Error);
  EXPECT_THROW(solver.addPoint(5, -65), camctl::Error);  // at the viewer's eyes
  EXPECT_THROW(solver.addPoint(5, std::numeric_limits<double>::infinity()), camctl::Error);
  EXPECT_TRUE(solver.constraints().empty());
}

TEST(StereoConstraintSolver, UnderdeterminedSystemsAreReported) {
  StereoConstraintSolver solver(pcGeometry());
  EXPECT_EQ(solver.solve().validity, StereoValidity::InvalidSceneRange);
  solver.addPoint(10, -2);
  solver.addPoint(10, 3);  // same scene depth: (b, c_cvg) not pinned down
  EXPECT_EQ(solver.solve().validity, StereoValidity::InvalidSceneRange);
  solver.addPoint(50, 5);
  EXPECT_TRUE(solver.solve().valid());
  solver.clear();
  EXPECT_TRUE(solver.constraints().empty());
}

TEST(StereoConstraintSolver, UnmappableWishesAreReported) {
  // Both ends in front of the screen with a scene far too deep for it: the cost only
  // falls toward parallel cameras (c_cvg = ∞), which is no valid rig.
  StereoConstraintSolver solver(pcGeometry());
  solver.addRange({1, 1e4}, {-6, -5});
  EXPECT_EQ(solver.solve().validity, StereoValidity::Unmappable);
}

TEST(StereoConstraintSolver, ContradictoryWishesStillGetACompromise) {
  // A nearer point wished behind a farther one cannot be met (eq. 11 increases with c);
  // the solver still returns the valid rig closest in the least-squares sense.
  const StereoGeometry geometry = pcGeometry();
  StereoConstraintSolver solver(geometry);
  solver.addPoint(5, 6);
  solver.addPoint(50, -4);
  solver.addPoint(20, 0);
  const StereoConstraintResult fit = solver.solve();
  ASSERT_TRUE(fit.valid());
  EXPECT_TRUE(fit.converged);
  EXPECT_GT(fit.cost, 0.0);
  EXPECT_LE(fit.cost, solver.cost(camctl::solveStereo(geometry, {5, 50}, {-4, 6})));
}
