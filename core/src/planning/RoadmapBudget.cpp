#include "camctl/planning/RoadmapBudget.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "camctl/Error.h"
#include "camctl/planning/RoadmapBuilder.h"

namespace camctl {
namespace {

// Spheres of a build at settings.cellSize, before the visibility table.
std::size_t placedSpheres(const CollisionScene& scene, const RoadmapSettings& settings) {
  const RoadmapBuilder builder(scene, settings);
  return builder.keepSeeded(builder.placeSpheres()).size();
}

}  // namespace

RoadmapBudget::Choice RoadmapBudget::choose(const CollisionScene& scene,
                                            const RoadmapSettings& settings, std::size_t spheres,
                                            int passes, const Check& check) {
  if (spheres == 0) throw Error("roadmap sphere budget: the number of spheres must be ≥ 1");
  if (passes < 0) throw Error("roadmap sphere budget: passes must be ≥ 0");
  RoadmapSettings s = settings;
  const Aabb box = s.bounds ? *s.bounds : scene.bounds();
  s.cellSize = RoadmapSettings::roughCellSize(box, spheres);

  // 1: the free share at Δx₀. An occupied cell may be mostly free (a wall through it), so
  // f is low by about the walls' cell layer: passes correct that.
  if (check) check(s);
  const RoadmapBuilder first(scene, s);
  const OccupancyGrid grid = first.occupancy();
  Choice choice;
  const double cells = static_cast<double>(grid.cellCount());
  choice.freeShare = std::max(1.0, cells - static_cast<double>(grid.occupiedCount())) / cells;
  s.cellSize *= static_cast<float>(std::cbrt(choice.freeShare));

  // 2: placement passes; the sphere count scales about as Δx⁻³ (RoadmapEstimate::
  // kCellsPerSphere free cells a sphere), but it is not smooth in Δx: a grid that shifts
  // against the walls by a fraction of a cell moves it by several per cent (tens on small
  // axis-aligned scenes). So the answer is the measured Δx closest to the target, not the
  // last prediction: a build at it has exactly choice.placed spheres (it is deterministic).
  choice.cellSize = s.cellSize;
  double bestError = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < passes; ++pass) {
    if (check) check(s);
    const std::size_t n = placedSpheres(scene, s);
    ++choice.passes;
    const double ratio =
        static_cast<double>(std::max<std::size_t>(n, 1)) / static_cast<double>(spheres);
    const double error = std::abs(std::log(ratio));
    if (error < bestError) {
      bestError = error;
      choice.cellSize = s.cellSize;
      choice.placed = n;
    }
    if (std::abs(ratio - 1.0) <= kTolerance) break;
    // At most a factor 2 per pass: a count of a handful of spheres says little.
    s.cellSize *= static_cast<float>(std::clamp(std::cbrt(ratio), 0.5, 2.0));
  }
  return choice;
}

float RoadmapBudget::cellSize(const CollisionScene& scene, const RoadmapSettings& settings,
                              std::size_t spheres) {
  return choose(scene, settings, spheres).cellSize;
}

}  // namespace camctl
