// StereoRig: off-axis (image-shift) stereo rendering, layouts, and settings checks.
#include "osgCamCtl/StereoRig.h"

#include <gtest/gtest.h>

#include <cmath>

#include "StereoScene.h"
#include "camctl/Error.h"
#include "camctl/stereo/SolveStereo.h"
#include "camctl/stereo/StereoConstraintSolver.h"

using osgCamCtl::HeadlessContext;
using osgCamCtl::StereoRig;
using stereo_test::rectangle;

namespace {

constexpr int kWidth = 64, kHeight = 48;
const camctl::DepthRange kScene{4.0, 40.0};
// A small screen seen from a normal distance: large disparities even at 64 pixels.
const camctl::Display kDisplay = camctl::Display::custom(10.0, 65.0);
const camctl::DepthRange kTarget{-20.0, 30.0};

camctl::StereoGeometry geometry() {
  return camctl::StereoGeometry(
      kDisplay, camctl::VirtualCamera::vertical(osg::DegreesToRadians(stereo_test::kFovy),
                                                double(kWidth) / kHeight));
}

// Half extents of the view at eye depth c.
double halfHeight(double c) {
  return c * std::tan(osg::DegreesToRadians(stereo_test::kFovy / 2));
}
double halfWidth(double c) {
  return halfHeight(c) * kWidth / kHeight;
}

// A white quad on the right half at the convergence distance and one on the left half at
// depth `nearDepth`, on black.
void addTwoQuads(osg::Group& group, double convergence, double nearDepth) {
  const auto wc = static_cast<float>(halfWidth(convergence));
  const auto hc = static_cast<float>(halfHeight(convergence));
  group.addChild(rectangle(0.35f * wc, -0.4f * hc, 0.65f * wc, 0.4f * hc,
                           static_cast<float>(convergence), {1, 1, 1, 1}));
  const auto wn = static_cast<float>(halfWidth(nearDepth));
  const auto hn = static_cast<float>(halfHeight(nearDepth));
  group.addChild(rectangle(-0.65f * wn, -0.4f * hn, -0.35f * wn, 0.4f * hn,
                           static_cast<float>(nearDepth), {1, 1, 1, 1}));
}

osg::ref_ptr<StereoRig> explicitRig(StereoRig::Output output) {
  osg::ref_ptr<StereoRig> rig = new StereoRig(kDisplay, kTarget);
  rig->setSceneRange(kScene);
  rig->setOutput(output);
  return rig;
}

// Expected screen disparity in pixels of scene depth c (ch. 4 eq. 10 as a fraction of w_i).
double expectedDisparityPixels(const camctl::StereoParameters& stereo, double c) {
  const camctl::StereoGeometry g = geometry();
  return g.disparity(stereo, c) / g.imageWidth() * kWidth;
}

}  // namespace

TEST(StereoRig, SeparateEyesShowZeroParallaxAtConvergenceAndModelDisparityNearer) {
  const camctl::StereoParameters stereo = camctl::solveStereo(geometry(), kScene, kTarget);
  const double nearDepth = 6.0;
  HeadlessContext context(kWidth, kHeight);
  stereo_test::setUpCamera(context);
  osg::ref_ptr<StereoRig> rig = explicitRig(StereoRig::Separate);
  rig->setReadBackEyes(true);
  addTwoQuads(*rig, stereo.convergence, nearDepth);
  context.setSceneData(rig.get());
  context.frame();

  EXPECT_NEAR(rig->getParameters().interaxial, stereo.interaxial, 1e-9);
  EXPECT_NEAR(rig->getParameters().convergence, stereo.convergence, 1e-9);
  const osg::Image* left = rig->getEyeImage(StereoRig::Left);
  const osg::Image* right = rig->getEyeImage(StereoRig::Right);
  ASSERT_TRUE(left && right);
  ASSERT_EQ(left->s(), kWidth);
  ASSERT_EQ(left->t(), kHeight);
  // Zero parallax plane: the two images of the convergence quad coincide.
  const double convergenceLeft = stereo_test::centroidX(*left, 0, kWidth / 2, kWidth);
  const double convergenceRight = stereo_test::centroidX(*right, 0, kWidth / 2, kWidth);
  ASSERT_GT(convergenceLeft, 0.0);
  EXPECT_NEAR(convergenceRight - convergenceLeft, 0.0, 0.01);
  // Nearer: negative parallax of the size eq. 10 predicts (about -12 px here).
  const double nearLeft = stereo_test::centroidX(*left, 0, 0, kWidth / 2);
  const double nearRight = stereo_test::centroidX(*right, 0, 0, kWidth / 2);
  const double expected = expectedDisparityPixels(stereo, nearDepth);
  EXPECT_LT(expected, -5.0);
  EXPECT_NEAR(nearRight - nearLeft, expected, 1.0);
}

