#pragma once
// Robust and stable color tracking (thesis ch. 5 §5.2, Fig. 25): turns the colors read at
// known positions of a marker in each video frame into color references (digital marker
// color → video color) for the balancing field (camctl::ColorField), rejecting the
// positions whose color changed for external reasons (occlusion, specular highlights,
// tracking misalignment, §5.1) while following the global change of the camera's own
// parameters (exposure, gain, white balance).
//
// Per frame, for the frame colors d_i (Lab; non-finite: not observed in this frame):
//  step 2  outlier detection: RANSAC on the affine model d = A r + t between the current
//          reference colors r_i and the d_i (camctl::RansacAffine, 4-pair sets, 99 %,
//          ≈ 10 ΔE). A RANSAC inlier becomes a trusted inlier once it has been an inlier
//          for κ_t consecutive frames (default 3); the others count as outliers.
//  step 3  reconstruction: a trusted inlier stores its color as its last valid color. The
//          last valid colors of all other samples follow the global affine change of the
//          trusted inliers since the previous frame. An outlier whose most recent inlier
//          run lasted at least κ_c frames (default 10) is a comeback point: its updated
//          last valid color stands in for its corrupted one.
//  step 4  references: (c_i, d_i) for every trusted inlier (d_i its frame color) and
//          every comeback point (d_i its updated last valid color), c_i the digital color.
//  step 5  reference update: trusted inliers' frame colors become their reference colors
//          for the next frame; all other references are moved by the RANSAC model (A, t).
//
// Until κ_t frames have been tracked nothing can be trusted yet; during that warm-up the
// RANSAC inliers of the frame are used as references (settings.warmUpWithInliers), so
// that the first frames are balanced too.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "camctl/color/AffineColorMap.h"
#include "camctl/color/ColorCorrespondence.h"
#include "camctl/color/RansacAffine.h"

namespace camctl {

struct ColorTrackerSettings {
  RansacAffineSettings ransac;
  int trustedFrames = 3;    // κ_t (ch. 5 §5.2 step 2)
  int comebackFrames = 10;  // κ_c (ch. 5 §5.2 step 3)
  bool warmUpWithInliers = true;
  // Extensions of step 2 (not in the thesis), each off at 0.
  //  - adaptiveFactor k: a sample trusted in the last frame has its own last color as
  //    reference (step 5), so its residual is frame-to-frame noise (≈ 1 ΔE), not the
  //    affine model's misfit of digital or carried references that the fixed ≈ 10 ΔE
  //    (ch. 5 §5.1) has to tolerate. Such samples are inliers only within
  //    clamp(k · 1.4826 · median residual of those samples, minThreshold, threshold), k
  //    robust standard deviations of this frame's noise; the others keep the fixed one.
  // Step 5 replaces a trusted inlier's reference by its frame color every frame, so a
  // sample whose color drifts a little per frame (a highlight sliding onto it, the soft
  // edge of an occluder) follows its own corruption and stays an inlier. Against that:
  //  - anchorSmoothing α in (0, 1]: each sample also keeps an anchor, its color when it
  //    became trusted, carried by the frame's RANSAC model (A, t) like the references of
  //    untrusted samples, and moved only by α of its trusted frame color's deviation from
  //    that prediction (an exponential average: a step-by-step drift accumulates against
  //    it, noise averages out). A sample farther than the frame's RANSAC threshold from
  //    A·anchor + t is an outlier (its threshold as above).
  //  - hysteresis h in (0, 1]: an outlier of the last frame stays one while its residual
  //    exceeds h times its threshold (occluders and highlights leave gradually), and, with
  //    setSamplePositions(), so does one next to a clear outlier (they are contiguous).
  //    That weak bar is never below minThreshold: under it a residual is frame noise.
  //  - outlierHoldFrames: the hysteresis holds an outlier at most this many frames after it was
  //    last a clear one (rejected by RANSAC or beyond its threshold). An exit takes a frame
  //    or two; a longer hold is against the reference the corruption's onset left behind
  //    (step 5 followed it while the sample was trusted). Diagnosed on the seed 1–2 clips
  //    (bench/README.md, bench_outliers --breakdown).
  double adaptiveFactor = 0.0;
  double minThreshold = 3.0;  // ΔE76, the floor of the adaptive threshold
  double anchorSmoothing = 0.0;
  double hysteresis = 0.0;
  int outlierHoldFrames = 2;
  //  - carriedBound b (only with one of the extensions above on, so --thesis is unchanged;
  //    0: off): step 5 carries an untrusted sample's reference (and anchor; step 3 its last
  //    valid color) by each frame's model, and those frame-to-frame fits compound: after
  //    tens of frames occluded or out of view a carried color can be 30–80 ΔE off while the
  //    sample's color is within a few ΔE of its digital color through one affine map
  //    (astronaut seed 101, bench/README.md), so it stays a false outlier for good. When a
  //    carried color is farther than b × the RANSAC threshold from the sample's digital
  //    color through the frame's own digital → frame model (RANSAC, as step 2 starts, §5.1)
  //    and the sample's frame color is within the threshold of that prediction, it is reset
  //    to the prediction. The agreement matters: without it a prediction extrapolated to
  //    colors the inliers do not span reset good references (astronaut seed 102).
  double carriedBound = 1.5;

