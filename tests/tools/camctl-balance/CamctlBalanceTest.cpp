// Runs the real camctl-balance binary on the CC0 photographs of python3-skimage and checks
// what it writes against the library (camctl::ColorField, ColorLut3d, ColorBalancePass)
// and how it fails: exit status 2, one line on stderr naming the bad input, and nothing
// left in the output folder.
#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "../../nodes/color/ColorTestSupport.h"
#include "RequiredTestData.h"
#include "ToolProcess.h"
#include "camctl-balance/Balancer.h"
#include "camctl/color/AffineColorMap.h"
#include "camctl/color/ColorField.h"
#include "camctl/color/ColorLut3d.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/color/CubeFile.h"
#include "common/CorrespondenceFiles.h"

namespace fs = std::filesystem;

namespace {

using Result = camctl_test::ToolResult;
using camctl_test::listing;
using camctl_test::readText;

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

int maxDifference(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return 1000;
  cv::Mat difference;
  cv::absdiff(a, b, difference);
  double maximum = 0.0;
  cv::minMaxLoc(difference.reshape(1), nullptr, &maximum);
  return static_cast<int>(maximum);
}

double meanDifference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat difference;
  cv::absdiff(a, b, difference);
  const cv::Scalar mean = cv::mean(difference);
  return (mean[0] + mean[1] + mean[2]) / 3.0;
}

// The photograph with the camera look of ColorTestSupport.h applied: a real image under a
// known color change.
cv::Mat lookImage(const cv::Mat& photo) {
  cv::Mat look = photo.clone();
  look.forEach<cv::Vec3b>([](cv::Vec3b& bgr, const int*) {
    const Eigen::Vector3d rgb =
        color_test::cameraLook({bgr[2] / 255.0, bgr[1] / 255.0, bgr[0] / 255.0}) * 255.0;
    bgr = cv::Vec3b(cv::saturate_cast<uchar>(rgb.z()), cv::saturate_cast<uchar>(rgb.y()),
                    cv::saturate_cast<uchar>(rgb.x()));
  });
  return look;
}

class CamctlBalance : public ::testing::Test {
 protected:
  void SetUp() override {
    _data = color_test::skimageData();
    CAMCTL_REQUIRE_TEST_DATA(!_data.empty(), "python3-skimage's CC0 test photographs",
                             color_test::kSkimageProvider);
    _dir = fs::temp_directory_path() /
           ("camctl_balance_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(_dir);
    fs::create_directories(_dir / "in");
    fs::create_directories(_dir / "out");
    fs::create_directories(_dir / "logs");
    _photo = (_data / "astronaut.png").string();
    // Pairs: colors of the photograph toward a warm camera look.
    const cv::Mat photo = cv::imread(_photo, cv::IMREAD_COLOR);
    std::ostringstream csv;
    csv << "sr,sg,sb,tr,tg,tb\n";
    for (int i = 0; i < 12; ++i) {
      const cv::Vec3b bgr = photo.at<cv::Vec3b>((i * 97) % photo.rows, (i * 181) % photo.cols);
      const Eigen::Vector3d srgb(bgr[2] / 255.0, bgr[1] / 255.0, bgr[0] / 255.0);
      const Eigen::Vector3d target = color_test::cameraLook(srgb) * 255.0;
      csv << int(bgr[2]) << ", " << int(bgr[1]) << ", " << int(bgr[0]) << ", " << target.x() << ", "
          << target.y() << ", " << target.z() << "\n";
    }
    _pairs = (_dir / "in" / "pairs.csv").string();
    writeText(_pairs, csv.str());
  }
  void TearDown() override {
    std::error_code error;
    if (!_dir.empty()) fs::remove_all(_dir, error);
  }

  Result run(const std::vector<std::string>& args) {
    return camctl_test::runTool(CAMCTL_BALANCE, args, _dir / "logs");
  }
  std::string out(const std::string& name) const { return (_dir / "out" / name).string(); }

  // Expects a clean failure: status 2, one line naming `needle`, an empty output folder.
  void expectFailure(const std::vector<std::string>& args, const std::string& needle) {
    const Result result = run(args);
    EXPECT_EQ(result.status, 2) << result.err;
    const std::vector<std::string> lines = result.errLines();
    ASSERT_EQ(lines.size(), 1u) << result.err;
    EXPECT_EQ(lines[0].rfind("camctl-balance: ", 0), 0u) << lines[0];
    EXPECT_NE(lines[0].find(needle), std::string::npos)
        << lines[0] << " (wanted '" << needle << "')";
    EXPECT_TRUE(listing(_dir / "out").empty()) << "left behind: " << listing(_dir / "out").front();
  }

  camctl::ColorField libraryField(const camctl::RbfKernel& kernel = {}) const {
    return camctl::ColorField(camctl::common::readColorsFile(_pairs), {kernel});
  }

  fs::path _data, _dir;
  std::string _photo, _pairs;
};

}  // namespace

