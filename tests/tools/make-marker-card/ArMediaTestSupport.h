#pragma once
// Shared by the AR media tests: temp dirs, running a CLI (tests/support ToolProcess), reading
// files, card.json (common/MarkerCard), and tag detection on an 8-bit image.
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

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "TestFiles.h"
#include "ToolProcess.h"
#include "camctl/ar/MarkerDetector.h"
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

// tag36h11 detections in an 8-bit gray image by camctl-ar's detector (itself checked
// against real photos with ground-truth corners), at full resolution and without the
// region-of-interest search; corners in OpenCV's convention (pixel i centred on i).
inline std::vector<camctl::ar::TagDetection> detectTags(const Card& card, const cv::Mat& gray) {
  camctl::ar::MarkerDetector detector(card,
                                      {.decimate = 1.0f, .threads = 1, .regionOfInterest = false});
  return detector.detect(gray);
}

}  // namespace ar_media_test
