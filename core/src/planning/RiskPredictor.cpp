#include "camctl/planning/RiskPredictor.h"

#include <cmath>
#include <limits>
#include <queue>

#include <Eigen/Geometry>

#include "camctl/Error.h"

namespace camctl {

RiskPredictor::RiskPredictor(std::shared_ptr<const Roadmap> roadmap)
    : _roadmap(std::move(roadmap)) {
  if (!_roadmap || _roadmap->sphereCount() == 0) throw Error("risk prediction: empty roadmap");
  for (const Sphere& s : _roadmap->spheres()) _maxRadius = std::max(_maxRadius, s.radius);
}

std::optional<RiskPrediction> RiskPredictor::predict(const Eigen::Vector3f& player,
                                                     const Eigen::Vector3f& velocity,
                                                     const Eigen::Vector3f& camera,
                                                     const RiskSettings& settings) const {
  if (!player.allFinite() || !velocity.allFinite() || !camera.allFinite())
    throw Error("risk prediction: player, velocity and camera must be finite");
  if (!std::isfinite(settings.c) || settings.c < 0.0f || !std::isfinite(settings.threshold) ||
      !settings.up.allFinite() || settings.up.norm() == 0.0f)
    throw Error("risk prediction: bad settings (c ≥ 0, finite threshold, non-zero up)");
  const Roadmap& roadmap = *_roadmap;
  const auto from = roadmap.sphereAt(player);
  if (!from) return std::nullopt;
  std::uint32_t cameraSphere = roadmap.sphereAt(camera).value_or(*from);
  const float reach = settings.c * velocity.norm() + _maxRadius;  // d_max

  const auto spheres = roadmap.spheres();
  std::vector<float> distance(spheres.size(), std::numeric_limits<float>::infinity());
  using Entry = std::pair<float, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  distance[*from] = 0.0f;
  open.push({0.0f, *from});
  const bool moving = velocity.squaredNorm() > 0.0f;
  while (!open.empty()) {
    const auto [d, s] = open.top();
    open.pop();
    if (d > distance[s]) continue;
    const float p = roadmap.visibility().probability(s, cameraSphere);
    if (p < settings.threshold) {
      RiskPrediction prediction{s, p, d, spheres[s].center - player, Eigen::Vector3f::Zero()};
      const Eigen::Vector3f up = settings.up.normalized();
      Eigen::Vector3f normal = up;  // ground plane
      if (settings.fullThreeD && moving && velocity.cross(up).norm() > 1e-6f * velocity.norm())
        normal = velocity.cross(up).normalized();  // the plane of velocity and up
      const Eigen::Vector3f projected = prediction.risk - normal * normal.dot(prediction.risk);
      if (projected.norm() > 1e-6f) prediction.direction = projected.normalized();
      return prediction;
    }
    for (const std::uint32_t node : roadmap.portalsOf(s)) {
      const Portal& portal = roadmap.portals()[node];
      const std::uint32_t next = portal.spheres[0] == s ? portal.spheres[1] : portal.spheres[0];
      // The hemisphere of the velocity: the camera should show where the player is going.
      if (moving && (spheres[next].center - player).dot(velocity) < 0.0f) continue;
      const float nd = d + (spheres[next].center - spheres[s].center).norm();
      if (nd > reach || nd >= distance[next]) continue;
      distance[next] = nd;
      open.push({nd, next});
    }
  }
  return std::nullopt;
}

}  // namespace camctl
