#include "camctl/planning/VisibilityTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "PlanningScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/geometry/Shapes.h"
#include "camctl/planning/VisibilityEstimator.h"

using camctl::CollisionScene;
using camctl::OccupancyGrid;
using camctl::Sphere;
using camctl::TriangleSoup;
using camctl::VisibilityOptions;
using camctl::VisibilityTable;
using Eigen::Vector3f;

namespace {

// Two unit spheres at x = 0 and x = 10 and a far-away speck (the scene must have a
// triangle for the grid), plus `extra` geometry.
struct TwoSpheres {
  std::vector<Sphere> spheres = {Sphere{{0, 0, 0}, 1.0f}, Sphere{{10, 0, 0}, 1.0f}};
  TriangleSoup soup;
  TwoSpheres() { camctl::addQuad(soup, {5, 0, -40}, {0.1f, 0, 0}, {0, 0.1f, 0}); }

  VisibilityTable table(std::uint32_t rays, bool withGrid = true, unsigned threads = 0) const {
    const CollisionScene scene(soup);
    camctl::Aabb region = soup.bounds();
    region.extend(Vector3f(-2, -6, -6));
    region.extend(Vector3f(12, 6, 6));
    const OccupancyGrid grid = OccupancyGrid::build(soup, region, 0.5f);
    VisibilityOptions options;
    options.rays = rays;
    options.earlyOutRays = 0;
    options.maxDistance = 100.0f;
    options.threads = threads;
    return VisibilityTable::compute(spheres, scene, withGrid ? &grid : nullptr, options);
  }
};

}  // namespace

TEST(VisibilityTable, OpenSpaceIsFullyVisible) {
  const TwoSpheres case_;
  const VisibilityTable table = case_.table(64);
  EXPECT_EQ(table.probability(0, 1), 1.0f);
  EXPECT_EQ(table.probability(1, 0), 1.0f);
  EXPECT_EQ(table.probability(0, 0), 1.0f);
  EXPECT_EQ(table.probability(0, 7), 0.0f);  // out of range
}

TEST(VisibilityTable, WallBetweenHidesCompletely) {
  TwoSpheres case_;
  camctl::addQuad(case_.soup, {5, 0, 0}, {0, 0, 5}, {0, 5, 0});
  for (bool grid : {true, false}) {
    const VisibilityTable table = case_.table(64, grid);
    EXPECT_EQ(table.probability(0, 1), 0.0f);
    EXPECT_EQ(table.probability(1, 0), 0.0f);
  }
}

TEST(VisibilityTable, HalfBlockingWallGivesOneHalf) {
  // The wall covers y < 0 at x = 5; by the mirror symmetry y → -y every segment has a
  // mirror image on the other side, so p = 1/2 exactly. Tolerance: 3 standard deviations
  // of an N-ray estimate (the stratified samples do better than that).
  TwoSpheres case_;
  camctl::addQuad(case_.soup, {5, -5, 0}, {0, 5, 0}, {0, 0, 5});
  for (std::uint32_t rays : {32u, 256u}) {
    const float p = case_.table(rays).probability(0, 1);
    EXPECT_NEAR(p, 0.5f, 3.0f * std::sqrt(0.25f / static_cast<float>(rays))) << rays << " rays";
  }
  const camctl::CollisionScene scene(case_.soup);
  const camctl::VisibilityEstimator estimator(scene, nullptr);
  const auto sample = estimator.estimate(case_.spheres[0], case_.spheres[1], 4096, 0, 42);
  EXPECT_NEAR(sample.probability(), 0.5f, 0.02f);
}

TEST(VisibilityTable, BeyondTheVisibilityDistanceReadsZero) {
  const CollisionScene scene(camctl::test::furnishedRoom());
  const std::vector<Sphere> spheres = {Sphere{{1, 1, 1}, 0.5f}, Sphere{{2, 1, 1}, 0.5f},
                                       Sphere{{11, 7, 3}, 0.5f}};
  VisibilityOptions options;
  options.maxDistance = 5.0f;
  camctl::VisibilityStatistics stats;
  const VisibilityTable table = VisibilityTable::compute(spheres, scene, nullptr, options, &stats);
  EXPECT_EQ(stats.pairs, 1u);
  EXPECT_EQ(table.probability(0, 1), 1.0f);
  EXPECT_EQ(table.probability(0, 2), 0.0f);
  EXPECT_EQ(table.probability(1, 2), 0.0f);
  EXPECT_EQ(table.layout(), VisibilityTable::Layout::Dense);  // 3 bytes beat 16 + 5
  const std::vector<float> row = table.row(1);
  EXPECT_EQ(row, (std::vector<float>{1.0f, 1.0f, 0.0f}));
}