TEST_F(CamctlBalance, CpuResultEqualsTheLibrary) {
  const Result result = run({_photo, "-o", out("balanced.png"), "--colors", _pairs});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(result.err.empty()) << result.err;
  const cv::Mat written = cv::imread(out("balanced.png"), cv::IMREAD_COLOR);
  const cv::Mat photo = cv::imread(_photo, cv::IMREAD_COLOR);
  // The library by itself: ColorField::applyToSrgb on the photograph.
  const cv::Mat expected = camctl::balance::fromSrgbFloats(
      [&] {
        std::vector<float> rgb = camctl::balance::toSrgbFloats(photo);
        libraryField().applyToSrgb(rgb, rgb, 3, 1.0);
        return rgb;
      }(),
      photo.cols, photo.rows);
  EXPECT_EQ(maxDifference(written, expected), 0);
  EXPECT_GT(meanDifference(written, photo), 2.0);  // it did change the image
  EXPECT_EQ(listing(_dir / "out"), std::vector<std::string>{"balanced.png"});
}

TEST_F(CamctlBalance, KernelEpsilonAndBlendReachTheField) {
  const Result result = run({_photo, "-o", out("b.png"), "--colors", _pairs, "--kernel", "gaussian",
                             "--epsilon", "0.12", "--blend=0.4"});
  ASSERT_EQ(result.status, 0) << result.err;
  const cv::Mat photo = cv::imread(_photo, cv::IMREAD_COLOR);
  const cv::Mat expected = camctl::balance::balanceOnCpu(
      photo, libraryField(camctl::RbfKernel::gaussian(0.12)), 0.4, nullptr);
  EXPECT_EQ(maxDifference(cv::imread(out("b.png"), cv::IMREAD_COLOR), expected), 0);

  ASSERT_EQ(run({_photo, "-o", out("zero.png"), "--colors", _pairs, "--blend", "0"}).status, 0);
  EXPECT_EQ(maxDifference(cv::imread(out("zero.png"), cv::IMREAD_COLOR), photo), 0);
}

TEST_F(CamctlBalance, GpuResultMatchesTheLibrary) {
  const cv::Mat photo = cv::imread(_photo, cv::IMREAD_COLOR);
  const cv::Mat expected = camctl::balance::balanceOnCpu(photo, libraryField(), 1.0, nullptr);
  const Result field = run({_photo, "-o", out("gpu.png"), "--colors", _pairs, "--gpu"});
  ASSERT_EQ(field.status, 0) << field.err;
  const cv::Mat gpu = cv::imread(out("gpu.png"), cv::IMREAD_COLOR);
  std::cout << "[ camctl-balance --gpu ] astronaut.png: max " << maxDifference(gpu, expected)
            << "/255, mean " << meanDifference(gpu, expected) << "/255" << std::endl;
  EXPECT_LE(maxDifference(gpu, expected), 2);

  const Result lut = run({_photo, "-o", out("gpulut.png"), "--colors", _pairs, "--gpu",
                          "--apply-lut", "--lut-size", "33"});
  ASSERT_EQ(lut.status, 0) << lut.err;
  const cv::Mat gpuLut = cv::imread(out("gpulut.png"), cv::IMREAD_COLOR);
  // The same LUT on the CPU (the LUT's own tabulation error against the field, up to a few
  // 8-bit steps at 33³, is the same on both sides and is printed for information).
  const camctl::ColorLut3d lut33 = camctl::ColorLut3d::bake(libraryField(), 33, 1.0);
  const cv::Mat cpuLut = camctl::balance::balanceOnCpu(photo, libraryField(), 1.0, &lut33);
  std::cout << "[ camctl-balance --gpu --apply-lut ] astronaut.png: vs CPU LUT max "
            << maxDifference(gpuLut, cpuLut) << "/255, mean " << meanDifference(gpuLut, cpuLut)
            << "/255; vs field max " << maxDifference(gpuLut, expected) << "/255, mean "
            << meanDifference(gpuLut, expected) << "/255" << std::endl;
  EXPECT_LE(maxDifference(gpuLut, cpuLut), 2);
}

