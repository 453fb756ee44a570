// FollowManipulator (thesis ch. 3 §4.2, Fig. 18; risk prediction §3.4, Fig. 14/19) in the
// divided hall: an avatar dashing round the wall's end makes the local ray-cast model jump;
// the camera, driven by a headless osgViewer, still moves continuously at no more than its
// maximum speed, never enters the geometry and keeps the avatar in sight most of the time.
// Risk prediction turns the heading toward the hidden side before the avatar turns the
// corner. Bad input throws camctl::Error. Frames run in lock step with the planning thread
// (PlannerLockStep.h): what the camera does does not depend on the machine's load.
#include "osgCamCtl/FollowManipulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

#include <osgGA/GUIActionAdapter>
#include <osgGA/GUIEventAdapter>

#include "FollowScenes.h"
#include "PlannerLockStep.h"
#include "camctl/Error.h"
#include "osgCamCtl/HeadlessContext.h"

using namespace follow_test;
using camctl_test::plannerCaughtUp;
using osgCamCtl::FollowManipulator;

namespace {

constexpr double kMaxSpeed = 8.0;
const double kNan = std::numeric_limits<double>::quiet_NaN();

osg::ref_ptr<FollowManipulator> makeFollow() {
  osg::ref_ptr<FollowManipulator> m =
      follow_test::cameraInHall<FollowManipulator>(kMaxSpeed, kRadius);
  m->setJumpThreshold(0.8);
  return m;
}

// Along the south wall east, up the east wall north, along the north side west: at each
// 90° turn the ray-cast camera swings round and is pulled in by the outer wall it now
// points through.
Avatar dashRoundTheWall() {
  return Avatar({{3, 1.2, 1}, {22.5, 1.2, 1}, {22.5, 9.5, 1}, {6, 9.5, 1}}, 5.0);
}

struct Record {
  int frames = 0;
  int visible = 0;
  int localOccluded = 0;
  double maxStep = 0.0;
  double maxDesiredJump = 0.0;
  float minClearance = std::numeric_limits<float>::infinity();
};

}  // namespace

TEST(FollowManipulator, BridgesTheRayCastJumpsWithoutCollisionsOrCameraJumps) {
  osg::ref_ptr<FollowManipulator> m = makeFollow();
  Avatar avatar = dashRoundTheWall();
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->addChild(hall().node.get());
  root->addChild(avatar.node());
  m->setTrackedNode(avatar.node());

  osgCamCtl::HeadlessContext context(32, 32);
  context.setSceneData(root.get());
  context.camera()->setProjectionMatrixAsPerspective(70.0, 1.0, 0.05, 100.0);
  context.viewer().setCameraManipulator(m.get(), false);

  Record r;
  osg::Vec3d previousEye, previousDesired;
  const int frames = static_cast<int>(avatar.duration() / kFrame) + 45;
  for (int i = 0; i <= frames; ++i) {
    const double time = i * kFrame;
    avatar.moveTo(time);
    context.makeCurrent();
    context.viewer().frame(time);
    ASSERT_TRUE(plannerCaughtUp(m->getDynamicPlanner())) << "frame " << i;
    ASSERT_TRUE(m->getLastError().empty()) << m->getLastError();
    const osg::Vec3d eye = m->getEye();
    // The viewer took the manipulator's view.
    EXPECT_TRUE(context.camera()->getViewMatrix() == m->getInverseMatrix());
    EXPECT_LT((m->getMatrix().getTrans() - eye).length(), 1e-9);
    r.minClearance = std::min(r.minClearance, follow_test::clearance(eye));
    if (i > 0) {
      r.maxStep = std::max(r.maxStep, (eye - previousEye).length());
      r.maxDesiredJump =
          std::max(r.maxDesiredJump, (m->getDesiredEye() - previousDesired).length());
    }
    previousEye = eye;
    previousDesired = m->getDesiredEye();
    ++r.frames;
    if (follow_test::sees(eye, avatar.at(time))) ++r.visible;
    if (m->isDesiredOccluded()) ++r.localOccluded;
  }
  // The local model teleported (the turns swing the desired camera round, the walls pull
  // it in), and the planner took over for it.
  EXPECT_GT(r.maxDesiredJump, 2.0 * m->getJumpThreshold());
  EXPECT_GT(r.localOccluded, 0);
  EXPECT_GE(m->getPlannedTransitions(), 1u);
  ASSERT_NE(m->getDynamicPlanner(), nullptr);
  EXPECT_GE(m->getDynamicPlanner()->status().plans, 1u);
  EXPECT_TRUE(m->getDynamicPlanner()->status().error.empty())
      << m->getDynamicPlanner()->status().error;
  // ... yet the camera never jumped and never entered the geometry.
  EXPECT_LE(r.maxStep, kMaxSpeed * kFrame * (1.0 + 1e-3));
  EXPECT_GE(r.minClearance, kRadius - 1e-3f);
  // The avatar was in sight most of the time, and at the end the camera is behind it.
  EXPECT_GE(r.visible, r.frames * 3 / 4) << r.visible << " of " << r.frames;
  EXPECT_TRUE(follow_test::sees(m->getEye(), avatar.at(avatar.duration())));
  EXPECT_GT(m->getEye().x(), avatar.at(avatar.duration()).x()) << "behind the westbound avatar";
  std::cout << "[ figures  ] visible " << r.visible << "/" << r.frames << " frames, max step "
            << r.maxStep << " (limit " << kMaxSpeed * kFrame << "), max desired jump "
            << r.maxDesiredJump << ", planned transitions " << m->getPlannedTransitions()
            << ", min clearance " << r.minClearance << std::endl;
  // A new speed reaches the running planner's switch points (eq. 6) without a rebuild; a
  // new camera radius changes the free roadmap, so the planner is rebuilt on demand.
  const camctl::DynamicPlanner* planner = m->getDynamicPlanner();
  m->setMaxSpeed(4.0);
  EXPECT_EQ(m->getDynamicPlanner(), planner);
  EXPECT_FLOAT_EQ(planner->maxSpeed(), 4.0f);
  m->setCameraRadius(0.25f);
  EXPECT_EQ(m->getDynamicPlanner(), nullptr);
}

