// The synthetic camera of the ch. 5 §2.2 datasets: identity, per-channel white balance,
// monotone exposure, deterministic noise with the configured σ, JPEG quantization, tone
// curves and the settings sequences.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "camctl/DeterministicRandom.h"
#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/sim/CameraColorModel.h"
#include "camctl/sim/CameraSettingsSequence.h"
#include "camctl/sim/ColorChart.h"
#include "camctl/sim/JpegQuantizer.h"
#include "camctl/sim/ToneCurve.h"

namespace camctl {
namespace {

std::vector<Eigen::Vector3d> colorChecker() {
  std::vector<Eigen::Vector3d> labs;
  // Named: a range-for over a temporary's patches() would read a destroyed chart.
  const ColorChart chart = ColorChart::read("/usr/share/color/argyll/ref/ColorChecker.cie");
  for (const ChartPatch& p : chart.patches()) labs.push_back(p.labD65);
  return labs;
}

TEST(CameraColorModel, IdentitySettingsReproduceTheReferenceSrgb) {
  const std::vector<Eigen::Vector3d> labs = colorChecker();
  const CameraColorModel model;
  const std::vector<Eigen::Vector3d> rendered = model.renderPatches(labs, CameraSettings{}, 1);
  ASSERT_EQ(rendered.size(), labs.size());
  for (std::size_t i = 0; i < labs.size(); ++i) {
    const Eigen::Vector3d expected = labToSrgb(labs[i]).cwiseMax(0.0).cwiseMin(1.0);
    EXPECT_LE((rendered[i] - expected).cwiseAbs().maxCoeff(), 0.5 / 255 + 1e-12) << i;
    EXPECT_LE((model.transfer(labs[i], CameraSettings{}) - expected).norm(), 1e-12) << i;
  }
}

TEST(CameraColorModel, WhiteBalanceActsPerChannel) {
  const CameraColorModel model;
  const Eigen::Vector3d gray(0.18, 0.18, 0.18);
  CameraSettings settings;
  const Eigen::Vector3d base = model.processPixel(gray, settings, nullptr);
  settings.whiteBalance = Eigen::Vector3d(0.5, 1.0, 2.0);
  const Eigen::Vector3d balanced = model.processPixel(gray, settings, nullptr);
  EXPECT_NEAR(balanced.x(), linearToSrgb(0.09), 1e-12);
  EXPECT_NEAR(balanced.y(), base.y(), 1e-12);
  EXPECT_NEAR(balanced.z(), linearToSrgb(0.36), 1e-12);
}

TEST(CameraColorModel, ExposureIsMonotone) {
  const CameraColorModel model;
  const Eigen::Vector3d lab(50, 20, -10);
  CameraSettings settings;
  settings.toneCurve.contrast = 1.3;
  settings.toneCurve.shoulder = 0.5;
  double previous = -1.0;
  for (double stops = -3.0; stops <= 2.0; stops += 0.25) {
    settings.exposureStops = stops;
    const Eigen::Vector3d c = model.transfer(lab, settings);
    EXPECT_GT(c.sum(), previous) << stops;
    previous = c.sum();
  }
}

TEST(CameraColorModel, NoiseIsDeterministicAndHasTheConfiguredSigma) {
  CameraSettings settings;
  settings.readNoise = 0.01;
  settings.shotNoise = 0.002;
  DeterministicRandom a(7), b(7);
  const double signal = 0.25;
  const double sigma =
      std::sqrt(settings.shotNoise * signal + settings.readNoise * settings.readNoise);
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = CameraColorModel::addSensorNoise(signal, settings, a);
    EXPECT_EQ(x, CameraColorModel::addSensorNoise(signal, settings, b));
    sum += x - signal;
    sum2 += (x - signal) * (x - signal);
  }
  EXPECT_NEAR(sum / n, 0.0, 4.0 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), sigma, 0.01 * sigma);
  // Whole images: same seed → same image, another seed → another image.
  const std::vector<Eigen::Vector3d> labs = colorChecker();
  const CameraColorModel model;
  const auto first = model.renderChartImage(labs, settings, 3);
  EXPECT_EQ(first.rgb, model.renderChartImage(labs, settings, 3).rgb);
  EXPECT_NE(first.rgb, model.renderChartImage(labs, settings, 4).rgb);
  // The raw draws are std::mt19937's, specified by the standard: 10000th value of seed 5489.
  DeterministicRandom reference(5489);
  std::uint32_t value = 0;
  for (int i = 0; i < 10000; ++i) value = reference.bits();
  EXPECT_EQ(value, 4123659995u);
}

