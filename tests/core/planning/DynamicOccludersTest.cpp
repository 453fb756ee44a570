// Dynamic occluders (thesis ch. 3 §3.2, Fig. 8–11): invalid connections, adapted
// visibility, and transitions that avoid a moving ball in the divided hall.
#include "camctl/planning/DynamicOccluders.h"

#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "PlanningScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/Occluder.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
#include "camctl/planning/RoadmapBuilder.h"
#include "camctl/planning/TransitionPlanner.h"

using namespace camctl;
using Eigen::Vector3f;

namespace {

struct Room {
  CollisionScene scene{test::dividedHall()};
  std::shared_ptr<const Roadmap> roadmap = test::hallRoadmap();
};

Room& room() {
  static Room instance;
  return instance;
}

}  // namespace

TEST(DynamicOccluders, DiscVolumeTestFollowsTheFiveSteps) {
  const Vector3f n = Vector3f::UnitX();
  const Vector3f c1(0, 0, 0), c2(4, 0, 0);
  // Far away: step 1 rejects.
  EXPECT_FALSE(DynamicOccluders::discVolumeMeetsBall(c1, n, 1, c2, n, 1, {2, 10, 0}, 1));
  // On a circle (step 2), on the line between the circles' closest points (step 3).
  EXPECT_TRUE(DynamicOccluders::discVolumeMeetsBall(c1, n, 1, c2, n, 1, {0, 1.5f, 0}, 0.6f));
  EXPECT_TRUE(DynamicOccluders::discVolumeMeetsBall(c1, n, 1, c2, n, 1, {2, 1.4f, 0}, 0.5f));
  // Completely inside the volume, off the edge (steps 4–5).
  EXPECT_TRUE(DynamicOccluders::discVolumeMeetsBall(c1, n, 1, c2, n, 1, {2, 0.5f, 0.5f}, 0.1f));
  // Beside the volume.
  EXPECT_FALSE(DynamicOccluders::discVolumeMeetsBall(c1, n, 1, c2, n, 1, {2, 1.7f, 0}, 0.5f));
  // Behind a circle, outside the slab.
  EXPECT_FALSE(DynamicOccluders::discVolumeMeetsBall(c1, n, 1, c2, n, 1, {-1, 0, 0}, 0.5f));
}

TEST(DynamicOccluders, BlocksEdgesNearTheOccluderOnlyAndTracksItsMotion) {
  Room& r = room();
  DynamicOccluders occluders(*r.roadmap, 0.1f);
  const Sphere ball{{12, 3, 2}, 1.0f};
  occluders.update(std::span<const Sphere>(&ball, 1));
  ASSERT_GT(occluders.affectedSpheres(), 0u);
  std::size_t blocked = 0, checked = 0;
  for (std::uint32_t s = 0; s < r.roadmap->sphereCount(); ++s) {
    const auto nodes = r.roadmap->portalsOf(s);
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (std::size_t j = i + 1; j < nodes.size(); ++j) {
        const Portal& a = r.roadmap->portals()[nodes[i]];
        const Portal& b = r.roadmap->portals()[nodes[j]];
        // The volume between two portals lies in their sphere: only touched spheres count
        // (the disc test itself is conservative and may reach a little beyond).
        const bool touched = (r.roadmap->spheres()[s].center - ball.center).norm() <=
                             r.roadmap->spheres()[s].radius + 1.1f;
        EXPECT_EQ(occluders.affects(s), touched) << s;
        const bool expected =
            touched && DynamicOccluders::discVolumeMeetsBall(a.center, a.normal, a.radius, b.center,
                                                             b.normal, b.radius, ball.center, 1.1f);
        EXPECT_EQ(occluders.blocked(s, nodes[i], nodes[j]), expected) << s;
        blocked += expected;
        ++checked;
      }
  }
  EXPECT_GT(blocked, 0u);
  EXPECT_LT(blocked, checked / 10);
  // Moved by a small step: the incremental update gives the same as a fresh one.
  const Sphere moved{{12.4f, 3.2f, 2}, 1.0f};
  occluders.update(std::span<const Sphere>(&moved, 1));
  DynamicOccluders fresh(*r.roadmap, 0.1f);
  fresh.update(std::span<const Sphere>(&moved, 1));
  EXPECT_EQ(occluders.affectedSpheres(), fresh.affectedSpheres());
  for (std::uint32_t s = 0; s < r.roadmap->sphereCount(); ++s)
    EXPECT_EQ(occluders.affects(s), fresh.affects(s));
}

