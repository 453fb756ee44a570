#include "camctl/planning/TriangleBoxOverlap.h"

#include <gtest/gtest.h>

#include <random>

using camctl::triangleBoxOverlap;
using Eigen::Vector3f;

namespace {
const Vector3f kCenter(0, 0, 0);
const Vector3f kHalf(1, 1, 1);
}  // namespace

TEST(TriangleBoxOverlap, InsideCrossingAndFar) {
  EXPECT_TRUE(
      triangleBoxOverlap(kCenter, kHalf, {-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0, 0.5f, 0}));
  // A huge triangle whose plane cuts the box although no vertex is near.
  EXPECT_TRUE(
      triangleBoxOverlap(kCenter, kHalf, {-100, -100, 0.3f}, {100, -100, 0.3f}, {0, 100, 0.3f}));
  EXPECT_FALSE(triangleBoxOverlap(kCenter, kHalf, {5, 5, 5}, {6, 5, 5}, {5, 6, 5}));
}

TEST(TriangleBoxOverlap, TouchingCountsAsOverlap) {
  // In the plane of the face x = 1.
  EXPECT_TRUE(triangleBoxOverlap(kCenter, kHalf, {1, -3, -3}, {1, 3, -3}, {1, 0, 3}));
  // Just beyond it.
  EXPECT_FALSE(
      triangleBoxOverlap(kCenter, kHalf, {1.001f, -3, -3}, {1.001f, 3, -3}, {1.001f, 0, 3}));
  // A vertex touching the corner.
  EXPECT_TRUE(triangleBoxOverlap(kCenter, kHalf, {1, 1, 1}, {3, 1, 1}, {1, 3, 1}));
}

TEST(TriangleBoxOverlap, PassingBeyondAnEdgeOfTheBox) {
  // Bounding boxes overlap, but every point of the triangle has x + y ≥ 2.3 > 2, beyond
  // the box edge x = y = 1 (separated along z × (b - a)).
  const Vector3f a(1.5f, 0.8f, -5), b(0.8f, 1.5f, -5), c(1.65f, 1.65f, 5);
  EXPECT_FALSE(triangleBoxOverlap(kCenter, kHalf, a, b, c));
  EXPECT_FALSE(triangleBoxOverlap(kCenter, kHalf, {2.1f, 0, -5}, {0, 2.1f, -5}, {0, 2.1f, 5}));
  EXPECT_TRUE(triangleBoxOverlap(kCenter, kHalf, {1.9f, 0, -5}, {0, 1.9f, -5}, {0, 1.9f, 5}));
}

// Against a brute-force test: a triangle overlaps the box iff the minimum over the box of
// the distance to the triangle is 0, estimated by dense point sampling of the triangle
// (only cases far from touching are compared).
TEST(TriangleBoxOverlap, AgreesWithSampling) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> coord(-2.5f, 2.5f);
  int compared = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Vector3f a(coord(random), coord(random), coord(random));
    const Vector3f b(coord(random), coord(random), coord(random));
    const Vector3f c(coord(random), coord(random), coord(random));
    // Signed "depth" of the nearest sampled triangle point in the box (Chebyshev).
    float best = 1e9f;
    const int steps = 60;
    for (int i = 0; i <= steps; ++i)
      for (int j = 0; i + j <= steps; ++j) {
        const float u = static_cast<float>(i) / steps, v = static_cast<float>(j) / steps;
        const Vector3f p = a + u * (b - a) + v * (c - a);
        best = std::min(best, p.cwiseAbs().maxCoeff() - 1.0f);
      }
    const float resolution = 5.0f * ((b - a).norm() + (c - a).norm()) / steps;
    if (std::abs(best) < resolution) continue;  // too close to call by sampling
    ++compared;
    EXPECT_EQ(triangleBoxOverlap(kCenter, kHalf, a, b, c), best < 0.0f) << "trial " << trial;
  }
  EXPECT_GT(compared, 1000);
}
