// common/VideoFileWriter through its AtomicOutput, read back with VideoFileReader and probed
// with Debian's ffprobe: H.264 by default and MPEG-4 on request in .mp4, .mkv and .avi, the
// frames close to what was written, the caller's timestamps kept (a constant rate in AVI), a
// reader's audio copied packet for packet, and the containers and sizes it cannot write named.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "FfmpegCli.h"
#include "RequiredTestData.h"
#include "TestFiles.h"
#include "camctl/AtomicOutput.h"
#include "camctl/Error.h"
#include "common/VideoFileReader.h"
#include "common/VideoFileWriter.h"

namespace fs = std::filesystem;
using camctl::common::VideoCodec;
using camctl::common::VideoFileReader;
using camctl::common::VideoFileWriter;
using camctl::common::VideoFrame;
using camctl::common::VideoWriterSettings;

namespace {

const cv::Size kSize(320, 240);

// A smooth moving pattern (what an encoder keeps well).
cv::Mat pattern(int frame) {
  cv::Mat bgr(kSize, CV_8UC3);
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x)
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>((x + 4 * frame) % 256),
                                          static_cast<uchar>(y), static_cast<uchar>(128));
  cv::circle(bgr, {60 + 8 * frame, 120}, 30, cv::Scalar(20, 200, 240), cv::FILLED);
  return bgr;
}

class VideoFileWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    CAMCTL_REQUIRE_TEST_DATA(!camctl_test::findProgram("ffmpeg").empty(), "the ffmpeg CLI",
                             "Debian's ffmpeg package (scripts/install-deps.sh)");
    fs::create_directories(logs());
  }
  fs::path file(const std::string& name) const { return _dir.path() / name; }
  fs::path logs() const { return _dir.path() / "logs"; }
  std::string codecOf(const fs::path& video) {
    return camctl_test::ffprobe(video, "v:0", "stream=codec_name", logs())["codec_name"];
  }

  camctl_test::TempFolder _dir{"video-writer"};
};

}  // namespace

TEST_F(VideoFileWriterTest, H264ByDefaultMpeg4OnRequestInEveryContainer) {
  for (const char* name : {"clip.mp4", "clip.mkv", "clip.avi"}) {
    for (const VideoCodec codec : {VideoCodec::H264, VideoCodec::Mpeg4}) {
      const std::string codecName = camctl::common::videoCodecName(codec);
      SCOPED_TRACE(std::string(name) + " " + codecName);
      const fs::path path = file(codecName + "-" + name);
      {
        camctl::AtomicOutput output(path);
        camctl::common::VideoEncoding encoding;
        if (codec == VideoCodec::Mpeg4) encoding.codec = codec;
        VideoFileWriter writer(output, 30.0, kSize, encoding);
        for (int f = 0; f < 15; ++f) writer.write(pattern(f));
        writer.finish();
        EXPECT_EQ(writer.frames(), 15);
        output.commit();
      }
      EXPECT_EQ(codecOf(path), codecName);
      VideoFileReader reader(path);
      EXPECT_EQ(reader.codecName(), codecName);
      EXPECT_NEAR(reader.fps(), 30.0, 1e-3);
      int frames = 0;
      for (VideoFrame frame; reader.read(frame); ++frames) {
        ASSERT_EQ(frame.bgr.size(), kSize);
        EXPECT_NEAR(reader.seconds(frame.pts), frames / 30.0, 1e-3);
        // Close to what was written (lossy, 4:2:0).
        EXPECT_LT(cv::norm(frame.bgr, pattern(frames), cv::NORM_L1) / (3.0 * kSize.area()), 4.0)
            << frames;
      }
      EXPECT_EQ(frames, 15);
    }
  }
}

