// Runs the real camctl-ar binary: end to end on a video of exactly known card views and on
// the simulated sample video of camctl-make-sample-video (with its ground truth), the
// side-by-side output, Ctrl-C, and every bad input of the issue (missing or corrupt video,
// a video with no marker, a bad card.json, an unreadable model, an unwritable output), and
// the same for a planar target (--target: a photograph of python3-skimage tracked by its
// features, on a sample video with true corners; a textureless or tiny target, a target
// never found, a width <= 0, --target with --card):
// exit status 2, one line on stderr naming the input, nothing left in the output folder.
#include <signal.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <osgDB/WriteFile>

#include "../ar/SyntheticCardView.h"
#include "FileSizeLimit.h"
#include "RequiredTestData.h"
#include "SkimageData.h"
#include "ToolProcess.h"
#include "common/CameraIntrinsics.h"
#include "common/MarkerCard.h"
#include "common/ToyModel.h"

namespace fs = std::filesystem;
using camctl_test::listing;
using camctl_test::readCsv;
using camctl_test::ToolResult;
using Process = camctl_test::ToolProcess;

namespace {

constexpr int kWidth = 320, kHeight = 240, kFrames = 12;
constexpr double kFov = 50.0;

// The AR runs take longer than ToolProcess's default allows on a busy machine.
constexpr std::chrono::seconds kToolTimeout{240};

int frameCount(const fs::path& video) {
  cv::VideoCapture capture(video.string());
  int count = 0;
  for (cv::Mat frame; capture.read(frame);) ++count;
  return count;
}

cv::Mat readFrame(const fs::path& video, int index) {
  cv::VideoCapture capture(video.string());
  cv::Mat frame;
  for (int i = 0; i <= index; ++i)
    if (!capture.read(frame)) return {};
  return frame;
}

// The card seen from a slowly moving camera whose exposure drifts (a global gain).
camctl::ar::MarkerPose clipPose(int frame) {
  return camctl_test::viewPose(0.32 + 0.004 * frame, 12.0 + frame, 3.0 * frame,
                               Eigen::Vector2d(0.002 * frame, 0.0));
}

class CamctlAr : public ::testing::Test {
 protected:
  void SetUp() override {
    char name[] = "/tmp/camctl_ar_cli_XXXXXX";
    ASSERT_NE(mkdtemp(name), nullptr);
    _root = name;
    fs::create_directories(out());
    fs::create_directories(logs());
    ASSERT_TRUE(osgDB::writeNodeFile(*camctl::common::makeToyModel(), model().string()));
  }
  void TearDown() override {
    std::error_code error;
    fs::remove_all(_root, error);
  }
  fs::path out() const { return _root / "out"; }
  fs::path logs() const { return _root / "logs"; }
  fs::path model() const { return _root / "toy.osgt"; }
  std::string card() const { return camctl_test::cardJson(); }

  // A video of exactly known card views (SyntheticCardView.h).
  fs::path makeVideo(const std::string& name, int frames, bool withCard = true) {
    const camctl::common::MarkerCard card =
        camctl::common::MarkerCard::load(camctl_test::cardJson());
    const auto k = camctl::common::CameraIntrinsics::fromVerticalFov(kFov, kWidth, kHeight);
    const fs::path file = _root / name;
    cv::VideoWriter writer(file.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 30.0,
                           cv::Size(kWidth, kHeight));
    for (int f = 0; f < frames; ++f) {
      cv::Mat frame = withCard ? camctl_test::renderCardView(card, k, clipPose(f))
                               : cv::Mat(kHeight, kWidth, CV_8UC3, cv::Scalar(80, 90, 100));
      frame.convertTo(frame, -1, 1.0 - 0.01 * f, 0.0);  // exposure drift
      writer.write(frame);
    }
    return file;
  }

  ToolResult run(const std::vector<std::string>& args) {
    return Process(CAMCTL_AR, args, logs()).wait(kToolTimeout);
  }

  void expectOneLineError(const ToolResult& result, const std::string& mentions) {
    EXPECT_EQ(result.status, 2) << result.err;
    const auto lines = result.errLines();
    ASSERT_EQ(lines.size(), 1u) << result.err;
    EXPECT_EQ(lines[0].rfind("camctl-ar: ", 0), 0u) << lines[0];
    EXPECT_NE(lines[0].find(mentions), std::string::npos) << lines[0];
    EXPECT_TRUE(listing(out()).empty()) << "left behind: " << listing(out()).size();
  }

