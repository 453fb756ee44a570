#pragma once
// The two elements of the visibility-aware roadmap (thesis ch. 3 §2.1, Fig. 2): spheres
// that tessellate the free space, and portals, the circles where two spheres overlap.
#include <cstdint>
#include <optional>

#include <Eigen/Core>

namespace camctl {

struct Sphere {
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
  float radius = 0.0f;

  bool contains(const Eigen::Vector3f& p) const {
    return (p - center).squaredNorm() <= radius * radius;
  }
  bool operator==(const Sphere& o) const { return center == o.center && radius == o.radius; }
};

// The circle of overlap of two spheres: a node of the roadmap graph sits at its centre.
struct Portal {
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
  Eigen::Vector3f normal = Eigen::Vector3f::UnitX();  // unit, from spheres[0] to spheres[1]
  float radius = 0.0f;
  std::uint32_t spheres[2] = {0, 0};  // spheres[0] < spheres[1]
};

// The overlap circle of a and b (spheres left unset), or nothing if they do not overlap
// in a circle (apart, touching in a point, or one inside the other).
std::optional<Portal> overlapCircle(const Sphere& a, const Sphere& b);

}  // namespace camctl
