// TransitionManipulator (thesis ch. 3 §2.2-2.3): planned transitions flown in an
// osgViewer driven by HeadlessContext frames, with the eye inside the free roadmap, the
// focus in view, exact arrival; event triggers; bad input and replanning while moving;
// moving focus nodes and ball occluders handed to the DynamicPlanner (ch. 3 §3.1-3.2).
#include "osgCamCtl/TransitionManipulator.h"

#include <gtest/gtest.h>

#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ShapeDrawable>
#include <osgGA/EventQueue>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "TransitionScenes.h"
#include "camctl/Error.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/HeadlessContext.h"
#include "osgCamCtl/OcclusionMapRenderer.h"

using osgCamCtl::TransitionManipulator;
using transition_test::Flight;
using transition_test::hall;

namespace {

const osg::Vec3d kStart(2, 4, 2), kEnd(22, 4, 2);
const osg::Vec3d kSouthFocus(12, 1, 1);  // seen from the whole south side, away from the path
const osg::Vec3d kNorthFocus(12, 10, 2);
const osg::Vec3d kUp(0, 0, 1);
using transition_test::kFrame;
const double kNan = std::numeric_limits<double>::quiet_NaN();

osg::ref_ptr<TransitionManipulator> makeManipulator() {
  osg::ref_ptr<TransitionManipulator> m = new TransitionManipulator(hall().roadmap.get());
  m->setMaxSpeed(6.0);
  m->setMaxAcceleration(6.0);
  m->setCameraRadius(0.2f);
  return m;
}

void placeAt(TransitionManipulator& m, const osg::Vec3d& eye, const osg::Vec3d& center) {
  m.setByMatrix(osg::Matrixd::inverse(osg::Matrixd::lookAt(eye, center, kUp)));
}

// Flies until the manipulator is idle; returns the frames it took.
int flyToTheEnd(Flight& flight, TransitionManipulator& m, int maxFrames = 3000) {
  int frames = 0;
  while (m.isMoving() && frames < maxFrames) {
    flight.frame();
    ++frames;
  }
  return frames;
}

}  // namespace

TEST(TransitionManipulator, FliesThePlannedPathInsideTheFreeRoadmapKeepingTheFocusInView) {
  osg::ref_ptr<TransitionManipulator> m = makeManipulator();
  Flight flight(m.get());
  placeAt(*m, kStart, kSouthFocus);
  flight.frame();
  m->transitionTo(kEnd, kSouthFocus);
  ASSERT_TRUE(m->isMoving());
  ASSERT_NE(m->getPlan(), nullptr);
  EXPECT_EQ(m->getPlan()->status, camctl::PlanStatus::Complete);
  EXPECT_TRUE(m->getPlan()->warnings.empty());
  EXPECT_GT(m->getPlan()->path.length(), 19.0f);

  const camctl::TransitionPlanner freeSpace(hall().roadmap->getRoadmap(), m->getPlannerSettings());
  const camctl::CollisionScene& collision = *hall().roadmap->getCollision();
  int frames = 0;
  double previousProgress = 0.0;
  while (m->isMoving() && frames < 3000) {
    flight.frame();
    ++frames;
    const osg::Vec3d eye = m->getMatrix().getTrans();
    EXPECT_LT((eye - m->getEye()).length(), 1e-9);
    EXPECT_TRUE(freeSpace.inside(osgCamCtl::toEigen(osg::Vec3f(eye)))) << "frame " << frames;
    EXPECT_GE(collision.distance(osgCamCtl::toEigen(osg::Vec3f(eye))), 0.2f - 1e-3f);
    // The viewer took the manipulator's view, and the focus is in it.
    EXPECT_TRUE(flight.context().camera()->getViewMatrix() == m->getInverseMatrix());
    EXPECT_TRUE(flight.inView(kSouthFocus)) << "frame " << frames;
    EXPECT_LE(m->getSpeed(), 6.0 + 1e-9);
    EXPECT_GE(m->getProgress(), previousProgress);
    previousProgress = m->getProgress();
    // The up axis stays fixed: the camera's side vector is horizontal.
    EXPECT_NEAR(m->getMatrix()(0, 2), 0.0, 1e-9);
  }
  EXPECT_FALSE(m->isMoving());
  // ≥ length / v_max plus easing in and out, at 30 Hz.
  EXPECT_GT(frames, static_cast<int>(19.0 / 6.0 * 30.0));
  EXPECT_LT((m->getEye() - kEnd).length(), 1e-4);
  EXPECT_EQ(m->getProgress(), 1.0);
  EXPECT_NEAR(m->getDistanceTravelled(), m->getPlan()->path.length(), 1e-3);
  EXPECT_EQ(m->getSpeed(), 0.0);
  EXPECT_TRUE(flight.inView(kSouthFocus));
}

