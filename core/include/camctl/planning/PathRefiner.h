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
//
// The shrinking re-runs the refinement after each iteration (§2.3) with the same focus:
// one refiner caches the maps per sphere and the pixel paths per (sphere, entry pixel,
// exit pixel), so a stretch whose ends stay in their pixels is not searched again, and a
// stretch whose ends share a pixel needs no map at all.
//
// A stretch whose straight 2D line (every pixel it crosses) is visible is kept straight:
// the pixel A* would find a path of no hidden cost too, only bent along the 8 pixel
// directions, so the straight segment (inside the convex sphere) sees the focus as much
// and is shorter. Sources that classify single pixels (ray casting) answer this from the
// line's pixels alone, before (and often instead of) a whole map.
#include <cstdint>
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
  std::size_t occlusionMaps = 0;      // rendered (maps are cached per sphere for one focus)
  std::size_t mapSearches = 0;        // pixel A* runs (cached per sphere, entry and exit pixel)
  std::size_t straightStretches = 0;  // stretches whose straight 2D line is all visible
  std::size_t borderPoints = 0;
  std::size_t insertedPoints = 0;
  // Wall-clock time (steady clock) of the parts, for benchmarks.
  double mapMs = 0.0;     // rendering maps
  double probeMs = 0.0;   // the straight-line tests (single pixels)
  double searchMs = 0.0;  // the pixel A*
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
  // The minimum-cost 8-connected pixel path (pixel indices y·n + x) from `from` to `to` in
  // the sphere's map, as the refinement searches it; empty if there is none (or no map).
  std::vector<int> pixelPath(std::uint32_t sphere, int from, int to);

 private:
  void refineStretch(const PathPoint& entry, const PathPoint& exit, std::vector<PathPoint>& out);
  // True if every pixel the 2D segment a→b (pixel coordinates) crosses is Visible.
  bool straightVisible(std::uint32_t sphere, const OcclusionMapView& view, const Eigen::Vector2f& a,
                       const Eigen::Vector2f& b);
  // The 8-connected pixel path (pixel indices y·n + x) from `from` to `to` in the map of
  // `sphere` (searched on first use; empty if `to` cannot be reached).
  const std::vector<int>& route(std::uint32_t sphere, const OcclusionMap& map, int from, int to);
  // A sphere's map as the pixel A* reads it: padded states and the heuristic's distances
  // to the nearest visible pixel (see searchGrid()).
  struct SearchGrid {
    std::vector<std::uint8_t> state;
    std::vector<double> distance;
  };
  SearchGrid& searchGrid(std::uint32_t sphere, const OcclusionMap& map);

  const Roadmap& _spheres;
  std::span<const float> _visibility;
  OcclusionMapSource& _source;
  Eigen::Vector3f _focus;
  int _mapSize;
  float _margin;
  const DynamicOccluders* _occluders;
  std::unordered_map<std::uint32_t, std::optional<OcclusionMap>> _maps;
  // Key: sphere, entry pixel, exit pixel (pixel indices < 2^20: maps are at most 1024²).
  struct RouteKey {
    std::uint32_t sphere;
    std::uint64_t pixels;
    bool operator==(const RouteKey&) const = default;
  };
  struct RouteHash {
    std::size_t operator()(const RouteKey& k) const {
      return std::hash<std::uint64_t>()(k.pixels * 0x9E3779B97F4A7C15ull ^ k.sphere);
    }
  };
  std::unordered_map<RouteKey, std::vector<int>, RouteHash> _routes;
  // Single pixels classified by the source per sphere (kUnknown where not asked yet),
  // before the sphere's map is rendered.
  static constexpr std::uint8_t kUnknown = 0xFF;
  std::unordered_map<std::uint32_t, std::vector<std::uint8_t>> _probes;
  std::unordered_map<std::uint32_t, SearchGrid> _searchGrids;
  // The pixel A*'s buffers, reused between searches (valid where stamped with the search's
  // generation).
  struct OpenEntry {
    double f, g;
    int id;
  };
  // Heap order: lowest f first, then highest g, then lowest id.
  struct Later {
    bool operator()(const OpenEntry& a, const OpenEntry& b) const {
      if (a.f != b.f) return a.f > b.f;
      if (a.g != b.g) return a.g < b.g;
      return a.id > b.id;
    }
  };
  std::uint32_t _generation = 0;
  std::vector<std::uint32_t> _reached, _closedIn;
  std::vector<double> _cost, _estimate;
  std::vector<int> _parent;
  std::vector<std::int16_t> _column, _row;  // of each padded pixel
  std::vector<OpenEntry> _open;
  RefinementStatistics _statistics;
};

}  // namespace camctl
