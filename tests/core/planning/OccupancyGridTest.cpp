#include "camctl/planning/OccupancyGrid.h"

#include <gtest/gtest.h>

#include <random>

#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/geometry/Shapes.h"
#include "camctl/planning/VisibilityEstimator.h"

using camctl::OccupancyGrid;
using camctl::TriangleSoup;
using Eigen::Vector3f;
using Eigen::Vector3i;

namespace {

// A 10 x 10 x 4 room (walls on the region's faces) with a pillar and a tilted slab.
TriangleSoup room() {
  TriangleSoup soup;
  camctl::addBox(soup, {0, 0, 0}, {10, 10, 4});
  camctl::addBox(soup, {3.2f, 3.2f, 0}, {4.7f, 6.3f, 4});
  camctl::addQuad(soup, {7, 7, 2}, {1.5f, 0, 1.0f}, {0, 1.5f, 0});
  return soup;
}

}  // namespace

TEST(OccupancyGrid, LayoutCoversTheRegionWithWholeCells) {
  camctl::Aabb region;
  region.extend(Vector3f(0, 0, 0));
  region.extend(Vector3f(10, 10, 4));
  const OccupancyGrid grid = OccupancyGrid::layout(region, 1.0f);
  EXPECT_EQ(grid.resolution(), Vector3i(10, 10, 4));
  EXPECT_TRUE(grid.origin().isApprox(Vector3f(0, 0, 0)));
  const OccupancyGrid odd = OccupancyGrid::layout(region, 3.0f);
  EXPECT_EQ(odd.resolution(), Vector3i(4, 4, 2));  // 12 x 12 x 6 centred on the region
  EXPECT_TRUE(odd.origin().isApprox(Vector3f(-1, -1, -1)));
  EXPECT_THROW(OccupancyGrid::layout(region, 0.0f), camctl::Error);
  EXPECT_THROW(OccupancyGrid::layout(region, 1e-4f), camctl::Error);  // too many cells
}

TEST(OccupancyGrid, MarksExactlyTheCellsTheGeometryTouches) {
  const TriangleSoup soup = room();
  const OccupancyGrid grid = OccupancyGrid::build(soup, soup.bounds(), 1.0f, 2);
  ASSERT_EQ(grid.resolution(), Vector3i(10, 10, 4));
  EXPECT_TRUE(grid.containsAllGeometry());
  for (std::size_t i = 0; i < grid.cellCount(); ++i) {
    const Vector3i c = grid.cell(i);
    const bool wall =
        c.x() == 0 || c.y() == 0 || c.z() == 0 || c.x() == 9 || c.y() == 9 || c.z() == 3;
    // The pillar's faces x = 3.2, 4.7 and y = 3.2, 6.3 touch cells 3..4 and 3..6.
    const bool pillar = c.x() >= 3 && c.x() <= 4 && c.y() >= 3 && c.y() <= 6;
    if (wall || pillar) {
      EXPECT_TRUE(grid.occupied(i)) << c.transpose();
    }
    // The slab spans x ∈ [5.5, 8.5], y ∈ [5.5, 8.5], z ∈ [1, 3]: a cell clear of its
    // bounding box is free unless it is a wall or pillar cell.
    const bool nearSlab =
        c.x() >= 5 && c.x() <= 8 && c.y() >= 5 && c.y() <= 8 && c.z() >= 1 && c.z() <= 2;
    if (!wall && !pillar && !nearSlab) {
      EXPECT_FALSE(grid.occupied(i)) << c.transpose();
    }
  }
  // Same cells on any thread count.
  const OccupancyGrid serial = OccupancyGrid::build(soup, soup.bounds(), 1.0f, 1);
  for (std::size_t i = 0; i < grid.cellCount(); ++i)
    EXPECT_EQ(grid.occupied(i), serial.occupied(i));
}

TEST(OccupancyGrid, ClearanceIsTheChessboardDistanceToOccupiedCells) {
  const TriangleSoup soup = room();
  const OccupancyGrid grid = OccupancyGrid::build(soup, soup.bounds(), 0.5f, 2);
  std::vector<Vector3i> occupied;
  for (std::size_t i = 0; i < grid.cellCount(); ++i)
    if (grid.occupied(i)) occupied.push_back(grid.cell(i));
  for (std::size_t i = 0; i < grid.cellCount(); i += 7) {
    int best = 255;
    for (const Vector3i& o : occupied)
      best = std::min(best, (o - grid.cell(i)).cwiseAbs().maxCoeff());
    EXPECT_EQ(grid.clearance(i), best) << grid.cell(i).transpose();
  }
}

