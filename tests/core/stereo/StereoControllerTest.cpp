#include "camctl/stereo/StereoController.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "OfficeMonitor.h"
#include "camctl/Error.h"
#include "camctl/stereo/SolveStereo.h"

using camctl::DepthRange;
using camctl::StereoController;
using camctl::StereoGeometry;
using camctl::StereoParameters;
using Step = StereoController::Step;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kFrame = 1.0 / 60.0;

StereoGeometry pcGeometry() {
  return StereoGeometry(camctl::Display::pc(), camctl::VirtualCamera::vertical(0.8, 16.0 / 9.0));
}

StereoController::Settings pcSettings(double velocity = 20.0) {
  return {.targetRange = camctl::Display::pc().comfortRange, .velocity = velocity};
}

void expectRangeNear(const DepthRange& actual, const DepthRange& expected, double tolerance) {
  EXPECT_NEAR(actual.near, expected.near, tolerance);
  EXPECT_NEAR(actual.far, expected.far, tolerance);
}
}  // namespace

TEST(StereoController, FirstFrameSolvesForTheTarget) {
  const StereoGeometry geometry = pcGeometry();
  StereoController controller(geometry, pcSettings());
  EXPECT_FALSE(controller.initialized());
  const DepthRange scene{3, 250};
  const StereoParameters stereo = controller.update(scene, kFrame);
  EXPECT_EQ(controller.lastStep(), Step::Snapped);
  EXPECT_TRUE(controller.initialized());
  expectRangeNear(geometry.perceivedRange(stereo, scene), {-8, 14}, 1e-9);
  // A steady scene stays put.
  controller.update(scene, kFrame);
  expectRangeNear(geometry.perceivedRange(controller.parameters(), scene), {-8, 14}, 1e-9);
}

TEST(StereoController, ConvergesAfterAnObjectEntersTheView) {
  // Fig. 9/16: the nearest depth drops from 3 to 0.5 (an obstacle right in front).
  const StereoGeometry geometry = pcGeometry();
  StereoController controller(geometry, pcSettings(20.0));
  controller.update({3, 250}, kFrame);
  const DepthRange closeUp{0.5, 250};
  controller.update(closeUp, kFrame);
  const DepthRange jumped =
      geometry.perceivedRange(camctl::solveStereo(geometry, {3, 250}, {-8, 14}), closeUp);
  EXPECT_LT(jumped.near, -8.0 - 10.0);  // the old rig would show it far out of range
  int frames = 1;
  while (controller.perceivedRange().boundaryDistance({-8, 14}) > 0 && frames < 10000) {
    controller.update(closeUp, kFrame);
    ++frames;
  }
  EXPECT_LT(frames, 10000);
  const StereoParameters settled = camctl::solveStereo(geometry, closeUp, {-8, 14});
  EXPECT_NEAR(controller.parameters().interaxial, settled.interaxial, 1e-9 * settled.interaxial);
  EXPECT_NEAR(controller.parameters().convergence, settled.convergence, 1e-9 * settled.convergence);
  // The boundaries moved at v: the mean distance covered matches frames · v · Δt.
  const double meanDistance = 0.5 * (std::abs(jumped.near + 8.0) + std::abs(jumped.far - 14.0));
  EXPECT_NEAR(frames, std::ceil(meanDistance / (20.0 * kFrame)), 1.0);
}

