#include "camctl/sim/CameraSettingsSequence.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "camctl/DeterministicRandom.h"
#include "camctl/Error.h"

namespace camctl {

namespace {

// A smooth bounded random walk: velocity v ← 0.9 v + 0.1 · step · N(0, 1), x ← x + v,
// reflected at [lo, hi]. `step` is a fraction of the range per frame.
class SmoothWalk {
 public:
  SmoothWalk(double start, double lo, double hi, double step)
      : _value(start), _lo(lo), _hi(hi), _step(step * (hi - lo)) {}
  double value() const { return _value; }
  void advance(DeterministicRandom& random) {
    _velocity = 0.9 * _velocity + 0.1 * _step * random.normal();
    _value += _velocity;
    if (_value > _hi) {
      _value = 2.0 * _hi - _value;
      _velocity = -_velocity;
    }
    if (_value < _lo) {
      _value = 2.0 * _lo - _value;
      _velocity = -_velocity;
    }
    _value = std::clamp(_value, _lo, _hi);
  }

 private:
  double _value;
  double _lo, _hi, _step;
  double _velocity = 0.0;
};

CameraSettings baseSettings(const CameraSequenceSettings& s) {
  CameraSettings settings;
  settings.shotNoise = s.shotNoise;
  settings.readNoise = s.readNoise;
  settings.jpegQuality = s.jpegQuality;
  return settings;
}

// Log-linear interpolation along the preset list at the continuous position u.
void applyWhiteBalance(const std::vector<WhiteBalanceChoice>& choices, double u,
                       CameraFrame& frame) {
  if (choices.empty()) {
    frame.whiteBalanceName = "neutral";
    return;
  }
  const std::size_t last = choices.size() - 1;
  u = std::clamp(u, 0.0, static_cast<double>(last));
  const std::size_t i = std::min(static_cast<std::size_t>(std::floor(u)), last);
  const std::size_t j = std::min(i + 1, last);
  const double t = u - static_cast<double>(i);
  const Eigen::Vector3d a = choices[i].multipliers.array().log().matrix();
  const Eigen::Vector3d b = choices[j].multipliers.array().log().matrix();
  frame.settings.whiteBalance = ((1.0 - t) * a + t * b).array().exp().matrix();
  std::ostringstream name;
  if (t < 1e-9 || i == j) {
    name << choices[i].name;
  } else {
    name.precision(2);
    name << std::fixed << choices[i].name << "->" << choices[j].name << " " << t;
  }
  frame.whiteBalanceName = name.str();
}

void validate(const CameraSequenceSettings& s) {
  if (s.frames == 0) throw Error("camera sequence: at least one frame is needed");
  for (const WhiteBalanceChoice& choice : s.whiteBalances) {
    if (!choice.multipliers.allFinite() || !(choice.multipliers.minCoeff() > 0.0)) {
      throw Error("camera sequence: white balance " + choice.name + " has a bad multiplier");
    }
  }
}

}  // namespace

std::string_view CameraSettingsSequence::effectName(Effect effect) {
  switch (effect) {
    case Effect::Brightness:
      return "brightness";
    case Effect::Contrast:
      return "contrast";
    case Effect::Exposure:
      return "exposure";
    case Effect::Gain:
      return "gain";
    case Effect::Saturation:
      return "saturation";
    case Effect::WhiteBalance:
      return "whitebalance";
  }
  return "?";
}

CameraSettingsSequence::Effect CameraSettingsSequence::parseEffect(std::string_view name) {
  for (Effect effect : kEffects) {
    if (effectName(effect) == name) return effect;
  }
  std::string message = "camera sequence: unknown effect \"";
  message += name;
  message += "\" (brightness, contrast, exposure, gain, saturation, whitebalance)";
  throw Error(message);
}

std::vector<CameraFrame> CameraSettingsSequence::randomWalk(const CameraSequenceSettings& s) {
  validate(s);
  DeterministicRandom random(s.seed);
  constexpr double kStep = 0.08;
  SmoothWalk exposure(0.0, s.exposureMin, s.exposureMax, kStep);
  SmoothWalk gain(s.gainMin, s.gainMin, s.gainMax, kStep);
  SmoothWalk contrast(1.0, s.contrastMin, s.contrastMax, kStep);
  SmoothWalk saturation(1.0, s.saturationMin, s.saturationMax, kStep);
  SmoothWalk brightness(0.0, s.brightnessMin, s.brightnessMax, kStep);
  SmoothWalk shoulder(s.shoulderMin, s.shoulderMin, s.shoulderMax, kStep);
  const double lastPreset =
      s.whiteBalances.empty() ? 0.0 : static_cast<double>(s.whiteBalances.size() - 1);
  SmoothWalk whiteBalance(0.0, 0.0, std::max(lastPreset, 1e-9), kStep);
  std::vector<CameraFrame> frames;
  frames.reserve(s.frames);
  for (std::size_t f = 0; f < s.frames; ++f) {
    if (f > 0) {
      for (SmoothWalk* walk :
           {&exposure, &gain, &contrast, &saturation, &brightness, &shoulder, &whiteBalance}) {
        walk->advance(random);
      }
    }
    CameraFrame frame;
    frame.settings = baseSettings(s);
    frame.settings.exposureStops = exposure.value();
    frame.settings.gainDb = gain.value();
    frame.settings.toneCurve.contrast = contrast.value();
    frame.settings.toneCurve.shoulder = shoulder.value();
    frame.settings.saturation = saturation.value();
    frame.settings.brightness = brightness.value();
    applyWhiteBalance(s.whiteBalances, whiteBalance.value(), frame);
    frames.push_back(std::move(frame));
  }
  return frames;
}

std::vector<CameraFrame> CameraSettingsSequence::effectSweep(Effect effect,
                                                             const CameraSequenceSettings& s) {
  validate(s);
  // The warmest and coolest presets (blue/red ratio) for the white-balance sweep.
  std::size_t warm = 0, cool = 0;
  for (std::size_t i = 0; i < s.whiteBalances.size(); ++i) {
    const auto ratio = [&](std::size_t k) {
      return s.whiteBalances[k].multipliers.z() / s.whiteBalances[k].multipliers.x();
    };
    if (ratio(i) < ratio(warm)) warm = i;
    if (ratio(i) > ratio(cool)) cool = i;
  }
  std::vector<CameraFrame> frames;
  frames.reserve(s.frames);
  for (std::size_t f = 0; f < s.frames; ++f) {
    // t: 0 → 1 (max) over the first quarter, → −1 (min) by three quarters, → 0 at the end.
    const double x =
        s.frames == 1 ? 0.0 : static_cast<double>(f) / static_cast<double>(s.frames - 1);
    const double t = x < 0.25   ? 4.0 * x
                     : x < 0.75 ? 1.0 - 4.0 * (x - 0.25)
                                : -1.0 + 4.0 * (x - 0.75);
    const auto between = [t](double lo, double base, double hi) {
      return t >= 0.0 ? base + t * (hi - base) : base + t * (base - lo);
    };
    CameraFrame frame;
    frame.settings = baseSettings(s);
    frame.whiteBalanceName = s.whiteBalances.empty() ? "neutral" : s.whiteBalances.front().name;
    if (!s.whiteBalances.empty()) frame.settings.whiteBalance = s.whiteBalances.front().multipliers;
    switch (effect) {
      case Effect::Brightness:
        frame.settings.brightness = between(s.brightnessMin, 0.0, s.brightnessMax);
        break;
      case Effect::Contrast:
        frame.settings.toneCurve.contrast = between(s.contrastMin, 1.0, s.contrastMax);
        break;
      case Effect::Exposure:
        frame.settings.exposureStops = between(s.exposureMin, 0.0, s.exposureMax);
        break;
      case Effect::Gain:
        // Gain cannot go below its default of 0 dB: the sweep is 0 → max → 0 → max/2 → 0.
        frame.settings.gainDb = std::abs(between(-0.5 * s.gainMax, 0.0, s.gainMax));
        break;
      case Effect::Saturation:
        frame.settings.saturation = between(s.saturationMin, 1.0, s.saturationMax);
        break;
      case Effect::WhiteBalance:
        if (!s.whiteBalances.empty()) {
          const Eigen::Vector3d base = s.whiteBalances.front().multipliers.array().log().matrix();
          const Eigen::Vector3d hi = s.whiteBalances[cool].multipliers.array().log().matrix();
          const Eigen::Vector3d lo = s.whiteBalances[warm].multipliers.array().log().matrix();
          const Eigen::Vector3d mixed = t >= 0.0 ? Eigen::Vector3d(base + t * (hi - base))
                                                 : Eigen::Vector3d(base - t * (lo - base));
          frame.settings.whiteBalance = mixed.array().exp().matrix();
          std::ostringstream name;
          name.precision(2);
          name << std::fixed << s.whiteBalances.front().name << "->"
               << s.whiteBalances[t >= 0.0 ? cool : warm].name << " " << std::abs(t);
          frame.whiteBalanceName = name.str();
        }
        break;
    }
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace camctl
