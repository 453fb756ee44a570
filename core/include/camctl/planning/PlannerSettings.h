#pragma once
// The run-time parameters of visibility transition planning (thesis ch. 3 §2.2–2.3): a
// value type with defaults, like RoadmapSettings.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "camctl/planning/PlanningPenalty.h"

namespace camctl {

struct PlannerSettings {
  // α of ch. 3 eq. 1, the relative cost of travelling where the focus is hidden. Negative:
  // automatic, the sum of all sphere diameters, which exceeds the length of any path that
  // crosses each sphere once, so the planner reaches the visibility region as fast as
  // possible (§2.2). 0: plain shortest paths.
  float alpha = -1.0f;
  // The clearance the camera keeps from the geometry: the camera travels in the roadmap
  // spheres shrunk by it (spheres not larger than it are not used).
  float cameraRadius = 0.0f;

  // Occlusion-map refinement in spheres of partial visibility (§2.2 "Path Refinement").
  bool refine = true;
  int occlusionMapSize = 32;  // pixels per side
  // Post-processing (§2.3): shrinking iterations (refinement re-runs after each).
  int shrinkIterations = 8;
  // Points are kept this fraction of the radius inside portal circles and spheres, so the
  // Hermite smoothing has room to stay C1 inside the free space (§2.3 "Final Smoothing").
  float margin = 0.15f;
  // ε of Fig. 5b, as a fraction of the smaller portal radius: neighbouring points closer
  // than it are updated together.
  float mergeDistance = 0.05f;
  // Spacing of the smoothed path's samples, as a fraction of the mean sphere radius.
  float sampleSpacing = 0.25f;

  // Roadmaps with at least this many nodes (portals) are searched in two levels, the
  // hierarchical search ch. 3 §5 leaves to future work: an A* over the spheres first, then
  // the portal A* inside the corridor of that path's spheres and their neighbours. Near-
  // optimal instead of optimal (bench_scale measures the cost over the exact search); only
  // without occluders and penalties. 0: always the exact search.
  std::size_t corridorFrom = 150000;

  // Hierarchical criteria (§3.3, eq. 8), e.g. PlanningPenalty::heightBand.
  std::vector<PlanningPenalty> penalties{};

  // Throws camctl::Error naming the first bad parameter.
  void validate() const;
};

}  // namespace camctl