TEST(TransitionManipulator, FollowsAMovingFocusNode) {
  osg::ref_ptr<TransitionManipulator> m = makeManipulator();
  m->setTurnRate(4.0);
  Flight flight(m.get());
  // The "avatar": a small box walking east along the south wall.
  osg::ref_ptr<osg::MatrixTransform> avatar = new osg::MatrixTransform;
  osg::ref_ptr<osg::Geode> body = new osg::Geode;
  body->addDrawable(new osg::ShapeDrawable(new osg::Box({0, 0, 0}, 0.4f)));
  avatar->addChild(body.get());
  avatar->setMatrix(osg::Matrixd::translate(6, 1, 1));
  osg::ref_ptr<osg::Group> world = new osg::Group;
  world->addChild(avatar.get());
  flight.root()->addChild(world.get());
  placeAt(*m, kStart, {6, 1, 1});
  flight.frame();
  m->transitionTo(kEnd, avatar.get());
  EXPECT_LT((m->getFocus() - osg::Vec3d(6, 1, 1)).length(), 1e-6);
  int frames = 0;
  while (m->isMoving() && frames < 3000) {
    const osg::Vec3d at(6 + 0.02 * frames, 1, 1);
    avatar->setMatrix(osg::Matrixd::translate(at));
    flight.frame();
    ++frames;
    EXPECT_LT((m->getFocus() - at).length(), 1e-6);
    EXPECT_TRUE(flight.inView(at)) << "frame " << frames;
  }
  EXPECT_LT((m->getEye() - kEnd).length(), 1e-4);
}

namespace {

// Moving occluders (ch. 3 §3.2, Fig. 7-8): flies kStart → kEnd with one ball occluder at
// ballAt(frame) (radius `ball`; none before frame `appearsAt`), handed to the
// DynamicPlanner, and checks that the camera arrives at the end, never steps into the ball
// grown by the camera radius, stays in the free roadmap and never moves more than the
// maximum speed per frame.
void flyPastBall(const std::function<osg::Vec3d(int)>& ballAt, float ball, int appearsAt = 0) {
  osg::ref_ptr<TransitionManipulator> m = makeManipulator();
  Flight flight(m.get());
  placeAt(*m, kStart, kSouthFocus);
  flight.frame();
  constexpr double kCameraRadius = 0.2;
  const auto occludersAt = [&](int frame) {
    return frame < appearsAt
               ? std::vector<camctl::Sphere>()
               : std::vector<camctl::Sphere>{{osgCamCtl::toEigen(osg::Vec3f(ballAt(frame))), ball}};
  };
  m->setOccluders(occludersAt(0));
  m->transitionTo(kEnd, kSouthFocus);
  ASSERT_TRUE(m->isMoving()) << m->getLastError();
  const camctl::TransitionPlanner freeSpace(hall().roadmap->getRoadmap(), m->getPlannerSettings());
  int frames = 0;
  osg::Vec3d previous = m->getEye();
  double closest = std::numeric_limits<double>::infinity();
  while (m->isMoving() && frames < 3000) {
    ++frames;
    m->setOccluders(occludersAt(frames));
    flight.frame();
    const osg::Vec3d eye = m->getEye();
    if (frames >= appearsAt) {
      EXPECT_TRUE(m->isReplanning() || !m->isMoving()) << "frame " << frames;
      // The camera's own step never takes it into the grown ball (a ball rolling onto a
      // standing camera is the ball's doing).
      const double before = (previous - ballAt(frames)).length();
      const double after = (eye - ballAt(frames)).length();
      if (after < before) {
        EXPECT_GE(after, ball + kCameraRadius - 1e-3) << "frame " << frames;
      }
      closest = std::min(closest, after);
    }
    EXPECT_LE((eye - previous).length(), 6.0 * kFrame + 1e-4) << "frame " << frames;
    EXPECT_TRUE(freeSpace.inside(osgCamCtl::toEigen(osg::Vec3f(eye)))) << "frame " << frames;
    previous = eye;
  }
  ASSERT_NE(m->getDynamicPlanner(), nullptr);
  const camctl::DynamicPlanner::Status status = m->getDynamicPlanner()->status();
  EXPECT_FALSE(m->isMoving()) << "stalled at " << m->getEye().x() << " " << m->getEye().y() << " "
                              << m->getEye().z() << " after " << frames << " frames, holds "
                              << status.holds << ", plans " << status.plans << ", blocked "
                              << status.blocked;
  EXPECT_LT((m->getEye() - kEnd).length(), 1e-3);
  EXPECT_GE(closest, ball + kCameraRadius - 1e-3);
  EXPECT_GT(status.plans, 1u);
  EXPECT_FALSE(status.blocked);
  // A new speed reaches the dynamic planner's switch points; the planner (and its path) stays.
  const camctl::DynamicPlanner* dynamic = m->getDynamicPlanner();
  m->setMaxSpeed(3.5);
  EXPECT_EQ(m->getDynamicPlanner(), dynamic);
  EXPECT_FLOAT_EQ(dynamic->maxSpeed(), 3.5f);
}

}  // namespace

