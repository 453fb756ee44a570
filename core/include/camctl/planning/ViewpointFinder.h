#pragma once
// Where to fly to see a point: the end of a visibility transition (thesis ch. 3 §2.2)
// toward a point a person picked, chosen in the free roadmap (the spheres shrunk by the
// camera radius) at about a wanted distance from the point, with the point in sight.
//
// Candidates: the point seen from the current eye's side at the wanted distance d, and
// every usable free sphere whose centre lies between d/2 and 2d from the point, each
// moved along its direction to distance d when that stays free. A candidate sees the
// point when the segment to it is clear in the collision scene (stopping just short of the
// point, which lies on a surface); without a collision scene, when the roadmap's
// precomputed visibility p(S, S_f) of its sphere from the point's sphere (ch. 3 §2.1) is
// at least `minVisibility`. The best candidate is the one whose distance is nearest to d
// and whose direction is nearest to the current eye's, so the camera keeps its side of the
// point rather than flying round it.
#include <optional>

#include <Eigen/Core>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/CoarsePlanner.h"

namespace camctl {

struct Viewpoint {
  Eigen::Vector3f eye = Eigen::Vector3f::Zero();
  float distance = 0.0f;    // from the point
  bool fromSphere = false;  // a roadmap sphere's direction (else the eye's own side)
};

struct ViewpointSettings {
  float distance = 6.0f;       // d, scene units (> 0)
  float minVisibility = 0.9f;  // without a collision scene: p(S, S_f) at least this
  // Weight of the direction change (angle to the current eye's direction, / π) against the
  // relative distance error |‖v − p‖ − d| / d.
  float sideWeight = 0.5f;

  // Throws camctl::Error naming the bad setting.
  void validate() const;
};

class ViewpointFinder {
 public:
  // `scene` may be null (roadmap visibility only).
  ViewpointFinder(const CoarsePlanner& planner, const CollisionScene* scene);

  // A free viewpoint that sees `point`, for a camera now at `eye`; nullopt when none of
  // the candidates does (the point is inside a solid, or no free sphere is near it).
  // Throws camctl::Error for non-finite points or bad settings.
  std::optional<Viewpoint> find(const Eigen::Vector3f& point, const Eigen::Vector3f& eye,
                                const ViewpointSettings& settings) const;

 private:
  bool free(const Eigen::Vector3f& p) const;
  bool sees(const Eigen::Vector3f& from, const Eigen::Vector3f& point, std::uint32_t pointSphere,
            const ViewpointSettings& settings) const;

  const CoarsePlanner& _planner;
  const CollisionScene* _scene;
};

}  // namespace camctl
