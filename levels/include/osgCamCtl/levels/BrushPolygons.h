#pragma once
// The faces of a convex brush given by its planes (a Quake 3 brush is the intersection of the
// half-spaces behind its sides, normal·p <= distance): each side's plane, as a huge square,
// clipped by every other side. What collision needs exactly, without OSG's render triangles
// (which leave out undrawn sides and add non-solid surfaces).
//  - Duplicate sides (same plane twice) do not clip each other;
//  - near-parallel planes are handled in double precision with kEpsilon of slack;
//  - bevel planes (axial planes q3map2 adds for box traces, touching the brush only along
//    an edge or at a corner) and other slivers give polygons thinner than kMinWidth: dropped.
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace osgCamCtl {

class BrushPolygons {
 public:
  struct Plane {
    Eigen::Vector3d normal;  // unit
    double distance = 0;
  };
  using Polygon = std::vector<Eigen::Vector3d>;  // convex, in order around the side

  static constexpr double kWorldExtent = 1 << 17;  // Quake's world is ±65536 units
  static constexpr double kEpsilon = 0.01;         // units: points this near a plane lie on it
  static constexpr double kMinWidth = 0.1;         // units (2.5 mm): thinner is degenerate

  // One entry per side, in order; an empty polygon where a side does not bound the brush.
  static std::vector<Polygon> of(std::span<const Plane> sides);
  // Area over longest extent: how wide a polygon is across its longest direction.
  static double width(const Polygon& polygon);
};

}  // namespace osgCamCtl