TEST(TransitionManipulator, AvoidsABallRollingAcrossThePath) {
  // Across the straight south route at x = 12 (y from 1.5 to 5.5 at 1.5 m/s), then
  // resting on it at y = 4.
  flyPastBall(
      [](int frame) {
        return osg::Vec3d(12, frame < 200 ? std::min(5.5, 1.5 + 1.5 * kFrame * frame) : 4.0, 2);
      },
      0.8f);
}

TEST(TransitionManipulator, GoesAroundABallSittingOnThePath) {
  flyPastBall([](int) { return osg::Vec3d(12, 4, 2); }, 1.0f);
}

TEST(TransitionManipulator, PassesABallBesideThePath) {
  flyPastBall([](int) { return osg::Vec3d(12, 2.2, 1.5); }, 0.8f);
}

TEST(TransitionManipulator, AvoidsABallThatAppearsMidFlight) {
  flyPastBall([](int) { return osg::Vec3d(12, 4, 2); }, 1.0f, 40);
}

TEST(TransitionManipulator, AvoidsABigBallThatAppearsMidFlight) {
  flyPastBall([](int) { return osg::Vec3d(12, 3.5, 2); }, 1.5f, 30);
}

TEST(TransitionManipulator, OvertakesABallRollingAlongThePath) {
  // Ahead of the camera, rolling the same way at 1 m/s (x from 9 to 16): the camera
  // overtakes it on a route around it.
  flyPastBall([](int frame) { return osg::Vec3d(std::min(16.0, 9 + 1.0 * kFrame * frame), 4, 2); },
              1.0f, 20);
}

TEST(TransitionManipulator, GpuOcclusionMapsDriveTheRefinement) {
  // The synchronous GPU renderer as the map source (its own context, inside the viewer's
  // event traversal), on a route that crosses spheres of partial visibility.
  osg::ref_ptr<osgCamCtl::OcclusionMapRenderer> gpu =
      new osgCamCtl::OcclusionMapRenderer(hall().node.get());
  osg::ref_ptr<TransitionManipulator> m =
      new TransitionManipulator(hall().roadmap->getRoadmap(), gpu.get());
  m->setMaxSpeed(8.0);
  m->setMaxAcceleration(8.0);
  Flight flight(m.get());
  placeAt(*m, kStart, kNorthFocus);
  flight.frame();
  m->addStation({21, 2, 2}, kNorthFocus);
  flight.events().keyPress(m->getStationKey());
  flight.frame();
  ASSERT_TRUE(m->isMoving()) << m->getLastError();
  EXPECT_GT(m->getPlan()->refinement.occlusionMaps, 0u);
  EXPECT_GT(gpu->renderedMaps(), 0u);
  flyToTheEnd(flight, *m);
  EXPECT_LT((m->getEye() - osg::Vec3d(21, 2, 2)).length(), 1e-4);
  // The viewer's own rendering was not disturbed by the maps' context.
  EXPECT_LT(*reinterpret_cast<const float*>(flight.context().depth()->data(24, 24)), 1.0f);
}