// Many spheres in the furnished room: symmetric, same on any thread count, the grid
// shortcut changes nothing, and both layouts read the same.
TEST(VisibilityTable, DeterministicSymmetricAndGridIndependent) {
  const TriangleSoup soup = camctl::test::furnishedRoom();
  const CollisionScene scene(soup);
  const OccupancyGrid grid = OccupancyGrid::build(soup, soup.bounds(), 0.5f);
  std::mt19937 random(11);
  std::vector<Sphere> spheres;
  while (spheres.size() < 120) {
    const Vector3f c(std::uniform_real_distribution<float>(0.5f, 11.5f)(random),
                     std::uniform_real_distribution<float>(0.5f, 7.5f)(random),
                     std::uniform_real_distribution<float>(0.5f, 3.5f)(random));
    const float r = std::min(0.8f, scene.distance(c) * 0.999f);
    if (r > 0.15f) spheres.push_back({c, r});
  }
  VisibilityOptions options;
  options.rays = 32;
  options.earlyOutRays = 8;
  options.maxDistance = 6.0f;
  options.seed = 3;
  options.threads = 1;
  camctl::VisibilityStatistics stats;
  const VisibilityTable serial = VisibilityTable::compute(spheres, scene, &grid, options, &stats);
  EXPECT_GT(stats.raysWithoutBullet, 0u);
  EXPECT_LT(stats.raysWithoutBullet, stats.rays);
  for (unsigned threads : {2u, 5u}) {
    options.threads = threads;
    EXPECT_EQ(VisibilityTable::compute(spheres, scene, &grid, options), serial) << threads;
  }
  // Without the grid every ray is a Bullet ray test; with it, rays through occupied cells
  // are decided by our segment–triangle test. The two agree except on rays that graze a
  // triangle's edge, which the compiler's rounding decides (gcc -O3 and clang -O1 differ):
  // at most a ray or two of a pair's N, on a few pairs.
  const VisibilityTable bullet = VisibilityTable::compute(spheres, scene, nullptr, options);
  std::size_t differing = 0;
  for (std::uint32_t i = 0; i < spheres.size(); ++i)
    for (std::uint32_t j = 0; j < spheres.size(); ++j) {
      const float d = std::abs(bullet.probability(i, j) - serial.probability(i, j));
      differing += d > 0.0f;
      EXPECT_LE(d, 2.0f / static_cast<float>(options.rays) + 1.0f / 255.0f) << i << ", " << j;
    }
  EXPECT_LE(differing, spheres.size() * spheres.size() / 200) << differing << " pairs differ";

  std::size_t partial = 0;
  for (std::uint32_t i = 0; i < spheres.size(); ++i)
    for (std::uint32_t j = 0; j < spheres.size(); ++j) {
      EXPECT_EQ(serial.quantized(i, j), serial.quantized(j, i));
      const float p = serial.probability(i, j);
      partial += p > 0.0f && p < 1.0f;
      if ((spheres[i].center - spheres[j].center).norm() > options.maxDistance) {
        EXPECT_EQ(p, 0.0f);
      }
    }
  EXPECT_GT(partial, 0u);
  EXPECT_GT(serial.nonZeroPairs(), 0u);

  // The same values in the other layout.
  VisibilityTable::Data sparse;
  sparse.spheres = serial.sphereCount();
  sparse.maxDistance = serial.maxDistance();
  sparse.layout = VisibilityTable::Layout::Sparse;
  sparse.rowStart.push_back(0);
  for (std::uint32_t i = 0; i < spheres.size(); ++i) {
    for (std::uint32_t j = i + 1; j < spheres.size(); ++j)
      if (const std::uint8_t q = serial.quantized(i, j)) {
        sparse.columns.push_back(j);
        sparse.values.push_back(q);
      }
    sparse.rowStart.push_back(static_cast<std::uint32_t>(sparse.columns.size()));
  }
  const VisibilityTable other = VisibilityTable::fromData(sparse);
  for (std::uint32_t i = 0; i < spheres.size(); ++i) {
    EXPECT_EQ(other.row(i), serial.row(i));
    for (std::uint32_t j = 0; j < spheres.size(); ++j)
      EXPECT_EQ(other.quantized(i, j), serial.quantized(i, j));
  }
  sparse.columns.front() = 0;  // column not above the diagonal
  EXPECT_THROW(VisibilityTable::fromData(sparse), camctl::Error);
}

TEST(VisibilityEstimator, SegmentsJoinTheFacingHemispheres) {
  const Sphere a{{1, 2, 3}, 0.5f}, b{{4, -2, 3}, 1.5f};
  const Vector3f axis = (b.center - a.center).normalized();
  const auto segments = camctl::VisibilityEstimator::segments(a, b, 256, 17);
  ASSERT_EQ(segments.size(), 256u);
  Vector3f meanFrom = Vector3f::Zero();
  for (const camctl::Ray& ray : segments) {
    EXPECT_NEAR((ray.from - a.center).norm(), a.radius, 1e-5);
    EXPECT_NEAR((ray.to - b.center).norm(), b.radius, 1e-5);
    EXPECT_GE((ray.from - a.center).dot(axis), -1e-5f);
    EXPECT_LE((ray.to - b.center).dot(axis), 1e-5f);
    meanFrom += (ray.from - a.center) / a.radius;
  }
  // Area-uniform on the hemisphere: the mean point lies at half the radius on the axis.
  meanFrom /= 256.0f;
  EXPECT_NEAR(meanFrom.dot(axis), 0.5f, 0.03f);
  EXPECT_LT((meanFrom - meanFrom.dot(axis) * axis).norm(), 0.03f);
  // Another pair seed, other samples; the same seed, the same samples.
  EXPECT_NE(camctl::VisibilityEstimator::segments(a, b, 1, 18)[0].from, segments[0].from);
  EXPECT_EQ(camctl::VisibilityEstimator::segments(a, b, 1, 17)[0].from, segments[0].from);
  EXPECT_EQ(camctl::VisibilityEstimator::pairSeed(5, 3, 9),
            camctl::VisibilityEstimator::pairSeed(5, 9, 3));
}
