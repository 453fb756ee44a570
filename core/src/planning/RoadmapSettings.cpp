#include "camctl/planning/RoadmapSettings.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "camctl/Error.h"
#include "camctl/planning/RoadmapEstimate.h"

namespace camctl {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw Error("roadmap settings: " + what);
}

bool validBox(const Aabb& box) {
  return box.min.allFinite() && box.max.allFinite() && !box.empty() &&
         (box.max - box.min).minCoeff() > 0.0f;
}

bool sameBox(const Aabb& a, const Aabb& b) {
  return a.min == b.min && a.max == b.max;
}

}  // namespace

float RoadmapSettings::roughCellSize(const Aabb& bounds, std::size_t spheres) {
  const double volume = std::max(1e-9, static_cast<double>(bounds.size().prod()));
  return static_cast<float>(
      std::cbrt(volume / (RoadmapEstimate::kCellsPerSphere *
                          static_cast<double>(std::max<std::size_t>(spheres, 1)))));
}

void RoadmapSettings::validate() const {
  require(std::isfinite(cellSize) && cellSize > 0.0f,
          "cell size (Δx) must be a positive number, got " + std::to_string(cellSize));
  require(std::isfinite(minRadius) && minRadius >= 0.0f,
          "minimum radius (r_min) must be a number ≥ 0, got " + std::to_string(minRadius));
  require(
      std::isfinite(maxRadius) && maxRadius >= 0.0f,
      "maximum radius (r_max) must be a number ≥ 0 (0: 4·Δx), got " + std::to_string(maxRadius));
  require(minRadius <= effectiveMaxRadius(),
          "minimum radius (r_min = " + std::to_string(minRadius) +
              ") exceeds the maximum radius (r_max = " + std::to_string(effectiveMaxRadius()) +
              ")");
  if (bounds) require(validBox(*bounds), "bounds must be a finite box of positive size");
  for (std::size_t i = 0; i < fineRegions.size(); ++i) {
    const FineRegion& region = fineRegions[i];
    const std::string name = "fine region " + std::to_string(i + 1);
    require(validBox(region.box), name + " must be a finite box of positive size");
    require(std::isfinite(region.cellSize) && region.cellSize > 0.0f,
            name + " cell size must be a positive number, got " + std::to_string(region.cellSize));
  }
  for (std::size_t i = 0; i < seeds.size(); ++i)
    require(seeds[i].allFinite(), "seed point " + std::to_string(i + 1) + " must be finite");
  require(visibilityRays >= 1 && visibilityRays <= 65536,
          "visibility rays must lie in [1, 65536], got " + std::to_string(visibilityRays));
  require(earlyOutRays <= visibilityRays, "early-out rays (" + std::to_string(earlyOutRays) +
                                              ") exceed the visibility rays (" +
                                              std::to_string(visibilityRays) + ")");
  require(rayCaster == VisibilityRayCaster::Grid || rayCaster == VisibilityRayCaster::Bullet,
          "unknown visibility ray caster");
  require(visibilityStorage == VisibilityStorage::PerPair ||
              visibilityStorage == VisibilityStorage::Clustered ||
              visibilityStorage == VisibilityStorage::Auto,
          "unknown visibility storage");
  require(
      std::isfinite(clusterCells) && clusterCells > 0.0f,
      "cluster size must be a positive number of cells (Δx), got " + std::to_string(clusterCells));
  require(std::isfinite(visibilityDistance) && visibilityDistance >= 0.0f,
          "visibility distance must be a fraction ≥ 0 of the scene diagonal, got " +
              std::to_string(visibilityDistance));
}

bool RoadmapSettings::operator==(const RoadmapSettings& o) const {
  if (bounds.has_value() != o.bounds.has_value()) return false;
  if (bounds && !sameBox(*bounds, *o.bounds)) return false;
  if (fineRegions.size() != o.fineRegions.size()) return false;
  for (std::size_t i = 0; i < fineRegions.size(); ++i)
    if (!sameBox(fineRegions[i].box, o.fineRegions[i].box) ||
        fineRegions[i].cellSize != o.fineRegions[i].cellSize)
      return false;
  return seeds == o.seeds && cellSize == o.cellSize && minRadius == o.minRadius &&
         maxRadius == o.maxRadius && visibilityRays == o.visibilityRays &&
         earlyOutRays == o.earlyOutRays && visibilityDistance == o.visibilityDistance &&
         rayCaster == o.rayCaster && visibilityStorage == o.visibilityStorage &&
         clusteredFrom == o.clusteredFrom && clusterCells == o.clusterCells && seed == o.seed &&
         threads == o.threads;
}

}  // namespace camctl
