#pragma once
// How the scenarios tell the planner about a box with a safety margin (thesis ch. 3 §3.2).
#include <Eigen/Core>

namespace camctl::scenarios {

// A box's half extents grown so that its bounding sphere grows by `margin`: by margin/√3
// per axis, which for a cube gives the bounding radius |h| + margin exactly (and at most
// that for other boxes).
Eigen::Vector3f grownHalfExtents(const Eigen::Vector3f& halfExtents, float margin);

}  // namespace camctl::scenarios
