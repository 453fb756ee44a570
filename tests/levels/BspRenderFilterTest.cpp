// BspRenderFilter on oa_dm1 and islanddm as OpenArenaLevel::load gives them: the faces the
// plugin found no image for (its white boxes and wireframes) are drawn with their shader
// script's image, or, without one, get node mask 0; islanddm's sky faces show its sky box;
// every drawable left has its texture; a second pass
// changes nothing; the polygon faces are drawn with their own triangles, not the plugin's
// fans; a node that is not the plugin's for this level is refused.
#include "osgCamCtl/levels/BspRenderFilter.h"

#include <gtest/gtest.h>

#include <osg/Geode>
#include <osg/NodeVisitor>
#include <osg/Texture>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "OpenArenaTestSupport.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "osgCamCtl/HeadlessContext.h"
#include "osgCamCtl/SceneCollision.h"
#include "osgCamCtl/levels/BspSpawnPoints.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

using namespace openarena_test;
using osgCamCtl::BspLevelGeometry;
using osgCamCtl::BspRenderFilter;
using osgCamCtl::OpenArenaLevel;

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

// How many of 200 rays from each seed (plugin frame, mirrored into the level's) first meet
// `level`'s triangles where they meet `faces`, within 2 cm.
int agreement(const osg::Node& level, const camctl::CollisionScene& faces,
              const std::vector<Eigen::Vector3f>& seeds) {
  const camctl::CollisionScene scene(osgCamCtl::SceneCollision::triangles(level));
  int agree = 0;
  for (const Eigen::Vector3f& seed : seeds)
    for (int i = 0; i < 200; ++i) {
      const double z = 1.0 - 2.0 * (i + 0.5) / 200, r = std::sqrt(1.0 - z * z), a = 2.39996 * i;
      const Eigen::Vector3f from(seed.x(), -seed.y(), seed.z() + 0.66f);
      const Eigen::Vector3f to =
          from + 60.0f * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z).cast<float>();
      const camctl::RayHit x = scene.closestHit(from, to), y = faces.closestHit(from, to);
      agree += std::abs((x.hit ? x.fraction : 1.0f) - (y.hit ? y.fraction : 1.0f)) * 60.0f < 0.02f;
    }
  return agree;
}

}  // namespace

