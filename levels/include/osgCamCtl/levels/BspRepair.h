#pragma once
// Mends what OSG 3.6's bsp plugin (Q3BSPReader) gets wrong in Quake 3 levels, for every
// path that reads a .bsp (OpenArenaLevel::load, camctl-view, camctl-roadmap, the benches):
//  - curved surfaces: each biquadratic patch's row strips come out t = 8 times over, joined
//    by triangles that cut across the surface; they become one strip per row again (the
//    collision scene and the renderer see each curved triangle once, and no cross-cuts);
//  - lighting: Quake 3 draws texture × lightmap and then doubles the frame through its
//    overbright gamma ramp (r_overBrightBits 1); the plugin does the first half only, so its
//    levels render at about half of Quake's brightness. A shared TexEnvCombine on the
//    lightmap unit restores the ×2 (clamped, as the gamma ramp clamps);
//  - models (mesh faces): the plugin binds their texture on both units, squaring it; they are
//    vertex-lit in Quake 3, so the second binding goes.
// Idempotent: a second apply() finds nothing left to mend.
#include <osg/Node>

#include <string>

namespace osgCamCtl {

class BspRepair {
 public:
  struct Report {
    unsigned patches = 0;      // curved-surface geometries re-stripped
    unsigned lightmapped = 0;  // geometries given the overbright lightmap stage
    unsigned models = 0;       // mesh faces whose doubled texture binding was removed
  };
  // Quake 3's default overbright factor (2^r_overBrightBits).
  static constexpr float kOverbright = 2.0f;

  static Report apply(osg::Node& level);
  // apply() when `file`, the file `node` was read from, is a .bsp (by its extension, any
  // case); other models are left alone (their second texture unit is no lightmap).
  static Report applyIfBsp(const std::string& file, osg::Node& node);
};

}  // namespace osgCamCtl