TEST(TransitionManipulator, StationKeyAndUserEventsTriggerTransitions) {
  osg::ref_ptr<TransitionManipulator> m = makeManipulator();
  m->setStationKey('s');
  m->addStation(kEnd, kSouthFocus);
  m->addStation(kStart, kSouthFocus);
  Flight flight(m.get());
  placeAt(*m, kStart, kSouthFocus);
  flight.frame();
  // Other keys are left alone.
  flight.events().keyPress('x');
  flight.frame();
  EXPECT_FALSE(m->isMoving());
  EXPECT_EQ(m->getStationIndex(), -1);

  m->setHighlightPath(true);
  flight.events().keyPress('s');
  flight.frame();
  EXPECT_TRUE(m->isMoving());
  EXPECT_EQ(m->getStationIndex(), 0);
  // The plan is shown on the roadmap node, from the start to the station.
  const std::vector<osg::Vec3>& shown = hall().roadmap->getHighlightedPath();
  ASSERT_GE(shown.size(), 2u);
  EXPECT_LT((osg::Vec3d(shown.front()) - kStart).length(), 1e-4);
  EXPECT_LT((osg::Vec3d(shown.back()) - kEnd).length(), 1e-4);
  m->setHighlightPath(false);
  flyToTheEnd(flight, *m);
  EXPECT_LT((m->getEye() - kEnd).length(), 1e-4);
  flight.events().keyPress('s');
  flight.frame();
  EXPECT_EQ(m->getStationIndex(), 1);
  flyToTheEnd(flight, *m);
  EXPECT_LT((m->getEye() - kStart).length(), 1e-4);

  // A USER event carrying a target.
  const osg::Vec3d target(20, 10, 2.5);
  flight.events().userEvent(new TransitionManipulator::Target(target, kNorthFocus));
  flight.frame();
  ASSERT_TRUE(m->isMoving());
  EXPECT_LT((m->getFocus() - kNorthFocus).length(), 1e-9);
  EXPECT_LT((osgCamCtl::toOsg(m->getPlan()->path.position(m->getPlan()->path.length())) -
             osg::Vec3f(target))
                .length(),
            1e-4);
  flyToTheEnd(flight, *m);
  EXPECT_LT((m->getEye() - target).length(), 1e-4);
  EXPECT_TRUE(m->getLastError().empty());

  // A NaN target from an event is rejected; the camera stays where it is.
  flight.events().userEvent(new TransitionManipulator::Target({kNan, 1, 1}, kNorthFocus));
  flight.frame();
  EXPECT_FALSE(m->isMoving());
  EXPECT_NE(m->getLastError().find("end (nan, 1, 1) is not finite"), std::string::npos)
      << m->getLastError();
  EXPECT_LT((m->getEye() - target).length(), 1e-4);
}

TEST(TransitionManipulator, TransitionWhileMovingReplansFromTheCurrentPosition) {
  osg::ref_ptr<TransitionManipulator> m = makeManipulator();
  Flight flight(m.get());
  placeAt(*m, kStart, kSouthFocus);
  flight.frame();
  m->transitionTo(kEnd, kSouthFocus);
  for (int i = 0; i < 40; ++i) flight.frame();
  ASSERT_TRUE(m->isMoving());
  const osg::Vec3d here = m->getEye();
  const double speed = m->getSpeed();
  EXPECT_GT(speed, 1.0);
  const osg::Vec3d other(20, 10, 2.5);
  m->transitionTo(other, kNorthFocus);
  ASSERT_TRUE(m->isMoving());
  // The new path starts where the camera is, at the speed it had.
  EXPECT_LT((osgCamCtl::toOsg(m->getPlan()->path.position(0.0f)) - osg::Vec3f(here)).length(),
            1e-4);
  EXPECT_NEAR(m->getProfile().initialSpeed(), speed, 1e-9);
  flight.frame();
  EXPECT_LE((m->getEye() - here).length(), (speed + 6.0 * kFrame) * kFrame + 1e-6);
  flyToTheEnd(flight, *m);
  EXPECT_LT((m->getEye() - other).length(), 1e-4);
}

