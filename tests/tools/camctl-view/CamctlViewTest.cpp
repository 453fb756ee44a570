// Runs the real camctl-view binary on small hand-made scenes and checks what it writes
// (images, image sequences, videos) and how it fails: exit status 2, one line on stderr
// naming the bad input, and nothing left in the output folder.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <osg/Geode>
#include <osg/Matrixd>
#include <osg/Quat>
#include <osg/ShapeDrawable>
#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "FileSizeLimit.h"
#include "ToolProcess.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/RoadmapBuilder.h"
#include "camctl/planning/RoadmapFile.h"
#include "osgCamCtl/SceneCollision.h"

namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 64, kHeight = 48;
const cv::Vec3b kBackground(102, 51, 51);  // osgviewer's (0.2, 0.2, 0.4) as BGR

using Result = camctl_test::ToolResult;

using camctl_test::Environment;
using camctl_test::listing;
using Process = camctl_test::ToolProcess;

osg::ref_ptr<osg::ShapeDrawable> shape(osg::Shape* s, const osg::Vec4& color) {
  osg::ref_ptr<osg::ShapeDrawable> drawable = new osg::ShapeDrawable(s);
  drawable->setColor(color);
  return drawable;
}

class CamctlView : public ::testing::Test {
 protected:
  void SetUp() override {
    char name[] = "/tmp/camctl_view_test_XXXXXX";
    ASSERT_NE(mkdtemp(name), nullptr);
    _root = name;
    fs::create_directories(models());
    fs::create_directories(out());
    fs::create_directories(logs());
    // A lit red 2x2x2 box at the origin; seen from (0,-10,0) it fills the middle of the
    // frame. The marks model adds a green ball above it and a small blue box to its
    // right (+x), so flips and mirrors of the picture are caught, and so that an orbit
    // sees something different in every direction.
    osg::ref_ptr<osg::Geode> box = new osg::Geode;
    box->addDrawable(shape(new osg::Box(osg::Vec3(0, 0, 0), 2.0f), {1, 0, 0, 1}));
    ASSERT_TRUE(osgDB::writeNodeFile(*box, (models() / "box.osgt").string()));
    osg::ref_ptr<osg::Geode> marks = new osg::Geode;
    marks->addDrawable(shape(new osg::Sphere(osg::Vec3(0, 0, 1.8f), 0.5f), {0, 1, 0, 1}));
    marks->addDrawable(shape(new osg::Box(osg::Vec3(2.0f, 0, 0), 0.6f), {0, 0, 1, 1}));
    ASSERT_TRUE(osgDB::writeNodeFile(*marks, (models() / "marks.osgt").string()));
  }
  void TearDown() override {
    std::error_code error;
    fs::permissions(out(), fs::perms::owner_all, fs::perm_options::add, error);
    fs::remove_all(_root, error);
  }

  fs::path models() const { return _root / "models"; }
  fs::path out() const { return _root / "out"; }
  fs::path logs() const { return _root / "logs"; }
  std::string model(const std::string& name) const { return (models() / name).string(); }
  std::string output(const std::string& name) const { return (out() / name).string(); }

  Result runView(const std::vector<std::string>& args, const Environment& env = {},
                 const fs::path& cwd = {}) {
    return Process(CAMCTL_VIEW, args, logs(), env, cwd).wait();
  }

  // box + marks at 64x48, with the camera and output arguments `args`.
  Result runSmall(std::vector<std::string> args) {
    args.insert(args.begin(), {model("box.osgt"), model("marks.osgt"), "--size", "64x48"});
    return runView(args);
  }

  // The fixed front view of box + marks used by several tests.
  std::vector<std::string> frontView(const std::string& out) {
    return {model("box.osgt"),
            model("marks.osgt"),
            "--size",
            std::to_string(kWidth) + "x" + std::to_string(kHeight),
            "--eye",
            "0,-10,0",
            "--center",
            "0,0,0",
            "--up",
            "0,0,1",
            "--out",
            out};
  }

  // Every error path: exit 2, exactly one line on stderr that is ours and names `input`
  // and says `what`, nothing at all in the output folder (no result, no temporary).
  void expectError(const std::vector<std::string>& args, const std::string& input,
                   const std::string& what, const Environment& env = {}, bool onlyLine = true) {
    const Result run = runView(args, env);
    SCOPED_TRACE("stderr: " + run.err);
    EXPECT_EQ(run.status, 2);
    const std::vector<std::string> lines = run.errLines();
    ASSERT_FALSE(lines.empty());
    if (onlyLine) {
      EXPECT_EQ(lines.size(), 1u);
    }
    const std::string& line = lines.back();
    EXPECT_EQ(line.rfind("camctl-view: ", 0), 0u) << line;
    EXPECT_NE(line.find(input), std::string::npos) << "does not name '" << input << "': " << line;
    EXPECT_NE(line.find(what), std::string::npos) << "does not say '" << what << "': " << line;
    int ours = 0;
    for (const std::string& l : lines) ours += l.rfind("camctl-view:", 0) == 0;
    EXPECT_EQ(ours, 1);
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_TRUE(listing(out()).empty())
        << "left behind: " << ::testing::PrintToString(listing(out()));
  }

