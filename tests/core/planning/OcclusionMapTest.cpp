// Occlusion maps (thesis ch. 3 §2.2): the view tight around a sphere, ray-cast maps
// against analytic occluders, and the refiner's use of them (straight visible stretches,
// searches cached across the shrinking's re-runs).
#include "camctl/planning/OcclusionMap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>
#include <vector>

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

namespace {

// Maps of random hidden and visible rectangles inside the sphere's disc, to check the
// pixel A* against a plain Dijkstra search.
class RectangleMaps : public OcclusionMapSource {
 public:
  explicit RectangleMaps(unsigned seed) : _seed(seed) {}
  OcclusionMap render(const OcclusionMapView& view) override {
    OcclusionMap map(view);
    const int n = view.size;
    std::vector<OcclusionMap::Pixel> pattern(static_cast<std::size_t>(n) * n,
                                             OcclusionMap::Visible);
    unsigned state = _seed;
    const auto next = [&state](int bound) {
      state = state * 1664525u + 1013904223u;
      return static_cast<int>((state >> 8) % static_cast<unsigned>(bound));
    };
    for (int r = 0; r < 12; ++r) {
      const int x0 = next(n), y0 = next(n), w = 1 + next(n / 2), h = 1 + next(n / 2);
      const OcclusionMap::Pixel value = r % 3 == 2 ? OcclusionMap::Visible : OcclusionMap::Hidden;
      for (int y = y0; y < std::min(n, y0 + h); ++y)
        for (int x = x0; x < std::min(n, x0 + w); ++x) pattern[y * n + x] = value;
    }
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        map.set(x, y,
                view.chord(view.direction(x + 0.5f, y + 0.5f)) ? pattern[y * n + x]
                                                               : OcclusionMap::Outside);
    return map;
  }

 private:
  unsigned _seed;
};

// The cost of a pixel path (ch. 3 §2.2): length · (1 + α₂(1 − ū)), α₂ = 4n², ends outside
// the sphere counting as hidden. Infinity where the path leaves the map's usable pixels.
double pixelPathCost(const OcclusionMap& map, const std::vector<int>& path) {
  const int n = map.size();
  const double alpha = 4.0 * n * n;
  const auto visible = [&](std::size_t k) {
    return map.at(path[k] % n, path[k] / n) == OcclusionMap::Visible ? 1.0 : 0.0;
  };
  double cost = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const int dx = std::abs(path[k + 1] % n - path[k] % n);
    const int dy = std::abs(path[k + 1] / n - path[k] / n);
    if (dx > 1 || dy > 1 || dx + dy == 0) return std::numeric_limits<double>::infinity();
    if (k + 1 < path.size() - 1 &&
        map.at(path[k + 1] % n, path[k + 1] / n) == OcclusionMap::Outside)
      return std::numeric_limits<double>::infinity();
    const double u = 0.5 * (visible(k) + visible(k + 1));
    cost += (dx + dy == 2 ? std::sqrt(2.0) : 1.0) * (1.0 + alpha * (1.0 - u));
  }
  return cost;
}

// Plain Dijkstra over the same graph: the minimum cost from `from` to `to`.
double dijkstraCost(const OcclusionMap& map, int from, int to) {
  const int n = map.size();
  const double alpha = 4.0 * n * n;
  const auto state = [&](int id) {
    const OcclusionMap::Pixel p = map.at(id % n, id / n);
    if (p == OcclusionMap::Outside) return id == from || id == to ? 1 : 0;
    return p == OcclusionMap::Visible ? 2 : 1;
  };
  std::vector<double> cost(static_cast<std::size_t>(n) * n,
                           std::numeric_limits<double>::infinity());
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>>
      open;
  cost[from] = 0.0;
  open.emplace(0.0, from);
  while (!open.empty()) {
    const auto [c, id] = open.top();
    open.pop();
    if (c > cost[id]) continue;
    if (id == to) return c;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = id % n + dx, y = id / n + dy;
        if ((dx == 0 && dy == 0) || x < 0 || y < 0 || x >= n || y >= n) continue;
        const int next = y * n + x;
        if (state(next) == 0) continue;
        const double u = 0.5 * ((state(id) == 2 ? 1.0 : 0.0) + (state(next) == 2 ? 1.0 : 0.0));
        const double candidate =
            c + (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0) * (1.0 + alpha * (1.0 - u));
        if (candidate < cost[next]) {
          cost[next] = candidate;
          open.emplace(candidate, next);
        }
      }
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace

// The pixel A* (with its hidden-cost heuristic) finds minimum-cost paths: the same cost as
// a plain Dijkstra search on random maps, between random pixels, outside ones included.
TEST(PathRefiner, PixelSearchFindsMinimumCostPaths) {
  const Roadmap spheres{std::vector<Sphere>{Sphere{{10, 0, 0}, 2.0f}}};
  const std::vector<float> visibility{0.5f};
  int searched = 0, hiddenDetours = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    RectangleMaps source(seed);
    PathRefiner refiner(spheres, visibility, source, Vector3f::Zero(), 32, 0.15f);
    const OcclusionMap* map = refiner.map(0);
    ASSERT_TRUE(map);
    unsigned state = seed * 7919u;
    for (int pair = 0; pair < 20; ++pair) {
      state = state * 1664525u + 1013904223u;
      const int from = static_cast<int>((state >> 8) % 1024u);
      state = state * 1664525u + 1013904223u;
      const int to = static_cast<int>((state >> 8) % 1024u);
      if (from == to) continue;
      const std::vector<int> path = refiner.pixelPath(0, from, to);
      const double expected = dijkstraCost(*map, from, to);
      if (!std::isfinite(expected)) {
        EXPECT_TRUE(path.empty()) << seed << ": " << from << " → " << to;
        continue;
      }
      ASSERT_GE(path.size(), 2u);
      EXPECT_EQ(path.front(), from);
      EXPECT_EQ(path.back(), to);
      const double cost = pixelPathCost(*map, path);
      EXPECT_NEAR(cost, expected, 1e-9 * expected) << seed << ": " << from << " → " << to;
      ++searched;
      hiddenDetours += expected > 4.0 * 32 * 32 ? 1 : 0;
    }
  }
  EXPECT_GE(searched, 150);
  EXPECT_GE(hiddenDetours, 50) << "the maps must make the searches pay hidden cost";
  // Bad pixel indices give no path.
  RectangleMaps source(1);
  PathRefiner refiner(spheres, visibility, source, Vector3f::Zero(), 32, 0.15f);
  EXPECT_TRUE(refiner.pixelPath(0, -1, 5).empty());
  EXPECT_TRUE(refiner.pixelPath(0, 5, 1024).empty());
}
