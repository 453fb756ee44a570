#include "camctl/planning/RoadmapEstimate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace camctl {

namespace {

double cellsOf(const Aabb& box, float cellSize) {
  double cells = 1.0;
  for (int k = 0; k < 3; ++k)
    cells *= std::max(1.0, std::ceil((double(box.max[k]) - box.min[k]) / cellSize - 1e-4));
  return cells;
}

}  // namespace

RoadmapEstimate RoadmapEstimate::of(const Aabb& region, const RoadmapSettings& settings) {
  RoadmapEstimate e;
  e.cells = cellsOf(region, settings.cellSize);
  for (const FineRegion& fine : settings.fineRegions) e.cells += cellsOf(fine.box, fine.cellSize);
  e.spheres = std::ceil(e.cells / kCellsPerSphere);
  // Pairs whose centres lie within the visibility distance: all pairs, times the share of
  // the region a ball of that radius covers (ch. 3 Table 1 "Visibility distance").
  const double volume = std::max(1e-30, double(region.size().cast<double>().prod()));
  const double reach = double(settings.visibilityDistance) * region.diagonal();
  const double share = std::min(1.0, 4.0 / 3.0 * std::numbers::pi * reach * reach * reach / volume);
  e.visibilityPairs = 0.5 * e.spheres * std::max(0.0, e.spheres - 1.0) * share;
  e.bytes =
      e.cells * kBytesPerCell + e.spheres * kBytesPerSphere + e.visibilityPairs * kBytesPerPair;
  return e;
}

}  // namespace camctl
