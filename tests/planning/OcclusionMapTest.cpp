// Occlusion maps (thesis ch. 3 §2.2): the view tight around a sphere, and ray-cast maps
// against analytic occluders.
#include "camctl/planning/OcclusionMap.h"

#include <gtest/gtest.h>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/geometry/Shapes.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"

using namespace camctl;
using Eigen::Vector3f;

TEST(OcclusionMap, ViewIsTightAroundTheSphere) {
  const Sphere sphere{{10, 0, 0}, 2.0f};
  const auto view = OcclusionMapView::around(Vector3f::Zero(), sphere, 32);
  ASSERT_TRUE(view);
  const Eigen::Vector2f c = view->project(sphere.center);
  EXPECT_NEAR(c.x(), 16.0f, 1e-4f);
  EXPECT_NEAR(c.y(), 16.0f, 1e-4f);
  // Silhouette points (tangent rays) land on the border of the map.
  const float d = 10.0f, r = 2.0f;
  const float t = std::sqrt(d * d - r * r);
  const Vector3f tangentPoint = Vector3f(t * t / d, t * r / d, 0);  // on the tangent cone
  const Eigen::Vector2f e = view->project(tangentPoint);
  EXPECT_NEAR((e - Eigen::Vector2f(16, 16)).norm(), 16.0f, 1e-2f);
  // A ray through the centre crosses the sphere over its diameter.
  const auto chord = view->chord(view->direction(16, 16));
  ASSERT_TRUE(chord);
  EXPECT_NEAR((*chord)[0], 8.0f, 1e-4f);
  EXPECT_NEAR((*chord)[1], 12.0f, 1e-4f);
  EXPECT_FALSE(view->chord(view->direction(0.5f, 0.5f))) << "corner rays miss the sphere";
  EXPECT_FALSE(OcclusionMapView::around(Vector3f(10, 1, 0), sphere, 32)) << "eye inside";
}

TEST(OcclusionMap, RayCastMapSeesAroundAHalfWall) {
  // A wall in the plane x = 5 covering y < 0 hides the lower half of the sphere.
  TriangleSoup soup;
  addQuad(soup, {5, -10, 0}, {0, 10, 0}, {0, 0, 10});
  const CollisionScene scene(std::move(soup));
  RayCastOcclusionMapSource source(scene);
  const auto view = OcclusionMapView::around(Vector3f::Zero(), Sphere{{10, 0, 0}, 2.0f}, 32);
  ASSERT_TRUE(view);
  const OcclusionMap map = source.render(*view);
  source.setBlockSize(1);
  EXPECT_EQ(source.render(*view).pixels(), map.pixels()) << "adaptive = every pixel here";
  int hidden = 0, visible = 0, outside = 0, wrong = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const Vector3f d = view->direction(x + 0.5f, y + 0.5f);
      const OcclusionMap::Pixel p = map.at(x, y);
      if (!view->chord(d)) {
        outside += p == OcclusionMap::Outside;
        wrong += p != OcclusionMap::Outside;
        continue;
      }
      const bool expectHidden = d.y() < 0.0f;
      hidden += p == OcclusionMap::Hidden;
      visible += p == OcclusionMap::Visible;
      wrong += (p == OcclusionMap::Hidden) != expectHidden;
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(hidden, 300);
  EXPECT_GT(visible, 300);
  EXPECT_GT(outside, 100);
}
