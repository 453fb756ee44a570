// ColorTracker (ch. 5 §5.2 steps 2–5) frame by frame on synthetic data: the trusted-inlier
// and comeback state machine (κ_t = 3, κ_c = 10), comeback colors that follow the camera
// change, reference updates, recall/precision under moving occlusions, degenerate input.
#include "camctl/color/ColorTracker.h"

#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <vector>

#include "ArTestData.h"
#include "camctl/Error.h"

using camctl::ColorTracker;
using camctl::ColorTrackerFrame;
using Eigen::Vector3d;

namespace {

// The true frame colors at frame f: a transfer that drifts a little every frame.
std::vector<Vector3d> transferred(const std::vector<Vector3d>& digital, int frame) {
  const double amount = 0.05 * frame;
  const Eigen::Matrix3d a = camctl_test::transferMatrix(amount);
  const Vector3d t = camctl_test::transferOffset(amount);
  std::vector<Vector3d> out;
  for (const Vector3d& c : digital) out.push_back(a * c + t);
  return out;
}

const Vector3d kOccluder(30.0, 15.0, 20.0);

}  // namespace

TEST(ColorTracker, TrustedAfterKappaTFramesAndComebackAfterKappaC) {
  const std::vector<Vector3d> digital = camctl_test::randomLabColors(12, 3);
  ColorTracker tracker(digital);
  // Sample 0 occluded in frames 12–14 (inlier in frames 0–11: 12 ≥ κ_c); sample 1 in
  // frames 5–7 (inlier only 5 frames before: no comeback).
  for (int f = 0; f < 20; ++f) {
    std::vector<Vector3d> frame = transferred(digital, f);
    const std::vector<Vector3d> truth = frame;
    if (f >= 12 && f <= 14) frame[0] = kOccluder;
    if (f >= 5 && f <= 7) frame[1] = kOccluder;
    const ColorTrackerFrame& stats = tracker.update(frame);
    const auto& s0 = tracker.samples()[0];
    const auto& s1 = tracker.samples()[1];
    const auto& s2 = tracker.samples()[2];
    SCOPED_TRACE("frame " + std::to_string(f));
    ASSERT_TRUE(stats.modelFound);
    EXPECT_EQ(stats.observed, 12u);
    // Sample 2 is never disturbed: trusted from the third frame on.
    EXPECT_EQ(s2.trusted, f >= 2);
    EXPECT_EQ(s2.inlierStreak, f + 1);
    // Warm-up: the first two frames use the RANSAC inliers.
    EXPECT_EQ(stats.warmUp, f < 2);
    // Sample 0.
    const bool occluded0 = f >= 12 && f <= 14;
    EXPECT_EQ(s0.ransacInlier, !occluded0);
    EXPECT_EQ(s0.trusted, f >= 2 && (f < 12 || f >= 17));  // 15, 16: inlier, not yet trusted
    EXPECT_EQ(s0.comeback, f >= 12 && f <= 16);
    if (s0.comeback) {
      // Its last valid color followed the camera change of the trusted inliers.
      EXPECT_LT((s0.lastValid - truth[0]).norm(), 1e-6);
    }
    // Sample 1: an outlier run after only 5 inlier frames gives no comeback.
    const bool occluded1 = f >= 5 && f <= 7;
    EXPECT_EQ(s1.ransacInlier, !occluded1);
    EXPECT_FALSE(s1.comeback);
    EXPECT_EQ(s1.trusted, (f >= 2 && f < 5) || f >= 10);
    // Step 4: references are the trusted inliers and comebacks, in sample order.
    if (!stats.warmUp) {
      std::size_t expected = 0;
      for (const auto& s : tracker.samples()) expected += s.isReference() ? 1 : 0;
      EXPECT_EQ(stats.references, expected);
      EXPECT_EQ(tracker.correspondences().size(), expected);
    }
    EXPECT_EQ(stats.outliers, std::size_t(occluded0) + std::size_t(occluded1));
    EXPECT_EQ(stats.comebacks, std::size_t(s0.comeback));
    for (std::size_t k = 0; k < tracker.correspondences().size(); ++k) {
      const std::size_t i = tracker.referenceSamples()[k];
      EXPECT_EQ(tracker.correspondences()[k].source, digital[i]);
      EXPECT_LT((tracker.correspondences()[k].target - truth[i]).norm(), 1e-6);
    }
  }
}

