// Occlusion maps with the exact occluder shapes (thesis ch. 3 §3.2 "Extended Path
// Smoothing", Fig. 12): the ray-cast maps see the focus through the opening of a U-shaped
// block where its bounding sphere hides everything, and the DynamicPlanner's planning thread
// hands the shapes to its (real, ray-cast) map source before each search.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "OccluderScenes.h"
#include "PlanningScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/geometry/Shapes.h"
#include "camctl/planning/DynamicPlanner.h"
#include "camctl/planning/OccupancyGrid.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
#include "camctl/planning/RoadmapBuilder.h"

using namespace camctl;
using camctl::test::translation;
using camctl::test::uBlock;
using Eigen::Vector3f;
using namespace std::chrono_literals;

namespace {

// An empty closed room around the focus (0, 0, 0), the U at x = 5 and the sphere at x = 10.
const CollisionScene& openRoom() {
  static const CollisionScene scene([] {
    TriangleSoup soup;
    addBox(soup, {-4, -6, -6}, {16, 6, 6});
    return soup;
  }());
  return scene;
}

struct Counts {
  int visible = 0, hidden = 0, outside = 0;
};

Counts count(const OcclusionMap& map) {
  Counts c;
  for (std::uint8_t p : map.pixels()) {
    c.visible += p == OcclusionMap::Visible;
    c.hidden += p == OcclusionMap::Hidden;
    c.outside += p == OcclusionMap::Outside;
  }
  return c;
}

// Checks the map of the sphere at (10, 0, 0) behind the U at (5, 0, 0), pixel by pixel from
// where the pixel's ray crosses the U's plane: Visible through the opening, Hidden behind
// the arms and the base.
void expectSeenThroughTheGap(const OcclusionMap& map) {
  const OcclusionMapView& view = map.view();
  int gap = 0, arms = 0;
  for (int y = 0; y < view.size; ++y)
    for (int x = 0; x < view.size; ++x) {
      if (map.at(x, y) == OcclusionMap::Outside) continue;
      const Vector3f d = view.direction(x + 0.5f, y + 0.5f);
      const Vector3f p = d * (5.0f / d.x());  // on the U's plane
      if (std::abs(p.y()) < 0.2f && p.z() > -0.7f) {
        EXPECT_EQ(map.at(x, y), OcclusionMap::Visible) << "gap pixel " << x << " " << y;
        ++gap;
      } else if ((std::abs(p.y()) > 0.4f && std::abs(p.y()) < 1.1f && std::abs(p.z()) < 1.1f) ||
                 (std::abs(p.y()) < 1.1f && p.z() < -0.9f && p.z() > -1.1f)) {
        EXPECT_EQ(map.at(x, y), OcclusionMap::Hidden) << "arm pixel " << x << " " << y;
        ++arms;
      }
    }
  EXPECT_GT(gap, 20);
  EXPECT_GT(arms, 100);
}

}  // namespace

TEST(OccluderMaps, RayCastMapSeesThroughTheGapOfAUBlock) {
  RayCastOcclusionMapSource source(openRoom());
  source.setBlockSize(1);  // every pixel exactly
  const auto view = OcclusionMapView::around({0, 0, 0}, Sphere{{10, 0, 0}, 1.5f}, 32);
  ASSERT_TRUE(view);
  const Counts open = count(source.render(*view));
  EXPECT_EQ(open.hidden, 0);
  EXPECT_GT(open.visible, 500);

  const Occluder u = uBlock(translation({5, 0, 0}));
  source.setOccluders(std::span<const Occluder>(&u, 1));
  const OcclusionMap exact = source.render(*view);
  expectSeenThroughTheGap(exact);
  const Counts through = count(exact);
  EXPECT_EQ(through.outside, open.outside);
  EXPECT_GT(through.visible, 20);
  EXPECT_GT(through.hidden, through.visible);
  // Single pixels agree with the map.
  for (int y = 0; y < 32; y += 3)
    for (int x = 0; x < 32; x += 3) EXPECT_EQ(source.pixel(*view, x, y).value(), exact.at(x, y));

  // The bounding sphere (what the shapes were before, and what §3.2's edge tests use)
  // hides the whole sphere.
  const Occluder bound = Occluder::sphere(u.boundingSphere());
  source.setOccluders(std::span<const Occluder>(&bound, 1));
  const Counts covered = count(source.render(*view));
  EXPECT_EQ(covered.visible, 0);
  EXPECT_EQ(covered.hidden, open.visible);

  // Turned a quarter about the view axis, the opening faces sideways: the gap runs along y.
  Eigen::Isometry3f turned = translation({5, 0, 0});
  turned.rotate(Eigen::AngleAxisf(3.14159265f / 2.0f, Vector3f::UnitX()));
  const Occluder sideways = uBlock(turned);
  source.setOccluders(std::span<const Occluder>(&sideways, 1));
  const OcclusionMap side = source.render(*view);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      if (side.at(x, y) == OcclusionMap::Outside) continue;
      const Vector3f d = view->direction(x + 0.5f, y + 0.5f);
      const Vector3f p = d * (5.0f / d.x());
      if (std::abs(p.z()) < 0.2f && p.y() < 0.7f) {
        EXPECT_EQ(side.at(x, y), OcclusionMap::Visible);
      }
      if (std::abs(p.z()) > 0.4f && std::abs(p.z()) < 1.1f && std::abs(p.y()) < 1.1f) {
        EXPECT_EQ(side.at(x, y), OcclusionMap::Hidden);
      }
    }
  // Cleared: open again.
  source.setOccluders({});
  EXPECT_EQ(count(source.render(*view)).hidden, 0);
}