  fs::path _root;
};

bool near(const cv::Vec3b& a, const cv::Vec3b& b, int tolerance = 2) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(a[c]) - int(b[c])) > tolerance) return false;
  return true;
}

// Mostly one channel: a lit face of a pure-color material.
bool dominant(const cv::Vec3b& bgr, int channel) {
  for (int c = 0; c < 3; ++c)
    if (c != channel && !(bgr[channel] > 120 && bgr[c] < 60)) return false;
  return true;
}

double difference(const cv::Mat& a, const cv::Mat& b) {
  return cv::norm(a, b, cv::NORM_L1);
}

}  // namespace

TEST_F(CamctlView, RendersTheModelsIntoAPngOfTheRightSize) {
  const Result run = runView(frontView(output("front.png")));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(listing(out()), std::vector<std::string>{"front.png"});
  const cv::Mat image = cv::imread(output("front.png"), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, kWidth);
  EXPECT_EQ(image.rows, kHeight);
  ASSERT_EQ(image.type(), CV_8UC3);
  const auto at = [&](int x, int y) { return image.at<cv::Vec3b>(y, x); };  // top-down
  EXPECT_TRUE(dominant(at(32, 24), 2)) << "center should be the red box: " << at(32, 24);
  EXPECT_TRUE(dominant(at(32, 7), 1)) << "green ball above the box: " << at(32, 7);
  EXPECT_TRUE(dominant(at(51, 24), 0)) << "blue box right of the red one: " << at(51, 24);
  for (auto [x, y] :
       {std::pair{0, 0}, {kWidth - 1, 0}, {0, kHeight - 1}, {kWidth - 1, kHeight - 1}})
    EXPECT_TRUE(near(at(x, y), kBackground)) << "corner " << x << "," << y << ": " << at(x, y);
}

TEST_F(CamctlView, DefaultsToTheHomePositionAndOutPng) {
  // No camera options: osgviewer's home position; no --out: out.png in the current folder.
  const Result run = runView({model("box.osgt"), "--size", "64x48"}, {}, out());
  ASSERT_EQ(run.status, 0) << run.err;
  const cv::Mat image = cv::imread(output("out.png"));
  ASSERT_EQ(image.size(), cv::Size(64, 48));
  EXPECT_TRUE(dominant(image.at<cv::Vec3b>(24, 32), 2)) << image.at<cv::Vec3b>(24, 32);
  EXPECT_TRUE(near(image.at<cv::Vec3b>(0, 0), kBackground));
  EXPECT_TRUE(near(image.at<cv::Vec3b>(47, 63), kBackground));
}

TEST_F(CamctlView, PatternWritesOnePngPerFrame) {
  std::vector<std::string> args = {model("box.osgt"),   model("marks.osgt"), "--size", "64x48",
                                   "--orbit",           "--frames",          "5",      "--out",
                                   output("f_%04d.png")};
  const Result run = runView(args);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(listing(out()), (std::vector<std::string>{"f_0000.png", "f_0001.png", "f_0002.png",
                                                      "f_0003.png", "f_0004.png"}));
  for (const std::string& name : listing(out()))
    EXPECT_EQ(cv::imread(output(name)).size(), cv::Size(64, 48)) << name;
}

TEST_F(CamctlView, SingleNameWithManyFramesHoldsTheLastFrame) {
  ASSERT_EQ(runSmall({"--orbit", "--frames", "3", "--out", output("all_%d.png")}).status, 0);
  ASSERT_EQ(runSmall({"--orbit", "--frames", "3", "--out", output("last.png")}).status, 0);
  // Frames are addressed by index, so the same orbit renders the same pictures.
  EXPECT_EQ(difference(cv::imread(output("last.png")), cv::imread(output("all_2.png"))), 0.0);
  EXPECT_GT(difference(cv::imread(output("last.png")), cv::imread(output("all_0.png"))), 0.0);
}

TEST_F(CamctlView, VideoHasOneFramePerRenderedFrame) {
  for (const char* name : {"clip.mp4", "clip.avi"}) {
    const Result run = runSmall({"--orbit", "--frames", "7", "--out", output(name)});
    ASSERT_EQ(run.status, 0) << run.err;
    cv::VideoCapture video(output(name));
    ASSERT_TRUE(video.isOpened()) << name;
    int frames = 0;
    for (cv::Mat frame; video.read(frame); ++frames)
      EXPECT_EQ(frame.size(), cv::Size(64, 48)) << name;
    EXPECT_EQ(frames, 7) << name;
    EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_COUNT), 7.0) << name;
    EXPECT_NEAR(video.get(cv::CAP_PROP_FPS), 30.0, 1e-3) << name;
  }
  EXPECT_EQ(listing(out()), (std::vector<std::string>{"clip.avi", "clip.mp4"}));
}

