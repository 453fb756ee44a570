// common/VideoFileReader on clips made here with Debian's ffmpeg CLI: a variable frame rate
// clip keeps its timestamps, audio packets are kept for copying (as many as ffprobe counts),
// a destroyed frame mid-video is skipped and counted, rotation metadata is read, and every
// bad file (missing, not a video, audio only, an unknown codec) is a camctl::Error naming it.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "FfmpegCli.h"
#include "RequiredTestData.h"
#include "TestFiles.h"
#include "camctl/Error.h"
#include "common/VideoFileReader.h"

namespace fs = std::filesystem;
using camctl::common::VideoFileReader;
using camctl::common::VideoFrame;

namespace {

class VideoFileReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    CAMCTL_REQUIRE_TEST_DATA(!camctl_test::findProgram("ffmpeg").empty(), "the ffmpeg CLI",
                             "Debian's ffmpeg package (scripts/install-deps.sh)");
    fs::create_directories(logs());
  }
  fs::path file(const std::string& name) const { return _dir.path() / name; }
  fs::path logs() const { return _dir.path() / "logs"; }
  void ffmpeg(const std::vector<std::string>& args) {
    const camctl_test::ToolResult result = camctl_test::runFfmpeg(args, logs());
    ASSERT_EQ(result.status, 0) << result.err;
  }
  // ffmpeg's test pattern, 320x240 at 30 fps, as the first input, `more` inputs, and
  // `frames` frames of the pattern.
  std::vector<std::string> testPattern(int frames, std::vector<std::string> more = {}) const {
    std::vector<std::string> args{"-f", "lavfi", "-i", "testsrc=size=320x240:rate=30"};
    args.insert(args.end(), more.begin(), more.end());
    args.insert(args.end(), {"-frames:v", std::to_string(frames)});
    return args;
  }
  std::string errorOf(const fs::path& video) {
    try {
      VideoFileReader reader(video);
      VideoFrame frame;
      while (reader.read(frame)) {
      }
    } catch (const camctl::Error& e) {
      return e.what();
    }
    return "no error";
  }

  camctl_test::TempFolder _dir{"video-reader"};
};

std::vector<double> timesOf(VideoFileReader& reader) {
  std::vector<double> times;
  for (VideoFrame frame; reader.read(frame);) {
    EXPECT_EQ(frame.bgr.type(), CV_8UC3);
    EXPECT_EQ(frame.bgr.size(), reader.size());
    times.push_back(reader.seconds(frame.pts));
  }
  return times;
}

}  // namespace

TEST_F(VideoFileReaderTest, VariableFrameRateKeepsItsTimestamps) {
  // 10 frames 1/30 s apart, then 10 frames 1/10 s apart.
  std::vector<std::string> args = testPattern(20);
  args.insert(args.end(), {"-vf", "setpts='if(lt(N,10),N,10+(N-10)*3)/30/TB'", "-fps_mode",
                           "passthrough", "-c:v", "libx264", file("vfr.mp4").string()});
  ffmpeg(args);
  VideoFileReader reader(file("vfr.mp4"));
  EXPECT_EQ(reader.codecName(), "h264");
  EXPECT_EQ(reader.size(), cv::Size(320, 240));
  const std::vector<double> times = timesOf(reader);
  ASSERT_EQ(times.size(), 20u);
  for (int f = 0; f < 20; ++f)
    EXPECT_NEAR(times[f] - times[0], (f < 10 ? f : 10 + (f - 10) * 3) / 30.0, 1e-3) << f;
  EXPECT_EQ(reader.skippedFrames(), 0);
}

