#include "osgCamCtl/levels/BrushPolygons.h"

#include <algorithm>
#include <cmath>

namespace osgCamCtl {

namespace {

using Vector = Eigen::Vector3d;
using Polygon = BrushPolygons::Polygon;

// A square of side 2·kWorldExtent on the plane (q3map2's BaseWindingForPlane), wound
// counter-clockwise seen from the front.
Polygon baseSquare(const BrushPolygons::Plane& plane) {
  const Vector& n = plane.normal;
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(n[k]) > std::abs(n[axis])) axis = k;
  Vector up = axis == 2 ? Vector::UnitX() : Vector::UnitZ();
  up = (up - n * up.dot(n)).normalized() * BrushPolygons::kWorldExtent;
  const Vector right = up.cross(n);
  const Vector origin = n * plane.distance;
  return {origin - right + up, origin + right + up, origin + right - up, origin - right - up};
}

// Keeps the part of `polygon` behind `plane` (within kEpsilon counts as on it).
Polygon clip(const Polygon& polygon, const BrushPolygons::Plane& plane) {
  Polygon kept;
  kept.reserve(polygon.size() + 1);
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vector& p = polygon[i];
    const Vector& q = polygon[(i + 1) % polygon.size()];
    const double dp = plane.normal.dot(p) - plane.distance,
                 dq = plane.normal.dot(q) - plane.distance;
    if (dp <= BrushPolygons::kEpsilon) kept.push_back(p);
    const bool crosses = (dp < -BrushPolygons::kEpsilon && dq > BrushPolygons::kEpsilon) ||
                         (dp > BrushPolygons::kEpsilon && dq < -BrushPolygons::kEpsilon);
    if (crosses) kept.push_back(p + (q - p) * (dp / (dp - dq)));
  }
  return kept;
}

bool sameSide(const BrushPolygons::Plane& a, const BrushPolygons::Plane& b) {
  return a.normal.dot(b.normal) > 1.0 - 1e-9 &&
         std::abs(a.distance - b.distance) < BrushPolygons::kEpsilon;
}

// Drops vertices within kEpsilon of their predecessor (left where a cut grazed a corner).
Polygon merged(const Polygon& polygon) {
  Polygon out;
  for (const Vector& p : polygon)
    if (out.empty() || (p - out.back()).norm() > BrushPolygons::kEpsilon) out.push_back(p);
  while (out.size() > 1 && (out.front() - out.back()).norm() <= BrushPolygons::kEpsilon)
    out.pop_back();
  return out;
}

}  // namespace

double BrushPolygons::width(const Polygon& polygon) {
  if (polygon.size() < 3) return 0;
  Vector twiceArea = Vector::Zero();
  double longest = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    twiceArea += polygon[i].cross(polygon[(i + 1) % polygon.size()]);
    for (std::size_t j = i + 1; j < polygon.size(); ++j)
      longest = std::max(longest, (polygon[i] - polygon[j]).norm());
  }
  return longest > 0 ? 0.5 * twiceArea.norm() / longest : 0;
}

std::vector<Polygon> BrushPolygons::of(std::span<const Plane> sides) {
  std::vector<Polygon> polygons(sides.size());
  for (std::size_t i = 0; i < sides.size(); ++i) {
    Polygon polygon = baseSquare(sides[i]);
    for (std::size_t j = 0; j < sides.size() && polygon.size() >= 3; ++j)
      if (j != i && !sameSide(sides[i], sides[j])) polygon = clip(polygon, sides[j]);
    // A side listed twice keeps one polygon.
    const bool repeated = std::any_of(sides.begin(), sides.begin() + static_cast<long>(i),
                                      [&](const Plane& p) { return sameSide(p, sides[i]); });
    polygon = merged(polygon);
    if (!repeated && width(polygon) >= kMinWidth) polygons[i] = std::move(polygon);
  }
  return polygons;
}

}  // namespace osgCamCtl
