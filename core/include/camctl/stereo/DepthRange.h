#pragma once
// A closed interval of depths: scene depths c (virtual units, distance from the line
// between the two cameras) or perceived depths z (display units, signed distance from
// the screen: negative in front, positive behind; thesis ch. 4 §2.1).
#include <algorithm>
#include <cmath>

namespace camctl {

struct DepthRange {
  double near = 0.0;
  double far = 0.0;

  double length() const { return far - near; }
  // Finite with near < far: the only ranges the stereo solvers accept.
  bool ordered() const { return std::isfinite(near) && std::isfinite(far) && near < far; }
  bool contains(double depth, double tolerance = 0.0) const {
    return depth >= near - tolerance && depth <= far + tolerance;
  }
  bool contains(const DepthRange& inner, double tolerance = 0.0) const {
    return contains(inner.near, tolerance) && contains(inner.far, tolerance);
  }
  // Largest distance of a boundary from the matching boundary of `other`.
  double boundaryDistance(const DepthRange& other) const {
    return std::max(std::abs(near - other.near), std::abs(far - other.far));
  }
  friend bool operator==(const DepthRange&, const DepthRange&) = default;
};

}  // namespace camctl
