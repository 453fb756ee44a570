#pragma once
// The flood fill from seed points (issue #18): real levels leak, so the free space the
// roadmap's spheres cover (ch. 3 §2.1) includes the void round a sealed level and the inside
// of thick walls, and a transition could fly through them. The fill keeps the spheres
// connected through portals (the roadmap graph's connectivity) to a sphere of a seed and
// drops the rest, before the visibility table is computed, so dropped spheres cost no rays.
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/Sphere.h"

namespace camctl {

class SeedFill {
 public:
  struct Result {
    std::vector<Sphere> kept;  // in their original order: the numbering stays deterministic
    std::uint64_t dropped = 0;
    double droppedVolumeShare = 0.0;            // of the summed sphere volume
    std::vector<std::uint32_t> unreachedSeeds;  // indices into the seeds
  };

  // The spheres connected to the seeds. A seed starts from every sphere containing it,
  // else from the sphere whose surface is nearest if within `reach`
  // (RoadmapSettings::seedReach()) and — given a `scene` — seen from the seed (the segment to
  // its nearest point is clear), else the next nearest that is: without the scene a spawn point
  // on a floor of a coarse grid can start the fill in the void under it (issue #18).
  // Throws camctl::Error naming the seeds when none reaches a sphere; seeds must be finite.
  // No seeds: everything is kept.
  static Result apply(std::vector<Sphere> spheres, std::span<const Eigen::Vector3f> seeds,
                      float reach, const CollisionScene* scene = nullptr);
};

}  // namespace camctl
