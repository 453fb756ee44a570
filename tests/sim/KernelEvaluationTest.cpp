// The kernel/ε evaluation of ch. 5 §2.2 on a tiny synthetic dataset.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/sim/CameraColorModel.h"
#include "camctl/sim/CameraSettingsSequence.h"
#include "camctl/sim/ColorChart.h"
#include "camctl/sim/EpsilonSearch.h"
#include "camctl/sim/KernelEvaluation.h"

namespace camctl {
namespace {

std::vector<EvaluationFrame> tinyDataset(std::size_t frames) {
  const ColorChart chart = ColorChart::read("/usr/share/color/argyll/ref/ColorCheckerPassport.cie");
  std::vector<Eigen::Vector3d> labs;
  for (const ChartPatch& p : chart.patches()) labs.push_back(p.labD65);
  CameraSequenceSettings s;
  s.frames = frames;
  s.seed = 3;
  s.whiteBalances = {{"Daylight", Eigen::Vector3d::Ones()},
                     {"Tungsten", Eigen::Vector3d(0.6, 1.0, 1.7)}};
  const CameraColorModel model;
  std::vector<EvaluationFrame> dataset;
  // Skip the first frames: they sit at the defaults, where the camera is the identity.
  const auto sequence = CameraSettingsSequence::randomWalk(s);
  for (std::size_t f = 0; f < sequence.size(); ++f) {
    EvaluationFrame frame;
    frame.referenceLab = labs;
    for (const Eigen::Vector3d& srgb :
         model.renderPatches(labs, sequence[f].settings, 100 + static_cast<std::uint32_t>(f))) {
      frame.cameraLab.push_back(srgbToLab(srgb));
    }
    dataset.push_back(std::move(frame));
  }
  return dataset;
}

TEST(KernelEvaluation, SplitsHalfTheReferences) {
  const KernelEvaluation evaluation(tinyDataset(3));
  EXPECT_EQ(evaluation.patchCount(), 50u);
  EXPECT_EQ(evaluation.referencesOf(0).size(), 25u);
  EXPECT_EQ(evaluation.heldOutOf(0).size(), 25u);
  EXPECT_NE(std::vector<std::size_t>(evaluation.referencesOf(0).begin(),
                                     evaluation.referencesOf(0).end()),
            std::vector<std::size_t>(evaluation.referencesOf(1).begin(),
                                     evaluation.referencesOf(1).end()));
  EXPECT_THROW(KernelEvaluation(tinyDataset(1), 0.04), Error);
}

TEST(KernelEvaluation, FindsAFiniteOptimumThatBeatsTheIdentity) {
  const KernelEvaluation evaluation(tinyDataset(40));
  const double identity =
      evaluation.mean([&](std::size_t f) { return evaluation.scoreIdentity(f); }).deltaE2000;
  EXPECT_GT(identity, 2.0);
  struct Case {
    RbfKernel::Shape shape;
    double lo, hi;
  };
  for (const Case& c :
       {Case{RbfKernel::Shape::Shepard, 0.2, 40.0}, Case{RbfKernel::Shape::Gaussian, 0.002, 2.0},
        Case{RbfKernel::Shape::InverseQuadric, 0.002, 2.0}}) {
    const auto score = [&](double epsilon) {
      return evaluation
          .mean(
              [&](std::size_t f) { return evaluation.scoreKernel(f, RbfKernel(c.shape, epsilon)); })
          .deltaE2000;
    };
    const EpsilonOptimum optimum = minimizeEpsilon(logGrid(c.lo, c.hi, 13), score, 10);
    EXPECT_TRUE(std::isfinite(optimum.epsilon)) << RbfKernel::shapeName(c.shape);
    EXPECT_GT(optimum.epsilon, c.lo) << RbfKernel::shapeName(c.shape);
    EXPECT_LT(optimum.epsilon, c.hi) << RbfKernel::shapeName(c.shape);
    EXPECT_LT(optimum.score, 0.7 * identity) << RbfKernel::shapeName(c.shape);
    // The generic radial path agrees with ColorField for the same kernel.
    const RbfKernel kernel(c.shape, optimum.epsilon);
    EXPECT_NEAR(evaluation.scoreRadial(5, [&](double r) { return kernel(r); }).deltaE2000,
                evaluation.scoreKernel(5, kernel).deltaE2000, 1e-6);
  }
  const double affine =
      evaluation.mean([&](std::size_t f) { return evaluation.scoreAffine(f); }).deltaE2000;
  EXPECT_LT(affine, identity);
}

TEST(EpsilonSearch, RefinesAParabolaInLogEpsilon) {
  const auto f = [](double e) { return std::pow(std::log(e / 0.37), 2) + 1.0; };
  const EpsilonOptimum optimum = minimizeEpsilon(logGrid(0.01, 10.0, 9), f);
  EXPECT_TRUE(optimum.interior);
  EXPECT_NEAR(optimum.epsilon, 0.37, 1e-3);
  // A monotone score has no interior optimum.
  EXPECT_FALSE(minimizeEpsilon(logGrid(0.1, 1.0, 5), [](double e) { return e; }).interior);
  EXPECT_THROW(logGrid(1.0, 0.5, 4), Error);
}

TEST(EpsilonSearch, NonZeroOptimumIgnoresTheFlatLimit) {
  // In log ε: the flat-limit basin with the deeper minimum at −2.5, the instability peak
  // at −1, the non-zero minimum at 1.5.
  const auto f = [](double e) {
    const double x = std::log(e);
    const double s = std::sin(std::numbers::pi * (x + 1.0) / (x < -1.0 ? 3.0 : 5.0));
    return 1.0 - (x < -1.0 ? 2.0 : 1.0) * s * s;
  };
  const std::vector<double> grid = logGrid(std::exp(-3.0), std::exp(3.0), 25);
  std::vector<double> scores;
  for (double e : grid) scores.push_back(f(e));
  EXPECT_NEAR(std::log(minimizeEpsilon(grid, f).epsilon), -2.5, 1e-3);
  const EpsilonOptimum optimum = refineNonZeroEpsilon(grid, scores, f);
  EXPECT_TRUE(optimum.interior);
  EXPECT_NEAR(std::log(optimum.epsilon), 1.5, 1e-3);
}

}  // namespace
}  // namespace camctl
