// The marker card of media/marker (thesis ch. 5 §5): camctl-make-marker-card reproduces it
// byte for byte, card.json follows the shared contract, the AprilTag detector finds its tags in
// card.png exactly at corners_m, and the sampling positions are equidistant, on flat color
// (patches away from their edges, the photo away from features, §5.4) and away from tags.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "ArMediaTestSupport.h"
#include "RequiredTestData.h"
#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/color/DeltaE.h"

using namespace ar_media_test;

namespace {

const Card& committedCard() {
  static const Card card = readCard(committedCardJson());
  return card;
}

cv::Mat committedImageRgb() {
  cv::Mat bgr = cv::imread(committedCard().imagePath(), cv::IMREAD_COLOR);
  cv::Mat rgb;
  if (!bgr.empty()) cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

// The card pixel whose centre is the sample position (contract formula inverted).
cv::Point pixelOf(const Card& card, const Eigen::Vector2d& m) {
  const Eigen::Vector2d p = card.toPixel(m);
  return {static_cast<int>(std::lround(p.x() - 0.5)), static_cast<int>(std::lround(p.y() - 0.5))};
}

Eigen::Vector3d blockMean(const cv::Mat& rgb, cv::Point centre, int size) {
  const cv::Scalar mean =
      cv::mean(rgb(cv::Rect(centre.x - size / 2, centre.y - size / 2, size, size)));
  return {mean[0], mean[1], mean[2]};
}

}  // namespace

TEST(MarkerCard, ToolReproducesCommittedCardOnEveryRun) {
#ifndef CAMCTL_MAKE_MARKER_CARD
  CAMCTL_REQUIRE_TEST_DATA(false, "the tool camctl-make-marker-card",
                           "configure with -DCAMCTL_BUILD_TOOLS=ON");
#else
  TempFolder dir("ar-media-card");
  for (const char* run_ : {"first", "second"}) {
    const fs::path out = dir.path() / run_;
    const auto result = run(CAMCTL_MAKE_MARKER_CARD, {out.string()}, dir.path());
    ASSERT_EQ(result.status, 0) << result.err;
    for (const char* name : {"card.png", "card.json"}) {
      const std::string fresh = readFile(out / name);
      ASSERT_FALSE(fresh.empty()) << name;
      EXPECT_TRUE(fresh == readFile(sourceDir() / "media" / "marker" / name))
          << name << " differs from media/marker: rerun camctl-make-marker-card media/marker";
    }
    EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 2)
        << "only card.png and card.json, no temporary files";
  }
#endif
}

TEST(MarkerCard, JsonFollowsTheContract) {
  const nlohmann::json doc = nlohmann::json::parse(readFile(committedCardJson()));
  ASSERT_TRUE(doc.is_object());
  EXPECT_EQ(doc.at("format"), "camctl-marker-card");
  EXPECT_EQ(doc.at("version"), 1);
  EXPECT_EQ(doc.at("tag_family"), "tag36h11");
  EXPECT_EQ(doc.at("image"), "card.png");
  const Card& card = committedCard();
  EXPECT_NEAR(card.size().x(), 0.210, 1e-9);  // A5 landscape
  EXPECT_NEAR(card.size().y(), 0.148, 1e-9);
  EXPECT_EQ(card.pixelsPerMetre(), 5000.0);
  EXPECT_EQ(card.sampleWindow(), 7);
  const cv::Mat rgb = committedImageRgb();
  ASSERT_FALSE(rgb.empty()) << card.imagePath();
  EXPECT_EQ(rgb.cols, std::lround(card.size().x() * card.pixelsPerMetre()));
  EXPECT_EQ(rgb.rows, std::lround(card.size().y() * card.pixelsPerMetre()));
  EXPECT_LE(fs::file_size(card.imagePath()), 1u << 20) << "card.png should stay small";
  ASSERT_EQ(card.tags().size(), 2u);
  std::set<int> ids;
  for (const Card::Tag& tag : card.tags()) {
    ids.insert(tag.id);
    EXPECT_NEAR(tag.size, 0.04, 1e-9);
    // A square of side size_m, corners counter-clockwise in the card frame (y up).
    for (int c = 0; c < 4; ++c) {
      EXPECT_NEAR((tag.corners[(c + 1) % 4] - tag.corners[c]).norm(), tag.size, 1e-9);
    }
    const Eigen::Vector2d a = tag.corners[1] - tag.corners[0], b = tag.corners[2] - tag.corners[1];
    EXPECT_GT(a.x() * b.y() - a.y() * b.x(), 0.0);
  }
  EXPECT_EQ(ids.size(), card.tags().size());
  ASSERT_GE(card.samples().size(), 100u);
  for (std::size_t i = 0; i < card.samples().size(); ++i) {
    EXPECT_EQ(card.samples()[i].id, static_cast<int>(i));
    EXPECT_TRUE(card.samples()[i].region == "patch" || card.samples()[i].region == "photo");
    EXPECT_TRUE(card.samples()[i].srgb.minCoeff() >= 0.0 &&
                card.samples()[i].srgb.maxCoeff() <= 255.0);
  }
}

