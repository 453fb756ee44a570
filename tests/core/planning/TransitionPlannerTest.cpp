// Visibility transition planning at run time (thesis ch. 3 §2.2–2.3): the coarse A*, the
// occlusion-map refinement, shrinking and smoothing, on analytic scenes whose answers are
// known, with the guarantees checked against real Bullet geometry.
#include "camctl/planning/TransitionPlanner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "PlanningScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/PathShrinker.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
#include "camctl/planning/RoadmapBuilder.h"

using namespace camctl;
using Eigen::Vector3f;

namespace {

RoadmapSettings hallSettings() {
  RoadmapSettings s = test::coarseSettings();
  s.visibilityRays = 64;
  s.earlyOutRays = 16;
  return s;
}

struct Hall {
  CollisionScene scene{test::dividedHall()};
  std::shared_ptr<const Roadmap> roadmap =
      std::make_shared<Roadmap>(RoadmapBuilder(scene, hallSettings()).build());
  OccupancyGrid grid = OccupancyGrid::build(scene.triangles(), scene.bounds(), 0.5f, 0, true);
  RayCastOcclusionMapSource maps{scene, &grid};
};

Hall& hall() {
  static Hall instance;
  return instance;
}

const Vector3f kStart(2, 4, 2), kEnd(22, 4, 2), kFocus(12, 10, 2);

// The share of samples that see the focus (exact Bullet rays).
double visibleShare(const CollisionScene& scene, const TransitionPath& path,
                    const Vector3f& focus) {
  const auto samples = path.samples(0.1f);
  int visible = 0;
  for (const PathSample& s : samples) visible += !scene.anyHit(s.position, focus);
  return static_cast<double>(visible) / samples.size();
}

// §2.3 guarantees: every sample in a free sphere and clear of the geometry by the camera
// radius; unit tangents agree at every join (C1 in arc length).
void expectSafeAndSmooth(const TransitionPlanner& planner, const CollisionScene& scene,
                         const TransitionPlan& plan, float cameraRadius) {
  ASSERT_FALSE(plan.path.empty());
  for (const PathSample& s : plan.path.samples(0.05f)) {
    EXPECT_TRUE(planner.inside(s.position)) << s.position.transpose();
    EXPECT_GE(scene.distance(s.position), cameraRadius - 1e-4f) << s.position.transpose();
  }
  const auto& pieces = plan.path.pieces();
  for (std::size_t i = 0; i + 1 < pieces.size(); ++i) {
    const Vector3f a = pieces[i].derivative(1.0f), b = pieces[i + 1].derivative(0.0f);
    ASSERT_GT(a.norm(), 0.0f) << "kink at join " << i;
    ASSERT_GT(b.norm(), 0.0f) << "kink at join " << i;
    EXPECT_GT(a.normalized().dot(b.normalized()), 1.0f - 1e-4f) << "join " << i;
    EXPECT_LT((pieces[i].b[3] - pieces[i + 1].b[0]).norm(), 1e-6f);
  }
}

}  // namespace

TEST(TransitionPlanner, ShortestPathWithoutVisibilityAndVisibleDetourWithIt) {
  Hall& h = hall();
  PlannerSettings shortest;
  shortest.alpha = 0.0f;
  const TransitionPlanner plain(h.roadmap, shortest, nullptr);
  const TransitionPlan a = plain.plan({kStart, kEnd, kFocus});
  ASSERT_EQ(a.status, PlanStatus::Complete);
  ASSERT_GE(a.coarse.points.size(), 3u);
  EXPECT_EQ(a.coarse.points.front().kind, PathPoint::Kind::Start);
  EXPECT_EQ(a.coarse.points.back().kind, PathPoint::Kind::End);
  for (const PathPoint& p : a.coarse.points) EXPECT_LT(p.position.y(), 6.8f) << "south of the wall";
  // Nearly the straight line after shrinking (20 long).
  EXPECT_LT(a.path.length(), 20.0f * 1.05f);

  const TransitionPlanner visible(h.roadmap, PlannerSettings{}, nullptr);
  const TransitionPlan b = visible.plan({kStart, kEnd, kFocus});
  ASSERT_EQ(b.status, PlanStatus::Complete);
  bool north = false;
  for (const PathPoint& p : b.coarse.points) north |= p.position.y() > 7.2f;
  EXPECT_TRUE(north) << "the visibility-weighted path goes north of the wall";
  EXPECT_GT(b.path.length(), a.path.length());
  EXPECT_GT(visibleShare(h.scene, b.path, kFocus), visibleShare(h.scene, a.path, kFocus) + 0.3);
}

