#include "camctl/color/ReferenceClusters.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "camctl/Error.h"

namespace camctl {

ReferenceClusters clusterReferences(std::span<const ColorCorrespondence> correspondences,
                                    double radius) {
  if (!std::isfinite(radius) || radius < 0.0) {
    std::ostringstream message;
    message << "reference clustering: the radius must be a finite value >= 0, got " << radius;
    throw Error(message.str());
  }
  validateCorrespondences(correspondences, "reference clustering");

  constexpr std::size_t kUnassigned = std::numeric_limits<std::size_t>::max();
  ReferenceClusters clusters;
  clusters.clusterOf.assign(correspondences.size(), kUnassigned);
  const double radiusSquared = radius * radius;
  // Sources hashed into cells of the radius' size, so a seed looks at the 27 cells around
  // it instead of every correspondence: near-linear for 10⁶ correspondences, and the same
  // clusters as the plain scan (members are summed in input order).
  const double cell = radius > 0.0 ? radius : 1.0;
  const auto key = [cell](const Eigen::Vector3d& p, int dx, int dy, int dz) {
    const auto c = [cell](double v, int d) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / cell)) + d) &
             0x1fffff;
    };
    return c(p.x(), dx) << 42 | c(p.y(), dy) << 21 | c(p.z(), dz);
  };
  struct Mix {  // splitmix64's finalizer: the packed cell coordinates spread over buckets
    std::size_t operator()(std::uint64_t k) const {
      k = (k ^ (k >> 30)) * 0xbf58476d1ce4e5b9ULL;
      k = (k ^ (k >> 27)) * 0x94d049bb133111ebULL;
      return static_cast<std::size_t>(k ^ (k >> 31));
    }
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>, Mix> cells;
  for (std::size_t i = 0; i < correspondences.size(); ++i)
    cells[key(correspondences[i].source, 0, 0, 0)].push_back(i);
  std::vector<std::size_t> members;
  for (std::size_t seed = 0; seed < correspondences.size(); ++seed) {
    if (clusters.clusterOf[seed] != kUnassigned) continue;
    const std::size_t cluster = clusters.references.size();
    const Eigen::Vector3d& center = correspondences[seed].source;
    members.clear();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto found = cells.find(key(center, dx, dy, dz));
          if (found == cells.end()) continue;
          for (const std::size_t i : found->second)
            if (clusters.clusterOf[i] == kUnassigned &&
                (correspondences[i].source - center).squaredNorm() <= radiusSquared)
              members.push_back(i);
        }
    std::sort(members.begin(), members.end());
    members.erase(std::unique(members.begin(), members.end()), members.end());
    Eigen::Vector3d sourceSum = Eigen::Vector3d::Zero();
    Eigen::Vector3d vectorSum = Eigen::Vector3d::Zero();
    for (const std::size_t i : members) {
      clusters.clusterOf[i] = cluster;
      sourceSum += correspondences[i].source;
      vectorSum += correspondences[i].vector();
    }
    if (members.size() == 1) {  // keep a lone reference bit-exact
      clusters.references.push_back(correspondences[seed]);
      continue;
    }
    const Eigen::Vector3d source = sourceSum / static_cast<double>(members.size());
    const Eigen::Vector3d vector = vectorSum / static_cast<double>(members.size());
    clusters.references.push_back({source, source + vector});
  }
  return clusters;
}

}  // namespace camctl
