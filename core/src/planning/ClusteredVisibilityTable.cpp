#include "camctl/planning/ClusteredVisibilityTable.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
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
  table._data.maxDistance = options.maxDistance;
  table._data.clusterSize = clusterSize;
  if (n == 0) return table;

  // Clusters: the grid cells holding sphere centres, numbered in the order of their keys.
  Eigen::Vector3f low = spheres[0].center;
  for (const Sphere& s : spheres) low = low.cwiseMin(s.center);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
  std::vector<Eigen::Vector3i> cellOf(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    // Checked in float before the cast: a float beyond int's range has no int value.
    const Eigen::Array3f cell = ((spheres[i].center - low) / clusterSize).array().floor();
    if (!(cell.maxCoeff() < float(kCellLimit)))
      throw Error("clustered visibility: the cluster size is too small for the roadmap");
    cellOf[i] = cell.cast<int>().matrix();
    keyed[i] = {cellKey(cellOf[i]), i};
  }
  std::sort(keyed.begin(), keyed.end());
  table._data.clusterOf.resize(n);
  std::unordered_map<std::uint64_t, std::uint32_t> clusterOfKey;
  std::vector<std::vector<std::uint32_t>> members;
  for (const auto& [key, i] : keyed) {
    const auto [it, added] =
        clusterOfKey.try_emplace(key, static_cast<std::uint32_t>(members.size()));
    if (added) {
      members.emplace_back();
      table._data.cells.push_back(cellOf[i]);
    }
    table._data.clusterOf[i] = it->second;
    members[it->second].push_back(i);
  }
  const auto clusters = static_cast<std::uint32_t>(members.size());
  if (static_cast<std::uint64_t>(clusters) * clusters / 2 > kMaxClusterPairs)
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
  table._data.rowStart.reserve(n + 1);
  table._data.rowStart.push_back(0);
  for (const auto& row : rows) {
    for (const auto& [j, q] : row) {
      table._data.columns.push_back(j);
      table._data.values.push_back(q);
    }
    table._data.rowStart.push_back(static_cast<std::uint32_t>(table._data.columns.size()));
  }
  rows = {};

  // Far cluster pairs: segments between random member pairs, with the early-out.
  std::vector<Eigen::Vector3f> centroid(clusters, Eigen::Vector3f::Zero());
  for (std::uint32_t a = 0; a < clusters; ++a) {
    for (const std::uint32_t i : members[a]) centroid[a] += spheres[i].center;
    centroid[a] /= static_cast<float>(members[a].size());
  }
  table._data.clusterValues.assign(static_cast<std::size_t>(clusters) * (clusters - 1) / 2, 0);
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
          table._data.clusterValues[table.clusterIndex(a, b)] =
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

