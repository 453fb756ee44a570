// SpectatorManipulator (thesis ch. 3 §4.3, Fig. 20): switching between two players on
// either side of the divided hall's wall gives a continuous, collision-free flight round
// the wall that ends behind the new target, looking at it, while that target keeps moving.
// Frames run in lock step with the planning thread (PlannerLockStep.h).
#include "osgCamCtl/SpectatorManipulator.h"

#include <gtest/gtest.h>

#include <osgGA/EventQueue>
#include <osgGA/GUIActionAdapter>

#include <iostream>
#include <limits>

#include "FollowScenes.h"
#include "PlannerLockStep.h"
#include "camctl/Error.h"

using namespace follow_test;
using osgCamCtl::SpectatorManipulator;

namespace {

constexpr double kMaxSpeed = 6.0;

osg::ref_ptr<SpectatorManipulator> makeSpectator() {
  return follow_test::cameraInHall<SpectatorManipulator>(kMaxSpeed, kRadius);
}

class NoActions : public osgGA::GUIActionAdapter {
 public:
  void requestRedraw() override {}
  void requestContinuousUpdate(bool) override {}
  void requestWarpPointer(float, float) override {}
};

}  // namespace

TEST(SpectatorManipulator, SwitchingFliesContinuouslyToTheNewMovingTarget) {
  osg::ref_ptr<SpectatorManipulator> m = makeSpectator();
  Avatar south({{4, 3, 1}, {14, 3, 1}}, 2.0);
  Avatar north({{16, 10, 1}, {6, 10, 1}}, 1.0);
  m->addTarget(south.node());
  m->addTarget(north.node());
  EXPECT_EQ(m->getCurrentTarget(), 0);
  EXPECT_EQ(m->getTrackedNode(), south.node());

  double time = 0.0;
  osg::Vec3d previous;
  double maxStep = 0.0;
  float minClearance = std::numeric_limits<float>::infinity();
  auto frame = [&](int i) {
    time = i * kFrame;
    south.moveTo(time);
    north.moveTo(time);
    m->advance(time);
    ASSERT_TRUE(camctl_test::plannerCaughtUp(m->getDynamicPlanner())) << "frame " << i;
    if (i > 0) maxStep = std::max(maxStep, (m->getEye() - previous).length());
    previous = m->getEye();
    minClearance = std::min(minClearance, follow_test::clearance(m->getEye()));
  };
  int i = 0;
  for (; i < 30; ++i) frame(i);
  EXPECT_TRUE(follow_test::sees(m->getEye(), south.at(time)));
  EXPECT_FALSE(follow_test::sees(m->getEye(), north.at(time))) << "the wall hides the other";
  const osg::Vec3d before = m->getEye();

  m->switchTo(1);
  EXPECT_EQ(m->getCurrentTarget(), 1);
  EXPECT_EQ(m->getTrackedNode(), north.node());
  frame(i++);
  EXPECT_TRUE(m->isSwitching());
  int firstSight = -1;
  const int switchFrame = i;
  for (; i < switchFrame + 450 && (m->isSwitching() || i < switchFrame + 30); ++i) {
    frame(i);
    if (firstSight < 0 && follow_test::sees(m->getEye(), north.at(time))) firstSight = i;
  }
  EXPECT_FALSE(m->isSwitching()) << "the transition ended";
  for (int k = 0; k < 30; ++k, ++i) frame(i);
  // Continuous and collision-free all the way.
  EXPECT_LE(maxStep, kMaxSpeed * kFrame * (1.0 + 1e-3));
  EXPECT_GE(minClearance, kRadius - 1e-3f);
  // It travelled (no cut), brought the new target into view, and ended behind it.
  EXPECT_GT((m->getEye() - before).length(), 5.0);
  EXPECT_GE(firstSight, 0);
  const osg::Vec3d target = north.at(time);
  EXPECT_TRUE(follow_test::sees(m->getEye(), target));
  EXPECT_LT((m->getEye() - target).length(), m->getFollowDistance() + 0.5);
  EXPECT_GT(m->getEye().x(), target.x()) << "behind the westbound target";
  EXPECT_GT(m->getLookDirection() * (target - m->getEye()) / (target - m->getEye()).length(), 0.95);
  std::cout << "[ figures  ] new target in sight " << (firstSight - switchFrame)
            << " frames after the switch, max step " << maxStep << " (limit " << kMaxSpeed * kFrame
            << ")" << std::endl;
}

TEST(SpectatorManipulator, TheSwitchKeyCyclesThroughTheTargets) {
  osg::ref_ptr<SpectatorManipulator> m = makeSpectator();
  Avatar a({{4, 3, 1}}, 1.0), b({{16, 10, 1}}, 1.0), c({{20, 5, 1}}, 1.0);
  m->addTarget(a.node());
  m->addTarget(b.node());
  m->addTarget(c.node());
  EXPECT_EQ(m->getSwitchKey(), osgGA::GUIEventAdapter::KEY_Tab);  // 't' is osgviewer's
  m->setSwitchKey('k');
  NoActions actions;
  osg::ref_ptr<osgGA::EventQueue> events = new osgGA::EventQueue;
  m->advance(0.0);
  osg::ref_ptr<osgGA::GUIEventAdapter> other = events->keyPress('t');
  EXPECT_FALSE(m->handle(*other, actions));
  EXPECT_EQ(m->getCurrentTarget(), 0);
  osg::ref_ptr<osgGA::GUIEventAdapter> key = events->keyPress('k');
  for (const int expected : {1, 2, 0}) {
    EXPECT_TRUE(m->handle(*key, actions));
    EXPECT_EQ(m->getCurrentTarget(), expected);
    EXPECT_EQ(m->getTrackedNode(), m->getTarget(expected));
    m->advance(kFrame * (expected + 1));
    EXPECT_TRUE(m->isSwitching());
  }
  // Switching to the current target changes nothing.
  const std::size_t transitions = m->getPlannedTransitions();
  m->switchTo(0);
  m->advance(1.0);
  EXPECT_EQ(m->getPlannedTransitions(), transitions);
}

TEST(SpectatorManipulator, BadInputThrows) {
  EXPECT_THROW(osg::ref_ptr<SpectatorManipulator>(new SpectatorManipulator(nullptr, hall().scene)),
               camctl::Error);
  EXPECT_THROW(
      osg::ref_ptr<SpectatorManipulator>(new SpectatorManipulator(hall().roadmap, nullptr)),
      camctl::Error);
  osg::ref_ptr<SpectatorManipulator> m = makeSpectator();
  EXPECT_THROW(m->nextTarget(), camctl::Error);
  EXPECT_THROW(m->switchTo(0), camctl::Error);
  EXPECT_THROW(m->addTarget(nullptr), camctl::Error);
  EXPECT_EQ(m->getCurrentTarget(), -1);
  {
    Avatar gone({{4, 3, 1}}, 1.0);
    m->addTarget(gone.node());
    Avatar kept({{8, 3, 1}}, 1.0);
    m->addTarget(kept.node());
    EXPECT_THROW(m->switchTo(2), camctl::Error);
    m->switchTo(1);
  }
  // Both nodes are gone now: observed, not owned.
  EXPECT_EQ(m->getTarget(0), nullptr);
  EXPECT_THROW(m->switchTo(0), camctl::Error);
  EXPECT_NO_THROW(m->advance(0.0));  // nothing to follow: the camera stays
  try {
    m->switchTo(7);
  } catch (const camctl::Error& e) {
    EXPECT_NE(std::string(e.what()).find("target 7"), std::string::npos) << e.what();
  }
}
