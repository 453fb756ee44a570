#include "camctl/planning/TriangleBoxOverlap.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>

namespace camctl {

bool triangleBoxOverlap(const Eigen::Vector3f& boxCenter, const Eigen::Vector3f& halfSize,
                        const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                        const Eigen::Vector3f& c) {
  // Work in box coordinates (box centred at the origin) and in double so that the 13 axis
  // projections do not lose the touching cases to rounding.
  const Eigen::Vector3d h = halfSize.cast<double>();
  const std::array<Eigen::Vector3d, 3> v = {(a - boxCenter).cast<double>(),
                                            (b - boxCenter).cast<double>(),
                                            (c - boxCenter).cast<double>()};

  // Axes 1–3: the box face normals, i.e. the triangle's bounding box against the box.
  for (int k = 0; k < 3; ++k) {
    const double lo = std::min({v[0][k], v[1][k], v[2][k]});
    const double hi = std::max({v[0][k], v[1][k], v[2][k]});
    if (lo > h[k] || hi < -h[k]) return false;
  }

  // Axes 4–12: cross products of the box axes with the triangle edges.
  const std::array<Eigen::Vector3d, 3> edges = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  for (const Eigen::Vector3d& e : edges) {
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d axis = Eigen::Vector3d::Zero();
      axis[k] = 1.0;
      axis = axis.cross(e);
      if (axis.squaredNorm() == 0.0) continue;  // edge parallel to the box axis
      const double p0 = axis.dot(v[0]), p1 = axis.dot(v[1]), p2 = axis.dot(v[2]);
      const double radius = h.dot(axis.cwiseAbs());
      if (std::min({p0, p1, p2}) > radius || std::max({p0, p1, p2}) < -radius) return false;
    }
  }

  // Axis 13: the triangle normal (plane against box).
  const Eigen::Vector3d normal = edges[0].cross(edges[1]);
  const double offset = normal.dot(v[0]);
  const double radius = h.dot(normal.cwiseAbs());
  return std::abs(offset) <= radius;
}

}  // namespace camctl