  fs::path _root;
};

}  // namespace

TEST_F(CamctlAr, HelpPrintsTheUsage) {
  const ToolResult result = run({"--help"});
  EXPECT_EQ(result.status, 0);
  EXPECT_NE(result.out.find("--video IN"), std::string::npos);
  EXPECT_NE(result.out.find("--balance"), std::string::npos);
  EXPECT_TRUE(result.err.empty());
  const ToolResult shortHelp = run({"-h"});
  EXPECT_EQ(shortHelp.status, 0);
  EXPECT_EQ(shortHelp.out, result.out);
}

TEST_F(CamctlAr, CompositesTheObjectOnTheMarkerAndWritesDiagnostics) {
  const fs::path video = makeVideo("clip.mp4", kFrames);
  const fs::path output = out() / "ar.mp4", csv = out() / "ar.csv";
  const ToolResult result = run({"--video", video.string(), "--card", card(), "--model",
                                 model().string(), "--fov", std::to_string(kFov), "-o",
                                 output.string(), "--diagnostics", csv.string(), "--no-progress"});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(listing(out()), (std::vector<std::string>{"ar.csv", "ar.mp4"}));
  EXPECT_NE(result.out.find("detected in 12/12 frames"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("fps end to end"), std::string::npos);
  EXPECT_EQ(frameCount(output), kFrames);
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), std::size_t(kFrames + 1));
  const std::vector<std::string>& header = rows[0];
  const auto column = [&](const std::string& name) {
    return std::find(header.begin(), header.end(), name) - header.begin();
  };
  for (const char* name : {"detected", "references", "inliers", "outliers", "comebacks",
                           "detect_ms", "render_ms", "encode_ms"})
    EXPECT_LT(column(name), std::ptrdiff_t(header.size())) << name;
  const camctl::common::MarkerCard markerCard = camctl::common::MarkerCard::load(card());
  for (int f = 1; f <= kFrames; ++f) {
    EXPECT_EQ(rows[f][column("detected")], "1") << f;
    // Nearly every sample is a reference (samples whose 7x7 window straddles a patch edge at this
    // small size may be rejected).
    EXPECT_GE(std::stoul(rows[f][column("references")]), 0.8 * markerCard.samples().size()) << f;
  }
  // The object stands on the card's centre: its red box (card (−13, −10) mm, 28 mm up)
  // covers that pixel in the output and not in the input; a frame corner is unchanged.
  const auto k = camctl::common::CameraIntrinsics::fromVerticalFov(kFov, kWidth, kHeight);
  for (int f : {0, kFrames - 1}) {
    const cv::Mat in = readFrame(video, f), composited = readFrame(output, f);
    ASSERT_FALSE(in.empty() || composited.empty());
    const auto p = clipPose(f).project(k, Eigen::Vector3d(-0.013, -0.010, 0.028));
    ASSERT_TRUE(p.has_value());
    const cv::Point at(int(std::lround(p->x())), int(std::lround(p->y())));
    const cv::Vec3b object = composited.at<cv::Vec3b>(at), card = in.at<cv::Vec3b>(at);
    EXPECT_GT(object[2], object[1] + 60) << "not red at " << at;  // BGR
    EXPECT_GT(cv::norm(cv::Vec3d(object) - cv::Vec3d(card)), 40.0);
    const cv::Vec3b cornerIn = in.at<cv::Vec3b>(2, 2), cornerOut = composited.at<cv::Vec3b>(2, 2);
    EXPECT_LT(cv::norm(cv::Vec3d(cornerIn) - cv::Vec3d(cornerOut)), 12.0);
  }
}

