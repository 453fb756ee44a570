#pragma once
// The options of the benchmarks that plan in scene files (bench_dynamic,
// bench_transitions): the scenes, the size of their roadmaps and the folder that caches
// them (BenchScenes.h, cachedRoadmap), and the random seed. A bench's own Options derive
// from it, with the bench's defaults.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "common/CliApp.h"

namespace camctl::bench {

struct SceneBenchOptions {
  std::vector<std::string> scenes;
  std::size_t spheres;
  std::uint64_t seed;
  std::string cache;

  SceneBenchOptions(std::size_t defaultSpheres, std::uint64_t defaultSeed)
      : spheres(defaultSpheres), seed(defaultSeed) {}

  // SCENE..., --spheres N, --seed S and --cache DIR, their help naming the defaults.
  void define(camctl::cli::CliApp& app, const std::string& scenesHelp) {
    using camctl::cli::CliApp;
    app.add_option("SCENE", scenes, scenesHelp);
    CliApp::addValue(app, "--spheres", CliApp::integer(spheres, 10, 100000),
                     "roadmap spheres, 10..100000 (default " + std::to_string(spheres) + ")")
        ->type_name("N");
    CliApp::addValue(app, "--seed", CliApp::integer(seed, 0, 1LL << 62),
                     "random seed (default " + std::to_string(seed) + ")")
        ->type_name("S");
    CliApp::addText(app, "--cache", cache, "roadmap cache folder")->type_name("DIR");
  }
};

}  // namespace camctl::bench