TEST(ColorTracker, ReferenceColorsFollowTheFrames) {
  const std::vector<Vector3d> digital = camctl_test::randomLabColors(10, 4);
  ColorTracker tracker(digital);
  for (int f = 0; f < 6; ++f) {
    std::vector<Vector3d> frame = transferred(digital, 10 * f);  // big jumps
    if (f == 5) frame[4] = kOccluder;
    tracker.update(frame);
    const std::vector<Vector3d> truth = transferred(digital, 10 * f);
    for (std::size_t i = 0; i < digital.size(); ++i) {
      // Step 5: trusted inliers take their frame color, the others the RANSAC model's.
      EXPECT_LT((tracker.samples()[i].reference - truth[i]).norm(), 1e-6) << i << " " << f;
    }
  }
}

TEST(ColorTracker, FindsMovingOcclusionsUnderCameraDrift) {
  const std::vector<Vector3d> digital = camctl_test::randomLabColors(150, 8);
  ColorTracker tracker(digital);
  camctl::DeterministicRandom random(21);
  std::size_t tp = 0, fp = 0, fn = 0, referencesWrong = 0, references = 0;
  for (int f = 0; f < 60; ++f) {
    const std::vector<Vector3d> truth = transferred(digital, f);
    std::vector<Vector3d> frame = truth;
    std::set<std::size_t> corrupt;
    // A band of 30 samples sweeps across the card: occluded samples take the occluder's
    // color, and a few highlighted ones turn white.
    for (std::size_t k = 0; k < 30; ++k) corrupt.insert((std::size_t(f) * 2 + k) % 150);
    for (std::size_t i : corrupt) {
      // Occluder or highlight, whichever is clearly (> 25 ΔE) not the true color.
      const Vector3d white(99.0, 0.0, 0.0);
      Vector3d bad = i % 3 ? kOccluder : white;
      if ((bad - truth[i]).norm() < 25.0) bad = i % 3 ? white : kOccluder;
      frame[i] = bad + Vector3d(random.normal(), random.normal(), random.normal());
    }
    for (std::size_t i = 0; i < 150; ++i) {
      if (!corrupt.count(i)) frame[i] += 0.3 * Vector3d(random.normal(), random.normal(), 0.0);
    }
    const ColorTrackerFrame& stats = tracker.update(frame);
    ASSERT_TRUE(stats.modelFound);
    for (std::size_t i = 0; i < 150; ++i) {
      const bool flagged = !tracker.samples()[i].ransacInlier;
      tp += flagged && corrupt.count(i);
      fp += flagged && !corrupt.count(i);
      fn += !flagged && corrupt.count(i);
    }
    for (std::size_t k = 0; k < tracker.correspondences().size(); ++k) {
      const std::size_t i = tracker.referenceSamples()[k];
      ++references;
      referencesWrong += (tracker.correspondences()[k].target - truth[i]).norm() > 5.0;
    }
    // Samples behind the band had ≥ κ_c inlier frames before it reached them (from frame
    // 20 on, i ≥ 49): they come back.
    if (f >= 25) {
      EXPECT_GT(stats.comebacks, 20u) << f;
    }
  }
  EXPECT_GE(double(tp) / double(tp + fn), 0.99);
  EXPECT_GE(double(tp) / double(tp + fp), 0.99);
  EXPECT_EQ(referencesWrong, 0u) << "of " << references;
}

TEST(ColorTracker, UnobservedSamplesAndTrackingLoss) {
  const std::vector<Vector3d> digital = camctl_test::randomLabColors(8, 9);
  ColorTracker tracker(digital);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int f = 0; f < 12; ++f) tracker.update(transferred(digital, f));
  std::vector<Vector3d> frame = transferred(digital, 12);
  frame[2] = Vector3d(nan, nan, nan);  // outside the image
  const ColorTrackerFrame& stats = tracker.update(frame);
  EXPECT_EQ(stats.observed, 7u);
  EXPECT_EQ(stats.outliers, 0u);
  EXPECT_FALSE(tracker.samples()[2].observed);
  EXPECT_TRUE(tracker.samples()[2].comeback);
  EXPECT_EQ(stats.references, 8u);
  // Tracking lost: the last references stay, nothing is trusted.
  const auto kept = tracker.correspondences();
  const ColorTrackerFrame& lost = tracker.skipFrame();
  EXPECT_EQ(lost.observed, 0u);
  EXPECT_EQ(tracker.correspondences().size(), kept.size());
  for (const auto& s : tracker.samples()) EXPECT_FALSE(s.trusted);
  // Fewer than four observed samples: no model, every observed sample is an outlier.
  std::vector<Vector3d> sparse(8, Vector3d(nan, nan, nan));
  sparse[0] = transferred(digital, 13)[0];
  sparse[1] = transferred(digital, 13)[1];
  const ColorTrackerFrame& few = tracker.update(sparse);
  EXPECT_FALSE(few.modelFound);
  EXPECT_EQ(few.inliers, 0u);
  EXPECT_EQ(few.outliers, 2u);
  EXPECT_EQ(few.trusted, 0u);
  EXPECT_EQ(few.comebacks, 8u);  // all had long inlier runs
}

