#pragma once
// Where occlusion maps come from (thesis ch. 3 §2.2): ray casting on the CPU
// (RayCastOcclusionMapSource, core) or rendering on the GPU (osgCamCtl::OcclusionMapRenderer,
// nodes). Both classify each pixel as OcclusionMap::{Outside, Hidden, Visible}.
#include <optional>
#include <span>

#include "camctl/planning/Occluder.h"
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
  // The moving occluders' exact shapes for the next maps (ch. 3 §3.2 "Extended Path
  // Smoothing", Fig. 12), called between searches by whoever plans (DynamicPlanner: its
  // planning thread, before each search). The default ignores them: a GPU source draws the
  // occluder nodes that are part of its scene.
  virtual void setOccluders(std::span<const Occluder> /*occluders*/) {}
};

}  // namespace camctl