TEST(CameraColorModel, JpegQuantizesButKeepsFlatPatches) {
  EXPECT_THROW(JpegQuantizer(0), Error);
  const JpegQuantizer q50(50);
  EXPECT_EQ(q50.lumaTable()[0], 16);  // quality 50 is Annex K itself
  EXPECT_EQ(JpegQuantizer(100).lumaTable()[63], 1);
  // A flat image survives exactly (only DC, multiple-of-8 levels are exact only by luck,
  // so allow one level).
  std::vector<std::uint8_t> flat(32 * 16 * 3, 0);
  for (std::size_t i = 0; i < flat.size(); i += 3) {
    flat[i] = 120;
    flat[i + 1] = 80;
    flat[i + 2] = 200;
  }
  std::vector<std::uint8_t> out = flat;
  q50.apply(out, 32, 16);
  for (std::size_t i = 0; i < flat.size(); ++i) EXPECT_NEAR(out[i], flat[i], 2) << i;
  // The chart under JPEG: patch means change a little, not a lot.
  const std::vector<Eigen::Vector3d> labs = colorChecker();
  CameraSettings settings;
  const CameraColorModel model;
  const auto plain = model.renderPatches(labs, settings, 1);
  settings.jpegQuality = 60;
  const auto compressed = model.renderPatches(labs, settings, 1);
  double maxDiff = 0.0, sumDiff = 0.0;
  for (std::size_t i = 0; i < labs.size(); ++i) {
    const double d = (plain[i] - compressed[i]).cwiseAbs().maxCoeff();
    maxDiff = std::max(maxDiff, d);
    sumDiff += d;
  }
  EXPECT_GT(sumDiff, 0.0);
  EXPECT_LT(maxDiff, 0.08);
  EXPECT_THROW(JpegQuantizer(90).apply(out, 31, 16), Error);
}

TEST(CameraColorModel, ToneCurveIsMonotoneWithFixedEnds) {
  const ToneCurve curves[] = {{}, {1.0, 0.0, 1.6, 0.4}, {0.0, 2.2, 0.7, 0.6}, {2.0, 1.8, 1.3, 0.5}};
  for (const ToneCurve& curve : curves) {
    EXPECT_NEAR(curve.apply(0.0), 0.0, 1e-12);
    EXPECT_NEAR(curve.apply(1.0), 1.0, 1e-12);
    double previous = -1.0;
    for (int i = 0; i <= 200; ++i) {
      const double y = curve.apply(i / 200.0);
      EXPECT_GT(y, previous);
      previous = y;
    }
  }
  EXPECT_NEAR(ToneCurve{}.apply(0.2), linearToSrgb(0.2), 1e-15);
  EXPECT_THROW((ToneCurve{0.0, 0.0, 0.0, 0.5}.validate()), Error);
  CameraSettings bad;
  bad.whiteBalance.x() = -1.0;
  EXPECT_THROW(bad.validate(), Error);
}

TEST(CameraColorModel, SequencesStartAtDefaultsAndStayInRange) {
  CameraSequenceSettings s;
  s.frames = 120;
  s.whiteBalances = {{"Daylight", Eigen::Vector3d::Ones()},
                     {"Tungsten", Eigen::Vector3d(0.6, 1.0, 1.7)},
                     {"Shade", Eigen::Vector3d(1.15, 1.0, 0.85)}};
  const auto walk = CameraSettingsSequence::randomWalk(s);
  ASSERT_EQ(walk.size(), 120u);
  EXPECT_EQ(walk[0].settings.exposureStops, 0.0);
  EXPECT_EQ(walk[0].settings.whiteBalance, Eigen::Vector3d::Ones());
  double maxStep = 0.0;
  for (std::size_t f = 0; f < walk.size(); ++f) {
    const CameraSettings& c = walk[f].settings;
    EXPECT_NO_THROW(c.validate());
    EXPECT_GE(c.exposureStops, s.exposureMin);
    EXPECT_LE(c.exposureStops, s.exposureMax);
    if (f > 0)
      maxStep = std::max(maxStep, std::abs(c.exposureStops - walk[f - 1].settings.exposureStops));
  }
  EXPECT_LT(maxStep, 0.5 * (s.exposureMax - s.exposureMin));  // smooth, not jumping
  EXPECT_EQ(CameraSettingsSequence::randomWalk(s)[77].settings.gainDb, walk[77].settings.gainDb);
  const auto sweep =
      CameraSettingsSequence::effectSweep(CameraSettingsSequence::Effect::Exposure, s);
  EXPECT_EQ(sweep.front().settings.exposureStops, 0.0);
  EXPECT_NEAR(sweep.back().settings.exposureStops, 0.0, 1e-12);
  double lo = 0.0, hi = 0.0;
  for (const auto& frame : sweep) {
    lo = std::min(lo, frame.settings.exposureStops);
    hi = std::max(hi, frame.settings.exposureStops);
  }
  EXPECT_NEAR(hi, s.exposureMax, 0.05);
  EXPECT_NEAR(lo, s.exposureMin, 0.05);
  EXPECT_THROW(CameraSettingsSequence::parseEffect("zoom"), Error);
}

}  // namespace
}  // namespace camctl
