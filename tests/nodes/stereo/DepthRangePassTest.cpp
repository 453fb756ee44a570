// DepthRangePass: min-max reduction of a rendered depth buffer (thesis ch. 4 §5, Fig. 12).
#include "osgCamCtl/DepthRangePass.h"

#include <gtest/gtest.h>

#include "StereoScene.h"
#include "camctl/Error.h"

using osgCamCtl::DepthRangePass;
using osgCamCtl::HeadlessContext;
using stereo_test::rectangle;

namespace {

// Eye-space half extents of the view at depth c for a 63x47 target.
constexpr int kWidth = 63, kHeight = 47;

osg::ref_ptr<DepthRangePass> measuringPass() {
  osg::ref_ptr<DepthRangePass> pass = new DepthRangePass;
  pass->setReadBack(true);
  return pass;
}

// The measured range is [near, far], within relative 1e-4 at the near end and 1e-3 at the
// far end (24-bit depth is coarser there).
void expectRange(const DepthRangePass& pass, double near, double far) {
  const std::optional<camctl::DepthRange> range = pass.sceneRange();
  ASSERT_TRUE(range.has_value());
  EXPECT_NEAR(range->near, near, near * 1e-4);
  EXPECT_NEAR(range->far, far, far * 1e-3);
}

}  // namespace

TEST(DepthRangePass, OddSizedReductionGivesTheAnalyticRange) {
  HeadlessContext context(kWidth, kHeight);
  stereo_test::setUpCamera(context);
  osg::ref_ptr<DepthRangePass> pass = measuringPass();
  // The nearest surface covers only the top-right pixel (62, 46): the last column and row
  // of an odd-sized buffer, which a reduction that drops odd edges would lose.
  pass->addChild(rectangle(3.22f, 2.39f, 10.0f, 10.0f, 4.25f, {1, 1, 1, 1}));
  pass->addChild(rectangle(-20.0f, 0.0f, 0.0f, 5.0f, 17.0f, {1, 0, 0, 1}));
  pass->addChild(rectangle(-80.0f, -80.0f, 0.0f, -10.0f, 61.75f, {0, 1, 0, 1}));  // the farthest
  context.setSceneData(pass.get());
  context.frame();

  // The children are drawn too (standalone use): the corner pixel is white.
  EXPECT_EQ(stereo_test::pixel(*context.color(), 62, 46), osg::Vec4ub(255, 255, 255, 255));
  EXPECT_EQ(stereo_test::pixel(*context.color(), 61, 46), osg::Vec4ub(0, 0, 0, 255));

  const std::vector<osg::Vec2i> expectedSizes{{63, 47}, {32, 24}, {16, 12}, {8, 6},
                                              {4, 3},   {2, 2},   {1, 1}};
  EXPECT_EQ(pass->reductionSizes(), expectedSizes);
  expectRange(*pass, 4.25, 61.75);
}

TEST(DepthRangePass, ExplicitClipRangeAndFixedResolution) {
  HeadlessContext context(40, 30);
  stereo_test::setUpCamera(context);
  osg::ref_ptr<DepthRangePass> pass = measuringPass();
  pass->setClipRange({2.0, 90.0});
  pass->setResolution({17, 9});
  pass->addChild(rectangle(-1, -1, 1, 1, 3.5f, {1, 1, 1, 1}));
  pass->addChild(rectangle(-100, -100, 100, 100, 80.0f, {1, 0, 0, 1}));
  context.setSceneData(pass.get());
  context.frame();
  ASSERT_EQ(pass->reductionSizes().front(), osg::Vec2i(17, 9));
  EXPECT_EQ(pass->reductionSizes().back(), osg::Vec2i(1, 1));
  expectRange(*pass, 3.5, 80.0);
}

TEST(DepthRangePass, NothingRenderedGivesNoRange) {
  HeadlessContext context(33, 17);
  stereo_test::setUpCamera(context);
  osg::ref_ptr<DepthRangePass> pass = measuringPass();
  pass->addChild(rectangle(-1, -1, 1, 1, 10.0f, {1, 1, 1, 1}));
  pass->getChild(0)->setNodeMask(0);  // hidden
  context.setSceneData(pass.get());
  context.frame();
  EXPECT_FALSE(pass->sceneRange().has_value());
}

TEST(DepthRangePass, TraversalMaskSelectsALabel) {
  HeadlessContext context(48, 36);
  stereo_test::setUpCamera(context);
  osg::ref_ptr<DepthRangePass> pass = measuringPass();
  pass->setTraversalMask(0x2);
  pass->addChild(rectangle(-1, -1, 0, 0, 5.0f, {1, 1, 1, 1}, 0x1));
  pass->addChild(rectangle(0, 0, 1, 1, 8.0f, {1, 1, 1, 1}, 0x2));
  pass->addChild(rectangle(-1, 0, 0, 1, 9.0f, {1, 1, 1, 1}, 0x2));
  pass->addChild(rectangle(-100, -100, 100, 100, 50.0f, {1, 0, 0, 1}, 0x1));
  context.setSceneData(pass.get());
  context.frame();
  const auto range = pass->sceneRange();
  ASSERT_TRUE(range.has_value());
  EXPECT_NEAR(range->near, 8.0, 1e-3);
  EXPECT_NEAR(range->far, 9.0, 1e-3);
}

TEST(DepthRangePass, BadSettingsThrow) {
  osg::ref_ptr<DepthRangePass> pass = new DepthRangePass;
  EXPECT_THROW(pass->setResolution({-4, 3}), camctl::Error);
  EXPECT_THROW(pass->setResolution({0, 3}), camctl::Error);
  EXPECT_THROW(pass->setClipRange({5.0, 2.0}), camctl::Error);
  EXPECT_THROW(pass->setClipRange({-1.0, 2.0}), camctl::Error);
  EXPECT_NO_THROW(pass->setClipRange({0.0, 0.0}));
  EXPECT_NO_THROW(pass->setResolution({0, 0}));
}
