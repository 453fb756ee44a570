// ViewpointFinder: the end point of a transition toward a picked point (the
// TransitionManipulator's Shift + click) — in the free roadmap, at about the wanted
// distance, with the point in sight, on the side the camera sees it from; none for a point
// inside a solid or far from any free space. In the divided hall (PlanningScenes.h).
#include "camctl/planning/ViewpointFinder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "PlanningScenes.h"
#include "camctl/Error.h"

using namespace camctl;
using Eigen::Vector3f;

namespace {

struct Hall {
  CollisionScene scene{test::dividedHall()};
  CoarsePlanner planner{test::hallRoadmap(), PlannerSettings{.cameraRadius = 0.2f}};
};

Hall& hall() {
  static Hall instance;
  return instance;
}

bool sees(const Vector3f& eye, const Vector3f& point) {
  const Vector3f back = (eye - point).normalized();
  return !hall().scene.anyHit(eye, point + back * 0.02f);
}

bool free(const Vector3f& p) {
  const auto sphere = hall().planner.freeRoadmap().sphereAt(p);
  return sphere && hall().planner.usable(*sphere);
}

ViewpointSettings at(float distance) {
  ViewpointSettings settings;
  settings.distance = distance;
  return settings;
}

}  // namespace

TEST(ViewpointFinder, FindsAFreeViewpointThatSeesThePointAtTheDistance) {
  const ViewpointFinder finder(hall().planner, &hall().scene);
  const Vector3f point(12, 0, 1.5);  // on the south wall
  const std::optional<Viewpoint> v = finder.find(point, {12, 5, 2}, at(3.0f));
  ASSERT_TRUE(v);
  EXPECT_TRUE(free(v->eye));
  EXPECT_TRUE(sees(v->eye, point));
  EXPECT_NEAR(v->distance, 3.0f, 0.3f);
  EXPECT_NEAR((v->eye - point).norm(), v->distance, 1e-5f);
  EXPECT_GT(v->eye.y(), point.y());  // in the hall, not behind the wall
}

TEST(ViewpointFinder, StaysOnTheSideTheCameraSeesThePointFrom) {
  const ViewpointFinder finder(hall().planner, &hall().scene);
  // The dividing wall's north face, seen from the north: the viewpoint stays north of it.
  const Vector3f north(12, 7.2f, 2);
  const std::optional<Viewpoint> fromNorth = finder.find(north, {12, 10, 2}, at(2.0f));
  ASSERT_TRUE(fromNorth);
  EXPECT_GT(fromNorth->eye.y(), 7.2f);
  EXPECT_TRUE(sees(fromNorth->eye, north));
  // Its south face, from the south: south of it.
  const Vector3f south(12, 6.8f, 2);
  const std::optional<Viewpoint> fromSouth = finder.find(south, {12, 3, 2}, at(2.0f));
  ASSERT_TRUE(fromSouth);
  EXPECT_LT(fromSouth->eye.y(), 6.8f);
  EXPECT_TRUE(sees(fromSouth->eye, south));
}

TEST(ViewpointFinder, WithoutACollisionSceneTheRoadmapVisibilityDecides) {
  const ViewpointFinder finder(hall().planner, nullptr);
  const Vector3f point(3, 1, 1);
  const std::optional<Viewpoint> v = finder.find(point, {3, 5, 2}, at(3.0f));
  ASSERT_TRUE(v);
  EXPECT_TRUE(free(v->eye));
  EXPECT_TRUE(sees(v->eye, point));  // the table's p ≥ 0.9 agrees with the exact ray here
}

TEST(ViewpointFinder, NoViewpointForAPointInsideASolidOrFarAway) {
  const ViewpointFinder finder(hall().planner, &hall().scene);
  EXPECT_FALSE(finder.find({12, 7, 2}, {12, 3, 2}, at(3.0f)));  // inside the dividing wall
  EXPECT_FALSE(finder.find({300, 300, 300}, {12, 3, 2}, at(3.0f)));
}

TEST(ViewpointFinder, BadInputThrows) {
  const ViewpointFinder finder(hall().planner, &hall().scene);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(finder.find({nan, 1, 1}, {12, 3, 2}, at(3.0f)), Error);
  EXPECT_THROW(finder.find({12, 1, 1}, {12, nan, 2}, at(3.0f)), Error);
  EXPECT_THROW(finder.find({12, 1, 1}, {12, 3, 2}, at(0.0f)), Error);
  EXPECT_THROW(finder.find({12, 1, 1}, {12, 3, 2}, at(nan)), Error);
  ViewpointSettings visibility = at(3.0f);
  visibility.minVisibility = 1.5f;
  EXPECT_THROW(finder.find({12, 1, 1}, {12, 3, 2}, visibility), Error);
}
