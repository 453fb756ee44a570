#pragma once
// Path shrinking (thesis ch. 3 §2.3, Fig. 5): each portal point x_i moves to where the line
// x_{i−1}x_{i+1} crosses its portal's plane, clamped into the portal circle (kept a margin
// inside the rim). Neighbouring points closer than ε (two overlapping portals, Fig. 5b) are
// updated together from their outer neighbours so they cannot lock each other. A portal
// that no longer constrains the path (Fig. 5c: it lies in the tube of its neighbours; here
// exactly: the segment between its neighbours stays in the free spheres) is dropped.
#include <span>
#include <vector>

#include "camctl/planning/CoarsePlanner.h"
#include "camctl/planning/PathPoint.h"

namespace camctl {

class PathShrinker {
 public:
  // Works in the planner's free roadmap with its margin and merge distance.
  // With occluders, dropped portals must also leave the straightened segment clear of them.
  explicit PathShrinker(const CoarsePlanner& planner, const DynamicOccluders* occluders = nullptr)
      : _planner(planner), _occluders(occluders) {}

  // One pass over the portal points of `path` (other points stay); returns the largest move.
  float iterate(std::vector<PathPoint>& path) const;
  // Drops portal points whose neighbours see each other through the free spheres
  // (Fig. 5c), where both spheres of the portal have the same exact visibility (0 or 1:
  // the straighter segment sees the focus as much); returns how many.
  std::size_t dropRedundant(std::vector<PathPoint>& path, std::span<const float> visibility) const;

  // True if the segment a→b lies inside the union of the usable free spheres (exact
  // interval cover of the spheres met along it).
  bool segmentInside(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const;

 private:
  Eigen::Vector3f target(const PathPoint& point, const Eigen::Vector3f& previous,
                         const Eigen::Vector3f& next) const;

  const CoarsePlanner& _planner;
  const DynamicOccluders* _occluders;
};

}  // namespace camctl
