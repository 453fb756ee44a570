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
  // The Table 1 figures.
  static void printTable1(std::ostream& out, const camctl::Roadmap& roadmap);
  // The build settings (Δx, radii, rays, distance, seed, region, fine boxes) and the
  // visibility statistics (pairs, rays, share decided by the grid, early-out pairs).
  static void printSettings(std::ostream& out, const camctl::Roadmap& roadmap);
};

}  // namespace camctl::roadmap
