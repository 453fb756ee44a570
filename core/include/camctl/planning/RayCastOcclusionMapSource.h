#pragma once
// Occlusion maps by ray casting (thesis ch. 3 §2.2): one segment per pixel from the focus
// to where the pixel's ray enters the sphere, decided exactly for every pixel.
//  - With a grid that keeps triangle lists, whole maps are rasterized triangle by triangle
//    (OcclusionMapRasterizer: the triangles of the cells in the view pyramid, each tested
//    against the pixels it covers), which equals a ray per pixel at a fraction of the cost;
//    single pixels (pixel()) are one grid walk.
//  - Without triangle lists every segment is a grid walk handing occupied stretches to
//    Bullet (or Bullet alone without a grid). Maps are mostly uniform, so rays are then
//    first cast on a lattice every 4 pixels and only blocks whose corners disagree are
//    cast pixel by pixel (about 3× fewer rays; a feature that fits inside one block
//    without touching its corners is missed — set the block size to 1 for every pixel).
#include <algorithm>
#include <optional>
#include <vector>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/OcclusionMapRasterizer.h"
#include "camctl/planning/OcclusionMapSource.h"
#include "camctl/planning/OccupancyGrid.h"
#include "camctl/planning/VisibilityEstimator.h"

namespace camctl {

class RayCastOcclusionMapSource : public OcclusionMapSource {
 public:
  // `grid` (may be null: Bullet decides every ray) must be built from the scene's triangles
  // (with triangle lists for the fast path); scene and grid must outlive the source.
  RayCastOcclusionMapSource(const CollisionScene& scene, const OccupancyGrid* grid = nullptr);

  OcclusionMap render(const OcclusionMapView& view) override;
  // One ray, exact (no lattice).
  std::optional<OcclusionMap::Pixel> pixel(const OcclusionMapView& view, int x, int y) override {
    return classify(view, x, y);
  }

  // Moving occluders that block the focus too, with their exact shapes (§3.2 "Extended
  // Path Smoothing", Fig. 12); set between plans, not while one runs.
  void setOccluders(std::span<const Occluder> occluders) override {
    _occluders.assign(occluders.begin(), occluders.end());
  }
  // The lattice spacing of the adaptive casting without triangle lists; 1: every pixel.
  void setBlockSize(int pixels) { _blockSize = std::max(1, pixels); }

 private:
  OcclusionMap::Pixel classify(const OcclusionMapView& view, int x, int y) const;
  OcclusionMap rasterized(const OcclusionMapView& view);
  // Whether a moving occluder blocks the segment eye → entry.
  bool occluded(const Eigen::Vector3f& eye, const Eigen::Vector3f& entry) const;
  int _blockSize = 4;
  VisibilityEstimator _estimator;
  std::optional<OcclusionMapRasterizer> _rasterizer;  // with a grid's triangle lists
  std::vector<Eigen::Vector3f> _ends;  // per pixel: where its segment enters the sphere
  std::vector<std::uint8_t> _active, _hits;
  std::vector<Occluder> _occluders;
};

}  // namespace camctl
