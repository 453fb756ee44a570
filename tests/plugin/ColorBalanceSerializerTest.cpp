// The ColorBalancePass wrapper in plugin/ (osgdb_serializers_osgcamctl): a scene with a
// pass written to .osgt and .osgb and read back keeps every setting and the same field.
#include <gtest/gtest.h>

#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <filesystem>

#include "../nodes/color/ColorTestSupport.h"
#include "SerializerTest.h"
#include "osgCamCtl/ColorBalancePass.h"

using osgCamCtl::ColorBalancePass;

namespace {

class ColorBalanceSerializer
    : public camctl_test::SerializerTest<::testing::TestWithParam<const char*>> {
 protected:
  ColorBalanceSerializer() : SerializerTest("camctl_colorbalance_") {}
  void SetUp() override {
    SerializerTest::SetUp();
    _path = path(GetParam());
  }
  std::filesystem::path _path;
};

}  // namespace

TEST_P(ColorBalanceSerializer, RoundTripsEverySetting) {
  osg::ref_ptr<osg::Group> root = new osg::Group;
  osg::ref_ptr<ColorBalancePass> pass = new ColorBalancePass;
  pass->setKernel(camctl::RbfKernel::inverseQuadric(0.05, 0.02));
  pass->setClusterRadius(2.0);
  pass->setCorrespondences(color_test::lookCorrespondences(9));
  pass->setBlend(0.75f);
  pass->setMode(ColorBalancePass::Lut3d, 17);
  pass->addChild(color_test::colorGrid(color_test::testColors(4), 2).get());
  root->addChild(pass.get());
  ASSERT_TRUE(osgDB::writeNodeFile(*root, _path.string()));

  osg::ref_ptr<osg::Node> read = osgDB::readRefNodeFile(_path.string());
  ASSERT_TRUE(read.valid());
  osg::Group* group = read->asGroup();
  ASSERT_TRUE(group && group->getNumChildren() == 1);
  auto* copy = dynamic_cast<ColorBalancePass*>(group->getChild(0));
  ASSERT_NE(copy, nullptr);
  EXPECT_EQ(copy->getKernel(), pass->getKernel());
  EXPECT_EQ(copy->getClusterRadius(), 2.0);
  EXPECT_EQ(copy->getBlend(), 0.75f);
  EXPECT_EQ(copy->getMode(), ColorBalancePass::Lut3d);
  EXPECT_EQ(copy->getLutSize(), 17);
  EXPECT_EQ(copy->getNumChildren(), 1u);
  ASSERT_EQ(copy->getCorrespondences().size(), pass->getCorrespondences().size());
  for (std::size_t i = 0; i < pass->getCorrespondences().size(); ++i) {
    EXPECT_LT((copy->getCorrespondences()[i].source - pass->getCorrespondences()[i].source).norm(),
              1e-9);
    EXPECT_LT((copy->getCorrespondences()[i].target - pass->getCorrespondences()[i].target).norm(),
              1e-9);
  }
  ASSERT_EQ(copy->getField().referenceCount(), pass->getField().referenceCount());
  for (std::size_t i = 0; i < pass->getField().referenceCount(); ++i)
    EXPECT_LT((copy->getField().weights()[i] - pass->getField().weights()[i]).norm(), 1e-6);
}

TEST_P(ColorBalanceSerializer, DefaultPassRoundTrips) {
  osg::ref_ptr<ColorBalancePass> pass = new ColorBalancePass;
  ASSERT_TRUE(osgDB::writeNodeFile(*pass, _path.string()));
  osg::ref_ptr<osg::Node> read = osgDB::readRefNodeFile(_path.string());
  auto* copy = dynamic_cast<ColorBalancePass*>(read.get());
  ASSERT_NE(copy, nullptr);
  EXPECT_TRUE(copy->getField().isIdentity());
  EXPECT_EQ(copy->getKernel(), camctl::RbfKernel());
  EXPECT_EQ(copy->getBlend(), 1.0f);
  EXPECT_EQ(copy->getMode(), ColorBalancePass::Field);
}

INSTANTIATE_TEST_SUITE_P(Formats, ColorBalanceSerializer, ::testing::Values(".osgt", ".osgb"),
                         [](const auto& info) { return std::string(info.param + 1); });
