#pragma once
// The exact clearance of a camera from standing occluders (e.g. the U-shaped block of
// thesis ch. 3 Fig. 12).
#include <Eigen/Core>

#include "camctl/planning/Occluder.h"

namespace camctl::scenarios {

// Distance from p to an occluder's shape (0 inside): exact for spheres, boxes and compounds
// of them; the distance to the bounding sphere (a lower bound) for other shapes.
float shapeDistance(const Occluder& o, const Eigen::Vector3f& p);

}  // namespace camctl::scenarios