TEST(BspRenderFilter, HidesTheWhiteBoxesOfOaDm1) {
  REQUIRE_OPENARENA_DATA();
  const osgCamCtl::OpenArenaLevel arena(sharedLevelCache(), kPackageData);
  osg::ref_ptr<osg::MatrixTransform> level =
      arena.load("oa_dm1", OpenArenaLevel::Surfaces::AsPlugin);
  BspLevelGeometry::Options options;
  options.dataDir = kPackageData;
  const BspLevelGeometry geometry = BspLevelGeometry::read(arena.unpack("oa_dm1").bsp, options);

  options.frame = BspLevelGeometry::Frame::Level;  // as OpenArenaLevel::load gives it
  const camctl::CollisionScene faces(
      BspLevelGeometry::read(arena.unpack("oa_dm1").bsp, options).drawnFaces());
  const int agreeBefore = agreement(*level, faces, geometry.seeds());
  DrawableCensus before;
  level->accept(before);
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
  // Each white box is either hidden or drawn with its shader script's image: on oa_dm1 all
  // have one (the window mkc_evil_e3window, the beams, the flames, the portal).
  EXPECT_EQ(report.untextured + report.retextured, before.visibleUntextured);
  EXPECT_GE(report.retextured, 30u);
  EXPECT_EQ(after.visible + after.hidden, before.visible);

  // The polygon faces' fans became their mesh triangles: rays from the seeds meet the
  // level's triangles where they meet the .bsp's own face triangles, but for hidden faces.
  EXPECT_GT(report.triangulated, 100u);
  const int agreeAfter = agreement(*level, faces, geometry.seeds());
  std::cout << "rays meeting the .bsp's faces where the plugin's triangles are: " << agreeBefore
            << " before, " << agreeAfter << " after, of " << geometry.seeds().size() * 200 << "\n";
  EXPECT_GT(agreeAfter, agreeBefore);
  EXPECT_GT(agreeAfter, static_cast<int>(geometry.seeds().size() * 200 * 97 / 100));

  const BspRenderFilter::Report again = BspRenderFilter::apply(*level, geometry);
  EXPECT_EQ(again.hidden(), report.hidden());
  DrawableCensus twice;
  level->accept(twice);
  EXPECT_EQ(twice.hidden, after.hidden);

  // islanddm: its terrain is drawn by blend shaders, no face has an image of its own name.
  osg::ref_ptr<osg::MatrixTransform> island =
      arena.load("islanddm", OpenArenaLevel::Surfaces::AsPlugin);
  const BspRenderFilter::Report terrain = BspRenderFilter::apply(
      *island, BspLevelGeometry::read(arena.unpack("islanddm").bsp, options));
  std::cout << "islanddm: " << terrain.drawables << " drawables, " << terrain.retextured
            << " drawn with their script's image, " << terrain.hidden() << " hidden ("
            << terrain.sky << " sky)\n";
  EXPECT_GT(terrain.retextured, terrain.drawables / 2);
  EXPECT_LT(terrain.hidden(), terrain.drawables / 10);
  EXPECT_GT(terrain.sky, 0u);  // its sky faces show its sky box
  DrawableCensus islandCensus;
  island->accept(islandCensus);
  EXPECT_EQ(islandCensus.visibleUntextured, 0u);

  // Another level's node is refused with a message.
  osg::ref_ptr<osg::Group> empty = new osg::Group;
  EXPECT_THROW(BspRenderFilter::apply(*empty, geometry), camctl::Error);
}

namespace {

// Pixels of a headless render of `level` (level frame) from `spawn` that are bright grey:
// what the plugin's untextured faces look like (white, lightmapped).
int whitePixels(osg::Node* level, const osgCamCtl::BspSpawnPoint& spawn) {
  osgCamCtl::HeadlessContext context(160, 120);
  context.setSceneData(level);
  context.camera()->setClearColor({0, 0, 0, 1});
  context.camera()->setProjectionMatrixAsPerspective(90.0, 160.0 / 120.0, 0.05, 500.0);
  const osg::Vec3d mirror(1, -1, 1);  // the spawn points are in the plugin's frame
  const osg::Vec3d eye = osg::componentMultiply(spawn.eye(), mirror);
  const osg::Vec3d look = osg::componentMultiply(spawn.lookDirection(), mirror);
  context.camera()->setViewMatrixAsLookAt(eye, eye + look, {0, 0, 1});
  context.frame();
  const osg::Image* color = context.color();
  int white = 0;
  for (int y = 0; y < color->t(); ++y)
    for (int x = 0; x < color->s(); ++x) {
      const unsigned char* p = color->data(x, y);
      const int low = std::min({p[0], p[1], p[2]}), high = std::max({p[0], p[1], p[2]});
      white += low > 120 && high - low < 10;  // bright grey: white, times a lightmap
    }
  return white;
}

}  // namespace

