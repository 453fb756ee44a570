#include "camctl/stereo/SolveStereo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "OfficeMonitor.h"
#include "camctl/Error.h"
#include "camctl/stereo/DisparityConstraints.h"

using camctl::DepthRange;
using camctl::StereoGeometry;
using camctl::StereoParameters;
using camctl::StereoValidity;
using camctl_test::officeGeometry;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

void expectMapsExactly(const StereoGeometry& geometry, const StereoParameters& stereo,
                       const DepthRange& scene, const DepthRange& target) {
  const DepthRange perceived = geometry.perceivedRange(stereo, scene);
  EXPECT_NEAR(perceived.near, target.near, 1e-9 * std::max(1.0, std::abs(target.near)));
  EXPECT_NEAR(perceived.far, target.far, 1e-9 * std::max(1.0, std::abs(target.far)));
}
}  // namespace

TEST(SolveStereo, MapsTheSceneRangeExactlyOntoTheTarget) {
  const StereoGeometry geometry = officeGeometry();
  struct Case {
    DepthRange scene, target;
  };
  for (const Case& k :
       {Case{{50, 1000}, {-8, 14}}, Case{{0.5, 3}, {-20, 30}}, Case{{10, 1e6}, {-1, 60}},
        Case{{100, 110}, {-3, 3}}, Case{{20, 40}, {2, 9}},  // entirely behind the screen
        Case{{20, 25}, {-9, -2}},                           // entirely in front of it
        Case{{10, 200}, {0, 14}}}) {                        // near plane on the screen
    const StereoParameters stereo = camctl::solveStereo(geometry, k.scene, k.target);
    ASSERT_TRUE(stereo.valid());
    expectMapsExactly(geometry, stereo, k.scene, k.target);
    // Nothing inside the range appears outside the target.
    for (double t = 0.0; t <= 1.0; t += 0.125) {
      const double c = k.scene.near + t * k.scene.length();
      EXPECT_TRUE(k.target.contains(geometry.perceivedDepth(stereo, c), 1e-9));
    }
  }
}

TEST(SolveStereo, ClosedFormMatchesEquations20And22) {
  // Algorithm 1 line 6 uses eq. 22 then eq. 20; eq. 29 gives the same b directly.
  const StereoGeometry geometry = officeGeometry();
  const DepthRange scene{50, 1000}, target{-8, 14};
  const StereoParameters stereo = camctl::solveStereo(geometry, scene, target);
  const double d1 = geometry.disparityForDepth(target.near);
  const double d2 = geometry.disparityForDepth(target.far);
  EXPECT_DOUBLE_EQ(stereo.convergence,
                   camctl::convergenceForMinimumDisparity(scene.near, scene.far, d1, d2));
  EXPECT_NEAR(stereo.interaxial,
              camctl::interaxialForMaximumDisparity(0.5, d2, scene.far, stereo.convergence),
              1e-12 * stereo.interaxial);
  EXPECT_NEAR(stereo.imageShift, 0.5 * stereo.interaxial / (2 * stereo.convergence), 1e-15);
}

TEST(SolveStereo, FocalLengthCancelsOutOnlyTheImageShiftScales) {
  // d ∝ w_i ∝ f, so b and c_cvg of eq. 29/22 do not depend on f (§3.2 after eq. 27).
  const DepthRange scene{3, 400}, target{-8, 14};
  const auto solveWith = [&](double f) {
    return camctl::solveStereo(camctl::Display::pc(), camctl::VirtualCamera::horizontal(1.0, f),
                               scene, target);
  };
  const StereoParameters a = solveWith(0.5), b = solveWith(4.0);
  EXPECT_NEAR(a.interaxial, b.interaxial, 1e-12 * a.interaxial);
  EXPECT_NEAR(a.convergence, b.convergence, 1e-12 * a.convergence);
  EXPECT_NEAR(b.imageShift, 8.0 * a.imageShift, 1e-12 * b.imageShift);
  EXPECT_NEAR(a.sensorShift, b.sensorShift, 1e-12 * a.sensorShift);
}

