#include "camctl/color/ColorLut3d.h"

#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <vector>

#include "ColorTestData.h"
#include "camctl/Error.h"
#include "camctl/color/AffineColorMap.h"
#include "camctl/color/ColorField.h"

using camctl::ColorField;
using camctl::ColorLut3d;
using camctl::LutError;
using Eigen::Vector3d;

TEST(ColorLut3d, IdentityLutReproducesItsInput) {
  const ColorLut3d lut(17);
  EXPECT_EQ(lut.size(), 17);
  EXPECT_EQ(lut.nodeCount(), 17u * 17u * 17u);
  std::mt19937 random(80);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const Vector3d rgb(unit(random), unit(random), unit(random));
    EXPECT_LT((lut.lookup(rgb) - rgb).norm(), 1e-6);
  }
  // Inputs outside the domain are clamped onto it.
  EXPECT_LT((lut.lookup({-0.5, 1.5, 0.5}) - Vector3d(0, 1, 0.5)).norm(), 1e-6);
  EXPECT_EQ(lut.node(16, 0, 8), Eigen::Vector3f(1.0f, 0.0f, 0.5f));
}

TEST(ColorLut3d, TableIsRedFastest) {
  const ColorLut3d lut(5);
  // Node 1 is (r = 1, g = 0, b = 0); node 5 is (0, 1, 0); node 25 is (0, 0, 1).
  EXPECT_EQ(lut.node(std::size_t{1}), Eigen::Vector3f(0.25f, 0, 0));
  EXPECT_EQ(lut.node(std::size_t{5}), Eigen::Vector3f(0, 0.25f, 0));
  EXPECT_EQ(lut.node(std::size_t{25}), Eigen::Vector3f(0, 0, 0.25f));
  EXPECT_EQ(lut.nodeIndex(1, 2, 3), 1u + 5u * (2u + 5u * 3u));
}

TEST(ColorLut3d, CustomDomainMapsTheLattice) {
  ColorLut3d lut(3, Vector3d(-1, 0, 0), Vector3d(1, 2, 4));
  EXPECT_EQ(lut.nodeInput(1, 1, 1), Vector3d(0, 1, 2));
  EXPECT_LT((lut.lookup({0.5, 0.5, 3.0}) - Vector3d(0.5, 0.5, 3.0)).norm(), 1e-6);
  lut.setNode(1, 1, 1, {9, 9, 9});
  EXPECT_EQ(lut.node(1, 1, 1), Eigen::Vector3f(9, 9, 9));
  EXPECT_LT((lut.lookup({0, 1, 2}) - Vector3d(9, 9, 9)).norm(), 1e-6);
}

