#pragma once
// camctl-view --roadmap FILE --transition START END FOCUS: a planned visibility transition
// (thesis ch. 3 §2.2–2.3) flown with the physically based motion profile of
// osgCamCtl::TransitionManipulator, as an osg::AnimationPath at the video rate, plus an
// overview of the path on the roadmap (spheres colored by their visibility to the focus).
#include <memory>
#include <string>

#include <osg/AnimationPath>
#include <osg/Node>
#include <osg/Vec3d>

#include "ViewOptions.h"
#include "camctl/planning/TransitionPlanner.h"
#include "common/PlanningScene.h"
#include "osgCamCtl/RoadmapNode.h"

namespace camctl::view {

class TransitionShot {
 public:
  // Reads the roadmap (checked against the scene's triangles) and plans the transition,
  // refined with occlusion maps ray cast in the scene. Throws camctl::Error for a missing,
  // corrupt or foreign roadmap and for bad points.
  TransitionShot(const common::PlanningScene& scene, const TransitionOptions& options);

  const camctl::TransitionPlan& plan() const { return _plan; }
  double duration() const { return _duration; }
  // Eye along the path, looking at the focus, z up; one control point per 1/30 s.
  osg::ref_ptr<osg::AnimationPath> animation() const { return _animation; }
  // The roadmap (spheres colored by visibility to the focus) with the path highlighted.
  osg::ref_ptr<osgCamCtl::RoadmapNode> overview() const;

 private:
  std::shared_ptr<const camctl::Roadmap> _roadmap;
  camctl::TransitionPlan _plan;
  osg::Vec3d _focus;
  double _duration = 0.0;
  osg::ref_ptr<osg::AnimationPath> _animation;
};

}  // namespace camctl::view
