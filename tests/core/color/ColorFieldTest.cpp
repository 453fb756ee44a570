#include "camctl/color/ColorField.h"

#include <gtest/gtest.h>

#include <iostream>

#include <limits>
#include <random>
#include <vector>

#include "ColorTestData.h"
#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"

using camctl::ColorCorrespondence;
using camctl::ColorField;
using camctl::ColorFieldSettings;
using camctl::RbfKernel;
using Eigen::Vector3d;

namespace {

const RbfKernel kKernels[] = {RbfKernel::shepard(), RbfKernel::gaussian(),
                              RbfKernel::inverseQuadric()};

ColorFieldSettings settingsWith(const RbfKernel& kernel, double clusterRadius = 1.0) {
  ColorFieldSettings settings;
  settings.kernel = kernel;
  settings.clusterRadius = clusterRadius;
  return settings;
}

}  // namespace

TEST(ColorField, ReproducesEveryReferenceExactly) {
  // The interpolation property of eqs. 3–7: at c_i the field gives d_i.
  for (std::size_t count : {1u, 5u, 24u, 100u}) {
    const auto references = camctl::test::cameraLikeReferences(count, 11 + count);
    for (const RbfKernel& kernel : kKernels) {
      SCOPED_TRACE(kernel.describe() + ", " + std::to_string(count) + " references");
      const ColorField field(references, settingsWith(kernel));
      ASSERT_EQ(field.referenceCount(), count);  // spaced ≥ 3 apart: nothing clustered
      EXPECT_EQ(field.rank(), count);
      EXPECT_LT(field.maxReferenceError(), 1e-6);
      for (const ColorCorrespondence& reference : references) {
        EXPECT_LT((field.apply(reference.source) - reference.target).norm(), 1e-6);
      }
    }
  }
}

TEST(ColorField, IsTheIdentityWhenTargetsEqualSources) {
  auto references = camctl::test::cameraLikeReferences(30, 3);
  for (ColorCorrespondence& reference : references) reference.target = reference.source;
  for (const RbfKernel& kernel : kKernels) {
    const ColorField field(references, settingsWith(kernel));
    for (const Vector3d& lab : camctl::test::randomLabColors(200, 4)) {
      EXPECT_LT(field.vectorAt(lab).norm(), 1e-12) << kernel.describe();
    }
  }
  EXPECT_TRUE(ColorField().isIdentity());
  EXPECT_EQ(ColorField().apply({50, 10, 20}), Vector3d(50, 10, 20));
}

TEST(ColorField, ReproducesAConstantShiftEverywhere) {
  // The rows of Φ sum to one (eq. 6), so equal constraint vectors give w_i = v and the
  // normalized field is that vector everywhere (also far outside the references).
  auto references = camctl::test::cameraLikeReferences(20, 5);
  const Vector3d shift(4, -3, 7);
  for (ColorCorrespondence& reference : references) reference.target = reference.source + shift;
  for (const RbfKernel& kernel : kKernels) {
    const ColorField field(references, settingsWith(kernel));
    for (const Vector3d& lab : camctl::test::randomLabColors(100, 6)) {
      EXPECT_LT((field.vectorAt(lab) - shift).norm(), 1e-9) << kernel.describe();
    }
    EXPECT_LT((field.vectorAt({300, 300, 300}) - shift).norm(), 1e-9) << kernel.describe();
  }
  // A single reference is a pure translation.
  const ColorField single(std::vector<ColorCorrespondence>{{{50, 0, 0}, {55, 5, -5}}});
  EXPECT_LT((single.apply({20, 40, 60}) - Vector3d(25, 45, 55)).norm(), 1e-12);
}

TEST(ColorField, BlendMovesAlongTheField) {
  const auto references = camctl::test::cameraLikeReferences(12, 8);
  const ColorField field(references);
  for (const Vector3d& lab : camctl::test::randomLabColors(50, 9)) {
    EXPECT_EQ(field.apply(lab, 0.0), lab);  // b = 0: identity
    const Vector3d full = field.apply(lab, 1.0);
    EXPECT_LT((full - (lab + field.vectorAt(lab))).norm(), 1e-12);
    EXPECT_LT((field.apply(lab, 0.25) - (lab + 0.25 * (full - lab))).norm(), 1e-12);
  }
  EXPECT_LT((field.apply(references[0].source, 1.0) - references[0].target).norm(), 1e-6);
  EXPECT_THROW(field.apply({50, 0, 0}, 1.5), camctl::Error);
  EXPECT_THROW(field.apply({50, 0, 0}, -0.1), camctl::Error);
  EXPECT_THROW(field.apply({50, 0, 0}, std::numeric_limits<double>::quiet_NaN()), camctl::Error);
}

