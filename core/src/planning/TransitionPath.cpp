#include "camctl/planning/TransitionPath.h"

#include <algorithm>
#include <cmath>

namespace camctl {

Eigen::Vector3f BezierPiece::point(float k) const {
  const float l = 1.0f - k;  // ch. 3 eq. 4
  return l * l * l * b[0] + 3.0f * k * l * l * b[1] + 3.0f * k * k * l * b[2] + k * k * k * b[3];
}

Eigen::Vector3f BezierPiece::derivative(float k) const {
  const float l = 1.0f - k;
  return 3.0f * (l * l * (b[1] - b[0]) + 2.0f * k * l * (b[2] - b[1]) + k * k * (b[3] - b[2]));
}

TransitionPath::TransitionPath(std::vector<BezierPiece> pieces) : _pieces(std::move(pieces)) {
  float total = 0.0f;
  for (const BezierPiece& piece : _pieces) {
    Eigen::Vector3f previous = piece.b[0];
    _table.push_back(total);
    for (int step = 1; step <= kTableSteps; ++step) {
      const Eigen::Vector3f p = piece.point(static_cast<float>(step) / kTableSteps);
      total += (p - previous).norm();
      previous = p;
      _table.push_back(total);
    }
    _cumulative.push_back(total);
  }
}

TransitionPath TransitionPath::stationary(const Eigen::Vector3f& p, float visibility) {
  BezierPiece piece;
  for (auto& b : piece.b) b = p;
  piece.visibility[0] = piece.visibility[1] = visibility;
  return TransitionPath({piece});
}

std::pair<std::size_t, float> TransitionPath::locate(float s) const {
  s = std::clamp(s, 0.0f, length());
  const std::size_t piece = std::min<std::size_t>(
      std::lower_bound(_cumulative.begin(), _cumulative.end(), s) - _cumulative.begin(),
      _pieces.size() - 1);
  const auto first = _table.begin() + static_cast<std::ptrdiff_t>(piece * (kTableSteps + 1));
  const auto upper = std::upper_bound(first, first + kTableSteps + 1, s);
  const std::ptrdiff_t step = std::clamp<std::ptrdiff_t>(upper - first, 1, kTableSteps);
  const float lo = *(first + step - 1), hi = *(first + step);
  const float within = hi > lo ? (s - lo) / (hi - lo) : 0.0f;
  return {piece, (static_cast<float>(step - 1) + std::clamp(within, 0.0f, 1.0f)) / kTableSteps};
}

Eigen::Vector3f TransitionPath::position(float s) const {
  if (_pieces.empty()) return Eigen::Vector3f::Zero();
  const auto [piece, k] = locate(s);
  return _pieces[piece].point(k);
}

Eigen::Vector3f TransitionPath::tangent(float s) const {
  if (_pieces.empty()) return Eigen::Vector3f::Zero();
  const auto [piece, k] = locate(s);
  const BezierPiece& p = _pieces[piece];
  Eigen::Vector3f d = p.derivative(k);
  // A straight piece (zero end tangents) has no derivative at its ends: use its chord.
  if (d.squaredNorm() < 1e-20f) d = p.b[3] - p.b[0];
  return d.squaredNorm() > 0.0f ? Eigen::Vector3f(d.normalized()) : Eigen::Vector3f::Zero();
}

float TransitionPath::visibility(float s) const {
  if (_pieces.empty()) return 0.0f;
  const auto [piece, k] = locate(s);
  const BezierPiece& p = _pieces[piece];
  const Eigen::Vector3f x = p.point(k);
  // ch. 3 eq. 5, linear in distance between the piece's end points (the printed weights
  // are swapped: as printed, v would equal v_j at x_i).
  const float di = (p.b[0] - x).norm(), dj = (p.b[3] - x).norm();
  return di + dj > 0.0f ? (di * p.visibility[1] + dj * p.visibility[0]) / (di + dj)
                        : p.visibility[0];
}

std::vector<PathSample> TransitionPath::samples(float spacing) const {
  std::vector<PathSample> out;
  if (_pieces.empty()) return out;
  const float total = length();
  const int count = std::max(1, static_cast<int>(std::ceil(total / std::max(spacing, 1e-6f))));
  for (int i = 0; i <= count; ++i) {
    const float s = total * static_cast<float>(i) / count;
    out.push_back({position(s), visibility(s), s});
  }
  return out;
}

}  // namespace camctl
