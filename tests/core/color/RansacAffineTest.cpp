// RansacAffine (ch. 5 §5.2 step 2) on synthetic data: a known affine transfer between
// reference and frame colors plus injected outliers, degenerate sets, determinism.
#include "camctl/color/RansacAffine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "ArTestData.h"
#include "camctl/Error.h"

using camctl::RansacAffine;
using camctl::RansacAffineResult;
using camctl::RansacAffineSettings;
using Eigen::Vector3d;

namespace {

struct Scenario {
  std::vector<Vector3d> references, frame;
  std::vector<bool> outlier;
};

// `outlierFraction` of the pairs moved 25–70 ΔE away (toward an occluder's dark skin tone
// or a highlight's white); the rest follow the transfer with ~0.7 ΔE of noise.
Scenario scenario(std::size_t count, double outlierFraction, std::uint32_t seed) {
  Scenario s;
  s.references = camctl_test::randomLabColors(count, seed);
  camctl::DeterministicRandom random(seed + 1);
  const Eigen::Matrix3d a = camctl_test::transferMatrix(1.5);
  const Vector3d t = camctl_test::transferOffset(1.5);
  for (std::size_t i = 0; i < count; ++i) {
    Vector3d d = a * s.references[i] + t;
    d += 0.4 * Vector3d(random.normal(), random.normal(), random.normal());
    const bool bad = random.uniform() < outlierFraction;
    if (bad) {
      const Vector3d corrupt = random.uniform() < 0.5 ? Vector3d(35.0, 18.0, 22.0)  // skin
                                                      : Vector3d(98.0, 0.0, 2.0);   // white
      const double mix = random.uniform(0.6, 1.0);
      d = (1.0 - mix) * d + mix * corrupt;
      if ((d - (a * s.references[i] + t)).norm() < 25.0) d += Vector3d(30.0, 0.0, 0.0);
    }
    s.frame.push_back(d);
    s.outlier.push_back(bad);
  }
  return s;
}

}  // namespace

TEST(RansacAffine, RequiredIterationsFollowTheNinetyNinePercentFormula) {
  RansacAffineSettings settings;
  settings.minIterations = 1;
  settings.maxIterations = 100000;
  const RansacAffine ransac(settings);
  // N = ceil(log(0.01) / log(1 - w^4)).
  EXPECT_EQ(ransac.requiredIterations(0.5), 72);
  EXPECT_EQ(ransac.requiredIterations(0.8), 9);
  EXPECT_EQ(ransac.requiredIterations(1.0), 1);
  EXPECT_EQ(ransac.requiredIterations(0.0), 100000);
  const RansacAffine clamped(RansacAffineSettings{});
  EXPECT_EQ(clamped.requiredIterations(1.0), 8);     // minIterations
  EXPECT_EQ(clamped.requiredIterations(0.1), 1000);  // maxIterations
}

TEST(RansacAffine, FindsInjectedOutliersWithHighRecallAndPrecision) {
  std::size_t truePositives = 0, falsePositives = 0, falseNegatives = 0;
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    const Scenario s = scenario(120, 0.3, seed * 17);
    const RansacAffineResult result = RansacAffine().fit(s.references, s.frame);
    ASSERT_TRUE(result.found);
    EXPECT_EQ(result.validCount, 120u);
    EXPECT_GT(result.iterations, 0);
    for (std::size_t i = 0; i < s.frame.size(); ++i) {
      const bool flagged = !result.inliers[i];
      if (flagged && s.outlier[i]) ++truePositives;
      if (flagged && !s.outlier[i]) ++falsePositives;
      if (!flagged && s.outlier[i]) ++falseNegatives;
    }
    // The refit on the inliers recovers the transfer.
    const Eigen::Matrix3d a = camctl_test::transferMatrix(1.5);
    EXPECT_LT((result.model.matrix() - a).norm(), 0.02);
    EXPECT_LT((result.model.translation() - camctl_test::transferOffset(1.5)).norm(), 1.5);
    EXPECT_LT(result.meanInlierResidual, 1.5);
  }
  const double recall = double(truePositives) / double(truePositives + falseNegatives);
  const double precision = double(truePositives) / double(truePositives + falsePositives);
  EXPECT_GE(recall, 0.98);
  EXPECT_GE(precision, 0.98);
}