TEST(StereoRig, AnaglyphShowsZeroParallaxAtConvergenceAndModelDisparityNearer) {
  const camctl::StereoParameters stereo = camctl::solveStereo(geometry(), kScene, kTarget);
  const double nearDepth = 4.0;  // the nearest scene depth: perceived at z1 = -20
  HeadlessContext context(kWidth, kHeight);
  stereo_test::setUpCamera(context);
  osg::ref_ptr<StereoRig> rig = explicitRig(StereoRig::Anaglyph);
  addTwoQuads(*rig, stereo.convergence, nearDepth);
  context.setSceneData(rig.get());
  context.frame();
  const osg::Image& image = *context.color();
  // Red is the left eye, green (cyan) the right eye.
  const double convergenceLeft = stereo_test::centroidX(image, 0, kWidth / 2, kWidth);
  const double convergenceRight = stereo_test::centroidX(image, 1, kWidth / 2, kWidth);
  ASSERT_GT(convergenceLeft, 0.0);
  EXPECT_NEAR(convergenceRight - convergenceLeft, 0.0, 0.01);
  const double nearLeft = stereo_test::centroidX(image, 0, 0, kWidth / 2);
  const double nearRight = stereo_test::centroidX(image, 1, 0, kWidth / 2);
  const double expected = expectedDisparityPixels(stereo, nearDepth);
  // eq. 10 at c1 is the disparity of z1 (eq. 5): the target's front boundary.
  EXPECT_NEAR(expected,
              geometry().disparityForDepth(kTarget.near) / geometry().imageWidth() * kWidth, 1e-9);
  EXPECT_NEAR(nearRight - nearLeft, expected, 1.0);
  // Where the eyes disagree, the anaglyph is pure red or pure cyan.
  bool sawRedOnly = false, sawCyanOnly = false;
  for (int x = 0; x < kWidth / 2; ++x) {
    const osg::Vec4ub p = stereo_test::pixel(image, x, kHeight / 2);
    sawRedOnly |= p.r() == 255 && p.g() == 0 && p.b() == 0;
    sawCyanOnly |= p.r() == 0 && p.g() == 255 && p.b() == 255;
  }
  EXPECT_TRUE(sawRedOnly);
  EXPECT_TRUE(sawCyanOnly);
}

TEST(StereoRig, LayoutsHaveTheRightSizesAndContent) {
  const camctl::StereoParameters stereo = camctl::solveStereo(geometry(), kScene, kTarget);
  for (StereoRig::Output output :
       {StereoRig::SideBySide, StereoRig::TopBottom, StereoRig::Separate, StereoRig::Anaglyph}) {
    HeadlessContext context(kWidth, kHeight);
    stereo_test::setUpCamera(context);
    osg::ref_ptr<StereoRig> rig = explicitRig(output);
    rig->setReadBackEyes(true);
    addTwoQuads(*rig, stereo.convergence, 5.0);
    rig->addChild(rectangle(-200, -200, 200, 200, 39.0f, {0.2f, 0.4f, 0.6f, 1}));
    context.setSceneData(rig.get());
    context.frame();
    const osg::Image& left = *rig->getEyeImage(StereoRig::Left);
    const osg::Image& right = *rig->getEyeImage(StereoRig::Right);
    const osg::Image& out = *context.color();
    const int eyeWidth = output == StereoRig::SideBySide ? kWidth / 2 : kWidth;
    const int eyeHeight = output == StereoRig::TopBottom ? kHeight / 2 : kHeight;
    ASSERT_EQ(left.s(), eyeWidth) << output;
    ASSERT_EQ(left.t(), eyeHeight) << output;
    ASSERT_EQ(right.s(), eyeWidth) << output;
    ASSERT_EQ(right.t(), eyeHeight) << output;
    ASSERT_EQ(rig->getEyeTexture(StereoRig::Left)->getTextureWidth(), eyeWidth);
    int mismatches = 0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        osg::Vec4ub want;
        switch (output) {
          case StereoRig::SideBySide:
            want = x < eyeWidth ? stereo_test::pixel(left, x, y)
                                : stereo_test::pixel(right, x - eyeWidth, y);
            break;
          case StereoRig::TopBottom:  // left on top; rows run bottom-up
            want = y >= eyeHeight ? stereo_test::pixel(left, x, y - eyeHeight)
                                  : stereo_test::pixel(right, x, y);
            break;
          case StereoRig::Separate:
            want = stereo_test::pixel(left, x, y);
            break;
          case StereoRig::Anaglyph: {
            const osg::Vec4ub l = stereo_test::pixel(left, x, y);
            const osg::Vec4ub r = stereo_test::pixel(right, x, y);
            want = osg::Vec4ub(l.r(), r.g(), r.b(), 255);
            break;
          }
        }
        const osg::Vec4ub got = stereo_test::pixel(out, x, y);
        for (int c = 0; c < 3; ++c)
          if (std::abs(int(got[c]) - int(want[c])) > 1) ++mismatches;
      }
    }
    EXPECT_EQ(mismatches, 0) << "output " << output;
  }
}

