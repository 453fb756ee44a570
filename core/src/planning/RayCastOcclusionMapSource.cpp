#include "camctl/planning/RayCastOcclusionMapSource.h"

#include <algorithm>

namespace camctl {

RayCastOcclusionMapSource::RayCastOcclusionMapSource(const CollisionScene& scene,
                                                     const OccupancyGrid* grid)
    : _estimator(scene, grid) {
  if (grid && grid->cellCount() > 0 && grid->hasTriangleLists())
    _rasterizer.emplace(scene.triangles(), *grid);
}

OcclusionMap::Pixel RayCastOcclusionMapSource::classify(const OcclusionMapView& view, int x,
                                                        int y) const {
  const Eigen::Vector3f direction = view.direction(x + 0.5f, y + 0.5f);
  const auto chord = view.chord(direction);
  if (!chord) return OcclusionMap::Outside;
  // The segment from the focus to where the ray enters the (geometry-free) sphere.
  const Eigen::Vector3f entry = view.eye + direction * (*chord)[0];
  return occluded(view.eye, entry) || _estimator.blocked(view.eye, entry) ? OcclusionMap::Hidden
                                                                          : OcclusionMap::Visible;
}

bool RayCastOcclusionMapSource::occluded(const Eigen::Vector3f& eye,
                                         const Eigen::Vector3f& entry) const {
  return std::any_of(_occluders.begin(), _occluders.end(),
                     [&](const Occluder& o) { return o.blocks(eye, entry); });
}

// Every pixel exactly: the rasterizer decides the static scene for the pixels it can, the
// rest (segments leaving a grid that lacks geometry) are cast one by one, and the moving
// occluders' exact shapes are tested on the pixels the scene leaves visible.
OcclusionMap RayCastOcclusionMapSource::rasterized(const OcclusionMapView& view) {
  OcclusionMap map(view);
  const int n = view.size;
  const std::size_t count = static_cast<std::size_t>(n) * n;
  _ends.resize(count);
  _active.assign(count, 0);
  _hits.resize(count);
  // The sphere's outline is the circle inscribed in the map (the frustum is the tangent
  // cone): pixel centres clearly outside it miss the sphere without a test.
  const float half = 0.5f * static_cast<float>(n), outside = (half + 0.01f) * (half + 0.01f);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const float dx = x + 0.5f - half, dy = y + 0.5f - half;
      if (dx * dx + dy * dy > outside) continue;
      const Eigen::Vector3f direction = view.direction(x + 0.5f, y + 0.5f);
      if (const auto chord = view.chord(direction)) {
        const std::size_t i = static_cast<std::size_t>(y) * n + x;
        _ends[i] = view.eye + direction * (*chord)[0];
        _active[i] = 1;
      }
    }
  _rasterizer->rasterize(view, _ends, _active, _hits);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * n + x;
      OcclusionMap::Pixel p = OcclusionMap::Outside;
      if (_hits[i] == OcclusionMapRasterizer::Hit)
        p = OcclusionMap::Hidden;
      else if (_hits[i] == OcclusionMapRasterizer::Undecided)
        p = classify(view, x, y);
      else if (_active[i])
        p = occluded(view.eye, _ends[i]) ? OcclusionMap::Hidden : OcclusionMap::Visible;
      map.set(x, y, p);
    }
  return map;
}

OcclusionMap RayCastOcclusionMapSource::render(const OcclusionMapView& view) {
  if (_rasterizer) return rasterized(view);
  OcclusionMap map(view);
  const int n = view.size;
  if (_blockSize <= 1) {
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) map.set(x, y, classify(view, x, y));
    return map;
  }
  // Rays on a lattice every `_blockSize` pixels; a block whose four lattice corners agree
  // takes their value, any other block is cast pixel by pixel.
  const int b = _blockSize;
  const int cells = (n + b - 1) / b;
  std::vector<OcclusionMap::Pixel> lattice(static_cast<std::size_t>(cells + 1) * (cells + 1));
  const auto corner = [&](int i, int j) -> OcclusionMap::Pixel& {
    return lattice[static_cast<std::size_t>(j) * (cells + 1) + i];
  };
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i)
      corner(i, j) = classify(view, std::min(i * b, n - 1), std::min(j * b, n - 1));
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      const OcclusionMap::Pixel p = corner(i, j);
      const bool uniform =
          p == corner(i + 1, j) && p == corner(i, j + 1) && p == corner(i + 1, j + 1);
      for (int y = j * b; y < std::min(n, (j + 1) * b); ++y)
        for (int x = i * b; x < std::min(n, (i + 1) * b); ++x) {
          // A lattice pixel (a block's first, or the clamped last row/column) is known.
          const int li = x % b == 0 ? x / b : x == n - 1 ? cells : -1;
          const int lj = y % b == 0 ? y / b : y == n - 1 ? cells : -1;
          map.set(x, y, uniform ? p : li >= 0 && lj >= 0 ? corner(li, lj) : classify(view, x, y));
        }
    }
  return map;
}

}  // namespace camctl
