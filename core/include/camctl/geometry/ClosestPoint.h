#pragma once
// Closest point on a triangle to a point (Ericson, Real-Time Collision Detection §5.1.5).
#include <Eigen/Core>

namespace camctl {

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace camctl
