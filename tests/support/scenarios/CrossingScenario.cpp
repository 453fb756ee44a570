#include "scenarios/CrossingScenario.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include "camctl/planning/DynamicOccluders.h"
#include "camctl/planning/DynamicPlanner.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
#include "camctl/planning/TransitionPlanner.h"
#include "scenarios/LockStep.h"
#include "scenarios/ShapeDistance.h"
#include "scenarios/ThreadCpuTime.h"

namespace camctl::scenarios {
namespace {

// Everything in the camera's way at a time: the level, the blocks, the door and the
// standing shapes of a crossing.
class Surroundings {
 public:
  Surroundings(const Level& level, const CrossingSpec& s, const BlockWorld& blocks)
      : _level(level), _s(s), _blocks(blocks) {}

  // What the planner is told.
  std::vector<Occluder> occluders(double time) const {
    std::vector<Occluder> o = _blocks.occluders(_s.occluderMargin);
    if (_s.door) o.push_back(_s.door->occluder(time, _s.occluderMargin));
    o.insert(o.end(), _s.shapes.begin(), _s.shapes.end());
    if (_s.maps == CrossingSpec::Maps::BoundingSpheres)
      for (Occluder& shape : o) shape = Occluder::sphere(shape.boundingSphere());
    return o;
  }
  float clearance(const Eigen::Vector3f& p, double time) const {
    float c = std::min(_level.scene->distance(p), _blocks.distance(p));
    if (_s.door) c = std::min(c, _s.door->distance(p, time));
    for (const Occluder& shape : _s.shapes) c = std::min(c, shapeDistance(shape, p));
    return c;
  }
  bool hidden(const Eigen::Vector3f& p, double time) const {
    if (_level.scene->anyHit(p, _s.focus) || _blocks.blocksRay(p, _s.focus) ||
        (_s.door && _s.door->blocksRay(p, _s.focus, time)))
      return true;
    for (const Occluder& shape : _s.shapes)
      if (shape.blocks(p, _s.focus)) return true;
    return false;
  }

 private:
  const Level& _level;
  const CrossingSpec& _s;
  const BlockWorld& _blocks;
};

// The spec with the camera's start and end kept clear of the blocks.
CrossingSpec withClearEnds(const CrossingSpec& spec) {
  CrossingSpec s = spec;
  if (s.blocks.count > 0) {
    s.blocks.keepClear.push_back({s.start, 1.0f + s.blocks.halfExtents.norm()});
    s.blocks.keepClear.push_back({s.end, 1.0f + s.blocks.halfExtents.norm()});
  }
  return s;
}

}  // namespace

ScenarioResult runCrossing(const Level& level, const CrossingSpec& spec) {
  ScenarioResult result;
  const CrossingSpec s = withClearEnds(spec);
  BlockWorld blocks(*level.scene, s.blocks);
  const Surroundings around(level, s, blocks);
  PlannerSettings planning;
  planning.cameraRadius = s.cameraRadius;
  planning.alpha = s.alpha;
  DynamicPlanner::Settings dynamic;
  dynamic.maxSpeed = s.speed;
  // The planner's occlusion maps, ray cast on the level (Bullet for each ray).
  RayCastOcclusionMapSource maps(*level.scene);
  DynamicPlanner planner(level.roadmap, planning,
                         s.maps == CrossingSpec::Maps::None ? nullptr : &maps, dynamic);
  // The same incremental update the planning thread makes, timed on the main thread.
  DynamicOccluders measured(planner.transitionPlanner().coarsePlanner().freeRoadmap(),
                            s.cameraRadius);

  TransitionPath once;
  if (s.baseline) once = planner.transitionPlanner().plan({s.start, s.end, s.focus}).path;
  planner.setOccluders(around.occluders(0.0));
  planner.start(s.start, s.end, s.focus);
  if (!planner.waitForPlans(1, std::chrono::seconds(60))) {
    result.error = "no initial path within 60 s";
    return result;
  }
  CameraRecord dyn{"dynamic planner"}, blind{"planned once (blind)"};
  Eigen::Vector3f previous = planner.advance(0.0f), previousBlind = s.start;
  double updateMs = 0.0;
  std::size_t updates = 0;
  const double maxStep = s.speed * s.frame;
  int frames = 0;
  for (double time = 0.0; time <= s.maxSeconds; time += s.frame, ++frames) {
    if (frames > 0) blocks.step(s.frame);
    const std::vector<Occluder> o = around.occluders(time);
    const std::vector<Sphere> spheres = boundingSpheres(o);
    const double t0 = threadCpuMs();
    measured.update(spheres);
    updateMs += threadCpuMs() - t0;
    updates += o.size();
    planner.setOccluders(o);
    const Eigen::Vector3f p = frames == 0 ? previous : planner.advance(static_cast<float>(maxStep));
    recordFrame(dyn, p, previous, frames == 0, around.hidden(p, time), around.clearance(p, time),
                s.cameraRadius, maxStep);
    result.trail.push_back(p);
    previous = p;
    if (s.baseline) {
      const Eigen::Vector3f q = once.position(static_cast<float>(frames * maxStep));
      recordFrame(blind, q, previousBlind, frames == 0, around.hidden(q, time),
                  around.clearance(q, time), s.cameraRadius, maxStep);
      previousBlind = q;
    }
    const DynamicPlanner::Status status = planner.status();
    if (status.arrived && (!s.baseline || frames * maxStep >= once.length())) break;
    if (s.pace > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(s.pace));
    if (s.lockStep) {
      result.error = catchUp(&planner, frames);
      if (!result.error.empty()) return result;
    }
  }
  const DynamicPlanner::Status status = planner.status();
  result.cameras.push_back(dyn);
  if (s.baseline) result.cameras.push_back(blind);
  result.plans = planner.timings();
  result.occluders = blocks.count() + (s.door ? 1 : 0) + s.shapes.size();
  result.occluderUpdateMs = updates ? updateMs / static_cast<double>(updates) : 0.0;
  result.holds = status.holds;
  result.arrived = status.arrived;
  result.blocked = status.blocked;
  result.status = status.plan;
  result.error = status.error;
  result.finalCamera = previous;
  return result;
}

}  // namespace camctl::scenarios
