#pragma once
// Quake 3's curved surfaces: a face of type 2 is a width × height grid of control points
// (both odd), read as (width-1)/2 × (height-1)/2 biquadratic Bezier pieces of 3 × 3 points
// sharing their edges. Each piece becomes a (steps+1)² grid of points, two triangles a cell
// — OSG's bsp plugin tessellates the same way with 8 steps, so the two agree.
#include <functional>
#include <span>

#include <Eigen/Core>

namespace osgCamCtl {

class BezierPatch {
 public:
  using Emit =
      std::function<void(const Eigen::Vector3f&, const Eigen::Vector3f&, const Eigen::Vector3f&)>;
  // `points` holds width × height control points, row by row.
  static void tessellate(std::span<const Eigen::Vector3f> points, int width, int height, int steps,
                         const Emit& emit);
};

}  // namespace osgCamCtl
