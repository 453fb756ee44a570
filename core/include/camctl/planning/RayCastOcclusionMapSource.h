#pragma once
// Occlusion maps by ray casting (thesis ch. 3 §2.2): one segment per pixel from the focus
// to where the pixel's ray enters the sphere, decided by the occupancy-grid walk of the
// visibility precomputation (exact triangle tests in occupied cells) or by Bullet.
// Maps are mostly uniform, so by default rays are first cast on a lattice every 4 pixels
// and only blocks whose corners disagree are cast pixel by pixel (about 3× fewer rays; a
// feature that fits inside one block without touching its corners is missed — set the
// block size to 1 for every pixel).
#include <algorithm>
#include <vector>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/OcclusionMapSource.h"
#include "camctl/planning/OccupancyGrid.h"
#include "camctl/planning/VisibilityEstimator.h"

namespace camctl {

class RayCastOcclusionMapSource : public OcclusionMapSource {
 public:
  // `grid` (may be null: Bullet decides every ray) must be built from the scene's triangles
  // (with triangle lists for the fast path); scene and grid must outlive the source.
  RayCastOcclusionMapSource(const CollisionScene& scene, const OccupancyGrid* grid = nullptr)
      : _estimator(scene, grid) {}

  OcclusionMap render(const OcclusionMapView& view) override;
  // One ray, exact (no lattice).
  std::optional<OcclusionMap::Pixel> pixel(const OcclusionMapView& view, int x, int y) override {
    return classify(view, x, y);
  }

  // Moving occluders (their bounding spheres) that block the focus too (§3.2 "Extended
  // Path Smoothing"); set between plans, not while one runs.
  void setOccluders(std::vector<Sphere> occluders) { _occluders = std::move(occluders); }
  // The lattice spacing of the adaptive casting; 1: every pixel.
  void setBlockSize(int pixels) { _blockSize = std::max(1, pixels); }

 private:
  OcclusionMap::Pixel classify(const OcclusionMapView& view, int x, int y) const;
  int _blockSize = 4;
  VisibilityEstimator _estimator;
  std::vector<Sphere> _occluders;
};

}  // namespace camctl
