// camctl::Occluder (thesis ch. 3 §3.2): Bullet shapes at a world pose, their bounding
// spheres (what the roadmap side of §3.2 uses) and the exact segment test (what the
// occlusion maps use, "Extended Path Smoothing", Fig. 12).
#include "camctl/planning/Occluder.h"

#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "OccluderScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/Shapes.h"

using namespace camctl;
using camctl::test::translation;
using camctl::test::uBlock;
using Eigen::Vector3f;

namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

Eigen::Isometry3f rotationZ(float degrees, const Vector3f& t = Vector3f::Zero()) {
  Eigen::Isometry3f p = translation(t);
  p.rotate(Eigen::AngleAxisf(degrees * 3.14159265f / 180.0f, Vector3f::UnitZ()));
  return p;
}

// The bounding sphere holds p (with a rounding tolerance).
void expectInside(const Sphere& s, const Vector3f& p) {
  EXPECT_LE((p - s.center).norm(), s.radius * (1.0f + 1e-5f) + 1e-5f) << p.transpose();
}

}  // namespace

TEST(Occluder, SphereIsItsOwnBoundAndExact) {
  const Occluder ball = Occluder::sphere({1, 2, 3}, 0.5f);
  EXPECT_EQ(ball.kind(), Occluder::Kind::Sphere);
  EXPECT_EQ(ball.boundingSphere(), (Sphere{{1, 2, 3}, 0.5f}));
  EXPECT_EQ(ball.collisionShape()->getShapeType(), SPHERE_SHAPE_PROXYTYPE);
  EXPECT_TRUE(ball.blocks({-5, 2, 3}, {5, 2, 3}));          // through the centre
  EXPECT_TRUE(ball.blocks({-5, 2.49f, 3}, {5, 2.49f, 3}));  // grazing inside
  EXPECT_FALSE(ball.blocks({-5, 2.51f, 3}, {5, 2.51f, 3}));
  EXPECT_FALSE(ball.blocks({-5, 2, 3}, {0.45f, 2, 3}));  // ends short of it
  EXPECT_TRUE(ball.blocks({1, 2, 3}, {9, 9, 9}));        // starts inside
  EXPECT_TRUE(ball.blocks({1.1f, 2, 3}, {1.1f, 2, 3}));  // a point inside
  // Moving it moves the bound and the test.
  Occluder moved = ball;
  moved.setPosition({10, 0, 0});
  EXPECT_EQ(moved.boundingSphere(), (Sphere{{10, 0, 0}, 0.5f}));
  EXPECT_FALSE(moved.blocks({-5, 2, 3}, {5, 2, 3}));
  EXPECT_TRUE(moved.blocks({10, -5, 0}, {10, 5, 0}));
  EXPECT_EQ(Occluder::sphere(Sphere{{1, 2, 3}, 0.5f}).boundingSphere(), ball.boundingSphere());
}

