#include "camctl/planning/PathSmoother.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace camctl {

bool PathSmoother::pieceInside(const BezierPiece& piece) const {
  const float hull = (piece.b[1] - piece.b[0]).norm() + (piece.b[2] - piece.b[1]).norm() +
                     (piece.b[3] - piece.b[2]).norm();
  const int steps = std::max(2, static_cast<int>(std::ceil(hull / _spacing)) + 1);
  for (int k = 1; k < steps; ++k)
    if (!_inside(piece.point(static_cast<float>(k) / steps))) return false;
  return true;
}

TransitionPath PathSmoother::smooth(std::span<const PathPoint> input) const {
  // Coinciding points add nothing and have no tangent.
  std::vector<PathPoint> points;
  for (const PathPoint& p : input)
    if (points.empty() || (p.position - points.back().position).norm() > 1e-6f) points.push_back(p);
  if (points.empty()) return {};
  if (points.size() == 1)
    return TransitionPath::stationary(points[0].position, points[0].visibility);

  // ch. 3 eq. 3: finite-difference tangents (one-sided at the ends).
  const std::size_t n = points.size();
  std::vector<Eigen::Vector3f> tangent(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& before = points[i == 0 ? 0 : i - 1].position;
    const Eigen::Vector3f& after = points[i + 1 == n ? n - 1 : i + 1].position;
    tangent[i] = (after - before).normalized();
  }
  std::vector<float> scale(n, 1.0f);
  std::vector<BezierPiece> pieces(n - 1);
  const auto build = [&](std::size_t i) {
    BezierPiece& piece = pieces[i];
    const Eigen::Vector3f& a = points[i].position;
    const Eigen::Vector3f& b = points[i + 1].position;
    const float third = (b - a).norm() / 3.0f;
    piece.b[0] = a;
    piece.b[1] = a + third * scale[i] * tangent[i];
    piece.b[2] = b - third * scale[i + 1] * tangent[i + 1];
    piece.b[3] = b;
    piece.visibility[0] = points[i].visibility;
    piece.visibility[1] = points[i + 1].visibility;
  };
  for (std::size_t i = 0; i + 1 < n; ++i) build(i);
  // Pieces that leave the free space get flatter tangents at both ends (shared with the
  // neighbouring pieces, which are rebuilt), down to straight segments.
  for (int round = 0; round < 12; ++round) {
    std::vector<std::size_t> outside;
    for (std::size_t i = 0; i + 1 < n; ++i)
      if (!pieceInside(pieces[i])) outside.push_back(i);
    if (outside.empty()) break;
    for (const std::size_t i : outside)
      for (const std::size_t end : {i, i + 1}) scale[end] = round >= 10 ? 0.0f : 0.5f * scale[end];
    for (const std::size_t i : outside)
      for (std::size_t j = i == 0 ? 0 : i - 1; j <= std::min(i + 1, n - 2); ++j) build(j);
  }
  return TransitionPath(std::move(pieces));
}

}  // namespace camctl