TEST_F(CamctlView, PathAndOrbitMoveTheCamera) {
  // The camera looks along +y (a +90° turn about x takes its -z view axis to +y) and slides
  // from x = -1 to x = +1 at y = -10, then rises.
  const fs::path path = models() / "slide.path";
  std::ofstream(path) << "# time x y z qx qy qz qw\n"
                      << "0 -1 -10 0 0.70710678 0 0 0.70710678\n"
                      << "1  1 -10 0 0.70710678 0 0 0.70710678\n"
                      << "2  1 -10 3 0.70710678 0 0 0.70710678";  // no final newline
  ASSERT_EQ(
      runSmall({"--path", path.string(), "--frames", "3", "--out", output("path_%d.png")}).status,
      0);
  ASSERT_EQ(runSmall({"--orbit", "--frames", "3", "--out", output("orbit_%d.png")}).status, 0);
  std::vector<cv::Mat> path3, orbit3;
  for (int i = 0; i < 3; ++i) {
    path3.push_back(cv::imread(output("path_" + std::to_string(i) + ".png")));
    orbit3.push_back(cv::imread(output("orbit_" + std::to_string(i) + ".png")));
    ASSERT_FALSE(path3.back().empty() || orbit3.back().empty());
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      EXPECT_GT(difference(path3[i], path3[j]), 1000.0) << "path frames " << i << ", " << j;
      EXPECT_GT(difference(orbit3[i], orbit3[j]), 1000.0) << "orbit frames " << i << ", " << j;
    }
    EXPECT_GT(difference(path3[i], orbit3[i]), 1000.0) << "frame " << i;
  }
  // Path frame 1 is the control point at t = 1: camera at x = +1, so the red box (at the
  // origin) is left of the center; at t = 0 it is right of the center.
  EXPECT_TRUE(dominant(path3[1].at<cv::Vec3b>(24, 24), 2)) << path3[1].at<cv::Vec3b>(24, 24);
  EXPECT_TRUE(dominant(path3[0].at<cv::Vec3b>(24, 40), 2)) << path3[0].at<cv::Vec3b>(24, 40);
}

TEST_F(CamctlView, StatsPrintsFrameTimes) {
  std::vector<std::string> args = frontView(output("s.png"));
  args.insert(args.end(), {"--frames", "4", "--stats"});
  const Result run = runView(args);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(std::regex_search(
      run.out,
      std::regex(R"(frames 4: mean [0-9.]+ ms, median [0-9.]+ ms, min [0-9.]+ ms, [0-9.]+ fps)")))
      << run.out;
  // Without --stats nothing goes to stdout.
  EXPECT_TRUE(runView(frontView(output("t.png"))).out.empty());
}

TEST_F(CamctlView, HelpGoesToStdout) {
  const Result run = runView({"--help"});
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("usage: camctl-view"), std::string::npos);
  EXPECT_TRUE(run.err.empty());
}

TEST_F(CamctlView, BadModelsAreNamed) {
  const std::string box = model("box.osgt");
  const std::string target = output("x.png");
  std::ofstream(models() / "garbage.osgt") << "this is not an OpenSceneGraph file\n{ { {\n";
  std::ofstream(models() / "garbage.obj") << "\x01\x02 not obj\n";
  std::ofstream(models() / "garbage.3ds") << "not a 3ds file";
  std::ofstream(models() / "model.unknownext") << "whatever";
  std::ofstream(models() / "noextension") << "whatever";
  expectError({model("missing.osgt"), "--out", target}, model("missing.osgt"), "file not found");
  expectError({box, model("missing.osgt"), "--out", target}, model("missing.osgt"),
              "file not found");
  expectError({model("garbage.osgt"), "--out", target}, model("garbage.osgt"), "cannot read model");
  expectError({model("garbage.obj"), "--out", target}, model("garbage.obj"), "cannot read model");
  expectError({model("garbage.3ds"), "--out", target}, model("garbage.3ds"), "cannot read model");
  expectError({model("model.unknownext"), "--out", target}, model("model.unknownext"),
              "no osgDB plugin reads '.unknownext' files");
  expectError({model("noextension"), "--out", target}, model("noextension"), "no file extension");
  expectError({models().string(), "--out", target}, models().string(), "is a directory");
  expectError({"--out", target}, "no model given", "usage");
  // A crafted Quake 3 level (an IBSP v46 header whose faces lump claims a gigabyte): refused
  // before OSG's bsp plugin would trust the directory.
  std::string crafted = "IBSP";
  crafted.append("\x2e\0\0\0", 4);
  for (int lump = 0; lump < 17; ++lump)
    crafted.append(lump == 13 ? std::string("\x90\0\0\0\0\0\0\x40", 8) : std::string(8, '\0'));
  std::ofstream(models() / "crafted.bsp", std::ios::binary) << crafted;
  expectError({model("crafted.bsp"), "--out", target}, model("crafted.bsp"),
              "faces lump lies outside the file");
}

