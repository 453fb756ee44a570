#include "HandShape.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "camctl/color/ColorSpace.h"

namespace camctl::samplevideo {

namespace {

// A light skin tone, digital sRGB (224, 172, 140) (documented in the truth sidecar).
const Eigen::Vector3d kSkinSrgb(224.0 / 255.0, 172.0 / 255.0, 140.0 / 255.0);

}  // namespace

double HandShape::signedDistance(const Eigen::Vector2d& p, double* shade) const {
  double best = std::numeric_limits<double>::infinity();
  double bestShade = 1.0;
  for (const Hand::Capsule& finger : _hand.fingers) {
    const Eigen::Vector2d ab = finger.b - finger.a;
    const double t = std::clamp((p - finger.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const double d = (p - (finger.a + t * ab)).norm();
    if (d - finger.radius < best) {
      best = d - finger.radius;
      const double x = std::min(d / finger.radius, 1.0);
      bestShade = 0.55 + 0.45 * std::sqrt(1.0 - x * x);
    }
  }
  if (_hand.palmRadius > 0.0) {
    const double d = (p - _hand.palmCentre).norm();
    if (d - _hand.palmRadius < best) {
      best = d - _hand.palmRadius;
      const double x = std::min(d / _hand.palmRadius, 1.0);
      bestShade = 0.7 + 0.3 * std::sqrt(1.0 - x * x);
    }
  }
  if (shade != nullptr) *shade = bestShade;
  return best;
}

double HandShape::coverage(const Eigen::Vector2d& pixel) const {
  if (!_hand.active) return 0.0;
  return std::clamp(0.5 - signedDistance(pixel, nullptr) / _hand.edgeSoftness, 0.0, 1.0);
}

bool HandShape::touchesWindow(const Eigen::Vector2d& centre, int window) const {
  if (!_hand.active) return false;
  const int cu = static_cast<int>(std::lround(centre.x())),
            cv = static_cast<int>(std::lround(centre.y()));
  const int half = window / 2 + 1;
  for (int v = cv - half; v <= cv + half; ++v) {
    for (int u = cu - half; u <= cu + half; ++u) {
      if (coverage(Eigen::Vector2d(u, v)) > 0.0) return true;
    }
  }
  return false;
}

void HandShape::paint(std::vector<float>& linear, int width, int height,
                      double illumination) const {
  if (!_hand.active) return;
  const Eigen::Vector3d skin = illumination * srgbToLinear(kSkinSrgb);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      double shade = 1.0;
      const double d = signedDistance(Eigen::Vector2d(u, v), &shade);
      const double alpha = std::clamp(0.5 - d / _hand.edgeSoftness, 0.0, 1.0);
      if (alpha <= 0.0) continue;
      float* p = &linear[(static_cast<std::size_t>(v) * width + u) * 3];
      for (int k = 0; k < 3; ++k) {
        p[k] = static_cast<float>((1.0 - alpha) * p[k] + alpha * shade * skin[k]);
      }
    }
  }
}

}  // namespace camctl::samplevideo