TEST(ColorTracker, RejectsDegenerateCardsAndFrames) {
  EXPECT_THROW(ColorTracker(camctl_test::randomLabColors(3, 1)), camctl::Error);
  const std::vector<Vector3d> same(10, Vector3d(50.0, 0.0, 0.0));
  EXPECT_THROW(ColorTracker{same}, camctl::Error);
  std::vector<Vector3d> withNan = camctl_test::randomLabColors(10, 2);
  withNan[4].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ColorTracker{withNan}, camctl::Error);
  camctl::ColorTrackerSettings bad;
  bad.trustedFrames = 0;
  EXPECT_THROW(ColorTracker(camctl_test::randomLabColors(10, 2), bad), camctl::Error);
  ColorTracker tracker(camctl_test::randomLabColors(10, 2));
  EXPECT_THROW(tracker.update(camctl_test::randomLabColors(9, 2)), camctl::Error);
  // All frame colors identical (a uniformly lit gray card region): no model.
  const ColorTrackerFrame& flat = tracker.update(std::vector<Vector3d>(10, Vector3d(60, 0, 0)));
  EXPECT_FALSE(flat.modelFound);
  EXPECT_EQ(flat.references, 0u);
}

// The step-2 extensions (ColorTrackerSettings::adaptiveFactor, anchorSmoothing,
// hysteresis, setSamplePositions): a sample that brightens by 3 ΔE per frame follows its
// own reference under the thesis' step 5 and is never rejected; against its anchor the
// drift accumulates and it is. Its neighbour on the card, corrupted by only 6 ΔE (below
// the fixed 10 ΔE), is rejected next to it; clean samples stay trusted.
TEST(ColorTracker, ExtensionsRejectSlowDriftAndWeakNeighboursOfOutliers) {
  const std::vector<Vector3d> digital = camctl_test::randomLabColors(24, 11);
  std::vector<Eigen::Vector2d> positions;
  for (int i = 0; i < 24; ++i) positions.emplace_back(i % 6, i / 6);  // a 6 × 4 grid
  camctl::ColorTrackerSettings thesis;
  camctl::ColorTrackerSettings extended;
  extended.adaptiveFactor = 3.0;
  extended.anchorSmoothing = 0.3;
  extended.hysteresis = 0.5;
  ColorTracker plain(digital, thesis), robust(digital, extended);
  robust.setSamplePositions(positions);
  const Vector3d drift(3.0, 0.0, 0.0), weak(0.0, 6.0, 0.0);
  bool plainRejected = false;
  for (int f = 0; f < 16; ++f) {
    std::vector<Vector3d> frame = transferred(digital, f);
    // Sample 0 drifts from frame 6 on; sample 1 (its neighbour) is off by 6 ΔE from 10 on.
    if (f >= 6) frame[0] += (f - 5) * drift;
    if (f >= 10) frame[1] += weak;
    plain.update(frame);
    robust.update(frame);
    SCOPED_TRACE("frame " + std::to_string(f));
    plainRejected = plainRejected || !plain.samples()[0].ransacInlier;
    if (f >= 9) {
      EXPECT_FALSE(robust.samples()[0].inlier);
    }
    if (f >= 10 && f <= 12) {  // the onset, next to the drifting sample
      EXPECT_FALSE(robust.samples()[1].inlier);
      EXPECT_TRUE(plain.samples()[1].ransacInlier);  // 6 ΔE < 10 ΔE
    }
    // Samples away from the two (not their neighbours) stay trusted.
    for (std::size_t i = 2; i < digital.size(); ++i) {
      if (f >= 2 && (positions[i].x() >= 3 || positions[i].y() >= 2)) {
        EXPECT_TRUE(robust.samples()[i].trusted) << "sample " << i;
      }
    }
    if (f >= 4) {
      EXPECT_LT(robust.lastFrame().threshold, thesis.ransac.threshold);
    }
  }
  EXPECT_FALSE(plainRejected);  // 3 ΔE per frame: the thesis' reference follows it

  camctl::ColorTrackerSettings bad;
  bad.anchorSmoothing = 1.5;
  EXPECT_THROW(ColorTracker(digital, bad), camctl::Error);
  bad = {};
  bad.hysteresis = -0.1;
  EXPECT_THROW(ColorTracker(digital, bad), camctl::Error);
  bad = {};
  bad.adaptiveFactor = 3.0;
  bad.minThreshold = 20.0;  // above the RANSAC threshold
  EXPECT_THROW(ColorTracker(digital, bad), camctl::Error);
  EXPECT_THROW(robust.setSamplePositions(std::vector<Eigen::Vector2d>(3)), camctl::Error);
}

