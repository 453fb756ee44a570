#pragma once
// Risk prediction (thesis ch. 3 §3.4, Fig. 14): the direction in which a moving player is
// most at risk of being occluded from the camera. A Dijkstra search over the spheres from
// the player's sphere, restricted to the hemisphere of the player's velocity and to paths
// shorter than d_max = c·|p_v| + r_max, stops at the first sphere whose visibility to the
// camera's sphere is below p_p. The risk vector r (player → that sphere's centre) is
// projected onto the ground plane, or, in full-3D scenes, onto the plane spanned by the
// velocity and the up axis, so a local camera model can look along it.
#include <memory>
#include <optional>

#include <Eigen/Core>

#include "camctl/planning/Roadmap.h"

namespace camctl {

struct RiskSettings {
  float c = 1.0f;           // d_max = c·|velocity| + r_max (c has the unit of time)
  float threshold = 0.5f;   // p_p
  bool fullThreeD = false;  // project on the velocity/up plane instead of the ground
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
};

struct RiskPrediction {
  std::uint32_t sphere = 0;                             // the first sphere with visibility < p_p
  float visibility = 0.0f;                              // its p to the camera's sphere
  float pathLength = 0.0f;                              // along sphere centres from the player
  Eigen::Vector3f risk = Eigen::Vector3f::Zero();       // r, player → sphere centre
  Eigen::Vector3f direction = Eigen::Vector3f::Zero();  // r projected, unit (zero if vertical)
};

class RiskPredictor {
 public:
  explicit RiskPredictor(std::shared_ptr<const Roadmap> roadmap);

  // Nothing if no sphere within reach is at risk (or the player is outside the roadmap).
  // Throws camctl::Error for non-finite input or settings.
  std::optional<RiskPrediction> predict(const Eigen::Vector3f& player,
                                        const Eigen::Vector3f& velocity,
                                        const Eigen::Vector3f& camera,
                                        const RiskSettings& settings = {}) const;

 private:
  std::shared_ptr<const Roadmap> _roadmap;
  float _maxRadius = 0.0f;
};

}  // namespace camctl
