#include "osgCamCtl/SceneCollision.h"

#include <gtest/gtest.h>

#include "../support/OsgBuild.h"
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LOD>
#include <osg/MatrixTransform>
#include <osg/PositionAttitudeTransform>
#include <osg/ShapeDrawable>
#include <osg/Switch>

using osgCamCtl::SceneCollision;

namespace {

constexpr GLushort kQuadIndices[] = {0, 1, 2, 3};

// A unit square in the xy plane drawn with the given primitive mode (4 vertices).
osg::ref_ptr<osg::Geometry> square(GLenum mode, bool indexed) {
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  if (mode == GL_TRIANGLE_STRIP)
    g->setVertexArray(camctl_test::makeArray<osg::Vec3Array>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}));
  else
    g->setVertexArray(camctl_test::makeArray<osg::Vec3Array>({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
  if (indexed)
    g->addPrimitiveSet(new osg::DrawElementsUShort(mode, 4, kQuadIndices));
  else
    g->addPrimitiveSet(new osg::DrawArrays(mode, 0, 4));
  return g;
}

}  // namespace

TEST(SceneCollision, ExpandsEveryPrimitiveMode) {
  for (GLenum mode : {GL_QUADS, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_POLYGON}) {
    for (bool indexed : {false, true}) {
      const auto soup = SceneCollision::triangles(*square(mode, indexed));
      EXPECT_EQ(soup.triangleCount(), 2u) << "mode " << mode << " indexed " << indexed;
      EXPECT_NEAR(soup.area(), 1.0f, 1e-6);
    }
  }
  osg::ref_ptr<osg::Geometry> tris = new osg::Geometry;
  tris->setVertexArray(camctl_test::makeArray<osg::Vec3Array>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}}));
  tris->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 6));
  tris->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, 6));  // lines bound no space
  EXPECT_EQ(SceneCollision::triangles(*tris).triangleCount(), 2u);
}

TEST(SceneCollision, AppliesNestedTransforms) {
  osg::ref_ptr<osg::MatrixTransform> outer =
      new osg::MatrixTransform(osg::Matrix::scale(2, 2, 2) * osg::Matrix::translate(10, 0, 0));
  osg::ref_ptr<osg::PositionAttitudeTransform> inner = new osg::PositionAttitudeTransform;
  inner->setPosition({0, 0, 5});
  inner->setAttitude(osg::Quat(osg::PI_2, osg::Vec3(0, 0, 1)));  // x -> y
  inner->addChild(square(GL_QUADS, false));
  outer->addChild(inner);
  const auto soup = SceneCollision::triangles(*outer);
  ASSERT_EQ(soup.triangleCount(), 2u);
  // square [0,1]² → rotated to x∈[-1,0], y∈[0,1], z=5 → scaled ×2 → shifted by +10 in x.
  EXPECT_NEAR(soup.bounds().min.x(), 8.0f, 1e-5);
  EXPECT_NEAR(soup.bounds().max.x(), 10.0f, 1e-5);
  EXPECT_NEAR(soup.bounds().min.y(), 0.0f, 1e-5);
  EXPECT_NEAR(soup.bounds().max.y(), 2.0f, 1e-5);
  EXPECT_NEAR(soup.bounds().min.z(), 10.0f, 1e-5);
  EXPECT_NEAR(soup.area(), 4.0f, 1e-5);
}

TEST(SceneCollision, SharedSubgraphsCountOncePerPath) {
  osg::ref_ptr<osg::Geometry> shared = square(GL_QUADS, true);
  osg::ref_ptr<osg::Group> root = new osg::Group;
  for (int i = 0; i < 3; ++i) {
    auto* t = new osg::MatrixTransform(osg::Matrix::translate(0, 0, i));
    t->addChild(shared);
    root->addChild(t);
  }
  const auto soup = SceneCollision::triangles(*root);
  EXPECT_EQ(soup.triangleCount(), 6u);
  EXPECT_NEAR(soup.bounds().max.z(), 2.0f, 1e-6);
}

TEST(SceneCollision, HonoursMasksSwitchesAndLods) {
  osg::ref_ptr<osg::Group> root = new osg::Group;
  osg::ref_ptr<osg::Geode> hidden = new osg::Geode;
  hidden->addDrawable(square(GL_QUADS, false));
  hidden->setNodeMask(0x2);
  root->addChild(hidden);

  osg::ref_ptr<osg::Switch> sw = new osg::Switch;
  sw->addChild(square(GL_QUADS, false), true);
  sw->addChild(square(GL_QUADS, false), false);
  root->addChild(sw);

  osg::ref_ptr<osg::LOD> lod = new osg::LOD;
  lod->addChild(square(GL_QUADS, false), 0, 100);       // detailed: kept
  lod->addChild(square(GL_TRIANGLES, false), 100, 1e9);  // coarse: left out
  root->addChild(lod);

  EXPECT_EQ(SceneCollision::triangles(*root, ~0u).triangleCount(), 6u);
  EXPECT_EQ(SceneCollision::triangles(*root, ~0x2u).triangleCount(), 4u);
}

TEST(SceneCollision, ShapeDrawableBoxGivesExactCollisionAnswers) {
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(new osg::ShapeDrawable(new osg::Box(osg::Vec3(0, 0, 0), 2.0f)));
  osg::ref_ptr<osg::MatrixTransform> moved = new osg::MatrixTransform(osg::Matrix::translate(5, 0, 0));
  moved->addChild(geode);
  osg::ref_ptr<SceneCollision> collision = new SceneCollision(*moved);
  EXPECT_EQ(collision->triangles().triangleCount(), 12u);
  const auto hit = collision->scene().closestHit({0, 0.5f, 0.5f}, {10, 0.5f, 0.5f});
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.point.x(), 4.0f, 1e-5);
  EXPECT_NEAR(collision->scene().distance({5, 0, 3}), 2.0f, 1e-5);
  EXPECT_TRUE(collision->scene().sphereOverlaps({5, 0, 3}, 2.0f));
}
