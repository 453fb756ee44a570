// bench_view: frame times of camctl-view's rendering path (the same FrameRenderer,
// SceneLoader and orbit camera the tool uses) for each model, as a markdown table.
//   bench_view [--size 1280x720] [--frames N] MODEL...
#include <osg/Notify>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "TriangleCounter.h"
#include "camctl/Error.h"
#include "common/CameraPath.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "common/FrameRenderer.h"
#include "common/FrameStats.h"
#include "common/SceneLoader.h"
#include "common/ViewArguments.h"

using namespace camctl::view;

namespace {

// Untimed frames first: the first frames compile display lists, shaders and textures.
constexpr int kWarmUpFrames = 10;

struct BenchOptions {
  ImageSize size;
  int frames = 100;
  std::vector<std::string> models;
};

// Returns nullopt for --help (printed).
std::optional<BenchOptions> parse(int argc, char** argv) {
  BenchOptions options;
  std::string size, frames;
  camctl::cli::CliApp app("bench_view",
                          "Frame times of camctl-view's rendering path per model (markdown).");
  app.add_option("MODEL", options.models, "the models to render");
  CLI::Option* sizeOption =
      app.add_option("--size", size, "frame size (default 1280x720)")->type_name("WxH");
  CLI::Option* framesOption =
      app.add_option("--frames", frames, "timed frames per model (default 100)")->type_name("N");
  if (!app.parseOrPrintHelp(argc, argv)) return std::nullopt;
  if (*sizeOption) options.size = camctl::cli::parseSize("--size", size);
  if (*framesOption) options.frames = camctl::cli::parseFrames("--frames", frames);
  if (options.models.empty())
    throw camctl::Error("no model given (usage: bench_view [--size WxH] [--frames N] MODEL...)");
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv("OSG_NOTIFY_LEVEL")) osg::setNotifyLevel(osg::WARN);
  return camctl::cli::runTool("bench_view", [&] {
    const std::optional<BenchOptions> parsed = parse(argc, argv);
    if (!parsed) return 0;
    const BenchOptions& options = *parsed;
    bool header = false;
    for (const std::string& file : options.models) {
      osg::ref_ptr<osg::Node> model = SceneLoader::loadOne(file);
      FrameRenderer renderer(options.size, model.get());
      if (!header) {
        std::printf("renderer: %s; %dx%d; median of %d frames along an orbit after %d warm-up\n\n",
                    renderer.renderer().c_str(), options.size.width, options.size.height,
                    options.frames, kWarmUpFrames);
        std::printf("| model | triangles | median frame ms | fps |\n|---|---:|---:|---:|\n");
        header = true;
      }
      const CameraPath orbit =
          CameraPath::orbit(model->getBound(), FrameRenderer::kFovy, renderer.aspect());
      for (int frame = 0; frame < kWarmUpFrames; ++frame)
        renderer.render(orbit.viewMatrix(frame, kWarmUpFrames), frame);
      FrameStats stats;
      for (int frame = 0; frame < options.frames; ++frame)
        stats.add(renderer.render(orbit.viewMatrix(frame, options.frames), kWarmUpFrames + frame));
      const double median = stats.median();
      std::printf("| %s | %llu | %.2f | %.1f |\n", file.c_str(),
                  static_cast<unsigned long long>(TriangleCounter::count(*model)), median,
                  median > 0.0 ? 1000.0 / median : 0.0);
      std::fflush(stdout);
    }
    return 0;
  });
}
