#pragma once
// A game camera's shot through a Quake 3 level for a visibility transition (thesis ch. 3:
// a transition that keeps its focus in view where it can, and ends with it in view): it
// starts at the first spawn point's eye and ends at another spawn point's eye, looking at
// an entity there that the end sees (an item, a weapon, another spawn point): a clear
// line through the level's opaque surfaces (BspLevelGeometry::occluders), between kMinFocus
// and kMaxFocus away. Of the spawn points with such a focus, the one farthest from the
// start is taken (the longest flight); its focus is the visible entity nearest to
// kPreferredFocus away. Points are in the geometry's frame.
#include <optional>

#include <Eigen/Core>

#include "camctl/geometry/CollisionScene.h"
#include "osgCamCtl/levels/BspLevelGeometry.h"

namespace osgCamCtl {

struct BspLevelShot {
  static constexpr float kMinFocus = 2.0f, kMaxFocus = 20.0f, kPreferredFocus = 8.0f;  // m
  static constexpr float kMinFlight = 5.0f;  // m between start and end, at least
  // An item's origin lies about at its centre; the focus is a little above it (m).
  static constexpr float kFocusLift = 0.25f;

  Eigen::Vector3f start, end, focus;

  // `occluders`: a collision scene of level.occluders(). None: the level has fewer than two
  // spawn points kMinFlight apart, or no end sees an entity.
  static std::optional<BspLevelShot> choose(const BspLevelGeometry& level,
                                            const camctl::CollisionScene& occluders);
};

}  // namespace osgCamCtl
