#include "camctl/color/ColorSpace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using camctl::labToSrgb;
using camctl::srgbToLab;
using Eigen::Vector3d;

namespace {

void expectLabNear(const Vector3d& actual, const Vector3d& expected, double tolerance) {
  EXPECT_NEAR(actual.x(), expected.x(), tolerance) << "L*";
  EXPECT_NEAR(actual.y(), expected.y(), tolerance) << "a*";
  EXPECT_NEAR(actual.z(), expected.z(), tolerance) << "b*";
}

}  // namespace

TEST(ColorSpace, WhiteAndBlackAreTheLabEndpoints) {
  expectLabNear(srgbToLab({1, 1, 1}), {100, 0, 0}, 1e-9);
  expectLabNear(srgbToLab({0, 0, 0}), {0, 0, 0}, 1e-12);
  // Any neutral sRGB color is neutral in Lab.
  const Vector3d gray = srgbToLab({0.5, 0.5, 0.5});
  EXPECT_NEAR(gray.y(), 0.0, 1e-9);
  EXPECT_NEAR(gray.z(), 0.0, 1e-9);
}

TEST(ColorSpace, D65WhiteAndMatrixMatchTheSrgbStandard) {
  const Vector3d white = camctl::d65White();
  EXPECT_NEAR(white.x(), 0.950456, 1e-6);
  EXPECT_DOUBLE_EQ(white.y(), 1.0);
  EXPECT_NEAR(white.z(), 1.089058, 1e-6);
  // IEC 61966-2-1's four-digit matrix.
  Eigen::Matrix3d iec;
  iec << 0.4124, 0.3576, 0.1805, 0.2126, 0.7152, 0.0722, 0.0193, 0.1192, 0.9505;
  EXPECT_LT((camctl::linearRgbToXyzMatrix() - iec).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((camctl::linearRgbToXyz({1, 1, 1}) - white).norm(), 1e-12);
  EXPECT_LT((camctl::xyzToLinearRgbMatrix() * camctl::linearRgbToXyzMatrix() -
             Eigen::Matrix3d::Identity())
                .norm(),
            1e-12);
}

TEST(ColorSpace, PrimariesAndSecondariesMatchPublishedLab) {
  // CIE Lab (D65) of the sRGB primaries and secondaries as tabulated by B. Lindbloom's
  // color calculator (sRGB, D65 reference white).
  expectLabNear(srgbToLab({1, 0, 0}), {53.2408, 80.0925, 67.2032}, 0.01);
  expectLabNear(srgbToLab({0, 1, 0}), {87.7347, -86.1827, 83.1793}, 0.01);
  expectLabNear(srgbToLab({0, 0, 1}), {32.2970, 79.1875, -107.8602}, 0.01);
  expectLabNear(srgbToLab({1, 1, 0}), {97.1393, -21.5537, 94.4780}, 0.01);
  expectLabNear(srgbToLab({0, 1, 1}), {91.1132, -48.0875, -14.1312}, 0.01);
  expectLabNear(srgbToLab({1, 0, 1}), {60.3242, 98.2343, -60.8249}, 0.01);
}

TEST(ColorSpace, EighteenPercentGrayIsMidLightness) {
  // Y = 0.18 gives L* = 116 · 0.18^(1/3) − 16 = 49.496.
  const Vector3d lab = camctl::linearRgbToLab({0.18, 0.18, 0.18});
  EXPECT_NEAR(lab.x(), 116.0 * std::cbrt(0.18) - 16.0, 1e-9);
  EXPECT_NEAR(lab.x(), 49.496, 1e-3);
}

TEST(ColorSpace, SrgbTransferFunctionMatchesTheStandard) {
  EXPECT_DOUBLE_EQ(camctl::srgbToLinear(0.0), 0.0);
  EXPECT_NEAR(camctl::srgbToLinear(1.0), 1.0, 1e-15);
  EXPECT_NEAR(camctl::srgbToLinear(0.04045), 0.04045 / 12.92, 1e-15);
  EXPECT_NEAR(camctl::srgbToLinear(0.5), 0.2140411, 1e-7);
  EXPECT_NEAR(camctl::linearToSrgb(0.0031308), 0.0031308 * 12.92, 1e-12);
  EXPECT_NEAR(camctl::linearToSrgb(0.18), 0.4613561, 1e-7);
  // Continuous at the breakpoint up to the standard's rounded constants (a 2.4e-9 step),
  // and odd-symmetric beyond the gamut.
  EXPECT_NEAR(camctl::srgbToLinear(0.04045 + 1e-12), camctl::srgbToLinear(0.04045), 1e-8);
  EXPECT_DOUBLE_EQ(camctl::srgbToLinear(-0.5), -camctl::srgbToLinear(0.5));
}

TEST(ColorSpace, RoundTripsAreExact) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-0.1, 1.1);
  for (int i = 0; i < 2000; ++i) {
    const Vector3d srgb(unit(random), unit(random), unit(random));
    EXPECT_LT((labToSrgb(srgbToLab(srgb)) - srgb).norm(), 1e-12) << srgb.transpose();
  }
  std::uniform_real_distribution<double> lightness(0.0, 100.0), chroma(-100.0, 100.0);
  for (int i = 0; i < 2000; ++i) {
    // Includes the dark linear segment (L* < 8).
    const Vector3d lab(i % 10 == 0 ? lightness(random) / 20.0 : lightness(random), chroma(random),
                       chroma(random));
    EXPECT_LT((camctl::xyzToLab(camctl::labToXyz(lab)) - lab).norm(), 1e-10) << lab.transpose();
  }
}