// A highlight creeps onto sample 0 by 2 ΔE per frame while it is trusted (below the fixed
// 10 ΔE, so step 5 follows it and its reference ends up 8 ΔE off), then covers it (a
// clear outlier) and leaves at once. Against that reference the clean sample stays 8 ΔE
// off, inside the hysteresis' band (5–10 ΔE): an unlimited hold would keep it an outlier
// for good; outlierHoldFrames releases it two frames after it was last a clear outlier.
TEST(ColorTracker, HysteresisReleasesASampleTheOnsetOfItsCorruptionLeftBehind) {
  // Many samples, as on a real card: with few, the least-squares refinement of RANSAC's
  // model would absorb much of one inlier's error (its leverage).
  const std::vector<Vector3d> digital = camctl_test::randomLabColors(200, 5);
  camctl::ColorTrackerSettings settings;
  settings.hysteresis = 0.5;
  camctl::ColorTrackerSettings unlimited = settings;
  unlimited.outlierHoldFrames = 1 << 20;
  ColorTracker limited(digital, settings), forever(digital, unlimited);
  const Vector3d creep(0.0, 2.0, 0.0);
  for (int f = 0; f < 20; ++f) {
    std::vector<Vector3d> frame = transferred(digital, f);
    if (f >= 5 && f <= 8) frame[0] += (f - 4) * creep;  // the onset, 2–8 ΔE
    if (f == 9 || f == 10) frame[0] += kOccluder;       // covered: a clear outlier
    limited.update(frame);
    forever.update(frame);
    SCOPED_TRACE("frame " + std::to_string(f));
    if (f <= 8) {
      EXPECT_TRUE(limited.samples()[0].inlier);  // each step is below the threshold
    } else if (f <= 12) {                        // covered, then held two frames
      EXPECT_FALSE(limited.samples()[0].inlier);
    } else {
      if (f == 13) {
        EXPECT_GT(limited.samples()[0].residual, 5.0);  // against the onset's reference
      }
      EXPECT_TRUE(limited.samples()[0].inlier);
      EXPECT_FALSE(forever.samples()[0].inlier);
    }
  }
  EXPECT_TRUE(limited.samples()[0].trusted);  // κ_t frames after the release
  for (std::size_t i = 1; i < digital.size(); ++i) EXPECT_TRUE(limited.samples()[i].trusted);
}

