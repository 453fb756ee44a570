#pragma once
// The two outputs of camctl-make-sample-video, written atomically (camctl/AtomicOutput.h):
// the video (H.264, common/VideoFileWriter: checked writes) and its sidecar
// `<video>.truth.csv`, each first under a hidden temporary name in the output folder and renamed
// only by commit(). Without commit() — an error, an exception — both temporaries are removed: no
// partial output is ever left. The temporaries are created by the constructor, so an
// unwritable output is reported before anything is rendered.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "camctl/AtomicOutput.h"
#include "common/VideoFileWriter.h"

namespace camctl::samplevideo {

class SampleVideoOutput {
 public:
  static constexpr double kFps = 30.0;
  static constexpr int kCrf = 8;

  // Throws camctl::Error("cannot write output 'PATH': why").
  SampleVideoOutput(const std::string& videoPath, int width, int height);
  ~SampleVideoOutput();
  SampleVideoOutput(const SampleVideoOutput&) = delete;
  SampleVideoOutput& operator=(const SampleVideoOutput&) = delete;

  std::ostream& truth() { return _truth; }
  void writeFrame(const cv::Mat& bgr);
  void commit();

  const std::filesystem::path& videoPath() const { return _video.final(); }
  const std::filesystem::path& truthPath() const { return _truthFile.final(); }

 private:
  // Declared before the streams writing into them, so that those close first.
  camctl::AtomicOutput _video, _truthFile;
  std::ofstream _truth;
  std::unique_ptr<common::VideoFileWriter> _writer;
};

}  // namespace camctl::samplevideo
