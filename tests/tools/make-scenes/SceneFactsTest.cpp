// Scene-specific facts of the committed scenes, checked with ray queries on the collision
// scene the planner will use: town alleys versus roofs, arena arches and walls, the
// closed house with its door and teapot, the woodland's trees, the valley's relief.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include "SceneTestSupport.h"
#include "common/SceneLayout.h"

using Eigen::Vector3f;
using scene_test::blocked;
using scene_test::collision;
using scene_test::heightAt;
using namespace camctl::scenes;

namespace {

// Unit vectors spread evenly over the sphere (Fibonacci lattice).
std::vector<Vector3f> sphereDirections(int count) {
  std::vector<Vector3f> directions;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / count, r = std::sqrt(1.0 - z * z);
    directions.emplace_back(static_cast<float>(r * std::cos(golden * i)),
                            static_cast<float>(r * std::sin(golden * i)), static_cast<float>(z));
  }
  return directions;
}

// Street-level (eye height) alley ray through block (i, j), from the middle of the street
// before the block to the middle of the street after it; `offset` moves it sideways.
std::pair<Vector3f, Vector3f> alleyRay(int i, int j, float offset, float z) {
  const float half = 0.5f * kTownStreet;
  if (townAlleyAlongX(i, j)) {
    const float y = townBlockCenter(j) + offset;
    return {{townBlockMin(i) - half, y, z}, {townBlockMin(i) + kTownBlock + half, y, z}};
  }
  const float x = townBlockCenter(i) + offset;
  return {{x, townBlockMin(j) - half, z}, {x, townBlockMin(j) + kTownBlock + half, z}};
}

}  // namespace

// ---- town --------------------------------------------------------------------------

TEST(Town, EveryAlleyIsFreeAtStreetLevelWhileTheBuildingsBesideItBlock) {
  const auto& town = collision("town");
  const float eye = kTownPavement + 1.5f, beside = 0.5f * kTownAlley + 2.0f;
  for (int j = 0; j < kTownBlocks; ++j)
    for (int i = 0; i < kTownBlocks; ++i) {
      if (townIsSquare(i, j)) continue;
      SCOPED_TRACE(testing::Message() << "block " << i << "," << j);
      const auto [from, to] = alleyRay(i, j, 0.0f, eye);
      EXPECT_FALSE(blocked(town, from, to));
      // A camera sphere of 0.5 m fits: rays 0.5 m from either alley wall are free too.
      for (const float side : {-1.0f, 1.0f}) {
        const auto [a, b] = alleyRay(i, j, side * (0.5f * kTownAlley - 0.5f), eye);
        EXPECT_FALSE(blocked(town, a, b));
        const auto [c, d] = alleyRay(i, j, side * beside, eye);
        EXPECT_TRUE(blocked(town, c, d));
      }
    }
}

TEST(Town, CrossingABlockMeansFlyingOverTheRoofsOrTakingTheAlley) {
  const auto& town = collision("town");
  // Block (1, 1): its alley runs along x. From the street west of it to the street east of
  // it, 4 m north of the alley: the straight line hits buildings...
  ASSERT_TRUE(townAlleyAlongX(1, 1));
  const float eye = kTownPavement + 1.5f, high = kTownRoofMax + 1.0f;
  const float west = townBlockMin(1) - 0.5f * kTownStreet;
  const float east = townBlockMin(1) + kTownBlock + 0.5f * kTownStreet;
  const float yStart = townBlockCenter(1) + 4.0f, yAlley = townBlockCenter(1);
  const Vector3f start(west, yStart, eye), goal(east, yStart, eye);
  EXPECT_TRUE(blocked(town, start, goal));
  // ...the roof route (up, across above every roof, down) is free...
  EXPECT_FALSE(blocked(town, start, {west, yStart, high}));
  EXPECT_FALSE(blocked(town, {west, yStart, high}, {east, yStart, high}));
  EXPECT_FALSE(blocked(town, {east, yStart, high}, goal));
  // ...and so is the alley route along the streets and through the alley.
  EXPECT_FALSE(blocked(town, start, {west, yAlley, eye}));
  EXPECT_FALSE(blocked(town, {west, yAlley, eye}, {east, yAlley, eye}));
  EXPECT_FALSE(blocked(town, {east, yAlley, eye}, goal));
}

