// common/PlanningScene: what the tools (and the benches) plan on. A lone Quake 3 level is
// planned on its own geometry — BspLevelGeometry's brushes for collision, its opaque faces for
// visibility, its spawn points then items as seeds — whichever way it is asked for; anything
// else on its render triangles with no separate occluders and no seeds.
#include <gtest/gtest.h>

#include <osg/Geode>
#include <osg/Geometry>

#include <fstream>

#include "../../levels/OpenArenaTestSupport.h"
#include "camctl/Error.h"
#include "common/PlanningScene.h"
#include "osgCamCtl/levels/BspLevelGeometry.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

namespace {

using camctl::common::PlanningScene;
using namespace openarena_test;

TEST(PlanningScene, ALevelIsPlannedOnItsBrushesOpaqueFacesAndSeeds) {
  REQUIRE_OPENARENA_DATA();
  const fs::path bsp =
      osgCamCtl::OpenArenaLevel(sharedLevelCache(), kPackageData).unpack("oa_dm1").bsp;
  const osgCamCtl::BspLevelGeometry level = osgCamCtl::BspLevelGeometry::read(bsp);
  const PlanningScene scene = PlanningScene::ofLevel(bsp.string());
  ASSERT_TRUE(scene.collision && scene.occluders);
  EXPECT_EQ(scene.collision->triangles().fingerprint(), level.collision().fingerprint());
  EXPECT_EQ(scene.occluders->triangles().fingerprint(), level.occluders().fingerprint());
  EXPECT_NE(scene.collision->triangles().fingerprint(), scene.occluders->triangles().fingerprint());
  EXPECT_EQ(&scene.occluderScene(), scene.occluders.get());
  EXPECT_EQ(scene.seeds, level.seeds());
  EXPECT_EQ(scene.spawnSeeds, level.spawnSeeds());
  EXPECT_GT(scene.spawnSeeds, 0u);
  EXPECT_LT(scene.spawnSeeds, scene.seeds.size());  // oa_dm1 has items too

  // The same through of(), whatever node the loader made of it (the node is not read).
  const osg::ref_ptr<osg::Group> unread = new osg::Group;
  const PlanningScene viaModels = PlanningScene::of({bsp.string()}, *unread);
  EXPECT_EQ(viaModels.collision->triangles().fingerprint(), level.collision().fingerprint());
  EXPECT_EQ(viaModels.spawnSeeds, level.spawnSeeds());
  // And from a level read already.
  const PlanningScene fromLevel = PlanningScene::ofLevel(level);
  EXPECT_EQ(fromLevel.occluders->triangles().fingerprint(), level.occluders().fingerprint());
  EXPECT_EQ(fromLevel.seeds, level.seeds());
}

TEST(PlanningScene, OtherScenesUseTheirRenderTrianglesWithoutSeeds) {
  osg::ref_ptr<osg::Geometry> quad =
      osg::createTexturedQuadGeometry(osg::Vec3(0, 0, 0), osg::Vec3(4, 0, 0), osg::Vec3(0, 4, 0));
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(quad);
  const PlanningScene scene = PlanningScene::of({"floor.osgt"}, *geode);
  ASSERT_TRUE(scene.collision);
  EXPECT_EQ(scene.collision->triangles().triangleCount(), 2u);
  EXPECT_FALSE(scene.occluders);
  EXPECT_EQ(&scene.occluderScene(), scene.collision.get());
  EXPECT_TRUE(scene.seeds.empty());
  EXPECT_EQ(scene.spawnSeeds, 0u);
}

TEST(PlanningScene, AMissingOrBrokenLevelIsAnError) {
  TempFolder folder;
  EXPECT_THROW(PlanningScene::ofLevel((folder.path() / "none.bsp").string()), camctl::Error);
  const fs::path broken = folder.path() / "broken.bsp";
  std::ofstream(broken) << "IBSP but not a level";
  EXPECT_THROW(PlanningScene::ofLevel(broken.string()), camctl::Error);
}

}  // namespace
