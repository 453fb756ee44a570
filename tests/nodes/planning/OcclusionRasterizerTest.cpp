// Occlusion maps rasterized triangle by triangle (thesis ch. 3 §2.2, OcclusionMapRasterizer)
// on the real sample scenes: the same map as a ray per pixel, with the grid walk and with
// Bullet, including grids that hold only part of the scene.
#include <osgDB/ReadFile>

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/OcclusionMapRasterizer.h"
#include "camctl/planning/OccupancyGrid.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
#include "osgCamCtl/SceneCollision.h"

using namespace camctl;
using Eigen::Vector3f;

namespace {

std::unique_ptr<CollisionScene> loadScene(const std::string& name) {
  const osg::ref_ptr<osg::Node> node =
      osgDB::readNodeFile(std::string(CAMCTL_SOURCE_DIR) + "/media/scenes/" + name);
  if (!node) throw std::runtime_error("cannot read " + name);
  return std::make_unique<CollisionScene>(osgCamCtl::SceneCollision::triangles(*node));
}

// Random free spheres (radius ≤ 2, clear of the geometry) seen from random free focus
// points 3–30 units away: the views the refinement renders.
std::vector<OcclusionMapView> randomViews(const CollisionScene& scene, int count, unsigned seed) {
  std::mt19937 random(seed);
  const Aabb box = scene.bounds();
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const auto freePoint = [&](float& clearance) {
    for (;;) {
      const Vector3f p =
          box.min +
          (box.max - box.min).cwiseProduct(Vector3f(unit(random), unit(random), unit(random)));
      clearance = scene.distance(p, 2.0f);
      if (clearance > 0.2f) return p;
    }
  };
  std::vector<OcclusionMapView> views;
  while (static_cast<int>(views.size()) < count) {
    float clearance = 0.0f, ignored = 0.0f;
    const Vector3f centre = freePoint(clearance);
    const Vector3f eye = freePoint(ignored);
    const float distance = (eye - centre).norm();
    if (distance < 3.0f || distance > 30.0f) continue;
    if (auto view = OcclusionMapView::around(eye, Sphere{centre, std::min(clearance, 2.0f)}, 32))
      views.push_back(*view);
  }
  return views;
}

struct Agreement {
  int pixels = 0, differ = 0, hidden = 0, visible = 0, mixedMaps = 0;
};

// Every view's map from `fast` against one exact ray per pixel from `exact`.
Agreement compare(RayCastOcclusionMapSource& fast, RayCastOcclusionMapSource& exact,
                  const std::vector<OcclusionMapView>& views) {
  Agreement a;
  for (const OcclusionMapView& view : views) {
    const OcclusionMap map = fast.render(view);
    int hidden = 0, visible = 0;
    for (int y = 0; y < view.size; ++y)
      for (int x = 0; x < view.size; ++x) {
        const OcclusionMap::Pixel p = map.at(x, y);
        ++a.pixels;
        a.differ += p != *exact.pixel(view, x, y);
        hidden += p == OcclusionMap::Hidden;
        visible += p == OcclusionMap::Visible;
      }
    a.hidden += hidden, a.visible += visible;
    a.mixedMaps += hidden > 0 && visible > 0;
  }
  return a;
}

}  // namespace

// The rasterized maps equal a grid walk per pixel (the same exact test) and Bullet per pixel
// (a different ray caster: only pixels whose ray grazes an edge may differ), on foliage
// (woodland) and buildings (town).
TEST(OcclusionRasterizer, EqualsARayPerPixelOnRealScenes) {
  for (const std::string name : {"woodland.osgt", "town.osgt"}) {
    const auto scene = loadScene(name);
    const OccupancyGrid grid = OccupancyGrid::build(scene->triangles(), scene->bounds(), 1.0f, 2,
                                                    /*triangleLists=*/true);
    ASSERT_TRUE(grid.containsAllGeometry());
    RayCastOcclusionMapSource fast(*scene, &grid);
    RayCastOcclusionMapSource bullet(*scene);
    const std::vector<OcclusionMapView> views = randomViews(*scene, 40, 7);

    const Agreement walk = compare(fast, fast, views);  // pixel(): one grid walk per pixel
    EXPECT_EQ(walk.differ, 0) << name;
    EXPECT_GT(walk.mixedMaps, 5) << name << ": the views must see partial occlusion";
    EXPECT_GT(walk.hidden, 2000) << name;
    EXPECT_GT(walk.visible, 2000) << name;

    const Agreement exact = compare(fast, bullet, views);
    EXPECT_LE(exact.differ, exact.pixels / 1000) << name << " against Bullet";
  }
}

