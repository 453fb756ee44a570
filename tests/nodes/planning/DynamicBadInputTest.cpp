// Bad inputs of dynamic planning (thesis ch. 3 §3.1–3.2) in the divided hall, with the
// real DynamicPlanner and a real occlusion-map source: occluders larger than the level,
// occluders that block every route (no path is reported and the camera stays still instead
// of passing through), an end that leaves the roadmap, and a planner thread asked to stop
// in the middle of a search. Frames run in lock step with the planning thread
// (PlannerLockStep.h), or the thread is held at a gated map source: no real-time sleeps.
#include <gtest/gtest.h>

#include "DynamicScenes.h"
#include "GatedMaps.h"
#include "PlannerLockStep.h"
#include "camctl/planning/DynamicPlanner.h"
#include "camctl/planning/Occluder.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"

using camctl::DynamicPlanner;
using camctl::PlannerSettings;
using camctl::Sphere;
using camctl_test::kPlannerDeadline;
using camctl_test::plannerCaughtUp;
using dynamic_test::hall;
using Eigen::Vector3f;

namespace {

DynamicPlanner::Settings speed(float v) {
  DynamicPlanner::Settings s;
  s.maxSpeed = v;
  return s;
}

PlannerSettings withRadius(float r) {
  PlannerSettings s;
  s.cameraRadius = r;
  return s;
}

// Advances `frames` frames of `step`, each once the planning thread has caught up.
std::vector<Vector3f> fly(DynamicPlanner& planner, int frames, float step) {
  std::vector<Vector3f> trail;
  for (int i = 0; i < frames; ++i) {
    const ::testing::AssertionResult caughtUp = plannerCaughtUp(&planner);
    EXPECT_TRUE(caughtUp) << "frame " << i;
    if (!caughtUp) break;
    trail.push_back(planner.advance(step));
  }
  return trail;
}

}  // namespace

TEST(DynamicBadInput, OccluderLargerThanTheLevelKeepsTheCameraStill) {
  DynamicPlanner planner(hall().roadmap, withRadius(0.2f), nullptr, speed(4));
  const Vector3f start(2, 4, 2);
  planner.setOccluders({Sphere{{12, 6, 2}, 1000.0f}});
  planner.start(start, {22, 4, 2}, {12, 10, 2});
  ASSERT_TRUE(planner.waitForPlans(1, kPlannerDeadline));
  const std::vector<Vector3f> trail = fly(planner, 60, 0.1f);
  EXPECT_EQ(trail.size(), 60u);
  for (const Vector3f& p : trail) EXPECT_EQ(p, start);
  const DynamicPlanner::Status status = planner.status();
  EXPECT_TRUE(status.blocked);
  EXPECT_FALSE(status.arrived);
  EXPECT_EQ(status.plan, camctl::PlanStatus::Partial);
  EXPECT_TRUE(status.error.empty()) << status.error;
}

TEST(DynamicBadInput, OccludersBlockingEveryRouteReportNoPathAndHoldUntilOneOpens) {
  // Both ends of the wall closed: nothing leads from the north side to the south side.
  const Sphere west{{3, 7, 2}, 3.8f}, east{{21, 7, 2}, 3.8f};
  DynamicPlanner planner(hall().roadmap, withRadius(0.2f), nullptr, speed(4));
  const Vector3f start(12, 10, 2), end(12, 3, 2);
  planner.setOccluders({west, east});
  planner.start(start, end, {12, 2, 1});
  ASSERT_TRUE(planner.waitForPlans(1, kPlannerDeadline));
  const std::vector<Vector3f> trail = fly(planner, 45, 0.13f);
  EXPECT_EQ(trail.size(), 45u);
  for (const Vector3f& p : trail) EXPECT_EQ(p, start) << "no passing through";
  EXPECT_TRUE(planner.status().blocked);
  EXPECT_FALSE(planner.status().arrived);

  // The east end opens: the camera goes round it, never entering the west occluder.
  const std::size_t plans = planner.status().plans;
  planner.setOccluders({west});
  Vector3f last = start;
  for (int i = 0; i < 600 && !planner.status().arrived; ++i) {
    ASSERT_TRUE(plannerCaughtUp(&planner)) << "frame " << i;
    last = planner.advance(0.13f);
    EXPECT_GT((last - west.center).norm(), west.radius + 0.2f - 1e-3f) << last.transpose();
  }
  EXPECT_GT(planner.status().plans, plans);
  EXPECT_TRUE(planner.status().arrived);
  EXPECT_FALSE(planner.status().blocked);
  EXPECT_LT((last - end).norm(), 1e-2f);
}