TEST_F(VideoFileWriterTest, WritesTheGivenTimestamps) {
  const std::vector<std::int64_t> pts = {0, 40, 70, 150, 160, 400, 433, 466, 1000, 1010};
  for (const char* name : {"vfr.mp4", "vfr.mkv"}) {
    SCOPED_TRACE(name);
    camctl::AtomicOutput output(file(name));
    VideoWriterSettings settings;
    settings.timeBaseNum = 1;
    settings.timeBaseDen = 1000;
    VideoFileWriter writer(output, kSize, settings);
    for (std::size_t f = 0; f < pts.size(); ++f) writer.write(pattern(int(f)), pts[f]);
    writer.finish();
    output.commit();
    VideoFileReader reader(file(name));
    std::vector<double> times;
    for (VideoFrame frame; reader.read(frame);) times.push_back(reader.seconds(frame.pts));
    ASSERT_EQ(times.size(), pts.size());
    for (std::size_t f = 0; f < pts.size(); ++f)
      EXPECT_NEAR(times[f] - times[0], pts[f] / 1000.0, 1e-3) << f;
  }
  // AVI stores a frame rate only (a gap would be written as empty frames): the timestamps
  // give way to the constant rate there.
  camctl::AtomicOutput output(file("vfr.avi"));
  VideoWriterSettings settings;
  settings.timeBaseNum = 1;
  settings.timeBaseDen = 1000;
  VideoFileWriter writer(output, kSize, settings);
  for (std::size_t f = 0; f < pts.size(); ++f) writer.write(pattern(int(f)), pts[f]);
  writer.finish();
  output.commit();
  VideoFileReader reader(file("vfr.avi"));
  EXPECT_NEAR(reader.fps(), 30.0, 1e-3);
  EXPECT_EQ(reader.frameCount(), long(pts.size()));
  int frames = 0;
  for (VideoFrame frame; reader.read(frame); ++frames)
    EXPECT_NEAR(reader.seconds(frame.pts), frames / 30.0, 1e-3);
  EXPECT_EQ(frames, int(pts.size()));
}

TEST_F(VideoFileWriterTest, CopiesTheAudioOfAReaderPacketForPacket) {
  ASSERT_EQ(
      camctl_test::runFfmpeg({"-f", "lavfi", "-i", "testsrc=size=320x240:rate=30", "-f", "lavfi",
                              "-i", "sine=frequency=440:sample_rate=48000", "-t", "1.2", "-c:v",
                              "libx264", "-c:a", "aac", file("in.mp4").string()},
                             logs())
          .status,
      0);
  for (const char* name : {"out.mp4", "out.mkv"}) {
    SCOPED_TRACE(name);
    VideoFileReader reader(file("in.mp4"));
    camctl::AtomicOutput output(file(name));
    VideoWriterSettings settings;
    settings.timeBaseNum = reader.timeBaseNum();
    settings.timeBaseDen = reader.timeBaseDen();
    settings.copyFrom = &reader;
    VideoFileWriter writer(output, reader.size(), settings);
    for (VideoFrame frame; reader.read(frame);) {
      writer.copy(reader.takeCopiedPackets());
      writer.write(frame.bgr, frame.pts);
    }
    writer.copy(reader.takeCopiedPackets());
    writer.finish();
    output.commit();
    const std::string entries = "stream=codec_name,sample_rate,nb_read_packets,duration";
    auto in = camctl_test::ffprobe(file("in.mp4"), "a:0", entries, logs());
    auto out = camctl_test::ffprobe(file(name), "a:0", entries, logs());
    EXPECT_EQ(out["codec_name"], "aac");
    EXPECT_EQ(out["sample_rate"], "48000");
    EXPECT_EQ(out["nb_read_packets"], in["nb_read_packets"]);
    EXPECT_EQ(writer.copiedPackets(), std::stol(in["nb_read_packets"]));
  }
}

TEST_F(VideoFileWriterTest, WhatItCannotWriteIsNamed) {
  const auto errorOf = [&](const fs::path& path, cv::Size size,
                           const VideoWriterSettings& settings) -> std::string {
    try {
      camctl::AtomicOutput output(path);
      VideoFileWriter writer(output, size, settings);
    } catch (const camctl::Error& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(errorOf(file("odd.mp4"), {63, 48}, {}).find("even width and height"),
            std::string::npos);
  EXPECT_NE(errorOf(file("clip.xyz"), kSize, {}).find("cannot write '.xyz' files"),
            std::string::npos);
  // PCM audio cannot go into an MP4 unchanged (FFmpeg 5.1): named, and .mkv takes it.
  ASSERT_EQ(camctl_test::runFfmpeg(
                {"-f", "lavfi", "-i", "testsrc=size=320x240:rate=30", "-f", "lavfi", "-i", "sine",
                 "-t", "0.5", "-c:v", "libx264", "-c:a", "pcm_s16le", file("pcm.mkv").string()},
                logs())
                .status,
            0);
  VideoFileReader reader(file("pcm.mkv"));
  VideoWriterSettings settings;
  settings.copyFrom = &reader;
  const std::string message = errorOf(file("pcm.mp4"), kSize, settings);
  EXPECT_NE(message.find("cannot write output '" + file("pcm.mp4").string() + "'"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("cannot hold the pcm_s16le audio of '" + file("pcm.mkv").string()),
            std::string::npos)
      << message;
  EXPECT_EQ(errorOf(file("pcm-copy.mkv"), kSize, settings), "no error");
  // Nothing is left but the inputs and the logs.
  EXPECT_EQ(camctl_test::listing(_dir.path()), (std::vector<std::string>{"logs", "pcm.mkv"}));
}
