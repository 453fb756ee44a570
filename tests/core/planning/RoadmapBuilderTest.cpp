#include "camctl/planning/RoadmapBuilder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <thread>

#include "PlanningScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/geometry/Shapes.h"
#include "camctl/planning/RoadmapEstimate.h"

using camctl::CollisionScene;
using camctl::OccupancyGrid;
using camctl::RoadmapBuilder;
using camctl::RoadmapSettings;
using camctl::Sphere;
using Eigen::Vector3f;

namespace {

RoadmapSettings roomSettings() {
  RoadmapSettings s = camctl::test::coarseSettings();
  s.maxRadius = 1.5f;
  return s;
}

bool covered(const std::vector<Sphere>& spheres, const Vector3f& p) {
  for (const Sphere& s : spheres)
    if (s.contains(p)) return true;
  return false;
}

}  // namespace

TEST(RoadmapBuilder, EveryFreeCellIsCoveredAndNoSphereTouchesGeometry) {
  const CollisionScene scene(camctl::test::furnishedRoom());
  const RoadmapSettings settings = roomSettings();
  const RoadmapBuilder builder(scene, settings);
  camctl::RoadmapBuildInfo info;
  const std::vector<Sphere> spheres = builder.placeSpheres(&info);
  ASSERT_GT(spheres.size(), 20u);
  EXPECT_EQ(info.gridResolution, Eigen::Vector3i(24, 16, 8));

  for (const Sphere& s : spheres) {
    EXPECT_GE(s.radius, settings.minRadius);
    EXPECT_LE(s.radius, settings.maxRadius);
    EXPECT_FALSE(scene.sphereOverlaps(s.center, s.radius)) << s.center.transpose();
    // ... and nearly touches it when below r_max (maximal radius).
    if (s.radius < settings.maxRadius) {
      EXPECT_TRUE(scene.sphereOverlaps(s.center, s.radius + 1e-3f)) << s.center.transpose();
    }
  }
  const OccupancyGrid grid = builder.occupancy();
  std::size_t free = 0;
  for (std::size_t i = 0; i < grid.cellCount(); ++i) {
    if (grid.occupied(i)) continue;
    const Vector3f c = grid.cellCenter(grid.cell(i));
    // Inside the box obstacle or the ball: free cells too (a closed solid is not known to
    // be solid), covered like any other.
    ++free;
    if (scene.distance(c) < settings.minRadius + 1e-3f) continue;  // discarded candidate
    EXPECT_TRUE(covered(spheres, c)) << "cell centre " << c.transpose();
  }
  EXPECT_GT(free, 1000u);
}

TEST(RoadmapBuilder, SmallMinimumRadiusKeepsEveryFreeCell) {
  // Free cell centres have clearance ≥ Δx/2, so with r_min ≤ Δx/2 no candidate is lost.
  const CollisionScene scene(camctl::test::furnishedRoom());
  RoadmapSettings settings = roomSettings();
  settings.minRadius = 0.0f;
  const RoadmapBuilder builder(scene, settings);
  const std::vector<Sphere> spheres = builder.placeSpheres();
  const OccupancyGrid grid = builder.occupancy();
  for (std::size_t i = 0; i < grid.cellCount(); ++i)
    if (!grid.occupied(i)) {
      const Vector3f c = grid.cellCenter(grid.cell(i));
      EXPECT_GE(scene.distance(c), 0.5f * settings.cellSize - 1e-4f);
      EXPECT_TRUE(covered(spheres, c)) << c.transpose();
    }
}

