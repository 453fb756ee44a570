// The FollowManipulator and SpectatorManipulator wrappers in plugin/
// (osgdb_serializers_osgcamctl): their settings survive .osgt and .osgb round trips; bad
// values in a file are reported and left at their defaults.
#include <gtest/gtest.h>

#include <osgDB/WriteFile>

#include "SerializerTest.h"
#include "osgCamCtl/SpectatorManipulator.h"

using osgCamCtl::FollowManipulator;
using osgCamCtl::SpectatorManipulator;

namespace {

class FollowSerializer : public camctl_test::SerializerTest<> {
 protected:
  FollowSerializer() : SerializerTest("camctl_follow_") {}
  template <typename T>
  osg::ref_ptr<T> roundTrip(const T& object, const char* ext) {
    return camctl_test::roundTrip(object, path(ext));
  }
};

void configure(FollowManipulator& m) {
  m.setFollowDistance(5.5);
  m.setElevation(-0.25);
  m.setMaxSpeed(12.5);
  m.setCameraRadius(0.35f);
  m.setJumpThreshold(2.25);
  m.setTurnRate(1.5);
  m.setRiskPrediction(true);
  m.setRiskLookahead(1.75f);
  m.setRiskThreshold(0.3f);
}

void expectConfigured(const FollowManipulator& m) {
  EXPECT_DOUBLE_EQ(m.getFollowDistance(), 5.5);
  EXPECT_DOUBLE_EQ(m.getElevation(), -0.25);
  EXPECT_DOUBLE_EQ(m.getMaxSpeed(), 12.5);
  EXPECT_FLOAT_EQ(m.getCameraRadius(), 0.35f);
  EXPECT_DOUBLE_EQ(m.getJumpThreshold(), 2.25);
  EXPECT_DOUBLE_EQ(m.getTurnRate(), 1.5);
  EXPECT_TRUE(m.getRiskPrediction());
  EXPECT_FLOAT_EQ(m.getRiskLookahead(), 1.75f);
  EXPECT_FLOAT_EQ(m.getRiskThreshold(), 0.3f);
}

}  // namespace

TEST_F(FollowSerializer, FollowSettingsRoundTripThroughOsgtAndOsgb) {
  osg::ref_ptr<FollowManipulator> m = new FollowManipulator;
  configure(*m);
  for (const char* ext : {".osgt", ".osgb"}) {
    osg::ref_ptr<FollowManipulator> back = roundTrip(*m, ext);
    ASSERT_TRUE(back.valid()) << "no osgCamCtl::FollowManipulator read back from " << ext;
    EXPECT_EQ(back->className(), std::string("FollowManipulator"));
    expectConfigured(*back);
  }
  osg::ref_ptr<FollowManipulator> plain = new FollowManipulator;
  osg::ref_ptr<FollowManipulator> back = roundTrip(*plain, ".osgt");
  ASSERT_TRUE(back.valid());
  EXPECT_DOUBLE_EQ(back->getFollowDistance(), FollowManipulator::kDefaultFollowDistance);
  EXPECT_FALSE(back->getRiskPrediction());
  EXPECT_FLOAT_EQ(back->getRiskThreshold(), FollowManipulator::kDefaultRiskThreshold);
}

TEST_F(FollowSerializer, SpectatorSettingsRoundTripWithTheInheritedFollowSettings) {
  osg::ref_ptr<SpectatorManipulator> m = new SpectatorManipulator;
  configure(*m);
  m->setSwitchKey('q');
  for (const char* ext : {".osgt", ".osgb"}) {
    osg::ref_ptr<SpectatorManipulator> back = roundTrip(*m, ext);
    ASSERT_TRUE(back.valid()) << "no osgCamCtl::SpectatorManipulator read back from " << ext;
    expectConfigured(*back);
    EXPECT_EQ(back->getSwitchKey(), 'q');
    EXPECT_EQ(back->getNumTargets(), 0u);
  }
}

TEST_F(FollowSerializer, BadValuesInAFileKeepTheDefaults) {
  osg::ref_ptr<FollowManipulator> m = new FollowManipulator;
  configure(*m);
  ASSERT_TRUE(osgDB::writeObjectFile(*m, path(".osgt")));
  camctl_test::editText(
      path(".osgt"), {{"Distance 5.5", "Distance -3"}, {"RiskThreshold 0.3", "RiskThreshold 7"}});
  osg::ref_ptr<FollowManipulator> read = camctl_test::readBack<FollowManipulator>(path(".osgt"));
  auto* back = read.get();
  ASSERT_NE(back, nullptr);
  EXPECT_DOUBLE_EQ(back->getFollowDistance(), FollowManipulator::kDefaultFollowDistance);
  EXPECT_FLOAT_EQ(back->getRiskThreshold(), FollowManipulator::kDefaultRiskThreshold);
  EXPECT_DOUBLE_EQ(back->getMaxSpeed(), 12.5);  // the good values still load
  EXPECT_TRUE(back->getRiskPrediction());
}

TEST_F(FollowSerializer, FilesWithTheOldPropertyNamesStillLoad) {
  osg::ref_ptr<FollowManipulator> m = new FollowManipulator;
  configure(*m);
  ASSERT_TRUE(osgDB::writeObjectFile(*m, path(".osgt")));
  // Before the rename the follow distance was written as Distance, the risk look-ahead as
  // RiskC (files of earlier versions).
  camctl_test::editText(path(".osgt"), {{"FollowDistance 5.5", "Distance 5.5"},
                                        {"RiskLookahead 1.75", "RiskC 1.75"}});
  osg::ref_ptr<FollowManipulator> back = camctl_test::readBack<FollowManipulator>(path(".osgt"));
  ASSERT_NE(back.get(), nullptr);
  expectConfigured(*back);
}