TEST(Occluder, RotatedBoxIsExactWhereItsBoundIsNot) {
  // Half extents (1, 0.2, 0.2) turned 90° about z: x ∈ [-0.2, 0.2], y ∈ [-1, 1] around (5, 0, 0).
  const Occluder box = Occluder::box({1, 0.2f, 0.2f}, rotationZ(90, {5, 0, 0}));
  EXPECT_EQ(box.kind(), Occluder::Kind::Box);
  EXPECT_EQ(box.collisionShape()->getShapeType(), BOX_SHAPE_PROXYTYPE);
  const Sphere bound = box.boundingSphere();
  EXPECT_LT((bound.center - Vector3f(5, 0, 0)).norm(), 1e-5f);
  EXPECT_NEAR(bound.radius, Vector3f(1, 0.2f, 0.2f).norm(), 1e-5f);
  for (float x : {-0.2f, 0.2f})
    for (float y : {-1.0f, 1.0f})
      for (float z : {-0.2f, 0.2f}) expectInside(bound, Vector3f(5 + x, y, z));
  EXPECT_TRUE(box.blocks({0, 0.9f, 0}, {10, 0.9f, 0}));     // along x through its long side
  EXPECT_FALSE(box.blocks({0, 1.05f, 0}, {10, 1.05f, 0}));  // just past its end
  // Along z at (5.5, 0.5): outside the box, inside its bounding sphere.
  const Vector3f a(5.5f, 0.5f, -3), b(5.5f, 0.5f, 3);
  EXPECT_FALSE(box.blocks(a, b));
  EXPECT_TRUE(Occluder::sphere(bound).blocks(a, b));
  EXPECT_TRUE(box.blocks({5.1f, 0.5f, 0.1f}, {9, 9, 9}));  // starts inside
  // Bullet's box is the same box (its margin lies inside the half extents).
  const auto* bullet = static_cast<const btBoxShape*>(box.collisionShape().get());
  EXPECT_NEAR(bullet->getHalfExtentsWithMargin().x(), 1.0f, 1e-6f);
  EXPECT_NEAR(bullet->getHalfExtentsWithMargin().y(), 0.2f, 1e-6f);
  // A thin box keeps a margin that fits inside it.
  const Occluder thin = Occluder::box({1, 1, 0.01f});
  const auto* thinBullet = static_cast<const btBoxShape*>(thin.collisionShape().get());
  EXPECT_LE(thinBullet->getMargin(), 0.005f + 1e-7f);
  EXPECT_NEAR(thinBullet->getHalfExtentsWithMargin().z(), 0.01f, 1e-6f);
}

TEST(Occluder, SegmentThroughTheGapOfAUPassesItsBoundWouldBlock) {
  // Thesis Fig. 12: the exact U shape lets the view through its opening.
  const Occluder u = uBlock(translation({5, 0, 0}));
  EXPECT_EQ(u.kind(), Occluder::Kind::Compound);
  const Sphere bound = u.boundingSphere();
  // The bound holds every corner of the three boxes.
  for (float x : {4.9f, 5.1f})
    for (float y : {-1.2f, -0.3f, 0.3f, 1.2f})
      for (float z : {-1.2f, 1.2f}) expectInside(bound, Vector3f(x, y, z));
  const Vector3f a(0, 0, 0.5f), b(10, 0, 0.5f);  // along x through the gap
  EXPECT_FALSE(u.blocks(a, b));
  EXPECT_TRUE(Occluder::sphere(bound).blocks(a, b));
  EXPECT_TRUE(u.blocks({0, 0.75f, 0.5f}, {10, 0.75f, 0.5f}));  // through an arm
  EXPECT_TRUE(u.blocks({0, 0, -1}, {10, 0, -1}));              // through the base
  EXPECT_FALSE(u.blocks({0, 0, 1.3f}, {10, 0, 1.3f}));         // above the arms
  EXPECT_TRUE(u.blocks({5, 0.75f, 0}, {5, 0.75f, 0.5f}));      // inside an arm
  EXPECT_FALSE(u.blocks({5, 0, 0}, {5, 0, 1}));                // inside the gap
  // Turned on its side (90° about x: the opening faces -y) and moved, it stays exact.
  Eigen::Isometry3f side = translation({0, 0, 10});
  side.rotate(Eigen::AngleAxisf(3.14159265f / 2.0f, Vector3f::UnitX()));
  const Occluder turned = uBlock(side);
  EXPECT_FALSE(turned.blocks({-5, -0.5f, 10}, {5, -0.5f, 10}));  // through the turned gap
  EXPECT_TRUE(turned.blocks({-5, 0, 10.75f}, {5, 0, 10.75f}));   // through a turned arm
  EXPECT_TRUE(turned.blocks({-5, 1, 10}, {5, 1, 10}));           // through the turned base
  // Its parts and its Bullet shape.
  const std::vector<Occluder> parts = u.children();
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0].kind(), Occluder::Kind::Box);
  EXPECT_LT((parts[1].pose().translation() - Vector3f(0, 0.75f, 0)).norm(), 1e-6f);
  ASSERT_EQ(u.collisionShape()->getShapeType(), COMPOUND_SHAPE_PROXYTYPE);
  const auto* compound = static_cast<const btCompoundShape*>(u.collisionShape().get());
  EXPECT_EQ(compound->getNumChildShapes(), 3);
  EXPECT_EQ(compound->getChildShape(0), parts[0].collisionShape().get());
}

