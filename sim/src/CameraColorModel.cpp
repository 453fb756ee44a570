#include "camctl/sim/CameraColorModel.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/sim/JpegQuantizer.h"

namespace camctl {

namespace {

// Linear value of the chart's dark surround (a near-black card, L* ≈ 10).
constexpr double kSurroundLinear = 0.012;
// Rec. 709 / sRGB luminance weights (the Y row of linearRgbToXyzMatrix()).
const Eigen::Vector3d kLuminance(0.2126, 0.7152, 0.0722);

}  // namespace

void CameraSettings::validate() const {
  auto bad = [&](const char* what) {
    std::string message = "camera settings: ";
    message += what;
    message += " in ";
    message += describe();
    throw Error(message);
  };
  if (!std::isfinite(exposureStops) || std::abs(exposureStops) > 20.0) {
    bad("exposure must be finite (|stops| ≤ 20)");
  }
  if (!std::isfinite(gainDb) || std::abs(gainDb) > 60.0) bad("gain must be finite (|dB| ≤ 60)");
  if (!whiteBalance.allFinite() || !(whiteBalance.minCoeff() > 0.0)) {
    bad("white-balance multipliers must be positive");
  }
  if (!std::isfinite(saturation) || saturation < 0.0) bad("saturation must be ≥ 0");
  if (!std::isfinite(brightness) || std::abs(brightness) > 1.0)
    bad("brightness must be in [-1, 1]");
  if (!std::isfinite(shotNoise) || shotNoise < 0.0) bad("shot noise must be ≥ 0");
  if (!std::isfinite(readNoise) || readNoise < 0.0) bad("read noise must be ≥ 0");
  if (jpegQuality < 0 || jpegQuality > 100) bad("JPEG quality must be 0 (off) or 1 … 100");
  toneCurve.validate();
}

std::string CameraSettings::describe() const {
  std::ostringstream out;
  out << "{exposure " << exposureStops << " EV, gain " << gainDb << " dB, white balance ("
      << whiteBalance.x() << ", " << whiteBalance.y() << ", " << whiteBalance.z()
      << "), saturation " << saturation << ", tone " << toneCurve.describe() << ", brightness "
      << brightness << ", shot noise " << shotNoise << ", read noise " << readNoise << ", JPEG "
      << jpegQuality << "}";
  return out.str();
}

const std::vector<std::string>& CameraSettings::csvColumns() {
  static const std::vector<std::string> columns = {
      "exposure",   "gain_db",    "wb_r",          "wb_g",       "wb_b",
      "saturation", "tone_curve", "tone_shoulder", "tone_gamma", "tone_contrast",
      "tone_pivot", "brightness", "shot_noise",    "read_noise", "jpeg_quality"};
  return columns;
}

namespace {

// Shortest text that parses back to exactly `value`.
std::string exactNumber(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

}  // namespace

std::vector<std::string> CameraSettings::csvFields() const {
  std::string tone = "shoulder " + exactNumber(toneCurve.shoulder) + " gamma " +
                     (toneCurve.gamma == 0.0 ? std::string("sRGB") : exactNumber(toneCurve.gamma)) +
                     " contrast " + exactNumber(toneCurve.contrast) + " pivot " +
                     exactNumber(toneCurve.pivot);
  return {exactNumber(exposureStops),
          exactNumber(gainDb),
          exactNumber(whiteBalance.x()),
          exactNumber(whiteBalance.y()),
          exactNumber(whiteBalance.z()),
          exactNumber(saturation),
          tone,
          exactNumber(toneCurve.shoulder),
          exactNumber(toneCurve.gamma),
          exactNumber(toneCurve.contrast),
          exactNumber(toneCurve.pivot),
          exactNumber(brightness),
          exactNumber(shotNoise),
          exactNumber(readNoise),
          std::to_string(jpegQuality)};
}

CameraSettings CameraSettings::fromCsv(std::span<const std::string> header,
                                       std::span<const std::string> row,
                                       const std::string& source) {
  if (row.size() != header.size()) {
    throw Error(source + ": the row has " + std::to_string(row.size()) + " fields, the header " +
                std::to_string(header.size()));
  }
  auto number = [&](const char* column) {
    const auto at = std::find(header.begin(), header.end(), column);
    if (at == header.end()) throw Error(source + ": no column '" + column + "'");
    const std::string& text = row[static_cast<std::size_t>(at - header.begin())];
    double value = 0.0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size() ||
        !std::isfinite(value)) {
      throw Error(source + ": column '" + column + "': not a number: '" + text + "'");
    }
    return value;
  };
  CameraSettings s;
  s.exposureStops = number("exposure");
  s.gainDb = number("gain_db");
  s.whiteBalance = Eigen::Vector3d(number("wb_r"), number("wb_g"), number("wb_b"));
  s.saturation = number("saturation");
  s.toneCurve.shoulder = number("tone_shoulder");
  s.toneCurve.gamma = number("tone_gamma");
  s.toneCurve.contrast = number("tone_contrast");
  s.toneCurve.pivot = number("tone_pivot");
  s.brightness = number("brightness");
  s.shotNoise = number("shot_noise");
  s.readNoise = number("read_noise");
  const double quality = number("jpeg_quality");
  if (quality != std::floor(quality)) {
    throw Error(source + ": column 'jpeg_quality': not an integer");
  }
  s.jpegQuality = static_cast<int>(std::clamp(quality, -1.0, 101.0));
  try {
    s.validate();
  } catch (const Error& error) {
    throw Error(source + ": " + error.what());
  }
  return s;
}

CameraColorModel::CameraColorModel(ChartLayout layout) : _layout(layout) {
  if (_layout.columns < 0 || _layout.patchSize < 1 || _layout.gap < 0 || _layout.sampleSize < 1 ||
      _layout.sampleSize > _layout.patchSize) {
    std::ostringstream message;
    message << "camera model: bad chart layout (columns " << _layout.columns << ", patch "
            << _layout.patchSize << " px, gap " << _layout.gap << " px, sample "
            << _layout.sampleSize << " px)";
    throw Error(message.str());
  }
}

double CameraColorModel::addSensorNoise(double signal, const CameraSettings& settings,
                                        DeterministicRandom& random) {
  const double variance =
      settings.shotNoise * std::max(signal, 0.0) + settings.readNoise * settings.readNoise;
  if (variance <= 0.0) return signal;
  return signal + std::sqrt(variance) * random.normal();
}

Eigen::Vector3d CameraColorModel::processPixel(const Eigen::Vector3d& sceneLinear,
                                               const CameraSettings& settings,
                                               DeterministicRandom* random) const {
  const double exposure = std::exp2(settings.exposureStops);
  const double gain = std::pow(10.0, settings.gainDb / 20.0);
  Eigen::Vector3d c;
  for (int k = 0; k < 3; ++k) {
    double s = exposure * sceneLinear[k];
    if (random != nullptr) s = addSensorNoise(s, settings, *random);
    s = std::clamp(s * gain, 0.0, 1.0);
    c[k] = std::clamp(s * settings.whiteBalance[k], 0.0, 1.0);
  }
  if (settings.saturation != 1.0) {
    const double y = kLuminance.dot(c);
    c = (Eigen::Vector3d::Constant(y) + settings.saturation * (c - Eigen::Vector3d::Constant(y)))
            .cwiseMax(0.0)
            .cwiseMin(1.0);
  }
  for (int k = 0; k < 3; ++k) {
    c[k] = std::clamp(settings.toneCurve.apply(c[k]) + settings.brightness, 0.0, 1.0);
  }
  return c;
}

Eigen::Vector3d CameraColorModel::transfer(const Eigen::Vector3d& labD65,
                                           const CameraSettings& settings) const {
  return processPixel(labToLinearRgb(labD65), settings, nullptr);
}

Eigen::Vector3d CameraColorModel::transferSrgb(const Eigen::Vector3d& srgb,
                                               const CameraSettings& settings,
                                               double illumination) const {
  return processPixel(illumination * srgbToLinear(srgb), settings, nullptr);
}

CameraColorModel::Image CameraColorModel::renderImage(std::span<const float> sceneLinearRgb,
                                                      int width, int height,
                                                      const CameraSettings& settings,
                                                      std::uint32_t seed) const {
  settings.validate();
  if (width < 1 || height < 1 ||
      sceneLinearRgb.size() != static_cast<std::size_t>(width) * height * 3) {
    std::ostringstream message;
    message << "camera model: a " << width << "x" << height << " image needs "
            << static_cast<long long>(width) * height * 3 << " linear values, got "
            << sceneLinearRgb.size();
    throw Error(message.str());
  }
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.resize(sceneLinearRgb.size());
  const bool noisy = settings.shotNoise > 0.0 || settings.readNoise > 0.0;
  DeterministicRandom random(seed);
  for (std::size_t p = 0; p < sceneLinearRgb.size(); p += 3) {
    const Eigen::Vector3d scene(sceneLinearRgb[p], sceneLinearRgb[p + 1], sceneLinearRgb[p + 2]);
    const Eigen::Vector3d value = processPixel(scene, settings, noisy ? &random : nullptr);
    for (int k = 0; k < 3; ++k) {
      image.rgb[p + k] = static_cast<std::uint8_t>(std::lround(255.0 * value[k]));
    }
  }
  if (settings.jpegQuality > 0) JpegQuantizer(settings.jpegQuality).apply(image.rgb, width, height);
  return image;
}

int CameraColorModel::columnsFor(std::size_t patchCount) const {
  if (_layout.columns > 0) return _layout.columns;
  return std::max(1, static_cast<int>(std::ceil(std::sqrt(1.5 * static_cast<double>(patchCount)))));
}

CameraColorModel::Image CameraColorModel::renderChartImage(
    std::span<const Eigen::Vector3d> patchLabD65, const CameraSettings& settings,
    std::uint32_t seed) const {
  settings.validate();
  if (patchLabD65.empty()) throw Error("camera model: no patches to render");
  const int columns = columnsFor(patchLabD65.size());
  const int rows = static_cast<int>((patchLabD65.size() + columns - 1) / columns);
  const int pitch = _layout.patchSize + _layout.gap;
  Image image;
  image.width = columns * pitch + _layout.gap;
  image.height = rows * pitch + _layout.gap;
  image.rgb.assign(static_cast<std::size_t>(image.width) * image.height * 3, 0);

  std::vector<Eigen::Vector3d> linear;
  linear.reserve(patchLabD65.size());
  for (const Eigen::Vector3d& lab : patchLabD65) {
    if (!lab.allFinite()) throw Error("camera model: a patch color is not finite");
    linear.push_back(labToLinearRgb(lab));
  }
  const Eigen::Vector3d surround = Eigen::Vector3d::Constant(kSurroundLinear);
  const bool noisy = settings.shotNoise > 0.0 || settings.readNoise > 0.0;
  DeterministicRandom random(seed);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Eigen::Vector3d* scene = &surround;
      const int cx = (x - _layout.gap) / pitch, ox = (x - _layout.gap) % pitch;
      const int cy = (y - _layout.gap) / pitch, oy = (y - _layout.gap) % pitch;
      if (x >= _layout.gap && y >= _layout.gap && ox < _layout.patchSize &&
          oy < _layout.patchSize) {
        const std::size_t index = static_cast<std::size_t>(cy) * columns + cx;
        if (index < linear.size()) scene = &linear[index];
      }
      const Eigen::Vector3d value = processPixel(*scene, settings, noisy ? &random : nullptr);
      const std::size_t p = (static_cast<std::size_t>(y) * image.width + x) * 3;
      for (int k = 0; k < 3; ++k) {
        image.rgb[p + k] = static_cast<std::uint8_t>(std::lround(255.0 * value[k]));
      }
    }
  }
  if (settings.jpegQuality > 0) {
    JpegQuantizer(settings.jpegQuality).apply(image.rgb, image.width, image.height);
  }
  return image;
}

