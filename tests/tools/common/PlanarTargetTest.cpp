// PlanarTarget: any image as a tag-less MarkerCard (thesis ch. 5 Fig. 19, the book cover):
// size from the width and the aspect, equidistant sampling positions on flat parts of a
// real photograph (python3-skimage's coffee.png) with the window means as digital colors,
// the cap, and the bad inputs (too small, unreadable, a width that is not positive).
#include "common/PlanarTarget.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "RequiredTestData.h"
#include "SkimageData.h"
#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"

namespace {

namespace fs = std::filesystem;
using camctl::common::MarkerCard;
using camctl::common::PlanarTarget;
using camctl::common::PlanarTargetSettings;

std::string errorOf(const std::string& image, double width) {
  try {
    PlanarTarget::load(image, width);
  } catch (const camctl::Error& e) {
    return e.what();
  }
  return "<accepted>";
}

class PlanarTargetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    _data = camctl_test::skimageData();
    CAMCTL_REQUIRE_TEST_DATA(!_data.empty(), "python3-skimage's CC0 photographs",
                             camctl_test::kSkimageProvider);
    _folder = fs::temp_directory_path() / ("camctl_planar_target_" + std::to_string(getpid()));
    fs::create_directories(_folder);
  }
  void TearDown() override {
    std::error_code error;
    fs::remove_all(_folder, error);
  }
  std::string coffee() const { return (_data / "coffee.png").string(); }

  fs::path _data, _folder;
};

TEST_F(PlanarTargetTest, SizeFromTheWidthAndTheAspect) {
  const MarkerCard target = PlanarTarget::load(coffee(), 0.3);
  const cv::Mat image = cv::imread(coffee());
  EXPECT_DOUBLE_EQ(target.size().x(), 0.3);
  EXPECT_NEAR(target.size().y(), 0.3 * image.rows / image.cols, 1e-12);
  EXPECT_DOUBLE_EQ(target.pixelsPerMetre(), image.cols / 0.3);
  EXPECT_TRUE(target.tags().empty());
  EXPECT_EQ(target.imagePath(), coffee());
  // Pixel centres map into the target frame: (0, 0) near the top-left corner (−w/2, +h/2).
  const Eigen::Vector2d topLeft = PlanarTarget::pixelToTarget(target, -0.5, -0.5);
  EXPECT_NEAR(topLeft.x(), -0.15, 1e-12);
  EXPECT_NEAR(topLeft.y(), 0.5 * target.size().y(), 1e-12);
}

TEST_F(PlanarTargetTest, SamplesLieOnFlatWindowsWithTheirMeanColor) {
  const MarkerCard target = PlanarTarget::load(coffee(), 0.21);
  const cv::Mat image = cv::imread(coffee());
  ASSERT_GE(target.samples().size(), 50u);
  EXPECT_LE(target.samples().size(), 200u);
  EXPECT_EQ(target.sampleWindow(), 7);
  cv::Mat lab;
  image.convertTo(lab, CV_32FC3, 1.0 / 255.0);
  cv::cvtColor(lab, lab, cv::COLOR_BGR2Lab);
  for (const auto& sample : target.samples()) {
    // Back to the image pixel: u = (x + w/2) ppm − 0.5.
    const double ppm = target.pixelsPerMetre();
    const int u = int(std::lround((sample.position.x() + 0.5 * target.size().x()) * ppm - 0.5));
    const int v = int(std::lround((0.5 * target.size().y() - sample.position.y()) * ppm - 0.5));
    ASSERT_TRUE(u >= 3 && v >= 3 && u + 3 < image.cols && v + 3 < image.rows) << sample.id;
    const cv::Rect window(u - 3, v - 3, 7, 7);
    const cv::Scalar mean = cv::mean(image(window));
    EXPECT_NEAR(sample.srgb[0], mean[2], 1e-6) << sample.id;
    EXPECT_NEAR(sample.srgb[2], mean[0], 1e-6) << sample.id;
    // Flat: the Lab standard deviation over the window is small.
    cv::Scalar labMean, labStd;
    cv::meanStdDev(lab(window), labMean, labStd);
    EXPECT_LE(std::sqrt(labStd.dot(labStd)), 5.0 + 1e-3) << sample.id;
  }
  // Samples are spread over the image, not bunched: they reach three quadrants at least.
  int quadrants[4] = {0, 0, 0, 0};
  for (const auto& s : target.samples())
    ++quadrants[(s.position.x() > 0) + 2 * (s.position.y() > 0)];
  EXPECT_GE((quadrants[0] > 0) + (quadrants[1] > 0) + (quadrants[2] > 0) + (quadrants[3] > 0), 3);
}

TEST_F(PlanarTargetTest, TheCapThinsEvenly) {
  PlanarTargetSettings settings;
  settings.maxSamples = 20;
  const MarkerCard few = PlanarTarget::load(coffee(), 0.21, settings);
  ASSERT_EQ(few.samples().size(), 20u);
  // Evenly thinned: from the top rows to the bottom rows, not only the first 20 found.
  double top = -1e9, bottom = 1e9;
  for (const auto& s : few.samples()) {
    top = std::max(top, s.position.y());
    bottom = std::min(bottom, s.position.y());
  }
  EXPECT_GT(top - bottom, 0.5 * few.size().y());
}

TEST_F(PlanarTargetTest, CardJsonOfATargetIsNotACard) {
  // MarkerCard::load's validation still holds: a card needs tags; the target has none.
  const MarkerCard target = PlanarTarget::load(coffee(), 0.21);
  try {
    MarkerCard::parse(target.toJson(), "target.json");
    FAIL() << "a card without tags was accepted";
  } catch (const camctl::Error& e) {
    EXPECT_NE(std::string(e.what()).find("the card has no tags"), std::string::npos) << e.what();
  }
}

TEST_F(PlanarTargetTest, BadInputsNameTheImage) {
  const std::string tiny = (_folder / "tiny.png").string();
  cv::Mat small;
  cv::resize(cv::imread(coffee()), small, cv::Size(24, 16), 0, 0, cv::INTER_AREA);
  ASSERT_TRUE(cv::imwrite(tiny, small));
  EXPECT_NE(errorOf(tiny, 0.2).find("target image '" + tiny + "': too small (24x16"),
            std::string::npos)
      << errorOf(tiny, 0.2);
  const std::string missing = (_folder / "missing.png").string();
  EXPECT_NE(errorOf(missing, 0.2).find("missing.png': no such file"), std::string::npos);
  const std::string text = (_folder / "notes.png").string();
  std::ofstream(text) << "not an image\n";
  EXPECT_NE(errorOf(text, 0.2).find("notes.png': cannot read it"), std::string::npos);
  for (double width : {0.0, -0.2, std::nan("")})
    EXPECT_NE(errorOf(coffee(), width).find("the target width must be a positive size"),
              std::string::npos)
        << width;
  // A busy image with no flat window (every pixel differs from its neighbours).
  cv::Mat noise(120, 160, CV_8UC3);
  cv::randu(noise, 0, 256);
  const std::string busy = (_folder / "noise.png").string();
  ASSERT_TRUE(cv::imwrite(busy, noise));
  EXPECT_NE(errorOf(busy, 0.2).find("flat color sampling positions (needs at least 4)"),
            std::string::npos)
      << errorOf(busy, 0.2);
}

}  // namespace