TEST(MarkerCard, TheDetectorFindsTheTagsAtCornersM) {
  const Card& card = committedCard();
  cv::Mat gray = cv::imread(card.imagePath(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(gray.empty());
  const std::vector<camctl::ar::TagDetection> detections = detectTags(card, gray);
  ASSERT_EQ(detections.size(), card.tags().size());
  for (const Card::Tag& tag : card.tags()) {
    const auto found =
        std::find_if(detections.begin(), detections.end(),
                     [&](const camctl::ar::TagDetection& d) { return d.id == tag.id; });
    ASSERT_NE(found, detections.end()) << "tag " << tag.id;
    for (int c = 0; c < 4; ++c) {
      // card.json's pixels span [i, i + 1]; the detector's are centred on i.
      const Eigen::Vector2d expected = card.toPixel(tag.corners[c]) -
                                       Eigen::Vector2d::Constant(camctl::ar::kApriltagPixelOffset);
      EXPECT_LT((found->corners[c] - expected).norm(), 1.0)
          << "tag " << tag.id << " corner " << c << ": detected (" << found->corners[c].transpose()
          << "), card.json (" << expected.transpose() << ")";
    }
  }
}

TEST(MarkerCard, SamplesAreEquidistantInsideTheCardAndAwayFromTags) {
  const Card& card = committedCard();
  const cv::Mat rgb = committedImageRgb();
  ASSERT_FALSE(rgb.empty());
  std::vector<int> us, vs;
  for (const Card::Sample& s : card.samples()) {
    const cv::Point p = pixelOf(card, s.position);
    us.push_back(p.x);
    vs.push_back(p.y);
    // Inside the card with the whole window.
    const int half = card.sampleWindow() / 2;
    ASSERT_TRUE(p.x - half >= 0 && p.y - half >= 0 && p.x + half < rgb.cols &&
                p.y + half < rgb.rows)
        << "sample " << s.id;
    // Away from every tag: more than 5 mm (the quiet zone) from its black border.
    for (const Card::Tag& tag : card.tags()) {
      Eigen::Vector2d lo = tag.corners[0], hi = tag.corners[0];
      for (const auto& c : tag.corners) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
      const Eigen::Vector2d outside =
          (lo - s.position).cwiseMax(s.position - hi).cwiseMax(Eigen::Vector2d::Zero());
      EXPECT_GT(outside.norm(), 0.005) << "sample " << s.id << " near tag " << tag.id;
    }
    // The reference color is the card's 7 × 7 mean there.
    const Eigen::Vector3d mean = blockMean(rgb, p, card.sampleWindow());
    EXPECT_LT((mean - s.srgb).cwiseAbs().maxCoeff(), 0.001 + 1e-9) << "sample " << s.id;
  }
  // Equidistant: every position on one square grid.
  std::vector<int> du, dv;
  for (std::size_t i = 1; i < us.size(); ++i) {
    if (us[i] != us[0]) du.push_back(std::abs(us[i] - us[0]));
    if (vs[i] != vs[0]) dv.push_back(std::abs(vs[i] - vs[0]));
  }
  const int pitchU = std::accumulate(du.begin(), du.end(), 0, std::gcd<int, int>);
  const int pitchV = std::accumulate(dv.begin(), dv.end(), 0, std::gcd<int, int>);
  EXPECT_EQ(pitchU, pitchV);
  EXPECT_GE(pitchU, 20) << "a sparse grid, as §5.4";
}

TEST(MarkerCard, SamplesSitOnFlatColorAwayFromEdgesAndFeatures) {
  const Card& card = committedCard();
  const cv::Mat rgb = committedImageRgb();
  ASSERT_FALSE(rgb.empty());
  std::size_t patches = 0, photos = 0;
  for (const Card::Sample& s : card.samples()) {
    const cv::Point p = pixelOf(card, s.position);
    if (s.region == "patch") {
      ++patches;
      // ≥ 2 mm of the same patch all round: a small pose error stays on the patch.
      cv::Mat block = rgb(cv::Rect(p.x - 10, p.y - 10, 21, 21)).reshape(1);
      double lo = 0, hi = 0;
      cv::minMaxLoc(block, &lo, &hi);
      cv::Scalar mean = cv::mean(rgb(cv::Rect(p.x - 10, p.y - 10, 21, 21)));
      cv::Scalar dev;
      cv::meanStdDev(rgb(cv::Rect(p.x - 10, p.y - 10, 21, 21)), mean, dev);
      EXPECT_EQ(dev[0] + dev[1] + dev[2], 0.0) << "patch sample " << s.id << " near an edge";
    } else {
      ++photos;
      // Moving the window by up to 6 px (1.2 mm) changes the color by little (no feature).
      const Eigen::Vector3d centre = camctl::srgbToLab(blockMean(rgb, p, 7) / 255.0);
      for (int dy = -6; dy <= 6; dy += 3) {
        for (int dx = -6; dx <= 6; dx += 3) {
          const Eigen::Vector3d moved =
              camctl::srgbToLab(blockMean(rgb, p + cv::Point(dx, dy), 7) / 255.0);
          EXPECT_LT(camctl::deltaE76(moved, centre), 10.0)
              << "photo sample " << s.id << " near a feature (shift " << dx << "," << dy << ")";
        }
      }
    }
  }
  EXPECT_GE(patches, 80u);
  EXPECT_GE(photos, 30u);
}

TEST(MarkerCard, BadInputIsOneLineAndExit2WithNoFileLeft) {
#ifndef CAMCTL_MAKE_MARKER_CARD
  CAMCTL_REQUIRE_TEST_DATA(false, "the tool camctl-make-marker-card",
                           "configure with -DCAMCTL_BUILD_TOOLS=ON");
#else
  TempFolder dir("ar-media-card-bad");
  const fs::path out = dir.path() / "out";
  struct Case {
    std::vector<std::string> args;
    std::string mentions;
  };
  const fs::path notADir = dir.path() / "file";
  std::ofstream(notADir) << "x";
  const std::vector<Case> cases = {
      {{out.string(), "--photo", (dir.path() / "missing.png").string()}, "missing.png"},
      {{out.string(), "--chart", (dir.path() / "missing.cie").string()}, "missing.cie"},
      {{(notADir / "sub").string()}, "sub"},
      {{out.string(), "--frobnicate"}, "--frobnicate"},
      {{}, "OUTDIR"},
  };
  for (const Case& c : cases) {
    const auto result = run(CAMCTL_MAKE_MARKER_CARD, c.args, dir.path());
    const std::string args = testing::PrintToString(c.args);
    EXPECT_EQ(result.status, 2) << args;
    EXPECT_EQ(lineCount(result.err), 1u) << args << ": " << result.err;
    EXPECT_NE(result.err.find(c.mentions), std::string::npos) << result.err;
    EXPECT_FALSE(fs::exists(out / "card.png")) << args;
    EXPECT_FALSE(fs::exists(out / "card.json")) << args;
  }
#endif
}
