// PlannedCameraManipulator: the events every planned camera shares, as
// osgGA::StandardManipulator handles them — the mouse orbits, pans and zooms a camera at
// rest about its focus without ever entering the geometry (a wall stops it), the wheel
// zooms, Space goes home, getUsage() lists the bindings, and switching through
// osgGA::KeySwitchMatrixManipulator keeps the view. Real events through the viewer's event
// queue of a headless osgViewer, in the divided hall (TransitionManipulator as the camera).
#include "osgCamCtl/PlannedCameraManipulator.h"

#include <gtest/gtest.h>

#include <osg/ApplicationUsage>
#include <osgGA/KeySwitchMatrixManipulator>
#include <osgGA/TrackballManipulator>

#include <functional>

#include "TransitionScenes.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/TransitionManipulator.h"

using osgCamCtl::TransitionManipulator;
using transition_test::Flight;
using transition_test::hall;

namespace {

const osg::Vec3d kUp(0, 0, 1);
constexpr float kRadius = 0.2f;

osg::ref_ptr<TransitionManipulator> makeCamera() {
  osg::ref_ptr<TransitionManipulator> m = new TransitionManipulator(hall().roadmap.get());
  m->setCameraRadius(kRadius);
  return m;
}

void placeAt(TransitionManipulator& m, const osg::Vec3d& eye, const osg::Vec3d& center) {
  m.setByMatrix(osg::Matrixd::inverse(osg::Matrixd::lookAt(eye, center, kUp)));
  m.setNavigationCenter(center);
}

float clearance(const osg::Vec3d& eye) {
  return hall().roadmap->getCollision()->distance(osgCamCtl::toEigen(osg::Vec3f(eye)));
}

// A left / middle / right button drag from (x0, y0) to (x1, y1) in window pixels (48 x 48),
// in `steps` motion events, one frame each.
void drag(Flight& flight, int button, float x0, float y0, float x1, float y1, int steps = 6,
          int modifiers = 0) {
  flight.events().getCurrentEventState()->setModKeyMask(modifiers);
  flight.events().mouseButtonPress(x0, y0, button);
  flight.frame();
  for (int i = 1; i <= steps; ++i) {
    const float t = static_cast<float>(i) / static_cast<float>(steps);
    flight.events().mouseMotion(x0 + (x1 - x0) * t, y0 + (y1 - y0) * t);
    flight.frame();
  }
  flight.events().mouseButtonRelease(x1, y1, button);
  flight.frame();
  flight.events().getCurrentEventState()->setModKeyMask(0);
}

}  // namespace

TEST(PlannedCameraManipulator, LeftDragOrbitsAboutTheFocusAtTheSameDistance) {
  osg::ref_ptr<TransitionManipulator> m = makeCamera();
  Flight flight(m.get());
  const osg::Vec3d center(12, 3.5, 2);  // 1.5 from the eye: the orbit clears floor and ceiling
  placeAt(*m, {12, 2, 2}, center);
  flight.frame();
  const osg::Vec3d before = m->getEye();
  drag(flight, 1, 24, 24, 34, 24);
  EXPECT_GT((m->getEye() - before).length(), 0.3);
  EXPECT_NEAR((m->getEye() - center).length(), 1.5, 1e-6);
  EXPECT_LT((m->getLookDirection() - (center - m->getEye()) / 1.5).length(), 1e-6);
  EXPECT_NEAR(m->getEye().z(), center.z(), 1e-6);  // a horizontal drag turns about the up axis
  EXPECT_GE(clearance(m->getEye()), kRadius - 1e-4f);
  // A vertical drag changes the elevation, off the poles.
  drag(flight, 1, 24, 24, 24, 4, 20);
  EXPECT_GT(std::abs(m->getEye().z() - center.z()), 0.3);
  EXPECT_NEAR((m->getEye() - center).length(), 1.5, 1e-6);
  EXPECT_LT(std::abs((m->getEye() - center) * kUp) / 1.5, std::sin(1.5) + 1e-9);
}

TEST(PlannedCameraManipulator, WheelAndRightDragZoomAndStopAtTheWall) {
  osg::ref_ptr<TransitionManipulator> m = makeCamera();
  Flight flight(m.get());
  // Looking south from in front of the dividing wall (y = 6.8): zooming out backs toward it.
  const osg::Vec3d center(12, 3, 2);
  placeAt(*m, {12, 5, 2}, center);
  flight.frame();
  for (int i = 0; i < 40; ++i) {
    flight.events().mouseScroll(osgGA::GUIEventAdapter::SCROLL_DOWN);
    flight.frame();
    ASSERT_GE(clearance(m->getEye()), kRadius - 1e-4f) << "step " << i << ": " << m->getEye().y();
  }
  EXPECT_LT(m->getEye().y(), 6.8 - kRadius + 1e-4);
  EXPECT_GT(m->getEye().y(), 6.8 - kRadius - 0.1);  // it got there: the wall stopped it
  // The wheel up comes closer, and never closer than the camera radius to the centre.
  for (int i = 0; i < 60; ++i) {
    flight.events().mouseScroll(osgGA::GUIEventAdapter::SCROLL_UP);
    flight.frame();
  }
  EXPECT_LT((m->getEye() - center).length(), 0.5);
  EXPECT_GE((m->getEye() - center).length(), 2.0 * kRadius - 1e-9);
  // A right drag upward comes closer too; downward goes away.
  const double near = (m->getEye() - center).length();
  drag(flight, 3, 24, 24, 24, 44);
  EXPECT_NE((m->getEye() - center).length(), near);
}

