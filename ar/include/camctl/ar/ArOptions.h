#pragma once
// The settings of one camctl-ar run (thesis ch. 5 §5): inputs, outputs, balancing and
// tracking parameters; ar_app/ArCommandLine fills them from the command line.
#include <optional>
#include <string>

#include <Eigen/Core>

namespace camctl::ar {

enum class BalanceMode { Rbf, Affine, None };
const char* balanceName(BalanceMode mode);

struct ArOptions {
  std::string video, card, model, output, intrinsics, diagnostics;
  // Instead of the card: a planar natural-feature target (common/PlanarTarget.h).
  std::string target;
  double targetWidth = 0.0;  // metres
  int targetSamples = 200;   // at most this many color sampling positions
  bool akaze = false;        // AKAZE features instead of ORB
  double modelScale = 1.0;
  Eigen::Vector3d modelOffset = Eigen::Vector3d::Zero();
  std::optional<double> fov;  // vertical, degrees
  BalanceMode balance = BalanceMode::Rbf;
  bool sideBySide = false;
  int maxFrames = 0;      // 0: all
  int renderSize = 256;   // side of the object render window, pixels
  int lutSize = 17;       // rbf: N³ LUT baked from the field per frame; 0: per-pixel field
  double decimate = 0.0;  // libapriltag quad_decimate; 0: from the frame width (MarkerDetector)
  int holdFrames = 5;     // tracking loss: frames the last pose is held before hiding
  int threads = 2;
  double ransacThreshold = 10.0;  // ΔE76 (ch. 5 §5.1, Figs. 23–24)
  // Extensions of step 2 (camctl::RansacAffineSettings::adaptiveFactor,
  // camctl::ColorTrackerSettings::anchorSmoothing / hysteresis); 0 turns each off.
  double ransacAdaptive = 3.0;
  double anchorSmoothing = 0.3;
  double outlierHysteresis = 0.5;
  bool progress = true;  // progress bar (only on a terminal)
  // The output video (common::VideoFileWriter): "h264" (libx264) or "mpeg4"; x264's CRF and
  // preset; the input's audio copied unchanged (false: dropped).
  std::string codec = "h264";
  int crf = 20;
  std::string preset = "ultrafast";
  bool audio = true;

  static constexpr double kDefaultFov = 60.0;
};

}  // namespace camctl::ar