TEST(Town, FlatRoofsOfVariedHeights) {
  const auto& town = collision("town");
  std::set<int> decimetres;
  float lowest = 1e9f, highest = 0.0f;
  for (int j = 0; j < kTownBlocks; ++j)
    for (int i = 0; i < kTownBlocks; ++i) {
      if (townIsSquare(i, j)) continue;
      // Sample the two rows either side of the alley, 1.5 m in from the block corners
      // (clear of the small roof structures in the middle of some roofs).
      for (const float across : {-1.0f, 1.0f}) {
        const float u = 0.5f * kTownBlock - 1.5f, v = across * (0.25f * kTownBlock + 0.5f);
        const bool alongX = townAlleyAlongX(i, j);
        for (const float along : {-u, u}) {
          const float x = townBlockCenter(i) + (alongX ? along : v);
          const float y = townBlockCenter(j) + (alongX ? v : along);
          const camctl::RayHit hit = town.closestHit({x, y, 100.0f}, {x, y, -1.0f});
          ASSERT_TRUE(hit.hit);
          EXPECT_GT(hit.normal.z(), 0.999f) << "roof at " << x << "," << y << " is not flat";
          lowest = std::min(lowest, hit.point.z());
          highest = std::max(highest, hit.point.z());
          decimetres.insert(static_cast<int>(std::lround(hit.point.z() * 10.0f)));
        }
      }
    }
  EXPECT_GT(lowest, 6.0f);
  EXPECT_GT(highest, 20.0f);  // towers stand out
  EXPECT_LE(highest, kTownRoofMax);
  EXPECT_GT(decimetres.size(), 15u);
  EXPECT_LE(town.bounds().max.z(), kTownRoofMax);
}

TEST(Town, WellIsARingOnTheSquare) {
  const auto& town = collision("town");
  const float cx = townBlockCenter(2), cy = townBlockCenter(2);
  const float rim = kTownPavement + kWellHeight, mid = 0.5f * (kWellInnerRadius + kWellOuterRadius);
  EXPECT_NEAR(heightAt(town, cx + mid, cy), rim, 1e-3f);
  EXPECT_NEAR(heightAt(town, cx, cy + mid), rim, 1e-3f);
  EXPECT_NEAR(heightAt(town, cx, cy), kTownPavement, 1e-3f);  // open in the middle
  const camctl::RayHit inside = town.closestHit({cx, cy, 0.6f}, {cx + 5.0f, cy, 0.6f});
  ASSERT_TRUE(inside.hit);
  EXPECT_NEAR(inside.point.x() - cx, kWellInnerRadius, 0.02f);
  EXPECT_NEAR(heightAt(town, cx + 5.0f, cy + 5.0f), kTownPavement, 1e-3f);  // paved square
}

// ---- arena -------------------------------------------------------------------------

TEST(Arena, ArchesAreWalkableOpeningsBetweenSolidPiers) {
  const auto& arena = collision("arena");
  const float crown = kArchSpring + 0.5f * kArchSpan;  // top of the opening
  for (int a = 0; a < kArcadeArches; ++a) {
    SCOPED_TRACE(testing::Message() << "arch " << a);
    const float x = arenaArchCenter(a);
    for (const float z : {0.3f, 1.5f, kArchSpring, crown - 0.3f})
      EXPECT_FALSE(blocked(arena, {x, kArcadeY - 3.0f, z}, {x, kArcadeY + 3.0f, z})) << z;
    EXPECT_TRUE(
        blocked(arena, {x, kArcadeY - 3.0f, crown + 0.3f}, {x, kArcadeY + 3.0f, crown + 0.3f}));
    const float pier = x + 0.5f * (kArchSpan + kArchPier);
    EXPECT_TRUE(blocked(arena, {pier, kArcadeY - 3.0f, 1.5f}, {pier, kArcadeY + 3.0f, 1.5f}));
  }
}

TEST(Arena, PlatformsStandAtSeveralHeights) {
  const auto& arena = collision("arena");
  std::set<int> heights;
  for (const Platform& p : kArenaPlatforms) {
    const float top = heightAt(arena, 0.5f * (p.x0 + p.x1), 0.5f * (p.y0 + p.y1));
    EXPECT_NEAR(top, p.top, 1e-3f);
    heights.insert(static_cast<int>(std::lround(top * 100.0f)));
  }
  EXPECT_EQ(heights.size(), std::size(kArenaPlatforms));
  EXPECT_NEAR(heightAt(arena, 0.0f, 20.0f), 0.0f, 1e-3f);  // open floor
}

