#include "camctl/planning/Roadmap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "camctl/Error.h"

namespace camctl {

Roadmap::Roadmap(std::vector<Sphere> spheres, RoadmapVisibility visibility, RoadmapBuildInfo info)
    : _spheres(std::move(spheres)), _visibility(std::move(visibility)), _info(std::move(info)) {
  if (_spheres.size() >= std::numeric_limits<std::uint32_t>::max())
    throw Error("roadmap: too many spheres");
  for (std::size_t i = 0; i < _spheres.size(); ++i) {
    const Sphere& s = _spheres[i];
    if (!s.center.allFinite() || !std::isfinite(s.radius) || !(s.radius > 0.0f))
      throw Error("roadmap: sphere " + std::to_string(i) + " is not finite or has radius ≤ 0");
  }
  if (_visibility.sphereCount() != 0 && _visibility.sphereCount() != _spheres.size())
    throw Error("roadmap: the visibility table is for " +
                std::to_string(_visibility.sphereCount()) + " spheres, the roadmap has " +
                std::to_string(_spheres.size()));
  for (const Sphere& s : _spheres) {
    _bounds.extend(s.center - Eigen::Vector3f::Constant(s.radius));
    _bounds.extend(s.center + Eigen::Vector3f::Constant(s.radius));
  }
  buildLookup();
  buildPortals();
}

void Roadmap::buildLookup() {
  _lookupStart.clear();
  _lookupList.clear();
  _lookupResolution.setZero();
  if (_spheres.empty()) return;
  // Cells about a typical sphere diameter: a sphere overlaps few cells, a cell few spheres.
  double meanRadius = 0.0;
  for (const Sphere& s : _spheres) meanRadius += s.radius;
  meanRadius /= static_cast<double>(_spheres.size());
  const Eigen::Vector3f size = _bounds.size();
  const double budget = 8.0 * static_cast<double>(_spheres.size()) + 64.0;
  double cell = 2.0 * meanRadius;
  // Grow the cell until the grid has at most `budget` cells.
  auto cellsFor = [&](double c) {
    double count = 1.0;
    for (int k = 0; k < 3; ++k) count *= std::max(1.0, std::ceil(size[k] / c));
    return count;
  };
  while (cellsFor(cell) > budget) cell *= 1.25;
  _lookupCell = static_cast<float>(cell);
  for (int k = 0; k < 3; ++k)
    _lookupResolution[k] = static_cast<int>(std::max(1.0, std::ceil(size[k] / cell)));
  _lookupOrigin = _bounds.min;

  const std::size_t cells = static_cast<std::size_t>(_lookupResolution.prod());
  std::vector<std::uint32_t> count(cells + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    for (std::uint32_t i = 0; i < _spheres.size(); ++i) {
      Eigen::Vector3i lo, hi;
      lookupRange(_spheres[i], lo, hi);
      for (int z = lo.z(); z <= hi.z(); ++z)
        for (int y = lo.y(); y <= hi.y(); ++y)
          for (int x = lo.x(); x <= hi.x(); ++x) {
            const std::size_t c = lookupIndex(x, y, z);
            if (pass == 0)
              ++count[c + 1];
            else
              _lookupList[count[c]++] = i;
          }
    }
    if (pass == 0) {
      for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
      _lookupStart = count;
      _lookupList.resize(count[cells]);
    }
  }
}

void Roadmap::lookupRange(const Sphere& s, Eigen::Vector3i& lo, Eigen::Vector3i& hi) const {
  for (int k = 0; k < 3; ++k) {
    const float last = static_cast<float>(_lookupResolution[k] - 1);
    const float a = (s.center[k] - s.radius - _lookupOrigin[k]) / _lookupCell;
    const float b = (s.center[k] + s.radius - _lookupOrigin[k]) / _lookupCell;
    lo[k] = static_cast<int>(std::clamp(std::floor(a), 0.0f, last));
    hi[k] = static_cast<int>(std::clamp(std::floor(b), 0.0f, last));
  }
}

std::size_t Roadmap::lookupIndex(int x, int y, int z) const {
  return (static_cast<std::size_t>(z) * _lookupResolution.y() + y) * _lookupResolution.x() + x;
}

void Roadmap::buildPortals() {
  _portals.clear();
  const std::uint32_t n = static_cast<std::uint32_t>(_spheres.size());
  // Overlapping pairs (i < j) through the lookup grid, in order of (i, j).
  std::vector<std::uint32_t> seen(n, std::numeric_limits<std::uint32_t>::max());
  std::vector<std::uint32_t> neighbours;
  for (std::uint32_t i = 0; i < n; ++i) {
    const Sphere& s = _spheres[i];
    neighbours.clear();
    Eigen::Vector3i lo, hi;
    lookupRange(s, lo, hi);
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const std::size_t c = lookupIndex(x, y, z);
          for (std::uint32_t k = _lookupStart[c]; k < _lookupStart[c + 1]; ++k) {
            const std::uint32_t j = _lookupList[k];
            if (j <= i || seen[j] == i) continue;
            seen[j] = i;
            neighbours.push_back(j);
          }
        }
    std::sort(neighbours.begin(), neighbours.end());
    for (const std::uint32_t j : neighbours) {
      std::optional<Portal> portal = overlapCircle(s, _spheres[j]);
      if (!portal) continue;
      portal->spheres[0] = i;
      portal->spheres[1] = j;
      _portals.push_back(*portal);
    }
  }
  if (_portals.size() >= std::numeric_limits<std::uint32_t>::max())
    throw Error("roadmap: too many portals");
  // Per-sphere portal lists (CSR); portals are visited in increasing order.
  _portalStart.assign(n + 1, 0);
  for (const Portal& p : _portals) {
    ++_portalStart[p.spheres[0] + 1];
    ++_portalStart[p.spheres[1] + 1];
  }
  for (std::uint32_t i = 0; i < n; ++i) _portalStart[i + 1] += _portalStart[i];
  _portalList.resize(_portalStart[n]);
  std::vector<std::uint32_t> fill(_portalStart.begin(), _portalStart.end() - 1);
  for (std::uint32_t k = 0; k < _portals.size(); ++k) {
    _portalList[fill[_portals[k].spheres[0]]++] = k;
    _portalList[fill[_portals[k].spheres[1]]++] = k;
  }
}

