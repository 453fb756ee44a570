#pragma once
// Closest points to a point: on a triangle (Ericson, Real-Time Collision Detection §5.1.5)
// and on a segment (§5.1.2).
#include <Eigen/Core>

#include <algorithm>

namespace camctl {

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

// The point of segment [a, b] closest to p (a for a degenerate segment). Inline: the planner
// calls it per edge sample.
inline Eigen::Vector3f closestPointOnSegment(const Eigen::Vector3f& p, const Eigen::Vector3f& a,
                                             const Eigen::Vector3f& b) {
  const Eigen::Vector3f ab = b - a;
  const float len2 = ab.squaredNorm();
  const float t = len2 > 0.0f ? std::clamp((p - a).dot(ab) / len2, 0.0f, 1.0f) : 0.0f;
  return a + t * ab;
}

}  // namespace camctl
