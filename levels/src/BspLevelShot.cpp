#include "osgCamCtl/levels/BspLevelShot.h"

#include <cmath>
#include <vector>

#include "osgCamCtl/levels/BspSpawnPoints.h"

namespace osgCamCtl {

namespace {

Eigen::Vector3f eye(const Eigen::Vector3f& origin) {
  return origin + Eigen::Vector3f(0.0f, 0.0f, static_cast<float>(BspSpawnPoint::kViewHeight));
}

// The entity `end` sees whose distance is nearest kPreferredFocus, if any.
std::optional<Eigen::Vector3f> visibleFocus(const BspLevelGeometry& level,
                                            const camctl::CollisionScene& occluders,
                                            std::size_t endSeed, const Eigen::Vector3f& end) {
  std::optional<Eigen::Vector3f> best;
  float bestScore = INFINITY;
  const std::vector<Eigen::Vector3f>& seeds = level.seeds();
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    if (i == endSeed) continue;
    const Eigen::Vector3f focus =
        i < level.spawnSeeds()
            ? eye(seeds[i])
            : Eigen::Vector3f(seeds[i] + Eigen::Vector3f(0, 0, BspLevelShot::kFocusLift));
    const float distance = (focus - end).norm();
    if (distance < BspLevelShot::kMinFocus || distance > BspLevelShot::kMaxFocus) continue;
    const float score = std::abs(distance - BspLevelShot::kPreferredFocus);
    if (score >= bestScore || occluders.anyHit(end, focus)) continue;
    best = focus;
    bestScore = score;
  }
  return best;
}

}  // namespace

std::optional<BspLevelShot> BspLevelShot::choose(const BspLevelGeometry& level,
                                                 const camctl::CollisionScene& occluders) {
  if (level.spawnSeeds() < 2) return std::nullopt;
  const Eigen::Vector3f start = eye(level.seeds()[0]);
  std::optional<BspLevelShot> shot;
  float longest = kMinFlight;
  for (std::size_t i = 1; i < level.spawnSeeds(); ++i) {
    const Eigen::Vector3f end = eye(level.seeds()[i]);
    const float flight = (end - start).norm();
    if (flight < longest) continue;
    if (const std::optional<Eigen::Vector3f> focus = visibleFocus(level, occluders, i, end)) {
      shot = BspLevelShot{start, end, *focus};
      longest = flight;
    }
  }
  return shot;
}

}  // namespace osgCamCtl
