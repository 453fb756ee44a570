#pragma once
// The scripted events of the simulated sample video (thesis ch. 5 §5.1, the four things a
// color tracker must cope with), as a function of the clip position s = frame / (N − 1) in
// [0, 1], so that a 10-frame test clip and a 90-frame demo clip show the same story:
//
//   hand-held camera   smooth random pose about a viewpoint 0.30 m in front of the card,
//                      22° off its normal (sums of sines with seeded phases);
//   changing camera    auto-exposure drift (±0.35 EV, darker while the hand is in view),
//   parameters         a white-balance change from darktable's Cloudy to its Fluorescent
//                      preset (relative to Daylight, Canon EOS 5D Mark II by default),
//                      a fixed filmic tone curve, sensor noise, JPEG quantization;
//   occlusion          a skin-colored two-finger hand and palm sweeping over the patches
//                      and the photo, s ∈ [0.26, 0.52];
//   specular highlight a thin elongated highlight crossing the card diagonally from the
//                      top right to the bottom left (between the tags), s ∈ [0.30, 0.92];
//   tracking loss      a close-up (0.15 m) that pushes both tags partly out of view,
//                      s ∈ [0.52, 0.70], and heavy motion blur (a 3.5° whip pan during the
//                      exposure), s ∈ [0.74, 0.83].
//
// Poses are card → camera in the OpenCV convention (x right, y down, z forward).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "camctl/sim/CameraColorModel.h"
#include "common/CameraIntrinsics.h"

namespace camctl::samplevideo {

struct CameraPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // card → camera
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // metres
  Eigen::Vector3d toCamera(const Eigen::Vector3d& card) const {
    return rotation * card + translation;
  }
};

// The occluding hand in frame pixels: capsules (fingers) and a disc (palm).
struct Hand {
  bool active = false;
  struct Capsule {
    Eigen::Vector2d a, b;
    double radius = 0;
  };
  std::vector<Capsule> fingers;
  Eigen::Vector2d palmCentre = Eigen::Vector2d::Zero();
  double palmRadius = 0;
  double edgeSoftness = 1;  // out-of-focus edge width, pixels
};

// A specular highlight on the card surface, in card coordinates: an anisotropic Gaussian
// of white light added to the card's linear radiance.
struct Highlight {
  bool active = false;
  Eigen::Vector2d centreM = Eigen::Vector2d::Zero();
  Eigen::Vector2d longAxis = Eigen::Vector2d::UnitX();  // unit
  double sigmaLongM = 0, sigmaShortM = 0;
  double amplitude = 0;  // linear, relative to the light on white paper = illumination
  double at(const Eigen::Vector2d& cardM) const;
};

struct FramePlan {
  int index = 0;
  double s = 0;                          // clip position in [0, 1]
  CameraPose pose;                       // mid-exposure
  std::vector<CameraPose> shutterPoses;  // poses averaged over the exposure (1: sharp)
  bool heavyBlur = false;
  double blurPx = 0;  // motion-blur extent at the image centre, pixels
  CameraSettings settings;
  double whiteBalanceBlend = 0;  // 0: first preset, 1: second
  Hand hand;
  Highlight highlight;
};

struct ClipSettings {
  int frames = 90;
  int width = 1280, height = 720;
  std::uint32_t seed = 1;
  double horizontalFovDeg = 60.0;
  // Linear value of the card's sRGB white under the scene light.
  double illumination = 0.8;
  // White-balance multipliers (relative to the scene's neutral preset) at the start and
  // the end of the change.
  Eigen::Vector3d whiteBalanceStart = Eigen::Vector3d::Ones();
  Eigen::Vector3d whiteBalanceEnd = Eigen::Vector3d::Ones();
};

class ClipScript {
 public:
  explicit ClipScript(ClipSettings settings);

  const ClipSettings& settings() const { return _settings; }
  common::CameraIntrinsics intrinsics() const;
  FramePlan frame(int index) const;

 private:
  double wobble(int channel, double s) const;  // smooth, in [-1, 1]

  ClipSettings _settings;
  struct Wave {
    double frequency, phase, weight;
  };
  std::vector<std::vector<Wave>> _waves;
};

}  // namespace camctl::samplevideo