TEST_F(CamctlAr, SideBySideShowsNoneAffineAndRbf) {
  const fs::path video = makeVideo("clip.mp4", 4);
  const fs::path output = out() / "sbs.avi";
  const ToolResult result =
      run({"--video", video.string(), "--card", card(), "--model", model().string(), "--fov=50",
           "--output", output.string(), "--side-by-side", "--balance", "affine"});
  ASSERT_EQ(result.status, 0) << result.err;
  // A 2x2 grid of half-size panels: the input's size and aspect. The top-left panel is the
  // input itself (no object), the bottom-right one (rbf) shows the object.
  cv::VideoCapture capture(output.string());
  EXPECT_EQ(int(capture.get(cv::CAP_PROP_FRAME_WIDTH)), kWidth);
  EXPECT_EQ(int(capture.get(cv::CAP_PROP_FRAME_HEIGHT)), kHeight);
  EXPECT_EQ(frameCount(output), 4);
  cv::Mat in = readFrame(video, 3), grid = readFrame(output, 3), half;
  ASSERT_FALSE(in.empty() || grid.empty());
  cv::resize(in, half, cv::Size(kWidth / 2, kHeight / 2), 0, 0, cv::INTER_AREA);
  const cv::Rect below(0, kHeight / 4, kWidth / 2, kHeight / 4);  // under the label
  const cv::Mat input = grid(cv::Rect(0, 0, kWidth / 2, kHeight / 2));
  const cv::Mat rbf = grid(cv::Rect(kWidth / 2, kHeight / 2, kWidth / 2, kHeight / 2));
  EXPECT_LT(cv::norm(input(below), half(below), cv::NORM_L1) / (3.0 * below.area()), 4.0);
  EXPECT_GT(cv::norm(rbf(below), half(below), cv::NORM_INF), 80.0);
}

TEST_F(CamctlAr, SampleVideoWithGroundTruth) {
#ifndef CAMCTL_MAKE_SAMPLE_VIDEO
  CAMCTL_REQUIRE_TEST_DATA(false, "the tool camctl-make-sample-video",
                           "configure with -DCAMCTL_BUILD_TOOLS=ON");
#else
  const fs::path video = _root / "sample.mp4";
  const ToolResult made = Process(CAMCTL_MAKE_SAMPLE_VIDEO,
                                  {"--card", card(), "-o", video.string(), "--frames", "8",
                                   "--size", "320x180", "--supersample", "1"},
                                  logs())
                              .wait(kToolTimeout);
  ASSERT_EQ(made.status, 0) << made.err;
  const auto truth = readCsv(video.string() + ".truth.csv");
  ASSERT_EQ(truth.size(), 9u);
  const auto& header = truth[0];
  const auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return it - header.begin();
  };
  // Intrinsics of the simulated camera as an OpenCV file.
  const fs::path intrinsics = _root / "camera.yml";
  {
    cv::FileStorage storage(intrinsics.string(), cv::FileStorage::WRITE);
    const auto& r = truth[1];
    storage << "image_width" << 320 << "image_height" << 180;
    storage << "camera_matrix"
            << cv::Mat(cv::Matx33d(std::stod(r[col("fx")]), 0, std::stod(r[col("cx")]), 0,
                                   std::stod(r[col("fy")]), std::stod(r[col("cy")]), 0, 0, 1));
  }
  const fs::path output = out() / "ar.mp4", csv = out() / "ar.csv";
  const ToolResult result =
      run({"--video", video.string(), "--card", card(), "--model", model().string(), "--intrinsics",
           intrinsics.string(), "-o", output.string(), "--diagnostics", csv.string()});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(frameCount(output), 8);
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), 9u);
  int visible = 0, detectedWhenVisible = 0;
  for (int f = 1; f <= 8; ++f) {
    if (truth[f][col("marker_visible")] != "1") continue;
    ++visible;
    detectedWhenVisible += rows[f][1] == "1";
    // The object's red box covers its true projection.
    Eigen::Matrix3d rotation;
    for (int i = 0; i < 9; ++i) rotation(i / 3, i % 3) = std::stod(truth[f][col("R00") + i]);
    const Eigen::Vector3d t(std::stod(truth[f][col("t0")]), std::stod(truth[f][col("t1")]),
                            std::stod(truth[f][col("t2")]));
    const Eigen::Vector3d c = rotation * Eigen::Vector3d(-0.013, -0.010, 0.028) + t;
    const double u =
        std::stod(truth[f][col("fx")]) * c.x() / c.z() + std::stod(truth[f][col("cx")]);
    const double v =
        std::stod(truth[f][col("fy")]) * c.y() / c.z() + std::stod(truth[f][col("cy")]);
    const cv::Mat composited = readFrame(output, f - 1);
    const cv::Vec3b object = composited.at<cv::Vec3b>(int(std::lround(v)), int(std::lround(u)));
    EXPECT_GT(object[2], object[1] + 40) << "frame " << f - 1;
  }
  ASSERT_GT(visible, 0);
  EXPECT_EQ(detectedWhenVisible, visible);