TEST(DynamicBadInput, AnOccluderMovingOntoThePathHoldsTheCamera) {
  // The camera flies a path planned before the ball rolled onto it: it stops in front of
  // the ball instead of entering it, and replans from where it stands. The search for the
  // ball is held at the map gate (a focus behind the wall needs maps) until the camera
  // has reached the ball on the old path.
  PlannerSettings settings = withRadius(0.2f);
  settings.alpha = 0.0f;
  camctl::RayCastOcclusionMapSource rays(*hall().scene);
  camctl_test::GatedMaps maps(rays);
  DynamicPlanner planner(hall().roadmap, settings, &maps, speed(4));
  planner.start({2, 4, 2}, {22, 4, 2}, {12, 10, 2});
  ASSERT_TRUE(planner.waitForPlans(1, kPlannerDeadline));
  maps.setOpen(false);
  const Sphere ball{{6, 4, 2}, 1.0f};
  planner.setOccluders({ball});
  ASSERT_TRUE(maps.waiting(kPlannerDeadline)) << "the search for the ball asks for maps";
  const auto outside = [&](const Vector3f& p) {
    return (p - ball.center).norm() > ball.radius + 0.2f - 1e-3f;
  };
  Vector3f p = planner.advance(0.0f);
  for (int i = 0; i < 100 && planner.status().holds == 0; ++i) {
    p = planner.advance(0.1f);
    EXPECT_TRUE(outside(p)) << p.transpose();
  }
  EXPECT_GT(planner.status().holds, 0u) << "held in front of the ball";
  EXPECT_LT(p.x(), ball.center.x());
  EXPECT_EQ(planner.status().switches, 0u);
  maps.setOpen(true);
  for (int i = 0; i < 800 && !planner.status().arrived; ++i) {
    ASSERT_TRUE(plannerCaughtUp(&planner)) << "frame " << i;
    p = planner.advance(0.1f);
    EXPECT_TRUE(outside(p)) << p.transpose();
  }
  EXPECT_TRUE(planner.status().arrived);
  EXPECT_GT(planner.status().switches, 0u) << "onto the replanned path round the ball";
}

TEST(DynamicBadInput, EndLeavingTheRoadmapIsSnappedAndTheCameraStaysInside) {
  DynamicPlanner planner(hall().roadmap, withRadius(0.2f), nullptr, speed(4));
  planner.start({2, 4, 2}, {12, 4, 2}, {12, 10, 2});
  ASSERT_TRUE(planner.waitForPlans(1, kPlannerDeadline));
  fly(planner, 10, 0.1f);
  planner.setTargets({60, 4, 2}, {80, 10, 2});  // far outside the hall
  Vector3f last;
  for (int i = 0; i < 900 && !planner.status().arrived; ++i) {
    ASSERT_TRUE(plannerCaughtUp(&planner)) << "frame " << i;
    last = planner.advance(0.1f);
    EXPECT_TRUE(planner.transitionPlanner().inside(last)) << last.transpose();
  }
  const DynamicPlanner::Status status = planner.status();
  EXPECT_TRUE(status.arrived);
  EXPECT_TRUE(status.error.empty()) << status.error;
  EXPECT_GT(last.x(), 21.0f) << "at the free point nearest to the end";
  EXPECT_LT(last.x(), 24.0f);
  EXPECT_GE(hall().scene->distance(last), 0.2f - 1e-3f);
}

TEST(DynamicBadInput, PlannerAskedToStopMidSearchAbandonsIt) {
  // A focus behind the wall leaves many spheres partly visible: one search needs several
  // occlusion maps.
  camctl::RayCastOcclusionMapSource rays(*hall().scene);
  camctl_test::GatedMaps reference(rays);
  {
    DynamicPlanner planner(hall().roadmap, withRadius(0.2f), &reference, speed(4));
    planner.start({2, 4, 2}, {22, 4, 2}, {12, 10, 2});
    ASSERT_TRUE(planner.waitForPlans(1, kPlannerDeadline));
  }
  ASSERT_GE(reference.calls(), 3) << "a full search asks for several maps";

  camctl_test::GatedMaps maps(rays);
  maps.setOpen(false);
  {
    DynamicPlanner planner(hall().roadmap, withRadius(0.2f), &maps, speed(4));
    planner.start({2, 4, 2}, {22, 4, 2}, {12, 10, 2});
    ASSERT_TRUE(maps.waiting(kPlannerDeadline));
    // Asked to stop while the first map is on its way: the search stops after it.
    planner.requestStop();
    maps.setOpen(true);
    EXPECT_TRUE(planner.waitUntilIdle(kPlannerDeadline)) << "the thread left the search";
    EXPECT_EQ(planner.status().plans, 0u);
  }
  EXPECT_EQ(maps.calls(), 1);
}
