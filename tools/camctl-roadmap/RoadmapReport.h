#pragma once
// What camctl-roadmap prints about a roadmap: the columns of thesis ch. 3 Table 1
// (polygons, grid resolution, spheres, roadmap nodes, visibility distance, precomputation
// time, memory) and, for `info`, the build settings and visibility statistics. One
// "label  value" line each, so scripts can grep a figure.
#include <ostream>

#include "camctl/planning/Roadmap.h"

namespace camctl::roadmap {

class RoadmapReport {
 public:
  // The Table 1 figures; with seed points, what their flood fill dropped (printSeedFill).
  static void printTable1(std::ostream& out, const camctl::Roadmap& roadmap);
  // "Dropped by seed points  N spheres (S% of the sphere volume)" and the seed points that
  // reached no sphere, if any (issue #18).
  static void printSeedFill(std::ostream& out, const camctl::RoadmapBuildInfo& info);
  // The build settings (Δx, radii, rays, distance, seed, seed points, occluders, region,
  // fine boxes) and the
  // visibility statistics (pairs, rays, share decided by the grid, early-out pairs).
  static void printSettings(std::ostream& out, const camctl::Roadmap& roadmap);
};

}  // namespace camctl::roadmap
