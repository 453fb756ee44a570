#pragma once
// The grid spacing Δx for a sphere budget (issue #18): the one rule camctl-roadmap (without
// --dx), osgCamCtl::RoadmapNode::buildForSpheres and the benchmarks use.
//
// The rule, cheapest first:
//  0. Δx₀ from the region's box (RoadmapSettings::roughCellSize: about
//     RoadmapEstimate::kCellsPerSphere grid cells per sphere);
//  1. the occupancy grid at Δx₀ (step 1 of ch. 3 §2.1, no distances) gives the free share
//     f of the region; spheres only fill free space, so Δx₁ = Δx₀·∛f;
//  2. up to `passes` sphere placements (steps 1–3 and the seed fill: no visibility, which
//     is most of a build) at Δxₖ count nₖ spheres; N ∝ Δx⁻³, so Δxₖ₊₁ = Δxₖ·∛(nₖ/N). A pass
//     within kTolerance of N ends the search.
// The answer is the measured Δxₖ closest to N (the count is not smooth in Δx, so a
// prediction can be off by more than a measured neighbour), and since the build is
// deterministic a roadmap built at it has exactly Choice::placed spheres. Accuracy on the
// sample scenes: see RoadmapBudgetTest (analytic scenes) and docs/tools.md (media/scenes).
// Fine regions keep their own Δx and count with the rest.
#include <cstddef>
#include <functional>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/RoadmapSettings.h"

namespace camctl {

class RoadmapBudget {
 public:
  static constexpr std::size_t kDefaultSpheres = 3000;
  static constexpr int kDefaultPasses = 3;
  static constexpr double kTolerance = 0.05;  // |n/N − 1| that ends the search early

  struct Choice {
    float cellSize = 0.0f;   // the Δx to build with
    double freeShare = 1.0;  // of the region, from the occupancy grid at Δx₀
    std::size_t placed = 0;  // spheres at cellSize (passes > 0), exactly what a build has
    int passes = 0;          // placement passes run (0: cellSize is Δx₁, unmeasured)
  };
  // Called with the settings of each grid before it is built (step 1 and every pass), e.g.
  // to refuse one that would not fit the memory budget by throwing.
  using Check = std::function<void(const RoadmapSettings&)>;

  // Δx for about `spheres` spheres of `scene` with `settings` otherwise (its cellSize is
  // ignored). Throws camctl::Error for spheres == 0, passes < 0 or bad settings, and what
  // the seed fill throws (no seed reaches the free space).
  static Choice choose(const CollisionScene& scene, const RoadmapSettings& settings,
                       std::size_t spheres, int passes = kDefaultPasses, const Check& check = {});
  // choose(...).cellSize.
  static float cellSize(const CollisionScene& scene, const RoadmapSettings& settings,
                        std::size_t spheres);
};

}  // namespace camctl
