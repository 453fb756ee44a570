#include "camctl/planning/OccupancyGrid.h"

#include <atomic>
#include <string>

#include <Eigen/Geometry>

#include "camctl/Error.h"
#include "camctl/geometry/ParallelFor.h"
#include "camctl/planning/TriangleBoxOverlap.h"

namespace camctl {

Eigen::Vector3i OccupancyGrid::resolutionFor(const Aabb& region, float cellSize) {
  if (!(cellSize > 0.0f) || !std::isfinite(cellSize))
    throw Error("roadmap grid: the cell size must be a positive number");
  if (region.empty() || !region.min.allFinite() || !region.max.allFinite())
    throw Error("roadmap grid: the region to embed is empty");
  Eigen::Vector3i resolution;
  double cells = 1.0;
  for (int k = 0; k < 3; ++k) {
    // Whole cells covering the extent; the small tolerance keeps an exact multiple of Δx
    // from growing by a cell through rounding.
    const double extent = static_cast<double>(region.max[k]) - region.min[k];
    const double count = std::max(1.0, std::ceil(extent / cellSize - 1e-4));
    cells *= count;
    if (cells > static_cast<double>(kMaxCells))
      throw Error("roadmap grid: Δx = " + std::to_string(cellSize) + " gives more than " +
                  std::to_string(kMaxCells) + " cells for a region of " +
                  std::to_string(region.size().x()) + " x " + std::to_string(region.size().y()) +
                  " x " + std::to_string(region.size().z()) + "; choose a larger cell size");
    resolution[k] = static_cast<int>(count);
  }
  return resolution;
}

OccupancyGrid OccupancyGrid::layout(const Aabb& region, float cellSize) {
  OccupancyGrid grid;
  grid._resolution = resolutionFor(region, cellSize);
  grid._cellSize = cellSize;
  grid._origin = region.center() - 0.5f * cellSize * grid._resolution.cast<float>();
  grid._clearance.assign(static_cast<std::size_t>(grid._resolution.cast<std::int64_t>().prod()),
                         255);
  return grid;
}

OccupancyGrid OccupancyGrid::build(const TriangleSoup& triangles, const Aabb& region,
                                   float cellSize, unsigned threads, bool triangleLists) {
  OccupancyGrid grid = layout(region, cellSize);
  const Eigen::Vector3f half = Eigen::Vector3f::Constant(cellSize * (0.5f + kDilation));
  const float inv = 1.0f / cellSize;
  std::atomic<bool> outside{false};
  std::vector<std::uint8_t> marks(grid.cellCount(), 0);
  std::vector<std::vector<std::uint32_t>> cellsOf(triangleLists ? triangles.triangleCount() : 0);
  parallelFor(
      triangles.triangleCount(), threads,
      [&](std::size_t t) {
        const TriangleSoup::Triangle tri = triangles.triangle(t);
        Aabb box;
        for (const Eigen::Vector3f& v : tri) box.extend(v);
        Eigen::Vector3i lo, hi;
        for (int k = 0; k < 3; ++k) {
          const float a = (box.min[k] - grid._origin[k]) * inv - kDilation;
          const float b = (box.max[k] - grid._origin[k]) * inv + kDilation;
          // Inside: within the grid box grown by half the dilation (traverse() clips
          // segments to the box grown by the whole dilation).
          if (a < -1.5f * kDilation ||
              b > static_cast<float>(grid._resolution[k]) + 1.5f * kDilation)
            outside.store(true, std::memory_order_relaxed);
          const float last = static_cast<float>(grid._resolution[k] - 1);
          if (b < 0.0f || std::floor(a) > last) return;
          lo[k] = static_cast<int>(std::floor(std::max(a, 0.0f)));
          hi[k] = static_cast<int>(std::min(std::floor(b), last));
        }
        for (int z = lo.z(); z <= hi.z(); ++z)
          for (int y = lo.y(); y <= hi.y(); ++y)
            for (int x = lo.x(); x <= hi.x(); ++x) {
              const std::size_t i = grid.index(x, y, z);
              std::atomic_ref<std::uint8_t> cell(marks[i]);
              // Without lists a cell marked by another triangle needs no second test.
              if (!triangleLists && cell.load(std::memory_order_relaxed)) continue;
              if (!triangleBoxOverlap(grid.cellCenter({x, y, z}), half, tri[0], tri[1], tri[2]))
                continue;
              cell.store(1, std::memory_order_relaxed);
              if (triangleLists) cellsOf[t].push_back(static_cast<std::uint32_t>(i));
            }
      },
      64);
  grid._containsAllGeometry = !outside.load();
  grid.computeClearance(marks);
  if (triangleLists) {
    // Per-cell lists in triangle order (deterministic whatever the thread count).
    std::size_t total = 0;
    for (const auto& cells : cellsOf) total += cells.size();
    if (total >= std::numeric_limits<std::uint32_t>::max())
      throw Error("roadmap grid: too many triangle-cell pairs; choose a larger cell size");
    grid._cellStart.assign(grid.cellCount() + 1, 0);
    for (const auto& cells : cellsOf)
      for (const std::uint32_t c : cells) ++grid._cellStart[c + 1];
    for (std::size_t c = 0; c < grid.cellCount(); ++c) grid._cellStart[c + 1] += grid._cellStart[c];
    grid._cellTriangles.resize(total);
    std::vector<std::uint32_t> fill(grid._cellStart.begin(), grid._cellStart.end() - 1);
    for (std::size_t t = 0; t < cellsOf.size(); ++t)
      for (const std::uint32_t c : cellsOf[t])
        grid._cellTriangles[fill[c]++] = static_cast<std::uint32_t>(t);
    grid._triangles.resize(triangles.triangleCount());
    for (std::size_t t = 0; t < triangles.triangleCount(); ++t) {
      const TriangleSoup::Triangle tri = triangles.triangle(t);
      PackedTriangle& packed = grid._triangles[t];
      packed.corner = tri[0];
      packed.edge1 = tri[1] - tri[0];
      packed.edge2 = tri[2] - tri[0];
      packed.normal = packed.edge1.cross(packed.edge2);
      packed.offset = packed.normal.dot(packed.corner);
    }
  }
  return grid;
}

std::span<const std::uint32_t> OccupancyGrid::trianglesIn(std::size_t cell) const {
  if (_cellStart.empty() || cell >= cellCount()) return {};
  return std::span<const std::uint32_t>(_cellTriangles)
      .subspan(_cellStart[cell], _cellStart[cell + 1] - _cellStart[cell]);
}

std::optional<bool> OccupancyGrid::anyHit(const Eigen::Vector3f& from,
                                          const Eigen::Vector3f& to) const {
  if (_cellStart.empty()) return std::nullopt;
  const Eigen::Vector3f d = to - from;
  const float length = d.norm();
  // A hit point lies in a cell its triangle touches, and the walk visits every such cell
  // the segment crosses; so in each cell only the stretch [t0, t1] of the segment inside
  // it (padded by the dilation) needs the plane test, which rejects almost every
  // triangle. Survivors get an exact Möller–Trumbore test against the whole segment, with
  // a small barycentric tolerance so a segment through an edge shared by two triangles
  // hits at least one of them.
  const float pad = length > 0.0f ? 2.0f * kDilation * _cellSize / length : 1.0f;
  constexpr float kEdge = 1e-6f;
  auto crossesPlane = [&](const PackedTriangle& tri, float t0, float t1) {
    const float side = tri.normal.dot(from) - tri.offset;  // side(t) = side + t·slope
    const float slope = tri.normal.dot(d);
    const float s0 = side + (t0 - pad) * slope, s1 = side + (t1 + pad) * slope;
    return !((s0 > 0.0f && s1 > 0.0f) || (s0 < 0.0f && s1 < 0.0f));
  };
  auto hits = [&](const PackedTriangle& tri) {
    const Eigen::Vector3f p = d.cross(tri.edge2);
    const float det = tri.edge1.dot(p);
    if (det == 0.0f) return false;  // segment parallel to the triangle's plane
    const float invDet = 1.0f / det;
    const Eigen::Vector3f s = from - tri.corner;
    const float u = s.dot(p) * invDet;
    if (u < -kEdge || u > 1.0f + kEdge) return false;
    const Eigen::Vector3f q = s.cross(tri.edge1);
    const float v = d.dot(q) * invDet;
    if (v < -kEdge || u + v > 1.0f + kEdge) return false;
    const float t = tri.edge2.dot(q) * invDet;
    return t >= -kEdge && t <= 1.0f + kEdge;
  };
  // Triangles spanning several cells along the segment get the exact test once: a small
  // direct-mapped memory of the triangles already tested against the whole segment.
  std::uint32_t tested[32];
  std::fill(std::begin(tested), std::end(tested), std::numeric_limits<std::uint32_t>::max());
  const Traversal result = traverse(from, to, [&](std::size_t cell, float t0, float t1) {
    for (std::uint32_t k = _cellStart[cell]; k < _cellStart[cell + 1]; ++k) {
      const std::uint32_t t = _cellTriangles[k];
      const PackedTriangle& tri = _triangles[t];
      if (!crossesPlane(tri, t0, t1)) continue;
      std::uint32_t& slot = tested[t & 31u];
      if (slot == t) continue;
      slot = t;
      if (hits(tri)) return true;
    }
    return false;
  });
  if (result == Traversal::Unbounded) return std::nullopt;
  return result == Traversal::Stopped;
}

std::size_t OccupancyGrid::memoryBytes() const {
  return _clearance.capacity() + 4 * (_cellStart.capacity() + _cellTriangles.capacity()) +
         sizeof(PackedTriangle) * _triangles.capacity();
}

void OccupancyGrid::computeClearance(const std::vector<std::uint8_t>& occupied) {
  // Chessboard distance transform: two raster passes over the 26-neighbourhood (forward
  // with the 13 neighbours already visited, backward with the other 13) are exact for
  // the L∞ metric with unit steps.
  const int nx = _resolution.x(), ny = _resolution.y(), nz = _resolution.z();
  std::vector<std::uint8_t>& d = _clearance;
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = occupied[i] ? 0 : 255;
  auto relax = [&](int x, int y, int z, int sign) {
    std::uint8_t& here = d[index(x, y, z)];
    if (here == 0) return;
    int best = here;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          // Neighbours before (sign -1) or after (sign +1) the cell in raster order.
          const int order = dz != 0 ? dz : (dy != 0 ? dy : dx);
          if (order != sign) continue;
          const int X = x + dx, Y = y + dy, Z = z + dz;
          if (X < 0 || Y < 0 || Z < 0 || X >= nx || Y >= ny || Z >= nz) continue;
          best = std::min(best, d[index(X, Y, Z)] + 1);
        }
    here = static_cast<std::uint8_t>(std::min(best, 255));
  };
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) relax(x, y, z, -1);
  for (int z = nz - 1; z >= 0; --z)
    for (int y = ny - 1; y >= 0; --y)
      for (int x = nx - 1; x >= 0; --x) relax(x, y, z, +1);
}

