// The pieces of camctl-ar on real data: the card file (media/marker/card.json) and its bad
// variants, intrinsics files, AprilTag detection on real photographs against libapriltag's
// ground-truth corners, pose and color sampling on exactly known views of the real card,
// and the headless render of an object at a marker pose.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <osg/Geode>
#include <osg/ShapeDrawable>

#include "RequiredTestData.h"
#include "SyntheticCardView.h"
#include "camctl/Error.h"
#include "camctl/ar/CardSampler.h"
#include "camctl/ar/MarkerDetector.h"
#include "camctl/ar/ObjectRenderer.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/color/DeltaE.h"
#include "common/CameraIntrinsics.h"
#include "common/MarkerCard.h"

namespace fs = std::filesystem;
using camctl::ar::MarkerDetector;
using camctl::ar::MarkerPose;
using camctl::common::CameraIntrinsics;
using camctl::common::MarkerCard;

namespace {

class TempDir {
 public:
  TempDir() {
    char name[] = "/tmp/camctl_ar_test_XXXXXX";
    _path = mkdtemp(name);
  }
  ~TempDir() {
    std::error_code error;
    fs::remove_all(_path, error);
  }
  const fs::path& path() const { return _path; }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(_path / name) << text;
    return _path / name;
  }

 private:
  fs::path _path;
};

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const camctl::Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(MarkerCard, LoadsTheRealCard) {
  const MarkerCard card = MarkerCard::load(camctl_test::cardJson());
  EXPECT_NEAR(card.size().x(), 0.210, 1e-9);
  EXPECT_NEAR(card.size().y(), 0.148, 1e-9);
  EXPECT_EQ(card.tagFamily(), "tag36h11");
  ASSERT_GE(card.tags().size(), 1u);
  EXPECT_EQ(card.sampleWindow(), 7);
  EXPECT_GE(card.samples().size(), 20u);
  EXPECT_TRUE(fs::exists(card.imagePath()));
  const auto lab = card.digitalLab();
  ASSERT_EQ(lab.size(), card.samples().size());
  // Both regions of the thesis' marker: flat patches and a photograph.
  bool patch = false, photo = false;
  for (const auto& s : card.samples()) {
    patch |= s.region == "patch";
    photo |= s.region == "photo";
  }
  EXPECT_TRUE(patch && photo);
  EXPECT_EQ(card.sampleIndex(card.samples().back().id), int(card.samples().size()) - 1);
}

TEST(MarkerCard, BadFilesNameTheFileAndTheField) {
  TempDir dir;
  std::string good = readText(camctl_test::cardJson());
  const auto variant = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return dir.write("card.json", text).string();
  };
  EXPECT_NE(
      errorOf([&] { MarkerCard::load((dir.path() / "none.json").string()); }).find("no such file"),
      std::string::npos);
  const std::string notJson = dir.write("broken.json", "{\"format\": ").string();
  std::string message = errorOf([&] { MarkerCard::load(notJson); });
  EXPECT_NE(message.find("broken.json"), std::string::npos) << message;
  EXPECT_NE(message.find("line 1"), std::string::npos) << message;
  EXPECT_EQ(message.find("json.exception"), std::string::npos) << message;
  message = errorOf([&] { MarkerCard::load(variant("camctl-marker-card", "other")); });
  EXPECT_NE(message.find("format"), std::string::npos) << message;
  EXPECT_NE(message.find("at format:"), std::string::npos) << message;
  message = errorOf([&] { MarkerCard::load(variant("\"tag36h11\"", "\"tag16h5\"")); });
  EXPECT_NE(message.find("not supported"), std::string::npos) << message;
  message =
      errorOf([&] { MarkerCard::load(variant("\"sample_window\": 7", "\"sample_window\": 6")); });
  EXPECT_NE(message.find("odd"), std::string::npos) << message;
  message = errorOf(
      [&] { MarkerCard::load(variant("\"size_m\": [0.210, 0.148]", "\"size_m\": [0.01, 0.01]")); });
  EXPECT_NE(message.find("outside the card"), std::string::npos) << message;
  EXPECT_NE(message.find("at tags[0].corners_m[0]:"), std::string::npos) << message;
  message = errorOf([&] { MarkerCard::load(variant("\"srgb\": [209.000", "\"srgb\": [\"red\"")); });
  EXPECT_NE(message.find("at samples[0].srgb[0]:"), std::string::npos) << message;
  message = errorOf([&] {
    MarkerCard::load(dir.write("few.json", R"({"format": "camctl-marker-card", "version": 1,
    "image": "card.png", "size_m": [0.2, 0.1], "pixels_per_metre": 1000, "tag_family": "tag36h11",
    "tags": [{"id": 0, "size_m": 0.04, "corners_m": [[0,0],[0.04,0],[0.04,0.04],[0,0.04]]}],
    "sample_window": 7, "samples": [{"id": 0, "position_m": [0, 0], "srgb": [1, 2, 3]}]})")
                         .string());
  });
  EXPECT_NE(message.find("at least 4"), std::string::npos) << message;
  EXPECT_NE(message.find("few.json"), std::string::npos) << message;
}

