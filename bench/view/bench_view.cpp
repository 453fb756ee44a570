// bench_view: frame times of camctl-view's rendering path (the same FrameRenderer,
// SceneLoader and orbit camera the tool uses) for each model, as a markdown table.
//   bench_view [--size 1280x720] [--frames N] MODEL...
#include <osg/Notify>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "CameraPath.h"
#include "FrameRenderer.h"
#include "FrameStats.h"
#include "SceneLoader.h"
#include "TriangleCounter.h"
#include "ViewOptions.h"
#include "camctl/Error.h"

using namespace camctl::view;

namespace {

// Untimed frames first: the first frames compile display lists, shaders and textures.
constexpr int kWarmUpFrames = 10;

struct BenchOptions {
  ImageSize size;
  int frames = 100;
  std::vector<std::string> models;
};

BenchOptions parse(int argc, char** argv) {
  BenchOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const auto value = [&]() -> std::string_view {
      if (i + 1 >= argc) throw camctl::Error("option '" + std::string(arg) + "' needs a value");
      return argv[++i];
    };
    if (arg == "--size")
      options.size = ViewOptions::parseSize(arg, value());
    else if (arg == "--frames")
      options.frames = ViewOptions::parseFrames(arg, value());
    else if (arg.starts_with("--"))
      throw camctl::Error("unknown option '" + std::string(arg) + "'");
    else
      options.models.emplace_back(arg);
  }
  if (options.models.empty())
    throw camctl::Error("no model given (usage: bench_view [--size WxH] [--frames N] MODEL...)");
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv("OSG_NOTIFY_LEVEL")) osg::setNotifyLevel(osg::WARN);
  try {
    const BenchOptions options = parse(argc, argv);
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
  } catch (const camctl::Error& e) {
    std::fprintf(stderr, "bench_view: %s\n", e.what());
    return 2;
  }
}