#endif
}

TEST_F(CamctlAr, InterruptFinalizesWhatWasWritten) {
  const fs::path video = makeVideo("long.mp4", 90);
  const fs::path output = out() / "ar.mp4";
  Process process(CAMCTL_AR,
                  {"--video", video.string(), "--card", card(), "--model", model().string(),
                   "--fov", "50", "-o", output.string()},
                  logs());
  // Wait until the tool has started writing (its temporary output exists), then Ctrl-C.
  for (int i = 0; i < 4000 && listing(out()).empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(process.pid(), SIGINT);
  const ToolResult result = process.wait(kToolTimeout);
  // Either it finished first (0) or it stopped and finalized the frames so far (130);
  // never a temporary or a corrupt file.
  ASSERT_TRUE(result.status == 0 || result.status == 130) << result.status << result.err;
  const auto names = listing(out());
  if (names.empty()) {
    EXPECT_NE(result.out.find("removed"), std::string::npos) << result.out;
  } else {
    ASSERT_EQ(names, std::vector<std::string>{"ar.mp4"});
    const int frames = frameCount(output);
    EXPECT_GT(frames, 0);
    EXPECT_LE(frames, 90);
    if (result.status == 130) {
      EXPECT_NE(result.out.find("interrupted"), std::string::npos);
    }
  }
}

TEST_F(CamctlAr, FullDiskIsAnErrorAndLeavesNothing) {
  // Writes fail past 8 KiB, as on a full disk: the checked writes of the video notice;
  // neither the video nor its diagnostics are left.
  const fs::path video = makeVideo("clip.mp4", kFrames);
  const std::string o = (out() / "ar.mp4").string();
  const camctl_test::Command limited = camctl_test::withFileSizeLimit(
      8, CAMCTL_AR,
      {"--video", video.string(), "--card", card(), "--model", model().string(), "-o", o,
       "--diagnostics", (out() / "ar.csv").string()});
  const ToolResult result = Process(limited.program, limited.args, logs()).wait(kToolTimeout);
  expectOneLineError(result, "cannot write output '" + o + "': the video is incomplete");
}

TEST_F(CamctlAr, BadInputsGiveOneLineAndLeaveNothing) {
  const fs::path video = makeVideo("clip.mp4", 3);
  const std::string o = (out() / "ar.mp4").string();
  const auto args = [&](const std::string& v, const std::string& c, const std::string& m,
                        const std::string& output) {
    return std::vector<std::string>{"--video", v, "--card", c, "--model", m, "-o", output};
  };
  // Missing and corrupt videos.
  expectOneLineError(run(args((_root / "none.mp4").string(), card(), model().string(), o)),
                     "none.mp4': no such file");
  std::ofstream(_root / "corrupt.mp4") << "this is not a video\n";
  expectOneLineError(run(args((_root / "corrupt.mp4").string(), card(), model().string(), o)),
                     "corrupt.mp4': cannot decode");
  // A video without the marker in any frame.
  const fs::path plain = makeVideo("plain.mp4", 3, false);
  expectOneLineError(run(args(plain.string(), card(), model().string(), o)), "no marker card");
  // Bad card files.
  std::ofstream(_root / "card.json") << "{\"format\": \"camctl-marker-card\", \"version\": 1,";
  expectOneLineError(run(args(video.string(), (_root / "card.json").string(), model().string(), o)),
                     "card.json");
  expectOneLineError(
      run(args(video.string(), (_root / "nocard.json").string(), model().string(), o)),
      "nocard.json': no such file");
  // Unreadable and missing models.
  std::ofstream(_root / "broken.osgt") << "#Ascii Scene\nnonsense {\n";
  expectOneLineError(run(args(video.string(), card(), (_root / "broken.osgt").string(), o)),
                     "broken.osgt");
  expectOneLineError(run(args(video.string(), card(), (_root / "nomodel.obj").string(), o)),
                     "nomodel.obj': no such file");
  // Unwritable outputs.
  expectOneLineError(
      run(args(video.string(), card(), model().string(), (out() / "no/ar.mp4").string())),
      "does not exist");
  expectOneLineError(run(args(video.string(), card(), model().string(), out().string() + "/")),
                     "cannot write output");
  expectOneLineError(
      run(args(video.string(), card(), model().string(), (out() / "ar.png").string())),
      ".mp4, .mkv or .avi");
  // Bad options.
  auto bad = args(video.string(), card(), model().string(), o);
  bad.insert(bad.end(), {"--balance", "lut"});
  expectOneLineError(run(bad), "--balance");
  bad = args(video.string(), card(), model().string(), o);
  bad.insert(bad.end(), {"--fov", "0"});
  expectOneLineError(run(bad), "--fov");
  for (const char* decimate : {"0.5", "-1", "9"}) {
    bad = args(video.string(), card(), model().string(), o);
    bad.insert(bad.end(), {"--decimate", decimate});
    expectOneLineError(run(bad), "--decimate");
  }
  bad = args(video.string(), card(), model().string(), o);
  bad.insert(bad.end(), {"--intrinsics", (_root / "cam.yml").string()});
  expectOneLineError(run(bad), "cam.yml': no such file");
  expectOneLineError(run({"--video", video.string(), "-o", o}), "missing --card");
  expectOneLineError(run({"--frobnicate"}), "unknown option");
  // A forgotten value is an error, not a value called "--card".
  expectOneLineError(run(args("--card", card(), model().string(), o)),
                     "option '--video' needs a value");
  expectOneLineError(run({"--video", video.string(), "stray"}), "unexpected argument 'stray'");
}

namespace {

// Intrinsics of a sample video's simulated camera (its truth row) as an OpenCV file.
void writeIntrinsics(const fs::path& file, const std::vector<std::string>& header,
                     const std::vector<std::string>& row, int width, int height) {
  const auto col = [&](const std::string& name) {
    return std::find(header.begin(), header.end(), name) - header.begin();
  };
  cv::FileStorage storage(file.string(), cv::FileStorage::WRITE);
  storage << "image_width" << width << "image_height" << height;
  storage << "camera_matrix"
          << cv::Mat(cv::Matx33d(std::stod(row[col("fx")]), 0, std::stod(row[col("cx")]), 0,
                                 std::stod(row[col("fy")]), std::stod(row[col("cy")]), 0, 0, 1));
}

}  // namespace

TEST_F(CamctlAr, TracksAPlanarTargetOnASampleVideoWithTrueCorners) {
#ifndef CAMCTL_MAKE_SAMPLE_VIDEO
  CAMCTL_REQUIRE_TEST_DATA(false, "the tool camctl-make-sample-video",
                           "configure with -DCAMCTL_BUILD_TOOLS=ON");
#else
  const fs::path data = camctl_test::skimageData();
  CAMCTL_REQUIRE_TEST_DATA(!data.empty(), "python3-skimage's CC0 photographs",
                           camctl_test::kSkimageProvider);
  const std::string coffee = (data / "coffee.png").string();
  const fs::path video = _root / "target.mp4";
  constexpr int kClipFrames = 20;
  const ToolResult made = Process(CAMCTL_MAKE_SAMPLE_VIDEO,
                                  {"--target", coffee, "--target-width", "0.21", "-o",
                                   video.string(), "--frames", std::to_string(kClipFrames),
                                   "--size", "320x240", "--supersample", "1", "--seed", "4"},
                                  logs())
                              .wait(kToolTimeout);
  ASSERT_EQ(made.status, 0) << made.err;
  const auto truth = readCsv(video.string() + ".truth.csv");
  ASSERT_EQ(truth.size(), std::size_t(kClipFrames + 1));
  const fs::path intrinsics = _root / "camera.yml";
  writeIntrinsics(intrinsics, truth[0], truth[1], 320, 240);
  const fs::path output = out() / "ar.mp4", csv = out() / "ar.csv";
  const ToolResult result =
      run({"--video", video.string(), "--target", coffee, "--target-width", "0.21", "--model",
           model().string(), "--intrinsics", intrinsics.string(), "-o", output.string(),
           "--diagnostics", csv.string(), "--samples", "120"});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(frameCount(output), kClipFrames);
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), std::size_t(kClipFrames + 1));
  const auto column = [](const std::vector<std::string>& header, const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return std::size_t(it - header.begin());
  };
  for (const char* name : {"detected", "confidence", "c0x", "c0y", "c1x", "c1y", "c2x", "c2y",
                           "c3x", "c3y", "features", "feature_inliers", "detect_ms"})
    column(rows[0], name);
  int visible = 0, tracked = 0;
  double errorSum = 0.0;
  for (int f = 1; f <= kClipFrames; ++f) {
    const auto& row = rows[f];
    if (row[column(rows[0], "detected")] == "1") {
      const double confidence = std::stod(row[column(rows[0], "confidence")]);
      EXPECT_GT(confidence, 0.0) << f;
      EXPECT_LE(confidence, 1.0) << f;
      EXPECT_GE(std::stoi(row[column(rows[0], "feature_inliers")]), 15) << f;
    }
    if (truth[f][column(truth[0], "marker_visible")] != "1") continue;
    ++visible;
    if (row[column(rows[0], "detected")] != "1") continue;
    ++tracked;
    // The corners against the truth's (the true pose projected).
    double frameError = 0.0;
    for (const char* c : {"c0x", "c0y", "c1x", "c1y", "c2x", "c2y", "c3x", "c3y"}) {
      const double d =
          std::stod(row[column(rows[0], c)]) - std::stod(truth[f][column(truth[0], c)]);
      frameError += d * d;
    }
    errorSum += std::sqrt(frameError / 4.0);
  }
  ASSERT_GE(visible, kClipFrames / 2);
  EXPECT_GE(tracked, visible - 1) << "of " << visible;
  EXPECT_LT(errorSum / std::max(tracked, 1), 2.0) << "mean corner error, px";