TEST(TransitionManipulator, BadInput) {
  osg::ref_ptr<TransitionManipulator> m = makeManipulator();
  Flight flight(m.get());
  placeAt(*m, kStart, kSouthFocus);
  flight.frame();
  const osg::Vec3d eye = m->getEye();
  try {
    m->transitionTo({kNan, 0, 0}, kSouthFocus);
    FAIL() << "no error";
  } catch (const camctl::Error& error) {
    EXPECT_NE(std::string(error.what()).find("end (nan, 0, 0) is not finite"), std::string::npos)
        << error.what();
  }
  EXPECT_THROW(m->transitionTo(kEnd, osg::Vec3d(0, std::numeric_limits<double>::infinity(), 0)),
               camctl::Error);
  EXPECT_THROW(m->transitionTo(kEnd, static_cast<osg::Node*>(nullptr)), camctl::Error);
  EXPECT_FALSE(m->isMoving());
  EXPECT_EQ(m->getEye(), eye);
  EXPECT_EQ(m->getPlan(), nullptr);
  // Outside the free roadmap: snapped by the planner, with a warning.
  m->transitionTo({40, 4, 2}, kSouthFocus);
  ASSERT_NE(m->getPlan(), nullptr);
  ASSERT_FALSE(m->getPlan()->warnings.empty());
  EXPECT_NE(m->getPlan()->warnings.front().find("outside the free roadmap"), std::string::npos);
  m->stop();
  EXPECT_FALSE(m->isMoving());

  EXPECT_THROW(m->setMaxSpeed(0.0), camctl::Error);
  EXPECT_THROW(m->setMaxAcceleration(kNan), camctl::Error);
  EXPECT_THROW(m->setTurnRate(-1.0), camctl::Error);
  EXPECT_THROW(m->setCameraRadius(-0.5f), camctl::Error);
  EXPECT_THROW(m->setAlpha(std::numeric_limits<float>::infinity()), camctl::Error);
  EXPECT_THROW(m->setOcclusionMapSize(1), camctl::Error);
  EXPECT_THROW(m->setUpAxis({0, 0, 0}), camctl::Error);
  EXPECT_THROW(m->addStation({1, kNan, 1}, kSouthFocus), camctl::Error);
  EXPECT_THROW(m->nextStation(), camctl::Error);  // none

  // Without a roadmap there is nothing to plan on.
  osg::ref_ptr<TransitionManipulator> empty = new TransitionManipulator;
  try {
    empty->transitionTo(kEnd, kSouthFocus);
    FAIL() << "no error";
  } catch (const camctl::Error& error) {
    EXPECT_NE(std::string(error.what()).find("no roadmap"), std::string::npos) << error.what();
  }
}

TEST(TransitionManipulator, MatrixRoundTripAndHome) {
  osg::ref_ptr<TransitionManipulator> m = makeManipulator();
  const osg::Matrixd view = osg::Matrixd::lookAt({3, 3, 2}, {10, 5, 1}, kUp);
  m->setByInverseMatrix(view);
  const osg::Matrixd back = m->getInverseMatrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(back(r, c), view(r, c), 1e-9);
  EXPECT_LT((m->getEye() - osg::Vec3d(3, 3, 2)).length(), 1e-9);
  m->setHomePosition({5, 5, 2}, {6, 5, 2}, kUp);
  m->home(0.0);
  EXPECT_LT((m->getEye() - osg::Vec3d(5, 5, 2)).length(), 1e-9);
  EXPECT_LT((m->getLookDirection() - osg::Vec3d(1, 0, 0)).length(), 1e-9);
  // A copy keeps the settings and the roadmap, and plans on its own.
  osg::ref_ptr<TransitionManipulator> copy =
      dynamic_cast<TransitionManipulator*>(m->clone(osg::CopyOp::SHALLOW_COPY));
  EXPECT_EQ(copy->getCameraRadius(), 0.2f);
  EXPECT_EQ(copy->getMaxSpeed(), 6.0);
  copy->transitionTo({20, 4, 2}, kSouthFocus);
  EXPECT_TRUE(copy->isMoving());
  EXPECT_FALSE(m->isMoving());
}