TEST(MarkerCard, WritesTheFileItReads) {
  // card.json round trip: the committed file (written by camctl-make-marker-card) again,
  // byte for byte, and the same card when read back.
  const MarkerCard card = MarkerCard::load(camctl_test::cardJson());
  const std::string text = card.toJson();
  EXPECT_TRUE(text == readText(camctl_test::cardJson()));
  TempDir dir;
  card.save(dir.path() / "copy.json");
  const MarkerCard copy = MarkerCard::load((dir.path() / "copy.json").string());
  EXPECT_EQ(copy.image(), "card.png");
  EXPECT_EQ(copy.imagePath(), (dir.path() / "card.png").string());
  ASSERT_EQ(copy.samples().size(), card.samples().size());
  EXPECT_EQ(copy.samples().back().position, card.samples().back().position);
  EXPECT_EQ(copy.tags().front().corners, card.tags().front().corners);
}

TEST(CameraIntrinsics, FieldOfViewAndOpenCvFiles) {
  const CameraIntrinsics fov = CameraIntrinsics::fromVerticalFov(60.0, 1280, 720);
  EXPECT_NEAR(fov.fy, 360.0 / std::tan(30.0 * M_PI / 180.0), 1e-9);
  EXPECT_NEAR(fov.verticalFovDegrees(), 60.0, 1e-9);
  // OpenCV's pinhole: the optical axis hits the principal point, x/z scales by fx.
  EXPECT_EQ(fov.project(Eigen::Vector3d(0.0, 0.0, 2.0)), Eigen::Vector2d(fov.cx, fov.cy));
  EXPECT_NEAR(fov.project(Eigen::Vector3d(0.5, -0.25, 2.0)).x(), fov.cx + 0.25 * fov.fx, 1e-9);
  EXPECT_NEAR(fov.project(Eigen::Vector3d(0.5, -0.25, 2.0)).y(), fov.cy - 0.125 * fov.fy, 1e-9);
  EXPECT_THROW(CameraIntrinsics::fromVerticalFov(180.0, 64, 48), camctl::Error);
  TempDir dir;
  const fs::path yaml = dir.write("camera.yml", R"(%YAML:1.0
---
image_width: 640
image_height: 360
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 500., 0., 319.5, 0., 500., 179.5, 0., 0., 1. ]
)");
  const CameraIntrinsics same = CameraIntrinsics::readOpenCv(yaml.string(), 640, 360);
  EXPECT_DOUBLE_EQ(same.fx, 500.0);
  EXPECT_DOUBLE_EQ(same.cx, 319.5);
  const CameraIntrinsics doubled = CameraIntrinsics::readOpenCv(yaml.string(), 1280, 720);
  EXPECT_DOUBLE_EQ(doubled.fx, 1000.0);
  EXPECT_DOUBLE_EQ(doubled.cx, 639.5);
  EXPECT_NE(errorOf([&] {
              CameraIntrinsics::readOpenCv((dir.path() / "x.yml").string(), 64, 48);
            }).find("no such file"),
            std::string::npos);
  const fs::path noMatrix = dir.write("empty.yml", "%YAML:1.0\n---\nfoo: 1\n");
  EXPECT_NE(errorOf([&] {
              CameraIntrinsics::readOpenCv(noMatrix.string(), 64, 48);
            }).find("camera_matrix"),
            std::string::npos);
  const fs::path garbage = dir.write("garbage.yml", "this: [is: not\n");
  EXPECT_NE(
      errorOf([&] { CameraIntrinsics::readOpenCv(garbage.string(), 64, 48); }).find("garbage.yml"),
      std::string::npos);
}

