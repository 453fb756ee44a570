#pragma once
// Exact triangle–box overlap by the separating axis theorem (Akenine-Möller, "Fast 3D
// triangle-box overlap testing", 2001): the occupied cells of the roadmap grid
// (thesis ch. 3 §2.1, "grid cells that intersect scene geometry are marked as occupied").
#include <Eigen/Core>

namespace camctl {

// True if the triangle (a, b, c) and the closed axis-aligned box centre ± halfSize share a
// point (touching counts as overlapping).
bool triangleBoxOverlap(const Eigen::Vector3f& boxCenter, const Eigen::Vector3f& halfSize,
                        const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                        const Eigen::Vector3f& c);

}  // namespace camctl