Aabb OccupancyGrid::box() const {
  Aabb b;
  b.extend(_origin);
  b.extend(_origin + _cellSize * _resolution.cast<float>());
  return b;
}

Eigen::Vector3i OccupancyGrid::cell(std::size_t index) const {
  const std::size_t nx = static_cast<std::size_t>(_resolution.x());
  const std::size_t ny = static_cast<std::size_t>(_resolution.y());
  return {static_cast<int>(index % nx), static_cast<int>((index / nx) % ny),
          static_cast<int>(index / (nx * ny))};
}

Eigen::Vector3i OccupancyGrid::cellOf(const Eigen::Vector3f& p) const {
  Eigen::Vector3i c;
  for (int k = 0; k < 3; ++k)
    c[k] = static_cast<int>(std::clamp(std::floor((p[k] - _origin[k]) / _cellSize), 0.0f,
                                       static_cast<float>(std::max(0, _resolution[k] - 1))));
  return c;
}

bool OccupancyGrid::cellRange(const Aabb& box, Eigen::Vector3i& lo, Eigen::Vector3i& hi) const {
  if (box.empty() || _clearance.empty()) return false;
  for (int k = 0; k < 3; ++k) {
    const float a = std::floor((box.min[k] - _origin[k]) / _cellSize);
    const float b = std::floor((box.max[k] - _origin[k]) / _cellSize);
    if (b < 0.0f || a >= static_cast<float>(_resolution[k])) return false;
    lo[k] = static_cast<int>(std::max(a, 0.0f));
    hi[k] = static_cast<int>(std::min(b, static_cast<float>(_resolution[k] - 1)));
  }
  return true;
}

std::size_t OccupancyGrid::occupiedCount() const {
  return static_cast<std::size_t>(
      std::count(_clearance.begin(), _clearance.end(), std::uint8_t{0}));
}

}  // namespace camctl
