// bench_video: the cost of the programs' video I/O (tools/common VideoFileReader and
// VideoFileWriter, FFmpeg's libraries) per frame at the sizes camctl-ar works at: the frames
// of a clip (the AR sample video) scaled to each size, encoded with each codec setting into
// a temporary MP4 (never kept), then decoded back. Wall time per frame of write() (with
// x264's own frame threads) and of read(), and the bit rate; a markdown table.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include <opencv2/imgproc.hpp>

#include "camctl/AtomicOutput.h"
#include "camctl/Error.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "common/ValueParsers.h"
#include "common/VideoFileReader.h"
#include "common/VideoFileWriter.h"
#include "common/ViewArguments.h"

namespace fs = std::filesystem;
using camctl::common::VideoCodec;
using camctl::common::VideoEncoding;

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// CPU time of all threads of the process (x264's and the decoder's threads included): the
// cost on a loaded machine, where wall time also counts waiting for a core.
double cpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

struct Row {
  double encodeMs = 0, decodeMs = 0, encodeCpuMs = 0, decodeCpuMs = 0, megabitsPerSecond = 0;
};

// Encodes `frames` scaled to `size` with `encoding`, then decodes the file.
Row measure(const std::vector<cv::Mat>& frames, cv::Size size, const VideoEncoding& encoding) {
  const fs::path path =
      fs::temp_directory_path() / ("bench_video_" + std::to_string(getpid()) + ".mp4");
  camctl::AtomicOutput output(path);  // removed at the end: never committed
  Row row;
  {
    camctl::common::VideoFileWriter writer(output, 30.0, size, encoding);
    std::vector<cv::Mat> scaled(frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i)  // not timed
      cv::resize(frames[i], scaled[i], size, 0, 0, cv::INTER_LINEAR);
    const double cpuStart = cpuMs();
    const auto start = Clock::now();
    for (const cv::Mat& frame : scaled) writer.write(frame);
    writer.finish();  // the frames x264 still holds
    row.encodeMs = msSince(start);
    row.encodeCpuMs = cpuMs() - cpuStart;
  }
  const double seconds = frames.size() / 30.0;
  row.megabitsPerSecond = 8e-6 * double(fs::file_size(output.temporary())) / seconds;
  camctl::common::VideoFileReader reader(output.temporary());
  camctl::common::VideoFrame frame;
  int decoded = 0;
  const double cpuStart = cpuMs();
  const auto start = Clock::now();
  while (reader.read(frame)) ++decoded;
  row.decodeMs = msSince(start);
  row.decodeCpuMs = cpuMs() - cpuStart;
  if (decoded != int(frames.size())) throw camctl::Error("decoded a different frame count");
  for (double* ms : {&row.encodeMs, &row.decodeMs, &row.encodeCpuMs, &row.decodeCpuMs})
    *ms /= double(frames.size());
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("bench_video", [&] {
    std::string video = std::string(CAMCTL_SOURCE_DIR) + "/media/sample_video/sample.mp4";
    int frameCount = 60;
    std::vector<camctl::view::ImageSize> sizes = {{1280, 720}, {1920, 1080}};
    std::vector<std::string> presets = {"ultrafast", "superfast", "veryfast", "fast"};
    camctl::cli::CliApp app("bench_video", "encode and decode cost per frame of the video I/O");
    app.add_option("VIDEO", video, "the clip whose frames are encoded (default: the AR sample)");
    camctl::cli::CliApp::addValue(app, "--frames",
                                  camctl::cli::CliApp::integer(frameCount, 1, 1000),
                                  "frames per measurement (default 60)")
        ->type_name("N");
    camctl::cli::CliApp::addValue(
        app, "--size",
        [&](const std::string& option, const std::string& text) {
          sizes = {camctl::cli::parseSize(option, text)};
        },
        "one size instead of 1280x720 and 1920x1080")
        ->type_name("WxH");
    app.add_option("--presets", presets, "x264 presets measured (default ultrafast ... fast)");
    if (!app.parseOrPrintHelp(argc, argv)) return 0;

    camctl::common::VideoFileReader reader(video);
    std::vector<cv::Mat> frames;
    for (camctl::common::VideoFrame frame; int(frames.size()) < frameCount && reader.read(frame);)
      frames.push_back(frame.bgr);
    if (frames.empty()) throw camctl::Error("video '" + video + "': no frame decodes");
    std::printf("%zu frames of %s (%dx%d), %u CPU cores\n\n", frames.size(), video.c_str(),
                frames[0].cols, frames[0].rows, std::thread::hardware_concurrency());
    std::printf(
        "| size | codec | encode ms/frame (CPU ms) | decode ms/frame (CPU ms) | Mbit/s at 30 "
        "fps |\n|---|---|---:|---:|---:|\n");
    for (const camctl::view::ImageSize& s : sizes) {
      const cv::Size size(s.width, s.height);
      for (const std::string& preset : presets) {
        VideoEncoding h264;
        h264.preset = preset;
        const Row row = measure(frames, size, h264);
        std::printf("| %dx%d | h264 %s crf %d | %.2f (%.2f) | %.2f (%.2f) | %.2f |\n", size.width,
                    size.height, preset.c_str(), h264.crf, row.encodeMs, row.encodeCpuMs,
                    row.decodeMs, row.decodeCpuMs, row.megabitsPerSecond);
      }
      VideoEncoding mpeg4;
      mpeg4.codec = VideoCodec::Mpeg4;
      const Row row = measure(frames, size, mpeg4);
      std::printf("| %dx%d | mpeg4 q %d | %.2f (%.2f) | %.2f (%.2f) | %.2f |\n", size.width,
                  size.height, mpeg4.mpeg4Quality, row.encodeMs, row.encodeCpuMs, row.decodeMs,
                  row.decodeCpuMs, row.megabitsPerSecond);
    }
    return 0;
  });
}
