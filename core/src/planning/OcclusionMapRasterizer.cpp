#include "camctl/planning/OcclusionMapRasterizer.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace camctl {

namespace {

// The barycentric and segment-parameter tolerance of OccupancyGrid::anyHit, so both agree.
constexpr float kEdge = 1e-6f;
// Pixels a projected triangle's bounds are grown by (covers the tolerance above).
constexpr float kPixelMargin = 0.05f;

// floor() and ceil() to int for pixel bounds, clamped far outside any map (std::floor is a
// library call without SSE4.1).
int floorToInt(float v) {
  v = std::clamp(v, -1e6f, 1e6f);
  const int i = static_cast<int>(v);
  return i - (static_cast<float>(i) > v ? 1 : 0);
}
int ceilToInt(float v) {
  return -floorToInt(-v);
}

}  // namespace

OcclusionMapRasterizer::OcclusionMapRasterizer(const TriangleSoup& triangles,
                                               const OccupancyGrid& grid)
    : _triangles(triangles), _grid(grid), _stamp(triangles.triangleCount(), 0) {}

void OcclusionMapRasterizer::rasterize(const OcclusionMapView& view,
                                       std::span<const Eigen::Vector3f> ends,
                                       std::span<const std::uint8_t> active,
                                       std::span<std::uint8_t> result) {
  const std::size_t count = static_cast<std::size_t>(view.size) * view.size;
  _segments.resize(count);
  _open.assign(count, 0);
  _rowOpen.assign(static_cast<std::size_t>(view.size), 0);
  // A segment inside the grid box can only meet triangle parts inside it, which the cells
  // hold; outside it only a grid holding all geometry can tell.
  Aabb box = _grid.box();
  const Eigen::Vector3f pad =
      Eigen::Vector3f::Constant(OccupancyGrid::kDilation * _grid.cellSize());
  box.min += pad, box.max -= pad;
  const bool everywhere = _grid.containsAllGeometry();
  const bool eyeInside = box.contains(view.eye);
  float depth = 0.0f;
  bool any = false;
  for (std::size_t i = 0; i < count; ++i) {
    result[i] = Clear;
    if (!active[i]) continue;
    if (!everywhere && !(eyeInside && box.contains(ends[i]))) {
      result[i] = Undecided;
      continue;
    }
    _segments[i] = ends[i] - view.eye;
    _open[i] = 1;
    ++_rowOpen[i / static_cast<std::size_t>(view.size)];
    depth = std::max(depth, _segments[i].dot(view.forward));
    any = true;
  }
  if (!any) return;
  _depth = depth;
  gather(view, depth);
  for (const std::uint32_t t : _candidates) test(view, t, result);
}

// The triangles of the occupied cells meeting the view pyramid up to `depth` along the
// axis: slab by slab, the cells of each slab's bounding box (the slab is the convex hull
// of its eight corners). Slabs grow with their cross-section so the boxes' overlap with
// their neighbours stays small.
void OcclusionMapRasterizer::gather(const OcclusionMapView& view, float depth) {
  if (++_call == 0) {
    std::fill(_stamp.begin(), _stamp.end(), 0u);
    _call = 1;
  }
  _candidates.clear();
  const float cell = _grid.cellSize();
  const float pad = 4.0f * OccupancyGrid::kDilation * cell;
  const float spread = view.tanHalfAngle * std::numbers::sqrt2_v<float>;
  for (float s0 = 0.0f; s0 < depth;) {
    const float s1 = std::min(depth, s0 + std::max(cell, 0.5f * spread * s0));
    Aabb slab;
    for (const float s : {s0, s1})
      for (const float a : {-1.0f, 1.0f})
        for (const float b : {-1.0f, 1.0f})
          slab.extend(view.eye +
                      s * (view.forward + view.tanHalfAngle * (a * view.right + b * view.up)));
    slab.min.array() -= pad;
    slab.max.array() += pad;
    Eigen::Vector3i lo, hi;
    if (_grid.cellRange(slab, lo, hi))
      for (int z = lo.z(); z <= hi.z(); ++z)
        for (int y = lo.y(); y <= hi.y(); ++y)
          for (int x = lo.x(); x <= hi.x(); ++x) {
            const std::size_t c = _grid.index(x, y, z);
            if (!_grid.occupied(c)) continue;
            for (const std::uint32_t t : _grid.trianglesIn(c))
              if (_stamp[t] != _call) {
                _stamp[t] = _call;
                _candidates.push_back(t);
              }
          }
    s0 = s1;
  }
}

