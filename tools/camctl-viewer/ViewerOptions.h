#pragma once
// The command line of camctl-viewer (CLI11 through common/CliApp.h): osgviewer's own
// arguments (models, --window, --screen, --fullscreen) plus the kit's (roadmap, color
// balance, headless rendering, scripted events, frame statistics). Everything is checked
// before a model loads or a window opens; each problem is one camctl::Error naming the option.
#include <optional>
#include <string>
#include <vector>

#include <osg/Vec3d>

#include "common/ImageSize.h"

namespace camctl::viewer {

// --window X Y W H: where the window goes on the screen (top-left corner) and its size.
struct WindowRect {
  int x = 50, y = 50;
  view::ImageSize size;
};

struct ViewerOptions {
  static constexpr int kHeadlessFps = 30;  // headless frames are 1/30 s of simulation apart

  std::vector<std::string> models;
  WindowRect window;         // 1280x720 unless --window
  bool windowGiven = false;  // else a window at osgviewer's default place
  int screen = 0;
  bool fullscreen = false;
  // --eye/--center/--up: the start (and home) view; parts left out: the home position's.
  std::optional<osg::Vec3d> eye, center, up;
  std::string roadmapFile;        // --roadmap: read (checked against the scene) instead of built
  std::optional<float> cellSize;  // --dx: Δx of the roadmap built at start-up
  std::string cubeFile;           // --balance FILE.cube
  std::string colorsFile;         // --balance-colors COLORS.csv
  bool headless = false;
  std::optional<int> frames;   // --frames: stop after N frames (headless: default 1)
  std::string output;          // --out: the last frame, or one image per frame (%d)
  std::string eventsFile;      // --events: scripted input (EventScript)
  std::string cameraPathFile;  // --camera-path: the eye of every frame (CameraPathRecorder)
  bool stats = false;
  bool help = false;

  bool balanceGiven() const { return !cubeFile.empty() || !colorsFile.empty(); }
  int frameCount() const { return frames.value_or(1); }  // headless

  // Throws camctl::Error for anything malformed or contradictory.
  static ViewerOptions parse(int argc, const char* const* argv);
  static std::string usage();
};

}  // namespace camctl::viewer