TEST_F(CamctlView, BadOptionsAreNamed) {
  const std::string box = model("box.osgt"), target = output("x.png");
  // The full variety of malformed values is in ViewOptionsTest; here one of each kind
  // goes through the binary.
  for (const char* size : {"0x0", "abc", "-64x48", "100000x100000"})
    expectError({box, "--size", size, "--out", target}, std::string("'") + size + "'", "--size");
  for (const char* frames : {"0", "abc", "1.5"})
    expectError({box, "--frames", frames, "--out", target}, "--frames", "bad value");
  for (const char* vector : {"1,2", "a,b,c"})
    expectError({box, "--eye", vector, "--out", target}, "--eye", "bad value");
  expectError({box, "--center", "1,2,3,4", "--out", target}, "--center", "bad value");
  expectError({box, "--up", "0,0,0", "--out", target}, "--up", "zero");
  expectError({box, "--eye", "0,0,5", "--center", "0,0,0", "--out", target}, "--up", "parallel");
  expectError({box, "--eye", "1,1,1", "--center", "1,1,1", "--out", target}, "eye and center",
              "same point");
  expectError({box, "--bogus", "--out", target}, "'--bogus'", "unknown option");
  expectError({box, "--out", target, "--size"}, "'--size'", "needs a value");
  expectError({box, "--size", "--out", target}, "'--size'", "needs a value");
  expectError({box, "--orbit", "--eye", "1,2,3", "--out", target}, "--orbit", "exclude");
  expectError({box, "--orbit=yes", "--out", target}, "--orbit", "takes no value");
}

TEST_F(CamctlView, BadPathFilesAreNamed) {
  const std::string box = model("box.osgt"), target = output("x.png");
  const auto pathFile = [&](const std::string& name, const std::string& text) {
    std::ofstream(models() / name) << text;
    return model(name);
  };
  expectError({box, "--path", model("nope.path"), "--out", target}, model("nope.path"),
              "file not found");
  const std::string garbled = pathFile("garbled.path", "0 0 0 0 0 0 0 1\nhello world\n");
  expectError({box, "--path", garbled, "--out", target}, garbled, "line 2");
  const std::string shortLine = pathFile("short.path", "0 0 0 0 0 0 0\n");
  expectError({box, "--path", shortLine, "--out", target}, shortLine, "line 1");
  const std::string empty = pathFile("empty.path", "\n# nothing\n");
  expectError({box, "--path", empty, "--out", target}, empty, "no control points");
  const std::string backwards = pathFile("backwards.path", "1 0 0 0 0 0 0 1\n0 0 0 0 0 0 0 1\n");
  expectError({box, "--path", backwards, "--out", target}, backwards, "does not increase");
  const std::string zero = pathFile("zero.path", "0 0 0 0 0 0 0 0\n");
  expectError({box, "--path", zero, "--out", target}, zero, "quaternion");
  expectError({box, "--path", models().string(), "--out", target}, models().string(),
              "is a directory");
}

TEST_F(CamctlView, UnwritableOutputsAreNamed) {
  const std::string box = model("box.osgt");
  expectError({box, "--out", output("no/such/folder/x.png")}, output("no/such/folder/x.png"),
              "does not exist");
  expectError({box, "--out", output("x.xyz")}, output("x.xyz"), "unsupported output format");
  expectError({box, "--out", output("noextension")}, output("noextension"),
              "unsupported output format");
  expectError({box, "--out", out().string()}, out().string(), "cannot write output");
  expectError({box, "--out", output("f_%s.png")}, output("f_%s.png"), "bad frame pattern");
  expectError({box, "--out", output("f_%d_%d.png")}, output("f_%d_%d.png"), "bad frame pattern");
  expectError({box, "--out", output("f_%04d.mp4")}, output("f_%04d.mp4"), "image extension");
  expectError({box, "--size", "63x47", "--out", output("odd.mp4")}, output("odd.mp4"), "even");
  fs::create_directories(out() / "taken.png");  // a folder where the file should go
  const Result run = runView({box, "--out", output("taken.png")});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("is a directory"), std::string::npos) << run.err;
  EXPECT_EQ(listing(out()), std::vector<std::string>{"taken.png"});
  fs::remove(out() / "taken.png");

  // A read-only folder. root may write anyway, so there use sysfs, which refuses new files
  // to everybody.
  if (geteuid() != 0) {
    fs::permissions(out(), fs::perms::owner_read | fs::perms::owner_exec);
    expectError({box, "--out", output("x.png")}, output("x.png"), "Permission denied");
    expectError({box, "--frames", "2", "--out", output("x.mp4")}, output("x.mp4"),
                "Permission denied");
    fs::permissions(out(), fs::perms::owner_all);
  } else {
    expectError({box, "--out", "/sys/camctl-view-test.png"}, "/sys/camctl-view-test.png",
                "Permission denied");
    expectError({box, "--out", "/sys/camctl-view-test_%03d.png"}, "/sys/camctl-view-test_%03d.png",
                "Permission denied");
  }
}

