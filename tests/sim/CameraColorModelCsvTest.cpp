// The additions to camctl::CameraColorModel that the sample video's truth sidecar uses
// (thesis ch. 5 §5): CameraSettings as named CSV columns (exact round trip, any column
// order, clear errors), transferSrgb, and the full pipeline on an arbitrary linear image.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/sim/CameraColorModel.h"

namespace {

camctl::CameraSettings someSettings() {
  camctl::CameraSettings s;
  s.exposureStops = -0.3137;
  s.gainDb = 1.5;
  s.whiteBalance = Eigen::Vector3d(0.9012345678901234, 1.0, 1.45);
  s.saturation = 1.05;
  s.toneCurve.shoulder = 0.25;
  s.toneCurve.contrast = 1.1;
  s.toneCurve.pivot = 0.45;
  s.brightness = 0.01;
  s.shotNoise = 2e-4;
  s.readNoise = 2e-3;
  s.jpegQuality = 90;
  return s;
}

}  // namespace

TEST(CameraSettingsCsv, RoundTripsExactlyInAnyColumnOrder) {
  const camctl::CameraSettings s = someSettings();
  std::vector<std::string> header = camctl::CameraSettings::csvColumns();
  std::vector<std::string> row = s.csvFields();
  ASSERT_EQ(header.size(), row.size());
  for (const std::string& field : row) EXPECT_EQ(field.find(','), std::string::npos) << field;
  // Reverse the order and add an unrelated column.
  std::reverse(header.begin(), header.end());
  std::reverse(row.begin(), row.end());
  header.push_back("frame");
  row.push_back("7");
  const camctl::CameraSettings back = camctl::CameraSettings::fromCsv(header, row, "test");
  EXPECT_EQ(back.exposureStops, s.exposureStops);
  EXPECT_EQ(back.gainDb, s.gainDb);
  EXPECT_EQ(back.whiteBalance, s.whiteBalance);
  EXPECT_EQ(back.saturation, s.saturation);
  EXPECT_EQ(back.toneCurve.shoulder, s.toneCurve.shoulder);
  EXPECT_EQ(back.toneCurve.gamma, s.toneCurve.gamma);
  EXPECT_EQ(back.toneCurve.contrast, s.toneCurve.contrast);
  EXPECT_EQ(back.toneCurve.pivot, s.toneCurve.pivot);
  EXPECT_EQ(back.brightness, s.brightness);
  EXPECT_EQ(back.shotNoise, s.shotNoise);
  EXPECT_EQ(back.readNoise, s.readNoise);
  EXPECT_EQ(back.jpegQuality, s.jpegQuality);
}

TEST(CameraSettingsCsv, BadRowsNameTheSourceAndColumn) {
  const std::vector<std::string> header = camctl::CameraSettings::csvColumns();
  auto expectError = [&](std::vector<std::string> h, std::vector<std::string> row,
                         const std::string& mention) {
    try {
      camctl::CameraSettings::fromCsv(h, row, "truth.csv:12");
      ADD_FAILURE() << "no error for " << mention;
    } catch (const camctl::Error& error) {
      EXPECT_NE(std::string(error.what()).find("truth.csv:12"), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find(mention), std::string::npos) << error.what();
    }
  };
  std::vector<std::string> row = someSettings().csvFields();
  std::vector<std::string> bad = row;
  bad[0] = "1.5x";
  expectError(header, bad, "exposure");
  bad = row;
  bad[2] = "-1";
  expectError(header, bad, "white-balance");
  std::vector<std::string> shortHeader(header.begin() + 1, header.end());
  std::vector<std::string> shortRow(row.begin() + 1, row.end());
  expectError(shortHeader, shortRow, "exposure");
  expectError(header, shortRow, "fields");
}

TEST(CameraColorModelImage, TransferSrgbIsTheNoiselessPixelPipeline) {
  const camctl::CameraColorModel model;
  // Identity settings at illumination 1: the digital color comes back.
  for (const Eigen::Vector3d& c : {Eigen::Vector3d(0.2, 0.5, 0.8), Eigen::Vector3d(1, 1, 1)}) {
    EXPECT_LT((model.transferSrgb(c, camctl::CameraSettings{}) - c).norm(), 1e-12);
  }
  const camctl::CameraSettings s = someSettings();
  const Eigen::Vector3d c(0.3, 0.6, 0.2);
  EXPECT_LT((model.transferSrgb(c, s, 0.8) -
             model.processPixel(0.8 * camctl::srgbToLinear(c), s, nullptr))
                .norm(),
            1e-15);
  // One more stop of exposure is the same as twice the light.
  camctl::CameraSettings brighter = s;
  brighter.exposureStops += 1.0;
  EXPECT_LT((model.transferSrgb(c, brighter, 0.4) - model.transferSrgb(c, s, 0.8)).norm(), 1e-12);
}

TEST(CameraColorModelImage, RenderImageFilmsAnyLinearImage) {
  const camctl::CameraColorModel model;
  const int w = 24, h = 16;
  std::vector<float> linear(w * h * 3);
  for (int i = 0; i < w * h; ++i) {
    for (int k = 0; k < 3; ++k)
      linear[i * 3 + k] = static_cast<float>(((i * 7 + k * 5) % 23) / 23.0);
  }
  camctl::CameraSettings s = someSettings();
  s.shotNoise = s.readNoise = 0.0;
  s.jpegQuality = 0;
  const camctl::CameraColorModel::Image image = model.renderImage(linear, w, h, s, 5);
  ASSERT_EQ(image.width, w);
  ASSERT_EQ(image.height, h);
  for (int i = 0; i < w * h; ++i) {
    const Eigen::Vector3d scene(linear[i * 3], linear[i * 3 + 1], linear[i * 3 + 2]);
    const Eigen::Vector3d expected = model.processPixel(scene, s, nullptr);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(image.rgb[i * 3 + k], 255.0 * expected[k], 0.5 + 1e-9);
  }
  // Noise and JPEG: deterministic for a seed, different for another.
  const camctl::CameraSettings noisy = someSettings();
  EXPECT_EQ(model.renderImage(linear, w, h, noisy, 5).rgb,
            model.renderImage(linear, w, h, noisy, 5).rgb);
  EXPECT_NE(model.renderImage(linear, w, h, noisy, 5).rgb,
            model.renderImage(linear, w, h, noisy, 6).rgb);
  EXPECT_THROW(model.renderImage(linear, w + 1, h, s, 5), camctl::Error);
  camctl::CameraSettings invalid = s;
  invalid.saturation = -1;
  EXPECT_THROW(model.renderImage(linear, w, h, invalid, 5), camctl::Error);
}