TEST(Arena, EnclosingWallClosesTheFloor) {
  const auto& arena = collision("arena");
  for (int k = 0; k < 36; ++k) {
    const float angle = static_cast<float>(2.0 * std::numbers::pi * k / 36.0);
    const Vector3f from(0.0f, 20.0f, kArenaWallHeight - 0.5f);
    const Vector3f to = from + 80.0f * Vector3f(std::cos(angle), std::sin(angle), 0.0f);
    const camctl::RayHit hit = arena.closestHit(from, to);
    ASSERT_TRUE(hit.hit) << "escapes at angle " << k * 10;
    EXPECT_NEAR(std::max(std::abs(hit.point.x()), std::abs(hit.point.y())), kArenaWallInner, 1e-3f);
  }
}

// ---- house -------------------------------------------------------------------------

TEST(House, DoorIsOpenAndTheWallsAreNot) {
  const auto& house = collision("house");
  const float doorX = 0.5f * (kDoorX0 + kDoorX1), z = kHouseFloor + 1.2f;
  EXPECT_FALSE(blocked(house, {doorX, 0.0f, z}, {doorX, -15.0f, z}));  // out through the door
  const camctl::RayHit wall = house.closestHit({doorX, 0.0f, z}, {-15.0f, 0.0f, z});
  ASSERT_TRUE(wall.hit);
  EXPECT_NEAR(wall.point.x(), -kHouseHalfX + kHouseWall, 1e-3f);  // inner face of the west wall
  EXPECT_TRUE(blocked(house, {doorX, 0.0f, z}, {doorX, 0.0f, 15.0f}));  // ceiling
  // Beside and above the door the front wall is solid.
  EXPECT_TRUE(blocked(house, {doorX - 1.0f, 0.0f, z}, {doorX - 1.0f, -15.0f, z}));
  EXPECT_TRUE(blocked(house, {doorX, 0.0f, kHouseFloor + kDoorTop + 0.2f},
                      {doorX, -15.0f, kHouseFloor + kDoorTop + 0.2f}));
}

TEST(House, InteriorIsClosedExceptThroughTheDoor) {
  const auto& house = collision("house");
  const Vector3f inside(-3.5f, -1.5f, kHouseFloor + 1.6f);
  const float doorPlane = -kHouseHalfY + 0.5f * kHouseWall, margin = 0.1f;
  int throughDoor = 0, escaped = 0;
  for (const Vector3f& d : sphereDirections(600)) {
    // Rays whose line crosses the door opening (with a margin for its jambs) may leave.
    bool door = false;
    if (d.y() < 0.0f) {
      const Vector3f q = inside + d * ((doorPlane - inside.y()) / d.y());
      door = q.x() > kDoorX0 - margin && q.x() < kDoorX1 + margin &&
             q.z() < kHouseFloor + kDoorTop + margin;
    }
    const camctl::RayHit hit = house.closestHit(inside, inside + 60.0f * d);
    if (door) {
      ++throughDoor;
      escaped += !hit.hit || hit.point.y() < -kHouseHalfY - 0.01f;
      continue;
    }
    ASSERT_TRUE(hit.hit) << "escapes along " << d.transpose();
    EXPECT_LE(std::abs(hit.point.x()), kHouseHalfX + 0.5f) << d.transpose();
    EXPECT_LE(std::abs(hit.point.y()), kHouseHalfY + 0.6f) << d.transpose();
  }
  EXPECT_GT(throughDoor, 0);
  EXPECT_GT(escaped, 0);
}

TEST(House, TeapotStandsOnTheTable) {
  const auto& house = collision("house");
  const float table = kHouseFloor + kTableTop;
  // Straight down onto the knob of the lid, and onto the body beside it...
  EXPECT_NEAR(heightAt(house, kTableX, kTableY, 2.5f), table + kTeapotHeight, 2e-3f);
  const float body = heightAt(house, kTableX, kTableY + 0.12f, 2.5f);
  EXPECT_GT(body, table + 0.1f);
  EXPECT_LT(body, table + kTeapotHeight);
  // ...spout on +x, handle on -x, and bare table top a little further out.
  EXPECT_GT(heightAt(house, kTableX + 0.22f, kTableY, 2.5f), table + 0.1f);
  EXPECT_GT(heightAt(house, kTableX - 0.2f, kTableY, 2.5f), table + 0.05f);
  EXPECT_NEAR(heightAt(house, kTableX + 0.45f, kTableY + 0.3f, 2.5f), table, 1e-3f);
  // Inside the house it is under the ceiling: the sky is not visible from the teapot.
  EXPECT_TRUE(blocked(house, {kTableX, kTableY, table + 0.3f}, {kTableX, kTableY, 30.0f}));
}

