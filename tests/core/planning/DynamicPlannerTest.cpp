// Dynamic planning (thesis ch. 3 §3.1, Fig. 7) in the divided hall: a camera flown frame by
// frame while the planning thread replans for moving targets and occluders. Frames run in
// lock step with the thread (PlannerLockStep.h) or hold it at a gate, never on real-time
// sleeps, so the outcome does not depend on the machine's load.
#include "camctl/planning/DynamicPlanner.h"

#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "GatedMaps.h"
#include "PlannerLockStep.h"
#include "PlanningScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
#include "camctl/planning/RoadmapBuilder.h"

using namespace camctl;
using camctl_test::kPlannerDeadline;
using camctl_test::plannerCaughtUp;
using Eigen::Vector3f;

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
  ASSERT_TRUE(planner.waitForPlans(1, kPlannerDeadline));
  Vector3f previous = planner.advance(0.0f);
  EXPECT_LT((previous - start).norm(), 1e-4f);
  for (int frame = 0; frame < 2000 && !planner.status().arrived; ++frame) {
    const Vector3f p = planner.advance(0.1f);
    // Arc length is tabulated per piece: steps are exact to a fraction of a percent.
    EXPECT_LE((p - previous).norm(), 0.1f * 1.01f);
    EXPECT_TRUE(planner.transitionPlanner().inside(p)) << p.transpose();
    previous = p;
  }
  EXPECT_TRUE(planner.status().arrived);
  EXPECT_LT((previous - end).norm(), 1e-3f);
  EXPECT_EQ(planner.status().switches, 0u);
}

TEST(DynamicPlanner, SwitchesSmoothlyToPathsForMovedTargets) {
  DynamicPlanner planner(hall(), PlannerSettings{}, nullptr, speed(5));
  planner.start({2, 4, 2}, {22, 4, 2}, {12, 10, 2});
  ASSERT_TRUE(planner.waitForPlans(1, kPlannerDeadline));
  Vector3f previous = planner.advance(0.0f);
  const Vector3f newEnd(20, 10, 2.5f);
  for (int frame = 0; frame < 4000 && !planner.status().arrived; ++frame) {
    if (frame == 20) planner.setTargets(newEnd, {4, 10, 2});
    // The new path is ready before the camera moves on: it switches at the switch point.
    ASSERT_TRUE(plannerCaughtUp(&planner)) << "frame " << frame;
    const Vector3f p = planner.advance(0.05f);
    // No jumps: the new path starts where the old one reached the switch point.
    EXPECT_LE((p - previous).norm(), 0.05f * 1.01f) << "frame " << frame;
    EXPECT_TRUE(planner.transitionPlanner().inside(p)) << p.transpose();
    previous = p;
  }
  const DynamicPlanner::Status status = planner.status();
  EXPECT_TRUE(status.arrived);
  EXPECT_EQ(status.plans, 2u);
  EXPECT_EQ(status.switches, 1u) << "onto the path for the moved targets";
  EXPECT_EQ(status.late, 0u);
  EXPECT_LT((previous - newEnd).norm(), 1e-3f);
  EXPECT_TRUE(status.error.empty()) << status.error;
}

// A search for a moved end that finishes after the camera passed its switch point is
// dropped (Fig. 7): the camera, at the old path's end meanwhile, has not arrived — it
// waits for the replanned path and then flies it to the new end.
TEST(DynamicPlanner, ALateSearchForANewEndIsNotAnArrival) {
  const CollisionScene scene(test::dividedHall());
  RayCastOcclusionMapSource rays(scene);
  camctl_test::GatedMaps maps(rays);
  // A low v of eq. 6 keeps the switch point d = t·v·α near the camera however long the
  // first search took on a loaded machine: the held search is late for certain.
  DynamicPlanner planner(hall(), PlannerSettings{}, &maps, speed(0.05f));
  planner.start({2, 4, 2}, {22, 4, 2}, {12, 10, 2});
  ASSERT_TRUE(planner.waitForPlans(1, kPlannerDeadline));
  maps.setOpen(false);
  // South of the wall, past the partly visible spheres at its ends: the search needs maps.
  const Vector3f newEnd(22, 2.5f, 2);
  planner.setTargets(newEnd, {12, 10, 2});
  ASSERT_TRUE(maps.waiting(kPlannerDeadline))
      << "the search for the new end asks for occlusion maps";
  // The camera reaches the old end while the thread is still searching.
  Vector3f previous = planner.advance(0.0f);
  for (int frame = 0; frame < 400 && planner.remaining() > 0.0f; ++frame) {
    const Vector3f p = planner.advance(0.5f);
    EXPECT_LE((p - previous).norm(), 0.5f * 1.01f);
    previous = p;
  }
  EXPECT_LT((previous - Vector3f(22, 4, 2)).norm(), 1e-3f);
  EXPECT_FALSE(planner.status().arrived) << "at the old end, planned for the new one";
  maps.setOpen(true);
  // The late search is dropped and the next one branches off where the camera stands.
  ASSERT_TRUE(planner.waitForPlans(3, kPlannerDeadline));
  EXPECT_FALSE(planner.status().arrived);
  for (int frame = 0; frame < 4000 && !planner.status().arrived; ++frame) {
    ASSERT_TRUE(plannerCaughtUp(&planner)) << "frame " << frame;
    const Vector3f p = planner.advance(0.05f);
    EXPECT_LE((p - previous).norm(), 0.05f * 1.01f) << "frame " << frame;
    previous = p;
  }
  const DynamicPlanner::Status status = planner.status();
  EXPECT_TRUE(status.arrived);
  EXPECT_LT((previous - newEnd).norm(), 1e-3f);
  EXPECT_GE(status.late, 1u);
  EXPECT_TRUE(status.error.empty()) << status.error;
}

