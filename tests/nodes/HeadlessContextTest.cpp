#include "osgCamCtl/HeadlessContext.h"

#include <gtest/gtest.h>

#include "../support/OsgBuild.h"
#include <osg/Geode>
#include <osg/Geometry>

#include "camctl/Error.h"

using osgCamCtl::HeadlessContext;

namespace {

constexpr double kNear = 1.0, kFar = 100.0;

// An unlit, axis-aligned rectangle [x0,x1]×[y0,y1] at eye depth z (camera looks down -z).
osg::ref_ptr<osg::Geometry> rectangle(float x0, float y0, float x1, float y1, float z,
                                      const osg::Vec4& color) {
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  auto* vertices = camctl_test::makeArray<osg::Vec3Array>({{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}});
  geometry->setVertexArray(vertices);
  auto* colors = camctl_test::makeArray<osg::Vec4Array>({color});
  geometry->setColorArray(colors, osg::Array::BIND_OVERALL);
  geometry->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
  return geometry;
}

// Red quad filling the view at z = -10, a green one in the upper right quadrant at z = -5.
osg::ref_ptr<osg::Node> knownScene() {
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(rectangle(-40, -40, 40, 40, -10, {1, 0, 0, 1}));
  geode->addDrawable(rectangle(0, 0, 10, 10, -5, {0, 1, 0, 1}));
  geode->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  return geode;
}

void setUpCamera(HeadlessContext& context) {
  osg::Camera* camera = context.camera();
  camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  camera->setProjectionMatrixAsPerspective(90.0, 1.0, kNear, kFar);
  camera->setViewMatrix(osg::Matrixd::identity());
  camera->setClearColor({0, 0, 1, 1});
}

// OpenGL window depth of an eye-space point at distance `distance` in front of the camera.
double windowDepth(double distance) {
  const double ndc = (kFar + kNear) / (kFar - kNear) - 2.0 * kFar * kNear / ((kFar - kNear) * distance);
  return 0.5 * ndc + 0.5;
}

osg::Vec4ub pixel(const osg::Image& image, int x, int y) {
  const unsigned char* p = image.data(x, y);
  return {p[0], p[1], p[2], p[3]};
}

float depthAt(const osg::Image& image, int x, int y) {
  return *reinterpret_cast<const float*>(image.data(x, y));
}

}  // namespace

TEST(HeadlessContext, RendersKnownColorsAndAnalyticDepth) {
  HeadlessContext context(64, 64);
  setUpCamera(context);
  context.setSceneData(knownScene());
  context.frame();
  const osg::Image& color = *context.color();
  ASSERT_EQ(color.s(), 64);
  ASSERT_EQ(color.t(), 64);
  ASSERT_EQ(color.getPixelFormat(), static_cast<GLenum>(GL_RGBA));
  // Rows are bottom-up: (48, 48) is in the upper right quadrant.
  EXPECT_EQ(pixel(color, 48, 48), osg::Vec4ub(0, 255, 0, 255));
  EXPECT_EQ(pixel(color, 16, 16), osg::Vec4ub(255, 0, 0, 255));
  EXPECT_EQ(pixel(color, 16, 48), osg::Vec4ub(255, 0, 0, 255));
  EXPECT_EQ(pixel(color, 48, 16), osg::Vec4ub(255, 0, 0, 255));

  const osg::Image& depth = *context.depth();
  ASSERT_EQ(depth.getDataType(), static_cast<GLenum>(GL_FLOAT));
  EXPECT_NEAR(depthAt(depth, 48, 48), windowDepth(5), 1e-6);
  EXPECT_NEAR(depthAt(depth, 16, 16), windowDepth(10), 1e-6);
}

TEST(HeadlessContext, ClearColorWhereNothingIsDrawn) {
  HeadlessContext context(32, 32);
  setUpCamera(context);
  context.setSceneData(new osg::Geode);
  context.frame();
  EXPECT_EQ(pixel(*context.color(), 3, 29), osg::Vec4ub(0, 0, 255, 255));
  EXPECT_FLOAT_EQ(depthAt(*context.depth(), 3, 29), 1.0f);
}

TEST(HeadlessContext, SeveralContextsOneAfterAnother) {
  for (int round = 0; round < 3; ++round) {
    HeadlessContext context(40 + 8 * round, 24);
    setUpCamera(context);
    context.camera()->setProjectionMatrixAsPerspective(90.0, (40.0 + 8 * round) / 24.0, kNear, kFar);
    context.setSceneData(knownScene());
    for (int frame = 0; frame < 2; ++frame) context.frame();
    EXPECT_EQ(pixel(*context.color(), 2, 2), osg::Vec4ub(255, 0, 0, 255)) << "round " << round;
  }
}

TEST(HeadlessContext, TwoContextsSideBySide) {
  HeadlessContext a(16, 16), b(16, 16);
  setUpCamera(a);
  setUpCamera(b);
  a.setSceneData(knownScene());
  b.setSceneData(new osg::Geode);
  a.frame();
  b.frame();
  a.frame();
  EXPECT_EQ(pixel(*a.color(), 4, 4), osg::Vec4ub(255, 0, 0, 255));
  EXPECT_EQ(pixel(*b.color(), 4, 4), osg::Vec4ub(0, 0, 255, 255));
}

TEST(HeadlessContext, ReportsPlatformAndRenderer) {
  HeadlessContext context(8, 8);
  EXPECT_TRUE(context.platform() == "surfaceless" || context.platform() == "device");
  EXPECT_FALSE(context.renderer().empty());
}

TEST(HeadlessContext, RejectsBadSizesAndImpossibleConfigs) {
  EXPECT_THROW(HeadlessContext(0, 10), camctl::Error);
  EXPECT_THROW(HeadlessContext(10, -1), camctl::Error);
  EXPECT_THROW(HeadlessContext(100000, 10), camctl::Error);
  try {
    HeadlessContext context(HeadlessContext::Options{8, 8, /*depthBits*/ 99});
    FAIL() << "a 99-bit depth buffer cannot exist";
  } catch (const camctl::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no EGL config"), std::string::npos) << e.what();
  }
}