TEST(FollowManipulator, StaysBehindAWalkingAvatarAndLooksAtIt) {
  osg::ref_ptr<FollowManipulator> m = makeFollow();
  Avatar avatar({{3, 10, 1}, {17, 10, 1}}, 3.0);
  m->setTrackedNode(avatar.node());
  for (int i = 0; i * kFrame < avatar.duration(); ++i) {
    avatar.moveTo(i * kFrame);
    m->advance(i * kFrame);
    ASSERT_TRUE(plannerCaughtUp(m->getDynamicPlanner())) << "frame " << i;
    if (i < 30) continue;  // the camera swung round behind the avatar from its first heading
    const osg::Vec3d target = avatar.at(i * kFrame);
    EXPECT_NEAR(m->getHeading().x(), 1.0, 1e-6);
    EXPECT_NEAR(m->getTargetVelocity().x(), 3.0, 1e-3);
    EXPECT_LT((m->getEye() - m->getDesiredEye()).length(), 0.3) << "frame " << i;
    EXPECT_LT(m->getEye().x(), target.x());
    EXPECT_GT(m->getEye().z(), target.z()) << "elevated";
    EXPECT_GT(m->getLookDirection() * (target - m->getEye()) / (target - m->getEye()).length(),
              0.99);
  }
  // The local model: 3 behind at 0.3 rad elevation, unoccluded in the open hall.
  bool occluded = true;
  const osg::Vec3d desired = m->desiredEye({10, 6, 1}, {1, 0, 0}, &occluded);
  EXPECT_FALSE(occluded);
  EXPECT_NEAR(desired.x(), 10.0 - 3.0 * std::cos(0.3), 1e-9);
  EXPECT_NEAR(desired.z(), 1.0 + 3.0 * std::sin(0.3), 1e-9);
  // Against the west wall: pulled in front of it, the camera radius away.
  const osg::Vec3d pulled = m->desiredEye({1.5, 6, 1}, {1, 0, 0}, &occluded);
  EXPECT_TRUE(occluded);
  EXPECT_GE(follow_test::clearance(pulled), kRadius - 1e-3f);
  EXPECT_GT(pulled.x(), kRadius);
  EXPECT_LT(pulled.x(), 1.5);
}

TEST(FollowManipulator, RiskPredictionTurnsTheHeadingTowardTheHiddenSideBeforeTheCorner) {
  // Running east along the north side toward the wall's end, then south round it: the
  // region behind the wall (south-east) is hidden from a camera following behind.
  auto run = [](bool risk, double* minHeadingY, bool* found) {
    osg::ref_ptr<FollowManipulator> m = makeFollow();
    m->setRiskPrediction(risk);
    m->setRiskLookahead(2.0f);
    Avatar avatar({{8, 9.5, 1.5}, {20, 9.5, 1.5}, {20, 2, 1.5}}, 5.0);
    m->setTrackedNode(avatar.node());
    *minHeadingY = 0.0;
    *found = false;
    for (int i = 0; avatar.at(i * kFrame).x() < 17.0; ++i) {  // before the corner
      avatar.moveTo(i * kFrame);
      m->advance(i * kFrame);
      ASSERT_TRUE(plannerCaughtUp(m->getDynamicPlanner()));
      *minHeadingY = std::min(*minHeadingY, m->getHeading().y());
      if (m->getRisk()) {
        *found = true;
        EXPECT_LT(m->getRisk()->visibility, m->getRiskThreshold());
        EXPECT_NEAR(m->getHeading().length(), 1.0, 1e-6);
        EXPECT_NEAR(m->getHeading().z(), 0.0, 1e-9);
      }
    }
  };
  double withRisk = 0.0, without = 0.0;
  bool found = false, foundWithout = false;
  run(true, &withRisk, &found);
  run(false, &without, &foundWithout);
  EXPECT_TRUE(found);
  EXPECT_FALSE(foundWithout);
  EXPECT_LT(withRisk, -0.2) << "heading turned south, toward the hidden region";
  EXPECT_NEAR(without, 0.0, 1e-6) << "without risk prediction the heading stays east";
}