TEST(OccluderMaps, GridSourceSeesExactShapesToo) {
  // With an occupancy grid holding triangle lists (the fast path of the planner's maps).
  const CollisionScene& scene = openRoom();
  const OccupancyGrid grid = OccupancyGrid::build(scene.triangles(), scene.bounds(), 0.5f, 1, true);
  RayCastOcclusionMapSource source(scene, &grid);
  const auto view = OcclusionMapView::around({0, 0, 0}, Sphere{{10, 0, 0}, 1.5f}, 32);
  ASSERT_TRUE(view);
  const Occluder u = uBlock(translation({5, 0, 0}));
  source.setOccluders(std::span<const Occluder>(&u, 1));
  expectSeenThroughTheGap(source.render(*view));
}

namespace {

// A real ray-cast source that records the occluders it is handed (and on which thread) and
// the maps it renders.
class RecordingSource : public RayCastOcclusionMapSource {
 public:
  using RayCastOcclusionMapSource::RayCastOcclusionMapSource;
  struct Handoff {
    std::vector<Occluder> occluders;
    std::thread::id thread;
  };
  OcclusionMap render(const OcclusionMapView& view) override {
    OcclusionMap map = RayCastOcclusionMapSource::render(view);
    std::lock_guard lock(_mutex);
    _maps.push_back(map);
    return map;
  }
  void setOccluders(std::span<const Occluder> occluders) override {
    RayCastOcclusionMapSource::setOccluders(occluders);
    std::lock_guard lock(_mutex);
    _handoffs.push_back({{occluders.begin(), occluders.end()}, std::this_thread::get_id()});
  }
  std::vector<Handoff> handoffs() const {
    std::lock_guard lock(_mutex);
    return _handoffs;
  }
  std::vector<OcclusionMap> maps() const {
    std::lock_guard lock(_mutex);
    return _maps;
  }

 private:
  mutable std::mutex _mutex;
  std::vector<Handoff> _handoffs;
  std::vector<OcclusionMap> _maps;
};

struct Hall {
  CollisionScene scene{test::dividedHall()};
  std::shared_ptr<const Roadmap> roadmap;
  Hall() {
    RoadmapSettings s;
    s.cellSize = 0.5f;
    s.minRadius = 0.2f;
    s.maxRadius = 2.0f;
    s.visibilityRays = 32;
    roadmap = std::make_shared<Roadmap>(RoadmapBuilder(scene, s).build());
  }
};

Hall& hall() {
  static Hall h;
  return h;
}

}  // namespace

