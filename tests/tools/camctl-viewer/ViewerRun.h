#pragma once
// One camctl-viewer run of a test, in a temporary folder: its frames (--out f_%03d.png),
// its camera path (--camera-path) and its output; headless, or in a window on an X display.
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "TestFiles.h"
#include "ToolProcess.h"
#include "ViewerTestSupport.h"

namespace camctl_test {

class ViewerRun {
 public:
  static constexpr int kWidth = 320, kHeight = 240;

  ViewerRun() : _folder("viewer") { std::filesystem::create_directories(logs()); }

  std::filesystem::path path(const std::string& name) const { return _folder.path() / name; }
  std::filesystem::path logs() const { return path("logs"); }

  // The town with the test roadmap in a kWidth × kHeight view, plus `args`.
  static std::vector<std::string> town(std::vector<std::string> args) {
    std::vector<std::string> all{
        townModel(), "--roadmap", townRoadmap(),          "--window",
        "0",         "0",         std::to_string(kWidth), std::to_string(kHeight)};
    all.insert(all.end(), args.begin(), args.end());
    return all;
  }
  // The view from above the square, the well in the middle of the picture.
  static std::vector<std::string> aboveTheSquare() {
    return {"--eye", "0,-30,40", "--center", "0,0,1"};
  }

  // Headless: `frames` frames with the events `script`, every frame and the eye recorded.
  ToolResult headless(const std::string& script, int frames, std::vector<std::string> args = {}) {
    std::ofstream(path("events.txt")) << script;
    args.insert(args.end(), {"--headless", "--frames", std::to_string(frames), "--events",
                             path("events.txt").string(), "--out", path("f_%03d.png").string(),
                             "--camera-path", path("camera.path").string()});
    return runTool(CAMCTL_VIEWER, town(args), logs());
  }

  cv::Mat frame(int index) const {
    char name[32];
    std::snprintf(name, sizeof name, "f_%03d.png", index);
    return cv::imread(path(name).string());
  }
  std::vector<Eye> eyes() const { return readEyes(path("camera.path")); }

 private:
  TempFolder _folder;
};

}  // namespace camctl_test
