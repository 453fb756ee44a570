// camctl-make-sample-video (thesis ch. 5 §5): a short clip decodes, has one truth row per
// frame, its tags are where the truth's pose and intrinsics project them, its sample
// colors are the truth's camera transfer of the digital references, the samples the truth
// calls occluded or highlighted really are, and bad input is one line, exit 2, no file.
// With --target, any photograph (python3-skimage's coffee.png) is the filmed surface: the
// truth's corners are where camctl-ar's TargetTracker finds it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "../make-marker-card/ArMediaTestSupport.h"
#include "FileSizeLimit.h"
#include "RequiredTestData.h"
#include "SkimageData.h"
#include "camctl/ar/TargetTracker.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/color/DeltaE.h"
#include "camctl/sim/CameraColorModel.h"
#include "common/PlanarTarget.h"

using namespace ar_media_test;

#ifdef CAMCTL_MAKE_SAMPLE_VIDEO

namespace {

constexpr int kFrames = 10, kWidth = 320, kHeight = 180;

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, separator)) fields.push_back(field);
  if (!line.empty() && line.back() == separator) fields.push_back("");
  return fields;
}

std::vector<int> ids(const std::string& text) {
  std::vector<int> result;
  for (const std::string& id : split(text, ';')) {
    if (!id.empty()) result.push_back(std::stoi(id));
  }
  return result;
}

struct TruthRow {
  std::vector<std::string> fields;
  double number(const std::vector<std::string>& header, const std::string& column) const {
    const auto at = std::find(header.begin(), header.end(), column);
    if (at == header.end()) throw std::runtime_error("no column " + column);
    return std::stod(fields[at - header.begin()]);
  }
  const std::string& text(const std::vector<std::string>& header, const std::string& column) const {
    const auto at = std::find(header.begin(), header.end(), column);
    if (at == header.end()) throw std::runtime_error("no column " + column);
    return fields[at - header.begin()];
  }
};

struct Clip {
  std::vector<std::string> comments, header;
  std::vector<TruthRow> rows;
  std::vector<cv::Mat> frames;  // RGB
  std::string log;
};

// One clip, generated once into the build tree and reused by every test process (ctest
// runs each test alone) until the tool or the card is newer than it.
const Clip& clip() {
  static const Clip result = [] {
    Clip c;
    const fs::path folder = fs::path(CAMCTL_BINARY_DIR) / "tests" / "tools" / "make-sample-video";
    const fs::path video = folder / "clip-320x180-seed3.mp4";
    const fs::path truthFile = video.string() + ".truth.csv";
    std::error_code ec;
    fs::create_directories(folder, ec);
    const auto stamp = [](const fs::path& p) {
      std::error_code e;
      return fs::last_write_time(p, e);
    };
    const bool fresh = fs::exists(video) && fs::exists(truthFile) &&
                       stamp(video) >= stamp(CAMCTL_MAKE_SAMPLE_VIDEO) &&
                       stamp(video) >= stamp(committedCardJson()) &&
                       stamp(video) >= stamp(sourceDir() / "media" / "marker" / "card.png");
    if (!fresh) {
      TempFolder dir("ar-media-video");
      const auto run_ = run(CAMCTL_MAKE_SAMPLE_VIDEO,
                            {"--card", committedCardJson().string(), "-o", video.string(),
                             "--frames", std::to_string(kFrames), "--size",
                             std::to_string(kWidth) + "x" + std::to_string(kHeight), "--seed", "3"},
                            dir.path());
      c.log = run_.err + run_.out;
      if (run_.status != 0) return c;
    }
    std::istringstream truth(readFile(fs::path(video.string() + ".truth.csv")));
    std::string line;
    while (std::getline(truth, line)) {
      if (line.rfind("#", 0) == 0) {
        c.comments.push_back(line);
      } else if (c.header.empty()) {
        c.header = split(line, ',');
      } else {
        c.rows.push_back({split(line, ',')});
      }
    }
    cv::VideoCapture capture(video.string());
    cv::Mat bgr;
    while (capture.read(bgr)) {
      cv::Mat rgb;
      cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
      c.frames.push_back(rgb);
    }
    return c;
  }();
  return result;
}

