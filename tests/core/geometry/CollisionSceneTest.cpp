#include "camctl/geometry/CollisionScene.h"

#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "camctl/Error.h"
#include "camctl/geometry/ClosestPoint.h"
#include "camctl/geometry/Shapes.h"

using camctl::CollisionScene;
using camctl::TriangleSoup;
using Eigen::Vector3f;

namespace {

// A unit cube at the origin, a floor plane at z = -5 and a sphere at (10, 0, 0).
TriangleSoup analyticScene() {
  TriangleSoup soup;
  camctl::addBox(soup, {-1, -1, -1}, {1, 1, 1});
  camctl::addQuad(soup, {0, 0, -5}, {50, 0, 0}, {0, 50, 0});
  camctl::addSphere(soup, {10, 0, 0}, 2, 64, 32);
  return soup;
}

// Distance from the centre of a UV sphere to its facets lies between r·cos(max half-angle)
// and r: the tolerance of every sphere answer below.
constexpr float kSphereTolerance = 2.0f * (1.0f - 0.99759f);  // r(1 - cos(pi/32)) for r = 2

}  // namespace

TEST(CollisionScene, ClosestHitOnBoxFaceIsExact) {
  CollisionScene scene(analyticScene());
  const auto hit = scene.closestHit({-4, 0.25f, 0.5f}, {4, 0.25f, 0.5f});
  ASSERT_TRUE(hit.hit);
  EXPECT_FLOAT_EQ(hit.fraction, 3.0f / 8.0f);
  EXPECT_NEAR(hit.point.x(), -1.0f, 1e-5);
  EXPECT_NEAR(hit.normal.x(), -1.0f, 1e-5);
  EXPECT_GE(hit.triangle, 0);
  EXPECT_LT(hit.triangle, 12);
}

TEST(CollisionScene, NormalFacesTheRayOriginFromInside) {
  CollisionScene scene(analyticScene());
  const auto hit = scene.closestHit({0, 0, 0}, {0, 0, 3});
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.point.z(), 1.0f, 1e-5);
  EXPECT_NEAR(hit.normal.z(), -1.0f, 1e-5);
}

TEST(CollisionScene, HitsThePlaneAndTheSphere) {
  CollisionScene scene(analyticScene());
  const auto floor = scene.closestHit({20, 20, 10}, {20, 20, -10});
  ASSERT_TRUE(floor.hit);
  EXPECT_NEAR(floor.point.z(), -5.0f, 1e-5);
  EXPECT_NEAR(floor.normal.z(), 1.0f, 1e-5);
  const auto ball = scene.closestHit({10, 0, 10}, {10, 0, 0});
  ASSERT_TRUE(ball.hit);
  EXPECT_NEAR(ball.point.z(), 2.0f, kSphereTolerance);
}

TEST(CollisionScene, MissesAndDegenerateRays) {
  CollisionScene scene(analyticScene());
  EXPECT_FALSE(scene.closestHit({-4, 3, 0}, {4, 3, 0}).hit);  // passes beside the box
  EXPECT_FALSE(scene.closestHit({-4, 0, 0}, {-2, 0, 0}).hit);  // stops short of it
  EXPECT_FALSE(scene.closestHit({-4, 0, 0}, {-4, 0, 0}).hit);  // zero length
  const float nan = std::nanf("");
  EXPECT_FALSE(scene.closestHit({nan, 0, 0}, {4, 0, 0}).hit);
  EXPECT_FALSE(scene.anyHit({-4, 3, 0}, {4, 3, 0}));
  EXPECT_TRUE(scene.anyHit({-4, 0, 0}, {4, 0, 0}));
}

TEST(CollisionScene, EmptySceneAnswersEverything) {
  CollisionScene scene{TriangleSoup{}};
  EXPECT_EQ(scene.world(), nullptr);
  EXPECT_FALSE(scene.closestHit({0, 0, 0}, {1, 0, 0}).hit);
  EXPECT_FALSE(scene.anyHit({0, 0, 0}, {1, 0, 0}));
  EXPECT_TRUE(std::isinf(scene.distance({0, 0, 0})));
  EXPECT_FALSE(scene.sphereOverlaps({0, 0, 0}, 100));
}

