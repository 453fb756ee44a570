#pragma once
// The visibility-aware roadmap (thesis ch. 3 §2.1, Fig. 2): overlapping spheres covering
// the free space, the portals (overlap circles) between them, and a graph with a node at
// each portal centre. A node is connected to every other portal node of either of its two
// spheres, so each edge lies inside one sphere and travelling along edges never leaves the
// free space. The visibility table (per-pair or clustered, RoadmapVisibility) gives p_ij for
// the planner (ch. 3 eq. 1).
//
// A value type: spheres + visibility + build info are its state; portals, graph and the
// point lookup are derived from the spheres in the constructor.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "camctl/geometry/Aabb.h"
#include "camctl/planning/RoadmapBuildInfo.h"
#include "camctl/planning/RoadmapVisibility.h"
#include "camctl/planning/Sphere.h"

namespace camctl {

// A graph edge between two portal nodes, inside `sphere`.
struct RoadmapEdge {
  std::uint32_t from = 0;
  std::uint32_t to = 0;
  std::uint32_t sphere = 0;
  float length = 0.0f;
};

// An edge joining a free point (a start or end position) to the graph: from the point to
// portal node `node` of a sphere containing the point.
struct PointConnection {
  std::uint32_t node = 0;
  std::uint32_t sphere = 0;
  float length = 0.0f;
};

class Roadmap {
 public:
  Roadmap() = default;
  // Throws camctl::Error if a sphere is not finite or has a radius ≤ 0, or if the table
  // is not for this many spheres (an empty table is accepted: all visibility reads 0).
  explicit Roadmap(std::vector<Sphere> spheres, RoadmapVisibility visibility = {},
                   RoadmapBuildInfo info = {});

  std::span<const Sphere> spheres() const { return _spheres; }
  std::size_t sphereCount() const { return _spheres.size(); }
  const RoadmapVisibility& visibility() const { return _visibility; }
  const RoadmapBuildInfo& info() const { return _info; }

  // Graph nodes are portals: node k sits at portals()[k].center.
  std::span<const Portal> portals() const { return _portals; }
  std::size_t nodeCount() const { return _portals.size(); }
  // The portals (nodes) of a sphere, increasing.
  std::span<const std::uint32_t> portalsOf(std::uint32_t sphere) const;

  // Calls f(RoadmapEdge) for every edge leaving `node`: to the other portal nodes of its
  // first sphere, then of its second.
  template <typename F>
  void forEachEdge(std::uint32_t node, F&& f) const;
  std::vector<RoadmapEdge> edgesFrom(std::uint32_t node) const;
  std::size_t edgeCount() const;  // undirected

  // The spheres containing p, increasing (empty: p is outside the roadmap).
  std::vector<std::uint32_t> containingSpheres(const Eigen::Vector3f& p) const;
  // The containing sphere in which p lies deepest (largest radius − distance).
  std::optional<std::uint32_t> sphereAt(const Eigen::Vector3f& p) const;
  // How a start or end point joins the graph: an edge to every portal node of every
  // sphere containing p (empty if p lies in no sphere). Two points in one common sphere
  // are also joined directly; that edge is the planner's to add.
  std::vector<PointConnection> connect(const Eigen::Vector3f& p) const;

  Aabb bounds() const { return _bounds; }  // of the spheres
  // Everything the roadmap holds in memory, visibility included (Table 1 "Memory").
  std::size_t memoryBytes() const;

  bool operator==(const Roadmap& o) const {
    return _spheres == o._spheres && _visibility == o._visibility && _info == o._info;
  }

 private:
  void buildLookup();
  void buildPortals();
  // The lookup cells overlapping the sphere's bounding box (clamped to the grid).
  void lookupRange(const Sphere& s, Eigen::Vector3i& lo, Eigen::Vector3i& hi) const;
  std::size_t lookupIndex(int x, int y, int z) const;

  std::vector<Sphere> _spheres;
  RoadmapVisibility _visibility;
  RoadmapBuildInfo _info;

  std::vector<Portal> _portals;
  std::vector<std::uint32_t> _portalStart;  // per sphere, into _portalList
  std::vector<std::uint32_t> _portalList;
  Aabb _bounds;

  // Point lookup: a uniform grid over the spheres' bounds listing the overlapping spheres.
  Eigen::Vector3f _lookupOrigin = Eigen::Vector3f::Zero();
  float _lookupCell = 1.0f;
  Eigen::Vector3i _lookupResolution = Eigen::Vector3i::Zero();
  std::vector<std::uint32_t> _lookupStart;
  std::vector<std::uint32_t> _lookupList;
};

template <typename F>
void Roadmap::forEachEdge(std::uint32_t node, F&& f) const {
  const Portal& portal = _portals[node];
  for (const std::uint32_t sphere : portal.spheres)
    for (const std::uint32_t other : portalsOf(sphere))
      if (other != node)
        f(RoadmapEdge{node, other, sphere, (_portals[other].center - portal.center).norm()});
}

}  // namespace camctl
