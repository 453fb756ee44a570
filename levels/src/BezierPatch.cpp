#include "osgCamCtl/levels/BezierPatch.h"

#include <array>
#include <vector>

namespace osgCamCtl {

namespace {

// The quadratic Bernstein weights at t.
std::array<float, 3> weights(float t) {
  return {(1 - t) * (1 - t), 2 * t * (1 - t), t * t};
}

}  // namespace

void BezierPatch::tessellate(std::span<const Eigen::Vector3f> points, int width, int height,
                             int steps, const Emit& emit) {
  if (width < 3 || height < 3 || steps < 1 ||
      points.size() < static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    return;
  const int n = steps + 1;
  std::vector<Eigen::Vector3f> grid(static_cast<std::size_t>(n * n));
  for (int py = 0; py + 2 < height; py += 2)
    for (int px = 0; px + 2 < width; px += 2) {
      const auto control = [&](int row, int column) -> const Eigen::Vector3f& {
        return points[static_cast<std::size_t>((py + row) * width + px + column)];
      };
      for (int v = 0; v < n; ++v) {
        const std::array<float, 3> wv = weights(static_cast<float>(v) / static_cast<float>(steps));
        for (int u = 0; u < n; ++u) {
          const std::array<float, 3> wu =
              weights(static_cast<float>(u) / static_cast<float>(steps));
          Eigen::Vector3f p = Eigen::Vector3f::Zero();
          for (int row = 0; row < 3; ++row)
            for (int column = 0; column < 3; ++column)
              p += wv[static_cast<std::size_t>(row)] * wu[static_cast<std::size_t>(column)] *
                   control(row, column);
          grid[static_cast<std::size_t>(v * n + u)] = p;
        }
      }
      for (int v = 0; v < steps; ++v)
        for (int u = 0; u < steps; ++u) {
          const auto at = [&](int a, int b) -> const Eigen::Vector3f& {
            return grid[static_cast<std::size_t>(a * n + b)];
          };
          emit(at(v, u), at(v, u + 1), at(v + 1, u + 1));
          emit(at(v, u), at(v + 1, u + 1), at(v + 1, u));
        }
    }
}

}  // namespace osgCamCtl