struct FrameGeometry {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  double fx, fy, cx, cy;
  std::optional<Eigen::Vector2d> project(const Eigen::Vector2d& cardM) const {
    const Eigen::Vector3d c = rotation * Eigen::Vector3d(cardM.x(), cardM.y(), 0) + translation;
    if (c.z() <= 0) return std::nullopt;
    return Eigen::Vector2d(fx * c.x() / c.z() + cx, fy * c.y() / c.z() + cy);
  }
};

FrameGeometry geometry(const TruthRow& row) {
  const auto& h = clip().header;
  FrameGeometry g;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      g.rotation(i, j) =
          row.number(h, std::string("R").append(std::to_string(i)).append(std::to_string(j)));
    }
    g.translation[i] = row.number(h, std::string("t").append(std::to_string(i)));
  }
  g.fx = row.number(h, "fx");
  g.fy = row.number(h, "fy");
  g.cx = row.number(h, "cx");
  g.cy = row.number(h, "cy");
  return g;
}

// Mean sRGB in [0, 1] of the size × size block of `rgb` at the pixel nearest to `p`.
std::optional<Eigen::Vector3d> windowMean(const cv::Mat& rgb, const Eigen::Vector2d& p, int size) {
  const int u = static_cast<int>(std::lround(p.x())), v = static_cast<int>(std::lround(p.y()));
  const int half = size / 2;
  if (u - half < 0 || v - half < 0 || u + half >= rgb.cols || v + half >= rgb.rows) {
    return std::nullopt;
  }
  const cv::Scalar m = cv::mean(rgb(cv::Rect(u - half, v - half, size, size)));
  return Eigen::Vector3d(m[0], m[1], m[2]) / 255.0;
}

// ΔE*76 between what the frame shows at a sample and the truth's camera transfer of the
// sample's digital reference; nullopt when the sample is not in the frame.
std::optional<double> sampleError(const Card& card, const TruthRow& row, const cv::Mat& frame,
                                  const Card::Sample& sample, int window) {
  const auto p = geometry(row).project(sample.position);
  if (!p) return std::nullopt;
  const auto seen = windowMean(frame, *p, window);
  if (!seen) return std::nullopt;
  const camctl::CameraSettings settings =
      camctl::CameraSettings::fromCsv(clip().header, row.fields, "truth row");
  const Eigen::Vector3d expected = camctl::CameraColorModel().transferSrgb(
      sample.srgb / 255.0, settings, row.number(clip().header, "illumination"));
  (void)card;
  return camctl::deltaE76(camctl::srgbToLab(*seen), camctl::srgbToLab(expected));
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

}  // namespace

TEST(SampleVideo, DecodesWithOneTruthRowPerFrame) {
  const Clip& c = clip();
  ASSERT_FALSE(c.header.empty()) << c.log;
  EXPECT_EQ(c.frames.size(), static_cast<std::size_t>(kFrames));
  ASSERT_EQ(c.rows.size(), c.frames.size());
  for (const cv::Mat& frame : c.frames) {
    EXPECT_EQ(frame.cols, kWidth);
    EXPECT_EQ(frame.rows, kHeight);
  }
  EXPECT_GE(c.comments.size(), 5u) << "a comment block describing the color model";
  for (const char* column : {"frame",
                             "marker_visible",
                             "fx",
                             "fy",
                             "cx",
                             "cy",
                             "R00",
                             "R11",
                             "R22",
                             "t0",
                             "t1",
                             "t2",
                             "exposure",
                             "wb_r",
                             "wb_g",
                             "wb_b",
                             "tone_curve",
                             "occluded_samples",
                             "highlighted_samples",
                             "hand_touched_samples"}) {
    EXPECT_NE(std::find(c.header.begin(), c.header.end(), column), c.header.end()) << column;
  }
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    ASSERT_EQ(c.rows[i].fields.size(), c.header.size()) << "row " << i;
    EXPECT_EQ(c.rows[i].number(c.header, "frame"), static_cast<double>(i));
    EXPECT_NO_THROW(camctl::CameraSettings::fromCsv(c.header, c.rows[i].fields, "row"));
    // A rotation matrix.
    const Eigen::Matrix3d r = geometry(c.rows[i]).rotation;
    EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  }
}

