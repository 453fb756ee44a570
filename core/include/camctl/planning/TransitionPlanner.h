#pragma once
// Visibility transition planning (thesis ch. 3 §2.2–2.3, Fig. 3): the coarse A* path on
// the roadmap (CoarsePlanner), occlusion-map refinement in spheres of partial visibility
// (PathRefiner), path shrinking with refinement re-run after each iteration
// (PathShrinker), and Hermite smoothing (PathSmoother).
//
// Bad input: NaN or infinite coordinates throw camctl::Error. A start or end outside the
// free roadmap (inside geometry, or where no sphere reaches) is snapped into the nearest
// usable sphere, and the plan carries a warning. An unreachable end gives the best partial
// path (to the reachable point closest to the end) with status Partial.
#include <memory>
#include <string>
#include <vector>

#include "camctl/planning/CoarsePlanner.h"
#include "camctl/planning/OcclusionMapSource.h"
#include "camctl/planning/PathRefiner.h"
#include "camctl/planning/TransitionPath.h"

namespace camctl {

struct TransitionRequest {
  Eigen::Vector3f start = Eigen::Vector3f::Zero();
  Eigen::Vector3f end = Eigen::Vector3f::Zero();
  Eigen::Vector3f focus = Eigen::Vector3f::Zero();
  // Moving occluders (§3.2), built on coarsePlanner().freeRoadmap() with the camera radius;
  // null: none. Occlusion maps see them only if the map source does (e.g.
  // RayCastOcclusionMapSource::setOccluders, or the occluder nodes in a GPU source's scene).
  const DynamicOccluders* occluders = nullptr;
};

struct TransitionPlan {
  PlanStatus status = PlanStatus::Complete;
  std::vector<std::string> warnings;  // snapped points
  CoarsePath coarse;                  // the A* result: portal and sphere sequence
  std::vector<PathPoint> points;      // after refinement and shrinking: the smoothing input
  TransitionPath path;                // the camera trajectory
  std::uint32_t focusSphere = PathPoint::kNone;
  RefinementStatistics refinement;
  double searchMs = 0.0;          // coarse A* (wall clock)
  double postProcessingMs = 0.0;  // refinement + shrinking + smoothing (wall clock)
  // The same two stages in CPU time of the planning thread (steadier than the wall clock
  // on a loaded machine).
  double searchCpuMs = 0.0;
  double postProcessingCpuMs = 0.0;
};

class TransitionPlanner {
 public:
  // `maps` may be null: no refinement. It must outlive the planner.
  TransitionPlanner(std::shared_ptr<const Roadmap> roadmap, PlannerSettings settings,
                    OcclusionMapSource* maps = nullptr);

  TransitionPlan plan(const TransitionRequest& request) const;

  const CoarsePlanner& coarsePlanner() const { return _planner; }
  // Whether the camera may be at p (inside a usable free sphere, clear of the occluders).
  bool inside(const Eigen::Vector3f& p, const DynamicOccluders* occluders = nullptr) const;

 private:
  CoarsePlanner _planner;
  OcclusionMapSource* _maps;
  float _smoothingStep = 0.0f;  // sampleSpacing × the mean free sphere radius
};

}  // namespace camctl
