#pragma once
// The grid embedding of the roadmap (thesis ch. 3 §2.1): cells of spacing Δx covering a
// region, each marked occupied if a scene triangle touches it (exact triangle–box test).
// Because every triangle lies in occupied cells, a segment that crosses only free cells
// cannot hit the scene. The visibility precomputation walks segments through the grid,
// skipping empty space with a chessboard distance field, and tests only the triangles of
// the occupied cells it crosses (or hands those stretches to Bullet).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "camctl/geometry/Aabb.h"
#include "camctl/geometry/TriangleSoup.h"

namespace camctl {

class OccupancyGrid {
 public:
  // Grids larger than this many cells are refused with camctl::Error (choose a larger Δx).
  static constexpr std::size_t kMaxCells = std::size_t{1} << 26;
  // Cells are tested dilated by this fraction of Δx, so a triangle lying on a cell face
  // marks the cells on both sides and rounding in the walk cannot skip an occupied cell.
  static constexpr float kDilation = 1e-3f;

  OccupancyGrid() = default;

  // The smallest grid of whole cells centred on `region`; throws camctl::Error for a
  // non-positive Δx, an empty region or more than kMaxCells cells.
  static OccupancyGrid layout(const Aabb& region, float cellSize);
  // The resolution layout() would give, with the same checks, without allocating.
  static Eigen::Vector3i resolutionFor(const Aabb& region, float cellSize);
  // layout(), then marks the cells that `triangles` touch, on `threads` workers. With
  // `triangleLists`, also keeps per occupied cell the triangles touching it (for anyHit).
  static OccupancyGrid build(const TriangleSoup& triangles, const Aabb& region, float cellSize,
                             unsigned threads = 0, bool triangleLists = false);

  const Eigen::Vector3f& origin() const { return _origin; }  // min corner of cell (0, 0, 0)
  float cellSize() const { return _cellSize; }
  const Eigen::Vector3i& resolution() const { return _resolution; }
  std::size_t cellCount() const { return _clearance.size(); }
  Aabb box() const;

  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * _resolution.y() + y) * _resolution.x() + x;
  }
  std::size_t index(const Eigen::Vector3i& c) const { return index(c.x(), c.y(), c.z()); }
  Eigen::Vector3i cell(std::size_t index) const;
  Eigen::Vector3f cellCenter(const Eigen::Vector3i& c) const {
    return _origin + (c.cast<float>().array() + 0.5f).matrix() * _cellSize;
  }
  // The cell holding p, clamped to the grid.
  Eigen::Vector3i cellOf(const Eigen::Vector3f& p) const;
  // The cells overlapping `box` (clamped); false if the box misses the grid.
  bool cellRange(const Aabb& box, Eigen::Vector3i& lo, Eigen::Vector3i& hi) const;

  bool occupied(std::size_t index) const { return _clearance[index] == 0; }
  // Chessboard distance in cells to the nearest occupied cell (0: occupied), capped at 255.
  std::uint8_t clearance(std::size_t index) const { return _clearance[index]; }
  std::size_t occupiedCount() const;
  // True if every triangle given to build() lies inside the grid, so the space outside it
  // is free.
  bool containsAllGeometry() const { return _containsAllGeometry; }
  std::size_t memoryBytes() const;

  bool hasTriangleLists() const { return !_cellStart.empty(); }
  // Entries in all triangle lists (a triangle counts once per cell it touches).
  std::size_t triangleReferences() const { return _cellTriangles.size(); }
  // Indices (into the soup given to build()) of the triangles touching a cell; empty
  // without triangle lists.
  std::span<const std::uint32_t> trianglesIn(std::size_t cell) const;
  // Exact segment–triangle test over the occupied cells along the segment, front to back
  // (needs triangle lists). Nothing if the grid cannot decide: no lists, or the segment
  // leaves a grid that does not hold all geometry.
  std::optional<bool> anyHit(const Eigen::Vector3f& from, const Eigen::Vector3f& to) const;

  enum class Traversal {
    Free,       // the segment crosses no occupied cell (and no unknown space)
    Crossed,    // every occupied cell was reported and onCell returned false for all
    Stopped,    // onCell returned true
    Unbounded,  // the segment leaves a grid that does not hold all geometry: test it whole
  };
  // Walks the segment from `from` to `to` and calls onCell(cell, t0, t1) for each
  // occupied cell it crosses, front to back, with the parameters (in [0, 1] along the
  // segment) where it enters and leaves the cell; onCell returns true to stop.
  template <typename OnCell>
  Traversal traverse(const Eigen::Vector3f& from, const Eigen::Vector3f& to, OnCell&& onCell) const;

 private:
  void computeClearance(const std::vector<std::uint8_t>& occupied);

  Eigen::Vector3f _origin = Eigen::Vector3f::Zero();
  float _cellSize = 1.0f;
  Eigen::Vector3i _resolution = Eigen::Vector3i::Zero();
  std::vector<std::uint8_t> _clearance;  // per cell, see clearance()
  bool _containsAllGeometry = true;
  // Triangle lists: per cell an offset into _cellTriangles (cellCount + 1 entries), the
  // indices trianglesIn() returns.
  std::vector<std::uint32_t> _cellStart;
  std::vector<std::uint32_t> _cellTriangles;
  // The segment test of anyHit(): each cell's triangles again, as corner + two edges packed
  // four at a time in structure-of-arrays blocks, contiguous per cell, so the exact
  // Möller–Trumbore test runs on 4-wide vectors over memory read in order (no lookup of
  // each triangle elsewhere); a cell's last block is padded with degenerate triangles
  // (zero edges) that no segment hits.
  struct alignas(16) TriangleBlock {
    float cx[4], cy[4], cz[4];  // corner
    float ax[4], ay[4], az[4];  // edge 1
    float bx[4], by[4], bz[4];  // edge 2
  };
  std::vector<std::uint32_t> _blockStart;  // per cell an offset into _blocks (cellCount + 1)
  std::vector<TriangleBlock> _blocks;
};