TEST(FollowManipulator, BadInputThrows) {
  EXPECT_THROW(osg::ref_ptr<FollowManipulator>(new FollowManipulator(nullptr, hall().scene)),
               camctl::Error);
  EXPECT_THROW(osg::ref_ptr<FollowManipulator>(new FollowManipulator(hall().roadmap, nullptr)),
               camctl::Error);
  EXPECT_THROW(osg::ref_ptr<FollowManipulator>(
                   new FollowManipulator(std::make_shared<const camctl::Roadmap>(), hall().scene)),
               camctl::Error);
  osg::ref_ptr<FollowManipulator> m = makeFollow();
  EXPECT_THROW(m->setTrackedNode(nullptr), camctl::Error);
  EXPECT_THROW(m->setRoadmap(nullptr, hall().scene), camctl::Error);
  EXPECT_THROW(m->setFollowDistance(kNan), camctl::Error);
  EXPECT_THROW(m->setFollowDistance(0.0), camctl::Error);
  EXPECT_THROW(m->setElevation(kNan), camctl::Error);
  EXPECT_THROW(m->setElevation(2.0), camctl::Error);
  EXPECT_THROW(m->setMaxSpeed(kNan), camctl::Error);
  EXPECT_THROW(m->setMaxSpeed(-1.0), camctl::Error);
  EXPECT_THROW(m->setCameraRadius(std::nanf("")), camctl::Error);
  EXPECT_THROW(m->setCameraRadius(-0.1f), camctl::Error);
  EXPECT_THROW(m->setJumpThreshold(kNan), camctl::Error);
  EXPECT_THROW(m->setJumpThreshold(0.0), camctl::Error);
  EXPECT_THROW(m->setTurnRate(kNan), camctl::Error);
  EXPECT_THROW(m->setRiskLookahead(std::nanf("")), camctl::Error);
  EXPECT_THROW(m->setRiskLookahead(-1.0f), camctl::Error);
  EXPECT_THROW(m->setRiskThreshold(std::nanf("")), camctl::Error);
  EXPECT_THROW(m->setRiskThreshold(0.0f), camctl::Error);
  EXPECT_THROW(m->setRiskThreshold(1.5f), camctl::Error);
  try {
    m->setFollowDistance(kNan);
  } catch (const camctl::Error& e) {
    EXPECT_NE(std::string(e.what()).find("distance"), std::string::npos) << e.what();
  }
  // Rejected values leave the settings as they were.
  EXPECT_DOUBLE_EQ(m->getFollowDistance(), 3.0);
  EXPECT_FLOAT_EQ(m->getCameraRadius(), kRadius);
  // A camera radius no roadmap sphere exceeds leaves no free space: the frame reports it.
  osg::ref_ptr<FollowManipulator> fat = makeFollow();
  fat->setCameraRadius(50.0f);
  Avatar avatar({{3, 3, 1}}, 1.0);
  fat->setTrackedNode(avatar.node());
  EXPECT_THROW(fat->advance(0.0), camctl::Error);
  // Without a roadmap, frames do nothing; without a tracked node, the camera follows its
  // keyboard avatar (below).
  osg::ref_ptr<FollowManipulator> bare = new FollowManipulator;
  EXPECT_NO_THROW(bare->advance(0.0));
  EXPECT_EQ(bare->getDynamicPlanner(), nullptr);
  EXPECT_THROW(bare->setAvatarSpeed(0.0), camctl::Error);
  EXPECT_THROW(bare->setAvatarSpeed(kNan), camctl::Error);
}

namespace {

class NoActions : public osgGA::GUIActionAdapter {
 public:
  void requestRedraw() override {}
  void requestContinuousUpdate(bool) override {}
  void requestWarpPointer(float, float) override {}
};

void key(FollowManipulator& m, int symbol, bool down) {
  osg::ref_ptr<osgGA::GUIEventAdapter> event = new osgGA::GUIEventAdapter;
  event->setEventType(down ? osgGA::GUIEventAdapter::KEYDOWN : osgGA::GUIEventAdapter::KEYUP);
  event->setKey(symbol);
  NoActions actions;
  m.handle(*event, actions);
}

osg::Vec3d avatarAt(const FollowManipulator& m) {
  return osg::Vec3d(m.getAvatar()->getBound().center());
}

}  // namespace

