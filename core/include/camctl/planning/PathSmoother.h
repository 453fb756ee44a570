#pragma once
// Hermite smoothing of the shrunk path (thesis ch. 3 §2.3 "Final Smoothing", eq. 3–5).
// Tangents are unit finite differences (eq. 3 prints ‖x_{i+1} − x_{i−1}‖, a norm; its
// direction is meant), the Bézier points are b1 = x_i + d·m_i/3 and b2 = x_j − d·m_j/3
// (the cubic Hermite–Bézier relation; eq. 4's printed "d·m/2" with "+" in b2 would not
// interpolate the tangent at x_j). Where a piece would leave the free spheres, the tangents
// at its ends are scaled down (both pieces at a point share it, so C1 holds) until it fits;
// a scale of 0 gives the straight segment, which lies in the free space by construction.
#include <functional>
#include <span>

#include "camctl/planning/PathPoint.h"
#include "camctl/planning/TransitionPath.h"

namespace camctl {

class PathSmoother {
 public:
  // inside(p): whether the camera may be at p; `spacing`: the check step along each piece.
  PathSmoother(std::function<bool(const Eigen::Vector3f&)> inside, float spacing)
      : _inside(std::move(inside)), _spacing(spacing) {}

  TransitionPath smooth(std::span<const PathPoint> points) const;

 private:
  bool pieceInside(const BezierPiece& piece) const;

  std::function<bool(const Eigen::Vector3f&)> _inside;
  float _spacing;
};

}  // namespace camctl
