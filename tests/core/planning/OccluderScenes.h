#pragma once
// The occluders of the tests: the U-shaped block of thesis ch. 3 Fig. 12.
#include <Eigen/Geometry>

#include "camctl/planning/Occluder.h"

namespace camctl::test {

// A U standing in the local y-z plane, 0.2 thick along x, open toward +z: two arms
// (|y| ∈ [0.3, 1.2], z ∈ [-1.2, 1.2]) on a base (z ∈ [-1.2, -0.8]). Seen along x, the gap
// between the arms (|y| < 0.3, z > -0.8) is open; the U's bounding sphere covers it.
inline Occluder uBlock(const Eigen::Isometry3f& pose = Eigen::Isometry3f::Identity()) {
  const auto at = [](float y, float z) {
    Eigen::Isometry3f p = Eigen::Isometry3f::Identity();
    p.translation() = Eigen::Vector3f(0, y, z);
    return p;
  };
  const Occluder parts[] = {Occluder::box({0.1f, 0.45f, 1.2f}, at(-0.75f, 0.0f)),
                            Occluder::box({0.1f, 0.45f, 1.2f}, at(0.75f, 0.0f)),
                            Occluder::box({0.1f, 1.2f, 0.2f}, at(0.0f, -1.0f))};
  return Occluder::compound(parts, pose);
}

inline Eigen::Isometry3f translation(const Eigen::Vector3f& t) {
  Eigen::Isometry3f p = Eigen::Isometry3f::Identity();
  p.translation() = t;
  return p;
}

}  // namespace camctl::test
