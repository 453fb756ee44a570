#pragma once
// The analytic halls of the dynamic scenarios (thesis ch. 3 §4, Fig. 12, 16–19) and the
// scenario set-ups bench_dynamic and the scenario tests in tests/dynamic both run:
//  - the divided hall of the planning tests: 24 x 12 x 4, a thin full-height wall at
//    y ≈ 7 from x = 6 to 18, so two ways lead from the north side to the south side
//    (round either end of the wall);
//  - the platform hall: 6 high, with the same wall and two platforms in the southern
//    corners (2 m high in the west, 3 m in the east) for the avatar to dash up onto.
// Both as Bullet collision scenes with coarse roadmaps (Δx = 0.5).
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "DynamicScenarios.h"
#include "camctl/geometry/Shapes.h"
#include "camctl/geometry/TriangleSoup.h"
#include "camctl/planning/RoadmapBuilder.h"

namespace camctl::scenarios {

// The divided hall `height` high; with `platforms`, the two corner platforms of the dash.
inline TriangleSoup dividedHall(float height = 4.0f, bool platforms = false) {
  TriangleSoup soup;
  addBox(soup, {0, 0, 0}, {24, 12, height});
  addBox(soup, {6, 6.8f, 0}, {18, 7.2f, height});
  if (platforms) {
    addBox(soup, {0, 0, 0}, {4, 4, 2});
    addBox(soup, {20, 0, 0}, {24, 4, 3});
  }
  return soup;
}

// A hall as a Level: its Bullet scene and a coarse roadmap (ch. 3 §2.1: Δx = 0.5, radii in
// [0.2, 2], 32 visibility rays per sphere pair).
inline Level hallLevel(TriangleSoup soup) {
  Level level;
  level.scene = std::make_shared<const CollisionScene>(std::move(soup));
  RoadmapSettings s;
  s.cellSize = 0.5f;
  s.minRadius = 0.2f;
  s.maxRadius = 2.0f;
  s.visibilityRays = 32;
  level.roadmap = std::make_shared<const Roadmap>(RoadmapBuilder(*level.scene, s).build());
  return level;
}

// Fig. 17 in the divided hall: from north of the wall to south of it; the short way is
// round the west end (x < 6), where a door slides up out of the floor 0.2–0.6 s after the
// start.
inline CrossingSpec doorCrossing() {
  CrossingSpec spec;
  spec.start = {11, 10, 2};
  spec.end = {11, 3, 2};
  spec.focus = {11, 2, 1};
  spec.alpha = 0.0f;
  Door door;
  door.halfExtents = {3.0f, 0.2f, 2.0f};
  door.closed = {3, 7, 2};
  door.open = {3, 7, -8};
  door.closeFrom = 0.2;
  door.closeTo = 0.6;
  spec.door = door;
  spec.occluderMargin = 0.05f;
  return spec;
}

// Fig. 16 in the divided hall: `count` Bullet blocks south of the wall, the camera
// straight along the south side (α = 0) with the focus north of the wall.
inline CrossingSpec blockCrossing(int count, std::uint32_t seed) {
  CrossingSpec spec;
  spec.start = {2, 4, 2};
  spec.end = {22, 4, 2};
  spec.focus = {12, 10, 2};
  spec.alpha = 0.0f;
  spec.blocks.count = count;
  spec.blocks.halfExtents = {0.35f, 0.35f, 0.35f};
  spec.blocks.speed = 0.8f;
  spec.blocks.region.min = {6, 0.5f, 0.5f};
  spec.blocks.region.max = {18, 6.3f, 3.5f};
  spec.blocks.seed = seed;
  return spec;
}

// Fig. 18–19 in the platform hall: from the west platform down, east along the south
// side, up onto the east platform, round the wall's east end and west along the north
// side.
inline std::vector<Eigen::Vector3f> dashRoute() {
  return {{2, 2, 3}, {6, 2, 1}, {17, 2, 1}, {22, 2, 4}, {22, 5.5f, 4}, {22, 9.5f, 1}, {8, 9.5f, 1}};
}

}  // namespace camctl::scenarios
