// README.md's code: every ```cpp block of the README is the text between "README begin"
// and "README end" of one examples/readme source, in order, so the README cannot drift
// from code that compiles; and that code does what the README says, run here on the
// sample town in a headless viewer.
#include <gtest/gtest.h>

#include <osg/MatrixTransform>
#include <osg/ShapeDrawable>
#include <osgDB/ReadFile>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../core/planning/PlanningScenes.h"
#include "TestFiles.h"
#include "TriangleGeode.h"
#include "camctl/planning/TransitionPlanner.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/FollowManipulator.h"
#include "osgCamCtl/HeadlessContext.h"
#include "osgCamCtl/RoadmapNode.h"
#include "osgCamCtl/TransitionManipulator.h"

void addCamctl(osgViewer::Viewer& viewer, osg::Node* level, osg::Node* avatar);
osg::ref_ptr<osgCamCtl::FollowManipulator> followCamera(osgCamCtl::RoadmapNode& roadmap,
                                                        osg::Node* avatar);
camctl::TransitionPlan planWithoutOsg(camctl::TriangleSoup level, const Eigen::Vector3f& start,
                                      const Eigen::Vector3f& end, const Eigen::Vector3f& focus);

namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The bodies of the ```cpp fences of a markdown text.
std::vector<std::string> cppBlocks(const std::string& markdown) {
  std::vector<std::string> blocks;
  for (std::size_t at = markdown.find("```cpp\n"); at != std::string::npos;
       at = markdown.find("```cpp\n", at)) {
    const std::size_t begin = at + 7, end = markdown.find("```", begin);
    blocks.push_back(markdown.substr(begin, end - begin));
    at = end + 3;
  }
  return blocks;
}

std::string snippet(const char* file) {
  const std::string text = read(fs::path(CAMCTL_SOURCE_DIR) / "examples" / "readme" / file);
  const std::string begin = "// README begin\n", end = "// README end\n";
  const std::size_t from = text.find(begin) + begin.size();
  return text.substr(from, text.find(end) - from);
}

osg::ref_ptr<osg::MatrixTransform> avatarAt(const osg::Vec3d& at) {
  osg::ref_ptr<osg::Geode> body = new osg::Geode;
  body->addDrawable(new osg::ShapeDrawable(new osg::Sphere({}, 0.3f)));
  osg::ref_ptr<osg::MatrixTransform> avatar = new osg::MatrixTransform;
  avatar->setMatrix(osg::Matrixd::translate(at));
  avatar->addChild(body);
  return avatar;
}

}  // namespace

TEST(ReadmeSnippets, EveryCppBlockIsACompiledExampleSource) {
  const std::vector<std::string> blocks =
      cppBlocks(read(fs::path(CAMCTL_SOURCE_DIR) / "README.md"));
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0], snippet("AddCamctl.cpp"));
  EXPECT_EQ(blocks[1], snippet("PlanWithoutOsg.cpp"));
}

TEST(ReadmeSnippets, TheKitInAViewerFliesTheTransitionAndKeepsTheAvatarInView) {
  camctl_test::TempFolder folder("readme");
  const fs::path cwd = fs::current_path();
  fs::current_path(folder.path());  // the snippet saves town.camroadmap here
  osg::ref_ptr<osg::Node> level =
      osgDB::readRefNodeFile(std::string(CAMCTL_SOURCE_DIR) + "/media/scenes/town.osgt");
  ASSERT_TRUE(level);
  osg::ref_ptr<osg::MatrixTransform> avatar = avatarAt({0, 0, 1});
  osgCamCtl::HeadlessContext context(64, 48);
  addCamctl(context.viewer(), level.get(), avatar.get());
  fs::current_path(cwd);
  EXPECT_TRUE(fs::is_regular_file(folder.path() / "town.camroadmap"));
  auto* camera =
      dynamic_cast<osgCamCtl::TransitionManipulator*>(context.viewer().getCameraManipulator());
  ASSERT_NE(camera, nullptr);
  ASSERT_TRUE(camera->isMoving()) << camera->getLastError();  // not cancelled by home()
  // Planned from the home position (where setCameraManipulator put the camera) to the end.
  const camctl::TransitionPath& path = camera->getPlan()->path;
  EXPECT_LT((osg::Vec3d(osgCamCtl::toOsg(path.position(path.length()))) - osg::Vec3d(-5, -5, 2.5))
                .length(),
            0.5);
  for (double t = 0.0; camera->isMoving() && t < 60.0; t += 1.0 / 30.0) {
    context.makeCurrent();
    context.viewer().frame(t);
  }
  EXPECT_FALSE(camera->isMoving());
  EXPECT_LT((camera->getEye() - osg::Vec3d(-5, -5, 2.5)).length(), 0.5);
  EXPECT_LT((camera->getFocus() - osg::Vec3d(0, 0, 1)).length(), 1e-6);
}

TEST(ReadmeSnippets, TheFollowCameraAndThePlannerWithoutOsgWork) {
  const camctl::TransitionPlan plan =
      planWithoutOsg(camctl::test::dividedHall(), {2, 4, 2}, {22, 10, 2}, {12, 1, 1});
  EXPECT_EQ(plan.status, camctl::PlanStatus::Complete);
  EXPECT_LT((plan.path.position(plan.path.length()) - Eigen::Vector3f(22, 10, 2)).norm(), 1e-4f);

  osg::ref_ptr<osg::Geode> hall = camctl_test::geodeOf(camctl::test::dividedHall());
  osg::ref_ptr<osgCamCtl::RoadmapNode> roadmap =
      osgCamCtl::RoadmapNode::build(*hall, camctl::test::coarseSettings());
  osg::ref_ptr<osg::MatrixTransform> avatar = avatarAt({4, 3, 1});
  osg::ref_ptr<osgCamCtl::FollowManipulator> follow = followCamera(*roadmap, avatar.get());
  for (int frame = 0; frame < 60; ++frame) follow->advance(frame / 30.0);
  // Behind the avatar (pulled in front of the south wall), looking at it.
  const osg::Vec3d toAvatar = osg::Vec3d(4, 3, 1) - follow->getEye();
  EXPECT_GT(toAvatar.length(), 0.5);
  EXPECT_LE(toAvatar.length(), follow->getFollowDistance() + 1e-6);
  EXPECT_GT(follow->getLookDirection() * toAvatar / toAvatar.length(), 0.99);
}
