#include "scenarios/GrownHalfExtents.h"

#include <cmath>

namespace camctl::scenarios {

Eigen::Vector3f grownHalfExtents(const Eigen::Vector3f& halfExtents, float margin) {
  return halfExtents + Eigen::Vector3f::Constant(margin / std::sqrt(3.0f));
}

}  // namespace camctl::scenarios
