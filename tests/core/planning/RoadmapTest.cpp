#include "camctl/planning/Roadmap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>

#include "PlanningScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/RoadmapBuilder.h"

using camctl::Portal;
using camctl::Roadmap;
using camctl::Sphere;
using Eigen::Vector3f;

TEST(Roadmap, PortalOfTwoSpheresIsTheExactOverlapCircle) {
  // Radii 2 and 3 at distance 4: the plane lies s = (16 + 4 - 9) / 8 = 1.375 from the
  // first centre, circle radius sqrt(4 - 1.375²).
  const Roadmap roadmap({Sphere{{1, 2, 3}, 2.0f}, Sphere{{1, 6, 3}, 3.0f}});
  ASSERT_EQ(roadmap.nodeCount(), 1u);
  const Portal& p = roadmap.portals()[0];
  EXPECT_TRUE(p.center.isApprox(Vector3f(1, 2 + 1.375f, 3)));
  EXPECT_TRUE(p.normal.isApprox(Vector3f(0, 1, 0)));
  EXPECT_NEAR(p.radius, std::sqrt(4.0f - 1.375f * 1.375f), 1e-6);
  EXPECT_EQ(p.spheres[0], 0u);
  EXPECT_EQ(p.spheres[1], 1u);
  // Every point of the circle lies on both spheres.
  const Vector3f u(1, 0, 0), v(0, 0, 1);
  for (int k = 0; k < 8; ++k) {
    const float a = static_cast<float>(k) * 0.785f;
    const Vector3f q = p.center + p.radius * (std::cos(a) * u + std::sin(a) * v);
    EXPECT_NEAR((q - Vector3f(1, 2, 3)).norm(), 2.0f, 1e-5);
    EXPECT_NEAR((q - Vector3f(1, 6, 3)).norm(), 3.0f, 1e-5);
  }
}

TEST(Roadmap, NoPortalForApartTouchingOrNestedSpheres) {
  EXPECT_EQ(Roadmap({Sphere{{0, 0, 0}, 1}, Sphere{{3, 0, 0}, 1}}).nodeCount(), 0u);
  EXPECT_EQ(Roadmap({Sphere{{0, 0, 0}, 1}, Sphere{{2, 0, 0}, 1}}).nodeCount(), 0u);
  EXPECT_EQ(Roadmap({Sphere{{0, 0, 0}, 3}, Sphere{{1, 0, 0}, 1}}).nodeCount(), 0u);
  EXPECT_THROW(Roadmap({Sphere{{0, 0, 0}, 0}}), camctl::Error);
  EXPECT_THROW(Roadmap({Sphere{{NAN, 0, 0}, 1}}), camctl::Error);
}

TEST(Roadmap, GraphConnectsEveryPortalOfASphere) {
  // A chain of four spheres along x plus one overlapping the second and third.
  const Roadmap roadmap({Sphere{{0, 0, 0}, 1.0f}, Sphere{{1.5f, 0, 0}, 1.0f},
                         Sphere{{3, 0, 0}, 1.0f}, Sphere{{4.5f, 0, 0}, 1.0f},
                         Sphere{{2.25f, 0.8f, 0}, 0.8f}});
  // Portals: (0,1) (1,2) (1,4) (2,3) (2,4).
  ASSERT_EQ(roadmap.nodeCount(), 5u);
  EXPECT_EQ(roadmap.portalsOf(1).size(), 3u);
  EXPECT_EQ(roadmap.portalsOf(4).size(), 2u);
  // Sphere k with n_k portals gives n_k (n_k - 1) / 2 edges: 0 + 3 + 3 + 0 + 1.
  EXPECT_EQ(roadmap.edgeCount(), 7u);
  std::size_t directed = 0;
  for (std::uint32_t node = 0; node < roadmap.nodeCount(); ++node)
    for (const camctl::RoadmapEdge& e : roadmap.edgesFrom(node)) {
      ++directed;
      const Sphere& s = roadmap.spheres()[e.sphere];
      // Both ends lie in the edge's sphere (so the whole edge does: spheres are convex).
      EXPECT_TRUE(s.contains(roadmap.portals()[e.from].center));
      EXPECT_TRUE(s.contains(roadmap.portals()[e.to].center));
      EXPECT_NEAR(e.length,
                  (roadmap.portals()[e.from].center - roadmap.portals()[e.to].center).norm(), 1e-6);
    }
  EXPECT_EQ(directed, 2 * roadmap.edgeCount());
}

TEST(Roadmap, PointLookupMatchesBruteForce) {
  std::mt19937 random(5);
  std::uniform_real_distribution<float> coord(0.0f, 20.0f), size(0.2f, 3.0f);
  std::vector<Sphere> spheres;
  for (int i = 0; i < 300; ++i)
    spheres.push_back({{coord(random), coord(random), coord(random)}, size(random)});
  const Roadmap roadmap(spheres);
  for (int i = 0; i < 5000; ++i) {
    const Vector3f p(coord(random), coord(random), coord(random));
    std::vector<std::uint32_t> expected;
    for (std::uint32_t s = 0; s < spheres.size(); ++s)
      if (spheres[s].contains(p)) expected.push_back(s);
    EXPECT_EQ(roadmap.containingSpheres(p), expected);
    const auto best = roadmap.sphereAt(p);
    EXPECT_EQ(best.has_value(), !expected.empty());
  }
  EXPECT_TRUE(roadmap.containingSpheres({-50, 0, 0}).empty());
  EXPECT_TRUE(roadmap.connect({-50, 0, 0}).empty());
}

// A corridor: the graph joins one end to the other, and start/end points join it
// through the portals of their spheres.
TEST(Roadmap, CorridorGraphIsConnectedEndToEnd) {
  const camctl::CollisionScene scene(camctl::test::corridor());
  camctl::RoadmapSettings settings;
  settings.cellSize = 0.25f;
  settings.maxRadius = 0.9f;
  settings.visibilityRays = 8;
  settings.earlyOutRays = 0;
  settings.visibilityDistance = 0.25f;
  const Roadmap roadmap = camctl::RoadmapBuilder(scene, settings).build();
  ASSERT_GT(roadmap.nodeCount(), 10u);

  const Vector3f start(0.5f, 1.0f, 1.0f), end(23.5f, 1.0f, 1.0f);
  const auto from = roadmap.connect(start);
  const auto to = roadmap.connect(end);
  ASSERT_FALSE(from.empty());
  ASSERT_FALSE(to.empty());
  for (const auto& c : from) {
    EXPECT_TRUE(roadmap.spheres()[c.sphere].contains(start));
    EXPECT_TRUE(roadmap.spheres()[c.sphere].contains(roadmap.portals()[c.node].center));
  }
  std::vector<bool> reached(roadmap.nodeCount(), false);
  std::queue<std::uint32_t> open;
  for (const auto& c : from)
    if (!reached[c.node]) reached[c.node] = true, open.push(c.node);
  while (!open.empty()) {
    const std::uint32_t node = open.front();
    open.pop();
    roadmap.forEachEdge(node, [&](const camctl::RoadmapEdge& e) {
      if (!reached[e.to]) reached[e.to] = true, open.push(e.to);
    });
  }
  bool arrived = false;
  for (const auto& c : to) arrived = arrived || reached[c.node];
  EXPECT_TRUE(arrived);
  // Every edge stays in free space: its sphere does not touch the walls.
  for (const Sphere& s : roadmap.spheres()) EXPECT_FALSE(scene.sphereOverlaps(s.center, s.radius));
}
