#pragma once
// Every frame's presentation time in seconds, as camctl's own reader decodes the video: the
// camctl-ar video tests compare an output's frame times with its input's.
#include <filesystem>
#include <vector>

#include "common/VideoFileReader.h"

namespace camctl_test {

inline std::vector<double> frameTimes(const std::filesystem::path& video) {
  camctl::common::VideoFileReader reader(video);
  std::vector<double> times;
  for (camctl::common::VideoFrame frame; reader.read(frame);)
    times.push_back(reader.seconds(frame.pts));
  return times;
}

}  // namespace camctl_test