TEST(FollowManipulator, WithoutATrackedNodeTheKeyboardDrivesItsAvatar) {
  osg::ref_ptr<FollowManipulator> m = makeFollow();
  double time = 0.0;
  const auto frames = [&](int count) {
    for (int i = 0; i < count; ++i) {
      m->advance(time += kFrame);
      ASSERT_TRUE(plannerCaughtUp(m->getDynamicPlanner()));
      const osg::Vec3d eye = m->getEye();
      ASSERT_GE(hall().scene->distance({float(eye.x()), float(eye.y()), float(eye.z())}),
                kRadius - 1e-3f);
      const osg::Vec3d a = avatarAt(*m);
      ASSERT_GE(hall().scene->distance({float(a.x()), float(a.y()), float(a.z())}),
                FollowManipulator::kDefaultAvatarRadius - 1e-4f);
    }
  };
  frames(2);
  const osg::Vec3d start = avatarAt(*m);
  ASSERT_NE(m->getDynamicPlanner(), nullptr);  // following the avatar
  frames(10);
  EXPECT_LT((avatarAt(*m) - start).length(), 1e-9);  // no key: it stands
  // D turns right (heading from +y toward +x), then W walks east.
  key(*m, 'd', true);
  frames(static_cast<int>(osg::PI_2 / FollowManipulator::kDefaultAvatarTurnRate / kFrame));
  key(*m, 'd', false);
  key(*m, 'w', true);
  frames(30);
  key(*m, 'w', false);
  const osg::Vec3d walked = avatarAt(*m) - start;
  EXPECT_NEAR(walked.x(), FollowManipulator::kDefaultAvatarSpeed, 0.25);
  EXPECT_LT(std::abs(walked.y()), 0.25);
  frames(60);  // the camera settles behind it (west), looking at it
  EXPECT_LT(m->getEye().x(), avatarAt(*m).x() - 1.0);
  EXPECT_NEAR((m->getEye() - avatarAt(*m)).length(), m->getFollowDistance(), 0.5);
  // Space rises; C sinks; walking into the dividing wall (north) stops at it.
  const double z = avatarAt(*m).z();
  key(*m, ' ', true);
  frames(10);
  key(*m, ' ', false);
  EXPECT_GT(avatarAt(*m).z(), z + 0.5);
  key(*m, 'c', true);
  frames(10);
  key(*m, 'c', false);
  EXPECT_NEAR(avatarAt(*m).z(), z, 0.05);
  key(*m, 'a', true);
  frames(static_cast<int>(osg::PI_2 / FollowManipulator::kDefaultAvatarTurnRate / kFrame));
  key(*m, 'a', false);
  key(*m, 'w', true);
  frames(90);
  key(*m, 'w', false);
  EXPECT_LT(avatarAt(*m).y(), 6.8 - FollowManipulator::kDefaultAvatarRadius + 1e-3);
  // With a tracked node the keys are not the avatar's.
  Avatar tracked({{4, 3, 1}}, 1.0);
  m->setTrackedNode(tracked.node());
  const osg::Vec3d parked = avatarAt(*m);
  key(*m, 'w', true);
  frames(10);
  EXPECT_LT((avatarAt(*m) - parked).length(), 1e-9);
}

TEST(FollowManipulator, SwitchedInItKeepsTheViewUntilTheAvatarIsDriven) {
  osg::ref_ptr<FollowManipulator> m = makeFollow();
  // As osgGA::KeySwitchMatrixManipulator hands over the previous camera's view.
  const osg::Vec3d eye(4, 3, 2);
  m->setByMatrix(osg::Matrixd::inverse(osg::Matrixd::lookAt(eye, {8, 3, 1.5}, {0, 0, 1})));
  double time = 0.0;
  for (int i = 0; i < 20; ++i) m->advance(time += kFrame);
  EXPECT_LT((m->getEye() - eye).length(), 1e-9);
  // The avatar waits in front of the camera, where it looked.
  EXPECT_LT((avatarAt(*m) - osg::Vec3d(8, 3, 1.5)).length(), 1.5);
  key(*m, 'w', true);
  osg::Vec3d last = m->getEye();
  double maxStep = 0.0;
  for (int i = 0; i < 60; ++i) {
    m->advance(time += kFrame);
    ASSERT_TRUE(plannerCaughtUp(m->getDynamicPlanner())) << "frame " << i;
    maxStep = std::max(maxStep, (m->getEye() - last).length());
    last = m->getEye();
  }
  key(*m, 'w', false);
  EXPECT_GT((m->getEye() - eye).length(), 0.5);          // it follows now
  EXPECT_LE(maxStep, m->getMaxSpeed() * kFrame + 1e-6);  // without a jump
}
