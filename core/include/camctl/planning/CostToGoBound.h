#pragma once
// The A* heuristic of the coarse search (thesis ch. 3 §2.2): a lower bound on the eq. 1
// cost from a point x to the end e that also counts the visibility row.
//
// Eq. 2's h = ‖e − x‖ ignores the α term. With the automatic α (the sum of the sphere
// diameters) that term dominates every cost, so eq. 2 is nearly zero against g and A*
// floods the roadmap like Dijkstra's search. The bound adds the term back. For a level τ
// let V_τ be the usable spheres with 1 − u < τ and d_τ(x) the distance from x to a box
// around them: a path from x to e either stays outside V_τ (length ≥ ‖e − x‖) or walks at
// least d_τ(x) + d_τ(e) outside it, to reach it and to come back. Its α term
// α·Σ c·(1 − u) is α times the integral over τ of the length outside V_τ, at least the
// lower sum over the levels τ_k = k/K (the length outside V_τ only shrinks as τ grows):
//     h(x) = ‖e − x‖ + α/K · Σ_k min(‖e − x‖, d_k(x) + d_k(e)).
// Admissible (eq. 7's occluders only lower u, eq. 8's penalties are ≥ 0) and consistent:
// along an edge of length c in a sphere with 1 − u = θ, the terms of the levels τ_k ≤ θ
// change by at most c/K each, at most θK of them; the others are d_k(e) at both ends (both
// lie in V_k's box). So h changes by at most c·(1 + αθ), the edge's cost, and A* still
// returns the optimal path, closing each node once.
#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "camctl/geometry/Aabb.h"
#include "camctl/planning/Sphere.h"

namespace camctl {

class CostToGoBound {
 public:
  // u: the visibility row (one per sphere); usable: the spheres the camera may travel in.
  CostToGoBound(std::span<const Sphere> spheres, std::span<const float> u,
                const std::vector<bool>& usable, float alpha, const Eigen::Vector3f& end);

  double operator()(const Eigen::Vector3f& x) const;

 private:
  static constexpr std::array<float, 4> kLevels{0.25f, 0.5f, 0.75f, 1.0f};  // k/K

  Eigen::Vector3f _end;
  float _alpha;
  std::array<Aabb, kLevels.size()> _visible;  // around the spheres with 1 − u < τ
  std::array<float, kLevels.size()> _endDistance{};
};

}  // namespace camctl
