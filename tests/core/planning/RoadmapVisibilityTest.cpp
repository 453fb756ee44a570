// The roadmap's visibility behind one interface (issue #18 part 5): RoadmapSettings choose
// the per-pair table (ch. 3 §2.1) or the clustered table (ch. 3 §5's hierarchical table),
// RoadmapBuilder computes it, and the planner plans with either on real Bullet scenes.
#include "camctl/planning/RoadmapVisibility.h"

#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "PlanningScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/RoadmapBuilder.h"
#include "camctl/planning/TransitionPlanner.h"

using namespace camctl;
using Eigen::Vector3f;

namespace {

// The divided hall with the transition tests' settings (ch. 3 §2.2 scene), clusters of 3·Δx.
RoadmapSettings hallSettings(VisibilityStorage storage) {
  RoadmapSettings s = test::coarseSettings();
  s.visibilityRays = 64;
  s.earlyOutRays = 16;
  s.visibilityStorage = storage;
  s.clusterCells = 3.0f;
  return s;
}

struct Hall {
  CollisionScene scene{test::dividedHall()};
  std::shared_ptr<const Roadmap> perPair = std::make_shared<Roadmap>(
      RoadmapBuilder(scene, hallSettings(VisibilityStorage::PerPair)).build());
  std::shared_ptr<const Roadmap> clustered = std::make_shared<Roadmap>(
      RoadmapBuilder(scene, hallSettings(VisibilityStorage::Clustered)).build());
};

Hall& hall() {
  static Hall instance;
  return instance;
}

const Vector3f kStart(2, 4, 2), kEnd(22, 4, 2), kFocus(12, 10, 2);

double visibleShare(const CollisionScene& scene, const TransitionPath& path) {
  const auto samples = path.samples(0.1f);
  int visible = 0;
  for (const PathSample& s : samples) visible += !scene.anyHit(s.position, kFocus);
  return static_cast<double>(visible) / static_cast<double>(samples.size());
}

}  // namespace

TEST(RoadmapVisibility, AutoPicksTheClusteredTableFromTheThresholdOn) {
  RoadmapSettings s;
  EXPECT_EQ(s.visibilityStorage, VisibilityStorage::Auto);
  EXPECT_EQ(s.storageFor(s.clusteredFrom - 1), VisibilityStorage::PerPair);
  EXPECT_EQ(s.storageFor(s.clusteredFrom), VisibilityStorage::Clustered);
  s.visibilityStorage = VisibilityStorage::PerPair;
  EXPECT_EQ(s.storageFor(1'000'000), VisibilityStorage::PerPair);

  // Built: the hall's sphere count on either side of the threshold.
  Hall& h = hall();
  const auto spheres = static_cast<std::uint32_t>(h.perPair->sphereCount());
  RoadmapSettings at = hallSettings(VisibilityStorage::Auto);
  at.clusteredFrom = spheres;
  const Roadmap clustered = RoadmapBuilder(h.scene, at).build();
  EXPECT_EQ(clustered.visibility().kind(), RoadmapVisibility::Kind::Clustered);
  ASSERT_NE(clustered.visibility().clustered(), nullptr);
  EXPECT_EQ(clustered.visibility(), h.clustered->visibility());
  at.clusteredFrom = spheres + 1;
  const Roadmap perPair = RoadmapBuilder(h.scene, at).build();
  EXPECT_EQ(perPair.visibility().kind(), RoadmapVisibility::Kind::PerPair);
  EXPECT_EQ(perPair.visibility(), h.perPair->visibility());  // bit for bit
}

