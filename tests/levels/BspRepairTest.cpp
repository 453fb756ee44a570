// BspRepair on a real level (oa_dm1 from Debian's OpenArena packages), against what OSG's
// bsp plugin returns on its own: the curved surfaces come out once, the lightmapped
// surfaces render at Quake 3's overbright brightness (twice the plugin's, clamped) in a
// real headless render, models lose their doubled texture binding, a second repair finds
// nothing, and OpenArenaLevel::load hands out the mended level.
#include "osgCamCtl/levels/BspRepair.h"

#include <gtest/gtest.h>

#include <osg/NodeVisitor>
#include <osg/TexEnvCombine>
#include <osg/Texture>
#include <osgDB/ReadFile>
#include <osgDB/Registry>

#include <algorithm>
#include <vector>

#include "OpenArenaTestSupport.h"
#include "osgCamCtl/HeadlessContext.h"
#include "osgCamCtl/SceneCollision.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

using namespace openarena_test;
using osgCamCtl::BspRepair;

namespace {

// The unpacked root on osgDB's data path for one scope: the plugin finds the textures there.
class TexturePath {
 public:
  explicit TexturePath(const fs::path& root) {
    osgDB::Registry::instance()->getDataFilePathList().push_front(root.string());
  }
  ~TexturePath() { osgDB::Registry::instance()->getDataFilePathList().pop_front(); }
  TexturePath(const TexturePath&) = delete;
  TexturePath& operator=(const TexturePath&) = delete;
};

// A map read twice by the plugin alone: `plain` as it comes, `mended` after BspRepair.
class BspRepairTest : public testing::Test {
 protected:
  void read(const char* name) {
    unpacked = osgCamCtl::OpenArenaLevel(cache.path(), kPackageData).unpack(name);
    TexturePath textures(unpacked.root);
    plain = osgDB::readRefNodeFile(unpacked.bsp.string());
    mended = osgDB::readRefNodeFile(unpacked.bsp.string());
    ASSERT_TRUE(plain && mended);
    report = BspRepair::apply(*mended);
  }
  static unsigned total(const BspRepair::Report& r) { return r.patches + r.lightmapped + r.models; }

  TempFolder cache;
  osgCamCtl::OpenArenaLevel::Unpacked unpacked;
  osg::ref_ptr<osg::Node> plain, mended;
  BspRepair::Report report;
};

// How the geometries' texture units are set up.
struct Units : osg::NodeVisitor {
  Units() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
  int doubled = 0, lightmapped = 0, overbright = 0;
  void apply(osg::Geometry& g) override {
    const osg::StateSet* s = g.getStateSet();
    if (!s) return;
    const auto* first = s->getTextureAttribute(0, osg::StateAttribute::TEXTURE);
    const auto* second =
        dynamic_cast<const osg::Texture*>(s->getTextureAttribute(1, osg::StateAttribute::TEXTURE));
    if (!second) return;
    if (second == first) ++doubled;
    if (second->getImage(0) && second->getImage(0)->s() == 128) ++lightmapped;
    const auto* env = dynamic_cast<const osg::TexEnvCombine*>(
        s->getTextureAttribute(1, osg::StateAttribute::TEXENV));
    if (env && env->getScale_RGB() == BspRepair::kOverbright &&
        env->getCombine_RGB() == osg::TexEnvCombine::MODULATE)
      ++overbright;
  }
};

// The level from inside, at a spawn point (Quake units × 0.0254 m, the plugin's y negated).
std::vector<unsigned char> render(osg::Node* level) {
  osgCamCtl::HeadlessContext context(160, 120);
  context.setSceneData(level);
  context.camera()->setClearColor({0, 0, 0, 1});
  context.camera()->setProjectionMatrixAsPerspective(70.0, 160.0 / 120.0, 0.05, 200.0);
  context.camera()->setViewMatrixAsLookAt({-16.66, -24.79, 1.6}, {14.63, -19.1, 1.4}, {0, 0, 1});
  context.frame();
  const osg::Image* color = context.color();
  return {color->data(), color->data() + color->getTotalSizeInBytes()};
}

}  // namespace

