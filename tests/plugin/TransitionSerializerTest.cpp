// The TransitionManipulator wrapper in plugin/ (osgdb_serializers_osgcamctl): its settings
// and stations survive .osgt and .osgb round trips; bad values in a file are reported and
// left at their defaults.
#include <gtest/gtest.h>

#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include "SerializerTest.h"
#include "osgCamCtl/TransitionManipulator.h"

using osgCamCtl::TransitionManipulator;

namespace {

class TransitionSerializer : public camctl_test::SerializerTest<> {
 protected:
  TransitionSerializer() : SerializerTest("camctl_transition_") {}
};

osg::ref_ptr<TransitionManipulator> configured() {
  osg::ref_ptr<TransitionManipulator> m = new TransitionManipulator;
  m->setMaxSpeed(7.25);
  m->setMaxAcceleration(2.5);
  m->setTurnRate(1.75);
  m->setUpAxis({0, 1, 0});
  m->setCameraRadius(0.3f);
  m->setAlpha(12.5f);
  m->setRefine(false);
  m->setOcclusionMapSize(48);
  m->setStationKey('k');
  m->setHighlightPath(true);
  m->addStation({1, 2, 3}, {4, 5, 6});
  m->addStation({-1.5, 0.25, 2}, {7, 8, 9.5});
  return m;
}

void expectConfigured(const TransitionManipulator& m) {
  EXPECT_DOUBLE_EQ(m.getMaxSpeed(), 7.25);
  EXPECT_DOUBLE_EQ(m.getMaxAcceleration(), 2.5);
  EXPECT_DOUBLE_EQ(m.getTurnRate(), 1.75);
  EXPECT_EQ(m.getUpAxis(), osg::Vec3d(0, 1, 0));
  EXPECT_FLOAT_EQ(m.getCameraRadius(), 0.3f);
  EXPECT_FLOAT_EQ(m.getAlpha(), 12.5f);
  EXPECT_FALSE(m.getRefine());
  EXPECT_EQ(m.getOcclusionMapSize(), 48);
  EXPECT_EQ(m.getStationKey(), 'k');
  EXPECT_TRUE(m.getHighlightPath());
  ASSERT_EQ(m.getStations().size(), 2u);
  EXPECT_EQ(m.getStations()[0].end, osg::Vec3d(1, 2, 3));
  EXPECT_EQ(m.getStations()[0].focus, osg::Vec3d(4, 5, 6));
  EXPECT_EQ(m.getStations()[1].end, osg::Vec3d(-1.5, 0.25, 2));
  EXPECT_EQ(m.getStations()[1].focus, osg::Vec3d(7, 8, 9.5));
}

}  // namespace

TEST_F(TransitionSerializer, SettingsRoundTripThroughOsgtAndOsgb) {
  osg::ref_ptr<TransitionManipulator> m = configured();
  for (const char* ext : {".osgt", ".osgb"}) {
    ASSERT_TRUE(osgDB::writeObjectFile(*m, path(ext))) << ext;
    osg::ref_ptr<osg::Object> read = osgDB::readRefObjectFile(path(ext));
    ASSERT_TRUE(read.valid()) << ext;
    auto* back = dynamic_cast<TransitionManipulator*>(read.get());
    ASSERT_NE(back, nullptr) << "no osgCamCtl::TransitionManipulator read back from " << ext;
    expectConfigured(*back);
  }
  // Defaults round-trip too (no stations written).
  osg::ref_ptr<TransitionManipulator> plain = new TransitionManipulator;
  ASSERT_TRUE(osgDB::writeObjectFile(*plain, path(".osgt")));
  osg::ref_ptr<TransitionManipulator> read =
      camctl_test::readBack<TransitionManipulator>(path(".osgt"));
  auto* back = read.get();
  ASSERT_NE(back, nullptr);
  EXPECT_DOUBLE_EQ(back->getMaxSpeed(), TransitionManipulator::kDefaultMaxSpeed);
  EXPECT_TRUE(back->getRefine());
  EXPECT_TRUE(back->getStations().empty());
  EXPECT_EQ(back->getStationKey(), TransitionManipulator::kDefaultStationKey);
}

TEST_F(TransitionSerializer, BadValuesInAFileKeepTheDefaults) {
  ASSERT_TRUE(osgDB::writeObjectFile(*configured(), path(".osgt")));
  camctl_test::editText(path(".osgt"), {{"MaxSpeed 7.25", "MaxSpeed -3"},
                                        {"OcclusionMapSize 48", "OcclusionMapSize 0"}});
  osg::ref_ptr<TransitionManipulator> read =
      camctl_test::readBack<TransitionManipulator>(path(".osgt"));
  auto* back = read.get();
  ASSERT_NE(back, nullptr);
  EXPECT_DOUBLE_EQ(back->getMaxSpeed(), TransitionManipulator::kDefaultMaxSpeed);
  EXPECT_EQ(back->getOcclusionMapSize(), camctl::PlannerSettings{}.occlusionMapSize);
  EXPECT_DOUBLE_EQ(back->getMaxAcceleration(), 2.5);  // the good values still load
  EXPECT_EQ(back->getStations().size(), 2u);
}
