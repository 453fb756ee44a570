// ClusteredVisibilityTable (issue #18 part 5; ch. 3 §5's hierarchical table): near pairs keep
// the per-pair estimate of VisibilityTable bit for bit, far pairs read the visibility of
// their clusters, which estimates the mean of their members' pair values.
#include "camctl/planning/ClusteredVisibilityTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <utility>

#include "PlanningScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/RoadmapBuilder.h"

using camctl::ClusteredVisibilityTable;
using camctl::CollisionScene;
using camctl::VisibilityOptions;
using camctl::VisibilityTable;

namespace {

// The (smaller, larger) cluster indices of a pair (std::minmax would bind to temporaries).
std::pair<std::uint32_t, std::uint32_t> clusterPair(const ClusteredVisibilityTable& table,
                                                    std::uint32_t i, std::uint32_t j) {
  const std::uint32_t a = table.clusterOf(i), b = table.clusterOf(j);
  return {std::min(a, b), std::max(a, b)};
}

// The divided hall's roadmap and what its visibility table was computed with.
struct Hall {
  std::shared_ptr<const camctl::Roadmap> roadmap = camctl::test::hallRoadmap();
  CollisionScene scene{camctl::test::dividedHall()};
  camctl::OccupancyGrid grid =
      camctl::RoadmapBuilder(scene, camctl::test::coarseSettings()).visibilityGrid();

