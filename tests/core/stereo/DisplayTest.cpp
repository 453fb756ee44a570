#include "camctl/stereo/Display.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "OfficeMonitor.h"
#include "camctl/Error.h"
#include "camctl/stereo/VirtualCamera.h"

using camctl::Display;
using camctl::VirtualCamera;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Runs `call`, expects camctl::Error whose message contains `fragment`.
template <typename Call>
void expectErrorMentioning(Call call, const std::string& fragment) {
  try {
    call();
    ADD_FAILURE() << "no camctl::Error; expected one mentioning '" << fragment << "'";
  } catch (const camctl::Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(Display, PresetsHoldTable2ViewingConditionsAndTargetRanges) {
  const Display tv = Display::tv(), pc = Display::pc(), ds = Display::nintendo3ds();
  EXPECT_EQ(tv.screenWidth, 100.0);
  EXPECT_EQ(tv.viewerDistance, 300.0);
  EXPECT_EQ(pc.screenWidth, 50.0);
  EXPECT_EQ(pc.viewerDistance, 65.0);
  EXPECT_EQ(ds.screenWidth, 7.6);
  EXPECT_EQ(ds.viewerDistance, 35.0);
  for (const Display& d : {tv, pc, ds}) {
    EXPECT_EQ(d.eyeSeparation, 6.5) << d.name;
    EXPECT_TRUE(d.valid()) << d.name;
    EXPECT_GT(d.pixelWidth, 0.0) << d.name;
  }
  EXPECT_EQ(tv.comfortRange, (camctl::DepthRange{-51.4, 86.5}));
  EXPECT_EQ(pc.comfortRange, (camctl::DepthRange{-8.0, 14.0}));
  EXPECT_EQ(ds.comfortRange, (camctl::DepthRange{-1.0, 1.5}));
}

TEST(Display, CustomRejectsNonPositiveAndNonFiniteLengths) {
  EXPECT_NO_THROW(Display::custom(50, 70, 6.5));
  expectErrorMentioning([] { Display::custom(0, 70); }, "screen width w_s");
  expectErrorMentioning([] { Display::custom(-50, 70); }, "screen width w_s");
  expectErrorMentioning([] { Display::custom(50, 0); }, "viewer distance d_v");
  expectErrorMentioning([] { Display::custom(50, -1); }, "viewer distance d_v");
  expectErrorMentioning([] { Display::custom(50, 70, 0); }, "eye separation d_e");
  expectErrorMentioning([] { Display::custom(50, 70, -6.5); }, "eye separation d_e");
  expectErrorMentioning([] { Display::custom(kNaN, 70); }, "screen width w_s");
  expectErrorMentioning([] { Display::custom(50, kInf); }, "viewer distance d_v");
  expectErrorMentioning([] { Display::custom(50, 70, kNaN); }, "eye separation d_e");
  Display negativePixels = Display::pc();
  negativePixels.pixelWidth = -1;
  EXPECT_FALSE(negativePixels.valid());
  expectErrorMentioning([&] { negativePixels.validate(); }, "pixel width");
}

TEST(Display, ParallaxAndPerceivedDepthInvertEachOther) {
  // ch. 4 eq. 1/2/14 on the office monitor.
  const Display display = camctl_test::officeMonitor();
  for (double z : {-60.0, -20.0, -1.0, 0.0, 0.5, 10.0, 100.0, 1e4}) {
    const double p = display.parallaxForDepth(z);
    EXPECT_NEAR(p * (display.viewerDistance + z), display.eyeSeparation * z,
                1e-12 * std::max(1.0, std::abs(z)))
        << "eq. 1 at z = " << z;
    EXPECT_NEAR(display.depthForParallax(p), z, 1e-9 * std::max(1.0, std::abs(z)));
  }
}

TEST(Display, Figure3aParallaxLimits) {
  // Fig. 3a: p = 0 on the screen, p -> d_e far behind it, p -> -inf toward the viewer.
  const Display display = camctl_test::officeMonitor();
  EXPECT_EQ(display.parallaxForDepth(0.0), 0.0);
  EXPECT_NEAR(display.parallaxForDepth(1e12), display.eyeSeparation, 1e-9);
  EXPECT_EQ(display.parallaxForDepth(kInf), display.eyeSeparation);
  EXPECT_LT(display.parallaxForDepth(-display.viewerDistance + 1e-9), -1e9);
  EXPECT_TRUE(std::isnan(display.parallaxForDepth(-display.viewerDistance)));
  EXPECT_TRUE(std::isnan(display.parallaxForDepth(-100.0)));
  // Parallax at or beyond the eye separation: divergence, nothing is perceived.
  EXPECT_EQ(display.depthForParallax(display.eyeSeparation), kInf);
  EXPECT_EQ(display.depthForParallax(7.0), kInf);
  EXPECT_NEAR(display.depthForParallax(-1e12), -display.viewerDistance, 1e-6);
  // Smaller eyes (children) perceive more depth for the same parallax (§2.1).
  Display child = display;
  child.eyeSeparation = 5.0;
  EXPECT_GT(child.depthForParallax(1.0), display.depthForParallax(1.0));
}

TEST(Display, Figure4aDepthScalesLinearlyWithViewerDistance) {
  for (double p : {-2.0, -0.5, 0.5, 2.0}) {
    const double z70 = Display::custom(50, 70).depthForParallax(p);
    const double z140 = Display::custom(50, 140).depthForParallax(p);
    EXPECT_NEAR(z140, 2.0 * z70, 1e-12) << "p = " << p;
  }
}

TEST(Display, Figure4bScreenScalingFavoursPositiveParallax) {
  // Scaling the screen scales p; perceived depth changes non-linearly, and a positive
  // parallax gains more depth than an equal negative one loses (§2.1, Fig. 4b).
  const Display display = camctl_test::officeMonitor();
  const double p = 1.0, scale = 2.0;
  const double behind = display.depthForParallax(scale * p) / display.depthForParallax(p);
  const double front = display.depthForParallax(-scale * p) / display.depthForParallax(-p);
  EXPECT_GT(behind, scale);
  EXPECT_LT(front, scale);
}

TEST(Display, ParallaxInPixelsNeedsAPixelWidth) {
  EXPECT_NEAR(Display::tv().parallaxInPixels(100.0 / 1920.0 * 12.0), 12.0, 1e-9);
  expectErrorMentioning([] { Display::custom(50, 70).parallaxInPixels(1.0); }, "pixel width");
}

TEST(VirtualCamera, Equation3ImageWidthOfTable1) {
  // w_i = 2 f tan(α/2) = 2 · 0.5 · tan(0.5236)
  EXPECT_NEAR(camctl_test::officeCamera().imageWidth(), 0.5773519017263813, 1e-15);
}

TEST(VirtualCamera, VerticalOpeningAngleNeedsTheAspectRatio) {
  // The note after eq. 3: a vertical α gives the image height; width = height · aspect.
  const double fovy = 0.7, aspect = 16.0 / 9.0;
  const VirtualCamera vertical = VirtualCamera::vertical(fovy, aspect, 2.0);
  EXPECT_NEAR(vertical.imageWidth(), 2.0 * 2.0 * std::tan(fovy / 2) * aspect, 1e-15);
  const double fovx = 2.0 * std::atan(aspect * std::tan(fovy / 2));
  EXPECT_NEAR(VirtualCamera::horizontal(fovx, 2.0).imageWidth(), vertical.imageWidth(), 1e-14);
  // The aspect ratio does not affect a horizontal opening angle.
  VirtualCamera horizontal = VirtualCamera::horizontal(fovx, 2.0);
  horizontal.aspect = 3.0;
  EXPECT_NEAR(horizontal.imageWidth(), vertical.imageWidth(), 1e-14);
}

TEST(VirtualCamera, RejectsBadIntrinsics) {
  expectErrorMentioning([] { VirtualCamera::horizontal(0.0); }, "opening angle");
  expectErrorMentioning([] { VirtualCamera::horizontal(-1.0); }, "opening angle");
  expectErrorMentioning([] { VirtualCamera::horizontal(std::numbers::pi); }, "opening angle");
  expectErrorMentioning([] { VirtualCamera::horizontal(kNaN); }, "opening angle");
  expectErrorMentioning([] { VirtualCamera::horizontal(1.0, 0.0); }, "focal length f");
  expectErrorMentioning([] { VirtualCamera::horizontal(1.0, -1.0); }, "focal length f");
  expectErrorMentioning([] { VirtualCamera::vertical(1.0, 0.0); }, "aspect ratio");
  expectErrorMentioning([] { VirtualCamera::vertical(1.0, kNaN); }, "aspect ratio");
}
