#pragma once
#include <Eigen/Core>
#include <limits>

namespace camctl {

// Axis-aligned bounding box; empty until a point is added.
struct Aabb {
  Eigen::Vector3f min = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f max = Eigen::Vector3f::Constant(-std::numeric_limits<float>::infinity());

  bool empty() const { return (min.array() > max.array()).any(); }
  void extend(const Eigen::Vector3f& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void extend(const Aabb& b) {
    if (b.empty()) return;
    extend(b.min);
    extend(b.max);
  }
  Eigen::Vector3f center() const { return 0.5f * (min + max); }
  Eigen::Vector3f size() const { return empty() ? Eigen::Vector3f::Zero() : Eigen::Vector3f(max - min); }
  float diagonal() const { return size().norm(); }
  bool contains(const Eigen::Vector3f& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  // Distance from p to the box (0 inside).
  float distance(const Eigen::Vector3f& p) const {
    return (min - p).cwiseMax(p - max).cwiseMax(0.0f).norm();
  }
  // Distance from p to the box point farthest from it.
  float farthestDistance(const Eigen::Vector3f& p) const {
    return (p - min).cwiseAbs().cwiseMax((p - max).cwiseAbs()).norm();
  }
};

}  // namespace camctl