TEST_F(CamctlBalance, LutAndCubeExport) {
  const Result result = run({_photo, "-o", out("lut.png"), "--colors", _pairs, "--lut-size", "17",
                             "--apply-lut", "--lut", out("look.cube"), "--blend", "0.8"});
  ASSERT_EQ(result.status, 0) << result.err;
  const camctl::ColorLut3d expected = camctl::ColorLut3d::fit(libraryField(), 17, 0.8);
  const camctl::ColorLut3d written = camctl::readCubeFile(out("look.cube"));
  EXPECT_EQ(written, expected);
  const cv::Mat photo = cv::imread(_photo, cv::IMREAD_COLOR);
  const cv::Mat lutImage = cv::imread(out("lut.png"), cv::IMREAD_COLOR);
  EXPECT_EQ(
      maxDifference(lutImage, camctl::balance::balanceOnCpu(photo, libraryField(), 0.8, &expected)),
      0);
  // The tool's 8-bit LUT path (ColorLut3d::applyToSrgb8) is the float path to one level.
  std::vector<float> rgb = camctl::balance::toSrgbFloats(photo);
  expected.applyToSrgb(rgb, rgb, 3);
  EXPECT_LE(maxDifference(lutImage, camctl::balance::fromSrgbFloats(rgb, photo.cols, photo.rows)),
            1);
  // --lut alone bakes 33³ and leaves the image to the direct field (--cube: its alias).
  ASSERT_EQ(
      run({_photo, "-o", out("direct.png"), "--colors", _pairs, "--cube", out("c33.cube")}).status,
      0);
  EXPECT_EQ(camctl::readCubeFile(out("c33.cube")).size(), 33);
  EXPECT_EQ(maxDifference(cv::imread(out("direct.png"), cv::IMREAD_COLOR),
                          camctl::balance::balanceOnCpu(photo, libraryField(), 1.0, nullptr)),
            0);
}

TEST_F(CamctlBalance, ReferenceImageBalancesTowardIt) {
  // The reference: the same photograph with the camera look applied (a real image, a
  // known color change); balancing the original toward it must bring it much closer.
  const cv::Mat photo = cv::imread((_data / "coffee.png").string(), cv::IMREAD_COLOR);
  const cv::Mat reference = lookImage(photo);
  const std::string referenceFile = (_dir / "in" / "reference.png").string();
  ASSERT_TRUE(cv::imwrite(referenceFile, reference));
  const std::string input = (_data / "coffee.png").string();
  const Result result = run({input, "-o", out("toward.png"), "--reference", referenceFile});
  ASSERT_EQ(result.status, 0) << result.err;
  const cv::Mat balanced = cv::imread(out("toward.png"), cv::IMREAD_COLOR);
  const double before = meanDifference(photo, reference),
               after = meanDifference(balanced, reference);
  std::cout << "[ camctl-balance --reference ] coffee.png: mean |IN - REF| " << before
            << "/255, |OUT - REF| " << after << "/255" << std::endl;
  EXPECT_LT(after, 0.35 * before);

  // A mask limits the sampling: the left half only, still an improvement everywhere.
  cv::Mat mask = cv::Mat::zeros(photo.size(), CV_8UC1);
  mask(cv::Rect(0, 0, photo.cols / 2, photo.rows)).setTo(255);
  const std::string maskFile = (_dir / "in" / "mask.png").string();
  ASSERT_TRUE(cv::imwrite(maskFile, mask));
  const Result masked = run({input, "-o", out("masked.png"), "--reference", referenceFile, "--mask",
                             maskFile, "--samples", "32"});
  ASSERT_EQ(masked.status, 0) << masked.err;
  EXPECT_LT(meanDifference(cv::imread(out("masked.png"), cv::IMREAD_COLOR), reference),
            0.5 * before);
}