  // Throws camctl::Error naming the bad setting.
  void validate() const;
};

// What the tracker knows about one sample position after a frame.
struct ColorSampleState {
  bool observed = false;      // a finite color was read this frame
  bool ransacInlier = false;  // RANSAC alone (step 2 as in the thesis)
  bool inlier = false;        // step 2 with the extensions (anchor, hysteresis), before κ_t
  bool driftOutlier = false;  // a RANSAC inlier rejected by the anchor test
  double driftResidual = 0.0;  // ‖A anchor_i + t − d_i‖ (ΔE76); NaN: no anchor or not observed
  bool hasAnchor = false;
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
  bool trusted = false;    // step-2 inlier for ≥ κ_t consecutive frames
  bool comeback = false;   // outlier (or untrusted inlier) standing in with its last valid color
  double residual = 0.0;   // ‖A r_i + t − d_i‖ (ΔE76) of step 2; NaN: not observed
  double threshold = 0.0;  // the inlier threshold applied to it (fixed or adaptive)
  int inlierStreak = 0;    // consecutive RANSAC-inlier frames up to this one
  int framesSinceClear = 1 << 20;  // frames since the sample was last a clear outlier
  int validRun = 0;  // length of the inlier run that last stored lastValid (κ_c test)
  bool hasLastValid = false;
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();   // r_i for the next frame (step 5)
  Eigen::Vector3d lastValid = Eigen::Vector3d::Zero();   // step 3
  Eigen::Vector3d frameColor = Eigen::Vector3d::Zero();  // d_i as read this frame

  bool isReference() const { return trusted || comeback; }
};

// Per-frame statistics (the diagnostics of camctl-ar).
struct ColorTrackerFrame {
  int frame = 0;
  bool modelFound = false;            // RANSAC found an affine model
  std::size_t observed = 0;           // samples with a finite color
  std::size_t inliers = 0;            // step-2 inliers (RANSAC and the extensions)
  std::size_t outliers = 0;           // observed samples that are not step-2 inliers
  std::size_t ransacInliers = 0;      // RANSAC alone
  std::size_t extensionOutliers = 0;  // RANSAC inliers rejected by the anchor or hysteresis
  double threshold = 0.0;     // the adaptive threshold of the trusted samples (ΔE76; else fixed)
  std::size_t trusted = 0;    // trusted inliers
  std::size_t comebacks = 0;  // comeback points (step 3)
  std::size_t references = 0;
  bool warmUp = false;  // references are this frame's RANSAC inliers (warm-up)
  int ransacIterations = 0;
  double meanInlierResidual = 0.0;  // ΔE76
  AffineColorMap model;             // (A, t): references → frame colors
  bool trustedChangeFound = false;  // the trusted-inlier affine change of step 3
  AffineColorMap trustedChange;
};

class ColorTracker {
 public:
  // `digitalLab`: the digital reference colors c_i of the sample positions (Lab), which
  // are also the first reference colors r_i. Throws camctl::Error for fewer than four
  // samples, a non-finite color, coplanar colors (no affine model is determined by them)
  // or bad settings.
  explicit ColorTracker(std::span<const Eigen::Vector3d> digitalLab,
                        const ColorTrackerSettings& settings = {});

  // Extension: the samples' positions on the marker (any unit), for the spatial coherence
  // of the outliers: with settings.hysteresis > 0, a RANSAC inlier whose residual exceeds
  // hysteresis × its threshold next to (within 1.5 median nearest-neighbour distances of)
  // a clear outlier is an outlier too. Throws camctl::Error for the wrong count or a
  // non-finite position.
  void setSamplePositions(std::span<const Eigen::Vector2d> positions);

  // Steps 2–5 for one frame. `frameLab` holds one color per sample (non-finite: not
  // observed, e.g. outside the image); throws camctl::Error for the wrong count.
  const ColorTrackerFrame& update(std::span<const Eigen::Vector3d> frameLab);
  // A frame without a usable marker (tracking lost): nothing is observed, streaks end, the
  // reference set of the last frame is kept as it was.
  const ColorTrackerFrame& skipFrame();

  // Step 4's references of the last update: digital color → video color, Lab.
  const std::vector<ColorCorrespondence>& correspondences() const { return _correspondences; }
  // Sample index of each correspondence.
  const std::vector<std::size_t>& referenceSamples() const { return _referenceSamples; }
  const std::vector<ColorSampleState>& samples() const { return _samples; }
  const ColorTrackerFrame& lastFrame() const { return _last; }
  std::span<const Eigen::Vector3d> digitalColors() const { return _digital; }
  const ColorTrackerSettings& settings() const { return _settings; }
  std::size_t sampleCount() const { return _digital.size(); }
  int framesTracked() const { return _frames; }

 private:
  ColorTrackerSettings _settings;
  RansacAffine _ransac;
  RansacAffine _digitalRansac;  // carriedBound's model, its own random sequence
  std::vector<Eigen::Vector3d> _digital;
  std::vector<ColorSampleState> _samples;
  std::vector<std::vector<std::size_t>> _neighbours;  // setSamplePositions
  std::vector<ColorCorrespondence> _correspondences;
  std::vector<std::size_t> _referenceSamples;
  ColorTrackerFrame _last;
  int _frames = 0;

  bool extended() const;
  // carriedBound: `carried` for sample i, or the prediction where it drifted and the frame
  // color agrees with the prediction.
  Eigen::Vector3d bounded(const std::optional<AffineColorMap>& predict, std::size_t i,
                          const Eigen::Vector3d& carried) const;
};

}  // namespace camctl