template <typename OnCell>
OccupancyGrid::Traversal OccupancyGrid::traverse(const Eigen::Vector3f& from,
                                                 const Eigen::Vector3f& to, OnCell&& onCell) const {
  if (_clearance.empty() || !from.allFinite() || !to.allFinite()) return Traversal::Unbounded;
  // Grid coordinates (cell c spans [c, c + 1) on each axis), in double so that stepping
  // by a tiny nudge always makes progress.
  const double inv = 1.0 / _cellSize;
  double q0[3], dq[3], invDq[3];
  for (int k = 0; k < 3; ++k) {
    q0[k] = (static_cast<double>(from[k]) - _origin[k]) * inv;
    dq[k] = (static_cast<double>(to[k]) - from[k]) * inv;
    invDq[k] = dq[k] != 0.0 ? 1.0 / dq[k] : 0.0;
  }

  // Clip t ∈ [0, 1] to the grid box, slightly enlarged (slab method).
  double tEnter = 0.0, tExit = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double lo = -kDilation, hi = _resolution[k] + kDilation;
    if (dq[k] == 0.0) {
      if (q0[k] < lo || q0[k] > hi) tExit = -1.0;
      continue;
    }
    double t0 = (lo - q0[k]) * invDq[k], t1 = (hi - q0[k]) * invDq[k];
    if (t0 > t1) std::swap(t0, t1);
    tEnter = std::max(tEnter, t0);
    tExit = std::min(tExit, t1);
  }
  if (tEnter > tExit) return _containsAllGeometry ? Traversal::Free : Traversal::Unbounded;
  if (!_containsAllGeometry && (tEnter > 0.0 || tExit < 1.0)) return Traversal::Unbounded;

  // Cell by cell (Amanatides & Woo) near geometry, and empty-space skipping elsewhere: a
  // free cell with clearance k ≥ 2 lies in a free cube of 2k - 1 cells a side, so the walk
  // jumps to that cube's exit, landing a nudge past it (well inside the dilation, so
  // nothing is missed) and restarting the cell walk there.
  const double longest = std::max({std::abs(dq[0]), std::abs(dq[1]), std::abs(dq[2])});
  const double nudge = longest > 0.0 ? 1e-6 / longest : 1.0;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  int step[3];
  double tDelta[3];
  for (int k = 0; k < 3; ++k) {
    step[k] = dq[k] > 0.0 ? 1 : (dq[k] < 0.0 ? -1 : 0);
    tDelta[k] = dq[k] != 0.0 ? std::abs(invDq[k]) : kNever;
  }
  const std::ptrdiff_t stride[3] = {1, _resolution.x(),
                                    static_cast<std::ptrdiff_t>(_resolution.x()) * _resolution.y()};
  const int last[3] = {_resolution.x() - 1, _resolution.y() - 1, _resolution.z() - 1};
  const std::uint8_t* clearance = _clearance.data();
  bool anyOccupied = false;
  double t = tEnter;
  int c[3];
  double tMax[3];  // where the segment leaves the current cell along each axis
  std::ptrdiff_t cell = 0;
  // (Re)starts the cell walk at parameter t.
  auto locate = [&] {
    cell = 0;
    for (int k = 0; k < 3; ++k) {
      // Positions are ≥ -kDilation here, so truncation toward zero followed by the clamp
      // equals floor() (and avoids a libm call).
      c[k] = std::min(std::max(static_cast<int>(q0[k] + t * dq[k]), 0), last[k]);
      cell += c[k] * stride[k];
      tMax[k] = step[k] == 0 ? kNever : (c[k] + (step[k] > 0) - q0[k]) * invDq[k];
    }
  };
  locate();
  for (;;) {
    const int free = clearance[cell];
    if (free >= 2) {
      const double reach = free - 1;
      const double next = std::min(
          {tMax[0] + reach * tDelta[0], tMax[1] + reach * tDelta[1], tMax[2] + reach * tDelta[2]});
      if (next >= tExit) break;
      t = next + nudge;
      locate();
      continue;
    }
    const int k = tMax[0] < tMax[1] ? (tMax[0] < tMax[2] ? 0 : 2) : (tMax[1] < tMax[2] ? 1 : 2);
    // A cell clamped from the dilation margin outside the grid has its exit behind t:
    // the rest of the segment lies in that margin, which belongs to this boundary cell.
    const double leave = tMax[k] > t ? std::min(tMax[k], tExit) : tExit;
    if (free == 0) {
      anyOccupied = true;
      if (onCell(static_cast<std::size_t>(cell), static_cast<float>(t), static_cast<float>(leave)))
        return Traversal::Stopped;
    }
    if (leave >= tExit) break;
    c[k] += step[k];
    if (c[k] < 0 || c[k] > last[k]) break;
    cell += step[k] * stride[k];
    t = tMax[k];
    tMax[k] += tDelta[k];
  }
  return anyOccupied ? Traversal::Crossed : Traversal::Free;
}

}  // namespace camctl
