#include "ViewOptions.h"

#include <filesystem>
#include <limits>

#include "CommandLine.h"
#include "StereoArguments.h"
#include "camctl/Error.h"

namespace camctl::view {

using camctl::cli::badValue;

ImageSize ViewOptions::parseSize(std::string_view option, std::string_view text) {
  const auto x = text.find('x');
  const auto side = [&](std::string_view part) {
    try {
      return camctl::cli::parseInteger(option, part, std::numeric_limits<long long>::min(),
                                       std::numeric_limits<long long>::max());
    } catch (const camctl::Error&) {
      badValue(option, text, "expected WIDTHxHEIGHT, e.g. 1280x720");
    }
  };
  if (x == std::string_view::npos) badValue(option, text, "expected WIDTHxHEIGHT, e.g. 1280x720");
  const long long width = side(text.substr(0, x)), height = side(text.substr(x + 1));
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    badValue(option, text, std::string("each side must be 1..").append(std::to_string(kMaxSide)));
  return {static_cast<int>(width), static_cast<int>(height)};
}

int ViewOptions::parseFrames(std::string_view option, std::string_view text) {
  return static_cast<int>(camctl::cli::parseInteger(option, text, 1, kMaxFrames));
}

osg::Vec3d ViewOptions::parseVector(std::string_view option, std::string_view text) {
  const std::array<double, 3> v = camctl::cli::parseNumbers<3>(option, text);
  return {v[0], v[1], v[2]};
}

std::string StereoOptions::eyeOutput(const std::string& output, bool left) {
  const std::filesystem::path path(output);
  std::filesystem::path name = path.stem();
  name += left ? "-left" : "-right";
  name += path.extension();
  return (path.parent_path() / name).string();
}

namespace {

// The stereo options, collected in any order and checked together at the end.
struct StereoValues {
  std::optional<std::string_view> mode, display, target, velocity;
  bool fixed = false;
  std::string_view firstOption;  // for "needs --stereo"

  void note(std::string_view option) {
    if (firstOption.empty()) firstOption = option;
  }