// Open space far from geometry gets r_max without a distance query where the grid's
// clearance proves it; a wall just outside user bounds (not in the grid) must still limit
// the spheres next to the bounds.
TEST(RoadmapBuilder, RadiiInOpenSpaceAndNextToGeometryOutsideTheBounds) {
  camctl::TriangleSoup soup;
  camctl::addQuad(soup, {10, 10, 0}, {10, 0, 0}, {0, 10, 0});  // floor, 20 x 20
  camctl::addBox(soup, {20.3f, 0, 0}, {21, 20, 12});           // wall outside the bounds
  camctl::addBox(soup, {9, 9, 0}, {11, 11, 3});                // a block in the middle
  const CollisionScene scene(soup);
  RoadmapSettings settings;
  settings.cellSize = 0.5f;
  settings.maxRadius = 1.2f;
  settings.bounds = camctl::Aabb{{0, 0, 0}, {20, 20, 10}};
  const RoadmapBuilder builder(scene, settings);
  ASSERT_FALSE(builder.occupancy().containsAllGeometry());
  const std::vector<Sphere> spheres = builder.placeSpheres();
  ASSERT_GT(spheres.size(), 100u);
  std::size_t maximal = 0, nearWall = 0;
  for (const Sphere& s : spheres) {
    EXPECT_FALSE(scene.sphereOverlaps(s.center, s.radius)) << s.center.transpose();
    // Every radius is the clearance less the margin, clamped to r_max.
    const float expected = std::min(
        scene.distance(s.center) - builder.radiusMargin(settings.cellSize), settings.maxRadius);
    EXPECT_NEAR(s.radius, expected, 1e-5f) << s.center.transpose();
    maximal += s.radius == settings.maxRadius;
    nearWall += s.center.x() > 19.0f && s.center.z() > 2.0f;
  }
  EXPECT_GT(maximal, 20u);
  EXPECT_GT(nearWall, 0u);
}

TEST(RoadmapBuilder, DeterministicForASeedOnAnyThreadCount) {
  const CollisionScene scene(camctl::test::furnishedRoom());
  RoadmapSettings settings = roomSettings();
  settings.cellSize = 0.8f;
  settings.threads = 1;
  const camctl::Roadmap reference = RoadmapBuilder(scene, settings).build();
  for (unsigned threads : {2u, 5u}) {
    settings.threads = threads;
    const camctl::Roadmap other = RoadmapBuilder(scene, settings).build();
    ASSERT_EQ(other.sphereCount(), reference.sphereCount());
    EXPECT_TRUE(
        std::equal(other.spheres().begin(), other.spheres().end(), reference.spheres().begin()));
    EXPECT_EQ(other.visibility(), reference.visibility()) << threads << " threads";
  }
  // Another seed picks another seed sphere.
  settings.seed = 99;
  const auto reseeded = RoadmapBuilder(scene, settings).placeSpheres();
  EXPECT_FALSE(reseeded.size() == reference.sphereCount() &&
               std::equal(reseeded.begin(), reseeded.end(), reference.spheres().begin()));
}

TEST(RoadmapEstimate, BoundsWhatTheBuildTakesBeforeItAllocates) {
  const CollisionScene scene(camctl::test::furnishedRoom());
  RoadmapSettings settings = roomSettings();
  for (const float dx : {1.0f, 0.5f}) {
    settings.cellSize = dx;
    const RoadmapBuilder builder(scene, settings);
    const auto estimate = camctl::RoadmapEstimate::of(builder.region(), settings);
    // The grid cells exactly; spheres and memory from above.
    EXPECT_EQ(estimate.cells, static_cast<double>(builder.occupancy().cellCount())) << dx;
    const camctl::Roadmap roadmap = builder.build();
    EXPECT_GE(estimate.spheres, static_cast<double>(roadmap.sphereCount())) << dx;
    EXPECT_GE(estimate.bytes, static_cast<double>(roadmap.memoryBytes())) << dx;
    EXPECT_LE(estimate.visibilityPairs, 0.5 * estimate.spheres * estimate.spheres);
  }
  // Halving Δx: 8 times the cells, about 64 times the pairs.
  settings.cellSize = 0.1f;
  const auto fine = camctl::RoadmapEstimate::of(scene.bounds(), settings);
  settings.cellSize = 0.05f;
  const auto finer = camctl::RoadmapEstimate::of(scene.bounds(), settings);
  EXPECT_NEAR(finer.cells / fine.cells, 8.0, 0.8);
  EXPECT_NEAR(finer.visibilityPairs / fine.visibilityPairs, 64.0, 10.0);
  // A short visibility distance keeps only the pairs within it.
  settings.visibilityDistance = 0.1f;
  EXPECT_LT(camctl::RoadmapEstimate::of(scene.bounds(), settings).visibilityPairs,
            0.05 * finer.visibilityPairs);
}

