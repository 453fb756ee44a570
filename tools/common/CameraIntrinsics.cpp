#include "common/CameraIntrinsics.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include <opencv2/core.hpp>

#include "camctl/Error.h"

namespace camctl::common {

namespace {

// The matrix of `node`, its declared size checked first: OpenCV's reader allocates rows ×
// cols (or "sizes") elements before it counts the data, so a hostile file could ask for
// gigabytes.
cv::Mat readMatrix(const cv::FileNode& node, const std::string& what) {
  const std::string wrong = what + "camera_matrix must be a 3x3 opencv-matrix";
  if (!node.isMap() || !node["sizes"].empty()) throw Error(wrong);
  const cv::FileNode rows = node["rows"], cols = node["cols"], type = node["dt"];
  if (!rows.isInt() || !cols.isInt() || int(rows) != 3 || int(cols) != 3 || !type.isString())
    throw Error(wrong);
  cv::Mat matrix;
  node >> matrix;
  if (matrix.rows != 3 || matrix.cols != 3 || matrix.channels() != 1) throw Error(wrong);
  return matrix;
}

// image_width / image_height: absent (0) or a positive integer.
int readSize(const cv::FileNode& node, const std::string& what) {
  if (node.empty()) return 0;
  if (!node.isInt() || int(node) <= 0) throw Error(what + " must be a positive integer");
  return int(node);
}

constexpr std::string_view kSpace = " \t\r\n";

// OpenCV 4.6's YAML parser loops forever (found by fuzzing) on content after a "---"
// marker on its line ("--- --0\nx\n ") and on a top level indented and later dedented
// (" t: d\n-0\n-0"); OpenCV writes the marker alone and top-level keys in column 1.
void refuseYamlThatHangs(std::string_view text, const std::string& what) {
  bool first = true;
  int number = 1;
  for (std::size_t at = 0; at < text.size(); ++number) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view line = text.substr(at, end - at);
    at = end + 1;
    const std::size_t content = line.find_first_not_of(kSpace);
    if (content == line.npos || line[content] == '#' || line[content] == '%') continue;
    const std::string where = what + "line " + std::to_string(number) + ": ";
    if (line.starts_with("---")) {
      if (line.find_first_not_of(kSpace, 3) != line.npos)
        throw Error(where + "content after the YAML '---' marker is not supported");
      continue;
    }
    if (first && content > 0)
      throw Error(where + "YAML keys of the top level must start in column 1");
    first = false;
  }
}

// Input that OpenCV 4.6's parsers crash or hang on (found by fuzz/camera_intrinsics_fuzzer):
// its XML parser dereferences null when the text ends inside a tag ("<?xml version="),
// from memory the text ends at a NUL byte, and the YAML above. A complete OpenCV
// XML file ends with its root's closing tag.
void refuseParserCrashes(std::string_view text, const std::string& what) {
  if (text.find('\0') != std::string_view::npos) throw Error(what + "not a text file (NUL byte)");
  const std::size_t first = text.find_first_not_of(kSpace);
  if (first == std::string_view::npos) return;
  if (text[first] != '<' && text[first] != '{') return refuseYamlThatHangs(text, what);
  if (text.substr(first, 5) != "<?xml") return;
  const std::string_view end = "</opencv_storage>";
  const std::string_view trimmed = text.substr(0, text.find_last_not_of(kSpace) + 1);
  if (!trimmed.ends_with(end)) throw Error(what + "truncated XML: no closing </opencv_storage>");
}

// The intrinsics of FileStorage text (YAML/XML/JSON).
CameraIntrinsics fromText(const std::string& text, const std::string& what, int width, int height) {
  cv::Mat matrix;
  int fileWidth = 0, fileHeight = 0;
  try {
    cv::FileStorage storage(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!storage.isOpened()) throw Error(what + "not an OpenCV YAML/XML/JSON file");
    for (const char* key : {"camera_matrix", "cameraMatrix", "K"}) {
      if (!storage[key].empty()) {
        matrix = readMatrix(storage[key], what);
        break;
      }
    }
    fileWidth = readSize(storage["image_width"], what + "image_width");
    fileHeight = readSize(storage["image_height"], what + "image_height");
  } catch (const cv::Exception& e) {
    throw Error(what + "cannot parse it (" + e.err + ")");
  } catch (const std::logic_error& e) {
    // OpenCV's parser also lets std::string's errors out (fuzzing: a length_error on a
    // second YAML header).
    throw Error(what + "cannot parse it (" + e.what() + ")");
  }
  if (matrix.empty()) throw Error(what + "no camera_matrix in it");
  matrix.convertTo(matrix, CV_64F);
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = matrix.at<double>(0, 0);
  k.fy = matrix.at<double>(1, 1);
  k.cx = matrix.at<double>(0, 2);
  k.cy = matrix.at<double>(1, 2);
  if (!(std::isfinite(k.fx) && std::isfinite(k.fy) && std::isfinite(k.cx) && std::isfinite(k.cy)) ||
      k.fx <= 0.0 || k.fy <= 0.0)
    throw Error(what + "camera_matrix needs positive, finite focal lengths");
  if (fileWidth > 0 && fileHeight > 0 && (fileWidth != width || fileHeight != height)) {
    // Calibrated at another resolution: scale about the pixel-centre convention.
    const double sx = double(width) / fileWidth, sy = double(height) / fileHeight;
    k.fx *= sx;
    k.fy *= sy;
    k.cx = (k.cx + 0.5) * sx - 0.5;
    k.cy = (k.cy + 0.5) * sy - 0.5;
  }
  return k;
}

}  // namespace

CameraIntrinsics CameraIntrinsics::fromVerticalFov(double degrees, int width, int height) {
  if (!(degrees > 0.0 && degrees < 180.0))
    throw Error("field of view must lie in (0, 180) degrees, not " + std::to_string(degrees));
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fy = 0.5 * height / std::tan(0.5 * degrees * std::numbers::pi / 180.0);
  k.fx = k.fy;
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

CameraIntrinsics CameraIntrinsics::readOpenCv(const std::string& path, int width, int height) {
  const std::string what = "intrinsics '" + path + "': ";
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw Error(what + "no such file");
  // Read here and parsed from memory, so a file gets the checks of parseOpenCv.
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in || in.bad()) throw Error(what + "cannot read it");
  return parseOpenCv(text.str(), path, width, height);
}

CameraIntrinsics CameraIntrinsics::parseOpenCv(const std::string& text, const std::string& name,
                                               int width, int height) {
  const std::string what = "intrinsics '" + name + "': ";
  refuseParserCrashes(text, what);
  return fromText(text, what, width, height);
}

Eigen::Matrix3d CameraIntrinsics::matrix() const {
  Eigen::Matrix3d m;
  m << fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0;
  return m;
}

double CameraIntrinsics::verticalFovDegrees() const {
  return 2.0 * std::atan(0.5 * height / fy) * 180.0 / std::numbers::pi;
}

}  // namespace camctl::common