TEST(OccluderMaps, DynamicPlannerHandsTheShapesToItsMapSource) {
  // The divided hall: the focus south-west of the wall at (3, 4, 2) sees the north side
  // west of x ≈ 9 only; the camera flies north of the wall from (2, 10) to (22, 10) through
  // the spheres of partial visibility there, whose maps the refinement renders. The U stands
  // 2.5 from the focus, its opening toward them.
  Hall& h = hall();
  RecordingSource source(h.scene);
  PlannerSettings settings;
  settings.alpha = 0.0f;  // the straight way; the maps still refine it
  DynamicPlanner::Settings dynamic;
  dynamic.maxSpeed = 5.0f;
  DynamicPlanner planner(h.roadmap, settings, &source, dynamic);
  const Vector3f focus(3, 4, 2);
  const Vector3f toward = (Vector3f(8.5f, 10, 2) - focus).normalized();
  Eigen::Isometry3f pose = translation(focus + 2.5f * toward);
  pose.rotate(Eigen::AngleAxisf(std::atan2(toward.y(), toward.x()), Vector3f::UnitZ()));
  const Occluder u = uBlock(pose);
  planner.setOccluders(std::vector<Occluder>{u});
  planner.start({2, 10, 2}, {22, 10, 2}, focus);
  ASSERT_TRUE(planner.waitForPlans(1, 30s));
  EXPECT_TRUE(planner.status().error.empty()) << planner.status().error;

  // Handed over on the planning thread, before the maps.
  const std::vector<RecordingSource::Handoff> handoffs = source.handoffs();
  ASSERT_GE(handoffs.size(), 1u);
  EXPECT_NE(handoffs[0].thread, std::this_thread::get_id());
  ASSERT_EQ(handoffs[0].occluders.size(), 1u);
  EXPECT_EQ(handoffs[0].occluders[0].kind(), Occluder::Kind::Compound);
  EXPECT_TRUE(handoffs[0].occluders[0].pose().isApprox(pose));
  const std::vector<OcclusionMap> maps = source.maps();
  ASSERT_GE(maps.size(), 1u) << "the refinement rendered no map";

  // Every map the planner got is the exact-shape map; some see the focus through the
  // opening where the U's bounding sphere hides it.
  RayCastOcclusionMapSource exact(h.scene), sphere(h.scene);
  exact.setOccluders(std::span<const Occluder>(&u, 1));
  const Occluder bound = Occluder::sphere(u.boundingSphere());
  sphere.setOccluders(std::span<const Occluder>(&bound, 1));
  int throughTheGap = 0;
  for (const OcclusionMap& map : maps) {
    EXPECT_EQ(exact.render(map.view()).pixels(), map.pixels());
    const OcclusionMap covered = sphere.render(map.view());
    for (std::size_t i = 0; i < map.pixels().size(); ++i)
      throughTheGap +=
          map.pixels()[i] == OcclusionMap::Visible && covered.pixels()[i] == OcclusionMap::Hidden;
  }
  EXPECT_GT(throughTheGap, 50) << maps.size() << " maps";

  // Moved, then removed: each next search hands the latest shapes over.
  const Eigen::Isometry3f away = translation({12, 2, 2});
  Occluder moved = u;
  moved.setPose(away);
  const std::size_t plans = planner.status().plans;
  planner.setOccluders(std::vector<Occluder>{moved});
  ASSERT_TRUE(planner.waitForPlans(plans + 1, 30s));
  std::vector<RecordingSource::Handoff> later = source.handoffs();
  ASSERT_EQ(later.back().occluders.size(), 1u);
  EXPECT_TRUE(later.back().occluders[0].pose().isApprox(away));
  // (A new start: the camera stands still, so the path just planned is still pending.)
  planner.setOccluders(std::vector<Occluder>());
  planner.start({2, 10, 2}, {22, 10, 2}, focus);
  ASSERT_TRUE(planner.waitForPlans(plans + 2, 30s));
  EXPECT_TRUE(source.handoffs().back().occluders.empty());
}

TEST(OccluderMaps, DynamicPlannerSphereOverloadAndBadInput) {
  Hall& h = hall();
  RecordingSource source(h.scene);
  DynamicPlanner planner(h.roadmap, PlannerSettings{}, &source, DynamicPlanner::Settings{});
  // Spheres become sphere occluders.
  planner.setOccluders({Sphere{{12, 4, 2}, 1.0f}});
  planner.start({2, 4, 2}, {22, 4, 2}, {12, 10, 2});
  ASSERT_TRUE(planner.waitForPlans(1, 30s));
  const auto handoffs = source.handoffs();
  ASSERT_FALSE(handoffs.empty());
  ASSERT_EQ(handoffs.back().occluders.size(), 1u);
  EXPECT_EQ(handoffs.back().occluders[0].kind(), Occluder::Kind::Sphere);
  EXPECT_EQ(handoffs.back().occluders[0].boundingSphere(), (Sphere{{12, 4, 2}, 1.0f}));
  // Bad spheres throw before anything changes.
  EXPECT_THROW(planner.setOccluders({Sphere{{12, 4, 2}, 0.0f}}), Error);
  EXPECT_THROW(planner.setOccluders({Sphere{{12, 4, 2}, -1.0f}}), Error);
  EXPECT_THROW(
      planner.setOccluders({Sphere{{std::numeric_limits<float>::quiet_NaN(), 4, 2}, 1.0f}}), Error);
}