TEST(StereoController, PerceivedRangeMovesLinearlyFigure11b) {
  // Fig. 11: the perceived range [-30, 40] cm is brought to [-10, 20] cm. With eq. 30–31
  // both boundaries move by constant steps (Fig. 11b) and arrive together.
  const StereoGeometry geometry = camctl_test::officeGeometry();
  const DepthRange scene{20, 900};
  const StereoParameters start = camctl::solveStereo(geometry, scene, {-30, 40});
  StereoController controller(geometry, {.targetRange = {-10, 20}, .velocity = 15.0}, start);
  std::vector<DepthRange> ranges{geometry.perceivedRange(start, scene)};
  while (ranges.back().boundaryDistance({-10, 20}) > 1e-12 && ranges.size() < 1000) {
    controller.update(scene, kFrame);
    ranges.push_back(geometry.perceivedRange(controller.parameters(), scene));
  }
  ASSERT_GT(ranges.size(), 10u);
  ASSERT_LT(ranges.size(), 1000u);
  // Near boundary travels 20 cm, far 20 cm: each moves v Δt = 0.25 cm per frame.
  for (std::size_t i = 1; i + 1 < ranges.size(); ++i) {
    EXPECT_NEAR(ranges[i].near - ranges[i - 1].near, 0.25, 1e-9) << "frame " << i;
    EXPECT_NEAR(ranges[i].far - ranges[i - 1].far, -0.25, 1e-9) << "frame " << i;
  }
  EXPECT_EQ(ranges.size() - 1, 80u);  // 20 cm / 0.25 cm per frame
}

TEST(StereoController, UnequalBoundaryDistancesKeepTheirRatio) {
  // eq. 30 divides by the mean control-curve length: each boundary moves in proportion
  // to its own distance, so both still arrive in the same frame.
  const StereoGeometry geometry = camctl_test::officeGeometry();
  const DepthRange scene{20, 900};
  const StereoParameters start = camctl::solveStereo(geometry, scene, {-20, 40});
  StereoController controller(geometry, {.targetRange = {-10, 10}, .velocity = 12.0}, start);
  controller.update(scene, kFrame);
  const DepthRange after = controller.perceivedRange();
  // Distances 10 and 30, mean 20; v Δt = 0.2: near moves 0.1, far moves 0.3.
  EXPECT_NEAR(after.near - (-20.0), 0.1, 1e-9);
  EXPECT_NEAR(after.far - 40.0, -0.3, 1e-9);
}

TEST(StereoController, LinearInterpolationOfTheParametersIsNotLinearInDepth) {
  // Fig. 11a: interpolating b and c_cvg directly bends the boundary paths; the
  // controller's path (Fig. 11b) is straight. Compare the midpoints.
  const StereoGeometry geometry = camctl_test::officeGeometry();
  const DepthRange scene{20, 900};
  const StereoParameters from = camctl::solveStereo(geometry, scene, {-30, 40});
  const StereoParameters to = camctl::solveStereo(geometry, scene, {-10, 20});
  const StereoParameters middle = geometry.parameters(0.5 * (from.interaxial + to.interaxial),
                                                      0.5 * (from.convergence + to.convergence));
  const DepthRange bent = geometry.perceivedRange(middle, scene);
  EXPECT_GT(bent.boundaryDistance({-20, 30}), 1.0);  // far from the straight line's middle
}

TEST(StereoController, EquationThirtyFactor) {
  const DepthRange from{-30, 40}, to{-10, 20};
  EXPECT_DOUBLE_EQ(StereoController::interpolationFactor(0.1, 10.0, from, to), 0.05);
  EXPECT_EQ(StereoController::interpolationFactor(10.0, 10.0, from, to), 1.0);  // no overshoot
  EXPECT_EQ(StereoController::interpolationFactor(0.1, 10.0, to, to), 1.0);
  EXPECT_EQ(StereoController::interpolationFactor(0.1, kInf, from, to), 1.0);
  EXPECT_EQ(StereoController::interpolationFactor(0.1, 10.0, {-30, kInf}, to), 1.0);
  EXPECT_EQ(StereoController::interpolationFactor(0.0, 10.0, from, to), 0.0);
  const DepthRange half = StereoController::interpolateLinear(from, to, 0.5);
  EXPECT_EQ(half, (DepthRange{-20, 30}));
  EXPECT_EQ(StereoController::interpolateLinear({-30, kInf}, to, 1.0), to);
}

