#pragma once
// Content scaling between displays (thesis ch. 4 §6.2, Table 2, Fig. 19): a stereo
// image keeps its disparities relative to the image width, so shown on another screen
// its parallax scales with the screen width (eq. 4) and its perceived depth changes
// non-linearly (eq. 2, 14). To adapt content instead, solve again for the new display:
// solveStereo(StereoGeometry(to, camera), sceneRange, to.comfortRange).
#include "camctl/stereo/DepthRange.h"
#include "camctl/stereo/Display.h"

namespace camctl {

// The perceived depth on `to` of content that appears at `perceivedDepth` on `from`.
// +infinity where the scaled parallax reaches the eye separation (the eyes diverge).
double retargetDepth(const Display& from, const Display& to, double perceivedDepth);
// Table 2 entry (from, to) for the range `perceivedRange` on `from`. Throws
// camctl::Error for an invalid display or a range outside (-d_v, infinity) on `from`.
DepthRange retarget(const Display& from, const Display& to, const DepthRange& perceivedRange);

}  // namespace camctl