namespace {

// The first surface along the camera's look direction: under the window's centre.
osg::Vec3d sceneAhead(const TransitionManipulator& m) {
  const camctl::RayHit hit = hall().roadmap->getCollision()->closestHit(
      osgCamCtl::toEigen(osg::Vec3f(m.getEye())),
      osgCamCtl::toEigen(osg::Vec3f(m.getEye() + m.getLookDirection() * 100.0)));
  EXPECT_TRUE(hit.hit);
  return osg::Vec3d(osgCamCtl::toOsg(hit.point));
}

void shiftClick(Flight& flight, float x, float y) {
  flight.events().getCurrentEventState()->setModKeyMask(osgGA::GUIEventAdapter::MODKEY_SHIFT);
  flight.events().mouseButtonPress(x, y, 1);
  flight.events().mouseButtonRelease(x, y, 1);
  flight.frame();
  flight.events().getCurrentEventState()->setModKeyMask(0);
}

bool seesFrom(const osg::Vec3d& eye, const osg::Vec3d& point) {
  const osg::Vec3d back = eye - point;
  return !hall().roadmap->getCollision()->anyHit(
      osgCamCtl::toEigen(osg::Vec3f(eye)),
      osgCamCtl::toEigen(osg::Vec3f(point + back * (0.02 / back.length()))));
}

}  // namespace

TEST(TransitionManipulator, TransitionBeforeSetCameraManipulatorStartsFromTheHomePosition) {
  // The README's order: transitionTo() first, then the viewer places the camera (home()).
  osg::ref_ptr<TransitionManipulator> m = makeManipulator();
  m->setAutoComputeHomePosition(false);
  m->setHomePosition(kStart, kSouthFocus, kUp);
  m->transitionTo(kEnd, kSouthFocus);
  ASSERT_TRUE(m->isMoving());
  Flight flight(m.get());
  ASSERT_TRUE(m->isMoving()) << m->getLastError();
  EXPECT_LT((osgCamCtl::toOsg(m->getPlan()->path.position(0.0f)) - osg::Vec3f(kStart)).length(),
            1e-4);
  flyToTheEnd(flight, *m);
  EXPECT_LT((m->getEye() - kEnd).length(), 1e-4);
  EXPECT_TRUE(flight.inView(kSouthFocus));
  // A transition in flight ends where home() (or setByMatrix) puts the camera.
  m->transitionTo(kStart, kNorthFocus);
  flight.frame();
  m->home(0.0);
  EXPECT_FALSE(m->isMoving());
  EXPECT_LT((m->getEye() - kStart).length(), 1e-9);
}

TEST(TransitionManipulator, ShiftClickFliesToAViewpointOfThePickedPoint) {
  osg::ref_ptr<TransitionManipulator> m = makeManipulator();
  m->setPickDistance(3.0);
  Flight flight(m.get());
  placeAt(*m, {4, 9, 2}, {12, 11.5, 1});  // north of the dividing wall, looking east-north
  flight.frame();
  const osg::Vec3d picked = sceneAhead(*m);
  shiftClick(flight, 23.5f, 23.5f);  // the window's centre (the mouse range is 0..47)
  ASSERT_TRUE(m->isMoving()) << m->getLastError();
  ASSERT_TRUE(m->getInspectedPoint());
  EXPECT_LT((*m->getInspectedPoint() - picked).length(), 1e-3)
      << "picked " << picked.x() << "," << picked.y() << "," << picked.z() << " inspected "
      << m->getInspectedPoint()->x() << "," << m->getInspectedPoint()->y() << ","
      << m->getInspectedPoint()->z();
  const camctl::CollisionScene& scene = *hall().roadmap->getCollision();
  float closest = 1e9f;
  osg::Vec3d last = m->getEye();
  double maxStep = 0.0;
  while (m->isMoving()) {
    flight.frame();
    closest = std::min(closest, scene.distance(osgCamCtl::toEigen(osg::Vec3f(m->getEye()))));
    maxStep = std::max(maxStep, (m->getEye() - last).length());
    last = m->getEye();
  }
  EXPECT_GE(closest, 0.2f - 1e-3f);  // never inside the camera radius
  EXPECT_LE(maxStep, 6.0 * kFrame + 1e-5);
  const double distance = (m->getEye() - picked).length();
  EXPECT_GT(distance, 1.5);
  EXPECT_LT(distance, 6.0);
  EXPECT_TRUE(seesFrom(m->getEye(), picked));
  for (int i = 0; i < 60; ++i) flight.frame();  // the rate-limited look catches up
  EXPECT_TRUE(flight.inView(picked));
  EXPECT_LT((m->getNavigationCenter() - picked).length(), 1e-6);  // the mouse orbits it now
}

