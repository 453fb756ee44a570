// Artist controls (thesis ch. 4 §6.2): key-framed target range and the vertigo shot.
#include <gtest/gtest.h>

#include <cmath>

#include "StereoScene.h"
#include "camctl/Error.h"
#include "camctl/stereo/SolveStereo.h"
#include "osgCamCtl/StereoRig.h"
#include "osgCamCtl/TargetRangeTrack.h"
#include "osgCamCtl/VertigoShot.h"

using osgCamCtl::HeadlessContext;
using osgCamCtl::StereoRig;
using osgCamCtl::TargetRangeTrack;
using stereo_test::rectangle;

TEST(TargetRangeTrack, InterpolatesBetweenKeysAndHoldsTheEnds) {
  osg::ref_ptr<TargetRangeTrack> track = new TargetRangeTrack;
  track->addKey(1.0, {-8.0, 14.0});
  track->addKey(3.0, {-4.0, 6.0});
  EXPECT_EQ(track->evaluate(0.0), (camctl::DepthRange{-8.0, 14.0}));
  EXPECT_EQ(track->evaluate(2.0), (camctl::DepthRange{-6.0, 10.0}));
  EXPECT_EQ(track->evaluate(9.0), (camctl::DepthRange{-4.0, 6.0}));
  EXPECT_THROW(track->addKey(2.0, {5.0, 1.0}), camctl::Error);
  EXPECT_THROW(track->addKey(NAN, {-1.0, 1.0}), camctl::Error);
  EXPECT_THROW(osg::ref_ptr<TargetRangeTrack>(new TargetRangeTrack)->evaluate(0.0), camctl::Error);
}

TEST(TargetRangeTrack, DrivesTheRigsTarget) {
  HeadlessContext context(32, 24);
  stereo_test::setUpCamera(context);
  osg::ref_ptr<StereoRig> rig = new StereoRig(camctl::Display::pc(), {-8.0, 14.0});
  osg::ref_ptr<TargetRangeTrack> track = new TargetRangeTrack;
  track->addKey(0.0, {-8.0, 14.0});
  track->addKey(1.0, {-2.0, 4.0});  // flatten the depth over one second
  rig->setTargetRangeTrack(track.get());
  rig->setVelocity(std::numeric_limits<double>::infinity());
  rig->setSceneRange({2.0, 50.0});
  rig->addChild(rectangle(-1, -1, 1, 1, 5.0f, {1, 1, 1, 1}));
  context.setSceneData(rig.get());
  for (double t : {0.0, 0.25, 0.5, 1.0, 2.0}) {
    context.makeCurrent();
    context.viewer().frame(t);
    const camctl::DepthRange want = track->evaluate(t);
    const camctl::DepthRange got = rig->getPerceivedRange();
    EXPECT_NEAR(got.near, want.near, 1e-9) << "t = " << t;
    EXPECT_NEAR(got.far, want.far, 1e-9) << "t = " << t;
  }
}

TEST(VertigoShot, KeepsTheSubjectSizeWhileTheFieldOfViewChanges) {
  osgCamCtl::VertigoShot shot;
  shot.startDistance = 10.0;
  shot.startFovy = 60.0;
  shot.endFovy = 20.0;
  shot.validate();
  const double size0 = shot.distance(0.0) * std::tan(osg::DegreesToRadians(shot.fovy(0.0)) / 2);
  for (double t : {0.25, 0.5, 1.0, 1.5}) {
    const double size = shot.distance(t) * std::tan(osg::DegreesToRadians(shot.fovy(t)) / 2);
    EXPECT_NEAR(size, size0, 1e-12);
  }
  EXPECT_DOUBLE_EQ(shot.fovy(0.5), 40.0);
  EXPECT_DOUBLE_EQ(shot.fovy(7.0), 20.0);
  EXPECT_GT(shot.distance(1.0), 3.0 * shot.distance(0.0));
  shot.startDistance = -1.0;
  EXPECT_THROW(shot.validate(), camctl::Error);
}

// Fig. 18: during the dolly zoom the GPU-resident rig (velocity infinite: per-frame
// solution) keeps the measured scene exactly in the target range, while stereo fixed
// at the first frame's calibration drifts out of it.
TEST(VertigoShot, ControlledRigHoldsThePerceivedRange) {
  constexpr int kWidth = 64, kHeight = 48;
  const camctl::DepthRange target{-8.0, 14.0};
  osgCamCtl::VertigoShot shot{.subject = {0, 0, 0},
                              .direction = {0, 0, 1},
                              .up = {0, 1, 0},
                              .startDistance = 8.0,
                              .startFovy = 70.0,
                              .endFovy = 25.0,
                              .duration = 1.0,
                              .aspect = double(kWidth) / kHeight,
                              .zNear = 0.5,
                              .zFar = 500.0};
  constexpr double kBackground = 25.0;  // behind the subject
  HeadlessContext context(kWidth, kHeight);
  context.camera()->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  osg::ref_ptr<StereoRig> rig = new StereoRig(camctl::Display::pc(), target);
  rig->setComputation(StereoRig::GpuResident);
  rig->setVelocity(std::numeric_limits<double>::infinity());
  rig->setReadBackParameters(true);
  rig->getDepthRangePass()->setClipRange({0.5, 500.0});
  // Subject plane at z = 0 (a small quad) and a large background plane.
  rig->addChild(rectangle(-1, -1, 1, 1, 0.0f, {1, 1, 1, 1}));
  rig->addChild(rectangle(-500, -500, 500, 500, float(kBackground), {0, 0, 1, 1}));
  context.setSceneData(rig.get());
  std::optional<camctl::StereoParameters> fixed;
  double fixedWorstFar = 0.0;
  for (int frame = 0; frame <= 10; ++frame) {
    const double t = frame / 10.0;
    shot.apply(*context.camera(), t);
    context.makeCurrent();
    context.viewer().frame(t);
    const camctl::StereoParameters stereo = rig->getParameters();
    ASSERT_TRUE(stereo.valid()) << "t = " << t;
    ASSERT_TRUE(rig->getGeometry().has_value());
    const camctl::StereoGeometry geometry = *rig->getGeometry();
    const camctl::DepthRange scene{shot.distance(t), shot.distance(t) + kBackground};
    const camctl::DepthRange perceived = geometry.perceivedRange(stereo, scene);
    EXPECT_NEAR(perceived.near, target.near, 0.02) << "t = " << t;
    EXPECT_NEAR(perceived.far, target.far, 0.05) << "t = " << t;
    if (!fixed) fixed = stereo;
    const camctl::StereoParameters uncontrolled =
        geometry.parameters(fixed->interaxial, fixed->convergence);
    const camctl::DepthRange drift = geometry.perceivedRange(uncontrolled, scene);
    fixedWorstFar = std::max(fixedWorstFar, std::abs(drift.far - target.far));
  }
  EXPECT_GT(fixedWorstFar, 2.0);  // fixed stereo loses the range by centimetres
}
