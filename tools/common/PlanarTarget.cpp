#include "common/PlanarTarget.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "camctl/Error.h"

namespace camctl::common {

namespace {

// Lab (L 0–100) block means and block standard deviations (ΔE76 units) of an 8-bit BGR image.
void blockStatistics(const cv::Mat& bgr, int window, cv::Mat& mean, cv::Mat& stdDev) {
  cv::Mat lab;
  bgr.convertTo(lab, CV_32FC3, 1.0 / 255.0);
  cv::cvtColor(lab, lab, cv::COLOR_BGR2Lab);  // sRGB → D65 Lab, as camctl::srgbToLab
  const cv::Size block(window, window);
  cv::boxFilter(lab, mean, CV_32F, block, cv::Point(-1, -1), true, cv::BORDER_REFLECT);
  cv::Mat squares;
  cv::boxFilter(lab.mul(lab), squares, CV_32F, block, cv::Point(-1, -1), true, cv::BORDER_REFLECT);
  cv::Mat variance = squares - mean.mul(mean);
  std::vector<cv::Mat> channels;
  cv::split(variance, channels);
  cv::Mat total = cv::max(channels[0] + channels[1] + channels[2], 0.0);
  cv::sqrt(total, stdDev);
}

double deltaE(const cv::Vec3f& a, const cv::Vec3f& b) {
  return cv::norm(cv::Vec3d(a) - cv::Vec3d(b));
}

bool flat(const cv::Mat& mean, const cv::Mat& stdDev, int u, int v, const PlanarTargetSettings& s) {
  if (stdDev.at<float>(v, u) > s.maxStdDev) return false;
  const cv::Vec3f centre = mean.at<cv::Vec3f>(v, u);
  for (int dy = -s.shift; dy <= s.shift; dy += std::max(1, s.shift))
    for (int dx = -s.shift; dx <= s.shift; dx += std::max(1, s.shift))
      if (deltaE(mean.at<cv::Vec3f>(v + dy, u + dx), centre) > s.maxShiftDeltaE) return false;
  return true;
}

}  // namespace

Eigen::Vector2d PlanarTarget::pixelToTarget(const MarkerCard& target, double u, double v) {
  const double ppm = target.pixelsPerMetre();
  return {(u + 0.5) / ppm - 0.5 * target.size().x(), 0.5 * target.size().y() - (v + 0.5) / ppm};
}

MarkerCard PlanarTarget::load(const std::string& imagePath, double widthMetres,
                              const PlanarTargetSettings& settings) {
  const std::string name = "target image '" + imagePath + "'";
  if (!(widthMetres > 0.0 && widthMetres < 10.0))
    throw Error(name + ": the target width must be a positive size in metres (below 10 m)");
  std::error_code error;
  if (!std::filesystem::is_regular_file(imagePath, error)) throw Error(name + ": no such file");
  // OpenCV ignores embedded ICC profiles: the pixels are taken as sRGB, which is what the
  // thesis assumes of the digital copy (and what photographs without a profile are).
  const cv::Mat bgr = cv::imread(imagePath, cv::IMREAD_COLOR);
  if (bgr.empty()) throw Error(name + ": cannot read it (missing, or not an image)");
  if (std::min(bgr.cols, bgr.rows) < settings.minSide) {
    throw Error(name + ": too small (" + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                " px; a target needs at least " + std::to_string(settings.minSide) + " px a side)");
  }
  const double ppm = bgr.cols / widthMetres;
  const Eigen::Vector2d size(widthMetres, bgr.rows / ppm);

  cv::Mat mean, stdDev;
  blockStatistics(bgr, settings.window, mean, stdDev);
  // An equidistant grid about 4 × denser than the cap, so that the flat positions can still
  // reach it on a busy image; then evenly thinned (§5.4).
  const int margin = settings.window / 2 + settings.shift + 1;
  const double usable = double(bgr.cols - 2 * margin) * (bgr.rows - 2 * margin);
  const int pitch =
      std::max(settings.window, int(std::floor(std::sqrt(usable / (4.0 * settings.maxSamples)))));
  struct Candidate {
    int u, v;
  };
  std::vector<Candidate> kept;
  for (int v = margin; v < bgr.rows - margin; v += pitch)
    for (int u = margin; u < bgr.cols - margin; u += pitch)
      if (flat(mean, stdDev, u, v, settings)) kept.push_back({u, v});
  if (kept.size() < 4) {
    throw Error(name + ": only " + std::to_string(kept.size()) +
                " flat color sampling positions (needs at least 4)");
  }

  const std::size_t count = std::min<std::size_t>(kept.size(), settings.maxSamples);
  std::vector<CardSample> samples;
  samples.reserve(count);
  const int half = settings.window / 2;
  MarkerCard shape(imagePath, size, ppm, {}, settings.window, {});
  for (std::size_t i = 0; i < count; ++i) {
    const Candidate& c = kept[i * kept.size() / count];
    const cv::Scalar bgrMean =
        cv::mean(bgr(cv::Rect(c.u - half, c.v - half, settings.window, settings.window)));
    CardSample sample;
    sample.id = static_cast<int>(i);
    sample.position = pixelToTarget(shape, c.u, c.v);
    sample.srgb = Eigen::Vector3d(bgrMean[2], bgrMean[1], bgrMean[0]);
    sample.region = "photo";
    samples.push_back(sample);
  }
  return MarkerCard(imagePath, size, ppm, {}, settings.window, std::move(samples));
}

}  // namespace camctl::common
