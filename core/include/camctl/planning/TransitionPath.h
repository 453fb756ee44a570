#pragma once
// The final camera trajectory (thesis ch. 3 §2.3 "Final Smoothing", Fig. 6): cubic Bézier
// pieces through the path points (eq. 4) with shared unit tangents at the joins (C1 in arc
// length), and the focus visibility interpolated along them (eq. 5). Evaluated by arc
// length, as a camera motion model needs.
#include <vector>

#include <Eigen/Core>

namespace camctl {

struct BezierPiece {
  Eigen::Vector3f b[4];          // b0 = x_i … b3 = x_j
  float visibility[2] = {0, 0};  // v_i, v_j
  Eigen::Vector3f point(float k) const;
  Eigen::Vector3f derivative(float k) const;
};

struct PathSample {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  float visibility = 0.0f;
  float distance = 0.0f;  // arc length from the start
};

class TransitionPath {
 public:
  TransitionPath() = default;
  explicit TransitionPath(std::vector<BezierPiece> pieces);
  // A single point (start and end coincide).
  static TransitionPath stationary(const Eigen::Vector3f& p, float visibility);

  const std::vector<BezierPiece>& pieces() const { return _pieces; }
  bool empty() const { return _pieces.empty(); }
  float length() const { return _cumulative.empty() ? 0.0f : _cumulative.back(); }

  // Position, unit tangent and visibility (eq. 5) at arc length s (clamped to the path).
  Eigen::Vector3f position(float s) const;
  Eigen::Vector3f tangent(float s) const;
  float visibility(float s) const;
  // Samples every `spacing` of arc length, first and last point included.
  std::vector<PathSample> samples(float spacing) const;

 private:
  // Piece and Bézier parameter at arc length s.
  std::pair<std::size_t, float> locate(float s) const;

  static constexpr int kTableSteps = 32;  // arc-length table entries per piece
  std::vector<BezierPiece> _pieces;
  std::vector<float> _table;       // per piece kTableSteps+1 cumulative lengths
  std::vector<float> _cumulative;  // length at the end of each piece
};

}  // namespace camctl
