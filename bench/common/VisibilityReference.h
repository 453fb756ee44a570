#pragma once
// The accuracy of a visibility table (bench_roadmap, bench_scale): random sphere pairs within
// the visibility distance, each estimated again with many rays (default 1024), no early-out
// and independent samples (another seed), and the mean |p − p_ref| of a table on them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "camctl/geometry/ParallelFor.h"
#include "camctl/planning/Roadmap.h"
#include "camctl/planning/VisibilityEstimator.h"

namespace camctl::bench {

struct VisibilityReference {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // i < j
  std::vector<float> probabilities;

  // Up to `count` pairs of `roadmap` within its visibility distance, drawn from `random`.
  static VisibilityReference compute(const camctl::Roadmap& roadmap,
                                     const camctl::CollisionScene& occluders,
                                     const camctl::OccupancyGrid& grid, std::size_t count,
                                     std::uint32_t rays, std::uint64_t seed, unsigned threads,
                                     std::mt19937_64& random) {
    VisibilityReference ref;
    const auto spheres = roadmap.spheres();
    const float reach = roadmap.info().visibilityDistance;
    for (std::size_t tries = 0;
         ref.pairs.size() < count && tries < 1000 * count && spheres.size() > 1; ++tries) {
      const auto i = static_cast<std::uint32_t>(random() % spheres.size());
      const auto j = static_cast<std::uint32_t>(random() % spheres.size());
      if (i == j || (spheres[i].center - spheres[j].center).norm() > reach) continue;
      ref.pairs.emplace_back(std::min(i, j), std::max(i, j));
    }
    const camctl::VisibilityEstimator estimator(occluders, &grid);
    ref.probabilities.resize(ref.pairs.size());
    camctl::parallelFor(
        ref.pairs.size(), threads,
        [&](std::size_t k) {
          const auto [i, j] = ref.pairs[k];
          ref.probabilities[k] = estimator
                                     .estimate(spheres[i], spheres[j], rays, 0,
                                               camctl::VisibilityEstimator::pairSeed(~seed, i, j))
                                     .probability();
        },
        4);
    return ref;
  }

  struct Error {
    double mean = 0.0, partial = 0.0;  // partial: on pairs with 0 < p_ref < 1
    std::size_t pairs = 0, partialPairs = 0;
  };
  // `table`: anything with probability(i, j) (VisibilityTable, ClusteredVisibilityTable).
  template <class Table>
  Error error(const Table& table) const {
    Error e;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const double d =
          std::abs(table.probability(pairs[k].first, pairs[k].second) - probabilities[k]);
      e.mean += d;
      if (probabilities[k] > 0.0f && probabilities[k] < 1.0f) {
        e.partial += d;
        ++e.partialPairs;
      }
    }
    e.pairs = pairs.size();
    if (e.pairs) e.mean /= static_cast<double>(e.pairs);
    if (e.partialPairs) e.partial /= static_cast<double>(e.partialPairs);
    return e;
  }
};

}  // namespace camctl::bench
