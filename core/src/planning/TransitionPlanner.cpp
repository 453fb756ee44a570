#include "camctl/planning/TransitionPlanner.h"

#include <time.h>

#include <chrono>
#include <cstdio>

#include "camctl/planning/PathShrinker.h"
#include "camctl/planning/PathSmoother.h"

namespace camctl {

namespace {

double millisecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

std::string snapWarning(const char* what, const LocatedPoint& p) {
  char text[200];
  std::snprintf(text, sizeof text,
                "%s (%g, %g, %g) is outside the free roadmap; moved to (%g, %g, %g) in sphere %u",
                what, p.original.x(), p.original.y(), p.original.z(), p.position.x(),
                p.position.y(), p.position.z(), p.sphere);
  return text;
}

// The points the refinement works between: start, portals, end.
std::vector<PathPoint> anchorsOf(const std::vector<PathPoint>& path) {
  std::vector<PathPoint> anchors;
  for (const PathPoint& p : path)
    if (p.kind != PathPoint::Kind::Border && p.kind != PathPoint::Kind::Inserted)
      anchors.push_back(p);
  return anchors;
}

}  // namespace

TransitionPlanner::TransitionPlanner(std::shared_ptr<const Roadmap> roadmap,
                                     PlannerSettings settings, OcclusionMapSource* maps)
    : _planner(std::move(roadmap), settings), _maps(maps) {
  double meanRadius = 0.0;
  for (const Sphere& s : _planner.freeRoadmap().spheres()) meanRadius += s.radius;
  meanRadius /= static_cast<double>(_planner.freeRoadmap().sphereCount());
  _smoothingStep = static_cast<float>(_planner.settings().sampleSpacing * meanRadius);
}

bool TransitionPlanner::inside(const Eigen::Vector3f& p, const DynamicOccluders* occluders) const {
  if (occluders && !occluders->clear(p)) return false;
  for (const std::uint32_t s : _planner.freeRoadmap().containingSpheres(p))
    if (_planner.usable(s)) return true;
  return false;
}

TransitionPlan TransitionPlanner::plan(const TransitionRequest& request) const {
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = threadCpuMs();
  TransitionPlan plan;
  const LocatedPoint start = _planner.locate(request.start, "start");
  const LocatedPoint end = _planner.locate(request.end, "end");
  plan.focusSphere = _planner.focusSphere(request.focus);
  if (start.snapped) plan.warnings.push_back(snapWarning("start", start));
  if (end.snapped) plan.warnings.push_back(snapWarning("end", end));
  // u of eq. 1 for every sphere: the search's edge costs, then the refinement's test for
  // partial visibility (§2.2) and the shrinking's exact-visibility test.
  const std::vector<float> visibility = _planner.visibilityRow(plan.focusSphere);
  plan.coarse = _planner.search(start, end, visibility, request.occluders, request.focus);
  plan.status = plan.coarse.status;
  plan.searchMs = millisecondsSince(t0);
  const double cpu1 = threadCpuMs();
  plan.searchCpuMs = cpu1 - cpu0;

  const auto t1 = std::chrono::steady_clock::now();
  const PlannerSettings& settings = _planner.settings();
  std::optional<PathRefiner> refiner;
  if (settings.refine && _maps)
    refiner.emplace(_planner.freeRoadmap(), visibility, *_maps, request.focus,
                    settings.occlusionMapSize, settings.margin, request.occluders);
  const auto refine = [&](const std::vector<PathPoint>& path) {
    return refiner ? refiner->refine(anchorsOf(path)) : path;
  };
  // §2.3: shrinking, with the refinement re-run after each iteration.
  const PathShrinker shrinker(_planner, request.occluders);
  std::vector<PathPoint> path = refine(plan.coarse.points);
  const float settled = 1e-3f * _planner.freeRoadmap().bounds().size().norm() /
                        std::max<std::size_t>(1, _planner.freeRoadmap().sphereCount());
  for (int iteration = 0; iteration < settings.shrinkIterations; ++iteration) {
    const float moved = shrinker.iterate(path);
    path = refine(path);
    if (moved < settled) break;
  }
  shrinker.dropRedundant(path, visibility);
  plan.points = path;

  const PathSmoother smoother(
      [this, &request](const Eigen::Vector3f& p) { return inside(p, request.occluders); },
      _smoothingStep);
  plan.path = smoother.smooth(plan.points);
  if (refiner) plan.refinement = refiner->statistics();
  plan.postProcessingMs = millisecondsSince(t1);
  plan.postProcessingCpuMs = threadCpuMs() - cpu1;
  return plan;
}

}  // namespace camctl