TEST(ColorField, ClusteringMergesNearReferencesBeforeSolving) {
  std::vector<ColorCorrespondence> references = {
      {{50, 0, 0}, {55, 0, 0}}, {{50.5, 0, 0}, {50.5, 0, 5}}, {{70, 20, 20}, {70, 20, 20}}};
  const ColorField clustered(references);  // default radius 1
  ASSERT_EQ(clustered.referenceCount(), 2u);
  EXPECT_EQ(std::vector<std::size_t>(clustered.clusterOf().begin(), clustered.clusterOf().end()),
            (std::vector<std::size_t>{0, 0, 1}));
  // The merged reference moves the mean source by the mean vector.
  EXPECT_LT((clustered.apply({50.25, 0, 0}) - Vector3d(52.75, 0, 2.5)).norm(), 1e-6);
  const ColorField separate(references, settingsWith(RbfKernel(), 0.0));
  EXPECT_EQ(separate.referenceCount(), 3u);
  EXPECT_LT((separate.apply({50.5, 0, 0}) - Vector3d(50.5, 0, 5)).norm(), 1e-6);
}

TEST(ColorField, LargeSetsAreMergedDownToMaxReferences) {
  // 60 000 correspondences (a dense sampling, a long CSV): the radius doubles until at most
  // maxReferences clusters remain, so Φ stays small; the shift they all agree on survives.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> l(5, 95), ab(-50, 50);
  std::vector<ColorCorrespondence> many;
  for (int i = 0; i < 60000; ++i) {
    const Vector3d source(l(random), ab(random), ab(random));
    many.push_back({source, source + Vector3d(2, -1, 3)});
  }
  for (const double radius : {1.0, 0.0}) {
    ColorFieldSettings settings = settingsWith(RbfKernel(), radius);
    settings.maxReferences = 300;
    const ColorField field(many, settings);
    EXPECT_LE(field.referenceCount(), 300u);
    EXPECT_GT(field.referenceCount(), 300u / 8) << "merged far more than needed";
    EXPECT_GT(field.clusterRadius(), radius);
    EXPECT_EQ(field.clusterOf().size(), many.size());
    EXPECT_LT((field.apply({50, 10, -10}) - Vector3d(52, 9, -7)).norm(), 1e-6);
  }
  // Within the cap nothing changes: the settings' radius is used.
  const ColorField small(std::vector<ColorCorrespondence>(many.begin(), many.begin() + 50));
  EXPECT_EQ(small.clusterRadius(), 1.0);
  ColorFieldSettings none;
  none.maxReferences = 0;
  EXPECT_THROW(ColorField(many, none), camctl::Error);
}

TEST(ColorField, DuplicatedAndNearlyIdenticalReferencesDoNotBlowUp) {
  // With the clustering disabled, conflicting references at (nearly) the same source make
  // Φ singular to working precision (ch. 5 §2.1 "Discussion"); the rank-revealing solve
  // must still give bounded weights and a field that stays within the conflict's size.
  const auto background = camctl::test::cameraLikeReferences(10, 12, 10.0);
  for (double gap : {0.0, 1e-12, 1e-9, 1e-6, 1e-4, 1e-3}) {
    for (const RbfKernel& kernel : kKernels) {
      SCOPED_TRACE(kernel.describe() + ", gap " + std::to_string(gap));
      std::vector<ColorCorrespondence> references = background;
      const Vector3d c(45, 5, 5);
      references.push_back({c, c + Vector3d(6, 0, 0)});
      references.push_back({c + Vector3d(gap, 0, 0), c + Vector3d(-6, 0, 0)});
      references.push_back({c, c + Vector3d(6, 0, 0)});  // an exact duplicate too
      const ColorField field(references, settingsWith(kernel, 0.0));
      ASSERT_EQ(field.referenceCount(), references.size());
      EXPECT_LT(field.rank(), references.size());
      double largestVector = 0.0;
      for (const ColorCorrespondence& reference : references) {
        largestVector = std::max(largestVector, reference.vector().norm());
      }
      for (const Vector3d& weight : field.weights()) {
        ASSERT_TRUE(weight.allFinite());
        // Below the solve's resolution the weights stay of the vectors' size. (Above it, the
        // Shepard kernel resolves the pair with large opposite weights whose effects cancel:
        // the field below stays bounded all the same.)
        if (gap <= 1e-9) {
          EXPECT_LT(weight.norm(), 10.0 * largestVector);
        }
      }
      std::mt19937 random(1);
      std::normal_distribution<double> offset(0.0, 1.0);
      for (int i = 0; i < 400; ++i) {
        const double scale = i < 200 ? 1e-3 : 10.0;
        const Vector3d lab = c + scale * Vector3d(offset(random), offset(random), offset(random));
        const Vector3d v = field.vectorAt(lab);
        ASSERT_TRUE(v.allFinite());
        ASSERT_LT(v.norm(), 3.0 * largestVector) << lab.transpose();
      }
      // Below the solve's resolution the conflict is settled in the least-squares sense:
      // the field reaches the mean target (+6, −6, +6 → +2).
      if (gap <= 1e-9) {
        EXPECT_LT((field.apply(c) - (c + Vector3d(2, 0, 0))).norm(), 1e-3);
      }
      // The other references are unaffected by the conflict.
      for (const ColorCorrespondence& reference : background) {
        EXPECT_LT((field.apply(reference.source) - reference.target).norm(), 1e-3);
      }
      // With the clustering (the default) the three merge: the mean source c + gap/3 moves
      // by the mean vector 2 − gap/3, to c + 2.
      const ColorField clustered(references, settingsWith(kernel));
      EXPECT_EQ(clustered.referenceCount(), background.size() + 1);
      EXPECT_LT((clustered.apply(c + Vector3d(gap / 3, 0, 0)) - (c + Vector3d(2, 0, 0))).norm(),
                1e-6);
    }
  }
}

