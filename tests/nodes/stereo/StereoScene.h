#pragma once
// Hand-made scenes and measurements for the stereo node tests.
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Image>

#include "../../support/OsgBuild.h"
#include "osgCamCtl/HeadlessContext.h"

namespace stereo_test {

constexpr double kNear = 1.0, kFar = 100.0, kFovy = 60.0;

// An unlit rectangle [x0,x1]x[y0,y1] at eye depth `depth` (the camera looks down -z).
inline osg::ref_ptr<osg::Geode> rectangle(float x0, float y0, float x1, float y1, float depth,
                                          const osg::Vec4& color, unsigned int mask = ~0u) {
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  const float z = -depth;
  geometry->setVertexArray(
      camctl_test::makeArray<osg::Vec3Array>({{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}}));
  geometry->setColorArray(camctl_test::makeArray<osg::Vec4Array>({color}),
                          osg::Array::BIND_OVERALL);
  geometry->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(geometry.get());
  geode->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  geode->setNodeMask(mask);
  return geode;
}

// Camera at the origin looking down -z, fixed near/far (no near/far computation).
inline void setUpCamera(osgCamCtl::HeadlessContext& context) {
  osg::Camera* camera = context.camera();
  camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  camera->setProjectionMatrixAsPerspective(
      kFovy, static_cast<double>(context.width()) / context.height(), kNear, kFar);
  camera->setViewMatrix(osg::Matrixd::identity());
  camera->setClearColor({0, 0, 0, 1});
}

inline osg::Vec4ub pixel(const osg::Image& image, int x, int y) {
  const unsigned char* p = image.data(x, y);
  return {p[0], p[1], p[2], p[3]};
}

// Mean x (pixel centres) of the pixels in columns [x0, x1) whose `channel` exceeds 127;
// -1 when there are none.
inline double centroidX(const osg::Image& image, int channel, int x0, int x1) {
  double sum = 0.0;
  int count = 0;
  for (int y = 0; y < image.t(); ++y)
    for (int x = x0; x < x1; ++x)
      if (image.data(x, y)[channel] > 127) {
        sum += x + 0.5;
        ++count;
      }
  return count ? sum / count : -1.0;
}

}  // namespace stereo_test
