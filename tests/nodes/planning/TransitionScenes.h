#pragma once
// The scene of the transition node tests: the divided hall of the planning tests
// (tests/core/planning/PlanningScenes.h: a 24 x 12 x 4 hall split by a wall at y ≈ 7 from
// x = 6 to 18) as OSG geometry, with its roadmap built through RoadmapNode::build (which
// keeps the Bullet scene for CPU occlusion maps), with the planning tests' coarse
// settings (camctl::test::coarseSettings). Built once per test binary (~1 s).
#include <osg/Geode>
#include <osg/Matrixd>
#include <osg/Vec3d>
#include <osg/Vec4>
#include <osg/Vec4d>

#include "../../core/planning/PlanningScenes.h"
#include "TriangleGeode.h"
#include "osgCamCtl/RoadmapNode.h"

namespace transition_test {

struct Hall {
  osg::ref_ptr<osg::Geode> node =
      camctl_test::geodeOf(camctl::test::dividedHall(), osg::Vec4(0.8f, 0.8f, 0.8f, 1.0f));
  osg::ref_ptr<osgCamCtl::RoadmapNode> roadmap =
      osgCamCtl::RoadmapNode::build(*node, camctl::test::coarseSettings());
};

inline Hall& hall() {
  static Hall instance;
  return instance;
}

// Where `p` lands in normalized device coordinates of a camera (w > 0: in front).
inline osg::Vec4d clipOf(const osg::Vec3d& p, const osg::Matrixd& view,
                         const osg::Matrixd& projection) {
  return osg::Vec4d(p, 1.0) * view * projection;
}

}  // namespace transition_test
