#include "camctl/stereo/Retarget.h"

#include "StereoChecks.h"

namespace camctl {

double retargetDepth(const Display& from, const Display& to, double perceivedDepth) {
  // The parallax is a fixed fraction of the screen width (eq. 4 with w_i unchanged).
  const double parallax = from.parallaxForDepth(perceivedDepth) * to.screenWidth /
                          from.screenWidth;  // eq. 14, then eq. 4
  return to.depthForParallax(parallax);      // eq. 2
}

DepthRange retarget(const Display& from, const Display& to, const DepthRange& perceivedRange) {
  from.validate();
  to.validate();
  if (!(perceivedRange.ordered() && perceivedRange.near > -from.viewerDistance))
    throw stereo_checks::error("retarget: perceived range ", stereo_checks::Range{perceivedRange},
                               " on display '", from.name,
                               "' must satisfy -d_v < near < far < infinity");
  return {retargetDepth(from, to, perceivedRange.near),
          retargetDepth(from, to, perceivedRange.far)};
}

}  // namespace camctl
