// The flood fill from seed points (issue #18) on real Bullet scenes: a sealed room inside a
// larger region keeps only its inside, two rooms joined by a doorway stay together, seeds
// that reach nothing are reported or, when none reaches anything, an error.
#include "camctl/planning/SeedFill.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "PlanningScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/geometry/Shapes.h"
#include "camctl/planning/RoadmapBuilder.h"

using camctl::Aabb;
using camctl::CollisionScene;
using camctl::RoadmapBuilder;
using camctl::RoadmapSettings;
using camctl::Sphere;
using Eigen::Vector3f;

namespace {

const Aabb kRoom{Vector3f(0, 0, 0), Vector3f(6, 6, 3)};
const Aabb kRegion{Vector3f(-3, -3, -3), Vector3f(17, 9, 6)};

// Δx 0.5 over a region that leaves 3 units of void round the rooms.
RoadmapSettings regionSettings() {
  RoadmapSettings s = camctl::test::coarseSettings();
  s.maxRadius = 1.0f;
  s.visibilityRays = 4;
  s.earlyOutRays = 4;
  s.bounds = kRegion;
  return s;
}

bool inside(const Sphere& s, const Aabb& box) {
  return (s.center.array() - s.radius >= box.min.array()).all() &&
         (s.center.array() + s.radius <= box.max.array()).all();
}

bool touchesBoundary(const Sphere& s, const Aabb& box, float cell) {
  return (s.center.array() - s.radius <= box.min.array() + cell).any() ||
         (s.center.array() + s.radius >= box.max.array() - cell).any();
}

// twoSealedRooms() with a doorway (y ∈ [2, 4], z ∈ [0, 2.4]) through the facing walls,
// here one shared wall at x = 6 between a 6- and an 8-long room.
camctl::TriangleSoup twoRoomsWithDoorway() {
  camctl::TriangleSoup soup;
  camctl::addBox(soup, {0, 0, 0}, {14, 6, 3});
  camctl::addQuad(soup, {6, 1, 1.5f}, {0, 1, 0}, {0, 0, 1.5f});  // y ∈ [0, 2]
  camctl::addQuad(soup, {6, 5, 1.5f}, {0, 1, 0}, {0, 0, 1.5f});  // y ∈ [4, 6]
  camctl::addQuad(soup, {6, 3, 2.7f}, {0, 1, 0}, {0, 0, 0.3f});  // lintel
  return soup;
}

}  // namespace

TEST(SeedFill, ASeedInASealedRoomKeepsOnlyItsInside) {
  const CollisionScene scene(camctl::test::twoSealedRooms());
  RoadmapSettings settings = regionSettings();
  const camctl::Roadmap all = RoadmapBuilder(scene, settings).build();
  // Without seeds the void round the rooms and the other room are kept (today's roadmap).
  std::size_t outside = 0;
  for (const Sphere& s : all.spheres()) outside += !inside(s, kRoom);
  EXPECT_GT(outside, all.sphereCount() / 2);
  EXPECT_EQ(all.info().droppedSpheres, 0u);

  settings.seeds = {Vector3f(3, 3, 1.5f)};
  const camctl::Roadmap room = RoadmapBuilder(scene, settings).build();
  ASSERT_GT(room.sphereCount(), 10u);
  for (const Sphere& s : room.spheres()) {
    EXPECT_TRUE(inside(s, kRoom)) << s.center.transpose() << " r " << s.radius;
    EXPECT_FALSE(touchesBoundary(s, kRegion, settings.cellSize)) << s.center.transpose();
  }
  EXPECT_EQ(room.info().droppedSpheres, all.sphereCount() - room.sphereCount());
  EXPECT_GT(room.info().droppedVolumeShare, 0.5);
  EXPECT_LT(room.info().droppedVolumeShare, 1.0);
  EXPECT_TRUE(room.info().unreachedSeeds.empty());
  // Renumbered: the portals and the visibility table are of the kept spheres only.
  EXPECT_EQ(room.visibility().sphereCount(), room.sphereCount());
  for (const camctl::Portal& p : room.portals()) EXPECT_LT(p.spheres[1], room.sphereCount());
  // The kept spheres are a subsequence of the unfilled placement (same order).
  std::size_t at = 0;
  for (const Sphere& s : all.spheres())
    if (at < room.sphereCount() && s == room.spheres()[at]) ++at;
  EXPECT_EQ(at, room.sphereCount());
}

TEST(SeedFill, TwoRoomsJoinedByADoorwayAreBothKept) {
  const CollisionScene scene(twoRoomsWithDoorway());
  RoadmapSettings settings = regionSettings();
  settings.seeds = {Vector3f(2, 3, 1.5f)};
  const std::vector<Sphere> kept = [&] {
    const RoadmapBuilder builder(scene, settings);
    return builder.keepSeeded(builder.placeSpheres());
  }();
  std::size_t west = 0, east = 0;
  const Aabb house{Vector3f(0, 0, 0), Vector3f(14, 6, 3)};
  for (const Sphere& s : kept) {
    EXPECT_TRUE(inside(s, house)) << s.center.transpose();
    (s.center.x() < 6 ? west : east) += 1;
  }
  EXPECT_GT(west, 5u);
  EXPECT_GT(east, 5u);
  // Sealed, the east room is dropped with the void.
  const CollisionScene sealed(camctl::test::twoSealedRooms());
  const RoadmapBuilder builder(sealed, settings);
  for (const Sphere& s : builder.keepSeeded(builder.placeSpheres())) EXPECT_LT(s.center.x(), 6.0f);
}

