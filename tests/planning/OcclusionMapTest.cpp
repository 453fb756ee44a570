// Occlusion maps (thesis ch. 3 §2.2): the view tight around a sphere, ray-cast maps
// against analytic occluders, and the refiner's use of them (straight visible stretches,
// searches cached across the shrinking's re-runs).
#include "camctl/planning/OcclusionMap.h"

#include <gtest/gtest.h>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/geometry/Shapes.h"
#include "camctl/planning/PathRefiner.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
#include "camctl/planning/Roadmap.h"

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

namespace {

// A whole scene of the half wall above, for the refiner tests.
struct HalfWall {
  CollisionScene scene{[] {
    TriangleSoup soup;
    addQuad(soup, {5, -10, 0}, {0, 10, 0}, {0, 0, 10});
    return soup;
  }()};
  Roadmap spheres{std::vector<Sphere>{Sphere{{10, 0, 0}, 2.0f}}};
  std::vector<float> visibility{0.5f};  // partial: the refiner works here
};

// A source that renders whole maps only (like a GPU renderer).
class WholeMaps : public OcclusionMapSource {
 public:
  explicit WholeMaps(OcclusionMapSource& inner) : _inner(inner) {}
  OcclusionMap render(const OcclusionMapView& view) override { return _inner.render(view); }

 private:
  OcclusionMapSource& _inner;
};

PathPoint pointAt(const Vector3f& p, PathPoint::Kind kind, std::uint32_t sphere) {
  PathPoint point;
  point.position = p;
  point.kind = kind;
  point.sphere = sphere;
  return point;
}

}  // namespace

TEST(OcclusionMap, RayCastPixelsAreTheExactMap) {
  HalfWall w;
  RayCastOcclusionMapSource source(w.scene);
  source.setBlockSize(1);
  const auto view = OcclusionMapView::around(Vector3f::Zero(), w.spheres.spheres()[0], 32);
  ASSERT_TRUE(view);
  const OcclusionMap map = source.render(*view);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      ASSERT_EQ(source.pixel(*view, x, y), map.at(x, y)) << x << "," << y;
  WholeMaps whole(source);
  EXPECT_FALSE(whole.pixel(*view, 3, 3)) << "whole-map sources classify no single pixels";
}

TEST(PathRefiner, VisibleStraightStretchNeedsNoMap) {
  HalfWall w;
  RayCastOcclusionMapSource rays(w.scene);
  WholeMaps whole(rays);
  // Both ends in the visible (y > 0) half: the straight line sees the focus all along.
  const std::vector<PathPoint> anchors{
      pointAt({10, 1.0f, -1.2f}, PathPoint::Kind::Start, 0),
      pointAt({10, 1.0f, 1.2f}, PathPoint::Kind::End, PathPoint::kNone)};
  for (OcclusionMapSource* source :
       {static_cast<OcclusionMapSource*>(&rays), static_cast<OcclusionMapSource*>(&whole)}) {
    PathRefiner refiner(w.spheres, w.visibility, *source, Vector3f::Zero(), 32, 0.15f);
    const std::vector<PathPoint> out = refiner.refine(anchors);
    ASSERT_EQ(out.size(), 2u) << "kept straight";
    EXPECT_EQ(refiner.statistics().straightStretches, 1u);
    EXPECT_EQ(refiner.statistics().mapSearches, 0u);
    // Single rays along the line for the ray caster; the whole map for the other.
    EXPECT_EQ(refiner.statistics().occlusionMaps, source == &rays ? 0u : 1u);
  }
}

TEST(PathRefiner, HiddenStretchIsSearchedOnceAndGetsBorderPoints) {
  HalfWall w;
  RayCastOcclusionMapSource rays(w.scene);
  // From the visible half into the hidden one: a border point where the 2D path changes.
  const std::vector<PathPoint> anchors{
      pointAt({10, 1.2f, 0.3f}, PathPoint::Kind::Start, 0),
      pointAt({10, -1.2f, -0.3f}, PathPoint::Kind::End, PathPoint::kNone)};
  PathRefiner refiner(w.spheres, w.visibility, rays, Vector3f::Zero(), 32, 0.15f);
  const std::vector<PathPoint> out = refiner.refine(anchors);
  ASSERT_GE(out.size(), 3u);
  EXPECT_EQ(refiner.statistics().straightStretches, 0u);
  EXPECT_EQ(refiner.statistics().occlusionMaps, 1u);
  EXPECT_EQ(refiner.statistics().mapSearches, 1u);
  EXPECT_GE(refiner.statistics().borderPoints, 1u);
  bool border = false;
  for (const PathPoint& p : out) {
    EXPECT_LE((p.position - w.spheres.spheres()[0].center).norm(), 2.0f + 1e-4f);
    border |= p.kind == PathPoint::Kind::Border;
  }
  EXPECT_TRUE(border);
  // The shrinking re-runs the refinement (§2.3): same ends, same pixels, no new search.
  EXPECT_EQ(refiner.refine(anchors).size(), out.size());
  EXPECT_EQ(refiner.statistics().mapSearches, 1u);
  EXPECT_EQ(refiner.statistics().occlusionMaps, 1u);
}
