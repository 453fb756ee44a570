#pragma once
// A box that slides from `open` to `closed` between two times (thesis ch. 3 Fig. 17's
// door), axis-aligned.
#include <Eigen/Core>

#include "camctl/geometry/Shapes.h"
#include "camctl/planning/Occluder.h"

namespace camctl::scenarios {

struct Door {
  Eigen::Vector3f open = Eigen::Vector3f::Zero(), closed = Eigen::Vector3f::Zero();
  Eigen::Vector3f halfExtents = Eigen::Vector3f::Constant(0.5f);
  double closeFrom = 0.0, closeTo = 1.0;  // seconds

  Eigen::Vector3f center(double time) const;
  Sphere bound(double time, float margin = 0.0f) const;
  // The door as a box grown like BlockWorld::occluders().
  Occluder occluder(double time, float margin = 0.0f) const;
  float distance(const Eigen::Vector3f& p, double time) const;
  bool blocksRay(const Eigen::Vector3f& a, const Eigen::Vector3f& b, double time) const;
};

}  // namespace camctl::scenarios
