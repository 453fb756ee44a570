// camctl-view on a real Quake 3 level (OpenArena's oa_dm1, unpacked into a temporary cache):
// without camera options it opens where the first player starts, inside the level, with the
// level's textures and no osgDB look-up noise on stderr.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "RequiredTestData.h"
#include "TestFiles.h"
#include "ToolProcess.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

namespace {

namespace fs = std::filesystem;
using camctl_test::TempFolder;

const fs::path kOpenArena = "/usr/share/games/openarena/baseoa";
const cv::Vec3b kBackground(102, 51, 51);  // the clear color, BGR

// Share of pixels within 2 of the clear color.
double backgroundShare(const cv::Mat& image) {
  cv::Mat mask;
  cv::inRange(image, kBackground - cv::Vec3b(2, 2, 2), kBackground + cv::Vec3b(2, 2, 2), mask);
  return static_cast<double>(cv::countNonZero(mask)) / static_cast<double>(image.total());
}

TEST(CamctlViewLevel, OpensAtTheSpawnPointWithTexturesAndQuietly) {
  CAMCTL_REQUIRE_TEST_DATA(fs::is_directory(kOpenArena), "the OpenArena data folder " << kOpenArena,
                           "install openarena-data and openarena-081-maps");
  TempFolder scratch;
  const fs::path bsp =
      osgCamCtl::OpenArenaLevel(scratch.path() / "cache", kOpenArena).unpack("oa_dm1").bsp;
  const fs::path image = scratch.path() / "spawn.png";
  const camctl_test::ToolResult run =
      camctl_test::ToolProcess(
          CAMCTL_VIEW, {bsp.string(), "--size", "160x90", "--out", image.string()}, scratch.path())
          .wait();
  ASSERT_EQ(run.status, 0) << run.err;
  const cv::Mat picture = cv::imread(image.string());
  ASSERT_EQ(picture.size(), cv::Size(160, 90));
  // Inside the level: walls, floor and ceiling all around, no clear color (from outside the
  // shell, as osgviewer's home position sees it, most of the frame is background).
  EXPECT_LT(backgroundShare(picture), 0.02);
  // Textured: many colors, not the plugin's white for textures it did not find.
  cv::Scalar mean, deviation;
  cv::meanStdDev(picture, mean, deviation);
  EXPECT_GT(deviation[0] + deviation[1] + deviation[2], 30.0);
  EXPECT_LT(mean[0] + mean[1] + mean[2], 3 * 200.0);
  // The .tga look-ups of .jpg textures print nothing; the surfaces without any image are
  // one warning line.
  EXPECT_EQ(run.err.find("file not found"), std::string::npos) << run.err;
  EXPECT_LE(run.errLines().size(), 1u) << run.err;
}

}  // namespace