TEST(ColorLut3d, InterpolatesTetrahedrallyLikeFfmpeg) {
  // One cell with arbitrary corner outputs: inside, the result is the barycentric blend of
  // the 4 corners of the tetrahedron (of the 6 around the 000–111 diagonal) that holds the
  // input, chosen by the order of its fractions (ffmpeg lut3d's interp_tetrahedral).
  ColorLut3d lut(2);
  std::mt19937 random(85);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  Eigen::Vector3d c[2][2][2];
  for (int b = 0; b < 2; ++b) {
    for (int g = 0; g < 2; ++g) {
      for (int r = 0; r < 2; ++r) {
        const Eigen::Vector3f value(unit(random), unit(random), unit(random));
        lut.setNode(r, g, b, value);
        c[r][g][b] = value.cast<double>();
      }
    }
  }
  const auto expected = [&](double r, double g, double b) -> Vector3d {
    if (r > g) {
      if (g > b)
        return (1 - r) * c[0][0][0] + (r - g) * c[1][0][0] + (g - b) * c[1][1][0] + b * c[1][1][1];
      if (r > b)
        return (1 - r) * c[0][0][0] + (r - b) * c[1][0][0] + (b - g) * c[1][0][1] + g * c[1][1][1];
      return (1 - b) * c[0][0][0] + (b - r) * c[0][0][1] + (r - g) * c[1][0][1] + g * c[1][1][1];
    }
    if (b > g)
      return (1 - b) * c[0][0][0] + (b - g) * c[0][0][1] + (g - r) * c[0][1][1] + r * c[1][1][1];
    if (b > r)
      return (1 - g) * c[0][0][0] + (g - b) * c[0][1][0] + (b - r) * c[0][1][1] + r * c[1][1][1];
    return (1 - g) * c[0][0][0] + (g - r) * c[0][1][0] + (r - b) * c[1][1][0] + b * c[1][1][1];
  };
  // One input per tetrahedron, then random ones.
  std::vector<Vector3d> inputs = {{0.7, 0.4, 0.1}, {0.7, 0.1, 0.4}, {0.4, 0.1, 0.7},
                                  {0.1, 0.4, 0.7}, {0.1, 0.7, 0.4}, {0.4, 0.7, 0.1}};
  for (int i = 0; i < 200; ++i) inputs.emplace_back(unit(random), unit(random), unit(random));
  for (const Vector3d& x : inputs) {
    EXPECT_LT((lut.lookup(x) - expected(x.x(), x.y(), x.z())).norm(), 1e-6) << x.transpose();
  }
  // The neutral diagonal only blends nodes 000 and 111 (unlike trilinear interpolation).
  EXPECT_LT((lut.lookup({0.3, 0.3, 0.3}) - (0.7 * c[0][0][0] + 0.3 * c[1][1][1])).norm(), 1e-6);
}

TEST(ColorLut3d, BakedNodesHoldTheTransform) {
  const ColorField field(camctl::test::cameraLikeReferences(12, 81));
  const ColorLut3d lut = ColorLut3d::bake(field, 9, 0.8, 1);
  // The nodes hold the unclamped transform.
  const camctl::SrgbTransform direct = camctl::srgbTransform(field, 0.8, false);
  for (int b = 0; b < 9; b += 2) {
    for (int g = 0; g < 9; g += 3) {
      for (int r = 0; r < 9; ++r) {
        EXPECT_EQ(lut.node(r, g, b), direct(lut.nodeInput(r, g, b)).cast<float>());
      }
    }
  }
  // Same table whatever the thread count.
  EXPECT_EQ(ColorLut3d::bake(field, 9, 0.8, 0), lut);
  EXPECT_THROW(ColorLut3d::bake(field, 9, 1.5), camctl::Error);
}

TEST(ColorLut3d, ErrorShrinksWithLatticeSize) {
  const ColorField field(camctl::test::cameraLikeReferences(24, 82));
  const camctl::SrgbTransform direct = camctl::srgbTransform(field);
  LutError previous;
  previous.maxDeltaE2000 = previous.meanDeltaE2000 = 1e9;
  for (int size : {9, 17, 33, 65}) {
    const LutError error = camctl::measureLutError(ColorLut3d::bake(field, size), direct, 8000);
    EXPECT_EQ(error.samples, 8000u);
    EXPECT_LT(error.meanDeltaE2000, previous.meanDeltaE2000) << size;
    EXPECT_LT(error.maxDeltaE2000, previous.maxDeltaE2000) << size;
    EXPECT_LE(error.meanDeltaE2000, error.maxDeltaE2000);
    EXPECT_GT(error.maxDeltaE76, 0.0);
    previous = error;
  }
  EXPECT_LT(previous.maxDeltaE2000, 0.5);  // 65³
  // An affine map in linear RGB is tabulated almost exactly already at 17³.
  const camctl::AffineColorMap gain(Eigen::Matrix3d::Identity() * 0.7, Vector3d::Zero(),
                                    camctl::AffineColorMap::Space::LinearRgb);
  const LutError affine = camctl::measureLutError(ColorLut3d::bake(camctl::srgbTransform(gain), 17),
                                                  camctl::srgbTransform(gain), 4000);
  EXPECT_LT(affine.maxDeltaE2000, 0.5);
}

