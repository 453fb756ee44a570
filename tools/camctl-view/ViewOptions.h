#pragma once
// The command line of camctl-view (CLI11, common/CliApp.h): parsed into a plain struct,
// validated completely before anything is loaded or rendered, so a bad argument costs nothing and
// is reported as one camctl::Error naming the option.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <osg/Vec3d>

#include "common/ImageSize.h"
#include "common/StereoOptions.h"

namespace camctl::view {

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
  // The --help text (CLI11's, from the same option definitions).
  static std::string usage();
};

}  // namespace camctl::view
