#pragma once
// Hierarchical search criteria (thesis ch. 3 §3.3, eq. 8): extra edge costs
//     C'(e) = C(e) + Σ_k α^{p_k} · c · h_k(e),   h_k(e) ∈ [0, 1],
// where the exponent p_k of the visibility weight α sets a term's priority: p = 2 (the
// height band of eq. 8) ranks above visibility (α¹), p = 3 above that, and so on. With
// α = 0 (plain shortest paths) every term vanishes, as eq. 8 prints it.
#include <cstdint>
#include <functional>

#include <Eigen/Core>

namespace camctl {

struct PlanningPenalty {
  int priority = 2;  // p_k ≥ 1
  // h(e) for the edge from a to b, which lies in roadmap sphere `sphere`.
  std::function<float(const Eigen::Vector3f& a, const Eigen::Vector3f& b, std::uint32_t sphere)>
      cost;

  // Eq. 8's height constraint: 0 while the edge's ends are between `low` and `high` above
  // the ground, rising linearly to 1 at `falloff` outside the band (the mean of both ends).
  // `ground(p)` gives the ground height under p; unset: the plane z = 0.
  static PlanningPenalty heightBand(float low, float high, float falloff,
                                    std::function<float(const Eigen::Vector3f&)> ground = {},
                                    int priority = 2);
};

}  // namespace camctl
