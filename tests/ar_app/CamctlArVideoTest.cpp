// camctl-ar's video I/O, run as the real binary on card clips made here with Debian's ffmpeg
// CLI from exactly known card views (SyntheticCardView.h): the audio track is copied
// unchanged (codec, packets, duration) and every output frame keeps its input frame's
// timestamp, variable frame rate included; H.264 by default, MPEG-4 on request; PCM audio
// that an MP4 cannot hold is an error (or dropped with --no-audio); a destroyed frame
// mid-video is skipped and counted; an unknown codec or a file without video is one line
// naming it, exit 2, nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <osgDB/WriteFile>

#include "../ar/SyntheticCardView.h"
#include "FfmpegCli.h"
#include "FrameTimes.h"
#include "RequiredTestData.h"
#include "ToolProcess.h"
#include "common/CameraIntrinsics.h"
#include "common/MarkerCard.h"
#include "common/ToyModel.h"
#include "common/VideoFileReader.h"

namespace fs = std::filesystem;
using camctl::common::VideoFileReader;
using camctl_test::frameTimes;
using camctl_test::listing;
using camctl_test::ToolResult;

namespace {

constexpr int kWidth = 320, kHeight = 240;
constexpr double kFov = 50.0;
constexpr std::chrono::seconds kToolTimeout{240};

class CamctlArVideo : public ::testing::Test {
 protected:
  void SetUp() override {
    CAMCTL_REQUIRE_TEST_DATA(!camctl_test::findProgram("ffmpeg").empty(), "the ffmpeg CLI",
                             "Debian's ffmpeg package (scripts/install-deps.sh)");
    fs::create_directories(out());
    fs::create_directories(logs());
    ASSERT_TRUE(osgDB::writeNodeFile(*camctl::common::makeToyModel(), model().string()));
  }
  fs::path file(const std::string& name) const { return _dir.path() / name; }
  fs::path out() const { return _dir.path() / "out"; }
  fs::path logs() const { return _dir.path() / "logs"; }
  fs::path model() const { return file("toy.osgt"); }

  // `frames` card views as card_00.png, card_01.png, ...: ffmpeg's image sequence input
  // (at 30 fps), which ends after the last one.
  std::vector<std::string> cardFrames(int frames) {
    const camctl::common::MarkerCard card =
        camctl::common::MarkerCard::load(camctl_test::cardJson());
    const auto k = camctl::common::CameraIntrinsics::fromVerticalFov(kFov, kWidth, kHeight);
    for (int f = 0; f < frames; ++f) {
      const auto pose = camctl_test::viewPose(0.32 + 0.004 * f, 12.0 + f, 3.0 * f);
      char name[32];
      std::snprintf(name, sizeof name, "card_%02d.png", f);
      cv::imwrite(file(name).string(), camctl_test::renderCardView(card, k, pose));
    }
    return {"-framerate", "30", "-i", file("card_%02d.png").string()};
  }
  void ffmpeg(std::vector<std::string> input, const std::vector<std::string>& rest) {
    input.insert(input.end(), rest.begin(), rest.end());
    const ToolResult result = camctl_test::runFfmpeg(input, logs());
    ASSERT_EQ(result.status, 0) << result.err;
  }
  ToolResult run(const fs::path& video, const fs::path& output,
                 const std::vector<std::string>& more = {}) {
    std::vector<std::string> args{
        "--video", video.string(),   "--card",       camctl_test::cardJson(),
        "--model", model().string(), "--fov",        std::to_string(kFov),
        "-o",      output.string(),  "--no-progress"};
    args.insert(args.end(), more.begin(), more.end());
    return camctl_test::ToolProcess(CAMCTL_AR, args, logs()).wait(kToolTimeout);
  }
  void expectOneLineError(const ToolResult& result, const std::string& mentions) {
    EXPECT_EQ(result.status, 2) << result.err;
    const auto lines = result.errLines();
    ASSERT_EQ(lines.size(), 1u) << result.err;
    EXPECT_EQ(lines[0].rfind("camctl-ar: ", 0), 0u) << lines[0];
    EXPECT_NE(lines[0].find(mentions), std::string::npos) << lines[0];
    EXPECT_TRUE(listing(out()).empty()) << "left behind: " << listing(out()).size();
  }
  std::map<std::string, std::string> audioOf(const fs::path& video) {
    return camctl_test::ffprobe(video, "a:0", "stream=codec_name,nb_read_packets,duration", logs());
  }

  camctl_test::TempFolder _dir{"ar-video"};
};

}  // namespace

TEST_F(CamctlArVideo, KeepsTheAudioAndEveryFramesTimestamp) {
  ffmpeg(cardFrames(30),
         {"-f", "lavfi", "-i", "sine=frequency=440:sample_rate=44100", "-t", "1", "-c:v", "libx264",
          "-pix_fmt", "yuv420p", "-c:a", "aac", file("clip.mp4").string()});
  const fs::path output = out() / "ar.mp4";
  const ToolResult result = run(file("clip.mp4"), output);
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("1 audio stream copied"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("0 corrupt input frames skipped"), std::string::npos) << result.out;
  auto in = audioOf(file("clip.mp4")), copied = audioOf(output);
  EXPECT_EQ(copied["codec_name"], "aac");
  EXPECT_EQ(copied["nb_read_packets"], in["nb_read_packets"]);
  ASSERT_FALSE(copied["duration"].empty());
  EXPECT_NEAR(std::stod(copied["duration"]), std::stod(in["duration"]), 1e-3);
  // H.264 by default; output frame i at input frame i's time.
  EXPECT_EQ(VideoFileReader(output).codecName(), "h264");
  const std::vector<double> before = frameTimes(file("clip.mp4")), after = frameTimes(output);
  ASSERT_EQ(before.size(), 30u);
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t f = 0; f < before.size(); ++f) EXPECT_NEAR(after[f], before[f], 1e-3) << f;
}

