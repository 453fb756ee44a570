#pragma once
// Path refinement in spheres of partial visibility (thesis ch. 3 §2.2 "Path Refinement",
// Fig. 4). For each stretch of the path through a sphere with 0 < p(S, S_f) < 1, an
// occlusion map seen from the focus f_p is searched with A* on 8-connected pixels
// (c: 2D distance, u: the mean of the two pixel visibilities) from the projection s^2D of
// the entry point x_i to the projection e^2D of the exit point x_{i+1}. Border points,
// where the 2D path changes between hidden and visible, are lifted to 3D as the closest
// point on their view line (inside the sphere) to x_i or x_{i+1}, whichever gives the
// shorter path; hidden stretches are then straight (the shortest way through the hidden
// part), and visible stretches get points inserted where the 2D path bends, each lifted
// as the closest point on its view line to the line through its 3D neighbours.
#include <span>
#include <unordered_map>
#include <vector>

#include "camctl/planning/DynamicOccluders.h"
#include "camctl/planning/OcclusionMapSource.h"
#include "camctl/planning/PathPoint.h"
#include "camctl/planning/Roadmap.h"

namespace camctl {

struct RefinementStatistics {
  std::size_t refinedSpheres = 0;
  std::size_t occlusionMaps = 0;  // rendered (maps are cached per sphere for one focus)
  std::size_t borderPoints = 0;
  std::size_t insertedPoints = 0;
};

class PathRefiner {
 public:
  // `spheres`: the roadmap the path travels in (free roadmap); `visibility`: p(S, S_f) of
  // every sphere for the focus; both and the source must outlive the refiner.
  PathRefiner(const Roadmap& spheres, std::span<const float> visibility, OcclusionMapSource& source,
              const Eigen::Vector3f& focus, int mapSize, float margin,
              const DynamicOccluders* occluders = nullptr);

  // The anchors (start, portal points, end) with refined points inserted between those
  // that bound a stretch through a sphere of partial visibility.
  std::vector<PathPoint> refine(std::span<const PathPoint> anchors);

  const RefinementStatistics& statistics() const { return _statistics; }
  // The occlusion map of a sphere (rendered on first use), or null if the focus is inside it.
  const OcclusionMap* map(std::uint32_t sphere);

 private:
  void refineStretch(const PathPoint& entry, const PathPoint& exit, std::vector<PathPoint>& out);

  const Roadmap& _spheres;
  std::span<const float> _visibility;
  OcclusionMapSource& _source;
  Eigen::Vector3f _focus;
  int _mapSize;
  float _margin;
  const DynamicOccluders* _occluders;
  std::unordered_map<std::uint32_t, std::optional<OcclusionMap>> _maps;
  RefinementStatistics _statistics;
};

}  // namespace camctl
