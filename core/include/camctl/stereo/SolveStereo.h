#pragma once
// The standard case of thesis ch. 4 §3.1: the stereo parameters (b, c_cvg) that map a
// scene depth range [c1, c2] exactly onto a perceived target range [z1, z2]
// (eq. 22 then eq. 20, equivalently eq. 29).
#include "camctl/stereo/DepthRange.h"
#include "camctl/stereo/Display.h"
#include "camctl/stereo/StereoGeometry.h"
#include "camctl/stereo/StereoParameters.h"
#include "camctl/stereo/VirtualCamera.h"

namespace camctl {

enum class StereoValidity {
  Valid,
  InvalidSceneRange,   // not 0 < c1 < c2 < infinity (or NaN)
  InvalidTargetRange,  // not -d_v < z1 < z2 < infinity: in front of the eyes, at or
                       // beyond the divergence limit (z = infinity), or NaN
  Unmappable,          // no (b, c_cvg) maps the scene range onto the target range
};

// One line saying what is wrong, for messages.
const char* describe(StereoValidity validity);

struct StereoSolution {
  StereoValidity validity = StereoValidity::Valid;
  StereoParameters parameters;  // meaningful only when valid()

  bool valid() const { return validity == StereoValidity::Valid; }
};

// Never throws; for per-frame use. A target range entirely in front of the screen is
// unmappable when the scene is deeper than parallel cameras can compress
// (c2 / c1 ≥ d1 / d2, i.e. c1 d1 ≥ c2 d2: eq. 22 gives c_cvg ≤ 0 or infinity).
StereoSolution trySolveStereo(const StereoGeometry& geometry, const DepthRange& sceneRange,
                              const DepthRange& targetRange);

// Throws camctl::Error naming the bad input (display, camera, range, or an unmappable
// pair of ranges).
StereoParameters solveStereo(const StereoGeometry& geometry, const DepthRange& sceneRange,
                             const DepthRange& targetRange);
StereoParameters solveStereo(const Display& display, const VirtualCamera& camera,
                             const DepthRange& sceneRange, const DepthRange& targetRange);

}  // namespace camctl
