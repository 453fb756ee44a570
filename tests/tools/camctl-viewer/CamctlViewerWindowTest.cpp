// camctl-viewer in a real window: an Xvfb server of the suite's own, real key and mouse
// input through XTEST into the window (placed at the screen's top-left corner; without a
// window manager it has no frame), and the screen read back with XGetImage.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "ViewerRun.h"
#include "XTestInput.h"
#include "XvfbDisplay.h"

#if defined(__SANITIZE_ADDRESS__)
#define CAMCTL_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CAMCTL_TEST_ASAN 1
#endif
#endif

namespace {

using namespace std::chrono_literals;
using camctl_test::difference;
using camctl_test::ViewerRun;

constexpr double kSame = 1.0;
constexpr int kMiddleX = ViewerRun::kWidth / 2, kMiddleY = ViewerRun::kHeight / 2;

class CamctlViewerWindow : public ::testing::Test {
 protected:
  static void TearDownTestSuite() { xvfb.reset(); }

  void SetUp() override {
    if (!xvfb) {
      try {
        xvfb = std::make_unique<camctl_test::XvfbDisplay>();
      } catch (const std::exception& error) {
        FAIL() << error.what();  // Xvfb is a dependency (scripts/install-deps.sh): no skip
      }
    }
    _input = std::make_unique<camctl_test::XTestInput>(xvfb->name());
  }

  // The viewer's display and, in the sanitizer build (scripts/asan.sh), no leak check: Mesa's
  // GLX driver, unloaded before LeakSanitizer runs at exit, leaves two 56-byte blocks that
  // no stack can attribute ("<unknown module>", so no suppression can name them). The
  // headless runs of the same viewer keep the leak check; ASan's other checks stay on here.
  camctl_test::Environment environment() const {
    camctl_test::Environment env{{"DISPLAY", xvfb->name()}};
#ifdef CAMCTL_TEST_ASAN
    const char* options = std::getenv("ASAN_OPTIONS");
    env.emplace_back("ASAN_OPTIONS",
                     std::string(options ? options : "") + (options ? ":" : "") + "detect_leaks=0");
#endif
    return env;
  }

  // Starts the viewer on the town and waits for its first frames on the screen.
  void start(std::vector<std::string> args = {}) {
    args.insert(args.end(), {"--camera-path", _run.path("camera.path").string()});
    _viewer = std::make_unique<camctl_test::ToolProcess>(CAMCTL_VIEWER, ViewerRun::town(args),
                                                         _run.logs(), environment());
    const auto deadline = std::chrono::steady_clock::now() + 60s;
    while (shot().at<cv::Vec3b>(kMiddleY, 5) == cv::Vec3b(0, 0, 0)) {
      ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "no window appeared";
      std::this_thread::sleep_for(50ms);
    }
    _input->move(kMiddleX, kMiddleY);  // focus follows the pointer without a window manager
    settle();
  }
  cv::Mat shot() {
    return _input->screenshot(0, 0, ViewerRun::kWidth, ViewerRun::kHeight);
  }
  static void settle(std::chrono::milliseconds time = 300ms) {
    std::this_thread::sleep_for(time);
  }
  // The screen once it differs from `before` (a loaded machine may take a while to draw the
  // first help text), or after `timeout` as it is.
  cv::Mat changedFrom(const cv::Mat& before, std::chrono::seconds timeout = 10s) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    cv::Mat now = shot();
    while (difference(before, now) == 0.0 && std::chrono::steady_clock::now() < deadline) {
      settle(50ms);
      now = shot();
    }
    settle(200ms);  // the rest of the motion or text
    return shot();
  }
  // Escape, then the exit status.
  int quit() {
    _input->key("Escape");
    const camctl_test::ToolResult result = _viewer->wait(30s);
    EXPECT_TRUE(result.err.empty()) << result.err;
    return result.status;
  }

  static std::unique_ptr<camctl_test::XvfbDisplay> xvfb;
  ViewerRun _run;
  std::unique_ptr<camctl_test::XTestInput> _input;
  std::unique_ptr<camctl_test::ToolProcess> _viewer;
};

std::unique_ptr<camctl_test::XvfbDisplay> CamctlViewerWindow::xvfb;

TEST_F(CamctlViewerWindow, LeftDragTurnsTheTrackball) {
  start();
  _input->key("1");  // the trackball
  settle();
  const cv::Mat before = shot();
  _input->drag(kMiddleX, kMiddleY, kMiddleX + 60, kMiddleY + 5);
  EXPECT_GT(difference(before, changedFrom(before)), 3.0) << "the drag did not move the camera";
  EXPECT_EQ(quit(), 0);
}

TEST_F(CamctlViewerWindow, LeftDragOrbitsTheTransitionCamera) {
  start();  // camera 5, the start camera with a roadmap
  settle();
  const cv::Mat before = shot();
  _input->drag(kMiddleX, kMiddleY, kMiddleX + 80, kMiddleY - 10);
  EXPECT_GT(difference(before, changedFrom(before)), 3.0) << "the drag did not move the camera";
  EXPECT_EQ(quit(), 0);
  camctl_test::expectOutsideGeometry(_run.eyes());
}

TEST_F(CamctlViewerWindow, HKeyShowsTheUsage) {
  start();
  const cv::Mat before = shot();
  _input->key("h");
  const cv::Mat after = changedFrom(before);
  EXPECT_GT(camctl_test::changedShare(before, after, {0, 0, ViewerRun::kWidth, ViewerRun::kHeight}),
            0.005);
  EXPECT_EQ(camctl_test::changedShare(before, after, {0, 0, ViewerRun::kWidth, 8}), 0.0);
  EXPECT_EQ(quit(), 0);
}

TEST_F(CamctlViewerWindow, SwitchingCamerasKeepsTheView) {
  start(ViewerRun::aboveTheSquare());
  const cv::Mat first = shot();
  // Not the drive camera: it puts the eye on the ground below, level (osgGA's design).
  for (const char* key : {"1", "2", "1", "4", "1", "5", "6", "7", "5", "1"}) {
    const cv::Mat before = shot();
    _input->key(key);
    settle(150ms);
    EXPECT_LT(difference(before, shot()), kSame) << "switching with " << key;
  }
  EXPECT_LT(difference(first, shot()), kSame);
  EXPECT_EQ(quit(), 0);
}

TEST_F(CamctlViewerWindow, EscapeExitsWithStatusZero) {
  start();
  EXPECT_EQ(quit(), 0);
}

TEST_F(CamctlViewerWindow, ShiftClickOnTheWellFliesATransitionToIt) {
  start(ViewerRun::aboveTheSquare());  // the transition camera (5); the well in the middle
  const cv::Mat before = shot();
  _input->keyDown("Shift_L");
  _input->button(1, true);
  _input->button(1, false);
  _input->keyUp("Shift_L");
  settle(1000ms);
  // Wait for the flight to end: the picture still for half a second (at most 15 s).
  cv::Mat last = shot();
  const bool moved = difference(before, last) > kSame;
  for (int i = 0; moved && i < 30; ++i) {
    settle(500ms);
    const cv::Mat now = shot();
    if (difference(now, last) < 0.2) break;
    last = now;
  }
  ASSERT_EQ(quit(), 0);
  ASSERT_TRUE(moved) << "the Shift + click flew no transition";
  const std::vector<camctl_test::Eye> eyes = _run.eyes();
  ASSERT_GT(eyes.size(), 2u);
  camctl_test::expectOutsideGeometry(eyes);
  EXPECT_TRUE(camctl_test::sees(eyes.back(), camctl_test::wellTop()));
}

}  // namespace
