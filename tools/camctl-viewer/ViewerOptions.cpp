#include "ViewerOptions.h"

#include "camctl/Error.h"
#include "common/CliApp.h"
#include "common/MemoryBudget.h"
#include "common/ValueParsers.h"
#include "common/ViewArguments.h"

namespace camctl::viewer {

using camctl::cli::CliApp;

namespace {

constexpr const char* kKeys =
    "Keys (also listed by 'h' in the window): 1 trackball, 2 flight, 3 drive, 4 terrain, 5 "
    "transition, 6 follow, 7 spectator camera (5-7 with a roadmap); F2 anaglyph stereo, F3 roadmap "
    "spheres and portals, F4 color balance (with --balance or --balance-colors); s stats, f "
    "fullscreen, h help, c screenshot, w/l/b/t polygon mode, lighting, back faces, textures; "
    "Escape quits.";

constexpr const char* kEvents =
    "Events file: one event a line, 'TIME WHAT ARGS... [shift] [ctrl] [alt]', TIME in seconds "
    "from the first frame (headless frames are 1/30 s apart), X Y window pixels from the "
    "top-left corner: 'key K' (press and release; K a character or Escape, Tab, Space, Return, "
    "BackSpace, Delete, Home, Left, Right, Up, Down, PageUp, PageDown, F1..F12), 'keydown K', "
    "'keyup K', 'push B X Y', 'release B X Y', 'click B X Y' (B left, middle or right), 'move X "
    "Y', 'drag X Y', 'scroll up|down|left|right X Y'; '#' starts a comment.";

struct Definition {
  CliApp app{"camctl-viewer",
             "osgviewer with the camctl kit: opens the models (any format osgDB reads; .bsp "
             "levels repaired) in a window, with osgviewer's handlers and cameras plus the kit's "
             "planned cameras on a visibility roadmap, stereo and color balance."};
  std::vector<std::string> window;
  CLI::Option *windowOption, *cubeOption, *colorsOption, *framesOption;

  explicit Definition(ViewerOptions& options);
  void viewPoint(const std::string& name, std::optional<osg::Vec3d>& target,
                 const std::string& description) {
    CliApp::addValue(
        app, name,
        [&target](const std::string& option, const std::string& text) {
          target = camctl::cli::parseVector(option, text);
        },
        description)
        ->type_name("x,y,z");
  }
  void defineKit(ViewerOptions& options);
  void defineOutput(ViewerOptions& options);
  void convert(ViewerOptions& options) const;
  // The command line into `options`: converted and checked unless it asks for help.
  void parse(int argc, const char* const* argv, ViewerOptions& options) {
    app.parseArguments(argc, argv);
    options.help = app.helpRequested();
    if (!options.help) convert(options);
  }
};

Definition::Definition(ViewerOptions& options) {
  app.footer(std::string(kKeys) + "\n\n" + kEvents +
             "\n\nExit status: 0 success (also Escape), 2 bad input.");
  app.add_option("MODEL", options.models, "the models to view (any format osgDB reads)");
  app.option_defaults()->group("window (as osgviewer)");
  windowOption = app.add_option("--window", window, "window position and size (default 1280x720)")
                     ->expected(4)
                     ->allow_extra_args(false)  // a model after it is no fifth value
                     ->type_name("X Y W H");
  CliApp::addValue(app, "--screen", CliApp::integer(options.screen, 0, 255),
                   "the X screen of the window (default 0)")
      ->type_name("N");
  app.add_flag("--fullscreen", options.fullscreen, "fill the screen instead of a window");
  viewPoint("--eye", options.eye, "the start view's eye (also the home of every camera, space)");
  viewPoint("--center", options.center, "the point the start view looks at");
  viewPoint("--up", options.up, "the start view's up direction (default 0,0,1)");
  defineKit(options);
  defineOutput(options);
}

void Definition::defineKit(ViewerOptions& options) {
  app.option_defaults()->group("camctl kit");
  CliApp::addText(app, "--roadmap", options.roadmapFile,
                  "the scene's roadmap (camctl-roadmap build); default: built at start-up")
      ->type_name("FILE.camroadmap");
  CliApp::addValue(
      app, "--dx",
      [&options](const std::string& option, const std::string& text) {
        options.cellSize = static_cast<float>(camctl::cli::parseNumber(option, text, 1e-3, 1e6));
      },
      "grid spacing Δx of the roadmap built at start-up (default: from the scene's size)")
      ->type_name("X");
  camctl::cli::MemoryBudget::addOption(app);
  cubeOption = CliApp::addText(app, "--balance", options.cubeFile,
                               "color balance toward a 3D LUT (F4 toggles it)")
                   ->type_name("FILE.cube");
  colorsOption = CliApp::addText(app, "--balance-colors", options.colorsFile,
                                 "color balance toward sRGB or Lab color pairs (camctl-balance "
                                 "--colors format; F4 toggles it)")
                     ->type_name("COLORS.csv");
}

void Definition::defineOutput(ViewerOptions& options) {
  app.option_defaults()->group("runs");
  app.add_flag("--headless", options.headless,
               "render off-screen (EGL, no X server) through the same viewer");
  framesOption = CliApp::addValue(
                     app, "--frames",
                     [&options](const std::string& option, const std::string& text) {
                       options.frames =
                           static_cast<int>(camctl::cli::parseInteger(option, text, 1, 100000000));
                     },
                     "stop after N frames (headless default 1)")
                     ->type_name("N");
  CliApp::addText(
      app, "--out", options.output,
      "write the last frame (F.png), every frame (F_%04d.png, numbered from 0) or a video (F.mp4)")
      ->type_name("F.png");
  CliApp::addText(app, "--events", options.eventsFile, "inject the timed input events of FILE")
      ->type_name("FILE");
  CliApp::addText(app, "--camera-path", options.cameraPathFile,
                  "record the eye of every frame (osg::AnimationPath text, camctl-view --path)")
      ->type_name("FILE.path");
  app.add_flag("--stats", options.stats,
               "print frame time statistics (mean, median, min ms and fps) on stdout at the end");
}

void Definition::convert(ViewerOptions& options) const {
  if (*windowOption) {
    if (window.size() != 4 || window[3].empty())
      throw camctl::Error("option '--window' needs four values X Y W H");
    options.window.x =
        static_cast<int>(camctl::cli::parseInteger("--window", window[0], -100000, 100000));
    options.window.y =
        static_cast<int>(camctl::cli::parseInteger("--window", window[1], -100000, 100000));
    options.window.size.width =
        static_cast<int>(camctl::cli::parseInteger("--window", window[2], 1, 16384));
    options.window.size.height =
        static_cast<int>(camctl::cli::parseInteger("--window", window[3], 1, 16384));
    options.windowGiven = true;
  }
  if (*cubeOption && *colorsOption)
    throw camctl::Error("options '--balance' and '--balance-colors' exclude each other");
  if (options.models.empty())
    throw camctl::Error("no model given (usage: camctl-viewer MODEL... [options], see --help)");
}

}  // namespace

ViewerOptions ViewerOptions::parse(int argc, const char* const* argv) {
  ViewerOptions options;
  Definition(options).parse(argc, argv, options);
  return options;
}

std::string ViewerOptions::usage() {
  ViewerOptions options;
  return Definition(options).app.help();
}

}  // namespace camctl::viewer
