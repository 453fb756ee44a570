// Moving OSG nodes as occluders (thesis ch. 3 §3.2): makeOccluder/worldPose, and the
// TransitionManipulator flying past a box-shaped (mesh) occluder made from a node.
#include "osgCamCtl/NodeOccluder.h"

#include <gtest/gtest.h>

#include <osg/Group>
#include <osg/MatrixTransform>

#include <cmath>
#include <limits>

#include "PlannerLockStep.h"
#include "TransitionScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/Shapes.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/TransitionManipulator.h"

using camctl::Occluder;
using Eigen::Vector3f;

namespace {

// A crate of half size `h` centred at its transform's origin.
osg::ref_ptr<osg::MatrixTransform> crate(float h, const osg::Matrixd& matrix) {
  camctl::TriangleSoup soup;
  camctl::addBox(soup, Vector3f::Constant(-h), Vector3f::Constant(h));
  osg::ref_ptr<osg::MatrixTransform> node = new osg::MatrixTransform(matrix);
  node->setName("crate");
  node->addChild(camctl_test::geodeOf(soup).get());
  return node;
}

}  // namespace

TEST(NodeOccluder, MeshAtTheNodesWorldPose) {
  osg::ref_ptr<osg::MatrixTransform> parent =
      new osg::MatrixTransform(osg::Matrixd::translate(0, 0, 10));
  osg::ref_ptr<osg::MatrixTransform> node =
      crate(1.0f, osg::Matrixd::rotate(osg::PI_4, osg::Vec3d(0, 0, 1)) *
                      osg::Matrixd::translate(5, 0, 0));
  parent->addChild(node.get());
  Occluder o = osgCamCtl::makeOccluder(*node);
  EXPECT_EQ(o.kind(), Occluder::Kind::Mesh);
  EXPECT_LT((o.boundingSphere().center - Vector3f(5, 0, 10)).norm(), 1e-5f);
  EXPECT_NEAR(o.boundingSphere().radius, std::sqrt(3.0f), 1e-5f);
  // Turned 45° about z: its corners reach y = ±√2 at x = 5.
  EXPECT_TRUE(o.blocks({5, -3, 10}, {5, 3, 10}));
  EXPECT_TRUE(o.blocks({0, 1.3f, 10}, {10, 1.3f, 10}));
  EXPECT_FALSE(o.blocks({3.4f, -3, 10}, {3.4f, 3, 10}));
  // The node moves: the occluder follows through worldPose.
  node->setMatrix(osg::Matrixd::translate(-5, 0, 0));
  o.setPose(osgCamCtl::worldPose(*node));
  EXPECT_LT((o.boundingSphere().center - Vector3f(-5, 0, 10)).norm(), 1e-5f);
  EXPECT_TRUE(o.blocks({-5, -3, 10}, {-5, 3, 10}));
  EXPECT_FALSE(o.blocks({5, -3, 10}, {5, 3, 10}));
  // A plain group: its triangles as they are, at its parents' pose.
  osg::ref_ptr<osg::Group> group = new osg::Group;
  group->addChild(node->getChild(0));
  parent->addChild(group.get());
  const Occluder plain = osgCamCtl::makeOccluder(*group);
  EXPECT_LT((plain.boundingSphere().center - Vector3f(0, 0, 10)).norm(), 1e-5f);
}

TEST(NodeOccluder, BadNodesThrowNamingThem) {
  osg::ref_ptr<osg::MatrixTransform> scaled = crate(1.0f, osg::Matrixd::scale(2, 2, 2));
  EXPECT_THROW(osgCamCtl::makeOccluder(*scaled), camctl::Error);
  try {
    osgCamCtl::worldPose(*scaled);
    ADD_FAILURE() << "a scaled node gave a pose";
  } catch (const camctl::Error& e) {
    EXPECT_NE(std::string(e.what()).find("node 'crate'"), std::string::npos) << e.what();
  }
  osg::ref_ptr<osg::Group> empty = new osg::Group;
  empty->setName("empty");
  try {
    osgCamCtl::makeOccluder(*empty);
    ADD_FAILURE() << "an empty node gave an occluder";
  } catch (const camctl::Error& e) {
    EXPECT_NE(std::string(e.what()).find("node 'empty': no triangles"), std::string::npos)
        << e.what();
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  osg::ref_ptr<osg::MatrixTransform> lost = crate(1.0f, osg::Matrixd::translate(nan, 0, 0));
  EXPECT_THROW(osgCamCtl::worldPose(*lost), camctl::Error);
}

TEST(NodeOccluder, TransitionManipulatorFliesPastACrate) {
  // The divided hall's south route (2, 4, 2) → (22, 4, 2) with a crate node on it: the
  // manipulator hands the transition to the DynamicPlanner, which goes round the crate.
  osg::ref_ptr<osgCamCtl::TransitionManipulator> m =
      new osgCamCtl::TransitionManipulator(transition_test::hall().roadmap.get());
  m->setMaxSpeed(6.0);
  m->setMaxAcceleration(6.0);
  constexpr float kCameraRadius = 0.2f;
  m->setCameraRadius(kCameraRadius);
  const osg::Vec3d start(2, 4, 2), end(22, 4, 2), focus(12, 1, 1);
  m->setByMatrix(osg::Matrixd::inverse(osg::Matrixd::lookAt(start, focus, {0, 0, 1})));
  osg::ref_ptr<osg::MatrixTransform> node = crate(0.6f, osg::Matrixd::translate(12, 4, 2));
  Occluder box = osgCamCtl::makeOccluder(*node);
  m->setOccluders(std::vector<Occluder>{box});
  ASSERT_EQ(m->getOccluders().size(), 1u);
  EXPECT_EQ(m->getOccluders()[0].kind(), Occluder::Kind::Mesh);
  double time = 0.0;
  m->advance(time);
  m->transitionTo(end, focus);
  ASSERT_TRUE(m->isMoving());
  EXPECT_TRUE(m->isReplanning());
  const camctl::Sphere bound = box.boundingSphere();
  float closest = std::numeric_limits<float>::infinity();
  for (int frame = 0; frame < 3000 && m->isMoving(); ++frame) {
    time += 1.0 / 30.0;
    box.setPose(osgCamCtl::worldPose(*node));  // what an application does every frame
    m->setOccluders(std::vector<Occluder>{box});
    m->advance(time);
    ASSERT_TRUE(camctl_test::plannerCaughtUp(m->getDynamicPlanner())) << "frame " << frame;
    const Vector3f eye = osgCamCtl::toEigen(osg::Vec3f(m->getEye()));
    closest = std::min(closest, (eye - bound.center).norm());
  }
  EXPECT_FALSE(m->isMoving());
  EXPECT_LT((m->getEye() - end).length(), 1e-3);
  // Never into the crate's bounding sphere grown by the camera radius (§3.2).
  EXPECT_GE(closest, bound.radius + kCameraRadius - 1e-3f);
  // Bad spheres through the sphere overload name the occluder.
  try {
    m->setOccluders(std::vector<camctl::Sphere>{{{1, 1, 1}, 1.0f}, {{0, 0, 0}, -1.0f}});
    ADD_FAILURE() << "a negative radius was taken";
  } catch (const camctl::Error& e) {
    EXPECT_NE(std::string(e.what()).find("occluder 1"), std::string::npos) << e.what();
  }
  EXPECT_EQ(m->getOccluders().size(), 1u) << "a failed call keeps the occluders";
}
