#pragma once
// A two-level visibility table for large roadmaps, the hierarchical table thesis ch. 3 §5
// names as future work (issue #18 part 5): the per-pair table (VisibilityTable, ch. 3 §2.1)
// grows with the square of the sphere count — its rays and, where most pairs see each other
// (an open level), its memory.
//
// The spheres are grouped into clusters, the cells of a uniform grid of side `clusterSize`
// over their centres. Near pairs — both spheres in the same cluster or in clusters whose cells
// touch (the 27-neighbourhood) — keep their own estimate p_ij, exactly as VisibilityTable
// computes it (same rays, same seeds, so the same value). A far pair reads its clusters'
// value P_AB: the share of N segments, each between the facing hemispheres of a random member
// of A and a random member of B, that no occluder blocks — an unbiased estimate of the mean
// p_ij over the member pairs, with the same early-out. Its error against a pair's own p_ij is
// how much p varies within the clusters (bench_roadmap --cluster measures it against the
// 1024-ray reference). Pairs beyond the visibility distance (between sphere centres for near
// pairs, between cluster centroids for far ones) read 0.
//
// Memory: the near pairs' non-zero values (sparse rows: column + value), a cluster index per
// sphere, and one byte per cluster pair (dense upper triangle).
//
// Clusters are numbered in increasing order of their cell key (x | y << 21 | z << 42), so
// the same spheres give the same table, and a stored table can be checked for order.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "camctl/planning/VisibilityTable.h"

namespace camctl {

class ClusteredVisibilityTable {
 public:
  static constexpr int kCellLimit = 1 << 21;  // cell coordinates lie in [0, kCellLimit)
  static constexpr std::uint64_t kMaxClusterPairs = 1ull << 28;

  // The raw storage, e.g. for the roadmap file.
  struct Data {
    float maxDistance = 0.0f;                 // absolute, as VisibilityOptions
    float clusterSize = 1.0f;                 // cell side, scene units
    std::vector<std::uint32_t> clusterOf;     // per sphere
    std::vector<Eigen::Vector3i> cells;       // per cluster: its grid cell, keys increasing
    std::vector<std::uint32_t> rowStart;      // near pairs: spheres + 1 offsets
    std::vector<std::uint32_t> columns;       // j > i, increasing within a row, near clusters
    std::vector<std::uint8_t> values;         // per column, non-zero
    std::vector<std::uint8_t> clusterValues;  // pairs A < B, dense upper triangle
    bool operator==(const Data&) const = default;
  };

  ClusteredVisibilityTable() = default;  // no spheres

  // Throws camctl::Error for what VisibilityTable::compute refuses and for a cluster size
  // that is not a number > 0.
  static ClusteredVisibilityTable compute(std::span<const Sphere> spheres,
                                          const CollisionScene& scene, const OccupancyGrid* grid,
                                          const VisibilityOptions& options, float clusterSize,
                                          VisibilityStatistics* statistics = nullptr);

  // Validates `data` (sizes, ranges, cell order, cluster indices, near pairs only in the
  // rows, far values only for far clusters) and throws camctl::Error if inconsistent.
  static ClusteredVisibilityTable fromData(Data data);
  const Data& data() const { return _data; }

  std::uint32_t sphereCount() const { return static_cast<std::uint32_t>(_data.clusterOf.size()); }
  std::uint32_t clusterCount() const { return static_cast<std::uint32_t>(_data.cells.size()); }
  std::uint32_t clusterOf(std::uint32_t sphere) const { return _data.clusterOf[sphere]; }
  float maxDistance() const { return _data.maxDistance; }
  float clusterSize() const { return _data.clusterSize; }
  // Whether p(i, j) is the pair's own estimate (same or touching clusters).
  bool near(std::uint32_t i, std::uint32_t j) const;

  // As VisibilityTable: 1 for i == j, 0 for an index out of range.
  float probability(std::uint32_t i, std::uint32_t j) const {
    return static_cast<float>(quantized(i, j)) * (1.0f / 255.0f);
  }
  std::uint8_t quantized(std::uint32_t i, std::uint32_t j) const;
  std::vector<float> row(std::uint32_t focus) const;
  std::size_t nearPairs() const { return _data.columns.size(); }  // stored (non-zero) near pairs
  std::size_t memoryBytes() const;

  bool operator==(const ClusteredVisibilityTable& o) const { return _data == o._data; }

 private:
  bool nearClusters(std::uint32_t a, std::uint32_t b) const;
  std::size_t clusterIndex(std::uint32_t a, std::uint32_t b) const;  // a < b

  Data _data;
};

}  // namespace camctl
