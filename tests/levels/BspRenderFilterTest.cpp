// BspRenderFilter on oa_dm1 as OpenArenaLevel::load gives it (textured, repaired): the
// drawables of faces Quake 3 does not draw and those the plugin found no image for (its white
// boxes and wireframes) get node mask 0; every drawable left has its texture; a second pass
// changes nothing; a node that is not the plugin's for this level is refused.
#include "osgCamCtl/levels/BspRenderFilter.h"

#include <gtest/gtest.h>

#include <osg/Geode>
#include <osg/NodeVisitor>
#include <osg/Texture>

#include <iostream>

#include "OpenArenaTestSupport.h"
#include "camctl/Error.h"
#include "osgCamCtl/SceneCollision.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

using namespace openarena_test;
using osgCamCtl::BspLevelGeometry;
using osgCamCtl::BspRenderFilter;

namespace {

// Drawables by whether they are visible and textured (an image on unit 0).
struct DrawableCensus : osg::NodeVisitor {
  DrawableCensus() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) { setNodeMaskOverride(~0u); }
  unsigned visible = 0, hidden = 0, visibleUntextured = 0;
  void apply(osg::Drawable& d) override {
    if (d.getNodeMask() == 0) {
      ++hidden;
      return;
    }
    ++visible;
    const osg::StateSet* s = d.getStateSet();
    const auto* t = s ? dynamic_cast<const osg::Texture*>(
                            s->getTextureAttribute(0, osg::StateAttribute::TEXTURE))
                      : nullptr;
    if (!t || !t->getImage(0)) ++visibleUntextured;
  }
};

}  // namespace

TEST(BspRenderFilter, HidesTheWhiteBoxesOfOaDm1) {
  REQUIRE_OPENARENA_DATA();
  const osgCamCtl::OpenArenaLevel arena(sharedLevelCache(), kPackageData);
  osg::ref_ptr<osg::MatrixTransform> level = arena.load("oa_dm1");
  BspLevelGeometry::Options options;
  options.dataDir = kPackageData;
  const BspLevelGeometry geometry = BspLevelGeometry::read(arena.unpack("oa_dm1").bsp, options);

  DrawableCensus before;
  level->accept(before);
  const std::size_t trianglesBefore = osgCamCtl::SceneCollision::triangles(*level).triangleCount();
  const BspRenderFilter::Report report = BspRenderFilter::apply(*level, geometry);
  DrawableCensus after;
  level->accept(after);
  std::cout << report.drawables << " drawables: " << before.visibleUntextured
            << " untextured before; hidden " << report.undrawn << " undrawn, " << report.untextured
            << " untextured (" << report.sky << " sky)\n";

  EXPECT_EQ(before.hidden, 0u);
  EXPECT_EQ(report.drawables, before.visible);
  EXPECT_GT(before.visibleUntextured, 0u);  // the plugin's white boxes are there
  EXPECT_EQ(after.visibleUntextured, 0u);   // and gone
  EXPECT_EQ(after.hidden, report.hidden());
  EXPECT_GE(report.hidden(), before.visibleUntextured);
  EXPECT_EQ(after.visible + after.hidden, before.visible);
  EXPECT_LT(osgCamCtl::SceneCollision::triangles(*level).triangleCount(), trianglesBefore);

  const BspRenderFilter::Report again = BspRenderFilter::apply(*level, geometry);
  EXPECT_EQ(again.hidden(), report.hidden());
  DrawableCensus twice;
  level->accept(twice);
  EXPECT_EQ(twice.hidden, after.hidden);

  // Another level's node is refused with a message.
  osg::ref_ptr<osg::Group> empty = new osg::Group;
  EXPECT_THROW(BspRenderFilter::apply(*empty, geometry), camctl::Error);
}