TEST(RansacAffine, IsDeterministicForAGivenSeed) {
  const Scenario s = scenario(80, 0.4, 99);
  const RansacAffineResult first = RansacAffine().fit(s.references, s.frame);
  const RansacAffineResult second = RansacAffine().fit(s.references, s.frame);
  EXPECT_EQ(first.inliers, second.inliers);
  EXPECT_EQ(first.iterations, second.iterations);
  EXPECT_EQ(first.model.augmented(), second.model.augmented());
}

TEST(RansacAffine, AdaptsTheIterationCountToTheInlierRatio) {
  const Scenario clean = scenario(100, 0.0, 5);
  const Scenario dirty = scenario(100, 0.45, 5);
  const RansacAffineResult a = RansacAffine().fit(clean.references, clean.frame);
  const RansacAffineResult b = RansacAffine().fit(dirty.references, dirty.frame);
  EXPECT_EQ(a.inlierCount, 100u);
  EXPECT_EQ(a.iterations, RansacAffineSettings{}.minIterations);
  EXPECT_GT(b.iterations, a.iterations);
  EXPECT_LE(b.iterations, RansacAffineSettings{}.maxIterations);
}

TEST(RansacAffine, NonFinitePairsTakeNoPart) {
  Scenario s = scenario(40, 0.0, 7);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.frame[3] = Vector3d(nan, 0.0, 0.0);
  s.references[9] = Vector3d(0.0, std::numeric_limits<double>::infinity(), 0.0);
  const RansacAffineResult result = RansacAffine().fit(s.references, s.frame);
  ASSERT_TRUE(result.found);
  EXPECT_EQ(result.validCount, 38u);
  EXPECT_EQ(result.inlierCount, 38u);
  EXPECT_FALSE(result.inliers[3]);
  EXPECT_FALSE(result.inliers[9]);
  EXPECT_TRUE(std::isnan(result.residuals[3]));
}

TEST(RansacAffine, FewerThanFourValidPairsGiveNoModel) {
  const Scenario s = scenario(3, 0.0, 11);
  const RansacAffineResult result = RansacAffine().fit(s.references, s.frame);
  EXPECT_FALSE(result.found);
  EXPECT_EQ(result.inlierCount, 0u);
  EXPECT_EQ(result.inliers, std::vector<bool>(3, false));
  EXPECT_EQ(result.iterations, 0);
}

TEST(RansacAffine, IdenticalReferenceColorsGiveNoModel) {
  const std::vector<Vector3d> references(12, Vector3d(50.0, 10.0, -10.0));
  const std::vector<Vector3d> frame(12, Vector3d(55.0, 12.0, -8.0));
  const RansacAffineResult result = RansacAffine().fit(references, frame);
  EXPECT_FALSE(result.found);
  EXPECT_EQ(result.inlierCount, 0u);
  EXPECT_TRUE(result.model.matrix().isIdentity());
  // Varied references but one frame color (the whole card behind one occluder): A = 0
  // fits exactly, and is rejected as no camera change.
  const std::vector<Vector3d> varied = camctl_test::randomLabColors(12, 5);
  const RansacAffineResult collapsed = RansacAffine().fit(varied, frame);
  EXPECT_FALSE(collapsed.found);
}

TEST(RansacAffine, RejectsMismatchedSizesAndBadSettings) {
  const std::vector<Vector3d> four(4, Vector3d::Zero()), five(5, Vector3d::Zero());
  EXPECT_THROW(RansacAffine().fit(four, five), camctl::Error);
  RansacAffineSettings bad;
  bad.threshold = -1.0;
  EXPECT_THROW(RansacAffine{bad}, camctl::Error);
  bad = {};
  bad.confidence = 1.0;
  EXPECT_THROW(RansacAffine{bad}, camctl::Error);
  bad = {};
  bad.maxIterations = 2;
  EXPECT_THROW(RansacAffine{bad}, camctl::Error);
  bad = {};
  bad.minScale = 0.0;
  EXPECT_THROW(RansacAffine{bad}, camctl::Error);
}
