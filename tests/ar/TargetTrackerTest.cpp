// TargetTracker on exactly known views of a real photograph (python3-skimage's coffee.png as
// a planar target, warped by the true homography, SyntheticCardView.h): ORB and AKAZE find
// it, KLT follows it, the corners and the pose match the truth, another photograph and a
// plain frame are never taken for it, and a target without texture is refused by name.
// Also: ArPipeline runs on it through PoseSource as on the card.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "RequiredTestData.h"
#include "SkimageData.h"
#include "SyntheticCardView.h"
#include "camctl/Error.h"
#include "camctl/ar/ArPipeline.h"
#include "camctl/ar/TargetTracker.h"
#include "common/PlanarTarget.h"
#include "common/ToyModel.h"

namespace fs = std::filesystem;
using camctl::ar::FeatureType;
using camctl::ar::MarkerPose;
using camctl::ar::TargetTracker;
using camctl::ar::TargetTrackerSettings;
using camctl::common::CameraIntrinsics;
using camctl::common::MarkerCard;
using camctl::common::PlanarTarget;

namespace {

constexpr int kWidth = 640, kHeight = 480;

// A slow hand-held sequence over the target.
MarkerPose sequencePose(int frame) {
  return camctl_test::viewPose(0.30 + 0.003 * frame, 15.0 + 0.8 * frame, -4.0 + 1.5 * frame,
                               Eigen::Vector2d(0.001 * frame, -0.0005 * frame));
}

double cornerError(const MarkerCard& target, const MarkerPose& truth, const MarkerPose& found,
                   const CameraIntrinsics& k) {
  const auto want = camctl::ar::cardCorners(target, truth, k);
  const auto got = camctl::ar::cardCorners(target, found, k);
  double worst = 0.0;
  for (int i = 0; i < 4; ++i) worst = std::max(worst, (want[i] - got[i]).norm());
  return worst;
}

cv::Mat gray(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

class TargetTrackerTest : public ::testing::TestWithParam<FeatureType> {
 protected:
  void SetUp() override {
    _data = camctl_test::skimageData();
    CAMCTL_REQUIRE_TEST_DATA(!_data.empty(), "python3-skimage's CC0 photographs",
                             camctl_test::kSkimageProvider);
    _target = PlanarTarget::load((_data / "coffee.png").string(), 0.21);
    _k = CameraIntrinsics::fromVerticalFov(50.0, kWidth, kHeight);
    _settings.features = GetParam();
  }
  fs::path _data;
  MarkerCard _target;
  CameraIntrinsics _k;
  TargetTrackerSettings _settings;
};

TEST_P(TargetTrackerTest, FindsAndFollowsTheTargetAtItsTruePose) {
  TargetTracker tracker(_target, _settings);
  EXPECT_GE(tracker.targetFeatures(), _settings.minTargetFeatures);
  int tracked = 0;
  for (int f = 0; f < 12; ++f) {
    const MarkerPose truth = sequencePose(f);
    const cv::Mat frame = camctl_test::renderCardView(_target, _k, truth);
    ASSERT_FALSE(frame.empty());
    const auto pose = tracker.locate(gray(frame), _k);
    ASSERT_TRUE(pose.has_value()) << "frame " << f;
    tracked += !tracker.lastDetected();
    EXPECT_LT(cornerError(_target, truth, *pose, _k), 1.5) << "frame " << f;
    EXPECT_LT((pose->translation - truth.translation).norm(), 0.01) << "frame " << f;
    const auto stats = tracker.lastStats();
    EXPECT_GE(stats.inliers, _settings.minInliers);
    EXPECT_GT(stats.confidence, 0.0);
    EXPECT_LE(stats.confidence, 1.0);
  }
  EXPECT_EQ(tracker.lastStats().inliers > 0, true);
  EXPECT_GE(tracked, 6) << "KLT should carry most frames between re-detections";
}

TEST_P(TargetTrackerTest, NeverReportsATargetThatIsNotThere) {
  TargetTracker tracker(_target, _settings);
  // Another photograph at the same poses, and a plain frame: never detected.
  const MarkerCard other = PlanarTarget::load((_data / "chelsea.png").string(), 0.21);
  for (int f = 0; f < 6; ++f) {
    const cv::Mat frame = camctl_test::renderCardView(other, _k, sequencePose(f));
    EXPECT_FALSE(tracker.locate(gray(frame), _k).has_value()) << "frame " << f;
    EXPECT_EQ(tracker.lastStats().confidence, 0.0);
  }
  const cv::Mat plain(kHeight, kWidth, CV_8UC1, cv::Scalar(120));
  EXPECT_FALSE(tracker.locate(plain, _k).has_value());
  // Found, then gone: tracking does not hold on to it.
  ASSERT_TRUE(tracker.locate(gray(camctl_test::renderCardView(_target, _k, sequencePose(0))), _k));
  EXPECT_FALSE(tracker.locate(plain, _k).has_value());
}

TEST_P(TargetTrackerTest, ATargetWithoutTextureIsRefusedByName) {
  const fs::path file = fs::temp_directory_path() / "camctl_plain_target.png";
  ASSERT_TRUE(cv::imwrite(file.string(), cv::Mat(300, 400, CV_8UC3, cv::Scalar(40, 120, 200))));
  const MarkerCard plain = PlanarTarget::load(file.string(), 0.2);
  try {
    TargetTracker tracker(plain, _settings);
    FAIL() << "a textureless target was accepted";
  } catch (const camctl::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("target image '" + file.string() + "': only 0 "), std::string::npos)
        << what;
    EXPECT_NE(what.find("too small or without texture"), std::string::npos) << what;
  }
  fs::remove(file);
}

INSTANTIATE_TEST_SUITE_P(Features, TargetTrackerTest,
                         ::testing::Values(FeatureType::Orb, FeatureType::Akaze),
                         [](const auto& info) { return camctl::ar::featureName(info.param); });

TEST(TargetPipeline, ArPipelineRunsOnATargetThroughPoseSource) {
  const fs::path data = camctl_test::skimageData();
  CAMCTL_REQUIRE_TEST_DATA(!data.empty(), "python3-skimage's CC0 photographs",
                           camctl_test::kSkimageProvider);
  const MarkerCard target = PlanarTarget::load((data / "coffee.png").string(), 0.21);
  const CameraIntrinsics k = CameraIntrinsics::fromVerticalFov(50.0, 320, 240);
  osg::ref_ptr<osg::MatrixTransform> model = new osg::MatrixTransform;
  model->addChild(camctl::common::makeToyModel());
  camctl::ar::ArPipeline pipeline(target, std::make_unique<TargetTracker>(target), model.get(), k,
                                  camctl::ar::ArPipelineSettings{});
  cv::Mat output;
  for (int f = 0; f < 3; ++f) {
    const MarkerPose truth = sequencePose(f);
    const auto report = pipeline.process(camctl_test::renderCardView(target, k, truth), output);
    ASSERT_TRUE(report.detected) << f;
    EXPECT_TRUE(report.objectVisible);
    EXPECT_EQ(report.tags, 0);
    EXPECT_GE(report.pose.inliers, 15);
    const auto want = camctl::ar::cardCorners(target, truth, k);
    for (int c = 0; c < 4; ++c) EXPECT_LT((report.corners[c] - want[c]).norm(), 1.5) << f << c;
    // The target's samples are observed and become references.
    EXPECT_GE(report.tracking.observed, target.samples().size() / 2);
  }
  EXPECT_GT(pipeline.tracker().correspondences().size(), 20u);
}

}  // namespace