TEST(ColorField, ManyReferencesWithAWideKernelStayBounded) {
  // 256 references with the widest kernel: Φ is badly conditioned but the field stays
  // close to the references' vectors.
  const auto references = camctl::test::cameraLikeReferences(256, 21, 2.0);
  const ColorField field(references, settingsWith(RbfKernel::inverseQuadric(0.02)));
  for (const Vector3d& lab : camctl::test::randomLabColors(300, 22)) {
    EXPECT_LT(field.vectorAt(lab).norm(), 100.0);
  }
}

TEST(ColorField, NarrowGaussianFarFromAllReferencesUsesTheNearestWeight) {
  // With ε = 2 (the Li et al. choice) φ underflows 20 units away; eq. 8 tends to the
  // nearest reference's weight instead of 0/0.
  const std::vector<ColorCorrespondence> references = {{{30, 0, 0}, {35, 0, 0}},
                                                       {{70, 0, 0}, {70, 4, 0}}};
  const ColorField field(references, settingsWith(RbfKernel::gaussian(2.0)));
  EXPECT_LT((field.vectorAt({30, 60, 0}) - Vector3d(5, 0, 0)).norm(), 1e-9);
  EXPECT_LT((field.vectorAt({75, -60, 0}) - Vector3d(0, 4, 0)).norm(), 1e-9);
  EXPECT_FALSE(field.vectorAt({std::numeric_limits<double>::quiet_NaN(), 0, 0}).allFinite());
}

TEST(ColorField, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto expectError = [](auto&& build, const std::string& fragment) {
    try {
      build();
      ADD_FAILURE() << "no error; expected one mentioning '" << fragment << "'";
    } catch (const camctl::Error& error) {
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
    }
  };
  expectError([] { ColorField(std::vector<ColorCorrespondence>{}); }, "empty");
  expectError(
      [&] {
        ColorField(
            std::vector<ColorCorrespondence>{{{50, 0, 0}, {50, 0, 0}}, {{50, 0, 0}, {nan, 0, 0}}});
      },
      "correspondence 1 has a non-finite target");
  const std::vector<ColorCorrespondence> one = {{{50, 0, 0}, {60, 0, 0}}};
  expectError([&] { ColorField(one, settingsWith(RbfKernel(), -1.0)); }, "radius");
  ColorFieldSettings tolerance;
  tolerance.rankTolerance = 0.0;
  expectError([&] { ColorField(one, tolerance); }, "rank tolerance");
  for (double limit : {0.5, -1.0, nan, std::numeric_limits<double>::infinity()}) {
    ColorFieldSettings ridge;
    ridge.conditionLimit = limit;
    expectError([&] { ColorField(one, ridge); }, "condition limit");
  }
}

TEST(ColorField, RidgeIsOptInAndLeavesWellConditionedSetsExact) {
  // A regular set (references ≥ 3 apart, Table 1 kernels): the same exact solve with or
  // without the condition limit.
  const auto references = camctl::test::cameraLikeReferences(24, 31);
  for (const RbfKernel& kernel : kKernels) {
    SCOPED_TRACE(kernel.describe());
    ColorFieldSettings settings = settingsWith(kernel);
    const ColorField exact(references, settings);
    settings.conditionLimit = 1e4;
    const ColorField capped(references, settings);
    EXPECT_EQ(exact.regularization(), 0.0);
    EXPECT_EQ(capped.regularization(), 0.0);
    for (std::size_t i = 0; i < exact.referenceCount(); ++i) {
      EXPECT_EQ(exact.weights()[i], capped.weights()[i]);
    }
  }
}

