// StereoRig::CpuReadback runs the controller between the depth pre-pass / min-max
// reduction and the eye passes of the same frame (thesis ch. 4 §5, Fig. 12), so geometry
// entering the view is mapped into the target range in the frame it appears, not one frame
// later (the CpuPreviousFrame mode, kept for comparison, shows the lag).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "StereoScene.h"
#include "camctl/stereo/SolveStereo.h"
#include "osgCamCtl/StereoRig.h"

using osgCamCtl::HeadlessContext;
using osgCamCtl::StereoRig;
using stereo_test::rectangle;

namespace {

constexpr int kWidth = 64, kHeight = 48;
constexpr double kStep = 1.0 / 30.0;
const camctl::Display kDisplay = camctl::Display::custom(10.0, 65.0);
const camctl::DepthRange kTarget{-20.0, 30.0};
const camctl::DepthRange kOpenScene{10.0, 40.0};  // before the wall
constexpr double kWallDepth = 3.0;

camctl::StereoGeometry geometry() {
  return camctl::StereoGeometry(
      kDisplay, camctl::VirtualCamera::vertical(osg::DegreesToRadians(stereo_test::kFovy),
                                                double(kWidth) / kHeight));
}

double excess(const camctl::DepthRange& range, const camctl::DepthRange& target) {
  if (!(std::isfinite(range.near) && std::isfinite(range.far)))
    return std::numeric_limits<double>::infinity();
  return std::max({0.0, target.near - range.near, range.far - target.far});
}

// A far backdrop, a small quad at 10 and a wall at kWallDepth over the left half of the
// view, hidden (node mask 0) until `wallFrom` and again from `wallTo`.
struct WallScene {
  osg::ref_ptr<StereoRig> rig;
  osg::ref_ptr<osg::Node> wall;
};

WallScene wallScene(StereoRig::Computation computation, double velocity) {
  WallScene scene;
  scene.rig = new StereoRig(kDisplay, kTarget);
  scene.rig->setComputation(computation);
  scene.rig->setVelocity(velocity);
  scene.rig->setOutput(StereoRig::Separate);
  scene.rig->setReadBackEyes(true);
  // Calibrated for the open scene: settled from the first frame.
  const camctl::StereoParameters start = camctl::solveStereo(geometry(), kOpenScene, kTarget);
  scene.rig->setInitialParameters(start.interaxial, start.convergence);
  scene.rig->addChild(rectangle(-100, -100, 100, 100, 40.0f, {0, 0, 1, 1}));
  scene.rig->addChild(rectangle(1.0f, -1.0f, 3.0f, 1.0f, 10.0f, {0, 0, 1, 1}));
  const double halfHeight = kWallDepth * std::tan(osg::DegreesToRadians(stereo_test::kFovy / 2));
  const double halfWidth = halfHeight * kWidth / kHeight;
  scene.wall =
      rectangle(static_cast<float>(-0.7 * halfWidth), static_cast<float>(-0.4 * halfHeight),
                static_cast<float>(-0.3 * halfWidth), static_cast<float>(0.4 * halfHeight),
                static_cast<float>(kWallDepth), {1, 0, 0, 1}, 0u);
  scene.rig->addChild(scene.wall.get());
  return scene;
}

struct FrameResult {
  camctl::DepthRange measured;   // this frame's depth range (DepthRangePass)
  camctl::DepthRange perceived;  // eq. 11: measured with the parameters the eyes used
  camctl::DepthRange aim;        // the controller's own range
  camctl::StereoParameters parameters;
  double wallParallaxPixels = NAN;  // right minus left centroid of the wall (red)
};

std::vector<FrameResult> run(StereoRig::Computation computation, double velocity, int frames,
                             int wallFrom, int wallTo) {
  HeadlessContext context(kWidth, kHeight);
  stereo_test::setUpCamera(context);
  WallScene scene = wallScene(computation, velocity);
  context.setSceneData(scene.rig.get());
  std::vector<FrameResult> results;
  for (int frame = 0; frame < frames; ++frame) {
    scene.wall->setNodeMask(frame >= wallFrom && frame < wallTo ? ~0u : 0u);
    context.makeCurrent();
    context.viewer().frame((frame + 1) * kStep);
    FrameResult r;
    const std::optional<camctl::DepthRange> measured = scene.rig->getDepthRangePass()->sceneRange();
    EXPECT_TRUE(measured.has_value()) << "frame " << frame;
    if (!measured) return results;
    r.measured = *measured;
    r.parameters = scene.rig->getParameters();
    r.perceived = geometry().perceivedRange(r.parameters, r.measured);
    if (const camctl::StereoController* controller = scene.rig->getController())
      r.aim = controller->perceivedRange();
    const osg::Image* left = scene.rig->getEyeImage(StereoRig::Left);
    const osg::Image* right = scene.rig->getEyeImage(StereoRig::Right);
    const double l = stereo_test::centroidX(*left, 0, 0, kWidth);
    const double rc = stereo_test::centroidX(*right, 0, 0, kWidth);
    if (l >= 0.0 && rc >= 0.0) r.wallParallaxPixels = rc - l;
    results.push_back(r);
  }
  return results;
}

// Screen parallax in eye-image pixels of scene depth c (ch. 4 eq. 10).
double parallaxPixels(const camctl::StereoParameters& stereo, double c) {
  const camctl::StereoGeometry g = geometry();
  return g.disparity(stereo, c) / g.imageWidth() * kWidth;
}

}  // namespace