// oa_minia's curved surfaces: the plugin returns 8 times their triangles plus cross-cuts.
TEST_F(BspRepairTest, MendsTheCurvedSurfacesOnce) {
  REQUIRE_OPENARENA_DATA();
  ASSERT_NO_FATAL_FAILURE(read("oa_minia"));
  EXPECT_GT(report.patches, 100u);
  EXPECT_EQ(total(BspRepair::apply(*mended)), 0u) << "idempotent";
  // By file name: only .bsp files (any case) are mended.
  EXPECT_EQ(total(BspRepair::applyIfBsp("level.osgb", *plain)), 0u);
  osg::ref_ptr<osg::Node> upper;
  {
    TexturePath textures(unpacked.root);
    upper = osgDB::readRefNodeFile(unpacked.bsp.string());
  }
  ASSERT_TRUE(upper);
  EXPECT_EQ(BspRepair::applyIfBsp("MAPS/OA_MINIA.BSP", *upper).patches, report.patches);

  // As many triangles as the file's faces make (less a few degenerate ones), not 8 times.
  const std::size_t plainTriangles = osgCamCtl::SceneCollision::triangles(*plain).triangleCount();
  const std::size_t mendedTriangles = osgCamCtl::SceneCollision::triangles(*mended).triangleCount();
  const std::size_t fileTriangles = readRawBsp(unpacked.bsp).triangles;
  EXPECT_GT(plainTriangles, 4 * fileTriangles);
  EXPECT_LE(mendedTriangles, fileTriangles);
  EXPECT_GE(mendedTriangles, fileTriangles * 95 / 100);

  // The level's own loader hands out the mended level (in metres, mirrored back: the
  // triangles are the same ones).
  osg::ref_ptr<osg::Node> loaded =
      osgCamCtl::OpenArenaLevel(cache.path(), kPackageData)
          .load("oa_minia", osgCamCtl::OpenArenaLevel::Surfaces::AsPlugin);
  ASSERT_TRUE(loaded);
  EXPECT_EQ(osgCamCtl::SceneCollision::triangles(*loaded).triangleCount(), mendedTriangles);
  EXPECT_EQ(total(BspRepair::apply(*loaded)), 0u);
}

// oa_dm1's lightmaps and models, and a real render of the level from a spawn point.
TEST_F(BspRepairTest, LightsTheLevelLikeQuake3) {
  REQUIRE_OPENARENA_DATA();
  ASSERT_NO_FATAL_FAILURE(read("oa_dm1"));
  EXPECT_GT(report.lightmapped, 100u);
  EXPECT_GT(report.models, 0u);

  Units before, after;
  plain->accept(before);
  mended->accept(after);
  EXPECT_EQ(before.overbright, 0);
  EXPECT_EQ(static_cast<unsigned>(before.doubled), report.models);
  EXPECT_EQ(after.doubled, 0);
  EXPECT_EQ(static_cast<unsigned>(after.lightmapped), report.lightmapped);
  EXPECT_EQ(after.overbright, after.lightmapped) << "every 128×128 lightmap is overbright";

  // Rendered: where the plugin's picture is dark to mid-grey the mended one is twice as
  // bright (the TexEnvCombine scale), nowhere is it darker, and bright pixels clamp.
  const std::vector<unsigned char> a = render(plain.get()), b = render(mended.get());
  ASSERT_EQ(a.size(), b.size());
  std::vector<double> ratios;
  int darker = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i % 4 == 3) continue;  // alpha
    if (b[i] + 3 < a[i]) ++darker;
    if (a[i] >= 16 && a[i] <= 100) ratios.push_back(static_cast<double>(b[i]) / a[i]);
  }
  ASSERT_GT(ratios.size(), a.size() / 8) << "the view sees lit walls";
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  const double median = ratios[ratios.size() / 2];
  EXPECT_GT(median, 1.8) << ratios.size() << " pixels";
  EXPECT_LT(median, 2.2);
  EXPECT_LT(darker, static_cast<int>(a.size() / 100)) << "only the re-stripped patches differ";
}
