#include "camctl/planning/OcclusionMap.h"

#include <cmath>

#include <Eigen/Geometry>

namespace camctl {

std::optional<OcclusionMapView> OcclusionMapView::around(const Eigen::Vector3f& eye,
                                                         const Sphere& sphere, int size) {
  const Eigen::Vector3f toCenter = sphere.center - eye;
  const float distance = toCenter.norm();
  if (!(distance > sphere.radius * 1.0001f)) return std::nullopt;
  OcclusionMapView view;
  view.eye = eye;
  view.sphere = sphere;
  view.size = size;
  view.forward = toCenter / distance;
  // Any right/up pair: the map is only ever read through project() and direction().
  const Eigen::Vector3f helper =
      std::abs(view.forward.z()) < 0.9f ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitX();
  view.right = view.forward.cross(helper).normalized();
  view.up = view.right.cross(view.forward);
  // The cone tangent to the sphere: sin θ = r / d.
  const float sinHalf = sphere.radius / distance;
  view.tanHalfAngle = sinHalf / std::sqrt(1.0f - sinHalf * sinHalf);
  return view;
}

Eigen::Vector2f OcclusionMapView::project(const Eigen::Vector3f& p) const {
  const Eigen::Vector3f d = p - eye;
  const float depth = std::max(d.dot(forward), 1e-12f);
  const float scale = 0.5f * static_cast<float>(size) / tanHalfAngle;
  return {(d.dot(right) / depth) * scale + 0.5f * size, (d.dot(up) / depth) * scale + 0.5f * size};
}

Eigen::Vector3f OcclusionMapView::direction(float x, float y) const {
  const float sx = (2.0f * x / static_cast<float>(size) - 1.0f) * tanHalfAngle;
  const float sy = (2.0f * y / static_cast<float>(size) - 1.0f) * tanHalfAngle;
  return (forward + sx * right + sy * up).normalized();
}

std::optional<Eigen::Vector2f> OcclusionMapView::chord(const Eigen::Vector3f& direction) const {
  const Eigen::Vector3f oc = sphere.center - eye;
  const float along = oc.dot(direction);
  const float d2 = oc.squaredNorm() - along * along;
  const float r2 = sphere.radius * sphere.radius;
  if (d2 >= r2) return std::nullopt;
  const float half = std::sqrt(r2 - d2);
  return Eigen::Vector2f(along - half, along + half);
}

}  // namespace camctl