TEST_F(VideoFileReaderTest, KeepsTheAudioPacketsForCopying) {
  // 1.5 s of both (a frame count would end the file before the audio is written).
  ffmpeg({"-f", "lavfi", "-i", "testsrc=size=320x240:rate=30", "-f", "lavfi", "-i",
          "sine=frequency=440:sample_rate=44100", "-t", "1.5", "-c:v", "libx264", "-c:a", "aac",
          file("audio.mp4").string()});
  VideoFileReader reader(file("audio.mp4"));
  ASSERT_EQ(reader.copiedStreams().size(), 1u);
  std::size_t packets = 0;
  int frames = 0;
  for (VideoFrame frame; reader.read(frame); ++frames) packets += reader.takeCopiedPackets().size();
  packets += reader.takeCopiedPackets().size();
  EXPECT_EQ(frames, 45);
  const auto audio =
      camctl_test::ffprobe(file("audio.mp4"), "a:0", "stream=nb_read_packets", logs());
  ASSERT_TRUE(audio.count("nb_read_packets"));
  EXPECT_EQ(packets, std::stoul(audio.at("nb_read_packets")));
  EXPECT_GT(packets, 50u);  // 1.5 s of AAC: 1024 samples per packet at 44.1 kHz
}

TEST_F(VideoFileReaderTest, ACorruptFrameIsSkippedAndCounted) {
  std::vector<std::string> args = testPattern(12);
  args.insert(args.end(), {"-c:v", "mjpeg", "-q:v", "3", file("clip.avi").string()});
  ffmpeg(args);
  ASSERT_TRUE(camctl_test::corruptAviFrame(file("clip.avi"), file("corrupt.avi"), 6));

  VideoFileReader reader(file("corrupt.avi"));
  const std::vector<double> times = timesOf(reader);
  EXPECT_EQ(reader.skippedFrames(), 1);
  ASSERT_EQ(times.size(), 11u);
  // The frames after the hole keep their time: frame 7 is still at 7/30 s.
  EXPECT_NEAR(times[5], 5 / 30.0, 1e-3);
  EXPECT_NEAR(times[6], 7 / 30.0, 1e-3);
}

TEST_F(VideoFileReaderTest, ReadsTheRotationMetadata) {
  std::vector<std::string> args = testPattern(3);
  args.insert(args.end(), {"-c:v", "libx264", file("plain.mp4").string()});
  ffmpeg(args);
  ffmpeg({"-i", file("plain.mp4").string(), "-c", "copy", "-metadata:s:v:0", "rotate=90",
          file("turned.mp4").string()});
  EXPECT_EQ(VideoFileReader(file("plain.mp4")).rotation(), 0);
  // FFmpeg 5.1's "rotate=90" tag is a display matrix turning 90° counterclockwise
  // (ffprobe: rotation=90; ffmpeg's autorotate applies transpose=cclock): 270° clockwise.
  EXPECT_EQ(VideoFileReader(file("turned.mp4")).rotation(), 270);
}

TEST_F(VideoFileReaderTest, BadFilesNameTheFileAndTheCodec) {
  const auto expectError = [&](const fs::path& video, const std::string& mentions) {
    const std::string message = errorOf(video);
    EXPECT_NE(message.find("video '" + video.string() + "'"), std::string::npos) << message;
    EXPECT_NE(message.find(mentions), std::string::npos) << message;
  };
  expectError(file("none.mp4"), "no such file");
  std::ofstream(file("text.mp4")) << "this is not a video\n";
  expectError(file("text.mp4"), "cannot decode it (not a video");
  std::ofstream(file("empty.mp4")).flush();
  expectError(file("empty.mp4"), "cannot decode it");
  // Audio only: no video stream, and what it has instead.
  ffmpeg({"-f", "lavfi", "-i", "sine=frequency=440", "-t", "0.5", "-c:a", "aac",
          file("song.m4a").string()});
  expectError(file("song.m4a"), "no video stream (streams: aac audio)");
  // A codec FFmpeg does not know: an MPEG-4 AVI whose fourcc is renamed.
  std::vector<std::string> args = testPattern(3);
  args.insert(args.end(), {"-c:v", "mpeg4", file("mpeg4.avi").string()});
  ffmpeg(args);
  std::string bytes = camctl_test::readText(file("mpeg4.avi"));
  for (std::size_t at; (at = bytes.find("FMP4")) != std::string::npos;)
    bytes.replace(at, 4, "QQQQ");
  std::ofstream(file("unknown.avi"), std::ios::binary) << bytes;
  expectError(file("unknown.avi"), "video codec (fourcc 'QQQQ') is not supported");
}