TEST(InFrameController, AWallEnteringTheViewIsInsideTheTargetInThatFrame) {
  // v = infinity: the per-frame solution, so the frame the wall appears in must already
  // show it at the target's front boundary.
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<FrameResult> frames = run(StereoRig::CpuReadback, inf, 6, 3, 99);
  ASSERT_EQ(frames.size(), 6u);
  EXPECT_NEAR(frames[2].measured.near, kOpenScene.near, 1e-2);
  const FrameResult& wall = frames[3];
  EXPECT_NEAR(wall.measured.near, kWallDepth, 1e-2);
  EXPECT_NEAR(wall.perceived.near, kTarget.near, 1e-6);
  EXPECT_NEAR(wall.perceived.far, kTarget.far, 1e-6);
  // The eyes drew with those parameters in that frame: the wall's parallax is eq. 10's.
  const double expected = parallaxPixels(wall.parameters, wall.measured.near);
  EXPECT_LT(expected, -3.0);
  ASSERT_FALSE(std::isnan(wall.wallParallaxPixels));
  EXPECT_NEAR(wall.wallParallaxPixels, expected, 1.0);
  // ... and not with the open scene's parameters (a clearly smaller parallax).
  const double stale = parallaxPixels(frames[2].parameters, wall.measured.near);
  EXPECT_GT(std::abs(stale - expected), 2.0);
}

TEST(InFrameController, EyeMatricesAreTheOffAxisEyesOfThisFramesParameters) {
  HeadlessContext context(kWidth, kHeight);
  stereo_test::setUpCamera(context);
  WallScene scene = wallScene(StereoRig::CpuReadback, std::numeric_limits<double>::infinity());
  scene.wall->setNodeMask(~0u);
  context.setSceneData(scene.rig.get());
  context.frame();
  const camctl::StereoParameters stereo = scene.rig->getParameters();
  ASSERT_TRUE(stereo.valid());
  const osg::Matrixd master = context.camera()->getProjectionMatrix();
  for (StereoRig::Eye eye : {StereoRig::Left, StereoRig::Right}) {
    const double sign = eye == StereoRig::Left ? -1.0 : 1.0;
    EXPECT_TRUE(scene.rig->getEyeViewMatrix(eye) == context.camera()->getViewMatrix());
    // A point in the centre camera's eye space, through the eye's projection, lands where
    // the eye at x = sign b/2 with the frustum shifted by the sensor shift sees it.
    const osg::Vec4d point(0.3, -0.2, -7.0, 1.0);
    const osg::Vec4d got = point * scene.rig->getEyeProjectionMatrix(eye);
    const osg::Vec4d eyePoint(point.x() - sign * 0.5 * stereo.interaxial, point.y(), point.z(),
                              1.0);
    osg::Vec4d want = eyePoint * master;
    want.x() += sign * 2.0 * stereo.sensorShift * want.w();
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], want[i], 1e-9) << "eye " << eye << " " << i;
  }
}

