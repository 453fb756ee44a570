#include "scenarios/LockStep.h"

namespace camctl::scenarios {

std::string catchUp(const DynamicPlanner* planner, int frame) {
  if (!planner || planner->waitUntilIdle(kLockStepDeadline)) return {};
  return "the planner did not catch up with frame " + std::to_string(frame) + " within " +
         std::to_string(kLockStepDeadline.count()) + " s";
}

}  // namespace camctl::scenarios
