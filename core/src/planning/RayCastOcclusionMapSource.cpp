#include "camctl/planning/RayCastOcclusionMapSource.h"

namespace camctl {

OcclusionMap RayCastOcclusionMapSource::render(const OcclusionMapView& view) {
  OcclusionMap map(view);
  for (int y = 0; y < view.size; ++y)
    for (int x = 0; x < view.size; ++x) {
      const Eigen::Vector3f direction = view.direction(x + 0.5f, y + 0.5f);
      const auto chord = view.chord(direction);
      if (!chord) continue;  // Outside
      // The segment from the focus to where the ray enters the (geometry-free) sphere.
      const bool blocked = _estimator.blocked(view.eye, view.eye + direction * (*chord)[0]);
      map.set(x, y, blocked ? OcclusionMap::Hidden : OcclusionMap::Visible);
    }
  return map;
}

}  // namespace camctl