TEST(InFrameController, SettledFramesStayInsideTheTargetWhenGeometryEntersAndLeaves) {
  // Finite v (3.3 cm per frame): the wall's jump is interpolated over several frames; in
  // every frame the range measured from that frame's depth is the controller's own range,
  // so whenever the controller says it has settled the frame is inside the target, also
  // in the frames where the wall appears (8) and disappears (24).
  const double velocity = 100.0, step = velocity * kStep;
  const std::vector<FrameResult> frames = run(StereoRig::CpuReadback, velocity, 40, 8, 24);
  ASSERT_EQ(frames.size(), 40u);
  int settled = 0, settledWithWall = 0, settledAfterWall = 0;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const FrameResult& r = frames[f];
    if (std::getenv("CAMCTL_DEBUG"))
      std::printf("%zu measured %g %g perceived %g %g aim %g %g\n", f, r.measured.near,
                  r.measured.far, r.perceived.near, r.perceived.far, r.aim.near, r.aim.far);
    EXPECT_NEAR(r.perceived.near, r.aim.near, 1e-6) << "frame " << f;
    EXPECT_NEAR(r.perceived.far, r.aim.far, 1e-6) << "frame " << f;
    if (r.aim.boundaryDistance(kTarget) < 1e-3) {
      ++settled;
      settledWithWall += f >= 8 && f < 24;
      settledAfterWall += f >= 24;
      EXPECT_LE(excess(r.perceived, kTarget), 1e-3) << "frame " << f;
    }
  }
  EXPECT_GT(settled, 15);
  EXPECT_GT(settledWithWall, 3);
  EXPECT_GT(settledAfterWall, 3);
  // The wall did move the range: its first frame is outside (being interpolated toward
  // the target at v), not snapped; and it is not settled then.
  EXPECT_GT(excess(frames[8].perceived, kTarget), step);
  EXPECT_GT(frames[8].aim.boundaryDistance(kTarget), step);
  EXPECT_LT(frames[8].perceived.boundaryDistance(kTarget), 50.0);
}

TEST(InFrameController, PreviousFrameModeSeesTheWallOneFrameLate) {
  // The comparison mode: the frame the wall appears in still uses the open scene's
  // parameters; the controller believes it has settled while the frame is far outside.
  const double velocity = 20.0;
  const std::vector<FrameResult> frames = run(StereoRig::CpuPreviousFrame, velocity, 12, 8, 99);
  ASSERT_EQ(frames.size(), 12u);
  const FrameResult& wall = frames[8];
  EXPECT_NEAR(wall.measured.near, kWallDepth, 1e-2);
  EXPECT_LT(wall.aim.boundaryDistance(kTarget), 1e-6);  // "settled" on the old depth
  EXPECT_GT(excess(wall.perceived, kTarget), 10.0);
  const std::vector<FrameResult> inFrame = run(StereoRig::CpuReadback, velocity, 12, 8, 99);
  ASSERT_EQ(inFrame.size(), 12u);
  EXPECT_GT(inFrame[8].aim.boundaryDistance(kTarget), 1e-3);  // interpolating, and says so
  EXPECT_LT(excess(inFrame[8].perceived, kTarget), excess(wall.perceived, kTarget));
}
