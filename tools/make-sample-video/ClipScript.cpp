#include "ClipScript.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "camctl/DeterministicRandom.h"
#include "camctl/Error.h"

namespace camctl::samplevideo {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double deg(double degrees) {
  return degrees * kPi / 180.0;
}

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// A window that rises over [a, a + ramp] and falls over [b − ramp, b].
double window(double a, double b, double ramp, double s) {
  return smoothstep(a, a + ramp, s) * (1.0 - smoothstep(b - ramp, b, s));
}

// Channels of the hand-held wobble.
enum Channel { kTilt, kAzimuth, kDistance, kTargetX, kTargetY, kRoll, kExposure, kChannels };

constexpr double kBaseDistance = 0.30, kCloseDistance = 0.15;
constexpr double kBaseTiltDeg = 22.0;
constexpr double kBlurAngleDeg = 3.5;
constexpr int kBlurSubframes = 12;

// Camera at distance d from `target`, tilted from the card normal by `tilt` toward the
// direction `azimuth` (0: toward −y, the card's bottom edge), card +y up in the image,
// rolled by `roll` about the viewing axis.
CameraPose lookAtCard(const Eigen::Vector3d& target, double distance, double tilt, double azimuth,
                      double roll) {
  const Eigen::Vector3d offset(std::sin(azimuth) * std::sin(tilt),
                               -std::cos(azimuth) * std::sin(tilt), std::cos(tilt));
  const Eigen::Vector3d centre = target + distance * offset;
  const Eigen::Vector3d forward = (target - centre).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitY()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Matrix3d rotation;
  rotation.row(0) = right.transpose();
  rotation.row(1) = down.transpose();
  rotation.row(2) = forward.transpose();
  rotation = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix() * rotation;
  CameraPose pose;
  pose.rotation = rotation;
  pose.translation = -rotation * centre;
  return pose;
}

}  // namespace

double Highlight::at(const Eigen::Vector2d& cardM) const {
  if (!active) return 0.0;
  const Eigen::Vector2d d = cardM - centreM;
  const double along = d.dot(longAxis);
  const double across = d.x() * -longAxis.y() + d.y() * longAxis.x();
  return amplitude * std::exp(-0.5 * (along * along / (sigmaLongM * sigmaLongM) +
                                      across * across / (sigmaShortM * sigmaShortM)));
}

ClipScript::ClipScript(ClipSettings settings) : _settings(std::move(settings)) {
  if (_settings.frames < 1) throw Error("sample video: need at least one frame");
  if (_settings.width < 2 || _settings.height < 2) throw Error("sample video: bad frame size");
  DeterministicRandom random(_settings.seed);
  _waves.resize(kChannels);
  for (auto& waves : _waves) {
    // Three octaves of slow motion: about 1, 2 and 4 cycles over the clip.
    for (double base : {1.0, 2.1, 4.3}) {
      waves.push_back(
          {base * random.uniform(0.8, 1.25), random.uniform(0.0, 2.0 * kPi), 1.0 / base});
    }
  }
}

double ClipScript::wobble(int channel, double s) const {
  double value = 0.0, total = 0.0;
  for (const Wave& w : _waves[channel]) {
    value += w.weight * std::sin(2.0 * kPi * w.frequency * s + w.phase);
    total += w.weight;
  }
  return value / total;
}

common::CameraIntrinsics ClipScript::intrinsics() const {
  common::CameraIntrinsics k;
  k.width = _settings.width;
  k.height = _settings.height;
  k.fx = k.fy = 0.5 * _settings.width / std::tan(0.5 * deg(_settings.horizontalFovDeg));
  k.cx = 0.5 * _settings.width - 0.5;
  k.cy = 0.5 * _settings.height - 0.5;
  return k;
}

