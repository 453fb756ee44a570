#include "SampleVideoOutput.h"

#include <system_error>

#include <opencv2/videoio.hpp>

#include "camctl/Error.h"

namespace fs = std::filesystem;

namespace camctl::samplevideo {

SampleVideoOutput::SampleVideoOutput(const std::string& videoPath, int width, int height)
    : _video(videoPath), _truthFile(videoPath + ".truth.csv") {
  if (width % 2 || height % 2) _video.fail("video needs an even width and height");
  _truth.open(_truthFile.temporary(), std::ios::binary | std::ios::trunc);
  if (!_truth) _truthFile.fail("cannot open the truth sidecar");
  try {
    _writer = std::make_unique<cv::VideoWriter>(_video.temporary().string(),
                                                cv::VideoWriter::fourcc('m', 'p', '4', 'v'), kFps,
                                                cv::Size(width, height));
  } catch (const cv::Exception& e) {
    _video.fail(std::string("OpenCV cannot create the video: ") + e.what());
  }
  if (!_writer->isOpened())
    _video.fail("OpenCV cannot encode MPEG-4 ('mp4v') video into this file");
}

SampleVideoOutput::~SampleVideoOutput() = default;

void SampleVideoOutput::writeFrame(const cv::Mat& bgr) {
  _writer->write(bgr);
}

void SampleVideoOutput::commit() {
  _writer->release();
  _truth.close();
  if (!_truth) _truthFile.fail("writing the truth sidecar failed");
  std::error_code ec;
  if (fs::file_size(_video.temporary(), ec) == 0 || ec)
    _video.fail("the video encoder wrote nothing");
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
