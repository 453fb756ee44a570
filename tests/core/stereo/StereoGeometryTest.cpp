#include "camctl/stereo/StereoGeometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "OfficeMonitor.h"
#include "camctl/Error.h"
#include "camctl/stereo/DisparityConstraints.h"

using camctl::StereoGeometry;
using camctl::StereoParameters;
using camctl_test::officeGeometry;
using camctl_test::officeParameters;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

TEST(StereoGeometry, RejectsInvalidDisplayOrCamera) {
  camctl::Display display = camctl_test::officeMonitor();
  display.screenWidth = 0;
  EXPECT_THROW(StereoGeometry(display, camctl_test::officeCamera()), camctl::Error);
  camctl::VirtualCamera camera = camctl_test::officeCamera();
  camera.focalLength = -1;
  EXPECT_THROW(StereoGeometry(camctl_test::officeMonitor(), camera), camctl::Error);
}

TEST(StereoGeometry, Table1ImageShift) {
  // ch. 4 eq. 9: h = f b / (2 c_cvg) = 0.5 · 2 / 240.
  const StereoParameters stereo = officeParameters();
  EXPECT_DOUBLE_EQ(stereo.imageShift, 1.0 / 240.0);
  EXPECT_DOUBLE_EQ(stereo.sensorShift, (1.0 / 240.0) / 0.5773519017263813);
  EXPECT_NEAR(officeGeometry().divergenceDisparity(), 6.5 * 0.5773519017263813 / 50, 1e-17);
}

TEST(StereoGeometry, Table1ViewerCentricMapping) {
  // eq. 10, 4 and 11 for the office monitor; expected values computed by hand from
  // the Table 1 parameters (d = f b (1/120 - 1/c), z = d_v d / (d_e w_i / w_s - d)).
  const StereoGeometry geometry = officeGeometry();
  const StereoParameters stereo = officeParameters();
  struct Point {
    double c, disparity, depth;
  };
  for (const Point& p :
       {Point{30, -0.025, -17.49024967126247}, Point{60, -1.0 / 120.0, -6.995320363668759},
        Point{120, 0.0, 0.0}, Point{240, 1.0 / 240.0, 4.114408938186277},
        Point{1000, 0.007333333333333333, 7.579962140139005}}) {
    EXPECT_NEAR(geometry.disparity(stereo, p.c), p.disparity, 1e-15) << "c = " << p.c;
    EXPECT_NEAR(geometry.perceivedDepth(stereo, p.c), p.depth, 1e-12) << "c = " << p.c;
  }
  EXPECT_NEAR(geometry.parallax(stereo, 60), -0.7216857958218581, 1e-13);
  // Everything at c_cvg appears on the screen, infinity at 8.74 cm behind it.
  EXPECT_NEAR(geometry.perceivedDepthAtInfinity(stereo), 8.742689290070428, 1e-12);
  EXPECT_NEAR(geometry.perceivedDepth(stereo, 1e15), 8.742689290070428, 1e-9);
  EXPECT_FALSE(geometry.diverges(stereo));
}

TEST(StereoGeometry, Equation11FormsAgree) {
  const StereoGeometry geometry = officeGeometry();
  const StereoParameters stereo = officeParameters();
  const double dv = 70, de = 6.5, ws = 50, wi = geometry.imageWidth(), f = 0.5, b = 2, cvg = 120;
  for (double c : {10.0, 50.0, 119.0, 121.0, 400.0, 5000.0}) {
    const double third = dv * (c - cvg) / (de * wi * c * cvg / (ws * f * b) - (c - cvg));
    EXPECT_NEAR(geometry.perceivedDepth(stereo, c), third, 1e-11) << "c = " << c;
  }
}

TEST(StereoGeometry, SceneCentricInvertsViewerCentric) {
  // eq. 15 ∘ eq. 11 and eq. 11 ∘ eq. 15 are identities where both are defined.
  const StereoGeometry geometry = officeGeometry();
  for (const StereoParameters& stereo :
       {officeParameters(), geometry.parameters(0.3, 15.0), geometry.parameters(5.0, 800.0)}) {
    for (double c : {1.0, 7.5, 60.0, 120.0, 999.0, 1e5}) {
      const double z = geometry.perceivedDepth(stereo, c);
      EXPECT_NEAR(geometry.sceneDepth(stereo, z), c, 1e-8 * c) << "c = " << c;
    }
    for (double z = -60.0; z < geometry.perceivedDepthAtInfinity(stereo); z += 1.7) {
      const double c = geometry.sceneDepth(stereo, z);
      EXPECT_NEAR(geometry.perceivedDepth(stereo, c), z, 1e-9 * std::max(1.0, std::abs(z)));
    }
  }
  EXPECT_NEAR(geometry.sceneDepth(officeParameters(), -10.0), 47.9786026085805, 1e-10);
  EXPECT_NEAR(geometry.sceneDepth(officeParameters(), 5.0), 300.3348566932019, 1e-9);
  // Depth-only conversions invert each other too (eq. 4, 5).
  for (double z : {-50.0, -3.0, 0.0, 2.0, 80.0}) {
    EXPECT_NEAR(geometry.depthForDisparity(geometry.disparityForDepth(z)), z, 1e-10);
    const double p = geometry.display().parallaxForDepth(z);
    EXPECT_NEAR(geometry.parallaxForDisparity(geometry.disparityForParallax(p)), p, 1e-14);
  }
}