TEST(SampleVideo, TheClipExercisesEveryEffect) {
  const Clip& c = clip();
  ASSERT_EQ(c.rows.size(), static_cast<std::size_t>(kFrames)) << c.log;
  int visible = 0, hidden = 0, occluded = 0, highlighted = 0;
  double exposureLo = 1e9, exposureHi = -1e9, wbLo = 1e9, wbHi = -1e9;
  for (const TruthRow& row : c.rows) {
    (row.number(c.header, "marker_visible") ? visible : hidden) += 1;
    occluded += !ids(row.text(c.header, "occluded_samples")).empty();
    highlighted += !ids(row.text(c.header, "highlighted_samples")).empty();
    exposureLo = std::min(exposureLo, row.number(c.header, "exposure"));
    exposureHi = std::max(exposureHi, row.number(c.header, "exposure"));
    const double ratio = row.number(c.header, "wb_b") / row.number(c.header, "wb_r");
    wbLo = std::min(wbLo, ratio);
    wbHi = std::max(wbHi, ratio);
  }
  EXPECT_GE(visible, 5);
  EXPECT_GE(hidden, 2) << "tracking loss (close-up, motion blur)";
  EXPECT_GE(occluded, 1);
  EXPECT_GE(highlighted, 2);
  EXPECT_GT(exposureHi - exposureLo, 0.2) << "auto-exposure drift";
  EXPECT_GT(wbHi / wbLo, 1.3) << "white-balance change (Cloudy → Fluorescent)";
}