TEST(SeedFill, SeedsOutsideTheFreeSpaceAreReportedOrAnError) {
  const CollisionScene scene(camctl::test::twoSealedRooms());
  RoadmapSettings settings = regionSettings();
  // A seed on the floor (in no sphere, within reach) still starts the fill.
  settings.seeds = {Vector3f(3, 3, 0.0f)};
  EXPECT_GT(RoadmapBuilder(scene, settings).build().sphereCount(), 10u);
  // One seed far outside the region: reported, the other seed's room kept.
  settings.seeds = {Vector3f(100, 100, 100), Vector3f(3, 3, 1.5f)};
  const camctl::Roadmap room = RoadmapBuilder(scene, settings).build();
  EXPECT_EQ(room.info().unreachedSeeds, std::vector<std::uint32_t>{0});
  EXPECT_GT(room.sphereCount(), 10u);
  // No seed reaches anything: an error naming the seeds.
  settings.seeds = {Vector3f(100, 100, 100), Vector3f(-50, 0, 0)};
  try {
    RoadmapBuilder(scene, settings).build();
    FAIL() << "no error";
  } catch (const camctl::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("(100, 100, 100)"), std::string::npos) << what;
    EXPECT_NE(what.find("(-50, 0, 0)"), std::string::npos) << what;
  }
  // A NaN seed is bad settings.
  settings.seeds = {Vector3f(std::nanf(""), 0, 0)};
  EXPECT_THROW(RoadmapBuilder(scene, settings), camctl::Error);
}

// A seed just above a floor in no sphere: the nearest sphere is under the floor (the void of a
// coarse level), a farther one above it. Through the scene only the one above is in view.
TEST(SeedFill, ASeedInNoSphereStartsOnlyWhereItCanSee) {
  camctl::TriangleSoup floor;
  camctl::addQuad(floor, {0, 0, 0}, {5, 0, 0}, {0, 5, 0});
  const CollisionScene scene(floor);
  const Sphere below{Vector3f(0, 0, -0.6f), 0.5f}, above{Vector3f(0, 0, 1.0f), 0.5f};
  const std::vector<Vector3f> seed{Vector3f(0, 0, 0.05f)};
  const auto blind = camctl::SeedFill::apply({below, above}, seed, 1.0f);
  ASSERT_EQ(blind.kept.size(), 1u);
  EXPECT_EQ(blind.kept[0].center, below.center);  // nearest surface, through the floor
  const auto seeing = camctl::SeedFill::apply({below, above}, seed, 1.0f, &scene);
  ASSERT_EQ(seeing.kept.size(), 1u);
  EXPECT_EQ(seeing.kept[0].center, above.center);
  EXPECT_EQ(seeing.dropped, 1u);
  // Only the sphere under the floor within reach: the seed reaches nothing (an error, as the
  // only seed), though without the scene it would.
  EXPECT_EQ(camctl::SeedFill::apply({below, above}, seed, 0.3f).kept.size(), 1u);
  EXPECT_THROW(camctl::SeedFill::apply({below, above}, seed, 0.3f, &scene), camctl::Error);
  // A seed inside a sphere starts there, whatever the scene says about its nearest surface.
  const std::vector<Vector3f> inBelow{Vector3f(0, 0, -0.5f)};
  EXPECT_EQ(camctl::SeedFill::apply({below, above}, inBelow, 1.0f, &scene).kept[0].center,
            below.center);
}

TEST(SeedFill, SameSeedsSameRoadmapOnAnyThreadCount) {
  const CollisionScene scene(twoRoomsWithDoorway());
  RoadmapSettings settings = regionSettings();
  settings.seeds = {Vector3f(2, 3, 1.5f), Vector3f(10, 3, 1.0f)};
  settings.threads = 1;
  const camctl::Roadmap reference = RoadmapBuilder(scene, settings).build();
  settings.threads = 3;
  EXPECT_EQ(RoadmapBuilder(scene, settings).build().spheres().size(), reference.sphereCount());
  const camctl::Roadmap other = RoadmapBuilder(scene, settings).build();
  EXPECT_TRUE(std::equal(other.spheres().begin(), other.spheres().end(),
                         reference.spheres().begin(), reference.spheres().end()));
  EXPECT_EQ(other.visibility(), reference.visibility());
  EXPECT_EQ(other.info().droppedSpheres, reference.info().droppedSpheres);
}

TEST(SeedFill, SettingsCompareAndValidateSeeds) {
  RoadmapSettings a, b;
  EXPECT_EQ(a, b);
  b.seeds = {Vector3f(1, 2, 3)};
  EXPECT_FALSE(a == b);
  a.seeds = {Vector3f(1, 2, 3)};
  EXPECT_EQ(a, b);
  a.seeds.push_back(Vector3f(0, std::numeric_limits<float>::infinity(), 0));
  try {
    a.validate();
    FAIL() << "no error";
  } catch (const camctl::Error& e) {
    EXPECT_NE(std::string(e.what()).find("seed point 2"), std::string::npos) << e.what();
  }
}