TEST(StereoRig, EyesAreParallelNeverToedIn) {
  HeadlessContext context(kWidth, kHeight);
  stereo_test::setUpCamera(context);
  const osg::Matrixd view =
      osg::Matrixd::lookAt(osg::Vec3d(3, -8, 2), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 0, 1));
  context.camera()->setViewMatrix(view);
  osg::ref_ptr<StereoRig> rig = explicitRig(StereoRig::Anaglyph);
  rig->addChild(rectangle(-1, -1, 1, 1, 0.0f, {1, 1, 1, 1}));
  context.setSceneData(rig.get());
  context.frame();
  const camctl::StereoParameters stereo = rig->getParameters();
  ASSERT_TRUE(stereo.valid());
  const osg::Matrixd& leftView = rig->getEyeCamera(StereoRig::Left)->getViewMatrix();
  const osg::Matrixd& rightView = rig->getEyeCamera(StereoRig::Right)->getViewMatrix();
  // Same rotation as the master (same view direction), translated along its x axis.
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_DOUBLE_EQ(leftView(r, c), view(r, c));
      EXPECT_DOUBLE_EQ(rightView(r, c), view(r, c));
    }
  }
  EXPECT_NEAR(leftView(3, 0) - rightView(3, 0), stereo.interaxial, 1e-12);
  EXPECT_NEAR(leftView(3, 1) - rightView(3, 1), 0.0, 1e-12);
  EXPECT_NEAR(leftView(3, 2) - rightView(3, 2), 0.0, 1e-12);
  // The projections differ from the master's only by the frustum shift (off-axis term).
  const osg::Matrixd& master = context.camera()->getProjectionMatrix();
  const osg::Matrixd& leftProjection = rig->getEyeCamera(StereoRig::Left)->getProjectionMatrix();
  const osg::Matrixd& rightProjection = rig->getEyeCamera(StereoRig::Right)->getProjectionMatrix();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      if (r == 2 && c == 0) continue;
      EXPECT_DOUBLE_EQ(leftProjection(r, c), master(r, c));
      EXPECT_DOUBLE_EQ(rightProjection(r, c), master(r, c));
    }
  }
  EXPECT_NEAR(rightProjection(2, 0) - leftProjection(2, 0), -4.0 * stereo.sensorShift, 1e-12);
  EXPECT_GT(stereo.sensorShift, 0.0);
}

TEST(StereoRig, MeasuresTheSceneRangeThroughItsDepthPass) {
  HeadlessContext context(kWidth, kHeight);
  stereo_test::setUpCamera(context);
  osg::ref_ptr<StereoRig> rig = new StereoRig(kDisplay, kTarget);
  rig->setVelocity(std::numeric_limits<double>::infinity());
  rig->addChild(rectangle(-1, -1, 1, 1, 5.0f, {1, 1, 1, 1}));
  rig->addChild(rectangle(-100, -100, 100, 100, 30.0f, {1, 0, 0, 1}));
  context.setSceneData(rig.get());
  context.frame();  // measures, and the controller uses it in the same frame
  ASSERT_TRUE(rig->getParameters().valid());
  ASSERT_TRUE(rig->getLastSceneRange().has_value());
  EXPECT_NEAR(rig->getLastSceneRange()->near, 5.0, 1e-3);
  EXPECT_NEAR(rig->getLastSceneRange()->far, 30.0, 1e-2);
  const camctl::DepthRange perceived = rig->getPerceivedRange();
  EXPECT_NEAR(perceived.near, kTarget.near, 1e-6);
  EXPECT_NEAR(perceived.far, kTarget.far, 1e-6);
}