TEST(SampleVideo, TagsAreDetectedWhereTheTruthProjectsThem) {
  const Clip& c = clip();
  ASSERT_EQ(c.rows.size(), c.frames.size()) << c.log;
  const Card card = readCard(committedCardJson());
  int checked = 0;
  for (std::size_t f = 0; f < c.rows.size(); ++f) {
    const TruthRow& row = c.rows[f];
    if (!row.number(c.header, "marker_visible")) continue;
    cv::Mat gray;
    cv::cvtColor(c.frames[f], gray, cv::COLOR_RGB2GRAY);
    const std::vector<camctl::ar::TagDetection> detections = detectTags(card, gray);
    const FrameGeometry g = geometry(row);
    for (int id : ids(row.text(c.header, "visible_tags"))) {
      const auto tag = std::find_if(card.tags().begin(), card.tags().end(),
                                    [&](const Card::Tag& t) { return t.id == id; });
      ASSERT_NE(tag, card.tags().end());
      const auto found =
          std::find_if(detections.begin(), detections.end(),
                       [&](const camctl::ar::TagDetection& d) { return d.id == id; });
      ASSERT_NE(found, detections.end()) << "frame " << f << ": tag " << id << " not detected";
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d expected = *g.project(tag->corners[k]);
        const Eigen::Vector2d& detected = found->corners[k];  // both in OpenCV's convention
        EXPECT_LT((detected - expected).norm(), 1.5)
            << "frame " << f << " tag " << id << " corner " << k << ": detected "
            << detected.transpose() << ", truth " << expected.transpose();
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 5);
}

TEST(SampleVideo, CleanSamplesShowTheTruthsCameraTransfer) {
  const Clip& c = clip();
  ASSERT_EQ(c.rows.size(), c.frames.size()) << c.log;
  const Card card = readCard(committedCardJson());
  int frames = 0;
  for (std::size_t f = 0; f < c.rows.size(); ++f) {
    const TruthRow& row = c.rows[f];
    if (row.number(c.header, "heavy_blur")) continue;
    std::vector<int> skip = ids(row.text(c.header, "occluded_samples"));
    for (int id : ids(row.text(c.header, "highlighted_samples"))) skip.push_back(id);
    std::vector<double> errors;
    for (const Card::Sample& s : card.samples()) {
      if (std::find(skip.begin(), skip.end(), s.id) != skip.end()) continue;
      if (s.region != "patch") continue;  // photo detail is below this clip's resolution
      if (const auto e = sampleError(card, row, c.frames[f], s, 3)) errors.push_back(*e);
    }
    if (errors.size() < 20) continue;
    EXPECT_LT(median(errors), 5.0) << "frame " << f << ": " << errors.size() << " samples";
    ++frames;
  }
  EXPECT_GE(frames, 5);
}

// True when some pixel of the (window + 2)² block at the sample looks like the hand: the
// generator's skin color (sRGB 224, 172, 140, shaded 0.55 … 1, as its sidecar says) through
// the frame's true camera transfer, within 12 ΔE*76 (noise, JPEG and MPEG-4 included).
bool handSeenAt(const TruthRow& row, const cv::Mat& frame, const Eigen::Vector2d& p, int window) {
  const auto& h = clip().header;
  const camctl::CameraSettings settings = camctl::CameraSettings::fromCsv(h, row.fields, "row");
  std::vector<Eigen::Vector3d> skins;
  for (double shade = 0.5; shade <= 1.0001; shade += 0.05) {
    const Eigen::Vector3d skin = camctl::CameraColorModel().transferSrgb(
        Eigen::Vector3d(224, 172, 140) / 255.0, settings, shade * row.number(h, "illumination"));
    skins.push_back(camctl::srgbToLab(skin));
  }
  const int half = window / 2 + 1;
  const int cu = static_cast<int>(std::lround(p.x())), cv = static_cast<int>(std::lround(p.y()));
  for (int v = std::max(0, cv - half); v <= std::min(frame.rows - 1, cv + half); ++v) {
    for (int u = std::max(0, cu - half); u <= std::min(frame.cols - 1, cu + half); ++u) {
      const cv::Vec3b px = frame.at<cv::Vec3b>(v, u);
      const Eigen::Vector3d lab = camctl::srgbToLab(Eigen::Vector3d(px[0], px[1], px[2]) / 255.0);
      for (const Eigen::Vector3d& skin : skins) {
        if (camctl::deltaE76(lab, skin) < 12.0) return true;
      }
    }
  }
  return false;
}

TEST(SampleVideo, OccludedAndHighlightedSamplesAreReallyCorrupted) {
  const Clip& c = clip();
  ASSERT_EQ(c.rows.size(), c.frames.size()) << c.log;
  const Card card = readCard(committedCardJson());
  auto sample = [&](int id) -> const Card::Sample& { return card.samples().at(id); };
  int occluded = 0, occludedSeen = 0, occludedFar = 0, highlighted = 0, highlightedFar = 0;
  for (std::size_t f = 0; f < c.rows.size(); ++f) {
    const TruthRow& row = c.rows[f];
    if (row.number(c.header, "heavy_blur")) continue;
    const std::vector<int> touched = ids(row.text(c.header, "hand_touched_samples"));
    for (int id : ids(row.text(c.header, "occluded_samples"))) {
      EXPECT_NE(std::find(touched.begin(), touched.end(), id), touched.end()) << id;
      const auto p = geometry(row).project(sample(id).position);
      ASSERT_TRUE(p.has_value());
      ++occluded;
      // The hand is really in the sample's window …
      occludedSeen += handSeenAt(row, c.frames[f], *p, card.sampleWindow());
      // … and the window the tracker averages (sample_window) mostly shows it, not the card.
      if (const auto e = sampleError(card, row, c.frames[f], sample(id), card.sampleWindow())) {
        occludedFar += *e > 5.0;
      }
    }
    for (int id : ids(row.text(c.header, "highlighted_samples"))) {
      if (const auto e = sampleError(card, row, c.frames[f], sample(id), 3)) {
        ++highlighted;
        highlightedFar += *e > 5.0;
      }
    }
  }
  ASSERT_GE(occluded, 3);
  ASSERT_GE(highlighted, 3);
  EXPECT_EQ(occludedSeen, occluded) << "occluded samples without the hand in their window";
  EXPECT_GE(occludedFar, 0.8 * occluded) << occludedFar << " of " << occluded;
  EXPECT_GE(highlightedFar, 0.7 * highlighted) << highlightedFar << " of " << highlighted;
}

TEST(SampleVideo, BadInputIsOneLineAndExit2WithNoFileLeft) {
  TempFolder dir("ar-media-video-bad");
  const fs::path out = dir.path() / "out.mp4";
  using Args = std::vector<std::string>;
  const Args card = {"--card", committedCardJson().string()};
  const Args small = {"--frames", "2", "--size", "64x36"};
  const Args toOut = {"-o", out.string()};
  fs::create_directories(dir.path() / "adir.mp4");
  std::ofstream(dir.path() / "bad.json") << "{\"format\": \"camctl-marker-card\", \"version\": 1";
  struct Case {
    Args args;
    std::string mentions;
  };
  const std::vector<Case> cases = {
      {arguments(Args{"--card", (dir.path() / "missing.json").string()}, toOut), "missing.json"},
      {arguments(Args{"--card", (dir.path() / "bad.json").string()}, toOut), "bad.json"},
      {arguments(card, toOut, Args{"--size", "320x181"}), "--size"},
      {arguments(card, toOut, Args{"--size", "big"}), "--size"},
      {arguments(card, Args{"-o", (dir.path() / "no" / "such" / "dir.mp4").string()}, small),
       "dir.mp4"},
      {arguments(card, Args{"-o", (dir.path() / "adir.mp4").string()}, small), "adir.mp4"},
      {arguments(card, small), "-o"},
      {arguments(card, toOut, Args{"--frobnicate"}), "--frobnicate"},
      {arguments(Args{"--card"}, toOut, small), "option '--card' needs a value"},
  };
  for (const Case& c : cases) {
    const auto result = run(CAMCTL_MAKE_SAMPLE_VIDEO, c.args, dir.path());
    const std::string args = testing::PrintToString(c.args);
    EXPECT_EQ(result.status, 2) << args;
    EXPECT_EQ(lineCount(result.err), 1u) << args << ": " << result.err;
    EXPECT_NE(result.err.find(c.mentions), std::string::npos) << args << ": " << result.err;
    EXPECT_TRUE(result.out.empty()) << args;
    // Nothing but what the test made itself: no video, no sidecar, no temporaries.
    for (const auto& entry : fs::recursive_directory_iterator(dir.path())) {
      const std::string name = entry.path().filename().string();
      EXPECT_TRUE(name == "adir.mp4" || name == "bad.json") << args << " left " << entry.path();
    }
  }
}

TEST(SampleVideo, FullDiskIsAnErrorAndLeavesNothing) {
  // Writes fail past 16 KiB, as on a full disk: exit 2, and neither the video nor its
  // truth sidecar (which would be whole) is left.
  TempFolder dir("ar-media-video-full");
  const fs::path out = dir.path() / "out.mp4";
  const auto limited =
      camctl_test::withFileSizeLimit(16, CAMCTL_MAKE_SAMPLE_VIDEO,
                                     {"--card", committedCardJson().string(), "--frames", "30",
                                      "--size", "320x180", "-o", out.string()});
  const auto result = run(limited.program, limited.args, dir.path());
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_EQ(lineCount(result.err), 1u) << result.err;
  EXPECT_NE(result.err.find("cannot write output '" + out.string() + "'"), std::string::npos)
      << result.err;
  EXPECT_TRUE(fs::is_empty(dir.path())) << "left " << fs::directory_iterator(dir.path())->path();
}

TEST(SampleVideo, ATargetImageIsFilmedWhereTheTruthSaysItsCornersAre) {
  const fs::path data = camctl_test::skimageData();
  CAMCTL_REQUIRE_TEST_DATA(!data.empty(), "python3-skimage's CC0 photographs",
                           camctl_test::kSkimageProvider);
  const std::string coffee = (data / "coffee.png").string();
  TempFolder dir("ar-media-video-target");
  const fs::path out = dir.path() / "target.mp4";
  const auto made = run(CAMCTL_MAKE_SAMPLE_VIDEO,
                        {"--target", coffee, "--target-width", "0.25", "-o", out.string(),
                         "--frames", "6", "--size", "640x360", "--supersample", "1"},
                        dir.path());
  ASSERT_EQ(made.status, 0) << made.err;
  std::istringstream truth(readFile(fs::path(out.string() + ".truth.csv")));
  std::vector<std::string> header;
  std::vector<TruthRow> rows;
  for (std::string line; std::getline(truth, line);) {
    if (line.rfind("#", 0) == 0) continue;
    if (header.empty())
      header = split(line, ',');
    else
      rows.push_back({split(line, ',')});
  }
  ASSERT_EQ(rows.size(), 6u);
  const camctl::common::MarkerCard target = camctl::common::PlanarTarget::load(coffee, 0.25);
  EXPECT_NEAR(target.size().y(), 0.25 * 400 / 600, 1e-9);
  camctl::ar::TargetTracker tracker(target);
  cv::VideoCapture capture(out.string());
  int found = 0;
  for (const TruthRow& row : rows) {
    cv::Mat bgr, gray;
    ASSERT_TRUE(capture.read(bgr));
    if (row.number(header, "marker_visible") < 0.5) continue;
    cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
    camctl::common::CameraIntrinsics k;
    k.width = bgr.cols;
    k.height = bgr.rows;
    k.fx = row.number(header, "fx");
    k.fy = row.number(header, "fy");
    k.cx = row.number(header, "cx");
    k.cy = row.number(header, "cy");
    const auto pose = tracker.locate(gray, k);
    if (!pose) continue;
    ++found;
    const auto& h = *tracker.homography();
    const cv::Size size = cv::imread(coffee).size();
    const double edges[4][2] = {{-0.5, -0.5},
                                {size.width - 0.5, -0.5},
                                {size.width - 0.5, size.height - 0.5},
                                {-0.5, size.height - 0.5}};
    for (int c = 0; c < 4; ++c) {
      const cv::Vec3d p = h * cv::Vec3d(edges[c][0], edges[c][1], 1.0);
      const std::string i = std::to_string(c);
      EXPECT_NEAR(p[0] / p[2], row.number(header, "c" + i + "x"), 2.0) << "corner " << c;
      EXPECT_NEAR(p[1] / p[2], row.number(header, "c" + i + "y"), 2.0) << "corner " << c;
    }
  }
  EXPECT_GE(found, 4);
}

TEST(SampleVideo, BadTargetInputIsOneLineAndExit2WithNoFileLeft) {
  const fs::path data = camctl_test::skimageData();
  CAMCTL_REQUIRE_TEST_DATA(!data.empty(), "python3-skimage's CC0 photographs",
                           camctl_test::kSkimageProvider);
  const std::string coffee = (data / "coffee.png").string();
  TempFolder dir("ar-media-video-bad-target");
  const std::string out = (dir.path() / "out.mp4").string();
  using Args = std::vector<std::string>;
  const std::vector<std::pair<Args, std::string>> cases = {
      {{"--target", coffee, "--card", committedCardJson().string(), "-o", out},
       "either --card or --target"},
      {{"--target", (dir.path() / "missing.png").string(), "-o", out}, "missing.png"},
      {{"--target", coffee, "--target-width", "0", "-o", out}, "--target-width"},
  };
  for (const auto& [args, mentions] : cases) {
    const auto result = run(CAMCTL_MAKE_SAMPLE_VIDEO, args, dir.path());
    EXPECT_EQ(result.status, 2) << mentions;
    EXPECT_EQ(lineCount(result.err), 1u) << result.err;
    EXPECT_NE(result.err.find(mentions), std::string::npos) << result.err;
    EXPECT_TRUE(fs::is_empty(dir.path())) << mentions;
  }
}

#else
TEST(SampleVideo, NotBuilt) {
  CAMCTL_REQUIRE_TEST_DATA(false, "the tool camctl-make-sample-video",
                           "configure with -DCAMCTL_BUILD_TOOLS=ON");
}
#endif
