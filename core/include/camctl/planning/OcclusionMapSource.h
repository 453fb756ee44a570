#pragma once
// Where occlusion maps come from (thesis ch. 3 §2.2): ray casting on the CPU
// (RayCastOcclusionMapSource, core) or rendering on the GPU (osgCamCtl::OcclusionMapRenderer,
// nodes). Both classify each pixel as OcclusionMap::{Outside, Hidden, Visible}.
#include <optional>

#include "camctl/planning/OcclusionMap.h"

namespace camctl {

class OcclusionMapSource {
 public:
  virtual ~OcclusionMapSource() = default;
  // The map for `view`. May block (a GPU source waits for the draw thread).
  virtual OcclusionMap render(const OcclusionMapView& view) = 0;
  // One pixel of the map for `view`, where the source can classify single pixels cheaply
  // (a ray caster); nothing (the default) where it renders whole maps only.
  virtual std::optional<OcclusionMap::Pixel> pixel(const OcclusionMapView& /*view*/, int /*x*/,
                                                   int /*y*/) {
    return std::nullopt;
  }
};

}  // namespace camctl
