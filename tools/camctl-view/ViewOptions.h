#pragma once
// The command line of camctl-view (and the parts of it bench_view shares): parsed into a
// plain struct, validated completely before anything is loaded or rendered, so a bad
// argument costs nothing and is reported as one camctl::Error naming the option.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <osg/Vec3d>

#include "camctl/stereo/DepthRange.h"
#include "camctl/stereo/Display.h"

namespace camctl::view {

struct ImageSize {
  int width = 1280;
  int height = 720;
};

// --stereo and its companions (thesis ch. 4): how the two eyes are laid out in the output,
// the viewing conditions, the perceived target range, and controlled (osgCamCtl::StereoRig
// with its DepthRangePass-driven controller) or fixed (osg::DisplaySettings) stereo.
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

// --roadmap FILE --transition START END FOCUS (thesis ch. 3): the camera flies a planned
// visibility transition, looking at the focus.
struct TransitionOptions {
  std::string roadmapFile;
  osg::Vec3d start, end, focus;
  double maxSpeed = 0.0;      // --speed; 0: the path in about 4 s
  double cameraRadius = 0.0;  // --camera-radius
  std::string overview;       // --overview PNG: the path on the roadmap
};

struct ViewOptions {
  // Each side of a frame is at most this: 8192² RGBA is 256 MiB per image, far beyond
  // any sensible headless rendering, while still allowing 8K output.
  static constexpr int kMaxSide = 8192;
  static constexpr int kMaxFrames = 1000000;

  std::vector<std::string> models;
  ImageSize size;
  int frames = 1;
  // Fixed look-at camera: any part left out comes from the home position.
  std::optional<osg::Vec3d> eye, center, up;
  std::string pathFile;  // --path: an osg::AnimationPath text file
  bool orbit = false;
  std::string output = "out.png";
  bool stats = false;
  bool help = false;
  std::optional<StereoOptions> stereo;          // --stereo given
  std::optional<TransitionOptions> transition;  // --transition given
  bool framesGiven = false;                     // --frames given (else transitions pick)

  // Throws camctl::Error("option '--size': ...") etc. for anything malformed.
  static ViewOptions parse(int argc, const char* const* argv);
  static const char* usage();

  // Shared with bench_view: strict parsers (camctl::cli, tools/common/CommandLine.h) that
  // accept the whole text or throw.
  static ImageSize parseSize(std::string_view option, std::string_view text);
  static int parseFrames(std::string_view option, std::string_view text);
  static osg::Vec3d parseVector(std::string_view option, std::string_view text);
};

}  // namespace camctl::view
