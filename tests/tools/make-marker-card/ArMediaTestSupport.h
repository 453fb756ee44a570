#pragma once
// Shared by the AR media tests: temp dirs, running a CLI (tests/support ToolProcess), reading
// files, card.json (common/MarkerCard), and libapriltag detection on an 8-bit image.
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "TestFiles.h"
#include "ToolProcess.h"
#include "common/MarkerCard.h"

namespace ar_media_test {

namespace fs = std::filesystem;

inline fs::path sourceDir() {
  return fs::path(CAMCTL_SOURCE_DIR);
}
inline fs::path committedCardJson() {
  return sourceDir() / "media" / "marker" / "card.json";
}

inline std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

using camctl_test::TempFolder;

// Runs `program` with `args` (no shell: ToolProcess) and collects its output; the logs go
// to `dir` and are removed again.
inline camctl_test::ToolResult run(const std::string& program, const std::vector<std::string>& args,
                                   const fs::path& dir) {
  camctl_test::ToolResult result = camctl_test::runTool(program, args, dir);
  fs::remove(dir / "stdout.txt");
  fs::remove(dir / "stderr.txt");
  return result;
}

// An argument list built from shared parts, in order.
template <typename... Parts>
std::vector<std::string> arguments(const Parts&... parts) {
  std::vector<std::string> all;
  (all.insert(all.end(), parts.begin(), parts.end()), ...);
  return all;
}

inline std::size_t lineCount(const std::string& text) {
  std::size_t lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

// card.json as camctl-ar reads it (common/MarkerCard.h), with the contract's pixel mapping.
struct Card : camctl::common::MarkerCard {
  using Tag = camctl::common::MarkerTag;
  using Sample = camctl::common::CardSample;

  // Contract: card-frame metres → continuous card-image pixel coordinates (pixel i spans
  // [i, i + 1], the convention of libapriltag's corners).
  Eigen::Vector2d toPixel(const Eigen::Vector2d& m) const {
    return {(m.x() + size().x() / 2) * pixelsPerMetre(),
            (size().y() / 2 - m.y()) * pixelsPerMetre()};
  }
};

inline Card readCard(const fs::path& path) {
  return {camctl::common::MarkerCard::load(path.string())};
}

struct Detection {
  int id;
  std::array<Eigen::Vector2d, 4> corners;  // det->p[0..3], pixels
};

// tag36h11 detections in an 8-bit gray image.
inline std::vector<Detection> detectTags(const cv::Mat& gray) {
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* detector = apriltag_detector_create();
  apriltag_detector_add_family(detector, family);
  detector->quad_decimate = 1.0f;
  detector->nthreads = 1;
  cv::Mat contiguous = gray.isContinuous() ? gray : gray.clone();
  image_u8_t image{contiguous.cols, contiguous.rows, contiguous.cols, contiguous.data};
  zarray_t* found = apriltag_detector_detect(detector, &image);
  std::vector<Detection> result;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(found, i, &det);
    Detection d;
    d.id = det->id;
    for (int c = 0; c < 4; ++c) d.corners[c] = Eigen::Vector2d(det->p[c][0], det->p[c][1]);
    result.push_back(d);
  }
  apriltag_detections_destroy(found);
  apriltag_detector_destroy(detector);
  tag36h11_destroy(family);
  return result;
}

}  // namespace ar_media_test