TEST_F(CamctlArVideo, VariableFrameRateKeepsItsTimestamps) {
  // 8 frames 1/30 s apart, then 8 frames 1/10 s apart; no audio (fine).
  ffmpeg(cardFrames(16),
         {"-vf", "setpts='if(lt(N,8),N,8+(N-8)*3)/30/TB'", "-fps_mode", "passthrough", "-c:v",
          "libx264", "-pix_fmt", "yuv420p", file("vfr.mp4").string()});
  const fs::path output = out() / "ar.mkv";
  const ToolResult result = run(file("vfr.mp4"), output, {"--codec", "mpeg4"});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("no audio"), std::string::npos) << result.out;
  EXPECT_EQ(VideoFileReader(output).codecName(), "mpeg4");
  EXPECT_TRUE(audioOf(output).empty());
  const std::vector<double> before = frameTimes(file("vfr.mp4")), after = frameTimes(output);
  ASSERT_EQ(before.size(), 16u);
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t f = 0; f < before.size(); ++f) {
    EXPECT_NEAR(after[f], before[f], 1e-3) << f;
    EXPECT_NEAR(after[f] - after[0], (f < 8 ? f : 8 + (f - 8) * 3) / 30.0, 1e-3) << f;
  }
}

TEST_F(CamctlArVideo, PcmAudioNeedsAContainerThatHoldsIt) {
  ffmpeg(cardFrames(6),
         {"-f", "lavfi", "-i", "sine=sample_rate=48000", "-t", "0.2", "-c:v", "libx264", "-pix_fmt",
          "yuv420p", "-c:a", "pcm_s16le", file("pcm.mkv").string()});
  expectOneLineError(run(file("pcm.mkv"), out() / "ar.mp4"),
                     "cannot hold the pcm_s16le audio of '" + file("pcm.mkv").string() + "'");
  // .mkv holds it, unchanged; --no-audio drops it.
  ASSERT_EQ(run(file("pcm.mkv"), out() / "ar.mkv").status, 0);
  EXPECT_EQ(audioOf(out() / "ar.mkv")["codec_name"], "pcm_s16le");
  EXPECT_EQ(audioOf(out() / "ar.mkv")["nb_read_packets"],
            audioOf(file("pcm.mkv"))["nb_read_packets"]);
  const ToolResult dropped = run(file("pcm.mkv"), out() / "ar.mp4", {"--no-audio"});
  ASSERT_EQ(dropped.status, 0) << dropped.err;
  EXPECT_NE(dropped.out.find("audio dropped"), std::string::npos) << dropped.out;
  EXPECT_TRUE(audioOf(out() / "ar.mp4").empty());
}

TEST_F(CamctlArVideo, ACorruptFrameIsSkippedAndCounted) {
  ffmpeg(cardFrames(12), {"-c:v", "mjpeg", "-q:v", "3", file("clip.avi").string()});
  ASSERT_TRUE(camctl_test::corruptAviFrame(file("clip.avi"), file("corrupt.avi"), 6));

  const fs::path output = out() / "ar.mp4", csv = out() / "ar.csv";
  const ToolResult result = run(file("corrupt.avi"), output, {"--diagnostics", csv.string()});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("1 corrupt input frame skipped"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("(11 frames"), std::string::npos) << result.out;
  EXPECT_EQ(frameTimes(output).size(), 11u);
  std::ifstream rows(csv);
  int lines = 0;
  for (std::string line; std::getline(rows, line);) lines += !line.empty() && line[0] != '#';
  EXPECT_EQ(lines, 1 + 11);  // the header and one row per decoded frame
}

TEST_F(CamctlArVideo, UnsupportedCodecAndNoVideoAreNamed) {
  ffmpeg(cardFrames(3), {"-c:v", "mpeg4", file("mpeg4.avi").string()});
  std::string bytes = camctl_test::readText(file("mpeg4.avi"));
  for (std::size_t at; (at = bytes.find("FMP4")) != std::string::npos;)
    bytes.replace(at, 4, "QQQQ");
  std::ofstream(file("unknown.avi"), std::ios::binary) << bytes;
  expectOneLineError(run(file("unknown.avi"), out() / "ar.mp4"),
                     "video '" + file("unknown.avi").string() +
                         "': cannot decode it: its video codec (fourcc 'QQQQ') is not supported");
  ffmpeg({"-f", "lavfi", "-i", "sine", "-t", "0.3"}, {"-c:a", "aac", file("song.m4a").string()});
  expectOneLineError(run(file("song.m4a"), out() / "ar.mp4"),
                     "song.m4a': cannot decode it: it has no video stream (streams: aac audio)");
  // The encoder options are checked too.
  expectOneLineError(run(file("mpeg4.avi"), out() / "ar.mp4", {"--codec", "vp9"}), "--codec");
  expectOneLineError(run(file("mpeg4.avi"), out() / "ar.mp4", {"--crf", "52"}), "--crf");
  expectOneLineError(run(file("mpeg4.avi"), out() / "ar.mp4", {"--preset", "placebo"}), "--preset");
}