TEST_F(CamctlBalance, HelpPrintsUsage) {
  const Result result = run({"--help"});
  EXPECT_EQ(result.status, 0);
  EXPECT_NE(result.out.find("usage: camctl-balance"), std::string::npos);
}

// --target/--pairs: pixel positions in two images, each color the mean of a window.
TEST_F(CamctlBalance, PixelPairsSampleWindowsOfBothImages) {
  const cv::Mat photo = cv::imread(_photo, cv::IMREAD_COLOR);
  const cv::Mat target = lookImage(photo);
  const std::string targetFile = (_dir / "in" / "target.png").string();
  ASSERT_TRUE(cv::imwrite(targetFile, target));
  // 40 positions spread over the photograph (the same surface in both: registered images),
  // one in the corner, where the 5×5 window is clipped to 3×3.
  std::ostringstream csv;
  csv << "sx,sy,tx,ty\n0,0,0,0\n";
  for (int i = 1; i < 40; ++i) {
    const int x = (i * 131) % photo.cols, y = (i * 227) % photo.rows;
    csv << x << ", " << y << ", " << x << ", " << y << "\n";
  }
  const std::string pairsFile = (_dir / "in" / "positions.csv").string();
  writeText(pairsFile, csv.str());
  const Result result = run(
      {_photo, "-o", out("pp.png"), "--target", targetFile, "--pairs", pairsFile, "--window", "5"});
  ASSERT_EQ(result.status, 0) << result.err;

  // The correspondences: the corner's colors are the mean of the clipped 3×3 window.
  const std::vector<camctl::common::PixelPair> pairs =
      camctl::common::readPixelPairsFile(pairsFile);
  ASSERT_EQ(pairs.size(), 40u);
  const std::vector<camctl::ColorCorrespondence> correspondences =
      camctl::common::samplePixelPairs(photo, target, pairs, 5, pairsFile);
  const cv::Scalar corner = cv::mean(photo(cv::Rect(0, 0, 3, 3)));
  const Eigen::Vector3d cornerLab =
      camctl::srgbToLab(Eigen::Vector3d(corner[2], corner[1], corner[0]) / 255.0);
  EXPECT_LT((correspondences[0].source - cornerLab).norm(), 1e-9);
  const cv::Scalar window =
      cv::mean(target(cv::Rect(pairs[7].targetX - 2, pairs[7].targetY - 2, 5, 5)));
  EXPECT_LT((correspondences[7].target -
             camctl::srgbToLab(Eigen::Vector3d(window[2], window[1], window[0]) / 255.0))
                .norm(),
            1e-9);

  // The image is the library's field of these correspondences, and it moves the photograph
  // toward the target look.
  const cv::Mat written = cv::imread(out("pp.png"), cv::IMREAD_COLOR);
  EXPECT_EQ(maxDifference(written, camctl::balance::balanceOnCpu(
                                       photo, camctl::ColorField(correspondences), 1.0, nullptr)),
            0);
  const double before = meanDifference(photo, target), after = meanDifference(written, target);
  std::cout
      << "[ camctl-balance --target --pairs ] astronaut.png, 40 positions: mean |IN - TARGET| "
      << before << "/255, |OUT - TARGET| " << after << "/255" << std::endl;
  EXPECT_LT(after, 0.5 * before);
}