TEST(StereoController, InfiniteVelocityIsThePerFrameSolution) {
  // Fig. 9a: instant rescaling.
  const StereoGeometry geometry = pcGeometry();
  StereoController controller(geometry, pcSettings(kInf));
  controller.update({3, 250}, kFrame);
  controller.update({0.5, 250}, kFrame);
  expectRangeNear(controller.perceivedRange(), {-8, 14}, 1e-12);
  expectRangeNear(geometry.perceivedRange(controller.parameters(), {0.5, 250}), {-8, 14}, 1e-9);
}

TEST(StereoController, ZeroTimeStepChangesNothing) {
  const StereoGeometry geometry = pcGeometry();
  StereoController controller(geometry, pcSettings());
  const StereoParameters before = controller.update({3, 250}, kFrame);
  controller.update({0.5, 250}, 0.0);
  EXPECT_NEAR(controller.parameters().interaxial, before.interaxial, 1e-12 * before.interaxial);
  EXPECT_NEAR(controller.parameters().convergence, before.convergence, 1e-12 * before.convergence);
}

TEST(StereoController, InvalidSceneRangeKeepsThePreviousParameters) {
  // An empty depth buffer (nothing rendered) or a broken read-back: documented fallback.
  const StereoGeometry geometry = pcGeometry();
  StereoController controller(geometry, pcSettings());
  controller.update({0, 0}, kFrame);
  EXPECT_EQ(controller.lastStep(), Step::KeptPrevious);
  EXPECT_FALSE(controller.initialized());
  const StereoParameters before = controller.update({3, 250}, kFrame);
  for (const DepthRange& bad : {DepthRange{0, 0}, DepthRange{kNaN, kNaN}, DepthRange{5, 2},
                                DepthRange{-1, 10}, DepthRange{1, kInf}}) {
    const StereoParameters after = controller.update(bad, kFrame);
    EXPECT_EQ(controller.lastStep(), Step::KeptPrevious);
    EXPECT_EQ(after.interaxial, before.interaxial);
    EXPECT_EQ(after.convergence, before.convergence);
  }
}

TEST(StereoController, DivergingPreviousParametersSnap) {
  // Previous parameters beyond the divergence line leave no finite perceived range.
  const StereoGeometry geometry = pcGeometry();
  const double limit = geometry.divergenceDisparity() * 10.0 / geometry.camera().focalLength;
  const StereoParameters diverging = geometry.parameters(2.0 * limit, 10.0);
  ASSERT_TRUE(geometry.diverges(diverging));
  StereoController controller(geometry, pcSettings(), diverging);
  controller.update({3, 250}, kFrame);
  EXPECT_EQ(controller.lastStep(), Step::Interpolated);
  expectRangeNear(controller.perceivedRange(), {-8, 14}, 1e-12);
}

TEST(StereoController, RejectsBadSettingsAndTimeSteps) {
  const StereoGeometry geometry = pcGeometry();
  EXPECT_THROW(StereoController(geometry, pcSettings(0.0)), camctl::Error);
  EXPECT_THROW(StereoController(geometry, pcSettings(-1.0)), camctl::Error);
  EXPECT_THROW(StereoController(geometry, pcSettings(kNaN)), camctl::Error);
  EXPECT_THROW(StereoController(geometry, {.targetRange = {14, -8}}), camctl::Error);
  EXPECT_THROW(StereoController(geometry, {.targetRange = {-70, 14}}), camctl::Error);
  EXPECT_THROW(StereoController(geometry, {.targetRange = {-8, kInf}}), camctl::Error);
  EXPECT_THROW(StereoController(geometry, pcSettings(), geometry.parameters(-1, 10)),
               camctl::Error);
  StereoController controller(geometry, pcSettings());
  EXPECT_THROW(controller.update({3, 250}, -kFrame), camctl::Error);
  EXPECT_THROW(controller.update({3, 250}, kNaN), camctl::Error);
  EXPECT_THROW(controller.setVelocity(0.0), camctl::Error);
  EXPECT_EQ(controller.settings().velocity, 20.0);
  EXPECT_THROW(controller.setTargetRange({5, 5}), camctl::Error);
  EXPECT_EQ(controller.settings().targetRange, (DepthRange{-8, 14}));
}

