// Dynamic planning (thesis ch. 3 §3.1, Fig. 7) in the divided hall: a camera flown frame by
// frame while the planning thread replans for moving targets and occluders.
#include "camctl/planning/DynamicPlanner.h"

#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "PlanningScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/RoadmapBuilder.h"

using namespace camctl;
using Eigen::Vector3f;
using namespace std::chrono_literals;

namespace {

std::shared_ptr<const Roadmap> hall() {
  return test::hallRoadmap();
}

DynamicPlanner::Settings speed(float v) {
  DynamicPlanner::Settings s;
  s.maxSpeed = v;
  return s;
}

}  // namespace

TEST(DynamicPlanner, FliesTheInitialPathToTheEnd) {
  DynamicPlanner planner(hall(), PlannerSettings{}, nullptr, speed(5));
  const Vector3f start(2, 4, 2), end(22, 4, 2), focus(12, 10, 2);
  EXPECT_EQ(planner.advance(1.0f), Vector3f::Zero()) << "not started: stays put";
  planner.start(start, end, focus);
  ASSERT_TRUE(planner.waitForPlans(1, 10s));
  Vector3f previous = planner.advance(0.0f);
  EXPECT_LT((previous - start).norm(), 1e-4f);
  for (int frame = 0; frame < 2000 && !planner.status().arrived; ++frame) {
    const Vector3f p = planner.advance(0.1f);
    // Arc length is tabulated per piece: steps are exact to a fraction of a percent.
    EXPECT_LE((p - previous).norm(), 0.1f * 1.01f);
    EXPECT_TRUE(planner.planner().inside(p)) << p.transpose();
    previous = p;
  }
  EXPECT_TRUE(planner.status().arrived);
  EXPECT_LT((previous - end).norm(), 1e-3f);
  EXPECT_EQ(planner.status().switches, 0u);
}

TEST(DynamicPlanner, SwitchesSmoothlyToPathsForMovedTargets) {
  DynamicPlanner planner(hall(), PlannerSettings{}, nullptr, speed(5));
  planner.start({2, 4, 2}, {22, 4, 2}, {12, 10, 2});
  ASSERT_TRUE(planner.waitForPlans(1, 10s));
  Vector3f previous = planner.advance(0.0f);
  const Vector3f newEnd(20, 10, 2.5f);
  for (int frame = 0; frame < 4000 && !planner.status().arrived; ++frame) {
    if (frame == 20) planner.setTargets(newEnd, {4, 10, 2});
    // The camera runs ahead while the thread plans; give it time to finish a search.
    if (frame == 21) {
      ASSERT_TRUE(planner.waitForPlans(2, 10s));
    }
    const Vector3f p = planner.advance(0.05f);
    // No jumps: the new path starts where the old one reached the switch point.
    EXPECT_LE((p - previous).norm(), 0.05f * 1.01f) << "frame " << frame;
    EXPECT_TRUE(planner.planner().inside(p)) << p.transpose();
    previous = p;
  }
  const DynamicPlanner::Status status = planner.status();
  EXPECT_TRUE(status.arrived);
  EXPECT_GE(status.switches + status.late, 1u);
  EXPECT_LT((previous - newEnd).norm(), 1e-3f);
  EXPECT_TRUE(status.error.empty()) << status.error;
}

TEST(DynamicPlanner, ReplansAroundNewOccluders) {
  PlannerSettings settings;
  settings.alpha = 0.0f;  // straight south of the wall unless blocked
  DynamicPlanner planner(hall(), settings, nullptr, speed(5));
  planner.start({2, 4, 2}, {22, 4, 2}, {12, 10, 2});
  ASSERT_TRUE(planner.waitForPlans(1, 10s));
  const Sphere ball{{12, 4, 2}, 1.5f};
  planner.setOccluders({ball});
  ASSERT_TRUE(planner.waitForPlans(2, 10s));
  for (int frame = 0; frame < 4000 && !planner.status().arrived; ++frame) {
    const Vector3f p = planner.advance(0.05f);
    EXPECT_GT((p - ball.center).norm(), ball.radius) << p.transpose();
  }
  EXPECT_TRUE(planner.status().arrived);
}

TEST(DynamicPlanner, BadInputAndShutdownWhilePlanning) {
  EXPECT_THROW(DynamicPlanner(hall(), PlannerSettings{}, nullptr, speed(0)), Error);
  DynamicPlanner::Settings bad = speed(1);
  bad.safety = 0.5f;
  EXPECT_THROW(DynamicPlanner(hall(), PlannerSettings{}, nullptr, bad), Error);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  {
    DynamicPlanner planner(hall(), PlannerSettings{}, nullptr, speed(1));
    EXPECT_THROW(planner.start({nan, 0, 0}, {1, 1, 1}, {1, 1, 1}), Error);
    EXPECT_THROW(planner.setTargets({1, 1, 1}, {0, nan, 0}), Error);
    planner.start({2, 4, 2}, {22, 4, 2}, {12, 10, 2});
    // Destroyed right away: the thread finishes its search and stops.
  }
  SUCCEED();
}
