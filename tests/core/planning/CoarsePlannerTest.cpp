// The coarse A* (thesis ch. 3 §2.2) against a plain Dijkstra search over the same graph,
// on random roadmaps and random visibility rows, and its heuristic (CostToGoBound) against
// the exact costs: admissible and consistent on every edge.
#include "camctl/planning/CoarsePlanner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <queue>
#include <random>

#include "camctl/planning/CostToGoBound.h"

using namespace camctl;
using Eigen::Vector3f;

namespace {

// A cloud of overlapping spheres (one connected part or several).
std::shared_ptr<const Roadmap> randomRoadmap(std::mt19937& random, int count) {
  std::uniform_real_distribution<float> coord(0.0f, 20.0f), size(1.0f, 3.0f);
  std::vector<Sphere> spheres;
  for (int i = 0; i < count; ++i)
    spheres.push_back({{coord(random), coord(random), coord(random) * 0.3f}, size(random)});
  return std::make_shared<Roadmap>(std::move(spheres));
}

// Visibility like a focus's: 1 near a random point, falling to 0 farther away, with a
// random share of spheres hidden outright (walls).
std::vector<float> randomRow(std::mt19937& random, const Roadmap& roadmap) {
  std::uniform_real_distribution<float> coord(0.0f, 20.0f), unit(0.0f, 1.0f);
  const Vector3f focus(coord(random), coord(random), coord(random) * 0.3f);
  const float reach = 3.0f + 8.0f * unit(random);
  std::vector<float> u;
  for (const Sphere& s : roadmap.spheres()) {
    const float d = (s.center - focus).norm();
    u.push_back(unit(random) < 0.2f ? 0.0f : std::clamp(1.5f - d / reach, 0.0f, 1.0f));
  }
  return u;
}

// The exact minimum eq. 1 (+ eq. 8) cost from `from` to every node and to `to` (last
// entry), by Dijkstra over the planner's free roadmap.
struct Exact {
  std::vector<double> toEnd;  // cost-to-go per node (Dijkstra from the end; costs are symmetric)
  double cost = std::numeric_limits<double>::infinity();
};

double edgeCost(const CoarsePlanner& planner, std::span<const float> u, const Vector3f& a,
                const Vector3f& b, std::uint32_t sphere) {
  double c = (b - a).norm() * (1.0 + planner.alpha() * (1.0 - u[sphere]));
  for (const PlanningPenalty& p : planner.settings().penalties)
    c += std::pow(static_cast<double>(planner.alpha()), p.priority) * (b - a).norm() *
         p.cost(a, b, sphere);
  return c;
}

Exact dijkstra(const CoarsePlanner& planner, std::span<const float> u, const LocatedPoint& start,
               const LocatedPoint& end) {
  const Roadmap& free = planner.freeRoadmap();
  const std::size_t n = free.nodeCount();
  Exact exact;
  exact.toEnd.assign(n, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (const PointConnection& c : free.connect(end.position))
    if (planner.usable(c.sphere)) {
      const double cost =
          edgeCost(planner, u, free.portals()[c.node].center, end.position, c.sphere);
      if (cost < exact.toEnd[c.node]) open.push({exact.toEnd[c.node] = cost, c.node});
    }
  std::vector<bool> done(n, false);
  while (!open.empty()) {
    const auto [d, node] = open.top();
    open.pop();
    if (done[node]) continue;
    done[node] = true;
    for (const RoadmapEdge& e : free.edgesFrom(node)) {
      if (!planner.usable(e.sphere)) continue;
      const double cost = d + edgeCost(planner, u, free.portals()[e.to].center,
                                       free.portals()[node].center, e.sphere);
      if (cost < exact.toEnd[e.to]) open.push({exact.toEnd[e.to] = cost, e.to});
    }
  }
  for (const PointConnection& c : free.connect(start.position))
    if (planner.usable(c.sphere))
      exact.cost = std::min(exact.cost, edgeCost(planner, u, start.position,
                                                 free.portals()[c.node].center, c.sphere) +
                                            exact.toEnd[c.node]);
  for (const std::uint32_t s : free.containingSpheres(start.position))
    if (planner.usable(s) && free.spheres()[s].contains(end.position))
      exact.cost = std::min(exact.cost, edgeCost(planner, u, start.position, end.position, s));
  return exact;
}

struct Case {
  const char* name;
  float alpha;
  float cameraRadius;
  bool penalty;
};

}  // namespace

// The planner's cost is the minimum over all paths (A* with CostToGoBound and the pruning
// of uniform costs loses nothing), for automatic, fixed and zero α, with the camera
// radius, and with an eq. 8 penalty (which turns the uniform-cost pruning off).
TEST(CoarsePlanner, SearchFindsTheMinimumCostOfADijkstraSearch) {
  const Case cases[] = {{"automatic α", -1.0f, 0.0f, false},
                        {"α = 5", 5.0f, 0.0f, false},
                        {"α = 0", 0.0f, 0.0f, false},
                        {"camera radius", -1.0f, 0.5f, false},
                        {"height band", 3.0f, 0.0f, true}};
  std::mt19937 random(11);
  std::uniform_real_distribution<float> coord(0.0f, 20.0f);
  int complete = 0, partial = 0;
  for (const Case& c : cases)
    for (int map = 0; map < 4; ++map) {
      const auto roadmap = randomRoadmap(random, 120 + 60 * map);
      PlannerSettings settings;
      settings.alpha = c.alpha;
      settings.cameraRadius = c.cameraRadius;
      if (c.penalty) settings.penalties.push_back(PlanningPenalty::heightBand(1.0f, 3.0f, 2.0f));
      const CoarsePlanner planner(roadmap, settings);
      for (int query = 0; query < 12; ++query) {
        const std::vector<float> u = randomRow(random, *roadmap);
        const LocatedPoint start =
            planner.locate({coord(random), coord(random), coord(random) * 0.3f}, "start");
        const LocatedPoint end =
            planner.locate({coord(random), coord(random), coord(random) * 0.3f}, "end");
        const CoarsePath path = planner.search(start, end, u);
        const Exact exact = dijkstra(planner, u, start, end);
        SCOPED_TRACE(testing::Message() << c.name << ", map " << map << ", query " << query);
        if (!std::isfinite(exact.cost)) {
          EXPECT_EQ(path.status, PlanStatus::Partial);
          ++partial;
          continue;
        }
        ++complete;
        ASSERT_EQ(path.status, PlanStatus::Complete);
        EXPECT_NEAR(path.cost, exact.cost, 1e-9 * exact.cost + 1e-9);
        // The path's own cost, edge by edge, is the one reported.
        double sum = 0.0;
        for (std::size_t i = 0; i + 1 < path.points.size(); ++i)
          sum += edgeCost(planner, u, path.points[i].position, path.points[i + 1].position,
                          path.points[i].sphere);
        EXPECT_NEAR(sum, path.cost, 1e-6 * path.cost + 1e-6);
        EXPECT_LE(path.expandedNodes, roadmap->nodeCount() + 2);
      }
    }
  EXPECT_GT(complete, 150);  // the comparison ran on most queries
  EXPECT_GT(partial, 0);     // and unreachable ends were met too
}

// h(x) ≤ the exact cost-to-go at every node (admissible) and h(a) ≤ C(a, b) + h(b) along
// every edge (consistent), on rows with every kind of visibility.
TEST(CoarsePlanner, CostToGoBoundIsAdmissibleAndConsistent) {
  std::mt19937 random(3);
  std::uniform_real_distribution<float> coord(0.0f, 20.0f);
  int checked = 0;
  for (int map = 0; map < 6; ++map) {
    const auto roadmap = randomRoadmap(random, 200);
    const CoarsePlanner planner(roadmap, PlannerSettings{});
    const Roadmap& free = planner.freeRoadmap();
    for (int query = 0; query < 6; ++query) {
      const std::vector<float> u = randomRow(random, *roadmap);
      const LocatedPoint start = planner.locate({coord(random), coord(random), 2}, "start");
      const LocatedPoint end = planner.locate({coord(random), coord(random), 2}, "end");
      std::vector<bool> usable(free.sphereCount());
      for (std::uint32_t s = 0; s < free.sphereCount(); ++s) usable[s] = planner.usable(s);
      const CostToGoBound h(free.spheres(), u, usable, planner.alpha(), end.position);
      EXPECT_NEAR(h(end.position), 0.0, 1e-9);
      const Exact exact = dijkstra(planner, u, start, end);
      for (std::uint32_t node = 0; node < free.nodeCount(); ++node) {
        const Vector3f a = free.portals()[node].center;
        if (std::isfinite(exact.toEnd[node])) {
          EXPECT_LE(h(a), exact.toEnd[node] * (1 + 1e-6) + 1e-6) << "node " << node;
        }
        for (const RoadmapEdge& e : free.edgesFrom(node)) {
          const Vector3f b = free.portals()[e.to].center;
          EXPECT_LE(h(a), edgeCost(planner, u, a, b, e.sphere) + h(b) + 1e-6 * h(a) + 1e-6);
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

// The corridor search (PlannerSettings::corridorFrom): complete wherever the exact search
// is, never cheaper than it, close to it on average, and with fewer nodes closed; with a
// penalty it is not used (the exact cost), and an unreachable end gives the exact search's
// partial path.
TEST(CoarsePlanner, CorridorSearchIsNearTheExactSearch) {
  std::mt19937 random(17);
  std::uniform_real_distribution<float> coord(0.0f, 20.0f);
  PlannerSettings exactSettings, corridorSettings;
  exactSettings.corridorFrom = 0;
  corridorSettings.corridorFrom = 1;
  double excess = 0.0;
  std::size_t exactClosed = 0, corridorClosed = 0;
  int complete = 0;
  for (int map = 0; map < 4; ++map) {
    const auto roadmap = randomRoadmap(random, 400);
    const CoarsePlanner exact(roadmap, exactSettings), corridor(roadmap, corridorSettings);
    for (int query = 0; query < 15; ++query) {
      const std::vector<float> u = randomRow(random, *roadmap);
      const Vector3f a(coord(random), coord(random), 2), b(coord(random), coord(random), 2);
      const CoarsePath best = exact.search(exact.locate(a, "start"), exact.locate(b, "end"), u);
      const CoarsePath near =
          corridor.search(corridor.locate(a, "start"), corridor.locate(b, "end"), u);
      SCOPED_TRACE(testing::Message() << "map " << map << ", query " << query);
      ASSERT_EQ(near.status, best.status);
      if (best.status != PlanStatus::Complete) {
        EXPECT_EQ(near.cost, best.cost);
        continue;
      }
      ++complete;
      EXPECT_GE(near.cost, best.cost * (1 - 1e-9));
      excess += near.cost / best.cost - 1.0;
      exactClosed += best.expandedNodes;
      corridorClosed += near.expandedNodes;
      // Each segment lies in its sphere.
      for (std::size_t i = 0; i + 1 < near.points.size(); ++i) {
        const Sphere& s = corridor.freeRoadmap().spheres()[near.points[i].sphere];
        EXPECT_TRUE(s.contains(near.points[i].position));
        EXPECT_TRUE(s.contains(near.points[i + 1].position));
      }
    }
  }
  ASSERT_GT(complete, 30);
  EXPECT_LT(excess / complete, 0.05);
  EXPECT_LT(corridorClosed, exactClosed);

  // A penalty: the exact search's cost.
  const auto roadmap = randomRoadmap(random, 400);
  exactSettings.penalties.push_back(PlanningPenalty::heightBand(1.0f, 3.0f, 2.0f));
  corridorSettings.penalties = exactSettings.penalties;
  const CoarsePlanner exact(roadmap, exactSettings), corridor(roadmap, corridorSettings);
  const std::vector<float> u = randomRow(random, *roadmap);
  const Vector3f a(2, 2, 2), b(18, 18, 2);
  EXPECT_EQ(corridor.search(corridor.locate(a, "start"), corridor.locate(b, "end"), u).cost,
            exact.search(exact.locate(a, "start"), exact.locate(b, "end"), u).cost);
}
