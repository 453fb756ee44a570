#pragma once
// Occlusion maps triangle by triangle (thesis ch. 3 §2.2 "Path Refinement"): the CPU
// counterpart of rendering the map on the GPU. All of a map's pixel segments start at the
// focus, so instead of walking each one through the occupancy grid, the triangles of the
// occupied cells inside the view pyramid (focus → sphere) are gathered once and each is
// tested only against the pixels its projection covers — with the same exact segment test
// (Möller–Trumbore, same tolerance) the grid walk uses, so the map equals casting one ray
// per pixel. Pixels whose segment leaves a grid that does not hold all geometry are left
// to the caller (a ray caster that can ask Bullet).
#include <cstdint>
#include <span>
#include <vector>

#include "camctl/geometry/TriangleSoup.h"
#include "camctl/planning/OcclusionMap.h"
#include "camctl/planning/OccupancyGrid.h"

namespace camctl {

class OcclusionMapRasterizer {
 public:
  enum Result : std::uint8_t { Clear = 0, Hit = 1, Undecided = 2 };

  // `grid` must be built from `triangles` with triangle lists; both must outlive this.
  OcclusionMapRasterizer(const TriangleSoup& triangles, const OccupancyGrid& grid);

  // For each pixel i (row-major, view.size² entries) with `active[i]` the segment from
  // view.eye to `ends[i]` (on the pixel-centre ray): Hit if it touches a triangle,
  // Undecided if the grid cannot tell (it leaves a grid that does not hold all geometry),
  // else Clear (also for inactive pixels). Not thread-safe (it reuses its buffers).
  void rasterize(const OcclusionMapView& view, std::span<const Eigen::Vector3f> ends,
                 std::span<const std::uint8_t> active, std::span<std::uint8_t> result);

  // Triangles tested in the last call (for benchmarks).
  std::size_t candidates() const { return _candidates.size(); }

 private:
  void gather(const OcclusionMapView& view, float depth);
  void test(const OcclusionMapView& view, std::uint32_t triangle, std::span<std::uint8_t> result);

  const TriangleSoup& _triangles;
  const OccupancyGrid& _grid;
  std::vector<std::uint32_t> _stamp;  // per triangle: the call that last gathered it
  std::uint32_t _call = 0;
  std::vector<std::uint32_t> _candidates;
  // Per pixel: the segment vector (direction · length) and whether it may hit.
  std::vector<Eigen::Vector3f> _segments;
  std::vector<std::uint8_t> _open;
  std::vector<int> _rowOpen;  // open pixels per row
  float _depth = 0.0f;        // the deepest segment end along the view axis
};

}  // namespace camctl
