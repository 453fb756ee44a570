#pragma once
// Dynamic occluders (thesis ch. 3 §3.2, Fig. 8–11): moving objects, given by bounding
// spheres each frame, that the planner must neither fly into nor ignore for visibility.
//  - Invalid connections (Fig. 8): a roadmap edge is removed if the occluder (inflated by
//    the camera radius) meets the edge or the volume between the edge's two portal circles
//    (the 5-step test of §3.2; steps 4–5 as one conservative test against the frustum
//    between the circles). Only spheres the occluders touch can hold such edges; they are
//    found incrementally from the previous frame's set through the roadmap neighbourhood
//    (occluders move a finite distance per frame), falling back to a full scan.
//  - Adapted visibility (eq. 7, Fig. 10b): ũ = u·p, p = 1 − the fraction of the edge inside
//    an occluder's shadow cone seen from the focus.
#include <cstdint>
#include <span>
#include <unordered_set>
#include <vector>

#include <Eigen/Core>

#include "camctl/planning/Roadmap.h"

namespace camctl {

class DynamicOccluders {
 public:
  // `spheres`: the roadmap the camera travels in (the planner's free roadmap); it must
  // outlive this object. `cameraRadius` inflates every occluder.
  explicit DynamicOccluders(const Roadmap& spheres, float cameraRadius = 0.0f);

  // This frame's occluders (bounding spheres). Throws camctl::Error for non-finite spheres
  // or negative radii.
  void update(std::span<const Sphere> occluders);
  std::span<const Sphere> occluders() const { return _occluders; }
  float cameraRadius() const { return _cameraRadius; }

  // Roadmap spheres touched by an (inflated) occluder: only their edges can be invalid.
  bool affects(std::uint32_t sphere) const { return _affected[sphere] != 0; }
  std::size_t affectedSpheres() const { return _affectedList.size(); }
  // Fig. 8: the edge between portal nodes a and b (both of sphere `sphere`) is invalid.
  bool blocked(std::uint32_t sphere, std::uint32_t a, std::uint32_t b) const;
  // The same for an edge from a free point (start or end) to portal node `node`.
  bool blockedFromPoint(std::uint32_t sphere, const Eigen::Vector3f& p, std::uint32_t node) const;
  // The camera may be at p: no (inflated) occluder contains it.
  bool clear(const Eigen::Vector3f& p) const;
  // The segment a→b keeps clear of every (inflated) occluder.
  bool clear(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const;

  // Eq. 7's p for the segment a→b and the focus f: 1 − the share of 8 samples in a shadow.
  float visibilityFactor(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                         const Eigen::Vector3f& focus) const;
  // Per roadmap sphere: whether any shadow cone from `focus` can reach it (edges in other
  // spheres keep p = 1), for the planner to test only those.
  std::vector<std::uint8_t> shadowedSpheres(const Eigen::Vector3f& focus) const;

  // The segment test of §3.2 for two discs (centre, unit normal, radius; a point is a disc
  // of radius 0) against a ball. Exposed for tests.
  static bool discVolumeMeetsBall(const Eigen::Vector3f& c1, const Eigen::Vector3f& n1, float r1,
                                  const Eigen::Vector3f& c2, const Eigen::Vector3f& n2, float r2,
                                  const Eigen::Vector3f& o, float radius);

 private:
  static std::uint64_t key(std::uint32_t a, std::uint32_t b) {
    return a < b ? (std::uint64_t{a} << 32) | b : (std::uint64_t{b} << 32) | a;
  }
  bool touches(std::uint32_t sphere, const Sphere& occluder) const;
  void collectAffected(const Sphere& occluder, std::vector<std::uint32_t>& seeds);

  const Roadmap& _spheres;
  float _cameraRadius;
  std::vector<Sphere> _occluders;
  std::vector<std::uint8_t> _affected;
  std::vector<std::uint32_t> _affectedList;
  std::vector<std::vector<std::uint32_t>> _touchedBy;  // per occluder, last frame
  std::unordered_set<std::uint64_t> _blocked;
};

}  // namespace camctl