TEST_F(CamctlView, FullDiskIsAnErrorAndLeavesNothing) {
  // Writes fail past a few KiB, as on a full disk: a video whose index never reached the
  // disk, a PNG cut short, a frame of a sequence. Each is exit 2 and one line, never a
  // broken file with exit 0.
  const std::string box = model("box.osgt");
  struct Case {
    std::vector<std::string> args;
    std::string output, what;
  };
  const std::vector<Case> cases = {
      {{"--orbit", "--frames", "200", "--size", "160x120"}, output("full.mp4"), "incomplete"},
      {{"--orbit", "--frames", "200", "--size", "160x120"}, output("full.avi"), "incomplete"},
      {{"--size", "640x480"}, output("full.png"), "write failed"},
      {{"--orbit", "--frames", "4", "--size", "640x480"}, output("full_%02d.png"), "write failed"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.output);
    std::vector<std::string> args = c.args;
    args.insert(args.begin(), box);
    args.insert(args.end(), {"--out", c.output});
    const camctl_test::Command limited = camctl_test::withFileSizeLimit(4, CAMCTL_VIEW, args);
    const Result run = Process(limited.program, limited.args, logs()).wait();
    EXPECT_EQ(run.status, 2) << run.err;
    ASSERT_FALSE(run.errLines().empty());
    const std::string line = run.errLines().back();
    EXPECT_EQ(line.rfind("camctl-view: cannot write output '" + c.output + "'", 0), 0u) << line;
    EXPECT_NE(line.find(c.what), std::string::npos) << line;
    EXPECT_TRUE(listing(out()).empty()) << ::testing::PrintToString(listing(out()));
  }
  // The same runs without the limit succeed: it was the disk.
  const Result run = runView({box, "--orbit", "--frames", "200", "--size", "160x120", "--out",
                              output("whole.mp4")});
  EXPECT_EQ(run.status, 0) << run.err;
  cv::VideoCapture video(output("whole.mp4"));
  EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_COUNT), 200);
}

TEST_F(CamctlView, NoEglIsAClearError) {
  // glvnd finds no EGL vendor library: no display at all.
  expectError(frontView(output("x.png")), "headless GL context", "no EGL display",
              {{"__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl_vendor.json"}});
  // Mesa is there but cannot load its drivers: eglInitialize fails. Mesa prints its own
  // warnings first; ours must still be the last line.
  expectError(frontView(output("x.mp4")), "headless GL context", "no EGL display",
              {{"LIBGL_DRIVERS_PATH", "/nonexistent"}, {"GBM_BACKENDS_PATH", "/nonexistent"}},
              /*onlyLine*/ false);
}

