#pragma once
// The ground-truth sidecar of the sample video, `<video>.truth.csv`: a `#` comment block
// describing the camera model and the conventions, a header line, one row per frame:
//
//   frame, time_s, marker_visible (0/1), visible_tags (ids ';'), c0x, c0y … c3x, c3y (the
//   card's or target's corners in frame pixels: top-left, top-right, bottom-right,
//   bottom-left of its image; empty behind the camera), fx, fy, cx, cy,
//   R00 … R22 (card → camera rotation, OpenCV camera: x right, y down, z forward),
//   t0, t1, t2 (metres), illumination, the CameraSettings columns (exposure, gain_db, wb_r,
//   wb_g, wb_b, saturation, tone_curve, tone_shoulder, tone_gamma, tone_contrast,
//   tone_pivot, brightness, shot_noise, read_noise, jpeg_quality), wb_blend, heavy_blur,
//   motion_blur_px, hand_visible, highlight_visible, occluded_samples (ids ';'),
//   highlighted_samples (ids ';'), hand_touched_samples (ids ';')
//
// The true camera color transfer of a frame for a digital sRGB color c in [0, 1] is
// CameraColorModel().transferSrgb(c, CameraSettings::fromCsv(header, row, …), illumination).
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "ClipScript.h"
#include "HandShape.h"
#include "camctl/sim/CameraColorModel.h"
#include "common/MarkerCard.h"

namespace camctl::samplevideo {

// What a frame's truth row says about the marker and the samples.
struct FrameTruth {
  bool markerVisible = false;  // the card: some tag visible; a target: see kTargetVisibleShare
  std::vector<int> visibleTags;
  std::vector<int> occludedSamples;     // the hand moves the window's true color > 5 ΔE
  std::vector<int> handTouchedSamples;  // the hand touches the window at all
  std::vector<int> highlightedSamples;
};

// The card's corners (top-left, top-right, bottom-right, bottom-left) through `pose`.
std::vector<std::optional<Eigen::Vector2d>> cardCorners(const common::MarkerCard& card,
                                                        const common::CameraIntrinsics& k,
                                                        const CameraPose& pose);

class TruthCsv {
 public:
  // A tag under a highlight brighter than this (relative to the light on white paper) is
  // not counted as visible: the highlight washes its black modules out.
  static constexpr double kTagHighlight = 0.25;
  // A planar target (a tag-less card, common/PlanarTarget.h) is visible when at least this
  // share of its surface (a 16 × 16 grid) lies in the frame, untouched by the hand, in a
  // frame without heavy motion blur.
  static constexpr double kTargetVisibleShare = 0.5;

  TruthCsv(const common::MarkerCard& card, const common::CameraIntrinsics& intrinsics,
           double illumination);

  // An occluded (highlighted) sample: the hand (highlight) moves the true camera color of
  // the sample window's mean by more than this (CIE ΔE*76), half the outlier threshold
  // of §5.2 step 2.
  static constexpr double kCorruptDeltaE = 5.0;

  // The truth of one frame (the hand and highlight of `plan`, the mid-exposure pose);
  // `withoutHand` and `withHand` are the frame's linear radiance before and after the
  // hand was painted (width × height × 3).
  FrameTruth evaluate(const FramePlan& plan, const HandShape& hand,
                      const std::vector<float>& withoutHand,
                      const std::vector<float>& withHand) const;

  void writeHeader(std::ostream& out, const std::string& description) const;
  void writeRow(std::ostream& out, const FramePlan& plan, const FrameTruth& truth,
                double fps) const;

 private:
  bool targetVisible(const FramePlan& plan, const HandShape& hand) const;

  common::MarkerCard _card;
  common::CameraIntrinsics _intrinsics;
  double _illumination;
  CameraColorModel _model;
};

}  // namespace camctl::samplevideo
