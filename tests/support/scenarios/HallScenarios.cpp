#include "scenarios/HallScenarios.h"

namespace camctl::scenarios {

CrossingSpec doorCrossing() {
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

CrossingSpec blockCrossing(int count, std::uint32_t seed) {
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

std::vector<Eigen::Vector3f> dashRoute() {
  return {{2, 2, 3}, {6, 2, 1}, {17, 2, 1}, {22, 2, 4}, {22, 5.5f, 4}, {22, 9.5f, 1}, {8, 9.5f, 1}};
}

}  // namespace camctl::scenarios