TEST(ColorLut3d, LeastSquaresFitLowersTheErrorOfBaking) {
  // A transform the interpolant represents exactly (affine in encoded sRGB) is fitted
  // exactly: the least-squares nodes are its values.
  const camctl::SrgbTransform affine = [](const Vector3d& rgb) -> Vector3d {
    return Eigen::Matrix3d{{0.9, 0.1, 0.0}, {0.05, 0.8, 0.1}, {0.0, 0.2, 0.7}} * rgb +
           Vector3d(0.02, -0.01, 0.05);
  };
  const ColorLut3d exact = ColorLut3d::fit(affine, 9);
  for (int b = 0; b < 9; b += 4) {
    for (int g = 0; g < 9; ++g) {
      for (int r = 0; r < 9; r += 2) {
        EXPECT_LT((exact.node(r, g, b).cast<double>() - affine(exact.nodeInput(r, g, b))).norm(),
                  1e-5);
      }
    }
  }
  // A field: fitting beats sampling at the nodes, on the mean and on the largest error.
  const ColorField field(camctl::test::cameraLikeReferences(24, 82));
  const camctl::SrgbTransform direct = camctl::srgbTransform(field);
  const LutError baked = camctl::measureLutError(ColorLut3d::bake(field, 17), direct, 8000);
  const ColorLut3d fitted = ColorLut3d::fit(field, 17);
  const LutError error = camctl::measureLutError(fitted, direct, 8000);
  std::cout << "[ 17³ ] bake max ΔE2000 " << baked.maxDeltaE2000 << " mean " << baked.meanDeltaE2000
            << "; least-squares fit max " << error.maxDeltaE2000 << " mean " << error.meanDeltaE2000
            << std::endl;
  EXPECT_LT(error.meanDeltaE2000, 0.8 * baked.meanDeltaE2000);
  EXPECT_LT(error.maxDeltaE2000, baked.maxDeltaE2000);
  EXPECT_EQ(ColorLut3d::fit(field, 17, 1.0, 1), fitted);  // any thread count
  EXPECT_THROW(ColorLut3d::fit(field, 1), camctl::Error);
}

TEST(ColorLut3d, ImageApplyMatchesLookup) {
  const ColorField field(camctl::test::cameraLikeReferences(10, 83));
  const ColorLut3d lut = ColorLut3d::bake(field, 17);
  std::mt19937 random(84);
  std::uniform_real_distribution<float> unit(-0.05f, 1.05f);
  std::vector<float> rgba(4 * 5000);
  for (float& value : rgba) value = unit(random);
  std::vector<float> one(rgba.size()), all(rgba.size());
  lut.applyToSrgb(rgba, one, 4, 1);
  lut.applyToSrgb(rgba, all, 4, 0);
  EXPECT_EQ(one, all);
  for (std::size_t p = 0; p < 5000; p += 37) {
    const Vector3d expected =
        lut.lookup(Vector3d(rgba[4 * p], rgba[4 * p + 1], rgba[4 * p + 2])).cwiseMax(0).cwiseMin(1);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(one[4 * p + c], expected[c], 1e-5);
    EXPECT_EQ(one[4 * p + 3], rgba[4 * p + 3]);
  }
  std::vector<float> rgb(3 * 10, 0.5f), rgbOut(3 * 10);
  lut.applyToSrgb(rgb, rgbOut, 3);
  EXPECT_THROW(lut.applyToSrgb(rgb, one, 3), camctl::Error);
}

TEST(ColorLut3d, RejectsBadSizesAndDomains) {
  EXPECT_THROW(ColorLut3d(1), camctl::Error);
  EXPECT_THROW(ColorLut3d(257), camctl::Error);
  EXPECT_THROW(ColorLut3d(17, Vector3d(0, 0, 0), Vector3d(1, 0, 1)), camctl::Error);
  EXPECT_THROW(ColorLut3d(17, Vector3d(0, 0, std::nan("")), Vector3d(1, 1, 1)), camctl::Error);
  const ColorLut3d lut(2);
  EXPECT_THROW(camctl::measureLutError(
                   lut, [](const Vector3d& c) { return c; }, 0),
               camctl::Error);
}