  std::optional<StereoOptions> options() const {
    if (!mode) {
      if (!firstOption.empty())
        throw camctl::Error(std::string("option '")
                                .append(firstOption)
                                .append("' needs '--stereo anaglyph|sbs|tb|separate'"));
      return std::nullopt;
    }
    StereoOptions stereo;
    const std::string_view layout =
        camctl::cli::parseChoice("--stereo", *mode, {"anaglyph", "sbs", "tb", "separate"});
    stereo.layout = layout == "anaglyph" ? StereoOptions::Layout::Anaglyph
                    : layout == "sbs"    ? StereoOptions::Layout::SideBySide
                    : layout == "tb"     ? StereoOptions::Layout::TopBottom
                                         : StereoOptions::Layout::Separate;
    if (display) stereo.display = camctl::cli::parseDisplay("--display", *display);
    camctl::DepthRange range{};
    if (target) {
      range = camctl::cli::parseDepthRange("--target-range", *target);
      camctl::cli::checkTargetRange("--target-range", *target, stereo.display, range);
    }
    stereo.targetRange =
        camctl::cli::targetRangeOr("--target-range", stereo.display, target.has_value(), range);
    if (velocity) {
      stereo.velocity = camctl::cli::parseNumber("--velocity", *velocity);
      if (!(stereo.velocity > 0.0))
        badValue("--velocity", *velocity, "cm of perceived depth per second, must be > 0");
    }
    stereo.fixed = fixed;
    return stereo;
  }
};

}  // namespace

ViewOptions ViewOptions::parse(int argc, const char* const* argv) {
  ViewOptions options;
  StereoValues stereo;
  TransitionOptions transition;
  bool transitionGiven = false;
  std::string_view transitionOption;  // the first --roadmap/--speed/... for "needs ..."
  camctl::cli::CommandLine line(argc, argv);
  while (line.next()) {
    if (line.positional()) {
      options.models.emplace_back(line.argument());
    } else if (line.is("--size")) {
      options.size = parseSize(line.name(), line.value());
    } else if (line.is("--frames")) {
      options.frames = parseFrames(line.name(), line.value());
      options.framesGiven = true;
    } else if (line.is("--eye")) {
      options.eye = parseVector(line.name(), line.value());
    } else if (line.is("--center")) {
      options.center = parseVector(line.name(), line.value());
    } else if (line.is("--up")) {
      options.up = parseVector(line.name(), line.value());
    } else if (line.is("--path")) {
      options.pathFile = line.text();
    } else if (line.is("--orbit")) {
      options.orbit = line.flag();
    } else if (line.is("--out")) {
      options.output = line.text();
    } else if (line.is("--stats")) {
      options.stats = line.flag();
    } else if (line.is("--stereo")) {
      stereo.mode = line.value();
    } else if (line.is("--display")) {
      stereo.note(line.name());
      stereo.display = line.value();
    } else if (line.is("--target-range")) {
      stereo.note(line.name());
      stereo.target = line.value();
    } else if (line.is("--velocity")) {
      stereo.note(line.name());
      stereo.velocity = line.value();
    } else if (line.is("--fixed-stereo")) {
      stereo.note(line.name());
      stereo.fixed = line.flag();
    } else if (line.is("--transition")) {
      transition.start = parseVector("--transition", line.value());
      transition.end = parseVector("--transition", line.value());
      transition.focus = parseVector("--transition", line.value());
      transitionGiven = true;
    } else if (line.is("--roadmap")) {
      transition.roadmapFile = line.text();
      if (transitionOption.empty()) transitionOption = "--roadmap";
    } else if (line.is("--speed")) {
      transition.maxSpeed = camctl::cli::parseNumber("--speed", line.value(), 1e-6, 1e9);
      if (transitionOption.empty()) transitionOption = "--speed";
    } else if (line.is("--camera-radius")) {
      transition.cameraRadius = camctl::cli::parseNumber("--camera-radius", line.value(), 0, 1e9);
      if (transitionOption.empty()) transitionOption = "--camera-radius";
    } else if (line.is("--overview")) {
      transition.overview = line.text();
      if (transitionOption.empty()) transitionOption = "--overview";
    } else if (line.is("--help") || line.is("-h")) {
      options.help = line.flag();
    } else {
      line.unknown();
    }
  }
  if (options.help) return options;

  options.stereo = stereo.options();
  const bool fixed = options.eye || options.center || options.up;
  if (int(fixed) + int(!options.pathFile.empty()) + int(options.orbit) + int(transitionGiven) > 1)
    throw camctl::Error(
        "options '--eye/--center/--up', '--path', '--orbit' and '--transition' exclude each other");
  if (!transitionGiven && !transitionOption.empty())
    throw camctl::Error(std::string("option '")
                            .append(transitionOption)
                            .append("' needs '--transition START END FOCUS'"));
  if (transitionGiven && transition.roadmapFile.empty())
    throw camctl::Error("option '--transition' needs '--roadmap FILE.camroadmap'");
  if (transitionGiven) options.transition = transition;
  if (options.models.empty())
    throw camctl::Error("no model given (usage: camctl-view MODEL... [options], see --help)");
  return options;
}

const char* ViewOptions::usage() {
  return R"(usage: camctl-view MODEL... [options]
Renders the models (any format osgDB reads) headless, osgviewer-style, and writes images or a video.

  --size WxH          frame size in pixels (default 1280x720, each side 1..8192)
  --frames N          number of frames to render (default 1)
camera (one of; default: osgviewer's home position, looking along +y at the bounding sphere, z up):
  --eye x,y,z --center x,y,z --up x,y,z
                      fixed look-at; parts left out come from the home position
  --path FILE         an osg::AnimationPath text file (lines "time x y z qx qy qz qw"),
                      sampled evenly over its duration
  --orbit             orbit the bounding sphere once over the N frames
  --roadmap FILE --transition x,y,z x,y,z x,y,z
                      fly a visibility transition (thesis ch. 3) from START to END looking
                      at FOCUS, planned on the roadmap FILE (camctl-roadmap build); without
                      --frames the video lasts the transition at 30 fps
  --speed V           the camera's maximum speed (default: the path in about 4 s)
  --camera-radius R   clearance kept from the geometry (default 0)
  --overview OUT.png  also write the path over the roadmap spheres seen from above
output:
  --out out.png       one image; with N > 1 frames it holds the last frame (default out.png)
  --out out_%04d.png  one image per frame, numbered from 0
  --out out.mp4       a video (.mp4 or .avi, MPEG-4 at 30 fps)
  --stats             print frame time statistics (mean, median, min ms and fps) on stdout
stereo (thesis ch. 4; off-axis eyes, perceived depth kept in the target range):
  --stereo anaglyph|sbs|tb|separate
                      anaglyph: red left eye, cyan right eye; sbs / tb: half-width side by
                      side (left eye left) / half-height top-bottom (left eye on top) in the
                      --size frame; separate: OUT-left.EXT and OUT-right.EXT
  --display tv|pc|3ds|w_s,d_v,d_e
                      viewing conditions (Table 2 presets, or screen width, viewer distance
                      and eye separation in cm); default pc
  --target-range z1,z2
                      perceived depth range in cm around the screen (negative: in front);
                      default: the preset's (pc -8,14; tv -51.4,86.5; 3ds -1,1.5)
  --velocity V        how fast the controller moves the perceived range, cm/s (default 10)
  --fixed-stereo      OSG's own osg::DisplaySettings stereo with constant separation and
                      convergence, calibrated from the first frame (for comparison)

Output appears only when everything succeeded. Exit status: 0 success, 2 bad input.
)";
}

}  // namespace camctl::view