TEST(RoadmapBuilder, FineRegionsGetSmallerSpheresFirst) {
  const CollisionScene scene(camctl::test::furnishedRoom());
  RoadmapSettings settings = roomSettings();
  settings.cellSize = 1.0f;
  settings.maxRadius = 0.0f;  // 4·Δx of each grid
  camctl::FineRegion fine;
  fine.box.extend(Vector3f(6.5f, 1.5f, 0.5f));
  fine.box.extend(Vector3f(11.5f, 6.5f, 3.5f));
  fine.cellSize = 0.25f;
  settings.fineRegions.push_back(fine);
  const RoadmapBuilder builder(scene, settings);
  const std::vector<Sphere> spheres = builder.placeSpheres();
  // The first spheres come from the fine grid: centres inside the box, radii ≤ 4·0.25.
  ASSERT_GT(spheres.size(), 10u);
  EXPECT_TRUE(fine.box.contains(spheres.front().center));
  EXPECT_LE(spheres.front().radius, 1.0f);
  // Fine cells are covered as well as coarse ones.
  const OccupancyGrid fineGrid = OccupancyGrid::build(scene.triangles(), fine.box, 0.25f);
  for (std::size_t i = 0; i < fineGrid.cellCount(); ++i)
    if (!fineGrid.occupied(i)) {
      const Vector3f c = fineGrid.cellCenter(fineGrid.cell(i));
      if (scene.distance(c) >= settings.minRadius + 1e-3f) {
        EXPECT_TRUE(covered(spheres, c)) << c.transpose();
      }
    }
  for (const Sphere& s : spheres) EXPECT_FALSE(scene.sphereOverlaps(s.center, s.radius));
}

