#pragma once
// The scenario set-ups in the analytic halls (scenarios/Halls.h) that bench_dynamic and
// the scenario tests in tests/nodes/planning both run (thesis ch. 3 §4, Fig. 16–19).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "scenarios/CrossingScenario.h"

namespace camctl::scenarios {

// Fig. 17 in the divided hall: from north of the wall to south of it; the short way is
// round the west end (x < 6), where a door slides up out of the floor 0.2–0.6 s after the
// start.
CrossingSpec doorCrossing();

// Fig. 16 in the divided hall: `count` Bullet blocks south of the wall, the camera
// straight along the south side (α = 0) with the focus north of the wall.
CrossingSpec blockCrossing(int count, std::uint32_t seed);

// Fig. 18–19 in the platform hall: from the west platform down, east along the south
// side, up onto the east platform, round the wall's east end and west along the north
// side.
std::vector<Eigen::Vector3f> dashRoute();

}  // namespace camctl::scenarios