std::vector<Eigen::Vector3d> CameraColorModel::samplePatches(const Image& image,
                                                             std::size_t patchCount) const {
  const int columns = columnsFor(patchCount);
  const int pitch = _layout.patchSize + _layout.gap;
  const int inset = (_layout.patchSize - _layout.sampleSize) / 2;
  std::vector<Eigen::Vector3d> colors;
  colors.reserve(patchCount);
  for (std::size_t i = 0; i < patchCount; ++i) {
    const int x0 = _layout.gap + static_cast<int>(i % columns) * pitch + inset;
    const int y0 = _layout.gap + static_cast<int>(i / columns) * pitch + inset;
    if (x0 + _layout.sampleSize > image.width || y0 + _layout.sampleSize > image.height) {
      throw Error("camera model: the image is too small for the chart layout");
    }
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int y = y0; y < y0 + _layout.sampleSize; ++y) {
      for (int x = x0; x < x0 + _layout.sampleSize; ++x) {
        const std::size_t p = (static_cast<std::size_t>(y) * image.width + x) * 3;
        for (int k = 0; k < 3; ++k) sum[k] += image.rgb[p + k];
      }
    }
    colors.push_back(sum / (255.0 * _layout.sampleSize * _layout.sampleSize));
  }
  return colors;
}

std::vector<Eigen::Vector3d> CameraColorModel::renderPatches(
    std::span<const Eigen::Vector3d> patchLabD65, const CameraSettings& settings,
    std::uint32_t seed) const {
  return samplePatches(renderChartImage(patchLabD65, settings, seed), patchLabD65.size());
}

}  // namespace camctl
