// ch. 4 Table 2: the content scaling matrix. Entry (i, j) is the perceived range (cm)
// of an image produced for display i (mapped to i's target range) and viewed on j.
// See core/src/stereo/TABLE2.md for the entries the equations do not reproduce.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "camctl/Error.h"
#include "camctl/stereo/Display.h"
#include "camctl/stereo/Retarget.h"
#include "camctl/stereo/SolveStereo.h"

using camctl::DepthRange;
using camctl::Display;

namespace {

const std::array<Display, 3> kDisplays = {Display::tv(), Display::pc(), Display::nintendo3ds()};

// As printed in the thesis, rows: produced for TV, PC, 3DS; columns: viewed on the same.
constexpr DepthRange kPrinted[3][3] = {
    {{-51.4, 86.5}, {-6.1, 8.2}, {-0.5, 0.6}},
    {{-65.8, 164.7}, {-8.0, 14.0}, {-0.7, 1.0}},
    {{-837.1, 3532.2}, {-105.4, 240.9}, {-1.0, 1.5}},
};
constexpr double kPrintedPrecision = 0.05;  // half a unit of the printed last digit

DepthRange computed(int from, int to) {
  return camctl::retarget(kDisplays[from], kDisplays[to], kDisplays[from].comfortRange);
}

}  // namespace

TEST(Table2, TvAndPcRowsAndTheDiagonalMatchThePrintedPrecision) {
  for (int from = 0; from < 3; ++from) {
    for (int to = 0; to < 3; ++to) {
      if (from == 2 && to != 2) continue;  // the 3DS row: see below
      const DepthRange range = computed(from, to);
      EXPECT_NEAR(range.near, kPrinted[from][to].near, kPrintedPrecision)
          << kDisplays[from].name << " -> " << kDisplays[to].name;
      EXPECT_NEAR(range.far, kPrinted[from][to].far, kPrintedPrecision)
          << kDisplays[from].name << " -> " << kDisplays[to].name;
    }
  }
}

TEST(Table2, ThreeDsRowIsWhatTheEquationsGive) {
  // eq. 14 -> scale the parallax by w_s(to)/w_s(from) -> eq. 2, with d_e = 6.5 cm.
  const DepthRange onTv = computed(2, 0), onPc = computed(2, 1);
  EXPECT_NEAR(onTv.near, -83.70535714285714, 1e-9);
  EXPECT_NEAR(onTv.far, 353.2182103610676, 1e-9);
  EXPECT_NEAR(onPc.near, -10.538261997405966, 1e-9);
  EXPECT_NEAR(onPc.far, 24.085968379446644, 1e-9);
}

TEST(Table2, PrintedThreeDsRowIsTenTimesTheEquationsAndNotPerceivable) {
  // All four printed entries equal ten times the computed ones to the printed precision
  // (a millimetre/centimetre slip), and the printed near values lie behind the viewer
  // (z < -d_v), which no parallax can produce (eq. 2).
  for (int to = 0; to < 2; ++to) {
    const DepthRange range = computed(2, to);
    EXPECT_NEAR(10.0 * range.near, kPrinted[2][to].near, kPrintedPrecision);
    EXPECT_NEAR(10.0 * range.far, kPrinted[2][to].far, kPrintedPrecision);
    EXPECT_LT(kPrinted[2][to].near, -kDisplays[to].viewerDistance);
    EXPECT_GT(range.near, -kDisplays[to].viewerDistance);
  }
}

TEST(Table2, RenderingThroughTheFullPipelineGivesTheSameMatrix) {
  // Solve (b, c_cvg) for display i (eq. 22, 29), then view the same images on display j
  // with the viewer-centric model (eq. 11): the disparities stay the same, w_s changes.
  const camctl::VirtualCamera camera = camctl::VirtualCamera::vertical(0.9, 16.0 / 9.0);
  const DepthRange scene{0.8, 350.0};
  for (int from = 0; from < 3; ++from) {
    const camctl::StereoParameters stereo =
        camctl::solveStereo(kDisplays[from], camera, scene, kDisplays[from].comfortRange);
    for (int to = 0; to < 3; ++to) {
      const camctl::StereoGeometry viewedOn(kDisplays[to], camera);
      const DepthRange range = viewedOn.perceivedRange(stereo, scene);
      const DepthRange expected = computed(from, to);
      EXPECT_NEAR(range.near, expected.near, 1e-9 * std::abs(expected.near));
      EXPECT_NEAR(range.far, expected.far, 1e-9 * std::abs(expected.far));
    }
  }
}

TEST(Table2, RetargetingThereAndBackIsTheIdentity) {
  for (int from = 0; from < 3; ++from) {
    for (int to = 0; to < 3; ++to) {
      const DepthRange there = computed(from, to);
      const DepthRange back = camctl::retarget(kDisplays[to], kDisplays[from], there);
      EXPECT_NEAR(back.near, kDisplays[from].comfortRange.near, 1e-9);
      EXPECT_NEAR(back.far, kDisplays[from].comfortRange.far, 1e-9);
    }
  }
}

TEST(Table2, RetargetRejectsUnperceivableRanges) {
  EXPECT_THROW(camctl::retarget(Display::pc(), Display::tv(), {-65, 14}), camctl::Error);
  EXPECT_THROW(camctl::retarget(Display::pc(), Display::tv(), {14, -8}), camctl::Error);
  Display broken = Display::tv();
  broken.eyeSeparation = 0;
  EXPECT_THROW(camctl::retarget(broken, Display::tv(), {-8, 14}), camctl::Error);
  // Small content made for a small screen can diverge on a large one.
  EXPECT_EQ(camctl::retargetDepth(Display::nintendo3ds(), Display::tv(), 30.0),
            std::numeric_limits<double>::infinity());
}