// ---- woodland ----------------------------------------------------------------------

TEST(Woodland, HorizontalRaysHitTrees) {
  const auto& wood = collision("woodland");
  int rays = 0, trunkHits = 0, crownHits = 0;
  for (float y = -36.0f; y <= 36.0f; y += 4.0f) {
    if (std::abs(y) < kClearingRadius + 4.0f) continue;
    ++rays;
    trunkHits += blocked(wood, {-kWoodHalf + 0.5f, y, 1.0f}, {kWoodHalf - 0.5f, y, 1.0f});
    crownHits += blocked(wood, {-kWoodHalf + 0.5f, y, 4.5f}, {kWoodHalf - 0.5f, y, 4.5f});
  }
  EXPECT_GE(trunkHits, rays / 2) << "of " << rays;
  EXPECT_GE(crownHits, rays - 1) << "of " << rays;
}

TEST(Woodland, ClearingInTheMiddleIsFree) {
  const auto& wood = collision("woodland");
  EXPECT_NEAR(heightAt(wood, 0.0f, 0.0f), 0.0f, 1e-3f);
  for (int k = 0; k < 32; ++k) {
    const float angle = static_cast<float>(2.0 * std::numbers::pi * k / 32.0);
    const Vector3f d(std::cos(angle), std::sin(angle), 0.0f);
    EXPECT_FALSE(
        blocked(wood, {0.0f, 0.0f, 1.5f}, Vector3f(0.0f, 0.0f, 1.5f) + kClearingRadius * d));
  }
}

// ---- valley ------------------------------------------------------------------------

TEST(Valley, FloorLiesBelowTheMountainsAndTheRiverBelowTheFloor) {
  const auto& valley = collision("valley");
  for (const float y : {-80.0f, -40.0f, -20.0f, 40.0f, 80.0f}) {  // not at the bridge
    SCOPED_TRACE(testing::Message() << "y " << y);
    const float c = valleyCenterX(y);
    const float floorWest = heightAt(valley, c - 12.0f, y),
                floorEast = heightAt(valley, c + 12.0f, y);
    const float river = heightAt(valley, c, y);
    for (const float mountain : {heightAt(valley, -88.0f, y), heightAt(valley, 88.0f, y)}) {
      EXPECT_GT(mountain, floorWest + 15.0f);
      EXPECT_GT(mountain, floorEast + 15.0f);
    }
    EXPECT_LT(std::abs(floorWest - floorEast), 3.0f);  // a flat valley floor
    EXPECT_LT(river, std::min(floorWest, floorEast) - 1.5f);
  }
}

TEST(Valley, BridgeSpansTheRiverWithRoomBelow) {
  const auto& valley = collision("valley");
  const float c = valleyCenterX(kBridgeY), x = c + 3.0f;  // between pier and bank
  const float deck = heightAt(valley, x, kBridgeY);
  const float bed = heightAt(valley, x, kBridgeY, deck - 0.6f);
  EXPECT_GT(deck, heightAt(valley, x, kBridgeY + 6.0f) + 2.0f);  // above the river bed
  const camctl::RayHit under = valley.closestHit({x, kBridgeY, bed + 0.05f}, {x, kBridgeY, deck});
  ASSERT_TRUE(under.hit);
  const float clearance = under.point.z() - bed;
  EXPECT_GT(clearance, 1.5f);
  // A camera can follow the river under the bridge.
  const float z = bed + 0.5f * clearance;
  EXPECT_FALSE(blocked(valley, {x, kBridgeY - 6.0f, z}, {x, kBridgeY + 6.0f, z}));
  // Along the deck, between the parapets, is free; across it the parapets block.
  const float top = deck + 1.0f;
  EXPECT_FALSE(blocked(valley, {c - 8.0f, kBridgeY, top}, {c + 8.0f, kBridgeY, top}));
  EXPECT_TRUE(
      blocked(valley, {c, kBridgeY - 4.0f, deck + 0.5f}, {c, kBridgeY + 4.0f, deck + 0.5f}));
}
