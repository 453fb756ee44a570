#include "camctl/planning/VisibilityTable.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <thread>

#include "camctl/Error.h"
#include "camctl/geometry/ParallelFor.h"
#include "camctl/planning/VisibilityEstimator.h"

namespace camctl {
namespace {

std::uint8_t quantize(float p) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(p, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

void VisibilityOptions::validate(std::size_t spheres) const {
  if (rays < 1) throw Error("visibility: at least one ray per pair is needed");
  if (earlyOutRays > rays) throw Error("visibility: more early-out rays than rays per pair");
  if (!std::isfinite(maxDistance) || maxDistance < 0.0f)
    throw Error("visibility: the maximal visibility distance must be a number ≥ 0");
  if (spheres >= std::numeric_limits<std::uint32_t>::max())
    throw Error("visibility: too many spheres");
}

VisibilityTable VisibilityTable::compute(std::span<const Sphere> spheres,
                                         const CollisionScene& scene, const OccupancyGrid* grid,
                                         const VisibilityOptions& options,
                                         VisibilityStatistics* statistics,
                                         const std::function<void(float)>& progress) {
  options.validate(spheres.size());
  const auto start = std::chrono::steady_clock::now();
  const std::uint32_t n = static_cast<std::uint32_t>(spheres.size());
  const double reach2 = static_cast<double>(options.maxDistance) * options.maxDistance;
  auto within = [&](std::uint32_t i, std::uint32_t j) {
    return (spheres[i].center - spheres[j].center).cast<double>().squaredNorm() <= reach2;
  };

  std::uint64_t totalPairs = 0;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j) totalPairs += within(i, j);

  // Each row i (pairs i < j) is computed by one worker from seeds of (seed, i, j) alone,
  // so the table is the same for every thread count and schedule.
  std::vector<std::vector<std::uint32_t>> rowColumns(n);
  std::vector<std::vector<std::uint8_t>> rowValues(n);
  std::atomic<std::uint64_t> doneRays{0}, doneWithoutBullet{0}, doneQueries{0}, doneEarly{0},
      donePairs{0};
  const std::thread::id caller = std::this_thread::get_id();
  auto lastReport = std::chrono::steady_clock::now();
  const VisibilityEstimator estimator(scene, grid);
  parallelFor(
      n, options.threads,
      [&](std::size_t row) {
        const std::uint32_t i = static_cast<std::uint32_t>(row);
        std::uint64_t rays = 0, withoutBullet = 0, queries = 0, early = 0, pairs = 0;
        for (std::uint32_t j = i + 1; j < n; ++j) {
          if (!within(i, j)) continue;
          const VisibilitySample s =
              estimator.estimate(spheres[i], spheres[j], options.rays, options.earlyOutRays,
                                 VisibilityEstimator::pairSeed(options.seed, i, j));
          ++pairs;
          rays += s.rays;
          withoutBullet += s.withoutBullet;
          queries += s.bulletQueries;
          early += s.rays < options.rays;
          const std::uint8_t q = quantize(s.probability());
          if (q == 0) continue;
          rowColumns[i].push_back(j);
          rowValues[i].push_back(q);
        }
        doneRays += rays;
        doneWithoutBullet += withoutBullet;
        doneQueries += queries;
        doneEarly += early;
        const std::uint64_t done = donePairs += pairs;
        if (progress && std::this_thread::get_id() == caller) {
          const auto now = std::chrono::steady_clock::now();
          if (now - lastReport > std::chrono::milliseconds(100)) {
            lastReport = now;
            progress(totalPairs ? static_cast<float>(done) / totalPairs : 1.0f);
          }
        }
      },
      1);
  if (progress) progress(1.0f);

  std::uint64_t nonZero = 0;
  for (const auto& c : rowColumns) nonZero += c.size();
  const std::uint64_t denseBytes = static_cast<std::uint64_t>(n) * (n > 0 ? n - 1 : 0) / 2;
  const std::uint64_t sparseBytes = 4ull * (n + 1) + 5ull * nonZero;
  if (nonZero >= std::numeric_limits<std::uint32_t>::max() && denseBytes > sparseBytes)
    throw Error("visibility: too many visible pairs to store");

  VisibilityTable table;
  table._data.spheres = n;
  table._data.maxDistance = options.maxDistance;
  if (denseBytes <= sparseBytes) {
    table._data.layout = Layout::Dense;
    table._data.values.assign(denseBytes, 0);
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < rowColumns[i].size(); ++k)
        table._data.values[denseIndex(n, i, rowColumns[i][k])] = rowValues[i][k];
  } else {
    table._data.layout = Layout::Sparse;
    table._data.rowStart.reserve(n + 1);
    table._data.columns.reserve(nonZero);
    table._data.values.reserve(nonZero);
    table._data.rowStart.push_back(0);
    for (std::uint32_t i = 0; i < n; ++i) {
      table._data.columns.insert(table._data.columns.end(), rowColumns[i].begin(),
                                 rowColumns[i].end());
      table._data.values.insert(table._data.values.end(), rowValues[i].begin(), rowValues[i].end());
      table._data.rowStart.push_back(static_cast<std::uint32_t>(table._data.columns.size()));
    }
  }
  if (statistics) {
    statistics->pairs = donePairs;
    statistics->earlyOutPairs = doneEarly;
    statistics->rays = doneRays;
    statistics->raysWithoutBullet = doneWithoutBullet;
    statistics->bulletQueries = doneQueries;
    statistics->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return table;
}

VisibilityTable VisibilityTable::fromData(Data data) {
  auto fail = [](const std::string& what) { throw Error("visibility table: " + what); };
  const std::uint64_t n = data.spheres;
  if (!std::isfinite(data.maxDistance) || data.maxDistance < 0.0f)
    fail("the visibility distance is not a number ≥ 0");
  if (data.layout == Layout::Dense) {
    if (!data.rowStart.empty() || !data.columns.empty()) fail("dense table with row lists");
    if (data.values.size() != n * (n > 0 ? n - 1 : 0) / 2)
      fail("dense table of the wrong size for " + std::to_string(n) + " spheres");
  } else if (data.layout == Layout::Sparse) {
    if (data.rowStart.size() != n + 1) fail("sparse table without a row start per sphere");
    if (data.rowStart.front() != 0 || data.rowStart.back() != data.columns.size() ||
        data.columns.size() != data.values.size())
      fail("sparse table whose rows do not match its entries");
    for (std::uint64_t i = 0; i < n; ++i) {
      const std::uint32_t b = data.rowStart[i], e = data.rowStart[i + 1];
      if (e < b) fail("sparse table with decreasing row starts");
      for (std::uint32_t k = b; k < e; ++k) {
        const std::uint32_t j = data.columns[k];
        if (j <= i || j >= n || (k > b && j <= data.columns[k - 1]))
          fail("sparse table with a column out of order or range in row " + std::to_string(i));
      }
    }
  } else {
    fail("unknown storage layout");
  }
  VisibilityTable table;
  table._data = std::move(data);
  return table;
}

std::uint8_t VisibilityTable::quantized(std::uint32_t i, std::uint32_t j) const {
  const std::uint32_t n = _data.spheres;
  if (i >= n || j >= n) return 0;
  if (i == j) return 255;
  if (i > j) std::swap(i, j);
  if (_data.layout == Layout::Dense) return _data.values[denseIndex(n, i, j)];
  const auto begin = _data.columns.begin() + _data.rowStart[i];
  const auto end = _data.columns.begin() + _data.rowStart[i + 1];
  const auto it = std::lower_bound(begin, end, j);
  return it != end && *it == j ? _data.values[it - _data.columns.begin()] : 0;
}

std::vector<float> VisibilityTable::row(std::uint32_t focus) const {
  const std::uint32_t n = _data.spheres;
  std::vector<float> out(n, 0.0f);
  if (focus >= n) return out;
  if (_data.layout == Layout::Dense) {
    for (std::uint32_t j = 0; j < n; ++j) out[j] = probability(focus, j);
    return out;
  }
  for (std::uint32_t i = 0; i < focus; ++i) out[i] = probability(i, focus);
  out[focus] = 1.0f;
  for (std::uint32_t k = _data.rowStart[focus]; k < _data.rowStart[focus + 1]; ++k)
    out[_data.columns[k]] = _data.values[k] * (1.0f / 255.0f);
  return out;
}

std::size_t VisibilityTable::nonZeroPairs() const {
  return static_cast<std::size_t>(std::count_if(_data.values.begin(), _data.values.end(),
                                                [](std::uint8_t v) { return v != 0; }));
}

std::size_t VisibilityTable::memoryBytes() const {
  return sizeof(*this) + _data.values.capacity() + 4 * _data.columns.capacity() +
         4 * _data.rowStart.capacity();
}

}  // namespace camctl