// One triangle against the open pixels its projection covers (all pixels if it reaches
// behind the focus's image plane), with OccupancyGrid::anyHit's Möller–Trumbore test.
void OcclusionMapRasterizer::test(const OcclusionMapView& view, std::uint32_t triangle,
                                  std::span<std::uint8_t> result) {
  const TriangleSoup::Triangle tri = _triangles.triangle(triangle);
  const int n = view.size;
  // View coordinates (right, up, forward) of the corners.
  Eigen::Vector3f c[3];
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3f d = tri[k] - view.eye;
    c[k] = {d.dot(view.right), d.dot(view.up), d.dot(view.forward)};
  }
  const float zMin = std::min({c[0].z(), c[1].z(), c[2].z()});
  const float zMax = std::max({c[0].z(), c[1].z(), c[2].z()});
  // Behind the focus, or beyond every segment's end.
  if (zMax < 0.0f || zMin > _depth * (1.0f + 1e-4f)) return;
  // Wholly beyond one side plane of the pyramid (a half-space through the focus).
  const float t = view.tanHalfAngle, eps = 1e-4f * view.sphere.radius;
  for (int axis = 0; axis < 2; ++axis)
    for (const float side : {-1.0f, 1.0f})
      if (side * c[0][axis] > t * c[0].z() + eps && side * c[1][axis] > t * c[1].z() + eps &&
          side * c[2][axis] > t * c[2].z() + eps)
        return;
  int x0 = 0, x1 = n - 1, y0 = 0, y1 = n - 1;
  // In front of the image plane: the pixels of the projection's bounds, and its edge
  // functions (each scaled to pixel distances) reject the pixels clearly outside it.
  bool edges = false;
  Eigen::Vector2f p[3];
  float edge[3][3] = {};  // a·x + b·y + c ≥ -margin inside, per edge
  float inverse[3] = {};  // 1 / a
  if (zMin > 1e-4f * view.sphere.radius) {
    // OcclusionMapView::project from the view coordinates.
    const float scale = 0.5f * static_cast<float>(n) / t, centre = 0.5f * static_cast<float>(n);
    Eigen::Vector2f lo = Eigen::Vector2f::Constant(std::numeric_limits<float>::infinity());
    Eigen::Vector2f hi = -lo;
    for (int k = 0; k < 3; ++k) {
      p[k] = Eigen::Vector2f(c[k].x() / c[k].z(), c[k].y() / c[k].z()) * scale +
             Eigen::Vector2f::Constant(centre);
      lo = lo.cwiseMin(p[k]), hi = hi.cwiseMax(p[k]);
    }
    // Pixel centres (x + 0.5) inside the projected bounds.
    x0 = std::max(x0, ceilToInt(lo.x() - 0.5f - kPixelMargin));
    x1 = std::min(x1, floorToInt(hi.x() - 0.5f + kPixelMargin));
    y0 = std::max(y0, ceilToInt(lo.y() - 0.5f - kPixelMargin));
    y1 = std::min(y1, floorToInt(hi.y() - 0.5f + kPixelMargin));
    if (x0 > x1 || y0 > y1) return;
    const float area =
        (p[1] - p[0]).x() * (p[2] - p[0]).y() - (p[1] - p[0]).y() * (p[2] - p[0]).x();
    edges = std::abs(area) > 1e-3f;
    for (int k = 0; edges && k < 3; ++k) {
      const Eigen::Vector2f a = p[k], b = p[(k + 1) % 3];
      const float length = (b - a).norm();
      const float sign = area > 0.0f ? 1.0f : -1.0f;
      // sign · cross(b − a, c − a) / |b − a|: the signed distance of c inside the edge.
      edge[k][0] = -sign * (b - a).y() / length;
      edge[k][1] = sign * (b - a).x() / length;
      edge[k][2] = -(edge[k][0] * a.x() + edge[k][1] * a.y()) + kPixelMargin;
      inverse[k] = edge[k][0] != 0.0f ? 1.0f / edge[k][0] : 0.0f;
    }
  }
  const Eigen::Vector3f e1 = tri[1] - tri[0], e2 = tri[2] - tri[0];
  const Eigen::Vector3f s = view.eye - tri[0];
  for (int y = y0; y <= y1; ++y) {
    if (_rowOpen[y] == 0) continue;
    // The row's span inside all three (margin-grown) edges: a·x + b·y + c ≥ 0.
    int from = x0, to = x1;
    if (edges) {
      const float cy = y + 0.5f;
      for (int k = 0; k < 3; ++k) {
        const float rest = edge[k][1] * cy + edge[k][2];
        if (edge[k][0] > 1e-6f)
          from = std::max(from, ceilToInt(-rest * inverse[k] - 0.5f));
        else if (edge[k][0] < -1e-6f)
          to = std::min(to, floorToInt(-rest * inverse[k] - 0.5f));
        else if (rest < 0.0f)
          to = -1;
      }
    }
    for (int x = from; x <= to; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * n + x;
      if (!_open[i]) continue;
      const Eigen::Vector3f& d = _segments[i];
      const float px = d.y() * e2.z() - d.z() * e2.y(), py = d.z() * e2.x() - d.x() * e2.z(),
                  pz = d.x() * e2.y() - d.y() * e2.x();
      const float det = e1.x() * px + e1.y() * py + e1.z() * pz;
      if (det == 0.0f) continue;
      const float invDet = 1.0f / det;
      const float u = (s.x() * px + s.y() * py + s.z() * pz) * invDet;
      if (u < -kEdge || u > 1.0f + kEdge) continue;
      const float qx = s.y() * e1.z() - s.z() * e1.y(), qy = s.z() * e1.x() - s.x() * e1.z(),
                  qz = s.x() * e1.y() - s.y() * e1.x();
      const float v = (d.x() * qx + d.y() * qy + d.z() * qz) * invDet;
      const float t = (e2.x() * qx + e2.y() * qy + e2.z() * qz) * invDet;
      if (v >= -kEdge && u + v <= 1.0f + kEdge && t >= -kEdge && t <= 1.0f + kEdge) {
        result[i] = Hit;
        _open[i] = 0;
        --_rowOpen[y];
      }
    }
  }
}

}  // namespace camctl