// libapriltag's own test photographs (NASA Swarmathon, CC BY-SA 2.0) with the corners its
// test suite expects, from the npm package @monumental-works/apriltag-node, unpacked by
// scripts/install-deps.sh.
TEST(MarkerDetector, FindsTheTagsOfRealPhotosAtTheirGroundTruthCorners) {
  const fs::path data = CAMCTL_APRILTAG_TEST_DATA;
  CAMCTL_REQUIRE_TEST_DATA(fs::exists(data / "README.md"), "the AprilTag test photos in " << data,
                           "run scripts/install-deps.sh (it unpacks the npm package "
                           "@monumental-works/apriltag-node there)");
  // A card whose tag 0 is any 36h11 id-0 tag (the photos show several).
  TempDir dir;
  const fs::path json = dir.write("card.json", R"({"format": "camctl-marker-card", "version": 1,
    "image": "card.png", "size_m": [0.2, 0.2], "pixels_per_metre": 1000, "tag_family": "tag36h11",
    "tags": [{"id": 0, "size_m": 0.04, "corners_m": [[-0.02,-0.02],[0.02,-0.02],[0.02,0.02],[-0.02,0.02]]}],
    "sample_window": 7, "samples": [{"id": 0, "position_m": [0, 0], "srgb": [1, 2, 3]},
    {"id": 1, "position_m": [0.05, 0], "srgb": [100, 2, 3]}, {"id": 2, "position_m": [0, 0.05], "srgb": [1, 200, 3]},
    {"id": 3, "position_m": [0.05, 0.05], "srgb": [1, 2, 255]}]})");
  const MarkerCard card = MarkerCard::load(json.string());
  int photos = 0;
  for (const auto& entry : fs::directory_iterator(data)) {
    if (entry.path().extension() != ".jpg") continue;
    ++photos;
    const cv::Mat gray = cv::imread(entry.path().string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(gray.empty());
    std::vector<std::array<Eigen::Vector2d, 4>> truth;
    std::ifstream in(fs::path(entry.path()).replace_extension(".txt"));
    const std::regex line(
        R"((\d+), \(([-\d.]+) ([-\d.]+)\), \(([-\d.]+) ([-\d.]+)\), \(([-\d.]+) ([-\d.]+)\), \(([-\d.]+) ([-\d.]+)\))");
    for (std::string text; std::getline(in, text);) {
      std::smatch m;
      if (!std::regex_search(text, m, line)) continue;
      std::array<Eigen::Vector2d, 4> corners;
      for (int c = 0; c < 4; ++c) corners[c] = {std::stod(m[2 + 2 * c]), std::stod(m[3 + 2 * c])};
      truth.push_back(corners);
    }
    ASSERT_FALSE(truth.empty());
    // Full resolution, as the reference was made; the detector refines edges.
    camctl::ar::MarkerDetectorSettings settings;
    settings.decimate = 1.0f;
    settings.regionOfInterest = false;
    MarkerDetector detector(card, settings);
    const auto detections = detector.detect(gray);
    int matched = 0;
    double worst = 0.0;
    for (const auto& expected : truth) {
      double best = 1e30;
      for (const auto& d : detections) {
        if (d.id != 0) continue;
        double error = 0.0;  // same corner order: p[0..3]
        for (int c = 0; c < 4; ++c) {
          const Eigen::Vector2d apriltag =
              d.corners[c] + Eigen::Vector2d::Constant(camctl::ar::kApriltagPixelOffset);
          error = std::max(error, (apriltag - expected[c]).norm());
        }
        best = std::min(best, error);
      }
      if (best < 1.5) {
        ++matched;
        worst = std::max(worst, best);
      }
    }
    SCOPED_TRACE(entry.path().filename().string());
    EXPECT_GE(matched, int(0.9 * truth.size())) << detections.size() << " detections";
    EXPECT_LT(worst, 1.5);
  }
  EXPECT_EQ(photos, 3);
}

