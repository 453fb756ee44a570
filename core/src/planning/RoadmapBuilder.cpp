#include "camctl/planning/RoadmapBuilder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <string>

#include "camctl/Error.h"
#include "camctl/geometry/ParallelFor.h"
#include "camctl/planning/SeedFill.h"

namespace camctl {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Radius of the portal (overlap circle) a candidate of radius rc would have with a
// selected sphere of radius rs at squared centre distance d2 (ch. 3 §2.1: "the sphere that
// maximally overlaps the previously selected spheres, creating the largest portals").
float portalRadius(float rc, float rs, float d2) {
  const float d = std::sqrt(d2);
  if (d <= std::abs(rc - rs)) return std::min(rc, rs);  // one inside the other
  const float s = (d2 + rc * rc - rs * rs) / (2.0f * d);
  return std::sqrt(std::max(0.0f, rc * rc - s * s));
}

// One grid of the construction (a fine region or the coarse grid): its candidates and the
// greedy selection, appending to `spheres` (which may already hold spheres of earlier
// grids: they cover cells and attract the overlap score like selected ones).
class GridPlacement {
 public:
  GridPlacement(const CollisionScene& scene, const OccupancyGrid& grid, float minRadius,
                float maxRadius, float margin, unsigned threads)
      : _grid(grid) {
    const std::size_t cells = grid.cellCount();
    _candidateOfCell.assign(cells, -1);
    std::vector<std::uint32_t> freeCells;
    for (std::size_t c = 0; c < cells; ++c)
      if (!grid.occupied(c)) freeCells.push_back(static_cast<std::uint32_t>(c));
    _freeCells = freeCells.size();
    // Candidate radius: the exact distance to the nearest triangle (searched up to r_max),
    // less the safety margin, clamped to r_max. Every triangle point inside the grid lies
    // in an occupied cell, so a cell centre with chessboard clearance k (cells) is at
    // least (k - 1/2)·Δx from any geometry inside the grid, and at least its distance to
    // the grid's faces from any outside it: where that bound reaches r_max + margin the
    // radius is r_max without a distance query (most of the open space).
    const float reachCells = (maxRadius + margin) / grid.cellSize();
    const Eigen::Vector3i last = grid.resolution() - Eigen::Vector3i::Ones();
    std::vector<float> radius(freeCells.size());
    parallelFor(
        freeCells.size(), threads,
        [&](std::size_t i) {
          const Eigen::Vector3i c = grid.cell(freeCells[i]);
          float bound = static_cast<float>(grid.clearance(freeCells[i])) - 0.5f;
          if (!grid.containsAllGeometry())
            bound = std::min(
                bound, 0.5f + static_cast<float>(std::min(c.minCoeff(), (last - c).minCoeff())));
          if (bound - 0.01f >= reachCells) {
            radius[i] = maxRadius;
            return;
          }
          const float clearance = scene.distance(grid.cellCenter(c), maxRadius + margin);
          radius[i] = std::min(clearance - margin, maxRadius);
        },
        64);
    for (std::size_t i = 0; i < freeCells.size(); ++i) {
      if (!(radius[i] >= minRadius) || !(radius[i] > 0.0f)) continue;
      _candidateOfCell[freeCells[i]] = static_cast<std::int32_t>(_centers.size());
      _centers.push_back(grid.cellCenter(grid.cell(freeCells[i])));
      _radii.push_back(radius[i]);
      _maxRadius = std::max(_maxRadius, radius[i]);
    }
    const std::size_t n = _centers.size();
    _score.assign(n, -1.0f);
    _alivePosition.resize(n);
    _alive.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      _alive[k] = static_cast<std::uint32_t>(k);
      _alivePosition[k] = static_cast<std::uint32_t>(k);
    }
  }

  std::size_t freeCells() const { return _freeCells; }
  std::size_t candidates() const { return _centers.size(); }

