#pragma once
// The two outputs of camctl-make-sample-video, written atomically: the video (MPEG-4
// 'mp4v' through cv::VideoWriter) and its sidecar `<video>.truth.csv`, each first under a
// hidden temporary name in the output folder (the video's keeps its extension so that
// OpenCV picks the container) and renamed only by commit(). Without commit() — an error,
// an exception — both temporaries are removed: no partial output is ever left. The
// temporaries are created by the constructor, so an unwritable output is reported before
// anything is rendered.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace cv {
class VideoWriter;
}

namespace camctl::samplevideo {

class SampleVideoOutput {
 public:
  static constexpr double kFps = 30.0;

  // Throws camctl::Error("cannot write output 'PATH': why").
  SampleVideoOutput(const std::string& videoPath, int width, int height);
  ~SampleVideoOutput();
  SampleVideoOutput(const SampleVideoOutput&) = delete;
  SampleVideoOutput& operator=(const SampleVideoOutput&) = delete;

  std::ostream& truth() { return _truth; }
  void writeFrame(const cv::Mat& bgr);
  void commit();

  const std::filesystem::path& videoPath() const { return _video; }
  const std::filesystem::path& truthPath() const { return _truthFinal; }

 private:
  [[noreturn]] void fail(const std::string& why);
  void removeTemporaries() noexcept;

  std::filesystem::path _video, _truthFinal, _videoTemp, _truthTemp;
  std::ofstream _truth;
  std::unique_ptr<cv::VideoWriter> _writer;
  bool _committed = false;
};

}  // namespace camctl::samplevideo
