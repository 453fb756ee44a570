#pragma once
// The scenes of the dynamic scenario tests, each built once per test binary:
//  - the divided hall of the planning tests (24 x 12 x 4, a wall at y ≈ 7 from x = 6 to 18,
//    so two ways lead from the north side to the south side: round either end of the wall);
//  - the platform hall: 24 x 12 x 6 with the same wall and two platforms in the southern
//    corners (2 m high in the west, 3 m in the east) for the avatar to dash up onto.
// Both as Bullet collision scenes with coarse roadmaps (Δx = 0.5).
#include <memory>

#include "../../bench/dynamic/DynamicScenarios.h"
#include "../planning/PlanningScenes.h"
#include "camctl/geometry/Shapes.h"
#include "camctl/planning/RoadmapBuilder.h"

namespace dynamic_test {

inline camctl::scenarios::Level levelOf(camctl::TriangleSoup soup) {
  camctl::scenarios::Level level;
  level.scene = std::make_shared<const camctl::CollisionScene>(std::move(soup));
  camctl::RoadmapSettings s;
  s.cellSize = 0.5f;
  s.minRadius = 0.2f;
  s.maxRadius = 2.0f;
  s.visibilityRays = 32;
  level.roadmap =
      std::make_shared<const camctl::Roadmap>(camctl::RoadmapBuilder(*level.scene, s).build());
  return level;
}

inline const camctl::scenarios::Level& hall() {
  static const camctl::scenarios::Level level = levelOf(camctl::test::dividedHall());
  return level;
}

inline camctl::TriangleSoup platformHallSoup() {
  camctl::TriangleSoup soup;
  camctl::addBox(soup, {0, 0, 0}, {24, 12, 6});
  camctl::addBox(soup, {6, 6.8f, 0}, {18, 7.2f, 6});
  camctl::addBox(soup, {0, 0, 0}, {4, 4, 2});
  camctl::addBox(soup, {20, 0, 0}, {24, 4, 3});
  return soup;
}

inline const camctl::scenarios::Level& platformHall() {
  static const camctl::scenarios::Level level = levelOf(platformHallSoup());
  return level;
}

}  // namespace dynamic_test
