#include "camctl/geometry/TriangleSoup.h"

#include <gtest/gtest.h>

#include <limits>

#include "camctl/geometry/Shapes.h"

using camctl::TriangleSoup;
using Eigen::Vector3f;

TEST(TriangleSoup, DropsDegenerateAndNonFiniteTriangles) {
  TriangleSoup soup;
  EXPECT_TRUE(soup.addTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  EXPECT_FALSE(soup.addTriangle({0, 0, 0}, {1, 0, 0}, {2, 0, 0}));  // collinear
  EXPECT_FALSE(soup.addTriangle({0, 0, 0}, {0, 0, 0}, {0, 1, 0}));  // repeated vertex
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(soup.addTriangle({nan, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  EXPECT_EQ(soup.triangleCount(), 1u);
  EXPECT_FLOAT_EQ(soup.area(), 0.5f);
}

TEST(TriangleSoup, BoxHasTwelveTrianglesExactBoundsAndArea) {
  TriangleSoup soup;
  camctl::addBox(soup, {-1, -2, -3}, {1, 2, 3});
  EXPECT_EQ(soup.triangleCount(), 12u);
  EXPECT_EQ(soup.bounds().min, Vector3f(-1, -2, -3));
  EXPECT_EQ(soup.bounds().max, Vector3f(1, 2, 3));
  EXPECT_NEAR(soup.area(), 2 * (2 * 4 + 2 * 6 + 4 * 6), 1e-4);
}

TEST(TriangleSoup, BoxWindingPointsOutward) {
  TriangleSoup soup;
  camctl::addBox(soup, {-1, -1, -1}, {1, 1, 1});
  for (std::size_t i = 0; i < soup.triangleCount(); ++i) {
    const auto t = soup.triangle(i);
    const Vector3f n = (t[1] - t[0]).cross(t[2] - t[0]);
    EXPECT_GT(n.dot((t[0] + t[1] + t[2]) / 3), 0) << "triangle " << i;
  }
}

TEST(TriangleSoup, FingerprintIdentifiesTriangles) {
  TriangleSoup a, b, c;
  camctl::addBox(a, {0, 0, 0}, {1, 1, 1});
  camctl::addBox(b, {0, 0, 0}, {1, 1, 1});
  camctl::addBox(c, {0, 0, 0}, {1, 1, 1.0001f});
  EXPECT_EQ(a.fingerprint(), b.fingerprint());
  EXPECT_NE(a.fingerprint(), c.fingerprint());
  EXPECT_NE(a.fingerprint(), TriangleSoup().fingerprint());
}

TEST(TriangleSoup, AppendKeepsAllTriangles) {
  TriangleSoup a, b;
  camctl::addBox(a, {0, 0, 0}, {1, 1, 1});
  camctl::addSphere(b, {5, 0, 0}, 1, 8, 4);
  const std::size_t nb = b.triangleCount();
  a.append(b);
  EXPECT_EQ(a.triangleCount(), 12u + nb);
  EXPECT_FLOAT_EQ(a.bounds().max.x(), 6.0f);
}
