#include "camctl/planning/PlanningPenalty.h"

#include <algorithm>
#include <cmath>

#include "camctl/Error.h"

namespace camctl {

PlanningPenalty PlanningPenalty::heightBand(float low, float high, float falloff,
                                            std::function<float(const Eigen::Vector3f&)> ground,
                                            int priority) {
  if (!std::isfinite(low) || !std::isfinite(high) || !(low <= high))
    throw Error("height band: need finite low ≤ high");
  if (!std::isfinite(falloff) || !(falloff > 0.0f)) throw Error("height band: falloff must be > 0");
  PlanningPenalty penalty;
  penalty.priority = priority;
  penalty.cost = [low, high, falloff, ground = std::move(ground)](
                     const Eigen::Vector3f& a, const Eigen::Vector3f& b, std::uint32_t) {
    const auto outside = [&](const Eigen::Vector3f& p) {
      const float height = p.z() - (ground ? ground(p) : 0.0f);
      const float distance = height < low ? low - height : height > high ? height - high : 0.0f;
      return std::min(1.0f, distance / falloff);
    };
    return 0.5f * (outside(a) + outside(b));
  };
  return penalty;
}

}  // namespace camctl
