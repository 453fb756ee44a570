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

struct Sample {
  double logCellSize;
  double logCount;
};

// The next Δx (log) to measure: the secant through the bracket's ends if both are known,
// else the Δx⁻³ law from `here`, at most a factor 2 away; a step that leaves the bracket
// (noise) halves it instead.
double nextLogCellSize(const Sample& here, double logTarget, bool bracketed, const Sample& many,
                       const Sample& few) {
  double next = here.logCellSize + (here.logCount - logTarget) / 3.0;
  if (bracketed && many.logCount != few.logCount)
    next = many.logCellSize + (many.logCount - logTarget) * (few.logCellSize - many.logCellSize) /
                                  (many.logCount - few.logCount);
  next = std::clamp(next, here.logCellSize - std::log(2.0), here.logCellSize + std::log(2.0));
  if (bracketed) {
    const double lo = many.logCellSize, hi = few.logCellSize;  // more spheres at smaller Δx
    if (!(next > std::min(lo, hi) && next < std::max(lo, hi))) next = 0.5 * (lo + hi);
  }
  return next;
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
  const RoadmapBuilder first(scene, s);  // refuses an empty scene or an oversized grid
  if (check) check(s);
  const OccupancyGrid grid = first.occupancy();
  Choice choice;
  const double cells = static_cast<double>(grid.cellCount());
  choice.freeShare = std::max(1.0, cells - static_cast<double>(grid.occupiedCount())) / cells;
  s.cellSize *= static_cast<float>(std::cbrt(choice.freeShare));

  // 2: placement passes. The count falls with Δx, about as Δx⁻³ (RoadmapEstimate::
  // kCellsPerSphere free cells a sphere) in open space, slower where walls rather than Δx
  // bound the spheres, and not smoothly: a grid that shifts against the walls by a fraction
  // of a cell moves it by several per cent (tens on small axis-aligned scenes). So the
  // search keeps a bracket (a Δx with too many spheres, one with too few), steps by the
  // secant of log n over log Δx inside it (∛(n/N) before it has both ends), and answers
  // the measured Δx closest to N: a build at it has exactly choice.placed spheres.
  choice.cellSize = s.cellSize;
  double bestError = std::numeric_limits<double>::infinity();
  Sample many{0.0, 0.0}, few{0.0, 0.0};  // (log Δx, log n) with n > N and n < N; 0: none yet
  bool haveMany = false, haveFew = false;
  int probes = 0;
  const double logTarget = std::log(static_cast<double>(spheres));
  for (int pass = 0; pass < passes; ++pass) {
    if (check) check(s);
    const std::size_t n = placedSpheres(scene, s);
    ++choice.passes;
    const Sample here{std::log(static_cast<double>(s.cellSize)),
                      std::log(static_cast<double>(std::max<std::size_t>(n, 1)))};
    const double error = std::abs(here.logCount - logTarget);
    if (error < bestError) {
      bestError = error;
      choice.cellSize = s.cellSize;
      choice.placed = n;
    }
    if (error <= std::log1p(kTolerance)) break;
    if (here.logCount > logTarget)
      many = here, haveMany = true;
    else
      few = here, haveFew = true;
    // A bracket closed to 1 % of Δx is a jump of the count: probe round the best Δx
    // instead (±1.5 %, ±3 %, ...), where the aliasing gives other counts.
    if (haveMany && haveFew && std::abs(many.logCellSize - few.logCellSize) < 0.01) {
      const double step = 0.015 * static_cast<double>(1 + probes / 2);
      s.cellSize = choice.cellSize * static_cast<float>(probes % 2 ? 1.0 - step : 1.0 + step);
      ++probes;
      continue;
    }
    s.cellSize = static_cast<float>(
        std::exp(nextLogCellSize(here, logTarget, haveMany && haveFew, many, few)));
  }
  return choice;
}

float RoadmapBudget::cellSize(const CollisionScene& scene, const RoadmapSettings& settings,
                              std::size_t spheres) {
  return choose(scene, settings, spheres).cellSize;
}

}  // namespace camctl