FramePlan ClipScript::frame(int index) const {
  FramePlan plan;
  plan.index = index;
  plan.s = _settings.frames > 1 ? static_cast<double>(index) / (_settings.frames - 1) : 0.0;
  const double s = plan.s;
  const double w = _settings.width, h = _settings.height;

  // Hand-held pose, with the close-up that loses the tags.
  const double closeUp = window(0.52, 0.70, 0.05, s);
  const Eigen::Vector3d target(0.006 * wobble(kTargetX, s) + 0.02 * closeUp,
                               -0.005 + 0.004 * wobble(kTargetY, s) + 0.005 * closeUp, 0.0);
  const double distance =
      (1.0 - closeUp) * (kBaseDistance + 0.015 * wobble(kDistance, s)) + closeUp * kCloseDistance;
  const double tilt = deg(kBaseTiltDeg + 3.0 * wobble(kTilt, s) - 8.0 * closeUp);
  plan.pose = lookAtCard(target, distance, tilt, deg(6.0 * wobble(kAzimuth, s)),
                         deg(2.5 * wobble(kRoll, s)));

  // Heavy motion blur: a whip pan about the camera's vertical axis during the exposure.
  plan.heavyBlur = s >= 0.74 && s <= 0.83;
  if (plan.heavyBlur) {
    const common::CameraIntrinsics k = intrinsics();
    plan.blurPx = k.fx * std::tan(deg(kBlurAngleDeg));
    for (int i = 0; i < kBlurSubframes; ++i) {
      const double angle =
          deg(kBlurAngleDeg) * (static_cast<double>(i) / (kBlurSubframes - 1) - 0.5);
      const Eigen::Matrix3d yaw =
          Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
      plan.shutterPoses.push_back({yaw * plan.pose.rotation, yaw * plan.pose.translation});
    }
  } else {
    plan.shutterPoses.push_back(plan.pose);
  }

  // The hand: two fingers and a palm coming in from the lower right.
  const double handIn = window(0.26, 0.52, 0.001, s);
  plan.hand.active = handIn > 0.0;
  if (plan.hand.active) {
    const double p = std::clamp((s - 0.26) / 0.26, 0.0, 1.0);
    // In fast, a slow sweep over the patches and the photo, out fast.
    const Eigen::Vector2d start(1.25 * w, 1.15 * h),
        apex((0.68 - 0.36 * p) * w, (0.30 + 0.2 * p) * h);
    const Eigen::Vector2d tip = start + (apex - start) * std::sqrt(std::sin(kPi * p));
    const Eigen::Vector2d dir = Eigen::Vector2d(0.55, 0.83).normalized();  // toward the wrist
    const Eigen::Vector2d side(-dir.y(), dir.x());
    const double r = 0.036 * w;
    plan.hand.fingers.push_back({tip, tip + 0.42 * w * dir, r});
    plan.hand.fingers.push_back({tip + 0.10 * w * dir + 0.085 * w * side,
                                 tip + 0.45 * w * dir + 0.085 * w * side, 0.95 * r});
    plan.hand.palmCentre = tip + 0.52 * w * dir + 0.03 * w * side;
    plan.hand.palmRadius = 0.16 * w;
    plan.hand.edgeSoftness = std::max(1.0, 0.003 * w);
  }

  // The specular highlight crossing the card diagonally.
  plan.highlight.active = s >= 0.30 && s <= 0.92;
  if (plan.highlight.active) {
    const double q = (s - 0.30) / 0.62;
    // From the top right to the bottom left: over the patches and the photo, between the
    // tags (top left, bottom right).
    const Eigen::Vector2d from(0.13, 0.10), to(-0.13, -0.08);
    const Eigen::Vector2d motion = (to - from).normalized();
    plan.highlight.centreM = from + q * (to - from);
    plan.highlight.longAxis = Eigen::Vector2d(-motion.y(), motion.x());
    plan.highlight.sigmaLongM = 0.025;
    plan.highlight.sigmaShortM = 0.005;
    plan.highlight.amplitude = 1.2;
  }

  // Camera color behaviour: auto-exposure drift (reacting to the bright hand), a
  // white-balance change, a fixed filmic tone curve, noise and JPEG.
  CameraSettings& c = plan.settings;
  c.exposureStops = 0.35 * wobble(kExposure, s) - 0.25 * handIn + 0.15 * closeUp;
  plan.whiteBalanceBlend = smoothstep(0.15, 0.85, s);
  for (int k = 0; k < 3; ++k) {
    c.whiteBalance[k] = std::pow(_settings.whiteBalanceStart[k], 1.0 - plan.whiteBalanceBlend) *
                        std::pow(_settings.whiteBalanceEnd[k], plan.whiteBalanceBlend);
  }
  c.saturation = 1.05;
  c.toneCurve.shoulder = 0.25;
  c.toneCurve.contrast = 1.1;
  c.toneCurve.pivot = 0.45;
  c.shotNoise = 2e-4;
  c.readNoise = 2e-3;
  c.jpegQuality = 90;
  return plan;
}

}  // namespace camctl::samplevideo
