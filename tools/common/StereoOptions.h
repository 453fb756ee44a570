#pragma once
// --stereo and its companions (thesis ch. 4): how the two eyes are laid out in the output,
// the viewing conditions, the perceived target range, and controlled (osgCamCtl::StereoRig
// with its DepthRangePass-driven controller) or fixed (osg::DisplaySettings) stereo.
// Shared by camctl-view and the stereo fly-through benchmark.
#include <string>

#include "camctl/stereo/DepthRange.h"
#include "camctl/stereo/Display.h"

namespace camctl::view {

struct StereoOptions {
  // anaglyph: red = left eye, cyan = right eye. sbs / tb: frame-compatible half-width
  // side-by-side (left eye in the left half) / half-height top-bottom (left eye on top),
  // each eye squeezed into half of the --size frame as 3D TVs expect it. separate: two
  // outputs of --size, the file names with "-left" / "-right" before the extension.
  enum class Layout { Anaglyph, SideBySide, TopBottom, Separate };

  Layout layout = Layout::Anaglyph;
  camctl::Display display = camctl::Display::pc();
  camctl::DepthRange targetRange = camctl::Display::pc().comfortRange;  // [z1, z2], cm
  double velocity = 10.0;  // v of ch. 4 eq. 30, cm of perceived depth per second
  bool fixed = false;      // --fixed-stereo: constant b, c_cvg from the first frame

  // "out.png" -> "out-left.png"; also for patterns and videos.
  static std::string eyeOutput(const std::string& output, bool left);
};

}  // namespace camctl::view