TEST(TransitionPlanner, EdgeCostFollowsEquationOne) {
  Hall& h = hall();
  PlannerSettings settings;
  settings.alpha = 3.0f;
  const CoarsePlanner planner(h.roadmap, settings);
  const std::uint32_t f = planner.focusSphere(kFocus);
  const CoarsePath path =
      planner.search(planner.locate(kStart, "start"), planner.locate(kEnd, "end"), f);
  const std::vector<float> u = planner.visibilityRow(f);
  double cost = 0.0;
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    const double c = (path.points[i + 1].position - path.points[i].position).norm();
    cost += c + 3.0 * c * (1.0 - u[path.points[i].sphere]);
    // Each segment lies in its sphere (both ends inside it).
    const Sphere& s = planner.freeRoadmap().spheres()[path.points[i].sphere];
    EXPECT_LE((path.points[i].position - s.center).norm(), s.radius * 1.0001f);
    EXPECT_LE((path.points[i + 1].position - s.center).norm(), s.radius * 1.0001f);
  }
  EXPECT_NEAR(path.cost, cost, 1e-3 * cost);
  // The same search from a given row (the planner passes its row on to the refinement).
  const CoarsePath again =
      planner.search(planner.locate(kStart, "start"), planner.locate(kEnd, "end"), u);
  ASSERT_EQ(again.points.size(), path.points.size());
  for (std::size_t i = 0; i < path.points.size(); ++i)
    EXPECT_EQ(again.points[i].position, path.points[i].position);
  EXPECT_EQ(again.cost, path.cost);
  // A row of the wrong length is refused, naming both sizes.
  const std::vector<float> shortRow(u.begin(), u.end() - 1);
  try {
    planner.search(planner.locate(kStart, "start"), planner.locate(kEnd, "end"), shortRow);
    FAIL() << "a short visibility row was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(shortRow.size()) + " entries"),
              std::string::npos)
        << e.what();
  }
}

TEST(TransitionPlanner, GuaranteesHoldWithRefinementAndCameraRadius) {
  Hall& h = hall();
  for (const float radius : {0.0f, 0.3f}) {
    PlannerSettings settings;
    settings.cameraRadius = radius;
    const TransitionPlanner planner(h.roadmap, settings, &h.maps);
    for (const Vector3f& end : {kEnd, Vector3f(20, 10, 2.5f), Vector3f(12, 2, 2)}) {
      const TransitionPlan plan = planner.plan({kStart, end, kFocus});
      ASSERT_EQ(plan.status, PlanStatus::Complete);
      EXPECT_TRUE(plan.warnings.empty()) << plan.warnings.front();
      expectSafeAndSmooth(planner, h.scene, plan, radius);
      EXPECT_LT((plan.path.position(0) - kStart).norm(), 1e-4f);
      EXPECT_LT((plan.path.position(plan.path.length()) - end).norm(), 1e-4f);
    }
  }
}

TEST(TransitionPlanner, RefinementFollowsTheOcclusionMaps) {
  Hall& h = hall();
  // An end in the south-east corner: the path must leave the visible north side through
  // spheres of partial visibility around the wall's east end.
  const Vector3f end(21, 2, 2);
  PlannerSettings settings;
  const TransitionPlanner refined(h.roadmap, settings, &h.maps);
  settings.refine = false;
  const TransitionPlanner coarse(h.roadmap, settings, nullptr);
  const TransitionPlan a = coarse.plan({kStart, end, kFocus});
  const TransitionPlan b = refined.plan({kStart, end, kFocus});
  // Spheres of partial visibility were refined: searched on their maps, or kept straight
  // where the 2D line is visible all along (single ray-cast pixels, no whole map).
  EXPECT_GT(b.refinement.refinedSpheres + b.refinement.straightStretches, 0u);
  EXPECT_EQ(b.refinement.mapSearches > 0, b.refinement.occlusionMaps > 0);
  expectSafeAndSmooth(refined, h.scene, b, 0.0f);
  EXPECT_GE(visibleShare(h.scene, b.path, kFocus), visibleShare(h.scene, a.path, kFocus) - 0.02);
}