// --colors with the Lab header gives the same result as the same colors in sRGB.
TEST_F(CamctlBalance, LabColorsEqualTheirSrgbColors) {
  std::ostringstream lab;
  lab << std::setprecision(17) << "sL,sa,sb,tL,ta,tb\n";
  for (const camctl::ColorCorrespondence& pair : camctl::common::readColorsFile(_pairs)) {
    lab << pair.source.x() << "," << pair.source.y() << "," << pair.source.z() << ","
        << pair.target.x() << "," << pair.target.y() << "," << pair.target.z() << "\n";
  }
  const std::string labFile = (_dir / "in" / "lab.csv").string();
  writeText(labFile, lab.str());
  ASSERT_EQ(run({_photo, "-o", out("srgb.png"), "--colors", _pairs}).status, 0);
  const Result result = run({_photo, "-o", out("lab.png"), "--colors", labFile});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(maxDifference(cv::imread(out("lab.png"), cv::IMREAD_COLOR),
                          cv::imread(out("srgb.png"), cv::IMREAD_COLOR)),
            0);
  // A Lab target beyond the sRGB gamut is accepted; the result is clamped (documented).
  writeText(_dir / "in" / "wide.csv", "sL,sa,sb,tL,ta,tb\n50,0,0,50,90,-100\n80,0,0,80,0,0\n");
  const Result wide =
      run({_photo, "-o", out("wide.png"), "--colors", (_dir / "in" / "wide.csv").string()});
  EXPECT_EQ(wide.status, 0) << wide.err;
}

TEST_F(CamctlBalance, AffineKernelAndClusterRadiusReachTheModel) {
  const cv::Mat photo = cv::imread(_photo, cv::IMREAD_COLOR);
  const std::vector<camctl::ColorCorrespondence> pairs = camctl::common::readColorsFile(_pairs);
  const Result affine =
      run({_photo, "-o", out("affine.png"), "--colors", _pairs, "--kernel", "affine", "--blend",
           "0.7", "--lut", out("affine.cube"), "--lut-size", "9"});
  ASSERT_EQ(affine.status, 0) << affine.err;
  const camctl::AffineColorMap map = camctl::AffineColorMap::fit(pairs);
  EXPECT_EQ(maxDifference(cv::imread(out("affine.png"), cv::IMREAD_COLOR),
                          camctl::balance::balanceOnCpu(photo, map, 0.7, nullptr)),
            0);
  EXPECT_EQ(camctl::readCubeFile(out("affine.cube")),
            camctl::ColorLut3d::fit(camctl::balance::blendedTransform(map, 0.7), 9));

  // --cluster 0 solves every correspondence; a wide radius merges them.
  ASSERT_EQ(run({_photo, "-o", out("c0.png"), "--colors", _pairs, "--cluster", "0"}).status, 0);
  ASSERT_EQ(run({_photo, "-o", out("c40.png"), "--colors", _pairs, "--cluster", "40"}).status, 0);
  camctl::ColorFieldSettings settings;
  settings.clusterRadius = 0.0;
  EXPECT_EQ(maxDifference(cv::imread(out("c0.png"), cv::IMREAD_COLOR),
                          camctl::balance::balanceOnCpu(photo, camctl::ColorField(pairs, settings),
                                                        1.0, nullptr)),
            0);
  settings.clusterRadius = 40.0;
  const camctl::ColorField merged(pairs, settings);
  EXPECT_LT(merged.referenceCount(), pairs.size());
  EXPECT_EQ(maxDifference(cv::imread(out("c40.png"), cv::IMREAD_COLOR),
                          camctl::balance::balanceOnCpu(photo, merged, 1.0, nullptr)),
            0);
}