TEST(RoadmapVisibility, ClusteredRoadmapKeepsThePerPairNearPairs) {
  Hall& h = hall();
  ASSERT_EQ(h.clustered->spheres().size(), h.perPair->spheres().size());
  const ClusteredVisibilityTable* table = h.clustered->visibility().clustered();
  ASSERT_NE(table, nullptr);
  EXPECT_GT(table->clusterCount(), 8u);
  EXPECT_FLOAT_EQ(table->clusterSize(), 1.5f);  // 3·Δx
  const auto n = static_cast<std::uint32_t>(h.perPair->sphereCount());
  std::size_t near = 0, far = 0;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = 0; j < n; ++j) {
      if (table->near(i, j)) {
        ++near;
        ASSERT_EQ(h.clustered->visibility().quantized(i, j),
                  h.perPair->visibility().quantized(i, j))
            << i << ", " << j;
      } else {
        far += i < j;
      }
    }
  EXPECT_GT(near, n);
  EXPECT_GT(far, near);
  // The rows the planner reads agree with probability().
  const std::vector<float> row = h.clustered->visibility().row(7);
  for (std::uint32_t j = 0; j < n; ++j)
    ASSERT_EQ(row[j], h.clustered->visibility().probability(7, j));
  // The roadmap's memory counts its table (the rest is the same spheres and graph).
  EXPECT_EQ(h.clustered->memoryBytes() - h.clustered->visibility().memoryBytes(),
            h.perPair->memoryBytes() - h.perPair->visibility().memoryBytes());
}

TEST(RoadmapVisibility, ClusteredRoadmapPlansCollisionFreeVisibleTransitions) {
  Hall& h = hall();
  PlannerSettings shortest;
  shortest.alpha = 0.0f;
  const TransitionPlan straight =
      TransitionPlanner(h.clustered, shortest, nullptr).plan({kStart, kEnd, kFocus});
  const TransitionPlanner planner(h.clustered, PlannerSettings{}, nullptr);
  const TransitionPlan plan = planner.plan({kStart, kEnd, kFocus});
  ASSERT_EQ(plan.status, PlanStatus::Complete);
  ASSERT_FALSE(plan.path.empty());
  // 0 collisions: every sample in a free sphere and off the walls (Bullet distance), and
  // no wall between consecutive samples (Bullet rays).
  const auto samples = plan.path.samples(0.05f);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Vector3f& p = samples[k].position;
    ASSERT_TRUE(planner.inside(p)) << p.transpose();
    ASSERT_GT(h.scene.distance(p), 0.0f) << "collision at " << p.transpose();
    if (k > 0) {
      ASSERT_FALSE(h.scene.anyHit(samples[k - 1].position, p)) << p.transpose();
    }
  }
  // As with the per-pair table (TransitionPlannerTest): north of the wall, in view.
  const TransitionPlan exact =
      TransitionPlanner(h.perPair, PlannerSettings{}, nullptr).plan({kStart, kEnd, kFocus});
  EXPECT_GT(visibleShare(h.scene, plan.path), visibleShare(h.scene, straight.path) + 0.3);
  EXPECT_GT(visibleShare(h.scene, plan.path), visibleShare(h.scene, exact.path) - 0.1);
}

TEST(RoadmapVisibility, ReadsAreThoseOfTheClusteredTable) {
  Hall& h = hall();
  const RoadmapVisibility& v = h.clustered->visibility();
  EXPECT_EQ(v.sphereCount(), h.clustered->sphereCount());
  EXPECT_EQ(v.probability(3, 3), 1.0f);
  EXPECT_EQ(v.probability(0, v.sphereCount()), 0.0f);  // out of range
  EXPECT_EQ(v.nonZeroPairs(), v.clustered()->nearPairs());
  EXPECT_FLOAT_EQ(v.maxDistance(), h.clustered->info().visibilityDistance);
}

TEST(RoadmapVisibility, BadClusterSettingsAreErrors) {
  const CollisionScene scene(test::dividedHall());
  for (const float cells : {0.0f, -1.0f, std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::infinity()}) {
    RoadmapSettings s = hallSettings(VisibilityStorage::Clustered);
    s.clusterCells = cells;
    EXPECT_THROW(RoadmapBuilder(scene, s), Error) << cells;
  }
  RoadmapSettings s = hallSettings(VisibilityStorage::Clustered);
  s.visibilityStorage = static_cast<VisibilityStorage>(9);
  EXPECT_THROW(RoadmapBuilder(scene, s), Error);
}
