#pragma once
// What a roadmap build will take, known before it allocates anything: the grid cells of
// the embedding (ch. 3 §2.1), the spheres the builder places in them (about one per
// kCellsPerSphere cells, the rule RoadmapSettings::roughCellSize inverts) and the memory
// of the build's peak, when the candidates of every cell and the visibility rows of every
// pair within the visibility distance are alive. An upper estimate, for refusing a Δx
// that would exhaust the machine with a clear message instead of swapping for minutes.
#include <cstdint>

#include "camctl/geometry/Aabb.h"
#include "camctl/planning/RoadmapSettings.h"

namespace camctl {

struct RoadmapEstimate {
  static constexpr double kCellsPerSphere = 20.0;
  // Bytes per grid cell (occupancy, clearance, a candidate sphere and its selection
  // books), per sphere (the sphere, its portals and graph edges) and per visibility pair
  // while the table is computed (column and value of the row lists).
  static constexpr double kBytesPerCell = 64.0, kBytesPerSphere = 1024.0, kBytesPerPair = 6.0;

  double cells = 0.0;
  double spheres = 0.0;
  double visibilityPairs = 0.0;
  double bytes = 0.0;

  // For `region` (the scene's box or settings.bounds) embedded with settings' Δx and fine
  // regions. No allocation; finite for any finite region and positive Δx.
  static RoadmapEstimate of(const Aabb& region, const RoadmapSettings& settings);
};

}  // namespace camctl