  // Lets an existing sphere delete the candidates it covers and score the others.
  void apply(const Sphere& s) {
    const float reach = s.radius + _maxRadius;
    Aabb box;
    box.extend(s.center - Eigen::Vector3f::Constant(reach));
    box.extend(s.center + Eigen::Vector3f::Constant(reach));
    Eigen::Vector3i lo, hi;
    if (_alive.empty() || !_grid.cellRange(box, lo, hi)) return;
    const float r2 = s.radius * s.radius;
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const std::int32_t k = _candidateOfCell[_grid.index(x, y, z)];
          if (k < 0 || _alivePosition[k] == kDead) continue;
          const float d2 = (_centers[k] - s.center).squaredNorm();
          if (d2 <= r2) {
            kill(static_cast<std::uint32_t>(k));  // its cell centre lies in the sphere
            continue;
          }
          const float touch = s.radius + _radii[k];
          if (d2 >= touch * touch) continue;
          const float score = portalRadius(_radii[k], s.radius, d2);
          if (score > _score[k]) {
            _score[k] = score;
            _queue.push({score, static_cast<std::uint32_t>(k)});
          }
        }
  }

  // Greedy selection until no candidate remains.
  void run(std::vector<Sphere>& spheres, std::mt19937_64& random,
           const std::function<void(float)>& progress) {
    const std::size_t total = _centers.size();
    std::size_t sinceReport = 0;
    while (!_alive.empty()) {
      std::uint32_t next = kDead;
      while (!_queue.empty()) {
        const Entry top = _queue.top();
        _queue.pop();
        if (_alivePosition[top.candidate] != kDead && _score[top.candidate] == top.score) {
          next = top.candidate;
          break;
        }
      }
      // No candidate overlaps the selected spheres: seed a new part of the free space
      // with a random candidate (the seed sphere of ch. 3 §2.1).
      if (next == kDead) next = _alive[random() % _alive.size()];
      const Sphere s{_centers[next], _radii[next]};
      spheres.push_back(s);
      apply(s);
      if (progress && ++sinceReport >= 64) {
        sinceReport = 0;
        progress(1.0f - static_cast<float>(_alive.size()) / static_cast<float>(total));
      }
    }
  }

 private:
  static constexpr std::uint32_t kDead = std::numeric_limits<std::uint32_t>::max();
  struct Entry {
    float score;
    std::uint32_t candidate;
    // Largest score first; ties go to the lower candidate index (deterministic order).
    bool operator<(const Entry& o) const {
      return score < o.score || (score == o.score && candidate > o.candidate);
    }
  };

  void kill(std::uint32_t k) {
    const std::uint32_t position = _alivePosition[k];
    const std::uint32_t last = _alive.back();
    _alive[position] = last;
    _alivePosition[last] = position;
    _alive.pop_back();
    _alivePosition[k] = kDead;
  }

  const OccupancyGrid& _grid;
  std::size_t _freeCells = 0;
  std::vector<std::int32_t> _candidateOfCell;
  std::vector<Eigen::Vector3f> _centers;
  std::vector<float> _radii;
  std::vector<float> _score;  // largest portal radius with a selected sphere; -1: none yet
  float _maxRadius = 0.0f;
  std::vector<std::uint32_t> _alive;          // live candidates, any order
  std::vector<std::uint32_t> _alivePosition;  // index into _alive, kDead once deleted
  std::priority_queue<Entry> _queue;          // lazy: stale entries are skipped
};

}  // namespace

RoadmapBuilder::RoadmapBuilder(const CollisionScene& scene, RoadmapSettings settings,
                               const CollisionScene* occluders)
    : _scene(scene), _occluders(occluders ? occluders : &scene), _settings(std::move(settings)) {
  _settings.validate();
  if (_scene.triangles().empty())
    throw Error("roadmap: the scene has no triangles (empty geometry)");
  _region = _settings.bounds ? *_settings.bounds : _scene.bounds();
  // Degenerate extents (a single floor quad) still get one layer of cells.
  for (int k = 0; k < 3; ++k)
    if (_region.max[k] - _region.min[k] < _settings.cellSize) {
      const float c = 0.5f * (_region.min[k] + _region.max[k]);
      _region.min[k] = std::min(_region.min[k], c - 0.5f * _settings.cellSize);
      _region.max[k] = std::max(_region.max[k], c + 0.5f * _settings.cellSize);
    }
  // Refuse oversized grids now rather than after minutes of work.
  OccupancyGrid::resolutionFor(_region, _settings.cellSize);
  for (const FineRegion& fine : _settings.fineRegions)
    OccupancyGrid::resolutionFor(fine.box, fine.cellSize);
}

float RoadmapBuilder::radiusMargin(float cellSize) const {
  const float extent =
      std::max(_region.min.cwiseAbs().maxCoeff(), _region.max.cwiseAbs().maxCoeff());
  return 1e-4f * cellSize + 8.0f * std::numeric_limits<float>::epsilon() * extent;
}

OccupancyGrid RoadmapBuilder::occupancy() const {
  return OccupancyGrid::build(_scene.triangles(), _region, _settings.cellSize, _settings.threads);
}

