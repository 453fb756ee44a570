#include "ViewOptions.h"

#include <algorithm>
#include <initializer_list>

#include "camctl/Error.h"
#include "common/CliApp.h"
#include "common/MemoryBudget.h"
#include "common/StereoArguments.h"
#include "common/ValueParsers.h"
#include "common/ViewArguments.h"

namespace camctl::view {

using camctl::cli::badValue;
using camctl::cli::CliApp;

namespace {

// The command line as given: flags and file names land in ViewOptions directly, values
// as text, converted and checked together after parsing.
struct Definition {
  CliApp app{"camctl-view",
             "Renders the models (any format osgDB reads) headless, osgviewer-style, and writes "
             "images or a video."};
  std::string size, frames, eye, center, up, stereo, display, targetRange, velocity, speed,
      cameraRadius;
  std::vector<std::string> transition;
  bool fixedStereo = false;
  CLI::Option *sizeOption, *framesOption, *eyeOption, *centerOption, *upOption;
  CLI::Option *stereoOption, *displayOption, *targetRangeOption, *velocityOption, *fixedOption;
  CLI::Option *transitionOption, *roadmapOption, *speedOption, *radiusOption, *overviewOption;

  Definition(ViewOptions& options, TransitionOptions& path);
  // An option kept as text for convert(), shown as `name typeName` in the help.
  CLI::Option* value(const std::string& name, std::string& text, const std::string& typeName,
                     const std::string& description) {
    return app.add_option(name, text, description)->type_name(typeName);
  }
  void defineCamera(ViewOptions& options, TransitionOptions& path);
  void defineStereo();
  std::optional<StereoOptions> stereoOptions() const;
  void convert(ViewOptions& options, TransitionOptions& path) const;
};

Definition::Definition(ViewOptions& options, TransitionOptions& path) {
  app.footer("Output appears only when everything succeeded. Exit status: 0 success, 2 bad input.");
  app.add_option("MODEL", options.models, "the models to render (any format osgDB reads)");
  sizeOption =
      value("--size", size, "WxH", "frame size in pixels (default 1280x720, each side 1..8192)");
  framesOption = value("--frames", frames, "N", "number of frames to render (default 1)");
  defineCamera(options, path);
  app.option_defaults()->group("output");
  CliApp::addText(
      app, "--out", options.output,
      "out.png: one image, with N > 1 frames the last one (default out.png); out_%04d.png: one "
      "image per frame, numbered from 0; out.mp4: a video (.mp4, .mkv or .avi, H.264 at 30 fps)")
      ->type_name("FILE");
  app.add_flag("--stats", options.stats,
               "print frame time statistics (mean, median, min ms and fps) on stdout");
  camctl::cli::MemoryBudget::addOption(app);
  defineStereo();
}

void Definition::defineCamera(ViewOptions& options, TransitionOptions& path) {
  app.option_defaults()->group(
      "camera (one of; default: osgviewer's home position, looking along +y at the bounding "
      "sphere, z up)");
  eyeOption =
      value("--eye", eye, "x,y,z", "fixed look-at; parts left out come from the home position");
  centerOption = value("--center", center, "x,y,z", "fixed look-at center");
  upOption = value("--up", up, "x,y,z", "fixed look-at up");
  CliApp::addText(app, "--path", options.pathFile,
                  "an osg::AnimationPath text file (lines \"time x y z qx qy qz qw\"), sampled "
                  "evenly over its duration")
      ->type_name("FILE");
  app.add_flag("--orbit", options.orbit, "orbit the bounding sphere once over the N frames");
  transitionOption =
      app.add_option(
             "--transition", transition,
             "fly a visibility transition (thesis ch. 3) from START to END looking at FOCUS, "
             "planned on the --roadmap; without --frames the video lasts the transition at 30 fps")
          ->expected(3)
          ->type_name("x,y,z x,y,z x,y,z");
  roadmapOption = CliApp::addText(app, "--roadmap", path.roadmapFile,
                                  "the roadmap of --transition (camctl-roadmap build)")
                      ->type_name("FILE");
  speedOption =
      value("--speed", speed, "V", "the camera's maximum speed (default: the path in about 4 s)");
  radiusOption =
      value("--camera-radius", cameraRadius, "R", "clearance kept from the geometry (default 0)");
  overviewOption = CliApp::addText(app, "--overview", path.overview,
                                   "also write the path over the roadmap spheres seen from above")
                       ->type_name("OUT.png");
}

void Definition::defineStereo() {
  app.option_defaults()->group(
      "stereo (thesis ch. 4; off-axis eyes, perceived depth kept in the target range)");
  stereoOption = value("--stereo", stereo, "anaglyph|sbs|tb|separate",
                       "anaglyph: red left eye, cyan right eye; sbs / tb: half-width side by side "
                       "(left eye left) / half-height top-bottom (left eye on top) in the --size "
                       "frame; separate: OUT-left.EXT and OUT-right.EXT");
  displayOption = value("--display", display, "tv|pc|3ds|w_s,d_v,d_e",
                        "viewing conditions (Table 2 presets, or screen width, viewer distance and "
                        "eye separation in cm); default pc");
  targetRangeOption = value("--target-range", targetRange, "z1,z2",
                            "perceived depth range in cm around the screen (negative: in front); "
                            "default: the preset's (pc -8,14; tv -51.4,86.5; 3ds -1,1.5)");
  velocityOption = value("--velocity", velocity, "V",
                         "how fast the controller moves the perceived range, cm/s (default 10)");
  fixedOption = app.add_flag("--fixed-stereo", fixedStereo,
                             "OSG's own osg::DisplaySettings stereo with constant separation and "
                             "convergence, calibrated from the first frame (for comparison)");
}

// The first of `options` given, in command-line order (for "... needs ...").
const CLI::Option* firstGiven(const CLI::App& app, std::initializer_list<CLI::Option*> options) {
  for (const CLI::Option* option : app.parse_order())
    if (std::find(options.begin(), options.end(), option) != options.end()) return option;
  return nullptr;
}

std::optional<StereoOptions> Definition::stereoOptions() const {
  if (!*stereoOption) {
    if (const CLI::Option* companion =
            firstGiven(app, {displayOption, targetRangeOption, velocityOption, fixedOption}))
      throw camctl::Error(std::string("option '")
                              .append(companion->get_name())
                              .append("' needs '--stereo anaglyph|sbs|tb|separate'"));
    return std::nullopt;
  }
  StereoOptions options;
  const std::string_view layout =
      camctl::cli::parseChoice("--stereo", stereo, {"anaglyph", "sbs", "tb", "separate"});
  options.layout = layout == "anaglyph" ? StereoOptions::Layout::Anaglyph
                   : layout == "sbs"    ? StereoOptions::Layout::SideBySide
                   : layout == "tb"     ? StereoOptions::Layout::TopBottom
                                        : StereoOptions::Layout::Separate;
  if (*displayOption) options.display = camctl::cli::parseDisplay("--display", display);
  camctl::DepthRange range{};
  if (*targetRangeOption) {
    range = camctl::cli::parseDepthRange("--target-range", targetRange);
    camctl::cli::checkTargetRange("--target-range", targetRange, options.display, range);
  }
  options.targetRange = camctl::cli::targetRangeOr("--target-range", options.display,
                                                   bool(*targetRangeOption), range);
  if (*velocityOption) {
    options.velocity = camctl::cli::parseNumber("--velocity", velocity);
    if (!(options.velocity > 0.0))
      badValue("--velocity", velocity, "cm of perceived depth per second, must be > 0");
  }
  options.fixed = fixedStereo;
  return options;
}

// Values in the order of the old per-option parsing, then the rules between options.
void Definition::convert(ViewOptions& options, TransitionOptions& path) const {
  if (*sizeOption) options.size = camctl::cli::parseSize("--size", size);
  if (*framesOption) options.frames = camctl::cli::parseFrames("--frames", frames);
  options.framesGiven = bool(*framesOption);
  if (*eyeOption) options.eye = camctl::cli::parseVector("--eye", eye);
  if (*centerOption) options.center = camctl::cli::parseVector("--center", center);
  if (*upOption) options.up = camctl::cli::parseVector("--up", up);
  const bool transitionGiven = bool(*transitionOption);
  if (transitionGiven) {
    path.start = camctl::cli::parseVector("--transition", transition[0]);
    path.end = camctl::cli::parseVector("--transition", transition[1]);
    path.focus = camctl::cli::parseVector("--transition", transition[2]);
  }
  if (*speedOption) path.maxSpeed = camctl::cli::parseNumber("--speed", speed, 1e-6, 1e9);
  if (*radiusOption)
    path.cameraRadius = camctl::cli::parseNumber("--camera-radius", cameraRadius, 0, 1e9);

  options.stereo = stereoOptions();
  const bool fixed = options.eye || options.center || options.up;
  if (int(fixed) + int(!options.pathFile.empty()) + int(options.orbit) + int(transitionGiven) > 1)
    throw camctl::Error(
        "options '--eye/--center/--up', '--path', '--orbit' and '--transition' exclude each other");
  if (!transitionGiven)
    if (const CLI::Option* companion =
            firstGiven(app, {roadmapOption, speedOption, radiusOption, overviewOption}))
      throw camctl::Error(std::string("option '")
                              .append(companion->get_name())
                              .append("' needs '--transition START END FOCUS'"));
  if (transitionGiven && path.roadmapFile.empty())
    throw camctl::Error("option '--transition' needs '--roadmap FILE.camroadmap'");
  if (transitionGiven) options.transition = path;
  if (options.models.empty())
    throw camctl::Error("no model given (usage: camctl-view MODEL... [options], see --help)");
}

}  // namespace

ViewOptions ViewOptions::parse(int argc, const char* const* argv) {
  ViewOptions options;
  TransitionOptions path;
  Definition definition(options, path);
  definition.app.parseArguments(argc, argv);
  options.help = definition.app.helpRequested();
  if (!options.help) definition.convert(options, path);
  return options;
}

std::string ViewOptions::usage() {
  ViewOptions options;
  TransitionOptions path;
  return Definition(options, path).app.help();
}

}  // namespace camctl::view