TEST(DynamicOccluders, ShadowLowersEdgeVisibility) {
  Room& r = room();
  DynamicOccluders occluders(*r.roadmap);
  const Sphere ball{{5, 5, 2}, 1.0f};
  occluders.update(std::span<const Sphere>(&ball, 1));
  const Vector3f focus(2, 5, 2);
  // Straight behind the ball: fully shadowed; beside it: not at all.
  EXPECT_FLOAT_EQ(occluders.visibilityFactor({8, 4.9f, 2}, {8, 5.1f, 2}, focus), 0.0f);
  EXPECT_FLOAT_EQ(occluders.visibilityFactor({3, 9, 2}, {4, 9, 2}, focus), 1.0f);
  // Half in: about half.
  const float half = occluders.visibilityFactor({8, 5, 2}, {8, 9, 2}, focus);
  EXPECT_GT(half, 0.2f);
  EXPECT_LT(half, 0.8f);
  const auto flags = occluders.shadowedSpheres(focus);
  EXPECT_TRUE(flags[*r.roadmap->sphereAt({8, 5, 2})]);
}

TEST(DynamicOccluders, TransitionAvoidsTheOccluder) {
  Room& r = room();
  PlannerSettings settings;
  settings.alpha = 0.0f;  // shortest: the straight line south of the wall, unless blocked
  const TransitionPlanner planner(r.roadmap, settings, nullptr);
  DynamicOccluders occluders(planner.coarsePlanner().freeRoadmap(), settings.cameraRadius);
  const Sphere ball{{12, 4, 2}, 1.5f};
  occluders.update(std::span<const Sphere>(&ball, 1));
  TransitionRequest request{{2, 4, 2}, {22, 4, 2}, {12, 10, 2}};
  const TransitionPlan free = planner.plan(request);
  request.occluders = &occluders;
  const TransitionPlan avoiding = planner.plan(request);
  ASSERT_EQ(avoiding.status, PlanStatus::Complete);
  bool crossesBall = false;
  for (const PathSample& s : free.path.samples(0.05f))
    crossesBall |= (s.position - ball.center).norm() <= ball.radius;
  EXPECT_TRUE(crossesBall) << "without occluders the path runs through the ball";
  for (const PathSample& s : avoiding.path.samples(0.05f)) {
    EXPECT_GT((s.position - ball.center).norm(), ball.radius) << s.position.transpose();
    EXPECT_TRUE(planner.inside(s.position));
  }
  EXPECT_GT(avoiding.path.length(), free.path.length());
}

TEST(DynamicOccluders, RayCastMapsSeeOccluders) {
  Room& r = room();
  RayCastOcclusionMapSource source(r.scene);
  const auto view = OcclusionMapView::around({2, 5, 2}, Sphere{{10, 5, 2}, 1.5f}, 16);
  ASSERT_TRUE(view);
  const OcclusionMap open = source.render(*view);
  const Occluder ball = Occluder::sphere({6, 5, 2}, 3.0f);
  source.setOccluders(std::span<const Occluder>(&ball, 1));
  const OcclusionMap covered = source.render(*view);
  int openVisible = 0, coveredVisible = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      openVisible += open.at(x, y) == OcclusionMap::Visible;
      coveredVisible += covered.at(x, y) == OcclusionMap::Visible;
    }
  EXPECT_GT(openVisible, 100);
  EXPECT_EQ(coveredVisible, 0);
}

TEST(DynamicOccluders, BadInput) {
  Room& r = room();
  EXPECT_THROW(DynamicOccluders(*r.roadmap, -1.0f), Error);
  DynamicOccluders occluders(*r.roadmap);
  const Sphere nan{{std::numeric_limits<float>::quiet_NaN(), 0, 0}, 1.0f};
  EXPECT_THROW(occluders.update(std::span<const Sphere>(&nan, 1)), Error);
  const Sphere negative{{0, 0, 0}, -1.0f};
  EXPECT_THROW(occluders.update(std::span<const Sphere>(&negative, 1)), Error);
}