TEST(StereoRig, PreviousFrameModeUsesTheMeasurementOneFrameLate) {
  // CpuPreviousFrame: the first frame only measures; the controller sees it next frame.
  HeadlessContext other(kWidth, kHeight);
  stereo_test::setUpCamera(other);
  osg::ref_ptr<StereoRig> late = new StereoRig(kDisplay, kTarget);
  late->setComputation(StereoRig::CpuPreviousFrame);
  late->setVelocity(std::numeric_limits<double>::infinity());
  late->addChild(rectangle(-1, -1, 1, 1, 5.0f, {1, 1, 1, 1}));
  late->addChild(rectangle(-100, -100, 100, 100, 30.0f, {1, 0, 0, 1}));
  other.setSceneData(late.get());
  other.frame();
  EXPECT_FALSE(late->getParameters().valid());
  other.frame();
  EXPECT_TRUE(late->getParameters().valid());
  EXPECT_NEAR(late->getPerceivedRange().near, kTarget.near, 1e-6);
}

TEST(StereoRig, LabelsAreSolvedInTheLeastSquaresSense) {
  HeadlessContext context(kWidth, kHeight);
  stereo_test::setUpCamera(context);
  osg::ref_ptr<StereoRig> rig = new StereoRig(camctl::Display::pc(), {-8.0, 14.0});
  const camctl::DepthRange labelTarget{-7.5, 0.0};  // Fig. 15: the car just in front
  rig->addLabel(0x2, labelTarget, 2.0);
  rig->addChild(rectangle(-1, -1, 0, 0, 8.0f, {1, 1, 1, 1}, 0x2));
  rig->addChild(rectangle(0, 0, 1, 1, 10.0f, {1, 1, 1, 1}, 0x2));
  rig->addChild(rectangle(-1, 0, 0, 1, 4.0f, {0, 1, 0, 1}, 0x1));
  rig->addChild(rectangle(-100, -100, 100, 100, 60.0f, {1, 0, 0, 1}, 0x1));
  context.setSceneData(rig.get());
  context.frame();
  context.frame();
  const camctl::StereoGeometry g(
      camctl::Display::pc(),
      camctl::VirtualCamera::vertical(osg::DegreesToRadians(stereo_test::kFovy),
                                      double(kWidth) / kHeight));
  camctl::StereoConstraintSolver solver(g);
  solver.addRange({4.0, 60.0}, {-8.0, 14.0}, 1.0);
  solver.addRange({8.0, 10.0}, labelTarget, 2.0);
  const camctl::StereoConstraintResult expected = solver.solve();
  ASSERT_TRUE(expected.valid());
  const camctl::StereoParameters got = rig->getParameters();
  EXPECT_NEAR(got.interaxial, expected.parameters.interaxial,
              1e-3 * expected.parameters.interaxial);
  EXPECT_NEAR(got.convergence, expected.parameters.convergence,
              1e-3 * expected.parameters.convergence);
}

TEST(StereoRig, BadSettingsThrow) {
  camctl::Display negative = camctl::Display::pc();
  negative.eyeSeparation = -6.5;
  EXPECT_THROW(osg::ref_ptr<StereoRig>(new StereoRig(negative, {-8.0, 14.0})), camctl::Error);
  osg::ref_ptr<StereoRig> rig = new StereoRig;
  EXPECT_THROW(rig->setDisplay(negative), camctl::Error);
  EXPECT_THROW(rig->setTargetRange({14.0, -8.0}), camctl::Error);
  EXPECT_THROW(rig->setTargetRange({5.0, 5.0}), camctl::Error);
  EXPECT_THROW(rig->setTargetRange({-70.0, 14.0}), camctl::Error);  // behind the viewer
  EXPECT_THROW(osg::ref_ptr<StereoRig>(new StereoRig(camctl::Display::pc(), {10.0, 2.0})),
               camctl::Error);
  EXPECT_THROW(rig->setVelocity(-1.0), camctl::Error);
  EXPECT_THROW(rig->setVelocity(0.0), camctl::Error);
  EXPECT_THROW(rig->setInitialParameters(-1.0, 10.0), camctl::Error);
  EXPECT_THROW(rig->setSceneRange({0.0, 10.0}), camctl::Error);
  EXPECT_THROW(rig->addLabel(0x2, {3.0, 1.0}), camctl::Error);
  EXPECT_THROW(rig->addLabel(0, {-1.0, 1.0}), camctl::Error);
  // A failed setter leaves the previous value.
  EXPECT_EQ(rig->getTargetRange(), camctl::Display::pc().comfortRange);
  EXPECT_EQ(rig->getDisplay().eyeSeparation, camctl::Display::kAverageEyeSeparation);
}
