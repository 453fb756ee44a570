#include "SampleVideoOutput.h"

#include <system_error>

#include "camctl/Error.h"

namespace fs = std::filesystem;

namespace camctl::samplevideo {

SampleVideoOutput::SampleVideoOutput(const std::string& videoPath, int width, int height)
    : _video(videoPath), _truthFile(videoPath + ".truth.csv") {
  _truth.open(_truthFile.temporary(), std::ios::binary | std::ios::trunc);
  if (!_truth) _truthFile.fail("cannot open the truth sidecar");
  // Test data: H.264 near-lossless, so that what the truth describes survives the coding as
  // it did with OpenCV's mp4v (a hand in one 7x7 sample window at 320x180 is lost at crf 12).
  common::VideoEncoding encoding;
  encoding.crf = kCrf;
  _writer =
      std::make_unique<common::VideoFileWriter>(_video, kFps, cv::Size(width, height), encoding);
}

SampleVideoOutput::~SampleVideoOutput() = default;

void SampleVideoOutput::writeFrame(const cv::Mat& bgr) {
  _writer->write(bgr);
}

void SampleVideoOutput::commit() {
  _writer->finish();
  _truth.close();
  if (!_truth) _truthFile.fail("writing the truth sidecar failed (disk full?)");
  _truthFile.commit();
  try {
    _video.commit();
  } catch (const Error&) {
    std::error_code ignored;  // both or neither
    fs::remove(_truthFile.final(), ignored);
    throw;
  }
}

}  // namespace camctl::samplevideo
