#pragma once
// The occlusion map of a roadmap sphere (thesis ch. 3 §2.2 "Path Refinement", Fig. 4): the
// focus point's visibility inside the sphere, seen from the focus through a frustum tight
// around the sphere [Halper et al. 2001]. Because a roadmap sphere holds no geometry, the
// focus is visible from either all or none of the points where a pixel's ray crosses the
// sphere: the pixel is Visible if nothing blocks the ray before it enters the sphere.
// Pixels whose ray misses the sphere are Outside.
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "camctl/planning/Sphere.h"

namespace camctl {

// The square view from the focus (the eye) onto a sphere.
struct OcclusionMapView {
  Eigen::Vector3f eye = Eigen::Vector3f::Zero();
  Eigen::Vector3f forward = Eigen::Vector3f::UnitX();  // unit, eye → sphere centre
  Eigen::Vector3f right = Eigen::Vector3f::UnitY();    // unit, pixel x
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();       // unit, pixel y
  float tanHalfAngle = 1.0f;  // the frustum's half opening, tight around the sphere
  int size = 32;              // pixels per side
  Sphere sphere;

  // The view of `sphere` from `eye`, or nothing if the eye is inside (or on) the sphere:
  // then the whole sphere sees the focus (a sphere is free and convex).
  static std::optional<OcclusionMapView> around(const Eigen::Vector3f& eye, const Sphere& sphere,
                                                int size);

  // Continuous pixel coordinates of p (pixel (x, y) spans [x, x+1) × [y, y+1)).
  Eigen::Vector2f project(const Eigen::Vector3f& p) const;
  // The unit ray direction through pixel coordinates (x, y) (pixel centres at +0.5).
  Eigen::Vector3f direction(float x, float y) const;
  // Where the ray along `direction` enters and leaves the sphere (distances from the
  // eye), or nothing if it misses.
  std::optional<Eigen::Vector2f> chord(const Eigen::Vector3f& direction) const;
};

class OcclusionMap {
 public:
  enum Pixel : std::uint8_t { Outside = 0, Hidden = 1, Visible = 2 };

  OcclusionMap() = default;
  explicit OcclusionMap(const OcclusionMapView& view)
      : _view(view), _pixels(static_cast<std::size_t>(view.size) * view.size, Outside) {}

  const OcclusionMapView& view() const { return _view; }
  int size() const { return _view.size; }
  Pixel at(int x, int y) const { return static_cast<Pixel>(_pixels[index(x, y)]); }
  void set(int x, int y, Pixel p) { _pixels[index(x, y)] = p; }
  const std::vector<std::uint8_t>& pixels() const { return _pixels; }
  std::vector<std::uint8_t>& pixels() { return _pixels; }

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * _view.size + x; }
  OcclusionMapView _view;
  std::vector<std::uint8_t> _pixels;
};

}  // namespace camctl
