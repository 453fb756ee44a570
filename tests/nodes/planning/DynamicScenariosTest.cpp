// The scenarios of thesis ch. 3 §4 (Fig. 16–20), headless, with real Bullet worlds:
//  - Fig. 16: blocks driven by Bullet dynamics cross the hall while the camera flies
//    through it; the dynamic planner (§3.1–3.2) never lets it touch a block or the level.
//  - Fig. 17: a door closes the short way round the wall mid-transition; the planner finds
//    the other way and arrives, without ever entering the door.
//  - Fig. 18–19: an avatar dashes round the wall's end and up onto the platforms; the
//    follow camera never collides nor jumps and has the avatar hidden for fewer frames than
//    the ray-cast camera held to the same speed (the teleporting ray-cast camera jumps).
//  - Fig. 20: target switching flies to the new target until it is in sight.
// (The height-band town transition of Fig. 13/15 is SceneTransitionsTest.cpp.)
// Frames run in lock step with the planning thread (scenarios/LockStep.h,
// PlannerLockStep.h), not on real-time sleeps as bench_dynamic does.
#include <gtest/gtest.h>

#include <iostream>

#include "DynamicScenes.h"
#include "PlannerLockStep.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/SpectatorManipulator.h"
#include "scenarios/CrossingScenario.h"
#include "scenarios/DashScenario.h"
#include "scenarios/HallScenarios.h"
#include "scenarios/RouteAvatar.h"

using camctl::scenarios::CameraRecord;
using camctl::scenarios::CrossingSpec;
using camctl::scenarios::DashSpec;
using camctl::scenarios::ScenarioResult;
using dynamic_test::hall;
using dynamic_test::platformHall;
using Eigen::Vector3f;

namespace {

// The scenario in lock step with the planner: the same outcome on a loaded machine.
template <typename Spec>
Spec lockStepped(Spec spec) {
  spec.pace = 0.0;
  spec.lockStep = true;
  return spec;
}

void print(const char* scenario, const ScenarioResult& r) {
  for (const CameraRecord& c : r.cameras)
    std::cout << "[ figures  ] " << scenario << " / " << c.name << ": hidden " << c.occluded << "/"
              << c.frames << ", collisions " << c.collisions << ", jumps " << c.jumps
              << ", min clearance " << c.minClearance << ", max step " << c.maxStep << "\n";
  std::cout << "[ figures  ] " << scenario << ": " << r.plans.size() << " searches, " << r.holds
            << " holds, arrived " << r.arrived << ", blocked " << r.blocked << std::endl;
}

}  // namespace

TEST(DynamicScenarios, BulletBlocksAreCrossedWithoutCollision) {
  // Straight (α = 0) through six blocks south of the wall.
  CrossingSpec spec = camctl::scenarios::blockCrossing(6, 7);
  spec.speed = 4.0f;
  const ScenarioResult r = camctl::scenarios::runCrossing(hall(), lockStepped(spec));
  print("blocks", r);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.cameras.size(), 2u);
  const CameraRecord& dynamic = r.cameras[0];
  EXPECT_TRUE(r.arrived);
  EXPECT_LT((r.finalCamera - spec.end).norm(), 1e-2f);
  EXPECT_EQ(dynamic.collisions, 0) << "min clearance " << dynamic.minClearance;
  EXPECT_EQ(dynamic.jumps, 0) << "max step " << dynamic.maxStep;
  EXPECT_GE(dynamic.minClearance, spec.cameraRadius - 1e-3f);
  // The blocks are in the way: the planner replanned for them while the camera flew.
  EXPECT_GE(r.plans.size(), 3u);
  EXPECT_EQ(r.occluders, 6u);
}

