#pragma once
// Monte Carlo visibility between two spheres (thesis ch. 3 §2.1, "Adding Visibility
// Information"): the fraction of segments from a random point on the hemisphere of sphere i
// facing j to a random point on the hemisphere of j facing i that no scene geometry blocks.
//
// Samples are a 4D Kronecker (golden-ratio) sequence with a per-pair random shift
// (Cranley–Patterson rotation): each segment is uniformly distributed, so the estimate is
// unbiased, and the stratification lowers its error below plain random sampling.
// Segments walk the occupancy grid (a segment through free cells only cannot hit a
// triangle); the occupied cells they cross are tested exactly against their triangle
// lists if the grid has them, else each stretch of occupied cells is handed to Bullet.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/OccupancyGrid.h"
#include "camctl/planning/Sphere.h"

namespace camctl {

struct VisibilitySample {
  std::uint32_t rays = 0;           // segments tested
  std::uint32_t unblocked = 0;      // of which reached the other sphere
  std::uint32_t withoutBullet = 0;  // of which were decided by the grid alone
  std::uint32_t bulletQueries = 0;  // ray casts handed to Bullet
  float probability() const { return rays ? static_cast<float>(unblocked) / rays : 0.0f; }
};

class VisibilityEstimator {
 public:
  // `grid` (may be null: every segment goes to Bullet) must be built from the scene's
  // triangles and outlive the estimator, as must the scene. Bullet is also asked about
  // segments leaving a grid that does not hold all geometry.
  VisibilityEstimator(const CollisionScene& scene, const OccupancyGrid* grid);

  // Shoots `rays` segments from a to b; if the first `earlyOutRays` (0: none) all agree,
  // stops there and reports them (a pair that is hidden or visible from all of them).
  VisibilitySample estimate(const Sphere& a, const Sphere& b, std::uint32_t rays,
                            std::uint32_t earlyOutRays, std::uint64_t pairSeed) const;

  // The first `rays` segments estimate() tests for the pair (for comparisons with other
  // ray casters on exactly the same segments).
  static std::vector<Ray> segments(const Sphere& a, const Sphere& b, std::uint32_t rays,
                                   std::uint64_t pairSeed);

  // True if the segment from→to touches the scene. Adds the number of Bullet ray casts it
  // needed to *bulletQueries (0: the grid alone decided). Thread-safe.
  bool blocked(const Eigen::Vector3f& from, const Eigen::Vector3f& to,
               std::uint32_t* bulletQueries = nullptr) const;

  // The seed of pair (i, j) (order-independent) derived from the roadmap seed: the
  // estimate of a pair does not depend on which thread computes it or when.
  static std::uint64_t pairSeed(std::uint64_t seed, std::uint32_t i, std::uint32_t j);

 private:
  const CollisionScene& _scene;
  const OccupancyGrid* _grid;
};

}  // namespace camctl
