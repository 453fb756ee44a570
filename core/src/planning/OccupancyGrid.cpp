#include "camctl/planning/OccupancyGrid.h"

#include <atomic>
#include <bit>
#include <cstring>
#include <string>

#include <Eigen/Geometry>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "camctl/Error.h"
#include "camctl/geometry/ParallelFor.h"
#include "camctl/planning/TriangleBoxOverlap.h"

namespace camctl {
namespace {

// Four floats / lane masks as one SSE register (GCC/Clang vector extensions; other targets
// get the same operations lane by lane).
using F4 = float __attribute__((vector_size(16)));
using I4 = std::int32_t __attribute__((vector_size(16)));

// Bit k set where lane k of a comparison result is true.
unsigned laneMask(I4 m) {
#if defined(__SSE2__)
  return static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(reinterpret_cast<__m128i>(m))));
#else
  return (m[0] ? 1u : 0u) | (m[1] ? 2u : 0u) | (m[2] ? 4u : 0u) | (m[3] ? 8u : 0u);
#endif
}

}  // namespace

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
    // Each cell's triangles, four to a block (padding lanes stay all zero: degenerate).
    grid._blockStart.assign(grid.cellCount() + 1, 0);
    for (std::size_t c = 0; c < grid.cellCount(); ++c)
      grid._blockStart[c + 1] =
          grid._blockStart[c] + (grid._cellStart[c + 1] - grid._cellStart[c] + 3) / 4;
    grid._blocks.assign(grid._blockStart.back(), TriangleBlock{});
    parallelFor(
        grid.cellCount(), threads,
        [&](std::size_t c) {
          for (std::uint32_t k = grid._cellStart[c]; k < grid._cellStart[c + 1]; ++k) {
            const std::uint32_t slot = k - grid._cellStart[c];
            TriangleBlock& block = grid._blocks[grid._blockStart[c] + slot / 4];
            const std::uint32_t lane = slot % 4;
            const TriangleSoup::Triangle tri = triangles.triangle(grid._cellTriangles[k]);
            const Eigen::Vector3f e1 = tri[1] - tri[0], e2 = tri[2] - tri[0];
            block.cx[lane] = tri[0].x();
            block.cy[lane] = tri[0].y();
            block.cz[lane] = tri[0].z();
            block.ax[lane] = e1.x();
            block.ay[lane] = e1.y();
            block.az[lane] = e1.z();
            block.bx[lane] = e2.x();
            block.by[lane] = e2.y();
            block.bz[lane] = e2.z();
          }
        },
        4096);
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
  // A hit point lies in a cell its triangle touches, and the walk visits every such cell
  // the segment crosses, front to back; each crossed occupied cell's triangles get an
  // exact Möller–Trumbore test against the whole segment, four at a time, with a small
  // barycentric tolerance so a segment through an edge shared by two triangles hits at
  // least one of them. (A triangle spanning several cells may be tested more than once;
  // reading its copy in each cell's block is cheaper than remembering it.)
  constexpr float kEdge = 1e-6f;
  const float dx = d.x(), dy = d.y(), dz = d.z();
  const float fx = from.x(), fy = from.y(), fz = from.z();
  const Traversal result = traverse(from, to, [&](std::size_t cell, float, float) {
    for (std::uint32_t k = _blockStart[cell]; k < _blockStart[cell + 1]; ++k) {
      const TriangleBlock& block = _blocks[k];
      F4 cx, cy, cz, ax, ay, az, bx, by, bz;
      std::memcpy(&cx, block.cx, sizeof cx);
      std::memcpy(&cy, block.cy, sizeof cy);
      std::memcpy(&cz, block.cz, sizeof cz);
      std::memcpy(&ax, block.ax, sizeof ax);
      std::memcpy(&ay, block.ay, sizeof ay);
      std::memcpy(&az, block.az, sizeof az);
      std::memcpy(&bx, block.bx, sizeof bx);
      std::memcpy(&by, block.by, sizeof by);
      std::memcpy(&bz, block.bz, sizeof bz);
      // p = d × e2, det = e1 · p (0: segment parallel to the plane, or a padding lane)
      const F4 px = dy * bz - dz * by, py = dz * bx - dx * bz, pz = dx * by - dy * bx;
      const F4 det = ax * px + ay * py + az * pz;
      const F4 invDet = 1.0f / det;
      const F4 sx = fx - cx, sy = fy - cy, sz = fz - cz;
      const F4 u = (sx * px + sy * py + sz * pz) * invDet;
      // q = s × e1
      const F4 qx = sy * az - sz * ay, qy = sz * ax - sx * az, qz = sx * ay - sy * ax;
      const F4 v = (dx * qx + dy * qy + dz * qz) * invDet;
      const F4 t = (bx * qx + by * qy + bz * qz) * invDet;
      const I4 hit = (det != 0.0f) & (u >= -kEdge) & (u <= 1.0f + kEdge) & (v >= -kEdge) &
                     (u + v <= 1.0f + kEdge) & (t >= -kEdge) & (t <= 1.0f + kEdge);
      if (laneMask(hit)) return true;
    }
    return false;
  });
  if (result == Traversal::Unbounded) return std::nullopt;
  return result == Traversal::Stopped;
}

std::size_t OccupancyGrid::memoryBytes() const {
  return _clearance.capacity() +
         4 * (_cellStart.capacity() + _cellTriangles.capacity() + _blockStart.capacity()) +
         sizeof(TriangleBlock) * _blocks.capacity();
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