TEST(DynamicScenarios, DoorClosingMidTransitionGivesTheOtherWay) {
  // North of the wall to south of it; the short way is round the west end (x < 6), where a
  // door slides up out of the floor from 0.2 s to 0.6 s after the start.
  CrossingSpec spec = camctl::scenarios::doorCrossing();
  spec.speed = 4.0f;
  const camctl::scenarios::Door door = *spec.door;

  // Without the door the transition goes west.
  CrossingSpec openDoor = spec;
  openDoor.door.reset();
  openDoor.baseline = false;
  const ScenarioResult open = camctl::scenarios::runCrossing(hall(), lockStepped(openDoor));
  ASSERT_TRUE(open.arrived);
  float minX = 1e9f;
  for (const Vector3f& p : open.trail) minX = std::min(minX, p.x());
  EXPECT_LT(minX, 6.0f) << "the open way is round the west end";

  const ScenarioResult r = camctl::scenarios::runCrossing(hall(), lockStepped(spec));
  print("door", r);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const CameraRecord& dynamic = r.cameras[0];
  EXPECT_TRUE(r.arrived);
  EXPECT_FALSE(r.blocked);
  EXPECT_EQ(r.status, camctl::PlanStatus::Complete);
  EXPECT_LT((r.finalCamera - spec.end).norm(), 1e-2f);
  float maxX = -1e9f;
  for (const Vector3f& p : r.trail) {
    maxX = std::max(maxX, p.x());
    EXPECT_GT(door.distance(p, 1e9), spec.cameraRadius - 1e-3f) << p.transpose();
  }
  EXPECT_GT(maxX, 18.0f) << "the alternative way round the east end";
  EXPECT_EQ(dynamic.collisions, 0);
  EXPECT_EQ(dynamic.jumps, 0);
  // The path planned before the door closed runs into it.
  EXPECT_GT(r.cameras[1].collisions, 0);
}

TEST(DynamicScenarios, FollowCameraDashingRoundCornersAndUpPlatforms) {
  // From the west platform down, east along the south side, up onto the east platform,
  // round the wall's east end and west along the north side.
  DashSpec spec;
  spec.route = camctl::scenarios::dashRoute();
  spec.avatarSpeed = 5.0;
  spec.cameraSpeed = 8.0;
  const ScenarioResult r = camctl::scenarios::runDash(platformHall(), lockStepped(spec));
  print("dash", r);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const CameraRecord &follow = r.cameras[0], &rayCast = r.cameras[1], &limited = r.cameras[2];
  EXPECT_EQ(follow.collisions, 0) << "min clearance " << follow.minClearance;
  EXPECT_EQ(follow.jumps, 0) << "max step " << follow.maxStep;
  EXPECT_GE(r.plannedTransitions, 1u);
  // The plain ray-cast camera teleports; held to the same speed, it loses the avatar more.
  EXPECT_GT(rayCast.jumps, 0);
  EXPECT_LT(follow.occluded, limited.occluded);
  EXPECT_GT(r.followCpuMsPerFrame, 0.0);
}

TEST(DynamicScenarios, TargetSwitchingReachesVisibilityOfTheNewTarget) {
  const camctl::scenarios::Level& level = hall();
  osg::ref_ptr<osgCamCtl::SpectatorManipulator> m =
      new osgCamCtl::SpectatorManipulator(level.roadmap, level.scene);
  m->setMaxSpeed(6.0);
  m->setCameraRadius(0.2f);
  m->setFollowDistance(3.0);
  m->setElevation(0.3);
  camctl::scenarios::RouteAvatar south({{4, 3, 1}, {12, 3, 1}}, 1.5);
  camctl::scenarios::RouteAvatar north({{14, 10, 1}, {8, 10, 1}}, 1.0);
  m->addTarget(south.node());
  m->addTarget(north.node());
  const double frame = 1.0 / 30.0;
  int switchedAt = -1, visibleAt = -1;
  for (int i = 0; i < 450 && visibleAt < 0; ++i) {
    const double time = i * frame;
    south.moveTo(time);
    north.moveTo(time);
    if (i == 45) {
      m->switchTo(1);
      switchedAt = i;
    }
    m->advance(time);
    ASSERT_TRUE(m->getLastError().empty()) << m->getLastError();
    const Vector3f eye = osgCamCtl::toEigen(osg::Vec3f(m->getEye()));
    EXPECT_GE(level.scene->distance(eye), 0.2f - 1e-3f);
    if (switchedAt >= 0 && i > switchedAt + 3 && !level.scene->anyHit(eye, north.at(time)))
      visibleAt = i;
    ASSERT_TRUE(camctl_test::plannerCaughtUp(m->getDynamicPlanner())) << "frame " << i;
  }
  ASSERT_GE(visibleAt, 0) << "the new target never came into view";
  std::cout << "[ figures  ] switch: new target in sight " << (visibleAt - switchedAt) * frame
            << " s after the switch" << std::endl;
  EXPECT_EQ(m->getCurrentTarget(), 1);
}
