#include "common/CorrespondenceFiles.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <system_error>

#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"

namespace camctl::common {

namespace {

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
  message.append(":").append(std::to_string(line)).append(": ").append(why);
  throw camctl::Error(message);
}

// The content lines of a CSV text: fields (trimmed) with their line numbers; the header,
// if any, separately.
struct CsvText {
  std::vector<std::string_view> header;
  int headerLine = 0;
  struct Row {
    std::vector<std::string_view> fields;
    int line = 0;
  };
  std::vector<Row> rows;
};

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

CsvText splitCsv(std::string_view text) {
  CsvText csv;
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
    std::vector<std::string_view> fields = splitFields(line);
    double first = 0.0;
    if (firstContentLine && !parseNumber(fields[0], first)) {
      csv.header = std::move(fields);
      csv.headerLine = lineNumber;
    } else {
      csv.rows.push_back({std::move(fields), lineNumber});
    }
    firstContentLine = false;
  }
  return csv;
}

// The numbers of one row: exactly `count` finite values.
template <std::size_t count>
std::array<double, count> rowNumbers(const CsvText::Row& row, std::string_view sourceName,
                                     std::string_view layout) {
  if (row.fields.size() != count) {
    std::string why("expected ");
    why.append(std::to_string(count)).append(" comma-separated values ").append(layout);
    why.append(", found ").append(std::to_string(row.fields.size()));
    failAt(sourceName, row.line, why);
  }
  std::array<double, count> values{};
  for (std::size_t f = 0; f < count; ++f) {
    if (!parseNumber(row.fields[f], values[f]) || !std::isfinite(values[f])) {
      std::string why("value ");
      why.append(std::to_string(f + 1)).append(" '").append(row.fields[f]);
      why.append("' is not a finite number");
      failAt(sourceName, row.line, why);
    }
  }
  return values;
}

// Duplicate and conflict detection on the raw numbers of the source and target halves.
template <typename Key>
class RepeatCheck {
 public:
  RepeatCheck(std::string_view sourceName, std::string_view what)
      : _sourceName(sourceName), _what(what) {}
  void add(const Key& source, const Key& target, int line) {
    const auto [it, inserted] = _seen.try_emplace(source, Seen{target, line});
    if (inserted) return;
    if (it->second.target == target) {
      failAt(_sourceName, line,
             std::string("duplicates line ").append(std::to_string(it->second.line)));
    }
    std::string why("conflicts with line ");
    why.append(std::to_string(it->second.line)).append(": the same source ").append(_what);
    why.append(" with a different target");
    failAt(_sourceName, line, why);
  }

 private:
  struct Seen {
    Key target;
    int line;
  };
  std::string_view _sourceName, _what;
  std::map<Key, Seen> _seen;
};

std::string readWholeFile(const std::filesystem::path& path, std::string_view what) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    std::string message("cannot read ");
    message.append(what).append(" '").append(path.string());
    message += std::filesystem::exists(path, error) ? "': not a regular file" : "': no such file";
    throw camctl::Error(message);
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) {
    std::string message("cannot read ");
    message.append(what).append(" '").append(path.string()).append("'");
    throw camctl::Error(message);
  }
  return text.str();
}

std::string lowercase(std::string_view text) {
  std::string result(text);
  std::transform(result.begin(), result.end(), result.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return result;
}

std::string joined(const std::vector<std::string_view>& fields) {
  std::string text;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) text += ',';
    text += fields[i];
  }
  return text;
}

}  // namespace

