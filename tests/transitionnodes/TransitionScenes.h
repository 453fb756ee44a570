#pragma once
// The scene of the transition node tests: the divided hall of the planning tests
// (tests/planning/PlanningScenes.h: a 24 x 12 x 4 hall split by a wall at y ≈ 7 from
// x = 6 to 18) as OSG geometry, with its roadmap built through RoadmapNode::build (which
// keeps the Bullet scene for CPU occlusion maps). Built once per test binary (~1 s).
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Matrixd>
#include <osg/Vec3d>
#include <osg/Vec4d>

#include "../planning/PlanningScenes.h"
#include "camctl/planning/RoadmapSettings.h"
#include "osgCamCtl/RoadmapNode.h"

namespace transition_test {

// The triangles of `soup` as one osg::Geometry.
inline osg::ref_ptr<osg::Geode> geodeOf(const camctl::TriangleSoup& soup) {
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  for (std::size_t i = 0; i < soup.triangleCount(); ++i)
    for (const Eigen::Vector3f& p : soup.triangle(i)) vertices->push_back({p.x(), p.y(), p.z()});
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setVertexArray(vertices.get());
  osg::ref_ptr<osg::Vec4Array> colors = new osg::Vec4Array;
  colors->push_back({0.8f, 0.8f, 0.8f, 1.0f});
  geometry->setColorArray(colors.get(), osg::Array::BIND_OVERALL);
  geometry->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, vertices->size()));
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(geometry.get());
  return geode;
}

inline camctl::RoadmapSettings hallSettings() {
  camctl::RoadmapSettings s;
  s.cellSize = 0.5f;
  s.minRadius = 0.2f;
  s.maxRadius = 2.0f;
  s.visibilityRays = 32;
  s.earlyOutRays = 8;
  return s;
}

struct Hall {
  osg::ref_ptr<osg::Geode> node = geodeOf(camctl::test::dividedHall());
  osg::ref_ptr<osgCamCtl::RoadmapNode> roadmap =
      osgCamCtl::RoadmapNode::build(*node, hallSettings());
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
