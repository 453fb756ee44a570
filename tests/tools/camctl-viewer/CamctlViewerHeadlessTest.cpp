// camctl-viewer --headless --events: the same viewer as in a window (scene, handlers,
// cameras), driven by scripted key and mouse events, its frames and eye read back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ViewerRun.h"
#include "osgCamCtl/levels/BspSpawnPoints.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

namespace {

using camctl_test::difference;
using camctl_test::ViewerRun;

constexpr double kSame = 1.0;  // mean difference per channel of "the same view"

TEST(CamctlViewerHeadless, LeftDragTurnsTheTrackball) {
  ViewerRun run;
  const auto result = run.headless(
      "0 key 1\n"  // the trackball
      "0.2 push left 160 120\n0.25 drag 190 120\n0.3 drag 220 125\n0.35 release left 220 125\n",
      16);
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_LT(difference(run.frame(0), run.frame(5)), kSame) << "switching to 1 moved the view";
  EXPECT_GT(difference(run.frame(5), run.frame(15)), 3.0) << "the drag did not move the camera";
}

TEST(CamctlViewerHeadless, LeftDragOrbitsTheTransitionCameraOutsideTheGeometry) {
  ViewerRun run;  // camera 5, the start camera with a roadmap
  const auto result = run.headless(
      "0.2 push left 160 120\n0.25 drag 200 120\n0.3 drag 240 110\n0.35 drag 300 100\n"
      "0.4 release left 300 100\n0.5 scroll up 160 120\n0.55 scroll up 160 120\n",
      20);
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_GT(difference(run.frame(5), run.frame(19)), 3.0) << "the drag did not move the camera";
  const std::vector<camctl_test::Eye> eyes = run.eyes();
  ASSERT_EQ(eyes.size(), 20u);
  EXPECT_GT((eyes.back().position - eyes.front().position).length(), 1.0);
  camctl_test::expectOutsideGeometry(eyes);
}

TEST(CamctlViewerHeadless, HKeyShowsTheUsage) {
  ViewerRun run;
  const auto result = run.headless("0.2 key h\n", 12);
  ASSERT_EQ(result.status, 0) << result.err;
  const cv::Rect all(0, 0, ViewerRun::kWidth, ViewerRun::kHeight);
  EXPECT_LT(difference(run.frame(2), run.frame(5)), 0.01);  // a still camera: the same picture
  // The help lines: text over the middle of the window, from frame 6 (0.2 s) on.
  EXPECT_GT(camctl_test::changedShare(run.frame(5), run.frame(11), all), 0.005);
  EXPECT_EQ(camctl_test::changedShare(run.frame(5), run.frame(11), {0, 0, 320, 8}), 0.0)
      << "the top rows hold no help text";
}

TEST(CamctlViewerHeadless, SwitchingCamerasKeepsTheView) {
  ViewerRun run;
  // The pointer in the middle: the flight camera steers toward the pointer. The drive
  // camera comes last: it puts the eye on the ground below, level (osgGA's design).
  const auto result = run.headless(
      "0 move 160 120\n0.1 key 1\n0.2 key 2\n0.3 key 1\n0.4 key 4\n0.5 key 1\n0.6 key 5\n"
      "0.7 key 6\n0.8 key 7\n0.9 key 5\n1.0 key 1\n1.1 key 3\n",
      36, ViewerRun::aboveTheSquare());
  ASSERT_EQ(result.status, 0) << result.err;
  for (int i = 1; i < 33; ++i)
    EXPECT_LT(difference(run.frame(i - 1), run.frame(i)), kSame) << "frames " << i - 1 << ", " << i;
  EXPECT_LT(difference(run.frame(0), run.frame(32)), kSame);
  const std::vector<camctl_test::Eye> eyes = run.eyes();
  ASSERT_EQ(eyes.size(), 36u);
  EXPECT_NEAR(eyes[35].position.x(), eyes[0].position.x(), 1e-6) << "drive: not below the eye";
  EXPECT_NEAR(eyes[35].position.y(), eyes[0].position.y(), 1e-6);
}

TEST(CamctlViewerHeadless, EveryBindingInEveryCameraRunsCleanly) {
  ViewerRun run;
  // Per camera, in one frame: every key of the handlers, cameras and toggles, a Shift-drag,
  // a scroll and a Ctrl-right-click; then frames to draw what they turned on.
  std::string script;
  const std::string keys = "Tab n Space s s s s s f h c w l b t z z m * / F2 F3 F4 Up Down Left";
  for (int camera = 1; camera <= 7; ++camera) {
    const std::string t = std::to_string(camera * 0.1) + " ";
    script += t + "key " + std::to_string(camera) + "\n";
    for (std::size_t from = 0, to; from < keys.size(); from = to + 1) {
      to = std::min(keys.find(' ', from), keys.size());
      script += t + "key " + keys.substr(from, to - from) + "\n";
    }
    script += t + "push left 100 100 shift\n" + t + "drag 150 120\n" + t + "release left 150 120\n";
    script += t + "scroll up 100 100\n" + t + "click right 10 10 ctrl\n";
  }
  std::ofstream(run.path("all.txt")) << script;
  const auto result = camctl_test::runTool(
      CAMCTL_VIEWER,
      ViewerRun::town({"--headless", "--frames", "30", "--events", run.path("all.txt").string(),
                       "--camera-path", run.path("camera.path").string()}),
      run.logs(), {}, run.path(""));  // screenshots ('c') land in the run's folder
  EXPECT_EQ(result.status, 0);
  // Nothing but the transition camera's answer to a Shift + click on the sky.
  std::istringstream lines(result.err);
  for (std::string line; std::getline(lines, line);)
    EXPECT_EQ(line, "TransitionManipulator: the click hit nothing to look at");
  EXPECT_EQ(run.eyes().size(), 30u);
}

TEST(CamctlViewerHeadless, EscapeEndsTheRunWithStatusZero) {
  ViewerRun run;
  const auto result = run.headless("0.1 key Escape\n", 100000);
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_LE(run.eyes().size(), 5u) << "frames after Escape";
  EXPECT_FALSE(run.frame(3).empty()) << "the frames before Escape are written";
}

TEST(CamctlViewerHeadless, ShiftClickOnTheWellFliesATransitionToIt) {
  ViewerRun run;
  // The transition camera (5) from above the square; the well is in the middle.
  const auto result =
      run.headless("0.2 click left 160 120 shift\n", 240, ViewerRun::aboveTheSquare());
  ASSERT_EQ(result.status, 0) << result.err;
  const std::vector<camctl_test::Eye> eyes = run.eyes();
  ASSERT_EQ(eyes.size(), 240u);
  ASSERT_GT((eyes.back().position - eyes.front().position).length(), 1.0) << "no flight";
  camctl_test::expectOutsideGeometry(eyes);
  EXPECT_TRUE(camctl_test::sees(eyes.back(), camctl_test::wellTop()));
  EXPECT_LT((eyes.back().position - camctl_test::wellTop()).length(), 30.0);
}

}  // namespace

TEST(CamctlViewerHeadless, AQuake3LevelOpensAtItsFirstSpawnPoint) {
  const std::filesystem::path data = "/usr/share/games/openarena/baseoa";
  ASSERT_TRUE(std::filesystem::is_directory(data)) << "openarena-data (install-deps.sh)";
  camctl_test::TempFolder cache("viewer-oa");
  const auto level = osgCamCtl::OpenArenaLevel(cache.path(), data).unpack("oa_dm1");
  ViewerRun run;
  const auto result =
      camctl_test::runTool(CAMCTL_VIEWER,
                           {level.bsp.string(), "--headless", "--frames", "2", "--dx", "1.5",
                            "--window", "0", "0", "160", "120", "--out", run.path("f.png").string(),
                            "--camera-path", run.path("camera.path").string()},
                           run.logs());
  ASSERT_EQ(result.status, 0) << result.err;
  const std::vector<camctl_test::Eye> eyes = run.eyes();
  ASSERT_EQ(eyes.size(), 2u);
  const osgCamCtl::BspSpawnPoint spawn = osgCamCtl::BspSpawnPoints::read(level.bsp).front();
  EXPECT_LT((eyes.front().position - spawn.eye()).length(), 1e-3);
}
