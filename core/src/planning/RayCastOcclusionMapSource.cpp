#include "camctl/planning/RayCastOcclusionMapSource.h"

#include <algorithm>

namespace camctl {

OcclusionMap RayCastOcclusionMapSource::render(const OcclusionMapView& view) {
  OcclusionMap map(view);
  for (int y = 0; y < view.size; ++y)
    for (int x = 0; x < view.size; ++x) {
      const Eigen::Vector3f direction = view.direction(x + 0.5f, y + 0.5f);
      const auto chord = view.chord(direction);
      if (!chord) continue;  // Outside
      // The segment from the focus to where the ray enters the (geometry-free) sphere.
      const Eigen::Vector3f entry = view.eye + direction * (*chord)[0];
      bool blocked = false;
      for (const Sphere& o : _occluders) {
        const float t = std::clamp((o.center - view.eye).dot(direction), 0.0f, (*chord)[0]);
        blocked |= (view.eye + t * direction - o.center).norm() <= o.radius;
      }
      blocked = blocked || _estimator.blocked(view.eye, entry);
      map.set(x, y, blocked ? OcclusionMap::Hidden : OcclusionMap::Visible);
    }
  return map;
}

}  // namespace camctl