TEST(StereoGeometry, Equation17MatchesEquation15) {
  const StereoGeometry geometry = officeGeometry();
  const StereoParameters stereo = officeParameters();
  for (double z : {-30.0, -5.0, 0.0, 3.0, 8.0}) {
    EXPECT_NEAR(geometry.convergenceOffset(stereo, z), geometry.sceneDepth(stereo, z) - 120.0,
                1e-9 * geometry.sceneDepth(stereo, z));
  }
}

TEST(StereoGeometry, Figure6InfinityLineForTable1) {
  // Fig. 6a fixes z = 100 cm. S∞ (eq. 18): b = d(z)/f · c_cvg with d(100) = 0.0441504.
  const StereoGeometry geometry = officeGeometry();
  const double z = 100.0;
  EXPECT_NEAR(geometry.infinityLineInteraxial(1.0, z), 0.08830087908756419, 1e-15);
  const double onLine = geometry.infinityLineInteraxial(120.0, z);
  EXPECT_NEAR(onLine, 10.596105490507703, 1e-12);
  // Table 1's b = 2 lies beyond S∞ for z = 100: no scene point appears there (blue).
  EXPECT_FALSE(geometry.reaches(officeParameters(), z));
  EXPECT_EQ(geometry.sceneDepth(officeParameters(), z), kInf);
  EXPECT_LT(geometry.convergenceOffset(officeParameters(), z), 0.0);
  // Approaching S∞ from the valid side, c_Δ grows without bound.
  double previous = 0.0;
  for (double gap : {1.0, 0.1, 0.01, 0.001}) {
    const StereoParameters stereo = geometry.parameters(onLine + gap, 120.0);
    ASSERT_TRUE(geometry.reaches(stereo, z));
    const double offset = geometry.convergenceOffset(stereo, z);
    EXPECT_GT(offset, previous * 5) << "gap " << gap;
    previous = offset;
  }
  // Fig. 6b: the valid region shrinks as z grows (S∞ gets steeper).
  EXPECT_LT(geometry.infinityLineInteraxial(120.0, 50.0), onLine);
  EXPECT_GT(geometry.infinityLineInteraxial(120.0, 200.0), onLine);
}

TEST(StereoGeometry, OnTheInfinityLineNothingExceedsZ2) {
  // eq. 18: on S∞ for z2, infinity itself appears at z2.
  const StereoGeometry geometry = officeGeometry();
  for (double z2 : {5.0, 14.0, 100.0}) {
    const StereoParameters stereo =
        geometry.parameters(geometry.infinityLineInteraxial(120.0, z2), 120.0);
    EXPECT_NEAR(geometry.perceivedDepthAtInfinity(stereo), z2, 1e-9 * z2);
    EXPECT_LT(geometry.perceivedDepth(stereo, 1e6), z2);
  }
}

TEST(StereoGeometry, BeyondTheDivergenceLineFarContentDiverges) {
  // S∞ for z = ∞: b = (d_e w_i / w_s) c_cvg / f. Beyond it, far points get a parallax
  // larger than the eye separation and eq. 11 has no finite depth.
  const StereoGeometry geometry = officeGeometry();
  const double limit = geometry.divergenceDisparity() * 120.0 / 0.5;
  const StereoParameters inside = geometry.parameters(0.99 * limit, 120.0);
  const StereoParameters beyond = geometry.parameters(1.01 * limit, 120.0);
  EXPECT_FALSE(geometry.diverges(inside));
  EXPECT_TRUE(geometry.diverges(beyond));
  EXPECT_TRUE(std::isfinite(geometry.perceivedDepth(inside, 1e9)));
  EXPECT_EQ(geometry.perceivedDepth(beyond, 1e9), kInf);
  EXPECT_EQ(geometry.perceivedRange(beyond, {10, 1e9}).far, kInf);
}

TEST(StereoGeometry, Figure7MaximumDisparityConstraintPinsTheFarPlane) {
  // Fig. 7: with b tied to c_cvg by eq. 20 for c2 = 1000, c2 always appears at z2,
  // and eq. 22 picks the c_cvg that maps any nearer c1 to any z1 < 0.
  const StereoGeometry geometry = officeGeometry();
  const double f = 0.5, c2 = 1000.0, z2 = 10.0, d2 = geometry.disparityForDepth(z2);
  for (double convergence : {50.0, 120.0, 400.0, 900.0}) {
    const double b = camctl::interaxialForMaximumDisparity(f, d2, c2, convergence);
    EXPECT_NEAR(geometry.perceivedDepth(geometry.parameters(b, convergence), c2), z2, 1e-10);
  }
  for (double c1 : {5.0, 50.0, 300.0}) {
    for (double z1 : {-40.0, -8.0, -0.5}) {
      const double d1 = geometry.disparityForDepth(z1);
      const double convergence = camctl::convergenceForMinimumDisparity(c1, c2, d1, d2);
      const double b = camctl::interaxialForMaximumDisparity(f, d2, c2, convergence);
      const StereoParameters stereo = geometry.parameters(b, convergence);
      EXPECT_NEAR(geometry.perceivedDepth(stereo, c1), z1, 1e-9) << c1 << " " << z1;
      EXPECT_NEAR(geometry.perceivedDepth(stereo, c2), z2, 1e-9) << c1 << " " << z1;
      // eq. 29 is eq. 20 with eq. 22 inserted.
      EXPECT_NEAR(camctl::interaxialForDisparityRange(f, c1, c2, d1, d2), b, 1e-12 * b);
    }
  }
}
