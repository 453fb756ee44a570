#pragma once
// How a roadmap was built: its settings, the scene it belongs to and the figures of thesis
// ch. 3 Table 1 (grid resolution, visibility distance, precomputation time). Stored in the
// roadmap file.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "camctl/planning/RoadmapSettings.h"

namespace camctl {

struct RoadmapBuildInfo {
  RoadmapSettings settings;
  std::uint64_t sceneFingerprint = 0;  // TriangleSoup::fingerprint() of the scene
  std::uint64_t sceneTriangles = 0;
  Eigen::Vector3i gridResolution = Eigen::Vector3i::Zero();  // coarse grid, cells per axis
  std::uint64_t occupiedCells = 0;                           // coarse grid
  float visibilityDistance = 0.0f;  // absolute: settings fraction × region diagonal
  double sphereSeconds = 0.0;       // grid, candidates, greedy placement
  double visibilitySeconds = 0.0;
  std::uint64_t visibilityPairs = 0;
  std::uint64_t earlyOutPairs = 0;
  std::uint64_t rays = 0;
  std::uint64_t raysWithoutBullet = 0;
  std::uint64_t bulletQueries = 0;
  // The seed fill (settings.seeds): spheres dropped as not connected to any seed, and their
  // share of the summed sphere volume (each sphere's own volume, overlaps counted in
  // every sphere; 0 without seeds). unreachedSeeds: indices into settings.seeds of the
  // seeds that reached no sphere (ignored, see RoadmapSettings::seedReach()).
  std::uint64_t droppedSpheres = 0;
  double droppedVolumeShare = 0.0;
  std::vector<std::uint32_t> unreachedSeeds{};
  // TriangleSoup::fingerprint() of the separate occluder scene the visibility was computed
  // against (RoadmapBuilder's occluders), 0: the collision scene.
  std::uint64_t occluderFingerprint = 0;

  bool operator==(const RoadmapBuildInfo&) const = default;
};

}  // namespace camctl