TEST_F(CamctlView, InterruptedRunLeavesNothing) {
  // A long sequence, stopped with SIGINT once its first frames exist as temporaries.
  Process process(CAMCTL_VIEW,
                  {model("box.osgt"), "--size", "64x48", "--orbit", "--frames", "1000000", "--out",
                   output("long_%07d.png")},
                  logs());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (listing(out()).size() < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GE(listing(out()).size(), 3u) << "no frames appeared";
  for (const std::string& name : listing(out())) EXPECT_EQ(name.rfind(".long_", 0), 0u) << name;
  kill(process.pid(), SIGINT);
  const Result run = process.wait(std::chrono::seconds(30));
  EXPECT_EQ(run.status, 130) << run.err;
  EXPECT_NE(run.err.find("interrupted"), std::string::npos) << run.err;
  EXPECT_TRUE(listing(out()).empty()) << ::testing::PrintToString(listing(out()));
}

// --- stereo (thesis ch. 4) ------------------------------------------------------------------

namespace {

// A small screen seen from a normal distance: disparities of several pixels even at 64 px.
const std::vector<std::string> kStrongStereo = {"--display", "10,65,6.5", "--target-range",
                                                "-10,15"};

// The stereo scene: a lit white box at the origin, seen obliquely from (4,-10,3), in front
// of an unlit wall 40 units behind it in exactly the background color. The wall makes the
// scene deep (the box lies at the front of the depth range: crossed disparity) but is
// invisible in the pictures, so the box's silhouette is all that differs from the
// background, in every channel alike.
class CamctlViewStereo : public CamctlView {
 protected:
  void SetUp() override {
    CamctlView::SetUp();
    osg::ref_ptr<osg::Group> scene = new osg::Group;
    osg::ref_ptr<osg::Geode> box = new osg::Geode;
    box->addDrawable(shape(new osg::Box(osg::Vec3(0, 0, 0), 2.0f), {1, 1, 1, 1}));
    scene->addChild(box.get());
    osg::ref_ptr<osg::Geode> wall = new osg::Geode;
    wall->addDrawable(
        shape(new osg::Box(osg::Vec3(0, 40, 0), 400.0f, 1.0f, 400.0f), {0.2f, 0.2f, 0.4f, 1}));
    wall->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    scene->addChild(wall.get());
    ASSERT_TRUE(osgDB::writeNodeFile(*scene, (models() / "stereo.osgt").string()));
  }

  std::vector<std::string> stereoView(const std::string& layout, const std::string& out, bool fixed,
                                      const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {model("stereo.osgt"),
                                     "--size",
                                     "64x48",
                                     "--eye",
                                     "4,-10,3",
                                     "--center",
                                     "0,0,0",
                                     "--up",
                                     "0,0,1",
                                     "--stereo",
                                     layout,
                                     "--out",
                                     output(out)};
    args.insert(args.end(), kStrongStereo.begin(), kStrongStereo.end());
    args.insert(args.end(), extra.begin(), extra.end());
    if (fixed) args.push_back("--fixed-stereo");
    return args;
  }
};

// The box differs from the background (51, 51, 102 in R, G, B) in channel `c` (BGR order).
bool boxIn(const cv::Vec3b& bgr, int c) {
  return std::abs(int(bgr[c]) - int(kBackground[c])) > 30;
}

// Mean x (pixel centres) of the box pixels of channel `c` in a region of a top-down
// image; NaN when there are none.
double boxCentroidX(const cv::Mat& image, int c) {
  double sum = 0.0;
  int count = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      if (boxIn(image.at<cv::Vec3b>(y, x), c)) {
        sum += x + 0.5;
        ++count;
      }
  return count ? sum / count : std::nan("");
}

// Screen disparity (right eye minus left eye, pixels) of the box in an anaglyph: red is
// the left eye, green (and blue) the right eye.
double anaglyphDisparity(const cv::Mat& image) {
  return boxCentroidX(image, 1) - boxCentroidX(image, 2);
}

}  // namespace

TEST_F(CamctlViewStereo, AnaglyphShowsTheEyesInRedAndCyan) {
  const Result controlled = runView(stereoView("anaglyph", "controlled.png", false));
  ASSERT_EQ(controlled.status, 0) << controlled.err;
  const Result osg = runView(stereoView("anaglyph", "fixed.png", true));
  ASSERT_EQ(osg.status, 0) << osg.err;
  const cv::Mat anaglyph = cv::imread(output("controlled.png"));
  const cv::Mat fixedImage = cv::imread(output("fixed.png"));
  ASSERT_EQ(anaglyph.size(), cv::Size(64, 48));
  ASSERT_EQ(fixedImage.size(), cv::Size(64, 48));
  // The box lies at the front of the scene depth range, perceived in front of the screen
  // (toward z1 = -10 cm): crossed (negative) disparity, the right eye's image to the left.
  const double disparity = anaglyphDisparity(anaglyph);
  EXPECT_LT(disparity, -2.0);
  // Where the eyes disagree the pixel is the box in one channel and the background in
  // the other: red-only (left eye sees the box) and cyan-only pixels.
  int redOnly = 0, cyanOnly = 0;
  for (int y = 0; y < anaglyph.rows; ++y)
    for (int x = 0; x < anaglyph.cols; ++x) {
      const cv::Vec3b p = anaglyph.at<cv::Vec3b>(y, x);
      redOnly += boxIn(p, 2) && !boxIn(p, 1);
      cyanOnly += boxIn(p, 1) && !boxIn(p, 2);
    }
  EXPECT_GT(redOnly, 10);
  EXPECT_GT(cyanOnly, 10);
  // OSG's own stereo (osg::DisplaySettings, SceneView's eyes) with the same first-frame
  // calibration shows the same disparity.
  EXPECT_NEAR(anaglyphDisparity(fixedImage), disparity, 0.75);
}

TEST_F(CamctlViewStereo, SideBySideAndTopBottomSqueezeBothEyesIntoTheFrame) {
  // sbs with the controller, tb with OSG's fixed stereo: each half holds one eye.
  ASSERT_EQ(runView(stereoView("sbs", "sbs.png", false)).status, 0);
  ASSERT_EQ(runView(stereoView("tb", "tb.png", true)).status, 0);
  const cv::Mat sbs = cv::imread(output("sbs.png")), tb = cv::imread(output("tb.png"));
  ASSERT_EQ(sbs.size(), cv::Size(64, 48));
  ASSERT_EQ(tb.size(), cv::Size(64, 48));
  // Side by side: the left eye in the left half, squeezed to half width; the right eye's
  // copy of the box sits further left within its half (crossed disparity).
  const double left = boxCentroidX(sbs(cv::Rect(0, 0, 32, 48)), 1);
  const double right = boxCentroidX(sbs(cv::Rect(32, 0, 32, 48)), 1);
  EXPECT_NEAR(left, 16.0, 5.0);
  EXPECT_NEAR(right, 16.0, 5.0);
  EXPECT_LT(right - left, -0.5);
  // Top-bottom: the left eye on top, full width, half height.
  const double top = boxCentroidX(tb(cv::Rect(0, 0, 64, 24)), 1);
  const double bottom = boxCentroidX(tb(cv::Rect(0, 24, 64, 24)), 1);
  EXPECT_NEAR(top, 32.0, 8.0);
  EXPECT_NEAR(bottom, 32.0, 8.0);
  EXPECT_LT(bottom - top, -2.0);
  // The wall between the halves is background: nothing but the two squeezed boxes.
  EXPECT_TRUE(near(tb.at<cv::Vec3b>(23, 0), kBackground, 3));
  EXPECT_TRUE(near(sbs.at<cv::Vec3b>(0, 31), kBackground, 3));
}

TEST_F(CamctlViewStereo, SeparateWritesOneOutputPerEye) {
  for (const bool fixed : {false, true}) {
    SCOPED_TRACE(fixed ? "fixed" : "controlled");
    const Result run = runView(stereoView("separate", "eye_%d.png", fixed, {"--frames", "2"}));
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(listing(out()), (std::vector<std::string>{"eye_0-left.png", "eye_0-right.png",
                                                        "eye_1-left.png", "eye_1-right.png"}));
    const cv::Mat left = cv::imread(output("eye_1-left.png"));
    const cv::Mat right = cv::imread(output("eye_1-right.png"));
    ASSERT_EQ(left.size(), cv::Size(64, 48));
    ASSERT_EQ(right.size(), cv::Size(64, 48));
    EXPECT_LT(boxCentroidX(right, 1) - boxCentroidX(left, 1), -2.0);
    for (const std::string& name : listing(out())) fs::remove(out() / name);
  }
}

TEST_F(CamctlViewStereo, ControllerHoldsTheDisparityWhereFixedStereoGrows) {
  // ch. 4 Fig. 13/14: the camera flies at the box along the diagonal from (4,-10,3) to 70 %
  // of that distance, looking at it. Fixed stereo keeps the first frame's b and c_cvg, so
  // the box comes ever further out of the screen (growing crossed disparity); the
  // controller keeps the scene in the target range (fast v: settled in every frame).
  const fs::path path = models() / "approach.path";
  {
    std::ofstream file(path);
    for (const double t : {0.0, 1.0}) {
      const osg::Vec3d eye = osg::Vec3d(4, -10, 3) * (1.0 - 0.3 * t);
      const osg::Matrixd pose =
          osg::Matrixd::inverse(osg::Matrixd::lookAt(eye, osg::Vec3d(), osg::Vec3d(0, 0, 1)));
      const osg::Quat q = pose.getRotate();
      file << t << ' ' << eye.x() << ' ' << eye.y() << ' ' << eye.z() << ' ' << q.x() << ' '
           << q.y() << ' ' << q.z() << ' ' << q.w() << '\n';
    }
  }
  const std::vector<std::string> flight = {"--path", path.string(), "--frames",
                                           "8",      "--velocity",  "100000"};
  std::vector<std::string> controlled = stereoView("anaglyph", "c_%d.png", false, flight);
  std::vector<std::string> fixed = stereoView("anaglyph", "f_%d.png", true, flight);
  for (auto* args : {&controlled, &fixed}) {  // the path replaces the fixed look-at
    const auto eye = std::find(args->begin(), args->end(), "--eye");
    args->erase(eye, eye + 6);
  }
  ASSERT_EQ(runView(controlled).status, 0);
  ASSERT_EQ(runView(fixed).status, 0);
  const double first = anaglyphDisparity(cv::imread(output("c_0.png")));
  const double firstFixed = anaglyphDisparity(cv::imread(output("f_0.png")));
  const double last = anaglyphDisparity(cv::imread(output("c_7.png")));
  const double lastFixed = anaglyphDisparity(cv::imread(output("f_7.png")));
  EXPECT_NEAR(first, firstFixed, 0.75);  // same calibration
  EXPECT_LT(lastFixed, 1.5 * first);     // fixed: the crossed disparity grows
  EXPECT_LT(std::abs(last - first), 0.5 * std::abs(lastFixed - first)) << last;
}

TEST_F(CamctlViewStereo, BadStereoOptionsAreNamed) {
  const std::string box = model("box.osgt"), target = output("x.png");
  expectError({box, "--stereo", "interlaced", "--out", target}, "'--stereo'", "anaglyph");
  expectError({box, "--stereo", "sbs", "--display", "0,65,6.5", "--out", target}, "'--display'",
              "w_s must be > 0");
  expectError({box, "--stereo", "sbs", "--display", "50,-1,6.5", "--out", target}, "'--display'",
              "d_v must be > 0");
  expectError({box, "--stereo", "sbs", "--display", "50,65,0", "--out", target}, "'--display'",
              "d_e must be > 0");
  expectError({box, "--stereo", "tb", "--target-range", "14,-8", "--out", target},
              "'--target-range'", "near < far");
  expectError({box, "--stereo", "tb", "--target-range", "nan,14", "--out", target},
              "'--target-range'", "finite");
  expectError({box, "--stereo", "tb", "--target-range", "-8,inf", "--out", target},
              "'--target-range'", "divergence limit");
  expectError({box, "--display", "pc", "--out", target}, "'--display'", "needs '--stereo");
  // Nothing in view on the first frame: no depth to calibrate fixed stereo from.
  expectError({box, "--eye", "0,-10,0", "--center", "0,-20,0", "--up", "0,0,1", "--stereo",
               "anaglyph", "--fixed-stereo", "--size", "64x48", "--out", target},
              "'--fixed-stereo'", "shows nothing");
  expectError({box, "--stereo", "separate", "--out", output("x.xyz")}, output("x-left.xyz"),
              "unsupported output format");
}

// --roadmap --transition (thesis ch. 3): a planned flight through the house and its overview.
class CamctlViewTransition : public CamctlView {
 protected:
  // A coarse roadmap of media/scenes/house.osgt, built in-process (well under a second).
  std::string roadmapOf(const std::string& scene) {
    const osg::ref_ptr<osg::Node> node = osgDB::readNodeFile(scene);
    EXPECT_TRUE(node);
    const camctl::CollisionScene collision(osgCamCtl::SceneCollision::triangles(*node));
    camctl::RoadmapSettings settings;
    settings.cellSize = 1.5f;
    settings.visibilityRays = 8;
    const std::string file = (models() / "house.camroadmap").string();
    camctl::RoadmapFile::write(file, camctl::RoadmapBuilder(collision, settings).build());
    return file;
  }
  const std::string house = std::string(CAMCTL_SOURCE_DIR) + "/media/scenes/house.osgt";
};

TEST_F(CamctlViewTransition, FliesThePlannedPathAndWritesTheOverview) {
  const std::string roadmap = roadmapOf(house);
  const Result run = runView({house, "--roadmap", roadmap, "--transition", "-8,-8,1.5", "8,8,1.5",
                              "0,0,1.5", "--size", "64x48", "--out", output("flight.mp4"),
                              "--overview", output("overview.png")});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(listing(out()), (std::vector<std::string>{"flight.mp4", "overview.png"}));
  cv::VideoCapture video(output("flight.mp4"));
  ASSERT_TRUE(video.isOpened());
  std::vector<cv::Mat> frames;
  for (cv::Mat frame; video.read(frame);) frames.push_back(frame.clone());
  // Without --frames the video lasts the transition: several seconds at 30 fps.
  ASSERT_GT(frames.size(), 30u);
  EXPECT_GT(difference(frames.front(), frames.back()), 0.0) << "the camera moved";
  EXPECT_EQ(cv::imread(output("overview.png")).cols, 64);
}

TEST_F(CamctlViewTransition, BadTransitionsAreNamed) {
  const std::string roadmap = roadmapOf(house);
  const std::string target = output("x.mp4");
  expectError({house, "--transition", "0,0,1", "1,1,1", "2,2,2", "--out", target}, "--transition",
              "needs '--roadmap");
  expectError({house, "--roadmap", roadmap, "--out", target}, "--roadmap", "needs '--transition");
  expectError(
      {house, "--roadmap", roadmap, "--transition", "0,0,1", "1,1", "2,2,2", "--out", target},
      "--transition", "bad value '1,1'");
  expectError({house, "--roadmap", roadmap, "--orbit", "--transition", "0,0,1", "1,1,1", "2,2,2",
               "--out", target},
              "--transition", "exclude each other");
  expectError({house, "--roadmap", model("missing.camroadmap"), "--transition", "0,0,1", "1,1,1",
               "2,2,2", "--out", target},
              "missing.camroadmap", "");
  // A roadmap of another scene is refused (the triangle fingerprint differs).
  expectError({model("box.osgt"), "--roadmap", roadmap, "--transition", "0,0,1", "1,1,1", "2,2,2",
               "--out", target},
              "house.camroadmap", "");
}
