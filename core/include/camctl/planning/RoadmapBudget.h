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
//     is most of a build; a placement is a few per cent of a build's time) at Δxₖ count nₖ
//     spheres: the next Δx from N ∝ Δx⁻³ (Δxₖ₊₁ = Δxₖ·∛(nₖ/N)) until a Δx with too many
//     and one with too few are known, then the secant of log n over log Δx between them
//     (bisection where noise throws it outside); once the bracket has closed on a jump of
//     the count (1 % of Δx), Δx ± 1.5 %, ± 3 %, ... of the best. A pass within kTolerance
//     of N ends it.
// The answer is the measured Δxₖ closest to N (the count is not smooth in Δx: walls on or
// off cell boundaries move it by several per cent, tens on small axis-aligned scenes), so a
// roadmap built at it has exactly Choice::placed spheres (the build is deterministic).
// Accuracy: RoadmapBudgetTest (analytic scenes) and docs/tools.md (media/scenes).
// Fine regions keep their own Δx and count with the rest.
#include <cstddef>
#include <functional>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/RoadmapSettings.h"

namespace camctl {

class RoadmapBudget {
 public:
  static constexpr std::size_t kDefaultSpheres = 3000;
  static constexpr int kDefaultPasses = 10;
  static constexpr double kTolerance = 0.03;  // n within N·(1 ± 3 %) ends the search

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