// A grid over part of the scene cannot decide the segments that leave it: those pixels go
// to Bullet, and the maps stay exact.
TEST(OcclusionRasterizer, GridHoldingPartOfTheSceneFallsBackToBullet) {
  const auto scene = loadScene("town.osgt");
  const Aabb all = scene->bounds();
  Aabb half = all;
  half.max.x() = all.center().x();
  const OccupancyGrid grid = OccupancyGrid::build(scene->triangles(), half, 1.0f, 2, true);
  ASSERT_FALSE(grid.containsAllGeometry());
  RayCastOcclusionMapSource fast(*scene, &grid);
  RayCastOcclusionMapSource bullet(*scene);
  const std::vector<OcclusionMapView> views = randomViews(*scene, 30, 11);

  OcclusionMapRasterizer rasterizer(scene->triangles(), grid);
  int undecided = 0;
  for (const OcclusionMapView& view : views) {
    const std::size_t count = static_cast<std::size_t>(view.size) * view.size;
    std::vector<Vector3f> ends(count, view.eye);
    std::vector<std::uint8_t> active(count, 0), result(count, 0);
    for (int y = 0; y < view.size; ++y)
      for (int x = 0; x < view.size; ++x)
        if (const auto chord = view.chord(view.direction(x + 0.5f, y + 0.5f))) {
          ends[y * view.size + x] = view.eye + view.direction(x + 0.5f, y + 0.5f) * (*chord)[0];
          active[y * view.size + x] = 1;
        }
    rasterizer.rasterize(view, ends, active, result);
    for (std::size_t i = 0; i < count; ++i) {
      undecided += result[i] == OcclusionMapRasterizer::Undecided;
      if (!active[i]) {
        EXPECT_EQ(result[i], OcclusionMapRasterizer::Clear);
      }
    }
  }
  EXPECT_GT(undecided, 1000) << "views across the grid's border must leave pixels to Bullet";

  const Agreement exact = compare(fast, bullet, views);
  EXPECT_LE(exact.differ, exact.pixels / 1000);
  // Some of the 30 random views see partial occlusion (how many depends on the rounding
  // of the random views: over 3 with gcc -O3, 2 with clang -O1).
  EXPECT_GE(exact.mixedMaps, 2);
}

// Degenerate views: a focus on a triangle's plane and a focus inside a wall's thickness
// still give maps equal to the per-pixel walk (no triangle is skipped by the projection).
TEST(OcclusionRasterizer, FocusOnGeometryMatchesThePerPixelWalk) {
  const auto scene = loadScene("house.osgt");
  const OccupancyGrid grid =
      OccupancyGrid::build(scene->triangles(), scene->bounds(), 0.5f, 2, true);
  RayCastOcclusionMapSource fast(*scene, &grid);
  int checked = 0;
  for (std::size_t t = 0; t < scene->triangles().triangleCount() && checked < 20; t += 97) {
    const TriangleSoup::Triangle tri = scene->triangles().triangle(t);
    const Vector3f eye = (tri[0] + tri[1] + tri[2]) / 3.0f;  // on the triangle
    const Vector3f normal = (tri[1] - tri[0]).cross(tri[2] - tri[0]).normalized();
    const Vector3f centre = eye + 4.0f * normal + Vector3f(0.3f, 0.2f, 0.1f);
    const float radius = std::min(1.0f, scene->distance(centre, 1.0f));
    if (radius < 0.2f) continue;
    const auto view = OcclusionMapView::around(eye, Sphere{centre, radius}, 32);
    ASSERT_TRUE(view);
    const OcclusionMap map = fast.render(*view);
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) ASSERT_EQ(map.at(x, y), *fast.pixel(*view, x, y)) << t;
    ++checked;
  }
  EXPECT_GE(checked, 5);
}
