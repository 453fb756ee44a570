#pragma once
// Lock-step frames for the scenario runs (CrossingSpec::lockStep, DashSpec::lockStep): after
// each frame the run waits until the dynamic planner has caught up with every request
// (DynamicPlanner::waitUntilIdle), so the tests' outcome never depends on the machine's
// load. The benchmarks pace in real time instead (the planner runs while the camera moves).
#include <chrono>
#include <string>

#include "camctl/planning/DynamicPlanner.h"

namespace camctl::scenarios {

inline constexpr std::chrono::seconds kLockStepDeadline{30};

// Empty once `planner` (null: none built yet) has caught up; an error message naming
// `frame` if it has not within kLockStepDeadline.
std::string catchUp(const DynamicPlanner* planner, int frame);

}  // namespace camctl::scenarios
