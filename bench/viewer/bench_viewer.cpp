// bench_viewer: the frame time of camctl-viewer in a real window (an Xvfb server of its own,
// Mesa llvmpipe through GLX) against camctl-view's headless path (EGL, FBO and read-back) on
// the same model, size and frame count, measured in the same run: the median frame time of
// each program (its --stats), the median over the runs, and their ratio (issue 16 Must:
// camctl-viewer ≤ 1.5 × camctl-view), as a markdown table.
//   bench_viewer [--size 1280x720] [--frames 200] [--runs 5] [MODEL]   (default: the town)
#include <osg/Notify>

#include <algorithm>
#include <cstdio>
#include <regex>
#include <string>
#include <vector>

#include "TestFiles.h"
#include "ToolProcess.h"
#include "XvfbDisplay.h"
#include "camctl/Error.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "common/SceneLoader.h"
#include "common/ViewArguments.h"
#include "osgCamCtl/RoadmapNode.h"

namespace {

constexpr double kMust = 1.5;

struct BenchOptions {
  camctl::view::ImageSize size;
  int frames = 200;
  int runs = 5;
  std::string model = std::string(CAMCTL_SOURCE_DIR) + "/media/scenes/town.osgt";
};

bool parse(int argc, char** argv, BenchOptions& options) {
  using camctl::cli::CliApp;
  CliApp app(
      "bench_viewer",
      "Frame time of camctl-viewer (X11 window on Xvfb) vs camctl-view (headless), markdown.");
  app.add_option("MODEL", options.model, "the model (default media/scenes/town.osgt)");
  CliApp::addValue(
      app, "--size",
      [&](const std::string& option, const std::string& text) {
        options.size = camctl::cli::parseSize(option, text);
      },
      "window and frame size (default 1280x720)")
      ->type_name("WxH");
  CliApp::addValue(app, "--frames", CliApp::integer(options.frames, 1, 1000000),
                   "frames per program and run (default 200)")
      ->type_name("N");
  CliApp::addValue(app, "--runs", CliApp::integer(options.runs, 1, 1000),
                   "runs of each program, alternating (default 5)")
      ->type_name("N");
  return app.parseOrPrintHelp(argc, argv);
}

// The median frame time of a program's --stats line ("frames N: mean A ms, median B ms, ...").
double medianOf(const std::string& program, const camctl_test::ToolResult& result) {
  static const std::regex stats(R"(median ([0-9.]+) ms)");
  std::smatch match;
  if (result.status != 0 || !std::regex_search(result.out, match, stats))
    throw camctl::Error(program + " failed (status " + std::to_string(result.status) +
                        "): " + result.err.substr(0, result.err.find('\n')));
  return std::stod(match[1]);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// A coarse roadmap, so that camctl-viewer starts without building one each run (its
// visualization is off: it does not change what is drawn).
std::string roadmapFor(const std::string& model, const camctl_test::TempFolder& folder) {
  const std::string file = (folder.path() / "bench.camroadmap").string();
  camctl::RoadmapSettings settings;
  osg::ref_ptr<osg::Group> scene = camctl::view::SceneLoader::load({model});
  settings.cellSize = std::max(1.0f, scene->getBound().radius() / 10.0f);
  osgCamCtl::RoadmapNode::build(*scene, settings)->saveRoadmap(file);
  return file;
}

int bench(const BenchOptions& options) {
  const camctl_test::TempFolder folder("bench-viewer");
  const camctl_test::XvfbDisplay xvfb(std::max(options.size.width, 640),
                                      std::max(options.size.height, 480));
  const std::string roadmap = roadmapFor(options.model, folder);
  const std::string w = std::to_string(options.size.width), h = std::to_string(options.size.height);
  const std::string frames = std::to_string(options.frames);
  std::vector<double> viewer, view;
  for (int run = 0; run < options.runs; ++run) {
    viewer.push_back(medianOf(
        "camctl-viewer", camctl_test::runTool(CAMCTL_VIEWER,
                                              {options.model, "--roadmap", roadmap, "--window", "0",
                                               "0", w, h, "--frames", frames, "--stats"},
                                              folder.path(), {{"DISPLAY", xvfb.name()}})));
    view.push_back(
        medianOf("camctl-view",
                 camctl_test::runTool(CAMCTL_VIEW,
                                      {options.model, "--size", w + "x" + h, "--frames", frames,
                                       "--stats", "--out", (folder.path() / "view.png").string()},
                                      folder.path())));
  }
  const double ratio = median(viewer) / median(view);
  std::printf("Frame time, %s, %sx%s, %d frames, median of %d runs (same run, same machine)\n\n",
              options.model.substr(options.model.rfind('/') + 1).c_str(), w.c_str(), h.c_str(),
              options.frames, options.runs);
  std::printf("| program | path | median frame [ms] | fps |\n|---|---|---:|---:|\n");
  std::printf("| camctl-viewer | X11 window on Xvfb (GLX, llvmpipe), swap | %s | %s |\n",
              format("%.2f", median(viewer)).c_str(),
              format("%.0f", 1000.0 / median(viewer)).c_str());
  std::printf("| camctl-view | headless EGL, FBO + read-back | %s | %s |\n",
              format("%.2f", median(view)).c_str(), format("%.0f", 1000.0 / median(view)).c_str());
  std::printf("| ratio viewer / view | Must ≤ %.1f | %s | %s |\n", kMust,
              format("%.2f", ratio).c_str(), ratio <= kMust ? "met" : "NOT met");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv("OSG_NOTIFY_LEVEL")) osg::setNotifyLevel(osg::WARN);
  return camctl::cli::runTool("bench_viewer", [&] {
    BenchOptions options;
    if (!parse(argc, argv, options)) return 0;
    return bench(options);
  });
}