TEST(OccupancyGrid, TraversalReportsOccupiedCellsInOrder) {
  const TriangleSoup soup = room();
  const OccupancyGrid grid = OccupancyGrid::build(soup, soup.bounds(), 1.0f, 1);
  struct Visit {
    std::size_t cell;
    float t0, t1;
  };
  std::vector<Visit> visits;
  auto collect = [&](std::size_t cell, float a, float b) {
    visits.push_back({cell, a, b});
    return false;
  };
  // Through free cells only.
  EXPECT_EQ(grid.traverse({1.5f, 1.5f, 1.5f}, {2.5f, 8.5f, 2.5f}, collect),
            OccupancyGrid::Traversal::Free);
  EXPECT_TRUE(visits.empty());
  // Across the pillar (cells x = 3, 4): from x = 1.5 to x = 5.5 along y = 4.5, z = 1.5.
  EXPECT_EQ(grid.traverse({1.5f, 4.5f, 1.5f}, {5.5f, 4.5f, 1.5f}, collect),
            OccupancyGrid::Traversal::Crossed);
  ASSERT_EQ(visits.size(), 2u);
  EXPECT_EQ(visits[0].cell, grid.index(3, 4, 1));
  EXPECT_EQ(visits[1].cell, grid.index(4, 4, 1));
  EXPECT_NEAR(visits[0].t0, 1.5f / 4.0f, 1e-5);
  EXPECT_NEAR(visits[0].t1, 2.5f / 4.0f, 1e-5);
  EXPECT_NEAR(visits[1].t1, 3.5f / 4.0f, 1e-5);
  // Stopping at the first cell.
  EXPECT_EQ(grid.traverse({1.5f, 4.5f, 1.5f}, {5.5f, 4.5f, 1.5f},
                          [](std::size_t, float, float) { return true; }),
            OccupancyGrid::Traversal::Stopped);
  // Leaving the grid (which holds all geometry) is free outside; a diagonal crossing
  // visits the wall cells it passes.
  visits.clear();
  EXPECT_EQ(grid.traverse({-5, -5, -5}, {-5, 20, -5}, collect), OccupancyGrid::Traversal::Free);
  EXPECT_EQ(grid.traverse({-1, -1, -1}, {11, 11, 5}, collect), OccupancyGrid::Traversal::Crossed);
  for (std::size_t k = 1; k < visits.size(); ++k) EXPECT_GE(visits[k].t0, visits[k - 1].t1);
  // A grid of part of the scene cannot vouch for the space outside it.
  camctl::Aabb part;
  part.extend(Vector3f(1, 1, 1));
  part.extend(Vector3f(6, 6, 3));
  const OccupancyGrid partial = OccupancyGrid::build(soup, part, 1.0f, 1, true);
  EXPECT_FALSE(partial.containsAllGeometry());
  EXPECT_EQ(partial.traverse({0.5f, 2, 2}, {5, 2, 2}, collect),
            OccupancyGrid::Traversal::Unbounded);
  EXPECT_FALSE(partial.anyHit({0.5f, 2, 2}, {5, 2, 2}).has_value());
  EXPECT_EQ(partial.anyHit({1.5f, 2, 2}, {3.5f, 4.5f, 2}), std::optional<bool>(true));
}

// Both grid ray casters must agree with plain Bullet on every segment.
TEST(OccupancyGrid, AcceleratedSegmentsAgreeWithBullet) {
  TriangleSoup soup = room();
  camctl::addSphere(soup, {7, 2.5f, 2}, 1.2f, 24, 12);
  const camctl::CollisionScene scene(soup);
  for (const bool lists : {false, true})
    for (const float dx : {1.0f, 0.37f}) {
      const OccupancyGrid grid = OccupancyGrid::build(soup, soup.bounds(), dx, 2, lists);
      EXPECT_EQ(grid.hasTriangleLists(), lists);
      const camctl::VisibilityEstimator fast(scene, &grid);
      std::mt19937 random(3);
      std::uniform_real_distribution<float> coord(-1.0f, 11.0f);
      int blocked = 0, withoutBullet = 0;
      for (int i = 0; i < 20000; ++i) {
        const Vector3f a(coord(random), coord(random), 0.45f * coord(random));
        const Vector3f b(coord(random), coord(random), 0.45f * coord(random));
        std::uint32_t queries = 0;
        const bool hit = fast.blocked(a, b, &queries);
        ASSERT_EQ(hit, scene.anyHit(a, b))
            << a.transpose() << " -> " << b.transpose() << " lists " << lists << " dx " << dx;
        blocked += hit;
        withoutBullet += queries == 0;
      }
      EXPECT_GT(blocked, 1000);
      if (lists) {
        EXPECT_EQ(withoutBullet, 20000);
      } else {
        EXPECT_GT(withoutBullet, 20);
      }
    }
}
