// camctl-ar on real footage (thesis ch. 5 §5, Fig. 28's planar surface): a hand-held phone
// clip from Debian's forensics-samples-files, VID_20191220_170832.mp4 — 1920×1080 H.264 at
// about 30 fps with an AAC track, 41 frames of a dog on a tiled floor beside a wall, the
// camera drifting in the hand. The planar target is a crop of the clip's own first frame
// (the wall, the door frame and the top of the baseboard), so its true corners in frame 0
// are the crop's rectangle; later frames have no truth, only the tracker's consistency.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <osgDB/WriteFile>

#include "FfmpegCli.h"
#include "FrameTimes.h"
#include "RequiredTestData.h"
#include "TestFiles.h"
#include "ToolProcess.h"
#include "common/ToyModel.h"

namespace fs = std::filesystem;
using camctl_test::frameTimes;
using camctl_test::ToolResult;

namespace {

const fs::path kClip = "/usr/share/forensics-samples/original-files/movie1/VID_20191220_170832.mp4";
// The crop of frame 0 that is the target: x, y, width, height in frame pixels.
constexpr int kCropX = 1300, kCropY = 350, kCropWidth = 500, kCropHeight = 600;

class CamctlArPhoneClip : public ::testing::Test {
 protected:
  void SetUp() override {
    CAMCTL_REQUIRE_TEST_DATA(fs::exists(kClip), "the phone clip " << kClip,
                             "Debian's forensics-samples-files (scripts/install-deps.sh)");
    CAMCTL_REQUIRE_TEST_DATA(!camctl_test::findProgram("ffmpeg").empty(), "the ffmpeg CLI",
                             "Debian's ffmpeg package (scripts/install-deps.sh)");
    fs::create_directories(logs());
    ASSERT_TRUE(osgDB::writeNodeFile(*camctl::common::makeToyModel(), file("toy.osgt").string()));
    // The target image: frame 0 cropped by ffmpeg (its own decoder, not ours).
    char filter[64];
    std::snprintf(filter, sizeof filter, "crop=%d:%d:%d:%d", kCropWidth, kCropHeight, kCropX,
                  kCropY);
    const ToolResult crop = camctl_test::runFfmpeg(
        {"-i", kClip.string(), "-frames:v", "1", "-vf", filter, file("wall.png").string()}, logs());
    ASSERT_EQ(crop.status, 0) << crop.err;
  }
  fs::path file(const std::string& name) const { return _dir.path() / name; }
  fs::path logs() const { return _dir.path() / "logs"; }

  camctl_test::TempFolder _dir{"ar-phone"};
};

TEST_F(CamctlArPhoneClip, TracksACropOfTheFirstFrameAndKeepsTheClipsAudioAndTimes) {
  const fs::path output = file("ar.mp4"), csv = file("ar.csv");
  const ToolResult result =
      camctl_test::ToolProcess(
          CAMCTL_AR,
          {"--video", kClip.string(), "--target", file("wall.png").string(), "--target-width",
           "0.5", "--model", file("toy.osgt").string(), "--fov", "60", "-o", output.string(),
           "--diagnostics", csv.string(), "--no-progress"},
          logs())
          .wait(std::chrono::seconds(300));
  ASSERT_EQ(result.status, 0) << result.err;

  const auto rows = camctl_test::readCsv(csv);
  ASSERT_EQ(rows.size(), 42u);  // header + 41 frames
  const std::vector<std::string>& header = rows[0];
  const auto column = [&](const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    EXPECT_NE(at, header.end()) << name;
    return static_cast<std::size_t>(at - header.begin());
  };
  // Frame 0: the crop's own corners, top-left, top-right, bottom-right, bottom-left.
  ASSERT_EQ(rows[1][column("detected")], "1");
  const double truth[4][2] = {{kCropX, kCropY},
                              {kCropX + kCropWidth, kCropY},
                              {kCropX + kCropWidth, kCropY + kCropHeight},
                              {kCropX, kCropY + kCropHeight}};
  const char* names[4][2] = {{"c0x", "c0y"}, {"c1x", "c1y"}, {"c2x", "c2y"}, {"c3x", "c3y"}};
  for (int c = 0; c < 4; ++c) {
    const double x = std::stod(rows[1][column(names[c][0])]);
    const double y = std::stod(rows[1][column(names[c][1])]);
    EXPECT_LT(std::hypot(x - truth[c][0], y - truth[c][1]), 2.0) << "corner " << c;
  }
  // The first half second (the camera drifts, the door behind its frame shows parallax
  // later): tracked in most frames, and never more than a few pixels a frame apart.
  int tracked = 0;
  double lastX = truth[0][0], lastY = truth[0][1];
  for (std::size_t f = 1; f <= 15; ++f) {
    if (rows[f][column("detected")] != "1") continue;
    ++tracked;
    const double x = std::stod(rows[f][column("c0x")]), y = std::stod(rows[f][column("c0y")]);
    EXPECT_LT(std::hypot(x - lastX, y - lastY), 15.0) << "frame " << f - 1;
    lastX = x, lastY = y;
  }
  EXPECT_GE(tracked, 12);

  // The phone's audio unchanged, every frame at its input time.
  const auto audioIn =
      camctl_test::ffprobe(kClip, "a:0", "stream=codec_name,nb_read_packets", logs());
  const auto audioOut =
      camctl_test::ffprobe(output, "a:0", "stream=codec_name,nb_read_packets", logs());
  EXPECT_EQ(audioOut.at("codec_name"), "aac");
  EXPECT_EQ(audioOut.at("nb_read_packets"), audioIn.at("nb_read_packets"));
  const std::vector<double> timesIn = frameTimes(kClip), timesOut = frameTimes(output);
  ASSERT_EQ(timesOut.size(), timesIn.size());
  for (std::size_t i = 0; i < timesIn.size(); ++i)
    EXPECT_NEAR(timesOut[i], timesIn[i], 1e-3) << "frame " << i;
}

}  // namespace
