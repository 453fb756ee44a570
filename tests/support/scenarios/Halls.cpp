#include "scenarios/Halls.h"

#include <memory>
#include <utility>

#include "camctl/geometry/Shapes.h"
#include "camctl/planning/RoadmapBuilder.h"

namespace camctl::scenarios {

TriangleSoup dividedHall(float height, bool platforms) {
  TriangleSoup soup;
  addBox(soup, {0, 0, 0}, {24, 12, height});
  addBox(soup, {6, 6.8f, 0}, {18, 7.2f, height});
  if (platforms) {
    addBox(soup, {0, 0, 0}, {4, 4, 2});
    addBox(soup, {20, 0, 0}, {24, 4, 3});
  }
  return soup;
}

Level hallLevel(TriangleSoup soup) {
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

}  // namespace camctl::scenarios
