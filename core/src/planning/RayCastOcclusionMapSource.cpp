#include "camctl/planning/RayCastOcclusionMapSource.h"

#include <algorithm>

namespace camctl {

OcclusionMap::Pixel RayCastOcclusionMapSource::classify(const OcclusionMapView& view, int x,
                                                        int y) const {
  const Eigen::Vector3f direction = view.direction(x + 0.5f, y + 0.5f);
  const auto chord = view.chord(direction);
  if (!chord) return OcclusionMap::Outside;
  // The segment from the focus to where the ray enters the (geometry-free) sphere.
  for (const Sphere& o : _occluders) {
    const float t = std::clamp((o.center - view.eye).dot(direction), 0.0f, (*chord)[0]);
    if ((view.eye + t * direction - o.center).norm() <= o.radius) return OcclusionMap::Hidden;
  }
  return _estimator.blocked(view.eye, view.eye + direction * (*chord)[0]) ? OcclusionMap::Hidden
                                                                          : OcclusionMap::Visible;
}

OcclusionMap RayCastOcclusionMapSource::render(const OcclusionMapView& view) {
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
