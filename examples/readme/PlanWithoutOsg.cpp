// The second code block of README.md, word for word (tests/examples checks that it is
// and runs it).
// README begin
#include <camctl/planning/RayCastOcclusionMapSource.h>
#include <camctl/planning/RoadmapBuilder.h>
#include <camctl/planning/TransitionPlanner.h>

// The planner without OSG: a roadmap of a triangle soup's free space, then one transition.
camctl::TransitionPlan planWithoutOsg(camctl::TriangleSoup level, const Eigen::Vector3f& start,
                                      const Eigen::Vector3f& end, const Eigen::Vector3f& focus) {
  const camctl::CollisionScene scene(std::move(level));  // Bullet BVH: rays, distances
  auto roadmap = std::make_shared<const camctl::Roadmap>(
      camctl::RoadmapBuilder(scene, camctl::RoadmapSettings{.cellSize = 0.5f}).build());
  camctl::RayCastOcclusionMapSource maps(scene);  // or osgCamCtl::OcclusionMapRenderer (GPU)
  const camctl::TransitionPlanner planner(roadmap, camctl::PlannerSettings{.cameraRadius = 0.2f},
                                          &maps);
  return planner.plan({start, end, focus});  // plan.path.position(s): by arc length
}
// README end
