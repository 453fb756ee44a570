#include "common/VideoFileWriter.h"

#include <opencv2/videoio.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <system_error>

#include "camctl/Error.h"

namespace camctl::common {

namespace {

// An MP4's top-level boxes must tile the file exactly, one of them the index ('moov', which
// FFmpeg writes last): checked here first, so that a truncated file is named without
// FFmpeg's own "moov atom not found" on stderr. Empty when whole, or for other containers.
std::string mp4Incompleteness(const std::filesystem::path& path) {
  if (path.extension() != ".mp4" && path.extension() != ".MP4") return {};
  std::ifstream in(path, std::ios::binary);
  const auto size = static_cast<std::uint64_t>(std::filesystem::file_size(path));
  bool index = false;
  for (std::uint64_t at = 0; at < size;) {
    unsigned char header[16];
    if (size - at < 8 ||
        !in.seekg(static_cast<std::streamoff>(at)).read(reinterpret_cast<char*>(header), 8))
      return "it ends inside a box header";
    auto bigEndian = [&](int from, int count) {
      std::uint64_t value = 0;
      for (int i = from; i < from + count; ++i) value = value << 8 | header[i];
      return value;
    };
    std::uint64_t box = bigEndian(0, 4);
    if (box == 1) {  // a 64-bit size follows the type
      if (!in.read(reinterpret_cast<char*>(header + 8), 8)) return "it ends inside a box header";
      box = bigEndian(8, 8);
    } else if (box == 0) {
      box = size - at;  // the last box runs to the end of the file
    }
    if (box < 8 || box > size - at) return "it ends inside a box (no index written)";
    index = index || std::memcmp(header + 4, "moov", 4) == 0;
    at += box;
  }
  return index ? std::string() : "it has no index (no 'moov' box written)";
}

// Why the file at `path`, which should hold `expected` frames, is not a whole video (empty
// when it is): it opens, its index counts every frame, and the last one decodes.
std::string incompleteness(const std::string& path, long expected) {
  std::error_code error;
  if (std::filesystem::file_size(path, error) == 0 || error) return "the encoder wrote nothing";
  if (std::string why = mp4Incompleteness(path); !why.empty()) return why;
  cv::VideoCapture capture;
  try {
    if (!capture.open(path, cv::CAP_FFMPEG)) return "it does not open (no index written)";
    const auto counted = static_cast<long>(capture.get(cv::CAP_PROP_FRAME_COUNT));
    if (counted != expected)
      return "it holds " + std::to_string(counted) + " of the " + std::to_string(expected) +
             " frames written";
    cv::Mat last;
    if (expected > 0 && !(capture.set(cv::CAP_PROP_POS_FRAMES, double(expected - 1)) &&
                          capture.read(last) && !last.empty()))
      return "its last frame does not decode";
  } catch (const cv::Exception& e) {
    return std::string("it does not decode: ") + e.what();
  }
  return {};
}

}  // namespace

VideoFileWriter::VideoFileWriter(const AtomicOutput& output, double fps, cv::Size size)
    : _output(output) {
  if (size.width % 2 || size.height % 2)
    output.fail("video needs an even width and height, not " + std::to_string(size.width) + "x" +
                std::to_string(size.height));
  // mp4v (MPEG-4 part 2) is in every FFmpeg build and plays everywhere.
  try {
    _writer =
        std::make_unique<cv::VideoWriter>(output.temporary().string(), cv::CAP_FFMPEG,
                                          cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, size);
  } catch (const cv::Exception& e) {
    output.fail(std::string("OpenCV cannot create the video: ") + e.err);
  }
  if (!_writer->isOpened())
    output.fail("OpenCV cannot encode MPEG-4 ('mp4v') video into '" +
                output.final().extension().string() + "' files");
}

VideoFileWriter::~VideoFileWriter() {
  close();
}

void VideoFileWriter::write(const cv::Mat& bgr) {
  _writer->write(bgr);
  ++_frames;
}

void VideoFileWriter::close() noexcept {
  try {
    if (_writer) _writer->release();
  } catch (...) {
  }
}

void VideoFileWriter::finish() {
  _writer->release();  // writes the container's index: the file is complete only now
  const std::string why = incompleteness(_output.temporary().string(), _frames);
  if (!why.empty()) _output.fail("the video is incomplete (disk full?): " + why);
}

}  // namespace camctl::common
