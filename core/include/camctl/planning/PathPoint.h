#pragma once
// A point of a planned camera path (thesis ch. 3 §2.2–2.3): the start and end, a portal
// crossing of the coarse roadmap path, or a point added by the occlusion-map refinement.
#include <cstdint>
#include <limits>

#include <Eigen/Core>

namespace camctl {

struct PathPoint {
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  enum class Kind : std::uint8_t { Start, Portal, Border, Inserted, End };

  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  // The visibility of the focus at this point: the precomputed probability of its sphere(s)
  // for start, end and portal points, the occlusion map's answer for refined points.
  float visibility = 0.0f;
  Kind kind = Kind::Portal;
  std::uint32_t portal = kNone;  // roadmap node of a Portal point
  std::uint32_t sphere = kNone;  // the sphere the segment to the next point lies in
};

// Coarse searches end at the goal (Complete) or, when it cannot be reached, at the
// reachable point closest to it (Partial).
enum class PlanStatus : std::uint8_t { Complete, Partial };

}  // namespace camctl