TEST(PlannedCameraManipulator, NoGestureEverPutsTheEyeIntoTheGeometry) {
  osg::ref_ptr<TransitionManipulator> m = makeCamera();
  Flight flight(m.get());
  placeAt(*m, {3, 3, 2}, {5, 5, 1});
  flight.frame();
  // Long orbits, pans (middle and Ctrl + left) and zooms in every direction, against the
  // outer walls, the floor, the ceiling and the dividing wall.
  struct Gesture {
    int button;
    float x1, y1;
    int modifiers;
  };
  const Gesture gestures[] = {{1, 47, 24, 0},
                              {1, 24, 0, 0},
                              {2, 0, 24, 0},
                              {2, 24, 47, 0},
                              {1, 0, 0, osgGA::GUIEventAdapter::MODKEY_CTRL},
                              {3, 24, 0, 0},
                              {1, 47, 47, 0},
                              {2, 47, 0, 0}};
  for (int round = 0; round < 4; ++round)
    for (const Gesture& g : gestures) {
      drag(flight, g.button, 24, 24, g.x1, g.y1, 12, g.modifiers);
      ASSERT_GE(clearance(m->getEye()), kRadius - 1e-4f)
          << m->getEye().x() << ' ' << m->getEye().y() << ' ' << m->getEye().z();
      const osg::Vec3d e = m->getEye();
      ASSERT_TRUE(e.x() > 0 && e.x() < 24 && e.y() > 0 && e.y() < 12 && e.z() > 0 && e.z() < 4);
    }
}

TEST(PlannedCameraManipulator, TheMouseLeavesAFlyingCameraAlone) {
  osg::ref_ptr<TransitionManipulator> m = makeCamera();
  Flight flight(m.get());
  placeAt(*m, {2, 4, 2}, {12, 1, 1});
  flight.frame();
  m->transitionTo({22, 4, 2}, osg::Vec3d(12, 1, 1));
  flight.frame();
  ASSERT_TRUE(m->isMoving());
  for (int i = 0; i < 5; ++i) {
    flight.events().mouseScroll(osgGA::GUIEventAdapter::SCROLL_UP);
    drag(flight, 1, 24, 24, 40, 30, 2);
    // The eye is where the planned path says, not where a gesture would put it.
    const float s = static_cast<float>(m->getDistanceTravelled());
    EXPECT_LT((m->getEye() - osg::Vec3d(osgCamCtl::toOsg(m->getPlan()->path.position(s)))).length(),
              1e-4);
  }
}

TEST(PlannedCameraManipulator, SpaceGoesHomeAndUsageListsEveryBinding) {
  osg::ref_ptr<TransitionManipulator> m = makeCamera();
  m->addStation({20, 4, 2}, {12, 1, 1});
  Flight flight(m.get());
  m->setHomePosition({4, 4, 2}, {8, 4, 2}, kUp);
  placeAt(*m, {10, 10, 3}, {12, 1, 1});
  flight.events().keyPress(' ');
  flight.frame();
  EXPECT_LT((m->getEye() - osg::Vec3d(4, 4, 2)).length(), 1e-9);
  EXPECT_LT((m->getNavigationCenter() - osg::Vec3d(8, 4, 2)).length(), 1e-9);

  osg::ref_ptr<osg::ApplicationUsage> usage = new osg::ApplicationUsage;
  m->getUsage(*usage);
  const osg::ApplicationUsage::UsageMap& bindings = usage->getKeyboardMouseBindings();
  for (const char* binding :
       {"TransitionManipulator: Left drag",
        "TransitionManipulator: Middle drag or Ctrl + left drag",
        "TransitionManipulator: Right drag or wheel", "TransitionManipulator: Space",
        "TransitionManipulator: Shift + left click",
        "TransitionManipulator: Wheel during that flight", "TransitionManipulator: n"})
    EXPECT_EQ(bindings.count(binding), 1u) << binding;
}

TEST(PlannedCameraManipulator, KeySwitchingInAndOutKeepsTheView) {
  osg::ref_ptr<TransitionManipulator> planned = makeCamera();
  osg::ref_ptr<osgGA::TrackballManipulator> trackball = new osgGA::TrackballManipulator;
  osg::ref_ptr<osgGA::KeySwitchMatrixManipulator> keys = new osgGA::KeySwitchMatrixManipulator;
  keys->addMatrixManipulator('1', "Trackball", trackball.get());
  keys->addMatrixManipulator('5', "Transition", planned.get());
  Flight flight(keys.get());
  const osg::Matrixd view = osg::Matrixd::lookAt({5, 3, 2}, {12, 5, 1}, kUp);
  trackball->setByInverseMatrix(view);
  flight.frame();
  const auto sameView = [](const osg::Matrixd& a, const osg::Matrixd& b) {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        if (std::abs(a(r, c) - b(r, c)) > 1e-6) return false;
    return true;
  };
  flight.events().keyPress('5');
  flight.frame();
  ASSERT_EQ(keys->getCurrentMatrixManipulator(), planned.get());
  EXPECT_TRUE(sameView(planned->getInverseMatrix(), view));
  EXPECT_TRUE(sameView(flight.context().camera()->getViewMatrix(), view));
  for (int i = 0; i < 10; ++i) flight.frame();  // at rest, it stays
  EXPECT_TRUE(sameView(planned->getInverseMatrix(), view));
  // An orbit with the planned camera, then back to the trackball: it takes over the view.
  drag(flight, 1, 24, 24, 30, 24);
  const osg::Matrixd orbited = planned->getInverseMatrix();
  EXPECT_FALSE(sameView(orbited, view));
  flight.events().keyPress('1');
  flight.frame();
  EXPECT_TRUE(sameView(trackball->getInverseMatrix(), orbited));
}
