// Transitions on real scenes loaded through osgDB (the sample town, an OpenArena level):
// the route the thesis predicts (ch. 3 §4.1, Fig. 15 top: without a height constraint the
// camera flies over the roofs to where it sees the well) and the guarantees of §2.3 for
// random start/end/focus triples, checked against the Bullet scene.
#include <osgDB/ReadFile>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <random>

#include "RequiredTestData.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/PlanningPenalty.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
#include "camctl/planning/RoadmapBuilder.h"
#include "camctl/planning/TransitionPlanner.h"
#include "osgCamCtl/SceneCollision.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

using namespace camctl;
using Eigen::Vector3f;

namespace {

struct World {
  std::unique_ptr<CollisionScene> scene;
  std::shared_ptr<const Roadmap> roadmap;
  OccupancyGrid grid;
  std::unique_ptr<RayCastOcclusionMapSource> maps;

  World(TriangleSoup soup, const RoadmapSettings& settings)
      : scene(std::make_unique<CollisionScene>(std::move(soup))) {
    const RoadmapBuilder builder(*scene, settings);
    roadmap = std::make_shared<Roadmap>(builder.build());
    grid = builder.visibilityGrid();
    maps = std::make_unique<RayCastOcclusionMapSource>(*scene, &grid);
  }
};

World& town() {
  static World world = [] {
    const osg::ref_ptr<osg::Node> node =
        osgDB::readNodeFile(std::string(CAMCTL_SOURCE_DIR) + "/media/scenes/town.osgt");
    if (!node) throw std::runtime_error("cannot read town.osgt");
    // The south-west quarter with the square: blocks are 16 m, streets 5 m, alleys 2.5 m.
    const RoadmapSettings settings{.cellSize = 1.5f,
                                   .minRadius = 0.5f,
                                   .maxRadius = 6.0f,
                                   .bounds = Aabb{{-42, -42, 0}, {6, 6, 33}},
                                   .visibilityRays = 16,
                                   .earlyOutRays = 8,
                                   .visibilityDistance = 0.6f};
    return World(osgCamCtl::SceneCollision::triangles(*node), settings);
  }();
  return world;
}

float maxHeight(const TransitionPath& path) {
  float z = -1e9f;
  for (const PathSample& s : path.samples(0.25f)) z = std::max(z, s.position.z());
  return z;
}

void expectGuarantees(const TransitionPlanner& planner, const CollisionScene& scene,
                      const TransitionPlan& plan, float cameraRadius) {
  ASSERT_FALSE(plan.path.empty());
  for (const PathSample& s : plan.path.samples(0.1f)) {
    ASSERT_TRUE(planner.inside(s.position)) << s.position.transpose();
    ASSERT_GE(scene.distance(s.position, 2 * cameraRadius), cameraRadius - 1e-4f)
        << s.position.transpose();
  }
  const auto& pieces = plan.path.pieces();
  for (std::size_t i = 0; i + 1 < pieces.size(); ++i) {
    const Vector3f a = pieces[i].derivative(1.0f), b = pieces[i + 1].derivative(0.0f);
    ASSERT_GT(a.norm() * b.norm(), 0.0f) << "kink at join " << i;
    EXPECT_GT(a.normalized().dot(b.normalized()), 1.0f - 1e-4f) << "join " << i;
  }
}

// Random free points of the roadmap (inside usable spheres).
std::vector<Vector3f> randomPoints(const CoarsePlanner& planner, int count, unsigned seed) {
  std::mt19937 random(seed);
  const Roadmap& free = planner.freeRoadmap();
  std::uniform_int_distribution<std::uint32_t> pick(
      0, static_cast<std::uint32_t>(free.sphereCount() - 1));
  std::vector<Vector3f> points;
  while (static_cast<int>(points.size()) < count) {
    const std::uint32_t s = pick(random);
    if (planner.usable(s)) points.push_back(free.spheres()[s].center);
  }
  return points;
}

}  // namespace