TEST(ColorField, RidgeDampsTheWeightsOfAnIllConditionedPhi) {
  // The flat limit of the inverse quadric (ε far below Table 1's): Φ is nearly the
  // all-ones matrix, the exact weights interpolate the targets' jitter with huge,
  // oscillating values; the ridge cuts them by orders of magnitude and keeps the field
  // bounded, at the price of residuals at the references.
  const auto references = camctl::test::cameraLikeReferences(30, 32);
  ColorFieldSettings settings = settingsWith(RbfKernel::inverseQuadric(0.004));
  const ColorField exact(references, settings);
  settings.conditionLimit = 1e4;
  const ColorField capped(references, settings);
  EXPECT_EQ(exact.regularization(), 0.0);
  EXPECT_GT(capped.regularization(), 0.0);
  EXPECT_EQ(capped.rank(), capped.referenceCount());
  double exactLargest = 0.0, cappedLargest = 0.0, largestVector = 0.0;
  for (std::size_t i = 0; i < capped.referenceCount(); ++i) {
    exactLargest = std::max(exactLargest, exact.weights()[i].norm());
    cappedLargest = std::max(cappedLargest, capped.weights()[i].norm());
    largestVector = std::max(largestVector, capped.references()[i].vector().norm());
  }
  std::cout << "[ ridge ] invquadric ε 0.004, 30 references: largest weight exact " << exactLargest
            << ", ridge " << cappedLargest << " (largest vector " << largestVector
            << "); reference residual exact " << exact.maxReferenceError() << ", ridge "
            << capped.maxReferenceError() << " (λ " << capped.regularization() << ")" << std::endl;
  EXPECT_GT(exactLargest, 100.0 * largestVector);
  EXPECT_LT(cappedLargest, 0.01 * exactLargest);
  EXPECT_GT(capped.maxReferenceError(), exact.maxReferenceError());
  for (const Vector3d& lab : camctl::test::randomLabColors(200, 33)) {
    EXPECT_LT(capped.vectorAt(lab).norm(), 2.0 * largestVector);
  }
}

TEST(ColorField, ImageBuffersMatchSingleColorsOnAnyThreadCount) {
  const ColorField field(camctl::test::cameraLikeReferences(16, 30));
  std::mt19937 random(31);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const std::size_t pixels = 3000;
  std::vector<float> rgba(4 * pixels);
  for (float& value : rgba) value = unit(random);

  std::vector<float> one(rgba.size()), all(rgba.size());
  field.applyToSrgb(rgba, one, 4, 0.7, 1);
  field.applyToSrgb(rgba, all, 4, 0.7, 0);
  EXPECT_EQ(one, all);
  for (std::size_t p = 0; p < pixels; p += 97) {
    const Vector3d srgb(rgba[4 * p], rgba[4 * p + 1], rgba[4 * p + 2]);
    const Vector3d expected =
        camctl::labToSrgb(field.apply(camctl::srgbToLab(srgb), 0.7)).cwiseMax(0.0).cwiseMin(1.0);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(one[4 * p + c], expected[c], 1e-6);
    EXPECT_EQ(one[4 * p + 3], rgba[4 * p + 3]);  // alpha copied
  }
  // In place gives the same.
  std::vector<float> inPlace = rgba;
  field.applyToSrgb(inPlace, inPlace, 4, 0.7);
  EXPECT_EQ(inPlace, one);

  // Lab buffers.
  std::vector<float> lab = {50, 10, -10, 70, -20, 30};
  std::vector<float> labOut(lab.size());
  field.applyToLab(lab, labOut, 1.0, 2);
  const Vector3d second = field.apply({70, -20, 30});
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(labOut[3 + c], second[c], 1e-4);

  std::vector<float> shorter(rgba.size() - 4);
  EXPECT_THROW(field.applyToSrgb(rgba, shorter, 4), camctl::Error);
  EXPECT_THROW(field.applyToSrgb(rgba, one, 2), camctl::Error);
  std::vector<float> ragged(10);
  EXPECT_THROW(field.applyToSrgb(ragged, ragged, 3), camctl::Error);
  EXPECT_THROW(field.applyToSrgb(std::span<const float>(rgba).subspan(0, 400),
                                 std::span<float>(rgba).subspan(4, 400), 4),
               camctl::Error);  // overlapping buffers
  EXPECT_THROW(field.applyToLab(lab, shorter, 1.0), camctl::Error);
  EXPECT_THROW(field.applyToSrgb(rgba, one, 4, 2.0), camctl::Error);
}
