#include "camctl/planning/ViewpointFinder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "camctl/Error.h"

namespace camctl {

namespace {

bool finite(const Eigen::Vector3f& v) {
  return v.allFinite();
}

// How far short of the picked surface point a line-of-sight test stops.
constexpr float kSurfaceGap = 1e-2f;

}  // namespace

void ViewpointSettings::validate() const {
  if (!(std::isfinite(distance) && distance > 0.0f))
    throw Error("viewpoint distance " + std::to_string(distance) + " must be > 0");
  if (!(minVisibility >= 0.0f && minVisibility <= 1.0f))
    throw Error("viewpoint minimum visibility " + std::to_string(minVisibility) +
                " must be in [0, 1]");
  if (!(std::isfinite(sideWeight) && sideWeight >= 0.0f))
    throw Error("viewpoint side weight " + std::to_string(sideWeight) + " must be >= 0");
}

ViewpointFinder::ViewpointFinder(const CoarsePlanner& planner, const CollisionScene* scene)
    : _planner(planner), _scene(scene) {}

bool ViewpointFinder::free(const Eigen::Vector3f& p) const {
  const std::optional<std::uint32_t> sphere = _planner.freeRoadmap().sphereAt(p);
  return sphere && _planner.usable(*sphere);
}

bool ViewpointFinder::sees(const Eigen::Vector3f& from, const Eigen::Vector3f& point,
                           std::uint32_t pointSphere, const ViewpointSettings& settings) const {
  const Eigen::Vector3f toEye = from - point;
  const float length = toEye.norm();
  if (!(length > kSurfaceGap)) return false;
  if (_scene) return !_scene->anyHit(from, point + toEye * (kSurfaceGap / length));
  const std::optional<std::uint32_t> fromSphere = _planner.roadmap().sphereAt(from);
  return fromSphere && _planner.roadmap().visibility().probability(*fromSphere, pointSphere) >=
                           settings.minVisibility;
}

std::optional<Viewpoint> ViewpointFinder::find(const Eigen::Vector3f& point,
                                               const Eigen::Vector3f& eye,
                                               const ViewpointSettings& settings) const {
  settings.validate();
  if (!finite(point)) throw Error("viewpoint: the point is not finite");
  if (!finite(eye)) throw Error("viewpoint: the eye is not finite");
  const float d = settings.distance;
  const std::uint32_t pointSphere = _planner.focusSphere(point);
  Eigen::Vector3f side = eye - point;
  side = side.norm() > 1e-6f ? side.normalized() : Eigen::Vector3f::UnitZ();

  std::optional<Viewpoint> best;
  float bestScore = std::numeric_limits<float>::infinity();
  const auto consider = [&](const Eigen::Vector3f& candidate, bool fromSphere) {
    if (!free(candidate)) return;
    if (!sees(candidate, point, pointSphere, settings)) return;
    const Eigen::Vector3f offset = candidate - point;
    const float distance = offset.norm();
    const float angle = std::acos(std::clamp(offset.dot(side) / distance, -1.0f, 1.0f));
    const float score =
        std::abs(distance - d) / d + settings.sideWeight * angle / std::numbers::pi_v<float>;
    if (score < bestScore) {
      bestScore = score;
      best = Viewpoint{candidate, distance, fromSphere};
    }
  };

  // The point from where the camera sees it now, brought to the wanted distance.
  consider(point + side * d, false);
  const Roadmap& freeRoadmap = _planner.freeRoadmap();
  const auto spheres = freeRoadmap.spheres();
  for (std::uint32_t i = 0; i < spheres.size(); ++i) {
    if (!_planner.usable(i)) continue;
    const Eigen::Vector3f offset = spheres[i].center - point;
    const float distance = offset.norm();
    if (distance < 0.5f * d || distance > 2.0f * d) continue;
    const Eigen::Vector3f atDistance = point + offset * (d / distance);
    if (free(atDistance)) consider(atDistance, true);
    consider(spheres[i].center, true);
  }
  return best;
}

}  // namespace camctl