#endif
}

TEST_F(CamctlAr, BadTargetInputsGiveOneLineAndLeaveNothing) {
  const fs::path data = camctl_test::skimageData();
  CAMCTL_REQUIRE_TEST_DATA(!data.empty(), "python3-skimage's CC0 photographs",
                           camctl_test::kSkimageProvider);
  const std::string coffee = (data / "coffee.png").string();
  const fs::path video = makeVideo("card.mp4", 3);  // the card, not the photograph
  const std::string o = (out() / "ar.mp4").string();
  const auto args = [&](const std::string& target, const std::string& width) {
    return std::vector<std::string>{
        "--video", video.string(), "--target",       target, "--target-width",
        width,     "--model",      model().string(), "-o",   o};
  };
  // No texture, and too small: named, with the count.
  const std::string plain = (_root / "plain.png").string();
  ASSERT_TRUE(cv::imwrite(plain, cv::Mat(300, 400, CV_8UC3, cv::Scalar(40, 120, 200))));
  expectOneLineError(run(args(plain, "0.2")),
                     "target image '" + plain + "': only 0 orb features (needs at least 40)");
  auto akaze = args(plain, "0.2");
  akaze.insert(akaze.end(), {"--features", "akaze"});
  expectOneLineError(run(akaze), "only 0 akaze features");
  const std::string tiny = (_root / "tiny.png").string();
  cv::Mat small;
  cv::resize(cv::imread(coffee), small, cv::Size(20, 14), 0, 0, cv::INTER_AREA);
  ASSERT_TRUE(cv::imwrite(tiny, small));
  expectOneLineError(run(args(tiny, "0.2")), "target image '" + tiny + "': too small (20x14");
  expectOneLineError(run(args((_root / "none.png").string(), "0.2")), "none.png': no such file");
  // Never found in the video: exit 2, no output.
  expectOneLineError(run(args(coffee, "0.21")),
                     "the target '" + coffee + "' is not found in any of its 3 frames");
  // A width that is not positive, or none.
  expectOneLineError(run(args(coffee, "0")), "--target-width");
  expectOneLineError(run(args(coffee, "-0.2")), "--target-width");
  expectOneLineError(
      run({"--video", video.string(), "--target", coffee, "--model", model().string(), "-o", o}),
      "--target needs --target-width");
  // The card and a target together.
  auto both = args(coffee, "0.21");
  both.insert(both.end(), {"--card", card()});
  expectOneLineError(run(both), "give either --card or --target, not both");
  // Target options with the card.
  expectOneLineError(run({"--video", video.string(), "--card", card(), "--target-width", "0.2",
                          "--model", model().string(), "-o", o}),
                     "--target-width and --features need --target");
  auto features = args(coffee, "0.21");
  features.insert(features.end(), {"--features", "sift"});
  expectOneLineError(run(features), "--features");
}