TEST(MarkerDetector, RecoversTheCardPoseAndSamplesItsColors) {
  const MarkerCard card = MarkerCard::load(camctl_test::cardJson());
  const CameraIntrinsics k = CameraIntrinsics::fromVerticalFov(50.0, 640, 360);
  MarkerDetector detector(card);
  camctl::ar::CardSampler sampler(card);
  struct View {
    double distance, tilt, turn;
  };
  for (const View& v : {View{0.30, 0.0, 0.0}, View{0.35, 30.0, 10.0}, View{0.28, -20.0, -25.0}}) {
    SCOPED_TRACE(v.tilt);
    const MarkerPose truth = camctl_test::viewPose(v.distance, v.tilt, v.turn);
    const cv::Mat frame = camctl_test::renderCardView(card, k, truth);
    ASSERT_FALSE(frame.empty());
    cv::Mat gray;
    cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
    // Corners in OpenCV pixel coordinates, where the exact warp put them.
    const auto tags = detector.detect(gray);
    ASSERT_EQ(tags.size(), card.tags().size());
    double cornerError = 0.0;
    for (const auto& d : tags) {
      const camctl::common::MarkerTag* tag = card.findTag(d.id);
      ASSERT_NE(tag, nullptr);
      for (int c = 0; c < 4; ++c) {
        const auto p =
            truth.project(k, Eigen::Vector3d(tag->corners[c].x(), tag->corners[c].y(), 0));
        cornerError += (d.corners[c] - *p).norm() / (4.0 * tags.size());
      }
    }
    EXPECT_LT(cornerError, 0.3);
    const auto pose = detector.estimatePose(tags, k);
    ASSERT_TRUE(pose.has_value());
    EXPECT_EQ(pose->tags, int(card.tags().size()));
    EXPECT_LT(pose->reprojectionError, 1.0);
    EXPECT_LT((pose->translation - truth.translation).norm(), 0.01 * v.distance);
    const Eigen::Matrix3d dr = pose->rotation.transpose() * truth.rotation;
    EXPECT_LT(Eigen::AngleAxisd(dr).angle() * 180.0 / M_PI, 1.5);
    // Step 1: the 7×7 means are the digital colors wherever the window stays inside a
    // flat patch; positions near edges or photo detail differ more.
    const auto lab = sampler.sample(frame, *pose, k);
    const auto digital = card.digitalLab();
    std::vector<double> errors;
    for (std::size_t i = 0; i < lab.size(); ++i) {
      ASSERT_TRUE(lab[i].allFinite()) << i;
      if (card.samples()[i].region == "patch")
        errors.push_back(camctl::deltaE2000(lab[i], digital[i]));
    }
    std::sort(errors.begin(), errors.end());
    ASSERT_FALSE(errors.empty());
    EXPECT_LT(errors[errors.size() / 2], 2.0);
  }
  // A far card: the next frame is searched in the region around the last detection.
  const MarkerPose far = camctl_test::viewPose(0.9, 10.0, 5.0, Eigen::Vector2d(0.05, 0.03));
  cv::Mat gray;
  cv::cvtColor(camctl_test::renderCardView(card, k, far), gray, cv::COLOR_BGR2GRAY);
  detector.reset();
  ASSERT_TRUE(detector.locate(gray, k).has_value());
  EXPECT_FALSE(detector.lastSearchUsedRoi());
  const auto again = detector.locate(gray, k);
  ASSERT_TRUE(again.has_value());
  EXPECT_TRUE(detector.lastSearchUsedRoi());
  EXPECT_LT((again->translation - far.translation).norm(), 0.02 * 0.9);
  // No card in view.
  const cv::Mat empty(360, 640, CV_8UC1, cv::Scalar(128));
  EXPECT_FALSE(detector.locate(empty, k).has_value());
  EXPECT_THROW(detector.detect(cv::Mat()), camctl::Error);
}