TEST(TransitionManipulator, TheWheelDuringAPickFlightReplansItsDistanceWithoutAJump) {
  osg::ref_ptr<TransitionManipulator> m = makeManipulator();
  m->setPickDistance(4.0);
  Flight flight(m.get());
  placeAt(*m, {2, 3, 2}, {22, 3, 1});
  flight.frame();
  m->inspect({23.99, 3, 1.5});  // the east wall
  for (int i = 0; i < 20; ++i) flight.frame();
  ASSERT_TRUE(m->isMoving());
  const osg::Vec3d here = m->getEye();
  const double speed = m->getSpeed();
  flight.events().mouseScroll(osgGA::GUIEventAdapter::SCROLL_DOWN);
  flight.frame();
  EXPECT_NEAR(m->getPickDistance(), 4.0 / 0.85, 1e-9);
  EXPECT_LE((m->getEye() - here).length(), (speed + 6.0 * kFrame) * kFrame + 1e-6);
  flyToTheEnd(flight, *m);
  EXPECT_NEAR((m->getEye() - osg::Vec3d(23.99, 3, 1.5)).length(), 4.0 / 0.85, 1.5);
}

TEST(TransitionManipulator, BadPicksLeaveTheCameraWhereItIs) {
  osg::ref_ptr<TransitionManipulator> m = makeManipulator();
  // Nothing under the mouse: the scene is empty (the sky).
  osg::ref_ptr<osg::Group> nothing = new osg::Group;
  Flight empty(m.get(), nothing.get());
  placeAt(*m, kStart, kSouthFocus);
  empty.frame();
  shiftClick(empty, 24, 24);
  EXPECT_FALSE(m->isMoving());
  EXPECT_NE(m->getLastError().find("hit nothing"), std::string::npos) << m->getLastError();
  EXPECT_LT((m->getEye() - kStart).length(), 1e-9);
  // Inside the dividing wall, or far from any free space: no viewpoint sees it.
  for (const osg::Vec3d& point : {osg::Vec3d(12, 7, 2), osg::Vec3d(300, 300, 300)}) {
    try {
      m->inspect(point);
      FAIL() << "no error";
    } catch (const camctl::Error& error) {
      EXPECT_NE(std::string(error.what()).find("no free roadmap viewpoint"), std::string::npos)
          << error.what();
    }
    EXPECT_FALSE(m->isMoving());
  }
  EXPECT_THROW(m->inspect({kNan, 1, 1}), camctl::Error);
  EXPECT_THROW(m->setPickDistance(0.0), camctl::Error);
  EXPECT_THROW(m->setPickDistance(kNan), camctl::Error);
}

TEST(TransitionManipulator, ARoadmapReadFromAFileGetsItsCollisionFromTheScene) {
  const std::string file = ::testing::TempDir() + "hall.camroadmap";
  hall().roadmap->saveRoadmap(file);
  osg::ref_ptr<osgCamCtl::RoadmapNode> read = new osgCamCtl::RoadmapNode;
  read->loadRoadmap(file);
  ASSERT_EQ(read->getCollision(), nullptr);
  osg::ref_ptr<TransitionManipulator> m = new TransitionManipulator(read.get());
  EXPECT_FALSE(m->isRefining());
  // The viewer hands the manipulator its scene: the hall inside a group with other things.
  osg::ref_ptr<osg::Group> scene = new osg::Group;
  osg::ref_ptr<osg::Geode> decoration = new osg::Geode;
  decoration->addDrawable(new osg::ShapeDrawable(new osg::Box({12, 3, 1}, 0.2f)));
  scene->addChild(decoration.get());
  scene->addChild(read.get());
  scene->addChild(hall().node.get());
  Flight flight(m.get(), scene.get());
  ASSERT_NE(read->getCollision(), nullptr);
  EXPECT_TRUE(m->isRefining());
  EXPECT_EQ(read->getCollision()->triangles().fingerprint(),
            hall().roadmap->getCollision()->triangles().fingerprint());
  // Another scene does not match: no collision, no refinement, still plans.
  osg::ref_ptr<osgCamCtl::RoadmapNode> other = new osgCamCtl::RoadmapNode;
  other->loadRoadmap(file);
  osg::ref_ptr<TransitionManipulator> unrefined = new TransitionManipulator(other.get());
  Flight elsewhere(unrefined.get(), decoration.get());
  EXPECT_EQ(other->getCollision(), nullptr);
  EXPECT_FALSE(unrefined->isRefining());
  placeAt(*unrefined, kStart, kSouthFocus);
  unrefined->transitionTo(kEnd, kSouthFocus);
  EXPECT_TRUE(unrefined->isMoving());
}