TEST(Occluder, MeshOwnsItsTrianglesAndIsExact) {
  TriangleSoup cube;
  addBox(cube, {-1, -1, -1}, {1, 1, 1});
  const Occluder mesh = Occluder::mesh(std::move(cube), rotationZ(45, {5, 0, 0}));
  EXPECT_EQ(mesh.kind(), Occluder::Kind::Mesh);
  EXPECT_EQ(mesh.collisionShape()->getShapeType(), TRIANGLE_MESH_SHAPE_PROXYTYPE);
  EXPECT_LT((mesh.boundingSphere().center - Vector3f(5, 0, 0)).norm(), 1e-5f);
  EXPECT_NEAR(mesh.boundingSphere().radius, std::sqrt(3.0f), 1e-5f);
  EXPECT_TRUE(mesh.blocks({0, 0, 0}, {10, 0, 0}));
  // Turned 45°: its corner reaches y = √2 at x = 5; beside it (y = 1.3 at x = 4) is free.
  EXPECT_TRUE(mesh.blocks({5, -3, 0}, {5, 3, 0}));
  EXPECT_TRUE(mesh.blocks({0, 1.3f, 0}, {10, 1.3f, 0}));
  EXPECT_FALSE(mesh.blocks({4, -3, 0}, {4, -1.5f, 0}));
  EXPECT_FALSE(mesh.blocks({3.4f, -3, 0}, {3.4f, 3, 0}));
  EXPECT_FALSE(mesh.blocks({0, 0, 1.2f}, {10, 0, 1.2f}));
  // A copy shares the triangles and outlives the original.
  Occluder copy = mesh;
  { const Occluder gone = std::move(mesh); }
  copy.setPose(translation({0, 0, 20}));
  EXPECT_TRUE(copy.blocks({-5, 0, 20}, {5, 0, 20}));
  // A mesh inside a compound, beside a box.
  const Occluder parts[] = {copy, Occluder::box({0.5f, 0.5f, 0.5f}, translation({0, 0, 25}))};
  const Occluder both = Occluder::compound(parts);
  EXPECT_TRUE(both.blocks({-5, 0, 20}, {5, 0, 20}));
  EXPECT_TRUE(both.blocks({-5, 0, 25}, {5, 0, 25}));
  EXPECT_FALSE(both.blocks({-5, 0, 23}, {5, 0, 23}));
  expectInside(both.boundingSphere(), {1, 1, 19});
  expectInside(both.boundingSphere(), {0.5f, 0.5f, 25.5f});
}

TEST(Occluder, AnyBulletShape) {
  // A capsule along y: radius 0.5, 2 between the cap centres.
  const auto capsule = std::make_shared<const btCapsuleShape>(0.5f, 2.0f);
  const Occluder o = Occluder::shape(capsule, translation({0, 0, 5}));
  EXPECT_EQ(o.kind(), Occluder::Kind::Shape);
  EXPECT_EQ(o.collisionShape().get(), capsule.get());
  expectInside(o.boundingSphere(), {0, 1.5f, 5});
  expectInside(o.boundingSphere(), {0.5f, -1, 5.5f});
  EXPECT_TRUE(o.blocks({-3, 1.2f, 5}, {3, 1.2f, 5}));   // through the upper cap
  EXPECT_FALSE(o.blocks({-3, 1.6f, 5}, {3, 1.6f, 5}));  // above it
  EXPECT_FALSE(o.blocks({0.6f, 0, 2}, {0.6f, 0, 8}));   // beside the cylinder
  EXPECT_TRUE(o.blocks({0, 0.2f, 5}, {0, 0.3f, 5}));    // inside (convex)
}

