#include "scenarios/Door.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Geometry>

#include "scenarios/GrownHalfExtents.h"

namespace camctl::scenarios {

Eigen::Vector3f Door::center(double time) const {
  const double k = std::clamp((time - closeFrom) / std::max(1e-9, closeTo - closeFrom), 0.0, 1.0);
  return open + static_cast<float>(k) * (closed - open);
}

Sphere Door::bound(double time, float margin) const {
  return {center(time), halfExtents.norm() + margin};
}

Occluder Door::occluder(double time, float margin) const {
  Eigen::Isometry3f p = Eigen::Isometry3f::Identity();
  p.translation() = center(time);
  return Occluder::box(grownHalfExtents(halfExtents, margin), p);
}

float Door::distance(const Eigen::Vector3f& p, double time) const {
  return ((p - center(time)).cwiseAbs() - halfExtents).cwiseMax(0.0f).norm();
}

bool Door::blocksRay(const Eigen::Vector3f& a, const Eigen::Vector3f& b, double time) const {
  // Slab test against the axis-aligned box.
  const Eigen::Vector3f lo = center(time) - halfExtents, hi = center(time) + halfExtents;
  float t0 = 0.0f, t1 = 1.0f;
  for (int k = 0; k < 3; ++k) {
    const float d = b[k] - a[k];
    if (std::abs(d) < 1e-9f) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    float u0 = (lo[k] - a[k]) / d, u1 = (hi[k] - a[k]) / d;
    if (u0 > u1) std::swap(u0, u1);
    t0 = std::max(t0, u0);
    t1 = std::min(t1, u1);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace camctl::scenarios
