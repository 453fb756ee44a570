// The roadmap of a real sealed level (OpenArena's oa_dm1) planned on its own geometry
// (BspLevelGeometry) with its spawn and item origins as seeds (thesis ch. 3 §2.1 and the
// seed fill): the free space kept is the playable space, so no kept sphere touches the
// level's bounding box (the void outside); without seeds, spheres out there are kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "OpenArenaTestSupport.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/RoadmapBuilder.h"
#include "camctl/planning/SeedFill.h"
#include "osgCamCtl/levels/BspLevelGeometry.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

namespace {

using namespace openarena_test;

// Spheres reaching within `margin` of a face of `box`.
std::size_t touchingTheBox(const std::vector<camctl::Sphere>& spheres, const camctl::Aabb& box,
                           float margin) {
  return static_cast<std::size_t>(
      std::count_if(spheres.begin(), spheres.end(), [&](const camctl::Sphere& s) {
        const Eigen::Vector3f low = s.center.array() - s.radius - margin;
        const Eigen::Vector3f high = s.center.array() + s.radius + margin;
        return (low.array() <= box.min.array()).any() || (high.array() >= box.max.array()).any();
      }));
}

TEST(BspLevelRoadmap, SeededFreeSpaceOfASealedLevelNeverTouchesItsBox) {
  REQUIRE_OPENARENA_DATA();
  TempFolder cache;
  const fs::path bsp = osgCamCtl::OpenArenaLevel(cache.path(), kPackageData).unpack("oa_dm1").bsp;
  const osgCamCtl::BspLevelGeometry level =
      osgCamCtl::BspLevelGeometry::read(bsp, {.dataDir = kPackageData});
  const camctl::CollisionScene collision(level.collision()), occluders(level.occluders());
  camctl::RoadmapSettings settings;
  settings.cellSize = 0.6f;  // about a thousand spheres: coarse, quick, doorways resolved
  // The region a little larger than the level, as a roadmap of its bounding box would be.
  camctl::Aabb region = collision.bounds();
  region.min.array() -= 1.0f;
  region.max.array() += 1.0f;
  settings.bounds = region;

  const camctl::RoadmapBuilder unseeded(collision, settings, &occluders);
  const std::vector<camctl::Sphere> all = unseeded.placeSpheres();
  ASSERT_GT(all.size(), 100u);
  EXPECT_GT(touchingTheBox(all, region, 0.5f * settings.cellSize), 0u);  // the void is there

  settings.seeds = level.seeds();
  const camctl::RoadmapBuilder seeded(collision, settings, &occluders);
  camctl::RoadmapBuildInfo info;
  const std::vector<camctl::Sphere> kept = seeded.keepSeeded(seeded.placeSpheres(), &info);
  EXPECT_GT(kept.size(), all.size() / 10);
  EXPECT_LT(kept.size(), all.size());
  EXPECT_EQ(touchingTheBox(kept, region, 0.5f * settings.cellSize), 0u);
  EXPECT_EQ(info.droppedSpheres, all.size() - kept.size());
  EXPECT_TRUE(info.unreachedSeeds.empty());
}

// oa_dm3 on a coarse grid (Δx 2.7 m, what a 3000-sphere budget picked while the fill was
// blind): most spawn points lie in no sphere, on the floor, and the nearest sphere of some is
// in the void under it — the fill must start only from spheres a seed sees, or the whole void
// is kept (issue #18).
TEST(BspLevelRoadmap, SpawnPointsOnCoarseFloorsDoNotReachTheVoid) {
  REQUIRE_OPENARENA_DATA();
  const fs::path bsp =
      osgCamCtl::OpenArenaLevel(sharedLevelCache(), kPackageData).unpack("oa_dm3").bsp;
  const osgCamCtl::BspLevelGeometry level =
      osgCamCtl::BspLevelGeometry::read(bsp, {.dataDir = kPackageData});
  const camctl::CollisionScene collision(level.collision()), occluders(level.occluders());
  camctl::RoadmapSettings settings;
  settings.cellSize = 2.725f;
  settings.seeds = level.seeds();
  const camctl::RoadmapBuilder builder(collision, settings, &occluders);
  const std::vector<camctl::Sphere> all = builder.placeSpheres();
  const camctl::Aabb region = collision.bounds();
  const float margin = 1e-3f * settings.cellSize;
  ASSERT_GT(touchingTheBox(all, region, margin), 0u);
  const std::vector<camctl::Sphere> blind =
      camctl::SeedFill::apply(all, settings.seeds, settings.seedReach()).kept;
  EXPECT_GT(touchingTheBox(blind, region, margin), 0u);  // what the fill did before
  camctl::RoadmapBuildInfo info;
  const std::vector<camctl::Sphere> kept = builder.keepSeeded(all, &info);
  EXPECT_EQ(touchingTheBox(kept, region, margin), 0u);
  EXPECT_GT(kept.size(), 50u);  // the level's inside, as much of it as this grid resolves
  // Most of what the blind fill kept was the void (the budget then counted it as free space).
  EXPECT_LT(kept.size(), blind.size() / 4);
  EXPECT_LT(info.unreachedSeeds.size(), settings.seeds.size() / 2);
}

}  // namespace