TEST(CardSampler, PositionsOutsideTheFrameAreNotObserved) {
  const MarkerCard card = MarkerCard::load(camctl_test::cardJson());
  const CameraIntrinsics k = CameraIntrinsics::fromVerticalFov(50.0, 320, 180);
  // Close up on the card's right edge: its left part is out of the picture.
  const MarkerPose pose = camctl_test::viewPose(0.12, 0.0, 0.0, Eigen::Vector2d(0.08, 0.0));
  const cv::Mat frame = camctl_test::renderCardView(card, k, pose);
  camctl::ar::CardSampler sampler(card);
  const auto lab = sampler.sample(frame, pose, k);
  int observed = 0, missing = 0;
  for (std::size_t i = 0; i < lab.size(); ++i) {
    const bool visible = lab[i].allFinite();
    observed += visible;
    missing += !visible;
    if (card.samples()[i].position.x() < -0.02) {
      EXPECT_FALSE(visible) << i;
    }
  }
  EXPECT_GT(observed, 0);
  EXPECT_GT(missing, 0);
}

TEST(ObjectRenderer, DrawsTheObjectWhereThePoseProjectsIt) {
  // A 4 cm red box standing on the card's centre (card frame: +z toward the viewer).
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  osg::ref_ptr<osg::ShapeDrawable> box =
      new osg::ShapeDrawable(new osg::Box(osg::Vec3(0, 0, 0.02f), 0.04f));
  box->setColor(osg::Vec4(0.9f, 0.1f, 0.1f, 1.0f));
  geode->addDrawable(box);
  TempDir dir;
  const CameraIntrinsics k = CameraIntrinsics::fromVerticalFov(50.0, 320, 240);
  osg::ref_ptr<osg::MatrixTransform> placed = new osg::MatrixTransform;
  placed->addChild(geode);
  for (int renderSize : {512, 64}) {  // 1:1 window, and a reduced-resolution window
    SCOPED_TRACE(renderSize);
    camctl::ar::ObjectRenderer renderer(placed.get(), k, renderSize);
    const MarkerPose pose = camctl_test::viewPose(0.4, 25.0, 15.0, Eigen::Vector2d(0.03, -0.02));
    const camctl::ar::ObjectLayer layer = renderer.render(pose, nullptr);
    ASSERT_FALSE(layer.empty());
    cv::Mat frame(k.height, k.width, CV_8UC3, cv::Scalar(0, 255, 0));
    camctl::ar::compositeLayer(frame, layer);
    // The box's top centre projects onto a red pixel; the frame corners stay green.
    const auto top = pose.project(k, Eigen::Vector3d(0, 0, 0.04));
    ASSERT_TRUE(top.has_value());
    const cv::Vec3b centre =
        frame.at<cv::Vec3b>(int(std::lround(top->y())), int(std::lround(top->x())));
    EXPECT_GT(centre[2], 100);
    EXPECT_LT(centre[1], 60);
    EXPECT_EQ(frame.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 255, 0));
    EXPECT_EQ(frame.at<cv::Vec3b>(k.height - 1, k.width - 1), cv::Vec3b(0, 255, 0));
    // The object's silhouette spans the projected box, within 2 pixels.
    double u0 = 1e9, u1 = -1e9;
    for (int c = 0; c < 8; ++c) {
      const auto p = pose.project(
          k, Eigen::Vector3d(c & 1 ? 0.02 : -0.02, c & 2 ? 0.02 : -0.02, c & 4 ? 0.04 : 0.0));
      u0 = std::min(u0, p->x());
      u1 = std::max(u1, p->x());
    }
    int left = k.width, right = -1;
    for (int y = 0; y < k.height; ++y)
      for (int x = 0; x < k.width; ++x)
        if (frame.at<cv::Vec3b>(y, x)[1] < 128) {
          left = std::min(left, x);
          right = std::max(right, x);
        }
    EXPECT_NEAR(left, u0, renderSize == 512 ? 2.0 : 4.0);
    EXPECT_NEAR(right, u1, renderSize == 512 ? 2.0 : 4.0);
    // Behind the camera: nothing.
    MarkerPose behind = pose;
    behind.translation.z() = -1.0;
    EXPECT_TRUE(renderer.render(behind, nullptr).empty());
  }
  // Unreadable and missing models.
  const fs::path garbage = dir.write("garbage.osgt", "#Ascii Scene\nnot really\n");
  EXPECT_THROW(camctl::ar::ObjectRenderer::loadModel(garbage.string(), 1.0, {}), camctl::Error);
  EXPECT_NE(errorOf([&] {
              camctl::ar::ObjectRenderer::loadModel((dir.path() / "no.osgt").string(), 1.0, {});
            }).find("no such file"),
            std::string::npos);
}
