#pragma once
// The parameters of the visibility-aware roadmap (thesis ch. 3 §2.1): a value type with
// defaults, so `camctl::RoadmapSettings{.cellSize = 0.5f}` is a complete description.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "camctl/geometry/Aabb.h"

namespace camctl {

// A box of the scene with finer features (e.g. the inside of a house) that gets its own
// grid spacing; ch. 3 §2.1, last paragraph of "Road Map Construction".
struct FineRegion {
  Aabb box;
  float cellSize = 0.25f;  // Δx inside the box
};

// How visibility rays are decided (both walk the occupancy grid and skip free space; they
// differ in who tests the triangles of the occupied cells a ray crosses).
enum class VisibilityRayCaster : std::uint8_t {
  Grid = 0,    // exact segment–triangle tests on per-cell triangle lists (fastest)
  Bullet = 1,  // Bullet ray casts on each stretch of occupied cells
};

// Which visibility table a roadmap holds (RoadmapVisibility): the per-pair table of ch. 3
// §2.1, or the clustered table (the hierarchical table of ch. 3 §5) whose rays and memory
// grow far slower than the square of the sphere count (bench/README.md, "Scale").
enum class VisibilityStorage : std::uint8_t {
  PerPair = 0,
  Clustered = 1,
  Auto = 2,  // clustered from RoadmapSettings::clusteredFrom spheres on, else per-pair
};

struct RoadmapSettings {
  // Δx, the grid spacing of the embedding (ch. 3 §2.1): small enough that doorways and
  // tunnels are resolved. Scene units.
  float cellSize = 1.0f;
  // r_min: candidates with a smaller clearance are discarded. A free cell's centre always
  // has clearance ≥ Δx/2, so r_min ≤ Δx/2 keeps every free cell covered.
  float minRadius = 0.0f;
  // r_max: radii are clamped to it (about the size of the dominant features). 0: 4·Δx of
  // each grid (the coarse one and every fine region).
  float maxRadius = 0.0f;
  // The region to embed; unset: the scene's bounding box.
  std::optional<Aabb> bounds{};
  // Finer grids, processed first and in this order, before the coarse grid.
  std::vector<FineRegion> fineRegions{};
  // Points of the space the camera may visit (e.g. a level's spawn points), scene units.
  // Empty: every sphere is kept. Otherwise the roadmap keeps only the spheres connected
  // through portals to a seed's sphere, so the void round a sealed level and the inside of
  // thick walls are dropped before the visibility table (issue #18; see seedReach()).
  std::vector<Eigen::Vector3f> seeds{};

  // Visibility (ch. 3 §2.1 "Adding Visibility Information").
  std::uint32_t visibilityRays = 32;  // N, Monte Carlo rays per sphere pair
  // Rays shot before deciding a pair whose rays all agree (all blocked or all free) is
  // fully hidden/visible; 0: always shoot all N rays.
  std::uint32_t earlyOutRays = 8;
  // Maximal visibility distance as a fraction of the embedded region's diagonal (Table 1
  // "Visibility distance"); pairs with centres farther apart read probability 0.
  float visibilityDistance = 1.0f;
  VisibilityRayCaster rayCaster = VisibilityRayCaster::Grid;
  VisibilityStorage visibilityStorage = VisibilityStorage::Auto;
  // Auto: the clustered table from this many spheres on. Below it the per-pair table is
  // cheap (bench_scale: 5 CPU s, 1.7 MB per 1000 spheres at 3000 spheres on islandctf) and
  // exact; at 10 000 it is 57 CPU s and 5.2 MB per 1000 spheres, over the 3 MB goal.
  std::uint32_t clusteredFrom = 8000;
  // The clustered table's cluster side in Δx (bench_scale's best trade-off: 6).
  float clusterCells = 6.0f;

  std::uint64_t seed = 1;  // seed sphere and ray samples; same seed, same roadmap
  unsigned threads = 0;    // 0: all hardware threads; the result does not depend on it

  // PerPair or Clustered: the table a roadmap of `spheres` spheres gets.
  VisibilityStorage storageFor(std::size_t spheres) const {
    if (visibilityStorage != VisibilityStorage::Auto) return visibilityStorage;
    return spheres >= clusteredFrom ? VisibilityStorage::Clustered : VisibilityStorage::PerPair;
  }
  float effectiveMaxRadius() const { return maxRadius > 0.0f ? maxRadius : 4.0f * cellSize; }
  // A seed in no sphere (on a floor, in a cell that touches a wall) starts from the sphere
  // whose surface is nearest, if that surface lies within max(2·Δx, r_max) of it and in clear
  // view of it (SeedFill: not through the floor or the wall). Why 2·Δx:
  // a free point next to geometry lies in an occupied cell, but a free cell centre is
  // within about 1.7·Δx of it and every free cell centre lies in a sphere (r_min
  // permitting); a seed farther from every sphere lies in solid or outside the region.
  float seedReach() const { return std::max(2.0f * cellSize, effectiveMaxRadius()); }

  // Throws camctl::Error naming the first bad parameter (Δx ≤ 0, r_min > r_max, NaN, ...).
  void validate() const;

  // A first guess of Δx for about `spheres` spheres in `bounds`: the builder places about
  // one sphere per 20 grid cells, so N ≈ volume / (20 Δx³).
  static float roughCellSize(const Aabb& bounds, std::size_t spheres);

  bool operator==(const RoadmapSettings&) const;
};

}  // namespace camctl
