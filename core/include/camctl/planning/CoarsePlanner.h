#pragma once
// Coarse visibility transition planning on the roadmap (thesis ch. 3 §2.2 "Path Planning
// on the Roadmap"): A* over the portal graph from the sphere(s) containing the start s_p to
// those containing the end e_p, with the edge cost of eq. 1
//     C(e) = c + α·c·(1 − u),   u = p(S_e, S_f)
// (c: edge length, S_e: the edge's sphere, S_f: the sphere containing the focus f_p). The
// heuristic is eq. 2's h(n) = ‖e_p − x_n‖ plus a lower bound of the α term from the
// visibility row (CostToGoBound: still admissible and consistent, so still optimal), and
// the queue a radix heap (RadixHeap): without them the α term floods large roadmaps.
//
// The camera travels in the "free roadmap": the roadmap's spheres shrunk by the camera
// radius (PlannerSettings::cameraRadius); spheres not larger than it are not used.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "camctl/planning/DynamicOccluders.h"
#include "camctl/planning/PathPoint.h"
#include "camctl/planning/PlannerSettings.h"
#include "camctl/planning/Roadmap.h"

namespace camctl {

struct CoarsePath {
  // Start, the portal crossings, end; each point knows the sphere of its outgoing segment.
  std::vector<PathPoint> points;
  PlanStatus status = PlanStatus::Complete;
  std::size_t expandedNodes = 0;
  double cost = 0.0;  // eq. 1 summed over the path

  // The sphere sequence (one per segment).
  std::vector<std::uint32_t> spheres() const;
};

// A point resolved against the free roadmap: inside a usable sphere, or moved into the
// nearest one (then `snapped` and `original` says where it was).
struct LocatedPoint {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  Eigen::Vector3f original = Eigen::Vector3f::Zero();
  std::uint32_t sphere = PathPoint::kNone;
  bool snapped = false;
};

class CoarsePlanner {
 public:
  // Throws camctl::Error for bad settings or an empty roadmap.
  CoarsePlanner(std::shared_ptr<const Roadmap> roadmap, PlannerSettings settings);

  const Roadmap& roadmap() const { return *_roadmap; }
  // The spheres the camera may travel in (shrunk by the camera radius).
  const Roadmap& freeRoadmap() const { return _free ? *_free : *_roadmap; }
  bool usable(std::uint32_t sphere) const { return _usable[sphere]; }
  const PlannerSettings& settings() const { return _settings; }
  float alpha() const { return _alpha; }

  // Where the camera may be at p: p itself if it lies in a usable sphere, else the closest
  // point inside the nearest usable sphere (snapped). Throws camctl::Error naming `what`
  // for NaN or infinite coordinates.
  LocatedPoint locate(const Eigen::Vector3f& p, const char* what) const;
  // S_f: the roadmap sphere containing the focus most deeply, else the one whose surface
  // is nearest. Throws camctl::Error for NaN or infinite coordinates.
  std::uint32_t focusSphere(const Eigen::Vector3f& focus) const;

  // The A* search between two located points for the focus sphere. With occluders
  // (§3.2), their invalid edges are skipped and edge visibility is ũ = u·p (eq. 7) for the
  // focus point `focus`.
  CoarsePath search(const LocatedPoint& start, const LocatedPoint& end, std::uint32_t focusSphere,
                    const DynamicOccluders* occluders = nullptr,
                    const Eigen::Vector3f& focus = Eigen::Vector3f::Zero()) const;
  // The same search with the focus sphere's visibilityRow() given (one per sphere), for
  // callers that need the row afterwards too (the refinement, §2.2).
  CoarsePath search(const LocatedPoint& start, const LocatedPoint& end,
                    std::span<const float> visibility, const DynamicOccluders* occluders = nullptr,
                    const Eigen::Vector3f& focus = Eigen::Vector3f::Zero()) const;

  // u of eq. 1 for every sphere against the focus sphere (row of the visibility table).
  std::vector<float> visibilityRow(std::uint32_t focusSphere) const;

 private:
  // Without occluders and eq. 8 penalties (or with α = 0, which zeroes them) an edge costs
  // w_s·c, one w_s per sphere s.
  bool uniformCosts(const DynamicOccluders* occluders) const {
    return !occluders && (_settings.penalties.empty() || _alpha == 0.0f);
  }
  // The corridor search's first level: the spheres the portal search may use (1), empty
  // if the end is not reached over the spheres; and the spheres it closed.
  struct Corridor {
    std::vector<std::uint8_t> spheres;
    std::size_t expanded = 0;
  };
  Corridor corridor(const LocatedPoint& start, const LocatedPoint& end,
                    std::span<const float> u) const;
  CoarsePath searchIn(const LocatedPoint& start, const LocatedPoint& end, std::span<const float> u,
                      const DynamicOccluders* occluders, const Eigen::Vector3f& focus,
                      std::span<const std::uint8_t> allowed) const;

  std::shared_ptr<const Roadmap> _roadmap;
  std::unique_ptr<Roadmap> _free;  // null when the camera radius is 0
  std::vector<bool> _usable;
  PlannerSettings _settings;
  float _alpha = 0.0f;
};

}  // namespace camctl
