// The committed scenes in media/scenes: camctl-make-scenes reproduces them byte for byte
// (on every run), a bad OUTDIR is one clear error line and exit status 2, and every
// file loads as small, plain, lit triangle geometry with plausible bounds in metres.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <osg/Geometry>
#include <osg/MatrixTransform>
#include <osg/NodeVisitor>
#include <osg/PrimitiveSet>

#include "RequiredTestData.h"
#include "SceneTestSupport.h"
#include "TestFiles.h"
#include "ToolProcess.h"
#include "common/SceneLayout.h"

namespace fs = std::filesystem;
using scene_test::kSceneNames;

namespace {

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// 1-based line of the first difference, 0 when equal.
std::size_t firstDifferentLine(const std::string& a, const std::string& b) {
  if (a == b) return 0;
  std::size_t line = 1;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()) && a[i] == b[i]; ++i)
    line += a[i] == '\n';
  return line;
}

using camctl_test::TempFolder;

#ifdef CAMCTL_MAKE_SCENES
// camctl-make-scenes with `args`, its output in LOGS/stdout.txt and LOGS/stderr.txt.
camctl_test::ToolResult makeScenes(const std::vector<std::string>& args, const fs::path& logs) {
  return camctl_test::runTool(CAMCTL_MAKE_SCENES, args, logs);
}
#endif

}  // namespace

TEST(SceneFiles, ToolReproducesCommittedScenesOnEveryRun) {
#ifndef CAMCTL_MAKE_SCENES
  CAMCTL_REQUIRE_TEST_DATA(false, "the tool camctl-make-scenes",
                           "configure with -DCAMCTL_BUILD_TOOLS=ON");
#else
  TempFolder first("scenes-first"), second("scenes-second");
  for (const TempFolder* dir : {&first, &second}) {
    const fs::path out = dir->path() / "scenes";
    const camctl_test::ToolResult made = makeScenes({out.string()}, dir->path());
    ASSERT_EQ(made.status, 0) << made.err;
  }
  for (const char* name : kSceneNames) {
    const std::string file = std::string(name) + ".osgt";
    const std::string made = readFile(first.path() / "scenes" / file);
    const std::string committed = readFile(scene_test::committedScene(name));
    ASSERT_FALSE(made.empty()) << file;
    EXPECT_EQ(firstDifferentLine(made, committed), 0u)
        << file << " differs from media/scenes/" << file
        << " (regenerate with camctl-make-scenes media/scenes)";
    EXPECT_EQ(firstDifferentLine(made, readFile(second.path() / "scenes" / file)), 0u)
        << file << " differs between two runs";
  }
  // Nothing but the five scenes is left behind (no temporary files).
  EXPECT_EQ(
      std::distance(fs::directory_iterator(first.path() / "scenes"), fs::directory_iterator()), 5);
#endif
}

TEST(SceneFiles, UnwritableOutDirIsOneLineAndExitStatus2) {
#ifndef CAMCTL_MAKE_SCENES
  CAMCTL_REQUIRE_TEST_DATA(false, "the tool camctl-make-scenes",
                           "configure with -DCAMCTL_BUILD_TOOLS=ON");
#else
  TempFolder dir("scenes-bad");
  // A directory below a regular file cannot be created, whoever runs the test (even root).
  const fs::path blocker = dir.path() / "a-file";
  std::ofstream(blocker) << "not a directory\n";
  const fs::path outDir = blocker / "scenes";
  const camctl_test::ToolResult blocked = makeScenes({outDir.string()}, dir.path());
  EXPECT_EQ(blocked.status, 2);
  const std::string& error = blocked.err;
  EXPECT_EQ(std::count(error.begin(), error.end(), '\n'), 1) << error;
  EXPECT_NE(error.find("camctl-make-scenes:"), std::string::npos) << error;
  EXPECT_NE(error.find(outDir.string()), std::string::npos) << error;
  EXPECT_TRUE(blocked.out.empty());

  const camctl_test::ToolResult usage = makeScenes({}, dir.path());  // no OUTDIR
  EXPECT_EQ(usage.status, 2);
  EXPECT_NE(usage.err.find("usage"), std::string::npos) << usage.err;
#endif
}