TEST(CollisionScene, DistanceToBoxIsExactInAllVoronoiRegions) {
  CollisionScene scene(analyticScene());
  EXPECT_NEAR(scene.distance({3, 0, 0}), 2.0f, 1e-5);                       // face
  EXPECT_NEAR(scene.distance({2, 2, 0}), std::sqrt(2.0f), 1e-5);            // edge
  EXPECT_NEAR(scene.distance({2, 2, 2}), std::sqrt(3.0f), 1e-5);            // corner
  EXPECT_NEAR(scene.distance({0, 0, 0.5f}), 0.5f, 1e-5);                    // inside
  EXPECT_NEAR(scene.distance({30, 30, 0}), 5.0f, 1e-5);                     // floor
  EXPECT_NEAR(scene.distance({10, 0, 5}), 3.0f, kSphereTolerance);          // sphere
  const auto near = scene.nearest({3, 0.5f, -0.25f});
  EXPECT_NEAR((near.point - Vector3f(1, 0.5f, -0.25f)).norm(), 0.0f, 1e-5);
}

TEST(CollisionScene, DistanceRespectsMaxDistance) {
  CollisionScene scene(analyticScene());
  EXPECT_TRUE(std::isinf(scene.distance({3, 0, 0}, 1.5f)));
  EXPECT_NEAR(scene.distance({3, 0, 0}, 2.5f), 2.0f, 1e-5);
  EXPECT_TRUE(std::isinf(scene.distance({0, 0, 1000}, 10.0f)));
  // Far outside the bounds the sphere top (10, 0, 2) is nearer than the box top (0, 0, 1).
  EXPECT_NEAR(scene.distance({0, 0, 1000}), std::hypot(10.0f, 1000.0f) - 2.0f, 1e-2);
}

TEST(CollisionScene, DistanceMatchesBruteForceOnRandomPoints) {
  const TriangleSoup soup = analyticScene();
  CollisionScene scene(soup);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-20, 20);
  for (int k = 0; k < 2000; ++k) {
    const Vector3f p(u(rng), u(rng), u(rng));
    double brute = INFINITY;
    for (std::size_t i = 0; i < soup.triangleCount(); ++i) {
      const auto t = soup.triangle(i);
      const Eigen::Vector3d q = camctl::closestPointOnTriangle(
          p.cast<double>(), t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>());
      brute = std::min(brute, (q - p.cast<double>()).norm());
    }
    ASSERT_NEAR(scene.distance(p), brute, 1e-4) << p.transpose();
  }
}

TEST(CollisionScene, SphereOverlap) {
  CollisionScene scene(analyticScene());
  EXPECT_TRUE(scene.sphereOverlaps({3, 0, 0}, 2.01f));
  EXPECT_FALSE(scene.sphereOverlaps({3, 0, 0}, 1.99f));
  EXPECT_FALSE(scene.sphereOverlaps({0, 0, 0}, 0.1f));  // inside the box: 1 from every face
  EXPECT_TRUE(scene.sphereOverlaps({0, 0, 0}, 1.0f));
  EXPECT_FALSE(scene.sphereOverlaps({0, 0, 0}, 0.9f));
}

TEST(CollisionScene, BatchedRaysMatchSingleRaysForAnyThreadCount) {
  CollisionScene scene(analyticScene());
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-15, 15);
  std::vector<camctl::Ray> rays(5000);
  for (auto& r : rays) r = {Vector3f(u(rng), u(rng), u(rng)), Vector3f(u(rng), u(rng), u(rng))};
  std::vector<camctl::RayHit> single(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) single[i] = scene.closestHit(rays[i].from, rays[i].to);
  for (unsigned threads : {1u, 2u, 5u, 0u}) {
    std::vector<camctl::RayHit> batched(rays.size());
    scene.closestHits(rays, batched, threads);
    std::unique_ptr<bool[]> any(new bool[rays.size()]);
    scene.anyHits(rays, std::span<bool>(any.get(), rays.size()), threads);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      ASSERT_EQ(batched[i].hit, single[i].hit) << i;
      ASSERT_EQ(batched[i].fraction, single[i].fraction) << i;
      ASSERT_EQ(any[i], single[i].hit) << i;
    }
  }
  std::vector<camctl::RayHit> wrong(3);
  EXPECT_THROW(scene.closestHits(rays, wrong), camctl::Error);
}

TEST(CollisionScene, AgreesWithPlainBulletRayTest) {
  CollisionScene scene(analyticScene());
  ASSERT_NE(scene.world(), nullptr);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-15, 15);
  for (int k = 0; k < 2000; ++k) {
    const Vector3f a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    btCollisionWorld::ClosestRayResultCallback callback(btVector3(a.x(), a.y(), a.z()),
                                                        btVector3(b.x(), b.y(), b.z()));
    scene.world()->rayTest(callback.m_rayFromWorld, callback.m_rayToWorld, callback);
    const auto hit = scene.closestHit(a, b);
    ASSERT_EQ(hit.hit, callback.hasHit());
    if (hit.hit) {
      ASSERT_FLOAT_EQ(hit.fraction, callback.m_closestHitFraction);
    }
  }
}