// The lock-step hook: waitUntilIdle() returns while no search runs or is due; a path
// waiting at its switch point counts as caught up (only the camera brings it there).
TEST(DynamicPlanner, WaitUntilIdleReturnsOnceTheThreadHasCaughtUp) {
  using namespace std::chrono_literals;
  const CollisionScene scene(test::dividedHall());
  RayCastOcclusionMapSource rays(scene);
  camctl_test::GatedMaps maps(rays);
  DynamicPlanner planner(hall(), PlannerSettings{}, &maps, speed(5));
  EXPECT_TRUE(planner.waitUntilIdle(0ms)) << "nothing requested yet";
  // Every search below needs occlusion maps (a focus behind the wall): the closed gate holds
  // the thread in it for as long as the checks take.
  maps.setOpen(false);
  planner.start({2, 4, 2}, {22, 4, 2}, {12, 10, 2});
  EXPECT_FALSE(planner.waitUntilIdle(0ms)) << "the initial search is due";
  ASSERT_TRUE(maps.waiting(kPlannerDeadline));
  EXPECT_FALSE(planner.waitUntilIdle(20ms)) << "the initial search is running";
  maps.setOpen(true);
  ASSERT_TRUE(plannerCaughtUp(&planner));
  EXPECT_EQ(planner.status().plans, 1u);
  ASSERT_NE(planner.path(), nullptr);
  planner.advance(0.0f);

  maps.setOpen(false);
  planner.setTargets({22, 2.5f, 2}, {12, 10, 2});
  EXPECT_FALSE(planner.waitUntilIdle(0ms)) << "a search is due";
  ASSERT_TRUE(maps.waiting(kPlannerDeadline));
  EXPECT_FALSE(planner.waitUntilIdle(20ms)) << "a search is running";
  maps.setOpen(true);
  ASSERT_TRUE(plannerCaughtUp(&planner));
  EXPECT_EQ(planner.status().plans, 2u);
  EXPECT_EQ(planner.status().switches, 0u) << "the new path waits at its switch point";
  planner.setTargets({20, 10, 2.5f}, {4, 10, 2});
  EXPECT_TRUE(planner.waitUntilIdle(0ms)) << "the next search waits for the switch";
}

TEST(DynamicPlanner, MaxSpeedChangesReachTheNextSearch) {
  DynamicPlanner planner(hall(), PlannerSettings{}, nullptr, speed(5));
  EXPECT_THROW(planner.setMaxSpeed(0.0f), Error);
  EXPECT_THROW(planner.setMaxSpeed(std::numeric_limits<float>::infinity()), Error);
  planner.start({2, 4, 2}, {22, 4, 2}, {12, 10, 2});
  ASSERT_TRUE(planner.waitForPlans(1, kPlannerDeadline));
  planner.advance(0.0f);
  planner.setMaxSpeed(1e6f);  // d = t·v·α now reaches past the path's end (eq. 6)
  EXPECT_EQ(planner.maxSpeed(), 1e6f);
  const Vector3f newEnd(20, 10, 2.5f);
  planner.setTargets(newEnd, {4, 10, 2});
  ASSERT_TRUE(planner.waitForPlans(2, kPlannerDeadline));
  // At 5 units/s the switch point would be a fraction of a unit ahead; now the new path
  // branches off at the old one's end.
  while (planner.remaining() > 0.5f) planner.advance(0.1f);
  EXPECT_EQ(planner.status().switches, 0u);
  for (int frame = 0; frame < 4000 && !planner.status().arrived; ++frame) planner.advance(0.1f);
  EXPECT_EQ(planner.status().switches, 1u);
  EXPECT_LT((planner.position() - newEnd).norm(), 1e-3f);
}

TEST(DynamicPlanner, ReplansAroundNewOccluders) {
  PlannerSettings settings;
  settings.alpha = 0.0f;  // straight south of the wall unless blocked
  DynamicPlanner planner(hall(), settings, nullptr, speed(5));
  planner.start({2, 4, 2}, {22, 4, 2}, {12, 10, 2});
  ASSERT_TRUE(planner.waitForPlans(1, kPlannerDeadline));
  const Sphere ball{{12, 4, 2}, 1.5f};
  planner.setOccluders({ball});
  for (int frame = 0; frame < 4000 && !planner.status().arrived; ++frame) {
    ASSERT_TRUE(plannerCaughtUp(&planner)) << "frame " << frame;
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
