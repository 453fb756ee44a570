#pragma once
// A video (.mp4/.avi, MPEG-4 'mp4v') written through cv::VideoWriter into the temporary of
// an AtomicOutput, and checked before that output is committed.
//
// OpenCV's VideoWriter reports no write errors: on a full disk (or past RLIMIT_FSIZE) it
// goes on and leaves a file without its index (no 'moov' atom) that no player opens.
// finish() therefore reopens the file and checks that it holds every frame written and
// that the last one decodes; a broken video is an error, and the AtomicOutput then removes
// it. The one video writer of the programs (camctl-view, camctl-ar,
// camctl-make-sample-video).
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "camctl/AtomicOutput.h"

namespace cv {
class VideoWriter;
}

namespace camctl::common {

class VideoFileWriter {
 public:
  // Opens output.temporary(); throws camctl::Error (output.fail) for odd sides (the
  // encoder works on 2x2 chroma blocks) or a container OpenCV cannot encode 'mp4v' into.
  VideoFileWriter(const AtomicOutput& output, double fps, cv::Size size);
  ~VideoFileWriter();
  VideoFileWriter(const VideoFileWriter&) = delete;
  VideoFileWriter& operator=(const VideoFileWriter&) = delete;

  // `bgr` is 8-bit, 3 channels, of the constructor's size.
  void write(const cv::Mat& bgr);
  // Closes the file (writing the container's index) and verifies it; throws camctl::Error
  // (output.fail: "the video is incomplete (disk full?) ...") when it is not whole.
  void finish();
  // Closes the file without checking (before the temporary is removed after an error).
  void close() noexcept;

  long frames() const { return _frames; }

 private:
  const AtomicOutput& _output;
  std::unique_ptr<cv::VideoWriter> _writer;
  long _frames = 0;
};

}  // namespace camctl::common
