#include "Correspondences.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"

namespace camctl::balance {

namespace {

constexpr int kFields = 6;
constexpr int kLevels = 16;           // quantization of --reference groups, per channel
constexpr int kMinimumGroupSize = 4;  // pixels

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

bool parseNumber(std::string_view text, double& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && !text.empty();
}

[[noreturn]] void failAt(std::string_view sourceName, int line, const std::string& why) {
  std::string message(sourceName);
  message += ':';
  message += std::to_string(line);
  message += ": ";
  message += why;
  throw camctl::Error(message);
}

Eigen::Vector3d labOf(const Eigen::Vector3d& srgb255) {
  return camctl::srgbToLab(srgb255 / 255.0);
}

}  // namespace

std::vector<camctl::ColorCorrespondence> parsePairs(std::string_view text,
                                                    std::string_view sourceName) {
  std::vector<camctl::ColorCorrespondence> pairs;
  bool firstContentLine = true;
  int lineNumber = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = trim(text.substr(start, end - start));
    start = end + 1;
    ++lineNumber;
    if (line.empty() || line.front() == '#') continue;

    std::array<std::string_view, kFields> fields;
    int count = 0;
    std::size_t fieldStart = 0;
    while (true) {
      const std::size_t comma = line.find(',', fieldStart);
      const std::string_view field =
          trim(line.substr(fieldStart, comma == std::string_view::npos ? std::string_view::npos
                                                                       : comma - fieldStart));
      if (count < kFields) fields[count] = field;
      ++count;
      if (comma == std::string_view::npos) break;
      fieldStart = comma + 1;
    }
    double first = 0.0;
    if (firstContentLine && !parseNumber(fields[0], first)) {
      firstContentLine = false;  // a header such as "sr,sg,sb,tr,tg,tb"
      continue;
    }
    firstContentLine = false;
    if (count != kFields) {
      failAt(sourceName, lineNumber,
             std::string("expected 6 comma-separated values sr,sg,sb,tr,tg,tb, found ") +
                 std::to_string(count));
    }
    std::array<double, kFields> values{};
    for (int f = 0; f < kFields; ++f) {
      if (!parseNumber(fields[f], values[f]) || !std::isfinite(values[f])) {
        std::string why("value ");
        why += std::to_string(f + 1);
        why += " '";
        why += fields[f];
        why += "' is not a finite number";
        failAt(sourceName, lineNumber, why);
      }
      if (values[f] < 0.0 || values[f] > 255.0) {
        std::string why("value ");
        why += std::to_string(f + 1);
        why += " '";
        why += fields[f];
        why += "' is outside the sRGB range 0..255";
        failAt(sourceName, lineNumber, why);
      }
    }
    pairs.push_back(
        {labOf({values[0], values[1], values[2]}), labOf({values[3], values[4], values[5]})});
  }
  if (pairs.empty()) {
    std::string message(sourceName);
    message += ": no correspondences (expected lines sr,sg,sb,tr,tg,tb)";
    throw camctl::Error(message);
  }
  return pairs;
}

std::vector<camctl::ColorCorrespondence> readPairsFile(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    std::string message("cannot read pairs file '");
    message += path.string();
    message += std::filesystem::exists(path, error) ? "': not a regular file" : "': no such file";
    throw camctl::Error(message);
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) {
    std::string message("cannot read pairs file '");
    message += path.string();
    message += '\'';
    throw camctl::Error(message);
  }
  return parsePairs(text.str(), path.string());
}

std::vector<camctl::ColorCorrespondence> sampleReference(const cv::Mat& source,
                                                         const cv::Mat& reference,
                                                         const cv::Mat& mask, int samples) {
  if (source.type() != CV_8UC3 || reference.type() != CV_8UC3 || source.size() != reference.size())
    throw camctl::Error("the reference image must be an 8-bit color image of the input's size");
  if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != source.size()))
    throw camctl::Error("the mask must be an 8-bit image of the input's size");

  struct Group {
    Eigen::Vector3d source = Eigen::Vector3d::Zero();
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    long long pixels = 0;
  };
  std::vector<Group> groups(kLevels * kLevels * kLevels);
  for (int y = 0; y < source.rows; ++y) {
    const auto* s = source.ptr<cv::Vec3b>(y);
    const auto* r = reference.ptr<cv::Vec3b>(y);
    const unsigned char* m = mask.empty() ? nullptr : mask.ptr<unsigned char>(y);
    for (int x = 0; x < source.cols; ++x) {
      if (m && m[x] == 0) continue;
      // BGR -> RGB.
      const int index = (s[x][2] * kLevels / 256) +
                        kLevels * ((s[x][1] * kLevels / 256) + kLevels * (s[x][0] * kLevels / 256));
      Group& group = groups[index];
      group.source += Eigen::Vector3d(s[x][2], s[x][1], s[x][0]);
      group.target += Eigen::Vector3d(r[x][2], r[x][1], r[x][0]);
      ++group.pixels;
    }
  }
  std::erase_if(groups, [](const Group& g) { return g.pixels < kMinimumGroupSize; });
  if (groups.empty())
    throw camctl::Error("the mask selects no usable pixels (at least 4 of one color)");
  std::stable_sort(groups.begin(), groups.end(),
                   [](const Group& a, const Group& b) { return a.pixels > b.pixels; });
  if (static_cast<int>(groups.size()) > samples) groups.resize(samples);

  std::vector<camctl::ColorCorrespondence> pairs;
  pairs.reserve(groups.size());
  for (const Group& group : groups) {
    const double n = static_cast<double>(group.pixels);
    pairs.push_back({labOf(group.source / n), labOf(group.target / n)});
  }
  return pairs;
}

}  // namespace camctl::balance