std::span<const std::uint32_t> Roadmap::portalsOf(std::uint32_t sphere) const {
  if (sphere >= _spheres.size()) return {};
  return std::span<const std::uint32_t>(_portalList)
      .subspan(_portalStart[sphere], _portalStart[sphere + 1] - _portalStart[sphere]);
}

std::vector<RoadmapEdge> Roadmap::edgesFrom(std::uint32_t node) const {
  std::vector<RoadmapEdge> edges;
  if (node >= _portals.size()) return edges;
  forEachEdge(node, [&](const RoadmapEdge& e) { edges.push_back(e); });
  return edges;
}

std::size_t Roadmap::edgeCount() const {
  std::size_t count = 0;
  for (std::uint32_t s = 0; s < _spheres.size(); ++s) {
    const std::size_t k = _portalStart[s + 1] - _portalStart[s];
    count += k * (k > 0 ? k - 1 : 0) / 2;
  }
  return count;
}

std::vector<std::uint32_t> Roadmap::containingSpheres(const Eigen::Vector3f& p) const {
  std::vector<std::uint32_t> result;
  if (_lookupStart.empty() || !p.allFinite() || !_bounds.contains(p)) return result;
  Eigen::Vector3i c, unused;
  lookupRange(Sphere{p, 0.0f}, c, unused);
  const std::size_t cell = lookupIndex(c.x(), c.y(), c.z());
  for (std::uint32_t k = _lookupStart[cell]; k < _lookupStart[cell + 1]; ++k)
    if (_spheres[_lookupList[k]].contains(p)) result.push_back(_lookupList[k]);
  return result;  // the lists are filled in sphere order, so this is increasing
}

std::optional<std::uint32_t> Roadmap::sphereAt(const Eigen::Vector3f& p) const {
  std::optional<std::uint32_t> best;
  float bestDepth = -std::numeric_limits<float>::infinity();
  for (const std::uint32_t s : containingSpheres(p)) {
    const float depth = _spheres[s].radius - (p - _spheres[s].center).norm();
    if (depth > bestDepth) {
      bestDepth = depth;
      best = s;
    }
  }
  return best;
}

std::vector<PointConnection> Roadmap::connect(const Eigen::Vector3f& p) const {
  std::vector<PointConnection> connections;
  for (const std::uint32_t s : containingSpheres(p))
    for (const std::uint32_t node : portalsOf(s))
      connections.push_back({node, s, (_portals[node].center - p).norm()});
  return connections;
}

std::size_t Roadmap::memoryBytes() const {
  return sizeof(*this) + _spheres.capacity() * sizeof(Sphere) +
         _portals.capacity() * sizeof(Portal) +
         4 * (_portalStart.capacity() + _portalList.capacity() + _lookupStart.capacity() +
              _lookupList.capacity()) +
         _visibility.memoryBytes() - sizeof(RoadmapVisibility);
}

}  // namespace camctl
