#pragma once
// Hand-made geometry of the node tests as an OSG geode: a vertex array drawn as one
// primitive set of one osg::Geometry (three vertices per triangle), with one overall color
// where given; and a camctl::TriangleSoup (the analytic scenes of tests/core/planning) as such
// a geode.
#include <osg/Array>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/PrimitiveSet>
#include <osg/Vec4>
#include <osg/ref_ptr>

#include <optional>

#include "camctl/geometry/TriangleSoup.h"

namespace camctl_test {

// `vertices` drawn as `mode` (GL_TRIANGLES: three per triangle), colored `color` overall
// or without a color array.
inline osg::ref_ptr<osg::Geode> geodeOf(osg::Vec3Array* vertices,
                                        const std::optional<osg::Vec4>& color = std::nullopt,
                                        GLenum mode = GL_TRIANGLES) {
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setVertexArray(vertices);
  if (color) {
    osg::ref_ptr<osg::Vec4Array> colors = new osg::Vec4Array;
    colors->push_back(*color);
    geometry->setColorArray(colors.get(), osg::Array::BIND_OVERALL);
  }
  geometry->addPrimitiveSet(new osg::DrawArrays(mode, 0, vertices->size()));
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(geometry.get());
  return geode;
}

// The triangles of `soup`, in order, as one osg::Geometry.
inline osg::ref_ptr<osg::Geode> geodeOf(const camctl::TriangleSoup& soup,
                                        const std::optional<osg::Vec4>& color = std::nullopt) {
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  for (std::size_t i = 0; i < soup.triangleCount(); ++i)
    for (const Eigen::Vector3f& p : soup.triangle(i)) vertices->push_back({p.x(), p.y(), p.z()});
  return geodeOf(vertices.get(), color);
}

}  // namespace camctl_test
