#pragma once
// Analytic scenes of the planning tests.
#include <Eigen/Core>

#include <memory>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/geometry/Shapes.h"
#include "camctl/geometry/TriangleSoup.h"
#include "camctl/planning/RoadmapBuilder.h"
#include "camctl/planning/RoadmapSettings.h"

namespace camctl::test {

// A closed 12 x 8 x 4 room with a box and a ball in it.
inline TriangleSoup furnishedRoom() {
  TriangleSoup soup;
  addBox(soup, {0, 0, 0}, {12, 8, 4});
  addBox(soup, {3, 2, 0}, {5, 5, 2.5f});
  addSphere(soup, {9, 4, 2}, 1.0f, 24, 12);
  return soup;
}

// A straight corridor 24 long with a 2 x 2 cross-section along x (open at both ends),
// with a baffle half-blocking it in the middle.
inline TriangleSoup corridor() {
  TriangleSoup soup;
  addQuad(soup, {12, 1, 0}, {12, 0, 0}, {0, 1, 0});  // floor
  addQuad(soup, {12, 1, 2}, {12, 0, 0}, {0, 1, 0});  // ceiling
  addQuad(soup, {12, 0, 1}, {12, 0, 0}, {0, 0, 1});  // side walls
  addQuad(soup, {12, 2, 1}, {12, 0, 0}, {0, 0, 1});
  addQuad(soup, {12, 0.6f, 1}, {0, 0.6f, 0}, {0, 0, 1});  // baffle: y ∈ [0, 1.2]
  return soup;
}

}  // namespace camctl::test

namespace camctl::test {

// A closed 24 x 12 x 4 hall split lengthwise by a thin full-height wall at y ≈ 7 from
// x = 6 to 18: from (2, 4) to (22, 4) the straight way runs south of the wall, a longer one
// north of it. A focus at (12, 10) north of the wall sees the north side and not the
// middle of the south side.
inline TriangleSoup dividedHall() {
  TriangleSoup soup;
  addBox(soup, {0, 0, 0}, {24, 12, 4});
  addBox(soup, {6, 6.8f, 0}, {18, 7.2f, 4});
  return soup;
}

// Two closed 6 x 6 x 3 rooms 2 apart: nothing connects them.
inline TriangleSoup twoSealedRooms() {
  TriangleSoup soup;
  addBox(soup, {0, 0, 0}, {6, 6, 3});
  addBox(soup, {8, 0, 0}, {14, 6, 3});
  return soup;
}

// The coarse roadmap of the analytic scenes (ch. 3 §2.1): Δx = 0.5, sphere radii in
// [0.2, 2], N = 32 visibility rays per sphere pair; a roadmap of the divided hall in
// about a second.
inline RoadmapSettings coarseSettings() {
  RoadmapSettings s;
  s.cellSize = 0.5f;
  s.minRadius = 0.2f;
  s.maxRadius = 2.0f;
  s.visibilityRays = 32;
  return s;
}

// The divided hall's coarse roadmap, built once per test binary (the builder is
// deterministic: same scene and settings, same roadmap).
inline std::shared_ptr<const Roadmap> hallRoadmap() {
  static const std::shared_ptr<const Roadmap> roadmap = [] {
    const CollisionScene scene(dividedHall());
    return std::make_shared<const Roadmap>(RoadmapBuilder(scene, coarseSettings()).build());
  }();
  return roadmap;
}

}  // namespace camctl::test