  VisibilityOptions options(unsigned threads = 0) const {
    const camctl::RoadmapSettings& s = roadmap->info().settings;
    VisibilityOptions o;
    o.rays = s.visibilityRays;
    o.earlyOutRays = s.earlyOutRays;
    o.maxDistance = roadmap->info().visibilityDistance;
    o.seed = s.seed;
    o.threads = threads;
    return o;
  }
  ClusteredVisibilityTable clustered(float size, unsigned threads = 0) const {
    return ClusteredVisibilityTable::compute(roadmap->spheres(), scene, &grid, options(threads),
                                             size);
  }
  const VisibilityTable& exact() const { return *roadmap->visibility().perPair(); }
  std::uint32_t n() const { return static_cast<std::uint32_t>(roadmap->sphereCount()); }
};

TEST(ClusteredVisibilityTable, NearPairsKeepTheirOwnEstimate) {
  const Hall hall;
  const ClusteredVisibilityTable table = hall.clustered(3.0f);
  ASSERT_EQ(table.sphereCount(), hall.n());
  EXPECT_GT(table.clusterCount(), 10u);
  std::size_t near = 0, far = 0;
  for (std::uint32_t i = 0; i < hall.n(); ++i)
    for (std::uint32_t j = i + 1; j < hall.n(); ++j) {
      if (!table.near(i, j)) {
        ++far;
        continue;
      }
      ++near;
      ASSERT_EQ(table.quantized(i, j), hall.exact().quantized(i, j)) << i << ", " << j;
    }
  EXPECT_GT(near, 100u);
  EXPECT_GT(far, near);  // most pairs of the hall are far at this size
}

TEST(ClusteredVisibilityTable, FarPairsReadTheMeanOfTheirClusters) {
  const Hall hall;
  const ClusteredVisibilityTable table = hall.clustered(3.0f);
  // Per far cluster pair: the mean of the exact table over its member pairs.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<double, int>> means;
  for (std::uint32_t i = 0; i < hall.n(); ++i)
    for (std::uint32_t j = i + 1; j < hall.n(); ++j) {
      if (table.near(i, j)) continue;
      const auto key = clusterPair(table, i, j);
      auto& [sum, count] = means[key];
      sum += hall.exact().probability(i, j);
      ++count;
    }
  ASSERT_GT(means.size(), 50u);
  double error = 0.0, worst = 0.0;
  std::size_t pairs = 0, hidden = 0, seen = 0;
  for (std::uint32_t i = 0; i < hall.n(); ++i)
    for (std::uint32_t j = i + 1; j < hall.n(); ++j) {
      if (table.near(i, j)) continue;
      const auto& [sum, count] = means.at(clusterPair(table, i, j));
      const double d = std::abs(table.probability(i, j) - sum / count);
      error += d;
      worst = std::max(worst, d);
      ++pairs;
      hidden += sum == 0.0 && table.probability(i, j) == 0.0f;
      seen += sum > 0.0 && table.probability(i, j) > 0.0f;
    }
  // 32 segments a cluster pair: a binomial share's standard deviation is at most 0.09, and
  // the member pairs' own estimates are as noisy.
  EXPECT_LT(error / static_cast<double>(pairs), 0.05);
  EXPECT_LT(worst, 0.4);
  EXPECT_GT(hidden, 0u);  // clusters on either side of the wall see nothing of each other
  EXPECT_GT(seen, 0u);
}

TEST(ClusteredVisibilityTable, OneClusterForAllIsThePerPairTable) {
  const Hall hall;
  const ClusteredVisibilityTable table = hall.clustered(1000.0f);
  EXPECT_EQ(table.clusterCount(), 1u);
  for (std::uint32_t i = 0; i < hall.n(); ++i)
    for (std::uint32_t j = 0; j < hall.n(); ++j)
      ASSERT_EQ(table.quantized(i, j), hall.exact().quantized(i, j)) << i << ", " << j;
}

TEST(ClusteredVisibilityTable, SymmetricDeterministicAndThreadIndependent) {
  const Hall hall;
  const ClusteredVisibilityTable all = hall.clustered(3.0f), one = hall.clustered(3.0f, 1);
  for (std::uint32_t i = 0; i < hall.n(); ++i) {
    const std::vector<float> row = all.row(i);
    ASSERT_EQ(row.size(), hall.n());
    EXPECT_EQ(all.quantized(i, i), 255);
    for (std::uint32_t j = 0; j < hall.n(); ++j) {
      ASSERT_EQ(all.quantized(i, j), all.quantized(j, i));
      ASSERT_EQ(all.quantized(i, j), one.quantized(i, j));
      ASSERT_EQ(row[j], all.probability(i, j));
    }
  }
  EXPECT_EQ(all.quantized(0, hall.n()), 0);
  EXPECT_EQ(all.quantized(hall.n(), 0), 0);
  EXPECT_GT(all.memoryBytes(), all.nearPairs());
}

TEST(ClusteredVisibilityTable, BadInputsAreErrors) {
  const Hall hall;
  for (const float size : {0.0f, -1.0f, std::numeric_limits<float>::quiet_NaN(),
                           std::numeric_limits<float>::infinity()})
    EXPECT_THROW(hall.clustered(size), camctl::Error) << size;
  EXPECT_THROW(hall.clustered(1e-9f), camctl::Error);  // more cells than the grid holds
  VisibilityOptions options = hall.options();
  options.rays = 0;
  EXPECT_THROW(ClusteredVisibilityTable::compute(hall.roadmap->spheres(), hall.scene, &hall.grid,
                                                 options, 3.0f),
               camctl::Error);
  options = hall.options();
  options.earlyOutRays = options.rays + 1;
  EXPECT_THROW(ClusteredVisibilityTable::compute(hall.roadmap->spheres(), hall.scene, &hall.grid,
                                                 options, 3.0f),
               camctl::Error);
  const ClusteredVisibilityTable empty =
      ClusteredVisibilityTable::compute({}, hall.scene, &hall.grid, hall.options(), 3.0f);
  EXPECT_EQ(empty.sphereCount(), 0u);
  EXPECT_EQ(empty.quantized(0, 1), 0);
}

// fromData (the roadmap file's reader) accepts a computed table unchanged and names every
// inconsistency of a modified one.
TEST(ClusteredVisibilityTable, FromDataRejectsEveryInconsistency) {
  const Hall hall;
  const ClusteredVisibilityTable table = hall.clustered(3.0f);
  using Data = ClusteredVisibilityTable::Data;
  EXPECT_EQ(ClusteredVisibilityTable::fromData(table.data()), table);
  EXPECT_EQ(ClusteredVisibilityTable::fromData(ClusteredVisibilityTable().data()).sphereCount(),
            0u);
  ASSERT_GT(table.nearPairs(), 0u);
  // A far pair with a non-zero cluster value and a near pair of clusters, for the cases below.
  std::uint32_t farI = 0, farJ = 0;
  for (std::uint32_t j = 1; j < hall.n() && farJ == 0; ++j)
    if (!table.near(0, j) && table.quantized(0, j) > 0) farJ = j;
  ASSERT_GT(farJ, farI);
  auto error = [](const std::function<void(Data&)>& change, const Data& data) {
    Data d = data;
    change(d);
    try {
      ClusteredVisibilityTable::fromData(std::move(d));
    } catch (const camctl::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const Data& d = table.data();
  const std::string prefix = "clustered visibility table: ";
  const auto c = static_cast<std::uint32_t>(d.cells.size());
  EXPECT_EQ(error([](Data& x) { x.maxDistance = -1.0f; }, d),
            prefix + "the visibility distance is not a number ≥ 0");
  EXPECT_EQ(error([](Data& x) { x.clusterSize = 0.0f; }, d),
            prefix + "the cluster size is not a number > 0");
  EXPECT_EQ(error([&](Data& x) { x.clusterOf[5] = c; }, d),
            prefix + "sphere 5 in cluster " + std::to_string(c) + " of " + std::to_string(c));
  EXPECT_EQ(error([](Data& x) { std::swap(x.cells[0], x.cells[1]); }, d),
            prefix + "clusters out of order at cluster 1");
  EXPECT_EQ(error([](Data& x) { x.cells[0].x() = -1; }, d),
            prefix + "cluster 0 has a cell outside the grid");
  EXPECT_EQ(error([](Data& x) { x.cells.push_back(x.cells.back() + Eigen::Vector3i(0, 0, 9)); }, d)
                .rfind(prefix + "a cluster without spheres", 0),
            0u);
  EXPECT_EQ(
      error([](Data& x) { x.clusterValues.pop_back(); }, d),
      prefix + "cluster pair values of the wrong size for " + std::to_string(c) + " clusters");
  EXPECT_EQ(error([](Data& x) { x.rowStart.pop_back(); }, d),
            prefix + "near pairs without a row start per sphere");
  EXPECT_EQ(error([](Data& x) { x.values.pop_back(); }, d),
            prefix + "near pairs with columns ≠ values");
  EXPECT_EQ(error([](Data& x) { x.values[0] = 0; }, d), prefix + "near pair stored with value 0");
  EXPECT_EQ(error([&](Data& x) { x.columns[0] = hall.n(); }, d)
                .rfind(prefix + "near pair with a column out of order or range", 0),
            0u);
  // A near-pair entry between clusters that do not touch: (0, farJ) put into row 0.
  EXPECT_EQ(
      error(
          [&](Data& x) {
            const auto end = x.columns.begin() + x.rowStart[1];
            const auto at = std::lower_bound(x.columns.begin(), end, farJ);
            x.values.insert(x.values.begin() + (at - x.columns.begin()), 9);
            x.columns.insert(at, farJ);
            for (std::size_t k = 1; k < x.rowStart.size(); ++k) ++x.rowStart[k];
          },
          d),
      prefix + "near pair (0, " + std::to_string(farJ) + ") between clusters that do not touch");
  // A value for two touching clusters (they read their pairs' own values).
  EXPECT_EQ(error(
                [&](Data& x) {
                  for (std::uint32_t b = 1; b < c; ++b)
                    if ((x.cells[0] - x.cells[b]).cwiseAbs().maxCoeff() <= 1) {
                      x.clusterValues[b - 1] = 7;  // pair (0, b) of the upper triangle
                      break;
                    }
                },
                d)
                .rfind(prefix + "a value for touching clusters 0 and ", 0),
            0u);
}

}  // namespace
