#pragma once
// The precomputed visibility of the roadmap (thesis ch. 3 §2.1, "Adding Visibility
// Information"): for every pair of spheres whose centres lie within the maximal visibility
// distance, the probability p_ij that a segment between their facing hemispheres is
// unblocked, estimated with N Monte Carlo rays. Symmetric and stored once per pair,
// quantized to 8 bits (p = q / 255); pairs beyond the distance, and hidden pairs, read 0.
// The planner's edge cost (ch. 3 eq. 1) reads u = p_{S_e, S_f} from it.
//
// Storage is whichever is smaller: the dense upper triangle (one byte per pair, the choice
// at 100 % visibility distance) or a sparse row list of the non-zero pairs (i < j: column
// and value).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/OccupancyGrid.h"
#include "camctl/planning/Sphere.h"

namespace camctl {

struct VisibilityOptions {
  std::uint32_t rays = 32;         // N
  std::uint32_t earlyOutRays = 8;  // see VisibilityEstimator::estimate; 0: off
  float maxDistance = 0.0f;        // absolute, between sphere centres
  std::uint64_t seed = 1;
  unsigned threads = 0;  // 0: all hardware threads; the table does not depend on it

  // Throws camctl::Error for settings no table can be computed with (no rays, more
  // early-out rays than rays, a distance that is not a number ≥ 0) or more spheres than
  // a table indexes.
  void validate(std::size_t spheres) const;
};

struct VisibilityStatistics {
  std::uint64_t pairs = 0;              // pairs within the visibility distance
  std::uint64_t earlyOutPairs = 0;      // of which were decided after the early-out rays
  std::uint64_t rays = 0;               // segments tested
  std::uint64_t raysWithoutBullet = 0;  // of which the grid decided alone
  std::uint64_t bulletQueries = 0;      // Bullet ray casts (a segment may need several)
  double seconds = 0.0;
};

class VisibilityTable {
 public:
  enum class Layout : std::uint8_t { Dense = 1, Sparse = 2 };

  // The raw storage, e.g. for the roadmap file.
  struct Data {
    std::uint32_t spheres = 0;
    float maxDistance = 0.0f;
    Layout layout = Layout::Dense;
    std::vector<std::uint32_t> rowStart;  // Sparse: spheres + 1 offsets into columns/values
    std::vector<std::uint32_t> columns;   // Sparse: j > i, increasing within a row
    std::vector<std::uint8_t> values;     // Dense: pairs i < j row by row; Sparse: per column
    bool operator==(const Data&) const = default;
  };

  VisibilityTable() = default;  // no spheres

  // Estimates all pairs on `options.threads` workers. `grid` (may be null) speeds up the
  // rays; see VisibilityEstimator. `progress(fraction)` is called on the calling thread.
  static VisibilityTable compute(std::span<const Sphere> spheres, const CollisionScene& scene,
                                 const OccupancyGrid* grid, const VisibilityOptions& options,
                                 VisibilityStatistics* statistics = nullptr,
                                 const std::function<void(float)>& progress = {});

  // Validates `data` (sizes, ranges, ordering) and throws camctl::Error if inconsistent.
  static VisibilityTable fromData(Data data);
  const Data& data() const { return _data; }

  std::uint32_t sphereCount() const { return _data.spheres; }
  float maxDistance() const { return _data.maxDistance; }
  Layout layout() const { return _data.layout; }

  // p_ij in [0, 1]; 1 for i == j (a sphere is free space), 0 beyond the distance or for an
  // index out of range.
  float probability(std::uint32_t i, std::uint32_t j) const {
    return static_cast<float>(quantized(i, j)) * (1.0f / 255.0f);
  }
  std::uint8_t quantized(std::uint32_t i, std::uint32_t j) const;
  // p_fj for all j (one focus sphere against the whole roadmap, as the planner needs).
  std::vector<float> row(std::uint32_t focus) const;
  // Pairs stored with a non-zero value.
  std::size_t nonZeroPairs() const;
  std::size_t memoryBytes() const;

  bool operator==(const VisibilityTable& o) const { return _data == o._data; }

 private:
  static std::size_t denseIndex(std::size_t n, std::size_t i, std::size_t j) {
    return i * n - i * (i + 1) / 2 + (j - i - 1);  // i < j
  }
  Data _data;
};

}  // namespace camctl