TEST(RoadmapBuilder, RejectsBadSettingsAndEmptyGeometry) {
  const CollisionScene scene(camctl::test::furnishedRoom());
  auto rejects = [&](auto change) {
    RoadmapSettings s = roomSettings();
    change(s);
    EXPECT_THROW(RoadmapBuilder(scene, s), camctl::Error);
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  rejects([](RoadmapSettings& s) { s.cellSize = 0.0f; });
  rejects([](RoadmapSettings& s) { s.cellSize = -1.0f; });
  rejects([&](RoadmapSettings& s) { s.cellSize = nan; });
  rejects([&](RoadmapSettings& s) { s.minRadius = nan; });
  rejects([&](RoadmapSettings& s) { s.maxRadius = std::numeric_limits<float>::infinity(); });
  rejects([](RoadmapSettings& s) { s.minRadius = 2.0f, s.maxRadius = 1.0f; });
  rejects([](RoadmapSettings& s) { s.visibilityRays = 0; });
  rejects([](RoadmapSettings& s) { s.earlyOutRays = 64; });
  rejects([&](RoadmapSettings& s) { s.visibilityDistance = nan; });
  rejects([](RoadmapSettings& s) { s.cellSize = 1e-4f; });  // far too many cells
  rejects([](RoadmapSettings& s) { s.bounds = camctl::Aabb{}; });
  rejects([](RoadmapSettings& s) { s.fineRegions.push_back({}); });  // empty box
  try {
    RoadmapSettings s = roomSettings();
    s.minRadius = 2.0f;
    RoadmapBuilder builder(scene, s);
    FAIL();
  } catch (const camctl::Error& e) {
    EXPECT_NE(std::string(e.what()).find("r_min"), std::string::npos) << e.what();
  }
  const CollisionScene empty{camctl::TriangleSoup{}};
  EXPECT_THROW(RoadmapBuilder(empty, roomSettings()), camctl::Error);
}

TEST(RoadmapBuilder, ReportsProgressOnTheCallingThread) {
  const CollisionScene scene(camctl::test::furnishedRoom());
  RoadmapSettings settings = roomSettings();
  settings.cellSize = 0.8f;
  settings.threads = 2;
  RoadmapBuilder builder(scene, settings);
  std::vector<std::pair<std::string, float>> reports;
  const std::thread::id caller = std::this_thread::get_id();
  bool onCaller = true;
  builder.setProgress([&](std::string_view stage, float fraction) {
    reports.emplace_back(std::string(stage), fraction);
    onCaller = onCaller && std::this_thread::get_id() == caller;
  });
  builder.build();
  EXPECT_TRUE(onCaller);
  ASSERT_GE(reports.size(), 2u);
  EXPECT_EQ(reports.back(), std::make_pair(std::string("visibility"), 1.0f));
  for (std::size_t k = 1; k < reports.size(); ++k) {
    EXPECT_GE(reports[k].second, 0.0f);
    EXPECT_LE(reports[k].second, 1.0f);
    if (reports[k].first == reports[k - 1].first) {
      EXPECT_GE(reports[k].second, reports[k - 1].second);
    }
  }
}

// A game level's collision and visibility geometry differ (issue #18): here the hall's
// dividing wall is glass, in the collision scene but not among the occluders. The spheres
// still avoid it (steps 1–3); the visibility (step 4) sees through it.
TEST(RoadmapBuilder, SeparateOccludersDecideOnlyTheVisibility) {
  const CollisionScene hall(camctl::test::dividedHall());
  camctl::TriangleSoup shell;
  camctl::addBox(shell, {0, 0, 0}, {24, 12, 4});
  const CollisionScene glass(std::move(shell));
  RoadmapSettings settings = camctl::test::coarseSettings();
  settings.cellSize = 0.8f;
  settings.visibilityRays = 16;
  const camctl::Roadmap solid = RoadmapBuilder(hall, settings).build();
  const RoadmapBuilder seeThrough(hall, settings, &glass);
  EXPECT_EQ(&seeThrough.occluders(), &glass);
  const camctl::Roadmap clear = seeThrough.build();
  ASSERT_EQ(clear.sphereCount(), solid.sphereCount());
  EXPECT_TRUE(std::equal(clear.spheres().begin(), clear.spheres().end(), solid.spheres().begin()));
  EXPECT_EQ(solid.info().occluderFingerprint, 0u);
  EXPECT_EQ(clear.info().occluderFingerprint, glass.triangles().fingerprint());
  // North of the wall to the middle of the south side: hidden through the wall, seen
  // through the glass.
  const auto north = solid.sphereAt({12, 10, 2});
  const auto south = solid.sphereAt({12, 4, 2});
  ASSERT_TRUE(north && south);
  EXPECT_LT(solid.visibility().probability(*north, *south), 0.2f);
  EXPECT_GT(clear.visibility().probability(*north, *south), 0.8f);
  // No occluders at all (everything see-through): every pair is visible.
  const CollisionScene none{camctl::TriangleSoup{}};
  const camctl::Roadmap open = RoadmapBuilder(hall, settings, &none).build();
  EXPECT_EQ(open.visibility().nonZeroPairs(), open.info().visibilityPairs);
  EXPECT_GT(open.info().visibilityPairs, 0u);
  // The other way round: an invisible clip brush (collision only) in the open hall.
  camctl::TriangleSoup clipped;
  camctl::addBox(clipped, {0, 0, 0}, {24, 12, 4});
  camctl::addBox(clipped, {10, 2, 0}, {14, 6, 4});
  const CollisionScene clip(std::move(clipped));
  settings.seeds = {Vector3f(2, 2, 2)};  // the brush's closed inside is dropped
  const camctl::Roadmap brush = RoadmapBuilder(clip, settings, &glass).build();
  for (const Sphere& s : brush.spheres())
    EXPECT_FALSE(s.contains({12, 4, 2})) << s.center.transpose();
  const auto west = brush.sphereAt({8, 4, 2}), east = brush.sphereAt({16, 4, 2});
  ASSERT_TRUE(west && east);
  EXPECT_GT(brush.visibility().probability(*west, *east), 0.8f);
}