std::vector<Sphere> RoadmapBuilder::placeSpheres(RoadmapBuildInfo* info) const {
  const auto start = Clock::now();
  std::vector<Sphere> spheres;
  std::mt19937_64 random(_settings.seed);
  const std::size_t stages = _settings.fineRegions.size() + 1;
  for (std::size_t stage = 0; stage < stages; ++stage) {
    const bool coarse = stage + 1 == stages;
    const Aabb box = coarse ? _region : _settings.fineRegions[stage].box;
    const float dx = coarse ? _settings.cellSize : _settings.fineRegions[stage].cellSize;
    // r_max: the setting, else 4·Δx of this grid.
    const float maxRadius = _settings.maxRadius > 0.0f ? _settings.maxRadius : 4.0f * dx;
    const OccupancyGrid grid = OccupancyGrid::build(_scene.triangles(), box, dx, _settings.threads);
    GridPlacement placement(_scene, grid, _settings.minRadius, maxRadius, radiusMargin(dx),
                            _settings.threads);
    for (const Sphere& s : spheres) placement.apply(s);
    std::function<void(float)> report;
    if (_progress)
      report = [&](float f) {
        _progress("spheres", (static_cast<float>(stage) + f) / static_cast<float>(stages));
      };
    placement.run(spheres, random, report);
    if (coarse && info) {
      info->gridResolution = grid.resolution();
      info->occupiedCells = grid.occupiedCount();
    }
  }
  if (_progress) _progress("spheres", 1.0f);
  if (info) info->sphereSeconds = secondsSince(start);
  return spheres;
}

std::vector<Sphere> RoadmapBuilder::keepSeeded(std::vector<Sphere> spheres,
                                               RoadmapBuildInfo* info) const {
  SeedFill::Result fill =
      SeedFill::apply(std::move(spheres), _settings.seeds, _settings.seedReach(), &_scene);
  if (info) {
    info->droppedSpheres = fill.dropped;
    info->droppedVolumeShare = fill.droppedVolumeShare;
    info->unreachedSeeds = std::move(fill.unreachedSeeds);
  }
  return std::move(fill.kept);
}

OccupancyGrid RoadmapBuilder::visibilityGrid() const {
  const bool lists = _settings.rayCaster == VisibilityRayCaster::Grid;
  OccupancyGrid grid = OccupancyGrid::build(_occluders->triangles(), _region, _settings.cellSize,
                                            _settings.threads, lists);
  // Dense geometry (many triangles per occupied cell) makes each crossed cell expensive:
  // halve the visibility grid's cells (up to 4 times finer than Δx) while that is so.
  for (int refine = 2; lists && refine <= 4; refine *= 2) {
    const double perCell = static_cast<double>(grid.triangleReferences()) /
                           static_cast<double>(std::max<std::size_t>(1, grid.occupiedCount()));
    if (perCell <= 40.0 || grid.cellCount() * 8 > (std::size_t{1} << 24)) break;
    grid = OccupancyGrid::build(_occluders->triangles(), _region, _settings.cellSize / refine,
                                _settings.threads, lists);
  }
  return grid;
}

RoadmapVisibility RoadmapBuilder::computeVisibility(std::span<const Sphere> spheres,
                                                    RoadmapBuildInfo* info) const {
  const auto start = Clock::now();
  const OccupancyGrid grid = visibilityGrid();
  VisibilityOptions options;
  options.rays = _settings.visibilityRays;
  options.earlyOutRays = _settings.earlyOutRays;
  options.maxDistance = _settings.visibilityDistance * _region.diagonal();
  options.seed = _settings.seed;
  options.threads = _settings.threads;
  VisibilityStatistics statistics;
  std::function<void(float)> report;
  if (_progress) report = [&](float f) { _progress("visibility", f); };
  RoadmapVisibility table;
  if (_settings.storageFor(spheres.size()) == VisibilityStorage::Clustered) {
    // Clusters of clusterCells·Δx (ch. 3 §5's hierarchical table).
    table =
        ClusteredVisibilityTable::compute(spheres, *_occluders, &grid, options,
                                          _settings.clusterCells * _settings.cellSize, &statistics);
    if (report) report(1.0f);
  } else {
    table = VisibilityTable::compute(spheres, *_occluders, &grid, options, &statistics, report);
  }
  if (info) {
    info->visibilityDistance = options.maxDistance;
    info->visibilityPairs = statistics.pairs;
    info->earlyOutPairs = statistics.earlyOutPairs;
    info->rays = statistics.rays;
    info->raysWithoutBullet = statistics.raysWithoutBullet;
    info->bulletQueries = statistics.bulletQueries;
    info->visibilitySeconds = secondsSince(start);
  }
  return table;
}

Roadmap RoadmapBuilder::build() const {
  RoadmapBuildInfo info;
  info.settings = _settings;
  info.sceneFingerprint = _scene.triangles().fingerprint();
  info.sceneTriangles = _scene.triangles().triangleCount();
  if (_occluders != &_scene) info.occluderFingerprint = _occluders->triangles().fingerprint();
  std::vector<Sphere> spheres = keepSeeded(placeSpheres(&info), &info);
  RoadmapVisibility visibility = computeVisibility(spheres, &info);
  return Roadmap(std::move(spheres), std::move(visibility), std::move(info));
}

}  // namespace camctl
