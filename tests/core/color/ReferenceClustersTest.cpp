#include "camctl/color/ReferenceClusters.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include "camctl/Error.h"

using camctl::clusterReferences;
using camctl::ColorCorrespondence;
using Eigen::Vector3d;

TEST(ReferenceClusters, MergesReferencesWithinTheRadiusAndKeepsOthers) {
  const std::vector<ColorCorrespondence> input = {
      {{50, 0, 0}, {52, 1, 0}},      // seed of cluster 0
      {{50.5, 0.5, 0}, {51, 0, 3}},  // 0.71 away: merged
      {{60, 0, 0}, {60, 0, 0}},      // far: own cluster
      {{50, 0, 0.9}, {50, 0, 0.9}},  // 0.9 away: merged
  };
  const auto clusters = clusterReferences(input, 1.0);
  ASSERT_EQ(clusters.references.size(), 2u);
  EXPECT_EQ(clusters.clusterOf, (std::vector<std::size_t>{0, 0, 1, 0}));
  // The merged source is the mean source; the merged vector the mean vector.
  const Vector3d meanSource = (input[0].source + input[1].source + input[3].source) / 3.0;
  const Vector3d meanVector = (input[0].vector() + input[1].vector() + input[3].vector()) / 3.0;
  EXPECT_LT((clusters.references[0].source - meanSource).norm(), 1e-12);
  EXPECT_LT((clusters.references[0].vector() - meanVector).norm(), 1e-12);
  // A lone reference is kept exactly.
  EXPECT_EQ(clusters.references[1].source, input[2].source);
  EXPECT_EQ(clusters.references[1].target, input[2].target);
}

TEST(ReferenceClusters, RadiusIsMeasuredFromTheSeed) {
  // A chain 0.8 apart: the seed takes its neighbour but not the one 1.6 away.
  const std::vector<ColorCorrespondence> chain = {
      {{50, 0, 0}, {50, 0, 0}}, {{50.8, 0, 0}, {50.8, 0, 0}}, {{51.6, 0, 0}, {51.6, 0, 0}}};
  const auto clusters = clusterReferences(chain, 1.0);
  EXPECT_EQ(clusters.clusterOf, (std::vector<std::size_t>{0, 0, 1}));
  // Exactly on the radius counts as within.
  EXPECT_EQ(clusterReferences(chain, 0.8).clusterOf, (std::vector<std::size_t>{0, 0, 1}));
  EXPECT_EQ(clusterReferences(chain, 0.79).references.size(), 3u);
}

TEST(ReferenceClusters, ZeroRadiusMergesOnlyExactDuplicates) {
  const std::vector<ColorCorrespondence> input = {
      {{40, 10, 10}, {45, 10, 10}}, {{40, 10, 10}, {35, 10, 10}}, {{40, 10, 10.001}, {40, 10, 10}}};
  const auto clusters = clusterReferences(input, 0.0);
  ASSERT_EQ(clusters.references.size(), 2u);
  // Conflicting duplicates average to no move at all.
  EXPECT_LT(clusters.references[0].vector().norm(), 1e-12);
  EXPECT_EQ(clusters.clusterOf, (std::vector<std::size_t>{0, 0, 1}));
}

TEST(ReferenceClusters, LargerRadiusThinsOutDenseSets) {
  std::vector<ColorCorrespondence> dense;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) dense.push_back({{50.0 + 0.5 * i, 0.5 * j, 0}, {50, 0, 0}});
  }
  std::size_t previous = dense.size() + 1;
  for (double radius : {0.0, 0.6, 1.0, 2.0, 5.0}) {
    const std::size_t count = clusterReferences(dense, radius).references.size();
    EXPECT_LT(count, previous) << "radius " << radius;
    previous = count;
  }
  EXPECT_EQ(clusterReferences(dense, 0.0).references.size(), 100u);
  EXPECT_EQ(clusterReferences(dense, 100.0).references.size(), 1u);
}

TEST(ReferenceClusters, RejectsBadInput) {
  const std::vector<ColorCorrespondence> one = {{{50, 0, 0}, {50, 0, 0}}};
  EXPECT_THROW(clusterReferences(one, -1.0), camctl::Error);
  EXPECT_THROW(clusterReferences(one, std::numeric_limits<double>::quiet_NaN()), camctl::Error);
  EXPECT_THROW(clusterReferences({}, 1.0), camctl::Error);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<ColorCorrespondence> bad = {{{50, 0, 0}, {50, 0, 0}},
                                                {{50, nan, 0}, {1, 2, 3}}};
  try {
    clusterReferences(bad, 1.0);
    FAIL();
  } catch (const camctl::Error& error) {
    EXPECT_NE(std::string(error.what()).find("correspondence 1"), std::string::npos)
        << error.what();
  }
}

TEST(ReferenceClusters, SpatialHashingGivesThePlainScansClusters) {
  // The definition: each seed (the first unassigned source) takes every unassigned source
  // within the radius, summed in input order. Checked against a plain O(n²) scan.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> l(0, 100), ab(-60, 60), shift(-3, 3);
  std::vector<ColorCorrespondence> input;
  for (int i = 0; i < 3000; ++i) {
    const Vector3d source(l(random), ab(random) * 0.2, ab(random) * 0.2);  // dense: merges
    input.push_back({source, source + Vector3d(shift(random), shift(random), shift(random))});
  }
  for (const double radius : {0.0, 0.7, 2.5, 9.0}) {
    std::vector<std::size_t> plain(input.size(), SIZE_MAX);
    std::vector<ColorCorrespondence> references;
    for (std::size_t seed = 0; seed < input.size(); ++seed) {
      if (plain[seed] != SIZE_MAX) continue;
      Vector3d sourceSum = Vector3d::Zero(), vectorSum = Vector3d::Zero();
      int members = 0;
      for (std::size_t i = seed; i < input.size(); ++i)
        if (plain[i] == SIZE_MAX && (input[i].source - input[seed].source).norm() <= radius) {
          plain[i] = references.size();
          sourceSum += input[i].source, vectorSum += input[i].vector(), ++members;
        }
      references.push_back(members == 1 ? input[seed]
                                        : ColorCorrespondence{sourceSum / members,
                                                              (sourceSum + vectorSum) / members});
    }
    const auto clusters = clusterReferences(input, radius);
    EXPECT_EQ(clusters.clusterOf, plain) << radius;
    ASSERT_EQ(clusters.references.size(), references.size()) << radius;
    for (std::size_t c = 0; c < references.size(); ++c) {
      EXPECT_EQ(clusters.references[c].source, references[c].source) << radius;
      EXPECT_LT((clusters.references[c].target - references[c].target).norm(), 1e-9) << radius;
    }
  }
}