// A hand covers sample 0 and its partial shadow dims the neighbouring sample 1 by 2 ΔE,
// less than the 5 ΔE that corrupt a reference (and than the 3 ΔE floor of the adaptive
// threshold). Noise-free frames bring the adaptive threshold down to its floor, whose half
// (the spatial rule's weak deviation, h = 0.5) would reject the shadowed sample; the weak
// deviation is never below the floor, so it stays an inlier, while a 4 ΔE shadow on
// sample 2 beside it is still rejected.
TEST(ColorTracker, SpatialCoherenceIgnoresDeviationsBelowTheNoiseFloor) {
  const std::vector<Vector3d> digital = camctl_test::randomLabColors(24, 17);
  std::vector<Eigen::Vector2d> positions;
  for (int i = 0; i < 24; ++i) positions.emplace_back(i % 6, i / 6);  // a 6 × 4 grid
  camctl::ColorTrackerSettings settings;
  settings.adaptiveFactor = 3.0;
  settings.anchorSmoothing = 0.3;
  settings.hysteresis = 0.5;
  ColorTracker tracker(digital, settings);
  tracker.setSamplePositions(positions);
  const Vector3d shadow = Vector3d(-1.0, 0.0, 0.0).normalized();
  for (int f = 0; f < 14; ++f) {
    std::vector<Vector3d> frame = transferred(digital, f);
    if (f >= 8) {
      frame[0] += kOccluder;
      frame[1] += 2.0 * shadow;
      frame[2] += 4.0 * shadow;
    }
    tracker.update(frame);
    SCOPED_TRACE("frame " + std::to_string(f));
    if (f < 8) continue;
    EXPECT_NEAR(tracker.lastFrame().threshold, settings.minThreshold, 1e-9);
    EXPECT_FALSE(tracker.samples()[0].inlier);
    EXPECT_TRUE(tracker.samples()[1].inlier);
    if (f == 8) {
      EXPECT_FALSE(tracker.samples()[2].inlier);  // 4 ΔE beyond the 3 ΔE floor
    }
  }

  camctl::ColorTrackerSettings bad = settings;
  bad.outlierHoldFrames = 0;
  EXPECT_THROW(ColorTracker(digital, bad), camctl::Error);
  bad = {};
  bad.hysteresis = 0.5;
  bad.minThreshold = 0.0;  // the weak deviation's floor, also without the adaptive threshold
  EXPECT_THROW(ColorTracker(digital, bad), camctl::Error);
}

// Step 5 carries the reference of a sample out of view by each frame's model (A, t),
// fitted to noisy trusted colors of a narrow gamut; carried to a far color, those fits'
// errors compound frame by frame. After 60 frames out of view, samples of a distant color
// come back unchanged (but for the ±1 ΔE per channel noise) and, without the bound, about
// 70 ΔE from their carried references: false outliers, as on astronaut seed 101. The bound
// resets, on their return, the carried references that are farther than 1.5 × the threshold
// from the frame's own digital → frame color model, which the frame colors agree with.
TEST(ColorTracker, CarriedBoundStopsTheDriftOfReferencesOutOfView) {
  camctl::DeterministicRandom random(23);
  std::vector<Vector3d> digital;
  for (int i = 0; i < 40; ++i)  // the visible part: a narrow, brownish gamut
    digital.emplace_back(random.uniform(45.0, 60.0), random.uniform(0.0, 8.0),
                         random.uniform(5.0, 15.0));
  for (int i = 0; i < 10; ++i)  // leaves the view: saturated blue
    digital.emplace_back(random.uniform(30.0, 35.0), random.uniform(20.0, 25.0),
                         random.uniform(-60.0, -55.0));
  camctl::ColorTrackerSettings settings;
  settings.adaptiveFactor = 3.0;
  settings.anchorSmoothing = 0.3;
  settings.hysteresis = 0.5;
  camctl::ColorTrackerSettings unbounded = settings;
  unbounded.carriedBound = 0.0;
  ColorTracker bounded(digital, settings), carried(digital, unbounded);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int back = 65;
  for (int f = 0; f <= back + 1; ++f) {  // the reset needs the frame of the return
    std::vector<Vector3d> frame = transferred(digital, f % 4);  // the camera wavers
    for (Vector3d& c : frame)
      c +=
          Vector3d(random.uniform(-1.0, 1.0), random.uniform(-1.0, 1.0), random.uniform(-1.0, 1.0));
    if (f >= 5 && f < back)
      for (int i = 40; i < 50; ++i) frame[i] = Vector3d::Constant(nan);
    bounded.update(frame);
    carried.update(frame);
  }
  int boundedInliers = 0, carriedInliers = 0;
  for (int i = 40; i < 50; ++i) {
    boundedInliers += bounded.samples()[i].inlier;
    carriedInliers += carried.samples()[i].inlier;
  }
  EXPECT_EQ(boundedInliers, 10);
  EXPECT_LE(carriedInliers, 5) << "the carried references did not drift: the test shows nothing";

  camctl::ColorTrackerSettings bad;
  bad.carriedBound = -1.0;
  EXPECT_THROW(ColorTracker(digital, bad), camctl::Error);
}
