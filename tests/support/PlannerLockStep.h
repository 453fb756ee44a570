#pragma once
// Lock-step frames for tests of the dynamic planner (thesis ch. 3 §3.1) and the manipulators
// built on it: after each frame the loop waits until the planning thread has caught up with
// every request (camctl::DynamicPlanner::waitUntilIdle), so what the camera does never
// depends on how fast or how loaded the machine is. The deadline is generous: a planner
// that does not catch up within it is a failure with a message, never a silent pass.
#include <gtest/gtest.h>

#include <chrono>

#include "camctl/planning/DynamicPlanner.h"

namespace camctl_test {

inline constexpr std::chrono::seconds kPlannerDeadline{30};

// Success once `planner` has caught up (null: no planner built yet, nothing to wait for);
// a failure naming the planner's state after kPlannerDeadline. Use it with ASSERT_TRUE: once
// the test has a fatal failure it returns at once, so a frame loop that goes on (in a lambda)
// reports the stuck planner once instead of waiting again every frame.
inline ::testing::AssertionResult plannerCaughtUp(const camctl::DynamicPlanner* planner) {
  if (!planner || ::testing::Test::HasFatalFailure() || planner->waitUntilIdle(kPlannerDeadline))
    return ::testing::AssertionSuccess();
  const camctl::DynamicPlanner::Status status = planner->status();
  return ::testing::AssertionFailure()
         << "the planning thread did not catch up within " << kPlannerDeadline.count() << " s ("
         << status.plans << " searches finished, last error '" << status.error << "')";
}

}  // namespace camctl_test