TEST(TownTransitions, VisibilityFirstFliesOverTheRoofsShortestWalksTheStreets) {
  World& w = town();
  // From a street crossing in the south-west to the square, looking at the well (0, 0).
  const Vector3f start(-31.5f, -31.5f, 2.0f), end(-5.0f, -5.0f, 2.5f), well(0, 0, 1.0f);
  ASSERT_TRUE(w.scene->anyHit(start, well)) << "the well is hidden from the start";
  PlannerSettings settings;
  settings.cameraRadius = 0.2f;
  const TransitionPlanner visible(w.roadmap, settings, w.maps.get());
  const TransitionPlan over = visible.plan({start, end, well});
  ASSERT_EQ(over.status, PlanStatus::Complete);
  expectGuarantees(visible, *w.scene, over, settings.cameraRadius);
  EXPECT_GT(maxHeight(over.path), 12.0f) << "over the roofs";

  settings.alpha = 0.0f;
  const TransitionPlanner shortest(w.roadmap, settings, nullptr);
  const TransitionPlan streets = shortest.plan({start, end, well});
  ASSERT_EQ(streets.status, PlanStatus::Complete);
  expectGuarantees(shortest, *w.scene, streets, settings.cameraRadius);
  EXPECT_LT(maxHeight(streets.path), 6.0f) << "through streets and alleys";
  EXPECT_LT(streets.path.length(), over.path.length());
}

TEST(TownTransitions, HeightBandKeepsTheVisibleRouteInTheStreets) {
  // Fig. 15 bottom / eq. 8: with a height constraint the camera follows the streets and
  // alleys to the well instead of the roofs, still preferring visibility there.
  World& w = town();
  const Vector3f start(-31.5f, -31.5f, 2.0f), end(-5.0f, -5.0f, 2.5f), well(0, 0, 1.0f);
  PlannerSettings settings;
  settings.cameraRadius = 0.2f;
  settings.penalties.push_back(PlanningPenalty::heightBand(0.0f, 4.0f, 2.0f));
  const TransitionPlanner low(w.roadmap, settings, w.maps.get());
  const TransitionPlan plan = low.plan({start, end, well});
  ASSERT_EQ(plan.status, PlanStatus::Complete);
  expectGuarantees(low, *w.scene, plan, settings.cameraRadius);
  EXPECT_LT(maxHeight(plan.path), 7.0f);

  settings.penalties.clear();
  settings.alpha = 0.0f;
  const TransitionPlanner shortest(w.roadmap, settings, nullptr);
  const TransitionPlan streets = shortest.plan({start, end, well});
  const auto visibleShare = [&](const TransitionPath& path) {
    const auto samples = path.samples(0.25f);
    int visible = 0;
    for (const PathSample& s : samples) visible += !w.scene->anyHit(s.position, well);
    return static_cast<double>(visible) / samples.size();
  };
  EXPECT_GE(visibleShare(plan.path), visibleShare(streets.path));
}

TEST(TownTransitions, RandomTransitionsKeepTheGuarantees) {
  World& w = town();
  PlannerSettings settings;
  settings.cameraRadius = 0.2f;
  const TransitionPlanner planner(w.roadmap, settings, w.maps.get());
  const auto points = randomPoints(planner.coarsePlanner(), 30, 11);
  for (int i = 0; i + 2 < 30; i += 3) {
    const TransitionPlan plan = planner.plan({points[i], points[i + 1], points[i + 2]});
    expectGuarantees(planner, *w.scene, plan, settings.cameraRadius);
  }
}

TEST(OpenArenaTransitions, RandomTransitionsKeepTheGuarantees) {
  // Only the package's absence may skip (in an optional-data build); any error of the
  // loader with the data present fails the test.
  const std::filesystem::path data = osgCamCtl::OpenArenaLevel::defaultDataDir();
  CAMCTL_REQUIRE_TEST_DATA(std::filesystem::is_directory(data),
                           "the OpenArena data folder " << data,
                           "install the Debian packages openarena-data and openarena-081-maps "
                           "(scripts/install-deps.sh) or set CAMCTL_OPENARENA_DIR");
  const osg::ref_ptr<osg::Node> level = osgCamCtl::OpenArenaLevel().load("oa_dm1");
  const RoadmapSettings settings{.cellSize = 1.25f,
                                 .minRadius = 0.4f,
                                 .maxRadius = 3.0f,
                                 .visibilityRays = 8,
                                 .earlyOutRays = 4};
  World w(osgCamCtl::SceneCollision::triangles(*level), settings);
  PlannerSettings planning;
  planning.cameraRadius = 0.15f;
  const TransitionPlanner planner(w.roadmap, planning, w.maps.get());
  const auto points = randomPoints(planner.coarsePlanner(), 30, 5);
  int complete = 0;
  for (int i = 0; i + 2 < 30; i += 3) {
    const TransitionPlan plan = planner.plan({points[i], points[i + 1], points[i + 2]});
    complete += plan.status == PlanStatus::Complete;
    expectGuarantees(planner, *w.scene, plan, planning.cameraRadius);
  }
  EXPECT_GT(complete, 0);
}