// islanddm rendered from its spawn points: the plugin's white terrain becomes textured.
TEST(BspRenderFilter, TheWhiteTerrainOfIslanddmRendersTextured) {
  REQUIRE_OPENARENA_DATA();
  const osgCamCtl::OpenArenaLevel arena(sharedLevelCache(), kPackageData);
  const fs::path bsp = arena.unpack("islanddm").bsp;
  const std::vector<osgCamCtl::BspSpawnPoint> spawns = osgCamCtl::BspSpawnPoints::read(bsp);
  ASSERT_GE(spawns.size(), 3u);
  osg::ref_ptr<osg::MatrixTransform> level =
      arena.load("islanddm", OpenArenaLevel::Surfaces::AsPlugin);
  int before = 0, after = 0;
  for (std::size_t i = 0; i < 3; ++i) before += whitePixels(level.get(), spawns[i]);
  BspLevelGeometry::Options options;
  options.dataDir = kPackageData;
  BspRenderFilter::apply(*level, BspLevelGeometry::read(bsp, options));
  for (std::size_t i = 0; i < 3; ++i) after += whitePixels(level.get(), spawns[i]);
  std::cout << "bright grey pixels from three spawn points: " << before << " before, " << after
            << " after, of " << 3 * 160 * 120 << "\n";
  EXPECT_GT(before, 3 * 160 * 120 / 10);  // the white terrain fills the view
  EXPECT_LT(after, before / 10);
}

namespace {

// Renders islanddm from its first spawn point looking up 22° in four directions; counts the
// pixels of the clear colour (magenta) and the bluish ones.
struct SkyView {
  int clear = 0, blue = 0, total = 0;
};
SkyView lookUp(osg::Node* level, const osgCamCtl::BspSpawnPoint& spawn) {
  osgCamCtl::HeadlessContext context(160, 120);
  context.setSceneData(level);
  context.camera()->setClearColor({1, 0, 1, 1});
  context.camera()->setProjectionMatrixAsPerspective(90.0, 160.0 / 120.0, 0.05, 500.0);
  const osg::Vec3d eye = osg::componentMultiply(spawn.eye(), osg::Vec3d(1, -1, 1));
  SkyView view;
  for (int k = 0; k < 4; ++k) {
    const double yaw = k * osg::PI / 2;
    context.camera()->setViewMatrixAsLookAt(
        eye, eye + osg::Vec3d(std::cos(yaw), std::sin(yaw), 0.4), {0, 0, 1});
    context.frame();
    const osg::Image* color = context.color();
    for (int y = color->t() / 2; y < color->t(); ++y)  // the upper half (rows bottom-up)
      for (int x = 0; x < color->s(); ++x) {
        const unsigned char* p = color->data(x, y);
        view.clear += p[0] > 250 && p[1] < 5 && p[2] > 250;
        view.blue += p[2] > p[0] + 20 && p[2] > p[1];
        ++view.total;
      }
  }
  return view;
}

}  // namespace

// islanddm's sky shader names a far box (env/sky1/sky001): its sky faces show it.
TEST(BspRenderFilter, TheSkyOfIslanddmShowsItsBox) {
  REQUIRE_OPENARENA_DATA();
  const osgCamCtl::OpenArenaLevel arena(sharedLevelCache(), kPackageData);
  const fs::path bsp = arena.unpack("islanddm").bsp;
  const std::vector<osgCamCtl::BspSpawnPoint> spawns = osgCamCtl::BspSpawnPoints::read(bsp);
  ASSERT_FALSE(spawns.empty());
  osg::ref_ptr<osg::MatrixTransform> level =
      arena.load("islanddm", OpenArenaLevel::Surfaces::AsPlugin);
  const SkyView before = lookUp(level.get(), spawns[0]);
  BspLevelGeometry::Options options;
  options.dataDir = kPackageData;
  const BspRenderFilter::Report report =
      BspRenderFilter::apply(*level, BspLevelGeometry::read(bsp, options));
  const SkyView after = lookUp(level.get(), spawns[0]);
  std::cout << "looking up: " << before.clear << " clear, " << before.blue
            << " blue pixels before, " << after.clear << " clear, " << after.blue
            << " blue after, of " << after.total << "\n";
  EXPECT_GT(report.sky, 0u);
  EXPECT_GT(before.clear, before.total / 5);  // the plugin's sky: wireframes on nothing
  EXPECT_LT(after.clear, after.total / 100);  // the box fills it
  EXPECT_GT(after.blue, after.total / 3);     // a blue sky with clouds
}
