#include "camctl/planning/PathShrinker.h"

#include <algorithm>
#include <cmath>

namespace camctl {

Eigen::Vector3f PathShrinker::target(const PathPoint& point, const Eigen::Vector3f& previous,
                                     const Eigen::Vector3f& next) const {
  const Portal& portal = _planner.freeRoadmap().portals()[point.portal];
  // Where the line x_{i−1}x_{i+1} crosses the portal's plane (Fig. 5a) …
  const Eigen::Vector3f direction = next - previous;
  const float along = portal.normal.dot(direction);
  Eigen::Vector3f q;
  if (std::abs(along) > 1e-9f * std::max(direction.norm(), 1e-9f)) {
    q = previous + direction * (portal.normal.dot(portal.center - previous) / along);
  } else {
    const Eigen::Vector3f middle = 0.5f * (previous + next);
    q = middle - portal.normal * portal.normal.dot(middle - portal.center);
  }
  // … clamped into the circle, a margin inside its rim.
  const Eigen::Vector3f offset = q - portal.center;
  const float limit = portal.radius * (1.0f - _planner.settings().margin);
  const float r = offset.norm();
  return r > limit ? Eigen::Vector3f(portal.center + offset * (limit / r)) : q;
}

float PathShrinker::iterate(std::vector<PathPoint>& path) const {
  const auto isPortal = [&](std::size_t i) { return path[i].kind == PathPoint::Kind::Portal; };
  const auto& portals = _planner.freeRoadmap().portals();
  float largest = 0.0f;
  const auto move = [&](std::size_t i, const Eigen::Vector3f& to) {
    largest = std::max(largest, (to - path[i].position).norm());
    path[i].position = to;
  };
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    if (!isPortal(i)) continue;
    // Fig. 5b: two portal points that have converged update together from their outer
    // neighbours, so neither blocks the other.
    if (i + 2 < path.size() && isPortal(i + 1)) {
      const float epsilon =
          _planner.settings().mergeDistance *
          std::min(portals[path[i].portal].radius, portals[path[i + 1].portal].radius);
      if ((path[i].position - path[i + 1].position).norm() < epsilon) {
        const Eigen::Vector3f previous = path[i - 1].position, next = path[i + 2].position;
        move(i, target(path[i], previous, next));
        move(i + 1, target(path[i + 1], previous, next));
        ++i;
        continue;
      }
    }
    move(i, target(path[i], path[i - 1].position, path[i + 1].position));
  }
  return largest;
}

std::size_t PathShrinker::dropRedundant(std::vector<PathPoint>& path,
                                        std::span<const float> visibility) const {
  std::size_t dropped = 0;
  const auto exact = [&](std::uint32_t s) {
    return visibility[s] <= 0.0f || visibility[s] >= 1.0f;
  };
  for (std::size_t i = 1; i + 1 < path.size();) {
    const PathPoint& p = path[i];
    const std::uint32_t before = path[i - 1].sphere, after = p.sphere;
    const bool sameExactVisibility = p.kind == PathPoint::Kind::Portal && exact(before) &&
                                     exact(after) && visibility[before] == visibility[after];
    if (sameExactVisibility && segmentInside(path[i - 1].position, path[i + 1].position)) {
      path.erase(path.begin() + static_cast<std::ptrdiff_t>(i));
      ++dropped;
    } else {
      ++i;
    }
  }
  return dropped;
}

bool PathShrinker::segmentInside(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const {
  if (_occluders && !_occluders->clear(a, b)) return false;
  const Roadmap& free = _planner.freeRoadmap();
  const Eigen::Vector3f d = b - a;
  const float length = d.norm();
  // The spheres met along the segment, sampled finer than the smallest one at its ends.
  std::vector<std::uint32_t> spheres;
  const auto gather = [&](const Eigen::Vector3f& p) {
    for (const std::uint32_t s : free.containingSpheres(p))
      if (_planner.usable(s)) spheres.push_back(s);
  };
  gather(a);
  gather(b);
  if (spheres.empty()) return false;
  float smallest = free.spheres()[spheres[0]].radius;
  for (const std::uint32_t s : spheres) smallest = std::min(smallest, free.spheres()[s].radius);
  const int steps = std::min(512, static_cast<int>(std::ceil(length / (0.25f * smallest))));
  for (int k = 1; k < steps; ++k) gather(a + d * (static_cast<float>(k) / steps));
  std::sort(spheres.begin(), spheres.end());
  spheres.erase(std::unique(spheres.begin(), spheres.end()), spheres.end());
  if (length <= 0.0f) return true;
  // The parameter intervals inside each sphere must cover [0, 1].
  std::vector<std::pair<float, float>> intervals;
  const Eigen::Vector3f u = d / length;
  for (const std::uint32_t s : spheres) {
    const Sphere& sphere = free.spheres()[s];
    const Eigen::Vector3f oc = sphere.center - a;
    const float along = oc.dot(u);
    const float h2 = sphere.radius * sphere.radius - (oc.squaredNorm() - along * along);
    if (h2 <= 0.0f) continue;
    const float h = std::sqrt(h2);
    intervals.push_back({(along - h) / length, (along + h) / length});
  }
  std::sort(intervals.begin(), intervals.end());
  float reached = 0.0f;
  for (const auto& [lo, hi] : intervals) {
    if (lo > reached) return false;
    reached = std::max(reached, hi);
    if (reached >= 1.0f) return true;
  }
  return reached >= 1.0f;
}

}  // namespace camctl
