#include "camctl/planning/ClusteredVisibilityTable.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <string>
#include <unordered_map>

#include "camctl/Error.h"
#include "camctl/geometry/ParallelFor.h"
#include "camctl/planning/VisibilityEstimator.h"

namespace camctl {
namespace {

std::uint8_t quantize(float p) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(p, 0.0f, 1.0f) * 255.0f));
}

std::uint64_t cellKey(const Eigen::Vector3i& c) {
  auto part = [](int v) { return static_cast<std::uint64_t>(v) & 0x1FFFFFull; };  // ≥ 0
  return part(c.x()) | part(c.y()) << 21 | part(c.z()) << 42;
}

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

ClusteredVisibilityTable ClusteredVisibilityTable::compute(
    std::span<const Sphere> spheres, const CollisionScene& scene, const OccupancyGrid* grid,
    const VisibilityOptions& options, float clusterSize, VisibilityStatistics* statistics) {
  if (!std::isfinite(clusterSize) || clusterSize <= 0.0f)
    throw Error("clustered visibility: the cluster size must be a number > 0");
  options.validate(spheres.size());
  const auto start = std::chrono::steady_clock::now();
  const auto n = static_cast<std::uint32_t>(spheres.size());
  ClusteredVisibilityTable table;
  if (n == 0) return table;

  // Clusters: the grid cells holding sphere centres, numbered in the order of their keys.
  Eigen::Vector3f low = spheres[0].center;
  for (const Sphere& s : spheres) low = low.cwiseMin(s.center);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
  std::vector<Eigen::Vector3i> cellOf(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    // Checked in float before the cast: a float beyond int's range has no int value.
    const Eigen::Array3f cell = ((spheres[i].center - low) / clusterSize).array().floor();
    if (!(cell.maxCoeff() < float(1 << 21)))
      throw Error("clustered visibility: the cluster size is too small for the roadmap");
    cellOf[i] = cell.cast<int>().matrix();
    keyed[i] = {cellKey(cellOf[i]), i};
  }
  std::sort(keyed.begin(), keyed.end());
  table._clusterOf.resize(n);
  std::unordered_map<std::uint64_t, std::uint32_t> clusterOfKey;
  std::vector<std::vector<std::uint32_t>> members;
  for (const auto& [key, i] : keyed) {
    const auto [it, added] =
        clusterOfKey.try_emplace(key, static_cast<std::uint32_t>(members.size()));
    if (added) {
      members.emplace_back();
      table._cells.push_back(cellOf[i]);
    }
    table._clusterOf[i] = it->second;
    members[it->second].push_back(i);
  }
  const auto clusters = static_cast<std::uint32_t>(members.size());
  if (static_cast<std::uint64_t>(clusters) * clusters / 2 > (1ull << 28))
    throw Error("clustered visibility: " + std::to_string(clusters) +
                " clusters are too many; choose a larger cluster size");

  const double reach2 = static_cast<double>(options.maxDistance) * options.maxDistance;
  const VisibilityEstimator estimator(scene, grid);
  std::atomic<std::uint64_t> pairs{0}, rays{0}, early{0};

  // Near pairs: the per-pair estimate of VisibilityTable::compute (same seeds, same values).
  std::vector<std::vector<std::pair<std::uint32_t, std::uint8_t>>> rows(n);
  parallelFor(
      n, options.threads,
      [&](std::size_t row) {
        const auto i = static_cast<std::uint32_t>(row);
        std::uint64_t p = 0, r = 0, e = 0;
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const Eigen::Vector3i cell = cellOf[i] + Eigen::Vector3i(dx, dy, dz);
              if (cell.minCoeff() < 0) continue;
              const auto found = clusterOfKey.find(cellKey(cell));
              if (found == clusterOfKey.end()) continue;
              for (const std::uint32_t j : members[found->second]) {
                if (j <= i ||
                    (spheres[i].center - spheres[j].center).cast<double>().squaredNorm() > reach2)
                  continue;
                const VisibilitySample s =
                    estimator.estimate(spheres[i], spheres[j], options.rays, options.earlyOutRays,
                                       VisibilityEstimator::pairSeed(options.seed, i, j));
                ++p, r += s.rays, e += s.rays < options.rays;
                if (const std::uint8_t q = quantize(s.probability())) rows[i].emplace_back(j, q);
              }
            }
        std::sort(rows[i].begin(), rows[i].end());
        pairs += p, rays += r, early += e;
      },
      16);
  table._rowStart.reserve(n + 1);
  table._rowStart.push_back(0);
  for (const auto& row : rows) {
    for (const auto& [j, q] : row) {
      table._columns.push_back(j);
      table._values.push_back(q);
    }
    table._rowStart.push_back(static_cast<std::uint32_t>(table._columns.size()));
  }
  rows = {};

  // Far cluster pairs: segments between random member pairs, with the early-out.
  std::vector<Eigen::Vector3f> centroid(clusters, Eigen::Vector3f::Zero());
  for (std::uint32_t a = 0; a < clusters; ++a) {
    for (const std::uint32_t i : members[a]) centroid[a] += spheres[i].center;
    centroid[a] /= static_cast<float>(members[a].size());
  }
  table._clusterValues.assign(static_cast<std::size_t>(clusters) * (clusters - 1) / 2, 0);
  parallelFor(
      clusters, options.threads,
      [&](std::size_t row) {
        const auto a = static_cast<std::uint32_t>(row);
        std::uint64_t p = 0, r = 0, e = 0;
        for (std::uint32_t b = a + 1; b < clusters; ++b) {
          if (table.nearClusters(a, b) ||
              (centroid[a] - centroid[b]).cast<double>().squaredNorm() > reach2)
            continue;
          std::uint64_t state = VisibilityEstimator::pairSeed(options.seed ^ 0xC1A5ull, a, b);
          std::uint32_t shot = 0, unblocked = 0;
          while (shot < options.rays) {
            const std::uint64_t pick = mix(state += 0x9E3779B97F4A7C15ull);
            const std::uint32_t i = members[a][(pick & 0xFFFFFFFFull) % members[a].size()];
            const std::uint32_t j = members[b][(pick >> 32) % members[b].size()];
            const Ray ray = VisibilityEstimator::segments(spheres[i], spheres[j], 1, mix(pick))[0];
            unblocked += !estimator.blocked(ray.from, ray.to);
            ++shot;
            if (shot == options.earlyOutRays && (unblocked == 0 || unblocked == shot)) {
              ++e;
              break;
            }
          }
          ++p, r += shot;
          table._clusterValues[table.clusterIndex(a, b)] =
              quantize(static_cast<float>(unblocked) / static_cast<float>(shot));
        }
        pairs += p, rays += r, early += e;
      },
      1);

  if (statistics) {
    statistics->pairs = pairs;
    statistics->rays = rays;
    statistics->earlyOutPairs = early;
    statistics->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return table;
}