TEST(SceneFiles, CommittedScenesAreSmall) {
  std::uintmax_t total = 0;
  for (const char* name : kSceneNames) {
    const fs::path path = scene_test::committedScene(name);
    ASSERT_TRUE(fs::exists(path)) << path;
    EXPECT_LT(fs::file_size(path), 1000u * 1000u) << path;
    total += fs::file_size(path);
  }
  EXPECT_LT(total, 3u * 1000u * 1000u);
}

namespace {

// Collects what the scene tests require of every drawable: plain osg::Geometry drawn as
// indexed or array triangles, with per-vertex normals and a colour array.
class GeometryCheck : public osg::NodeVisitor {
 public:
  GeometryCheck() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
  void apply(osg::Drawable& drawable) override {
    ++drawables;
    const osg::Geometry* g = drawable.asGeometry();
    if (!g) {
      problems << drawable.className() << " is not an osg::Geometry; ";
      return;
    }
    const std::string name = g->getName();
    const auto* vertices = g->getVertexArray();
    const auto* normals = g->getNormalArray();
    if (!vertices || vertices->getNumElements() == 0) problems << name << ": no vertices; ";
    if (!normals || normals->getBinding() != osg::Array::BIND_PER_VERTEX ||
        (vertices && normals->getNumElements() != vertices->getNumElements()))
      problems << name << ": no per-vertex normals; ";
    if (!g->getColorArray()) problems << name << ": no colours; ";
    for (unsigned i = 0; i < g->getNumPrimitiveSets(); ++i)
      if (g->getPrimitiveSet(i)->getMode() != GL_TRIANGLES)
        problems << name << ": primitive set " << i << " is not GL_TRIANGLES; ";
  }
  int drawables = 0;
  std::ostringstream problems;
};

struct ExpectedBounds {
  const char* name;
  float halfX, halfY;  // the ground spans ±half in x and y
  float minZ, maxZLow, maxZHigh;
};

}  // namespace

TEST(SceneFiles, ScenesLoadAsPlainLitTrianglesInMetres) {
  const ExpectedBounds expected[] = {
      {"town", 56.0f, 56.0f, -0.5f, 20.0f, 33.0f},
      {"arena", 30.0f, 30.0f, -0.5f, 6.0f, 8.0f},
      {"house", 20.0f, 20.0f, -0.3f, 5.0f, 6.0f},
      {"woodland", 40.0f, 40.0f, -0.5f, 6.0f, 12.0f},
      {"valley", 96.0f, 96.0f, -6.0f, 30.0f, 100.0f},
  };
  for (const ExpectedBounds& e : expected) {
    SCOPED_TRACE(e.name);
    const osg::ref_ptr<osg::Node> node = scene_test::loadScene(e.name);
    ASSERT_TRUE(node) << scene_test::committedScene(e.name);
    EXPECT_EQ(node->getName(), e.name);
    GeometryCheck check;
    node->accept(check);
    EXPECT_GT(check.drawables, 0);
    EXPECT_EQ(check.problems.str(), "");

    const camctl::TriangleSoup soup = osgCamCtl::SceneCollision::triangles(*node);
    EXPECT_GT(soup.triangleCount(), 0u);
    const camctl::Aabb& b = soup.bounds();
    EXPECT_NEAR(b.min.x(), -e.halfX, 0.01f);
    EXPECT_NEAR(b.max.x(), e.halfX, 0.01f);
    EXPECT_NEAR(b.min.y(), -e.halfY, 0.01f);
    EXPECT_NEAR(b.max.y(), e.halfY, 0.01f);
    EXPECT_NEAR(b.min.z(), e.minZ, 0.01f);
    EXPECT_GT(b.max.z(), e.maxZLow);
    EXPECT_LT(b.max.z(), e.maxZHigh);
  }
}

TEST(SceneFiles, WoodlandInstancesSharedTreeModels) {
  const osg::ref_ptr<osg::Node> node = scene_test::loadScene("woodland");
  ASSERT_TRUE(node);
  const osg::Group* root = node->asGroup();
  ASSERT_TRUE(root);
  int trees = 0;
  std::set<const osg::Node*> models;
  for (unsigned i = 0; i < root->getNumChildren(); ++i)
    if (const auto* tree = dynamic_cast<const osg::MatrixTransform*>(root->getChild(i))) {
      ++trees;
      ASSERT_EQ(tree->getNumChildren(), 1u);
      models.insert(tree->getChild(0));
    }
  EXPECT_EQ(trees, camctl::scenes::kTreeCount);
  EXPECT_EQ(models.size(), 4u);  // four tree models, each stored once in the file
}
