// Bad inputs of dynamic planning (thesis ch. 3 §3.1–3.2) in the divided hall, with the
// real DynamicPlanner and a real occlusion-map source: occluders larger than the level,
// occluders that block every route (no path is reported and the camera stays still instead
// of passing through), an end that leaves the roadmap, and a planner thread asked to stop
// in the middle of a search.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "DynamicScenes.h"
#include "camctl/planning/DynamicPlanner.h"
#include "camctl/planning/Occluder.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"

using camctl::DynamicPlanner;
using camctl::PlannerSettings;
using camctl::Sphere;
using dynamic_test::hall;
using Eigen::Vector3f;
using namespace std::chrono_literals;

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

// Advances `frames` frames of `step` with the planning thread running in between.
std::vector<Vector3f> fly(DynamicPlanner& planner, int frames, float step) {
  std::vector<Vector3f> trail;
  for (int i = 0; i < frames; ++i) {
    trail.push_back(planner.advance(step));
    std::this_thread::sleep_for(2ms);
  }
  return trail;
}

// Occlusion maps by ray casting, slowed down and counted, to catch the planner mid-search.
class SlowMaps : public camctl::OcclusionMapSource {
 public:
  explicit SlowMaps(const camctl::CollisionScene& scene) : _maps(scene) {}
  camctl::OcclusionMap render(const camctl::OcclusionMapView& view) override {
    ++entered;
    std::this_thread::sleep_for(30ms);
    return _maps.render(view);
  }
  std::atomic<int> entered{0};

 private:
  camctl::RayCastOcclusionMapSource _maps;
};

}  // namespace

TEST(DynamicBadInput, OccluderLargerThanTheLevelKeepsTheCameraStill) {
  DynamicPlanner planner(hall().roadmap, withRadius(0.2f), nullptr, speed(4));
  const Vector3f start(2, 4, 2);
  planner.setOccluders({Sphere{{12, 6, 2}, 1000.0f}});
  planner.start(start, {22, 4, 2}, {12, 10, 2});
  ASSERT_TRUE(planner.waitForPlans(1, 30s));
  for (const Vector3f& p : fly(planner, 60, 0.1f)) EXPECT_EQ(p, start);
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
  ASSERT_TRUE(planner.waitForPlans(1, 30s));
  for (const Vector3f& p : fly(planner, 45, 0.13f)) EXPECT_EQ(p, start) << "no passing through";
  EXPECT_TRUE(planner.status().blocked);
  EXPECT_FALSE(planner.status().arrived);

  // The east end opens: the camera goes round it, never entering the west occluder.
  const std::size_t plans = planner.status().plans;
  planner.setOccluders({west});
  ASSERT_TRUE(planner.waitForPlans(plans + 1, 30s));
  Vector3f last = start;
  for (int i = 0; i < 600 && !planner.status().arrived; ++i) {
    last = planner.advance(0.13f);
    EXPECT_GT((last - west.center).norm(), west.radius + 0.2f - 1e-3f) << last.transpose();
  }
  EXPECT_TRUE(planner.status().arrived);
  EXPECT_FALSE(planner.status().blocked);
  EXPECT_LT((last - end).norm(), 1e-2f);
}

TEST(DynamicBadInput, AnOccluderMovingOntoThePathHoldsTheCamera) {
  // The camera flies a path planned before the ball rolled onto it: it stops in front of
  // the ball instead of entering it, and replans from where it stands.
  PlannerSettings settings = withRadius(0.2f);
  settings.alpha = 0.0f;
  DynamicPlanner planner(hall().roadmap, settings, nullptr, speed(4));
  planner.start({2, 4, 2}, {22, 4, 2}, {12, 10, 2});
  ASSERT_TRUE(planner.waitForPlans(1, 30s));
  const Sphere ball{{6, 4, 2}, 1.0f};
  planner.setOccluders({ball});
  bool heldBeforeTheBall = false;
  for (int i = 0; i < 800 && !planner.status().arrived; ++i) {
    const Vector3f p = planner.advance(0.1f);
    EXPECT_GT((p - ball.center).norm(), ball.radius + 0.2f - 1e-3f) << p.transpose();
    heldBeforeTheBall = heldBeforeTheBall || planner.status().holds > 0;
    std::this_thread::sleep_for(1ms);
  }
  EXPECT_TRUE(planner.status().arrived);
  // Without waiting for the thread the camera reaches the ball on the old path first.
  EXPECT_TRUE(heldBeforeTheBall || planner.status().switches > 0);
}

TEST(DynamicBadInput, EndLeavingTheRoadmapIsSnappedAndTheCameraStaysInside) {
  DynamicPlanner planner(hall().roadmap, withRadius(0.2f), nullptr, speed(4));
  planner.start({2, 4, 2}, {12, 4, 2}, {12, 10, 2});
  ASSERT_TRUE(planner.waitForPlans(1, 30s));
  fly(planner, 10, 0.1f);
  planner.setTargets({60, 4, 2}, {80, 10, 2});  // far outside the hall
  Vector3f last;
  for (int i = 0; i < 900 && !planner.status().arrived; ++i) {
    last = planner.advance(0.1f);
    EXPECT_TRUE(planner.transitionPlanner().inside(last)) << last.transpose();
    if (i % 4 == 0) std::this_thread::sleep_for(1ms);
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
  SlowMaps reference(*hall().scene);
  {
    DynamicPlanner planner(hall().roadmap, withRadius(0.2f), &reference, speed(4));
    planner.start({2, 4, 2}, {22, 4, 2}, {12, 10, 2});
    ASSERT_TRUE(planner.waitForPlans(1, 60s));
  }
  ASSERT_GE(reference.entered.load(), 3) << "a full search renders several maps";

  SlowMaps maps(*hall().scene);
  std::size_t plans = 0;
  {
    DynamicPlanner planner(hall().roadmap, withRadius(0.2f), &maps, speed(4));
    planner.start({2, 4, 2}, {22, 4, 2}, {12, 10, 2});
    while (maps.entered.load() == 0) std::this_thread::sleep_for(1ms);
    // Destroyed while the first map renders: the search stops after it.
    plans = planner.status().plans;
  }
  EXPECT_EQ(plans, 0u);
  EXPECT_EQ(maps.entered.load(), 1);
}
