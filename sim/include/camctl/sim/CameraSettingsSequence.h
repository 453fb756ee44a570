#pragma once
// Sequences of camera settings for the synthetic color-checker datasets of ch. 5 §2.2:
// either one smooth random walk of all parameters at once, or the thesis' six single-
// effect sets of Fig. 5 (brightness, contrast, exposure, gain, color intensity, white
// balance), each "beginning with all the parameters set to default … gradually changed to
// its maximum value, then its minimum value, and finally back to its original setting".
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "camctl/sim/CameraColorModel.h"

namespace camctl {

// A white balance the sequence may choose: a camera preset relative to the scene-neutral
// preset (WhiteBalancePreset::relativeTo).
struct WhiteBalanceChoice {
  std::string name;
  Eigen::Vector3d multipliers = Eigen::Vector3d::Ones();
};

struct CameraFrame {
  CameraSettings settings;
  // The white balance between which presets the frame lies, e.g. "Daylight→Tungsten 0.30".
  std::string whiteBalanceName;
};

struct CameraSequenceSettings {
  std::size_t frames = 200;
  std::uint32_t seed = 1;
  // The presets to walk through; the first is the default (neutral, e.g. Daylight). Empty:
  // neutral only.
  std::vector<WhiteBalanceChoice> whiteBalances;
  // Parameter ranges [min, max]; the defaults lie inside.
  double exposureMin = -1.5, exposureMax = 1.0;
  double gainMin = 0.0, gainMax = 12.0;
  double contrastMin = 0.6, contrastMax = 1.8;
  double saturationMin = 0.4, saturationMax = 1.6;
  double brightnessMin = -0.12, brightnessMax = 0.12;
  double shoulderMin = 0.0, shoulderMax = 2.0;
  // Constant through the sequence: the camera's sensor and codec.
  double shotNoise = 2e-4;
  double readNoise = 2e-3;
  int jpegQuality = 85;
};

class CameraSettingsSequence {
 public:
  enum class Effect { Brightness, Contrast, Exposure, Gain, Saturation, WhiteBalance };
  static constexpr Effect kEffects[] = {Effect::Brightness, Effect::Contrast,
                                        Effect::Exposure,   Effect::Gain,
                                        Effect::Saturation, Effect::WhiteBalance};
  static std::string_view effectName(Effect effect);
  // "brightness", "contrast", "exposure", "gain", "saturation", "whitebalance"; throws
  // camctl::Error for another name.
  static Effect parseEffect(std::string_view name);

  // All parameters at once, each a smooth random walk (damped velocity driven by fixed-
  // seed normal steps, reflected at the range), starting from the defaults at frame 0.
  // The white balance walks along the preset list, interpolating the multipliers
  // log-linearly between neighbours.
  static std::vector<CameraFrame> randomWalk(const CameraSequenceSettings& settings);
  // One parameter default → max → min → default (piecewise linear in the frame index);
  // for the white balance "max" and "min" are the presets with the largest and smallest
  // blue/red ratio.
  static std::vector<CameraFrame> effectSweep(Effect effect,
                                              const CameraSequenceSettings& settings);
};

}  // namespace camctl
