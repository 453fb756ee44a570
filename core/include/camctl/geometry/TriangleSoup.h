#pragma once
// An unindexed-in-spirit triangle list in world coordinates: the common input of the
// collision scene, the roadmap builder and the occlusion maps (DESIGN.md "geometry").
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "camctl/geometry/Aabb.h"

namespace camctl {

class TriangleSoup {
 public:
  using Triangle = std::array<Eigen::Vector3f, 3>;

  // Appends one triangle; degenerate (zero-area) or non-finite triangles are dropped
  // because they can neither be hit by a ray nor bound free space. Returns whether kept.
  bool addTriangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c);
  void append(const TriangleSoup& other);

  std::size_t triangleCount() const { return _indices.size(); }
  bool empty() const { return _indices.empty(); }
  Triangle triangle(std::size_t i) const;

  // Flat arrays in the layout Bullet's btTriangleIndexVertexArray expects.
  std::span<const Eigen::Vector3f> vertices() const { return _vertices; }
  std::span<const std::array<int, 3>> indices() const { return _indices; }

  const Aabb& bounds() const { return _bounds; }
  float area() const;

  // FNV-1a hash of the vertex coordinates in triangle order: identifies a scene in
  // roadmap files (same triangles in the same order <=> same fingerprint).
  std::uint64_t fingerprint() const;

 private:
  std::vector<Eigen::Vector3f> _vertices;
  std::vector<std::array<int, 3>> _indices;
  Aabb _bounds;
};

}  // namespace camctl