TEST(TransitionPlanner, ShrinkingKeepsPortalPointsInTheirCircles) {
  Hall& h = hall();
  const CoarsePlanner planner(h.roadmap, PlannerSettings{});
  const std::uint32_t f = planner.focusSphere(kFocus);
  CoarsePath path = planner.search(planner.locate(kStart, "start"),
                                   planner.locate(Vector3f(20, 10, 3), "end"), f);
  const PathShrinker shrinker(planner);
  auto length = [](const std::vector<PathPoint>& p) {
    float l = 0;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) l += (p[i + 1].position - p[i].position).norm();
    return l;
  };
  const float before = length(path.points);
  for (int i = 0; i < 10; ++i) shrinker.iterate(path.points);
  EXPECT_LT(length(path.points), before);
  for (const PathPoint& p : path.points) {
    if (p.kind != PathPoint::Kind::Portal) continue;
    const Portal& portal = planner.freeRoadmap().portals()[p.portal];
    EXPECT_NEAR(portal.normal.dot(p.position - portal.center), 0.0f, 1e-4f);
    EXPECT_LE((p.position - portal.center).norm(), portal.radius * (1.0f - 0.15f) + 1e-4f);
  }
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i)
    EXPECT_TRUE(shrinker.segmentInside(path.points[i].position, path.points[i + 1].position));
}

TEST(TransitionPlanner, BadInput) {
  Hall& h = hall();
  const TransitionPlanner planner(h.roadmap, PlannerSettings{}, nullptr);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_THROW(planner.plan({Vector3f(nan, 0, 0), kEnd, kFocus}), Error);
  EXPECT_THROW(planner.plan({kStart, Vector3f(0, inf, 0), kFocus}), Error);
  EXPECT_THROW(planner.plan({kStart, kEnd, Vector3f(0, 0, nan)}), Error);
  // Inside the wall and outside the hall: snapped into the nearest free sphere, warned.
  const TransitionPlan plan = planner.plan({Vector3f(12, 7, 2), Vector3f(40, 4, 2), kFocus});
  EXPECT_EQ(plan.status, PlanStatus::Complete);
  ASSERT_EQ(plan.warnings.size(), 2u);
  EXPECT_NE(plan.warnings[0].find("start (12, 7, 2) is outside the free roadmap"),
            std::string::npos)
      << plan.warnings[0];
  EXPECT_GT(h.scene.distance(plan.path.position(0)), 0.0f);
  EXPECT_LT(plan.path.position(plan.path.length()).x(), 24.0f);

  PlannerSettings settings;
  EXPECT_THROW(TransitionPlanner(nullptr, settings), Error);
  settings.cameraRadius = -1.0f;
  EXPECT_THROW(TransitionPlanner(h.roadmap, settings), Error);
  settings.cameraRadius = 100.0f;  // no sphere is that large
  EXPECT_THROW(TransitionPlanner(h.roadmap, settings), Error);
}

TEST(TransitionPlanner, UnreachableEndGivesTheBestPartialPath) {
  const CollisionScene scene(test::twoSealedRooms());
  RoadmapSettings settings = hallSettings();
  settings.visibilityRays = 8;
  settings.earlyOutRays = 0;
  const auto roadmap = std::make_shared<Roadmap>(RoadmapBuilder(scene, settings).build());
  const TransitionPlanner planner(roadmap, PlannerSettings{}, nullptr);
  const TransitionPlan plan = planner.plan({{1, 3, 1.5f}, {12, 3, 1.5f}, {12, 3, 1.5f}});
  EXPECT_EQ(plan.status, PlanStatus::Partial);
  const Vector3f last = plan.path.position(plan.path.length());
  EXPECT_LT(last.x(), 6.0f) << "stays in the first room";
  EXPECT_GT(last.x(), 4.0f) << "as close to the end as the room allows";
  EXPECT_TRUE(planner.inside(last));
}

TEST(TransitionPlanner, StartAndEndInOneSphere) {
  Hall& h = hall();
  const TransitionPlanner planner(h.roadmap, PlannerSettings{}, nullptr);
  const TransitionPlan plan = planner.plan({kStart, kStart + Vector3f(0.1f, 0, 0), kFocus});
  EXPECT_EQ(plan.status, PlanStatus::Complete);
  EXPECT_NEAR(plan.path.length(), 0.1f, 1e-3f);
  const TransitionPlan same = planner.plan({kStart, kStart, kFocus});
  EXPECT_EQ(same.path.length(), 0.0f);
  EXPECT_LT((same.path.position(0) - kStart).norm(), 1e-6f);
}