std::vector<camctl::ColorCorrespondence> parseColors(std::string_view text,
                                                     std::string_view sourceName) {
  const CsvText csv = splitCsv(text);
  bool lab = false;
  if (!csv.header.empty()) {
    const std::string header = lowercase(joined(csv.header));
    if (header == "sl,sa,sb,tl,ta,tb") {
      lab = true;
    } else if (header != "sr,sg,sb,tr,tg,tb") {
      std::string why("unknown header '");
      why.append(joined(csv.header));
      why.append("' (expected sr,sg,sb,tr,tg,tb for sRGB 0-255 or sL,sa,sb,tL,ta,tb for Lab)");
      failAt(sourceName, csv.headerLine, why);
    }
  }
  const std::string_view layout = lab ? "sL,sa,sb,tL,ta,tb" : "sr,sg,sb,tr,tg,tb";
  std::vector<camctl::ColorCorrespondence> pairs;
  RepeatCheck<std::array<double, 3>> repeats(sourceName, "color");
  for (const CsvText::Row& row : csv.rows) {
    const std::array<double, 6> v = rowNumbers<6>(row, sourceName, layout);
    for (int f = 0; f < 6; ++f) {
      const int channel = f % 3;
      const double lo = lab ? (channel == 0 ? 0.0 : -128.0) : 0.0;
      const double hi = lab ? (channel == 0 ? 100.0 : 128.0) : 255.0;
      if (v[f] < lo || v[f] > hi) {
        std::string why("value ");
        why.append(std::to_string(f + 1))
            .append(" '")
            .append(row.fields[f])
            .append("' is outside ");
        why.append(
            lab ? (channel == 0 ? "the Lab lightness range 0..100" : "the Lab a/b range -128..128")
                : "the sRGB range 0..255");
        failAt(sourceName, row.line, why);
      }
    }
    repeats.add({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, row.line);
    const Eigen::Vector3d source(v[0], v[1], v[2]), target(v[3], v[4], v[5]);
    if (lab) {
      pairs.push_back({source, target});
    } else {
      pairs.push_back({camctl::srgbToLab(source / 255.0), camctl::srgbToLab(target / 255.0)});
    }
  }
  if (pairs.empty()) {
    std::string message(sourceName);
    message.append(
        ": no correspondences (expected lines sr,sg,sb,tr,tg,tb or, after the "
        "header sL,sa,sb,tL,ta,tb, Lab values)");
    throw camctl::Error(message);
  }
  return pairs;
}

std::vector<camctl::ColorCorrespondence> readColorsFile(const std::filesystem::path& path) {
  return parseColors(readWholeFile(path, "colors file"), path.string());
}

std::vector<PixelPair> parsePixelPairs(std::string_view text, std::string_view sourceName) {
  const CsvText csv = splitCsv(text);
  std::vector<PixelPair> pairs;
  RepeatCheck<std::array<int, 2>> repeats(sourceName, "position");
  for (const CsvText::Row& row : csv.rows) {
    const std::array<double, 4> v = rowNumbers<4>(row, sourceName, "sx,sy,tx,ty");
    std::array<int, 4> p{};
    for (int f = 0; f < 4; ++f) {
      if (v[f] < 0.0 || v[f] > 1e9 || v[f] != std::floor(v[f])) {
        std::string why("value ");
        why.append(std::to_string(f + 1)).append(" '").append(row.fields[f]);
        why.append("' is not a pixel position (a whole number >= 0)");
        failAt(sourceName, row.line, why);
      }
      p[f] = static_cast<int>(v[f]);
    }
    repeats.add({p[0], p[1]}, {p[2], p[3]}, row.line);
    pairs.push_back({p[0], p[1], p[2], p[3], row.line});
  }
  if (pairs.empty()) {
    std::string message(sourceName);
    message.append(": no pixel pairs (expected lines sx,sy,tx,ty)");
    throw camctl::Error(message);
  }
  return pairs;
}

std::vector<PixelPair> readPixelPairsFile(const std::filesystem::path& path) {
  return parsePixelPairs(readWholeFile(path, "pairs file"), path.string());
}

std::vector<camctl::ColorCorrespondence> samplePixelPairs(const cv::Mat& source,
                                                          const cv::Mat& target,
                                                          const std::vector<PixelPair>& pairs,
                                                          int window, std::string_view pairsName) {
  if (window < 1 || window % 2 == 0)
    throw camctl::Error("the sampling window must be an odd number of pixels >= 1, got " +
                        std::to_string(window));
  if (source.type() != CV_8UC3 || target.type() != CV_8UC3)
    throw camctl::Error("pixel pairs need 8-bit color source and target images");
  // The mean encoded sRGB (0..1) of the clipped window around (x, y).
  const auto mean = [&](const cv::Mat& image, int x, int y, int line, std::string_view which) {
    if (x >= image.cols || y >= image.rows) {
      std::string why(which);
      why.append(" position (").append(std::to_string(x)).append(", ").append(std::to_string(y));
      why.append(") lies outside the ").append(which).append(" image (");
      why.append(std::to_string(image.cols)).append("x").append(std::to_string(image.rows));
      why.append(", positions 0..").append(std::to_string(image.cols - 1)).append(", 0..");
      why.append(std::to_string(image.rows - 1)).append(")");
      failAt(pairsName, line, why);
    }
    const int half = window / 2;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (int v = std::max(0, y - half); v <= std::min(image.rows - 1, y + half); ++v) {
      const auto* row = image.ptr<cv::Vec3b>(v);
      for (int u = std::max(0, x - half); u <= std::min(image.cols - 1, x + half); ++u) {
        sum += Eigen::Vector3d(row[u][2], row[u][1], row[u][0]);  // BGR -> RGB
        ++count;
      }
    }
    return Eigen::Vector3d(sum / (255.0 * count));
  };
  std::vector<camctl::ColorCorrespondence> correspondences;
  correspondences.reserve(pairs.size());
  for (const PixelPair& pair : pairs) {
    const Eigen::Vector3d s = mean(source, pair.sourceX, pair.sourceY, pair.line, "source");
    const Eigen::Vector3d t = mean(target, pair.targetX, pair.targetY, pair.line, "target");
    correspondences.push_back({camctl::srgbToLab(s), camctl::srgbToLab(t)});
  }
  return correspondences;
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
    pairs.push_back({camctl::srgbToLab(group.source / (255.0 * n)),
                     camctl::srgbToLab(group.target / (255.0 * n))});
  }
  return pairs;
}

}  // namespace camctl::common