TEST(StereoController, KeyFramedTargetRangeIsFollowed) {
  const StereoGeometry geometry = pcGeometry();
  StereoController controller(geometry, pcSettings(kInf));
  controller.update({3, 250}, kFrame);
  controller.setTargetRange({-4, 7});
  controller.update({3, 250}, kFrame);
  expectRangeNear(controller.perceivedRange(), {-4, 7}, 1e-12);
}

TEST(StereoController, FailSafeHoldsTunedParametersInsideTheTarget) {
  // §6.1: tuned parameters show the usual view at [-6, 10] inside the target [-8, 14];
  // [2.8, 250] appears at [-6.9, 10], [3, 1e5] at [-6, 10.2]: still inside.
  const StereoGeometry geometry = pcGeometry();
  const DepthRange usual{3, 250};
  const StereoParameters tuned = camctl::solveStereo(geometry, usual, {-6, 10});
  StereoController controller(
      geometry,
      {.targetRange = {-8, 14}, .velocity = 20.0, .mode = StereoController::Mode::FailSafe}, tuned);
  for (const DepthRange& scene : {usual, DepthRange{2.8, 250}, DepthRange{3, 1e5}, usual}) {
    const StereoParameters stereo = controller.update(scene, kFrame);
    EXPECT_EQ(controller.lastStep(), Step::Held);
    EXPECT_FALSE(controller.engaged());
    EXPECT_EQ(stereo.interaxial, tuned.interaxial);
    EXPECT_EQ(stereo.convergence, tuned.convergence);
  }
}

TEST(StereoController, FailSafeEngagesOutsideTheTargetAndReturnsToTheTunedParameters) {
  const StereoGeometry geometry = pcGeometry();
  const DepthRange usual{3, 250}, closeUp{0.5, 250}, target{-8, 14};
  const StereoParameters tuned = camctl::solveStereo(geometry, usual, {-6, 10});
  StereoController controller(
      geometry, {.targetRange = target, .velocity = 20.0, .mode = StereoController::Mode::FailSafe},
      tuned);
  ASSERT_FALSE(target.contains(geometry.perceivedRange(tuned, closeUp)));
  controller.update(closeUp, kFrame);
  EXPECT_TRUE(controller.engaged());
  EXPECT_EQ(controller.lastStep(), Step::Interpolated);
  EXPECT_NE(controller.parameters().interaxial, tuned.interaxial);
  for (int i = 0; i < 2000; ++i) controller.update(closeUp, kFrame);
  expectRangeNear(controller.perceivedRange(), target, 1e-9);  // engaged: kept at the target
  EXPECT_TRUE(controller.engaged());
  // The obstacle leaves: the controller steers back and hands over to the tuned rig.
  int frames = 0;
  while (controller.engaged() && frames < 10000) {
    controller.update(usual, kFrame);
    ++frames;
  }
  EXPECT_LT(frames, 10000);
  EXPECT_EQ(controller.parameters().interaxial, tuned.interaxial);
  EXPECT_EQ(controller.parameters().convergence, tuned.convergence);
  controller.update(usual, kFrame);
  EXPECT_EQ(controller.lastStep(), Step::Held);
}

TEST(StereoController, FailSafeWithoutTunedParametersCalibratesOnTheFirstFrame) {
  const StereoGeometry geometry = pcGeometry();
  StereoController controller(
      geometry,
      {.targetRange = {-8, 14}, .velocity = 20.0, .mode = StereoController::Mode::FailSafe});
  const StereoParameters first = controller.update({3, 250}, kFrame);
  EXPECT_FALSE(controller.engaged());
  controller.update({3.5, 200}, kFrame);  // shallower scene: still inside, held
  EXPECT_EQ(controller.lastStep(), Step::Held);
  EXPECT_EQ(controller.parameters().interaxial, first.interaxial);
  controller.reset();
  EXPECT_EQ(controller.parameters().interaxial, first.interaxial);
}

