// MarkerDetector as camctl-ar drives it frame after frame at 1080p (issue 19 part 4): the
// decimation follows the frame width without moving the corners, the region of interest
// around the last pose still finds a card entering the frame, and a full-frame search comes
// back regularly. Frames: exactly known views of the real card and a real video frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include <opencv2/imgproc.hpp>

#include "SyntheticCardView.h"
#include "camctl/Error.h"
#include "camctl/ar/MarkerDetector.h"
#include "common/CameraIntrinsics.h"
#include "common/MarkerCard.h"
#include "common/VideoFileReader.h"

using camctl::ar::MarkerDetector;
using camctl::ar::MarkerDetectorSettings;
using camctl::ar::MarkerPose;
using camctl::ar::TagDetection;
using camctl::common::CameraIntrinsics;
using camctl::common::MarkerCard;

namespace {

cv::Mat grayOf(const cv::Mat& bgr) {
  cv::Mat gray;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

std::map<int, TagDetection> byId(const std::vector<TagDetection>& detections) {
  std::map<int, TagDetection> tags;
  for (const TagDetection& d : detections) tags[d.id] = d;
  return tags;
}

// The largest corner distance between the tags both lists hold (and how many they share).
std::pair<double, int> cornerDistance(const std::vector<TagDetection>& a,
                                      const std::vector<TagDetection>& b) {
  const std::map<int, TagDetection> other = byId(b);
  double worst = 0.0;
  int shared = 0;
  for (const TagDetection& d : a) {
    const auto it = other.find(d.id);
    if (it == other.end()) continue;
    ++shared;
    for (int c = 0; c < 4; ++c)
      worst = std::max(worst, (d.corners[c] - it->second.corners[c]).norm());
  }
  return {worst, shared};
}

// Whether the tag's corners at `pose` all lie `margin` pixels inside the frame.
bool tagInside(const camctl::common::MarkerTag& tag, const MarkerPose& pose,
               const CameraIntrinsics& k, double margin) {
  for (const Eigen::Vector2d& corner : tag.corners) {
    const auto p = pose.project(k, Eigen::Vector3d(corner.x(), corner.y(), 0.0));
    if (!p || p->x() < margin || p->y() < margin || p->x() > k.width - 1 - margin ||
        p->y() > k.height - 1 - margin)
      return false;
  }
  return true;
}

}  // namespace

TEST(MarkerDetectorTracking, DecimationFollowsTheFrameWidth) {
  const MarkerCard card = MarkerCard::load(camctl_test::cardJson());
  const MarkerDetector automatic(card);
  EXPECT_EQ(automatic.decimationFor(320), 1.0f);
  EXPECT_EQ(automatic.decimationFor(640), 1.0f);
  EXPECT_EQ(automatic.decimationFor(1280), 2.0f);
  EXPECT_EQ(automatic.decimationFor(1920), 3.0f);
  EXPECT_EQ(automatic.decimationFor(3840), 6.0f);
  EXPECT_EQ(automatic.decimationFor(20000), 8.0f);
  const MarkerDetector fixed(card, {.decimate = 1.5f});
  EXPECT_EQ(fixed.decimationFor(1920), 1.5f);
  // Bad settings name what is wrong.
  for (const float decimate : {0.5f, -1.0f, 9.0f})
    EXPECT_THROW(MarkerDetector(card, {.decimate = decimate}), camctl::Error) << decimate;
  EXPECT_THROW(MarkerDetector(card, {.detectWidth = 10}), camctl::Error);
  EXPECT_THROW(MarkerDetector(card, {.fullFrameInterval = 0}), camctl::Error);
}

TEST(MarkerDetectorTracking, DecimatedCornersAt1080pStayWithinAPixelOfFullResolution) {
  const MarkerCard card = MarkerCard::load(camctl_test::cardJson());
  const CameraIntrinsics k = CameraIntrinsics::fromVerticalFov(40.0, 1920, 1080);
  MarkerDetector decimated(card, {.regionOfInterest = false});  // 3 at 1920 px
  MarkerDetector full(card, {.decimate = 1.0f, .regionOfInterest = false});
  ASSERT_EQ(decimated.decimationFor(k.width), 3.0f);
  // Exactly known views, near and far (a tag about 45 px wide at 1.3 m), against the truth.
  struct View {
    double distance, tilt, turn;
  };
  for (const View& v : {View{0.35, 0.0, 0.0}, View{0.6, 35.0, 20.0}, View{1.3, -25.0, -10.0}}) {
    SCOPED_TRACE(v.distance);
    const MarkerPose truth = camctl_test::viewPose(v.distance, v.tilt, v.turn);
    const cv::Mat gray = grayOf(camctl_test::renderCardView(card, k, truth));
    const auto tags = decimated.detect(gray);
    ASSERT_EQ(tags.size(), card.tags().size());
    const auto [worst, shared] = cornerDistance(tags, full.detect(gray));
    EXPECT_EQ(shared, int(card.tags().size()));
    EXPECT_LT(worst, 1.0);
    for (const TagDetection& d : tags) {
      const camctl::common::MarkerTag* tag = card.findTag(d.id);
      ASSERT_NE(tag, nullptr);
      for (int c = 0; c < 4; ++c) {
        const auto p =
            truth.project(k, Eigen::Vector3d(tag->corners[c].x(), tag->corners[c].y(), 0));
        EXPECT_LT((d.corners[c] - *p).norm(), 1.0) << "tag " << d.id << " corner " << c;
      }
    }
  }
  // A real video frame (the committed sample clip: camera noise, JPEG, blur) scaled to 1080p.
  camctl::common::VideoFileReader reader(std::string(CAMCTL_SOURCE_DIR) +
                                         "/media/sample_video/sample.mp4");
  camctl::common::VideoFrame frame;
  ASSERT_TRUE(reader.read(frame));
  cv::Mat large;
  cv::resize(frame.bgr, large, cv::Size(1920, 1080), 0, 0, cv::INTER_CUBIC);
  const cv::Mat gray = grayOf(large);
  const auto tags = decimated.detect(gray);
  ASSERT_FALSE(tags.empty());
  const auto [worst, shared] = cornerDistance(tags, full.detect(gray));
  EXPECT_EQ(shared, int(tags.size()));
  EXPECT_LT(worst, 1.0);
}

TEST(MarkerDetectorTracking, FindsATagEnteringTheFrameOutsideTheLastTagsRegion) {
  // The card slides in from the right at 1080p: first only its left tag (id 0) is in view,
  // then the right one (id 1) enters, far outside the region around tag 0 alone. The region
  // covers the whole card at its last pose, so tag 1 is found as soon as it is inside.
  const MarkerCard card = MarkerCard::load(camctl_test::cardJson());
  const CameraIntrinsics k = CameraIntrinsics::fromVerticalFov(50.0, 1920, 1080);
  const camctl::common::MarkerTag* right = card.findTag(1);
  ASSERT_NE(right, nullptr);
  // The region alone decides (no full-frame search), and it never grows to the whole frame.
  MarkerDetector detector(card, {.roiMargin = 0.3, .fullFrameInterval = 1000});
  int roiSearches = 0, rightInside = 0;
  for (int step = 0; step <= 12; ++step) {
    SCOPED_TRACE(step);
    const MarkerPose pose = camctl_test::viewPose(0.3, 5.0, 0.0, {-0.23 + 0.02 * step, 0.0});
    const cv::Mat gray = grayOf(camctl_test::renderCardView(card, k, pose));
    const std::optional<MarkerPose> found = detector.locate(gray, k);
    ASSERT_TRUE(found.has_value());  // tag 0 is always in view
    roiSearches += detector.lastSearchUsedRoi();
    if (step == 0) {
      EXPECT_EQ(found->tags, 1) << "tag 1 is outside the first frame";
    }
    if (tagInside(*right, pose, k, 8.0)) {
      ++rightInside;
      EXPECT_EQ(found->tags, 2) << "tag 1 lies inside the frame";
    }
  }
  EXPECT_GT(rightInside, 3);
  EXPECT_EQ(roiSearches, 12);  // every frame after the first was searched in the region
}

TEST(MarkerDetectorTracking, SearchesTheWholeFrameEveryIntervalAndOnLoss) {
  const MarkerCard card = MarkerCard::load(camctl_test::cardJson());
  const CameraIntrinsics k = CameraIntrinsics::fromVerticalFov(50.0, 1280, 720);
  MarkerDetector detector(card, {.fullFrameInterval = 4});
  const cv::Mat gray = grayOf(camctl_test::renderCardView(
      card, k, camctl_test::viewPose(0.7, 10.0, 5.0, Eigen::Vector2d(0.05, 0.03))));
  std::vector<bool> usedRoi;
  for (int i = 0; i < 11; ++i) {
    ASSERT_TRUE(detector.locate(gray, k).has_value());
    usedRoi.push_back(detector.lastSearchUsedRoi());
  }
  // Frame 0 in full, then four in the region, one in full, and so on.
  const std::vector<bool> expected = {false, true, true, true, true, false,
                                      true,  true, true, true, false};
  EXPECT_EQ(usedRoi, expected);
  // Lost: the next search covers the whole frame.
  const cv::Mat empty(k.height, k.width, CV_8UC1, cv::Scalar(128));
  EXPECT_FALSE(detector.locate(empty, k).has_value());
  ASSERT_TRUE(detector.locate(gray, k).has_value());
  EXPECT_FALSE(detector.lastSearchUsedRoi());
}
