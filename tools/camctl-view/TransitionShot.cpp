#include "TransitionShot.h"

#include <osg/Matrixd>

#include <algorithm>
#include <cmath>

#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
#include "camctl/planning/RoadmapBuilder.h"
#include "camctl/planning/RoadmapFile.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/MotionProfile.h"

namespace camctl::view {

namespace {

// Eye at p looking at the focus, z up (y up if the view is vertical).
osg::Quat lookAtRotation(const osg::Vec3d& eye, const osg::Vec3d& focus) {
  osg::Vec3d up(0, 0, 1);
  osg::Vec3d direction = focus - eye;
  if (direction.length2() < 1e-12) direction = osg::Vec3d(0, 1, 0);
  direction.normalize();
  if (std::abs(direction * up) > 0.999) up = osg::Vec3d(0, 1, 0);
  osg::Matrixd view;
  view.makeLookAt(eye, eye + direction, up);
  return osg::Matrixd::inverse(view).getRotate();
}

}  // namespace

TransitionShot::TransitionShot(const common::PlanningScene& scene, const TransitionOptions& options)
    : _focus(options.focus) {
  const CollisionScene& collision = *scene.collision;
  _roadmap =
      std::make_shared<Roadmap>(RoadmapFile::read(options.roadmapFile, collision.triangles()));
  // Occlusion maps (ch. 3 §3.2) see what blocks the view: a level's opaque faces.
  const CollisionScene& occluders = scene.occluderScene();
  const OccupancyGrid grid =
      RoadmapBuilder(collision, _roadmap->info().settings, &occluders).visibilityGrid();
  RayCastOcclusionMapSource maps(occluders, &grid);
  PlannerSettings settings;
  settings.cameraRadius = static_cast<float>(options.cameraRadius);
  const TransitionPlanner planner(_roadmap, settings, &maps);
  using osgCamCtl::toEigen;
  _plan = planner.plan({toEigen(options.start).cast<float>(), toEigen(options.end).cast<float>(),
                        toEigen(options.focus).cast<float>()});

  const double length = _plan.path.length();
  const double speed = options.maxSpeed > 0.0 ? options.maxSpeed : std::max(length / 3.0, 1e-3);
  const osgCamCtl::MotionProfile profile(length, speed, 2.0 * speed);
  _duration = profile.duration();
  _animation = new osg::AnimationPath;
  const int steps = std::max(1, static_cast<int>(std::ceil(_duration * 30.0)));
  for (int i = 0; i <= steps; ++i) {
    const double t = _duration * i / steps;
    const osg::Vec3d eye =
        osgCamCtl::toOsg(_plan.path.position(static_cast<float>(profile.distance(t))));
    _animation->insert(t, osg::AnimationPath::ControlPoint(eye, lookAtRotation(eye, _focus)));
  }
}

osg::ref_ptr<osgCamCtl::RoadmapNode> TransitionShot::overview() const {
  osg::ref_ptr<osgCamCtl::RoadmapNode> node = new osgCamCtl::RoadmapNode(_roadmap);
  node->setVisualization(osgCamCtl::RoadmapNode::Spheres);
  node->setSphereStyle(osgCamCtl::RoadmapNode::Wireframe);
  node->setSphereOpacity(0.35f);
  node->setFocus(_focus);
  std::vector<osg::Vec3> path;
  for (const PathSample& s : _plan.path.samples(0.1f)) path.push_back(osgCamCtl::toOsg(s.position));
  node->setHighlightedPath(std::move(path));
  node->setPathWidth(4.0f);
  return node;
}

}  // namespace camctl::view