TEST(Occluder, BoundingSpheresInOrder) {
  const Occluder list[] = {Occluder::sphere({1, 0, 0}, 1), Occluder::box({1, 1, 1})};
  const std::vector<Sphere> spheres = boundingSpheres(list);
  ASSERT_EQ(spheres.size(), 2u);
  EXPECT_EQ(spheres[0], list[0].boundingSphere());
  EXPECT_EQ(spheres[1], list[1].boundingSphere());
}

TEST(Occluder, BadInputThrowsNamingIt) {
  const auto throwsWith = [](auto&& make, const std::string& words) {
    try {
      make();
      ADD_FAILURE() << "no error, expected one about " << words;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  throwsWith([] { Occluder::sphere({kNan, 0, 0}, 1); }, "sphere: the centre");
  throwsWith([] { Occluder::sphere({0, 0, 0}, 0); }, "sphere: the radius");
  throwsWith([] { Occluder::sphere({0, 0, 0}, -1); }, "sphere: the radius");
  throwsWith([] { Occluder::sphere({0, 0, 0}, kInf); }, "sphere: the radius");
  throwsWith([] { Occluder::box({1, 0, 1}); }, "box: the half extents");
  throwsWith([] { Occluder::box({1, -1, 1}); }, "box: the half extents");
  throwsWith([] { Occluder::box({1, kNan, 1}); }, "box: the half extents");
  throwsWith(
      [] {
        Occluder::box({1, 1, 1}, translation({kInf, 0, 0}));
      },
      "box: the pose is not finite");
  Eigen::Isometry3f scaled = Eigen::Isometry3f::Identity();
  scaled.linear() *= 2.0f;
  throwsWith([&] { Occluder::box({1, 1, 1}, scaled); }, "box: the pose is not a rigid motion");
  Eigen::Isometry3f mirrored = Eigen::Isometry3f::Identity();
  mirrored.linear()(2, 2) = -1.0f;
  throwsWith([&] { Occluder::box({1, 1, 1}, mirrored); }, "not a rigid motion");
  throwsWith([] { Occluder::compound({}); }, "compound: no children");
  const Occluder one[] = {Occluder::box({1, 1, 1})};
  throwsWith([&] { Occluder::compound(one, scaled); }, "compound: the pose");
  throwsWith([] { Occluder::mesh(TriangleSoup{}); }, "mesh: no triangles");
  TriangleSoup degenerate;
  degenerate.addTriangle({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  degenerate.addTriangle({kNan, 0, 0}, {1, 0, 0}, {0, 1, 0});
  throwsWith([&] { Occluder::mesh(degenerate); }, "mesh: no triangles");
  TriangleSoup cube;
  addBox(cube, {0, 0, 0}, {1, 1, 1});
  throwsWith([&] { Occluder::mesh(cube, translation({0, kNan, 0})); }, "mesh: the pose");
  throwsWith([] { Occluder::shape(nullptr); }, "shape: the collision shape is null");
  throwsWith(
      [] {
        Occluder::shape(std::make_shared<const btSphereShape>(1.0f), translation({kNan, 0, 0}));
      },
      "shape: the pose");
  Occluder ball = Occluder::sphere({0, 0, 0}, 1);
  throwsWith([&] { ball.setPose(translation({0, 0, kInf})); }, "pose: the pose is not finite");
  throwsWith([&] { ball.setPose(scaled); }, "not a rigid motion");
  throwsWith([&] { ball.setPosition({kNan, 0, 0}); }, "position");
  // A failed move leaves the occluder where it was.
  EXPECT_EQ(ball.boundingSphere(), (Sphere{{0, 0, 0}, 1.0f}));
}
