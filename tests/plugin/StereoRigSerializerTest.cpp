// The wrappers in plugin/ (osgdb_serializers_osgcamctl): a scene with a StereoRig
// written to .osgt and read back keeps every setting.
#include <gtest/gtest.h>

#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <filesystem>

#include "../nodes/stereo/StereoScene.h"
#include "SerializerTest.h"
#include "osgCamCtl/GpuResidentStereo.h"
#include "osgCamCtl/StereoRig.h"

using osgCamCtl::StereoRig;

namespace {

// osgDB's ASCII number parser is not correctly rounded: compare to a few ulps.
void expectRangeEq(const camctl::DepthRange& actual, const camctl::DepthRange& expected) {
  EXPECT_DOUBLE_EQ(actual.near, expected.near);
  EXPECT_DOUBLE_EQ(actual.far, expected.far);
}

class StereoRigSerializer : public camctl_test::SerializerTest<> {
 protected:
  StereoRigSerializer() : SerializerTest("camctl_stereorig_") {}
  void SetUp() override {
    SerializerTest::SetUp();
    _path = path(".osgt");
  }
  std::filesystem::path _path;
};

}  // namespace

TEST_F(StereoRigSerializer, StereoRigRoundTripsThroughOsgt) {
  osg::ref_ptr<osg::Group> root = new osg::Group;
  osg::ref_ptr<StereoRig> rig = new StereoRig(camctl::Display::tv(), {-40.0, 60.0});
  rig->setVelocity(12.5);
  rig->setAdaptation(StereoRig::FailSafe);
  rig->setInitialParameters(0.7, 23.0);
  rig->setOutput(StereoRig::TopBottom);
  rig->setComputation(StereoRig::GpuResident);
  rig->setGpuTextured(true);
  rig->setSceneRange({2.0, 80.0});
  rig->addLabel(0x4, {-7.5, 0.0}, 3.0);
  rig->setEnvironmentWeight(0.5);
  rig->getDepthRangePass()->setResolution({160, 90});
  rig->getDepthRangePass()->setClipRange({0.5, 300.0});
  rig->getDepthRangePass()->setTraversalMask(0x3);
  osg::ref_ptr<osgCamCtl::TargetRangeTrack> track = new osgCamCtl::TargetRangeTrack;
  track->addKey(0.0, {-40.0, 60.0});
  track->addKey(2.5, {-10.0, 20.0});
  rig->setTargetRangeTrack(track.get());
  rig->addChild(stereo_test::rectangle(-1, -1, 1, 1, 5.0f, {1, 1, 1, 1}));
  root->addChild(rig.get());
  ASSERT_TRUE(osgDB::writeNodeFile(*root, _path.string()));

  osg::ref_ptr<osg::Node> read = osgDB::readNodeFile(_path.string());
  ASSERT_TRUE(read.valid());
  osg::Group* group = read->asGroup();
  ASSERT_TRUE(group && group->getNumChildren() == 1);
  auto* back = dynamic_cast<StereoRig*>(group->getChild(0));
  ASSERT_NE(back, nullptr) << "no osgCamCtl::StereoRig read back (plugin not found?)";
  EXPECT_EQ(back->getDisplay().name, "TV");
  EXPECT_EQ(back->getDisplay().screenWidth, camctl::Display::tv().screenWidth);
  EXPECT_EQ(back->getDisplay().viewerDistance, camctl::Display::tv().viewerDistance);
  EXPECT_EQ(back->getDisplay().eyeSeparation, camctl::Display::tv().eyeSeparation);
  expectRangeEq(back->getTargetRange(), (camctl::DepthRange{-40.0, 60.0}));
  EXPECT_DOUBLE_EQ(back->getVelocity(), 12.5);
  EXPECT_EQ(back->getAdaptation(), StereoRig::FailSafe);
  ASSERT_TRUE(back->getInitialParameters().has_value());
  EXPECT_DOUBLE_EQ(back->getInitialParameters()->interaxial, 0.7);
  EXPECT_DOUBLE_EQ(back->getInitialParameters()->convergence, 23.0);
  EXPECT_EQ(back->getOutput(), StereoRig::TopBottom);
  EXPECT_EQ(back->getComputation(), StereoRig::GpuResident);
  EXPECT_TRUE(back->getGpuTextured());
  ASSERT_TRUE(back->getSceneRange().has_value());
  expectRangeEq(*back->getSceneRange(), (camctl::DepthRange{2.0, 80.0}));
  ASSERT_EQ(back->getLabels().size(), 1u);
  EXPECT_EQ(back->getLabels()[0].nodeMask, 0x4u);
  expectRangeEq(back->getLabels()[0].targetRange, (camctl::DepthRange{-7.5, 0.0}));
  EXPECT_DOUBLE_EQ(back->getLabels()[0].weight, 3.0);
  EXPECT_DOUBLE_EQ(back->getEnvironmentWeight(), 0.5);
  ASSERT_NE(back->getDepthRangePass(), nullptr);
  EXPECT_EQ(back->getDepthRangePass()->getResolution(), osg::Vec2i(160, 90));
  expectRangeEq(back->getDepthRangePass()->getClipRange(), (camctl::DepthRange{0.5, 300.0}));
  EXPECT_EQ(back->getDepthRangePass()->getTraversalMask(), 0x3u);
  ASSERT_NE(back->getTargetRangeTrack(), nullptr);
  const auto& keys = back->getTargetRangeTrack()->getKeys();
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_DOUBLE_EQ(keys.rbegin()->first, 2.5);
  expectRangeEq(keys.rbegin()->second, (camctl::DepthRange{-10.0, 20.0}));
  EXPECT_EQ(back->getNumChildren(), 1u);
}