bool ClusteredVisibilityTable::nearClusters(std::uint32_t a, std::uint32_t b) const {
  return (_cells[a] - _cells[b]).cwiseAbs().maxCoeff() <= 1;
}

bool ClusteredVisibilityTable::near(std::uint32_t i, std::uint32_t j) const {
  return i < sphereCount() && j < sphereCount() && nearClusters(_clusterOf[i], _clusterOf[j]);
}

std::size_t ClusteredVisibilityTable::clusterIndex(std::uint32_t a, std::uint32_t b) const {
  const std::size_t c = _cells.size();
  return a * c - static_cast<std::size_t>(a) * (a + 1) / 2 + (b - a - 1);
}

std::uint8_t ClusteredVisibilityTable::quantized(std::uint32_t i, std::uint32_t j) const {
  const std::uint32_t n = sphereCount();
  if (i >= n || j >= n) return 0;
  if (i == j) return 255;
  if (i > j) std::swap(i, j);
  std::uint32_t a = _clusterOf[i], b = _clusterOf[j];
  if (nearClusters(a, b)) {
    const auto begin = _columns.begin() + _rowStart[i];
    const auto end = _columns.begin() + _rowStart[i + 1];
    const auto it = std::lower_bound(begin, end, j);
    return it != end && *it == j ? _values[static_cast<std::size_t>(it - _columns.begin())] : 0;
  }
  if (a > b) std::swap(a, b);
  return _clusterValues[clusterIndex(a, b)];
}

std::vector<float> ClusteredVisibilityTable::row(std::uint32_t focus) const {
  std::vector<float> out(sphereCount(), 0.0f);
  for (std::uint32_t j = 0; j < sphereCount(); ++j) out[j] = probability(focus, j);
  return out;
}

std::size_t ClusteredVisibilityTable::memoryBytes() const {
  return sizeof(*this) + 4 * (_clusterOf.capacity() + _rowStart.capacity() + _columns.capacity()) +
         sizeof(Eigen::Vector3i) * _cells.capacity() + _values.capacity() +
         _clusterValues.capacity();
}

}  // namespace camctl