TEST(StereoController, FailSafeSurvivesAZoomThroughSetGeometry) {
  // §6.1 with a focal-length change: zooming in (vertical angle 0.8 -> 0.4 rad) shrinks w_i
  // (eq. 3), so the tuned (b, c_cvg) give larger parallaxes (eq. 4) and leave the target.
  // The controller keeps its tuned parameters across the change, engages, and hands back
  // to them once the zoom returns.
  const StereoGeometry wide = pcGeometry();
  const StereoGeometry zoomed(camctl::Display::pc(),
                              camctl::VirtualCamera::vertical(0.4, 16.0 / 9.0));
  const DepthRange scene{3, 250}, target{-8, 14};
  const StereoParameters tuned = camctl::solveStereo(wide, scene, {-6, 10});
  StereoController controller(
      wide, {.targetRange = target, .velocity = 20.0, .mode = StereoController::Mode::FailSafe},
      tuned);
  controller.update(scene, kFrame);
  ASSERT_EQ(controller.lastStep(), Step::Held);

  controller.setGeometry(zoomed);
  EXPECT_EQ(controller.geometry().camera().fieldOfView, 0.4);
  // Same b and c_cvg; the image shift follows the new camera (eq. 9 over w_i).
  EXPECT_EQ(controller.parameters().interaxial, tuned.interaxial);
  EXPECT_EQ(controller.parameters().convergence, tuned.convergence);
  EXPECT_NEAR(controller.parameters().sensorShift,
              tuned.sensorShift * std::tan(0.4) / std::tan(0.2), 1e-12 * tuned.sensorShift);
  const DepthRange zoomedRange = zoomed.perceivedRange(tuned, scene);
  expectRangeNear(controller.perceivedRange(), zoomedRange, 1e-12);
  ASSERT_FALSE(target.contains(zoomedRange));

  controller.update(scene, kFrame);  // not reset: an interpolation step from zoomedRange
  EXPECT_EQ(controller.lastStep(), Step::Interpolated);
  EXPECT_TRUE(controller.engaged());
  // eq. 30: the boundaries moved v Δt on average, starting from the zoomed view.
  const DepthRange moved = controller.perceivedRange();
  EXPECT_NEAR(
      0.5 * (std::abs(moved.near - zoomedRange.near) + std::abs(moved.far - zoomedRange.far)),
      20.0 * kFrame, 1e-9);
  for (int i = 0; i < 2000; ++i) controller.update(scene, kFrame);
  expectRangeNear(controller.perceivedRange(), target, 1e-9);

  controller.setGeometry(wide);  // zoom back: the tuned mapping fits again
  int frames = 0;
  while (controller.engaged() && frames < 10000) {
    controller.update(scene, kFrame);
    ++frames;
  }
  EXPECT_LT(frames, 10000);
  EXPECT_EQ(controller.parameters().interaxial, tuned.interaxial);
  EXPECT_EQ(controller.parameters().convergence, tuned.convergence);
  controller.update(scene, kFrame);
  EXPECT_EQ(controller.lastStep(), Step::Held);
}

TEST(StereoController, SetGeometryRejectsADisplayTheTargetDoesNotFit) {
  StereoController controller(pcGeometry(), pcSettings());
  controller.update({3, 250}, kFrame);
  const StereoParameters before = controller.parameters();
  // d_v = 5 cm: z1 = -8 would lie behind the viewer's eyes.
  const StereoGeometry close(camctl::Display::custom(50.0, 5.0),
                             camctl::VirtualCamera::vertical(0.8, 16.0 / 9.0));
  EXPECT_THROW(controller.setGeometry(close), camctl::Error);
  EXPECT_EQ(controller.geometry().display().viewerDistance, 65.0);
  EXPECT_EQ(controller.parameters().interaxial, before.interaxial);
  expectRangeNear(controller.perceivedRange(), {-8, 14}, 1e-9);
}