TEST_F(StereoRigSerializer, EveryComputationModeRoundTrips) {
  for (StereoRig::Computation computation : {StereoRig::CpuReadback, StereoRig::GpuResident,
                                             StereoRig::Fixed, StereoRig::CpuPreviousFrame}) {
    osg::ref_ptr<StereoRig> rig = new StereoRig;
    rig->setComputation(computation);
    ASSERT_TRUE(osgDB::writeNodeFile(*rig, _path.string()));
    osg::ref_ptr<osg::Node> read = osgDB::readNodeFile(_path.string());
    auto* back = dynamic_cast<StereoRig*>(read.get());
    ASSERT_NE(back, nullptr);
    EXPECT_EQ(back->getComputation(), computation);
  }
}

// The GPU technique's parameters, as the rig's properties and as an object of its own.
TEST_F(StereoRigSerializer, GpuResidentTechniqueRoundTrips) {
  osg::ref_ptr<osgCamCtl::GpuResidentStereo> technique = new osgCamCtl::GpuResidentStereo;
  technique->setTextured(true);
  technique->setReadBackParameters(true);
  ASSERT_TRUE(osgDB::writeObjectFile(*technique, _path.string()));
  osg::ref_ptr<osg::Object> read = osgDB::readObjectFile(_path.string());
  auto* back = dynamic_cast<osgCamCtl::GpuResidentStereo*>(read.get());
  ASSERT_NE(back, nullptr);
  EXPECT_TRUE(back->getTextured());
  EXPECT_TRUE(back->getReadBackParameters());
  EXPECT_NE(back->getParameterTexture(), technique->getParameterTexture()) << "own GPU state";

  // A rig given the technique reports and writes its parameters.
  osg::ref_ptr<StereoRig> rig = new StereoRig;
  rig->setTechnique(back);
  EXPECT_EQ(rig->getComputation(), StereoRig::GpuResident);
  EXPECT_EQ(rig->getTechnique(), back);
  EXPECT_EQ(rig->getParameterTexture(), back->getParameterTexture());
  ASSERT_TRUE(osgDB::writeNodeFile(*rig, _path.string()));
  osg::ref_ptr<osg::Node> rigRead = osgDB::readNodeFile(_path.string());
  auto* rigBack = dynamic_cast<StereoRig*>(rigRead.get());
  ASSERT_NE(rigBack, nullptr);
  EXPECT_EQ(rigBack->getComputation(), StereoRig::GpuResident);
  EXPECT_TRUE(rigBack->getGpuTextured());
  EXPECT_TRUE(rigBack->getReadBackParameters());
  auto* techniqueBack = dynamic_cast<osgCamCtl::GpuResidentStereo*>(rigBack->getTechnique());
  ASSERT_NE(techniqueBack, nullptr);
  EXPECT_TRUE(techniqueBack->getTextured());
}

TEST_F(StereoRigSerializer, StandaloneDepthRangePassRoundTrips) {
  osg::ref_ptr<osgCamCtl::DepthRangePass> pass = new osgCamCtl::DepthRangePass;
  pass->setReadBack(true);
  pass->setDrawChildren(false);
  pass->setResolution({33, 17});
  ASSERT_TRUE(osgDB::writeNodeFile(*pass, _path.string()));
  osg::ref_ptr<osg::Node> read = osgDB::readNodeFile(_path.string());
  auto* back = dynamic_cast<osgCamCtl::DepthRangePass*>(read.get());
  ASSERT_NE(back, nullptr);
  EXPECT_TRUE(back->getReadBack());
  EXPECT_FALSE(back->getDrawChildren());
  EXPECT_EQ(back->getResolution(), osg::Vec2i(33, 17));
  expectRangeEq(back->getClipRange(), (camctl::DepthRange{0.0, 0.0}));
}
