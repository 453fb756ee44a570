#include "SampleVideoOutput.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>

#include <opencv2/videoio.hpp>

#include "camctl/Error.h"

namespace fs = std::filesystem;

namespace camctl::samplevideo {

namespace {

// A fresh hidden file next to `final` (O_EXCL), keeping its extension; empty on failure.
fs::path createTemporary(const fs::path& final, std::string* why) {
  static std::mt19937 random{std::random_device{}()};
  static constexpr char kLetters[] =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  const fs::path folder = final.parent_path().empty() ? fs::path(".") : final.parent_path();
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string tag;
    for (int i = 0; i < 6; ++i) tag += kLetters[random() % (sizeof kLetters - 1)];
    const fs::path temporary = folder / std::string(".")
                                            .append(final.stem().string())
                                            .append(".tmp-")
                                            .append(tag)
                                            .append(final.extension().string());
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return temporary;
    }
    if (errno != EEXIST) {
      *why = std::strerror(errno);
      return {};
    }
  }
  *why = "cannot create a temporary file next to it";
  return {};
}

}  // namespace

SampleVideoOutput::SampleVideoOutput(const std::string& videoPath, int width, int height)
    : _video(videoPath), _truthFinal(videoPath + ".truth.csv") {
  std::error_code ec;
  if (videoPath.empty()) fail("no file name");
  if (fs::is_directory(_video, ec)) fail("is a directory");
  const fs::path folder = _video.parent_path().empty() ? fs::path(".") : _video.parent_path();
  if (!fs::is_directory(folder, ec))
    fail(std::string("folder '").append(folder.string()).append("' does not exist"));
  if (width % 2 || height % 2) fail("video needs an even width and height");
  std::string why;
  _videoTemp = createTemporary(_video, &why);
  if (_videoTemp.empty()) fail(why);
  _truthTemp = createTemporary(_truthFinal, &why);
  if (_truthTemp.empty()) fail(why);
  _truth.open(_truthTemp, std::ios::binary | std::ios::trunc);
  if (!_truth) fail("cannot open the truth sidecar");
  try {
    _writer = std::make_unique<cv::VideoWriter>(_videoTemp.string(),
                                                cv::VideoWriter::fourcc('m', 'p', '4', 'v'), kFps,
                                                cv::Size(width, height));
  } catch (const cv::Exception& e) {
    fail(std::string("OpenCV cannot create the video: ") + e.what());
  }
  if (!_writer->isOpened()) fail("OpenCV cannot encode MPEG-4 ('mp4v') video into this file");
}

SampleVideoOutput::~SampleVideoOutput() {
  if (!_committed) removeTemporaries();
}

void SampleVideoOutput::fail(const std::string& why) {
  removeTemporaries();  // the destructor does not run for a throwing constructor
  throw Error(
      std::string("cannot write output '").append(_video.string()).append("': ").append(why));
}

void SampleVideoOutput::removeTemporaries() noexcept {
  if (_writer) _writer->release();
  _writer.reset();
  if (_truth.is_open()) _truth.close();
  std::error_code ignored;
  if (!_videoTemp.empty()) fs::remove(_videoTemp, ignored);
  if (!_truthTemp.empty()) fs::remove(_truthTemp, ignored);
}

void SampleVideoOutput::writeFrame(const cv::Mat& bgr) {
  _writer->write(bgr);
}

void SampleVideoOutput::commit() {
  _writer->release();
  _truth.close();
  std::error_code ec;
  if (!_truth) fail("writing the truth sidecar failed");
  if (fs::file_size(_videoTemp, ec) == 0 || ec) fail("the video encoder wrote nothing");
  fs::rename(_truthTemp, _truthFinal, ec);
  if (ec) fail(std::string("cannot rename the truth sidecar: ").append(ec.message()));
  fs::rename(_videoTemp, _video, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(_truthFinal, ignored);
    fail(std::string("cannot rename the video: ").append(ec.message()));
  }
  _committed = true;
}

}  // namespace camctl::samplevideo
