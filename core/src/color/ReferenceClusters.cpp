#include "camctl/color/ReferenceClusters.h"

#include <cmath>
#include <limits>
#include <sstream>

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
  for (std::size_t seed = 0; seed < correspondences.size(); ++seed) {
    if (clusters.clusterOf[seed] != kUnassigned) continue;
    const std::size_t cluster = clusters.references.size();
    const Eigen::Vector3d& center = correspondences[seed].source;
    Eigen::Vector3d sourceSum = Eigen::Vector3d::Zero();
    Eigen::Vector3d vectorSum = Eigen::Vector3d::Zero();
    std::size_t members = 0;
    for (std::size_t i = seed; i < correspondences.size(); ++i) {
      if (clusters.clusterOf[i] != kUnassigned) continue;
      if ((correspondences[i].source - center).squaredNorm() > radiusSquared) continue;
      clusters.clusterOf[i] = cluster;
      sourceSum += correspondences[i].source;
      vectorSum += correspondences[i].vector();
      ++members;
    }
    if (members == 1) {  // keep a lone reference bit-exact
      clusters.references.push_back(correspondences[seed]);
      continue;
    }
    const Eigen::Vector3d source = sourceSum / static_cast<double>(members);
    const Eigen::Vector3d vector = vectorSum / static_cast<double>(members);
    clusters.references.push_back({source, source + vector});
  }
  return clusters;
}

}  // namespace camctl