TEST_F(CamctlBalance, BadInputFailsWithOneLineAndNoOutput) {
  const std::string o = out("x.png");
  const std::string target = (_dir / "in" / "target.png").string();
  ASSERT_TRUE(cv::imwrite(target, cv::imread(_photo, cv::IMREAD_COLOR)));
  const auto csv = [&](const std::string& name, const std::string& text) {
    writeText(_dir / "in" / name, text);
    return (_dir / "in" / name).string();
  };
  const std::string positions = csv("positions.csv", "10,10,12,12\n100,50,100,50\n");
  // images
  expectFailure({(_dir / "in" / "missing.png").string(), "-o", o, "--colors", _pairs},
                "no such file");
  writeText(_dir / "in" / "garbage.png", "this is not a PNG");
  expectFailure({(_dir / "in" / "garbage.png").string(), "-o", o, "--colors", _pairs},
                "garbage.png");
  expectFailure({(_dir / "in").string(), "-o", o, "--colors", _pairs}, "not a regular file");
  expectFailure(
      {_photo, "-o", o, "--target", (_dir / "in" / "none.png").string(), "--pairs", positions},
      "target image");
  expectFailure(
      {_photo, "-o", o, "--target", (_dir / "in" / "garbage.png").string(), "--pairs", positions},
      "garbage.png");
  // colors
  expectFailure({_photo, "-o", o, "--colors", (_dir / "in" / "none.csv").string()}, "none.csv");
  // A bad file per line: its name, its content and what the message must say.
  struct BadFile {
    const char *name, *content, *message;
  };
  for (const BadFile& bad : std::initializer_list<BadFile>{
           {"short.csv", "sr,sg,sb,tr,tg,tb\n1,2,3,4,5,6\n1,2,3,4,5\n", "short.csv:3:"},
           {"nan.csv", "1,2,3,4,5,6\n\n7,8,nan,1,2,3\n",
            "nan.csv:3: value 3 'nan' is not a finite number"},
           {"word.csv", "1,2,3,4,5,6\n1,2,x,4,5,6\n", "word.csv:2:"},
           {"range.csv", "# comment\n1,2,3,4,5,256\n", "range.csv:2: value 6 '256' is outside"},
           {"empty.csv", "sr,sg,sb,tr,tg,tb\n# nothing\n", "no correspondences"},
           {"header.csv", "r,g,b,x,y,z\n1,2,3,4,5,6\n", "header.csv:1: unknown header"},
           {"dup.csv", "1,2,3,4,5,6\n9,9,9,8,8,8\n1,2,3,4,5,6\n", "dup.csv:3: duplicates line 1"},
           {"conflict.csv", "1,2,3,4,5,6\n1,2,3,40,50,60\n",
            "conflict.csv:2: conflicts with line 1"},
           {"labL.csv", "sL,sa,sb,tL,ta,tb\n50,0,0,120,0,0\n",
            "labL.csv:2: value 4 '120' is outside the Lab lightness range"},
           {"labA.csv", "sL,sa,sb,tL,ta,tb\n50,-300,0,50,0,0\n",
            "labA.csv:2: value 2 '-300' is outside the Lab a/b range"},
           {"labNan.csv", "sL,sa,sb,tL,ta,tb\n50,0,0,50,nan,0\n",
            "labNan.csv:2: value 5 'nan' is not a finite number"},
       })
    expectFailure({_photo, "-o", o, "--colors", csv(bad.name, bad.content)}, bad.message);
  // pixel pairs
  for (const BadFile& bad : std::initializer_list<BadFile>{
           {"outside.csv", "10,10,10,10\n512,3,5,5\n",
            "outside.csv:2: source position (512, 3) lies outside the source image (512x512"},
           {"outsideT.csv", "10,10,10,900\n",
            "outsideT.csv:1: target position (10, 900) lies outside the target image"},
           {"neg.csv", "10,-1,10,10\n", "neg.csv:1: value 2 '-1' is not a pixel position"},
           {"frac.csv", "10,1.5,10,10\n", "frac.csv:1: value 2 '1.5' is not a pixel position"},
           {"three.csv", "10,1,10\n", "three.csv:1: expected 4"},
           {"pdup.csv", "1,2,3,4\n5,6,7,8\n1,2,3,4\n", "pdup.csv:3: duplicates line 1"},
           {"pconflict.csv", "1,2,3,4\n1,2,30,40\n", "pconflict.csv:2: conflicts with line 1"},
           {"pempty.csv", "sx,sy,tx,ty\n", "no pixel pairs"},
       })
    expectFailure({_photo, "-o", o, "--target", target, "--pairs", csv(bad.name, bad.content)},
                  bad.message);
  expectFailure({_photo, "-o", o, "--target", target, "--pairs", positions, "--window", "4"},
                "'--window'");
  expectFailure({_photo, "-o", o, "--target", target, "--pairs", positions, "--window", "0"},
                "'--window'");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--window", "5"}, "'--window' needs");
  expectFailure({_photo, "-o", o, "--pairs", positions}, "'--pairs' (pixel positions) needs");
  expectFailure({_photo, "-o", o, "--target", target}, "'--target' needs");
  // too few correspondences for the method
  expectFailure({_photo, "-o", o, "--kernel", "affine", "--colors",
                 csv("three.csv", "1,2,3,4,5,6\n90,20,30,80,20,30\n10,200,30,10,190,40\n")},
                "needs at least 4 correspondences, got 3");
  expectFailure({_photo, "-o", o, "--kernel", "affine", "--colors",
                 csv("gray.csv",
                     "10,10,10,12,12,12\n50,50,50,52,52,52\n90,90,90,95,95,95\n"
                     "200,200,200,190,190,190\n")},
                "coplanar");
  // options
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--kernel", "cubic"}, "'--kernel'");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--epsilon", "0"}, "'--epsilon'");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--epsilon", "-2"}, "'--epsilon'");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--epsilon", "1e400"}, "'--epsilon'");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--kernel", "affine", "--epsilon", "2"},
                "'--epsilon' applies to the RBF kernels");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--kernel", "affine", "--gpu"},
                "'--gpu' needs an RBF kernel");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--kernel", "affine", "--cluster", "2"},
                "'--cluster' applies to the RBF kernels");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--cluster", "-1"}, "'--cluster'");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--cluster", "nan"}, "'--cluster'");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--blend", "1.5"}, "'--blend'");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--blend", "half"}, "'--blend'");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--lut", "33"}, "'--lut'");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--lut-size", "1", "--apply-lut"},
                "'--lut-size'");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--lut-size", "17"}, "'--lut-size' needs");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--gpu=1"}, "takes no value");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--frobnicate"}, "unknown option");
  expectFailure({_photo, "-o", o}, "exactly one of");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--reference", _photo}, "exactly one of");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--target", target, "--pairs", positions},
                "exactly one of");
  expectFailure({_photo, "--colors", _pairs}, "no output");
  expectFailure({"-o", o, "--colors", _pairs}, "no source");
  expectFailure({_photo, _photo, "-o", o, "--colors", _pairs}, "more than one source");
  expectFailure({_photo, "-o", o, "--colors"}, "needs a value");
  expectFailure({_photo, "-o", o, "--colors", _pairs, "--mask", _photo}, "'--mask' needs");
  // reference
  expectFailure({_photo, "-o", o, "--reference", (_data / "coffee.png").string()}, "512x512");
  // outputs
  expectFailure({_photo, "-o", (_dir / "nofolder" / "x.png").string(), "--colors", _pairs},
                "does not exist");
  expectFailure({_photo, "-o", (_dir / "out").string(), "--colors", _pairs}, "cannot write output");
  expectFailure({_photo, "-o", out("x.mp4"), "--colors", _pairs}, "one image");
  expectFailure({_photo, "-o", out("x.txt"), "--colors", _pairs}, "unsupported output format");
  expectFailure(
      {_photo, "-o", o, "--colors", _pairs, "--lut", (_dir / "nofolder" / "l.cube").string()},
      "cannot write LUT");
  // A late failure (after parsing, before writing) leaves neither the image nor the LUT.
  expectFailure({_photo, "-o", o, "--kernel", "affine", "--colors",
                 (_dir / "in" / "gray.csv").string(), "--lut", out("d.cube")},
                "coplanar");
}

TEST_F(CamctlBalance, AnOutputThatIsAnInputIsRefusedAndTheInputKept) {
  const fs::path source = _dir / "out" / "source.png", link = _dir / "out" / "link.png";
  fs::copy_file(_photo, source);
  fs::create_symlink(source, link);
  const auto size = fs::file_size(source);
  for (const fs::path& output : {source, link}) {
    const Result result = run({source.string(), "-o", output.string(), "--colors", _pairs});
    EXPECT_EQ(result.status, 2) << result.err;
    EXPECT_NE(result.err.find("is the input"), std::string::npos) << result.err;
  }
  EXPECT_EQ(fs::file_size(source), size);
  EXPECT_EQ(listing(_dir / "out"), (std::vector<std::string>{"link.png", "source.png"}));
}