ClusteredVisibilityTable ClusteredVisibilityTable::fromData(Data data) {
  auto fail = [](const std::string& what) { throw Error("clustered visibility table: " + what); };
  if (!std::isfinite(data.maxDistance) || data.maxDistance < 0.0f)
    fail("the visibility distance is not a number ≥ 0");
  if (!std::isfinite(data.clusterSize) || data.clusterSize <= 0.0f)
    fail("the cluster size is not a number > 0");
  const std::uint64_t n = data.clusterOf.size(), c = data.cells.size();
  if (n >= std::numeric_limits<std::uint32_t>::max()) fail("too many spheres");
  if (c > n) fail(std::to_string(c) + " clusters for " + std::to_string(n) + " spheres");
  if (c * (c > 0 ? c - 1 : 0) / 2 > kMaxClusterPairs) fail("too many clusters");
  for (std::uint64_t a = 0; a < c; ++a) {
    const Eigen::Vector3i& cell = data.cells[a];
    if (cell.minCoeff() < 0 || cell.maxCoeff() >= kCellLimit)
      fail("cluster " + std::to_string(a) + " has a cell outside the grid");
    if (a > 0 && cellKey(cell) <= cellKey(data.cells[a - 1]))
      fail("clusters out of order at cluster " + std::to_string(a));
  }
  std::vector<std::uint32_t> members(c, 0);
  for (std::uint64_t i = 0; i < n; ++i) {
    if (data.clusterOf[i] >= c)
      fail("sphere " + std::to_string(i) + " in cluster " + std::to_string(data.clusterOf[i]) +
           " of " + std::to_string(c));
    ++members[data.clusterOf[i]];
  }
  if (std::find(members.begin(), members.end(), 0u) != members.end())
    fail("a cluster without spheres");
  if (data.clusterValues.size() != c * (c > 0 ? c - 1 : 0) / 2)
    fail("cluster pair values of the wrong size for " + std::to_string(c) + " clusters");
  ClusteredVisibilityTable table;
  table._data.cells = std::move(data.cells);  // for nearClusters below
  if (n > 0 && data.rowStart.size() != n + 1) fail("near pairs without a row start per sphere");
  if (n == 0 && !data.rowStart.empty() && data.rowStart != std::vector<std::uint32_t>{0})
    fail("row starts without spheres");
  if (!data.rowStart.empty() &&
      (data.rowStart.front() != 0 || data.rowStart.back() != data.columns.size()))
    fail("near pairs whose rows do not match their entries");
  if (data.columns.size() != data.values.size()) fail("near pairs with columns ≠ values");
  for (std::uint64_t i = 0; i + 1 < data.rowStart.size(); ++i) {
    const std::uint32_t b = data.rowStart[i], e = data.rowStart[i + 1];
    if (e < b) fail("near pairs with decreasing row starts");
    for (std::uint32_t k = b; k < e; ++k) {
      const std::uint32_t j = data.columns[k];
      if (j <= i || j >= n || (k > b && j <= data.columns[k - 1]))
        fail("near pair with a column out of order or range in row " + std::to_string(i));
      if (!table.nearClusters(data.clusterOf[i], data.clusterOf[j]))
        fail("near pair (" + std::to_string(i) + ", " + std::to_string(j) +
             ") between clusters that do not touch");
      if (data.values[k] == 0) fail("near pair stored with value 0");
    }
  }
  for (std::uint32_t a = 0; a < c; ++a)
    for (std::uint32_t b = a + 1; b < c; ++b)
      if (table.nearClusters(a, b) && data.clusterValues[table.clusterIndex(a, b)] != 0)
        fail("a value for touching clusters " + std::to_string(a) + " and " + std::to_string(b));
  data.cells = std::move(table._data.cells);
  table._data = std::move(data);
  return table;
}

bool ClusteredVisibilityTable::nearClusters(std::uint32_t a, std::uint32_t b) const {
  return (_data.cells[a] - _data.cells[b]).cwiseAbs().maxCoeff() <= 1;
}

bool ClusteredVisibilityTable::near(std::uint32_t i, std::uint32_t j) const {
  return i < sphereCount() && j < sphereCount() &&
         nearClusters(_data.clusterOf[i], _data.clusterOf[j]);
}

std::size_t ClusteredVisibilityTable::clusterIndex(std::uint32_t a, std::uint32_t b) const {
  const std::size_t c = _data.cells.size();
  return a * c - static_cast<std::size_t>(a) * (a + 1) / 2 + (b - a - 1);
}

std::uint8_t ClusteredVisibilityTable::quantized(std::uint32_t i, std::uint32_t j) const {
  const std::uint32_t n = sphereCount();
  if (i >= n || j >= n) return 0;
  if (i == j) return 255;
  if (i > j) std::swap(i, j);
  std::uint32_t a = _data.clusterOf[i], b = _data.clusterOf[j];
  if (nearClusters(a, b)) {
    const auto begin = _data.columns.begin() + _data.rowStart[i];
    const auto end = _data.columns.begin() + _data.rowStart[i + 1];
    const auto it = std::lower_bound(begin, end, j);
    return it != end && *it == j
               ? _data.values[static_cast<std::size_t>(it - _data.columns.begin())]
               : 0;
  }
  if (a > b) std::swap(a, b);
  return _data.clusterValues[clusterIndex(a, b)];
}

std::vector<float> ClusteredVisibilityTable::row(std::uint32_t focus) const {
  std::vector<float> out(sphereCount(), 0.0f);
  for (std::uint32_t j = 0; j < sphereCount(); ++j) out[j] = probability(focus, j);
  return out;
}

std::size_t ClusteredVisibilityTable::memoryBytes() const {
  const Data& d = _data;
  return sizeof(*this) +
         4 * (d.clusterOf.capacity() + d.rowStart.capacity() + d.columns.capacity()) +
         sizeof(Eigen::Vector3i) * d.cells.capacity() + d.values.capacity() +
         d.clusterValues.capacity();
}

}  // namespace camctl
