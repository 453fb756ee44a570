#include "camctl/planning/Sphere.h"

#include <cmath>

namespace camctl {

std::optional<Portal> overlapCircle(const Sphere& a, const Sphere& b) {
  // Intersection of |x - ca| = ra and |x - cb| = rb: the plane at distance
  // s = (d² + ra² - rb²) / 2d from ca along the axis, circle radius sqrt(ra² - s²).
  const Eigen::Vector3d ca = a.center.cast<double>(), cb = b.center.cast<double>();
  const double ra = a.radius, rb = b.radius;
  const Eigen::Vector3d axis = cb - ca;
  const double d = axis.norm();
  if (!(d > 0.0) || d >= ra + rb || d <= std::abs(ra - rb)) return std::nullopt;
  const double s = (d * d + ra * ra - rb * rb) / (2.0 * d);
  const double r2 = ra * ra - s * s;
  if (!(r2 > 0.0)) return std::nullopt;
  Portal portal;
  portal.normal = (axis / d).cast<float>();
  portal.center = (ca + axis * (s / d)).cast<float>();
  portal.radius = static_cast<float>(std::sqrt(r2));
  return portal;
}

}  // namespace camctl