TEST(SolveStereo, VerticalOpeningAngleAgreesWithItsHorizontalEquivalent) {
  const double fovy = 0.8, aspect = 1.6;
  const double fovx = 2 * std::atan(aspect * std::tan(fovy / 2));
  const DepthRange scene{2, 300}, target{-51.4, 86.5};
  const StereoParameters v = camctl::solveStereo(
      camctl::Display::tv(), camctl::VirtualCamera::vertical(fovy, aspect), scene, target);
  const StereoParameters h = camctl::solveStereo(
      camctl::Display::tv(), camctl::VirtualCamera::horizontal(fovx), scene, target);
  EXPECT_NEAR(v.interaxial, h.interaxial, 1e-12 * h.interaxial);
  EXPECT_NEAR(v.convergence, h.convergence, 1e-12 * h.convergence);
}

TEST(SolveStereo, WiderFieldOfViewNeedsALargerInteraxial) {
  // The perceived range depends on the camera only through w_i / f = 2 tan(α/2).
  const DepthRange scene{5, 500}, target{-8, 14};
  const double narrow = camctl::solveStereo(camctl::Display::pc(),
                                            camctl::VirtualCamera::horizontal(0.5), scene, target)
                            .interaxial;
  const double wide = camctl::solveStereo(camctl::Display::pc(),
                                          camctl::VirtualCamera::horizontal(1.5), scene, target)
                          .interaxial;
  EXPECT_NEAR(wide / narrow, std::tan(0.75) / std::tan(0.25), 1e-9);
}

TEST(SolveStereo, InvalidRangesAreReported) {
  const StereoGeometry geometry = officeGeometry();
  const DepthRange target{-8, 14};
  for (const DepthRange& scene :
       {DepthRange{0, 100}, DepthRange{-5, 100}, DepthRange{100, 100}, DepthRange{200, 100},
        DepthRange{kNaN, 100}, DepthRange{1, kNaN}, DepthRange{1, kInf}}) {
    EXPECT_EQ(camctl::trySolveStereo(geometry, scene, target).validity,
              StereoValidity::InvalidSceneRange)
        << scene.near << " " << scene.far;
    EXPECT_THROW(camctl::solveStereo(geometry, scene, target), camctl::Error);
  }
  const DepthRange scene{10, 100};
  for (const DepthRange& bad :
       {DepthRange{14, -8}, DepthRange{5, 5}, DepthRange{-70, 14}, DepthRange{-100, 14},
        DepthRange{-8, kInf}, DepthRange{kNaN, 14}, DepthRange{-8, kNaN}}) {
    EXPECT_EQ(camctl::trySolveStereo(geometry, scene, bad).validity,
              StereoValidity::InvalidTargetRange)
        << bad.near << " " << bad.far;
    EXPECT_THROW(camctl::solveStereo(geometry, scene, bad), camctl::Error);
  }
}

TEST(SolveStereo, ErrorMessageNamesTheInput) {
  try {
    camctl::solveStereo(officeGeometry(), {200, 100}, {-8, 14});
    FAIL() << "no error";
  } catch (const camctl::Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("scene range [200, 100]"), std::string::npos) << message;
    EXPECT_NE(message.find("0 < near < far"), std::string::npos) << message;
  }
  try {
    camctl::solveStereo(camctl::Display{.viewerDistance = 70, .screenWidth = -1},
                        camctl_test::officeCamera(), {1, 2}, {-1, 1});
    FAIL() << "no error";
  } catch (const camctl::Error& e) {
    EXPECT_NE(std::string(e.what()).find("screen width w_s"), std::string::npos) << e.what();
  }
}

TEST(SolveStereo, RangesNoRigCanMapAreUnmappable) {
  // A target entirely in front of the screen needs c_cvg beyond c2; even parallel
  // cameras (c_cvg = ∞) only reach d1/d2 = c2/c1, so deeper scenes cannot be mapped.
  const StereoGeometry geometry = officeGeometry();
  const DepthRange target{-9, -3};
  const double ratio = geometry.disparityForDepth(-9) / geometry.disparityForDepth(-3);
  EXPECT_TRUE(camctl::trySolveStereo(geometry, {10, 0.99 * ratio * 10}, target).valid());
  const camctl::StereoSolution deep =
      camctl::trySolveStereo(geometry, {10, 1.01 * ratio * 10}, target);
  EXPECT_EQ(deep.validity, StereoValidity::Unmappable);
  EXPECT_THROW(camctl::solveStereo(geometry, {10, 1000}, target), camctl::Error);
  EXPECT_STRNE(camctl::describe(StereoValidity::Unmappable), "");
}
